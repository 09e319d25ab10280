//! The slider's air bearing (docs/MODEL.md section 14): a heave spring about
//! the flying height d_f = d0, linear or stiffening, with viscous damping, as
//! one [`SceneTerm`].
//!
//! ```text
//! x = d - d_f,  k_b = m (2 pi f_b)^2,  c_b = 2 zeta_b sqrt(k_b m)
//! F_b = -k_b x                                   U_b = k_b x^2 / 2                (linear, no load)
//! F_b = P_b [(H / (H + x))^n - 1]                U_b = -P_b [H^n ((H+x)^(1-n) - H^(1-n)) / (1-n) - x]
//!       H = n P_b / k_b                               (n = 1: -P_b [H ln((H+x)/H) - x])
//! damping -c_b d'  (its power c_b d'^2: a loss channel of its own)
//! ```
//! In the integrator's units (h = d / sigma, forces in F_s, tau = t / t_s):
//! k = k_b sigma / F_s, c = c_b v_s / F_s, P = P_b / F_s, H / sigma = n P / k.
//! With u = x / H the stiffening force is P expm1(-n ln1p(u)) and its
//! potential -P H [expm1((1-n) ln1p(u)) / (1-n) - u] (n = 1: ln1p(u) - u),
//! both accurate for small u. The stiffening form is undefined at and below
//! x = -H (d = d_f - H): a run that gets there is an input error
//! ([`Bearing::singular_h`]), never a NaN in a result.

use super::terms::{ExactTerm, Harmonic, SceneTerm};
use std::f64::consts::PI;

/// The default damping ratio zeta_b (measured values are a few percent).
pub const DEFAULT_DAMPING_RATIO: f64 = 0.05;
/// The default stiffening exponent n_b (with a load).
pub const DEFAULT_EXPONENT: f64 = 1.0;
/// The default horizon in bearing periods (unless the time limit is longer).
pub const DEFAULT_HORIZON_PERIODS: f64 = 100.0;
/// The longest horizon accepted, in bearing periods.
pub const MAX_HORIZON_PERIODS: f64 = 1e4;

/// The bearing's inputs (SI), as given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingSpec {
    /// heave frequency f_b \[Hz\]
    pub frequency: f64,
    /// damping ratio zeta_b, in [0, 1)
    pub damping_ratio: f64,
    /// the load P_b \[N\] (`None`: the linear spring)
    pub load: Option<f64>,
    /// the stiffening exponent n_b (read with a load only)
    pub exponent: f64,
}

impl BearingSpec {
    /// The linear spring at `frequency` \[Hz\] with damping ratio
    /// `damping_ratio` (no load, the default exponent).
    pub fn linear(frequency: f64, damping_ratio: f64) -> BearingSpec {
        BearingSpec {
            frequency,
            damping_ratio,
            load: None,
            exponent: DEFAULT_EXPONENT,
        }
    }

    /// k_b = m (2 pi f_b)^2 \[N/m\] for a slider of mass `mass` \[kg\].
    pub fn stiffness(&self, mass: f64) -> f64 {
        mass * (2.0 * PI * self.frequency).powi(2)
    }

    /// c_b = 2 zeta_b sqrt(k_b m) \[N s/m\].
    pub fn damping(&self, mass: f64) -> f64 {
        2.0 * self.damping_ratio * (self.stiffness(mass) * mass).sqrt()
    }

    /// H = n_b P_b / k_b \[m\] of the stiffening form (`None`: linear).
    pub fn reach(&self, mass: f64) -> Option<f64> {
        self.load.map(|p| self.exponent * p / self.stiffness(mass))
    }

    /// One bearing period 1 / f_b \[s\].
    pub fn period(&self) -> f64 {
        1.0 / self.frequency
    }
}

/// The bearing's force law in the integrator's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Form {
    /// F = -k x
    Linear,
    /// F = P [(1 + x/H)^-n - 1]
    Stiffening {
        /// P_b / F_s
        load: f64,
        /// H / sigma
        reach: f64,
        /// n_b
        exponent: f64,
    },
}

/// The bearing as a scene term (module documentation), dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bearing {
    /// the flying height h_f = d_f / sigma (the start gap)
    pub h_f: f64,
    /// k = k_b sigma / F_s
    pub stiffness: f64,
    /// c = c_b v_s / F_s
    pub damping: f64,
    /// linear or stiffening
    pub form: Form,
}

impl Bearing {
    /// The bearing of `spec` for a slider of `mass` \[kg\] flying at `h_f`,
    /// in the scales F_s \[N\], sigma \[m\] and v_s [m/s].
    pub fn new(
        spec: &BearingSpec,
        mass: f64,
        h_f: f64,
        (force, sigma, velocity): (f64, f64, f64),
    ) -> Bearing {
        let stiffness = spec.stiffness(mass) * sigma / force;
        let form = match spec.load {
            None => Form::Linear,
            Some(p) => Form::Stiffening {
                load: p / force,
                reach: spec.reach(mass).unwrap_or(f64::NAN) / sigma,
                exponent: spec.exponent,
            },
        };
        Bearing {
            h_f,
            stiffness,
            damping: spec.damping(mass) * velocity / force,
            form,
        }
    }

    /// The h at and below which the force is undefined (d = d_f - H; `None`
    /// for the linear form).
    pub fn singular_h(&self) -> Option<f64> {
        match self.form {
            Form::Linear => None,
            Form::Stiffening { reach, .. } => Some(self.h_f - reach),
        }
    }

    /// F_b(h) at rest (NaN at and below [`Bearing::singular_h`]).
    pub fn spring(&self, h: f64) -> f64 {
        let x = h - self.h_f;
        match self.form {
            Form::Linear => -self.stiffness * x,
            Form::Stiffening {
                load,
                reach,
                exponent,
            } => {
                let u = x / reach;
                if u <= -1.0 {
                    return f64::NAN;
                }
                load * (-exponent * u.ln_1p()).exp_m1()
            }
        }
    }

    /// U_b(h), zero at h_f (infinite or NaN at and below [`Bearing::singular_h`]).
    pub fn energy(&self, h: f64) -> f64 {
        let x = h - self.h_f;
        match self.form {
            Form::Linear => 0.5 * self.stiffness * x * x,
            Form::Stiffening {
                load,
                reach,
                exponent,
            } => {
                let u = x / reach;
                if u <= -1.0 {
                    return f64::NAN;
                }
                let l = u.ln_1p();
                let rise = if exponent == 1.0 {
                    l
                } else {
                    ((1.0 - exponent) * l).exp_m1() / (1.0 - exponent)
                };
                -load * reach * (rise - u)
            }
        }
    }
}

impl SceneTerm for Bearing {
    #[inline]
    fn force(&self, h: f64, v: f64) -> f64 {
        self.spring(h) - self.damping * v
    }

    fn work(&self, from: f64, to: f64) -> Option<f64> {
        Some(self.energy(from) - self.energy(to))
    }

    fn potential(&self, h: f64) -> Option<f64> {
        Some(self.energy(h))
    }

    fn rate_dependent(&self) -> bool {
        self.damping > 0.0
    }

    #[inline]
    fn power(&self, _h: f64, v: f64) -> f64 {
        self.damping * v * v
    }

    #[inline]
    fn force_and_power(&self, h: f64, v: f64) -> (f64, f64) {
        (self.force(h, v), self.power(h, v))
    }

    /// Its potential at zeta_b = 0; refused with damping (rate-dependent).
    fn exact(&self) -> ExactTerm {
        if self.damping > 0.0 {
            ExactTerm::Refused("the bearing's damping (zeta_b > 0)".into())
        } else {
            ExactTerm::Potential
        }
    }

    fn floor(&self) -> Option<f64> {
        self.singular_h()
    }

    /// The spring's force at the disk (h = 0), or the load: the rest
    /// thresholds' scale.
    fn rest_scale(&self) -> f64 {
        let load = match self.form {
            Form::Linear => 0.0,
            Form::Stiffening { load, .. } => load,
        };
        (self.stiffness * self.h_f).max(load)
    }

    /// U_b is convex (its force falls with h in both forms), least at h_f:
    /// over \[lo, hi\] at h_f clamped to it. (A run's lo may lie below the
    /// stiffening form's floor; h_f, hi and so the clamp never do.)
    fn lowest_potential(&self, lo: f64, hi: f64) -> Option<f64> {
        Some(self.energy(self.h_f.clamp(lo, hi)))
    }

    /// The linear form: h'' = -k (h - h_f) - c h' (the stiffening form is not).
    fn harmonic(&self) -> Option<Harmonic> {
        (self.form == Form::Linear).then_some(Harmonic {
            h_f: self.h_f,
            k: self.stiffness,
            c: self.damping,
        })
    }

    // energy_bound: 0 (the default). U_b >= 0 = U_b(h_f): the bearing gives
    // back at most what it took, so the start's energy bounds the speed.
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stiff(exponent: f64) -> Bearing {
        Bearing {
            h_f: 4.0,
            stiffness: 0.3,
            damping: 0.0,
            form: Form::Stiffening {
                load: 0.3 * 5.0 / exponent,
                reach: 5.0,
                exponent,
            },
        }
    }

    #[test]
    fn the_potential_is_the_forces_integral_and_the_slope_at_d_f_is_minus_k() {
        for n in [0.5, 1.0, 2.5] {
            let b = stiff(n);
            assert_eq!(b.spring(4.0), 0.0);
            assert_eq!(b.energy(4.0), 0.0);
            let dx = 1e-6;
            let slope = (b.spring(4.0 + dx) - b.spring(4.0 - dx)) / (2.0 * dx);
            assert!((slope / -0.3 - 1.0).abs() < 1e-9, "n {n}: {slope}");
            for h in [-0.9, 0.0, 2.0, 3.9, 4.1, 9.0, 30.0] {
                let d = 1e-5;
                let f = -(b.energy(h + d) - b.energy(h - d)) / (2.0 * d);
                let scale = b.spring(h).abs().max(1e-3);
                assert!(
                    (f - b.spring(h)).abs() < 1e-7 * scale,
                    "n {n} h {h}: {f} vs {}",
                    b.spring(h)
                );
            }
            assert!(b.spring(4.0 - 5.0).is_nan() && b.energy(-2.0).is_nan());
            assert_eq!(b.singular_h(), Some(-1.0));
        }
    }

    #[test]
    fn the_linear_form_is_hookes() {
        let b = Bearing {
            h_f: 4.0,
            stiffness: 0.3,
            damping: 0.1,
            form: Form::Linear,
        };
        assert_eq!(b.force(5.0, 2.0), -0.3 - 0.2);
        assert_eq!(b.energy(6.0), 0.6);
        assert_eq!(b.power(0.0, 2.0), 0.4);
        assert!(b.rate_dependent() && b.singular_h().is_none());
    }
}
