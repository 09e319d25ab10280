//! The vendored DOP853's nodes c_12 = c_13 = 1 (vendor/README.md): the
//! crates.io ode_solvers 0.6.2 table has 0.0 there and so evaluates stage 12
//! at x instead of x + h. Every gwimpact right-hand side is autonomous (the
//! ramp carries its time as a state), so this moves no gwimpact number
//! (tests/vendored_ode_solvers.rs passes unchanged); it matters to a
//! right-hand side that reads its time argument.
//!
//! Two such problems with closed solutions, at rtol 1e-12, each with a clock
//! state c' = 1 beside it (the closed solution is compared at the clock's
//! end value).

use ode_solvers::{Dop853, OutputType, System, Vector2};

/// y' = 7 t^6, y(0) = 0: y = t^7.
struct Power;
impl System<f64, Vector2<f64>> for Power {
    fn system(&self, t: f64, _y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        dy[0] = 7.0 * t.powi(6);
        dy[1] = 1.0;
    }
}

/// y' = y + t, y(0) = 1: y = 2 e^t - t - 1.
struct Linear;
impl System<f64, Vector2<f64>> for Linear {
    fn system(&self, t: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        dy[0] = y[0] + t;
        dy[1] = 1.0;
    }
}

/// (y, clock) at the end of a run from 0 to `t_end` at rtol 1e-12, atol 1e-14.
fn end_state<S: System<f64, Vector2<f64>>>(system: S, y0: f64, t_end: f64) -> (f64, f64) {
    // sparse output (every accepted step, as gwimpact runs it): the last
    // point is the step that ends at t_end
    let mut solver = Dop853::from_param(
        system,
        0.0,
        t_end,
        t_end,
        Vector2::new(y0, 0.0),
        1e-12,
        1e-14,
        0.9,
        0.0,
        0.333,
        6.0,
        t_end,
        0.0,
        100_000,
        0,
        OutputType::Sparse,
    );
    solver.integrate().expect("the run completes");
    let y = solver.y_out().last().expect("an output point");
    (y[0], y[1])
}

#[test]
fn a_time_dependent_right_hand_side_keeps_the_methods_accuracy() {
    // the error allowed: a thousand times rtol (the local tolerance summed
    // over the run's steps, and rounding); the old nodes miss by far more
    let (y, t) = end_state(Power, 0.0, 2.0);
    let exact = t.powi(7);
    assert!(
        (y - exact).abs() <= 1e-9 * exact,
        "t^7 at {t}: {y} against {exact}"
    );
    let (y, t) = end_state(Linear, 1.0, 1.0);
    let exact = 2.0 * t.exp() - t - 1.0;
    assert!(
        (y - exact).abs() <= 1e-9 * exact,
        "at {t}: {y} against {exact}"
    );
}
