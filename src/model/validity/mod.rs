//! Where the model holds (docs/MODEL.md section 8), checked at the deepest
//! approach h_min of every impact, and the plausibility of a scene's inputs.
//!
//! ```text
//! onset.rs   yield: the CEB critical interference and the summits past it (section 8)
//! light.rs   light contact: A_r / A_n = pi A0 I_1(h_min); summits in contact eta A_n I_0(h_min)
//! limits.rs  the three limits an impact can pass, and their tally over many impacts
//! slips.rs   inputs far from a head-disk contact (area, mass, speeds): the likely unit slip
//! ```

mod light;
mod limits;
mod onset;
mod slips;

pub use light::{AREA_LIMIT, ContactCheck, MIN_SUMMITS, MIN_SUMMITS_IN_CONTACT, count};
pub use limits::{ModelLimit, Tally};
pub use onset::{YieldCheck, critical_interference};
pub use slips::{FAST, area_slip, mass_slip, measured_speeds_slip, speed_slip};

/// `x`, or 0 when `x` is subnormal: a GW tail that small (I_0 beyond ~38
/// sigma) has lost its digits and means "none"; written as 2.9e-314 it reads
/// as a number.
pub fn flush_subnormal(x: f64) -> f64 {
    if x.abs() < f64::MIN_POSITIVE { 0.0 } else { x }
}
