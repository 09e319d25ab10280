//! The walk of strokes both engines share (docs/MODEL.md sections 4 and 6):
//! from the start gap on the loading branch, stroke after stroke, the stick
//! rule at each reversal, the stays in the contact zone, and the end of the
//! run by its stop rule or a limit.
//!
//! ```text
//! state = start (h0, V = -V_in), branch = Load
//! loop: engine.stroke(branch, h_m, state) -> its end, zone crossing, contact time, losses
//!   reversal (or rest): h_m, forces at rest F_load, F_unload (the law's and the terms')
//!       stick_rule(F_load, F_unload, slack) -> next branch from (h, 0) | stuck
//!       reversal limit -> captured
//!   edge (a kink of the sphere's force): go on on the same branch
//!   back at h0 moving out -> rebound;  time limit -> captured
//! ```
//!
//! A [`StrokeEngine`] integrates one stroke: the ODE (`strokes`) or
//! the exact solutions (`exact::walk`). The states are [`Sample`]s; the exact
//! solution has no time (its tau is NaN) and no acceleration to carry.

use super::certificate::{CELLS, highest_climb, nodes};
use super::run::{
    History, InterfaceLoss, Limit, Losses, Outcome, Run, Stay, StopRule, Stopped, TraceKind,
    stick_rule,
};
use super::scene::MIN_START_H0;
use crate::error::Result;
use crate::model::Branch;
use crate::model::Contact;
use crate::numerics::hermite::Sample;

/// The edge of the GW contact zone in h: where 1e-3 of the summits touch (no
/// start gap may be inside it). Above it the slider is in free flight and its
/// steps are capped (`strokes`' step cap).
pub const CONTACT_ZONE_H: f64 = MIN_START_H0;

/// The edge of the contact zone in h, where a [`Stay`](super::run::Stay) begins and ends (both
/// engines'): [`CONTACT_ZONE_H`] for the GW ensemble, the contact edge 0 for
/// the sphere.
pub(crate) fn zone_edge(contact: Contact) -> f64 {
    match contact {
        Contact::Gw => CONTACT_ZONE_H,
        Contact::Sphere => 0.0,
    }
}

/// What the walk asks of one stroke.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ask {
    /// where an outward stroke ends (h0 under [`StopRule::AtStart`])
    pub h_stop: Option<f64>,
    /// time its contact (the first bounce, or every stroke under [`StopRule::Horizon`])
    pub timing: bool,
    /// it is the first approach (no reversal yet): a time limit is an input error
    pub approach: bool,
}

/// How a stroke ended.
#[derive(Debug, Clone, Copy)]
pub(crate) enum End {
    /// a reversal (V = 0)
    Reversal(Sample),
    /// back at the stroke's stop h0, moving out
    ReachedStart(Sample),
    /// the time limit (after the first reversal)
    TimeLimit(Sample),
    /// the stroke's step budget ran out ([`StopRule::Flight`] only: the
    /// other rules make it an error)
    StepBudget(Sample),
    /// the sphere's contact edge h = 0, or -d_r after yield (its force has a
    /// kink or a jump there); the walk goes on on the same branch. The crossing
    /// of the contact zone's edge there, if it is one.
    Edge(Sample, Option<Crossing>),
    /// a damped slider creeping to rest without a sign change of V; `slack`
    /// widens the stick rule by the force the rate-dependent terms and the
    /// summits' viscous force hold there
    Rest { at: Sample, slack: f64 },
}

impl End {
    /// The state the stroke ended in.
    fn at(&self) -> Sample {
        match *self {
            End::Reversal(s)
            | End::ReachedStart(s)
            | End::TimeLimit(s)
            | End::StepBudget(s)
            | End::Edge(s, _) => s,
            End::Rest { at, .. } => at,
        }
    }
}

/// A crossing of the contact zone's edge (tau and V there).
#[derive(Debug, Clone, Copy)]
pub(crate) enum Crossing {
    /// moving in: a stay begins
    In(Sample),
    /// moving out: the stay ends
    Out(Sample),
}

impl Crossing {
    /// The crossing at `s` by the sign of its speed (none at V = 0).
    pub fn by_speed(s: Sample) -> Option<Crossing> {
        if s.v < 0.0 {
            Some(Crossing::In(s))
        } else if s.v > 0.0 {
            Some(Crossing::Out(s))
        } else {
            None
        }
    }
}

/// One stroke as the engine ran it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StrokeDone {
    /// how it ended
    pub end: End,
    /// where it crossed the contact zone's edge (the last crossing when it
    /// crossed more than once)
    pub crossing: Option<Crossing>,
    /// its time with net repulsive interface force, when timed
    pub contact_time: Option<f64>,
    /// its losses (zero without rate-dependent terms or law)
    pub losses: Losses,
}

/// The first bounce's totals (the approach and the first outward stroke).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct FirstBounce {
    /// its time with net repulsive interface force
    pub contact_time: f64,
    /// its losses
    pub losses: Losses,
}

/// One stroke from a state on a branch to its end, and what the walk asks
/// at a reversal: the ODE's and the exact solutions'.
pub(crate) trait StrokeEngine {
    /// The stroke on `branch` with the deepest approach `h_m` (infinite before
    /// the first reversal) from `from`.
    fn stroke(&mut self, on: (Branch, f64), from: &Sample, ask: Ask) -> Result<StrokeDone>;

    /// The forces at rest at h on (loading, unloading) after the deepest
    /// approach `h_m`: the law's plus the scene terms'.
    fn at_rest(&self, h: f64, h_m: f64) -> (f64, f64);

    /// U(from) - U(to), the work the rate-free forces do on `branch` after
    /// `h_m` (infinite: none yet) from `from` to `to`: U is the law's
    /// potential on that branch and the conservative terms' (the flight
    /// certificate's on loading).
    fn climb(&self, branch: Branch, from: f64, to: f64, h_m: f64) -> f64;

    /// An upper bound on max over h' in [h_c, h] of the climb on loading
    /// from h' to h after `h_m` (the flight certificate's barrier), when the
    /// engine has a cheap one; None (the default) when not.
    fn barrier_bound(&self, _h_c: f64, _h: f64, _h_m: f64) -> Option<f64> {
        None
    }

    /// [`climb`](Self::climb) on loading from each of the flight
    /// certificate's nodes to `to` (the default: each climb taken alone).
    fn climbs_to(&self, nodes: &[f64; CELLS], to: f64, h_m: f64) -> [f64; CELLS] {
        nodes.map(|x| self.climb(Branch::Load, x, to, h_m))
    }

    /// The interface force alone at rest at h on loading after `h_m` (a stay's peak force).
    fn interface_at_rest(&self, h: f64, h_m: f64) -> f64;

    /// Its stays are timed (the exact solution's are not: NaN).
    fn timed(&self) -> bool;

    /// Records `s` in the trace, if there is one, with the force of `branch`
    /// after `h_m`.
    fn mark(&mut self, s: &Sample, branch: Branch, h_m: f64, kind: TraceKind);

    /// Fills the engine's own parts of the run that ended at `end` (its
    /// losses, its timing) from the first bounce's totals.
    fn complete(&mut self, run: &mut Run, end: &Sample, first: &FirstBounce);

    /// The time limit a [`StopRule::Flight`] run goes on to after its end is
    /// certain (a trace shows the whole motion), or `None`: it ends there
    /// (the default).
    fn horizon(&self) -> Option<f64> {
        None
    }
}

/// The interface's loss on a stroke on `branch` after `h_m` from `a` to
/// `b` ([`InterfaceLoss`]), its part above the zone's edge `h_c` the tail;
/// and its total W_load,inf - W_branch,h_m ([`Run::interface_loss`]).
fn interface_loss(
    engine: &impl StrokeEngine,
    (branch, h_m): (Branch, f64),
    (a, b): (f64, f64),
    h_c: f64,
) -> (f64, InterfaceLoss) {
    // total = W_load,inf - W_branch,h_m and pull_off = W_load,h_m -
    // W_branch,h_m, each climb taken once: on loading W_load,h_m is the
    // stroke's own (pull_off = 0), and before the first reversal so is
    // W_load,inf (total = 0: the first approach loses nothing), the same
    // numbers as climbing again
    if branch == Branch::Load && h_m == f64::INFINITY {
        return (0.0, InterfaceLoss::default());
    }
    let split = |from: f64, to: f64| {
        let own = engine.climb(branch, from, to, h_m);
        let load = |deepest: f64| {
            if branch == Branch::Load && deepest == h_m {
                own
            } else {
                engine.climb(Branch::Load, from, to, deepest)
            }
        };
        let total = load(f64::INFINITY) - own;
        let pull_off = load(h_m) - own;
        (total, pull_off, total - pull_off)
    };
    let (total, pull_off, plastic) = split(a, b);
    // the part of the path above h_c, in the stroke's direction
    let (lo, hi) = (a.min(b).max(h_c), a.max(b));
    let (_, tail_pull_off, tail_plastic) = match (hi > h_c, a <= b) {
        (false, _) => (0.0, 0.0, 0.0),
        (true, true) => split(lo, hi),
        (true, false) => split(hi, lo),
    };
    let split = InterfaceLoss {
        pull_off: pull_off - tail_pull_off,
        plastic: plastic - tail_plastic,
        tail: tail_pull_off + tail_plastic,
    };
    (total, split)
}

/// The walk's rules: the start gap, the stop rule, the limit, the zone.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rules {
    /// the start gap h0
    pub h0: f64,
    /// the impact speed V_in (> 0)
    pub v_in: f64,
    /// what ends the run besides the stick rule and the limits
    pub stop: StopRule,
    /// reversals before the run is captured
    pub max_reversals: u32,
    /// the contact zone's edge in h ([`zone_edge`])
    pub zone_edge: f64,
    /// the margin [F_s sigma] by which E_f must be below U at the zone's
    /// edge for the flight to be certain ([`StopRule::Flight`])
    pub margin: f64,
}

impl Rules {
    /// The outcome of a run ended by a limit.
    fn limited(&self) -> Outcome {
        if self.stop == StopRule::Flight {
            Outcome::Bouncing
        } else {
            Outcome::Captured
        }
    }

    /// The slider at rest, or moving at `v`, at `h` outside the contact zone
    /// certainly flies: E_f = V^2/2 + U(h) < max of U over [h_c, h] - margin
    /// ([`StopRule::Flight`] only). E_f never grows (docs/MODEL.md section
    /// 14), so it can never climb back over that point to the zone
    /// ([`super::certificate`]).
    fn flies(&self, engine: &impl StrokeEngine, (h, v): (f64, f64), h_m: f64) -> bool {
        let ke = 0.5 * v * v;
        self.stop == StopRule::Flight
            && h > self.zone_edge
            // a barrier certainly too low for the certificate: the search's
            // verdict without it (its climbs are at most the bound)
            && !engine
                .barrier_bound(self.zone_edge, h, h_m)
                .is_some_and(|b| ke >= b - self.margin)
            && ke
                < highest_climb(
                    (self.zone_edge, h),
                    engine.climbs_to(&nodes((self.zone_edge, h)), h, h_m),
                    |x| engine.climb(Branch::Load, x, h, h_m),
                    |x| engine.at_rest(x, h_m).0,
                ) - self.margin
    }
}

/// The walk's bookkeeping: the reversals, the stays, the first bounce.
struct Walk {
    history: History,
    first: FirstBounce,
    /// the engine's stays are timed
    timed: bool,
    /// the stay under way
    open: Option<Stay>,
    /// the stays that ended
    contacts: Vec<Stay>,
    /// the interface's loss so far ([`Run::interface_loss`])
    interface_loss: f64,
    /// the same by kind ([`Run::interface`])
    interface: InterfaceLoss,
    /// every stroke's losses so far ([`Run::total_losses`])
    losses: Losses,
    /// the outcome that became certain, and when, in a run that goes on to
    /// its horizon ([`StrokeEngine::horizon`])
    certain: Option<(Outcome, f64)>,
}

/// What follows a reversal.
enum AfterReversal {
    /// the next stroke, from this state on this branch
    Next(Sample, Branch),
    /// the run is over
    Done(Box<Run>),
}

impl Walk {
    /// Whether a [`StopRule::Flight`] run whose end became certain (as
    /// `outcome`, at `tau`) goes on to the horizon ([`StrokeEngine::horizon`]); it keeps the
    /// first certain outcome (stuck after flies is still flies: the slider
    /// came to rest in the bearing's well).
    fn goes_on(
        &mut self,
        engine: &impl StrokeEngine,
        rules: &Rules,
        (outcome, tau): (Outcome, f64),
    ) -> bool {
        let on = rules.stop == StopRule::Flight && engine.horizon().is_some();
        if on && self.certain.is_none() {
            self.certain = Some((outcome, tau));
        }
        on
    }

    /// A stay entered at (tau, V) (NaN: not located).
    fn stay(&self, tau: f64, v: f64) -> Stay {
        let mut stay = Stay::entered(tau, v);
        if !self.timed {
            stay.contact_time = f64::NAN;
        }
        stay
    }

    /// The entry into the contact zone, or the exit from it.
    fn cross(&mut self, c: Crossing) {
        match c {
            Crossing::In(s) => {
                if self.open.is_none() {
                    self.open = Some(self.stay(s.tau, s.v));
                }
            }
            Crossing::Out(s) => {
                if let Some(mut stay) = self.open.take() {
                    (stay.tau_out, stay.v_out) = (s.tau, s.v);
                    self.contacts.push(stay);
                }
            }
        }
    }

    /// The run that ended at `s` as `outcome`, at V_out = `v_out`.
    fn finish(
        &mut self,
        engine: &mut impl StrokeEngine,
        (outcome, limit): (Outcome, Option<Limit>),
        s: Sample,
        (v_in, v_out): (f64, f64),
    ) -> Run {
        // a run that went on to its horizon reports what became certain
        let (outcome, limit, certain_tau) = match self.certain {
            Some((o, tau)) => (o, None, tau),
            // still bouncing at a limit: never certain
            None if outcome == Outcome::Bouncing => (outcome, limit, f64::NAN),
            None => (outcome, limit, s.tau),
        };
        if let Some(mut stay) = self.open.take() {
            // a rebound whose last step left the zone and reached h0 at once
            if outcome == Outcome::Rebound {
                (stay.tau_out, stay.v_out) = (s.tau, s.v);
            }
            self.contacts.push(stay);
        }
        let mut run = Run {
            outcome,
            v_out,
            e: if outcome == Outcome::Rebound {
                v_out / v_in
            } else {
                0.0
            },
            h_min: if self.history.h_min.is_nan() {
                s.h
            } else {
                self.history.h_min
            },
            reversals: self.history.reversals,
            h_final: s.h,
            viscous_work: None,
            damper_work: None,
            limit,
            timing: None,
            stopped: Stopped::of(outcome, limit),
            contacts: std::mem::take(&mut self.contacts),
            interface_loss: self.interface_loss,
            v_final: s.v,
            total_losses: self.losses,
            interface: self.interface,
            certain_tau,
        };
        engine.complete(&mut run, &s, &self.first);
        run
    }

    /// The stick rule at a reversal (or at rest) `s` reached on `branch`: the
    /// branch that moves the slider on, or the end of the run (stuck, or
    /// captured by the reversal limit).
    fn reverse(
        &mut self,
        engine: &mut impl StrokeEngine,
        rules: &Rules,
        (s, branch): (Sample, Branch),
        slack: f64,
    ) -> AfterReversal {
        let h_m = self.history.reverse(s.h);
        let s = Sample { v: 0.0, ..s };
        let (f_load, f_unload) = engine.at_rest(s.h, h_m);
        if s.h < rules.zone_edge {
            // the stay under way (one opened here when its entry was not located)
            let f = engine.interface_at_rest(s.h, h_m);
            let fresh = self.stay(f64::NAN, f64::NAN);
            self.open.get_or_insert(fresh).reverse(s.h, f);
        }
        let v_in = rules.v_in;
        if self.certain.is_none() && rules.flies(engine, (s.h, 0.0), h_m) {
            engine.mark(&s, branch, h_m, TraceKind::Flies);
            if !self.goes_on(engine, rules, (Outcome::Flies, s.tau)) {
                let run = self.finish(engine, (Outcome::Flies, None), s, (v_in, 0.0));
                return AfterReversal::Done(Box::new(run));
            }
        }
        let Some(next) = stick_rule(f_load, f_unload, slack) else {
            engine.mark(&s, branch, h_m, TraceKind::Stuck);
            let mut end = s;
            if self.goes_on(engine, rules, (Outcome::Stuck, s.tau))
                && let Some(horizon) = engine.horizon()
            {
                // at rest to the horizon: the trace's last row
                end.tau = horizon;
                engine.mark(&end, branch, h_m, TraceKind::Stuck);
            }
            let run = self.finish(engine, (Outcome::Stuck, None), end, (v_in, 0.0));
            return AfterReversal::Done(Box::new(run));
        };
        engine.mark(&s, branch, h_m, TraceKind::Reversal);
        // (once the end is certain only the horizon ends the run: at most
        // 1e4 bearing periods, bearing::MAX_HORIZON_PERIODS)
        if self.certain.is_none() && self.history.reversals >= rules.max_reversals {
            let limit = Some(Limit::Reversals);
            let run = self.finish(engine, (rules.limited(), limit), s, (v_in, 0.0));
            return AfterReversal::Done(Box::new(run));
        }
        let a = if next == Branch::Unload {
            f_unload
        } else {
            f_load
        };
        AfterReversal::Next(Sample { a, ..s }, next)
    }
}

/// Walks the strokes of `engine` from `start` (at h0 moving in) by `rules`.
pub(crate) fn walk_strokes(
    engine: &mut impl StrokeEngine,
    start: Sample,
    rules: &Rules,
) -> Result<Run> {
    let mut walk = Walk {
        history: History::new(),
        first: FirstBounce::default(),
        timed: engine.timed(),
        open: None,
        contacts: Vec::new(),
        interface_loss: 0.0,
        interface: InterfaceLoss::default(),
        losses: Losses::default(),
        certain: None,
    };
    engine.mark(&start, Branch::Load, walk.history.h_m, TraceKind::Start);
    if rules.flies(engine, (start.h, start.v), walk.history.h_m) {
        // a disturbance too small to reach the zone: certain at t = 0
        engine.mark(&start, Branch::Load, walk.history.h_m, TraceKind::Flies);
        if !walk.goes_on(engine, rules, (Outcome::Flies, start.tau)) {
            let v_in = rules.v_in;
            return Ok(walk.finish(engine, (Outcome::Flies, None), start, (v_in, 0.0)));
        }
    }
    let (mut state, mut branch) = (start, Branch::Load);
    loop {
        // The first bounce: the approach and the first outward stroke (cut at edges).
        let reversals = walk.history.reversals;
        let first = reversals == 0 || (reversals == 1 && branch == Branch::Unload);
        let at_start = rules.stop == StopRule::AtStart;
        let ask = Ask {
            h_stop: (branch == Branch::Unload && at_start).then_some(rules.h0),
            timing: first || !at_start,
            approach: reversals == 0,
        };
        let h_m = walk.history.h_m;
        let stroke = engine.stroke((branch, h_m), &state, ask)?;
        // the interface's loss on the stroke (pull-off, plastic: the work
        // it does short of the first loading branch's), bearing runs only
        let (lost, kinds) = if rules.stop == StopRule::Flight {
            let path = (state.h, stroke.end.at().h);
            interface_loss(engine, (branch, h_m), path, rules.zone_edge)
        } else {
            (0.0, InterfaceLoss::default())
        };
        walk.interface_loss += lost;
        walk.interface = walk.interface.plus(&kinds);
        walk.losses = walk.losses.plus(&stroke.losses);
        if first && let Some(t) = stroke.contact_time {
            walk.first.contact_time += t;
            walk.first.losses = walk.first.losses.plus(&stroke.losses);
        }
        // a stay takes the strokes from the one that enters to the one that
        // leaves: the entry is recorded before the stroke's share, the exit after
        let entry = matches!(stroke.crossing, Some(Crossing::In(_)));
        if entry && let Some(c) = stroke.crossing {
            walk.cross(c);
        }
        if let Some(stay) = walk.open.as_mut() {
            stay.contact_time += stroke.contact_time.unwrap_or(0.0);
            stay.losses = stay.losses.plus(&stroke.losses);
            stay.interface_loss += lost;
            stay.interface = stay.interface.plus(&kinds);
        }
        if !entry && let Some(c) = stroke.crossing {
            walk.cross(c);
        }
        let v_in = rules.v_in;
        let (s, slack) = match stroke.end {
            End::Edge(s, crossing) => {
                engine.mark(&s, branch, h_m, TraceKind::Edge);
                if let Some(c) = crossing {
                    walk.cross(c);
                }
                state = s;
                continue;
            }
            End::TimeLimit(s) | End::StepBudget(s) => {
                let outcome = rules.limited();
                let kind = if outcome == Outcome::Bouncing {
                    TraceKind::Bouncing
                } else {
                    TraceKind::Captured
                };
                engine.mark(&s, branch, h_m, kind);
                let limit = Some(if matches!(stroke.end, End::StepBudget(_)) {
                    Limit::Steps
                } else {
                    Limit::Time
                });
                let run = walk.finish(engine, (outcome, limit), s, (v_in, 0.0));
                return Ok(run);
            }
            End::ReachedStart(s) => {
                engine.mark(&s, branch, h_m, TraceKind::Rebound);
                let run = walk.finish(engine, (Outcome::Rebound, None), s, (v_in, s.v));
                return Ok(run);
            }
            End::Reversal(s) => (s, 0.0),
            End::Rest { at, slack } => (at, slack),
        };
        match walk.reverse(engine, rules, (s, branch), slack) {
            AfterReversal::Next(s, b) => (state, branch) = (s, b),
            AfterReversal::Done(run) => return Ok(*run),
        }
    }
}
