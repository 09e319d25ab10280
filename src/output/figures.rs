//! The figures of sweeps and curves: COR against speed, dynamic against
//! quasi-static COR, the paper's Figs. 3-6.
//!
//! ```text
//! compared:  e (ODE velocity ratio)  vs  e_energy = sqrt(W_r/W_d) (this model's energy ratio)
//!            vs  sqrt(e_paper) = sqrt(W_r*/W_d*) (the paper's bookkeeping, adhesion work added)
//! ```
//! e and e_energy agree to integrator accuracy on rebounds; they part where the
//! slider does not come back (e = 0 by definition, while an energy ratio at the
//! first h_min can still be positive). sqrt(e_paper) differs from both
//! everywhere adhesion matters, because the paper adds the adhesion energy to
//! the stored work instead of subtracting it (docs/MODEL.md sections 5 and 10).

use super::plot::{Layout, Panel, Series, Style, render_svg};
use crate::dynamics::Method;
use crate::error::Result;
use crate::model::{ModelLimit, Tally, Works};
use crate::studies::SweepSeries;
use crate::studies::work_precision::Point;

fn xy(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

fn series(label: String, x: &[f64], y: &[f64], style: Style) -> Series {
    Series {
        label,
        points: xy(x, y),
        style,
        colour: None,
    }
}

/// Points drawn per sweep at most (about four per bucket, see [`SweepSeries::decimated`]).
const DRAWN_BUCKETS: usize = 1000;

/// The v_c label of the figures and of stderr: 5 significant digits in mm/s,
/// the natural unit near v_c (the CSVs keep every digit in m/s).
pub fn v_crit_label(v: f64) -> String {
    let mm = v * 1e3;
    let decimals = if mm > 0.0 && mm.is_finite() {
        (4 - mm.log10().floor() as i32).max(0) as usize
    } else {
        0
    };
    format!("v_c = {mm:.decimals$} mm/s")
}

/// A sweep's title: its name and what differs from the default scene.
fn title(s: &SweepSeries, what: &str) -> String {
    match s.about.as_str() {
        "" => format!("{}: {what}", s.name),
        about => format!("{} ({about}): {what}", s.name),
    }
}

/// The velocity-ratio CORs of one sweep against speed: e, sqrt(e_paper) (GW
/// only) and e_energy, dashed and drawn last, so that where it equals e (on
/// every rebound) both stay visible, in the plot and in the legend.
fn cor_panel(s: &SweepSeries, log: bool) -> Panel {
    let mut series = vec![series_of(
        "e = v_out/v_in (dynamics)",
        &s.velocity,
        &s.e,
        Style::Line,
    )];
    if s.e_paper.iter().any(Option::is_some) {
        series.push(series_of(
            "sqrt(e_paper) (quasi-static)",
            &s.velocity,
            &s.sqrt_paper(),
            Style::Points,
        ));
    }
    series.push(series_of(
        "e_energy = sqrt(W_r/W_d)",
        &s.velocity,
        &s.e_energy,
        Style::Dashed,
    ));
    series.extend(limit_shades(&s.limits));
    Panel {
        title: title(s, "COR against speed"),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "velocity ratio [-]".into(),
        series,
        log_x: log,
        log_y: false,
        notes: Vec::new(),
        markers: s
            .v_crit
            .map(|v| vec![(v, v_crit_label(v))])
            .unwrap_or_default(),
    }
}

/// The speeds where a sweep passes a limit of the model, shaded, one band
/// per limit from the lowest to the highest speed past it, with its key
/// (docs/MODEL.md, where the model holds). Grey for the area limit, red for
/// yield, purple for too few summits.
pub fn limit_shades(t: &Tally) -> Vec<Series> {
    ModelLimit::ALL
        .iter()
        .filter_map(|&l| {
            let (lo, hi) = t.speeds(l)?;
            let colour = match l {
                ModelLimit::Area => 7,
                ModelLimit::Yield => 3,
                ModelLimit::Summits => 4,
            };
            Some(Series {
                colour: Some(colour),
                ..series(
                    format!("{} ({} of {})", l.label(), t.count(l), t.total),
                    &[lo, hi],
                    &[f64::NAN, f64::NAN],
                    Style::Shade,
                )
            })
        })
        .collect()
}

/// The energy ratios of one GW sweep: the paper's e_paper = W_r*/W_d* against e^2.
fn energy_panel(s: &SweepSeries, log: bool) -> Panel {
    let paper: Vec<f64> = s.e_paper.iter().map(|p| p.unwrap_or(f64::NAN)).collect();
    let e2: Vec<f64> = s.e.iter().map(|e| e * e).collect();
    Panel {
        title: format!("{}: energy ratios", s.name),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "energy ratio KE_out / KE_in [-]".into(),
        series: vec![
            series_of(
                "e_paper = W_r*/W_d* (quasi-static)",
                &s.velocity,
                &paper,
                Style::Points,
            ),
            series_of("e^2 (dynamics)", &s.velocity, &e2, Style::Line),
        ]
        .into_iter()
        .chain(limit_shades(&s.limits))
        .collect(),
        log_x: log,
        log_y: false,
        notes: Vec::new(),
        markers: s
            .v_crit
            .map(|v| vec![(v, String::new())])
            .unwrap_or_default(),
    }
}

fn series_of(label: &str, x: &[f64], y: &[f64], style: Style) -> Series {
    series(label.to_string(), x, y, style)
}

/// How the sweeps of a sweep figure are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepLayout {
    /// a row per sweep: its CORs, and its energy ratios beside them
    Rows,
    /// every sweep in one panel of e, one of sqrt(e_paper)
    Overlay,
}

/// The sweep figure in `arrangement`: [`sweep_rows`] or [`sweep_overlay`].
pub fn sweep_figure(
    all: &[SweepSeries],
    log: bool,
    arrangement: SweepLayout,
    layout: &Layout,
) -> Result<String> {
    match arrangement {
        SweepLayout::Rows => sweep_rows(all, log, layout),
        SweepLayout::Overlay => sweep_overlay(all, log, layout),
    }
}

/// Every sweep in one panel: e against speed, one keyed style per sweep
/// (line pattern and mark, apart in greyscale; v_c in the legend, 5
/// significant digits in mm/s); beside it the quasi-static sqrt(e_paper) of
/// each GW sweep in the same styles. e_energy, equal to e on every rebound,
/// is left to the rows layout.
pub fn sweep_overlay(all: &[SweepSeries], log: bool, layout: &Layout) -> Result<String> {
    let all: Vec<SweepSeries> = all.iter().map(|s| s.decimated(DRAWN_BUCKETS)).collect();
    let keyed = |k: usize, label: String, x: &[f64], y: &[f64]| Series {
        colour: Some(k),
        ..series(label, x, y, Style::Keyed(k))
    };
    let named = |s: &SweepSeries| {
        let name = match s.about.as_str() {
            "" => s.name.clone(),
            about => format!("{} ({about})", s.name),
        };
        match s.v_crit {
            Some(v) => format!("{name}: {}", v_crit_label(v).trim_start_matches("v_c = ")),
            None => name,
        }
    };
    let e = all
        .iter()
        .enumerate()
        .map(|(k, s)| keyed(k, named(s), &s.velocity, &s.e))
        .collect();
    let paper: Vec<Series> = all
        .iter()
        .enumerate()
        .filter(|(_, s)| s.e_paper.iter().any(Option::is_some))
        .map(|(k, s)| keyed(k, s.name.clone(), &s.velocity, &s.sqrt_paper()))
        .collect();
    let speed = "impact speed v_in [m/s]";
    let mut panels = vec![panel(
        "COR e = v_out/v_in against speed (legend: v_c)",
        speed,
        "e [-]",
        e,
        log,
    )];
    if !paper.is_empty() {
        panels.push(panel(
            "quasi-static sqrt(e_paper) at the same first approach",
            speed,
            "sqrt(W_r*/W_d*) [-]",
            paper,
            log,
        ));
    }
    render_svg(&panels, 2, layout)
}

/// Per sweep: the velocity-ratio CORs against speed (the converged v_c
/// marked and labelled as in the threshold CSVs) and, for the GW ensemble,
/// the energy ratios e_paper and e^2 in a panel of their own.
pub fn sweep_rows(all: &[SweepSeries], log: bool, layout: &Layout) -> Result<String> {
    let mut panels = Vec::new();
    for s in all {
        let s = s.decimated(DRAWN_BUCKETS);
        panels.push(cor_panel(&s, log));
        if s.e_paper.iter().any(Option::is_some) {
            panels.push(energy_panel(&s, log));
        }
    }
    let columns = if panels.len() > all.len() {
        2
    } else {
        panels.len().min(2)
    };
    render_svg(&panels, columns, layout)
}

/// One series per sweep, in the sweep's colour.
fn per_sweep(
    all: &[SweepSeries],
    pick: impl Fn(&SweepSeries) -> (Vec<f64>, Vec<f64>),
    style: Style,
    label: impl Fn(&SweepSeries) -> String,
) -> Vec<Series> {
    all.iter()
        .enumerate()
        .map(|(k, s)| {
            let (x, y) = pick(s);
            Series {
                colour: Some(k),
                ..series(label(s), &x, &y, style)
            }
        })
        .collect()
}

/// Dynamic against quasi-static COR, four panels for a reader at 900 px: e
/// against speed (v_c of each scene in its legend, 5 significant digits in mm/s), the paper's sqrt(e_paper)
/// at the same first approach against speed, e against sqrt(e_paper) with the
/// line where they would agree, and e against the depth of the first
/// approach. One colour per scene throughout; solid lines only.
pub fn comparison_figure(all: &[SweepSeries], log: bool, layout: &Layout) -> Result<String> {
    let all: Vec<SweepSeries> = all.iter().map(|s| s.decimated(DRAWN_BUCKETS)).collect();
    // short enough that the legend fits beside the curves: the scene's name
    // (which says what differs) and its v_c, 5 significant digits in mm/s
    let named = |s: &SweepSeries| match s.v_crit {
        Some(v) => format!(
            "{}: {}",
            s.name,
            v_crit_label(v).trim_start_matches("v_c = ")
        ),
        None => s.name.clone(),
    };
    let plain = |s: &SweepSeries| s.name.clone();
    let by_speed =
        |y: fn(&SweepSeries) -> Vec<f64>| move |s: &SweepSeries| (s.velocity.clone(), y(s));
    let mut against = per_sweep(
        &all,
        |s| (s.sqrt_paper(), s.e.clone()),
        Style::Points,
        plain,
    );
    against.push(Series {
        colour: Some(7),
        ..series_of("e = sqrt(e_paper)", &[0.0, 1.0], &[0.0, 1.0], Style::Dashed)
    });
    let speed = "impact speed v_in [m/s]";
    let panels = [
        panel(
            "Dynamic COR e against impact speed (legend: v_c)",
            speed,
            "e = v_out / v_in [-]",
            {
                // the speeds past each limit in any scene, shaded
                let mut e = per_sweep(&all, by_speed(|s| s.e.clone()), Style::Line, named);
                let t = all
                    .iter()
                    .fold(Tally::default(), |t, s| t.merged(&s.limits));
                e.extend(limit_shades(&t));
                e
            },
            log,
        ),
        panel(
            "Quasi-static sqrt(e_paper) at the same first approach",
            speed,
            "sqrt(W_r*/W_d*) [-]",
            per_sweep(&all, by_speed(|s| s.sqrt_paper()), Style::Line, plain),
            log,
        ),
        panel(
            "Dynamic e against quasi-static sqrt(e_paper)",
            "sqrt(e_paper) [-]",
            "e [-]",
            against,
            false,
        ),
        panel(
            "e against the depth of the first approach",
            "-h_min = -d_min / sigma [-]",
            "e [-]",
            per_sweep(
                &all,
                |s| (s.h_min.iter().map(|h| -h).collect(), s.e.clone()),
                Style::Line,
                plain,
            ),
            true,
        ),
    ];
    render_svg(&panels, 2, layout)
}

fn panel(title: &str, x_label: &str, y_label: &str, series: Vec<Series>, log_x: bool) -> Panel {
    Panel {
        title: title.into(),
        x_label: x_label.into(),
        y_label: y_label.into(),
        series,
        log_x,
        log_y: false,
        notes: Vec::new(),
        markers: vec![],
    }
}

/// The four panels of the paper's Figs. 3-6 (W_d*, W_l*, W_r*, e_paper against h).
pub fn curves_figure(curves: &[(String, Vec<Works>)], layout: &Layout) -> Result<String> {
    type Pick = fn(&Works) -> f64;
    let panel = |title: &str, y_label: &str, pick: Pick| Panel {
        title: title.into(),
        x_label: "mean separation h = d / sigma [-]".into(),
        y_label: y_label.into(),
        series: curves
            .iter()
            .map(|(name, w)| Series {
                label: name.clone(),
                points: w.iter().map(|w| (w.h, pick(w))).collect(),
                style: Style::Line,
                colour: None,
            })
            .collect(),
        log_x: false,
        log_y: false,
        notes: Vec::new(),
        markers: vec![],
    };
    let panels = [
        panel(
            "Fig. 3: deformation work W_d*",
            "W_d* = W_d / (A_n K sigma) [-]",
            |w| w.wd,
        ),
        panel(
            "Fig. 4: loss of work W_l*",
            "W_l* = W_l / (A_n K sigma) [-]",
            |w| w.wl,
        ),
        panel(
            "Fig. 5: restoration work W_r*",
            "W_r* = W_r / (A_n K sigma) [-]",
            |w| w.wr,
        ),
        panel(
            "Fig. 6: coefficient of restitution e_paper",
            "e_paper = W_r*/W_d* [-]",
            |w| w.e,
        ),
    ];
    let mut panels = panels.to_vec();
    if curves
        .iter()
        .any(|(_, ws)| ws.iter().any(|w| w.wp.is_some()))
    {
        panels.push(panel(
            "plastic work W_p* (load to h and back)",
            "W_p* = W_p / (A_n K sigma) [-]",
            |w| w.wp.unwrap_or(f64::NAN),
        ));
    }
    render_svg(&panels, 2, layout)
}

/// The log-log work-precision diagram: error of e and of h_min against run
/// time, one line per solver.
pub fn work_precision_figure(points: &[Point], title: &str, layout: &Layout) -> Result<String> {
    let mut names: Vec<Method> = Vec::new();
    for p in points {
        if !names.contains(&p.solver) {
            names.push(p.solver);
        }
    }
    let series = |pick: fn(&Point) -> f64| -> Vec<Series> {
        names
            .iter()
            .map(|n| Series {
                label: n.to_string(),
                points: points
                    .iter()
                    .filter(|p| p.solver == *n)
                    .map(|p| (p.wall_time_s, pick(p)))
                    .collect(),
                style: Style::LinePoints,
                colour: None,
            })
            .collect()
    };
    // The points labelled with their tolerance (rtol = atol) at whole
    // decades, and every RK4 step (in t_s), so that labels do not pile up.
    let decade = |t: f64| (t.log10() - t.log10().round()).abs() < 1e-9;
    // Dop853's (the default's) first: where labels would overlap, the
    // plot keeps the first (`legible_notes`).
    let notes = |pick: fn(&Point) -> f64| -> Vec<(f64, f64, String)> {
        let mut labelled: Vec<&Point> = points
            .iter()
            .filter(|p| p.solver == Method::Rk4 || decade(p.tolerance))
            .collect();
        labelled.sort_by_key(|p| p.solver != Method::Dop853);
        labelled
            .iter()
            .map(|p| (p.wall_time_s, pick(p), format!("{:.1e}", p.tolerance)))
            .map(|(x, y, t)| (x, y, t.replace(".0e", "e")))
            .collect()
    };
    let panels = [
        Panel {
            title: format!("{title}: error of e"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|e - e_exact| [-] (labels: tolerance, or rk4 step in t_s)".into(),
            series: series(|p| p.error_e),
            log_x: true,
            log_y: true,
            notes: notes(|p| p.error_e),
            markers: vec![],
        },
        Panel {
            title: format!("{title}: error of h_min"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|h_min - h_min,exact| [sigma]".into(),
            series: series(|p| p.error_h_min),
            log_x: true,
            log_y: true,
            notes: notes(|p| p.error_h_min),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}

/// Colours of the stuck and captured points of a COR map: outside viridis
/// (dark blue to yellow) and apart from the grey of failed points.
const STUCK: (u8, u8, u8) = (178, 24, 43);
const CAPTURED: (u8, u8, u8) = (244, 165, 130);

/// The heat map of a map (`gwimpact map --plot`, `merge --plot`): the values
/// as colours (v_c in m/s, or e), labelled contour lines, a colour bar, the axes
/// in the parameters' units (lengths up to a micrometre in nm; log where the
/// axis is), the base surface's point
/// marked; grey cells are points without a value (failed, or no converged v_c).
/// A COR map colours only the rebounds by e: stuck and captured points (no
/// rebound, so no e to speak of: their rows say e = 0) are regions of their
/// own colours, named in the key with their counts, and the sticking boundary
/// (between rebound and no rebound) is drawn dashed.
pub fn map_figure(map: &crate::studies::map::MapValues, layout: &Layout) -> Result<String> {
    use super::plot::{Boundary, HeatMap, Region, render_heatmap};
    use crate::dynamics::Outcome;
    use crate::error::show;
    use crate::studies::map::{MapAxis, Quantity};
    // lengths up to a micrometre (roughness, gaps) in nm, so that their ticks
    // read 0.1, 0.2, 0.5, 1 rather than 1e-10 ... 1e-9; the rest in their units
    let shown = |a: &MapAxis| match a.param.unit() {
        "m" if a.min.abs().max(a.max.abs()) <= 1e-6 => ("nm", 1e9),
        unit => (unit, 1.0),
    };
    let label = |a: &MapAxis| match shown(a).0 {
        "" => a.param.name().to_string(),
        unit => format!("{} [{unit}]", a.param.name()),
    };
    let values = |a: &MapAxis| -> Vec<f64> {
        let scale = shown(a).1;
        a.values().iter().map(|v| v * scale).collect()
    };
    let (what, z_label, grey) = match map.quantity {
        Quantity::VCrit => (
            "sticking threshold v_c".to_string(),
            "v_c [m/s]",
            "without a converged v_c (see the termination column)",
        ),
        Quantity::E => (
            match map.velocity {
                Some(v) => format!("COR e at v_in = {} m/s", show(v)),
                None => "COR e".to_string(),
            },
            "e = v_out / v_in [-] (rebounds)",
            "failed (see the error column)",
        ),
    };
    let title = match map.about.as_str() {
        "" => format!("{}: {what}", map.surface),
        about => format!("{} ({about}): {what}", map.surface),
    };
    let missing = map.values.iter().filter(|v| !v.is_finite()).count();
    let mut notes = Vec::new();
    if missing > 0 {
        notes.push(format!(
            "grey: {missing} of {} points {grey}",
            map.values.len()
        ));
    }
    let inside = |a: &MapAxis, v: Option<f64>| v.is_none_or(|v| (a.min..=a.max).contains(&v));
    if !inside(&map.x, map.base.0) || !inside(&map.y, map.base.1) {
        notes.push(format!("the base {} lies outside the map", map.surface));
    }
    let mut z = map.values.clone();
    let (mut region_of, mut regions, mut boundary) = (Vec::new(), Vec::new(), None);
    if map.quantity == Quantity::E {
        let kinds = [(Outcome::Stuck, STUCK), (Outcome::Captured, CAPTURED)];
        region_of = map
            .outcomes
            .iter()
            .map(|o| kinds.iter().position(|(k, _)| Some(*k) == *o))
            .collect();
        for (k, (kind, colour)) in kinds.iter().enumerate() {
            // named in the key only where there are some (the colour still reserved)
            let n = region_of.iter().filter(|r| **r == Some(k)).count();
            regions.push(Region {
                label: if n > 0 {
                    format!("{kind} ({n})")
                } else {
                    String::new()
                },
                colour: *colour,
            });
        }
        for (z, r) in z.iter_mut().zip(&region_of) {
            if r.is_some() {
                *z = f64::NAN;
            }
        }
        let side: Vec<f64> = map
            .outcomes
            .iter()
            .map(|o| match o {
                Some(Outcome::Rebound) => 1.0,
                Some(_) => 0.0,
                None => f64::NAN,
            })
            .collect();
        if side.contains(&1.0) && side.contains(&0.0) {
            boundary = Some(Boundary {
                label: "sticking boundary".into(),
                side,
            });
        }
    }
    render_heatmap(
        &HeatMap {
            title,
            x_label: label(&map.x),
            y_label: label(&map.y),
            z_label: z_label.into(),
            xs: values(&map.x),
            ys: values(&map.y),
            log_x: map.x.log,
            log_y: map.y.log,
            z,
            contours: true,
            marker: (
                map.base.0.map(|v| v * shown(&map.x).1),
                map.base.1.map(|v| v * shown(&map.y).1),
                format!("{} (base)", map.surface),
            ),
            note: notes.join("; "),
            region_of,
            regions,
            boundary,
        },
        layout,
    )
}

/// Elastic against elastic-plastic asperities (the main job's comparison):
/// e against speed for every case, and the share of the impact energy that
/// the first bounce puts into plastic work for the yielding cases.
pub fn plastic_figure(
    c: &crate::studies::plastic_comparison::Comparison,
    layout: &Layout,
) -> Result<String> {
    use crate::model::Asperity;
    // Where two cases coincide (below yield, or with and without adhesion
    // for the plastic work), one is dashed and drawn over the other, so that
    // both stay visible; each case keeps its colour in both panels.
    let lines = |dashed: &dyn Fn(&crate::studies::plastic_comparison::Case) -> bool,
                 keep: &dyn Fn(&crate::studies::plastic_comparison::Case) -> bool,
                 pick: &dyn Fn(&crate::dynamics::Impact) -> f64| {
        let mut series: Vec<Series> = c
            .cases
            .iter()
            .enumerate()
            .filter(|(_, k)| keep(k))
            .map(|(index, k)| Series {
                label: k.label(),
                points: k.sweep.iter().map(|i| (i.velocity, pick(i))).collect(),
                style: if dashed(k) {
                    Style::Dashed
                } else {
                    Style::Line
                },
                colour: Some(index),
            })
            .collect();
        series.sort_by_key(|s| s.style == Style::Dashed);
        series
    };
    let elastic =
        |k: &crate::studies::plastic_comparison::Case| k.scene.spec().asperity == Asperity::Elastic;
    let mass = c.cases.first().map_or(1.0, |k| k.scene.spec().mass);
    let s = &c.surface;
    let panels = [
        Panel {
            title: format!("{}: COR against speed", s.name),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "e = v_out / v_in [-]".into(),
            series: {
                // the speeds where any case passes a limit of the model
                let mut e = lines(&elastic, &|_| true, &|i| i.e);
                let all: Vec<_> = c
                    .cases
                    .iter()
                    .flat_map(|k| k.sweep.iter().cloned())
                    .collect();
                e.extend(limit_shades(&crate::studies::main_job::tally(&all)));
                e
            },
            log_x: true,
            log_y: false,
            notes: Vec::new(),
            markers: vec![],
        },
        Panel {
            title: "plastic work at the first bounce".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "W_p / (m v_in^2 / 2) [%]".into(),
            series: lines(&|k| !k.scene.spec().adhesion, &|k| !elastic(k), &|i| {
                100.0 * i.plastic_share(mass).unwrap_or(0.0)
            }),
            log_x: true,
            log_y: false,
            notes: Vec::new(),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}

/// Elastic against viscoelastic summits (the main job's comparison): e
/// against speed for A and A = 0, with and without adhesion, beside the
/// paper's quasi-static sqrt(e_paper) (at the elastic impacts' h_min), the
/// peak of e(v) marked; and the share of the impact energy the first bounce
/// loses to the viscous term.
pub fn viscoelastic_figure(
    c: &crate::studies::viscoelastic_comparison::Comparison,
    layout: &Layout,
) -> Result<String> {
    let series = |pick: &dyn Fn(&crate::dynamics::Impact) -> Option<f64>, viscous_only: bool| {
        c.cases
            .iter()
            .enumerate()
            .filter(|(_, k)| !viscous_only || k.scene.spec().terms.viscoelastic.is_some())
            .map(|(index, k)| Series {
                label: k.label(),
                points: k
                    .sweep
                    .iter()
                    .filter_map(|i| pick(i).map(|y| (i.velocity, y)))
                    .collect(),
                style: if k.scene.spec().terms.viscoelastic.is_some() {
                    Style::Line
                } else {
                    Style::Dashed
                },
                colour: Some(index),
            })
            .collect::<Vec<_>>()
    };
    let mut cor = series(&|i| Some(i.e), false);
    // the elastic adhesive sweep's h_min gives the quasi-static curve
    cor.push(Series {
        label: "sqrt(e_paper) (quasi-static)".into(),
        points: c.cases[1]
            .sweep
            .iter()
            .filter_map(|i| i.e_paper.map(|p| (i.velocity, p.max(0.0).sqrt())))
            .collect(),
        style: Style::Points,
        colour: Some(c.cases.len()),
    });
    // where the viscoelastic adhesive case (the peak's) passes a limit
    cor.extend(limit_shades(&crate::studies::main_job::tally(
        &c.cases[0].sweep,
    )));
    let name = c.cases[0].scene.surface().name.clone();
    let mass = c.cases[0].scene.spec().mass;
    let markers = c.peak.map_or(Vec::new(), |p| {
        vec![(
            p.velocity,
            format!("peak e = {:.4} at {:.3} m/s", p.e, p.velocity),
        )]
    });
    let panels = [
        Panel {
            title: format!("{name}: COR against speed, viscoelastic summits"),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "e = v_out / v_in [-]".into(),
            series: cor,
            log_x: true,
            log_y: false,
            notes: Vec::new(),
            markers,
        },
        Panel {
            title: "viscous work at the first bounce".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "W_v / (m v_in^2 / 2) [%]".into(),
            series: series(
                &|i| {
                    i.viscous_work
                        .map(|w| 100.0 * w / (0.5 * mass * i.velocity * i.velocity))
                },
                true,
            ),
            log_x: true,
            log_y: false,
            notes: Vec::new(),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}

#[cfg(test)]
mod tests {
    use super::v_crit_label;

    #[test]
    fn v_c_is_labelled_with_5_significant_digits_in_mm_per_s() {
        assert_eq!(v_crit_label(0.0339416623), "v_c = 33.942 mm/s");
        assert_eq!(v_crit_label(8.17761019e-5), "v_c = 0.081776 mm/s");
        assert_eq!(v_crit_label(1.5), "v_c = 1500.0 mm/s");
        assert_eq!(v_crit_label(0.99999e-3), "v_c = 0.99999 mm/s");
    }
}
