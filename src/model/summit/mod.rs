//! One summit: the laws every asperity of the ensemble (or the single sphere)
//! obeys, in units of sigma and of one Hertz summit's force scale.
//!
//! ```text
//! adhesion.rs   the generalized (LJ, Derjaguin) adhesion g(u) and its antiderivatives Gam, Lam
//! plastic.rs    the elastic-plastic summits (Kogut-Etsion, Thornton): force against interference
//!               with the history of the deepest one, residual interference, kinks
//! ```
//! The paper's elastic summit is Hertz, P = d^1.5 in these units; the asperity
//! laws by name are [`Asperity`].

pub mod adhesion;
pub mod plastic;

pub use adhesion::Adhesion;
pub use plastic::{Asperity, Plastic, pow15};
