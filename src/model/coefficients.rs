//! The dimensionless coefficients of the force's three terms, in units of the
//! scene's force scale F_s (docs/MODEL.md section 3):
//!
//! ```text
//!              GW ensemble (F_s = A_n K)     sphere (F_s = K sqrt(R) sigma^1.5)
//! Hertz        A0 R0^-1/2                    1
//! adhesion     (8/3) pi A0 B0                (8/3) pi R gamma / F_s
//! pull-off     2 pi A0 B0                    2 pi R gamma / F_s
//! ```
//! with the summits' adhesion kernel (eps0 = eps / sigma) when gamma > 0, and
//! the lubricant meniscus's hold when the scene asks for it ([`Hold`]).

use super::meniscus::Hold;
use super::summit::Adhesion;

/// Dimensionless coefficients of the three terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Hertz: A0 R0^-1/2 (GW) or 1 (sphere, whose force scale is K sqrt(R) sigma^1.5)
    pub hertz: f64,
    /// adhesion: (8/3) pi A0 B0 (GW) or (8/3) pi R gamma / F_s (sphere)
    pub adhesion: f64,
    /// pull-off: 2 pi A0 B0 (GW) or 2 pi R gamma / F_s (sphere)
    pub pull_off: f64,
    /// eps / sigma; `None` when there is no adhesion (gamma = 0)
    pub kernel: Option<Adhesion>,
    /// the meniscus's hold on unloading; `None` without the meniscus
    pub meniscus: Option<Hold>,
}

impl Coefficients {
    /// The GW ensemble's coefficients from the groups A0, R0, eps0 and B0 =
    /// gamma / (K sigma) (0: no adhesion).
    pub fn gw(a0: f64, r0: f64, b0: f64, eps0: f64) -> Coefficients {
        Coefficients {
            hertz: a0 / r0.sqrt(),
            adhesion: 8.0 / 3.0 * std::f64::consts::PI * a0 * b0,
            pull_off: 2.0 * std::f64::consts::PI * a0 * b0,
            kernel: (b0 > 0.0).then_some(Adhesion { eps0 }),
            meniscus: None,
        }
    }

    /// True when the unloading branch differs from the loading one (a pull-off
    /// hold: gamma's, or the meniscus's).
    pub fn has_pull_off(&self) -> bool {
        self.kernel.is_some() && self.pull_off > 0.0 || self.meniscus.is_some()
    }

    /// True when an unloading table is built: with the adhesion, or with the meniscus.
    pub fn has_unload(&self) -> bool {
        self.kernel.is_some() || self.meniscus.is_some()
    }
}
