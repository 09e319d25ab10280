//! The clipped Hertz integral of viscoelastic summits, and its two parts that
//! the GW integrals lack: I_0.5 (a table) and the remainder R (quadrature).
//!
//! Heights in units of sigma, phi the standard normal density, c >= 0 the clip:
//!
//! ```text
//! J(h, c) = integral_{h+c}^inf [(s - h)^1.5 - c (s - h)^0.5] phi(s) ds          J(h, 0) = I_1.5(h)
//!         = I_1.5(h) - c I_0.5(h) + R(h, c)
//! R(h, c) = integral_0^c sqrt(u) (c - u) phi(h + u) du  >= 0                       (u = s - h)
//! ```
//! (the integrand of J, sqrt(u) (u - c) phi, is negative on 0 < u < c, which
//! I_1.5 - c I_0.5 counts and R gives back.)
//!
//! # I_0.5: a table
//!
//! On [-40, 40] ([`TABLE_LAYOUT`], the grid of the force tables) the table
//! holds N(h) = I_0.5(h) exp(max(h, 0)^2 / 2), from `i_n(0.5, h)` at the nodes.
//! For h > 0, I_0.5 ~ phi(h) h^-1.5 falls by e^-15 across a piece at h = 30,
//! so a table of I_0.5 itself would be accurate only relative to its largest
//! value on the piece; N falls like h^-1.5 and is read to rounding. The factor
//! is smooth but at h = 0, where N' is continuous and N'' jumps: a piece
//! boundary, and each piece interpolates a function smooth on it. Deep in
//! contact, [`FAR_LAYOUT`] ([-1000, -40]) holds I_0.5 from its series; past
//! -1000 the series is evaluated directly, and for h >= 40 I_0.5 underflows: 0.
//!
//! # R: Gauss-Legendre about the Gaussian's peak
//!
//! With p = max(h, 0), q = max(-h, 0) (so h + q = p, and u = q is where
//! phi(h + u) peaks on u >= 0) and t = u - q:
//!
//! ```text
//! phi(h + u) = phi(p) exp(-t (t + 2p) / 2)
//! R          = phi(p) integral sqrt(q + t) ((c - q) - t) exp(-t (t + 2p) / 2) dt
//! ```
//! For h < 0, t = s is the Gaussian's own variable, so the nodes are as exact
//! at h = -1000 as at h = 0 (phi(h + u) at u ~ 1000 would carry the rounding
//! of u, 1e-13). For h > 0, phi(h) is taken out once, to 2 ulps ([`gauss`]),
//! and a node carries the rounding of t (t (h + t / 2), at most W^2 / 2),
//! not of (h + u)^2 / 2 (5e-14 relative at h = 30).
//!
//! Only the Gaussian window is kept: t in [-W, sqrt(p^2 + W^2) - p] with
//! W = 10, where exp(-t (t + 2p) / 2) > e^-50 = 2e-22 (as `i_n`), cut to
//! u in [0, c]; an empty window gives 0. The parts left out are below 1e-21
//! of c I_0.5 (their integrand is below c sqrt(u) phi(h + u)).
//!
//! When the window starts at u = 0, a first panel u = b v^2 removes the sqrt
//! branch point:
//!
//! ```text
//! integral_0^b sqrt(u) (c - u) g(u) du = 2 b^1.5 integral_0^1 v^2 (c - b v^2) g(b v^2) dv
//! ```
//! whose integrand is even in v: the positive half of an even Gauss-Legendre
//! rule integrates it as the whole rule does on [-1, 1] (exact to degree
//! 2n - 1), with n / 2 evaluations. The rest of the window takes equal gl20
//! panels. Rules and widths are the fewest evaluations that keep the error
//! at about 1e-15 of I_1.5 + c I_0.5 (the first panel's limits measured
//! against converged quadrature; then the whole over 124 000 (h, c) in
//! [-1200, 40] x [1e-13, 1e5], worst 4e-15):
//!
//! ```text
//! first panel, window = [0, c] with c <= 0.1 / (1 + p):   half gl8,  4 evaluations (b = c)
//! first panel otherwise:  b = min(c, 1.5, 4.5 / p),       half gl20, 10 evaluations
//! the rest:               equal panels <= min(20/3, 10 / p) wide,  gl20, 20 each (at most 3 for h <= 0),
//!                         or gl8, 8 each, where they are at most 1 wide
//! ```
//! For tiny c the first panel is R itself, b = c, and its integrand
//! 2 c^2.5 v^2 (1 - v^2) phi(h + c v^2) is a quartic times a constant to
//! O(c h): R = (4/15) c^2.5 phi(h) to rounding, with no cancellation. For c far
//! past the window (c > q + W) R = c I_0.5 - I_1.5 to 1e-21, and J, ~0, is
//! their difference: accurate relative to I_1.5 + c I_0.5, as promised, not
//! relative to J.

use super::integrals::{ASYMPTOTIC_H, INV_SQRT_2PI, i_n};
use super::tables::{FAR_LAYOUT, TABLE_LAYOUT};
use crate::numerics::chebyshev::ChebyshevTable;
use crate::numerics::quadrature::{GaussLegendre, gl8, gl20};
use std::sync::LazyLock;

/// Half-width of the Gaussian window in t: exp(-W^2 / 2) = 2e-22 (as `i_n`).
const WINDOW: f64 = 10.0;

/// The widest first panel (in u) of the half gl20 rule, and its bound b p for
/// h = p > 0 (where the integrand falls like exp(-p u)).
const FIRST: f64 = 1.5;
const FIRST_P: f64 = 4.5;

/// The widest first panel (in u) of the half gl8 rule is SMALL / (1 + p).
const SMALL: f64 = 0.1;

/// The widest gl20 panel (in t): three of them span the whole window; and
/// its bound width * p for h = p > 0.
const PANEL: f64 = 2.0 * WINDOW / 3.0;
const PANEL_P: f64 = 10.0;

/// The upper end (in t) of J's window in [`separation`]: exp(-t^2 / 2) = 2e-16
/// there, and the integrand beyond, sqrt(u) (u - c) phi(h + u), adds below
/// 1e-15 of I_1.5 + c I_0.5 (at least I_1.5(0) = 0.43 in contact).
const J_WINDOW: f64 = 8.5;

/// The widest panel (in t) that gl8 integrates instead of gl20 is NARROW /
/// (1 + p) (the last piece of a window just past the first panel, e.g. [1.5,
/// c] for c < 2.5 and h <= 0). Its error on the integrand sqrt(q + t) (c_q - t)
/// exp(-t (t + 2p) / 2), (b - a)^17 (8!)^4 / (17 (16!)^3) max|f^(16)|, is
/// about 1e-17 of the panel's integral for b - a <= 1 at p = 0 (the
/// Gaussian's 16th derivative is at most 15!! = 2e6 times its peak); for h > 0
/// the decay exp(-p t) adds p^16 to it, hence the width / (1 + p). Measured
/// against the gl20 panels on 288 000 (h, c) in [-1200, 40] x [1e-13, 1e5]:
/// 489 values change, by at most 4e-29 of I_1.5 + c I_0.5.
const NARROW: f64 = 1.0;

/// The deepest h of the far table; below it the series is evaluated directly.
const FAR_LO: f64 = FAR_LAYOUT.lo;

/// The tables of one GW integral I_n (n = 0.5 for [`i_half`], 1.5 for
/// [`i_three_halves`]): N(h) = I_n(h) exp(max(h, 0)^2 / 2) on [`TABLE_LAYOUT`],
/// I_n on [`FAR_LAYOUT`].
struct Tables {
    n: f64,
    near: ChebyshevTable,
    far: ChebyshevTable,
}

impl Tables {
    fn new(n: f64) -> Tables {
        Tables {
            n,
            near: ChebyshevTable::new(TABLE_LAYOUT, move |i| {
                let nodes = TABLE_LAYOUT.piece_nodes(i);
                nodes.into_iter().map(|h| scaled(n, h)).collect()
            }),
            far: ChebyshevTable::new(FAR_LAYOUT, move |i| {
                let nodes = FAR_LAYOUT.piece_nodes(i);
                nodes.into_iter().map(|h| i_n(n, h)).collect()
            }),
        }
    }

    /// I_n(h) from the tables (module documentation).
    fn eval(&self, h: f64) -> f64 {
        if h >= 0.0 {
            if h >= ASYMPTOTIC_H {
                return 0.0;
            }
            return self.near.eval(h) * gauss(h);
        }
        if h >= -ASYMPTOTIC_H {
            self.near.eval(h)
        } else if h >= FAR_LO {
            self.far.eval(h)
        } else {
            i_n(self.n, h)
        }
    }
}

static I_HALF: LazyLock<Tables> = LazyLock::new(|| Tables::new(0.5));
static I_THREE_HALVES: LazyLock<Tables> = LazyLock::new(|| Tables::new(1.5));

/// N(h) = I_n(h) exp(max(h, 0)^2 / 2), the near table's function. The
/// factor is applied as exp(p / 4)^2 (1 + e / 2), finite to h = 40; past
/// h ~ 37.5 I_n is subnormal (below 2e-308) and N loses relative accuracy
/// with it, harmlessly: it is multiplied back to a subnormal.
fn scaled(n: f64, h: f64) -> f64 {
    let (p, e) = square(h.max(0.0));
    let quarter = (0.25 * p).exp();
    i_n(n, h) * quarter * quarter * (1.0 + 0.5 * e)
}

/// h^2 = p + e exactly (Dekker's product: h split into two 26-bit halves
/// whose products are exact; no fused multiply-add needed), for |h| < 1e150.
fn square(h: f64) -> (f64, f64) {
    let split = 134_217_729.0 * h; // 2^27 + 1
    let hi = split - (split - h);
    let lo = h - hi;
    let p = h * h;
    (p, ((hi * hi - p) + 2.0 * hi * lo) + lo * lo)
}

/// exp(-h^2 / 2) to about 2 ulps (subnormal past |h| ~ 37.6): with h^2 = p + e
/// (|e| <= ulp(p) / 2), exp(-p/2) has an exact argument and exp(-e/2) = 1 - e/2
/// to 1e-27. (exp(-0.5 h h) carries the rounding of h^2 / 2: 5e-14 at h = 30.)
pub fn gauss(h: f64) -> f64 {
    let (p, e) = square(h);
    (-0.5 * p).exp() * (1.0 - 0.5 * e)
}

/// I_0.5(h) = integral_h^inf (s - h)^0.5 phi(s) ds, from the process-wide
/// tables (each piece built on first use, 14 `i_n` quadratures): within 5e-14
/// of the exact value, and of `i_n(0.5, h)` to 1e-13 (both limited by `i_n`'s
/// own rounding at h in [30, 37.5], ~1e-15 elsewhere; `tests/clipped_hertz.rs`).
pub fn i_half(h: f64) -> f64 {
    I_HALF.eval(h)
}

/// I_1.5(h), from tables built as [`i_half`]'s (the separating force's J form
/// needs it apart from the force tables, which hold it with the adhesion).
pub fn i_three_halves(h: f64) -> f64 {
    I_THREE_HALVES.eval(h)
}

/// J(h, c) = I_1.5(h) - c I_0.5(h) + R(h, c) for c >= 0, I_1.5 by `i_n`
/// (quadrature, a few microseconds: a reference, not for a right-hand side).
/// J >= 0, so the rounding of the cancellation when c is past the contact
/// depth (J ~ 0 against terms ~ c I_0.5) is clipped at 0.
pub fn clipped(h: f64, c: f64) -> f64 {
    (i_n(1.5, h) - c * i_half(h) + remainder(h, c)).max(0.0)
}

/// R(h, c) = integral_0^c sqrt(u) (c - u) phi(h + u) du for c >= 0, within
/// 1e-14 of I_1.5(h) + c I_0.5(h) (see the module's comment); 0 for c <= 0,
/// NaN for NaN arguments.
pub fn remainder(h: f64, c: f64) -> f64 {
    if h.is_nan() || c.is_nan() {
        return f64::NAN;
    }
    if c <= 0.0 || h >= ASYMPTOTIC_H {
        return 0.0;
    }
    let f = Integrand::new(h, c);
    let (start, end) = f.window();
    if start >= end {
        return 0.0;
    }
    let mut sum = 0.0;
    let mut from = start;
    if start == 0.0 {
        let (rule, b) = if end <= SMALL / (1.0 + f.p) {
            (gl8(), end)
        } else {
            (gl20(), end.min(FIRST).min(FIRST_P / f.p))
        };
        sum = f.first_panel(rule, b);
        from = b;
    }
    if from < end {
        sum += f.panels(from - f.q, f.c_q.min(f.top));
    }
    f.phi_p * sum
}

/// Above this h (1e-17 of the summits touch) [`separation`] leaves R out:
/// its quadrature is the slowest there (panels of width 10 / h, ~1 us), and
/// R <= c I_0.5(h) < 3e-18 c is 1e-21 c of the force scale after the Hertz
/// coefficient. The rate part is then max(-c I_0.5, -I_1.5) (J >= 0: it
/// never pulls), within R of the exact one.
pub const OUT_OF_CONTACT: f64 = 8.5;

/// The rate part of a separating summit ensemble's Hertz term, J(h, c) -
/// I_1.5(h) = R(h, c) - c I_0.5(h), by whichever of its two forms has the
/// shorter window: R over u in [0, c], or J over u in [c, inf) (the summits
/// still pushing), which is empty once c is past the Gaussian window (then
/// J = 0 to 1e-21 and the rate part is -I_1.5, the whole Hertz force). The
/// J form is taken only in contact (h < 0: out of it I_1.5 underflows and
/// loses its relative accuracy) and for c >= 1, away from the sqrt branch
/// point at u = 0 that R's first panel removes. The two forms agree within
/// 1e-14 of I_1.5 + c I_0.5 (`tests/clipped_hertz.rs`); above
/// [`OUT_OF_CONTACT`] the value is within R <= c I_0.5 of it.
pub fn separation(h: f64, c: f64) -> f64 {
    if h.is_nan() || c.is_nan() {
        return f64::NAN;
    }
    if c <= 0.0 || h >= ASYMPTOTIC_H {
        return 0.0;
    }
    if h >= OUT_OF_CONTACT {
        // R <= c I_0.5 < 3e-18 c: J = max(I_1.5 - c I_0.5, 0) to that
        return (-c * i_half(h)).max(-i_three_halves(h));
    }
    let f = Integrand::new(h, c);
    let (start, end) = f.window();
    if c >= f.q + f.top {
        // every summit of the window has stopped pushing: J = 0 (to 1e-21),
        // exactly, rather than as R - c I_0.5, two terms of size c I_0.5
        return -i_three_halves(h);
    }
    // the window of J: u in [c, q + J_WINDOW] (h < 0, so top = W)
    let j_width = (f.q + J_WINDOW - c).max(0.0);
    if h < 0.0 && c >= 1.0 && j_width < end - start {
        let j = if j_width > 0.0 {
            -f.phi_p * f.panels(f.c_q, J_WINDOW)
        } else {
            0.0
        };
        return j - i_three_halves(h);
    }
    remainder(h, c) - c * i_half(h)
}

/// The integrand of R in t = u - q, for one (h, c) (see the module's comment).
struct Integrand {
    /// max(h, 0)
    p: f64,
    /// max(-h, 0)
    q: f64,
    c: f64,
    /// c - q, so that c - u = (c - q) - t without the rounding of q + t
    c_q: f64,
    /// the Gaussian window's upper end in t, sqrt(p^2 + W^2) - p
    top: f64,
    /// phi(p)
    phi_p: f64,
}

impl Integrand {
    fn new(h: f64, c: f64) -> Integrand {
        let (p, q) = (h.max(0.0), (-h).max(0.0));
        Integrand {
            p,
            q,
            c,
            c_q: c - q,
            top: (p * p + WINDOW * WINDOW).sqrt() - p,
            phi_p: if p > 0.0 {
                INV_SQRT_2PI * gauss(p)
            } else {
                INV_SQRT_2PI
            },
        }
    }

    /// The window in u: the Gaussian's, t in [-W, top], cut to [0, c] (empty
    /// if start >= end). In u, not t, so that a tiny c is not lost to the
    /// rounding of c - q.
    fn window(&self) -> (f64, f64) {
        let start = (self.q - WINDOW).max(0.0);
        (start, self.c.min(self.q + self.top))
    }

    /// phi(h + u) / phi(p) at t = u - q.
    #[inline]
    fn gauss(&self, t: f64) -> f64 {
        (-0.5 * t * (t + 2.0 * self.p)).exp()
    }

    /// integral_0^b sqrt(u) (c - u) phi(h + u) du / phi(p) with u = b v^2, by
    /// the positive half of `rule` (even integrand, see the module's comment).
    fn first_panel(&self, rule: &GaussLegendre, b: f64) -> f64 {
        let half = rule.nodes.len() / 2;
        let mut sum = 0.0;
        for (x, w) in rule.nodes[half..].iter().zip(&rule.weights[half..]) {
            let v2 = x * x;
            let u = b * v2;
            sum += w * v2 * (self.c - u) * self.gauss(u - self.q);
        }
        2.0 * b * b.sqrt() * sum
    }

    /// integral_a^b of the integrand in t, on equal panels no wider than
    /// min(PANEL, PANEL_P / p): gl20, or gl8 where they are at most
    /// [`NARROW`] / (1 + p) wide.
    fn panels(&self, a: f64, b: f64) -> f64 {
        let n = ((b - a) / PANEL.min(PANEL_P / self.p)).ceil().max(1.0) as usize;
        let w = (b - a) / n as f64;
        let rule = if w * (1.0 + self.p) <= NARROW {
            gl8()
        } else {
            gl20()
        };
        let mut sum = 0.0;
        for k in 0..n {
            let left = a + k as f64 * w;
            let right = if k + 1 == n { b } else { left + w };
            sum += rule.panel(left, right, &mut |t: f64| {
                (self.q + t).sqrt() * (self.c_q - t) * self.gauss(t)
            });
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::gw::integrals::phi;

    #[test]
    fn gauss_is_exp_of_minus_half_h_squared() {
        // against exp(-h^2/2) where h^2/2 rounds little (|h| <= 4): 1e-15
        for k in 0..=400 {
            let h = -4.0 + 0.02 * k as f64 + 1e-3;
            assert!(
                (gauss(h) / (-0.5 * h * h).exp() - 1.0).abs() < 1e-15,
                "h = {h}"
            );
        }
        // and where it would not: exp(-h^2/2) = exp(-a^2/2) exp(-d (2a + d)/2), h = a + d
        let (a, h) = (30.0_f64, 30.001_234_f64);
        let d = h - a;
        let want = (-0.5 * a * a).exp() * (-0.5 * d * (2.0 * a + d)).exp();
        assert!((gauss(h) / want - 1.0).abs() < 1e-15);
    }

    #[test]
    fn the_scaling_changes_at_a_piece_boundary() {
        // N'' jumps at h = 0, which must be a boundary of TABLE_LAYOUT's pieces
        let w = (TABLE_LAYOUT.hi - TABLE_LAYOUT.lo) / TABLE_LAYOUT.pieces as f64;
        let k = -TABLE_LAYOUT.lo / w;
        assert_eq!(k, k.round());
        assert_eq!(FAR_LAYOUT.hi, TABLE_LAYOUT.lo);
    }

    #[test]
    fn tiny_clips_give_the_leading_term() {
        // R = phi(h) integral_0^c sqrt(u)(c-u)(1 - h u + O(u^2)) du
        //   = (4/15) c^2.5 phi(h) (1 - (3/7) h c + O((1 + h^2) c^2))
        for h in [-5.0, -1.0, 0.0, 0.7, 3.0] {
            for c in [1e-12_f64, 1e-9, 1e-6] {
                let lead = 4.0 / 15.0 * c * c * c.sqrt() * phi(h);
                let r = remainder(h, c);
                let want = lead * (1.0 - 3.0 / 7.0 * h * c);
                let tol = 1e-14 + (1.0 + h * h) * c * c;
                assert!(
                    (r / want - 1.0).abs() < tol,
                    "h = {h}, c = {c}: {r:e} vs {want:e}"
                );
            }
        }
    }

    #[test]
    fn a_clip_past_the_window_leaves_c_i_half_minus_i_15() {
        for h in [-30.0, -5.0, 0.0, 2.0] {
            let c = 1e3;
            let want = c * i_n(0.5, h) - i_n(1.5, h);
            assert!((remainder(h, c) / want - 1.0).abs() < 1e-14, "h = {h}");
        }
        assert_eq!(remainder(1.0, 0.0), 0.0);
        assert_eq!(remainder(-2000.0, 10.0), 0.0);
        assert_eq!(remainder(40.0, 1.0), 0.0);
        assert!(remainder(f64::NAN, 1.0).is_nan() && i_half(f64::NAN).is_nan());
    }
}
