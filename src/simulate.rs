//! The impact simulator: strokes on one branch, located reversals, the stick rule.
//!
//! ```text
//! h'' = f(h, branch) - p - c_d h'       branch = Load while h' < 0, Unload while h' > 0
//! start  h(0) = h0, h'(0) = -V_in
//! at h' = 0 (a reversal, located to integrator accuracy):
//!     f_unload - p > 0            -> outward stroke on Unload
//!     f_load - p < 0              -> inward stroke on Load
//!     f_unload - p <= 0 <= f_load - p  -> stuck
//! end: rebound (h = h0 moving out; e = V_out / V_in), stuck, captured (reversal or time limit)
//! ```
//! (MODEL.md section 5.) Each stroke is one ode_solvers run in dimensionless
//! time, stopped by `solout` on the step where h' changes sign (or h reaches
//! h0). The event is bracketed by a quintic Hermite through (h, h', h'') at the
//! step's ends, then polished by Newton on h' (or h - h0) with short
//! re-integrations from the step's start, so its error is the integrator's.
//!
//! Stiffness detection of ode_solvers is switched off (`n_stiff = u32::MAX`):
//! this is a one-degree-of-freedom oscillator whose fastest time scale (the
//! contact period) has to be resolved for accuracy anyway, so the stability-
//! limited step is the accuracy-limited step. Runaway work is bounded instead by
//! a step limit per stroke (an error), the reversal limit and the time limit
//! (both reported as `captured`).

use crate::error::{Error, Result};
use crate::force::{Branch, Contact, ForceLaw};
use crate::hermite::{Quintic, Sample};
use crate::scene::{Dimless, Method, Solver};
use ode_solvers::dop_shared::{IntegrationError, Stats as OdeStats};
use ode_solvers::{Dop853, Dopri5, OutputType, Rk4, System, Vector2};

/// Most accepted steps one stroke may take before the run is an error.
pub const MAX_STEPS_PER_STROKE: u32 = 200_000;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// back at the start gap, moving out
    Rebound,
    /// at rest where neither branch can move the slider
    Stuck,
    /// still bouncing at the reversal or time limit
    Captured,
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Outcome::Rebound => "rebound",
            Outcome::Stuck => "stuck",
            Outcome::Captured => "captured",
        })
    }
}

/// Which limit ended a captured run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    Reversals,
    Time,
}

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Limit::Reversals => "reversals",
            Limit::Time => "time",
        })
    }
}

/// Counters of one run (no wall time: output stays reproducible).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// right-hand-side evaluations, polishing included
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// rejected steps
    pub n_rejected: u64,
    /// located events (reversals, contact edges and the final crossing)
    pub n_events: u64,
    /// events whose Newton polish did not converge in 6 iterations (the last
    /// re-integrated state was kept); 0 in every scene tested
    pub n_unpolished: u64,
    /// strokes integrated
    pub n_strokes: u64,
}

impl Stats {
    fn add(&mut self, s: &OdeStats) {
        self.n_eval += u64::from(s.num_eval);
        self.n_steps += u64::from(s.accepted_steps);
        self.n_rejected += u64::from(s.rejected_steps);
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{} evaluations, {} steps ({} rejected), {} strokes, {} events",
            self.n_eval, self.n_steps, self.n_rejected, self.n_strokes, self.n_events
        )?;
        if self.n_unpolished > 0 {
            write!(f, " ({} not polished to convergence)", self.n_unpolished)?;
        }
        Ok(())
    }
}

/// One row of a trace: an accepted step or a located event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracePoint {
    pub sample: Sample,
    pub branch: Branch,
    /// interface force f(h, branch) (dimensionless)
    pub force: f64,
    /// "step", "start", "reversal", "rebound", "stuck", "captured"
    pub kind: &'static str,
}

/// The dimensionless result of one ODE run.
#[derive(Debug, Clone, PartialEq)]
pub struct OdeRun {
    pub outcome: Outcome,
    /// V_out (0 unless rebound)
    pub v_out: f64,
    /// first maximum approach
    pub h_min: f64,
    pub reversals: u32,
    pub h_final: f64,
    pub tau_end: f64,
    /// time with f(h, branch) > 0 during the first approach and the first outward stroke
    pub contact_time: f64,
    /// the limit that ended a captured run
    pub limit: Option<Limit>,
    pub stats: Stats,
}

/// How a stroke ended.
enum StrokeEnd {
    Reversal(Sample),
    ReachedStart(Sample),
    TimeLimit(Sample),
    /// the sphere's contact edge h = 0 (where its force has a kink or a jump)
    Edge(Sample),
    /// a damped slider creeping to rest without a sign change of v
    Rest(Sample),
}

/// What `solout` watches for.
#[derive(Clone, Copy)]
enum Watch {
    /// h' changes sign from `dir`
    Reversal,
    /// h reaches the start gap moving out
    Start,
    /// h crosses the contact edge of the sphere
    Edge,
    /// |v| and |h''| below the rest thresholds (damped scenes only)
    Rest,
}

/// The right-hand side of one stroke, with the step recorder.
struct Stroke<'a> {
    law: &'a ForceLaw,
    branch: Branch,
    preload: f64,
    damping: Option<f64>,
    /// -1 inward, +1 outward
    dir: f64,
    h_stop: Option<f64>,
    /// the sphere's contact edge, where the step is cut
    h_edge: Option<f64>,
    /// (|v|, |h''|) below which a damped slider counts as at rest
    rest: Option<(f64, f64)>,
    /// solout receives the derivative at the step's end (false for Rk4)
    dy_at_end: bool,
    rec: &'a mut Recorder,
}

/// Steps seen by `solout`.
struct Recorder {
    prev: Sample,
    cur: Sample,
    event: Option<Watch>,
    extra_evals: u64,
    /// accepted steps of this stroke, when tracing or timing contact
    keep: Option<Vec<Sample>>,
}

impl Stroke<'_> {
    #[inline]
    fn accel(&self, h: f64, v: f64) -> f64 {
        accel(self.law, self.branch, self.preload, self.damping, h, v)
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
        self.rec.event.is_some()
    }
}

/// h'' = f(h, branch) - p - c_d h'.
#[inline]
fn accel(
    law: &ForceLaw,
    branch: Branch,
    preload: f64,
    damping: Option<f64>,
    h: f64,
    v: f64,
) -> f64 {
    let mut a = law.force(h, branch) - preload;
    if let Some(c) = damping {
        a -= c * v;
    }
    a
}

/// Runs one solver from `start` to `tau_end` on `stroke`; `h_first` is the
/// first step to try (0: let the solver choose).
fn integrate(
    solver: &Solver,
    stroke: Stroke,
    start: &Sample,
    tau_end: f64,
    h_max: f64,
    h_first: f64,
) -> std::result::Result<OdeStats, IntegrationError> {
    let y0 = Vector2::new(start.h, start.v);
    let (rtol, atol) = (solver.rtol, solver.atol);
    match solver.method {
        Method::Dopri5 => Dopri5::from_param(
            stroke,
            start.tau,
            tau_end,
            0.0,
            y0,
            rtol,
            atol,
            0.9,
            0.04,
            0.2,
            10.0,
            h_max,
            h_first,
            MAX_STEPS_PER_STROKE,
            u32::MAX,
            OutputType::Sparse,
        )
        .integrate(),
        Method::Dop853 => Dop853::from_param(
            stroke,
            start.tau,
            tau_end,
            0.0,
            y0,
            rtol,
            atol,
            0.9,
            0.0,
            0.333,
            6.0,
            h_max,
            h_first,
            MAX_STEPS_PER_STROKE,
            u32::MAX,
            OutputType::Sparse,
        )
        .integrate(),
        Method::Rk4 => {
            let end = tau_end.min(start.tau + solver.step * f64::from(MAX_STEPS_PER_STROKE));
            Rk4::new(stroke, start.tau, y0, end, solver.step.min(end - start.tau)).integrate()
        }
    }
}

/// Simulates one impact in dimensionless units.
pub struct Simulator<'a> {
    pub law: &'a ForceLaw,
    pub scene: Dimless,
    pub solver: Solver,
    pub max_reversals: u32,
}

impl Simulator<'_> {
    fn stroke<'r>(
        &'r self,
        branch: Branch,
        rec: &'r mut Recorder,
        h_stop: Option<f64>,
    ) -> Stroke<'r> {
        Stroke {
            law: self.law,
            branch,
            preload: self.scene.preload,
            damping: self.scene.damping,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            h_stop,
            h_edge: (self.law.contact == Contact::Sphere).then_some(0.0),
            rest: self.scene.damping.map(|_| self.rest_thresholds()),
            dy_at_end: self.solver.method != Method::Rk4,
            rec,
        }
    }

    /// (|v|, |h''|) below which a damped slider is at rest: 1e-9 of the largest
    /// speed and of the adhesion / pull-off / preload force scale. An overdamped
    /// slider creeps towards the edge of the stick region with v -> 0 and never
    /// changes sign, so without this it would run into the time or step limit.
    fn rest_thresholds(&self) -> (f64, f64) {
        let c = &self.law.coef;
        let scale = c.adhesion.max(c.pull_off).max(self.scene.preload);
        let scale = if scale > 0.0 { scale } else { c.hertz };
        (1e-9 * self.speed_bound(), 1e-9 * scale)
    }

    /// Largest speed the slider can reach (energy bound), for the step-size cap.
    fn speed_bound(&self) -> f64 {
        let c = &self.law.coef;
        let well = c.kernel.map_or(0.0, |k| 2.0 * k.gam_inf() * c.adhesion);
        let drop = self.scene.preload * (self.scene.h0 + 1.0);
        (self.scene.v_in.powi(2) + 2.0 * (well + drop)).sqrt()
    }

    /// Integrates without events from `from` to `tau`, returning the end state.
    fn advance(
        &self,
        branch: Branch,
        from: &Sample,
        tau: f64,
        stats: &mut Stats,
    ) -> Result<Sample> {
        if tau <= from.tau {
            return Ok(*from);
        }
        let mut rec = Recorder {
            prev: *from,
            cur: *from,
            event: None,
            extra_evals: 0,
            keep: None,
        };
        let mut stroke = self.stroke(branch, &mut rec, None);
        // no event tests while polishing
        stroke.dir = 0.0;
        stroke.h_edge = None;
        stroke.rest = None;
        let solver = Solver {
            step: tau - from.tau,
            ..self.solver
        };
        // The span is shorter than an accepted step: try it as one step.
        let s = integrate(&solver, stroke, from, tau, f64::INFINITY, tau - from.tau).map_err(
            |source| Error::Integration {
                stage: "event polishing".into(),
                source,
            },
        )?;
        stats.add(&s);
        let end = rec.cur;
        let a = self.stroke_accel(branch, end.h, end.v);
        stats.n_eval += 1 + rec.extra_evals;
        Ok(Sample { a, ..end })
    }

    fn stroke_accel(&self, branch: Branch, h: f64, v: f64) -> f64 {
        accel(
            self.law,
            branch,
            self.scene.preload,
            self.scene.damping,
            h,
            v,
        )
    }

    /// Locates the event in the step (p, q), before step fraction `s_hi`, and polishes it.
    fn locate(
        &self,
        branch: Branch,
        watch: Watch,
        p: &Sample,
        q: &Sample,
        s_hi: f64,
        stats: &mut Stats,
    ) -> Result<Sample> {
        let quintic = Quintic::new(p, q);
        let h0 = self.scene.h0;
        let g = |h: f64, v: f64| match watch {
            Watch::Reversal | Watch::Rest => v,
            Watch::Start => h - h0,
            Watch::Edge => h,
        };
        let mut tau = quintic.tau(quintic.root_in(0.0, s_hi, g));
        let tau_hi = quintic.tau(s_hi);
        let dt = q.tau - p.tau;
        let mut state = *q;
        let mut converged = false;
        for _ in 0..6 {
            state = self.advance(branch, p, tau, stats)?;
            let (resid, rate) = match watch {
                Watch::Reversal | Watch::Rest => (state.v, state.a),
                Watch::Start => (state.h - h0, state.v),
                Watch::Edge => (state.h, state.v),
            };
            if rate == 0.0 {
                converged = resid == 0.0;
                break;
            }
            let next = (tau - resid / rate).clamp(p.tau, tau_hi);
            let shift = next - tau;
            if shift.abs() <= 1e-4 * dt {
                // A Newton step this small is finished by Taylor expansion about the
                // integrated state instead of another re-integration: its error is
                // |jerk| shift^3 / 6 <= 2e-13 |jerk| dt^3 (and jerk = f' v is ~0 at a reversal).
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
        match watch {
            Watch::Reversal => state.v = 0.0,
            Watch::Edge => state.h = 0.0,
            Watch::Start | Watch::Rest => {}
        }
        Ok(state)
    }

    /// Integrates one stroke from `start` until its event or the time limit.
    fn run_stroke(
        &self,
        branch: Branch,
        start: &Sample,
        keep: bool,
        stats: &mut Stats,
    ) -> Result<(StrokeEnd, Vec<Sample>)> {
        let h_stop = (branch == Branch::Unload).then_some(self.scene.h0);
        let mut rec = Recorder {
            prev: *start,
            cur: *start,
            event: None,
            extra_evals: 0,
            keep: keep.then(Vec::new),
        };
        let stroke = self.stroke(branch, &mut rec, h_stop);
        // Cap the step so free flight cannot jump across the GW contact zone,
        // where the forces switch on over a few sigma. The sphere needs no cap:
        // every step across its contact edge h = 0 is cut there (Watch::Edge).
        let h_max = match self.law.contact {
            Contact::Gw => 4.0 / self.speed_bound(),
            Contact::Sphere => f64::INFINITY,
        };
        let s = integrate(&self.solver, stroke, start, self.scene.max_time, h_max, 0.0).map_err(
            |source| Error::Integration {
                stage: format!(
                    "the {branch} stroke starting at tau = {:.6e}, h = {:.6}",
                    start.tau, start.h
                ),
                source,
            },
        )?;
        stats.add(&s);
        stats.n_eval += rec.extra_evals;
        stats.n_strokes += 1;
        let mut kept = rec.keep.take().unwrap_or_default();
        if !(rec.cur.h.is_finite() && rec.cur.v.is_finite()) {
            return Err(Error::NonFinite {
                what: "state".into(),
                tau: rec.cur.tau,
            });
        }
        let end = match rec.event {
            // Rk4 stops at its step limit before the time limit without an error of
            // its own (the adaptive solvers return MaxNumStepReached): make it one.
            None if rec.cur.tau < self.scene.max_time * (1.0 - 1e-12) => {
                return Err(Error::Integration {
                    stage: format!("the {branch} stroke starting at tau = {:.6e}", start.tau),
                    source: IntegrationError::MaxNumStepReached {
                        x: rec.cur.tau,
                        n_step: MAX_STEPS_PER_STROKE,
                    },
                });
            }
            None => StrokeEnd::TimeLimit(rec.cur),
            Some(Watch::Rest) => StrokeEnd::Rest(rec.cur),
            Some(watch) => {
                let (p, q) = (rec.prev, rec.cur);
                // On an outward stroke the slider may pass h0 and turn back inside
                // one step (h(q) < h0 again): the crossing comes first if h at the
                // turning point is past h0. The crossing is then sought before it.
                let (watch, s_hi) = match (watch, h_stop) {
                    (Watch::Reversal, Some(h0)) => {
                        let qu = Quintic::new(&p, &q);
                        let s_rev = qu.root(|_, v| v);
                        if qu.eval(s_rev).0 >= h0 {
                            (Watch::Start, s_rev)
                        } else {
                            (Watch::Reversal, 1.0)
                        }
                    }
                    _ => (watch, 1.0),
                };
                let ev = self.locate(branch, watch, &p, &q, s_hi, stats)?;
                kept.pop();
                kept.push(ev);
                match watch {
                    Watch::Reversal => StrokeEnd::Reversal(ev),
                    Watch::Start => StrokeEnd::ReachedStart(ev),
                    Watch::Edge => StrokeEnd::Edge(ev),
                    Watch::Rest => StrokeEnd::Rest(ev),
                }
            }
        };
        Ok((end, kept))
    }

    /// Time with f(h, branch) > 0 over the kept samples of a stroke (start prepended).
    fn repulsive_time(&self, branch: Branch, start: &Sample, samples: &[Sample]) -> f64 {
        let mut total = 0.0;
        let mut p = *start;
        let mut fp = self.law.force(p.h, branch);
        for q in samples {
            let fq = self.law.force(q.h, branch);
            let dt = q.tau - p.tau;
            if fp > 0.0 && fq > 0.0 {
                total += dt;
            } else if (fp > 0.0) != (fq > 0.0) {
                let qu = Quintic::new(&p, q);
                let s = qu.root(|h, _| self.law.force(h, branch));
                total += if fp > 0.0 { s * dt } else { (1.0 - s) * dt };
            }
            p = *q;
            fp = fq;
        }
        total
    }

    /// Runs the impact; `trace` collects every accepted step and event when given.
    pub fn run(&self, mut trace: Option<&mut Vec<TracePoint>>) -> Result<OdeRun> {
        let mut stats = Stats::default();
        let mut state = Sample {
            tau: 0.0,
            h: self.scene.h0,
            v: -self.scene.v_in,
            a: self.stroke_accel(Branch::Load, self.scene.h0, -self.scene.v_in),
        };
        stats.n_eval += 1;
        let push = |trace: &mut Option<&mut Vec<TracePoint>>,
                    s: &Sample,
                    branch: Branch,
                    kind: &'static str| {
            if let Some(t) = trace.as_deref_mut() {
                t.push(TracePoint {
                    sample: *s,
                    branch,
                    force: self.law.force(s.h, branch),
                    kind,
                });
            }
        };
        push(&mut trace, &state, Branch::Load, "start");
        let mut branch = Branch::Load;
        let mut reversals = 0u32;
        let mut h_min = f64::NAN;
        let mut contact_time = 0.0;
        loop {
            // The first bounce: the approach and the first outward stroke (cut at edges).
            let timing = reversals == 0 || (reversals == 1 && branch == Branch::Unload);
            let keep = timing || trace.is_some();
            let (end, samples) = self.run_stroke(branch, &state, keep, &mut stats)?;
            if timing {
                contact_time += self.repulsive_time(branch, &state, &samples);
            }
            if let Some(t) = trace.as_deref_mut() {
                for s in samples.iter().take(samples.len().saturating_sub(1)) {
                    t.push(TracePoint {
                        sample: *s,
                        branch,
                        force: self.law.force(s.h, branch),
                        kind: "step",
                    });
                }
            }
            let finish = |outcome, s: Sample, v_out, reversals, h_min: f64, limit| OdeRun {
                outcome,
                v_out,
                h_min: if h_min.is_nan() { s.h } else { h_min },
                reversals,
                h_final: s.h,
                tau_end: s.tau,
                contact_time,
                limit,
                stats,
            };
            match end {
                StrokeEnd::TimeLimit(s) if reversals == 0 => {
                    return Err(Error::invalid(
                        "max-time",
                        format!("{:e} t_s", self.scene.max_time),
                        &format!(
                            "the slider has not reached the disk by then (h = {:.4} sigma): raise it",
                            s.h
                        ),
                    ));
                }
                StrokeEnd::Edge(s) => {
                    push(&mut trace, &s, branch, "edge");
                    state = s;
                    continue;
                }
                StrokeEnd::TimeLimit(s) => {
                    push(&mut trace, &s, branch, "captured");
                    return Ok(finish(
                        Outcome::Captured,
                        s,
                        0.0,
                        reversals,
                        h_min,
                        Some(Limit::Time),
                    ));
                }
                StrokeEnd::ReachedStart(s) => {
                    push(&mut trace, &s, branch, "rebound");
                    return Ok(finish(Outcome::Rebound, s, s.v, reversals, h_min, None));
                }
                StrokeEnd::Reversal(s) | StrokeEnd::Rest(s) => {
                    reversals += 1;
                    if reversals == 1 {
                        h_min = s.h;
                    }
                    // At rest the residual force is held by the damper: it counts as zero.
                    let slack = match end {
                        StrokeEnd::Rest(_) => {
                            self.scene.damping.unwrap_or(0.0) * s.v.abs() + self.rest_thresholds().1
                        }
                        _ => 0.0,
                    };
                    let s = Sample { v: 0.0, ..s };
                    let f_load = self.law.load(s.h) - self.scene.preload;
                    let f_unload = self.law.unload(s.h) - self.scene.preload;
                    let next = if f_unload > slack {
                        Branch::Unload
                    } else if f_load < -slack {
                        Branch::Load
                    } else {
                        push(&mut trace, &s, branch, "stuck");
                        return Ok(finish(Outcome::Stuck, s, 0.0, reversals, h_min, None));
                    };
                    push(&mut trace, &s, branch, "reversal");
                    if reversals >= self.max_reversals {
                        return Ok(finish(
                            Outcome::Captured,
                            s,
                            0.0,
                            reversals,
                            h_min,
                            Some(Limit::Reversals),
                        ));
                    }
                    branch = next;
                    state = Sample {
                        a: if next == Branch::Unload {
                            f_unload
                        } else {
                            f_load
                        },
                        ..s
                    };
                }
            }
        }
    }
}
