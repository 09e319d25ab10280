//! What DOP853 alone costs on the air bearing's free flight (docs/MODEL.md
//! section 14, "What it costs"): the bare damped oscillator
//! h'' = -w^2 (h - d_f) - 2 zeta w h' in the integrator's units of the
//! 500 kHz, 1500 um^2 scene (one period = 1506 t_s, d_f = 26.4 sigma), at
//! the tolerances of `--accuracy 1e-8` (rtol 1e-11, atol 1e-13) and
//! the solver as gwimpact sets it (`gwimpact::dynamics::dop853`), from a
//! reversal at d_f - X, over 10 periods in one run. No contact, no
//! adhesion, no step cap: the steps are the solver's own, and they are the
//! floor of what a bearing run's free flight can cost at that tolerance.

use gwimpact::dynamics::dop853;
use ode_solvers::{SVector, System};

type State = SVector<f64, 2>;

/// The damped oscillator about `d_f` with w^2 = `w2` and damping `c` = 2 zeta w.
struct Oscillator {
    w2: f64,
    c: f64,
    d_f: f64,
}

impl System<f64, State> for Oscillator {
    fn system(&self, _t: f64, y: &State, dy: &mut State) {
        dy[0] = y[1];
        dy[1] = -self.w2 * (y[0] - self.d_f) - self.c * y[1];
    }
}

/// Accepted steps a period over 10 periods from a swing of amplitude `x` sigma.
fn steps_a_period(x: f64) -> f64 {
    let period = 1506.0346;
    let w = 2.0 * std::f64::consts::PI / period;
    let osc = Oscillator {
        w2: w * w,
        c: 2.0 * 0.05 * w,
        d_f: 26.4,
    };
    let y0 = State::new(26.4 - x, 0.0);
    let mut solver = dop853(
        osc,
        (0.0, 10.0 * period),
        y0,
        (1e-11, 1e-13),
        (f64::INFINITY, 0.0),
        100_000,
    );
    let stats = solver.integrate().unwrap();
    f64::from(stats.accepted_steps) / 10.0
}

#[test]
fn the_bare_bearing_oscillator_costs_dop853_over_20_steps_a_period_at_accuracy_1e_8() {
    // The error estimate is held to rtol |y| component by component; the
    // oscillator's errors are in phase with h - d_f and h', so the count
    // depends on the swing only weakly (through atol and d_f). Measured:
    // 19.4 a period at 2 sigma, 23.5 at 20 sigma. A bearing run's flight
    // adds about 2 a period: each reversal ends a stroke, and the part of
    // the step past it is taken again from the located reversal. The
    // target of 20 is below the 20-sigma swing's own cost: it cannot be met
    // at this tolerance by the legs' bookkeeping (caps, restarts, error
    // scales), only by integrating something smoother than h itself.
    let small = steps_a_period(2.0);
    let large = steps_a_period(20.0);
    eprintln!(
        "bare oscillator at rtol 1e-11: {small} steps a period at 2 sigma, {large} at 20 sigma"
    );
    assert!(large > 20.0 && large < 26.0, "{large}");
    assert!(small > 17.0 && small < large, "{small} {large}");
}
