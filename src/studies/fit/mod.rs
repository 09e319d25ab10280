//! Calibration: the model's parameters fitted to measured restitution data,
//! e against impact speed (`gwimpact fit`, docs/fit.md).
//!
//! ```text
//! data      (v_i, e_i [, e_err_i]), stuck = e 0                     data.rs
//! params    1 to 3 map parameters, bounds, linear or log             params.rs
//! spec      base surface and scene, engine, v_c bracket; checks      spec.rs
//! model     e(v; p), residuals r_i = (e(v_i; p) - e_i) / w_i,       model.rs
//!           J by central differences
//! fit       scan of the bounds, Levenberg-Marquardt from the base    solve.rs
//!           values and the scan's best points
//! stats     standard errors, correlations, identifiability          stats.rs
//! ```

mod data;
mod model;
mod params;
mod solve;
mod spec;
mod stats;

pub use data::*;
pub use model::{MISS, Model};
pub use params::*;
pub use solve::*;
pub use spec::*;
pub use stats::*;
