//! Event location: a reversal (h' = 0), the return to the start gap (h = h0),
//! the sphere's contact edge (h = 0) or rest, inside one accepted step.
//!
//! The event is bracketed by a quintic Hermite through (h, h', h'') at the
//! step's ends, then polished by Newton on the event function with short
//! re-integrations from the step's start, so its error is the integrator's.

use super::integrator::{Recorder, Watch, integrate};
use super::run::Losses;
use super::run::Stats;
use super::solver::SolverSettings;
use super::strokes::Simulator;
use crate::error::{Error, Result};
use crate::model::Branch;
use crate::numerics::hermite::{Quintic, Sample};

/// A span shorter than this many ulps of the time is advanced by a Taylor step,
/// not integrated: ode_solvers stops with "step size underflow" at a step of
/// 10 ulps of its time (it happens where an accepted step ends a few ulps
/// before an event, as at the sphere's pull-off edge near v_c). The Taylor
/// step's error there, |jerk| span^3 / 6, is ~1e-40.
const TAYLOR_SPAN_ULPS: f64 = 100.0;

/// Newton iterations allowed per event (each one re-integrates part of a step).
const MAX_POLISH: usize = 6;

/// A Newton shift below this fraction of the step is finished by Taylor
/// expansion instead of a re-integration: its error is |jerk| shift^3 / 6 <=
/// 2e-13 |jerk| dt^3 (and jerk = f' v is ~0 at a reversal).
const TAYLOR_SHIFT: f64 = 1e-4;

/// In a linear bearing's free flight ([`super::osculating`]) a step may
/// span a good part of a bearing period, and a reversal there has the
/// jerk -c h'' of the bearing's damper: a Taylor finish's speed error
/// |jerk| shift^2 / 2 is held where the direct state held it by measuring
/// the shift against at most this fraction of a period (about the direct
/// state's flight step) instead of the whole step.
const FLIGHT_STEP_PERIODS: f64 = 0.05;

impl Simulator<'_> {
    /// Integrates without events from `from` to `tau`, returning the end
    /// state and the losses on the way (none over a Taylor step: it is taken
    /// only over spans of ~1e-14 of a step, at an event where the losses'
    /// power vanishes or is bounded).
    pub(super) fn advance(
        &self,
        on: (Branch, f64),
        from: &Sample,
        tau: f64,
        stats: &mut Stats,
    ) -> Result<(Sample, Losses)> {
        if tau <= from.tau {
            return Ok((*from, Losses::default()));
        }
        let span = tau - from.tau;
        if span <= TAYLOR_SPAN_ULPS * f64::EPSILON * tau.abs() {
            let s = Sample {
                tau,
                h: from.h + span * (from.v + 0.5 * span * from.a),
                v: from.v + span * from.a,
                a: from.a,
            };
            return Ok((s, Losses::default()));
        }
        let mut rec = Recorder::new(from, false, false);
        let mut stroke = self.stroke(on, &mut rec, None);
        // no event tests while polishing
        stroke.dir = 0.0;
        stroke.h_edge = None;
        stroke.h_zone = None;
        stroke.h_band = None;
        stroke.rest = None;
        stroke.energy = None;
        let solver = SolverSettings {
            step: span,
            ..self.solver
        };
        // The span is shorter than an accepted step: try it as one step.
        let s = integrate(&solver, stroke, from, tau, f64::INFINITY, span).map_err(|source| {
            Error::Integration {
                stage: "event polishing".into(),
                source,
            }
        })?;
        stats.add(&s);
        // rec.cur.a is h'' at the end: the solver's last evaluation (Rk4: solout's)
        stats.n_eval += rec.extra_evals;
        Ok((rec.cur, rec.losses))
    }

    /// Locates the event in the step (p, q), before step fraction `s_hi`, and
    /// polishes it: the state there, and the losses from p to it (a Newton
    /// shift finished by Taylor expansion, at most 1e-4 of the step, adds
    /// none: the losses' power is O(v) at a reversal and 0 out of contact).
    pub(super) fn locate(
        &self,
        on: (Branch, f64),
        watch: Watch,
        p: &Sample,
        q: &Sample,
        s_hi: f64,
        stats: &mut Stats,
    ) -> Result<(Sample, Losses)> {
        let edge = self.law.edge_ahead(on.0, p.h, on.1).unwrap_or(0.0);
        let level = match watch {
            Watch::Reversal | Watch::Rest => Level::Speed,
            Watch::Start => Level::Height(self.scene.h0),
            Watch::Edge => Level::Height(edge),
        };
        let (mut state, losses) = self.polish(on, level, p, q, s_hi, stats)?;
        match watch {
            Watch::Reversal => state.v = 0.0,
            Watch::Edge => {
                // h'' on the edge itself, so that the sample is consistent (its
                // force is read back from h'' for the contact time)
                state.h = edge;
                state.a = self.accel(on, state.h, state.v);
                stats.n_eval += 1;
            }
            Watch::Start | Watch::Rest => {}
        }
        Ok((state, losses))
    }

    /// Where the step (p, q) crosses the GW contact zone's edge h_c
    /// ([`super::stroke_walk::CONTACT_ZONE_H`]), polished as an event: the time
    /// from the step's quintic, the state there by re-integration from p (one
    /// step, usually), then a Newton shift of dt = -(h - h_c) / v finished by
    /// Taylor expansion, so that its speed carries the integrator's error
    /// rather than the interpolant's. Returns the state with h = h_c.
    pub(super) fn locate_crossing(
        &self,
        on: (Branch, f64),
        h_c: f64,
        p: &Sample,
        q: &Sample,
        stats: &mut Stats,
    ) -> Result<Sample> {
        let (state, _) = self.polish(on, Level::Height(h_c), p, q, 1.0, stats)?;
        Ok(Sample { h: h_c, ..state })
    }

    /// The Newton polish of the root of `level` in the step (p, q) before
    /// step fraction `s_hi`: the state there, the losses from p to it.
    fn polish(
        &self,
        on: (Branch, f64),
        level: Level,
        p: &Sample,
        q: &Sample,
        s_hi: f64,
        stats: &mut Stats,
    ) -> Result<(Sample, Losses)> {
        let quintic = Quintic::new(p, q);
        let g = |h: f64, v: f64| match level {
            Level::Speed => v,
            Level::Height(x) => h - x,
        };
        let mut tau = quintic.tau(quintic.root_in(0.0, s_hi, g));
        let tau_hi = quintic.tau(s_hi);
        let dt = match self.osculating(p) {
            Some((osc, _)) => (q.tau - p.tau).min(FLIGHT_STEP_PERIODS * osc.period()),
            None => q.tau - p.tau,
        };
        let mut state = *q;
        let mut losses = Losses::default();
        let mut converged = false;
        for _ in 0..MAX_POLISH {
            (state, losses) = self.advance(on, p, tau, stats)?;
            let (resid, rate) = match level {
                Level::Speed => (state.v, state.a),
                Level::Height(x) => (state.h - x, state.v),
            };
            if rate == 0.0 {
                converged = resid == 0.0;
                break;
            }
            let next = (tau - resid / rate).clamp(p.tau, tau_hi);
            let shift = next - tau;
            if shift.abs() <= TAYLOR_SHIFT * dt {
                state = Sample {
                    tau: next,
                    h: state.h + shift * (state.v + 0.5 * shift * state.a),
                    v: state.v + shift * state.a,
                    a: state.a,
                };
                converged = true;
                break;
            }
            tau = next;
        }
        stats.n_events += 1;
        if !converged {
            stats.n_unpolished += 1;
        }
        Ok((state, losses))
    }
}

/// What an event's polish drives to zero.
#[derive(Clone, Copy)]
enum Level {
    /// the speed h' (a reversal, rest)
    Speed,
    /// h less this height (the start gap, an edge)
    Height(f64),
}
