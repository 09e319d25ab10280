//! The main job's bearing scene (docs/MODEL.md section 14): the smooth HDI on
//! a linear 500 kHz air bearing with A_n = 1.5e-9 m^2 (the touchdown study's
//! bearing and area), dropped at 0.01 to 0.2 m/s. In that range the slider
//! flies after k contacts and sticks at its k-th in alternating bands, k
//! rising from 1 to 8 (so flies, stuck and runs of several contacts all
//! occur); its transitions are those of `gwimpact threshold --surface smooth
//! --area 1.5e-9 --bearing-frequency 5e5 --v-lo 0.01 --v-hi 0.2`.
//!
//! ```text
//! scan        : SCAN_POINTS speeds, geometric in [V_LO, V_HI] (the sweep with the bearing)
//! transitions : studies::transitions over [V_LO, V_HI] to TRANSITION_TOL
//! without     : today's v_c (the d0 definition: first bounce, from the start gap)
//!               of the same scene without the bearing, studies::threshold
//! shown       : three traced runs of the scan: the slowest that flies after
//!               at least 3 contacts, the first stuck above it, and the one
//!               with the most contacts (bouncing ranks first: still going at
//!               the horizon), for the spacing-time figure
//! ```

use super::Regime;
use super::monitor::Monitor;
use super::series::SweepSeries;
use super::sweep::{sweep, velocities};
use super::threshold::{self, DEFAULT_V_HI, DEFAULT_V_LO, Threshold};
use super::transitions::{Transitions, transitions};
use crate::dynamics::bearing::DEFAULT_DAMPING_RATIO;
use crate::dynamics::{
    BearingSpec, Engine, Flight, Impact, Scene, SceneSpec, Stay, StopRule, TracePoint, walk,
};
use crate::error::Result;
use crate::model::Surface;

/// The surface of the scene (Table 1's smooth HDI).
pub const SURFACE: &str = "smooth";

/// The nominal area [m^2] (the touchdown study's, Lee and Polycarpou's 1500 um^2).
pub const AREA: f64 = crate::studies::touchdown::job::AREA;

/// The bearing frequency \[Hz\] (linear, default damping ratio 0.05).
pub const FREQUENCY: f64 = 5e5;

/// The speed range [m/s].
pub const V_LO: f64 = 0.01;
/// Its upper end [m/s].
pub const V_HI: f64 = 0.2;

/// Speeds of the scan.
pub const SCAN_POINTS: usize = 200;

/// The relative width of each transition's final bracket.
pub const TRANSITION_TOL: f64 = 1e-4;

/// One traced run of the figure.
#[derive(Debug, Clone)]
pub struct Shown {
    /// appended to its legend label after its outcome and contacts (the
    /// run with the most contacts says whether any still bounces)
    pub note: &'static str,
    /// its first bounce's columns and its flight
    pub impact: Impact,
    /// its contacts
    pub contacts: Vec<Stay>,
    /// its trace
    pub trace: Vec<TracePoint>,
}

/// The bearing scene's results.
#[derive(Debug, Clone)]
pub struct BearingJob {
    /// the scene
    pub scene: Scene,
    /// the scan, one bearing run per speed
    pub scan: Vec<Impact>,
    /// the same, reduced for figures
    pub series: SweepSeries,
    /// every change of outcome in [V_LO, V_HI]
    pub transitions: Transitions,
    /// today's threshold of the same scene without the bearing
    pub without: Threshold,
    /// the three runs of the figure (fewer when the scan lacks one)
    pub shown: Vec<Shown>,
}

/// The scene's spec: the defaults with [`AREA`] and the bearing.
pub fn spec() -> SceneSpec {
    SceneSpec {
        area: AREA,
        bearing: Some(BearingSpec::linear(FREQUENCY, DEFAULT_DAMPING_RATIO)),
        ..SceneSpec::default()
    }
}

/// The study on the surface named [`SURFACE`] of `surfaces` (`None` without
/// it); `rel_tol` is the job's, for the threshold without the bearing.
pub fn study(
    surfaces: &[Surface],
    rel_tol: f64,
    monitor: &dyn Monitor,
) -> Result<Option<BearingJob>> {
    let Some(surface) = surfaces.iter().find(|s| s.name == SURFACE) else {
        return Ok(None);
    };
    let scene = Scene::new(surface, &spec())?;
    let vs = velocities(V_LO, V_HI, SCAN_POINTS, true)?;
    monitor.begin("bearing", vs.len() as u64);
    let scan = sweep(&scene, &vs, monitor);
    monitor.end();
    let scan = scan?;
    let found = transitions(&scene, V_LO, V_HI, TRANSITION_TOL, Engine::Ode, monitor)?;
    let plain = Scene::new(
        surface,
        &SceneSpec {
            bearing: None,
            ..spec()
        },
    )?;
    let without = threshold::threshold(&plain, DEFAULT_V_LO, DEFAULT_V_HI, rel_tol, Engine::Ode)?;
    let shown = chosen(&scan)
        .into_iter()
        .map(|(note, v)| {
            let mut trace = Vec::new();
            let run = walk(&scene, v, StopRule::Flight, Some(&mut trace))?;
            Ok(Shown {
                note,
                impact: Impact {
                    flight: Some(Flight::of(&scene, v, &run)),
                    ..Impact::of(&scene, v, &run)
                },
                contacts: run.contacts,
                trace,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let mut series = SweepSeries::new(SURFACE, &scan);
    series.about = scene.spec().differences().join(", ");
    Ok(Some(BearingJob {
        scene,
        series,
        scan,
        transitions: found,
        without,
        shown,
    }))
}

/// The run's class and contacts.
fn class(r: &Impact) -> (Option<Regime>, usize) {
    (Regime::of(r), r.flight.as_ref().map_or(0, |f| f.contacts))
}

/// The speeds of the figure's runs with their legend notes (see the module's note).
fn chosen(scan: &[Impact]) -> Vec<(&'static str, f64)> {
    let mut out = Vec::new();
    let flies = scan
        .iter()
        .position(|r| class(r).0 == Some(Regime::Flies) && class(r).1 >= 3);
    if let Some(i) = flies {
        out.push(("", scan[i].velocity));
        if let Some(r) = scan[i..].iter().find(|r| class(r).0 == Some(Regime::Stuck)) {
            out.push(("", r.velocity));
        }
    }
    let most = scan
        .iter()
        .max_by_key(|r| (class(r).0 == Some(Regime::Bouncing), class(r).1));
    if let Some(r) = most {
        let note = if class(r).0 == Some(Regime::Bouncing) {
            " (still bouncing at the horizon)"
        } else {
            " (the most)"
        };
        if !out.iter().any(|&(_, v)| v == r.velocity) {
            out.push((note, r.velocity));
        }
    }
    out
}

impl BearingJob {
    /// Runs of the scan with each outcome, in [`Regime::ALL`] order (those with none left out).
    pub fn outcomes(&self) -> Vec<(Regime, usize)> {
        Regime::ALL
            .into_iter()
            .map(|g| {
                (
                    g,
                    self.scan
                        .iter()
                        .filter(|r| Regime::of(r) == Some(g))
                        .count(),
                )
            })
            .filter(|&(_, n)| n > 0)
            .collect()
    }

    /// The fewest and most contacts over the scan.
    pub fn contacts_range(&self) -> (usize, usize) {
        let c = self.scan.iter().map(|r| class(r).1);
        (c.clone().min().unwrap_or(0), c.max().unwrap_or(0))
    }
}
