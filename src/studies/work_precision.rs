//! Work-precision: error of e and h_min against the exact energy solution,
//! against run time, for every integrator and a range of tolerances.
//!
//! ```text
//! error_e     = |e_ode - e_exact|          error_h_min = |h_min,ode - h_min,exact|
//! wall_time_s = median over `repeats` timed runs (after one warm-up), table build excluded
//! ```
//! Adaptive methods run at rtol = atol = tol for tol = 1e-3 ... 1e-12 in
//! half-decade steps (plus 1e-13, which shows the floor set by the force table
//! and the exact solution's own tables); RK4 at fixed steps from 4 t_s down to
//! 4e-3 t_s (also in half decades).

use crate::dynamics::{ExactRun, Method, Outcome, Scene, Solver, exact, impact};
use crate::error::{Error, Param, Result, show};
use std::time::Instant;

/// One point of the diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// the integrator
    pub solver: Method,
    /// rtol = atol for adaptive methods; the step (units of t_s) for rk4
    pub tolerance: f64,
    /// |e - e_exact|
    pub error_e: f64,
    /// |h_min - h_min,exact| \[sigma\]
    pub error_h_min: f64,
    /// median wall time of one impact \[s\]
    pub wall_time_s: f64,
    /// right-hand-side evaluations
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// the run ended as the exact solution does
    pub outcome_matches: bool,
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

/// Measures every configuration on `scene` at `velocity` (the scene must be
/// conservative). A configuration that fails to integrate is reported in the
/// second list, not as a point.
pub fn measure(scene: &Scene, velocity: f64, repeats: usize) -> Result<(Vec<Point>, Vec<Failure>)> {
    scene.require_conservative("work-precision")?;
    if repeats == 0 {
        return Err(Error::invalid(Param::Repeats, 0, "must be >= 1"));
    }
    let reference = exact::solve(scene, velocity)?;
    if reference.outcome != Outcome::Rebound {
        return Err(Error::invalid(
            Param::Velocity,
            show(velocity),
            &format!(
                "the slider does not come back at this speed (exact solution: {} after {} reversals), so e = 0 for every solver and its error measures nothing: choose a speed above the sticking threshold",
                reference.outcome, reference.reversals
            ),
        ));
    }
    let mut points = Vec::new();
    let mut failures = Vec::new();
    for solver in configurations() {
        let tolerance = if solver.method == Method::Rk4 {
            solver.step
        } else {
            solver.rtol
        };
        let s = scene.with_solver(solver)?;
        match time_one(&s, velocity, repeats, &reference, tolerance) {
            Ok(p) => points.push(p),
            Err(e) if !e.is_input_error() => failures.push(Failure {
                solver: solver.method,
                tolerance,
                reason: e.to_string(),
            }),
            Err(e) => return Err(e),
        }
    }
    Ok((points, failures))
}

/// Every solver setting measured, in the diagram's order.
fn configurations() -> Vec<Solver> {
    let mut configs: Vec<Solver> = Vec::new();
    for method in [Method::Dopri5, Method::Dop853] {
        for tol in tolerances() {
            configs.push(Solver {
                method,
                rtol: tol,
                atol: tol,
                step: 0.0,
            });
        }
    }
    for step in rk4_steps() {
        configs.push(Solver {
            method: Method::Rk4,
            step,
            ..Solver::default()
        });
    }
    configs
}

/// One configuration: the warm-up run is the measured result, then `repeats` timed runs.
fn time_one(
    scene: &Scene,
    velocity: f64,
    repeats: usize,
    reference: &ExactRun,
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
    })
}
