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

use super::plot::{Panel, Series, Style, render_svg};
use crate::dynamics::Method;
use crate::error::Result;
use crate::model::Works;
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

/// The four CORs of one sweep against `x`: e, e_energy, e_paper and sqrt(e_paper).
fn cor_series(s: &SweepSeries, x: &[f64]) -> Vec<Series> {
    let paper: Vec<f64> = s.e_paper.iter().map(|p| p.unwrap_or(f64::NAN)).collect();
    vec![
        series("e (ODE, v_out/v_in)".into(), x, &s.e, Style::Line),
        series(
            "e_energy = sqrt(W_r/W_d)".into(),
            x,
            &s.e_energy,
            Style::Dashed,
        ),
        series(
            "sqrt(e_paper) at h_min".into(),
            x,
            &s.sqrt_paper(),
            Style::Points,
        ),
        series(
            "e_paper = W_r*/W_d* at h_min".into(),
            x,
            &paper,
            Style::Dashed,
        ),
    ]
}

/// e, e_energy, e_paper and sqrt(e_paper) against speed, one panel per sweep, thresholds marked.
pub fn sweep_figure(all: &[SweepSeries], log: bool) -> Result<String> {
    let panels: Vec<Panel> = all
        .iter()
        .map(|s| Panel {
            title: format!("{}: COR against impact speed", s.name),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "coefficient of restitution [-]".into(),
            series: cor_series(s, &s.velocity),
            log_x: log,
            log_y: false,
            markers: s
                .threshold_estimate()
                .map(|v| vec![(v, format!("v_c ~ {v:.4} m/s"))])
                .unwrap_or_default(),
        })
        .collect();
    render_svg(&panels, panels.len().min(3))
}

/// Dynamic against quasi-static COR: an overview against speed (e solid,
/// sqrt(e_paper) dashed, one colour per sweep, thresholds marked), then one panel
/// per sweep against the depth of the first approach -h_min with all four CORs.
pub fn comparison_figure(all: &[SweepSeries], log: bool, thresholds: &[f64]) -> Result<String> {
    let mut overview = Vec::new();
    for (k, s) in all.iter().enumerate() {
        overview.push(Series {
            colour: Some(k),
            ..series(format!("{} e", s.name), &s.velocity, &s.e, Style::Line)
        });
        overview.push(Series {
            colour: Some(k),
            ..series(
                format!("{} sqrt(e_paper)", s.name),
                &s.velocity,
                &s.sqrt_paper(),
                Style::Dashed,
            )
        });
    }
    let mut panels = vec![Panel {
        title: "Dynamic e (solid) and quasi-static sqrt(e_paper) (dashed)".into(),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "COR [-]".into(),
        series: overview,
        log_x: log,
        log_y: false,
        markers: thresholds.iter().map(|v| (*v, String::new())).collect(),
    }];
    for s in all {
        let depth: Vec<f64> = s.h_min.iter().map(|h| -h).collect();
        panels.push(Panel {
            title: format!("{}: against the first approach", s.name),
            x_label: "-h_min = -d_min / sigma [-]".into(),
            y_label: "COR [-]".into(),
            series: cor_series(s, &depth),
            log_x: true,
            log_y: false,
            markers: vec![],
        });
    }
    render_svg(&panels, 3)
}

/// The four panels of the paper's Figs. 3-6 (W_d*, W_l*, W_r*, e_paper against h).
pub fn curves_figure(curves: &[(String, Vec<Works>)]) -> Result<String> {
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
    render_svg(&panels, 2)
}

/// The log-log work-precision diagram: error of e and of h_min against run
/// time, one line per solver.
pub fn work_precision_figure(points: &[Point], title: &str) -> Result<String> {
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
    let panels = [
        Panel {
            title: format!("{title}: error of e"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|e - e_exact| [-]".into(),
            series: series(|p| p.error_e),
            log_x: true,
            log_y: true,
            markers: vec![],
        },
        Panel {
            title: format!("{title}: error of h_min"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|h_min - h_min,exact| [sigma]".into(),
            series: series(|p| p.error_h_min),
            log_x: true,
            log_y: true,
            markers: vec![],
        },
    ];
    render_svg(&panels, 2)
}
