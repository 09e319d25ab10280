//! Adaptive Gauss-Kronrod quadrature (the 10-point Gauss rule inside the
//! 21-point Kronrod rule, QUADPACK's QK21).
//!
//! ```text
//! K21 = sum_i wk_i f(x_i),  G10 = sum_(odd i) wg_i f(x_i)   (the same nodes)
//! error estimate of a panel: |K21 - G10|;  the worst panel halved until the
//! estimates sum to at most the tolerance
//! ```
//! K21 is exact for polynomials of degree 31, G10 for degree 19; |K21 - G10|
//! estimates G10's error, so for a smooth integrand it bounds K21's (which is
//! returned) by a wide margin.
//!
//! References: Piessens, de Doncker-Kapenga, Ueberhuber and Kahaner,
//! *QUADPACK* (1983), routine QK21.

/// The Kronrod nodes on [0, 1] (mirrored to [-1, 0]); the odd ones (index
/// 1, 3, 5, 7, 9) are the 10-point Gauss rule's (QUADPACK's QK21).
const NODES: [f64; 11] = [
    0.995_657_163_025_808_1,
    0.973_906_528_517_171_7,
    0.930_157_491_355_708_2,
    0.865_063_366_688_984_5,
    0.780_817_726_586_416_9,
    0.679_409_568_299_024_4,
    0.562_757_134_668_604_7,
    0.433_395_394_129_247_2,
    0.294_392_862_701_460_2,
    0.148_874_338_981_631_2,
    0.0,
];
/// The Kronrod weights of [`NODES`].
const KRONROD: [f64; 11] = [
    0.011_694_638_867_371_874,
    0.032_558_162_307_964_73,
    0.054_755_896_574_352,
    0.075_039_674_810_919_95,
    0.093_125_454_583_697_6,
    0.109_387_158_802_297_64,
    0.123_491_976_262_065_85,
    0.134_709_217_311_473_33,
    0.142_775_938_577_060_08,
    0.147_739_104_901_338_5,
    0.149_445_554_002_916_9,
];
/// The Gauss weights of the nodes 1, 3, 5, 7 and 9.
const GAUSS: [f64; 5] = [
    0.066_671_344_308_688_14,
    0.149_451_349_150_580_6,
    0.219_086_362_515_982_04,
    0.269_266_719_309_996_35,
    0.295_524_224_714_752_87,
];

/// The most panels of one integral (past them the estimate is what it is:
/// an integrand whose rounding noise exceeds the tolerance).
const MAX_PANELS: usize = 200;

/// The evaluations of one panel.
const PANEL: u32 = 21;

/// (K21, G10) on [a, b] (the centre is a Kronrod node only).
fn panel(a: f64, b: f64, f: &mut impl FnMut(f64) -> f64) -> (f64, f64) {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut k, mut g) = (KRONROD[10] * f(mid), 0.0);
    for (i, (x, w)) in NODES.iter().zip(KRONROD).take(10).enumerate() {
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
    /// the sum of the panels' K21
    pub value: f64,
    /// the sum of their |K21 - G10|
    pub error: f64,
    /// the evaluations of the integrand
    pub evals: u32,
}

/// integral_a^b f to the relative tolerance `rel` (module documentation):
/// globally adaptive, the panel with the largest estimate halved until the
/// estimates sum to at most `rel` |value|, or 200 panels (`MAX_PANELS`).
pub fn integral(a: f64, b: f64, rel: f64, mut f: impl FnMut(f64) -> f64) -> Quadrature {
    let (k, g) = panel(a, b, &mut f);
    // (a, b, K21, |K21 - G10|) of each panel
    let mut panels = vec![(a, b, k, (k - g).abs())];
    let mut evals = PANEL;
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
        evals += 2 * PANEL;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_integrate_polynomials_to_their_degree() {
        for n in 0..=31 {
            let exact = if n % 2 == 0 {
                2.0 / (n as f64 + 1.0)
            } else {
                0.0
            };
            let (k, g) = panel(-1.0, 1.0, &mut |x: f64| x.powi(n));
            assert!((k - exact).abs() < 1e-15, "K21 x^{n}: {k} vs {exact}");
            if n <= 19 {
                assert!((g - exact).abs() < 1e-15, "G10 x^{n}: {g} vs {exact}");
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
        assert!(q.error <= 1e-13 * exact && q.evals > PANEL, "{q:?}");
    }
}
