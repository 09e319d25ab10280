//! Work-precision: error of e and h_min against the exact energy solution,
//! against run time, for every integrator and a range of tolerances.
//!
//! ```text
//! error_e     = |e_ode - e_ref|            error_h_min = |h_min,ode - h_min,ref|
//! reference   the exact energy solution; for a scene with rate-dependent terms (damping,
//!             viscoelastic summits), which has none, Dop853 at rtol 1e-14, atol 1e-16
//! wall_time_s = median over `repeats` timed runs (after one warm-up), table build excluded
//! ```
//! Adaptive methods run at rtol = atol = tol for tol = 1e-3 ... 1e-12 in
//! half-decade steps (plus 1e-13, which shows the floor set by the force table
//! and the exact solution's own tables); RK4 at fixed steps from 4 t_s down to
//! 4e-3 t_s (also in half decades).

use crate::dynamics::scene::MAX_VELOCITY;
use crate::dynamics::{
    Engine, Impact, Method, Outcome, Run, Scene, SolverSettings, StopRule, exact, impact, impact_by,
};
use crate::error::{Error, Param, Result, show};
use crate::studies::{Monitor, Quiet};
use std::time::Instant;

/// One point of the diagram (a row of `work-precision`: its fields are the columns).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Point {
    /// the integrator: `dop853`, `dopri5` or `rk4`
    pub solver: Method,
    /// rtol = atol for adaptive methods; the step for rk4 [1, or t_s for rk4]
    pub tolerance: f64,
    /// |e - e_ref| against the reference (column `reference`) \[1\]
    pub error_e: f64,
    /// |h_min - h_min,ref| \[sigma\]
    pub error_h_min: f64,
    /// median wall time of one impact \[s\] (table build excluded)
    pub wall_time_s: f64,
    /// right-hand-side evaluations
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// the run ended as the reference does (outcome and reversal count)
    pub outcome_matches: bool,
    /// what the errors are measured against: `exact` (the exact energy solution)
    /// or `ode rtol 1e-14` (Dop853 at rtol 1e-14, atol 1e-16: scenes with
    /// rate-dependent terms, which have no exact solution)
    pub reference: Reference,
}

/// What a work-precision diagram measures its errors against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Reference {
    /// the exact energy solution (scenes without rate-dependent terms)
    #[serde(rename = "exact")]
    Exact,
    /// Dop853 at rtol [`REFERENCE_RTOL`] and atol 1e-16 (rate-dependent terms)
    #[serde(rename = "ode rtol 1e-14")]
    Ode,
}

impl std::fmt::Display for Reference {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Reference::Exact => "the exact energy solution",
            Reference::Ode => "a reference ODE solution (Dop853, rtol 1e-14, atol 1e-16)",
        })
    }
}

/// The relative tolerance of the reference solution of a scene with
/// rate-dependent terms (atol = rtol / 100): the tightest the program
/// accepts, so errors below ~1e-13 are the reference's own.
pub const REFERENCE_RTOL: f64 = 1e-14;

impl Reference {
    /// The reference of `scene`'s diagrams.
    pub fn of(scene: &Scene) -> Reference {
        if scene.is_conservative_between_reversals() {
            Reference::Exact
        } else {
            Reference::Ode
        }
    }

    /// Its solution of `scene` at `velocity`.
    fn solve(self, scene: &Scene, velocity: f64) -> Result<Impact> {
        match self {
            Reference::Exact => impact_by(scene, velocity, Engine::Exact),
            Reference::Ode => {
                let tight = scene.with_solver(SolverSettings {
                    method: Method::Dop853,
                    rtol: REFERENCE_RTOL,
                    atol: REFERENCE_RTOL / 100.0,
                    ..scene.spec().solver
                })?;
                impact(&tight, velocity, None)
            }
        }
    }
}

/// Tolerances 1e-3 ... 1e-13 in half decades.
pub fn tolerances() -> Vec<f64> {
    (0..=20)
        .map(|k| 10f64.powf(-3.0 - 0.5 * k as f64))
        .collect()
}

/// RK4 steps 4 ... 4e-3 (units of t_s) in half decades.
pub fn rk4_steps() -> Vec<f64> {
    (0..=6).map(|k| 4.0 * 10f64.powf(-0.5 * k as f64)).collect()
}

/// A configuration whose run failed (e.g. RK4 past its step limit), with the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// the integrator
    pub solver: Method,
    /// its tolerance or step
    pub tolerance: f64,
    /// why it failed
    pub reason: String,
}

/// The most timed runs per configuration (49 configurations are measured).
pub const MAX_REPEATS: i64 = 1000;

/// Checks the number of timed runs per configuration: 1 to [`MAX_REPEATS`].
pub fn check_repeats(repeats: i64) -> Result<usize> {
    if !(1..=MAX_REPEATS).contains(&repeats) {
        return Err(crate::error::Error::invalid(
            crate::error::Param::Repeats,
            repeats,
            &format!("must be in [1, {MAX_REPEATS}]"),
        ));
    }
    Ok(repeats as usize)
}

/// Measures every configuration on `scene` at `velocity` against its
/// [`Reference`]. A configuration that fails to integrate is reported in the
/// second list, not as a point.
pub fn measure(scene: &Scene, velocity: f64, repeats: usize) -> Result<(Vec<Point>, Vec<Failure>)> {
    measure_by(scene, velocity, repeats, &Quiet)
}

/// The number of configurations [`measure`] times (its units of progress).
pub fn configurations_count() -> u64 {
    configurations().len() as u64
}

/// As [`measure`]; `monitor` sees each configuration timed (one unit per
/// configuration, [`configurations_count`] in all) and can stop the work
/// between two of them.
pub fn measure_by(
    scene: &Scene,
    velocity: f64,
    repeats: usize,
    monitor: &dyn Monitor,
) -> Result<(Vec<Point>, Vec<Failure>)> {
    if repeats == 0 {
        return Err(Error::invalid(Param::Repeats, 0, "must be >= 1"));
    }
    let kind = Reference::of(scene);
    let reference = kind.solve(scene, velocity)?;
    if reference.outcome != Outcome::Rebound {
        let by = match kind {
            Reference::Exact => "exact solution",
            Reference::Ode => "reference solution",
        };
        return Err(Error::invalid(
            Param::Velocity,
            show(velocity),
            &format!(
                "the slider does not come back at this speed ({by}: {} after {} reversals), so e = 0 for every solver and its error measures nothing: choose a speed above the sticking threshold",
                reference.outcome, reference.reversals
            ),
        ));
    }
    let mut points = Vec::new();
    let mut failures = Vec::new();
    for solver in configurations() {
        if monitor.cancelled() {
            return Err(Error::Interrupted);
        }
        let tolerance = if solver.method == Method::Rk4 {
            solver.step
        } else {
            solver.rtol
        };
        let s = scene.with_solver(solver)?;
        match time_one(&s, velocity, repeats, (&reference, kind), tolerance) {
            Ok(p) => points.push(p),
            Err(e) if !e.is_input_error() => failures.push(Failure {
                solver: solver.method,
                tolerance,
                reason: e.to_string(),
            }),
            Err(e) => return Err(e),
        }
        monitor.step();
    }
    Ok((points, failures))
}

/// Every solver setting measured, in the diagram's order.
fn configurations() -> Vec<SolverSettings> {
    let mut configs: Vec<SolverSettings> = Vec::new();
    for method in [Method::Dopri5, Method::Dop853] {
        for tol in tolerances() {
            configs.push(SolverSettings {
                method,
                rtol: tol,
                atol: tol,
                // unused by the adaptive methods; the default passes the check
                ..SolverSettings::default()
            });
        }
    }
    for step in rk4_steps() {
        configs.push(SolverSettings {
            method: Method::Rk4,
            step,
            ..SolverSettings::default()
        });
    }
    configs
}

/// One configuration: the warm-up run is the measured result, then `repeats` timed runs.
fn time_one(
    scene: &Scene,
    velocity: f64,
    repeats: usize,
    (reference, kind): (&Impact, Reference),
    tolerance: f64,
) -> Result<Point> {
    let first = impact(scene, velocity, None)?;
    let mut times: Vec<f64> = (0..repeats)
        .map(|_| {
            let t = Instant::now();
            let r = impact(scene, velocity, None);
            let dt = t.elapsed().as_secs_f64();
            r.map(|_| dt)
        })
        .collect::<Result<_>>()?;
    times.sort_by(f64::total_cmp);
    Ok(Point {
        solver: scene.spec().solver.method,
        tolerance,
        error_e: (first.e - reference.e).abs(),
        error_h_min: (first.h_min - reference.h_min).abs(),
        wall_time_s: times[times.len() / 2],
        n_eval: first.stats.n_eval,
        n_steps: first.stats.n_steps,
        outcome_matches: first.outcome == reference.outcome
            && first.reversals == reference.reversals,
        reference: kind,
    })
}

/// One row of the accuracy calibration: at target `accuracy` (rtol =
/// accuracy / ACCURACY_PER_RTOL), the worst and median |e - e_exact| over the speeds given.
/// (A row of `work-precision --calibrate`: its fields are the columns.)
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Calibration {
    /// the target |e - e_exact| \[1\] (`--accuracy`)
    pub accuracy: f64,
    /// the Dop853 rtol it picks \[1\] (atol = rtol / 100)
    pub rtol: f64,
    /// the largest |e - e_exact| over the rebounds \[1\]
    pub worst_error_e: f64,
    /// the median |e - e_exact| \[1\]
    pub median_error_e: f64,
    /// rebounds compared
    pub rebounds: usize,
    /// runs whose outcome or reversal count differed from the exact solution's
    pub mismatches: usize,
}

/// The speeds of the calibration: 150 geometric ones from 0.3 v_c to
/// [`MAX_VELOCITY`], the fastest impact the program accepts, and 50 in
/// (v_c, 1.01 v_c], where e ~ sqrt(v - v_c) is most sensitive.
pub fn calibration_speeds(v_c: f64) -> Vec<f64> {
    let (lo, hi) = (0.3 * v_c, MAX_VELOCITY);
    let wide = (0..150).map(|i| lo * (hi / lo).powf(i as f64 / 149.0));
    let near = (1..=50).map(|i| v_c * (1.0 + 1e-2 * (i as f64 / 50.0).powi(2)));
    wide.chain(near).collect()
}

/// Dop853 at rtol = accuracy / ACCURACY_PER_RTOL, atol = rtol / 100: the
/// calibration's rule taken straight, also below the accuracy that
/// `Solver::for_accuracy` promises, to show where the promise would fail.
fn calibration_solver(accuracy: f64) -> SolverSettings {
    let rtol = accuracy / crate::dynamics::solver::ACCURACY_PER_RTOL;
    SolverSettings {
        rtol,
        atol: rtol / 100.0,
        ..SolverSettings::default()
    }
}

/// Checks [`SolverSettings::for_accuracy`] on `scene` (conservative) at every target
/// in `accuracies`, over [`calibration_speeds`] around the exact v_c.
pub fn calibrate(scene: &Scene, accuracies: &[f64]) -> Result<Vec<Calibration>> {
    use rayon::prelude::*;
    scene.require_conservative("the calibration")?;
    let v_c =
        crate::studies::threshold(scene, 1e-4, 10.0, 1e-9, crate::dynamics::Engine::Exact)?.v_crit;
    let speeds = calibration_speeds(v_c);
    let reference = speeds
        .iter()
        .map(|&v| exact::solve(scene, v))
        .collect::<Result<Vec<_>>>()?;
    accuracies
        .iter()
        .map(|&accuracy| {
            let s = scene.with_solver(calibration_solver(accuracy))?;
            let runs = speeds
                .par_iter()
                .map(|&v| impact(&s, v, None))
                .collect::<Result<Vec<_>>>()?;
            let mismatches = runs
                .iter()
                .zip(&reference)
                .filter(|(r, x)| r.outcome != x.outcome || r.reversals != x.reversals)
                .count();
            let mut errors: Vec<f64> = runs
                .iter()
                .zip(&reference)
                .filter(|(r, _)| r.outcome == Outcome::Rebound)
                .map(|(r, x)| (r.e - x.e).abs())
                .collect();
            errors.sort_by(f64::total_cmp);
            Ok(Calibration {
                accuracy,
                rtol: s.spec().solver.rtol,
                worst_error_e: errors.last().copied().unwrap_or(0.0),
                median_error_e: errors.get(errors.len() / 2).copied().unwrap_or(0.0),
                rebounds: errors.len(),
                mismatches,
            })
        })
        .collect()
}

/// One row of the bearing runs' calibration ([`calibrate_contacts`]): at
/// target `accuracy`, over every contact that left the zone (e_k = v_out,k /
/// |v_in,k| at the zone's edge), e_k against two exact references:
/// ```text
/// given its entry   e_k - e_exact(v_in,k)     the contact's own error: what --accuracy promises
/// in the exact run  e_k - e_k,exact           adds e's sensitivity to its entry speed times the
///                   = (e_k - e_exact(v_in,k)) + e_exact'(v) (v_in,k - v_in,k,exact)
/// ```
/// v_in,k carries the run's error so far (its relative error grows from
/// contact to contact), and e = 0 at the sticking threshold v_c with
/// e ~ sqrt(v - v_c) above it, so e' is unbounded there: the last rebound
/// before the slider sticks (e_k of a few percent) can be off by many A in
/// the exact run while its own error is far below A (docs/MODEL.md section 14).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactCalibration {
    /// the target (`--accuracy`) \[1\]
    pub accuracy: f64,
    /// the Dop853 rtol it picks \[1\] (atol = rtol / 100)
    pub rtol: f64,
    /// the largest |e_k - e_exact(v_in,k)|, the exact e of a contact entered
    /// at the ODE's own v_in,k ([`EntryReference`]) \[1\]
    pub worst_error_given_entry: f64,
    /// the median of the same \[1\]
    pub median_error_given_entry: f64,
    /// contacts whose entry speed no exact run from h0 reaches
    /// ([`EntryReference::e`]: none), left out of the two above
    pub unreached: usize,
    /// contacts in the two above: every contact of every ODE run that left
    /// the zone, less the unreached (runs that differ from the exact run's
    /// outcome or counts included: the reference needs only the entry)
    pub checked_given_entry: usize,
    /// the largest |v_in,k - v_in,k,exact| / |v_in,k,exact|: the run's error
    /// in the entry speeds \[1\]
    pub worst_entry_error: f64,
    /// the largest |e_k - e_k,exact| \[1\]
    pub worst_error_e_k: f64,
    /// the median |e_k - e_k,exact| \[1\]
    pub median_error_e_k: f64,
    /// the largest |e_k - e_k,exact| |v_in,k| / v_in: the error in the
    /// speeds themselves, which e_k divides by |v_in,k| \[1\]
    pub worst_scaled_error_e_k: f64,
    /// where the worst |e_k - e_k,exact| is: (scene's index, speed [m/s], k)
    pub worst_at: (usize, f64, usize),
    /// contacts compared with the exact run's (in runs with its outcome and counts)
    pub contacts: usize,
    /// runs whose outcome, contact or reversal count differed from the exact run's
    pub mismatches: usize,
}

/// The exact e of one contact of a bearing run entered at a given speed:
/// the first contact of an exact run from the start gap h0 whose impact
/// speed V' reaches the zone's edge h_c at that speed. At zeta_b = 0 the
/// flight conserves energy, so with 2 dU = v_in,1^2 - V^2 read off the
/// exact run at the calibration speed V (its first entry speed v_in,1),
/// V'^2 = v_in,k^2 - 2 dU. The run stops at its second reversal (the top of
/// the flight after the contact), so it costs one contact.
pub struct EntryReference {
    /// the scene, its runs stopped at the second reversal
    capped: Scene,
    /// 2 dU = v_in,1^2 - V^2 (dimensionless)
    two_du: f64,
}

impl EntryReference {
    /// The reference of `scene`'s runs from the exact run `reference` at `velocity` [m/s]
    /// (None when that run has no contact).
    pub fn new(scene: &Scene, velocity: f64, reference: &Run) -> Result<Option<EntryReference>> {
        let Some(first) = reference.contacts.first() else {
            return Ok(None);
        };
        let spec = crate::SceneSpec {
            max_reversals: 2,
            ..scene.spec().clone()
        };
        let big_v = velocity / scene.velocity_scale();
        Ok(Some(EntryReference {
            capped: Scene::new(scene.surface(), &spec)?,
            two_du: first.v_in * first.v_in - big_v * big_v,
        }))
    }

    /// The exact e of a contact entered at `v_in_k` (dimensionless, < 0);
    /// None when no run from h0 enters at that speed (V'^2 <= 0) or its
    /// first contact does not leave the zone before the second reversal.
    pub fn e(&self, v_in_k: f64) -> Result<Option<f64>> {
        let v2 = v_in_k * v_in_k - self.two_du;
        if v2 <= 0.0 {
            return Ok(None);
        }
        let run = exact::solve(&self.capped, v2.sqrt() * self.capped.velocity_scale())?;
        Ok(run
            .contacts
            .first()
            .map(|c| c.v_out / -c.v_in)
            .filter(|e| e.is_finite()))
    }
}

/// Checks [`SolverSettings::for_accuracy`]'s rtol on bearing runs (each
/// scene with a bearing at zeta_b = 0 and elastic asperities, the exact
/// engine's domain) at every target in `accuracies`: every contact's e_k of
/// every scene at every speed in `speeds` [m/s] against the exact e of a
/// contact entered at the same speed ([`EntryReference`]) and against the
/// exact run's.
pub fn calibrate_contacts(
    scenes: &[Scene],
    speeds: &[f64],
    accuracies: &[f64],
) -> Result<Vec<ContactCalibration>> {
    use rayon::prelude::*;
    let runs: Vec<(usize, f64)> = (0..scenes.len())
        .flat_map(|i| speeds.iter().map(move |&v| (i, v)))
        .collect();
    let reference = runs
        .par_iter()
        .map(|&(i, v)| exact::solve(&scenes[i], v))
        .collect::<Result<Vec<_>>>()?;
    let entries = runs
        .par_iter()
        .zip(&reference)
        .map(|(&(i, v), x)| EntryReference::new(&scenes[i], v, x))
        .collect::<Result<Vec<_>>>()?;
    accuracies
        .iter()
        .map(|&accuracy| {
            let solver = calibration_solver(accuracy);
            let tuned = scenes
                .iter()
                .map(|s| s.with_solver(solver))
                .collect::<Result<Vec<_>>>()?;
            let odes = runs
                .par_iter()
                .map(|&(i, v)| crate::dynamics::walk(&tuned[i], v, StopRule::Flight, None))
                .collect::<Result<Vec<_>>>()?;
            // |e_k - e_exact(v_in,k)| for every contact that left the zone (None: unreached)
            let given: Vec<Vec<Option<f64>>> = odes
                .par_iter()
                .zip(&entries)
                .map(|(ode, entry)| {
                    ode.contacts
                        .iter()
                        .filter(|o| !o.v_out.is_nan())
                        .map(|o| {
                            let Some(entry) = entry else { return Ok(None) };
                            let e = entry.e(o.v_in)?;
                            Ok(e.map(|e| (o.v_out / -o.v_in - e).abs()))
                        })
                        .collect::<Result<Vec<_>>>()
                })
                .collect::<Result<Vec<_>>>()?;
            let unreached = given.iter().flatten().filter(|e| e.is_none()).count();
            let mut given: Vec<f64> = given.into_iter().flatten().flatten().collect();
            given.sort_by(f64::total_cmp);
            let mut worst_entry_error: f64 = 0.0;
            let mut mismatches = 0;
            // (|de_k|, |de_k| |v_in,k| / v_in, scene, speed, k)
            let mut errors: Vec<(f64, f64, usize, f64, usize)> = Vec::new();
            for ((&(i, v), ode), x) in runs.iter().zip(&odes).zip(&reference) {
                let same = (ode.outcome, ode.contacts.len(), ode.reversals)
                    == (x.outcome, x.contacts.len(), x.reversals);
                if !same {
                    mismatches += 1;
                    continue;
                }
                let v_in = v / scenes[i].velocity_scale();
                for (k, (o, c)) in ode.contacts.iter().zip(&x.contacts).enumerate() {
                    if c.v_out.is_nan() || o.v_out.is_nan() {
                        continue;
                    }
                    worst_entry_error = worst_entry_error.max((o.v_in / c.v_in - 1.0).abs());
                    let de = (o.v_out / -o.v_in - c.v_out / -c.v_in).abs();
                    errors.push((de, de * -c.v_in / v_in, i, v, k + 1));
                }
            }
            errors.sort_by(|a, b| a.0.total_cmp(&b.0));
            let worst = errors.last().copied().unwrap_or((0.0, 0.0, 0, 0.0, 0));
            Ok(ContactCalibration {
                accuracy,
                rtol: solver.rtol,
                checked_given_entry: given.len(),
                worst_error_given_entry: given.last().copied().unwrap_or(0.0),
                median_error_given_entry: given.get(given.len() / 2).copied().unwrap_or(0.0),
                unreached,
                worst_entry_error,
                worst_error_e_k: worst.0,
                median_error_e_k: errors.get(errors.len() / 2).map_or(0.0, |e| e.0),
                worst_scaled_error_e_k: errors.iter().map(|e| e.1).fold(0.0, f64::max),
                worst_at: (worst.2, worst.3, worst.4),
                contacts: errors.len(),
                mismatches,
            })
        })
        .collect()
}
