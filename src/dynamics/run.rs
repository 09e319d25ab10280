//! What a run reports, shared by the ODE path (`strokes`) and the
//! exact path (`dynamics::exact`).

use crate::model::Branch;
use crate::numerics::hermite::Sample;

/// How a run ended (written in rows as its `Display` name: `rebound`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// back at the start gap, moving out
    Rebound,
    /// at rest where neither branch can move the slider
    Stuck,
    /// still bouncing at the reversal or time limit
    Captured,
    /// (a bearing run) outside the contact zone and certain never to reach it again
    Flies,
    /// (a bearing run) neither flying nor stuck at the horizon or the reversal limit
    Bouncing,
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Outcome::Rebound => "rebound",
            Outcome::Stuck => "stuck",
            Outcome::Captured => "captured",
            Outcome::Flies => "flies",
            Outcome::Bouncing => "bouncing",
        })
    }
}

/// What ends a run, besides the stick rule, the reversal limit and the time
/// horizon (which can end any run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StopRule {
    /// back at the start gap h0 moving out (a rebound): one impact, today's
    #[default]
    AtStart,
    /// h0 is no end: the run goes on through its contacts until it is stuck,
    /// or at the reversal limit or the time horizon
    Horizon,
    /// the air bearing's run (docs/MODEL.md section 14): as `Horizon`, and
    /// it also ends when the slider certainly flies (at the start, or at a
    /// reversal outside the contact zone, the energy E_f = V^2/2 + U(h) is
    /// below U at the zone's edge, U the load branch's potential and the
    /// conservative terms'); its limits end it `bouncing`, not `captured`
    Flight,
}

/// Why a run stopped (the [`Outcome`] says what the slider did).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stopped {
    /// [`StopRule::AtStart`]: back at h0 moving out
    AtStart,
    /// the stick rule held at a reversal
    Stick,
    /// the reversal limit
    Reversals,
    /// the time limit (the horizon)
    Horizon,
    /// a stroke's step budget (`integrator::max_steps`; bearing runs only,
    /// elsewhere it is an error)
    StepBudget,
    /// the certificate of flight held ([`StopRule::Flight`])
    Flies,
}

impl Stopped {
    /// The reason of a run with `outcome` and `limit` (as the engines report them).
    pub fn of(outcome: Outcome, limit: Option<Limit>) -> Stopped {
        match (outcome, limit) {
            (Outcome::Rebound, _) => Stopped::AtStart,
            (Outcome::Stuck, _) => Stopped::Stick,
            (Outcome::Flies, _) => Stopped::Flies,
            (Outcome::Captured | Outcome::Bouncing, Some(Limit::Time)) => Stopped::Horizon,
            (Outcome::Captured | Outcome::Bouncing, Some(Limit::Steps)) => Stopped::StepBudget,
            (Outcome::Captured | Outcome::Bouncing, _) => Stopped::Reversals,
        }
    }
}

/// One stay in contact: from entering the contact zone (h below its edge,
/// `stroke_walk::CONTACT_ZONE_H` for the GW ensemble, 0 for the sphere) moving
/// in to leaving it moving out. Dimensionless (tau, V = dh/dtau, F_s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stay {
    /// when and at what speed it entered (NaN where the crossing is not
    /// located: fixed-step Rk4 on the GW ensemble; tau NaN from the exact
    /// engine, which has no time)
    pub tau_in: f64,
    /// V at the entry (negative)
    pub v_in: f64,
    /// when and at what speed it left (NaN: the run ended inside)
    pub tau_out: f64,
    /// V at the exit (positive)
    pub v_out: f64,
    /// its deepest reversal
    pub h_min: f64,
    /// the interface force at `h_min` on loading after it (as `Impact::peak_force`)
    pub peak_force: f64,
    /// reversals located inside it
    pub reversals: u32,
    /// the time with net repulsive interface force of its timed strokes
    /// (every stroke under [`StopRule::Horizon`]; under `AtStart` those of the
    /// first bounce, as [`Timing::contact_time`])
    pub contact_time: f64,
    /// the losses of its strokes (from the stroke that entered to the one
    /// that left, their flight parts included): the rate-dependent terms'
    /// per channel, in the scene's order, and the viscous work
    pub losses: Losses,
    /// the interface's loss on the same strokes (pull-off and plastic work:
    /// [`Run::interface_loss`]; 0 unless [`StopRule::Flight`])
    pub interface_loss: f64,
    /// the same by kind, inside the zone and outside it
    pub interface: InterfaceLoss,
}

impl Stay {
    /// A stay entered at time `tau_in` with speed `v_in` (NaN: not located),
    /// before its first reversal.
    pub(crate) fn entered(tau_in: f64, v_in: f64) -> Stay {
        Stay {
            tau_in,
            v_in,
            tau_out: f64::NAN,
            v_out: f64::NAN,
            h_min: f64::INFINITY,
            peak_force: f64::NAN,
            reversals: 0,
            contact_time: 0.0,
            losses: Losses::default(),
            interface_loss: 0.0,
            interface: InterfaceLoss::default(),
        }
    }

    /// A reversal inside it at `h`, where the interface force on loading is
    /// `f_load`: it keeps its deepest.
    pub(crate) fn reverse(&mut self, h: f64, f_load: f64) {
        self.reversals += 1;
        if h < self.h_min {
            (self.h_min, self.peak_force) = (h, f_load);
        }
    }
}

/// The stick rule at a reversal (docs/MODEL.md section 4), both engines':
/// given the forces at rest on both branches (the law's and the scene
/// terms'), the branch that moves the slider on, or `None`: stuck. `slack`
/// widens the stick region on both sides (0 but for a damped slider at rest,
/// whose residual force the damper holds).
pub(crate) fn stick_rule(f_load: f64, f_unload: f64, slack: f64) -> Option<Branch> {
    if f_unload > slack {
        Some(Branch::Unload)
    } else if f_load < -slack {
        Some(Branch::Load)
    } else {
        None
    }
}

/// The reversal bookkeeping both engines share: the count, the first
/// maximum approach and the deepest approach (the elastic-plastic laws'
/// history, infinite before the first reversal).
#[derive(Debug, Clone, Copy)]
pub(crate) struct History {
    /// reversals so far
    pub reversals: u32,
    /// the first maximum approach (NaN before it)
    pub h_min: f64,
    /// the deepest approach so far
    pub h_m: f64,
}

impl History {
    /// Before the first reversal.
    pub fn new() -> History {
        History {
            reversals: 0,
            h_min: f64::NAN,
            h_m: f64::INFINITY,
        }
    }

    /// Counts a reversal at `h`; the deepest approach after it.
    pub fn reverse(&mut self, h: f64) -> f64 {
        self.reversals += 1;
        if self.reversals == 1 {
            self.h_min = h;
        }
        self.h_m = self.h_m.min(h);
        self.h_m
    }
}

/// Which limit ended a captured run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// the reversal limit
    Reversals,
    /// the time limit
    Time,
    /// a stroke's step budget (a bearing run's: [`StopRule::Flight`])
    Steps,
}

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Limit::Reversals => "reversals",
            Limit::Time => "time",
            Limit::Steps => "step budget",
        })
    }
}

/// One impact as an engine computed it, in the integrator's units (h in
/// sigma, speeds in v_s).
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// how the run ended
    pub outcome: Outcome,
    /// V_out at the start gap (0 unless rebound)
    pub v_out: f64,
    /// e = V_out / V_in (0 unless rebound)
    pub e: f64,
    /// the first maximum approach
    pub h_min: f64,
    /// reversals located (the first maximum approach is 1)
    pub reversals: u32,
    /// where the run ended
    pub h_final: f64,
    /// the first bounce's viscous work (in F_s sigma) of a rate-dependent
    /// law (`None` for a rate-free one, and from the exact engine)
    pub viscous_work: Option<f64>,
    /// the first bounce's damper work: the rate-dependent scene terms'
    /// work, all channels summed (in F_s sigma; `None` without such a term,
    /// and from the exact engine and Rk4, which does not carry it; each
    /// channel: [`Stay::losses`])
    pub damper_work: Option<f64>,
    /// the limit that ended a captured run (the exact engine has no time: only
    /// the reversal limit)
    pub limit: Option<Limit>,
    /// what only a time history knows: `None` from the exact engine
    pub timing: Option<Timing>,
    /// why the run stopped
    pub stopped: Stopped,
    /// its stays in contact, in order (the exact engine's have no times:
    /// their tau_in, tau_out and contact_time are NaN)
    pub contacts: Vec<Stay>,
    /// the interface's loss over the whole run \[F_s sigma\]: on each stroke
    /// from a to b, E_load(a) - E_load(b) (the first loading branch) less
    /// the work of the branch that acted, i.e. the pull-off work (and the
    /// plastic work), the tail outside the zone included; computed under
    /// [`StopRule::Flight`] only (0 otherwise), for the energy balance
    pub interface_loss: f64,
    /// V where the run ended (at a reversal or at rest 0; at the time limit
    /// the speed there)
    pub v_final: f64,
    /// the rate-dependent terms' and the law's viscous losses over the whole
    /// run, every stroke's (per channel, as [`Stay::losses`])
    pub total_losses: Losses,
    /// [`Run::interface_loss`] by kind, inside the zone and outside it
    pub interface: InterfaceLoss,
    /// when the outcome became certain (flies, stuck; the end of a run of
    /// the other rules; NaN while bouncing, and from the exact engine, which
    /// has no time). A run with a trace
    /// goes on to the horizon after it ([`StopRule::Flight`]), so this can
    /// be earlier than its end.
    pub certain_tau: f64,
}

/// The interface's loss on a bearing run's strokes \[F_s sigma\]: on a
/// stroke on `branch` after the deepest approach h_m from a to b,
/// W_load,inf - W_branch,h_m (the work short of the first loading
/// branch's, [`Run::interface_loss`]) is the pull-off work W_load,h_m -
/// W_branch,h_m (the branches' hysteresis) and the plastic work
/// W_load,inf - W_load,h_m (the history's), and each is taken apart where
/// the path is inside the contact zone and where it is outside it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InterfaceLoss {
    /// pull-off work inside the zone
    pub pull_off: f64,
    /// plastic work inside the zone
    pub plastic: f64,
    /// pull-off and plastic work outside the zone (P(h) > 0 at every h: the tail)
    pub tail: f64,
}

impl InterfaceLoss {
    /// The sum, kind by kind.
    pub fn plus(&self, o: &InterfaceLoss) -> InterfaceLoss {
        InterfaceLoss {
            pull_off: self.pull_off + o.pull_off,
            plastic: self.plastic + o.plastic,
            tail: self.tail + o.tail,
        }
    }
}

/// The part of a run only the ODE knows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// when the run ended
    pub tau_end: f64,
    /// time with f(h, branch) > 0 during the first approach and the first outward stroke
    pub contact_time: f64,
    /// counters
    pub stats: Stats,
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
    /// accepted steps redone shorter because they failed the energy check
    /// (not counted in `n_steps`; see `integrator::EnergyCheck`)
    pub n_redone: u64,
}

impl Stats {
    /// Adds the counters of `other` (a first run that was done again).
    pub fn merge(&mut self, other: &Stats) {
        self.n_eval += other.n_eval;
        self.n_steps += other.n_steps;
        self.n_rejected += other.n_rejected;
        self.n_events += other.n_events;
        self.n_unpolished += other.n_unpolished;
        self.n_strokes += other.n_strokes;
        self.n_redone += other.n_redone;
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{} evaluations, {} steps ({} rejected), {} strokes, {} events",
            self.n_eval, self.n_steps, self.n_rejected, self.n_strokes, self.n_events
        )?;
        if self.n_redone > 0 {
            write!(f, " ({} redone after the energy check)", self.n_redone)?;
        }
        if self.n_unpolished > 0 {
            write!(f, " ({} not polished to convergence)", self.n_unpolished)?;
        }
        Ok(())
    }
}

/// What a trace row is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TraceKind {
    /// an accepted integrator step
    Step,
    /// the initial state
    Start,
    /// a located reversal (h' = 0) after which the slider moves on
    Reversal,
    /// the sphere's contact edge h = 0, where a step is cut
    Edge,
    /// back at the start gap, moving out (the end of a rebound)
    Rebound,
    /// at rest in the stick region (the end of a stuck run)
    Stuck,
    /// the state at the limit that ended a captured run
    Captured,
    /// where the flight of a bearing run became certain
    Flies,
    /// the state at the limit that ended a bouncing bearing run
    Bouncing,
}

impl std::fmt::Display for TraceKind {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            TraceKind::Step => "step",
            TraceKind::Start => "start",
            TraceKind::Reversal => "reversal",
            TraceKind::Edge => "edge",
            TraceKind::Rebound => "rebound",
            TraceKind::Stuck => "stuck",
            TraceKind::Captured => "captured",
            TraceKind::Flies => "flies",
            TraceKind::Bouncing => "bouncing",
        })
    }
}

/// One row of a trace: an accepted step or a located event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracePoint {
    /// the state (dimensionless)
    pub sample: Sample,
    /// the branch acting
    pub branch: Branch,
    /// interface force f(h, branch) (dimensionless)
    pub force: f64,
    /// what the row is
    pub kind: TraceKind,
}

/// Most rate-dependent scene terms whose work one run can carry.
pub const MAX_CARRIED: usize = 3;

/// The work the losses have taken (dimensionless, in F_s sigma), per channel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Losses {
    /// each carried rate-dependent scene term's, in the scene's order (the
    /// damper's), zero past the last
    pub terms: [f64; MAX_CARRIED],
    /// the rate-dependent law's (viscous work)
    pub viscous: f64,
}

impl Losses {
    /// The sum, term by term.
    pub fn plus(&self, other: &Losses) -> Losses {
        let mut terms = self.terms;
        for (t, o) in terms.iter_mut().zip(other.terms) {
            *t += o;
        }
        Losses {
            terms,
            viscous: self.viscous + other.viscous,
        }
    }

    /// The scene terms' work, all channels summed.
    pub fn of_terms(&self) -> f64 {
        let mut w = self.terms[0];
        for t in &self.terms[1..] {
            w += t;
        }
        w
    }

    /// All the work the state carries: the terms' and the viscous.
    pub(crate) fn carried(&self) -> f64 {
        self.of_terms() + self.viscous
    }
}
