//! The lubricant meniscus (docs/MODEL.md section 13): on separation every
//! summit that reaches the film holds with 2 pi R gamma_L (1 + cos theta);
//! on approach nothing. It is a branch-dependent term of the paper's law, the
//! pull-off hold shifted out by the mobile film thickness t_m = phi_m t:
//!
//! ```text
//! GW ensemble (F_s = A_n K), B_L = gamma_L / (K sigma), t_m0 = t_m / sigma:
//!   P_m(h)  = coef I_0(h - t_m0),   coef = 2 pi (1 + cos theta) A0 B_L   (f_unload gains -P_m)
//!   E_m(h)  = integral_h^inf P_m = coef I_1(h - t_m0)                     (E_unload gains -E_m)
//! the sphere (F_s = K sqrt(R) sigma^1.5), one summit, wetted while its gap h is below t_m0:
//!   P_m(h)  = coef [h < t_m0],      coef = 2 pi R gamma_L (1 + cos theta) / F_s
//!   E_m(h)  = coef max(0, t_m0 - h)
//! meniscus work of a bounce from h_min out to h0:  W_m = E_m(h_min) - E_m(h0)
//! ```
//! The hold is closed form and has no history beyond the branch, so it joins
//! the elastic law's unload tables (force and potential: `gw::tables`) and its
//! closed forms (`force::elastic`), and both engines carry it with no extra
//! cost per step. This file holds the inputs and the coefficients only.

/// The meniscus's default liquid surface tension gamma_L [N/m]
/// (perfluoropolyether: 0.022 to 0.025).
pub const DEFAULT_TENSION: f64 = 0.024;
/// The default contact angle theta \[degrees\] (the film wets the solids).
pub const DEFAULT_ANGLE: f64 = 0.0;
/// The default mobile fraction phi_m of the film (all of it mobile).
pub const DEFAULT_MOBILE_FRACTION: f64 = 1.0;

/// The meniscus's inputs, SI (the film thickness t is the surface's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Meniscus {
    /// liquid surface tension gamma_L [N/m]
    pub tension: f64,
    /// contact angle theta \[degrees\], in [0, 90)
    pub angle: f64,
    /// the mobile part phi_m of the film, in [0, 1]
    pub mobile_fraction: f64,
}

impl Default for Meniscus {
    fn default() -> Self {
        Meniscus {
            tension: DEFAULT_TENSION,
            angle: DEFAULT_ANGLE,
            mobile_fraction: DEFAULT_MOBILE_FRACTION,
        }
    }
}

impl Meniscus {
    /// One wetted summit's hold 2 pi R gamma_L (1 + cos theta) \[N\] for summit radius `r`.
    pub fn summit_hold(&self, r: f64) -> f64 {
        2.0 * std::f64::consts::PI * r * self.tension * (1.0 + self.angle.to_radians().cos())
    }
}

/// The meniscus term in a law's units (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hold {
    /// the hold's coefficient: 2 pi (1 + cos theta) A0 B_L (GW) or one summit's hold / F_s (sphere)
    pub coef: f64,
    /// the film's reach t_m0 = phi_m t / sigma
    pub reach: f64,
}
