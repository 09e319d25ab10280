//! The GW ensemble's elastic-plastic correction C(h; h_m) from its definition
//! (docs/MODEL.md section 11): a quadrature over the heights of the summits
//! that have yielded. The table (`table.rs`, beside this file) tabulates
//! it; this module gives its node values and the direct evaluation where the
//! table does not reach.
//!
//! In the summit's interference at the deepest approach, z = s - h_m (h_m the
//! deepest separation so far, h >= h_m, u = h - h_m >= 0), a summit has
//! yielded when z > d_y, is at interference d = z - u, and
//! ```text
//! C(h_m, u) = integral_{d_y}^{S_MAX - h_m} phi(h_m + z) F(z, u) dz
//! F = c_h (P(d, z) - (d)_+^1.5) - c_a (g(|d - d_r(z)|) - g(|d|)) - c_p ([d > d_r(z)] - [d > 0])
//! ```
//! (the last term on unloading only). F does not depend on h_m, so one set of
//! nodes z_i with weights w_i F(z_i, u) gives C at any h_m as
//! sum_i w_i F_i phi(h_m + z_i): the table evaluates many h_m from one set.
//! The integral is split where F is not smooth in z: the law's kinks z = w d_y
//! ([`Plastic::kinks`]), z = u (the elastic tip's edge) and the end of the
//! flattened tip's contact, z - u = d_r(z). Each half piece is mapped by
//! z = end + L t^2 towards its end, which takes the (z - end)^k/2 branch
//! points out, then integrated with 20-point Gauss-Legendre.

use crate::model::coefficients::Coefficients;
use crate::model::gw::{i0_closed, phi};
use crate::model::summit::{Plastic, pow15};
use crate::numerics::quadrature::gl20;
use crate::numerics::roots::rising_root;
use std::sync::OnceLock;

/// The weight of yielded asperities below which none is counted.
pub const YIELD_TAIL: f64 = 1e-17;

/// The highest summit height counted \[sigma\]: phi(10) = 8e-23.
pub const S_MAX: f64 = 10.0;

/// The summit height s_tail above which the weight of the summits, I_0, is
/// below [`YIELD_TAIL`]: nothing above h_m = s_tail - d_y has yielded
/// (bisection, once per process; I_0 falls with s).
pub fn tail_height() -> f64 {
    static TAIL: OnceLock<f64> = OnceLock::new();
    *TAIL.get_or_init(|| {
        let (mut lo, mut hi) = (0.0, S_MAX);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if i0_closed(mid) < YIELD_TAIL {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        hi
    })
}

/// Widest panel of the summit-height integrals [sigma]: phi changes by at
/// most e^-(s+1/2) across one, which 20 Gauss-Legendre points resolve.
const PANEL: f64 = 0.5;

/// The quadrature of F(., u) over z in [z_lo, z_hi]: nodes z_i and the
/// weighted values w_i F(z_i, u) on loading and on unloading.
#[derive(Debug, Clone, Default)]
pub struct Nodes {
    z: Vec<f64>,
    load: Vec<f64>,
    unload: Vec<f64>,
}

impl Nodes {
    /// C(h_m, u) on loading and on unloading: sum_i w_i F_i phi(h_m + z_i).
    pub fn at(&self, h_m: f64) -> (f64, f64) {
        let (mut load, mut unload) = (0.0, 0.0);
        for ((z, l), u) in self.z.iter().zip(&self.load).zip(&self.unload) {
            let w = phi(h_m + z);
            load += w * l;
            unload += w * u;
        }
        (load, unload)
    }
}

/// The nodes of C(., u) for deepest approaches whose yielded summits lie in
/// z in [z_lo, z_hi] (z_lo >= d_y).
pub fn nodes(p: &Plastic, c: &Coefficients, u: f64, z_lo: f64, z_hi: f64) -> Nodes {
    let mut out = Nodes::default();
    if z_hi <= z_lo {
        return out;
    }
    let fine = c.kernel.map_or(PANEL, |k| 8.0 * k.eps0);
    let mut cuts = vec![z_lo, z_hi, u];
    cuts.extend(p.kinks().iter().map(|w| w * p.d_y));
    if let Some(z) = contact_end(p, u, z_lo, z_hi) {
        cuts.push(z);
    }
    cuts.retain(|&x| (z_lo..=z_hi).contains(&x));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut add = |z: f64, w: f64| {
        let (load, unload) = integrand(p, c, z, u);
        out.z.push(z);
        out.load.push(w * load);
        out.unload.push(w * unload);
    };
    for w in cuts.windows(2) {
        branch_free(w[0], w[1], fine, &mut add);
    }
    out
}

/// F(z, u) on loading and on unloading (module documentation).
#[inline]
fn integrand(p: &Plastic, c: &Coefficients, z: f64, u: f64) -> (f64, f64) {
    let d = z - u;
    let (hertz, d_r) = p.force(d, z);
    let mut load = c.hertz * (hertz - pow15(d.max(0.0)));
    let Some(k) = c.kernel else {
        return (load, load);
    };
    load -= c.adhesion * (k.g((d - d_r).abs()) - k.g(d.abs()));
    let held = |on: bool| if on { 1.0 } else { 0.0 };
    (load, load - c.pull_off * (held(d > d_r) - held(d > 0.0)))
}

/// C(h; h_m) on `unload`ing or loading by direct quadrature, with the
/// yielded summits' heights clipped to [-S_MAX, S_MAX] (h_m <= h).
pub fn direct(p: &Plastic, c: &Coefficients, h: f64, h_m: f64, unload: bool) -> f64 {
    let z_lo = p.d_y.max(-S_MAX - h_m);
    let (load, unloading) = nodes(p, c, h - h_m, z_lo, S_MAX - h_m).at(h_m);
    if unload { unloading } else { load }
}

/// The interference at the deepest approach where unloading contact ends at
/// u: the root of q(z) = (z - u) - d_r(z) in [z_lo, z_hi] (q rises with z),
/// if any.
fn contact_end(p: &Plastic, u: f64, z_lo: f64, z_hi: f64) -> Option<f64> {
    rising_root(|z| (z - u) - p.residual(z), z_lo, z_hi, 1e-15)
}

/// The nodes and weights of integral_x0^x1 f, 20-point Gauss-Legendre on
/// panels graded towards both ends, passed to `add(x, w)`: the end panels
/// `fine` wide (8 eps0: the LJ kernel changes on the scale eps0 next to a cut;
/// no grading while that exceeds [`PANEL`]) and mapped by x = end +- L t^2
/// (removes a (x - end)^k branch point), then doubling up to [`PANEL`].
/// Against adaptive quadrature: 2.2e-13 of the force scale with the grading,
/// 7.8e-12 without it (sigma = 50 nm, eps0 = 0.008).
fn branch_free(x0: f64, x1: f64, fine: f64, add: &mut impl FnMut(f64, f64)) {
    if x1 <= x0 {
        return;
    }
    let half = 0.5 * (x1 - x0);
    let end = fine.clamp(1e-3, PANEL).min(half);
    let rule = gl20();
    for (x, wt) in rule.nodes.iter().zip(&rule.weights) {
        // t on [0, 1] (weight wt / 2), x = end +- L t^2, dx = 2 L t dt
        let t = 0.5 * (x + 1.0);
        add(x0 + end * t * t, end * t * wt);
        add(x1 - end * t * t, end * t * wt);
    }
    let mut panel = |a: f64, b: f64| {
        let (mid, hw) = (0.5 * (a + b), 0.5 * (b - a));
        for (x, wt) in rule.nodes.iter().zip(&rule.weights) {
            add(mid + hw * x, hw * wt);
        }
    };
    // graded panels from each end inwards, meeting in the middle
    let (mut lo, mut hi, mut w) = (x0 + end, x1 - end, end);
    while hi - lo > 1e-15 * (1.0 + x1.abs()) {
        w = (2.0 * w).min(PANEL);
        if hi - lo <= 2.0 * w {
            panel(lo, hi);
            break;
        }
        panel(lo, lo + w);
        panel(hi - w, hi);
        (lo, hi) = (lo + w, hi - w);
    }
}
