//! The dynamics: one impact of the slider on the surface.
//!
//! ```text
//! SCENE_PARAMS: each scene parameter once (name, flag, unit, range, field)   params.rs
//! SceneOptions --spec()--> SceneSpec --Scene::new--> Scene (validated, owns its Law)   options.rs, scene.rs, solver.rs
//! impact(scene, v_in):  strokes on one branch each, reversals located,     impact.rs, strokes.rs,
//!                       the stick rule; ode_solvers behind an adapter      integrator.rs, events.rs
//! walk_strokes(engine): stroke to stroke, either engine's (StrokeEngine)   stroke_walk.rs
//! a bearing run's flies test: the highest U between the slider and the zone   certificate.rs
//! a bearing run's free flight: each leg's speed bound from its own energy   leg_speed.rs
//! a linear bearing's free flight in the oscillation's constants          osculating.rs
//! SceneTerm: the forces beside the law (preload, damper, one's own)      terms.rs
//! exact::solve(scene, v_in): the same impact from the potentials, no stepping   exact/
//! Run: what either engine computed; Impact: its SI results and three CORs  run.rs, impact.rs
//! creep_cost(scene, v_in): a damped impact's evaluations, estimated before it   creep.rs
//! ```

pub mod bearing;
mod certificate;
pub mod creep;
mod events;
pub mod exact;
pub mod flight;
pub mod impact;
mod integrator;
mod leg_speed;
pub mod options;
mod osculating;
pub mod params;
pub mod run;
pub mod scene;
pub mod solver;
mod stroke_walk;
mod strokes;
pub mod terms;

pub use bearing::{Bearing, BearingSpec};
pub use flight::Flight;
pub use impact::{Engine, Impact, flight_by, impact, impact_by, run_by, walk};
pub use integrator::{accel, dop853};
pub use options::SceneOptions;
pub use run::{InterfaceLoss, Losses, MAX_CARRIED};
pub use run::{Limit, Outcome, Run, Stats, Stay, StopRule, Stopped, Timing, TraceKind, TracePoint};
pub use scene::{Dimless, Scene, SceneSpec, Terms};
pub use solver::{Method, SolverSettings};
pub use terms::{Damper, ExactTerm, Preload, SceneTerm};
