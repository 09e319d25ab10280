//! The figure of a fit: the measurements (with error bars) against the
//! fitted and the starting e(v), v_c marked; the normalized residuals; for a
//! single parameter the profile of chi^2 along it.

use super::figures::v_crit_label;
use super::plot::{Panel, Series, Style, render_svg};
use crate::error::{Result, show};
use crate::studies::fit::{FitResult, FitSpec};

/// A log speed axis once the speeds span more than a factor 10.
fn log_speeds(r: &FitResult) -> bool {
    let (lo, hi) = r
        .residuals
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), m| {
            (a.min(m.velocity), b.max(m.velocity))
        });
    hi > 10.0 * lo
}

fn series(label: &str, points: Vec<(f64, f64)>, style: Style, colour: usize) -> Series {
    Series {
        label: label.into(),
        points,
        style,
        colour: Some(colour),
    }
}

/// The data against the fitted and starting curves.
fn data_panel(spec: &FitSpec, r: &FitResult, curve: &[(f64, f64, f64)]) -> Panel {
    let mut all = vec![
        series(
            "start (base values)",
            curve.iter().map(|c| (c.0, c.2)).collect(),
            Style::Dashed,
            7,
        ),
        series(
            "fitted e(v)",
            curve.iter().map(|c| (c.0, c.1)).collect(),
            Style::Line,
            0,
        ),
    ];
    // error bars: one unlabelled vertical segment per measurement
    for m in r.residuals.iter() {
        if let Some(s) = m.e_err {
            all.push(series(
                "",
                vec![(m.velocity, m.e - s), (m.velocity, m.e + s)],
                Style::Line,
                3,
            ));
        }
    }
    let label = if spec.data.weighted() {
        "measured (+- e_err)"
    } else {
        "measured"
    };
    all.push(series(
        label,
        r.residuals.iter().map(|m| (m.velocity, m.e)).collect(),
        Style::Points,
        3,
    ));
    let names: Vec<String> = spec
        .params
        .iter()
        .zip(&r.estimate)
        .map(|(p, v)| format!("{} = {}", p.param.name(), show(round(*v))))
        .collect();
    Panel {
        title: format!("{}: fit of {}", spec.surface.name, names.join(", ")),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "COR e = v_out/v_in [-]".into(),
        series: all,
        log_x: log_speeds(r),
        log_y: false,
        markers: match &r.v_crit {
            Ok(t) if t.v_crit.is_finite() => vec![(t.v_crit, v_crit_label(t.v_crit))],
            _ => Vec::new(),
        },
        notes: Vec::new(),
    }
}

/// `v` to 4 significant digits (figure titles).
fn round(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = 10f64.powi(3 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}

/// The normalized residuals against speed.
fn residual_panel(spec: &FitSpec, r: &FitResult) -> Panel {
    let y_label = if spec.data.weighted() {
        "(e_fit - e) / e_err [-]"
    } else {
        "e_fit - e [-]"
    };
    let (lo, hi) = r
        .residuals
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), m| {
            (a.min(m.velocity), b.max(m.velocity))
        });
    Panel {
        title: format!("residuals: chi^2/dof = {:.3}", r.chi2_per_dof),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: y_label.into(),
        series: vec![
            series("", vec![(lo, 0.0), (hi, 0.0)], Style::Dashed, 7),
            series(
                "",
                r.residuals
                    .iter()
                    .map(|m| (m.velocity, m.normalized()))
                    .collect(),
                Style::Points,
                3,
            ),
        ],
        log_x: log_speeds(r),
        log_y: false,
        markers: Vec::new(),
        notes: Vec::new(),
    }
}

/// chi^2 along the single fitted parameter, the estimate marked.
fn profile_panel(spec: &FitSpec, r: &FitResult, profile: &[(f64, f64)]) -> Panel {
    let p = &spec.params[0];
    let unit = match p.param.unit() {
        "" => String::new(),
        u => format!(" [{u}]"),
    };
    Panel {
        title: format!("profile of chi^2 along {}", p.param.name()),
        x_label: format!("{}{unit}", p.param.name()),
        y_label: "chi^2 [-]".into(),
        series: vec![series("chi^2", profile.to_vec(), Style::LinePoints, 0)],
        log_x: p.log,
        log_y: profile.iter().all(|c| c.1 > 0.0),
        markers: vec![(r.estimate[0], "estimate".into())],
        notes: Vec::new(),
    }
}

/// The fit's figure: data against the curves ([`crate::studies::fit::curves`]),
/// residuals, and the chi^2 profile of a single parameter
/// ([`crate::studies::fit::profile`]; empty: no panel).
pub fn fit_figure(
    spec: &FitSpec,
    r: &FitResult,
    curve: &[(f64, f64, f64)],
    profile: &[(f64, f64)],
) -> Result<String> {
    let mut panels = vec![data_panel(spec, r, curve), residual_panel(spec, r)];
    if !profile.is_empty() {
        panels.push(profile_panel(spec, r, profile));
    }
    render_svg(&panels, 2)
}
