//! Heat maps: values on a grid as coloured cells, with a colour bar, labelled
//! contour lines and a marked point.
//!
//! ```text
//! cell k of an axis     spans the midpoints to its neighbours (geometric midpoints
//!                       on a log axis); the end cells are symmetric about their value
//! colour                viridis of t = (z - z_lo) / (z_hi - z_lo) (log z when the finite
//!                       values span more than a factor 30), 256 levels; no value: grey;
//!                       a point of a region (e.g. stuck): the region's colour
//! contour levels        the colour bar's labelled ticks inside (z_lo, z_hi)
//! contour lines         marching squares through the grid points (linear in the
//!                       plotted units; a saddle is decided by the cell's mean),
//!                       joined into polylines, each long one labelled once
//! boundary              the 0.5 contour of a 1/0 field (e.g. rebound/stuck), cased white
//! marks                 marked cells hatched: "/" lines HATCH px apart, black cased white,
//!                       on one pixel lattice, so neighbouring cells' hatching runs on
//! key                   under the map: each region's colour, the boundary line, the
//!                       hatching, the note
//! ```
//! Text stays SVG `<text>` (no fonts needed), as in the line charts.

use super::axis::{Axis, usable_value};
use super::layout::{Layout, Text as Role};
use super::panels::svg_error;
use crate::error::{Error, Result};
use map::Chart;
pub use map::{Boundary, HeatMap, Marks, Region};
use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Size of the whole figure in pixels on the screen layout (at a printed
/// width: that width, the same aspect ratio; text at 13 px, 7.9 pt, as on the screen).
const SIZE: (u32, u32) = (860, 660);
/// Width of the colour bar's column (bar, ticks, labels, its title).
const BAR_COLUMN: u32 = 150;
/// Height of the note line under the map (of each, when the key needs one of its own).
const NOTE_HEIGHT: u32 = 26;
/// Colour of cells without a value.
const NO_VALUE: RGBColor = RGBColor(200, 200, 200);
/// Colour levels of the cells.
const LEVELS: usize = 256;
/// Most labelled ticks on the colour bar (and so contour levels).
const Z_TICKS: usize = 9;

/// The viridis colour map (matplotlib's), at 9 anchors.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// Viridis at t in [0, 1].
fn viridis(t: f64) -> RGBColor {
    let u = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (u.floor() as usize).min(VIRIDIS.len() - 2);
    let f = u - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Renders the heat map into an SVG document string.
///
/// Fails with [`Error::Render`] when the grid is empty, `z` does not hold one
/// value per point, or plotters fails to draw.
pub fn render_heatmap(map: &HeatMap, layout: &Layout) -> Result<String> {
    let (nx, ny) = (map.xs.len(), map.ys.len());
    if nx == 0 || ny == 0 || map.z.len() != nx * ny {
        return Err(Error::Render {
            message: format!(
                "a heat map needs one value per grid point ({nx} x {ny} points, {} values)",
                map.z.len()
            ),
        });
    }
    let x = edge_axis(&map.xs, map.log_x);
    let y = edge_axis(&map.ys, map.log_y);
    let z = z_axis(&map.z);
    let mut svg = String::new();
    {
        let size = layout.figure(SIZE);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(svg_error)?;
        let body = root
            .titled(&map.title, ("sans-serif", layout.map_title()))
            .map_err(svg_error)?;
        let lines = 1 + u32::from(key_on_its_own_line(map, size.0));
        let (body, note) = body.split_vertically(body.dim_in_pixel().1 - lines * NOTE_HEIGHT);
        // a map of regions only (an empty z_label) has no colour bar
        let bar_width = if map.z_label.is_empty() {
            0
        } else {
            BAR_COLUMN
        };
        let (plot, bar) = body.split_horizontally(size.0 - bar_width);
        let range = draw_map(&plot, map, (x, y, z), layout)?;
        if bar_width > 0 {
            draw_bar(&root, &bar, z, &map.z_label, range, layout)?;
        }
        draw_key(&note, map, size.0)?;
        root.present().map_err(svg_error)?;
    }
    Ok(layout.finish(svg))
}

/// The axis spanning the cells of `values` (plotted units: log10 when `log`).
fn edge_axis(values: &[f64], log: bool) -> Axis {
    let e = edges(values, log);
    Axis {
        lo: e[0],
        hi: e[e.len() - 1],
        log,
    }
}

/// The n + 1 cell edges of n increasing values, in plotted units: midpoints
/// between neighbours, the ends as far out as the next midpoint is in; one
/// value gets a cell of 20% of its size (0.1 decade when log, 1 around zero).
fn edges(values: &[f64], log: bool) -> Vec<f64> {
    let u: Vec<f64> = values
        .iter()
        .map(|&v| if log { v.log10() } else { v })
        .collect();
    if u.len() == 1 {
        let half = if log {
            0.05
        } else if u[0] != 0.0 {
            0.1 * u[0].abs()
        } else {
            1.0
        };
        return vec![u[0] - half, u[0] + half];
    }
    let mut e = Vec::with_capacity(u.len() + 1);
    e.push(u[0] - (u[1] - u[0]) / 2.0);
    e.extend(u.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    let n = u.len();
    e.push(u[n - 1] + (u[n - 1] - u[n - 2]) / 2.0);
    e
}

/// The colour scale of the finite values: linear, or log10 when they are all
/// positive and span more than a factor of 30.
fn z_axis(z: &[f64]) -> Axis {
    let finite = z.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if lo > hi {
        return Axis {
            lo: 0.0,
            hi: 1.0,
            log: false,
        };
    }
    if lo == hi {
        return Axis::fit([lo].into_iter(), false);
    }
    let log = lo > 0.0 && hi / lo > 30.0;
    let p = |v: f64| if log { v.log10() } else { v };
    Axis {
        lo: p(lo),
        hi: p(hi),
        log,
    }
}

/// The colour of value `v` on scale `z` (grey when there is none).
fn colour(z: &Axis, v: f64) -> (usize, RGBColor) {
    if !usable_value(v, z.log) {
        return (LEVELS, NO_VALUE);
    }
    let t = (z.plotted(v) - z.lo) / (z.hi - z.lo);
    let level = ((t * LEVELS as f64).floor() as usize).min(LEVELS - 1);
    (level, viridis((level as f64 + 0.5) / LEVELS as f64))
}

/// Mantissas of the colour bar's ticks (and contour levels) on a log scale,
/// densest first: 3 between 2 and 5 puts a level at 0.03 m/s, the kind of
/// touchdown speed a map is asked about.
const Z_LOG_TICKS: [&[f64]; 3] = [&[1.0, 2.0, 3.0, 5.0], &[1.0, 2.0, 5.0], &[1.0]];

/// The labelled ticks of scale `z` (values): the colour bar's labels and the
/// contour levels.
fn z_ticks(z: &Axis) -> Vec<f64> {
    if z.log {
        z.log_ticks(Z_TICKS, &Z_LOG_TICKS)
    } else {
        z.linear_ticks(Z_TICKS, false)
    }
}

/// Draws the cells, the contours and the marker; returns the plot's pixel rows
/// (for the colour bar).
fn draw_map(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    map: &HeatMap,
    (x, y, z): (Axis, Axis, Axis),
    layout: &Layout,
) -> Result<std::ops::Range<i32>> {
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(85)
        .build_cartesian_2d(x, y)
        .map_err(svg_error)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(7)
        .y_labels(8)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", layout.text(Role::AxisLabel)))
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .draw()
        .map_err(svg_error)?;
    let cells = draw_cells(&mut chart, map, &x, &y, &z)?;
    draw_marks(&mut chart, map, &cells)?;
    let labels = if map.contours {
        draw_contours(&mut chart, map, &z, &z_ticks(&z))?
    } else {
        Vec::new()
    };
    draw_boundary(&mut chart, map)?;
    draw_marker(&mut chart, map, &x, &y, &labels)?;
    Ok(chart.plotting_area().get_pixel_range().1)
}

/// The cells, one rectangle per run of equal colour along x, in pixels, each
/// overlapping its right and upper neighbours by a pixel (so that no seam of
/// background shows between cells when the SVG is scaled). Returns the
/// cells' pixel edges (x left to right, y bottom to top).
fn draw_cells(
    chart: &mut Chart<'_, '_>,
    map: &HeatMap,
    x: &Axis,
    y: &Axis,
    z: &Axis,
) -> Result<(Vec<i32>, Vec<i32>)> {
    let (ex, ey) = (edges(&map.xs, map.log_x), edges(&map.ys, map.log_y));
    let (nx, ny) = (map.xs.len(), map.ys.len());
    let (y0, x0) = (y.value(y.lo), x.value(x.lo));
    let px: Vec<i32> = ex
        .iter()
        .map(|&u| chart.backend_coord(&(x.value(u), y0)).0)
        .collect();
    let py: Vec<i32> = ey
        .iter()
        .map(|&u| chart.backend_coord(&(x0, y.value(u))).1)
        .collect();
    // a region's cells have a level of their own after the colour levels and grey
    let paint = |k: usize| match map.region_of.get(k).copied().flatten() {
        Some(r) => (LEVELS + 1 + r, rgb(map.regions[r].colour)),
        None => colour(z, map.z[k]),
    };
    let mut cells = Vec::new();
    for j in 0..ny {
        let mut start = 0;
        while start < nx {
            let (level, c) = paint(j * nx + start);
            let mut end = start + 1;
            while end < nx && paint(j * nx + end).0 == level {
                end += 1;
            }
            let right = px[end] + i32::from(end < nx);
            let top = py[j + 1] - i32::from(j + 1 < ny);
            cells.push(Rectangle::new(
                [(px[start], top), (right, py[j])],
                c.filled(),
            ));
            start = end;
        }
    }
    let area = chart.plotting_area().strip_coord_spec().use_screen_coord();
    for cell in &cells {
        area.draw(cell).map_err(svg_error)?;
    }
    Ok((px, py))
}

/// Distance between the hatching's lines [px].
const HATCH: i32 = 12;

/// The hatching of the marked cells, whose pixel edges are `(px, py)`.
fn draw_marks(
    chart: &mut Chart<'_, '_>,
    map: &HeatMap,
    (px, py): &(Vec<i32>, Vec<i32>),
) -> Result<()> {
    let Some(marks) = &map.marks else {
        return Ok(());
    };
    let nx = map.xs.len();
    let mut pieces = Vec::new();
    for (k, _) in marks.cells.iter().enumerate().filter(|(_, m)| **m) {
        let (i, j) = (k % nx, k / nx);
        pieces.extend(hatch((px[i], py[j + 1]), (px[i + 1], py[j])));
    }
    // one line across neighbouring marked cells, not one per cell (a
    // 200 x 200 map would otherwise write a few hundred thousand)
    let lines = joined(pieces);
    let area = chart.plotting_area().strip_coord_spec().use_screen_coord();
    for (colour, width) in HATCH_LINE {
        for &(a, b) in &lines {
            area.draw(&PathElement::new(vec![a, b], colour.stroke_width(width)))
                .map_err(svg_error)?;
        }
    }
    Ok(())
}

/// The hatching lines are black cased white, to be seen on every colour.
const HATCH_LINE: [(RGBColor, u32); 2] = [(WHITE, 3), (BLACK, 1)];

/// The pieces of the hatching lines x + y = c (c a multiple of [`HATCH`];
/// "/" on the screen, whose y runs down) inside the pixel rectangle from
/// `(left, top)` to `(right, bottom)`, as (c, x0, x1).
fn hatch((left, top): (i32, i32), (right, bottom): (i32, i32)) -> Vec<(i32, i32, i32)> {
    let first = (left + top).div_euclid(HATCH) * HATCH;
    (0..)
        .map(|n| first + n * HATCH)
        .take_while(|&c| c <= right + bottom)
        .filter_map(|c| {
            // x in [left, right] with y = c - x in [top, bottom]
            let (x0, x1) = (left.max(c - bottom), right.min(c - top));
            (x0 < x1).then_some((c, x0, x1))
        })
        .collect()
}

/// Hatching pieces (c, x0, x1) as lines from end to end, a piece joined to
/// the one before it on its line where that ends where it begins (cells
/// share their edges' pixels).
fn joined(mut pieces: Vec<(i32, i32, i32)>) -> Vec<((i32, i32), (i32, i32))> {
    pieces.sort_unstable();
    let mut lines: Vec<(i32, i32, i32)> = Vec::new();
    for p in pieces {
        match lines.last_mut() {
            Some(last) if last.0 == p.0 && last.2 >= p.1 => last.2 = last.2.max(p.2),
            _ => lines.push(p),
        }
    }
    lines
        .into_iter()
        .map(|(c, x0, x1)| ((x0, c - x0), (x1, c - x1)))
        .collect()
}

/// An `RGBColor` of a region's colour.
fn rgb((r, g, b): (u8, u8, u8)) -> RGBColor {
    RGBColor(r, g, b)
}

/// Text size of the key [px], and the room before a region's name (its
/// swatch), before the boundary's name (its piece of line) and after a name.
const KEY_TEXT: u32 = 13;
const KEY_SWATCH: i32 = 19;
const KEY_LINE: i32 = 33;
const KEY_GAP: i32 = 10;

/// The named regions of the key.
fn named_regions(map: &HeatMap) -> impl Iterator<Item = &Region> {
    map.regions.iter().filter(|r| !r.label.is_empty())
}

/// Whether the key and the note need a line each: the note does not fit
/// after the key on the figure's width (text widths estimated, no font opened).
fn key_on_its_own_line(map: &HeatMap, width: u32) -> bool {
    let name = |text: &str| text_box(text, KEY_TEXT).0 + KEY_GAP;
    let regions: i32 = named_regions(map)
        .map(|r| KEY_SWATCH + name(&r.label))
        .sum();
    let boundary = map
        .boundary
        .as_ref()
        .map_or(0, |b| KEY_LINE + name(&b.label));
    let marks = map
        .marks
        .as_ref()
        .map_or(0, |m| KEY_SWATCH + name(&m.label));
    let key = regions + boundary + marks;
    key > 0 && 12 + key + name(&map.note) > width as i32
}

/// The key under the map: a swatch and the name of each region, a piece of
/// the boundary line and its name, then the note (on a line of its own when
/// [`key_on_its_own_line`]).
fn draw_key(row: &DrawingArea<SVGBackend<'_>, Shift>, map: &HeatMap, width: u32) -> Result<()> {
    let (top, mid) = (4, 4 + KEY_TEXT as i32 / 2 + 1);
    let mut x = 12;
    let label = |(x, top): (&mut i32, i32), text: &str| -> Result<()> {
        row.draw(&Text::new(
            text.to_string(),
            (*x, top),
            ("sans-serif", KEY_TEXT),
        ))
        .map_err(svg_error)?;
        *x += text_box(text, KEY_TEXT).0 + KEY_GAP;
        Ok(())
    };
    for r in named_regions(map) {
        row.draw(&Rectangle::new(
            [(x, top), (x + 14, top + 14)],
            rgb(r.colour).filled(),
        ))
        .map_err(svg_error)?;
        row.draw(&Rectangle::new(
            [(x, top), (x + 14, top + 14)],
            BLACK.stroke_width(1),
        ))
        .map_err(svg_error)?;
        x += KEY_SWATCH;
        label((&mut x, top), &r.label)?;
    }
    if let Some(b) = &map.boundary {
        for (colour, width) in BOUNDARY_LINE {
            row.draw(&PathElement::new(
                vec![(x, mid), (x + 28, mid)],
                colour.stroke_width(width),
            ))
            .map_err(svg_error)?;
        }
        x += KEY_LINE;
        label((&mut x, top), &b.label)?;
    }
    let second = top + NOTE_HEIGHT as i32 - 4;
    let mut top = top;
    if let Some(m) = &map.marks {
        // marks that would pass the right edge start the second line (which
        // key_on_its_own_line then reserves), the note after them
        if x + KEY_SWATCH + text_box(&m.label, KEY_TEXT).0 > width as i32 {
            (x, top) = (12, second);
        }
        for (colour, width) in HATCH_LINE {
            for (a, b) in joined(hatch((x, top), (x + 14, top + 14))) {
                row.draw(&PathElement::new(vec![a, b], colour.stroke_width(width)))
                    .map_err(svg_error)?;
            }
        }
        row.draw(&Rectangle::new(
            [(x, top), (x + 14, top + 14)],
            BLACK.stroke_width(1),
        ))
        .map_err(svg_error)?;
        x += KEY_SWATCH;
        label((&mut x, top), &m.label)?;
    }
    if top == second {
        label((&mut x, top), &map.note)
    } else if key_on_its_own_line(map, width) {
        x = 12;
        label((&mut x, second), &map.note)
    } else {
        label((&mut x, top), &map.note)
    }
}

/// The marked point (a ringed dot), or a dashed line where only one
/// coordinate is known, with its label; nothing when it lies outside the map.
/// A dot's label goes to the first of its upper right, lower right, upper
/// left and lower left whose box covers none of the contour labels (`taken`,
/// boxes in pixels) and stays inside the plot; the upper right when none does.
fn draw_marker(
    chart: &mut Chart<'_, '_>,
    map: &HeatMap,
    x: &Axis,
    y: &Axis,
    taken: &[(i32, i32, i32, i32)],
) -> Result<()> {
    let inside = |a: &Axis, v: f64| usable_value(v, a.log) && (a.lo..=a.hi).contains(&a.plotted(v));
    let (mx, my) = (
        map.marker.0.filter(|&v| inside(x, v)),
        map.marker.1.filter(|&v| inside(y, v)),
    );
    let (xr, yr) = (x.value(x.lo)..x.value(x.hi), y.value(y.lo)..y.value(y.hi));
    let dashed = |a: (f64, f64), b: (f64, f64)| {
        DashedPathElement::new(vec![a, b], 8, 5, BLACK.stroke_width(2))
    };
    let (w, h) = text_box(&map.marker.2, 13);
    let (px, py) = chart.plotting_area().get_pixel_range();
    let corner = match (mx, my, map.marker.0, map.marker.1) {
        (Some(vx), Some(vy), ..) => {
            chart
                .draw_series([
                    Circle::new((vx, vy), 7, WHITE.filled()),
                    Circle::new((vx, vy), 7, BLACK.stroke_width(2)),
                    Circle::new((vx, vy), 2, BLACK.filled()),
                ])
                .map_err(svg_error)?;
            let centre = chart.backend_coord(&(vx, vy));
            label_corner(centre, (w, h), (&px, &py), taken)
        }
        (Some(v), None, _, None) => {
            chart
                .draw_series([dashed((v, yr.start), (v, yr.end))])
                .map_err(svg_error)?;
            (chart.backend_coord(&(v, yr.end)).0 + 4, py.start + 4)
        }
        (None, Some(v), None, _) => {
            chart
                .draw_series([dashed((xr.start, v), (xr.end, v))])
                .map_err(svg_error)?;
            (px.end - w - 4, chart.backend_coord(&(xr.end, v)).1 - h - 4)
        }
        _ => return Ok(()),
    };
    let area = chart.plotting_area().strip_coord_spec().use_screen_coord();
    boxed_text(&area, corner, &map.marker.2, 13)
}

/// Where the label of a dot at pixel `centre` goes (its box's upper left
/// corner; the box is `w` x `h`): the first of its upper right, lower right,
/// upper left and lower left whose box covers none of the boxes `taken`
/// (left, top, width, height) and stays inside the plot's pixel ranges
/// `(px, py)`; the upper right when none does.
fn label_corner(
    (cx, cy): (i32, i32),
    (w, h): (i32, i32),
    (px, py): (&std::ops::Range<i32>, &std::ops::Range<i32>),
    taken: &[(i32, i32, i32, i32)],
) -> (i32, i32) {
    let fits = |&(l, t): &(i32, i32)| {
        let inside = l >= px.start && l + w <= px.end && t >= py.start && t + h <= py.end;
        inside
            && taken
                .iter()
                .all(|&(tl, tt, tw, th)| l + w <= tl || tl + tw <= l || t + h <= tt || tt + th <= t)
    };
    let corners = [
        (cx + 10, cy - h - 4),
        (cx + 10, cy + 4),
        (cx - 10 - w, cy - h - 4),
        (cx - 10 - w, cy + 4),
    ];
    corners.into_iter().find(fits).unwrap_or(corners[0])
}

/// The colour bar beside the map, over the plot's pixel rows `rows`, with its
/// ticks and the label of the values.
fn draw_bar(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    column: &DrawingArea<SVGBackend<'_>, Shift>,
    z: Axis,
    label: &str,
    rows: std::ops::Range<i32>,
    layout: &Layout,
) -> Result<()> {
    let x0 = column.get_base_pixel().0 + 14;
    let (x1, (top, bottom)) = (x0 + 26, (rows.start, rows.end));
    let height = f64::from(bottom - top);
    let y_of = |u: f64| bottom - ((u - z.lo) / (z.hi - z.lo) * height).round() as i32;
    let strips = 128;
    for k in 0..strips {
        let (a, b) = (k as f64 / strips as f64, (k + 1) as f64 / strips as f64);
        let (ya, yb) = (
            y_of(z.lo + a * (z.hi - z.lo)),
            y_of(z.lo + b * (z.hi - z.lo)),
        );
        root.draw(&Rectangle::new(
            [(x0, yb - 1), (x1, ya)],
            viridis((a + b) / 2.0).filled(),
        ))
        .map_err(svg_error)?;
    }
    root.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        BLACK.stroke_width(1),
    ))
    .map_err(svg_error)?;
    let ticks = z_ticks(&z);
    for t in ticks {
        let yy = y_of(z.plotted(t));
        root.draw(&PathElement::new(
            vec![(x1, yy), (x1 + 5, yy)],
            BLACK.stroke_width(1),
        ))
        .map_err(svg_error)?;
        let style =
            TextStyle::from(("sans-serif", 13).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(z.format_ext(&t), (x1 + 8, yy), style))
            .map_err(svg_error)?;
    }
    let style = TextStyle::from(("sans-serif", layout.text(Role::AxisLabel)).into_font())
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let xl = column.get_base_pixel().0 + column.dim_in_pixel().0 as i32 - 16;
    root.draw(&Text::new(
        label.to_string(),
        (xl, (top + bottom) / 2),
        style,
    ))
    .map_err(svg_error)?;
    Ok(())
}

mod contours;
mod map;
use contours::{BOUNDARY_LINE, boxed_text, draw_boundary, draw_contours, text_box};
#[cfg(test)]
mod tests;
