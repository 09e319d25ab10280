//! The rows of `simulate` and `sweep`: one impact each.

use crate::dynamics::{Impact, Run, Scene};
use crate::output::csv::Plain;
use serde::Serialize;

/// One CSV row of `simulate` and `sweep` (SI units unless the name says sigma).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ImpactRow {
    /// surface name
    pub surface: String,
    /// impact speed [m/s]
    pub velocity: f64,
    /// rebound, stuck or captured
    pub outcome: String,
    /// velocity-ratio COR
    pub e: f64,
    /// sqrt(W_r / W_d)
    pub e_energy: f64,
    /// the paper's energy ratio; empty for the sphere
    pub e_paper: Option<f64>,
    /// first maximum approach \[sigma\]
    pub h_min: f64,
    /// the same \[m\]
    pub d_min: f64,
    /// reversals
    pub reversals: u32,
    /// where the run ended \[sigma\]
    pub h_final: f64,
    /// first-bounce contact time \[s\]
    pub contact_time: f64,
    /// f_load(h_min) F_s \[N\]
    pub peak_force: f64,
    /// right-hand-side evaluations
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// rejected steps
    pub n_rejected: u64,
    /// rebound speed [m/s]
    pub v_out: f64,
    /// fraction of contacting summits past yield at h_min
    pub yield_fraction: f64,
    /// number of summits past yield at h_min
    pub yield_count: f64,
    /// first-bounce plastic work \[J\] (0 for the elastic law)
    pub plastic_work: f64,
    /// first-bounce viscous work \[J\] (viscoelastic summits; empty otherwise)
    pub viscous_work: Option<f64>,
    /// `reversals` or `time` for a captured run, empty otherwise
    pub captured_by: String,
    /// the exact solution's outcome (`simulate --exact` only, like the next three)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome_exact: Option<String>,
    /// the exact solution's e
    #[serde(skip_serializing_if = "Option::is_none")]
    pub e_exact: Option<Plain>,
    /// the exact solution's h_min \[sigma\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_min_exact: Option<Plain>,
    /// the exact solution's reversals
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reversals_exact: Option<u32>,
}

impl ImpactRow {
    /// The row of impact `r` of `scene`.
    pub fn new(scene: &Scene, r: &Impact) -> ImpactRow {
        ImpactRow {
            surface: scene.surface().name.clone(),
            velocity: r.velocity,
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
            plastic_work: r.losses.map_or(0.0, |l| l.1),
            viscous_work: r.viscous_work,
            captured_by: r.limit.map_or(String::new(), |l| l.to_string()),
            outcome_exact: None,
            e_exact: None,
            h_min_exact: None,
            reversals_exact: None,
        }
    }

    /// The same row with the exact solution's columns.
    pub fn with_exact(self, x: &Run) -> ImpactRow {
        ImpactRow {
            outcome_exact: Some(x.outcome.to_string()),
            e_exact: Some(Plain(x.e)),
            h_min_exact: Some(Plain(x.h_min)),
            reversals_exact: Some(x.reversals),
            ..self
        }
    }
}
