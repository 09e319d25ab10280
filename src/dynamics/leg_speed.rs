//! The speed bound of one free-flight leg of a bearing run (docs/MODEL.md
//! section 14), which sets the leg's step cap (`Simulator::flight_leg`).
//!
//! ```text
//! E = V^2/2 + U(h),   U = U_law(h; branch, h_m) + sum_i U_i(h)        (the stroke's branch)
//! dE/dtau = -(D_law + sum_i D_i) <= 0       (only the rate-dependent parts' power: they take)
//! => V(h)^2 <= V_s^2 + 2 (U(h_s) - U(h))   wherever the leg from (h_s, V_s) goes
//! ```
//! A stroke keeps the sign of V, so the leg's h stays between h_s and the
//! far end of its reach (`reach`: the zone's edge, 4 sigma past it, or the
//! top of its band), and
//! ```text
//! U(h_s) - U(h) <= sum_i (U_i(h_s) - min_reach U_i)                      the scene's terms
//!                 + max(0, U_law(h_s) - U_law(reach)) + well             the interface
//! V_leg = sqrt(V_s^2 + 2 (that))
//! ```
//! A term without a potential (the damper) counts U_i = 0: it only takes.
//! The interface's law is monotone in flight (its adhesion's tail pulls in,
//! or without adhesion its Hertz tail pushes out): the exact drop across the
//! reach is the first term; where a near leg's reach enters the zone, the
//! adhesive well can give at most `well` (twice its depth,
//! [`LawScales::well`](crate::model::LawScales::well)), the premise the
//! global bound V_max = sqrt(V_in^2 + 2 (well + the terms' bounds)) rests on.
//! The bearing takes its share through its damping and the contacts theirs
//! through their losses, so V_leg falls far below V_max as the swing decays.

use super::terms::Terms;
use crate::model::{Branch, Law};
use crate::numerics::hermite::Sample;

/// V_leg for the leg on `branch` after the deepest approach `h_m` from
/// `from`, whose h stays between `from.h` and `reach` (module documentation);
/// `None` when a term cannot bound its potential over the reach
/// ([`SceneTerm::lowest_potential`](super::terms::SceneTerm::lowest_potential)).
pub(super) fn leg_speed(
    law: &dyn Law,
    terms: &Terms,
    (branch, h_m): (Branch, f64),
    from: &Sample,
    reach: f64,
) -> Option<f64> {
    let (lo, hi) = (from.h.min(reach), from.h.max(reach));
    let mut drop = 0.0;
    for t in terms {
        let here = t.potential(from.h).unwrap_or(0.0);
        drop += here - t.lowest_potential(lo, hi)?;
    }
    // U_law(h_s) - U_law(reach) = integral of f from h_s to reach
    let deepest = h_m.is_finite().then_some(h_m);
    let across = law.work(lo, hi, branch, deepest);
    let across = if reach >= from.h { across } else { -across };
    let drop = drop + across.max(0.0) + law.scales().well;
    Some((from.v * from.v + 2.0 * drop.max(0.0)).sqrt())
}

/// True unless the leg on `branch` after `h_m` from `from` certainly stops
/// short of `to`: it gets there only if E(from) >= U(to), that is
/// V^2/2 + U(h_s) - U(to) >= 0 (E never grows), which is tested with the
/// exact potentials (the law's work and the terms' potentials; a term
/// without one only takes) and `margin` of slack for the integrator's
/// energy error. An undefined difference (NaN) counts as reaching.
pub(super) fn reaches(
    law: &dyn Law,
    terms: &Terms,
    (branch, h_m): (Branch, f64),
    from: &Sample,
    (to, margin): (f64, f64),
) -> bool {
    let (lo, hi) = (from.h.min(to), from.h.max(to));
    let deepest = h_m.is_finite().then_some(h_m);
    let across = law.work(lo, hi, branch, deepest);
    let mut climb = if to >= from.h { across } else { -across };
    for t in terms {
        climb += t.work(from.h, to).unwrap_or(0.0);
    }
    !(0.5 * from.v * from.v + climb < -margin)
}
