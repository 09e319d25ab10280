//! Output rows: the CSV columns of an impact and of a trace.

use crate::error::Result;
use crate::force::{Branch, ForceLaw};
use crate::impact::Impact;
use crate::scene::Scene;
use crate::simulate::TracePoint;
use serde::Serialize;

/// One CSV row of `simulate` and `sweep` (SI units unless the name says sigma).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ImpactRow {
    pub surface: String,
    pub velocity: f64,
    pub outcome: String,
    pub e: f64,
    pub e_energy: f64,
    /// empty for the sphere
    pub e_paper: Option<f64>,
    pub h_min: f64,
    pub d_min: f64,
    pub reversals: u32,
    pub h_final: f64,
    pub contact_time: f64,
    pub peak_force: f64,
    pub n_eval: u64,
    pub n_steps: u64,
    pub n_rejected: u64,
    pub v_out: f64,
    pub yield_fraction: f64,
    pub yield_count: f64,
    /// `reversals` or `time` for a captured run, empty otherwise
    pub captured_by: String,
    pub mass: f64,
    pub area: f64,
    pub start_gap: f64,
    pub contact: String,
    pub adhesion: bool,
    pub solver: String,
    pub rtol: f64,
    pub atol: f64,
}

impl ImpactRow {
    pub fn new(scene: &Scene, r: &Impact) -> ImpactRow {
        ImpactRow {
            surface: scene.surface.name.clone(),
            velocity: scene.velocity,
            outcome: r.outcome.to_string(),
            e: r.e,
            e_energy: r.e_energy,
            e_paper: r.e_paper,
            h_min: r.h_min,
            d_min: r.d_min,
            reversals: r.reversals,
            h_final: r.h_final,
            contact_time: r.contact_time,
            peak_force: r.peak_force,
            n_eval: r.stats.n_eval,
            n_steps: r.stats.n_steps,
            n_rejected: r.stats.n_rejected,
            v_out: r.v_out,
            yield_fraction: r.yield_check.fraction,
            yield_count: r.yield_check.count,
            captured_by: r.limit.map_or(String::new(), |l| l.to_string()),
            mass: scene.mass,
            area: scene.area,
            start_gap: scene.start_gap,
            contact: format!("{:?}", scene.contact).to_lowercase(),
            adhesion: scene.adhesion,
            solver: scene.solver.method.to_string(),
            rtol: scene.solver.rtol,
            atol: scene.solver.atol,
        }
    }
}

/// One row of a trace.
#[derive(Debug, Clone, Serialize)]
struct TraceRow {
    /// time [s]
    t: f64,
    /// mean separation [m]
    d: f64,
    /// d / sigma
    h: f64,
    /// velocity [m/s] (positive away from the disk)
    v: f64,
    /// interface force on the acting branch [N] (positive repulsive)
    force: f64,
    branch: String,
    /// kinetic energy [J]
    kinetic_energy: f64,
    /// mechanical energy lost so far (pull-off and damping) [J]
    energy_lost: f64,
    /// step, start, reversal, rebound, stuck, captured
    kind: &'static str,
}

/// The trace as CSV bytes. Energy lost so far = E_mech(0) - E_mech(t) with
/// E_mech = KE + E_load(h) + p h (the loading potential; MODEL.md section 5).
pub fn trace_csv(scene: &Scene, law: &ForceLaw, points: &[TracePoint]) -> Result<Vec<u8>> {
    let energy = law.energy();
    let dl = scene.dimless();
    let (ts, vs, fs) = (
        scene.time_scale(),
        scene.velocity_scale(),
        scene.force_scale(),
    );
    let es = fs * scene.surface.sigma;
    let mech = |h: f64, v: f64| 0.5 * v * v + energy.eval(h, Branch::Load).0 + dl.preload * h;
    let e0 = mech(dl.h0, -dl.v_in);
    let rows: Vec<TraceRow> = points
        .iter()
        .map(|p| {
            let s = &p.sample;
            TraceRow {
                t: s.tau * ts,
                d: s.h * scene.surface.sigma,
                h: s.h,
                v: s.v * vs,
                force: p.force * fs,
                branch: p.branch.to_string(),
                kinetic_energy: 0.5 * s.v * s.v * es,
                energy_lost: (e0 - mech(s.h, s.v)) * es,
                kind: p.kind,
            }
        })
        .collect();
    crate::output::csv_bytes(&rows)
}
