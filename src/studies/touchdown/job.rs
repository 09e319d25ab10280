//! The main job's touchdown study: the three built-in surfaces (those of
//! the job's surfaces table) on a stated bearing and contact area, their
//! folds and curves, and one slow ramp of the smooth surface against its
//! quasi-static loop (docs/MODEL.md section 15).

use super::ramp::{self, Protocol, RampRun, RampSpec};
use super::{CurvePoint, Folds, balance, curves, folds};
use crate::dynamics::bearing::DEFAULT_DAMPING_RATIO;
use crate::dynamics::{BearingSpec, Scene, SceneSpec};
use crate::error::Result;
use crate::input::builtin_surfaces;
use crate::model::Surface;

/// The study's nominal area [m^2] (Lee and Polycarpou's 1500 um^2,
/// docs/MODEL.md section 14: where the bearing and the interface are of a size).
pub const AREA: f64 = 1.5e-9;

/// The study's bearing frequency \[Hz\] (linear, the default 1.6 mg slider:
/// k_b = 1.58e7 N/m).
pub const FREQUENCY: f64 = 5e5;

/// The ramp's rate [m/s]: slow enough that the dynamic touchdown and
/// takeoff are within 0.5 % of the hysteresis of the folds (4.5e-3 on the
/// smooth surface), at about 0.03 s of the job's time (14,127 steps).
pub const RAMP_RATE: f64 = 1e-5;

/// The surface whose ramp the job runs.
pub const RAMP_SURFACE: &str = "smooth";

/// Spacings per branch and part of the curves.
const POINTS: usize = 400;

/// One surface of the study.
#[derive(Debug, Clone)]
pub struct Case {
    /// its scene (the defaults, with [`AREA`] and the bearing)
    pub scene: Scene,
    /// its folds
    pub folds: Folds,
    /// its equilibrium curves
    pub curves: Vec<CurvePoint>,
    /// its ramp at [`RAMP_RATE`] (the trace kept; [`RAMP_SURFACE`] only)
    pub ramp: Option<RampRun>,
}

/// The scene of `surface` in the study.
pub fn scene(surface: &Surface) -> Result<Scene> {
    let spec = SceneSpec {
        area: AREA,
        bearing: Some(BearingSpec::linear(FREQUENCY, DEFAULT_DAMPING_RATIO)),
        ..SceneSpec::default()
    };
    Scene::new(surface, &spec)
}

/// The study over the built-in surfaces found (by name) in `surfaces`, in
/// Table 1's order; empty when there are none.
pub fn study(surfaces: &[Surface]) -> Result<Vec<Case>> {
    let mut cases = Vec::new();
    for b in builtin_surfaces() {
        let Some(s) = surfaces.iter().find(|s| s.name == b.name) else {
            continue;
        };
        let scene = scene(s)?;
        let folds = folds(&scene)?;
        let curves = curves(&balance(&scene)?, &folds, POINTS, 1.0);
        let ramp = if s.name == RAMP_SURFACE {
            let spec = RampSpec {
                rate: RAMP_RATE,
                top: None,
                bottom: None,
            };
            let protocol = Protocol::new(&scene, &folds, &spec)?;
            Some(ramp::run(&scene, &folds, &protocol, true)?)
        } else {
            None
        };
        cases.push(Case {
            scene,
            folds,
            curves,
            ramp,
        });
    }
    Ok(cases)
}
