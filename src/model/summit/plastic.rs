//! Elastic-plastic asperities (docs/MODEL.md section 11): the force of one
//! asperity against its interference, with the history of the deepest
//! interference reached, for the Kogut-Etsion law (2002, its fits rescaled to
//! be continuous) and Thornton's elastic-perfectly plastic sphere (1997).
//!
//! Dimensionless: interference d = delta / sigma, force in units of
//! K sqrt(R) sigma^1.5 (so Hertz is d^1.5), squared contact radius in units of
//! R sigma (a^2 = A / (pi R sigma)). With E* = 3K/4:
//! ```text
//! Kogut-Etsion  d_c = (pi k H / (2 E*))^2 R / sigma,  H = 2.8 Y,  k = 0.454 + 0.41 nu,  w = d / d_c
//!               P_c = d_c^1.5, a_c^2 = d_c (P/P_c, A/A_c below)
//!     w <= 1          P/P_c = w^1.5                A/A_c = w
//!     1 < w <= 6      P/P_c = w^1.425              A/A_c = w^1.136
//!     6 < w <= 110    P/P_c = c6 w^1.263           A/A_c = a6 w^1.146       c6 = 6^0.162, a6 = 6^-0.010
//!     w > 110         P = P(110) w / 110           A = A(110) w / 110       (fully plastic)
//! Thornton      d_y = (pi p_y / (2 E*))^2 R / sigma,  p_y = 1.6 Y
//!     d <= d_y        P = d^1.5
//!     d > d_y         P = d_y^1.5 + 1.5 sqrt(d_y) (d - d_y)      (F_y + pi p_y R (delta - delta_y))
//!                     a^2 = (2 P + d_y^1.5) / (3 sqrt(d_y))       (a*^2 = (2 F* + F_y) / (2 pi p_y))
//! unloading from d_m (load P_m, contact radius a_m), both laws:
//!     d_r = d_m - P_m / a_m  (0 while d_m is elastic)            residual interference
//!     P(d) = P_m ((d - d_r) / (d_m - d_r))^1.5   for d_r < d < d_m,  0 for d <= d_r
//! ```
//! The residual is Hertz about the flattened tip: KE's d_m - 3 P_m / (4 E* a_m)
//! and Thornton's delta* - (3 F* / (4 E* sqrt(R_p)))^(2/3) with R_p = 4 E* a*^3 /
//! (3 F*) both reduce to d_m - P_m / a_m in these units. Both laws are
//! continuous in force, area and residual; the residual rises from 0 at the
//! onset (KE: d_r / d_c = w - w^0.857 on its first branch). Kogut and Etsion's
//! published prefactors (1.03, 0.93; 1.40, 0.94; past w = 110 P = H A) jump at
//! w = 1, 6 and 110, and the jump at w = 1 makes a summit return more work
//! than it stored: they are not offered (docs/MODEL.md section 11 keeps the
//! arithmetic).
//!
//! References: Kogut & Etsion, J. Appl. Mech. 69 (2002) 657; Thornton, J.
//! Appl. Mech. 64 (1997) 383.

use crate::model::surface::Surface;

/// Which law an asperity (or the single sphere) follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Asperity {
    /// Hertz, the paper's model
    #[default]
    Elastic,
    /// Kogut and Etsion (2002) loading, Hertzian unloading about a residual
    KogutEtsion,
    /// Thornton (1997), elastic-perfectly plastic (the single sphere only)
    Thornton,
}

impl Asperity {
    /// The names `--asperity` takes.
    pub const NAMES: &'static str = "elastic, kogut-etsion, thornton";

    /// The law called `name`.
    pub fn parse(name: &str) -> Option<Asperity> {
        match name {
            "elastic" => Some(Asperity::Elastic),
            "kogut-etsion" => Some(Asperity::KogutEtsion),
            "thornton" => Some(Asperity::Thornton),
            _ => None,
        }
    }
}

impl std::fmt::Display for Asperity {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Asperity::Elastic => "elastic",
            Asperity::KogutEtsion => "kogut-etsion",
            Asperity::Thornton => "thornton",
        })
    }
}

/// A yielding asperity law in dimensionless form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plastic {
    /// which law (never `Elastic`)
    pub law: Asperity,
    /// interference at the onset of yield, d_c (KE) or d_y (Thornton) \[sigma\]
    pub d_y: f64,
}

/// Kogut and Etsion's fits rescaled to meet (module documentation): c6, a6,
/// and P/P_c, A/A_c at w = 110, where the fully plastic regime starts.
struct Fits {
    c6: f64,
    a6: f64,
    p110: f64,
    a110: f64,
    /// the virgin work past the onset up to w = 6 and 110, in units of P_c d_c
    w6: f64,
    w110: f64,
}

/// The fits' constants (universal: they do not depend on the surface).
fn fits() -> &'static Fits {
    static FITS: std::sync::OnceLock<Fits> = std::sync::OnceLock::new();
    FITS.get_or_init(|| {
        let (c6, a6) = (6f64.powf(0.162), 6f64.powf(-0.010));
        let w6 = (6f64.powf(2.425) - 1.0) / 2.425;
        Fits {
            c6,
            a6,
            p110: c6 * 110f64.powf(1.263),
            a110: a6 * 110f64.powf(1.146),
            w6,
            w110: w6 + c6 * (110f64.powf(2.263) - 6f64.powf(2.263)) / 2.263,
        }
    })
}

impl Plastic {
    /// The law of `surface`'s asperities; `None` for the elastic law.
    pub fn new(law: Asperity, surface: &Surface) -> Option<Plastic> {
        let e_star = 0.75 * surface.k;
        let k = 0.454 + 0.41 * surface.nu;
        let pressure = match law {
            Asperity::Elastic => return None,
            Asperity::KogutEtsion => k * 2.8 * surface.y,
            Asperity::Thornton => 1.6 * surface.y,
        };
        let delta = (std::f64::consts::PI * pressure / (2.0 * e_star)).powi(2) * surface.r;
        Some(Plastic {
            law,
            d_y: delta / surface.sigma,
        })
    }

    /// The force and squared contact radius on the virgin loading curve at
    /// interference `d` > 0.
    pub fn virgin(&self, d: f64) -> (f64, f64) {
        let dy = self.d_y;
        if d <= dy {
            return (pow15(d), d);
        }
        let p_y = pow15(dy);
        match self.law {
            Asperity::Thornton => {
                let p = p_y + 1.5 * dy.sqrt() * (d - dy);
                (p, (2.0 * p + p_y) / (3.0 * dy.sqrt()))
            }
            _ => {
                let w = d / dy;
                let f = fits();
                if w <= 6.0 {
                    (p_y * w.powf(1.425), dy * w.powf(1.136))
                } else if w <= 110.0 {
                    (p_y * f.c6 * w.powf(1.263), dy * f.a6 * w.powf(1.146))
                } else {
                    (p_y * f.p110 * (w / 110.0), dy * f.a110 * (w / 110.0))
                }
            }
        }
    }

    /// The work stored on the virgin loading curve up to interference `d`,
    /// integral_0^d P (0 for d <= 0), in closed form piece by piece:
    /// ```text
    /// d <= d_y          d^2.5 / 2.5
    /// Thornton          W_y + P_y (d - d_y) + 0.75 sqrt(d_y) (d - d_y)^2
    /// KE (P_c d_c = d_c^2.5)   W_y + P_c d_c (w^2.425 - 1) / 2.425                          w <= 6
    ///                   ... + P_c d_c c6 (w^2.263 - 6^2.263) / 2.263                    w <= 110
    ///                   ... + P_c d_c P(110)/P_c (w^2 - 110^2) / 220                     w > 110
    /// ```
    pub fn virgin_work(&self, d: f64) -> f64 {
        let dy = self.d_y;
        if d <= dy {
            return d.max(0.0).powf(2.5) / 2.5;
        }
        let (p_y, w_y) = (pow15(dy), dy.powf(2.5) / 2.5);
        match self.law {
            Asperity::Thornton => {
                let x = d - dy;
                w_y + p_y * x + 0.75 * dy.sqrt() * x * x
            }
            _ => {
                let (w, f, unit) = (d / dy, fits(), p_y * dy);
                let past = if w <= 6.0 {
                    (w.powf(2.425) - 1.0) / 2.425
                } else if w <= 110.0 {
                    f.w6 + f.c6 * (w.powf(2.263) - 6f64.powf(2.263)) / 2.263
                } else {
                    f.w110 + f.p110 * (w * w - 110.0 * 110.0) / 220.0
                };
                w_y + unit * past
            }
        }
    }

    /// integral_0^d P(x; d_m) dx along a stroke after the deepest
    /// interference `d_m` (d <= d_m): Hertz about the residual,
    /// P_m (d - d_r)^2.5 / (2.5 (d_m - d_r)^1.5), which is Hertz itself while
    /// d_m is elastic.
    pub fn stroke_work(&self, d: f64, d_m: f64) -> f64 {
        if d_m <= self.d_y {
            return d.max(0.0).powf(2.5) / 2.5;
        }
        let r = self.residual(d_m);
        if d <= r {
            return 0.0;
        }
        self.virgin(d_m).0 * (d - r).powf(2.5) / (2.5 * pow15(d_m - r))
    }

    /// Where the law is not smooth (its slope jumps), as multiples w = d / d_y
    /// of the onset: the onset itself, and for KE the fits' ends 6 and 110.
    pub fn kinks(&self) -> Vec<f64> {
        match self.law {
            Asperity::KogutEtsion => vec![1.0, 6.0, 110.0],
            _ => vec![1.0],
        }
    }

    /// Work stored on the virgin curve up to `d_m`, integral_0^d_m P dd (Hertz
    /// in closed form up to the onset, 0.4 d^2.5; past it Gauss-Legendre, 64
    /// points on each stretch between the kinks, where P is a smooth power of
    /// d: exact to rounding), and returned on unloading from it,
    /// P_m (d_m - d_r) / 2.5 (Hertz about the residual, exactly).
    ///
    /// By quadrature of the force, independent of the closed-form works
    /// ([`Self::virgin_work`], [`Self::stroke_work`]): the reference of the
    /// consistency every law must meet (returned <= stored), in the unit
    /// tests and in `gwimpact validate`.
    pub fn stored_and_returned(&self, d_m: f64) -> (f64, f64) {
        let p = self;
        let rule = crate::numerics::quadrature::GaussLegendre::new(64);
        let mut cuts: Vec<f64> = p
            .kinks()
            .iter()
            .map(|w| w * p.d_y)
            .filter(|&d| d < d_m)
            .collect();
        cuts.push(d_m);
        let elastic = 0.4 * d_m.min(p.d_y).powf(2.5);
        let plastic: f64 = cuts
            .windows(2)
            .map(|c| rule.panel(c[0], c[1], &mut |d| p.virgin(d).0))
            .sum();
        let (p_m, r) = (p.virgin(d_m).0, p.residual(d_m));
        (elastic + plastic, p_m * (d_m - r) / 2.5)
    }

    /// The residual interference d_r after loading to `d_m` (0 while elastic;
    /// it rises continuously from 0 at the onset).
    pub fn residual(&self, d_m: f64) -> f64 {
        if d_m <= self.d_y {
            return 0.0;
        }
        let (p, a2) = self.virgin(d_m);
        // (>= 0 for both laws; the max only guards the rounding just past the onset)
        (d_m - p / a2.sqrt()).max(0.0)
    }

    /// The force at interference `d` after a deepest interference `d_m`
    /// (`d_m` >= `d`; `d_m` = `d` is the virgin curve), with the residual.
    pub fn force(&self, d: f64, d_m: f64) -> (f64, f64) {
        let d_m = d_m.max(d);
        if d_m <= self.d_y {
            return (pow15(d.max(0.0)), 0.0);
        }
        if d >= d_m {
            return (self.virgin(d).0, self.residual(d));
        }
        let r = self.residual(d_m);
        if d <= r {
            return (0.0, r);
        }
        (self.virgin(d_m).0 * pow15((d - r) / (d_m - r)), r)
    }
}

/// x^1.5 for x >= 0, as x sqrt(x) (a third of the cost of `powf`).
#[inline]
pub fn pow15(x: f64) -> f64 {
    x * x.sqrt()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The smooth HDI of Table 1.
    pub(crate) fn smooth() -> Surface {
        Surface {
            name: "smooth".into(),
            eta: 17.955e12,
            r: 7.561e-6,
            sigma: 0.246e-9,
            gamma: 0.09,
            k: 148.79e9,
            y: 2.5e9,
            eps: 4e-10,
            t: 8e-10,
            nu: 0.3,
        }
    }

    fn laws() -> [Plastic; 2] {
        let s = &smooth();
        [
            Plastic::new(Asperity::KogutEtsion, s).unwrap(),
            Plastic::new(Asperity::Thornton, s).unwrap(),
        ]
    }

    /// Both laws are continuous in force, area and residual everywhere: at
    /// the onset and, for KE, where its fits meet (w = 6, 110); the residual
    /// starts at 0.
    #[test]
    fn the_laws_are_continuous_with_zero_residual_at_the_onset() {
        for p in laws() {
            for w in [1.0, 6.0, 110.0] {
                let (below, above) = (p.d_y * w * (1.0 - 1e-12), p.d_y * w * (1.0 + 1e-12));
                let ((f0, a0), (f1, a1)) = (p.virgin(below), p.virgin(above));
                let (r0, r1) = (p.residual(below), p.residual(above));
                assert!((f1 / f0 - 1.0).abs() < 1e-10, "{p:?} w {w}: {f0} {f1}");
                assert!((a1 / a0 - 1.0).abs() < 1e-10, "{p:?} w {w}: {a0} {a1}");
                assert!(
                    (r1 - r0).abs() < 1e-10 * p.d_y * w,
                    "{p:?} w {w}: {r0} {r1}"
                );
            }
            assert_eq!(p.residual(p.d_y * (1.0 - 1e-12)), 0.0);
            assert!(p.residual(p.d_y * (1.0 + 1e-12)) < 1e-10 * p.d_y);
        }
    }

    /// The consistency every law must meet (docs/MODEL.md section 11): for
    /// every deepest interference from the onset to 1000 onsets, a summit
    /// returns at most the work it stored, and the dissipated fraction goes to
    /// 0 continuously as w_m -> 1+ (MODEL.md: 2.2e-5 for KE at w_m = 1.0001).
    /// Hertz (the elastic law) stores and returns the same.
    #[test]
    fn no_law_returns_more_work_than_it_stored() {
        for p in laws() {
            let fraction = |w: f64| {
                let (stored, returned) = p.stored_and_returned(w * p.d_y);
                (stored - returned) / stored
            };
            let ws = (0..=600).map(|k| 1.0 + 999.0 * (k as f64 / 600.0).powi(3));
            for w in ws {
                assert!(
                    fraction(w) >= -1e-12,
                    "{:?} w_m {w}: {}",
                    p.law,
                    fraction(w)
                );
            }
            let near: Vec<f64> = [1e-2, 1e-3, 1e-4, 1e-5]
                .iter()
                .map(|x| fraction(1.0 + x))
                .collect();
            assert!(
                near.windows(2).all(|f| f[1] < f[0] && f[1] >= 0.0),
                "{:?}: {near:?}",
                p.law
            );
            assert!(near[3] < 1e-5, "{:?}: {near:?}", p.law);
        }
        let ke = laws()[0];
        let f = {
            let (stored, returned) = ke.stored_and_returned(1.0001 * ke.d_y);
            (stored - returned) / stored
        };
        assert!((f / 2.2e-5 - 1.0).abs() < 0.05, "KE at w_m = 1.0001: {f:e}");
        let hertz = |d: f64| (0.4 * d.powf(2.5), d.powf(1.5) * d / 2.5);
        let (stored, returned) = hertz(3.7);
        assert!((stored - returned).abs() <= 1e-15 * stored);
    }

    /// The closed-form works against Gauss-Legendre quadrature of the force
    /// (64 points between kinks, in x = lo + t^2 from where the force starts
    /// as a power 1.5, so every integrand is a smooth power: exact to
    /// rounding), on the virgin curve and on strokes, to 1e-13 relative.
    #[test]
    fn the_closed_form_works_are_the_integrals_of_the_force() {
        let rule = crate::numerics::quadrature::GaussLegendre::new(64);
        let integral = |f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, cuts: &[f64]| {
            let mut c: Vec<f64> = cuts.iter().copied().filter(|&x| x > lo && x < hi).collect();
            c.insert(0, lo);
            c.push(hi);
            let (t0, t1) = (0.0, (c[1] - lo).sqrt());
            let first = rule.panel(t0, t1, &mut |t| 2.0 * t * f(lo + t * t));
            first
                + c[1..]
                    .windows(2)
                    .map(|w| rule.panel(w[0], w[1], &mut |x| f(x)))
                    .sum::<f64>()
        };
        for p in laws() {
            let kinks: Vec<f64> = p.kinks().iter().map(|w| w * p.d_y).collect();
            for w in [0.3, 1.0, 1.7, 6.0, 40.0, 110.0, 500.0] {
                let d = w * p.d_y;
                let want = integral(&|x| p.virgin(x).0, 0.0, d, &kinks);
                let got = p.virgin_work(d);
                assert!(
                    (got / want - 1.0).abs() < 1e-13,
                    "{:?} w {w}: {got} {want}",
                    p.law
                );
                for frac in [0.2, 0.9, 1.0] {
                    let x = frac * d;
                    let r = p.residual(d);
                    let want = if x > r {
                        integral(&|y| p.force(y, d).0, r, x, &[])
                    } else {
                        0.0
                    };
                    let got = p.stroke_work(x, d);
                    assert!(
                        (got - want).abs() <= 1e-13 * p.virgin_work(d),
                        "{:?} w {w} at {frac}: {got} {want}",
                        p.law
                    );
                }
            }
        }
    }

    #[test]
    fn unloading_starts_at_the_peak_and_ends_at_the_residual() {
        for p in laws() {
            for w in [0.5, 2.0, 10.0, 200.0] {
                let d_m = w * p.d_y;
                let r = p.residual(d_m);
                assert!((0.0..d_m).contains(&r), "{p:?} w {w}: r {r}");
                let peak = p.virgin(d_m).0;
                assert_eq!(p.force(d_m, d_m).0, peak);
                let just_below = p.force(d_m * (1.0 - 1e-13), d_m).0;
                assert!((just_below / peak - 1.0).abs() < 1e-11, "{p:?} w {w}");
                assert_eq!(p.force(r, d_m).0, 0.0);
                // unloading is stiffer than loading: below the virgin curve
                let mid = 0.5 * (r + d_m);
                assert!(p.force(mid, d_m).0 <= p.virgin(mid).0 * (1.0 + 1e-12));
            }
        }
    }

    /// The residual grows with the load over the whole range, for both laws.
    #[test]
    fn the_residual_grows_with_the_load() {
        for p in laws() {
            let r: Vec<f64> = [
                1.01, 1.6, 2.0, 5.99, 6.01, 60.0, 109.9, 110.1, 300.0, 1000.0,
            ]
            .iter()
            .map(|w| p.residual(w * p.d_y))
            .collect();
            assert!(r.windows(2).all(|w| w[1] > w[0]), "{:?}: {r:?}", p.law);
        }
    }

    /// The laws' numbers against reference values from the formulas of
    /// docs/MODEL.md section 11 evaluated in mpmath at 30 digits
    /// (tests/data/plastic_values.py, d_c = d_y = 2), so that a
    /// wrong coefficient shows; held to 1e-13 relative (the f64 evaluation of
    /// the powers differs from them by at most 4e-15).
    #[test]
    fn the_fits_give_the_reference_values() {
        let ke = Plastic {
            law: Asperity::KogutEtsion,
            d_y: 2.0,
        };
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-13;
        for (w, p, a2, r) in [
            (
                2.0,
                7.594736967604153,
                4.3954168703075185,
                0.3774640679287085,
            ),
            (
                50.0,
                528.9378085189065,
                173.8873977024714,
                59.888347197920766,
            ),
            (
                200.0,
                2603.285311233501,
                780.4081763501626,
                306.81181300331514,
            ),
        ] {
            let (got_p, got_a2) = ke.virgin(w * 2.0);
            assert!(
                close(got_p, p) && close(got_a2, a2),
                "w {w}: {got_p} {got_a2}"
            );
            assert!(
                close(ke.residual(w * 2.0), r),
                "w {w}: {}",
                ke.residual(w * 2.0)
            );
        }
        let th = Plastic {
            law: Asperity::Thornton,
            ..ke
        };
        let (p, a2) = th.virgin(6.0);
        assert!(close(p, 11.313708498984761) && close(a2, 6.0), "{p} {a2}");
        assert!(close(th.residual(6.0), 1.381197846482994));
    }
}
