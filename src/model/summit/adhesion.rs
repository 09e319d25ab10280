//! The generalized-adhesion law of one summit (docs/MODEL.md section 2): the
//! Lennard-Jones surface pressure integrated over a sphere (Derjaguin).
//!
//! ```text
//! F_adh = (8/3) pi R gamma g(u),   g(u) = x^2 - x^8 / 4,   x = eps0 / (eps0 + u)
//! Gam(u) = integral_0^u g = eps0 (27/28 - x + x^7/28),     Gam(inf) = 27 eps0 / 28
//! Lam(u) = Gam(inf) - Gam(u) = eps0 (x - x^7/28)
//! ```
//! u is the compression of a contacting summit or the gap of a free one, in
//! units of sigma. At u = 0 the force is 2 pi R gamma, DMT's pull-off force.
//!
//! References: Muller, Yushchenko & Derjaguin, J. Colloid Interface Sci. 77 (1980) 91.

/// The generalized-adhesion kernel of one asperity, with its antiderivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Adhesion {
    /// eps / sigma
    pub eps0: f64,
}

impl Adhesion {
    /// g(u) = x^2 - x^8/4, x = eps0/(eps0+u), u >= 0.
    #[inline]
    pub fn g(&self, u: f64) -> f64 {
        let x = self.eps0 / (self.eps0 + u);
        let x2 = x * x;
        let x4 = x2 * x2;
        x2 - 0.25 * x4 * x4
    }

    /// Gam(inf) = 27 eps0 / 28.
    pub fn gam_inf(&self) -> f64 {
        27.0 * self.eps0 / 28.0
    }

    /// Gam(u) = eps0 (27/28 - x + x^7/28).
    pub fn gam(&self, u: f64) -> f64 {
        let x = self.eps0 / (self.eps0 + u);
        self.eps0 * (27.0 / 28.0 - x + x.powi(7) / 28.0)
    }

    /// Lam(u) = Gam(inf) - Gam(u) = eps0 (x - x^7/28), without cancellation.
    #[inline]
    pub fn lam(&self, u: f64) -> f64 {
        let x = self.eps0 / (self.eps0 + u);
        self.eps0 * (x - x.powi(7) / 28.0)
    }

    /// integral_z^inf g(|z'|) dz' for z of either sign (z: the signed gap of
    /// a sphere, negative in contact): Lam(z) for z >= 0, 2 Gam(inf) - Lam(-z) below.
    pub fn tail(&self, z: f64) -> f64 {
        if z >= 0.0 {
            self.lam(z)
        } else {
            2.0 * self.gam_inf() - self.lam(-z)
        }
    }
}
