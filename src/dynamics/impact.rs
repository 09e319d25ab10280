//! One impact in SI units: the ODE run, the three CORs, the yield check.
//!
//! ```text
//! e        = V_out / V_in                       (0 unless rebound)
//! e_energy = sqrt(max(0, W_r) / W_d),  W_d = integral_{h_min}^{h0} (f_load - p) dh,
//!                                      W_r = integral_{h_min}^{h0} (f_unload - p) dh
//! e_paper  = W_r* / W_d* at h_min      (the paper's energy ratio; compare with e^2; Scene::e_paper)
//! ```
//! (docs/MODEL.md section 5.) W_d and W_r are quadratures of the force law as the
//! integrator sees it ([`Law::work`]: exact on the table's pieces).

use super::flight::Flight;
use super::run::{Limit, Outcome, Run, Stats, StopRule, TracePoint};
use super::scene::{Scene, check_speed};
use super::solver::{Method, SolverSettings};
use super::strokes::Simulator;
use crate::error::{Error, Param, Result};
use crate::model::{Branch, ContactCheck, Law, ModelLimit, YieldCheck};

/// Everything one impact reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Impact {
    /// how the run ended
    pub outcome: Outcome,
    /// impact speed [m/s]
    pub velocity: f64,
    /// rebound speed at the start gap [m/s] (0 unless rebound)
    pub v_out: f64,
    /// velocity ratio v_out / v_in (0 unless rebound)
    pub e: f64,
    /// sqrt(W_r / W_d) at the simulated h_min
    pub e_energy: f64,
    /// the paper's W_r*/W_d* at h_min (GW contact only)
    pub e_paper: Option<f64>,
    /// first maximum approach, in sigma
    pub h_min: f64,
    /// first maximum approach \[m\]
    pub d_min: f64,
    /// reversals located
    pub reversals: u32,
    /// where the run ended, in sigma
    pub h_final: f64,
    /// time with net repulsive interface force on the first bounce \[s\]
    pub contact_time: f64,
    /// the interface force at h_min on loading, f_load(h_min) F_s \[N\] (preload not included)
    pub peak_force: f64,
    /// simulated time \[s\]
    pub time: f64,
    /// summits past the yield interference at h_min
    pub yield_check: YieldCheck,
    /// the real contact area and the summits in contact at h_min
    pub contact_check: ContactCheck,
    /// the first bounce's losses \[J\] with elastic-plastic asperities:
    /// (pull-off work, plastic work), computed from the law's works; `None` for
    /// the elastic law (no plastic work)
    pub losses: Option<(f64, f64)>,
    /// the first bounce's viscous work \[J\] with viscoelastic summits (`None`
    /// without them)
    pub viscous_work: Option<f64>,
    /// the first bounce's meniscus work \[J\], W_m = E_m(h_min) - E_m(h0)
    /// in closed form (docs/MODEL.md section 13; `None` without the meniscus)
    pub meniscus_work: Option<f64>,
    /// the first bounce's damper work \[J\] (`None` undamped, from the
    /// exact engine and with Rk4; not a CSV column: the energy balance's)
    pub damper_work: Option<f64>,
    /// the limit (reversals or time) that ended a captured run
    pub limit: Option<Limit>,
    /// counters
    pub stats: Stats,
    /// a bearing run's summary (its contacts, e_1, the balance: [`flight_by`];
    /// `None` for a single impact)
    pub flight: Option<Flight>,
}

impl Impact {
    /// The share of the impact energy 1/2 m v_in^2 that went into plastic work
    /// at the first bounce (`None` for the elastic law).
    pub fn plastic_share(&self, mass: f64) -> Option<f64> {
        self.losses
            .map(|(_, plastic)| plastic / (0.5 * mass * self.velocity * self.velocity))
    }

    /// The limits of the model this impact passed at h_min (docs/MODEL.md
    /// section 8): yield with the elastic law only (an elastic-plastic law
    /// models it), the area limit, too few summits.
    pub fn limits(&self) -> Vec<ModelLimit> {
        let passed = [
            self.losses.is_none() && self.yield_check.is_significant(),
            self.contact_check.past_area_limit(),
            self.contact_check.too_few_summits(),
        ];
        ModelLimit::ALL
            .into_iter()
            .zip(passed)
            .filter_map(|(l, p)| p.then_some(l))
            .collect()
    }

    /// What the run says about yield, one line: for the elastic law the
    /// warning that summits passed the yield interference (`None` if none
    /// did); for an elastic-plastic law how much work went into plasticity.
    pub fn yield_note(&self, mass: f64) -> Option<String> {
        match (self.losses, self.plastic_share(mass)) {
            (Some((pull_off, plastic)), Some(share)) => Some(format!(
                "note: plastic work at the first bounce {plastic:.4e} J ({:.4}% of the impact energy; pull-off work {pull_off:.4e} J)",
                100.0 * share
            )),
            _ => self
                .yield_check
                .is_significant()
                .then(|| self.yield_check.warning()),
        }
    }
}

/// Which solution computes an impact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// the ODE integration ([`impact`]), any scene
    Ode,
    /// the exact energy solution ([`super::exact::solve`]): no time stepping,
    /// no time history; scenes without rate-dependent terms only
    Exact,
}

impl std::fmt::Display for Engine {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Engine::Ode => "ode",
            Engine::Exact => "exact",
        })
    }
}

/// One impact of `scene` at `velocity` [m/s] by `engine`. With
/// [`Engine::Exact`] the columns that need a time history are NaN
/// (contact_time, time) or zero (stats), and a captured run is captured by the
/// reversal limit (the exact solution has no time).
pub fn impact_by(scene: &Scene, velocity: f64, engine: Engine) -> Result<Impact> {
    if scene.bearing().is_some() {
        return flight_by(scene, velocity, engine);
    }
    Ok(Impact::of(
        scene,
        velocity,
        &run_by(scene, velocity, engine)?,
    ))
}

/// The bearing run of `scene` at `velocity` [m/s] by `engine`, through its
/// contacts until the slider flies, sticks or the horizon
/// ([`StopRule::Flight`]): the first contact's columns as [`Impact::of`]
/// gives them, and [`Impact::flight`] the run's summary ([`Flight::of`]).
/// What the studies (sweep, threshold, map, Python) run with the bearing.
pub fn flight_by(scene: &Scene, velocity: f64, engine: Engine) -> Result<Impact> {
    let run = match engine {
        Engine::Ode => walk(scene, velocity, StopRule::Flight, None)?,
        Engine::Exact => {
            let run = super::exact::solve(scene, velocity)?;
            within_reach(scene, velocity, &run)?;
            run
        }
    };
    Ok(Impact {
        flight: Some(Flight::of(scene, velocity, &run)),
        ..Impact::of(scene, velocity, &run)
    })
}

/// The run of one impact of `scene` at `velocity` [m/s] by `engine`: what
/// [`impact_by`] reports e, the outcome and h_min from, without the columns
/// [`Impact::of`] adds (e_energy, e_paper, the losses: quadratures a fit,
/// which needs e alone, does not use).
pub fn run_by(scene: &Scene, velocity: f64, engine: Engine) -> Result<Run> {
    match engine {
        Engine::Ode => run(scene, velocity, None),
        Engine::Exact => {
            let run = super::exact::solve(scene, velocity)?;
            within_reach(scene, velocity, &run)?;
            Ok(run)
        }
    }
}

/// Refuses a run that went deeper than its law's force and works hold
/// ([`crate::Law::reach`]: the elastic-plastic ensemble's correction table):
/// its numbers would not be what the law promises.
fn within_reach(scene: &Scene, velocity: f64, run: &Run) -> Result<()> {
    let reach = scene.law().reach();
    if run.h_min < reach {
        let reason = format!(
            "this impact reaches h = {:.0} sigma, deeper than the elastic-plastic correction is \
             tabulated ({reach} sigma, past the 1000 m/s limit of the built-in surfaces); lower \
             the speed or the mass, or raise the area",
            run.h_min
        );
        return Err(Error::invalid(Param::Velocity, velocity, &reason));
    }
    Ok(())
}

/// Below this e a rebound is run again at tighter tolerances (see
/// [`near_threshold`]).
pub const SMALL_E: f64 = 0.125;

/// The tolerances of a second run for a rebound just above v_c, or `None`.
///
/// There e ~ sqrt(v - v_c) is small, and an energy error dE of the run
/// (relative to the impact energy) shows in e as dE / (2 e). Measured over
/// 1000 random scenes with v = v_c (1 + 1e-6 .. 1) (`validate`'s), dE reaches
/// 2.4e-12 at rtol 1e-12 (|de| = 9.5e-10 at e = 1.25e-3), and it is not
/// smooth in rtol: 1.1e-11 at rtol 4.6e-13 on one scene (|de| = 9.7e-10 at
/// e = 5.5e-3). A rebound with e < SMALL_E is therefore run again with rtol
/// and atol scaled by e / SMALL_E (down to 1e-14 and 1e-16): the worst |de|
/// over those scenes falls to 8.9e-11, and over the calibration speeds
/// (tests/accuracy.rs) from 0.77 A to 0.31 A. It costs a second run only
/// within about 1 % of v_c. Fixed-step RK4 is left as it is.
pub fn near_threshold(solver: &SolverSettings, run: &Run) -> Option<SolverSettings> {
    let adaptive = solver.method != Method::Rk4;
    let small = run.outcome == Outcome::Rebound && run.e < SMALL_E;
    let scale = run.e / SMALL_E;
    let finer = SolverSettings {
        rtol: (solver.rtol * scale).max(1e-14),
        atol: (solver.atol * scale).max(1e-16),
        ..*solver
    };
    (adaptive && small && finer.rtol < solver.rtol).then_some(finer)
}

/// Runs one impact of `scene` at speed `velocity` [m/s]; `trace` collects
/// every accepted step and event when given. A rebound just above v_c is run
/// again at tighter tolerances ([`near_threshold`]); its counters add both runs.
pub fn impact(scene: &Scene, velocity: f64, trace: Option<&mut Vec<TracePoint>>) -> Result<Impact> {
    Ok(Impact::of(scene, velocity, &run(scene, velocity, trace)?))
}

/// The ODE run of [`impact`]. A scene with the air bearing is refused: its
/// run is [`StopRule::Flight`]'s ([`flight_by`]), not a single impact's.
fn run(scene: &Scene, velocity: f64, trace: Option<&mut Vec<TracePoint>>) -> Result<Run> {
    if let Some(b) = scene.spec().bearing {
        return Err(Error::invalid(
            Param::BearingFrequency,
            crate::error::show(b.frequency),
            "switches on the air bearing, whose run goes on through its contacts until the slider flies, sticks or the horizon: simulate, sweep, threshold, map and Python run it, but a single impact (this use of it) does not",
        ));
    }
    walk(scene, velocity, StopRule::AtStart, trace)
}

/// The ODE run of `scene` from the start gap at `velocity` [m/s] that ends
/// by `stop` (or stuck, or at a limit: [`Run::stopped`] says which), its
/// stays in contact listed ([`Run::contacts`]); `trace` collects every
/// accepted step and event when given. A rebound just above v_c is run again
/// at tighter tolerances ([`near_threshold`]); its counters add both runs.
pub fn walk(
    scene: &Scene,
    velocity: f64,
    stop: StopRule,
    mut trace: Option<&mut Vec<TracePoint>>,
) -> Result<Run> {
    check_speed(Param::Velocity, velocity)?;
    let spec = scene.spec();
    let run_with = |solver: SolverSettings, trace: Option<&mut Vec<TracePoint>>| {
        let sim = Simulator {
            law: scene.law(),
            terms: scene.terms(),
            lossy: scene.lossy_terms(),
            scene: scene.dimless(),
            v_in: velocity / scene.velocity_scale(),
            solver,
            max_reversals: spec.max_reversals,
            stop,
            bearing: spec.bearing.is_some(),
        };
        let run = sim.run(trace).map_err(|e| match e {
            Error::Singular { h, .. } => singular(scene, velocity, h),
            e => e.at_impact(&scene.surface().name, velocity),
        })?;
        within_reach(scene, velocity, &run)?;
        Ok(run)
    };
    let mut run = run_with(spec.solver, trace.as_deref_mut())?;
    if let Some(finer) = near_threshold(&spec.solver, &run) {
        if let Some(t) = trace.as_deref_mut() {
            t.clear();
        }
        let first = run.timing.map(|t| t.stats);
        run = run_with(finer, trace)?;
        if let (Some(timing), Some(first)) = (run.timing.as_mut(), first) {
            timing.stats.merge(&first);
        }
    }
    Ok(run)
}

/// The error of a bearing run that reached h (in sigma) near the stiffening
/// form's singular depth d_f - H (docs/MODEL.md section 14): an input error
/// naming the load, H and both depths in SI.
pub(crate) fn singular(scene: &Scene, velocity: f64, h: f64) -> Error {
    let spec = scene.spec();
    let sigma = scene.surface().sigma;
    let (load, reach) = spec
        .bearing
        .and_then(|b| Some((b.load?, b.reach(spec.mass)?)))
        .unwrap_or((f64::NAN, f64::NAN));
    Error::invalid(
        Param::BearingLoad,
        crate::error::show(load),
        &format!(
            "gives the stiffening bearing H = {reach:.3e} m, so its force is undefined at d = d_f - H = {:.3e} m, and the run at {} m/s reached d = {:.3e} m (docs/MODEL.md section 14): a larger load or exponent, or a lower speed",
            spec.start_gap - reach,
            crate::error::show(velocity),
            h * sigma
        ),
    )
}

impl Impact {
    /// The impact of `scene` at `velocity` [m/s] that `run` computed: the three
    /// CORs, the SI results, the yield check and the first bounce's losses.
    pub fn of(scene: &Scene, velocity: f64, run: &Run) -> Impact {
        let dl = scene.dimless();
        let spec = scene.spec();
        let law = scene.law();
        let h_min = run.h_min;
        let works = bounce_works(law, h_min, dl.h0);
        // the conservative terms' work from h_min out to h0 (the preload's -p (h0 - h_min))
        let mut terms_work = 0.0;
        for t in scene.terms() {
            if let Some(w) = t.work(h_min, dl.h0) {
                terms_work += w;
            }
        }
        let (w_d, w_r) = (works.0 + terms_work, works.1 + terms_work);

        let e_energy = if w_d > 0.0 {
            (w_r.max(0.0) / w_d).sqrt()
        } else {
            0.0
        };
        let surface = scene.surface();
        let e_paper = scene.e_paper(h_min);
        Impact {
            outcome: run.outcome,
            velocity,
            v_out: run.v_out * scene.velocity_scale(),
            e: run.e,
            e_energy,
            e_paper,
            h_min,
            d_min: h_min * surface.sigma,
            reversals: run.reversals,
            h_final: run.h_final,
            contact_time: run.timing.map_or(f64::NAN, |t| t.contact_time) * scene.time_scale(),
            peak_force: law.force(h_min, 0.0, Branch::Load, h_min) * scene.force_scale(),
            time: run.timing.map_or(f64::NAN, |t| t.tau_end) * scene.time_scale(),
            yield_check: YieldCheck::at(surface, spec.contact, spec.area, h_min),
            contact_check: ContactCheck::at(surface, spec.contact, spec.area, h_min),
            losses: first_bounce_losses(law, h_min, dl.h0, works).map(|(l, p)| {
                let joules = scene.force_scale() * surface.sigma;
                (l * joules, p * joules)
            }),
            viscous_work: run
                .viscous_work
                .map(|w| w * scene.force_scale() * surface.sigma),
            meniscus_work: meniscus_work(scene, h_min)
                .map(|w| w * scene.force_scale() * surface.sigma),
            damper_work: run
                .damper_work
                .map(|w| w * scene.force_scale() * surface.sigma),
            limit: run.limit,
            stats: run.timing.map_or(Stats::default(), |t| t.stats),
            flight: None,
        }
    }
}

/// The first bounce's meniscus work from h_min out to h0 (dimensionless),
/// W_m = E_m(h_min) - E_m(h0) with E_m = integral_h^inf P_m in closed form;
/// `None` without the meniscus.
fn meniscus_work(scene: &Scene, h_min: f64) -> Option<f64> {
    let elastic = scene.elastic();
    elastic.coef.meniscus?;
    let h0 = scene.dimless().h0;
    Some(elastic.meniscus_work_direct(h_min) - elastic.meniscus_work_direct(h0))
}

/// (W_d, W_r): the work stored on loading from h0 to h_min (the virgin curve)
/// and returned on unloading (after the deepest approach h_min), without the
/// preload's work.
fn bounce_works(law: &dyn Law, h_min: f64, h0: f64) -> (f64, f64) {
    let w_d = law.work(h_min, h0, Branch::Load, None);
    let w_r = if law.scales().pull_off || law.yields() {
        law.work(h_min, h0, Branch::Unload, Some(h_min))
    } else {
        w_d
    };
    (w_d, w_r)
}

/// The first bounce's losses from h0 down to h_min and back (dimensionless),
/// given its `virgin` and `unload` works ([`bounce_works`]): the pull-off work
/// (what the hold on unloading takes) and the plastic work (the rest of the
/// hysteresis: virgin loading against unloading without the hold; with
/// adhesion it includes the LJ shift of the flattened tips). With no
/// rate-dependent terms KE_in - KE_out = their sum. `None` for the elastic law.
fn first_bounce_losses(
    law: &dyn Law,
    h_min: f64,
    h0: f64,
    (virgin, unload): (f64, f64),
) -> Option<(f64, f64)> {
    if !law.yields() {
        return None;
    }
    let unload_no_hold = if law.scales().pull_off {
        law.work(h_min, h0, Branch::Load, Some(h_min))
    } else {
        unload
    };
    Some((unload_no_hold - unload, virgin - unload_no_hold))
}
