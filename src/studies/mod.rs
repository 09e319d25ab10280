//! Studies: many impacts of one scene, and the main job.
//!
//! ```text
//! sweep(scene, speeds)          -> one Impact per speed, in parallel, in order      sweep.rs
//! threshold(scene, bracket)     -> v_c, where the outcome turns to rebound          threshold.rs
//! transitions(scene, bracket)  -> a bearing run's every change of outcome along v_in transitions.rs
//! map::map_each(spec, points)   -> v_c or e over a grid of two parameters, sharded  map/
//! fit::fit(spec)                -> parameters fitted to measured e(v), their errors fit/
//! work_precision::measure       -> error against the exact solution vs run time     work_precision.rs
//! Regime                        -> a bearing run's class: no contact, flies, stuck, bouncing  regime.rs
//! SweepSeries, claims           -> what figures and the summary are made of         series.rs, claims.rs
//! compare (plastic_comparison)  -> elastic against Kogut-Etsion on a rough surface  plastic_comparison.rs
//! compare (viscoelastic_comparison) -> elastic against viscoelastic summits, e's peak viscoelastic_comparison.rs
//! compare (meniscus_comparison) -> each surface with and without the lubricant meniscus    meniscus_comparison.rs
//! touchdown::folds(scene)      -> touchdown, takeoff: the folds of the rest on the bearing touchdown/
//! Job::run                      -> every study of a scenes table, as one report     main_job.rs
//! Monitor                       -> where progress goes, and whether to stop         monitor.rs
//! validation::catalogue         -> every correctness check against its reference    validation/
//! ```

pub mod claims;
pub mod fit;
pub mod main_job;
pub mod map;
pub mod meniscus_comparison;
pub mod monitor;
pub mod plastic_comparison;
pub mod regime;
pub mod series;
pub mod sweep;
pub mod threshold;
pub mod touchdown;
pub mod transitions;
pub mod validation;
pub mod viscoelastic_comparison;
pub mod work_precision;

pub use claims::{Claim, claims};
pub use monitor::{Monitor, Quiet};
pub use regime::Regime;
pub use series::SweepSeries;
pub use sweep::{sweep, velocities};
pub use threshold::{Termination, Threshold, threshold};
