//! Elastic against elastic-plastic asperities on a rough surface (the main
//! job's comparison): the first scene's surface with rms summit
//! height [`ROUGH_SIGMA`] (yield starts at everyday speeds there), start gap
//! [`ROUGH_START_GAP`], swept over [`SPEEDS`] under the elastic and the
//! Kogut-Etsion law, with and without adhesion, and quoted at [`QUOTED`].
//!
//! ```text
//! per case (law x adhesion): sweep e(v), plastic work W_p(v) at the first bounce
//! quoted:  e, W_p, pull-off work W_l at 0.3, 1, 3 m/s
//! ```

use super::monitor::Monitor;
use super::sweep::{sweep, velocities};
use crate::dynamics::{Impact, Scene, SceneSpec};
use crate::error::Result;
use crate::model::{Asperity, Surface};

/// The rough surface's rms summit height \[m\] (the Table 1 HDIs: 0.25-0.29 nm).
pub const ROUGH_SIGMA: f64 = 5e-9;

/// Its start gap \[m\] (8 sigma: the default 6.5 nm would be inside contact).
pub const ROUGH_START_GAP: f64 = 4e-8;

/// The sweep: lowest and highest speed [m/s], points (geometric).
pub const SPEEDS: (f64, f64, usize) = (0.03, 3.0, 40);

/// The speeds quoted in the summary [m/s].
pub const QUOTED: [f64; 3] = [0.3, 1.0, 3.0];

/// One law and adhesion setting: its scene, sweep and quoted impacts.
#[derive(Debug, Clone)]
pub struct Case {
    /// elastic or kogut-etsion, adhesion on or off
    pub scene: Scene,
    /// one impact per speed of [`SPEEDS`]
    pub sweep: Vec<Impact>,
    /// impacts at [`QUOTED`]
    pub quoted: Vec<Impact>,
}

/// The comparison: four cases (elastic and Kogut-Etsion, with and without adhesion).
#[derive(Debug, Clone)]
pub struct Comparison {
    /// the surface it is a variant of
    pub base: String,
    /// the rough surface
    pub surface: Surface,
    /// in the order elastic, KE with adhesion, then elastic, KE without
    pub cases: Vec<Case>,
}

/// The rough variant of `base` (its name with "-5nm" appended).
pub fn rough(base: &Surface) -> Surface {
    Surface {
        name: format!("{}-5nm", base.name),
        sigma: ROUGH_SIGMA,
        ..base.clone()
    }
}

/// Runs the comparison on the rough variant of `base` with the inputs of
/// `spec` (GW contact, its start gap replaced, no damping or preload), sweeping `speeds` (lowest,
/// highest, points; [`SPEEDS`] in the main job); `monitor` sees the sweeps.
pub fn compare(
    base: &Surface,
    spec: &SceneSpec,
    speeds: (f64, f64, usize),
    monitor: &dyn Monitor,
) -> Result<Comparison> {
    let surface = rough(base);
    let (lo, hi, n) = speeds;
    let vs = velocities(lo, hi, n, true)?;
    let mut cases = Vec::new();
    for adhesion in [true, false] {
        for asperity in [Asperity::Elastic, Asperity::KogutEtsion] {
            let scene = Scene::new(
                &surface,
                &SceneSpec {
                    contact: crate::model::Contact::Gw,
                    asperity,
                    adhesion,
                    start_gap: ROUGH_START_GAP,
                    // no rate-dependent or constant terms: the losses are then
                    // pull-off and plastic work alone
                    terms: Default::default(),
                    ..spec.clone()
                },
            )?;
            monitor.begin(&format!("{} {asperity}", surface.name), vs.len() as u64);
            let swept = sweep(&scene, &vs, monitor);
            monitor.end();
            let quoted = QUOTED
                .iter()
                .map(|&v| crate::dynamics::impact(&scene, v, None))
                .collect::<Result<Vec<_>>>()?;
            cases.push(Case {
                sweep: swept?,
                scene,
                quoted,
            });
        }
    }
    Ok(Comparison {
        base: base.name.clone(),
        surface,
        cases,
    })
}

impl Case {
    /// "kogut-etsion, adhesion" style label.
    pub fn label(&self) -> String {
        let s = self.scene.spec();
        let adhesion = if s.adhesion {
            "adhesion"
        } else {
            "no adhesion"
        };
        format!("{}, {adhesion}", s.asperity)
    }
}
