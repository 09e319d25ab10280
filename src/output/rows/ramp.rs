//! `touchdown --ramp R --out F` and `--trace F`: the slow ramp through
//! touchdown and takeoff (docs/MODEL.md section 15), its dynamic values
//! beside the quasi-static folds, its energy balance term by term.

use crate::dynamics::Scene;
use crate::output::csv::{sci, sci_opt};
use crate::studies::touchdown::ramp::{RampPoint, RampRun};
use crate::studies::touchdown::{Folds, Holds};
use serde::Serialize;

/// One ramp of one surface. The balance closes from the row alone:
/// `ramp_work = kinetic_final + potential_change + interface_loss +
/// bearing_damping_loss + damper_loss + balance_residual`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RampRow {
    /// surface name (a row of the surfaces CSV)
    pub surface: String,
    /// the rate R at which the flying height is lowered and raised [m/s]
    #[serde(serialize_with = "sci")]
    pub ramp: f64,
    /// the flying height d_f0 the ramp starts and ends at \[m\]
    #[serde(serialize_with = "sci")]
    pub ramp_top: f64,
    /// the flying height d_f1 it turns at \[m\]
    #[serde(serialize_with = "sci")]
    pub ramp_bottom: f64,
    /// the quasi-static touchdown fold d_TD \[m\]
    #[serde(serialize_with = "sci")]
    pub touchdown: f64,
    /// the quasi-static takeoff d_TO \[m\]
    #[serde(serialize_with = "sci")]
    pub takeoff: f64,
    /// d_TO - d_TD \[m\]
    #[serde(serialize_with = "sci")]
    pub hysteresis: f64,
    /// d_f at the first entry into the contact zone (h = 3.09 moving in)
    /// \[m\] (empty: the slider never touched)
    #[serde(serialize_with = "sci_opt")]
    pub dynamic_touchdown: Option<f64>,
    /// d_f at the last exit from the zone \[m\] (empty: it never left)
    #[serde(serialize_with = "sci_opt")]
    pub dynamic_takeoff: Option<f64>,
    /// dynamic_touchdown - touchdown \[m\] (negative: it touched below the fold)
    #[serde(serialize_with = "sci_opt")]
    pub touchdown_difference: Option<f64>,
    /// dynamic_takeoff - takeoff \[m\] (positive: it left above the fold)
    #[serde(serialize_with = "sci_opt")]
    pub takeoff_difference: Option<f64>,
    /// the larger of the two differences' sizes over the hysteresis \[1\]
    #[serde(serialize_with = "sci_opt")]
    pub relative_difference: Option<f64>,
    /// the stays in the contact zone that ended (entry to exit)
    pub contacts: usize,
    /// the slider is in the zone when the ramp ends
    pub in_contact_at_end: bool,
    /// the deepest spacing reached \[m\]
    #[serde(serialize_with = "sci")]
    pub min_spacing: f64,
    /// A_r / A_n there \[1\] (past 10 %: GW's independent summits no longer hold)
    pub min_area_fraction: f64,
    /// the summits in contact there \[1\]
    pub min_summits: f64,
    /// the fraction of them past yield \[1\]
    pub min_yield_fraction: f64,
    /// W_ramp = integral F_b d(d_f)/dt dt, the work the moving base does
    /// on the slider \[J\]
    #[serde(serialize_with = "sci")]
    pub ramp_work: f64,
    /// m v^2 / 2 at the end (the start is at rest) \[J\]
    #[serde(serialize_with = "sci")]
    pub kinetic_final: f64,
    /// U(end) - U(start) at d_f = d_f0: the load branch's potential, the
    /// bearing's and the preload's \[J\]
    #[serde(serialize_with = "sci")]
    pub potential_change: f64,
    /// the interface's loss: the pull-off hold's work on the unload strokes \[J\]
    #[serde(serialize_with = "sci")]
    pub interface_loss: f64,
    /// the bearing's damping c_b integral v^2 dt \[J\]
    #[serde(serialize_with = "sci")]
    pub bearing_damping_loss: f64,
    /// the damper's (`--damping`) \[J\]
    #[serde(serialize_with = "sci")]
    pub damper_loss: f64,
    /// what the terms leave unexplained \[J\]
    #[serde(serialize_with = "sci")]
    pub balance_residual: f64,
    /// the accepted integrator steps
    pub steps: u64,
}

impl RampRow {
    /// The row of `run` of `scene`, against its `folds`, at the rate `rate` [m/s].
    pub fn new(scene: &Scene, folds: &Folds, run: &RampRun, rate: f64) -> RampRow {
        let s = scene.surface();
        let sigma = s.sigma;
        let energy = scene.force_scale() * sigma;
        let holds = Holds::at(s, scene.spec().area, run.h_min);
        let td = run.touchdown.map(|h| (h - folds.touchdown.flying) * sigma);
        let to = run.takeoff.map(|h| (h - folds.takeoff.flying) * sigma);
        let hyst = folds.hysteresis() * sigma;
        let relative = match (td, to) {
            (Some(a), Some(b)) => Some(a.abs().max(b.abs()) / hyst.abs()),
            _ => None,
        };
        let b = &run.balance;
        RampRow {
            surface: s.name.clone(),
            ramp: rate,
            ramp_top: run.protocol.top * sigma,
            ramp_bottom: run.protocol.bottom * sigma,
            touchdown: folds.touchdown.flying * sigma,
            takeoff: folds.takeoff.flying * sigma,
            hysteresis: hyst,
            dynamic_touchdown: run.touchdown.map(|h| h * sigma),
            dynamic_takeoff: run.takeoff.map(|h| h * sigma),
            touchdown_difference: td,
            takeoff_difference: to,
            relative_difference: relative,
            contacts: run.contacts,
            in_contact_at_end: run.inside_at_end,
            min_spacing: run.h_min * sigma,
            min_area_fraction: holds.area_fraction,
            min_summits: holds.summits,
            min_yield_fraction: holds.yield_fraction,
            ramp_work: b.ramp_work * energy,
            kinetic_final: b.kinetic * energy,
            potential_change: b.potential_change * energy,
            interface_loss: b.interface * energy,
            bearing_damping_loss: b.bearing_damping * energy,
            damper_loss: b.damper * energy,
            balance_residual: b.residual() * energy,
            steps: run.steps,
        }
    }
}

/// One step of a ramp's trace (`touchdown --ramp R --trace F`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RampTraceRow {
    /// surface name
    pub surface: String,
    /// time since the ramp began \[s\]
    #[serde(serialize_with = "sci")]
    pub t: f64,
    /// the flying height d_f(t) \[m\]
    #[serde(serialize_with = "sci")]
    pub flying_height: f64,
    /// the spacing d \[m\]
    #[serde(serialize_with = "sci")]
    pub spacing: f64,
    /// the slider's speed d' [m/s] (positive away from the disk)
    #[serde(serialize_with = "sci")]
    pub speed: f64,
    /// the interface force on the branch acting \[N\] (positive repulsive)
    #[serde(serialize_with = "sci")]
    pub force: f64,
    /// `down` or `up`: the leg of the ramp
    pub leg: &'static str,
}

/// The trace rows of `points` of `scene`.
pub fn ramp_trace_rows(scene: &Scene, points: &[RampPoint]) -> Vec<RampTraceRow> {
    let s = scene.surface();
    let (sigma, fs, ts, vs) = (
        s.sigma,
        scene.force_scale(),
        scene.time_scale(),
        scene.velocity_scale(),
    );
    points
        .iter()
        .map(|p| RampTraceRow {
            surface: s.name.clone(),
            t: p.tau * ts,
            flying_height: p.flying * sigma,
            spacing: p.spacing * sigma,
            speed: p.speed * vs,
            force: p.force * fs,
            leg: if p.up { "up" } else { "down" },
        })
        .collect()
}
