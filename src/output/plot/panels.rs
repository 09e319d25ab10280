//! Panels of line charts drawn into one SVG document (module documentation:
//! [`super`]).

use std::ops::Range;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::element::Polygon;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::{Error, Param, Result};

use super::axis::{Axis, usable_value};
use super::layout::{Layout, Text as Role};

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
    /// The k-th of `KEYED` line patterns with the k-th of its marks at some
    /// points: series told apart in greyscale, not by colour alone.
    Keyed(usize),
    /// Shaded bands over the panel's full height, one between the x of each
    /// pair of its points (the first and second, the third and fourth, ...;
    /// their y is not used: NaN keeps them out of the axes), drawn under
    /// every other series; e.g. the speeds where a limit of the model is
    /// passed, or the spans of one outcome.
    Shade,
}

/// A line pattern: solid, or (dash, gap) lengths in pixels.
type Pattern = Option<(u32, u32)>;

/// Marks of keyed series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mark {
    Disc,
    Square,
    Triangle,
    Cross,
    Ring,
    Diamond,
}

/// The styles of keyed series, in order: six that differ in both line
/// pattern (solid, dashed, dotted) and mark, so that each stays apart from
/// every other in print without colour.
const KEYED: [(Pattern, Mark); 6] = [
    (None, Mark::Disc),
    (Some((8, 5)), Mark::Square),
    (Some((2, 3)), Mark::Triangle),
    (None, Mark::Cross),
    (Some((8, 5)), Mark::Ring),
    (Some((2, 3)), Mark::Diamond),
];

/// Marks drawn along a keyed series, about (its points are many).
const MARKS_PER_SERIES: usize = 10;

/// One data series of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; an empty label leaves the series out of the legend.
    pub label: String,
    /// The `(x, y)` points, drawn in this order.
    pub points: Vec<(f64, f64)>,
    /// How the points are drawn.
    pub style: Style,
    /// Palette index; `None` takes the series' own index in its panel.
    pub colour: Option<usize>,
}

/// One chart of the grid.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// title above the chart
    pub title: String,
    /// x axis label, with its unit
    pub x_label: String,
    /// y axis label, with its unit
    pub y_label: String,
    /// the data
    pub series: Vec<Series>,
    /// logarithmic x axis
    pub log_x: bool,
    /// logarithmic y axis
    pub log_y: bool,
    /// vertical marker lines at x with a short label (e.g. a sticking threshold)
    pub markers: Vec<(f64, String)>,
    /// short text labels at data points (x, y), e.g. the tolerance of each point
    pub notes: Vec<(f64, f64, String)>,
    /// y values the axis reaches besides the data (room kept for the legend)
    pub y_includes: Vec<f64>,
}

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
/// Each panel is 560 x 420 px on the screen layout (at a printed width: as the
/// [`Layout`] says, with fewer columns where they would be too narrow); the grid has
/// as many rows as needed, and with fewer panels than `columns` it is only as wide as
/// the panels. No panels give a blank panel-sized document.
///
/// Fails with [`Error::InvalidParameter`] for zero columns or a grid too large for `u32`
/// pixel sizes, and with [`Error::Render`] if plotters fails to draw.
pub fn render_svg(panels: &[Panel], columns: usize, layout: &Layout) -> Result<String> {
    render_panels(panels, columns, layout).map(|svg| layout.finish(svg))
}

/// [`render_svg`]'s document before [`Layout::finish`] gives it its printed
/// size: its width and height in px, for a caller that adds to it.
pub fn render_panels(panels: &[Panel], columns: usize, layout: &Layout) -> Result<String> {
    if columns == 0 {
        return Err(Error::invalid(
            Param::Columns,
            columns,
            "must be at least 1",
        ));
    }
    let (columns, panel_size) = layout.grid(columns.min(panels.len()).max(1));
    let rows = panels.len().div_ceil(columns).max(1);
    let pixels = |count: usize, each: u32| u32::try_from(count).ok()?.checked_mul(each);
    let size = pixels(columns, panel_size.0)
        .zip(pixels(rows, panel_size.1))
        .ok_or_else(|| Error::invalid(Param::Panels, panels.len(), "too many for one SVG"))?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(svg_error)?;
        for (area, panel) in root.split_evenly((rows, columns)).iter().zip(panels) {
            draw_panel(area, panel, layout)?;
        }
        root.present().map_err(svg_error)?;
    }
    Ok(svg)
}

/// Maps a plotters error to the library's error.
pub(super) fn svg_error(e: impl std::fmt::Display) -> Error {
    Error::Render {
        message: e.to_string(),
    }
}

/// Draws the frame, axes, series, markers and legend of one panel.
fn draw_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel,
    layout: &Layout,
) -> Result<()> {
    let plot = plot_px(area.dim_in_pixel(), layout);
    let points: Vec<(f64, f64)> = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|&p| usable(p, panel.log_x, panel.log_y))
        .collect();
    let marker_xs = panel.markers.iter().map(|m| m.0);
    let x = Axis::fit(points.iter().map(|p| p.0).chain(marker_xs), panel.log_x);
    let y_includes = panel.y_includes.iter().copied();
    let y = Axis::fit(points.iter().map(|p| p.1).chain(y_includes), panel.log_y);
    let legend_corner = emptiest_corner(panel, &x, &y, plot, layout);
    let notes = legible_notes(panel, &x, &y, plot, layout);
    let font = |role| ("sans-serif", layout.text(role));

    let mut builder = ChartBuilder::on(area);
    builder
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75);
    if !panel.title.is_empty() {
        builder.caption(&panel.title, font(Role::Title));
    }
    let mut chart = builder.build_cartesian_2d(x, y).map_err(svg_error)?;

    let mut mesh = chart.configure_mesh();
    mesh.x_labels(TICKS.0)
        .y_labels(TICKS.1)
        .light_line_style(RGBColor(235, 235, 235))
        .label_style(font(Role::Tick))
        .axis_desc_style(font(Role::AxisLabel));
    if !panel.x_label.is_empty() {
        mesh.x_desc(&panel.x_label);
    }
    if !panel.y_label.is_empty() {
        mesh.y_desc(&panel.y_label);
    }
    mesh.draw().map_err(svg_error)?;

    // bands under the curves; every series keeps its index (its colour)
    let shades = |shade: bool| {
        panel
            .series
            .iter()
            .enumerate()
            .filter(move |(_, s)| (s.style == Style::Shade) == shade)
    };
    for (index, series) in shades(true).chain(shades(false)) {
        draw_series(&mut chart, index, series)?;
    }
    draw_markers(&mut chart, panel, &x, layout)?;
    draw_notes(&mut chart, &notes, layout)?;

    if panel.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(legend_corner)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.5))
            .label_font(font(Role::Tick))
            .draw()
            .map_err(svg_error)?;
    }
    Ok(())
}

/// The plot area of a panel `size` px large: the panel less its margins, axis
/// label areas and caption (461 x 320 px on the screen layout).
fn plot_px(size: (u32, u32), layout: &Layout) -> (f64, f64) {
    let caption = (1.55 * layout.text(Role::Title)).round();
    let side = f64::from(2 * 12 + 75);
    let top = f64::from(2 * 12 + 45);
    (f64::from(size.0) - side, f64::from(size.1) - top - caption)
}

/// The legend's width and height as fractions of the plot, estimated from
/// its labels (13 px sans-serif: about 6.5 px a character, 19 px a line;
/// in proportion at other sizes), with a margin of 2 % of the plot around it.
fn legend_extent(panel: &Panel, plot: (f64, f64), layout: &Layout) -> (f64, f64) {
    let labels: Vec<&str> = panel
        .series
        .iter()
        .map(|s| s.label.as_str())
        .filter(|l| !l.is_empty())
        .collect();
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let scale = layout.text(Role::Tick) / 13.0;
    let width = f64::from(LEGEND_LINE) + 24.0 + 6.5 * scale * chars;
    let height = 14.0 + 19.0 * scale * labels.len() as f64;
    (width / plot.0 + 0.02, height / plot.1 + 0.02)
}

/// What the legend would hide: every point, and for drawn lines samples
/// every 0.5 % of the plot along each segment, as (x, y) plot fractions.
fn drawn_samples(panel: &Panel, x: &Axis, y: &Axis) -> Vec<(f64, f64)> {
    let frac = |a: &Axis, v: f64| (a.plotted(v) - a.lo) / (a.hi - a.lo);
    let mut samples = Vec::new();
    for s in &panel.series {
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|&&p| usable(p, panel.log_x, panel.log_y))
            .map(|&(px, py)| (frac(x, px), frac(y, py)))
            .collect();
        samples.extend(&pts);
        if s.style == Style::Points {
            continue;
        }
        for w in pts.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            let steps = ((x1 - x0).hypot(y1 - y0) / 0.005).ceil().min(400.0) as usize;
            samples.extend((1..steps).map(|k| {
                let t = k as f64 / steps as f64;
                (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
            }));
        }
    }
    samples
}

/// The corner where the legend, at its estimated size, hides the least of
/// what is drawn (points, and lines by their length); the upper right on a tie.
fn emptiest_corner(
    panel: &Panel,
    x: &Axis,
    y: &Axis,
    plot: (f64, f64),
    layout: &Layout,
) -> SeriesLabelPosition {
    let (w, h) = legend_extent(panel, plot, layout);
    let samples = drawn_samples(panel, x, y);
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let hidden = |right: bool, upper: bool| {
        samples
            .iter()
            .filter(|&&(fx, fy)| {
                (if right { fx > 1.0 - w } else { fx < w })
                    && (if upper { fy > 1.0 - h } else { fy < h })
            })
            .count()
    };
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for (pos, right, upper) in corners {
        let n = hidden(right, upper);
        if n < best.1 {
            best = (pos, n);
        }
    }
    best.0
}

/// A chart of one panel, on its two axes.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;

/// `$apply!(shape)` with the keyed mark `$mark` as a shape centred at pixel
/// offset ($x, $y): filled shapes, a cross and a ring, about 8 px across.
/// (A macro: each mark is its own element type, and plotters' boxed
/// elements need a 'static backend.)
macro_rules! with_mark {
    ($mark:expr, $colour:expr, ($x:expr, $y:expr), $apply:ident) => {{
        let r = POINT_RADIUS as i32 + 1;
        let (x, y): (i32, i32) = ($x, $y);
        let (fill, stroke) = ($colour.filled(), $colour.stroke_width(2));
        match $mark {
            Mark::Disc => $apply!(Circle::new((x, y), r, fill)),
            Mark::Ring => $apply!(Circle::new((x, y), r, stroke)),
            Mark::Square => $apply!(Rectangle::new([(x - r, y - r), (x + r, y + r)], fill)),
            Mark::Triangle => $apply!(Polygon::new(
                vec![(x, y - r - 1), (x + r + 1, y + r), (x - r - 1, y + r)],
                fill
            )),
            Mark::Diamond => $apply!(Polygon::new(
                vec![
                    (x, y - r - 1),
                    (x + r + 1, y),
                    (x, y + r + 1),
                    (x - r - 1, y)
                ],
                fill
            )),
            Mark::Cross => $apply!(Cross::new((x, y), r, stroke)),
        }
    }};
}

/// Draws one series in its style and the colour of its index (or its own), and registers its legend
/// entry.
fn draw_series<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, index: usize, series: &Series) -> Result<()> {
    let colour = PALETTE[series.colour.unwrap_or(index) % PALETTE.len()];
    let line = colour.stroke_width(2);
    let dot = colour.filled();
    let axes = chart.as_coord_spec();
    let (log_x, log_y) = (axes.x_spec().log, axes.y_spec().log);
    let points: Vec<(f64, f64)> = series
        .points
        .iter()
        .copied()
        .filter(|&p| usable(p, log_x, log_y))
        .collect();
    let runs = runs(&series.points, log_x, log_y);
    let pattern = match series.style {
        Style::Line | Style::LinePoints => Some(None),
        Style::Dashed => Some(Some(DASH)),
        Style::Keyed(k) => Some(KEYED[k % KEYED.len()].0),
        Style::Points | Style::Shade => None,
    };

    let entry = match pattern {
        _ if series.style == Style::Shade => {
            let Range { start, end } = chart.y_range();
            let spans = series.points.chunks_exact(2).filter_map(|pair| {
                let (a, b) = (pair[0].0, pair[1].0);
                (usable_value(a, log_x) && usable_value(b, log_x))
                    .then(|| Rectangle::new([(a, start), (b, end)], colour.mix(0.15).filled()))
            });
            chart.draw_series(spans)
        }
        Some(None) => chart.draw_series(runs.into_iter().map(|run| PathElement::new(run, line))),
        Some(Some((dash, gap))) => chart.draw_series(
            runs.into_iter()
                .map(|run| DashedPathElement::new(run, dash, gap, line)),
        ),
        None => chart.draw_series(points.iter().map(|&p| Circle::new(p, POINT_RADIUS, dot))),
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
            Style::Keyed(k) => {
                let (pattern, mark) = KEYED[k % KEYED.len()];
                // a solid line is one dash as long as the legend's line
                let (dash, gap) = pattern.unwrap_or((LEGEND_LINE as u32 + 1, 0));
                macro_rules! legend {
                    ($shape:expr) => {
                        entry.legend(move |p| {
                            let path = vec![(0, 0), (LEGEND_LINE, 0)];
                            EmptyElement::at(p)
                                + DashedPathElement::new(path, dash, gap, line)
                                + $shape
                        })
                    };
                }
                with_mark!(mark, colour, (LEGEND_LINE / 2, 0), legend);
            }
            Style::Shade => {
                let fill = colour.mix(0.3).filled();
                entry.legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + LEGEND_LINE, y + 6)], fill)
                });
            }
        }
    }

    match series.style {
        Style::LinePoints => {
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, POINT_RADIUS, dot)))
                .map_err(svg_error)?;
        }
        Style::Keyed(k) => {
            // every so many points, started k/6 of the way in, so that the
            // marks of series that coincide do not cover one another
            let mark = KEYED[k % KEYED.len()].1;
            let every = points.len().div_ceil(MARKS_PER_SERIES).max(1);
            let first = (k % KEYED.len()) * every / KEYED.len();
            let at = points.iter().skip(first).step_by(every);
            macro_rules! marks {
                ($shape:expr) => {
                    chart
                        .draw_series(at.map(|&p| EmptyElement::at(p) + $shape))
                        .map(|_| ())
                };
            }
            with_mark!(mark, colour, (0, 0), marks).map_err(svg_error)?;
        }
        _ => {}
    }
    Ok(())
}

/// Draws each usable marker as a vertical dashed line over the full height, labelled at
/// its top: right of the line in the left half of the plot, left of it in the right half,
/// so that the label stays inside the frame.
fn draw_markers<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    panel: &Panel,
    x_axis: &Axis,
    layout: &Layout,
) -> Result<()> {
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
            let right_half = (x_axis.plotted(*x) - x_axis.lo) / (x_axis.hi - x_axis.lo) > 0.5;
            let (offset, anchor) = if right_half {
                (-4, HPos::Right)
            } else {
                (4, HPos::Left)
            };
            let font = TextStyle::from(("sans-serif", layout.text(Role::Tick)).into_font())
                .pos(Pos::new(anchor, VPos::Top));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, end)) + Text::new(label.clone(), (offset, 4), font),
                ))
                .map_err(svg_error)?;
        }
    }
    Ok(())
}

fn draw_notes<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    notes: &[(f64, f64, String)],
    layout: &Layout,
) -> Result<()> {
    let size = layout.text(Role::Note);
    let rise = -(size.round() as i32 + 1);
    chart
        .draw_series(notes.iter().map(|(x, y, text)| {
            EmptyElement::at((*x, *y)) + Text::new(text.clone(), (5, rise), ("sans-serif", size))
        }))
        .map_err(svg_error)?;
    Ok(())
}

/// The panel's notes that can be drawn, in their order, leaving out each one
/// whose label (11 px sans-serif: about 5.5 px a character, 12 px high, set
/// 5 px right of and 12 px above its point; in proportion at other sizes)
/// would overlap one kept before it, so that labels do not pile up where
/// points crowd.
fn legible_notes(
    panel: &Panel,
    x: &Axis,
    y: &Axis,
    plot: (f64, f64),
    layout: &Layout,
) -> Vec<(f64, f64, String)> {
    let scale = layout.text(Role::Note) / 11.0;
    let frac = |a: &Axis, v: f64| (a.plotted(v) - a.lo) / (a.hi - a.lo);
    let mut kept: Vec<(f64, f64, f64, f64)> = Vec::new();
    let mut notes = Vec::new();
    for (px, py, text) in &panel.notes {
        if !usable((*px, *py), panel.log_x, panel.log_y) {
            continue;
        }
        let left = frac(x, *px) + 5.0 / plot.0;
        let bottom = frac(y, *py);
        let (w, h) = (
            5.5 * scale * text.chars().count() as f64 / plot.0,
            12.0 * scale / plot.1,
        );
        let overlaps = kept.iter().any(|&(l, b, kw, kh)| {
            left < l + kw && l < left + w && bottom < b + kh && b < bottom + h
        });
        if !overlaps {
            kept.push((left, bottom, w, h));
            notes.push((*px, *py, text.clone()));
        }
    }
    notes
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

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
