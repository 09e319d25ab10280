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

/// A chart of the heat map, on its two axes.
pub(super) type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;
