//! The model: what a surface is and the force it puts on the slider.
//!
//! ```text
//! surface (eta, R, sigma, gamma, K, Y, eps)  ->  groups A0, B0, R0, eps0        surface.rs
//! GW integrals I_n(h), adhesion convolutions G(h), Psi(h)                       gw.rs, quadrature.rs
//! force law f_load(h), f_unload(h) = f_load - P, tabulated per surface (lazily) force.rs, gw_tables.rs, chebyshev.rs
//! potentials E_load, E_unload (the exact solution's own tables)                 energy.rs
//! the paper's quasi-static works W_d*, W_l*, W_r*, e_paper                      quasi_static.rs
//! onset of yield (CEB delta_c) at the deepest approach                          validity.rs
//! elastic-plastic asperities (Kogut-Etsion, Thornton) with their history       plastic.rs, plastic_force.rs
//!   the GW ensemble's plastic correction, by quadrature and tabulated          plastic_correction.rs, plastic_table.rs
//! ```
//! Everything here is dimensionless (h = d / sigma, forces in units of the
//! scene's force scale) except the surface's raw inputs.

pub mod chebyshev;
pub mod energy;
pub mod force;
pub mod gw;
pub mod gw_tables;
mod gw_universal;
pub mod plastic;
mod plastic_correction;
mod plastic_force;
mod plastic_table;
pub mod quadrature;
pub mod quasi_static;
pub mod surface;
pub mod validity;

pub use energy::Energy;
pub use force::{Branch, Coefficients, Contact, ForceLaw};
pub use plastic::{Asperity, Plastic};
pub use plastic_force::YIELD_TAIL;
pub use quasi_static::Works;
pub use surface::{Groups, Surface};
pub use validity::YieldCheck;
