//! One axis of a panel: its range, ticks and tick labels.

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::prelude::*;
use std::ops::Range;

/// Largest magnitude kept on a linear axis, so that the axis span stays finite.
const LINEAR_LIMIT: f64 = f64::MAX / 4.0;

/// Decades kept on a logarithmic axis, so that its ends stay finite and normal.
const LOG_DECADES: (f64, f64) = (-300.0, 300.0);

/// One axis of a panel, with its own ticks and tick labels.
///
/// `lo < hi` are the ends in plotted units: the value on a linear axis, its base-10
/// logarithm on a logarithmic one. (plotters' own `f64` and log axes lose their ticks on
/// spans below `f64::EPSILON` or values below `1e-16`, and label `1e-9` as `0.0`.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Axis {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) log: bool,
}

impl Axis {
    /// The axis for the given values, with a 5 % margin; unusable values are skipped.
    ///
    /// A linear axis around a single value is given a width of a fifth of the value (or
    /// 2 around zero), a logarithmic axis spans at least a decade so that it has ticks.
    /// Without values the axis spans `0..1` (or `1..10` when logarithmic).
    pub(super) fn fit(values: impl Iterator<Item = f64>, log: bool) -> Self {
        let bounds = values.filter(|&v| usable_value(v, log)).fold(
            None,
            |b: Option<(f64, f64)>, v| match b {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            },
        );
        if log {
            let (lo, hi) = bounds.unwrap_or((1.0, 10.0));
            let decade = |v: f64| v.log10().clamp(LOG_DECADES.0, LOG_DECADES.1);
            let (lo, hi) = (decade(lo), decade(hi));
            let pad = (0.05 * (hi - lo)).max((1.0 - (hi - lo)) / 2.0);
            Self {
                lo: lo - pad,
                hi: hi + pad,
                log,
            }
        } else {
            let (lo, hi) = bounds.unwrap_or((0.0, 1.0));
            let (lo, hi) = (lo.max(-LINEAR_LIMIT), hi.min(LINEAR_LIMIT));
            let scale = lo.abs().max(hi.abs());
            let pad = if hi - lo > 1e-12 * scale {
                0.05 * (hi - lo)
            } else if scale > 0.0 {
                0.1 * scale
            } else {
                1.0
            };
            // A pad of subnormal data could round to zero.
            let pad = pad.max(f64::MIN_POSITIVE);
            Self {
                lo: lo - pad,
                hi: hi + pad,
                log,
            }
        }
    }

    /// A value in plotted units.
    pub(super) fn plotted(&self, v: f64) -> f64 {
        if self.log { v.log10() } else { v }
    }

    /// A plotted unit as a value.
    pub(super) fn value(&self, u: f64) -> f64 {
        if self.log { 10f64.powf(u) } else { u }
    }

    /// At most `n` ticks at multiples of a round step (1, 2 or 5 times a power of ten),
    /// or, with `minor`, at the subdivisions of the round step for `n` ticks.
    pub(super) fn linear_ticks(&self, n: usize, minor: bool) -> Vec<f64> {
        let raw = (self.hi - self.lo) / (n.max(2) - 1) as f64;
        let magnitude = 10f64.powf(raw.log10().floor());
        let (mantissa, parts) = [(1.0, 5.0), (2.0, 4.0), (5.0, 5.0)]
            .into_iter()
            .find(|&(m, _)| m * magnitude >= raw)
            .unwrap_or((10.0, 5.0));
        let step = mantissa * magnitude / if minor { parts } else { 1.0 };
        let first = (self.lo / step).ceil();
        let limit = if minor { n as f64 * parts } else { n as f64 };
        // A NaN count (from degenerate spans) saturates to no ticks.
        let count = ((self.hi / step).floor() - first + 1.0).clamp(0.0, limit) as usize;
        (0..count).map(|k| (first + k as f64) * step).collect()
    }

    /// At most `n` ticks at the first of the `mantissas` times the powers of ten that
    /// gives no more than `n` ticks, or at every so many powers of ten when none does.
    pub(super) fn log_ticks(&self, n: usize, mantissas: &[&[f64]]) -> Vec<f64> {
        let (lo, hi) = (self.lo, self.hi);
        let within = |v: &f64| (lo - 1e-9..=hi + 1e-9).contains(&v.log10());
        for set in mantissas {
            let ticks: Vec<f64> = (lo.floor() as i32..=hi.ceil() as i32)
                .flat_map(|e| set.iter().map(move |m| m * 10f64.powi(e)))
                .filter(within)
                .collect();
            if ticks.len() <= n {
                return ticks;
            }
        }
        let (first, last) = (lo.ceil(), hi.floor());
        let stride = ((last - first + 1.0) / n.max(1) as f64).ceil();
        let count = ((last - first) / stride + 1.0).clamp(0.0, n as f64) as usize;
        (0..count)
            .map(|k| 10f64.powf(first + k as f64 * stride))
            .collect()
    }
}

/// Mantissas of the labelled ticks of a logarithmic axis, densest first. A decade holds
/// one tick of each, so the axis, at least a decade wide, has at least three.
pub(super) const LOG_MAJOR: [&[f64]; 2] = [&[1.0, 2.0, 5.0], &[1.0]];

/// Mantissas of the grid lines of a logarithmic axis, densest first.
pub(super) const LOG_MINOR: [&[f64]; 2] = [&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0], &[1.0]];

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let t = (self.plotted(*v) - self.lo) / (self.hi - self.lo);
        (f64::from(limit.0) + t * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let minor = hint.weight().allow_light_points();
        match (self.log, minor) {
            (false, _) => self.linear_ticks(hint.bold_points(), minor),
            (true, false) => self.log_ticks(hint.max_num_points(), &LOG_MAJOR),
            (true, true) => self.log_ticks(hint.max_num_points(), &LOG_MINOR),
        }
    }

    fn range(&self) -> Range<f64> {
        self.value(self.lo)..self.value(self.hi)
    }
}

impl ValueFormatter<f64> for Axis {
    fn format(v: &f64) -> String {
        tick_label(*v)
    }

    /// One format per axis, so an axis never mixes 0.002 with 5×10⁻⁴: plain
    /// decimals where [`Axis::decimal_labels`] allows, else exponent form.
    fn format_ext(&self, v: &f64) -> String {
        if self.decimal_labels() {
            decimal_label(*v)
        } else {
            exponent_label(*v)
        }
    }
}

/// Largest magnitude labelled in decimals: at most 5 digits before the point.
const DECIMAL_MAX: f64 = 1e5;
/// Smallest tick labelled in decimals: at most 4 decimals (0.0001, 0.0005).
const DECIMAL_MIN: f64 = 1e-4;

impl Axis {
    /// Whether the axis's magnitudes are moderate enough for plain decimals
    /// (0.0015, 0.01, 250, 12000; not 10⁻¹⁰ or 2.5×10⁶):
    /// ```text
    /// log     both ends in [1e-4, 1e5): every tick, 1, 2, 3 or 5 times a power of
    ///         ten, is at least 1e-4 (4 decimals at most)
    /// linear  the larger end in [1e-3, 1e5): the ticks are multiples of a round
    ///         step of at least a ninth of the span (10 ticks at most), so
    ///         0.0001 or more unless the span is narrow, where 6 significant
    ///         digits show in either form
    /// ```
    pub(super) fn decimal_labels(&self) -> bool {
        let (a, b) = (self.value(self.lo).abs(), self.value(self.hi).abs());
        let largest = a.max(b);
        let small_end_ok = if self.log {
            a.min(b) >= DECIMAL_MIN
        } else {
            largest >= 10.0 * DECIMAL_MIN
        };
        largest < DECIMAL_MAX && small_end_ok
    }
}

/// Formats a tick value with up to 6 significant digits, in exponent form
/// ([`exponent_label`]) outside `[1e-3, 1e5)`.
pub(super) fn tick_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let exp = v.abs().log10().floor() as i32;
    if (-3..5).contains(&exp) {
        decimal_label(v)
    } else {
        exponent_label(v)
    }
}

/// `v` in decimals, 6 significant digits.
fn decimal_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let exp = v.abs().log10().floor() as i32;
    let decimals = (5 - exp).max(0) as usize;
    trim_fraction(&format!("{v:.decimals$}")).into()
}

/// `v` in exponent form, 6 significant digits, the power of ten set with
/// superscript digits: "5×10⁻⁴", "1.25×10⁶", and "10⁻⁴" for a mantissa of 1
/// (the typeset form; the text stays plain SVG text, the digits are U+2070-2079,
/// ¹²³ and the superscript minus U+207B, all in DejaVu Sans).
fn exponent_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = format!("{v:.5e}");
    let Some((mantissa, exp)) = s.split_once('e') else {
        return s;
    };
    let power = format!("10{}", superscript(exp));
    match trim_fraction(mantissa) {
        "1" => power,
        "-1" => format!("-{power}"),
        m => format!("{m}×{power}"),
    }
}

/// An integer's text ("-12") in superscript characters ("⁻¹²").
fn superscript(digits: &str) -> String {
    digits
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

/// Removes trailing zeros after a decimal point, and the point if nothing follows it.
fn trim_fraction(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// True if the value can be placed on an axis of the given scale.
pub(super) fn usable_value(v: f64, log: bool) -> bool {
    v.is_finite() && (!log || v > 0.0)
}
