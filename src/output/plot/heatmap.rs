//! Heat maps: values on a grid as coloured cells, with a colour bar, labelled
//! contour lines and a marked point.
//!
//! ```text
//! cell k of an axis     spans the midpoints to its neighbours (geometric midpoints
//!                       on a log axis); the end cells are symmetric about their value
//! colour                viridis of t = (z - z_lo) / (z_hi - z_lo) (log z when the finite
//!                       values span more than a factor 30), 256 levels; no value: grey
//! contour levels        the colour bar's labelled ticks inside (z_lo, z_hi)
//! contour lines         marching squares through the grid points (linear in the
//!                       plotted units; a saddle is decided by the cell's mean),
//!                       joined into polylines, each long one labelled once
//! ```
//! Text stays SVG `<text>` (no fonts needed), as in the line charts.

use super::axis::Axis;
use super::{svg_error, usable_value};
use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::collections::HashMap;

/// A grid of values to draw as a heat map.
#[derive(Debug, Clone, Default)]
pub struct HeatMap {
    /// title above the map
    pub title: String,
    /// x axis label, with its unit
    pub x_label: String,
    /// y axis label, with its unit
    pub y_label: String,
    /// colour bar label, with its unit
    pub z_label: String,
    /// x values of the grid, increasing
    pub xs: Vec<f64>,
    /// y values of the grid, increasing
    pub ys: Vec<f64>,
    /// logarithmic x axis
    pub log_x: bool,
    /// logarithmic y axis
    pub log_y: bool,
    /// one value per grid point, x fastest; a non-finite value is drawn grey
    pub z: Vec<f64>,
    /// labelled contour lines at the colour bar's ticks
    pub contours: bool,
    /// a point to mark (x, y, label); with one coordinate only, a dashed line
    pub marker: (Option<f64>, Option<f64>, String),
    /// a line of text under the map (e.g. what grey means)
    pub note: String,
}

/// Size of the whole figure in pixels.
const SIZE: (u32, u32) = (860, 660);
/// Width of the colour bar's column (bar, ticks, labels, its title).
const BAR_COLUMN: u32 = 150;
/// Height of the note line under the map.
const NOTE_HEIGHT: u32 = 26;
/// Colour of cells without a value.
const NO_VALUE: RGBColor = RGBColor(200, 200, 200);
/// Colour levels of the cells.
const LEVELS: usize = 256;
/// Most labelled ticks on the colour bar (and so contour levels).
const Z_TICKS: usize = 9;
/// Polylines shorter than this (pixels) get no label; labels closer than
/// `LABEL_GAP` to another are left out.
const LABEL_MIN_LENGTH: f64 = 90.0;
const LABEL_GAP: f64 = 60.0;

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
pub fn render_heatmap(map: &HeatMap) -> Result<String> {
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
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(svg_error)?;
        let body = root
            .titled(&map.title, ("sans-serif", 18))
            .map_err(svg_error)?;
        let (body, note) = body.split_vertically(body.dim_in_pixel().1 - NOTE_HEIGHT);
        let (plot, bar) = body.split_horizontally(SIZE.0 - BAR_COLUMN);
        let range = draw_map(&plot, map, x, y, z)?;
        draw_bar(&root, &bar, z, &map.z_label, range)?;
        note.draw(&Text::new(map.note.clone(), (12, 4), ("sans-serif", 13)))
            .map_err(svg_error)?;
        root.present().map_err(svg_error)?;
    }
    Ok(svg)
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
    x: Axis,
    y: Axis,
    z: Axis,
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
        .axis_desc_style(("sans-serif", 15))
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .draw()
        .map_err(svg_error)?;
    draw_cells(&mut chart, map, &x, &y, &z)?;
    if map.contours {
        draw_contours(&mut chart, map, &z)?;
    }
    draw_marker(&mut chart, map, &x, &y)?;
    Ok(chart.plotting_area().get_pixel_range().1)
}

/// A chart of the heat map, on its two axes.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;

/// The cells, one rectangle per run of equal colour along x, in pixels, each
/// overlapping its right and upper neighbours by a pixel (so that no seam of
/// background shows between cells when the SVG is scaled).
fn draw_cells(
    chart: &mut Chart<'_, '_>,
    map: &HeatMap,
    x: &Axis,
    y: &Axis,
    z: &Axis,
) -> Result<()> {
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
    let mut cells = Vec::new();
    for (j, row) in map.z.chunks(nx).enumerate() {
        let mut start = 0;
        while start < nx {
            let (level, c) = colour(z, row[start]);
            let mut end = start + 1;
            while end < nx && colour(z, row[end]).0 == level {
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
    Ok(())
}

/// An edge of the grid between two neighbouring points: horizontal (from
/// point (i, j) to (i + 1, j)) or vertical (to (i, j + 1)).
type EdgeId = (bool, usize, usize);

/// The contour segments of `level` through field `f` (nx x ny, x fastest, in
/// plotted units), as pairs of grid edges, by marching squares.
fn segments(f: &[f64], nx: usize, ny: usize, level: f64) -> Vec<(EdgeId, EdgeId)> {
    let mut out = Vec::new();
    for j in 0..ny.saturating_sub(1) {
        for i in 0..nx.saturating_sub(1) {
            let v = [
                f[j * nx + i],
                f[j * nx + i + 1],
                f[(j + 1) * nx + i + 1],
                f[(j + 1) * nx + i],
            ];
            if v.iter().any(|v| !v.is_finite()) {
                continue;
            }
            let above = v.map(|v| v >= level);
            // bottom, right, top, left: the edges between corners k and k + 1
            let sides: [EdgeId; 4] = [
                (true, i, j),
                (false, i + 1, j),
                (true, i, j + 1),
                (false, i, j),
            ];
            let cut: Vec<usize> = (0..4).filter(|&k| above[k] != above[(k + 1) % 4]).collect();
            match cut.as_slice() {
                [a, b] => out.push((sides[*a], sides[*b])),
                [_, _, _, _] => {
                    let centre = v.iter().sum::<f64>() / 4.0 >= level;
                    if centre == above[0] {
                        // corners 0 and 2 joined through the centre: cut off 1 and 3
                        out.push((sides[0], sides[1]));
                        out.push((sides[2], sides[3]));
                    } else {
                        out.push((sides[3], sides[0]));
                        out.push((sides[1], sides[2]));
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// Joins segments that share an edge into polylines (lists of edges).
fn polylines(segs: &[(EdgeId, EdgeId)]) -> Vec<Vec<EdgeId>> {
    let mut at: HashMap<EdgeId, Vec<usize>> = HashMap::new();
    for (k, (a, b)) in segs.iter().enumerate() {
        at.entry(*a).or_default().push(k);
        at.entry(*b).or_default().push(k);
    }
    let mut used = vec![false; segs.len()];
    let mut out = Vec::new();
    for start in 0..segs.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let mut line = std::collections::VecDeque::from([segs[start].0, segs[start].1]);
        for forward in [true, false] {
            loop {
                let end = if forward {
                    line[line.len() - 1]
                } else {
                    line[0]
                };
                let next = at[&end].iter().copied().find(|&k| !used[k]);
                let Some(k) = next else { break };
                used[k] = true;
                let (a, b) = segs[k];
                let other = if a == end { b } else { a };
                if forward {
                    line.push_back(other);
                } else {
                    line.push_front(other);
                }
            }
        }
        out.push(line.into_iter().collect());
    }
    out
}

/// The contour lines at the colour bar's ticks, with a halo, each long one
/// labelled at its middle.
fn draw_contours(chart: &mut Chart<'_, '_>, map: &HeatMap, z: &Axis) -> Result<()> {
    let (nx, ny) = (map.xs.len(), map.ys.len());
    let f: Vec<f64> = map
        .z
        .iter()
        .map(|&v| {
            if usable_value(v, z.log) {
                z.plotted(v)
            } else {
                f64::NAN
            }
        })
        .collect();
    let plot = |v: f64, log: bool| if log { v.log10() } else { v };
    let px: Vec<f64> = map.xs.iter().map(|&v| plot(v, map.log_x)).collect();
    let py: Vec<f64> = map.ys.iter().map(|&v| plot(v, map.log_y)).collect();
    let unplot = |u: f64, log: bool| if log { 10f64.powf(u) } else { u };
    let mut labels: Vec<(f64, f64)> = Vec::new();
    for tick in z_ticks(z) {
        let level = z.plotted(tick);
        if level <= z.lo || level >= z.hi {
            continue;
        }
        let point = |(horizontal, i, j): EdgeId| {
            let (a, b) = if horizontal {
                (j * nx + i, j * nx + i + 1)
            } else {
                (j * nx + i, (j + 1) * nx + i)
            };
            let t = (level - f[a]) / (f[b] - f[a]);
            let (u, w) = if horizontal {
                (px[i] + t * (px[i + 1] - px[i]), py[j])
            } else {
                (px[i], py[j] + t * (py[j + 1] - py[j]))
            };
            (unplot(u, map.log_x), unplot(w, map.log_y))
        };
        for line in polylines(&segments(&f, nx, ny, level)) {
            let pts: Vec<(f64, f64)> = line.iter().map(|&e| point(e)).collect();
            for (width, c) in [(4, WHITE.mix(0.35)), (2, BLACK.mix(0.85))] {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        pts.clone(),
                        c.stroke_width(width),
                    )))
                    .map_err(svg_error)?;
            }
            label_line(chart, &pts, &z.format_ext(&tick), &mut labels)?;
        }
    }
    Ok(())
}

/// Where along a contour line its label may go, as fractions of its length,
/// tried in this order until one is clear of the labels already placed.
const LABEL_AT: [f64; 7] = [0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9];

/// Labels a contour line when it is long enough, at the first place along it
/// ([`LABEL_AT`]) that no other label is near.
fn label_line(
    chart: &mut Chart<'_, '_>,
    pts: &[(f64, f64)],
    text: &str,
    labels: &mut Vec<(f64, f64)>,
) -> Result<()> {
    let pix: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| chart.backend_coord(p))
        .map(|(a, b)| (f64::from(a), f64::from(b)))
        .collect();
    let mut along = vec![0.0];
    for w in pix.windows(2) {
        along.push(along[along.len() - 1] + (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1));
    }
    let length = along[along.len() - 1];
    if length < LABEL_MIN_LENGTH {
        return Ok(());
    }
    let clear = |p: &(f64, f64)| {
        labels
            .iter()
            .all(|l| (l.0 - p.0).hypot(l.1 - p.1) >= LABEL_GAP)
    };
    let spot = LABEL_AT
        .iter()
        .map(|f| {
            pix[along
                .partition_point(|&a| a < f * length)
                .min(pix.len() - 1)]
        })
        .find(clear);
    let Some(at) = spot else {
        return Ok(());
    };
    labels.push(at);
    let area = chart.plotting_area().strip_coord_spec().use_screen_coord();
    let (w, h) = text_box(text, 12);
    let corner = (at.0 as i32 - w / 2, at.1 as i32 - h / 2);
    boxed_text(&area, corner, text, 12)
}

/// The size in pixels of the box around `text` in a sans-serif font of `size`
/// pixels (an estimate of the width: no font is opened).
fn text_box(text: &str, size: u32) -> (i32, i32) {
    let width = 0.52 * f64::from(size) * text.chars().count() as f64;
    (width.ceil() as i32 + 8, size as i32 + 5)
}

/// `text` on a translucent white box whose upper left corner is `corner` (pixels).
fn boxed_text(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    corner: (i32, i32),
    text: &str,
    size: u32,
) -> Result<()> {
    let (w, h) = text_box(text, size);
    area.draw(&Rectangle::new(
        [corner, (corner.0 + w, corner.1 + h)],
        WHITE.mix(0.85).filled(),
    ))
    .map_err(svg_error)?;
    let style =
        TextStyle::from(("sans-serif", size).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        text.to_string(),
        (corner.0 + w / 2, corner.1 + h / 2),
        style,
    ))
    .map_err(svg_error)
}

/// The marked point (a ringed dot), or a dashed line where only one
/// coordinate is known, with its label; nothing when it lies outside the map.
fn draw_marker(chart: &mut Chart<'_, '_>, map: &HeatMap, x: &Axis, y: &Axis) -> Result<()> {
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
            let (cx, cy) = chart.backend_coord(&(vx, vy));
            (cx + 10, cy - h - 4)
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

/// The colour bar beside the map, over the plot's pixel rows `rows`, with its
/// ticks and the label of the values.
fn draw_bar(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    column: &DrawingArea<SVGBackend<'_>, Shift>,
    z: Axis,
    label: &str,
    rows: std::ops::Range<i32>,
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
    let style = TextStyle::from(("sans-serif", 15).into_font())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_edges_are_midpoints_and_symmetric_at_the_ends() {
        assert_eq!(edges(&[1.0, 2.0, 4.0], false), vec![0.5, 1.5, 3.0, 5.0]);
        let e = edges(&[1.0, 100.0], true);
        assert_eq!(e, vec![-1.0, 1.0, 3.0]);
        assert_eq!(edges(&[0.0], false), vec![-1.0, 1.0]);
    }

    #[test]
    fn a_ramp_has_straight_contours_joined_into_one_line() {
        // z = x on a 4 x 3 grid: the level 1.5 crosses every row between x = 1 and 2
        let f: Vec<f64> = (0..12).map(|k| (k % 4) as f64).collect();
        let segs = segments(&f, 4, 3, 1.5);
        assert_eq!(segs.len(), 2);
        let lines = polylines(&segs);
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].len(), 3);
        assert!(lines[0].iter().all(|e| e.0 && e.1 == 1));
    }

    #[test]
    fn a_heat_map_renders_with_its_labels_bar_and_marker() {
        let xs: Vec<f64> = (0..20).map(|i| 1e-10 * 1.1f64.powi(i)).collect();
        let ys: Vec<f64> = (0..15).map(|j| 0.01 * f64::from(j + 1)).collect();
        let mut z = Vec::new();
        for y in &ys {
            for x in &xs {
                z.push(y / (x * 1e9));
            }
        }
        z[7] = f64::NAN;
        let map = HeatMap {
            title: "v_c of smooth".into(),
            x_label: "sigma [m]".into(),
            y_label: "gamma [N/m]".into(),
            z_label: "v_c [m/s]".into(),
            xs,
            ys,
            log_x: true,
            z,
            contours: true,
            marker: (Some(2e-10), Some(0.09), "smooth".into()),
            note: "grey: no value".into(),
            ..HeatMap::default()
        };
        let svg = render_heatmap(&map).unwrap();
        for text in [
            "v_c of smooth",
            "sigma [m]",
            "gamma [N/m]",
            "v_c [m/s]",
            "smooth",
            "grey: no value",
        ] {
            assert!(
                svg.contains(&format!(">{text}<")) || svg.contains(text),
                "{text}"
            );
        }
        assert!(svg.contains("<polyline"), "contours drawn");
        assert!(
            svg.contains(r##"fill="#C8C8C8""##),
            "the missing value is grey"
        );
        let bad = HeatMap {
            z: vec![1.0],
            ..map
        };
        assert!(render_heatmap(&bad).is_err());
    }
}
