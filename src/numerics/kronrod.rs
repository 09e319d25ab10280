//! Adaptive Gauss-Kronrod quadrature (the 7-point Gauss rule inside the
//! 15-point Kronrod rule, QUADPACK's QK15).
//!
//! ```text
//! K15 = sum_i wk_i f(x_i),  G7 = sum_(odd i) wg_i f(x_i)   (the same nodes)
//! error estimate of a panel: |K15 - G7|;  the worst panel halved until the
//! estimates sum to at most the tolerance
//! ```
//! K15 is exact for polynomials of degree 22, G7 for degree 13; |K15 - G7|
//! estimates G7's error, so for a smooth integrand it bounds K15's (which is
//! returned) by a wide margin.
//!
//! References: Piessens, de Doncker-Kapenga, Ueberhuber and Kahaner,
//! *QUADPACK* (1983), routine QK15.

/// The Kronrod nodes on [0, 1] (mirrored to [-1, 0]); the odd ones (index
/// 1, 3, 5, 7) are the 7-point Gauss rule's.
const NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// The Kronrod weights of [`NODES`].
const KRONROD: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];
/// The Gauss weights of the nodes 1, 3, 5 and 7.
const GAUSS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The most panels of one integral (past them the estimate is what it is:
/// an integrand whose rounding noise exceeds the tolerance).
const MAX_PANELS: usize = 200;

/// (K15, G7) on [a, b].
fn panel(a: f64, b: f64, f: &mut impl FnMut(f64) -> f64) -> (f64, f64) {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let centre = f(mid);
    let (mut k, mut g) = (KRONROD[7] * centre, GAUSS[3] * centre);
    for (i, (x, w)) in NODES.iter().zip(KRONROD).take(7).enumerate() {
        let pair = f(mid - half * x) + f(mid + half * x);
        k += w * pair;
        if i % 2 == 1 {
            g += GAUSS[i / 2] * pair;
        }
    }
    (k * half, g * half)
}

/// What [`integral`] returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature {
    /// the sum of the panels' K15
    pub value: f64,
    /// the sum of their |K15 - G7|
    pub error: f64,
    /// the evaluations of the integrand
    pub evals: u32,
}

/// integral_a^b f to the relative tolerance `rel` (module documentation):
/// globally adaptive, the panel with the largest estimate halved until the
/// estimates sum to at most `rel` |value|, or 200 panels (`MAX_PANELS`).
pub fn integral(a: f64, b: f64, rel: f64, mut f: impl FnMut(f64) -> f64) -> Quadrature {
    let (k, g) = panel(a, b, &mut f);
    // (a, b, K15, |K15 - G7|) of each panel
    let mut panels = vec![(a, b, k, (k - g).abs())];
    let mut evals = 15;
    loop {
        let value: f64 = panels.iter().map(|p| p.2).sum();
        let error: f64 = panels.iter().map(|p| p.3).sum();
        if error <= rel * value.abs() || panels.len() >= MAX_PANELS {
            return Quadrature {
                value,
                error,
                evals,
            };
        }
        let worst = (0..panels.len())
            .max_by(|&i, &j| panels[i].3.total_cmp(&panels[j].3))
            .unwrap_or(0);
        let (lo, hi, _, _) = panels.swap_remove(worst);
        let m = 0.5 * (lo + hi);
        for (x, y) in [(lo, m), (m, hi)] {
            let (k, g) = panel(x, y, &mut f);
            panels.push((x, y, k, (k - g).abs()));
        }
        evals += 30;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_integrate_polynomials_to_their_degree() {
        for n in 0..=22 {
            let exact = if n % 2 == 0 {
                2.0 / (n as f64 + 1.0)
            } else {
                0.0
            };
            let (k, g) = panel(-1.0, 1.0, &mut |x: f64| x.powi(n));
            assert!((k - exact).abs() < 1e-15, "K15 x^{n}: {k} vs {exact}");
            if n <= 13 {
                assert!((g - exact).abs() < 1e-15, "G7 x^{n}: {g} vs {exact}");
            }
        }
    }

    #[test]
    fn the_adaptive_rule_meets_its_tolerance_on_a_peak_and_after_the_substitution() {
        // integral_0^1 dx / sqrt(x (1 - x)) = pi; with x = sin^2(t) it is
        // integral_0^(pi/2) 2 dt: the substitution takes out both square roots
        let s = integral(0.0, std::f64::consts::FRAC_PI_2, 1e-13, |t: f64| {
            let x = t.sin().powi(2);
            2.0 * t.sin() * t.cos() / (x * (1.0 - x)).sqrt()
        })
        .value;
        assert!((s - std::f64::consts::PI).abs() < 1e-13, "{s}");
        // a peak of width 1e-2 at an end needs the halvings
        let q = integral(0.0, 1.0, 1e-13, |x: f64| 1.0 / (1e-4 + x * x));
        let exact = 100.0 * (100.0f64).atan();
        assert!((q.value / exact - 1.0).abs() < 1e-13, "{q:?} vs {exact}");
        assert!(q.error <= 1e-13 * exact && q.evals > 15, "{q:?}");
    }
}
