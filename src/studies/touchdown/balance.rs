//! The static balance of a slider on its air bearing (docs/MODEL.md section
//! 15), dimensionless (h = d / sigma, forces in F_s = A_n K).
//!
//! ```text
//! F(h; h_f) = f(h, branch) + F_b(h - h_f) - p = 0,   stable where dF/dh = f' - k_loc < 0
//! the bearing must give F_b = p - f(h): its compression x(F_b) = h - h_f, so
//!   h_f(h) = h - x(p - f(h))                         (the flying height that holds the slider at h)
//!   linear:     x(F) = -F / k,                       k_loc = k
//!   stiffening: x(F) = H [(1 + F/P)^(-1/n) - 1],     k_loc = k (1 + F/P)^(1 + 1/n)   (F > -P)
//! dh_f/dh = 1 - f' / k_loc: the folds (turning points of h_f) are the roots of
//!   q(h) = f'(h) - k_loc(p - f(h)),                  stable where q < 0
//! ```
//! (Stiffening: F_b = P [(1 + x/H)^-n - 1] solved for x; its slope -dF_b/dx
//! = (n P / H) (1 + x/H)^(-n-1) = k (1 + F/P)^((n+1)/n) with k = n P / H.)
//! Where the interface pushes harder than the stiffening bearing can pull
//! (f - p >= P) no flying height holds the slider: h_f = -inf there, and q = f'.
//! Only k / A_n enters: k = k_b sigma / (A_n K), P = P_b / (A_n K).

use crate::dynamics::bearing::{Bearing, Form};
use crate::model::force::{Branch, Elastic};

/// The balance of one scene: its interface law, its bearing and its preload.
#[derive(Debug, Clone, Copy)]
pub struct Balance<'a> {
    /// the GW elastic law (its force tables)
    pub law: &'a Elastic,
    /// the bearing (its flying height is not used: h_f is the unknown here)
    pub bearing: Bearing,
    /// the preload p (0 without one)
    pub preload: f64,
}

impl Balance<'_> {
    /// The interface force f(h) on `branch`.
    pub fn force(&self, h: f64, branch: Branch) -> f64 {
        self.law.force(h, branch)
    }

    /// The bearing's compression x = h - h_f at which it gives the force
    /// `f_b` (`None` where the stiffening form cannot: f_b <= -P).
    pub fn compression(&self, f_b: f64) -> Option<f64> {
        match self.bearing.form {
            Form::Linear => Some(-f_b / self.bearing.stiffness),
            Form::Stiffening {
                load,
                reach,
                exponent,
            } => {
                let r = f_b / load;
                (r > -1.0).then(|| reach * (-r.ln_1p() / exponent).exp_m1())
            }
        }
    }

    /// The bearing's stiffness -dF_b/dx where it gives the force `f_b` (0
    /// where the stiffening form cannot).
    pub fn stiffness(&self, f_b: f64) -> f64 {
        let k = self.bearing.stiffness;
        match self.bearing.form {
            Form::Linear => k,
            Form::Stiffening { load, exponent, .. } => {
                let r = 1.0 + f_b / load;
                if r > 0.0 {
                    k * r.powf(1.0 + 1.0 / exponent)
                } else {
                    0.0
                }
            }
        }
    }

    /// h_f(h): the flying height at which the slider rests at h on `branch`
    /// (-inf where none does).
    pub fn flying_height(&self, h: f64, branch: Branch) -> f64 {
        match self.compression(self.preload - self.force(h, branch)) {
            Some(x) => h - x,
            None => f64::NEG_INFINITY,
        }
    }

    /// q(h) = f'(h) - k_loc: the equilibrium at h is stable where q < 0, and
    /// the folds are its roots.
    pub fn fold_function(&self, h: f64, branch: Branch) -> f64 {
        let f_b = self.preload - self.force(h, branch);
        self.law.slope(h, branch) - self.stiffness(f_b)
    }

    /// The largest h at which a fold can be: above it the interface's
    /// steepest rise is below the bearing's least stiffness (module
    /// documentation of [`super`], the bound), so q < 0 everywhere beyond.
    pub fn fold_ceiling(&self, branch: Branch) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.0);
        while self.may_fold(hi, branch) {
            (lo, hi) = (hi, 2.0 * hi);
            if hi > 1e6 {
                return hi;
            }
        }
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if self.may_fold(mid, branch) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }

    /// False when no fold is possible at h > 0 or beyond (the bound of
    /// [`Balance::fold_ceiling`]):
    /// ```text
    /// f_load' = -1.5 hertz I_0.5 - adhesion G' <= adhesion (-G'),
    /// -G'(h) = E[-d/dh g(|s - h|)] <= E[1{s < h} 2 x(h - s)^3 / eps0]      (-g'(u) = 2 x^3 (1 - x^6) / eps0, x = eps0 / (eps0 + u))
    ///        <= (2 / eps0) [(eps0 / (eps0 + h/2))^3 + I_0(h/2)]          (split at s = h/2)
    /// f_unload' = f_load' + pull_off phi(h) (+ the meniscus's coef phi(h - t_m0))
    /// k_loc >= k (1 - hertz b(h) / P)^(1 + 1/n)        (f <= hertz I_1.5(h) <= hertz b(h), so F_b >= -hertz b(h); linear: k)
    /// I_1.5(h) = integral_0^inf u^1.5 phi(h + u) du <= phi(h) integral_0^inf u^1.5 exp(-u^2/2) du
    ///          = 2^(1/4) Gamma(5/4) phi(h) = b(h)     (h >= 0: phi(h + u) <= phi(h) exp(-u^2/2))
    /// ```
    /// Every term of the bound falls with h and k_loc's bound rises, so the
    /// set where a fold may be is an interval [.., ceiling].
    fn may_fold(&self, h: f64, branch: Branch) -> bool {
        use crate::model::gw::{i0_closed, phi};
        /// 2^(1/4) Gamma(5/4), rounded up
        const I15_OVER_PHI: f64 = 1.077_92;
        let c = &self.law.coef;
        let mut rise = c.kernel.map_or(0.0, |a| {
            let x = a.eps0 / (a.eps0 + 0.5 * h);
            c.adhesion * 2.0 / a.eps0 * (x.powi(3) + i0_closed(0.5 * h))
        });
        if branch == Branch::Unload {
            if c.kernel.is_some() {
                rise += c.pull_off * phi(h);
            }
            if let Some(m) = c.meniscus {
                rise += m.coef * phi(h - m.reach);
            }
        }
        let least = self.stiffness(-c.hertz * I15_OVER_PHI * phi(h));
        rise >= least
    }
}
