//! The flies certificate of a bearing run (docs/MODEL.md section 14): the
//! slider outside the contact zone at h with E_f = V^2/2 + U(h) can never
//! reach the zone again when E_f < U(h') for some h' between the zone's
//! edge h_c and h, U the load branch's potential and the conservative
//! terms' (E_f never grows, and on its way in the slider passes h').
//!
//! ```text
//! certain  <=>  V^2/2 < max over h' in [h_c, h] of U(h') - U(h)  - margin
//! ```
//! Any h' gives a sound certificate, so the search below can only make it
//! later than the best one, never wrong: it takes U at the ends and at a
//! grid of [`CELLS`] cells, then polishes the best node to the zero of the
//! force F = -U' bracketed in its neighbouring cells, where F goes from
//! pulling in (F < 0, U rising with h) to pushing out (F > 0): U's local
//! maximum there, the barrier between the interface's well and the
//! bearing's. A barrier narrower than a cell with no node above the ends
//! is missed (the certificate then waits for a later reversal, as the
//! simple test E_f < U(h_c) would).

/// The grid's cells over [h_c, h].
pub(crate) const CELLS: usize = 32;

/// The flight certificate's margin ([`StopRule::Flight`](super::run::StopRule::Flight)) as a fraction of
/// the impact's kinetic energy: E_f must be below U at the zone's edge by a
/// millionth of it. The integrator's energy error is far smaller (each
/// accepted step's is held to 10 (|V| sc_V + |f| sc_h) at rtol <= 1e-9 by
/// the energy check, `integrator::EnergyCheck`), so the certificate is not
/// a rounding artefact.
pub(crate) const FLIGHT_MARGIN: f64 = 1e-6;

/// The grid's node k, h_c + (h - h_c) k / CELLS (k = CELLS: h itself).
fn node((h_c, h): (f64, f64), k: usize) -> f64 {
    h_c + (h - h_c) * k as f64 / CELLS as f64
}

/// The grid's nodes k < CELLS (h itself, where the climb is 0, is not
/// among them).
pub(crate) fn nodes(ends: (f64, f64)) -> [f64; CELLS] {
    std::array::from_fn(|k| node(ends, k))
}

/// max over h' in [h_c, h] of U(h') - U(h) (>= 0: h' = h), given the climbs
/// U(h') - U(h) from the [`nodes`] (`at_nodes`, in their order), from any
/// h' (`climb`), and the force at rest `force(h') = -U'(h')`, all on the
/// load branch after the deepest approach (module documentation).
pub(crate) fn highest_climb(
    ends: (f64, f64),
    at_nodes: [f64; CELLS],
    climb: impl Fn(f64) -> f64,
    force: impl Fn(f64) -> f64,
) -> f64 {
    let node = |k: usize| node(ends, k);
    let (mut best_k, mut best) = (CELLS, 0.0);
    for (k, &u) in at_nodes.iter().enumerate() {
        if u > best {
            (best_k, best) = (k, u);
        }
    }
    if best_k == 0 || best_k == CELLS {
        return best;
    }
    // U's local maximum near the best node: F < 0 below it, F > 0 above
    let (mut lo, mut hi) = (node(best_k - 1), node(best_k + 1));
    if !(force(lo) < 0.0 && force(hi) > 0.0) {
        return best;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if force(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    best.max(climb(0.5 * (lo + hi)))
}
