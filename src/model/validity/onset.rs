//! Onset of yield (Chang, Etsion & Bogy 1987), docs/MODEL.md section 8.
//!
//! ```text
//! delta_c = (pi K_H H / (2 E*))^2 R,   H = 2.8 Y,  K_H = 0.454 + 0.41 nu,  E* = 3 K / 4  (nu: the surface's, 0.3 by default)
//! GW:     fraction of contacting summits past delta_c at h_min = I_0(h_min + delta_c/sigma) / I_0(h_min)
//!         expected number of yielded summits = eta A_n I_0(h_min + delta_c/sigma)
//! sphere: yielded when -h_min sigma > delta_c
//! ```
//! References: Chang, Etsion & Bogy, J. Tribol. 109 (1987) 257.

use super::flush_subnormal;
use crate::model::force::Contact;
use crate::model::gw::i0_closed;
use crate::model::surface::Surface;

/// The yield check of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YieldCheck {
    /// critical interference delta_c \[m\]
    pub delta_c: f64,
    /// fraction of the contacting summits (or of the sphere) past delta_c at h_min
    pub fraction: f64,
    /// expected number of summits past delta_c (GW), 0 or 1 (sphere)
    pub count: f64,
    /// the geometry checked
    pub contact: Contact,
}

impl YieldCheck {
    /// The check at the first maximum approach h_min.
    pub fn at(surface: &Surface, contact: Contact, area: f64, h_min: f64) -> YieldCheck {
        let delta_c = critical_interference(surface);
        let dc0 = delta_c / surface.sigma;
        let (fraction, count) = match contact {
            Contact::Gw => {
                let contacting = i0_closed(h_min);
                // I_0 of ~38 sigma and beyond is subnormal: no summit, not 1e-314 of one
                let past = flush_subnormal(i0_closed(h_min + dc0));
                let fraction = if contacting > 0.0 {
                    past / contacting
                } else {
                    0.0
                };
                (fraction, surface.eta * area * past)
            }
            Contact::Sphere => {
                let yielded = if -h_min > dc0 { 1.0 } else { 0.0 };
                (yielded, yielded)
            }
        };
        YieldCheck {
            delta_c,
            fraction,
            count,
            contact,
        }
    }

    /// True when at least one summit (or the sphere) is expected past yield.
    pub fn is_significant(&self) -> bool {
        self.count >= 1.0
    }

    /// A one-line warning.
    pub fn warning(&self) -> String {
        match self.contact {
            Contact::Gw => format!(
                "warning: elastic model past its validity: {:.3} of the contacting summits ({} summits) exceed the CEB yield interference {:.3e} m at h_min",
                self.fraction,
                super::count(self.count),
                self.delta_c
            ),
            Contact::Sphere => format!(
                "warning: elastic model past its validity: the sphere's largest interference exceeds the CEB yield interference {:.3e} m",
                self.delta_c
            ),
        }
    }
}

/// delta_c = (pi K_H H / (2 E*))^2 R.
pub fn critical_interference(s: &Surface) -> f64 {
    let hardness = 2.8 * s.y;
    let k_h = 0.454 + 0.41 * s.nu;
    let e_star = 0.75 * s.k;
    (std::f64::consts::PI * k_h * hardness / (2.0 * e_star)).powi(2) * s.r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::summit::{Asperity, Plastic};

    /// Kogut and Etsion's onset of yield is CEB's critical interference.
    #[test]
    fn the_onset_of_kogut_etsion_is_the_ceb_interference() {
        let s = crate::model::summit::plastic::tests::smooth();
        let ke = Plastic::new(Asperity::KogutEtsion, &s).unwrap();
        let ceb = critical_interference(&s) / s.sigma;
        assert!((ke.d_y / ceb - 1.0).abs() < 1e-14);
        assert!(Plastic::new(Asperity::Elastic, &s).is_none());
    }
}
