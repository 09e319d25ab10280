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
//!
//! One file per figure: `sweep` (COR against speed, rows or overlaid),
//! `comparison` (dynamic against quasi-static COR), `curves` (Figs. 3-6),
//! `work_precision`, `map` (heat maps), `plastic` and `viscoelastic` (the
//! main job's comparisons of laws), `meniscus` (with and without it); this
//! file holds what they share.

mod comparison;
mod curves;
mod map;
mod meniscus;
mod plastic;
mod ramp;
mod sweep;
mod touchdown;
mod viscoelastic;
mod work_precision;

pub use comparison::comparison_figure;
pub use curves::curves_figure;
pub use map::map_figure;
pub use meniscus::meniscus_figure;
pub use plastic::plastic_figure;
pub use ramp::{RampPanel, ramp_figure};
pub(crate) use sweep::bearing_panels;
pub use sweep::{SweepLayout, sweep_figure, sweep_overlay, sweep_rows};
pub use touchdown::{TouchdownPanel, touchdown_figure};
pub use viscoelastic::viscoelastic_figure;
pub use work_precision::work_precision_figure;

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

/// A legend label short enough to fit beside the curves: the scene's name
/// (which says what differs) and its v_c, 5 significant digits in mm/s.
fn name_and_v_crit(s: &SweepSeries) -> String {
    match s.v_crit {
        Some(v) => format!(
            "{}: {}",
            s.name,
            v_crit_label(v).trim_start_matches("v_c = ")
        ),
        None => s.name.clone(),
    }
}

/// A sweep's title: its name and what differs from the default scene.
fn title(s: &SweepSeries, what: &str) -> String {
    match s.about.as_str() {
        "" => format!("{}: {what}", s.name),
        about => format!("{} ({about}): {what}", s.name),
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

fn series_of(label: &str, x: &[f64], y: &[f64], style: Style) -> Series {
    series(label.to_string(), x, y, style)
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

fn panel(title: &str, x_label: &str, y_label: &str, series: Vec<Series>, log_x: bool) -> Panel {
    Panel {
        title: title.into(),
        x_label: x_label.into(),
        y_label: y_label.into(),
        series,
        log_x,
        log_y: false,
        y_includes: Vec::new(),
        notes: Vec::new(),
        markers: vec![],
    }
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
