//! Numerical tools that know no physics: quadrature rules, piecewise Chebyshev
//! tables, the quintic Hermite of one integrator step, bracketing root finders.
//!
//! ```text
//! quadrature.rs  Gauss-Legendre rules, composite and graded composite quadrature
//! chebyshev.rs   ChebyshevTable: piecewise Chebyshev interpolants on a Layout, exact integrals
//! hermite.rs     Sample (tau, h, v, a) and the quintic Hermite through two of them; its roots
//! kronrod.rs     adaptive Gauss-Kronrod (10/21) quadrature with its error estimate
//! roots.rs       the root of a rising function by Illinois regula falsi
//! sin_cos.rs     f64::sin_cos remembered per thread (a quadrature's fixed nodes)
//! ```
//! Nothing here imports the rest of the crate.

pub mod chebyshev;
pub mod hermite;
pub mod kronrod;
pub mod quadrature;
pub mod roots;
pub mod sin_cos;
