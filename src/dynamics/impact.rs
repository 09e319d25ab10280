//! One impact in SI units: the ODE run, the three CORs, the yield check.
//!
//! ```text
//! e        = V_out / V_in                       (0 unless rebound)
//! e_energy = sqrt(max(0, W_r) / W_d),  W_d = integral_{h_min}^{h0} (f_load - p) dh,
//!                                      W_r = integral_{h_min}^{h0} (f_unload - p) dh
//! e_paper  = W_r* / W_d* at h_min      (the paper's energy ratio; compare with e^2)
//! ```
//! (docs/MODEL.md section 5.) W_d and W_r are quadratures of the force law as the
//! integrator sees it ([`ForceLaw::work`](crate::model::ForceLaw::work): exact on the table's pieces).

use super::results::{Limit, Outcome, Stats, TracePoint};
use super::scene::{Scene, check_speed};
use super::strokes::Simulator;
use crate::error::{Param, Result};
use crate::model::{Branch, Contact, ForceLaw, YieldCheck, quasi_static};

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
    /// the limit (reversals or time) that ended a captured run
    pub limit: Option<Limit>,
    /// counters
    pub stats: Stats,
}

/// Runs one impact of `scene` at speed `velocity` [m/s]; `trace` collects
/// every accepted step and event when given.
pub fn impact(scene: &Scene, velocity: f64, trace: Option<&mut Vec<TracePoint>>) -> Result<Impact> {
    check_speed(Param::Velocity, velocity)?;
    let dl = scene.dimless();
    let spec = scene.spec();
    let law = scene.law();
    let v_in = velocity / scene.velocity_scale();
    let sim = Simulator {
        law,
        scene: dl,
        v_in,
        solver: spec.solver,
        max_reversals: spec.max_reversals,
    };
    let run = sim.run(trace)?;
    let e = if run.outcome == Outcome::Rebound {
        run.v_out / v_in
    } else {
        0.0
    };
    let (w_d, w_r) = stored_and_returned(law, run.h_min, dl.h0, dl.preload);
    let e_energy = if w_d > 0.0 {
        (w_r.max(0.0) / w_d).sqrt()
    } else {
        0.0
    };
    let surface = scene.surface();
    let e_paper = (spec.contact == Contact::Gw).then(|| {
        let mut g = surface.groups();
        if !spec.adhesion {
            g.b0 = 0.0;
        }
        quasi_static::works(&g, run.h_min).e
    });
    Ok(Impact {
        outcome: run.outcome,
        velocity,
        v_out: run.v_out * scene.velocity_scale(),
        e,
        e_energy,
        e_paper,
        h_min: run.h_min,
        d_min: run.h_min * surface.sigma,
        reversals: run.reversals,
        h_final: run.h_final,
        contact_time: run.contact_time * scene.time_scale(),
        peak_force: law.load(run.h_min) * scene.force_scale(),
        time: run.tau_end * scene.time_scale(),
        yield_check: YieldCheck::at(surface, spec.contact, spec.area, run.h_min),
        limit: run.limit,
        stats: run.stats,
    })
}

/// (W_d, W_r): the work stored on loading from h0 to h_min and returned on unloading.
pub fn stored_and_returned(law: &ForceLaw, h_min: f64, h0: f64, preload: f64) -> (f64, f64) {
    let preload_work = preload * (h0 - h_min);
    let w_d = law.work(h_min, h0, Branch::Load);
    let w_r = if law.has_pull_off() {
        law.work(h_min, h0, Branch::Unload)
    } else {
        w_d
    };
    (w_d - preload_work, w_r - preload_work)
}
