//! The Greenwood-Williamson integrals and the generalized-adhesion convolutions.
//!
//! Heights in units of sigma, s ~ N(0, 1) with density phi(s); the flat is at h.
//!
//! ```text
//! I_n(h)  = integral_h^inf (s - h)^n phi(s) ds = integral_0^inf u^n phi(h + u) du     (n > -1)
//! I_0(h)  = erfc(h / sqrt 2) / 2,     d/dh I_{n+1} = -(n + 1) I_n
//!
//! g, Gam, Lam: one summit's adhesion law and its antiderivatives (crate::model::summit::adhesion)
//!
//! G(h)    = integral g(|s - h|) phi(s) ds = integral_0^inf g(u) [phi(h+u) + phi(h-u)] du   (even in h)
//! Psi(h)  = integral_h^inf G = Gam(inf) + integral sgn(s-h) Gam(|s-h|) phi(s) ds
//!         = integral_0^inf [(2 Gam(inf) - Lam(u)) phi(h+u) + Lam(u) phi(h-u)] du
//! ```
//!
//! All are computed by composite Gauss-Legendre quadrature (20 points a panel,
//! panels graded towards u = 0 where the integrand has the u^n branch point or
//! the pole of g at u = -eps0). For |h| >= [`ASYMPTOTIC_H`] the closed
//! asymptotic series below are used instead, where they are exact to rounding:
//!
//! ```text
//! h -> -inf:  I_n(h) = a^n sum_k C(n, 2k) (2k-1)!! a^-2k,   a = -h       (tail below h ~ phi(a))
//! h -> +inf:  I_n(h) ~ phi(h)/h^(n+1) Gamma(n+1) -> 0 (underflows past h ~ 38.6)
//! |h| -> inf: G(h) = sum_k g^(2k)(a) / (2^k k!),  a = |h|   (E[F(a - s)] for smooth F)
//!             Psi(h) = sum_k Lam^(2k)(h) / (2^k k!)           for h -> +inf
//!             Psi(h) = 2 Gam(inf) - Psi(-h)                   (Psi(h) + Psi(-h) = 2 Gam(inf))
//! ```
//!
//! References: Greenwood & Williamson, Proc. R. Soc. A 295 (1966) 300;
//! Muller, Yushchenko & Derjaguin, J. Colloid Interface Sci. 77 (1980) 91.

use crate::model::summit::Adhesion;
use crate::numerics::quadrature::{composite, gl20};

/// 1/sqrt(2 pi)
pub const INV_SQRT_2PI: f64 = 0.398_942_280_401_432_7;

/// Beyond this |h| the asymptotic series replace quadrature.
pub const ASYMPTOTIC_H: f64 = 40.0;

/// Half-width of the Gaussian window kept in the quadratures: phi(10)/phi(0) = 2e-22.
const WINDOW: f64 = 10.0;

/// Standard normal density.
#[inline]
pub fn phi(s: f64) -> f64 {
    INV_SQRT_2PI * (-0.5 * s * s).exp()
}

/// I_0(h) = erfc(h/sqrt 2)/2 in closed form (libm's erfc, ~1 ulp).
pub fn i0_closed(h: f64) -> f64 {
    0.5 * libm::erfc(h * std::f64::consts::FRAC_1_SQRT_2)
}

/// I_1(h) = phi(h) - h I_0(h) in closed form (integrate (s - h) phi(s) from
/// h: phi' = -s phi). For h > 0 the two terms cancel: the absolute error is a
/// few ulp of phi(h), relative to I_1 ~ phi(h) / h^2 it grows like h^2 eps
/// (1e-13 at h = 3, where I_1 is 4e-4 of its value at 0).
pub fn i1_closed(h: f64) -> f64 {
    phi(h) - h * i0_closed(h)
}

/// I_n(h) for any real n > -1.
pub fn i_n(n: f64, h: f64) -> f64 {
    if h <= -ASYMPTOTIC_H {
        return i_n_left_series(n, -h);
    }
    if h >= ASYMPTOTIC_H {
        return 0.0;
    }
    let (lo, hi) = if h >= 0.0 {
        // phi(h+u)/phi(h) = exp(-h u - u^2/2) < exp(-50) beyond hi
        (0.0, (h * h + 2.0 * 50.0).sqrt() - h)
    } else {
        ((-h - WINDOW).max(0.0), -h + WINDOW)
    };
    // For h > 0 the integrand decays on the scale 1/h.
    let wmax = if h > 1.0 { 2.5 / h } else { 1.0 };
    let mut sum = 0.0;
    let mut a = lo;
    if lo == 0.0 {
        // First panel with u = b v^2, removing the u^n branch point at 0:
        // integral_0^b u^n F(u) du = integral_0^1 2 b^(n+1) v^(2n+1) F(b v^2) dv
        let b = wmax.min(hi);
        let scale = 2.0 * b.powf(n + 1.0);
        sum += gl20().panel(0.0, 1.0, &mut |v: f64| {
            scale * v.powf(2.0 * n + 1.0) * phi(h + b * v * v)
        });
        a = b;
    }
    if a < hi {
        sum += composite(gl20(), a, hi, |_| wmax, |u| u.powf(n) * phi(h + u));
    }
    sum
}

/// sum_k C(n, 2k) (2k-1)!! a^(n-2k): E[(a + s)^n] for a >> 1.
fn i_n_left_series(n: f64, a: f64) -> f64 {
    let inv_a2 = 1.0 / (a * a);
    let mut term = 1.0; // C(n, 2k) (2k-1)!! a^-2k
    let mut sum = 1.0;
    for k in 1..40 {
        let k2 = 2.0 * k as f64;
        // C(n,2k)/C(n,2k-2) = (n-2k+2)(n-2k+1)/((2k)(2k-1)),  (2k-1)!!/(2k-3)!! = 2k-1
        term *= (n - k2 + 2.0) * (n - k2 + 1.0) / (k2 * (k2 - 1.0)) * (k2 - 1.0) * inv_a2;
        sum += term;
        if term.abs() < 1e-18 * sum.abs() {
            break;
        }
    }
    a.powf(n) * sum
}

/// G(h) = integral g(|s-h|) phi(s) ds: the LJ force of the ensemble per unit
/// of (8/3) pi A0 B0.
pub fn big_g(adh: &Adhesion, h: f64) -> f64 {
    let a = h.abs();
    if a >= ASYMPTOTIC_H {
        // g^(2k)(a) = eps0^2 (2)_2k (eps0+a)^(-2-2k) - eps0^8/4 (8)_2k (eps0+a)^(-8-2k)
        return even_moment_series(adh, a, 2, 1.0, 8, 0.25);
    }
    convolve(adh, a, |u| adh.g(u), |u| adh.g(u))
}

/// Psi(h) = integral_h^inf G(h') dh': its potential.
pub fn psi(adh: &Adhesion, h: f64) -> f64 {
    if h >= ASYMPTOTIC_H {
        // Lam^(2k)(a) = eps0^2 (1)_2k (eps0+a)^(-1-2k) - eps0^8/28 (7)_2k (eps0+a)^(-7-2k)
        return even_moment_series(adh, h, 1, 1.0, 7, 1.0 / 28.0);
    }
    if h <= -ASYMPTOTIC_H {
        return 2.0 * adh.gam_inf() - psi(adh, -h);
    }
    let two_gam_inf = 2.0 * adh.gam_inf();
    convolve(adh, h, |u| two_gam_inf - adh.lam(u), |u| adh.lam(u))
}

/// Psi(a) - Psi(b) = integral_a^b G for [`ASYMPTOTIC_H`] <= a <= b, from the
/// series of [`psi`] taken term by term, each term's difference of powers
/// formed without cancellation (see `even_moment_drop`): accurate to a few
/// ulp of itself however close b is to a, where psi(a) - psi(b) would lose
/// eps Psi / (Psi(a) - Psi(b)) ~ eps a / (b - a).
pub fn psi_drop(adh: &Adhesion, a: f64, b: f64) -> f64 {
    debug_assert!(ASYMPTOTIC_H <= a && a <= b, "psi_drop({a}, {b})");
    even_moment_drop(adh, a, b, 1, 1.0, 7, 1.0 / 28.0)
}

/// Psi's series (the one [`psi`] sums at and above [`ASYMPTOTIC_H`]) falls
/// with h term by term from `a` (>= ASYMPTOTIC_H) on: each of its terms
/// t1_k - t2_k, t_k = c eps0^q (q)_2k (eps0 + a)^(-q - 2k) / (2^k k!) with
/// (q, c) = (1, 1) and (7, 1/28), has
/// ```text
/// d/da (t1_k - t2_k) = -((1 + 2k) t1_k - (7 + 2k) t2_k) / (eps0 + a) <= 0
/// ```
/// when (1 + 2k) t1_k >= (7 + 2k) t2_k, checked here at `a` (with 1e-9 to
/// spare) for every term the series sums at `a` (it stops where a term is
/// below 1e-18 of the sum); t2_k / t1_k falls like (eps0 + a)^-6, so the
/// check holds beyond `a`, where the terms fall faster and the series
/// stops no later. Then every term it sums is >= 0 and falls, and so does
/// the sum (each term dropped further out is >= 0).
pub fn psi_falls_from(adh: &Adhesion, a: f64) -> bool {
    let (first, rest) = MomentTerms::new(adh, a, (1, 1.0), (7, 1.0 / 28.0));
    let mut sum = 0.0_f64;
    for (k, (t1, t2)) in std::iter::once(first).chain(rest).enumerate() {
        let q = 2.0 * k as f64;
        if (1.0 + q) * t1 < (7.0 + q) * t2 * (1.0 + 1e-9) {
            return false;
        }
        let d = t1 - t2;
        sum += d;
        if k > 0 && d.abs() < 1e-18 * sum.abs() {
            break;
        }
    }
    true
}

/// D_q = x^-q - y^-q for 0 < x <= y, carried from q to q + 2:
/// D_(q+2) = x^-2 D_q + y^-q (x^-2 - y^-2), a sum of non-negative terms.
struct PowerDrop {
    d: f64,
    y_q: f64,
}

impl PowerDrop {
    /// D_q = x^-q (1 - (x/y)^q) = -x^-q expm1(-q ln1p((y - x)/x)), given
    /// `log_ratio` = ln1p((y - x)/x) with y - x exact (the integer powers by
    /// repeated multiplication, `powi`: a libm `pow` costs more than the series).
    fn new(x: f64, y: f64, log_ratio: f64, q: i32) -> PowerDrop {
        PowerDrop {
            d: -x.powi(-q) * (-f64::from(q) * log_ratio).exp_m1(),
            y_q: y.powi(-q),
        }
    }

    /// q -> q + 2, given x^-2, y^-2 and x^-2 - y^-2.
    fn advance(&mut self, inv_x2: f64, inv_y2: f64, drop2: f64) {
        self.d = inv_x2 * self.d + self.y_q * drop2;
        self.y_q *= inv_y2;
    }
}

/// [`even_moment_series`] at a less the same at b (a <= b): with x = eps0 + a,
/// y = eps0 + b, every power (eps0+u)^-p of the series becomes D_p = x^-p - y^-p
/// ([`PowerDrop`]), the (p)_2k / (2^k k!) weights unchanged.
fn even_moment_drop(adh: &Adhesion, a: f64, b: f64, p1: i32, c1: f64, p2: i32, c2: f64) -> f64 {
    let eps0 = adh.eps0;
    let (x, y, gap) = (eps0 + a, eps0 + b, b - a);
    let (inv_x2, inv_y2) = (1.0 / (x * x), 1.0 / (y * y));
    // x^-2 - y^-2 = (y - x)(y + x) / (x y)^2
    let drop2 = gap * (x + y) * inv_x2 * inv_y2;
    let log_ratio = (gap / x).ln_1p();
    let (mut d1, mut d2) = (
        PowerDrop::new(x, y, log_ratio, p1),
        PowerDrop::new(x, y, log_ratio, p2),
    );
    let mut w1 = c1 * eps0.powi(2);
    let mut w2 = c2 * eps0.powi(8);
    let mut sum = w1 * d1.d - w2 * d2.d;
    let (p1, p2) = (f64::from(p1), f64::from(p2));
    for k in 1..60 {
        let j = 2.0 * (k as f64 - 1.0);
        let step = 1.0 / (2.0 * k as f64);
        w1 *= (p1 + j) * (p1 + j + 1.0) * step;
        w2 *= (p2 + j) * (p2 + j + 1.0) * step;
        d1.advance(inv_x2, inv_y2, drop2);
        d2.advance(inv_x2, inv_y2, drop2);
        let d = w1 * d1.d - w2 * d2.d;
        sum += d;
        if d.abs() <= 1e-18 * sum.abs() {
            break;
        }
    }
    sum
}

/// integral_0^inf [fa(u) phi(h+u) + fb(u) phi(h-u)] du over the Gaussian window,
/// panels graded towards the pole of g at u = -eps0.
fn convolve(adh: &Adhesion, h: f64, fa: impl Fn(f64) -> f64, fb: impl Fn(f64) -> f64) -> f64 {
    let a = h.abs();
    let lo = (a - WINDOW).max(0.0);
    let hi = a + WINDOW;
    let eps0 = adh.eps0;
    composite(
        gl20(),
        lo,
        hi,
        |u| (0.5 * (eps0 + u)).min(1.0),
        // past |h| = WINDOW the far side's term (phi of |h| + u >= 10) is
        // below 8e-23 of the near side's and is left out
        |u| match (a > WINDOW, h > 0.0) {
            (true, true) => fb(u) * phi(h - u),
            (true, false) => fa(u) * phi(h + u),
            _ => fa(u) * phi(h + u) + fb(u) * phi(h - u),
        },
    )
}

/// E[F(a - s)] = sum_k F^(2k)(a) / (2^k k!) for
/// F(u) = c1 eps0^2 (eps0+u)^-p1 - c2 eps0^8 (eps0+u)^-p2,
/// using F^(j)(u) = (-1)^j [c1 eps0^2 (p1)_j (eps0+u)^(-p1-j) - c2 eps0^8 (p2)_j (eps0+u)^(-p2-j)].
/// g is (p1, c1, p2, c2) = (2, 1, 8, 1/4); Lam is (1, 1, 7, 1/28). The
/// integer powers are repeated multiplications (`powi`): a libm `pow` of
/// (eps0+a)^-8 cost as much as the rest of the series, and this series is
/// the force of every step a bearing run flies above h = 40.
fn even_moment_series(adh: &Adhesion, a: f64, p1: i32, c1: f64, p2: i32, c2: f64) -> f64 {
    let ((t1, t2), terms) = MomentTerms::new(adh, a, (p1, c1), (p2, c2));
    let mut sum = t1 - t2;
    for (t1, t2) in terms {
        let d = t1 - t2;
        sum += d;
        if d.abs() < 1e-18 * sum.abs() {
            break;
        }
    }
    sum
}

/// The terms (t1_k, t2_k) of [`even_moment_series`] at `a`, k = 1 to 59,
/// each from the one before: t_k = c eps0^q (q)_2k (eps0 + a)^(-q - 2k) /
/// (2^k k!) for (q, c) = (p1, c1) and (p2, c2).
struct MomentTerms {
    inv: f64,
    p: (f64, f64),
    t: (f64, f64),
    k: u32,
}

impl MomentTerms {
    /// The term k = 0, and the terms after it.
    fn new(
        adh: &Adhesion,
        a: f64,
        (p1, c1): (i32, f64),
        (p2, c2): (i32, f64),
    ) -> ((f64, f64), MomentTerms) {
        let eps0 = adh.eps0;
        let inv = 1.0 / (eps0 + a);
        let t = (
            c1 * eps0.powi(2) * inv.powi(p1),
            c2 * eps0.powi(8) * inv.powi(p2),
        );
        let p = (f64::from(p1), f64::from(p2));
        (t, MomentTerms { inv, p, t, k: 1 })
    }
}

impl Iterator for MomentTerms {
    type Item = (f64, f64);

    #[inline]
    fn next(&mut self) -> Option<(f64, f64)> {
        if self.k >= 60 {
            return None;
        }
        let (k, inv) = (f64::from(self.k), self.inv);
        let j = 2.0 * (k - 1.0);
        // (p)_(j+2) / (p)_j = (p+j)(p+j+1); 2^k k! / 2^(k-1) (k-1)! = 2k
        let step = inv * inv / (2.0 * k);
        self.t.0 *= (self.p.0 + j) * (self.p.0 + j + 1.0) * step;
        self.t.1 *= (self.p.1 + j) * (self.p.1 + j + 1.0) * step;
        self.k += 1;
        Some(self.t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form of I_1 is the quadrature's to its stated error: a
    /// few ulp of max(I_1, phi) below h = 0, and h^2 eps relative above.
    #[test]
    fn i1_closed_is_the_quadrature() {
        for k in -400..=80 {
            let h = k as f64 * 0.1;
            let (closed, quad) = (i1_closed(h), i_n(1.0, h));
            let scale = if h <= 0.0 { quad } else { quad * (1.0 + h * h) };
            assert!(
                (closed - quad).abs() <= 1e-14 * scale,
                "h = {h}: {closed} vs {quad}"
            );
        }
    }

    /// psi_drop is psi(a) - psi(b) where that difference keeps its digits
    /// (b >= 2a: it loses at most ~2 eps), and the midpoint rule
    /// G((a + b)/2) (b - a) where b - a = 1e-6 a: its relative error
    /// G''/G (b - a)^2 / 24 ~ 6 / a^2 * 1e-12 a^2 / 24 = 2.5e-13 is inside the
    /// 1e-12 asserted, where psi(a) - psi(b) would lose eps a / (b - a) ~ 2e-10.
    #[test]
    fn psi_drop_is_the_difference() {
        let adh = Adhesion { eps0: 1.626 };
        for a in [40.0, 41.5, 60.0, 250.0, 1e3, 1e5] {
            for ratio in [2.0, 3.0, 10.0, 100.0] {
                let b = a * ratio;
                let (drop, diff) = (psi_drop(&adh, a, b), psi(&adh, a) - psi(&adh, b));
                assert!((drop / diff - 1.0).abs() < 1e-15, "a = {a}, b = {b}");
            }
            let b = a * (1.0 + 1e-6);
            let mid = big_g(&adh, 0.5 * (a + b)) * (b - a);
            let drop = psi_drop(&adh, a, b);
            assert!((drop / mid - 1.0).abs() < 1e-12, "a = {a}: {drop} vs {mid}");
        }
    }

    /// psi_falls_from says what it checks: for the built-in kernels (eps0
    /// 1.4 to 1.7) and up to eps0 = 10 Psi's series falls with h at every
    /// step of a grid from 40 out to 1e4 (each value at most the one
    /// before); for an eps0 as large as the switch itself the check fails
    /// (the repulsive term's share, (eps0 / (eps0 + a))^6, is then not small).
    #[test]
    fn psi_falls_where_its_terms_do() {
        for eps0 in [1.375, 1.471, 1.626, 4.0, 10.0] {
            let adh = Adhesion { eps0 };
            assert!(psi_falls_from(&adh, ASYMPTOTIC_H), "eps0 = {eps0}");
            let mut last = psi(&adh, ASYMPTOTIC_H);
            for k in 1..=4000 {
                let h = ASYMPTOTIC_H * (1.0 + 1e-3 * k as f64).powi(2);
                let now = psi(&adh, h);
                assert!(now <= last, "eps0 = {eps0}, h = {h}: {now} > {last}");
                last = now;
            }
        }
        assert!(!psi_falls_from(&Adhesion { eps0: 40.0 }, ASYMPTOTIC_H));
    }

    #[test]
    fn series_and_quadrature_agree_at_the_switch() {
        let adh = Adhesion { eps0: 1.626 };
        let h = ASYMPTOTIC_H;
        let q = convolve(&adh, h, |u| adh.g(u), |u| adh.g(u));
        assert!((q / big_g(&adh, h) - 1.0).abs() < 1e-13);
        let two = 2.0 * adh.gam_inf();
        let q = convolve(&adh, h, |u| two - adh.lam(u), |u| adh.lam(u));
        assert!((q / psi(&adh, h) - 1.0).abs() < 1e-13);
    }
}
