//! `simulate --contacts F`: one row per contact of a bearing run
//! (docs/MODEL.md section 14), with the scene's columns beside it.

use crate::dynamics::flight::Balance;
use crate::dynamics::{Scene, Stay};
use crate::model::validity::{ContactCheck, YieldCheck};
use crate::output::csv::{sci, sci_opt};
use serde::Serialize;

/// One contact: a stay in the contact zone, from h = h_c moving in to h =
/// h_c moving out.
#[derive(Debug, Clone, Serialize)]
pub struct ContactRow {
    /// the contact's number k, from 1
    pub k: usize,
    /// when it entered the zone \[s\]
    #[serde(serialize_with = "sci")]
    pub t_in: f64,
    /// when it left the zone \[s\] (empty: it stuck inside, or the run ended there)
    #[serde(serialize_with = "sci_opt")]
    pub t_out: Option<f64>,
    /// the speed at the zone's edge moving in [m/s] (positive)
    pub v_in: f64,
    /// the speed at the zone's edge moving out [m/s] (empty: no exit)
    pub v_out: Option<f64>,
    /// e_k = v_out / v_in \[1\] (0 when it stuck inside)
    pub e: f64,
    /// its deepest reversal, as a mean separation \[sigma\]
    pub h_min: f64,
    /// the same \[m\]
    #[serde(serialize_with = "sci")]
    pub d_min: f64,
    /// the interface force on loading at h_min \[N\]
    pub peak_force: f64,
    /// where the model holds at its h_min (docs/MODEL.md section 8): the
    /// real contact area A_r / A_n \[1\] (light contact: below 0.1; empty for the sphere)
    pub area_fraction: Option<f64>,
    /// summits in contact at its h_min \[1\] (a statistic from 10; empty for the sphere)
    pub summits_in_contact: Option<f64>,
    /// the fraction of the contacting summits past yield at its h_min \[1\]
    pub yield_fraction: f64,
    /// located reversals inside it
    pub reversals: u32,
    /// its time with net repulsive interface force \[s\]
    #[serde(serialize_with = "sci")]
    pub contact_time: f64,
    /// the pull-off work inside the zone on its strokes \[J\] (the strokes
    /// from the one that entered to the one that left; this and the next
    /// five are their losses, each once)
    #[serde(serialize_with = "sci")]
    pub pull_off_loss: f64,
    /// the plastic work inside the zone on its strokes \[J\]
    #[serde(serialize_with = "sci")]
    pub plastic_loss: f64,
    /// the interface's loss outside the zone on its strokes \[J\] (the pull-off tail)
    #[serde(serialize_with = "sci")]
    pub tail_loss: f64,
    /// the bearing's damping on its strokes \[J\]
    #[serde(serialize_with = "sci")]
    pub bearing_damping_loss: f64,
    /// the damper's work on its strokes \[J\]
    #[serde(serialize_with = "sci")]
    pub damper_loss: f64,
    /// the summits' viscous work on its strokes \[J\] (viscoelastic summits; 0 otherwise)
    #[serde(serialize_with = "sci")]
    pub viscous_loss: f64,
}

impl ContactRow {
    /// The rows of `stays`, a run of `scene`, in SI.
    pub fn of(scene: &Scene, stays: &[Stay]) -> Vec<ContactRow> {
        let (sigma, ts, vs) = (
            scene.surface().sigma,
            scene.time_scale(),
            scene.velocity_scale(),
        );
        let exit = |x: f64| x.is_finite().then_some(x);
        let spec = scene.spec();
        let holds = |h_min: f64| {
            (
                ContactCheck::at(scene.surface(), spec.contact, spec.area, h_min),
                YieldCheck::at(scene.surface(), spec.contact, spec.area, h_min),
            )
        };
        stays
            .iter()
            .enumerate()
            .map(|(k, s)| (k, s, Balance::losses(scene, &s.losses, &s.interface)))
            .map(|(k, s, b)| ContactRow {
                k: k + 1,
                t_in: s.tau_in * ts,
                t_out: exit(s.tau_out).map(|t| t * ts),
                v_in: -s.v_in * vs,
                v_out: exit(s.v_out).map(|v| v * vs),
                e: exit(s.v_out).map_or(0.0, |v| v / -s.v_in),
                h_min: s.h_min,
                d_min: s.h_min * sigma,
                peak_force: s.peak_force * scene.force_scale(),
                area_fraction: holds(s.h_min).0.area_fraction,
                summits_in_contact: holds(s.h_min).0.summits_in_contact,
                yield_fraction: holds(s.h_min).1.fraction,
                reversals: s.reversals,
                contact_time: s.contact_time * ts,
                pull_off_loss: b.pull_off,
                plastic_loss: b.plastic,
                tail_loss: b.tail,
                bearing_damping_loss: b.bearing_damping,
                damper_loss: b.damper,
                viscous_loss: b.viscous,
            })
            .collect()
    }
}
