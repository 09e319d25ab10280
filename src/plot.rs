//! SVG line charts of simulation results.
//!
//! [`render_svg`] draws a grid of [`Panel`]s into one SVG document. Each panel is a
//! 2-D chart of `f64` series (lines, dashed lines, points, or lines with points) with a
//! title, axis labels, a legend of the series labels, optional logarithmic axes and
//! optional vertical marker lines (e.g. a sticking threshold) labelled at their top.
//!
//! All text is written as SVG `<text>` elements and left to the viewer to render: plotters
//! is built without its `ttf` feature, so its layout uses a fixed width-per-character
//! estimate and never opens a font file. Charts thus render on machines with no fonts.
//!
//! Axis ranges follow the data with a 5 % margin: points with a non-finite coordinate, or
//! a non-positive one on a logarithmic axis, are left out (and break a line in two); a
//! range of one value is given some width, and a logarithmic axis spans at least a decade.
//! A panel without any usable point is drawn as an empty frame with its title.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::error::{Error, Result};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A solid line through the points.
    Line,
    /// A dashed line through the points.
    Dashed,
    /// A dot at each point.
    Points,
    /// A solid line with a dot at each point.
    LinePoints,
}

/// One data series of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; an empty label leaves the series out of the legend.
    pub label: String,
    /// The `(x, y)` points, drawn in this order.
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    /// Palette index; `None` takes the series' own index in its panel.
    pub colour: Option<usize>,
}

/// One chart of the grid.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub log_x: bool,
    pub log_y: bool,
    /// vertical marker lines at x with a short label (e.g. a sticking threshold)
    pub markers: Vec<(f64, String)>,
}

/// Size of one panel in pixels.
const PANEL_SIZE: (u32, u32) = (560, 420);

/// Series colours, picked by series index (the "Tableau 10" palette).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Largest magnitude kept on a linear axis, so that the axis span stays finite.
const LINEAR_LIMIT: f64 = f64::MAX / 4.0;

/// Decades kept on a logarithmic axis, so that its ends stay finite and normal.
const LOG_DECADES: (f64, f64) = (-300.0, 300.0);

/// Most tick labels on the x and y axes.
const TICKS: (usize, usize) = (7, 10);

/// Dash and gap lengths of dashed lines, in pixels.
const DASH: (u32, u32) = (8, 5);

/// Radius of a point, in pixels.
const POINT_RADIUS: u32 = 3;

/// Length of a legend line, in pixels.
const LEGEND_LINE: i32 = 24;

/// Renders the panels in a grid with `columns` columns into an SVG document string.
///
/// Each panel is 560 x 420 px; the grid has as many rows as needed, and with fewer panels
/// than `columns` it is only as wide as the panels. No panels give a blank panel-sized
/// document.
///
/// Fails with [`Error::InvalidParameter`] for zero columns or a grid too large for `u32`
/// pixel sizes, and with [`Error::Io`] (path `<svg>`) if plotters fails to draw.
pub fn render_svg(panels: &[Panel], columns: usize) -> Result<String> {
    if columns == 0 {
        return Err(Error::invalid("columns", columns, "must be at least 1"));
    }
    let columns = columns.min(panels.len()).max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let pixels = |count: usize, each: u32| u32::try_from(count).ok()?.checked_mul(each);
    let size = pixels(columns, PANEL_SIZE.0)
        .zip(pixels(rows, PANEL_SIZE.1))
        .ok_or_else(|| Error::invalid("panels", panels.len(), "too many for one SVG"))?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(svg_error)?;
        for (area, panel) in root.split_evenly((rows, columns)).iter().zip(panels) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(svg_error)?;
    }
    Ok(svg)
}

/// Maps a plotters error to the library's error.
fn svg_error(e: impl std::fmt::Display) -> Error {
    Error::Io {
        path: "<svg>".into(),
        message: e.to_string(),
    }
}

/// Draws the frame, axes, series, markers and legend of one panel.
fn draw_panel(area: &DrawingArea<SVGBackend<'_>, Shift>, panel: &Panel) -> Result<()> {
    let points: Vec<(f64, f64)> = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|&p| usable(p, panel.log_x, panel.log_y))
        .collect();
    let marker_xs = panel.markers.iter().map(|m| m.0);
    let x = Axis::fit(points.iter().map(|p| p.0).chain(marker_xs), panel.log_x);
    let y = Axis::fit(points.iter().map(|p| p.1), panel.log_y);
    let legend_corner = emptiest_corner(&points, &x, &y);

    let mut builder = ChartBuilder::on(area);
    builder
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75);
    if !panel.title.is_empty() {
        builder.caption(&panel.title, ("sans-serif", 20));
    }
    let mut chart = builder.build_cartesian_2d(x, y).map_err(svg_error)?;

    let mut mesh = chart.configure_mesh();
    mesh.x_labels(TICKS.0)
        .y_labels(TICKS.1)
        .light_line_style(RGBColor(235, 235, 235))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15));
    if !panel.x_label.is_empty() {
        mesh.x_desc(&panel.x_label);
    }
    if !panel.y_label.is_empty() {
        mesh.y_desc(&panel.y_label);
    }
    mesh.draw().map_err(svg_error)?;

    for (index, series) in panel.series.iter().enumerate() {
        draw_series(&mut chart, index, series)?;
    }
    draw_markers(&mut chart, panel)?;

    if panel.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(legend_corner)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.5))
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(svg_error)?;
    }
    Ok(())
}

/// The corner of the plot with the fewest data points (the upper right on a tie),
/// where the legend hides the least: each corner region is 45 % of either axis.
fn emptiest_corner(points: &[(f64, f64)], x: &Axis, y: &Axis) -> SeriesLabelPosition {
    let frac = |a: &Axis, v: f64| (a.plotted(v) - a.lo) / (a.hi - a.lo);
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let count = |right: bool, upper: bool| {
        points
            .iter()
            .filter(|&&(px, py)| {
                let (fx, fy) = (frac(x, px), frac(y, py));
                (if right { fx > 0.55 } else { fx < 0.45 })
                    && (if upper { fy > 0.55 } else { fy < 0.45 })
            })
            .count()
    };
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for (pos, right, upper) in corners {
        let n = count(right, upper);
        if n < best.1 {
            best = (pos, n);
        }
    }
    best.0
}

/// A chart of one panel, on its two axes.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;

/// Draws one series in its style and the colour of its index (or its own), and registers its legend
/// entry.
fn draw_series<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, index: usize, series: &Series) -> Result<()> {
    let colour = PALETTE[series.colour.unwrap_or(index) % PALETTE.len()];
    let line = colour.stroke_width(2);
    let dot = colour.filled();
    let axes = chart.as_coord_spec();
    let (log_x, log_y) = (axes.x_spec().log, axes.y_spec().log);
    let points = series
        .points
        .iter()
        .copied()
        .filter(|&p| usable(p, log_x, log_y));
    let runs = runs(&series.points, log_x, log_y);

    let entry = match series.style {
        Style::Line | Style::LinePoints => {
            chart.draw_series(runs.into_iter().map(|run| PathElement::new(run, line)))
        }
        Style::Dashed => chart.draw_series(
            runs.into_iter()
                .map(|run| DashedPathElement::new(run, DASH.0, DASH.1, line)),
        ),
        Style::Points => {
            chart.draw_series(points.clone().map(|p| Circle::new(p, POINT_RADIUS, dot)))
        }
    }
    .map_err(svg_error)?;

    if !series.label.is_empty() {
        entry.label(&series.label);
        let end = |(x, y): (i32, i32)| (x + LEGEND_LINE, y);
        match series.style {
            Style::Line => {
                entry.legend(move |p| PathElement::new(vec![p, end(p)], line));
            }
            Style::Dashed => {
                entry
                    .legend(move |p| DashedPathElement::new(vec![p, end(p)], DASH.0, DASH.1, line));
            }
            Style::Points => {
                entry
                    .legend(move |(x, y)| Circle::new((x + LEGEND_LINE / 2, y), POINT_RADIUS, dot));
            }
            Style::LinePoints => {
                entry.legend(move |p| {
                    EmptyElement::at(p)
                        + PathElement::new(vec![(0, 0), (LEGEND_LINE, 0)], line)
                        + Circle::new((LEGEND_LINE / 2, 0), POINT_RADIUS, dot)
                });
            }
        }
    }

    if series.style == Style::LinePoints {
        chart
            .draw_series(points.map(|p| Circle::new(p, POINT_RADIUS, dot)))
            .map_err(svg_error)?;
    }
    Ok(())
}

/// Draws each usable marker as a vertical dashed line over the full height, labelled at
/// its top.
fn draw_markers<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, panel: &Panel) -> Result<()> {
    let Range { start, end } = chart.y_range();
    let style = BLACK.mix(0.7).stroke_width(1);
    for (x, label) in panel
        .markers
        .iter()
        .filter(|m| usable_value(m.0, panel.log_x))
    {
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                vec![(*x, start), (*x, end)],
                DASH.0,
                DASH.1,
                style,
            )))
            .map_err(svg_error)?;
        if !label.is_empty() {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, end))
                        + Text::new(label.clone(), (4, 4), ("sans-serif", 13)),
                ))
                .map_err(svg_error)?;
        }
    }
    Ok(())
}

/// True if the value can be placed on an axis of the given scale.
fn usable_value(v: f64, log: bool) -> bool {
    v.is_finite() && (!log || v > 0.0)
}

/// True if the point can be placed on axes of the given scales.
fn usable(p: (f64, f64), log_x: bool, log_y: bool) -> bool {
    usable_value(p.0, log_x) && usable_value(p.1, log_y)
}

/// Splits the points into runs of consecutive usable points, so that a line is broken
/// where a point cannot be drawn rather than bridging it.
fn runs(points: &[(f64, f64)], log_x: bool, log_y: bool) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|&p| !usable(p, log_x, log_y))
        .filter(|run| !run.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// One axis of a panel, with its own ticks and tick labels.
///
/// `lo < hi` are the ends in plotted units: the value on a linear axis, its base-10
/// logarithm on a logarithmic one. (plotters' own `f64` and log axes lose their ticks on
/// spans below `f64::EPSILON` or values below `1e-16`, and label `1e-9` as `0.0`.)
#[derive(Debug, Clone, Copy, PartialEq)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
}

impl Axis {
    /// The axis for the given values, with a 5 % margin; unusable values are skipped.
    ///
    /// A linear axis around a single value is given a width of a fifth of the value (or
    /// 2 around zero), a logarithmic axis spans at least a decade so that it has ticks.
    /// Without values the axis spans `0..1` (or `1..10` when logarithmic).
    fn fit(values: impl Iterator<Item = f64>, log: bool) -> Self {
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
    fn plotted(&self, v: f64) -> f64 {
        if self.log { v.log10() } else { v }
    }

    /// A plotted unit as a value.
    fn value(&self, u: f64) -> f64 {
        if self.log { 10f64.powf(u) } else { u }
    }

    /// At most `n` ticks at multiples of a round step (1, 2 or 5 times a power of ten),
    /// or, with `minor`, at the subdivisions of the round step for `n` ticks.
    fn linear_ticks(&self, n: usize, minor: bool) -> Vec<f64> {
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
    fn log_ticks(&self, n: usize, mantissas: &[&[f64]]) -> Vec<f64> {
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
const LOG_MAJOR: [&[f64]; 2] = [&[1.0, 2.0, 5.0], &[1.0]];

/// Mantissas of the grid lines of a logarithmic axis, densest first.
const LOG_MINOR: [&[f64]; 2] = [&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0], &[1.0]];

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
}

/// Formats a tick value with up to 6 significant digits, in scientific notation outside
/// `[1e-3, 1e5)`.
fn tick_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let exp = v.abs().log10().floor() as i32;
    if (-3..5).contains(&exp) {
        let decimals = (5 - exp).max(0) as usize;
        trim_fraction(&format!("{v:.decimals$}")).into()
    } else {
        let s = format!("{v:.5e}");
        match s.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim_fraction(mantissa)),
            None => s,
        }
    }
}

/// Removes trailing zeros after a decimal point, and the point if nothing follows it.
fn trim_fraction(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The contents of the SVG `<text>` elements, trimmed.
    fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| {
                let body = &t[t.find('>')? + 1..];
                Some(body[..body.find("</text>")?].trim().to_string())
            })
            .collect()
    }

    fn series(label: &str, points: Vec<(f64, f64)>, style: Style) -> Series {
        Series {
            label: label.into(),
            points,
            style,
            colour: None,
        }
    }

    fn curve(f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
        (1..=40)
            .map(|i| f64::from(i) * 0.25)
            .map(|x| (x, f(x)))
            .collect()
    }

    fn panel(title: &str, series: Vec<Series>) -> Panel {
        Panel {
            title: title.into(),
            x_label: "impact velocity".into(),
            y_label: "restitution".into(),
            series,
            ..Panel::default()
        }
    }

    /// Renders one panel and checks it is an SVG document showing the panel's title.
    fn render_one(p: &Panel) -> String {
        let svg = render_svg(std::slice::from_ref(p), 1)
            .unwrap_or_else(|e| panic!("panel '{}' failed: {e}", p.title));
        assert!(svg.starts_with("<svg"), "{}", p.title);
        assert!(svg.trim_end().ends_with("</svg>"), "{}", p.title);
        let title = p.title.trim().replace('&', "&amp;").replace('<', "&lt;");
        assert!(texts(&svg).contains(&title), "title '{}' missing", p.title);
        svg
    }

    #[test]
    fn title_axis_labels_and_legend_are_svg_text() {
        let p = panel(
            "Coefficient of restitution",
            vec![
                series("model", curve(|x| 1.0 / (1.0 + x)), Style::Line),
                series("quasi-static", curve(|x| 0.9 / (1.0 + x)), Style::Dashed),
                series("measured", curve(|x| 0.8 / (1.0 + x)), Style::Points),
                series("exact", curve(|x| 0.7 / (1.0 + x)), Style::LinePoints),
            ],
        );
        let svg = render_one(&p);
        let texts = texts(&svg);
        assert!(svg.matches("<text").count() > 10);
        for label in [
            "impact velocity",
            "restitution",
            "model",
            "quasi-static",
            "measured",
            "exact",
        ] {
            assert!(texts.iter().any(|t| t == label), "'{label}' missing");
        }
        assert!(svg.contains(r#"font-family="sans-serif""#));
        assert!(!svg.contains("<image"), "text must not be rasterised");
    }

    #[test]
    fn text_is_escaped() {
        let svg = render_one(&panel("a < b & c", vec![]));
        assert!(svg.contains("a &lt; b &amp; c"));
    }

    #[test]
    fn colours_follow_the_series_index_in_every_panel() {
        let first = panel("one", vec![series("a", curve(|x| x), Style::Line)]);
        let second = panel(
            "two",
            vec![
                series("b", curve(|x| -x), Style::Line),
                series("c", curve(|x| x * x), Style::Line),
            ],
        );
        let svg = render_svg(&[first, second], 2).unwrap();
        // "two" occurs only as the second title, which starts the second panel
        let (left, right) = svg.split_once("two").unwrap();
        let first_colour = r##"stroke="#1F77B4""##;
        assert!(left.contains(first_colour));
        assert!(right.contains(first_colour));
        assert!(!left.contains(r##"stroke="#FF7F0E""##));
        assert!(right.contains(r##"stroke="#FF7F0E""##));
    }

    #[test]
    fn grid_has_columns_and_rows() {
        let panels = vec![panel("p", vec![]); 3];
        let svg = render_svg(&panels, 2).unwrap();
        assert!(svg.starts_with(r#"<svg width="1120" height="840""#));
        assert_eq!(texts(&svg).iter().filter(|t| *t == "p").count(), 3);

        let svg = render_svg(&panels[..1], 4).unwrap();
        assert!(svg.starts_with(r#"<svg width="560" height="420""#));

        let svg = render_svg(&[], 3).unwrap();
        assert!(svg.starts_with(r#"<svg width="560" height="420""#));
    }

    #[test]
    fn zero_columns_is_an_input_error() {
        let err = render_svg(&[Panel::default()], 0).unwrap_err();
        assert!(matches!(err, Error::InvalidParameter { .. }), "{err}");
    }

    #[test]
    fn log_axes_get_decade_ticks_and_skip_non_positive_values() {
        let mut p = panel(
            "log-log",
            vec![series(
                "power law",
                vec![
                    (1e-3, 1e-20),
                    (0.0, 1.0),
                    (1e-1, -1.0),
                    (1.0, 1e-19),
                    (1e2, 1e-18),
                ],
                Style::LinePoints,
            )],
        );
        p.log_x = true;
        p.log_y = true;
        p.markers = vec![(0.5, "threshold".into()), (-1.0, "hidden".into())];
        let svg = render_one(&p);
        let texts = texts(&svg);
        for tick in [
            "0.001",
            "0.01",
            "1",
            "100",
            "1e-20",
            "1e-19",
            "1e-18",
            "threshold",
        ] {
            assert!(
                texts.iter().any(|t| t == tick),
                "'{tick}' missing in {texts:?}"
            );
        }
        assert!(!texts.iter().any(|t| t == "hidden"));
        // the line is broken at the two unusable points: two runs, plus the legend line
        assert_eq!(
            svg.matches(r##"stroke="#1F77B4" stroke-width="2""##)
                .count(),
            3
        );
    }

    #[test]
    fn tiny_linear_values_get_readable_ticks() {
        let p = panel(
            "nanometres",
            vec![series("gap", curve(|x| x * 1e-9), Style::Line)],
        );
        let texts = texts(&render_one(&p));
        for tick in ["2e-9", "4e-9", "1e-8"] {
            assert!(
                texts.iter().any(|t| t == tick),
                "'{tick}' missing in {texts:?}"
            );
        }
        assert!(!texts.iter().any(|t| t == "0.0"), "{texts:?}");
    }

    #[test]
    fn degenerate_inputs_render_a_frame() {
        let nan = f64::NAN;
        let inf = f64::INFINITY;
        let mut panels = vec![
            Panel::default(),
            panel("no series", vec![]),
            panel("empty series", vec![series("none", vec![], Style::Line)]),
            panel(
                "non-finite only",
                vec![series(
                    "bad",
                    vec![(nan, 1.0), (1.0, inf), (-inf, nan)],
                    Style::Dashed,
                )],
            ),
            panel(
                "single point",
                vec![series("one", vec![(2.0, 3.0)], Style::LinePoints)],
            ),
            panel(
                "all equal",
                vec![series("flat", vec![(5.0, 7.0); 4], Style::Line)],
            ),
            panel(
                "all zero",
                vec![series("zero", vec![(0.0, 0.0); 3], Style::Points)],
            ),
            panel(
                "huge",
                vec![series(
                    "big",
                    vec![(-f64::MAX, f64::MAX), (f64::MAX, -f64::MAX)],
                    Style::Line,
                )],
            ),
            panel(
                "subnormal",
                vec![series(
                    "tiny",
                    vec![(5e-324, 5e-324), (1e-320, 0.0)],
                    Style::Line,
                )],
            ),
            panel("unlabelled", vec![series("", curve(|x| x), Style::Line)]),
            Panel {
                markers: vec![
                    (nan, "nan".into()),
                    (inf, "inf".into()),
                    (1.0, String::new()),
                ],
                ..panel("markers only", vec![])
            },
        ];
        let log_cases: Vec<Panel> = panels
            .iter()
            .map(|p| Panel {
                title: format!("{} (log)", p.title),
                log_x: true,
                log_y: true,
                ..p.clone()
            })
            .chain([Panel {
                log_y: true,
                ..panel(
                    "non-positive on log",
                    vec![series("neg", vec![(1.0, -1.0), (2.0, 0.0)], Style::Line)],
                )
            }])
            .collect();
        panels.extend(log_cases);

        for p in panels.iter().filter(|p| !p.title.is_empty()) {
            let svg = render_one(p);
            assert!(svg.contains("<line"), "no frame for '{}'", p.title);
        }
        let all = render_svg(&panels, 4).unwrap();
        assert!(all.matches("<text").count() >= panels.len());
    }

    #[test]
    fn lines_break_at_unusable_points() {
        let points = [
            (0.0, 1.0),
            (1.0, f64::NAN),
            (2.0, 2.0),
            (3.0, 0.0),
            (4.0, 4.0),
        ];
        assert_eq!(
            runs(&points, false, false),
            vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 0.0), (4.0, 4.0)]]
        );
        assert_eq!(
            runs(&points, false, true),
            vec![vec![(0.0, 1.0)], vec![(2.0, 2.0)], vec![(4.0, 4.0)]]
        );
        assert!(runs(&[], true, true).is_empty());
    }

    #[test]
    fn axes_fit_the_data() {
        let x = Axis::fit([1.0, 3.0].into_iter(), false);
        assert!(x.lo < 1.0 && x.lo > 0.8 && x.hi > 3.0 && x.hi < 3.2);
        let single = Axis::fit([5.0].into_iter(), false);
        assert!(single.lo < 5.0 && single.hi > 5.0);
        assert_eq!(Axis::fit([0.0].into_iter(), false).range(), -1.0..1.0);
        let empty = Axis::fit(std::iter::empty(), false);
        assert!(empty.lo < 0.0 && empty.hi > 1.0);

        let log = Axis::fit([0.02, 0.0, -3.0, f64::NAN, 300.0].into_iter(), true).range();
        assert!(log.start < 0.02 && log.start > 0.01 && log.end > 300.0 && log.end < 600.0);
        let single = Axis::fit([10.0].into_iter(), true);
        assert!(single.lo < 1.0 && single.hi > 1.0 && (single.hi - single.lo - 1.0).abs() < 1e-12);
        let empty = Axis::fit(std::iter::empty(), true).range();
        assert!(empty.start < 1.0 && empty.start > 0.5 && empty.end > 10.0 && empty.end < 20.0);
        let narrow = Axis {
            lo: 2.1f64.log10(),
            hi: 2.2f64.log10(),
            log: true,
        };
        assert!(narrow.log_ticks(3, &LOG_MAJOR).is_empty());
        let widened = Axis::fit([2.1, 2.2].into_iter(), true);
        assert!(widened.log_ticks(10, &LOG_MAJOR).len() >= 3);

        let huge = Axis::fit([-f64::MAX, f64::MAX].into_iter(), false);
        assert!((huge.hi - huge.lo).is_finite());
    }

    #[test]
    fn ticks_are_round_and_bounded() {
        let axis = Axis {
            lo: -0.05,
            hi: 1.05,
            log: false,
        };
        let ticks = axis.linear_ticks(7, false);
        let expected = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0];
        assert_eq!(ticks.len(), expected.len(), "{ticks:?}");
        assert!(
            ticks
                .iter()
                .zip(expected)
                .all(|(t, e)| (t - e).abs() < 1e-12),
            "{ticks:?}"
        );
        assert!(axis.linear_ticks(7, true).len() > 20);
        assert!(axis.linear_ticks(0, false).is_empty());

        let log = Axis {
            lo: -1.0,
            hi: 1.0,
            log: true,
        };
        assert_eq!(
            log.log_ticks(7, &LOG_MAJOR),
            vec![0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0]
        );
        assert_eq!(log.log_ticks(19, &LOG_MINOR).len(), 19);
        assert_eq!(log.log_ticks(2, &LOG_MAJOR), vec![0.1, 10.0]);
        let wide = Axis {
            lo: -300.0,
            hi: 300.0,
            log: true,
        };
        let ticks = wide.log_ticks(7, &LOG_MAJOR);
        assert!(!ticks.is_empty() && ticks.len() <= 7, "{ticks:?}");
    }

    #[test]
    fn tick_labels_are_short() {
        let cases = [
            (0.0, "0"),
            (0.30000000000000004, "0.3"),
            (-0.002, "-0.002"),
            (1000.1, "1000.1"),
            (12345.0, "12345"),
            (123_456.0, "1.23456e5"),
            (2.5e6, "2.5e6"),
            (1e-9, "1e-9"),
            (-4.2e-20, "-4.2e-20"),
        ];
        for (v, label) in cases {
            assert_eq!(tick_label(v), label, "{v}");
        }
    }
}
