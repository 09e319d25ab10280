//! What a heat map shows (its data and labels) and the chart it is drawn on.

use crate::output::plot::axis::Axis;
use plotters::prelude::*;

/// A grid of values to draw as a heat map.
#[derive(Debug, Clone, Default)]
pub struct HeatMap {
    /// title above the map
    pub title: String,
    /// x axis label, with its unit
    pub x_label: String,
    /// y axis label, with its unit
    pub y_label: String,
    /// the colour bar's title (empty: no colour bar, a map of regions only)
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
    /// a line of text under the map (e.g. what grey means), after the key
    pub note: String,
    /// per point, the index of the region in `regions` it belongs to, drawn in
    /// the region's colour instead of by value; empty: no regions
    pub region_of: Vec<Option<usize>>,
    /// the regions, named with their colours in the key under the map
    pub regions: Vec<Region>,
    /// a line drawn between two kinds of points, named in the key
    pub boundary: Option<Boundary>,
    /// cells hatched over their colour (e.g. past a limit of the model), named in the key
    pub marks: Option<Marks>,
}

/// Cells hatched over their colour, whatever it is (e.g. the points past a
/// limit of the model), and the hatching's name in the key.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Marks {
    /// its name in the key
    pub label: String,
    /// per point (x fastest): hatched or not
    pub cells: Vec<bool>,
}

/// Points of a heat map drawn in a colour of their own (e.g. stuck impacts
/// on a map of the COR, which has no value there).
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// its name in the key, e.g. "stuck (12)"; empty: not in the key
    pub label: String,
    /// its cells' colour
    pub colour: (u8, u8, u8),
}

/// A line between two kinds of points, e.g. rebound and stuck: the 0.5
/// contour of `side`, 1 at the points of one kind and 0 at those of the other
/// (NaN at a point of neither), so it runs midway between neighbours that differ.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundary {
    /// its name in the key
    pub label: String,
    /// one value per point (x fastest): 1, 0 or NaN
    pub side: Vec<f64>,
}

/// A chart of the heat map, on its two axes.
pub(super) type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;
