//! Elastic-plastic asperities (docs/MODEL.md section 11): the force of one
//! asperity against its interference, with the history of the deepest
//! interference reached, for the Kogut-Etsion law (2002) and Thornton's
//! elastic-perfectly plastic sphere (1997).
//!
//! Dimensionless: interference d = delta / sigma, force in units of
//! K sqrt(R) sigma^1.5 (so Hertz is d^1.5), contact area in units of pi R sigma.
//! With E* = 3K/4:
//! ```text
//! Kogut-Etsion  d_c = (pi k H / (2 E*))^2 R / sigma,  H = 2.8 Y,  k = 0.454 + 0.41 nu,  w = d / d_c
//!     w <= 1          P = d^1.5                 a^2 = d
//!     1 < w <= 6      P = d_c^1.5 1.03 w^1.425   a^2 = d_c 0.93 w^1.136
//!     6 < w <= 110    P = d_c^1.5 1.40 w^1.263   a^2 = d_c 0.94 w^1.146
//!     w > 110         P = d_c^1.5 3 w / k        a^2 = 2 d       (P = H A, A = 2 pi R delta)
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
//! (3 F*) both reduce to d_m - P_m / a_m in these units. Thornton's law is
//! continuous and tangent-continuous at the onset (d_r = 0 there); KE's fits
//! jump by 3 % at w = 1 and by ~8 % at w = 110, as published, and its residual
//! drops where P / a jumps (w = 6 and 110).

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
    /// KE's hardness factor k = 0.454 + 0.41 nu
    pub k: f64,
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
            k,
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
                if w <= 6.0 {
                    (p_y * 1.03 * w.powf(1.425), dy * 0.93 * w.powf(1.136))
                } else if w <= 110.0 {
                    (p_y * 1.40 * w.powf(1.263), dy * 0.94 * w.powf(1.146))
                } else {
                    (p_y * 3.0 * w / self.k, 2.0 * d)
                }
            }
        }
    }

    /// Where the law is not smooth, as multiples w = d / d_y of the onset:
    /// the onset itself; for KE the fits' breakpoints 6 and 110 and the end of
    /// the range where the residual is clamped at 0, w0 = (1.03 / sqrt 0.93)^(1 /
    /// (1 - 1.425 + 1.136/2)) = 1.586 (below it the fit gives d_m - P_m / a_m < 0).
    pub fn kinks(&self) -> Vec<f64> {
        match self.law {
            Asperity::KogutEtsion => {
                let w0 = (1.03 / 0.93f64.sqrt()).powf(1.0 / (1.0 - 1.425 + 0.5 * 1.136));
                vec![1.0, w0, 6.0, 110.0]
            }
            _ => vec![1.0],
        }
    }

    /// The residual interference d_r after loading to `d_m` (0 while elastic).
    pub fn residual(&self, d_m: f64) -> f64 {
        if d_m <= self.d_y {
            return 0.0;
        }
        let (p, a2) = self.virgin(d_m);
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

    #[test]
    fn the_onset_of_yield_is_continuous_with_zero_residual() {
        for p in laws() {
            let (below, above) = (p.d_y * (1.0 - 1e-12), p.d_y * (1.0 + 1e-12));
            let (f0, a0) = p.virgin(below);
            let (f1, a1) = p.virgin(above);
            // KE's fits jump by 3 % (force) and 7 % (area) at w = 1, as published
            assert!((f1 / f0 - 1.0).abs() < 4e-2, "{p:?}: {f0} {f1}");
            assert!((a1 / a0 - 1.0).abs() < 8e-2, "{p:?}: {a0} {a1}");
            assert!(p.residual(above) < 0.08 * p.d_y, "{p:?}");
            assert_eq!(p.residual(below), 0.0);
        }
        // Thornton is exactly continuous in force, area and residual
        let t = laws()[1];
        let (f1, a1) = t.virgin(t.d_y * (1.0 + 1e-12));
        assert!((f1 / t.d_y.powf(1.5) - 1.0).abs() < 1e-11);
        assert!((a1 / t.d_y - 1.0).abs() < 1e-11);
        assert!(t.residual(t.d_y * (1.0 + 1e-12)) < 1e-10 * t.d_y);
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

    /// The residual grows with the load within each regime of the fits; KE's
    /// drops where P / a jumps up (w = 6 by 0.025 d_c, w = 110 by 1.56 d_c).
    #[test]
    fn the_residual_grows_with_the_load_within_each_fit() {
        let [ke, thornton] = laws();
        let rs = |p: &Plastic, ws: &[f64]| -> Vec<f64> {
            ws.iter().map(|w| p.residual(w * p.d_y)).collect()
        };
        for ws in [
            &[1.6, 2.0, 4.0, 5.99][..],
            &[6.01, 20.0, 60.0, 109.9],
            &[110.1, 300.0, 1000.0],
        ] {
            let r = rs(&ke, ws);
            assert!(r.windows(2).all(|w| w[1] > w[0]), "{ws:?}: {r:?}");
        }
        let drop = ke.residual(109.999 * ke.d_y) - ke.residual(110.001 * ke.d_y);
        assert!((drop / ke.d_y - 1.56).abs() < 0.01, "{}", drop / ke.d_y);
        let r = rs(&thornton, &[1.01, 1.5, 3.0, 50.0, 1000.0]);
        assert!(r.windows(2).all(|w| w[1] > w[0]), "{r:?}");
    }

    /// The laws' numbers against reference values from the formulas of
    /// docs/MODEL.md section 10 evaluated in mpmath at 30 digits
    /// (tests/data/plastic_values.py, d_c = d_y = 2, k = 0.577), so that a
    /// wrong coefficient shows; held to 1e-13 relative (the f64 evaluation of
    /// the powers differs from them by at most 4e-15).
    #[test]
    fn the_fits_give_the_reference_values() {
        let ke = Plastic {
            law: Asperity::KogutEtsion,
            d_y: 2.0,
            k: 0.577,
        };
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-13;
        for (w, p, a2, r) in [
            (
                2.0,
                7.8225790766322785,
                4.0877376893859925,
                0.13091338279731798,
            ),
            (
                50.0,
                553.9520126979983,
                166.4092542065106,
                57.05788728564293,
            ),
            (200.0, 2941.1720534622427, 800.0, 296.0138648180243),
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
