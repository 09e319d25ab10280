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

use crate::error::{Error, Result};
use crate::exact;
use crate::force::ForceLaw;
use crate::impact::simulate;
use crate::scene::{Method, Scene, Solver};
use serde::Serialize;
use std::time::Instant;

/// One point of the diagram.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Point {
    pub solver: String,
    /// rtol = atol for adaptive methods; the step (units of t_s) for rk4
    pub tolerance: f64,
    pub error_e: f64,
    pub error_h_min: f64,
    pub wall_time_s: f64,
    pub n_eval: u64,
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
    pub solver: String,
    pub tolerance: f64,
    pub reason: String,
}

/// Measures every configuration on `scene` (which must be conservative). A
/// configuration that fails to integrate is reported in the second list, not
/// as a point.
pub fn measure(
    scene: &Scene,
    law: &ForceLaw,
    repeats: usize,
) -> Result<(Vec<Point>, Vec<Failure>)> {
    if !scene.is_conservative_between_reversals() {
        return Err(Error::invalid(
            "damping",
            format!("{:?}", scene.terms.damping),
            "work-precision needs the exact solution, which rate-dependent terms exclude",
        ));
    }
    if repeats == 0 {
        return Err(Error::invalid("repeats", 0, "must be >= 1"));
    }
    let reference = exact::solve(&law.energy(), &scene.dimless(), scene.max_reversals);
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
    let mut points = Vec::new();
    let mut failures = Vec::new();
    for solver in configs {
        let tolerance = if solver.method == Method::Rk4 {
            solver.step
        } else {
            solver.rtol
        };
        match time_one(scene, law, solver, repeats, &reference, tolerance) {
            Ok(p) => points.push(p),
            Err(e) if !e.is_input_error() => failures.push(Failure {
                solver: solver.method.to_string(),
                tolerance,
                reason: e.to_string(),
            }),
            Err(e) => return Err(e),
        }
    }
    Ok((points, failures))
}

/// One configuration: the warm-up run is the measured result, then `repeats` timed runs.
fn time_one(
    scene: &Scene,
    law: &ForceLaw,
    solver: Solver,
    repeats: usize,
    reference: &exact::ExactRun,
    tolerance: f64,
) -> Result<Point> {
    let s = Scene {
        solver,
        ..scene.clone()
    };
    let first = simulate(&s, law, None)?;
    let mut times: Vec<f64> = (0..repeats)
        .map(|_| {
            let t = Instant::now();
            let r = simulate(&s, law, None);
            let dt = t.elapsed().as_secs_f64();
            r.map(|_| dt)
        })
        .collect::<Result<_>>()?;
    times.sort_by(f64::total_cmp);
    Ok(Point {
        solver: solver.method.to_string(),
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

/// The log-log diagram: error of e against run time, one line per solver.
pub fn figure(points: &[Point], title: &str) -> Result<String> {
    use crate::plot::{Panel, Series, Style, render_svg};
    let mut names: Vec<&str> = Vec::new();
    for p in points {
        if !names.contains(&p.solver.as_str()) {
            names.push(&p.solver);
        }
    }
    let series = |pick: fn(&Point) -> f64| -> Vec<Series> {
        names
            .iter()
            .map(|n| Series {
                label: n.to_string(),
                points: points
                    .iter()
                    .filter(|p| p.solver == *n)
                    .map(|p| (p.wall_time_s, pick(p)))
                    .collect(),
                style: Style::LinePoints,
                colour: None,
            })
            .collect()
    };
    let panels = [
        Panel {
            title: format!("{title}: error of e"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|e - e_exact| [-]".into(),
            series: series(|p| p.error_e),
            log_x: true,
            log_y: true,
            markers: vec![],
        },
        Panel {
            title: format!("{title}: error of h_min"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|h_min - h_min,exact| [sigma]".into(),
            series: series(|p| p.error_h_min),
            log_x: true,
            log_y: true,
            markers: vec![],
        },
    ];
    render_svg(&panels, 2)
}
