//! The figure of a fit: the measurements (with error bars) against the
//! fitted and the starting e(v), v_c marked; the normalized residuals; for a
//! single parameter the profile of chi^2 along it.

use super::figures::v_crit_label;
use super::plot::{Layout, Panel, Series, Style, render_svg};
use crate::error::{Result, show};
use crate::studies::fit::{FitResult, FitSpec};

/// A log speed axis once the speeds span more than a factor 10.
fn log_speeds(r: &FitResult) -> bool {
    let (lo, hi) = speed_range(r);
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
fn data_panel(spec: &FitSpec, r: &FitResult, curve: &[(f64, f64, f64)], layout: &Layout) -> Panel {
    // in one column (a printed single width) short labels: the long ones
    // made a legend over two thirds of the plot, over the data
    let narrow = layout.grid(2).0 == 1;
    let (start, fitted) = match narrow {
        false => (
            "start (base values)",
            format!("fitted e(v), {}", spec.surface.name),
        ),
        true => ("start", format!("fit, {}", spec.surface.name)),
    };
    let mut all = vec![
        series(
            start,
            curve.iter().map(|c| (c.0, c.2)).collect(),
            Style::Dashed,
            7,
        ),
        series(
            &fitted,
            curve.iter().map(|c| (c.0, c.1)).collect(),
            Style::Line,
            0,
        ),
    ];
    let label = match (spec.data.weighted(), narrow) {
        (true, false) => "measured (± e_err)",
        (true, true) => "measured ± e_err",
        (false, _) => "measured",
    };
    all.push(series(
        label,
        r.residuals.iter().map(|m| (m.velocity, m.e)).collect(),
        Style::Points,
        3,
    ));
    let bars = r
        .residuals
        .iter()
        .filter_map(|m| m.e_err.map(|s| (m.velocity, m.e, s)));
    let span = curve
        .iter()
        .fold(speed_range(r), |(a, b), c| (a.min(c.0), b.max(c.0)));
    all.extend(error_bars(bars, span, r, layout));
    let names: Vec<String> = spec
        .params
        .iter()
        .zip(&r.estimate)
        .zip(&r.errors.std_error)
        .map(|((p, v), se)| {
            format!(
                "{} = {}",
                p.param.name(),
                with_error(*v, *se, p.param.unit())
            )
        })
        .collect();
    Panel {
        title: format!("fitted {}", names.join(", ")),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "COR e = v_out/v_in [-]".into(),
        series: all,
        log_x: log_speeds(r),
        log_y: false,
        y_includes: Vec::new(),
        markers: match &r.v_crit {
            Ok(t) if t.v_crit.is_finite() => vec![(t.v_crit, v_crit_label(t.v_crit))],
            _ => Vec::new(),
        },
        notes: Vec::new(),
    }
}

/// The palette index of the error bars (grey, over the points' red).
const BAR_COLOUR: usize = 7;

/// Half the width of an error bar's caps [px]: a cap 12 px wide stands out
/// of a point (6 px across).
const CAP_HALF_PX: f64 = 6.0;

/// The label areas and margins left and right of a panel's plot [px] (as
/// the plot module lays a panel out).
const PLOT_SIDES_PX: f64 = 99.0;

/// Error bars (x, y - err to y + err) with a cap at each end, as one
/// unlabelled series (NaN between bars), drawn after the points so that each
/// lies over its point. A bar shorter than a point (e_err = 0.002 on an axis
/// of e from 0 to 1 is about 1 px) still shows: its caps cross the point.
/// The caps are [`CAP_HALF_PX`] wide each side at the panel's plot width in
/// `layout`, whose x axis spans the speeds `lo` to `hi` (on a log axis of
/// speed as a factor).
fn error_bars(
    bars: impl Iterator<Item = (f64, f64, f64)>,
    (lo, hi): (f64, f64),
    r: &FitResult,
    layout: &Layout,
) -> Option<Series> {
    let plot_px = f64::from(layout.grid(2).1.0) - PLOT_SIDES_PX;
    let share = CAP_HALF_PX / plot_px;
    let log = log_speeds(r);
    let cap = |x: f64| match log {
        true => {
            let k = (hi / lo).powf(share);
            (x / k, x * k)
        }
        false => (x - share * (hi - lo), x + share * (hi - lo)),
    };
    let mut points = Vec::new();
    for (x, y, err) in bars {
        let (left, right) = cap(x);
        let (low, high) = (y - err, y + err);
        points.extend([
            (left, low),
            (right, low),
            (f64::NAN, f64::NAN),
            (left, high),
            (right, high),
            (f64::NAN, f64::NAN),
            (x, low),
            (x, high),
            (f64::NAN, f64::NAN),
        ]);
    }
    (!points.is_empty()).then(|| series("", points, Style::Line, BAR_COLOUR))
}

/// The least and the largest measured speed [m/s].
fn speed_range(r: &FitResult) -> (f64, f64) {
    r.residuals
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), m| {
            (a.min(m.velocity), b.max(m.velocity))
        })
}

/// A fitted value with its standard error and unit in the concise form
/// (value(error in its last digits), as CODATA writes constants), the error
/// to 2 significant digits and the value to the same decimal: "0.1200(11)
/// J/m^2" for 0.1200 ± 0.0011, "2.461(12)e-10 m" outside 1e-3..1e5; the value
/// alone to 4 digits when the error is not finite (not identifiable). Short,
/// so that two or three fitted values fit a panel's title in print.
fn with_error(v: f64, se: f64, unit: &str) -> String {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    if !(se.is_finite() && se > 0.0 && v.is_finite()) {
        return format!("{}{unit}", show(round(v)));
    }
    let power = if v == 0.0 {
        0
    } else {
        v.abs().log10().floor() as i32
    };
    let shift = if (-3..5).contains(&power) { 0 } else { power };
    let (v, se) = (v / 10f64.powi(shift), se / 10f64.powi(shift));
    let decimals = (1 - se.log10().floor() as i32).max(0);
    let last = (se * 10f64.powi(decimals)).round();
    let places = decimals as usize;
    let body = format!("{v:.places$}({last})");
    match shift {
        0 => format!("{body}{unit}"),
        _ => format!("{body}e{shift}{unit}"),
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
fn residual_panel(spec: &FitSpec, r: &FitResult, layout: &Layout) -> Panel {
    let y_label = if spec.data.weighted() {
        "(e_fit - e) / e_err [-]"
    } else {
        "e_fit - e [-]"
    };
    let (lo, hi) = speed_range(r);
    // a normalized residual's error is 1 (its e_err over e_err)
    let bars = r
        .residuals
        .iter()
        .filter(|m| m.e_err.is_some())
        .map(|m| (m.velocity, m.normalized(), 1.0));
    let bars = error_bars(bars, (lo, hi), r, layout);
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
        ]
        .into_iter()
        .chain(bars)
        .collect(),
        log_x: log_speeds(r),
        log_y: false,
        y_includes: Vec::new(),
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
        y_includes: Vec::new(),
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
    layout: &Layout,
) -> Result<String> {
    let mut panels = vec![
        data_panel(spec, r, curve, layout),
        residual_panel(spec, r, layout),
    ];
    if !profile.is_empty() {
        panels.push(profile_panel(spec, r, profile));
    }
    render_svg(&panels, 2, layout)
}

#[cfg(test)]
mod tests {
    use super::with_error;

    #[test]
    fn a_fitted_value_is_written_to_the_digits_of_its_error() {
        assert_eq!(with_error(0.12003, 0.00112, "J/m^2"), "0.1200(11) J/m^2");
        assert_eq!(with_error(2.4613e-10, 1.2e-12, "m"), "2.461(12)e-10 m");
        assert_eq!(with_error(350.0, 12.0, "s"), "350(12) s");
        assert_eq!(with_error(0.07019, 0.00045, "N/m"), "0.07019(45) N/m");
        assert_eq!(with_error(0.5, f64::NAN, ""), "0.5");
    }
}
