//! `gwimpact validate`: the catalogue of correctness checks, each run against
//! a reference the code under test does not share, and held to a tolerance
//! that the method's own error justifies (stated with each check).
//!
//! ```text
//! check.rs       Check (one result), Size (quick or full), the seeded generator
//! references.rs  the GW integrals against 40-digit mpmath values; Table 1's groups as printed
//! sphere.rs      Hertz's sphere (e = 1, maximum compression, contact time); Thornton's
//!                closed form; Johnson's e ~ v^-1/4 limit
//! dynamics.rs    ODE against the exact energy solution on seeded random scenes; thresholds
//!                by both engines; damping against a tight ODE run; preload
//! laws.rs        Kogut-Etsion with Y -> infinity is the elastic law; every law returns at
//!                most the work it stored; the first bounce's energy balance, also deep
//!                in contact (to 1000 m/s)
//! meniscus.rs    the lubricant meniscus: P_m and W_m against a sum over the wetted summits;
//!                the energy balance with W_m; gamma_L = 0 is no meniscus; ODE against exact
//! bearing.rs     the air bearing: the damped oscillator in closed form; f_b -> 0 against
//!                today's impact; ODE against the exact engine over many contacts; the
//!                energy balance of every run of a scan
//! viscoelastic.rs  the viscoelastic sphere against Mueller and Poeschel's Pade approximant
//!                and Schwager and Poeschel's small-x limit; the energy balance with the
//!                viscous work
//! touchdown.rs  touchdown and takeoff: the folds against direct quadrature and golden section;
//!                the hysteresis's trends; only k_b / A_n enters
//! ```
//! A check passes when its worst error is at most its tolerance (a NaN
//! fails). `--quick` runs fewer cases of the same checks.

mod bearing;
mod check;
mod dynamics;
mod laws;
mod meniscus;
mod references;
mod sphere;
pub mod touchdown;
mod viscoelastic;

pub use check::{Check, Size};
pub use references::TABLE1_PRINTED;
pub use sphere::{thornton_e, thornton_v_y};
pub use viscoelastic::{C1, a_for_x, pade_e, sphere_e};

use crate::error::Result;

/// Runs every check of the catalogue, in its order.
pub fn catalogue(size: Size) -> Result<Vec<Check>> {
    Ok(vec![
        references::gw_integrals(),
        references::adhesion_convolutions(),
        references::table1_groups(),
        sphere::hertz(size)?,
        sphere::thornton(size)?,
        sphere::johnson_limit()?,
        dynamics::random_scenes(size)?,
        dynamics::thresholds(size)?,
        dynamics::damping(size)?,
        dynamics::preload(size)?,
        laws::elastic_limit(size)?,
        laws::consistency(),
        laws::energy_balance(size)?,
        laws::deep_contact(size)?,
        viscoelastic::mueller_poeschel(size)?,
        viscoelastic::small_x_limit()?,
        viscoelastic::energy_balance(size)?,
        meniscus::hold_and_work(size)?,
        meniscus::energy_balance(size)?,
        meniscus::limits_and_engines(size)?,
        bearing::oscillator(size)?,
        bearing::small_frequency_limit(size)?,
        bearing::engines(size)?,
        bearing::energy_balance(size)?,
        touchdown::folds_against_quadrature(size)?,
        touchdown::trends()?,
    ])
}
