//! What a bearing run reports beside the first bounce's columns
//! (docs/MODEL.md section 14): its contacts, e_1, the last contact's time,
//! the settled spacing and the energy balance
//!
//! ```text
//! m v_in^2 / 2 = m v^2 / 2 + U(d) - U(d_f) + every loss        U = U_b + A_n K sigma E_load(h) (+ p d)
//! every loss   = the interface's (pull-off, plastic; Run::interface_loss, its tail outside the zone
//!                included) + the rate-dependent terms' (bearing damping, damper) + the summits' viscous
//! ```
//! whose residual (left less right) is the integrator's energy error.

use super::Scene;
use super::run::{InterfaceLoss, Losses, Run};
use crate::model::Branch;

/// A bearing run's summary, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flight {
    /// stays in the contact zone
    pub contacts: usize,
    /// the first contact's e_1 = v_out / v_in at the zone's edge (0 when it
    /// stuck inside; NaN without a contact)
    pub e_1: f64,
    /// when the last contact ended (its entry when it did not end) \[s\];
    /// NaN without a contact
    pub last_contact_time: f64,
    /// where the slider settles \[m\]: flies, the flying height shifted by
    /// the interface's far force (where the bearing, the law at rest and the
    /// preload balance, between the zone's edge and d_f); stuck, the rest
    /// point; NaN while bouncing (or when no balance lies there)
    pub settle_spacing: f64,
    /// the energy balance's residual \[J\]: m v_in^2/2 - (m v^2/2 + U(d) -
    /// U(d_f) + every loss) at the end
    pub balance_residual: f64,
    /// the losses of the balance \[J\]: the interface's, and the carried ones
    /// (rate-dependent terms and the summits' viscous work)
    pub losses: (f64, f64),
    /// every term of the balance on its own \[J\]
    pub balance: Balance,
    /// when the outcome became certain \[s\] (NaN while bouncing)
    pub certain_time: f64,
    /// the speed where the run ended [m/s] (positive away from the disk)
    pub v_final: f64,
}

/// The energy balance of a run (or the losses of a contact) term by term,
/// in J: m v_in^2/2 = kinetic + potential_change + the losses + residual.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Balance {
    /// m v^2 / 2 at the end
    pub kinetic: f64,
    /// U(d) - U(d_f) at the end (U = U_b + A_n K sigma E_load(h) (+ p d))
    pub potential_change: f64,
    /// pull-off work inside the zone
    pub pull_off: f64,
    /// plastic work inside the zone
    pub plastic: f64,
    /// the interface's loss outside the zone (the pull-off tail)
    pub tail: f64,
    /// the bearing's damping
    pub bearing_damping: f64,
    /// the damper (and any rate-dependent term of one's own, `Scene::with_term`)
    pub damper: f64,
    /// the summits' viscous work
    pub viscous: f64,
}

impl Balance {
    /// The losses `carried` and `interface` of `scene` \[F_s sigma\], in J
    /// (no kinetic or potential part).
    pub fn losses(scene: &Scene, carried: &Losses, interface: &InterfaceLoss) -> Balance {
        let joule = scene.force_scale() * scene.surface().sigma;
        let bearing = bearing_channel(scene).map_or(0.0, |k| carried.terms[k]);
        Balance {
            kinetic: 0.0,
            potential_change: 0.0,
            pull_off: interface.pull_off * joule,
            plastic: interface.plastic * joule,
            tail: interface.tail * joule,
            bearing_damping: bearing * joule,
            damper: (carried.of_terms() - bearing) * joule,
            viscous: carried.viscous * joule,
        }
    }
}

/// The carried channel ([`Losses::terms`]) of the bearing's damping:
/// `Scene::new` adds the damper (when there is one) before the bearing,
/// and terms of one's own come after both. `None` without bearing damping.
fn bearing_channel(scene: &Scene) -> Option<usize> {
    let damped = scene.bearing().is_some_and(|b| b.damping > 0.0);
    damped.then(|| usize::from(scene.dimless().damping.is_some()))
}

impl Flight {
    /// The summary of the bearing run `run` of `scene` at `velocity` [m/s].
    pub fn of(scene: &Scene, velocity: f64, run: &Run) -> Flight {
        let joule = scene.force_scale() * scene.surface().sigma;
        let ts = scene.time_scale();
        let v_in = velocity / scene.velocity_scale();
        let first = run.contacts.first();
        let e_1 = first.map_or(f64::NAN, |c| {
            if c.v_out.is_finite() {
                c.v_out / -c.v_in
            } else {
                0.0
            }
        });
        let last_contact_time = run.contacts.last().map_or(f64::NAN, |c| {
            if c.tau_out.is_finite() {
                c.tau_out * ts
            } else {
                c.tau_in * ts
            }
        });
        let h0 = scene.dimless().h0;
        let drop = potential_drop(scene, h0, run.h_final);
        let carried = run.total_losses.of_terms() + run.total_losses.viscous;
        let residual = 0.5 * v_in * v_in
            - (0.5 * run.v_final * run.v_final - drop + run.interface_loss + carried);
        let sigma = scene.surface().sigma;
        let settle_spacing = match run.outcome {
            super::Outcome::Stuck => run.h_final * sigma,
            super::Outcome::Flies => balance_point(scene).map_or(f64::NAN, |h| h * sigma),
            _ => f64::NAN,
        };
        let balance = Balance {
            kinetic: 0.5 * run.v_final * run.v_final * joule,
            potential_change: -drop * joule,
            ..Balance::losses(scene, &run.total_losses, &run.interface)
        };
        Flight {
            balance,
            certain_time: run.certain_tau * ts,
            v_final: run.v_final * scene.velocity_scale(),
            contacts: run.contacts.len(),
            e_1,
            last_contact_time,
            settle_spacing,
            balance_residual: residual * joule,
            losses: (run.interface_loss * joule, carried * joule),
        }
    }
}

/// U(from) - U(to) on the first loading branch, U the law's E_load and the
/// conservative terms' potentials (dimensionless).
fn potential_drop(scene: &Scene, from: f64, to: f64) -> f64 {
    let (lo, hi, sign) = if from <= to {
        (from, to, 1.0)
    } else {
        (to, from, -1.0)
    };
    let mut w = sign * scene.law().work(lo, hi, Branch::Load, None);
    for t in scene.terms() {
        w += t.work(from, to).unwrap_or(0.0);
    }
    w
}

/// Where the rate-free forces at rest (the law's on loading and the terms')
/// balance between the contact zone's edge and the flying height, by
/// bisection of their sign change (`None` without one).
fn balance_point(scene: &Scene) -> Option<f64> {
    let force = |h: f64| {
        let mut f = scene.law().force(h, 0.0, Branch::Load, f64::INFINITY);
        for t in scene.terms() {
            f += t.force(h, 0.0);
        }
        f
    };
    let (mut lo, mut hi) = (super::scene::MIN_START_H0, scene.dimless().h0);
    if force(hi) == 0.0 {
        return Some(hi);
    }
    if !(force(lo) > 0.0 && force(hi) < 0.0) {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if force(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
