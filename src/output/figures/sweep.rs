//! The sweep figure: COR against speed, a row per sweep or every sweep overlaid.

use super::*;
use crate::studies::Regime;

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
        y_includes: Vec::new(),
        notes: Vec::new(),
        markers: s
            .v_crit
            .map(|v| vec![(v, v_crit_label(v))])
            .unwrap_or_default(),
    }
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
        y_includes: Vec::new(),
        notes: Vec::new(),
        markers: s
            .v_crit
            .map(|v| vec![(v, String::new())])
            .unwrap_or_default(),
    }
}

/// A bearing sweep's panels: the first contact's e_1 over the outcome bands
/// (shaded spans of each class along v_in, keyed with their counts of the
/// `whole` sweep's runs), and the contacts per run with the limits of the
/// model shaded (the scene's differences in its title: two long titles do
/// not fit side by side). `s` is `whole` decimated for drawing.
pub(crate) fn bearing_panels(s: &SweepSeries, whole: &SweepSeries, log: bool) -> [Panel; 2] {
    let mut bands = Vec::new();
    for regime in Regime::ALL {
        let count = whole.regime.iter().filter(|&&r| r == Some(regime)).count();
        if count == 0 {
            continue;
        }
        let (x, y): (Vec<f64>, Vec<f64>) = s
            .regime_spans(regime, log)
            .into_iter()
            .flat_map(|(a, b)| [(a, f64::NAN), (b, f64::NAN)])
            .unzip();
        bands.push(Series {
            colour: Some(regime.colour()),
            ..series(
                format!("{regime} ({count} of {})", whole.velocity.len()),
                &x,
                &y,
                Style::Shade,
            )
        });
    }
    let mut e_1 = vec![series_of(
        "e_1 (first contact, at the zone's edge)",
        &s.velocity,
        &s.e_1,
        Style::LinePoints,
    )];
    e_1.extend(bands);
    let mut contacts = vec![series_of(
        "contacts before the end",
        &s.velocity,
        &s.contacts,
        Style::LinePoints,
    )];
    contacts.extend(limit_shades(&s.limits));
    [
        Panel {
            title: format!("{}: outcome and e_1 against speed", s.name),
            y_label: "e_1 = v_out/v_in at the zone's edge [-]".into(),
            ..panel("", "impact speed v_in [m/s]", "", e_1, log)
        },
        Panel {
            title: match s.about.as_str() {
                "" => "contacts against speed".into(),
                about => format!("{about}: contacts"),
            },
            ..panel("", "impact speed v_in [m/s]", "contacts [-]", contacts, log)
        },
    ]
}

/// How the sweeps of a sweep figure are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepLayout {
    /// a row per sweep: its CORs, and its energy ratios beside them
    Rows,
    /// every sweep in one panel of e, one of sqrt(e_paper)
    Overlay,
}

/// The sweep figure in `arrangement`: [`sweep_rows`] or [`sweep_overlay`]
/// (bearing sweeps are drawn in rows: each one's outcome bands need panels
/// of their own).
pub fn sweep_figure(
    all: &[SweepSeries],
    log: bool,
    arrangement: SweepLayout,
    layout: &Layout,
) -> Result<String> {
    let bearing = all.iter().any(SweepSeries::is_bearing);
    match arrangement {
        SweepLayout::Rows => sweep_rows(all, log, layout),
        SweepLayout::Overlay if bearing => sweep_rows(all, log, layout),
        SweepLayout::Overlay => sweep_overlay(all, log, layout),
    }
}

/// Every sweep in one panel: e against speed, one keyed style per sweep
/// (line pattern and mark, apart in greyscale; v_c in the legend, 5
/// significant digits in mm/s; shaded where the sweeps pass a limit of the
/// model, with the counts over all of them); beside it the quasi-static
/// sqrt(e_paper) of each GW sweep in the same styles, its legend saying what
/// differs in each scene. e_energy, equal to e on every rebound, is left to
/// the rows layout.
pub fn sweep_overlay(all: &[SweepSeries], log: bool, layout: &Layout) -> Result<String> {
    let all: Vec<SweepSeries> = all.iter().map(|s| s.decimated(DRAWN_BUCKETS)).collect();
    let keyed = |k: usize, label: String, x: &[f64], y: &[f64]| Series {
        colour: Some(k),
        ..series(label, x, y, Style::Keyed(k))
    };
    // the e panel's legend short (name and v_c), so that it finds a corner
    // off the curves' rise; the sqrt(e_paper) panel's says what differs
    let about = |s: &SweepSeries| match s.about.as_str() {
        "" => s.name.clone(),
        about => format!("{} ({about})", s.name),
    };
    let e = all
        .iter()
        .enumerate()
        .map(|(k, s)| keyed(k, name_and_v_crit(s), &s.velocity, &s.e))
        .collect();
    let paper: Vec<Series> = all
        .iter()
        .enumerate()
        .filter(|(_, s)| s.e_paper.iter().any(Option::is_some))
        .map(|(k, s)| keyed(k, about(s), &s.velocity, &s.sqrt_paper()))
        .collect();
    let mut e: Vec<Series> = e;
    let limits = all
        .iter()
        .fold(Tally::default(), |t, s| t.merged(&s.limits));
    e.extend(limit_shades(&limits));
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
/// the energy ratios e_paper and e^2 in a panel of their own; a bearing
/// sweep's outcome bands with e_1, and its contacts.
pub fn sweep_rows(all: &[SweepSeries], log: bool, layout: &Layout) -> Result<String> {
    let mut panels = Vec::new();
    for whole in all {
        let s = whole.decimated(DRAWN_BUCKETS);
        if s.is_bearing() {
            panels.extend(bearing_panels(&s, whole, log));
            continue;
        }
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
