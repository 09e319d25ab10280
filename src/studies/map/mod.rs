//! Maps: the sticking threshold v_c (or one impact's outcome and COR) at every
//! point of a grid over two parameters, computable in shards.
//!
//! ```text
//! axis    PARAM=MIN:MAX:N[:log]  ->  N values from MIN to MAX (both exact), evenly
//!                                    or (log) geometrically spaced
//! grid    point i = j nx + k (x fastest):  x = xs[k],  y = ys[j]
//! point   the base surface and scene with PARAM_x = x and PARAM_y = y  ->  Scene::new  ->
//!         v_crit: threshold(scene, v_lo, v_hi, rel_tol, engine)
//!         e:      impact_by(scene, velocity, engine)
//!         (contacts, e_1, outcome: a bearing run at velocity, as e)
//!         touchdown, takeoff, hysteresis: touchdown::folds(scene) (the force tables, no run)
//! shard   K/N: only the points with i mod N = K
//! ```
//!
//! What is an input error and what a failed point: [`MapSpec::check`] refuses,
//! before any work, whatever is invalid as such (an axis whose ends are outside
//! its parameter's range, a flag outside its range, the same parameter twice, a
//! velocity axis for v_crit, the exact engine with damping). A point whose own
//! scene is invalid (a combination such as sigma >= R, or a start gap inside
//! contact at that sigma) or whose computation fails keeps its row with the
//! reason, and the map goes on.
//!
//! A map file is text: the comment lines of [`MapSpec::head`] pin the settings
//! (the command that makes the map, the base surface's values, the base point;
//! a shard's file adds `# shard K/N`), then the CSV header and one row per point
//! in canonical order. [`MapFile`] reads one back (for `--resume`, `merge` and
//! figures); [`merge`] checks that shards share their settings and header and
//! hold every point once, and puts the rows in canonical order, byte for byte as
//! they were written, so a merged map equals the unsharded one.

mod axes;
mod file;
mod merge;
mod spec;
#[cfg(test)]
mod tests;

pub use axes::*;
pub use file::*;
pub use merge::*;
pub use spec::*;
