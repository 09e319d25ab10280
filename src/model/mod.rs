//! The model: what a surface is, what one summit does, and the force the
//! surface puts on the slider (dimensionless: h = d / sigma, forces in units
//! of the scene's force scale, except the surface's raw inputs).
//!
//! ```text
//! surface.rs        Surface (eta, R, sigma, gamma, K, Y, eps, t, nu) -> groups A0, B0, R0, eps0, t0
//! summit/           one summit: its adhesion law g, Gam, Lam; the elastic-plastic summit laws
//! meniscus.rs       the lubricant meniscus's inputs (gamma_L, theta, phi_m) and its hold's coefficients
//! coefficients.rs   the force's terms: Hertz, adhesion, pull-off coefficients (and the meniscus's hold)
//! gw/               the GW integrals I_n, G, Psi and their tables (the generated node values)
//! force/            the force on the slider: the Law interface and one module per law (elastic,
//!                   plastic), each for the GW ensemble and the sphere; the elastic potentials
//! quasi_static.rs   the paper's quasi-static works W_d*, W_l*, W_r*, e_paper (and W_p*)
//! validity/         where the model holds at the deepest approach (yield, light contact, a
//!                   statistic) and the inputs' likely unit slips
//! ```
//! Each file imports only those above it in this list (and `numerics`).

pub mod coefficients;
pub mod force;
pub mod gw;
pub mod meniscus;
pub mod quasi_static;
pub mod summit;
pub mod surface;
pub mod validity;

pub use coefficients::Coefficients;
pub use force::{
    Branch, CertainSign, Contact, Elastic, Energy, ExactMethod, Law, LawScales, PlasticLaw,
    YIELD_TAIL,
};
pub use meniscus::Meniscus;
pub use quasi_static::Works;
pub use summit::{Asperity, Plastic};
pub use surface::{Groups, Surface};
pub use validity::{ContactCheck, ModelLimit, Tally, YieldCheck};
