//! The speed bound of one free-flight leg of a bearing run (docs/MODEL.md
//! section 14), which sets the leg's step cap (`Simulator::flight_leg`).
//!
//! ```text
//! E = V^2/2 + U(h),   U = U_law(h; branch, h_m) + sum_i U_i(h)        (the stroke's branch)
//! dE/dtau = -(D_law + sum_i D_i) <= 0       (only the rate-dependent parts' power: they take)
//! => V(h)^2 <= V_s^2 + 2 (U(h_s) - U(h))   wherever the leg from (h_s, V_s) goes
//! ```
//! A leg moving in (the only ones capped) keeps h' < 0, so its h stays
//! between h_s and the far end r of its reach, and
//! ```text
//! U(h_s) - U(h) <= sum_i (U_i(h_s) - min over [r, h_s] of U_i) + well      (h in [r, h_s])
//! V_leg = sqrt(V_s^2 + 2 (that))
//! ```
//! A term without a potential (the damper) counts U_i = 0: it only takes.
//! The interface's force is a repulsion (>= 0) and an attraction whose
//! work on the way in is at most `well` (twice the adhesive well's depth,
//! [`LawScales::well`](crate::model::LawScales::well)): the bound the global
//! V_max = sqrt(V_in^2 + 2 (well + the terms' bounds)) rests on. Moving in,
//! the repulsion only takes, so the law gives at most `well` (no law
//! evaluation: a work integral across a swing of hundreds of sigma is a
//! quadrature beyond the force tables).
//! The bearing takes its share through its damping and the contacts theirs
//! through their losses, so V_leg falls far below V_max as the swing decays.

use super::terms::Terms;
use crate::numerics::hermite::Sample;

/// V_leg for the leg moving in from `from`, whose h stays in
/// \[reach, from.h\] (module documentation), with the law's `well`; `None`
/// when a term cannot bound its potential there
/// ([`SceneTerm::lowest_potential`](super::terms::SceneTerm::lowest_potential)).
pub(super) fn leg_speed(terms: &Terms, well: f64, from: &Sample, reach: f64) -> Option<f64> {
    let mut drop = well;
    for t in terms {
        let here = t.potential(from.h).unwrap_or(0.0);
        drop += here - t.lowest_potential(reach, from.h)?;
    }
    Some((from.v * from.v + 2.0 * drop.max(0.0)).sqrt())
}

/// True unless the leg moving in from `from` certainly stops short of `to`:
/// it gets there only if E(from) >= U(to), that is if
/// V^2/2 + U(h_s) - U(to) is not negative (E never grows). The law's share
/// is bounded by `well` (module documentation), the terms' is exact (a term
/// without a potential only takes), and `margin` is slack for the
/// integrator's energy error. An undefined difference (NaN) counts as
/// reaching.
pub(super) fn reaches(terms: &Terms, well: f64, from: &Sample, (to, margin): (f64, f64)) -> bool {
    let mut climb = well;
    for t in terms {
        climb += t.work(from.h, to).unwrap_or(0.0);
    }
    let stops_short = 0.5 * from.v * from.v + climb < -margin;
    !stops_short
}
