//! With and without the lubricant meniscus (the main job's comparison,
//! docs/MODEL.md, the lubricant meniscus): on each surface of the scenes
//! table that has a film (t > 0), the first scene on it with elastic (or
//! viscoelastic) summits, swept over [`SPEEDS`] and its sticking threshold
//! found, without the meniscus and with the default one.
//!
//! ```text
//! per surface:  e(v) and W_m(v) with, e(v) without; v_c with and without (ODE; exact where it applies)
//! ratio:        W_m / W_l at h_min = 0 = (1 + cos theta) gamma_L I_1(-t_m0) / (gamma I_1(0)):
//!               the meniscus's work against gamma's pull-off work on a bounce from the
//!               mean summit plane, the number that says how much the film matters
//! ```

use super::monitor::Monitor;
use super::sweep::{sweep, velocities};
use super::threshold::{self, DEFAULT_V_HI, DEFAULT_V_LO, Threshold};
use crate::dynamics::{Engine, Impact, Scene, SceneSpec, impact};
use crate::error::Result;
use crate::model::meniscus::Meniscus;
use crate::model::{Asperity, Surface};

/// The sweep: lowest and highest speed [m/s], points (geometric).
pub const SPEEDS: (f64, f64, usize) = (0.01, 10.0, 37);

/// The speeds quoted in the summary [m/s].
pub const QUOTED: [f64; 3] = [0.2, 0.5, 1.0];

/// One scene, with or without the meniscus: its sweep, quoted impacts and thresholds.
#[derive(Debug, Clone)]
pub struct Case {
    /// the scene
    pub scene: Scene,
    /// one impact per speed of [`SPEEDS`]
    pub sweep: Vec<Impact>,
    /// impacts at [`QUOTED`]
    pub quoted: Vec<Impact>,
    /// the ODE threshold
    pub ode: Threshold,
    /// the exact solution's threshold (scenes without rate-dependent terms)
    pub exact: Option<Threshold>,
}

/// One surface with and without the meniscus.
#[derive(Debug, Clone)]
pub struct SurfaceCase {
    /// the scene's name in the scenes table
    pub name: String,
    /// without the meniscus
    pub without: Case,
    /// with the default meniscus
    pub with: Case,
}

impl SurfaceCase {
    /// The surface.
    pub fn surface(&self) -> &Surface {
        self.with.scene.surface()
    }

    /// W_m / W_l at h_min = 0 (module documentation), from the law's closed
    /// forms; `None` without the LJ adhesion (no W_l).
    pub fn ratio_at_0(&self) -> Option<f64> {
        let law = self.with.scene.elastic();
        let w_l = law.pull_off_work_direct(0.0);
        (w_l > 0.0).then(|| law.meniscus_work_direct(0.0) / w_l)
    }

    /// v_c with / v_c without - 1 (ODE), NaN where either did not converge.
    pub fn v_c_change(&self) -> f64 {
        self.with.ode.v_crit / self.without.ode.v_crit - 1.0
    }
}

/// The comparison: one case per surface with a film.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// in the order of the scenes table
    pub surfaces: Vec<SurfaceCase>,
    /// the meniscus's constants
    pub meniscus: Meniscus,
}

/// Runs the comparison on `rows` (scene name, surface, inputs): the first
/// row of each surface with a film and elastic summits, swept over `speeds`
/// (lowest, highest, points; [`SPEEDS`] in the main job), thresholds to
/// `rel_tol`. `None` when no row qualifies.
pub fn compare(
    rows: &[(String, Surface, SceneSpec)],
    speeds: (f64, f64, usize),
    rel_tol: f64,
    monitor: &dyn Monitor,
) -> Result<Option<Comparison>> {
    let (lo, hi, n) = speeds;
    let vs = velocities(lo, hi, n, true)?;
    let meniscus = Meniscus::default();
    let mut surfaces: Vec<SurfaceCase> = Vec::new();
    for (name, surface, spec) in rows {
        let taken = surfaces.iter().any(|c| c.surface().name == surface.name);
        if taken || surface.t <= 0.0 || spec.asperity != Asperity::Elastic {
            continue;
        }
        let case = |m: Option<Meniscus>| -> Result<Case> {
            let scene = Scene::new(
                surface,
                &SceneSpec {
                    meniscus: m,
                    ..spec.clone()
                },
            )?;
            let label = if m.is_some() { "with" } else { "without" };
            monitor.begin(&format!("{name}: {label} the meniscus"), vs.len() as u64);
            let swept = sweep(&scene, &vs, monitor);
            monitor.end();
            let quoted = QUOTED
                .iter()
                .map(|&v| impact(&scene, v, None))
                .collect::<Result<Vec<_>>>()?;
            let (lo, hi) = (DEFAULT_V_LO, DEFAULT_V_HI);
            let ode = threshold::threshold(&scene, lo, hi, rel_tol, Engine::Ode)?;
            let exact = if scene.is_conservative_between_reversals() {
                Some(threshold::threshold(
                    &scene,
                    lo,
                    hi,
                    rel_tol,
                    Engine::Exact,
                )?)
            } else {
                None
            };
            Ok(Case {
                sweep: swept?,
                quoted,
                ode,
                exact,
                scene,
            })
        };
        surfaces.push(SurfaceCase {
            name: name.clone(),
            without: case(None)?,
            with: case(Some(meniscus))?,
        });
    }
    Ok((!surfaces.is_empty()).then_some(Comparison { surfaces, meniscus }))
}

impl Comparison {
    /// The surface whose v_c the meniscus raises most (relative), if any converged.
    pub fn moves_most(&self) -> Option<&SurfaceCase> {
        self.surfaces
            .iter()
            .filter(|c| c.v_c_change().is_finite())
            .max_by(|a, b| a.v_c_change().total_cmp(&b.v_c_change()))
    }
}
