//! The impact as a sequence of strokes: one branch per stroke, located
//! reversals between them, the stick rule at each reversal.
//!
//! ```text
//! h'' = f(h, branch) + F(h, h')        branch = Load while h' < 0, Unload while h' > 0
//! start  h(0) = h0, h'(0) = -V_in      F = sum of the scene's terms (-p - c_d h' today)
//! at h' = 0 (a reversal, located to integrator accuracy, see events.rs):
//!     f_unload + F > 0            -> outward stroke on Unload
//!     f_load + F < 0              -> inward stroke on Load
//!     f_unload + F <= 0 <= f_load + F  -> stuck       (F at h' = 0)
//! end: rebound (h = h0 moving out; e = V_out / V_in), stuck, captured (reversal or time limit)
//! ```
//! (docs/MODEL.md section 4.) Each stroke is one ode_solvers run in dimensionless
//! time ([`super::integrator`]), stopped by `solout` on the step where h'
//! changes sign (or h reaches h0, or the sphere crosses its contact edge).

use super::integrator::{
    self, EnergyCheck, Losses, REDO_SHRINK, Recorder, Stroke, Watch, integrate, max_steps,
};
use super::run::{
    History, Limit, Outcome, Run, Stats, Stay, StopRule, Stopped, Timing, TraceKind, TracePoint,
    stick_rule,
};
use super::scene::Dimless;
use super::scene::MIN_START_H0;
use super::solver::{Method, SolverSettings};
use super::terms::Terms;
use crate::error::{Error, Param, Result};
use crate::model::{Branch, Contact, Law};
use crate::numerics::hermite::{Quintic, Sample};
use ode_solvers::dop_shared::IntegrationError;

/// The edge of the GW contact zone in h: where 1e-3 of the summits touch (no
/// start gap may be inside it). Above it the slider is in free flight and its
/// steps are capped ([`Simulator::step_cap`]).
pub const CONTACT_ZONE_H: f64 = MIN_START_H0;

/// The edge of the contact zone in h, where a [`Stay`] begins and ends (both
/// engines'): [`CONTACT_ZONE_H`] for the GW ensemble, the contact edge 0 for
/// the sphere.
pub(crate) fn zone_edge(contact: Contact) -> f64 {
    match contact {
        Contact::Gw => CONTACT_ZONE_H,
        Contact::Sphere => 0.0,
    }
}

/// How close to h = 0 a sphere's located contact edge is taken for the
/// entry or exit of a stay (not the edge -d_r of a yielded sphere).
const SPHERE_EDGE: f64 = 1e-6;

/// How a stroke ended.
enum StrokeEnd {
    Reversal(Sample),
    ReachedStart(Sample),
    TimeLimit(Sample),
    /// the sphere's contact edge h = 0, or -d_r after yield (where its force has a kink or a jump)
    Edge(Sample),
    /// a damped slider creeping to rest without a sign change of v
    Rest(Sample),
}

/// One integrated stroke.
struct StrokeRun {
    /// how it ended
    end: StrokeEnd,
    /// its accepted steps, the last one ending at the event (a trace only)
    kept: Vec<Sample>,
    /// its last accepted step size
    last_step: f64,
    /// its losses
    losses: Losses,
    /// its time with f > 0, when timed (the first bounce)
    contact_time: Option<f64>,
    /// where it crossed the GW contact zone's edge (located on the step's quintic)
    crossing: Option<Sample>,
}

/// Simulates one impact in dimensionless units.
pub struct Simulator<'a> {
    /// the scene's force law
    pub law: &'a dyn Law,
    /// the scene's terms, in the order their forces add
    pub terms: &'a Terms,
    /// the rate-dependent ones (their work is carried by adaptive methods)
    pub lossy: &'a Terms,
    /// the dimensionless scene
    pub scene: Dimless,
    /// impact speed V_in
    pub v_in: f64,
    /// integrator settings
    pub solver: SolverSettings,
    /// reversals before the run is captured
    pub max_reversals: u32,
    /// what ends the run besides the stick rule and the limits
    pub stop: StopRule,
}

/// The running totals of one impact, and its trace when asked for.
struct Walk<'t> {
    stats: Stats,
    /// the reversals so far, the first maximum approach and the deepest
    history: History,
    contact_time: f64,
    /// the losses of the first bounce (the strokes that time contact)
    losses: Losses,
    /// the rate-dependent terms' work is carried (an adaptive run with such terms)
    damped: bool,
    /// the law has a viscous work to report
    rate_dependent: bool,
    trace: Option<&'t mut Vec<TracePoint>>,
    /// the stay in contact under way
    open: Option<Stay>,
    /// the stays that ended
    contacts: Vec<Stay>,
}

impl Walk<'_> {
    fn push(&mut self, law: &dyn Law, h_m: f64, s: &Sample, branch: Branch, kind: TraceKind) {
        if let Some(t) = self.trace.as_deref_mut() {
            t.push(TracePoint {
                sample: *s,
                branch,
                force: law.force(s.h, s.v, branch, h_m),
                kind,
            });
        }
    }

    /// The entry into the contact zone, or the exit from it, at `s`.
    fn cross(&mut self, s: &Sample) {
        if s.v < 0.0 && self.open.is_none() {
            self.open = Some(Stay::entered(s.tau, s.v));
        } else if s.v > 0.0
            && let Some(mut stay) = self.open.take()
        {
            (stay.tau_out, stay.v_out) = (s.tau, s.v);
            self.contacts.push(stay);
        }
    }

    /// A reversal at `h` (`f_load` the interface force on loading there): the
    /// stay under way (one opened here when its entry was not located) keeps
    /// its deepest.
    fn reversal_in_contact(&mut self, h: f64, f_load: f64) {
        let stay = self.open.get_or_insert(Stay::entered(f64::NAN, f64::NAN));
        stay.reverse(h, f_load);
    }

    /// The run that ended at `s` as `outcome`, at V_out = `v_out` (impact speed `v_in`).
    fn finish(
        mut self,
        outcome: Outcome,
        s: Sample,
        (v_in, v_out): (f64, f64),
        limit: Option<Limit>,
    ) -> Run {
        if let Some(mut stay) = self.open.take() {
            // a rebound whose last step left the zone and reached h0 at once
            if outcome == Outcome::Rebound {
                (stay.tau_out, stay.v_out) = (s.tau, s.v);
            }
            self.contacts.push(stay);
        }
        Run {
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
            viscous_work: self.rate_dependent.then_some(self.losses.viscous),
            damper_work: self.damped.then_some(self.losses.of_terms()),
            limit,
            timing: Some(Timing {
                tau_end: s.tau,
                contact_time: self.contact_time,
                stats: self.stats,
            }),
            stopped: Stopped::of(outcome, limit),
            contacts: self.contacts,
        }
    }
}

/// What follows a reversal.
enum AfterReversal<'t> {
    /// the next stroke, from this state on this branch
    Next(Walk<'t>, Sample, Branch),
    /// the run is over
    Done(Run),
}

impl Simulator<'_> {
    /// The stroke on `branch` after the deepest approach `h_m`.
    pub(super) fn stroke<'r>(
        &'r self,
        (branch, h_m): (Branch, f64),
        rec: &'r mut Recorder,
        h_stop: Option<f64>,
    ) -> Stroke<'r> {
        Stroke {
            law: self.law,
            branch,
            h_m,
            terms: self.terms,
            carried: if self.solver.method == Method::Rk4 {
                &[]
            } else {
                self.lossy
            },
            viscous: self
                .law
                .rate_dependent()
                .then(|| 0.5 * self.speed_bound().powi(2)),
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            h_stop,
            h_edge: self.law.edge_ahead(branch, rec.cur.h, h_m),
            h_zone: self.step_cap().is_finite().then_some(CONTACT_ZONE_H),
            rest: (!self.lossy.is_empty() || self.law.rate_dependent())
                .then(|| self.rest_thresholds()),
            dy_at_end: self.solver.method != Method::Rk4,
            energy: self.energy_check(),
            rec,
        }
    }

    /// The energy check of accepted steps ([`EnergyCheck`]): adaptive methods
    /// (steps where the law has no exact work go unchecked: [`Law::step_work`];
    /// a rate-dependent law's are checked with the viscous work the state carries).
    fn energy_check(&self) -> Option<EnergyCheck> {
        let adaptive = matches!(self.solver.method, Method::Dop853 | Method::Dopri5);
        adaptive.then_some(EnergyCheck {
            rtol: self.solver.rtol,
            atol: self.solver.atol,
        })
    }

    /// h'' on `branch` after the deepest approach `h_m`.
    pub(super) fn accel(&self, (branch, h_m): (Branch, f64), h: f64, v: f64) -> f64 {
        integrator::accel(self.law, self.terms, branch, h_m, h, v)
    }

    /// (|v|, |h''|) below which a damped slider is at rest: 1e-9 of the largest
    /// speed and of the adhesion / pull-off / terms' (preload) force scale. An overdamped
    /// slider creeps towards the edge of the stick region with v -> 0 and never
    /// changes sign, so without this it would run into the time or step limit.
    fn rest_thresholds(&self) -> (f64, f64) {
        let c = self.law.scales();
        let mut scale = c.attraction;
        for t in self.terms {
            scale = scale.max(t.rest_scale());
        }
        let scale = if scale > 0.0 { scale } else { c.repulsion };
        (1e-9 * self.speed_bound(), 1e-9 * scale)
    }

    /// Largest speed the slider can reach (energy bound), for the step-size cap.
    fn speed_bound(&self) -> f64 {
        let well = self.law.scales().well;
        let mut drop = 0.0;
        for t in self.terms {
            drop += t.energy_bound(self.scene.h0);
        }
        (self.v_in.powi(2) + 2.0 * (well + drop)).sqrt()
    }

    /// The edge of the contact zone in h ([`zone_edge`]).
    fn zone_edge(&self) -> f64 {
        zone_edge(self.law.contact())
    }

    /// The step cap in free flight: at most 4 sigma per step, so that a step
    /// cannot jump across the GW contact zone, where the forces switch on over a
    /// few sigma. Inside the zone (h < [`CONTACT_ZONE_H`]) the forces themselves
    /// set the step, so it is not capped there (fast impacts are not slowed in
    /// contact). The sphere needs no cap: every step across its contact edge
    /// h = 0 is cut there (Watch::Edge); nor does fixed-step Rk4.
    pub(super) fn step_cap(&self) -> f64 {
        match (self.law.contact(), self.solver.method) {
            (Contact::Gw, Method::Dopri5 | Method::Dop853) => 4.0 / self.speed_bound(),
            _ => f64::INFINITY,
        }
    }

    /// Integrates one stroke from `start` until its event or the time limit,
    /// trying `h_first` as its first step (0: the solver's own initial step). It
    /// runs in legs split where h crosses [`CONTACT_ZONE_H`], each with its step
    /// cap; a leg goes on from the last accepted step with that step's size,
    /// or, after a step that failed the energy check, from the state before it
    /// with a third of its size.
    fn integrate_stroke(
        &self,
        (branch, h_m): (Branch, f64),
        rec: &mut Recorder,
        h_stop: Option<f64>,
        h_first: f64,
        stats: &mut Stats,
    ) -> Result<Option<Sample>> {
        let mut h_first = h_first;
        let mut crossing = None;
        loop {
            let from = rec.cur;
            let cap = if from.h > CONTACT_ZONE_H {
                self.step_cap()
            } else {
                f64::INFINITY
            };
            rec.zone_crossed = false;
            let stroke = self.stroke((branch, h_m), rec, h_stop);
            let s = integrate(
                &self.solver,
                stroke,
                &from,
                self.scene.max_time,
                cap,
                h_first.min(cap),
            )
            .map_err(|source| Error::Integration {
                stage: format!(
                    "the {branch} stroke starting at tau = {:.6e}, h = {:.6}",
                    from.tau, from.h
                ),
                source,
            })?;
            stats.add(&s);
            if let Some(dt) = rec.redo.take() {
                h_first = REDO_SHRINK * dt;
                continue;
            }
            if !rec.zone_crossed {
                return Ok(crossing);
            }
            // the crossing on the step's quintic (no evaluation of the law)
            let q = Quintic::new(&rec.prev, &rec.cur);
            let at = q.root(|h, _| h - CONTACT_ZONE_H);
            let (h, v, a) = q.eval(at);
            crossing = Some(Sample {
                tau: q.tau(at),
                h,
                v,
                a,
            });
            h_first = rec.cur.tau - rec.prev.tau;
        }
    }

    /// Integrates one stroke from `start` until its event or the time limit,
    /// keeping its samples when `keep` (a trace) and timing its contact when
    /// `timing`.
    fn run_stroke(
        &self,
        (branch, h_m): (Branch, f64),
        start: &Sample,
        (keep, timing): (bool, bool),
        h_first: f64,
        stats: &mut Stats,
    ) -> Result<StrokeRun> {
        let at_start = self.stop == StopRule::AtStart;
        let h_stop = (branch == Branch::Unload && at_start).then_some(self.scene.h0);
        let mut rec = Recorder::new(start, keep, timing);
        let crossing = self.integrate_stroke((branch, h_m), &mut rec, h_stop, h_first, stats)?;
        stats.n_eval += rec.extra_evals;
        stats.n_strokes += 1;
        // a redone step was accepted by the solver but not kept
        stats.n_steps -= rec.n_redone;
        stats.n_redone += rec.n_redone;
        let last_step = rec.cur.tau - rec.prev.tau;
        let mut kept = rec.keep.take().unwrap_or_default();
        if !(rec.cur.h.is_finite() && rec.cur.v.is_finite()) {
            return Err(Error::NonFinite {
                what: "state".into(),
                tau: rec.cur.tau,
            });
        }
        // the last step's share of the contact time, up to its event when it has one
        let repulsive = |rec: &Recorder, end: &Sample| {
            rec.repulsive.map(|t| {
                t + integrator::repulsive_span(self.law, self.terms, branch, h_m, &rec.prev, end)
            })
        };
        let (end, losses, contact_time) = match rec.event {
            // Rk4 stops at its step limit before the time limit without an error of
            // its own (the adaptive solvers return MaxNumStepReached): make it one.
            None if rec.cur.tau < self.scene.max_time * (1.0 - 1e-12) => {
                return Err(Error::Integration {
                    stage: format!("the {branch} stroke starting at tau = {:.6e}", start.tau),
                    source: IntegrationError::MaxNumStepReached {
                        x: rec.cur.tau,
                        n_step: max_steps(&self.solver, self.law, start.tau, self.scene.max_time),
                    },
                });
            }
            None => (
                StrokeEnd::TimeLimit(rec.cur),
                rec.losses,
                repulsive(&rec, &rec.cur),
            ),
            Some(Watch::Rest) => (
                StrokeEnd::Rest(rec.cur),
                rec.losses,
                repulsive(&rec, &rec.cur),
            ),
            Some(watch) => {
                let (end, ev, from_prev) =
                    self.locate_end((branch, h_m), watch, &rec.prev, &rec.cur, h_stop, stats)?;
                if keep {
                    kept.pop();
                    kept.push(ev);
                }
                let losses = rec.losses_prev.plus(&from_prev);
                (end, losses, repulsive(&rec, &ev))
            }
        };
        Ok(StrokeRun {
            end,
            kept,
            last_step,
            losses,
            contact_time,
            crossing,
        })
    }

    /// Locates the event `watch` seen in the step (p, q) and says how the stroke ended.
    fn locate_end(
        &self,
        on: (Branch, f64),
        watch: Watch,
        p: &Sample,
        q: &Sample,
        h_stop: Option<f64>,
        stats: &mut Stats,
    ) -> Result<(StrokeEnd, Sample, Losses)> {
        // On an outward stroke the slider may pass h0 and turn back inside
        // one step (h(q) < h0 again): the crossing comes first if h at the
        // turning point is past h0. The crossing is then sought before it.
        let (watch, s_hi) = match (watch, h_stop) {
            (Watch::Reversal, Some(h0)) => {
                let qu = Quintic::new(p, q);
                let s_rev = qu.root(|_, v| v);
                if qu.eval(s_rev).0 >= h0 {
                    (Watch::Start, s_rev)
                } else {
                    (Watch::Reversal, 1.0)
                }
            }
            _ => (watch, 1.0),
        };
        let (ev, losses) = self.locate(on, watch, p, q, s_hi, stats)?;
        let end = match watch {
            Watch::Reversal => StrokeEnd::Reversal(ev),
            Watch::Start => StrokeEnd::ReachedStart(ev),
            Watch::Edge => StrokeEnd::Edge(ev),
            Watch::Rest => StrokeEnd::Rest(ev),
        };
        Ok((end, ev, losses))
    }

    /// Records `s` in the trace (when there is one), with the force of `branch`
    /// after the deepest approach so far.
    fn mark(&self, walk: &mut Walk, s: &Sample, branch: Branch, kind: TraceKind) {
        let h_m = walk.history.h_m;
        walk.push(self.law, h_m, s, branch, kind);
    }

    /// The time limit ran out before the first reversal, at `s`: an input error.
    fn too_short(&self, s: &Sample) -> Error {
        Error::invalid(
            Param::MaxTime,
            format!(
                "{} s ({:.4e} t_s)",
                crate::error::show(self.scene.max_time * self.scene.time_scale),
                self.scene.max_time
            ),
            &if s.h < CONTACT_ZONE_H {
                format!(
                    "the slider is still on its first approach by then, in contact (h = {:.4} sigma; overdamped summits make it creep): raise it",
                    s.h
                )
            } else {
                format!(
                    "the slider has not reached the disk by then (h = {:.4} sigma): raise it",
                    s.h
                )
            },
        )
    }

    /// Runs the impact; `trace` collects every accepted step and event when given.
    pub fn run(&self, trace: Option<&mut Vec<TracePoint>>) -> Result<Run> {
        let mut walk = Walk {
            stats: Stats::default(),
            history: History::new(),
            contact_time: 0.0,
            losses: Losses::default(),
            rate_dependent: self.law.rate_dependent(),
            damped: !self.lossy.is_empty() && self.solver.method != Method::Rk4,
            trace,
            open: None,
            contacts: Vec::new(),
        };
        let mut state = Sample {
            tau: 0.0,
            h: self.scene.h0,
            v: -self.v_in,
            a: self.accel((Branch::Load, f64::INFINITY), self.scene.h0, -self.v_in),
        };
        walk.stats.n_eval += 1;
        self.mark(&mut walk, &state, Branch::Load, TraceKind::Start);
        let mut branch = Branch::Load;
        // each stroke starts with the last accepted step of the one before (the
        // first with the solver's own initial step)
        let mut step = 0.0;
        loop {
            // The first bounce: the approach and the first outward stroke (cut at edges).
            let reversals = walk.history.reversals;
            let first = reversals == 0 || (reversals == 1 && branch == Branch::Unload);
            let timing = first || self.stop == StopRule::Horizon;
            let keep = walk.trace.is_some();
            let StrokeRun {
                end,
                kept,
                last_step,
                losses,
                contact_time,
                crossing,
            } = self.run_stroke(
                (branch, walk.history.h_m),
                &state,
                (keep, timing),
                step,
                &mut walk.stats,
            )?;
            step = last_step;
            if first && let Some(t) = contact_time {
                walk.contact_time += t;
                walk.losses = walk.losses.plus(&losses);
            }
            // a stay takes the strokes from the one that enters to the one that leaves
            let entry = crossing.filter(|c| c.v < 0.0);
            if let Some(c) = entry {
                walk.cross(&c);
            }
            if let Some(stay) = walk.open.as_mut() {
                stay.contact_time += contact_time.unwrap_or(0.0);
                stay.losses = stay.losses.plus(&losses);
            }
            if let Some(c) = crossing.filter(|_| entry.is_none()) {
                walk.cross(&c);
            }
            for s in kept.iter().take(kept.len().saturating_sub(1)) {
                self.mark(&mut walk, s, branch, TraceKind::Step);
            }
            match end {
                StrokeEnd::TimeLimit(s) if reversals == 0 => return Err(self.too_short(&s)),
                StrokeEnd::Edge(s) => {
                    self.mark(&mut walk, &s, branch, TraceKind::Edge);
                    if self.law.contact() == Contact::Sphere && s.h.abs() <= SPHERE_EDGE {
                        walk.cross(&s);
                    }
                    state = s;
                }
                StrokeEnd::TimeLimit(s) => {
                    self.mark(&mut walk, &s, branch, TraceKind::Captured);
                    return Ok(walk.finish(
                        Outcome::Captured,
                        s,
                        (self.v_in, 0.0),
                        Some(Limit::Time),
                    ));
                }
                StrokeEnd::ReachedStart(s) => {
                    self.mark(&mut walk, &s, branch, TraceKind::Rebound);
                    return Ok(walk.finish(Outcome::Rebound, s, (self.v_in, s.v), None));
                }
                StrokeEnd::Reversal(s) => match self.reverse(walk, s, branch, 0.0) {
                    AfterReversal::Next(w, s, b) => (walk, state, branch) = (w, s, b),
                    AfterReversal::Done(run) => return Ok(run),
                },
                StrokeEnd::Rest(s) => {
                    // At rest the residual force is held by the rate-dependent
                    // terms (the damper) and the summits' viscous force: it counts as zero.
                    let (h_m, b) = (walk.history.h_m, branch);
                    let viscous =
                        self.law.force(s.h, s.v, b, h_m) - self.law.force(s.h, 0.0, b, h_m);
                    let mut slack = 0.0;
                    for t in self.lossy {
                        slack += (t.force(s.h, s.v) - t.force(s.h, 0.0)).abs();
                    }
                    let slack = slack + viscous.abs() + self.rest_thresholds().1;
                    match self.reverse(walk, s, branch, slack) {
                        AfterReversal::Next(w, s, b) => (walk, state, branch) = (w, s, b),
                        AfterReversal::Done(run) => return Ok(run),
                    }
                }
            }
        }
    }

    /// The stick rule at a reversal (or at rest) `s`: the branch that moves the
    /// slider on, or the end of the run (stuck, or captured by the reversal limit).
    fn reverse<'t>(
        &self,
        mut walk: Walk<'t>,
        s: Sample,
        branch: Branch,
        slack: f64,
    ) -> AfterReversal<'t> {
        let h_m = walk.history.reverse(s.h);
        let s = Sample { v: 0.0, ..s };
        let at_rest = |branch| integrator::accel(self.law, self.terms, branch, h_m, s.h, 0.0);
        let (f_load, f_unload) = (at_rest(Branch::Load), at_rest(Branch::Unload));
        if s.h < self.zone_edge() {
            walk.reversal_in_contact(s.h, self.law.force(s.h, 0.0, Branch::Load, h_m));
        }
        let Some(next) = stick_rule(f_load, f_unload, slack) else {
            self.mark(&mut walk, &s, branch, TraceKind::Stuck);
            return AfterReversal::Done(walk.finish(Outcome::Stuck, s, (self.v_in, 0.0), None));
        };
        self.mark(&mut walk, &s, branch, TraceKind::Reversal);
        if walk.history.reversals >= self.max_reversals {
            return AfterReversal::Done(walk.finish(
                Outcome::Captured,
                s,
                (self.v_in, 0.0),
                Some(Limit::Reversals),
            ));
        }
        let a = if next == Branch::Unload {
            f_unload
        } else {
            f_load
        };
        AfterReversal::Next(walk, Sample { a, ..s }, next)
    }
}
