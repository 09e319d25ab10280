//! The slow ramp (docs/MODEL.md section 15): the flying height lowered at
//! the rate R from d_f0 above the touchdown fold to d_f1 below it and raised
//! back at the same rate, the slider's motion integrated through it.
//!
//! ```text
//! h_f(tau) = h_top - r tau                    0 <= tau <= tau_turn = (h_top - h_bottom) / r   (down)
//!          = h_bottom + r (tau - tau_turn)    tau_turn <= tau <= tau_end = 2 tau_turn          (up)
//! h''      = f(h, branch) + F_b(h - h_f(tau)) - (c_b + c_d) h' - p         (r = R / v_s)
//! W_ramp'  = F_b(h - h_f(tau)) h_f'(tau)      the work the moving base does on the slider
//! E        = h'^2/2 + U_load(h) + U_b(h - h_f) + p h,   dE/dtau = W_ramp' - (c_b + c_d) h'^2 - (f_load - f) h'
//! so       W_ramp = E(end) - E(0) + interface loss + bearing damping + damper       (the balance)
//! ```
//! (dU_b/dtau at fixed h is U_b'(x) (-h_f') = F_b h_f'.) The bearing is the
//! scene's ([`Bearing`], linear or stiffening) with its flying height moved
//! to h_f(tau): the ramp is this module's term, and no other run sees it.
//! Its damping acts on h' (the squeeze film moves with the disk, not with
//! the base).
//!
//! The walk is the stroke walk's rule set (docs/MODEL.md section 4) made
//! time-dependent: inward strokes on the load branch, outward on the unload
//! branch, the stick rule at each reversal with the forces at rest at that
//! instant. A slider that sticks is held while the base moves until a
//! branch can move it: on the way down, when h_f falls to h_f,load(h) (the
//! flying height that balances it on loading, [`Balance::flying_height`]),
//! on the way up when h_f rises to h_f,unload(h); F_b grows with h_f, so
//! nothing else can end the hold, and its time is closed-form. No flight
//! certificate ends the run: it ends at tau_end, with d_f back at d_f0.
//!
//! Events are located on the step's quintic and polished by integrating
//! again from the step's start to the event (the works at the event are the
//! integrator's, not interpolated). The works ride in the state, so the
//! balance is a check of the integration: over every run of
//! tests/touchdown_ramp.rs it closes to about 1e-9 of the losses.

use super::{Balance, Folds, flight};
use crate::dynamics::Scene;
use crate::dynamics::bearing::{Bearing, MAX_HORIZON_PERIODS};
use crate::dynamics::run::stick_rule;
use crate::dynamics::scene::MIN_START_H0;
use crate::error::{Error, Message, Param, Result};
use crate::model::force::Branch;
use crate::numerics::hermite::{Quintic, Sample};
use nalgebra::SVector;
use ode_solvers::{Dop853, OutputType, System};

/// The default distance of the ramp's ends beyond the folds, as a fraction
/// of the hysteresis: d_f0 = d_TO + 0.2 (d_TO - d_TD), d_f1 = d_TD - 0.2
/// (d_TO - d_TD). Far more than the dynamic delay at the rates the budget
/// admits for the main job's scene (at most 3 % of the hysteresis at 0.01
/// m/s, docs/MODEL.md section 15), and inside the figure's span (the folds
/// with a quarter of the hysteresis beyond each).
pub const DEFAULT_MARGIN: f64 = 0.2;

/// The ramp's flags, checked before any work (by the CLI and the Python
/// package alike): each rate finite and positive; no ramp end without a
/// rate.
pub fn check_flags(rates: &[f64], top: Option<f64>, bottom: Option<f64>) -> Result<()> {
    for &r in rates {
        if !(r.is_finite() && r > 0.0) {
            return Err(Error::invalid(Param::Ramp, r, "must be > 0 and finite"));
        }
    }
    if rates.is_empty() {
        for (param, end) in [(Param::RampTop, top), (Param::RampBottom, bottom)] {
            if let Some(value) = end {
                return Err(needs_rate(param, format!("{value:e}")));
            }
        }
    }
    Ok(())
}

/// A flag given without a ramp rate: "needs a ramp rate (--ramp)".
pub fn needs_rate(param: Param, value: String) -> Error {
    Error::invalid_because(
        param,
        value,
        Message::from("needs a ramp rate (")
            .param(Param::Ramp)
            .then(")"),
    )
}

/// Most accepted steps of one ramp (a bound on the work; the budget on time
/// is the bearing's, [`MAX_HORIZON_PERIODS`]).
pub const MAX_STEPS: u64 = 20_000_000;

/// The largest step, in bearing periods (events in free flight are never
/// stepped over).
const MAX_STEP_PERIODS: f64 = 0.05;

/// The ramp's inputs (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampSpec {
    /// the rate R [m/s] at which the flying height moves
    pub rate: f64,
    /// d_f0 \[m\] (`None`: the default above the takeoff fold, [`DEFAULT_MARGIN`])
    pub top: Option<f64>,
    /// d_f1 \[m\] (`None`: the default below the touchdown fold)
    pub bottom: Option<f64>,
}

/// The ramp of one scene in the integrator's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Protocol {
    /// h_f at the start and the end (d_f0 / sigma)
    pub top: f64,
    /// h_f at the turn (d_f1 / sigma)
    pub bottom: f64,
    /// r = R / v_s
    pub rate: f64,
}

impl Protocol {
    /// The ramp of `spec` on `scene` with its `folds`, checked (exit 2: a
    /// rate not finite and positive, ends not in order, a start below the
    /// touchdown fold, or a run longer than the budget of
    /// [`MAX_HORIZON_PERIODS`] bearing periods, which the error gives with the
    /// time the run would need).
    pub fn new(scene: &Scene, folds: &Folds, spec: &RampSpec) -> Result<Protocol> {
        let sigma = scene.surface().sigma;
        if !(spec.rate.is_finite() && spec.rate > 0.0) {
            return Err(Error::invalid(
                Param::Ramp,
                spec.rate,
                "must be > 0 and finite",
            ));
        }
        let span = folds.hysteresis().abs().max(1.0);
        let top = spec
            .top
            .map_or(folds.takeoff.flying + DEFAULT_MARGIN * span, |t| t / sigma);
        let bottom = spec
            .bottom
            .map_or(folds.touchdown.flying - DEFAULT_MARGIN * span, |b| {
                b / sigma
            });
        let nm = |h: f64| format!("{:.4} nm", h * sigma * 1e9);
        if !(top.is_finite() && top > folds.touchdown.flying) {
            return Err(Error::invalid(
                Param::RampTop,
                spec.top.map_or(nm(top), |t| format!("{t:e}")),
                &format!(
                    "must be above the touchdown fold d_TD = {}: the slider starts at its flying equilibrium there",
                    nm(folds.touchdown.flying)
                ),
            ));
        }
        if !(bottom.is_finite() && bottom < top) {
            return Err(Error::invalid(
                Param::RampBottom,
                spec.bottom.map_or(nm(bottom), |b| format!("{b:e}")),
                &format!("must be below the ramp's top, {}", nm(top)),
            ));
        }
        let p = Protocol {
            top,
            bottom,
            rate: spec.rate / scene.velocity_scale(),
        };
        let bearing = scene.spec().bearing.expect("balance() refused no bearing");
        let budget = MAX_HORIZON_PERIODS * bearing.period();
        let needs = p.end() * scene.time_scale();
        if needs > budget {
            let least = spec.rate * needs / budget;
            return Err(Error::invalid(
                Param::Ramp,
                spec.rate,
                &format!(
                    "the ramp from {} down to {} and back takes {needs:.3e} s, over the budget of {MAX_HORIZON_PERIODS:e} bearing periods ({budget:.3e} s): use a rate of at least {least:.3e} m/s",
                    nm(top),
                    nm(bottom)
                ),
            ));
        }
        Ok(p)
    }

    /// tau_turn: the flying height is at the bottom.
    pub fn turn(&self) -> f64 {
        (self.top - self.bottom) / self.rate
    }

    /// tau_end: back at the top.
    pub fn end(&self) -> f64 {
        2.0 * self.turn()
    }

    /// h_f(tau) on the leg `up` (false: down).
    pub fn flying(&self, tau: f64, up: bool) -> f64 {
        if up {
            self.bottom + self.rate * (tau - self.turn())
        } else {
            self.top - self.rate * tau
        }
    }

    /// The time on leg `up` at which h_f = `h_f`.
    fn time_at(&self, h_f: f64, up: bool) -> f64 {
        if up {
            self.turn() + (h_f - self.bottom) / self.rate
        } else {
            (self.top - h_f) / self.rate
        }
    }
}

/// One accepted step (or event) of a ramp, dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampPoint {
    /// tau
    pub tau: f64,
    /// h_f(tau)
    pub flying: f64,
    /// h
    pub spacing: f64,
    /// h'
    pub speed: f64,
    /// the interface force f(h, branch) \[F_s\]
    pub force: f64,
    /// on the way up
    pub up: bool,
}

/// The energy balance of a ramp \[F_s sigma\] (module documentation):
/// `ramp_work = kinetic + potential_change + interface + bearing_damping +
/// damper + residual`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RampBalance {
    /// W_ramp, the work the moving base does on the slider
    pub ramp_work: f64,
    /// h'^2 / 2 at the end (the start is at rest)
    pub kinetic: f64,
    /// U(h_end) - U(h_start) at h_f = h_top (the load branch's potential,
    /// the bearing's, the preload's)
    pub potential_change: f64,
    /// the interface's loss: the work short of the load branch's on the
    /// strokes on the unload branch (the pull-off hold), in and out of the zone
    pub interface: f64,
    /// the bearing's damping c_b integral h'^2
    pub bearing_damping: f64,
    /// the damper's c_d integral h'^2
    pub damper: f64,
}

impl RampBalance {
    /// What the terms leave unexplained.
    pub fn residual(&self) -> f64 {
        self.ramp_work
            - (self.kinetic
                + self.potential_change
                + self.interface
                + self.bearing_damping
                + self.damper)
    }

    /// The losses, the scale of the residual.
    pub fn losses(&self) -> f64 {
        self.interface + self.bearing_damping + self.damper
    }
}

/// A ramp's run, dimensionless.
#[derive(Debug, Clone, PartialEq)]
pub struct RampRun {
    /// the protocol
    pub protocol: Protocol,
    /// h_f at the first entry into the contact zone (h = [`MIN_START_H0`]
    /// moving in): the dynamic touchdown (`None`: never)
    pub touchdown: Option<f64>,
    /// h_f at the last exit from it: the dynamic takeoff (`None`: never)
    pub takeoff: Option<f64>,
    /// the stays in the zone that ended (entry to exit)
    pub contacts: usize,
    /// the slider is in the zone at the end
    pub inside_at_end: bool,
    /// the deepest spacing reached
    pub h_min: f64,
    /// the energy balance
    pub balance: RampBalance,
    /// accepted steps
    pub steps: u64,
    /// every accepted step and event, when kept
    pub trace: Vec<RampPoint>,
}

/// The state: h, h', W_ramp, the bearing damping's and the damper's work,
/// and tau itself (tau' = 1). The right-hand side reads the time from the
/// state, not from the solver's argument: the vendored DOP853 loses its
/// order on a right-hand side that reads the argument (measured: at rtol
/// 1e-12 a free flight under the ramp took 484,211 steps over 1000 t_s
/// reading the argument, 21 without the ramp, steps growing as rtol^-1/2),
/// while an autonomous system is integrated at full order, and tau' = 1
/// exactly.
type State = SVector<f64, 6>;

/// Accepted steps of one solver call before it is stopped and continued
/// from where it stopped (the solver keeps every step it takes).
const CHUNK: u64 = 100_000;

/// What the solver's step callback records.
struct Rec {
    /// the slider is in the zone (the crossing watched)
    inside: bool,
    /// the last two accepted states (tau, y, h'')
    prev: (f64, State, f64),
    cur: (f64, State, f64),
    /// an event stopped the call
    event: Option<Event>,
    /// accepted steps in this call
    steps: u64,
    /// the trace, when kept and watched
    keep: Option<Vec<RampPoint>>,
}

/// One leg's right-hand side between events, with the step recorder.
struct Leg<'a> {
    b: &'a Balance<'a>,
    protocol: &'a Protocol,
    /// the branch acting
    branch: Branch,
    /// the leg: false down, true up
    up: bool,
    /// c_b and c_d
    damping: (f64, f64),
    /// -1 inward (load), +1 outward (unload): the reversal watched
    dir: f64,
    /// watch events (false: integrate to the end, polishing an event)
    watch: bool,
    rec: &'a mut Rec,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Event {
    Reversal,
    Zone,
}

impl Leg<'_> {
    fn bearing(&self, tau: f64) -> Bearing {
        Bearing {
            h_f: self.protocol.flying(tau, self.up),
            ..self.b.bearing
        }
    }
}

impl System<f64, State> for Leg<'_> {
    fn system(&self, _tau: f64, y: &State, dy: &mut State) {
        let (h, v, tau) = (y[0], y[1], y[5]);
        let f_b = self.bearing(tau).spring(h);
        let (c_b, c_d) = self.damping;
        let slope = if self.up {
            self.protocol.rate
        } else {
            -self.protocol.rate
        };
        dy[0] = v;
        dy[1] = self.b.force(h, self.branch) + f_b - (c_b + c_d) * v - self.b.preload;
        dy[2] = f_b * slope;
        dy[3] = c_b * v * v;
        dy[4] = c_d * v * v;
        dy[5] = 1.0;
    }

    fn solout(&mut self, tau: f64, y: &State, dy: &State) -> bool {
        let s = (tau, *y, dy[1]);
        let rec = &mut *self.rec;
        if self.watch {
            let p = &rec.cur.1;
            if self.dir * p[1] > 0.0 && self.dir * y[1] <= 0.0 {
                rec.event = Some(Event::Reversal);
            }
            if rec.inside != (y[0] < MIN_START_H0) {
                if rec.event == Some(Event::Reversal) {
                    // both in one step: the earlier
                    let q = quintic(&rec.cur, &s);
                    if q.root(|h, _| h - MIN_START_H0) < q.root(|_, v| v) {
                        rec.event = Some(Event::Zone);
                    }
                } else {
                    rec.event = Some(Event::Zone);
                }
            }
            if rec.event.is_some() {
                rec.prev = rec.cur;
                rec.cur = s;
                return true;
            }
        }
        rec.steps += 1;
        if let Some(k) = rec.keep.as_mut() {
            k.push(RampPoint {
                tau,
                flying: self.protocol.flying(tau, self.up),
                spacing: y[0],
                speed: y[1],
                force: self.b.force(y[0], self.branch),
                up: self.up,
            });
        }
        rec.prev = rec.cur;
        rec.cur = s;
        rec.steps >= CHUNK
    }
}

fn sample(s: &(f64, State, f64)) -> Sample {
    Sample {
        tau: s.0,
        h: s.1[0],
        v: s.1[1],
        a: s.2,
    }
}

fn quintic(p: &(f64, State, f64), q: &(f64, State, f64)) -> Quintic {
    Quintic::new(&sample(p), &sample(q))
}

/// The walk's state between legs.
struct Walker<'a> {
    b: &'a Balance<'a>,
    protocol: Protocol,
    damping: (f64, f64),
    rtol: f64,
    atol: f64,
    max_step: f64,
    trace: Option<Vec<RampPoint>>,
    steps: u64,
}

impl Walker<'_> {
    /// Adds the point at `tau` with (h, h', f) on leg `up` to the trace, if kept.
    fn mark(&mut self, tau: f64, (h, v, f): (f64, f64, f64), up: bool) {
        let flying = self.protocol.flying(tau, up);
        if let Some(t) = self.trace.as_mut() {
            t.push(RampPoint {
                tau,
                flying,
                spacing: h,
                speed: v,
                force: f,
                up,
            });
        }
    }

    /// One solver call from `(tau, y)` on `branch` towards `tau_end` on leg
    /// `up`, stopped by an event (when `watch`) or after [`CHUNK`] steps.
    fn call(
        &mut self,
        (tau, y): (f64, State),
        (branch, up, inside): (Branch, bool, bool),
        tau_end: f64,
        watch: bool,
    ) -> Result<Rec> {
        let mut rec = Rec {
            inside,
            prev: (tau, y, 0.0),
            cur: (tau, y, 0.0),
            event: None,
            steps: 0,
            keep: if watch { self.trace.take() } else { None },
        };
        let leg = Leg {
            b: self.b,
            protocol: &self.protocol,
            branch,
            up,
            damping: self.damping,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            watch,
            rec: &mut rec,
        };
        let mut dy = State::zeros();
        leg.system(tau, &y, &mut dy);
        leg.rec.prev.2 = dy[1];
        leg.rec.cur.2 = dy[1];
        let h_max = self.max_step.min(tau_end - tau);
        let result = Dop853::from_param(
            leg,
            tau,
            tau_end,
            0.0,
            y,
            self.rtol,
            self.atol,
            0.9,
            0.0,
            0.333,
            6.0,
            h_max,
            0.0,
            u32::MAX,
            u32::MAX,
            OutputType::Sparse,
        )
        .integrate();
        if watch {
            self.trace = rec.keep.take();
        }
        result.map_err(|e| Error::Failed {
            what: "ramp".into(),
            message: format!("the integration failed at tau = {tau:e}: {e:?}"),
        })?;
        self.steps += rec.steps;
        if self.steps > MAX_STEPS {
            return Err(Error::Failed {
                what: "ramp".into(),
                message: format!(
                    "more than {MAX_STEPS} steps: the ramp is too slow for its budget"
                ),
            });
        }
        Ok(rec)
    }

    /// Integrates from `(tau, y)` on `branch` to `tau_end` on leg `up`, or
    /// to the first event (located, and polished by integrating again from
    /// its step's start): the state where it stopped and the event.
    fn leg(
        &mut self,
        (mut tau, mut y): (f64, State),
        (branch, up, inside): (Branch, bool, bool),
        tau_end: f64,
    ) -> Result<((f64, State), Option<Event>)> {
        loop {
            if tau >= tau_end {
                return Ok(((tau, y), None));
            }
            let rec = self.call((tau, y), (branch, up, inside), tau_end, true)?;
            let Some(event) = rec.event else {
                (tau, y) = (rec.cur.0, rec.cur.1);
                continue;
            };
            let q = quintic(&rec.prev, &rec.cur);
            let s = match event {
                Event::Reversal => q.root(|_, v| v),
                Event::Zone => q.root(|h, _| h - MIN_START_H0),
            };
            let (t0, y0) = (rec.prev.0, rec.prev.1);
            let at = q.tau(s).clamp(t0, rec.cur.0);
            let mut end = (t0, y0);
            while at - end.0 > 4.0 * f64::EPSILON * at.abs() {
                let r = self.call(end, (branch, up, inside), at, false)?;
                end = (r.cur.0, r.cur.1);
            }
            if event == Event::Reversal {
                end.1[1] = 0.0;
            }
            let f = self.b.force(end.1[0], branch);
            self.mark(end.0, (end.1[0], end.1[1], f), up);
            return Ok((end, Some(event)));
        }
    }
}

/// The ramp `protocol` on `scene` from its flying equilibrium at the top
/// (its `folds` give the touchdown spacing above which it is); the trace
/// kept when `keep`.
pub fn run(scene: &Scene, folds: &Folds, protocol: &Protocol, keep: bool) -> Result<RampRun> {
    let b = super::balance(scene)?;
    let Some(h0) = flight(&b, folds.touchdown.spacing, protocol.top) else {
        return Err(Error::invalid(
            Param::RampTop,
            protocol.top * scene.surface().sigma,
            "has no flying equilibrium (it must be above the touchdown fold)",
        ));
    };
    let bearing = scene.spec().bearing.expect("balance() refused no bearing");
    let c_b = b.bearing.damping;
    let c_d = scene.dimless().damping.unwrap_or(0.0);
    let solver = &scene.spec().solver;
    let period = bearing.period() / scene.time_scale();
    let mut w = Walker {
        b: &b,
        protocol: *protocol,
        damping: (c_b, c_d),
        rtol: solver.rtol,
        atol: solver.atol,
        max_step: MAX_STEP_PERIODS * period,
        trace: keep.then(Vec::new),
        steps: 0,
    };
    let start = RampPoint {
        tau: 0.0,
        flying: protocol.top,
        spacing: h0,
        speed: 0.0,
        force: b.force(h0, Branch::Load),
        up: false,
    };
    if let Some(t) = w.trace.as_mut() {
        t.push(start);
    }
    let (turn, end) = (protocol.turn(), protocol.end());
    let mut state = (0.0, State::from([h0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    let (mut branch, mut up, mut inside) = (Branch::Load, false, h0 < MIN_START_H0);
    let (mut touchdown, mut takeoff, mut contacts) = (None, None, 0usize);
    let mut h_min = h0;
    let mut interface = 0.0;
    let unload_loss = |a: f64, z: f64| {
        let (lo, hi) = (a.min(z), a.max(z));
        let gap = b.law.work(lo, hi, Branch::Load) - b.law.work(lo, hi, Branch::Unload);
        if z >= a { gap } else { -gap }
    };
    while state.0 < end {
        let stop = if up { end } else { turn };
        let from = state;
        let (at, event) = w.leg(from, (branch, up, inside), stop)?;
        if branch == Branch::Unload {
            interface += unload_loss(from.1[0], at.1[0]);
        }
        state = at;
        h_min = h_min.min(state.1[0]);
        match event {
            // the turn, where the up leg begins, or the end
            None if up => break,
            None => {
                up = true;
                let f = b.force(state.1[0], branch);
                w.mark(state.0, (state.1[0], state.1[1], f), true);
            }
            Some(Event::Zone) => {
                let h_f = protocol.flying(state.0, up);
                if inside {
                    contacts += 1;
                    takeoff = Some(h_f);
                } else if touchdown.is_none() {
                    touchdown = Some(h_f);
                }
                inside = !inside;
            }
            Some(Event::Reversal) => {
                let h = state.1[0];
                let f_b = Bearing {
                    h_f: protocol.flying(state.0, up),
                    ..b.bearing
                }
                .spring(h);
                let at_rest = |branch| b.force(h, branch) + f_b - b.preload;
                match stick_rule(at_rest(Branch::Load), at_rest(Branch::Unload), 0.0) {
                    Some(next) => branch = next,
                    None => {
                        // held until a branch moves it (module documentation)
                        let (release, next_up) = hold(&b, protocol, h, state.0, up);
                        let hf0 = protocol.flying(state.0, up);
                        let hf1 = protocol.flying(release.min(end), next_up);
                        if next_up && !up {
                            // held through the turn: both legs' ends at it
                            let f = b.force(h, branch);
                            w.mark(turn, (h, 0.0, f), false);
                            w.mark(turn, (h, 0.0, f), true);
                        }
                        let u = |h_f: f64| Bearing { h_f, ..b.bearing }.energy(h);
                        // the base's work on the held slider: U_b's change (dU_b/dtau = F_b h_f')
                        state.1[2] += u(hf1) - u(hf0);
                        state.0 = release.min(end);
                        state.1[5] = state.0;
                        up = next_up;
                        branch = if up { Branch::Unload } else { Branch::Load };
                        w.mark(state.0, (h, 0.0, b.force(h, branch)), up);
                    }
                }
            }
        }
    }
    let (h_end, v_end) = (state.1[0], state.1[1]);
    let at_top = |h: f64| {
        Bearing {
            h_f: protocol.top,
            ..b.bearing
        }
        .energy(h)
    };
    let (lo, hi) = (h0.min(h_end), h0.max(h_end));
    let load_work = b.law.work(lo, hi, Branch::Load);
    let u_load_change = if h_end >= h0 { -load_work } else { load_work };
    let balance = RampBalance {
        ramp_work: state.1[2],
        kinetic: 0.5 * v_end * v_end,
        potential_change: u_load_change + at_top(h_end) - at_top(h0) + b.preload * (h_end - h0),
        interface,
        bearing_damping: state.1[3],
        damper: state.1[4],
    };
    Ok(RampRun {
        protocol: *protocol,
        touchdown,
        takeoff,
        contacts,
        inside_at_end: inside,
        h_min,
        balance,
        steps: w.steps,
        trace: w.trace.unwrap_or_default(),
    })
}

/// When a slider held at `h` since `tau` (on leg `up`) is moved on, and on
/// which leg: down, when h_f falls to h_f,load(h); else up, when it rises to
/// h_f,unload(h) (possibly past the end: then it is held to the end).
fn hold(b: &Balance, p: &Protocol, h: f64, tau: f64, up: bool) -> (f64, bool) {
    if !up {
        let h_load = b.flying_height(h, Branch::Load);
        if h_load > p.bottom {
            return (p.time_at(h_load, false).max(tau), false);
        }
    }
    let h_unload = b.flying_height(h, Branch::Unload);
    (p.time_at(h_unload, true).max(tau).max(p.turn()), true)
}
