//! The ode_solvers adapter: the right-hand side of one stroke, the step
//! recorder and event detection in `solout`, and the solver call.
//!
//! ```text
//! y = (h, h'),  y' = (h', f(h, branch) - p - c_d h')
//! ```
//! Stiffness detection of ode_solvers is switched off (`n_stiff = u32::MAX`):
//! this is a one-degree-of-freedom oscillator whose fastest time scale (the
//! contact period) has to be resolved for accuracy anyway, so the stability-
//! limited step is the accuracy-limited step. Runaway work is bounded instead by
//! a step limit per stroke (an error), the reversal limit and the time limit
//! (both reported as `captured`).

use super::solver::{Method, SolverSettings};
use crate::model::{Branch, Law};
use crate::numerics::hermite::Sample;
use ode_solvers::dop_shared::{IntegrationError, Stats as OdeStats};
use ode_solvers::{Dop853, Dopri5, OutputType, Rk4, System, Vector2};

/// Most accepted steps one stroke of an adaptive method may take before the
/// run is an error (its steps are set by accuracy, so the count needed to
/// reach the time limit is not known in advance; this bounds runaway work).
pub const MIN_STEPS_PER_STROKE: u32 = 200_000;

/// Most accepted steps one stroke from `tau0` may take. A fixed-step RK4 run
/// needs (tau_end - tau0) / step steps to reach the time limit `tau_end`, so
/// its limit follows the time limit (it is never the step count that ends an
/// RK4 run, only the time limit, reported as a capture); adaptive methods
/// keep [`MIN_STEPS_PER_STROKE`], past which the run is an error.
pub fn max_steps(solver: &SolverSettings, tau0: f64, tau_end: f64) -> u32 {
    let steps = match solver.method {
        Method::Rk4 => ((tau_end - tau0).max(0.0) / solver.step + 1.0).ceil(),
        _ => 0.0,
    };
    steps.clamp(f64::from(MIN_STEPS_PER_STROKE), f64::from(u32::MAX)) as u32
}

/// The step-size controller of an adaptive method (order q of the error estimate):
/// `h_new / h = clamp(safety err^(-1/q) err_old^beta, fac_min, fac_max)`.
struct Controller {
    /// safety factor on the optimal step
    safety: f64,
    /// Lund stabilisation exponent (0: plain controller)
    beta: f64,
    /// smallest factor the step may shrink to in one rejection
    fac_min: f64,
    /// largest factor the step may grow by after one accepted step
    fac_max: f64,
}

/// Hairer's defaults for DOPRI5 (Hairer, Norsett, Wanner, Solving ODEs I, II.4).
const DOPRI5: Controller = Controller {
    safety: 0.9,
    beta: 0.04,
    fac_min: 0.2,
    fac_max: 10.0,
};

/// Hairer's defaults for DOP853 (no Lund stabilisation).
const DOP853: Controller = Controller {
    safety: 0.9,
    beta: 0.0,
    fac_min: 0.333,
    fac_max: 6.0,
};

/// What `solout` watches for.
#[derive(Clone, Copy)]
pub enum Watch {
    /// h' changes sign from the stroke's direction
    Reversal,
    /// h reaches the start gap moving out
    Start,
    /// h crosses the contact edge of the sphere
    Edge,
    /// |v| and |h''| below the rest thresholds (damped scenes only)
    Rest,
}

/// The right-hand side of one stroke, with the step recorder.
pub struct Stroke<'a> {
    /// the force law
    pub law: &'a dyn Law,
    /// the branch acting during the stroke
    pub branch: Branch,
    /// the deepest approach before the stroke (elastic-plastic laws)
    pub h_m: f64,
    /// p
    pub preload: f64,
    /// c_d
    pub damping: Option<f64>,
    /// -1 inward, +1 outward, 0 watches no reversal
    pub dir: f64,
    /// the start gap h0 on an outward stroke
    pub h_stop: Option<f64>,
    /// the sphere's contact edge, where the step is cut
    pub h_edge: Option<f64>,
    /// the edge of the GW contact zone: the run stops at the first accepted
    /// step that crosses it, so the caller can switch the step cap
    pub h_zone: Option<f64>,
    /// (|v|, |h''|) below which a damped slider counts as at rest
    pub rest: Option<(f64, f64)>,
    /// solout receives the derivative at the step's end (false for Rk4)
    pub dy_at_end: bool,
    /// what solout saw
    pub rec: &'a mut Recorder,
}

/// Steps seen by `solout`.
pub struct Recorder {
    /// the state at the start of the last accepted step
    pub prev: Sample,
    /// the state at its end
    pub cur: Sample,
    /// the first event seen
    pub event: Option<Watch>,
    /// the last run stopped because it crossed the contact zone's edge
    pub zone_crossed: bool,
    /// right-hand-side evaluations made by solout itself (Rk4)
    pub extra_evals: u64,
    /// accepted steps of this stroke, when tracing or timing contact
    pub keep: Option<Vec<Sample>>,
}

impl Recorder {
    /// A recorder starting at `start`, keeping the steps when `keep`.
    pub fn new(start: &Sample, keep: bool) -> Recorder {
        Recorder {
            prev: *start,
            cur: *start,
            event: None,
            zone_crossed: false,
            extra_evals: 0,
            keep: keep.then(Vec::new),
        }
    }
}

impl Stroke<'_> {
    #[inline]
    fn accel(&self, h: f64, v: f64) -> f64 {
        accel(
            self.law,
            self.branch,
            self.h_m,
            self.preload,
            self.damping,
            h,
            v,
        )
    }
}

impl System<f64, Vector2<f64>> for Stroke<'_> {
    #[inline]
    fn system(&self, _t: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = self.accel(y[0], y[1]);
    }

    fn solout(&mut self, t: f64, y: &Vector2<f64>, dy: &Vector2<f64>) -> bool {
        let a = if self.dy_at_end {
            dy[1]
        } else {
            self.rec.extra_evals += 1;
            self.accel(y[0], y[1])
        };
        let s = Sample {
            tau: t,
            h: y[0],
            v: y[1],
            a,
        };
        self.rec.prev = self.rec.cur;
        self.rec.cur = s;
        if let Some(keep) = &mut self.rec.keep {
            keep.push(s);
        }
        if self.dir * s.v <= 0.0 && self.dir * self.rec.prev.v > 0.0 {
            self.rec.event = Some(Watch::Reversal);
        }
        if let Some(h0) = self.h_stop
            && s.h >= h0
            && self.rec.prev.h < h0
        {
            // If both happen in one step, the earlier one wins (decided when locating).
            self.rec.event.get_or_insert(Watch::Start);
        }
        // Strict sign change: a stroke restarted on the edge (h = edge exactly) does not re-trigger.
        if let Some(e) = self.h_edge
            && (s.h - e) * (self.rec.prev.h - e) < 0.0
        {
            self.rec.event.get_or_insert(Watch::Edge);
        }
        if let Some((v_rest, a_rest)) = self.rest
            && s.v.abs() <= v_rest
            && s.a.abs() <= a_rest
        {
            self.rec.event.get_or_insert(Watch::Rest);
        }
        // No location needed: the leg ends on the accepted step, the next goes on from it.
        if let Some(z) = self.h_zone
            && self.rec.event.is_none()
            && (s.h - z) * (self.rec.prev.h - z) < 0.0
        {
            self.rec.zone_crossed = true;
        }
        self.rec.event.is_some() || self.rec.zone_crossed
    }
}

/// h'' = f(h, h'; branch, h_m) - p - c_d h'.
#[inline]
pub fn accel(
    law: &dyn Law,
    branch: Branch,
    h_m: f64,
    preload: f64,
    damping: Option<f64>,
    h: f64,
    v: f64,
) -> f64 {
    let mut a = law.force(h, v, branch, h_m) - preload;
    if let Some(c) = damping {
        a -= c * v;
    }
    a
}

/// Runs one solver from `start` to `tau_end` on `stroke`, steps at most
/// `h_max`; `h_first` is the first step to try (0: let the solver choose).
pub fn integrate(
    solver: &SolverSettings,
    stroke: Stroke,
    start: &Sample,
    tau_end: f64,
    h_max: f64,
    h_first: f64,
) -> std::result::Result<OdeStats, IntegrationError> {
    let y0 = Vector2::new(start.h, start.v);
    let (rtol, atol) = (solver.rtol, solver.atol);
    let n_max = max_steps(solver, start.tau, tau_end);
    match solver.method {
        Method::Dopri5 => {
            let c = DOPRI5;
            Dopri5::from_param(
                stroke,
                start.tau,
                tau_end,
                0.0,
                y0,
                rtol,
                atol,
                c.safety,
                c.beta,
                c.fac_min,
                c.fac_max,
                h_max,
                h_first,
                n_max,
                u32::MAX,
                OutputType::Sparse,
            )
            .integrate()
        }
        Method::Dop853 => {
            let c = DOP853;
            Dop853::from_param(
                stroke,
                start.tau,
                tau_end,
                0.0,
                y0,
                rtol,
                atol,
                c.safety,
                c.beta,
                c.fac_min,
                c.fac_max,
                h_max,
                h_first,
                n_max,
                u32::MAX,
                OutputType::Sparse,
            )
            .integrate()
        }
        Method::Rk4 => {
            let end = tau_end.min(start.tau + solver.step * f64::from(n_max));
            Rk4::new(stroke, start.tau, y0, end, solver.step.min(end - start.tau)).integrate()
        }
    }
}

impl super::run::Stats {
    /// Adds the counters of one ode_solvers run.
    pub fn add(&mut self, s: &OdeStats) {
        self.n_eval += u64::from(s.num_eval);
        self.n_steps += u64::from(s.accepted_steps);
        self.n_rejected += u64::from(s.rejected_steps);
    }
}
