//! The ode_solvers adapter: the right-hand side of one stroke, the step
//! recorder and event detection in `solout`, and the solver call.
//!
//! ```text
//! y = (h, h', W_1 .. W_k, W_v),  y' = (h', f(h, h', branch) + sum_i F_i(h, h'), D_1 .. D_k, D_v)
//! ```
//! F_i are the scene's terms ([`SceneTerm`](super::terms::SceneTerm): the preload, the damper, ...),
//! added to the law's force in the scene's order. The state carries the work
//! each rate-dependent term has taken since the run's start, W_i' = D_i (the
//! damper's c_d h'^2; adaptive methods only), and with a rate-dependent law
//! the viscous work, W_v' = D_v (the power of [`Law::force_and_loss`]); with
//! neither, `y = (h, h')`. (A linear bearing's flight clear of the zone
//! carries the oscillation's constants instead: [`Osculating`].) So every accepted step of an adaptive
//! method is checked against the energy (see [`EnergyCheck`]); one that fails
//! is redone with a third of its size. The losses are reported too
//! ([`Losses`]).
//!
//! Stiffness detection of ode_solvers is switched off (`n_stiff = u32::MAX`):
//! this is a one-degree-of-freedom oscillator whose fastest time scale (the
//! contact period) has to be resolved for accuracy anyway, so the stability-
//! limited step is the accuracy-limited step. Runaway work is bounded instead by
//! a step limit per stroke (an error), the reversal limit and the time limit
//! (both reported as `captured`).

use super::osculating::Frame;
use super::run::Losses;
use super::solver::{Method, SolverSettings};
use super::terms::{Harmonic, Terms};
use crate::model::{Branch, Law};
use crate::numerics::hermite::{Quintic, Sample};
use nalgebra::{DefaultAllocator, Dim, OVector, SVector, allocator::Allocator};
use ode_solvers::dop_shared::{IntegrationError, Stats as OdeStats};
use ode_solvers::{Dop853, Dopri5, OutputType, Rk4, System};

/// Most accepted steps one stroke of an adaptive method may take before the
/// run is an error (its steps are set by accuracy, so the count needed to
/// reach the time limit is not known in advance; this bounds runaway work).
pub const MIN_STEPS_PER_STROKE: u32 = 200_000;

/// Most accepted steps one stroke from `tau0` may take. A fixed-step RK4 run
/// needs (tau_end - tau0) / step steps to reach the time limit `tau_end`, so
/// its limit follows the time limit (it is never the step count that ends an
/// RK4 run, only the time limit, reported as a capture); adaptive methods
/// keep [`MIN_STEPS_PER_STROKE`], past which the run is an error.
/// A law's [`Law::step_budget`] multiplies the adaptive methods' limit.
pub fn max_steps(solver: &SolverSettings, law: &dyn Law, tau0: f64, tau_end: f64) -> u32 {
    let steps = match solver.method {
        Method::Rk4 => ((tau_end - tau0).max(0.0) / solver.step + 1.0).ceil(),
        _ => 0.0,
    };
    let least = f64::from(MIN_STEPS_PER_STROKE) * law.step_budget();
    steps.max(least).clamp(0.0, f64::from(u32::MAX)) as u32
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

/// A step that fails the energy check is redone with this fraction of its size
/// (the local error of Dop853 falls by 3^9 ~ 2e4).
pub const REDO_SHRINK: f64 = 1.0 / 3.0;

/// Consecutive redos at one state before a step is accepted unchecked (a
/// bound on the work only: one redo has always been enough in the scans).
pub const MAX_REDOS: u32 = 8;

/// The energy check of an accepted step of an adaptive method
/// ([`Law::step_work`]). Between reversals 1/2 h'^2 - integral f dh + sum U_i + W
/// is conserved (f the rate-free force, U_i the conservative terms' potentials,
/// W the rate-dependent terms' and the viscous work, integrated with the
/// state), and the law's and the terms' works are exact (read off tables or
/// closed forms), so the step from p to s has the energy error
/// ```text
/// dE = 1/2 (v_s^2 - v_p^2) - integral_{h_p}^{h_s} f dh - sum_i (U_i(h_p) - U_i(h_s)) + (W_s - W_p)
/// ```
/// A step whose error meets the tolerances (|dh| <= sc_h, |dv| <= sc_v,
/// |dW| <= sc_W, as the error norm asks) has |dE| <~ |v| sc_v + |f| sc_h +
/// sc_W (f here without the conservative terms, whose work is exact); the
/// step is redone when |dE| exceeds [`EnergyCheck::FACTOR`] times that.
///
/// Why: Dop853's error estimate err5^2 / sqrt(err5^2 + 0.01 err3^2) can be
/// small by chance for a step far too long (its 5th-order part nearly
/// cancels at one step size). On the outward stroke from deep contact
/// towards the contact edge, where the force's length scale drops from |h|
/// to about one sigma, such steps were accepted with 1e2 to 3e3 times the
/// tolerance, and e, which depends on the path only through the energy, was
/// off by up to 4 times the accuracy asked.
#[derive(Debug, Clone, Copy)]
pub struct EnergyCheck {
    /// the solver's relative tolerance
    pub rtol: f64,
    /// the solver's absolute tolerance
    pub atol: f64,
}

impl EnergyCheck {
    /// |dE| allowed, in units of the energy error of a step at the tolerances
    /// (3 and 30 were tried: 3 redoes more steps for no gain, 30 lets 2x
    /// larger errors through).
    pub const FACTOR: f64 = 10.0;
}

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
    /// the scene's terms, their forces added in this order
    pub terms: &'a Terms,
    /// the rate-dependent ones whose work the state carries (none for Rk4)
    pub carried: &'a Terms,
    /// the law's force depends on the speed: the state carries its loss too
    pub viscous: bool,
    /// every work the state carries (the carried terms' and the viscous
    /// loss) is offset by this energy, the impact energy's scale, so that
    /// the solver's relative tolerance holds it to that scale rather than to
    /// its own size. Each solver run starts the works at 0, and measured
    /// against itself a work born at 0 has no tolerance: at the sphere's
    /// contact edge the viscous loss is born with a sqrt(delta) singularity
    /// and no step is ever short enough; a bearing run's damping work
    /// restarts at every leg of its flight, whose first steps the controller
    /// then rejected for the work's error alone (which feeds back into
    /// nothing: h and h' are held as before)
    pub work_scale: f64,
    /// -1 inward, +1 outward, 0 watches no reversal
    pub dir: f64,
    /// the start gap h0 on an outward stroke
    pub h_stop: Option<f64>,
    /// the sphere's contact edge, where the step is cut
    pub h_edge: Option<f64>,
    /// the edge of the GW contact zone: the run stops at the first accepted
    /// step that crosses it, so the caller can switch the step cap
    pub h_zone: Option<f64>,
    /// a bearing run's free-flight leg: the run stops at the first accepted
    /// step ending outside (lo, hi), so the caller can set the step cap to
    /// the new distance from the zone (`Simulator::flight_leg`)
    pub h_band: Option<(f64, f64)>,
    /// (|v|, |h''|) below which a damped slider counts as at rest
    pub rest: Option<(f64, f64)>,
    /// solout receives the derivative at the step's end (false for Rk4)
    pub dy_at_end: bool,
    /// the energy check of each accepted step, when the stroke is conservative
    pub energy: Option<EnergyCheck>,
    /// a linear bearing's free-flight leg: integrated in the oscillation's
    /// constants ([`Osculating`]), the bearing's work the `.1`-th carried
    /// term's (`None`: not carried, the bearing has no damping)
    pub osc: Option<(Harmonic, Option<usize>)>,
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
    /// the last run stopped because it left its free-flight band (`Stroke::h_band`)
    pub band_left: bool,
    /// right-hand-side evaluations made by solout itself (Rk4)
    pub extra_evals: u64,
    /// the last run stopped on a step that failed the energy check: its size
    /// (the step was not recorded; the caller redoes it shorter)
    pub redo: Option<f64>,
    /// consecutive redos at the current state
    pub redos_in_row: u32,
    /// steps redone after the energy check
    pub n_redone: u64,
    /// the work the state carries (the terms' and viscous) since the start of
    /// the current solver run, at `cur` (0 without either)
    pub w: f64,
    /// the losses since the stroke's start, at `cur`
    pub losses: Losses,
    /// the same at `prev`
    pub losses_prev: Losses,
    /// the same at the start of the current solver run
    pub losses_base: Losses,
    /// accepted steps of this stroke, when tracing
    pub keep: Option<Vec<Sample>>,
    /// when timing contact: the time with f > 0 over the accepted steps
    /// before the last one (prev, cur), which an event may still cut short
    /// ([`repulsive_span`]); the steps are summed as they come, none is kept
    pub repulsive: Option<f64>,
}

impl Recorder {
    /// A recorder starting at `start`, keeping the steps when `keep`, timing
    /// contact when `timing`.
    pub fn new(start: &Sample, keep: bool, timing: bool) -> Recorder {
        Recorder {
            prev: *start,
            cur: *start,
            event: None,
            zone_crossed: false,
            band_left: false,
            extra_evals: 0,
            redo: None,
            redos_in_row: 0,
            n_redone: 0,
            w: 0.0,
            losses: Losses::default(),
            losses_prev: Losses::default(),
            losses_base: Losses::default(),
            keep: keep.then(Vec::new),
            repulsive: timing.then_some(0.0),
        }
    }
}

impl Stroke<'_> {
    /// h'' at (h, h'): the law's force and the terms'.
    #[inline]
    pub(super) fn accel_of(&self, h: f64, v: f64) -> f64 {
        accel(self.law, self.terms, self.branch, self.h_m, h, v)
    }

    /// The first event in the step from `p` to `s`, if any.
    fn event_in(&self, p: &Sample, s: &Sample) -> Option<Watch> {
        if self.dir * s.v <= 0.0 && self.dir * p.v > 0.0 {
            return Some(Watch::Reversal);
        }
        // If both happen in one step, the earlier one wins (decided when locating).
        if let Some(h0) = self.h_stop
            && s.h >= h0
            && p.h < h0
        {
            return Some(Watch::Start);
        }
        // Strict sign change: a stroke restarted on the edge (h = edge exactly) does not re-trigger.
        if let Some(e) = self.h_edge
            && (s.h - e) * (p.h - e) < 0.0
        {
            return Some(Watch::Edge);
        }
        if let Some((v_rest, a_rest)) = self.rest
            && s.v.abs() <= v_rest
            && s.a.abs() <= a_rest
        {
            return Some(Watch::Rest);
        }
        None
    }

    /// The derivative of the state `y` = (h, h', W_1 .. W_k, [W_v]) into
    /// `dy`: h', h'', the carried terms' powers, the viscous power (when the
    /// law is rate-dependent: its force then comes from
    /// [`Law::force_and_loss`]).
    #[inline]
    fn derivative(&self, y: &[f64], dy: &mut [f64]) {
        let (h, v) = (y[0], y[1]);
        dy[0] = v;
        let k = self.carried.len();
        if self.viscous {
            let (f, loss) = self.law.force_and_loss(h, v, self.branch, self.h_m);
            dy[1] = add_terms(f, self.terms, h, v);
            dy[2 + k] = loss;
        } else {
            dy[1] = self.accel_of(h, v);
        }
        for (d, t) in dy[2..2 + k].iter_mut().zip(self.carried) {
            *d = t.power(h, v);
        }
    }

    /// The losses a state `y` carries (since the solver run's start).
    fn losses_of(&self, y: &[f64]) -> Losses {
        let k = self.carried.len();
        let mut losses = Losses::default();
        for (loss, w) in losses.terms[..k].iter_mut().zip(&y[2..2 + k]) {
            *loss = w - self.work_scale;
        }
        if self.viscous {
            losses.viscous = y[2 + k] - self.work_scale;
        }
        losses
    }

    /// True when the step from `p` to `s`, at whose end the carried work is
    /// `w_s` (`rec.w` at `p`), fails the energy check; false also where the
    /// law has no exact work for it (the step goes unchecked).
    fn energy_fails(&self, c: &EnergyCheck, p: &Sample, s: &Sample, w_s: f64) -> bool {
        let (lo, hi, sign) = if p.h <= s.h {
            (p.h, s.h, 1.0)
        } else {
            (s.h, p.h, -1.0)
        };
        let deepest = self.h_m.is_finite().then_some(self.h_m);
        let Some(work) = self.law.step_work(lo, hi, self.branch, deepest) else {
            return false;
        };
        let mut work = sign * work;
        for t in self.terms {
            if let Some(w) = t.work(p.h, s.h) {
                work += w;
            }
        }
        let de = 0.5 * (s.v - p.v) * (s.v + p.v) - work + (w_s - self.rec.w);
        let (v, h) = (s.v.abs().max(p.v.abs()), s.h.abs().max(p.h.abs()));
        // h'' without the conservative terms (whose work is exact)
        let unexact = |x: &Sample| {
            let mut a = x.a;
            for t in self.terms {
                if t.potential(x.h).is_some() {
                    a -= t.force(x.h, 0.0);
                }
            }
            a.abs()
        };
        let mut f = unexact(s).max(unexact(p));
        if self.viscous {
            // the work is the rate-free force's, which the viscous part may
            // nearly cancel in h'' (overdamped summits): its error scales with it
            let rate_free = |x: &Sample| self.law.force(x.h, 0.0, self.branch, self.h_m).abs();
            f = f.max(rate_free(p)).max(rate_free(s));
        }
        let scale = v * (c.atol + c.rtol * v)
            + f * (c.atol + c.rtol * h)
            + if !self.carried.is_empty() || self.viscous {
                // the works are held to rtol of the offset (`work_scale`)
                c.atol + c.rtol * (w_s.abs() + self.work_scale)
            } else {
                0.0
            };
        de.abs() > EnergyCheck::FACTOR * scale
    }

    /// What `solout` does with an accepted step to (`t`, `h`, `v`), where
    /// h'' = `a_end` (None: not passed by the solver) and the solver run's
    /// losses are `run_losses` (their sum the work the state carries):
    /// records it, or rejects it for the energy check; true stops the run (an
    /// event, the zone's edge, a redo).
    pub(super) fn on_step(
        &mut self,
        t: f64,
        h: f64,
        v: f64,
        a_end: Option<f64>,
        run_losses: Losses,
    ) -> bool {
        let w = run_losses.carried();
        let a = a_end.unwrap_or_else(|| {
            self.rec.extra_evals += 1;
            self.accel_of(h, v)
        });
        let s = Sample { tau: t, h, v, a };
        let p = self.rec.cur;
        let event = self.event_in(&p, &s);
        // An event's step is not checked: the event is polished by re-integration from p.
        if event.is_none()
            && let Some(c) = &self.energy
            && self.rec.redos_in_row < MAX_REDOS
            && self.energy_fails(c, &p, &s, w)
        {
            self.rec.redo = Some(t - p.tau);
            self.rec.redos_in_row += 1;
            self.rec.n_redone += 1;
            return true;
        }
        self.rec.redos_in_row = 0;
        if let Some(t) = self.rec.repulsive {
            // the step before is final now (before the first, (start, start) adds 0)
            let span = repulsive_span(
                self.law,
                self.terms,
                self.branch,
                self.h_m,
                &self.rec.prev,
                &p,
            );
            self.rec.repulsive = Some(t + span);
        }
        self.rec.prev = p;
        self.rec.cur = s;
        self.rec.w = w;
        self.rec.losses_prev = self.rec.losses;
        self.rec.losses = self.rec.losses_base.plus(&run_losses);
        if let Some(keep) = &mut self.rec.keep {
            keep.push(s);
        }
        self.rec.event = event;
        // No location needed: the leg ends on the accepted step, the next goes on from it.
        if let Some(z) = self.h_zone
            && self.rec.event.is_none()
            && (s.h - z) * (p.h - z) < 0.0
        {
            self.rec.zone_crossed = true;
        }
        if let Some((lo, hi)) = self.h_band
            && self.rec.event.is_none()
            && !(lo < s.h && s.h < hi)
        {
            self.rec.band_left = true;
        }
        self.rec.event.is_some() || self.rec.zone_crossed || self.rec.band_left
    }
}

/// The stroke with N = 2 + k (+ 1) states: (h, h', W_1 .. W_k, [W_v]).
impl<const N: usize> System<f64, SVector<f64, N>> for Stroke<'_> {
    #[inline]
    fn system(&self, _t: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        if N == 2 {
            // (h, h') alone: no loss carried, a rate-free law
            dy[0] = y[1];
            dy[1] = self.accel_of(y[0], y[1]);
        } else if N == 3 && !self.viscous {
            // (h, h', W): one carried term (the damped bearing, or the
            // damper) and a rate-free law, `derivative` without its general
            // path (the same operations, so the same bits)
            let (h, v) = (y[0], y[1]);
            dy[0] = v;
            if let [term] = self.terms {
                // the carried term is the scene's one term: its force and
                // power in one call, added as `accel` adds them
                let (f, power) = term.force_and_power(h, v);
                dy[1] = self.law.force(h, v, self.branch, self.h_m) + f;
                dy[2] = power;
            } else {
                dy[1] = self.accel_of(h, v);
                dy[2] = self.carried[0].power(h, v);
            }
        } else {
            self.derivative(y.as_slice(), dy.as_mut_slice());
        }
    }

    fn solout(&mut self, t: f64, y: &SVector<f64, N>, dy: &SVector<f64, N>) -> bool {
        let losses = if N == 2 {
            Losses::default()
        } else {
            self.losses_of(y.as_slice())
        };
        self.on_step(t, y[0], y[1], self.dy_at_end.then_some(dy[1]), losses)
    }
}

/// One stroke's flight leg in the osculating frame ([`Frame`]): the
/// stroke's right-hand side and recorder, seen through the frame, whose
/// state is (a + K, b + K, P + k K^2 / 2).
pub struct Osculating<'a> {
    /// the stroke (its law, terms, events and recorder)
    pub stroke: Stroke<'a>,
    /// the run's reference oscillation
    pub frame: Frame,
    /// the index of the bearing among the stroke's carried terms (`None`:
    /// not carried, it has no damping)
    pub slot: Option<usize>,
}

impl System<f64, SVector<f64, 3>> for Osculating<'_> {
    #[inline]
    fn system(&self, tau: f64, y: &SVector<f64, 3>, dy: &mut SVector<f64, 3>) {
        self.frame
            .derivative(tau, y, |h, v| self.stroke.accel_of(h, v), dy);
    }

    fn solout(&mut self, tau: f64, y: &SVector<f64, 3>, dy: &SVector<f64, 3>) -> bool {
        let (h, v, a) = self.frame.sample(tau, y, dy);
        let mut losses = Losses::default();
        if let Some(slot) = self.slot {
            losses.terms[slot] = self.frame.damper_work(h, v, y[2]);
        }
        self.stroke.on_step(tau, h, v, Some(a), losses)
    }
}

/// The time with f(h, branch) > 0 in the step from `p` to `q`: all of it,
/// none, or, where the sign changes, the part on the repulsive side of the
/// crossing, located on the step's quintic with f itself. f at a sample is
/// its h'' less the terms' forces (no new evaluation of the law).
pub fn repulsive_span(
    law: &dyn Law,
    terms: &Terms,
    branch: Branch,
    h_m: f64,
    p: &Sample,
    q: &Sample,
) -> f64 {
    let force = |s: &Sample| {
        let mut f = s.a;
        for t in terms {
            f -= t.force(s.h, s.v);
        }
        f
    };
    let (fp, fq) = (force(p), force(q));
    let dt = q.tau - p.tau;
    if fp > 0.0 && fq > 0.0 {
        dt
    } else if (fp > 0.0) != (fq > 0.0) {
        let s = Quintic::new(p, q).root(|h, v| law.force(h, v, branch, h_m));
        if fp > 0.0 { s * dt } else { (1.0 - s) * dt }
    } else {
        0.0
    }
}

/// h'' = f(h, h'; branch, h_m) + sum_i F_i(h, h').
#[inline]
pub fn accel(law: &dyn Law, terms: &Terms, branch: Branch, h_m: f64, h: f64, v: f64) -> f64 {
    add_terms(law.force(h, v, branch, h_m), terms, h, v)
}

/// f + sum_i F_i(h, v), summed in the terms' order.
#[inline]
fn add_terms(f: f64, terms: &Terms, h: f64, v: f64) -> f64 {
    let mut a = f;
    for t in terms {
        a += t.force(h, v);
    }
    a
}

/// Runs one solver from `start` to `tau_end` on `stroke`, steps at most
/// `h_max`; `h_first` is the first step to try (0: let the solver choose).
/// A stroke carries the work of its `carried` terms in its state (from 0 at
/// `start`; none for Rk4, which is not checked), a rate-dependent law's the
/// viscous work (Rk4 too).
pub fn integrate(
    solver: &SolverSettings,
    stroke: Stroke,
    start: &Sample,
    tau_end: f64,
    h_max: f64,
    h_first: f64,
) -> std::result::Result<OdeStats, IntegrationError> {
    // A leg that starts at the time limit has nothing to integrate: the
    // step before ended on the limit (the solver's last step is cut to it)
    // and crossed the zone's edge or left its band, which starts a new leg.
    // Given no span, the solver would not stop there: it ran on past the
    // limit, and an event's polish later met a step that ended before it
    // began (a panic in `clamp`).
    if start.tau >= tau_end {
        return Ok(OdeStats {
            num_eval: 0,
            accepted_steps: 0,
            rejected_steps: 0,
        });
    }
    let n_max = max_steps(solver, stroke.law, start.tau, tau_end);
    stroke.rec.w = 0.0;
    stroke.rec.losses_base = stroke.rec.losses;
    let run = Run {
        solver,
        t0: start.tau,
        tau_end,
        h_max,
        h_first,
        n_max,
    };
    if let Some((osc, slot)) = stroke.osc
        && solver.method != Method::Rk4
    {
        let (frame, y0) = Frame::start(osc, start.tau, start.h, start.v);
        return run.adaptive(
            Osculating {
                stroke,
                frame,
                slot,
            },
            y0,
        );
    }
    let (k, viscous, w0) = (stroke.carried.len(), stroke.viscous, stroke.work_scale);
    let n = 2 + k + usize::from(viscous);
    let y0 = |y: &mut [f64]| {
        y[0] = start.h;
        y[1] = start.v;
        // the works, offset (`Stroke::work_scale`)
        y[2..n].fill(w0);
    };
    if solver.method == Method::Rk4 {
        let end = tau_end.min(start.tau + solver.step * f64::from(n_max));
        let step = solver.step.min(end - start.tau);
        return match n {
            2 => Rk4::new(stroke, start.tau, state::<2>(y0), end, step).integrate(),
            _ => Rk4::new(stroke, start.tau, state::<3>(y0), end, step).integrate(),
        };
    }
    match n {
        2 => run.adaptive(stroke, state::<2>(y0)),
        3 => run.adaptive(stroke, state::<3>(y0)),
        4 => run.adaptive(stroke, state::<4>(y0)),
        5 => run.adaptive(stroke, state::<5>(y0)),
        _ => run.adaptive(stroke, state::<6>(y0)),
    }
}

/// A state of N components, zero but where `fill` sets them.
fn state<const N: usize>(fill: impl FnOnce(&mut [f64])) -> SVector<f64, N> {
    let mut y = SVector::<f64, N>::zeros();
    fill(y.as_mut_slice());
    y
}

/// The span and limits of one adaptive run.
struct Run<'s> {
    solver: &'s SolverSettings,
    t0: f64,
    tau_end: f64,
    h_max: f64,
    h_first: f64,
    n_max: u32,
}

impl Run<'_> {
    /// Dop853 or Dopri5 (with Hairer's controllers) from `y0`, sparse output.
    fn adaptive<D: Dim, S: System<f64, OVector<f64, D>>>(
        &self,
        stroke: S,
        y0: OVector<f64, D>,
    ) -> std::result::Result<OdeStats, IntegrationError>
    where
        OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
        DefaultAllocator: Allocator<D>,
    {
        let (rtol, atol) = (self.solver.rtol, self.solver.atol);
        let (t0, t1, h_max, h0, n) = (self.t0, self.tau_end, self.h_max, self.h_first, self.n_max);
        if self.solver.method == Method::Dopri5 {
            let c = DOPRI5;
            Dopri5::from_param(
                stroke,
                t0,
                t1,
                0.0,
                y0,
                rtol,
                atol,
                c.safety,
                c.beta,
                c.fac_min,
                c.fac_max,
                h_max,
                h0,
                n,
                u32::MAX,
                OutputType::Sparse,
            )
            .integrate()
        } else {
            dop853(stroke, (t0, t1), y0, (rtol, atol), (h_max, h0), n).integrate()
        }
    }
}

/// DOP853 as gwimpact runs it: Hairer's controller, sparse output, no
/// stiffness test (module documentation), from `y0` at `t0` to `t1` at
/// (`rtol`, `atol`), steps at most `h_max`, `h_first` the first to try (0:
/// the solver's own), at most `n_max` steps. The bench and the tests that
/// time the solver alone on a bare system build it here too.
pub fn dop853<D: Dim, S: System<f64, OVector<f64, D>>>(
    system: S,
    (t0, t1): (f64, f64),
    y0: OVector<f64, D>,
    (rtol, atol): (f64, f64),
    (h_max, h_first): (f64, f64),
    n_max: u32,
) -> Dop853<f64, OVector<f64, D>, S>
where
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
    DefaultAllocator: Allocator<D>,
{
    let c = DOP853;
    Dop853::from_param(
        system,
        t0,
        t1,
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
}

impl super::run::Stats {
    /// Adds the counters of one ode_solvers run.
    pub fn add(&mut self, s: &OdeStats) {
        self.n_eval += u64::from(s.num_eval);
        self.n_steps += u64::from(s.accepted_steps);
        self.n_rejected += u64::from(s.rejected_steps);
    }
}
