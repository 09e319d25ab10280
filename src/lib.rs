//! gwimpact: time-domain impact dynamics of a slider on an adhesive rough surface.
//!
//! A slider of mass m falls onto a Greenwood-Williamson ensemble of Gaussian
//! asperities (Hertz contact, Lennard-Jones adhesion on every asperity, a
//! pull-off loss on unloading); gwimpact integrates its approach and rebound
//! and reports how it ends and its coefficients of restitution. The model is
//! documented in `docs/MODEL.md`.
//!
//! # The chain, and where each link lives
//!
//! ```text
//! surfaces  Surface (eta, R, sigma, gamma, K, Y, eps) -> groups A0, B0, R0, eps0     model/surface.rs, input/surfaces.rs
//! force     f_load(h) = A0 R0^-1/2 I_1.5(h) - (8/3) pi A0 B0 G(h)                     model/force.rs, gw.rs
//!           f_unload(h) = f_load(h) - 2 pi A0 B0 I_0(h)   (tables: model/gw_tables.rs, chebyshev.rs)
//!           elastic-plastic asperities: f(h, branch; h_m), h_m the deepest approach  model/plastic.rs, plastic_force.rs
//! scene     Scene::new(surface, SceneSpec) validates once and owns the ForceLaw      dynamics/scene.rs
//!           h'' = f(h, branch) - p - c_d h'   in tau = t / t_s, h = d / sigma
//! impact    impact(&scene, v_in, trace) -> Impact: outcome, e = V_out/V_in,          dynamics/impact.rs, strokes.rs
//!           e_energy = sqrt(W_r/W_d), the paper's e_paper = W_r*/W_d*
//!           exact(&scene, v_in) -> ExactRun: the same from the potentials            dynamics/exact.rs
//! studies   sweep, threshold (v_c), work-precision, the main job                     studies/
//! outputs   CSV rows, atomic files, SVG figures, summary.md                          output/
//! ```
//!
//! # Modules
//!
//! - [`model`]: what a surface is and the force it puts on the slider (dimensionless).
//! - [`dynamics`]: the validated scene, the integrator and one impact.
//! - [`studies`]: many impacts (sweeps, thresholds, work-precision, the main job).
//! - [`input`]: the surfaces and scenes CSV tables.
//! - [`output`]: CSV rows, files, figures, tables, the summary.
//! - [`error`]: the one error type; parameters named physically, rendered as flags by the CLI.
//!
//! One impact of the default scene on the smooth HDI, checked against the exact
//! energy solution, and its sticking threshold:
//!
//! ```
//! use gwimpact::{Engine, Outcome, Scene, SceneSpec, builtin_surfaces, exact, impact, threshold};
//! let smooth = &builtin_surfaces()[0];
//! let scene = Scene::new(smooth, &SceneSpec::default()).unwrap();
//! let r = impact(&scene, 0.05, None).unwrap();
//! assert_eq!(r.outcome, Outcome::Rebound);
//! assert!((r.e - exact(&scene, 0.05).unwrap().e).abs() <= 1e-9);
//! let t = threshold(&scene, 1e-3, 1.0, 1e-6, Engine::Exact).unwrap();
//! assert!((t.v_crit - 0.0339417).abs() < 1e-7);
//! ```

#![warn(missing_docs)]

pub mod dynamics;
pub mod error;
pub mod input;
pub mod model;
pub mod numerics;
pub mod output;
pub mod studies;

pub use dynamics::exact::solve as exact;
pub use dynamics::{
    Engine, Impact, Limit, Method, Outcome, Run, Scene, SceneOptions, SceneSpec, SolverSettings,
    Terms, impact, impact_by,
};
pub use error::{Error, Result};
pub use input::{builtin_surfaces, load_surfaces};
pub use model::{Contact, Law, Surface};
pub use studies::{Threshold, sweep, threshold, velocities};
