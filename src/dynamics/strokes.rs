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
//! The walk from stroke to stroke (the stick rule, the stays, the end of the
//! run) is the one both engines share (`stroke_walk`): here the ODE is its
//! stroke engine.

use super::certificate::{CELLS, FLIGHT_MARGIN};
use super::integrator::{
    self, EnergyCheck, REDO_SHRINK, Recorder, Stroke, Watch, integrate, max_steps,
};
use super::leg_speed::{leg_speed, reaches};
use super::run::{Losses, Run, Stats, StopRule, Timing, TraceKind, TracePoint};
use super::scene::Dimless;
use super::solver::{Method, SolverSettings};
use super::stroke_walk::{
    Ask, CONTACT_ZONE_H, Crossing, End, FirstBounce, Rules, StrokeDone, StrokeEngine, walk_strokes,
    zone_edge,
};
use super::terms::{Harmonic, Terms};
use crate::error::{Error, Param, Result};
use crate::model::{Branch, Contact, Law};
use crate::numerics::hermite::{Quintic, Sample};
use ode_solvers::dop_shared::IntegrationError;

/// How close to h = 0 a sphere's located contact edge is taken for the
/// entry or exit of a stay (not the edge -d_r of a yielded sphere).
const SPHERE_EDGE: f64 = 1e-6;

/// How far above the contact zone's edge \[sigma\] a flight's whole
/// orbit must stay for the osculating form (`Simulator::osculating`).
const OSC_CLEARANCE: f64 = 8.0;

/// The longest step of an osculating flight leg, in undamped bearing
/// periods (the direct state's accuracy bounds its steps to a few
/// hundredths of a period). Where the interface's force is nearly nil the
/// constants hardly move and the solver's error control would let a step
/// span whole periods, past two reversals (h' at its ends with one sign:
/// the reversal unseen) and too long for the quintic through its ends that
/// brackets each event and draws the trace. An eighth of a period holds at
/// most one reversal, and each stroke (half a period) takes at least four
/// steps.
const OSC_STEP_PERIODS: f64 = 0.125;

/// One integrated stroke.
struct StrokeRun {
    /// how it ended, where it crossed the GW contact zone's edge (located on
    /// the step's quintic), its contact time when timed, its losses
    walked: StrokeDone,
    /// its accepted steps, the last one ending at the event (a trace only)
    kept: Vec<Sample>,
    /// its last accepted step size
    last_step: f64,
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
    /// the scene has an air bearing: its free flight's step cap follows the
    /// distance to the zone (`Simulator::flight_leg`)
    pub bearing: bool,
}

/// The ODE as the walk's stroke engine: the simulator, the run's counters,
/// the step size carried from stroke to stroke, and the trace when asked for.
struct Ode<'s, 't> {
    sim: &'s Simulator<'s>,
    stats: Stats,
    /// each stroke starts with the last accepted step of the one before (the
    /// first with the solver's own initial step: 0)
    step: f64,
    trace: Option<&'t mut Vec<TracePoint>>,
}

impl StrokeEngine for Ode<'_, '_> {
    /// One integrated stroke, its steps in the trace; a time limit on the
    /// first approach is an input error ([`Simulator::too_short`]).
    fn stroke(
        &mut self,
        (branch, h_m): (Branch, f64),
        from: &Sample,
        ask: Ask,
    ) -> Result<StrokeDone> {
        let keep = self.trace.is_some();
        let StrokeRun {
            walked,
            kept,
            last_step,
        } = self
            .sim
            .run_stroke((branch, h_m), from, (keep, ask), self.step, &mut self.stats)?;
        self.step = last_step;
        for s in kept.iter().take(kept.len().saturating_sub(1)) {
            self.mark(s, branch, h_m, TraceKind::Step);
        }
        match walked.end {
            End::TimeLimit(s) if ask.approach => Err(self.sim.too_short(&s)),
            _ => Ok(walked),
        }
    }

    fn at_rest(&self, h: f64, h_m: f64) -> (f64, f64) {
        let at_rest = |branch| integrator::accel(self.sim.law, self.sim.terms, branch, h_m, h, 0.0);
        (at_rest(Branch::Load), at_rest(Branch::Unload))
    }

    fn climb(&self, branch: Branch, from: f64, to: f64, h_m: f64) -> f64 {
        let deepest = h_m.is_finite().then_some(h_m);
        let (lo, hi, sign) = if from <= to {
            (from, to, 1.0)
        } else {
            (to, from, -1.0)
        };
        let mut work = sign * self.sim.law.work(lo, hi, branch, deepest);
        for t in self.sim.terms {
            work += t.work(from, to).unwrap_or(0.0);
        }
        work
    }

    /// The climbs summed from the top, cell by cell: U(x_k) - U(to) =
    /// sum over j >= k of U(x_j) - U(x_(j+1)), x_CELLS = `to`. Each cell is
    /// a short integral (a piece or two of the law's table) where a climb
    /// taken alone integrates over every piece up to `to`; the sums differ
    /// from those climbs by rounding alone.
    fn climbs_to(&self, nodes: &[f64; CELLS], to: f64, h_m: f64) -> [f64; CELLS] {
        let mut climbs = [0.0; CELLS];
        let (mut above, mut sum) = (to, 0.0);
        for (c, &x) in climbs.iter_mut().zip(nodes).rev() {
            sum += self.climb(Branch::Load, x, above, h_m);
            (*c, above) = (sum, x);
        }
        climbs
    }

    fn interface_at_rest(&self, h: f64, h_m: f64) -> f64 {
        self.sim.law.force(h, 0.0, Branch::Load, h_m)
    }

    fn timed(&self) -> bool {
        true
    }

    fn mark(&mut self, s: &Sample, branch: Branch, h_m: f64, kind: TraceKind) {
        if let Some(t) = self.trace.as_deref_mut() {
            t.push(TracePoint {
                sample: *s,
                branch,
                force: self.sim.law.force(s.h, s.v, branch, h_m),
                kind,
            });
        }
    }

    /// A bearing run with a trace goes on to the time limit (its horizon).
    fn horizon(&self) -> Option<f64> {
        self.trace.is_some().then_some(self.sim.scene.max_time)
    }

    /// The first bounce's losses (the rate-dependent terms' when an adaptive
    /// run carries them, the law's viscous work when it has one) and the timing.
    fn complete(&mut self, run: &mut Run, end: &Sample, first: &FirstBounce) {
        let sim = self.sim;
        let damped = !sim.lossy.is_empty() && sim.solver.method != Method::Rk4;
        run.viscous_work = sim.law.rate_dependent().then_some(first.losses.viscous);
        run.damper_work = damped.then_some(first.losses.of_terms());
        run.timing = Some(Timing {
            tau_end: end.tau,
            contact_time: first.contact_time,
            stats: self.stats,
        });
    }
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
            viscous: self.law.rate_dependent(),
            work_scale: 0.5 * self.speed_bound().powi(2),
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            h_stop,
            h_edge: self.law.edge_ahead(branch, rec.cur.h, h_m),
            h_zone: self.step_cap().is_finite().then_some(CONTACT_ZONE_H),
            h_band: None,
            rest: (!self.lossy.is_empty() || self.law.rate_dependent())
                .then(|| self.rest_thresholds()),
            dy_at_end: self.solver.method != Method::Rk4,
            energy: self.energy_check(),
            osc: self.osculating(&rec.cur),
            rec,
        }
    }

    /// The oscillator of a bearing run's free flight from `s`, when the
    /// osculating form (`osculating`) pays: with a linear bearing, a
    /// rate-free law and no rate-dependent term but the bearing (whose work
    /// is then the first carried, when it has damping), on an adaptive
    /// method, where the whole orbit of the oscillation through `s`,
    /// h >= h_f - R ([`Harmonic::lowest`]), clears the zone's edge by
    /// [`OSC_CLEARANCE`]. There the interface's far field is a small
    /// perturbation all along the orbit. Nearer, where the adhesion's tail
    /// (~ h^-2) grows to a tenth of the bearing's force and varies on the
    /// scale of h, the constants move as fast as the oscillation itself:
    /// measured on a 0.3 m/s bearing run swinging to 370 sigma, the
    /// osculating form took as many steps there as the direct state, with
    /// twice its rejections and a sine and a cosine more per evaluation.
    /// Elsewhere `None`, and the state is (h, h', ...). A step and its
    /// events' polish start from the same sample, so both take the same form.
    pub(super) fn osculating(&self, s: &Sample) -> Option<(Harmonic, Option<usize>)> {
        let flight = self.bearing && s.h > CONTACT_ZONE_H && self.solver.method != Method::Rk4;
        if !flight || self.law.rate_dependent() {
            return None;
        }
        let osc = self.terms.iter().find_map(|t| t.harmonic())?;
        if osc.lowest(s.h, s.v) <= CONTACT_ZONE_H + OSC_CLEARANCE {
            return None;
        }
        match self.lossy.len() {
            0 => Some((osc, None)),
            1 if self.lossy[0].harmonic() == Some(osc) => Some((osc, Some(0))),
            _ => None,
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

    /// The error of an integration that failed at `h` near a term's
    /// [`floor`](super::terms::SceneTerm::floor): within 1 % of the way from
    /// the start gap to it (for the stiffening bearing 1 + x/H < 0.01, where
    /// its force is 100^n P_b and steps underflow long before the floor).
    fn singular(&self, h: f64) -> Option<Error> {
        let h0 = self.scene.h0;
        self.terms.iter().find_map(|t| {
            let floor = t.floor()?;
            (h - floor < 0.01 * (h0 - floor)).then_some(Error::Singular { h, floor })
        })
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

    /// The step cap and band of a free-flight leg on `branch` after `h_m`
    /// from `from` (above the zone). Without a bearing:
    /// [`Simulator::step_cap`], no band (the leg ends where it crosses into
    /// the zone). The cap exists so that no step jumps into the zone, where
    /// the forces switch on over a few sigma. A bearing run's flight swings
    /// hundreds of sigma, so there the cap is only where that can happen:
    /// - moving out (the unloading branch: h' > 0 all the stroke), or moving
    ///   in with too little energy to reach the zone's edge h_c
    ///   (`leg_speed::reaches`, with the flies certificate's margin), no step
    ///   can enter the zone: no cap, no band (the solver's error control sets
    ///   the steps, as inside the zone);
    /// - moving in otherwise, the cap follows the distance d = h - h_c:
    /// ```text
    /// cap = max(4, d/2) / V_leg          V_leg a bound on |h'| from h down to r
    /// band = (h_c + d/2, h_c + 2 max(d, 8))     (lo = -inf when d <= 8)
    /// r = h_c (d > 8) or h_c - 4 (d <= 8)
    /// ```
    /// V_leg is the leg's own energy bound (`leg_speed`: the flight's energy
    /// never grows), no more than the global V_max ([`Simulator::speed_bound`]).
    /// A step that starts at h_1 in the band and ends below r must cross
    /// \[r, h_1\], where |h'| <= V_leg, taking at least (h_1 - r) / V_leg: at
    /// least d/2 / V_leg for d > 8 (h_1 >= lo, r = h_c), at least 4 / V_leg
    /// for d <= 8 (h_1 >= h_c, r = h_c - 4); both are the cap. So no step
    /// jumps into the zone except under the 4-sigma cap, as without a
    /// bearing. The leg ends at the first step leaving the band, and the next
    /// takes its cap from the new distance and state.
    fn flight_leg(&self, on: (Branch, f64), from: &Sample) -> (f64, Option<(f64, f64)>) {
        let cap = self.step_cap();
        if !self.bearing || !cap.is_finite() {
            return (cap, None);
        }
        let margin = FLIGHT_MARGIN * 0.5 * self.v_in * self.v_in;
        let zone = (CONTACT_ZONE_H, margin);
        let well = self.law.scales().well;
        if on.0 == Branch::Unload || !reaches(self.terms, well, from, zone) {
            return (f64::INFINITY, None);
        }
        let d = from.h - CONTACT_ZONE_H;
        let (lo, reach) = if d > 8.0 {
            (CONTACT_ZONE_H + 0.5 * d, CONTACT_ZONE_H)
        } else {
            (f64::NEG_INFINITY, CONTACT_ZONE_H - 4.0)
        };
        let hi = CONTACT_ZONE_H + 2.0 * d.max(8.0);
        let v_max = self.speed_bound();
        let v_leg = leg_speed(self.terms, well, from, reach).map_or(v_max, |v| v.min(v_max));
        ((0.5 * d).max(4.0) / v_leg, Some((lo, hi)))
    }

    /// Integrates one stroke from `start` until its event or the time limit,
    /// trying `h_first` as its first step (0: the solver's own initial step). It
    /// runs in legs split where h crosses [`CONTACT_ZONE_H`] (and, in a bearing
    /// run's flight, where it leaves its band, [`Simulator::flight_leg`]), each
    /// with its step cap; a leg goes on from the last accepted step with that step's size,
    /// or, after a step that failed the energy check, from the state before it
    /// with a third of its size. Returns the last zone crossing and whether
    /// the step budget ran out first (a bearing run's end,
    /// [`End::StepBudget`]; elsewhere an error).
    fn integrate_stroke(
        &self,
        (branch, h_m): (Branch, f64),
        rec: &mut Recorder,
        h_stop: Option<f64>,
        h_first: f64,
        stats: &mut Stats,
    ) -> Result<(Option<Sample>, bool)> {
        let mut h_first = h_first;
        let mut crossing = None;
        loop {
            let from = rec.cur;
            let (cap, band) = if from.h > CONTACT_ZONE_H {
                self.flight_leg((branch, h_m), &from)
            } else {
                (f64::INFINITY, None)
            };
            rec.zone_crossed = false;
            rec.band_left = false;
            let mut stroke = self.stroke((branch, h_m), rec, h_stop);
            stroke.h_band = band;
            let cap = stroke
                .osc
                .map_or(cap, |(osc, _)| cap.min(OSC_STEP_PERIODS * osc.period()));
            let solved = integrate(
                &self.solver,
                stroke,
                &from,
                self.scene.max_time,
                cap,
                h_first.min(cap),
            );
            let budget = match solved {
                // a bearing run's end: the last accepted step is in `rec`
                // (the solver's counts are lost: its budget counts as steps)
                Err(IntegrationError::MaxNumStepReached { n_step, .. })
                    if self.stop == StopRule::Flight =>
                {
                    stats.n_steps += u64::from(n_step);
                    true
                }
                solved => {
                    let s = solved.map_err(|source| {
                        self.singular(rec.cur.h).unwrap_or(Error::Integration {
                            stage: format!(
                                "the {branch} stroke starting at tau = {:.6e}, h = {:.6}",
                                from.tau, from.h
                            ),
                            source,
                        })
                    })?;
                    stats.add(&s);
                    false
                }
            };
            if !budget && let Some(dt) = rec.redo.take() {
                h_first = REDO_SHRINK * dt;
                continue;
            }
            if !rec.zone_crossed && !rec.band_left {
                return Ok((crossing, budget));
            }
            if rec.zone_crossed {
                crossing = Some(self.zone_crossing((branch, h_m), &rec.prev, &rec.cur, stats)?);
            }
            if budget {
                return Ok((crossing, budget));
            }
            h_first = rec.cur.tau - rec.prev.tau;
        }
    }

    /// Where the accepted step (p, q) crosses the zone's edge h_c. A bearing
    /// run ([`StopRule::Flight`]) reports each contact's speeds there (e_k is
    /// their ratio), so it polishes the crossing as an event
    /// (`Simulator::locate_crossing`: one re-integrated step from p, its
    /// speed to the integrator's accuracy); elsewhere only the stays'
    /// bookkeeping reads it, off the step's quintic (no evaluation of the law).
    fn zone_crossing(
        &self,
        on: (Branch, f64),
        p: &Sample,
        q: &Sample,
        stats: &mut Stats,
    ) -> Result<Sample> {
        if self.stop == StopRule::Flight {
            return self.locate_crossing(on, CONTACT_ZONE_H, p, q, stats);
        }
        let qu = Quintic::new(p, q);
        let at = qu.root(|h, _| h - CONTACT_ZONE_H);
        let (h, v, a) = qu.eval(at);
        Ok(Sample {
            tau: qu.tau(at),
            h,
            v,
            a,
        })
    }

    /// Integrates one stroke from `start` until its event or the time limit,
    /// keeping its samples when `keep` (a trace), timing its contact when
    /// the walk asks, ending at its `h_stop`.
    fn run_stroke(
        &self,
        (branch, h_m): (Branch, f64),
        start: &Sample,
        (keep, ask): (bool, Ask),
        h_first: f64,
        stats: &mut Stats,
    ) -> Result<StrokeRun> {
        let h_stop = ask.h_stop;
        let mut rec = Recorder::new(start, keep, ask.timing);
        let (crossing, budget) =
            self.integrate_stroke((branch, h_m), &mut rec, h_stop, h_first, stats)?;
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
            // a bearing run at its step budget (or Rk4 short of the time limit) is bouncing
            None if budget
                || (self.stop == StopRule::Flight
                    && rec.cur.tau < self.scene.max_time * (1.0 - 1e-12)) =>
            {
                (
                    End::StepBudget(rec.cur),
                    rec.losses,
                    repulsive(&rec, &rec.cur),
                )
            }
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
                End::TimeLimit(rec.cur),
                rec.losses,
                repulsive(&rec, &rec.cur),
            ),
            Some(Watch::Rest) => (
                self.at_rest((branch, h_m), rec.cur),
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
            walked: StrokeDone {
                end,
                crossing: crossing.and_then(Crossing::by_speed),
                contact_time,
                losses,
            },
            kept,
            last_step,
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
    ) -> Result<(End, Sample, Losses)> {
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
            Watch::Reversal => End::Reversal(ev),
            Watch::Start => End::ReachedStart(ev),
            Watch::Edge => End::Edge(ev, self.edge_crossing(ev)),
            Watch::Rest => self.at_rest(on, ev),
        };
        Ok((end, ev, losses))
    }

    /// The sphere's located contact edge h = 0 at `s` is where a stay begins
    /// or ends (its edge -d_r after yield is not).
    fn edge_crossing(&self, s: Sample) -> Option<Crossing> {
        let at_zone = self.law.contact() == Contact::Sphere && s.h.abs() <= SPHERE_EDGE;
        at_zone.then(|| Crossing::by_speed(s)).flatten()
    }

    /// A damped slider at rest at `s` on `branch` after `h_m`: the residual
    /// force is held by the rate-dependent terms (the damper) and the
    /// summits' viscous force, so it counts as zero: the stick rule's slack.
    fn at_rest(&self, (branch, h_m): (Branch, f64), s: Sample) -> End {
        let viscous = self.law.force(s.h, s.v, branch, h_m) - self.law.force(s.h, 0.0, branch, h_m);
        let mut slack = 0.0;
        for t in self.lossy {
            slack += (t.force(s.h, s.v) - t.force(s.h, 0.0)).abs();
        }
        let slack = slack + viscous.abs() + self.rest_thresholds().1;
        End::Rest { at: s, slack }
    }

    /// The time limit ran out before the first reversal, at `s`: an input
    /// error, naming the limit the user set (a bearing run's is its horizon).
    fn too_short(&self, s: &Sample) -> Error {
        let creep = if self.law.rate_dependent() {
            "; overdamped summits make it creep"
        } else {
            ""
        };
        Error::invalid(
            if self.bearing {
                Param::Horizon
            } else {
                Param::MaxTime
            },
            format!(
                "{} s ({:.4e} t_s)",
                crate::error::show(self.scene.max_time * self.scene.time_scale),
                self.scene.max_time
            ),
            &if s.h < CONTACT_ZONE_H {
                format!(
                    "the slider is still on its first approach by then, in contact (h = {:.4} sigma{creep}): raise it",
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
        let mut ode = Ode {
            sim: self,
            stats: Stats::default(),
            step: 0.0,
            trace,
        };
        let start = Sample {
            tau: 0.0,
            h: self.scene.h0,
            v: -self.v_in,
            a: self.accel((Branch::Load, f64::INFINITY), self.scene.h0, -self.v_in),
        };
        ode.stats.n_eval += 1;
        let rules = Rules {
            h0: self.scene.h0,
            v_in: self.v_in,
            stop: self.stop,
            max_reversals: self.max_reversals,
            zone_edge: self.zone_edge(),
            margin: FLIGHT_MARGIN * 0.5 * self.v_in * self.v_in,
        };
        walk_strokes(&mut ode, start, &rules)
    }
}
