//! The dynamics: one impact of the slider on the surface.
//!
//! ```text
//! SceneSpec (SI inputs) --Scene::new--> Scene (validated, owns its ForceLaw)   scene.rs, solver.rs
//! impact(scene, v_in):  strokes on one branch each, reversals located,         impact.rs, strokes.rs
//!                       the stick rule; ode_solvers behind an adapter          integrator.rs, events.rs, hermite.rs
//! exact::solve(scene, v_in): the same impact from the potentials, no stepping  exact.rs
//! Impact / ExactRun: outcome, e, e_energy, e_paper, h_min, ...                 results.rs, impact.rs
//! ```

mod events;
pub mod exact;
pub mod impact;
mod integrator;
pub mod results;
pub mod scene;
pub mod solver;
mod strokes;

pub use exact::ExactRun;
pub use impact::{Engine, Impact, impact, impact_by};
pub use results::{Limit, Outcome, Stats, TraceKind, TracePoint};
pub use scene::{Dimless, Scene, SceneSpec, Terms};
pub use solver::{Method, Solver};
