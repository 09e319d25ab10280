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
//! surfaces  Surface (eta, R, sigma, gamma, K, Y, eps, nu) -> groups A0, B0, R0, eps0   model/surface.rs, input/surfaces.rs
//! summit    Hertz P = d^1.5, the LJ adhesion g(u), elastic-plastic summits            model/summit/
//! force     f(h, v; branch, h_m), a Law: f_load = A0 R0^-1/2 I_1.5 - (8/3) pi A0 B0 G,  model/force/, model/gw/
//!           f_unload = f_load - 2 pi A0 B0 I_0 (elastic); plastic: + the yielded summits' correction
//! scene     SceneOptions -> SceneSpec -> Scene::new validates once, owns the Law        dynamics/options.rs, scene.rs
//!           h'' = f(h, h'; branch, h_m) - p - c_d h'   in tau = t / t_s, h = d / sigma
//! impact    Run: the ODE (strokes, reversals, the stick rule) or the exact energy       dynamics/strokes.rs, exact/
//!           solution; Impact::of: e = V_out/V_in, e_energy = sqrt(W_r/W_d), e_paper    dynamics/impact.rs
//! studies   sweep, threshold (v_c), map, fit, work-precision, the main job, validate    studies/
//! outputs   CSV rows, atomic files, SVG figures, tables, summary.md                     output/
//! ```
//!
//! # Architecture
//!
//! One library and a thin binary (`main.rs`, `cmd/`: flags in, files out). The
//! folders follow the chain; each imports only the folders above it in this
//! list (and `error.rs`, shared by all), and no file imports another through a
//! parent's `mod.rs` or in a circle:
//!
//! ```text
//! numerics/     tools that know no physics
//!   quadrature.rs, chebyshev.rs, hermite.rs, roots.rs   Gauss-Legendre; piecewise Chebyshev tables;
//!                                                       the quintic Hermite of a step; Illinois roots
//! model/        what a surface is and the force it puts on the slider (dimensionless)
//!   surface.rs        Surface: raw inputs, validation, groups
//!   summit/           one summit: adhesion.rs (g, Gam, Lam), plastic.rs (Kogut-Etsion, Thornton)
//!   coefficients.rs   the force's three terms: Hertz, adhesion, pull-off
//!   gw/               the GW integrals: integrals.rs (I_n, G, Psi), tables.rs (their Chebyshev tables),
//!                     generated/universal.rs (stored node values, made by examples/universal_nodes.rs)
//!   force/            the force on the slider: law.rs (the Law interface, Branch, Contact,
//!                     ExactMethod), elastic.rs, plastic/ (mod.rs, correction.rs, table.rs),
//!                     potential.rs (the elastic potentials of the exact engine); mod.rs chooses a law
//!   quasi_static.rs   the paper's works W_d*, W_l*, W_r*, e_paper, W_p*
//!   validity.rs       the CEB yield check
//! dynamics/     one impact
//!   params.rs         SCENE_PARAMS and Param: the parameters' names, flags, units, help (imports
//!                     nothing; error.rs re-exports Param and Naming)
//!   options.rs        SceneOptions: the inputs as front ends give them, the accuracy rule; what
//!                     each parameter sets and its check (SceneParam::value, check)
//!   scene.rs          SceneSpec (resolved inputs, their ranges) -> Scene (validated, its scales once)
//!   solver.rs         Method and SolverSettings
//!   run.rs            Run (both engines), Timing, Outcome, Limit, Stats, TracePoint
//!   integrator.rs     the ode_solvers adapter: right-hand side, solout events, controller
//!   events.rs         event location on a step: quintic bracket, Newton polish
//!   stroke_walk.rs    the walk both engines share: stroke to stroke, the stick rule, the stays,
//!                     the end of the run; StrokeEngine, one stroke of an engine
//!   strokes.rs        Simulator: the ODE's strokes, reversals located, contact time
//!   exact/            the exact energy solution: mod.rs (potentials, table bounds), pieces.rs,
//!                     walk.rs (its stroke engine), march.rs (laws with history)
//!   impact.rs         impact(), impact_by(), Engine; Impact::of(scene, v, run)
//! input/        what the user gives: csv_table.rs (strict reader), surfaces.rs, scenes.rs (SceneRecord)
//! studies/      many impacts
//!   monitor.rs        Monitor: progress and cancellation
//!   sweep.rs, threshold.rs, work_precision.rs, series.rs, claims.rs
//!   map/              v_c or e over two parameters: axes.rs, spec.rs, file.rs (files, resume), merge.rs
//!   fit/              parameters fitted to measured e(v): data.rs, params.rs, spec.rs, model.rs, solve.rs, stats.rs
//!   plastic_comparison.rs, main_job.rs   the main job's studies
//!   validation/       `validate`: references.rs, sphere.rs, dynamics.rs, laws.rs (one Check each)
//! output/       what gets written
//!   csv.rs, files.rs  the CSV writer and number formats; atomic writes
//!   rows/             one serde row per table, derived from the domain types: impact.rs, scene.rs,
//!                     threshold.rs, tables.rs, map.rs, trace.rs
//!   plot/             panels.rs (line charts), axis.rs, heatmap/ (mod.rs, map.rs, contours.rs)
//!   figures/ (a file per figure), impact_figure/ (mod.rs, trace.rs, title.rs)   the figures
//!   text.rs, summary.rs, job.rs   terminal tables, summary.md, the main job's files
//!   validation.rs     the outputs of `validate`
//! ```
//! (A module's unit tests, `tests.rs` or `mod tests`, may use all of it.)
//!
//! A library user needs only the root: `use gwimpact::{Scene, SceneOptions,
//! SceneSpec, builtin_surfaces, impact, exact, sweep, threshold}`. A new asperity law is one module behind [`Law`] and one arm in
//! [`model::force::law_of`] (see `tests/toy_law.rs`, a law added from outside).
//! A scene-wide force beside the law (the preload, the damper) is one
//! [`dynamics::SceneTerm`], added with [`Scene::with_term`], and a run that
//! does not end at the start gap is [`dynamics::walk`] with a
//! [`dynamics::StopRule`] (see `tests/scene_term.rs`, a spring added from
//! outside and run to a horizon).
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
//!
//! # The repository around the crate
//!
//! ```text
//! cases/      surfaces.csv (Table 1, built in), scenes.csv (the main job's scenes, built in;
//!             add a row to add a scene), extreme.csv, rough.csv (a 5 nm rms surface for
//!             the elastic-plastic laws)
//! tests/      cli_<command>.rs: the bad-input suite and outputs of each subcommand, on the
//!             harness in tests/common/; one file per library subject; docs.rs and columns.rs
//!             keep the README and docs/ in step with the code
//!   data/     the mpmath references and the scripts that make them; ode_solvers_golden.txt
//!             (what the crates.io ode_solvers gives, for tests/vendored_ode_solvers.rs)
//!   golden/   the golden outputs (tests/golden/README.md says where each came from)
//! benches/    criterion benchmarks and the SciPy peer script
//! docs/       the model (MODEL.md), the user pages (commands, columns, results, laws, maps,
//!             performance, python, validation) and the figures
//! examples/   Python examples; universal_nodes.rs (makes model/gw/generated/universal.rs)
//! python/     the Python package (PyO3) over this library
//! vendor/     ode_solvers 0.6.2 under its own licence, with a speed patch (vendor/README.md)
//! ```
//!
//! # How it works
//!
//! The numerical methods, in brief (docs/MODEL.md has every equation):
//!
//! - **Force law** (`src/model/force/`, `src/model/gw/`, `src/numerics/chebyshev.rs`):
//!   the GW integrals I_n and the adhesion convolutions G and Psi by graded
//!   Gauss-Legendre quadrature (proven against 40-digit mpmath values to 1e-12,
//!   `tests/gw_integrals.rs`; measured worst case 5.4e-14), tabulated per surface on
//!   \[-40, 40\] as piecewise Chebyshev interpolants (width 0.5, degree 13; each piece
//!   built on first use) and deep in contact on \[-1000, -40\] (width 8, interpolating
//!   the series), with closed asymptotic series beyond, so any h is covered. Table error
//!   against quadrature: below 1e-10 of max(|f|, adhesion scale) everywhere
//!   (`tests/force_table.rs`; measured ~4e-15).
//! - **Strokes and events** (`src/dynamics/strokes.rs`, `events.rs`, `integrator.rs`):
//!   each stroke on one branch is one ode_solvers run in dimensionless time; `solout`
//!   stops on the step where v changes sign (or h reaches h0); a quintic Hermite through
//!   (h, v, a) brackets the event, Newton with short re-integrations polishes it; the
//!   stick rule picks the next branch (`stroke_walk.rs`, the exact engine's too). Every accepted step is checked against the energy
//!   (the exact work integral of the force table; with damping the state also carries the
//!   damper's work): a step whose energy error exceeds 10 times what its tolerances allow
//!   is redone at a third of its size. This catches the rare step that Dop853's error
//!   estimate accepts far too long (its 5th-order part nearly cancels), which on the
//!   outward stroke from deep contact had put e off by up to 4 times the accuracy asked.
//! - **Exact solution** (`src/dynamics/exact/`, potentials in
//!   `src/model/force/potential.rs`): the kinetic energy as a function of h on each
//!   branch, from the energy tables; table pieces are passed or decided by bounds from
//!   their coefficients and roots refined by Newton (marching and bisection past |h| = 40
//!   and for the sphere); no time stepping. It agrees with the ODE on outcome, reversal
//!   count, e and h_min (`tests/simulate.rs`, `tests/threshold.rs`, `tests/extreme.rs`).
//! - **Sphere contact**: steps are cut where the sphere touches (h = 0), where its force
//!   has a kink (Hertz) and a jump (pull-off), and it has its own force scale K sqrt(R)
//!   sigma^1.5, so tolerances mean the same as for the GW ensemble.
//! - **Damping**: an overdamped slider creeps towards the edge of the stick region with v
//!   -> 0 and no sign change; below 1e-9 of the speed and force scales it is at rest and
//!   the stick rule (with the damper holding the residual force) decides. A time limit
//!   reached before the slider has touched the disk is an input error (`max-time` too
//!   short), not a capture.
//! - **Stiffness**: ode_solvers' stiffness test is switched off deliberately (`n_stiff =
//!   u32::MAX`). This is a one-degree-of-freedom oscillator: its fastest scale, the
//!   contact period, must be resolved for accuracy anyway, so the stability-limited step
//!   is the accuracy-limited step. Runaway work is bounded by a step limit per stroke (an
//!   error), the reversal limit and the time limit (both reported as `captured`).
//! - **Validity** (`src/model/validity.rs`): the CEB yield interference (99.4 sigma for
//!   the smooth HDI) and the fraction of contacting summits past it at h_min are in every
//!   row; a warning goes to stderr when at least one summit yields.
//! - **Extreme scenes** (`cases/extreme.csv`, `tests/extreme.rs`): 1e-5 to 10 m/s (past
//!   yield), a 1 ug slider on 1 mm^2 (stiff), gamma = 0, 10x gamma, start gaps from 0.8
//!   nm to 1 um, sigma from 0.05 to 5 nm, R from 0.5 to 100 um, eps 0.2 to 0.6 nm, sphere
//!   contact, heavy damping, a preload, a reversal limit and a start gap inside contact
//!   (a clear error).
//!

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
