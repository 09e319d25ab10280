//! The rows of `simulate` and `sweep`: one impact each.

use crate::dynamics::{Flight, Impact, Outcome, Run, Scene};
use crate::output::csv::{Plain, sci, sci_opt};
use serde::Serialize;

/// One CSV row of `simulate` and `sweep` (SI units unless the name says sigma).
///
/// Each field's doc comment is its column's entry in docs/columns.md (unit in
/// brackets, `\[1\]` for a pure number; `tests/columns.rs` generates the page).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ImpactRow {
    /// surface name (a row of the surfaces CSV)
    pub surface: String,
    /// impact speed v_in [m/s]
    pub velocity: f64,
    /// `rebound` (back at the start gap, moving out), `stuck` (at rest where
    /// neither branch moves it) or `captured` (still bouncing at a limit)
    pub outcome: Outcome,
    /// velocity-ratio COR v_out / v_in \[1\] (0 unless rebound)
    pub e: f64,
    /// sqrt(W_r / W_d) \[1\]: this model's energy ratio at the simulated h_min (0 when W_r < 0)
    pub e_energy: f64,
    /// the paper's W_r*/W_d* at h_min \[1\], an energy ratio (compare with e^2); empty for the sphere
    pub e_paper: Option<f64>,
    /// first maximum approach, as a mean separation \[sigma\] (negative: below the mean summit height)
    pub h_min: f64,
    /// the same \[m\] (for the sphere: minus the largest compression)
    #[serde(serialize_with = "sci")]
    pub d_min: f64,
    /// located reversals (v = 0)
    pub reversals: u32,
    /// where the run ended \[sigma\]
    pub h_final: f64,
    /// time with net repulsive interface force on the first bounce \[s\]
    #[serde(serialize_with = "sci")]
    pub contact_time: f64,
    /// interface force at h_min on loading, f_load(h_min) F_s \[N\] (preload not
    /// included; F_s = A_n K, or K sqrt(R) sigma^1.5 for the sphere; the slider is
    /// at rest there, so with viscoelastic summits this is without their viscous
    /// part, which peaks earlier on the approach)
    pub peak_force: f64,
    /// right-hand-side evaluations
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// rejected steps
    pub n_rejected: u64,
    /// rebound speed at the start gap [m/s] (0 unless rebound)
    pub v_out: f64,
    /// fraction of the contacting summits past the CEB yield interference at h_min \[1\] (sphere: 0 or 1)
    pub yield_fraction: f64,
    /// number of summits past the CEB yield interference at h_min \[1\] (the
    /// ensemble's expected number, eta A_n I_0(h_min + delta_c / sigma); sphere: 0 or 1)
    pub yield_count: f64,
    /// real contact area fraction A_r / A_n = pi A0 I_1(h_min) at h_min \[1\]
    /// (GW's light contact holds below 0.1: docs/MODEL.md, where the model
    /// holds; can exceed 1 deep inside the ensemble; empty for the sphere)
    pub area_fraction: Option<f64>,
    /// summits in contact at h_min, eta A_n I_0(h_min) \[1\] (the ensemble's
    /// expected number; below 10 not a statistic; empty for the sphere)
    pub summits_in_contact: Option<f64>,
    /// work lost to the asperities' plastic deformation on the first bounce \[J\]:
    /// the loss that is not pull-off work (0 for the elastic law; docs/laws.md)
    #[serde(serialize_with = "sci")]
    pub plastic_work: f64,
    /// work lost to the summits' internal friction on the first bounce \[J\]
    /// (viscoelastic summits; empty otherwise; docs/laws.md)
    #[serde(serialize_with = "sci_opt")]
    pub viscous_work: Option<f64>,
    /// work the lubricant meniscus takes on the first bounce, from h_min out
    /// to the start gap \[J\]: W_m = 2 pi (1 + cos theta) A0 B_L [I_1(h_min -
    /// t_m0) - I_1(h0 - t_m0)] A_n K sigma (closed form, docs/MODEL.md, the
    /// meniscus; the sphere's is its hold times the wetted path); only with
    /// `--meniscus` (no column without it)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub meniscus_work: Option<f64>,
    /// `reversals` or `time` for a captured run (the limit it reached), empty
    /// otherwise; a bouncing bearing run's limit the same way, or `step budget`
    /// (a stroke took all the steps the integrator allows it)
    pub captured_by: String,
    /// stays in the contact zone of a bearing run (`--bearing-frequency`
    /// only, as are the next six; no column without it)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contacts: Option<usize>,
    /// the first contact's v_out / v_in at the zone's edge \[1\] (0: it
    /// stuck inside; NaN: no contact)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub e_1: Option<f64>,
    /// when the last contact ended (its entry when it did not; NaN: no contact) \[s\]
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub last_contact_time: Option<f64>,
    /// where the slider settles \[m\]: flies, where the bearing and the
    /// interface's far force balance; stuck, the rest point; NaN while bouncing
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub settle_spacing: Option<f64>,
    /// when the outcome became certain \[s\] (flies, stuck; NaN while
    /// bouncing); with `--trace` the run goes on to the horizon after it
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub certain_time: Option<f64>,
    /// the speed where the run ended [m/s] (positive away from the disk; 0 at a
    /// reversal or at rest), the balance's m v^2/2
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub v_final: Option<f64>,
    /// U(d) - U(d_f) where the run ended \[J\], U = U_b + A_n K sigma
    /// E_load(h) (+ p d): the bearing's, the interface's and the preload's potentials
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub potential_change: Option<f64>,
    /// the pull-off work inside the contact zone over the whole run \[J\]
    /// (this and the next five are the run's losses, each once)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub pull_off_loss: Option<f64>,
    /// the plastic work inside the zone over the whole run \[J\] (0 for the elastic law)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub plastic_loss: Option<f64>,
    /// the interface's loss outside the zone over the whole run \[J\]: the
    /// pull-off tail (P(h) > 0 at every h), and plastic work there if any
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub tail_loss: Option<f64>,
    /// the bearing's damping c_b integral v^2 dt over the whole run \[J\]
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub bearing_damping_loss: Option<f64>,
    /// the damper's c_d integral v^2 dt over the whole run \[J\] (0 without `--damping`)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub damper_loss: Option<f64>,
    /// the summits' viscous work over the whole run \[J\] (0 unless viscoelastic)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub viscous_loss: Option<f64>,
    /// the energy balance's residual \[J\]: m v_in^2/2 - (m v_final^2/2 +
    /// potential_change + the six losses) (docs/MODEL.md section 14)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub balance_residual: Option<f64>,
    /// the exact energy solution's outcome (`simulate --exact` only, as are the next three)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome_exact: Option<Outcome>,
    /// the exact energy solution's e \[1\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub e_exact: Option<Plain>,
    /// the exact energy solution's h_min \[sigma\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_min_exact: Option<Plain>,
    /// the exact energy solution's reversals
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reversals_exact: Option<u32>,
}

impl ImpactRow {
    /// The row of impact `r` of `scene` (with a bearing run's columns when
    /// `r` is one: [`ImpactRow::with_flight`]).
    pub fn new(scene: &Scene, r: &Impact) -> ImpactRow {
        let row = ImpactRow {
            surface: scene.surface().name.clone(),
            velocity: r.velocity,
            outcome: r.outcome,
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
            area_fraction: r.contact_check.area_fraction,
            summits_in_contact: r.contact_check.summits_in_contact,
            plastic_work: r.losses.map_or(0.0, |l| l.1),
            viscous_work: r.viscous_work,
            meniscus_work: r.meniscus_work,
            captured_by: r.limit.map_or(String::new(), |l| l.to_string()),
            contacts: None,
            e_1: None,
            last_contact_time: None,
            settle_spacing: None,
            certain_time: None,
            v_final: None,
            potential_change: None,
            pull_off_loss: None,
            plastic_loss: None,
            tail_loss: None,
            bearing_damping_loss: None,
            damper_loss: None,
            viscous_loss: None,
            balance_residual: None,
            outcome_exact: None,
            e_exact: None,
            h_min_exact: None,
            reversals_exact: None,
        };
        match &r.flight {
            Some(f) => row.with_flight(f),
            None => row,
        }
    }

    /// The same row with a bearing run's columns ([`Flight`]).
    pub fn with_flight(self, f: &Flight) -> ImpactRow {
        let b = &f.balance;
        ImpactRow {
            certain_time: Some(f.certain_time),
            v_final: Some(f.v_final),
            potential_change: Some(b.potential_change),
            pull_off_loss: Some(b.pull_off),
            plastic_loss: Some(b.plastic),
            tail_loss: Some(b.tail),
            bearing_damping_loss: Some(b.bearing_damping),
            damper_loss: Some(b.damper),
            viscous_loss: Some(b.viscous),
            contacts: Some(f.contacts),
            e_1: Some(f.e_1),
            last_contact_time: Some(f.last_contact_time),
            settle_spacing: Some(f.settle_spacing),
            balance_residual: Some(f.balance_residual),
            ..self
        }
    }

    /// The same row with the exact solution's columns.
    pub fn with_exact(self, x: &Run) -> ImpactRow {
        ImpactRow {
            outcome_exact: Some(x.outcome),
            e_exact: Some(Plain(x.e)),
            h_min_exact: Some(Plain(x.h_min)),
            reversals_exact: Some(x.reversals),
            ..self
        }
    }
}
