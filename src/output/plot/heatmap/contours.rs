//! Labelled contour lines of a heat map.

use super::map::{Chart, HeatMap};
use crate::error::Result;
use crate::output::plot::axis::{Axis, usable_value};
use crate::output::plot::panels::svg_error;
use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::collections::HashMap;

/// Polylines shorter than this (pixels) get no label; labels closer than
/// `LABEL_GAP` to another are left out.
const LABEL_MIN_LENGTH: f64 = 90.0;
const LABEL_GAP: f64 = 60.0;

/// An edge of the grid between two neighbouring points: horizontal (from
/// point (i, j) to (i + 1, j)) or vertical (to (i, j + 1)).
pub(super) type EdgeId = (bool, usize, usize);

/// The contour segments of `level` through field `f` (nx x ny, x fastest, in
/// plotted units), as pairs of grid edges, by marching squares.
pub(super) fn segments(f: &[f64], nx: usize, ny: usize, level: f64) -> Vec<(EdgeId, EdgeId)> {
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
pub(super) fn polylines(segs: &[(EdgeId, EdgeId)]) -> Vec<Vec<EdgeId>> {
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

/// The polylines of `level` through field `f` (one value per point, x
/// fastest; NaN where there is none), in the axes' values: each vertex where
/// the level crosses a grid edge, interpolated linearly in plotted units.
pub(super) fn contour_lines(map: &HeatMap, f: &[f64], level: f64) -> Vec<Vec<(f64, f64)>> {
    let (nx, ny) = (map.xs.len(), map.ys.len());
    let plot = |v: f64, log: bool| if log { v.log10() } else { v };
    let px: Vec<f64> = map.xs.iter().map(|&v| plot(v, map.log_x)).collect();
    let py: Vec<f64> = map.ys.iter().map(|&v| plot(v, map.log_y)).collect();
    let unplot = |u: f64, log: bool| if log { 10f64.powf(u) } else { u };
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
    polylines(&segments(f, nx, ny, level))
        .iter()
        .map(|line| line.iter().map(|&e| point(e)).collect())
        .collect()
}

/// The contour lines at the colour bar's ticks, with a halo, each long one
/// labelled at its middle; returns the labels' boxes (left, top, width,
/// height in pixels), which the base point's label keeps clear of.
pub(super) fn draw_contours(
    chart: &mut Chart<'_, '_>,
    map: &HeatMap,
    z: &Axis,
    levels: &[f64],
) -> Result<Vec<(i32, i32, i32, i32)>> {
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
    let mut labels: Vec<(f64, f64)> = Vec::new();
    let mut boxes = Vec::new();
    for &tick in levels {
        let level = z.plotted(tick);
        if level <= z.lo || level >= z.hi {
            continue;
        }
        for pts in contour_lines(map, &f, level) {
            for (width, c) in [(4, WHITE.mix(0.35)), (2, BLACK.mix(0.85))] {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        pts.clone(),
                        c.stroke_width(width),
                    )))
                    .map_err(svg_error)?;
            }
            let text = z.format_ext(&tick);
            if let Some(b) = label_line(chart, &pts, &text, &mut labels)? {
                boxes.push(b);
            }
        }
    }
    Ok(boxes)
}

/// The boundary line's strokes (pixels), drawn in this order: a black
/// casing, a white core. Solid and cased, so that it is read neither as a
/// contour (thin black, labelled) nor as the base's dashed line, on dark
/// and light colours alike.
pub(super) const BOUNDARY_LINE: [(RGBColor, u32); 2] = [(BLACK, 6), (WHITE, 2)];

/// The boundary between two kinds of points.
pub(super) fn draw_boundary(chart: &mut Chart<'_, '_>, map: &HeatMap) -> Result<()> {
    let Some(b) = &map.boundary else {
        return Ok(());
    };
    for pts in contour_lines(map, &b.side, 0.5) {
        for (colour, width) in BOUNDARY_LINE {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    pts.clone(),
                    colour.stroke_width(width),
                )))
                .map_err(svg_error)?;
        }
    }
    Ok(())
}

/// Where along a contour line its label may go, as fractions of its length,
/// tried in this order until one is clear of the labels already placed.
pub(super) const LABEL_AT: [f64; 7] = [0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9];

/// Labels a contour line when it is long enough, at the first place along it
/// ([`LABEL_AT`]) that no other label is near; returns the label's box.
pub(super) fn label_line(
    chart: &mut Chart<'_, '_>,
    pts: &[(f64, f64)],
    text: &str,
    labels: &mut Vec<(f64, f64)>,
) -> Result<Option<(i32, i32, i32, i32)>> {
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
        return Ok(None);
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
        return Ok(None);
    };
    labels.push(at);
    let area = chart.plotting_area().strip_coord_spec().use_screen_coord();
    let (w, h) = text_box(text, 13);
    let corner = (at.0 as i32 - w / 2, at.1 as i32 - h / 2);
    boxed_text(&area, corner, text, 13)?;
    Ok(Some((corner.0, corner.1, w, h)))
}

/// The size in pixels of the box around `text` in a sans-serif font of `size`
/// pixels (an estimate of the width: no font is opened).
pub(super) fn text_box(text: &str, size: u32) -> (i32, i32) {
    let width = 0.52 * f64::from(size) * text.chars().count() as f64;
    (width.ceil() as i32 + 8, size as i32 + 5)
}

/// `text` on a translucent white box whose upper left corner is `corner` (pixels).
pub(super) fn boxed_text(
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
