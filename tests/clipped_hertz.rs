//! The clipped Hertz integral J(h, c) of viscoelastic summits and its parts
//! (`model::gw::clipped`) against an independent direct quadrature of the
//! definition, written here:
//!
//! ```text
//! J(h, c) = integral_{h+c}^inf [(s-h)^1.5 - c (s-h)^0.5] phi(s) ds = integral_{h+c}^inf sqrt(s-h) (s-h-c) phi(s) ds
//! K(h, c) = integral_{h+c}^inf sqrt(s-h) phi(s) ds = -dJ/dc
//! ```
//! and I_0.5 (its table) against `i_n` and the mpmath references.

use gwimpact::model::gw::clipped::{
    OUT_OF_CONTACT, clipped, i_half, i_three_halves, remainder, separation,
};
use gwimpact::model::gw::i_n;

/// The accuracy promised for J, relative to I_1.5 + c I_0.5 (the size of the
/// terms it is the difference of).
const J_REL: f64 = 1e-13;
/// Below this, values count as vanishing (subnormals hold no relative accuracy).
const TINY: f64 = 1e-300;

const HS: [f64; 18] = [
    -1100.0, -500.0, -60.0, -40.1, -39.9, -20.0, -10.0, -5.0, -2.0, -1.0, -0.3, 0.0, 0.7, 2.0, 5.0,
    8.0, 12.0, 30.0,
];
const CS: [f64; 15] = [
    0.0, 1e-12, 1e-8, 1e-4, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0, 1000.0, 1e5,
];

/// The n-point Gauss-Legendre rule on [-1, 1]: Newton on the Legendre
/// recurrence from Tricomi's guesses (here, not the crate's).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-17 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// integral_a^b f on `n` equal panels of a 12-point rule, the first panel cut
/// further into 40 halving panels towards a (for integrands whose structure,
/// here sqrt(c + w^2) with c tiny, sits at the left end).
fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let rule = gauss_legendre(12);
    let panel = |l: f64, r: f64| {
        let (mid, half) = (0.5 * (l + r), 0.5 * (r - l));
        half * rule.iter().map(|(x, w)| w * f(mid + half * x)).sum::<f64>()
    };
    let w = (b - a) / n as f64;
    let mut sum: f64 = (1..n)
        .map(|k| panel(a + k as f64 * w, a + (k + 1) as f64 * w))
        .sum();
    let mut right = w;
    for _ in 0..40 {
        sum += panel(a + 0.5 * right, a + right);
        right *= 0.5;
    }
    sum + panel(a, a + right)
}

/// exp(-x^2 / 2) accurate to a few ulps for x up to 40: x = a + d with
/// a = x rounded to 1/1024 (so a^2 is exact) and x^2 = a^2 + d (2a + d).
fn gaussian(x: f64) -> f64 {
    let a = (x * 1024.0).round() / 1024.0;
    let d = x - a;
    (-0.5 * a * a).exp() * (-0.5 * d * (2.0 * a + d)).exp()
}

/// integral_{h+c}^inf sqrt(s-h) (s-h-c)^m phi(s) ds by the definition: m = 1
/// is J, m = 0 is K. Near s0 = h + c, s = s0 + w^2 (smooth in w); the
/// Gaussian is written about its peak on [s0, inf) and the window kept where
/// it exceeds e^-60 of the peak.
/// - h >= 0: v = s - h = c + w^2 and phi(s) = phi(h) exp(-v (h + v/2)), with
///   phi(h) split out exactly, never forming h + c (its rounding alone, 1e-16 h,
///   moves J at h = 30 by 0.7 of the tolerance);
/// - h < 0: s itself, the Gaussian's variable, from max(s0, -sqrt 120) to sqrt 120.
fn direct(h: f64, c: f64, m: i32) -> f64 {
    let inv_sqrt_2pi = 1.0 / (2.0 * std::f64::consts::PI).sqrt();
    let lim = 120.0_f64;
    if h >= 0.0 {
        // exp(-v(h + v/2)) = exp(-c(h + c/2)) exp(-w^2 (h + c + w^2/2)); the first
        // factor's rounding, 1e-16 x, x = c(h + c/2), scales J <= e^-x times the
        // scale: below 4e-17 of it
        let start = (-c * (h + 0.5 * c)).exp();
        let w_end = (lim / (h + c)).min(lim.sqrt()).sqrt();
        let f = |w: f64| {
            let w2 = w * w;
            2.0 * w * (c + w2).sqrt() * w2.powi(m) * (-w2 * (h + c + 0.5 * w2)).exp()
        };
        return inv_sqrt_2pi * gaussian(h) * start * integrate(f, 0.0, w_end, 400);
    }
    let s0 = h + c;
    let s_end = lim.sqrt();
    if s0 >= s_end {
        return 0.0;
    }
    if s0 > -s_end {
        let f = |w: f64| {
            let w2 = w * w;
            let s = s0 + w2;
            2.0 * w * (c + w2).sqrt() * w2.powi(m) * inv_sqrt_2pi * (-0.5 * s * s).exp()
        };
        return integrate(f, 0.0, (s_end - s0).sqrt(), 400);
    }
    let f = |s: f64| {
        let v = s - h;
        v.sqrt() * (v - c).powi(m) * inv_sqrt_2pi * (-0.5 * s * s).exp()
    };
    integrate(f, -s_end, s_end, 400)
}

/// The scale J is accurate relative to.
fn scale(h: f64, c: f64) -> f64 {
    i_n(1.5, h) + c * i_n(0.5, h)
}

#[test]
fn j_matches_the_direct_quadrature_of_its_definition() {
    // What limits it: I_1.5 from i_n and the I_0.5 table, each within 5.3e-14 of
    // their values (at h in [30, 37.5], where i_n's phi carries the rounding of
    // (h + u)^2 / 2 and the table's nodes inherit it; ~1e-15 elsewhere), R within
    // 4e-15 of the scale, the direct quadrature's rounding ~1e-16 of it.
    // Measured 9.7e-15 (h = 30, c = 100); held to the promise, J_REL.
    let mut worst = (0.0_f64, 0.0, 0.0);
    for h in HS {
        for c in CS {
            let (got, want) = (clipped(h, c), direct(h, c, 1));
            let err = (got - want).abs();
            let tol = J_REL * scale(h, c) + TINY;
            assert!(
                err <= tol,
                "h = {h}, c = {c}: J {got:e} vs direct {want:e}, error {err:e} > {tol:e}"
            );
            let ratio = err / scale(h, c).max(TINY);
            if ratio > worst.0 {
                worst = (ratio, h, c);
            }
        }
    }
    eprintln!(
        "J: worst |J - J_direct| / (I_1.5 + c I_0.5) = {:e} at h = {}, c = {}",
        worst.0, worst.1, worst.2
    );
}

/// The separating force's rate part J - I_1.5, by whichever form
/// `separation` picks (R over [0, c], or J over [c, inf) with the I_1.5
/// table), against the direct J minus i_n's I_1.5 on the grid and on the
/// (h, c) a fast outward stroke visits (h in [-30, 0), c in [1, 30]): the
/// same promise as J's, J_REL of I_1.5 + c I_0.5; out of contact (h >= 8.5,
/// where R is left out) within c I_0.5 < 3e-18 c.
#[test]
fn the_separation_rate_part_matches_the_direct_quadrature() {
    let (mut worst, mut worst_out) = (0.0_f64, 0.0_f64);
    let fast: Vec<(f64, f64)> = (0..60)
        .flat_map(|i| {
            let h = -30.0 + 0.5 * i as f64 + 0.137;
            [1.0, 1.7, 3.0, 6.0, 10.0, 15.0, 22.0, 30.0].map(|c| (h, c))
        })
        .filter(|(h, _)| *h < 0.0)
        .collect();
    let grid = HS.iter().flat_map(|&h| CS.map(|c| (h, c)));
    for (h, c) in grid.chain(fast) {
        let got = separation(h, c);
        let want = direct(h, c, 1) - i_n(1.5, h);
        let err = (got - want).abs();
        // out of contact R is left out: the error is at most R <= c I_0.5
        let left_out = if h >= OUT_OF_CONTACT {
            c * i_n(0.5, h)
        } else {
            0.0
        };
        let tol = left_out + J_REL * scale(h, c) + TINY;
        assert!(
            err <= tol,
            "h = {h}, c = {c}: {got:e} vs {want:e}, error {err:e} > {tol:e}"
        );
        if h < OUT_OF_CONTACT {
            worst = worst.max(err / scale(h, c).max(TINY));
        } else {
            worst_out = worst_out.max(err);
        }
    }
    eprintln!(
        "separation: worst error / (I_1.5 + c I_0.5) = {worst:e} in contact; out of it, worst error {worst_out:e}"
    );
}

/// A clip far past the Gaussian window leaves no summit pushing: the rate
/// part is -I_1.5 exactly, never a difference of two terms of size c I_0.5
/// (which at h = 0, c = 1e16 had come out repulsive, +10).
#[test]
fn a_huge_clip_gives_minus_i_15_at_every_h() {
    for h in [-50.0, -5.0, -1e-9, 0.0, 0.5, 3.0, 8.0, 9.0] {
        for c in [1e3, 1e8, 1e12, 1e16, 1e300] {
            let got = separation(h, c);
            assert_eq!(got, -i_three_halves(h), "h = {h}, c = {c}");
        }
    }
}

/// I_1.5's table (for the J form) against i_n between the nodes: within 1e-13
/// relative where it is not subnormal (the same limit as I_0.5's, below).
#[test]
fn i_three_halves_matches_i_n_between_the_nodes() {
    for k in 0..8000 {
        let h = -1200.0 + 1240.0 * (k as f64 + 0.371) / 8000.0;
        let want = i_n(1.5, h);
        if want > TINY {
            let got = i_three_halves(h);
            assert!(
                (got / want - 1.0).abs() <= 1e-13,
                "h = {h}: {got:e} vs {want:e}"
            );
        }
    }
}

#[test]
fn j_without_a_clip_is_i_15_bit_for_bit() {
    for h in HS.into_iter().chain([-1e4, 39.0, 45.0]) {
        assert_eq!(clipped(h, 0.0).to_bits(), i_n(1.5, h).to_bits(), "h = {h}");
        assert_eq!(remainder(h, 0.0), 0.0);
    }
}

#[test]
fn i_half_matches_i_n_between_the_nodes() {
    // Off the nodes and piece boundaries, over the near and far tables and the
    // series beyond. What limits it: i_n itself, at the nodes (which the
    // interpolant carries, times at most its Lebesgue constant, ~2.6 at degree
    // 13) and at h: within ~1e-15 of mpmath but for h in [30, 37.5], where its phi
    // carries the rounding of (h + u)^2 / 2, up to 5.3e-14 (the table is within
    // 3.3e-14 of mpmath there). Measured 6.1e-14 (h = 35.003); held to 1e-13.
    // Past h ~ 37.5 I_0.5 is subnormal and only TINY holds.
    let mut worst = (0.0_f64, 0.0);
    let hs = (0..12_400).map(|k| -1200.0 + 0.1 * k as f64 + 3.217e-3);
    for h in hs.chain((0..4000).map(|k| -4.0 + 0.002 * k as f64 + 1.1e-5)) {
        let (got, want) = (i_half(h), i_n(0.5, h));
        let err = (got - want).abs();
        assert!(err <= 1e-13 * want + TINY, "h = {h}: {got:e} vs {want:e}");
        if want > TINY && err / want > worst.0 {
            worst = (err / want, h);
        }
    }
    assert_eq!(i_half(40.0), 0.0);
    eprintln!(
        "I_0.5: worst |table - i_n| / i_n = {:e} at h = {}",
        worst.0, worst.1
    );
}

#[test]
fn i_half_matches_the_mpmath_references() {
    // tests/data/gw_reference.csv: I_0.5 to 40 digits at 60 points of [-50, 50];
    // gw_integrals.rs holds i_n to 2e-13 of them, the table is held to the same.
    // Measured 5.0e-14 at h = 35, a piece's end, where the interpolant carries
    // the error of its nodes' i_n values (see above).
    let (mut n, mut worst) = (0, 0.0_f64);
    for line in include_str!("data/gw_reference.csv").lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[0] != "I" || f[1] != "0.5" {
            continue;
        }
        let (h, want): (f64, f64) = (f[2].parse().unwrap(), f[3].parse().unwrap());
        let got = i_half(h);
        if want < TINY {
            assert!(got < TINY, "h = {h}: {got:e}, the reference vanishes");
            continue;
        }
        let rel = (got / want - 1.0).abs();
        assert!(rel <= 2e-13, "h = {h}: {got:e} vs {want:e}");
        worst = worst.max(rel);
        n += 1;
    }
    assert!(n >= 30, "only {n} references");
    eprintln!("I_0.5: worst relative error against mpmath {worst:e} over {n} references");
}

#[test]
fn j_is_non_negative_and_decreasing_in_the_clip() {
    // dJ/dc = -K < 0. Between neighbours the computed J may rise by no more than
    // its accuracy; R >= 0 by construction (every node's weight is), and J before
    // its clip at 0 is below 0 by no more than its accuracy.
    let mut worst_rise = 0.0_f64;
    for h in HS {
        let mut last = f64::INFINITY;
        for k in 0..=340 {
            let c = 10f64.powf(-12.0 + k as f64 / 20.0);
            let (j, r) = (clipped(h, c), remainder(h, c));
            let tol = J_REL * scale(h, c);
            assert!(r >= 0.0 && j >= 0.0, "h = {h}, c = {c}");
            let raw = i_n(1.5, h) - c * i_half(h) + r;
            assert!(raw >= -tol, "h = {h}, c = {c}: {raw:e}");
            assert!(j <= last + tol, "h = {h}, c = {c}: {j:e} after {last:e}");
            worst_rise = worst_rise.max((j - last) / scale(h, c).max(TINY));
            last = j;
        }
    }
    eprintln!("J: worst rise with c, relative to I_1.5 + c I_0.5: {worst_rise:e}");
}

#[test]
fn the_clip_derivative_is_minus_k() {
    // dJ/dc = -K by a 4th-order central difference, step d = 1e-3 min(c, 1):
    // truncation d^4 |J^(5)| / 30 (J^(5) ~ c^-2.5 phi for small c) below 1e-13
    // of the scale; rounding: I_1.5 cancels, c I_0.5 is linear in c, so only
    // R's and the product's rounding, ~1e-16 of c I_0.5 / d ~ 1e-13. What
    // limits it is J's own error where the rule changes (c = 0.1 / (1 + p),
    // c = 1.5, both straddled below): a jump of e S (S = I_1.5 + c I_0.5)
    // moves the difference by up to 1.5 e S / d, <= 1.5e-10 S for e = 1e-14,
    // d >= 1e-4 (measured 1.5e-11 at h = 0, c = 0.1): held to 2e-10.
    let mut worst = 0.0_f64;
    for h in [-30.0, -5.0, -1.0, 0.0, 0.7, 3.0] {
        for c in [0.05_f64, 0.1, 0.3, 1.0, 1.5, 4.0, 12.0, 25.0] {
            let d = 1e-3 * c.min(1.0);
            let j = |x: f64| clipped(h, x);
            let fd =
                (j(c - 2.0 * d) - 8.0 * j(c - d) + 8.0 * j(c + d) - j(c + 2.0 * d)) / (12.0 * d);
            let k = direct(h, c, 0);
            let err = (fd + k).abs() / scale(h, c);
            assert!(
                err <= 2e-10,
                "h = {h}, c = {c}: dJ/dc {fd:e} vs -K {:e}",
                -k
            );
            worst = worst.max(err);
        }
    }
    eprintln!("dJ/dc + K: worst relative to I_1.5 + c I_0.5: {worst:e}");
}
