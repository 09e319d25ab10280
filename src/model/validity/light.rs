//! Light contact and a statistic: GW's two assumptions that the depth of an
//! impact can break (docs/MODEL.md section 8).
//!
//! ```text
//! each summit touches over pi R delta, so at mean separation h (in sigma)
//!   A_r / A_n = eta pi R sigma I_1(h) = pi A0 I_1(h)
//!   summits in contact = eta A_n I_0(h)
//! limits: A_r / A_n <= AREA_LIMIT (10 %), summits in contact >= 10, eta A_n >= 100
//! ```
//! GW treat the summits as independent, which needs light contact: Greenwood
//! & Williamson, Proc. R. Soc. A 295 (1966) 300, take the real area small
//! against the nominal; finite-element contact of rough surfaces (Hyun, Pei,
//! Molinari & Robbins, Phys. Rev. E 70 (2004) 026117) keeps the area
//! proportional to the load, as GW's independent summits do, only while the
//! fraction is below about 10 %. The limit used here is 10 %.

use super::flush_subnormal;
use crate::model::force::Contact;
use crate::model::gw::{i_n, i0_closed};
use crate::model::surface::Surface;

/// The largest real contact area fraction A_r / A_n at which GW's
/// independent summits are taken to hold \[1\].
pub const AREA_LIMIT: f64 = 0.1;

/// Fewer summits in contact at h_min than this and the ensemble average is
/// not a statistic of anything.
pub const MIN_SUMMITS_IN_CONTACT: f64 = 10.0;

/// Fewer summits on the nominal area in all (eta A_n) than this and the
/// ensemble average is not a statistic of anything.
pub const MIN_SUMMITS: f64 = 100.0;

/// The light-contact check of one run at h_min (`None` everywhere for the
/// sphere, which is one summit by construction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactCheck {
    /// real contact area fraction A_r / A_n = pi A0 I_1(h_min) \[1\]
    pub area_fraction: Option<f64>,
    /// summits in contact at h_min, eta A_n I_0(h_min)
    pub summits_in_contact: Option<f64>,
    /// summits on the nominal area, eta A_n
    pub summits: Option<f64>,
}

impl ContactCheck {
    /// The check at the first maximum approach `h_min` \[sigma\] on nominal `area` [m^2].
    pub fn at(surface: &Surface, contact: Contact, area: f64, h_min: f64) -> ContactCheck {
        match contact {
            Contact::Gw => {
                let summits = surface.eta * area;
                ContactCheck {
                    area_fraction: Some(flush_subnormal(
                        std::f64::consts::PI * surface.groups().a0 * i_n(1.0, h_min),
                    )),
                    summits_in_contact: Some(flush_subnormal(summits * i0_closed(h_min))),
                    summits: Some(summits),
                }
            }
            Contact::Sphere => ContactCheck {
                area_fraction: None,
                summits_in_contact: None,
                summits: None,
            },
        }
    }

    /// True when the real contact area is past [`AREA_LIMIT`].
    pub fn past_area_limit(&self) -> bool {
        self.area_fraction.is_some_and(|a| a > AREA_LIMIT)
    }

    /// True when the ensemble is too small to be a statistic: fewer than
    /// [`MIN_SUMMITS_IN_CONTACT`] summits in contact, or fewer than
    /// [`MIN_SUMMITS`] on the area.
    pub fn too_few_summits(&self) -> bool {
        self.summits_in_contact
            .is_some_and(|n| n < MIN_SUMMITS_IN_CONTACT)
            || self.summits.is_some_and(|n| n < MIN_SUMMITS)
    }

    /// One warning per limit this one impact passed (none for the sphere).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if let (true, Some(a)) = (self.past_area_limit(), self.area_fraction) {
            out.push(format!(
                "warning: GW's light contact of independent summits past its validity: the real contact area is {a:.3} of the nominal at h_min (limit {AREA_LIMIT}; see the area_fraction column)"
            ));
        }
        if let (true, Some(n), Some(all)) = (
            self.too_few_summits(),
            self.summits_in_contact,
            self.summits,
        ) {
            out.push(format!(
                "warning: the ensemble average is not a statistic: {} summits on the area, {} in contact at h_min (fewer than {MIN_SUMMITS:.0} on the area or {MIN_SUMMITS_IN_CONTACT:.0} in contact)",
                count(all),
                count(n)
            ));
        }
        out
    }
}

/// An expected number of summits, to the digits that mean something: a
/// whole number from 10 on (2797, not 2796.877355), three decimals down to
/// 0.01, three significant digits below (and 0 as 0).
pub fn count(n: f64) -> String {
    if n == 0.0 {
        "0".into()
    } else if n >= 10.0 {
        format!("{n:.0}")
    } else if n >= 0.01 {
        format!("{n:.3}")
    } else {
        format!("{n:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::summit::plastic::tests::smooth;

    /// integral_h^inf (s - h)^n phi(s) ds by the composite Simpson rule on
    /// [h, h + 40] (the tail beyond is below exp(-800)), 2e5 panels: an
    /// evaluation independent of `i_n`'s graded Gauss-Legendre and series
    /// and of erfc. Simpson's error is (b-a) w^4 max|f''''| / 180 with w =
    /// 2e-4: ~1e-15 of the integrand's scale for n = 0 and n = 1 (smooth on
    /// the closed interval).
    fn simpson(n: i32, h: f64) -> f64 {
        let (a, b, m) = (h, h + 40.0, 200_000);
        let w = (b - a) / m as f64;
        let f =
            |s: f64| (s - h).powi(n) * (-0.5 * s * s).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let mut sum = f(a) + f(b);
        for k in 1..m {
            sum += f(a + k as f64 * w) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        sum * w / 3.0
    }

    /// The two columns against pi A0 I_1 and eta A_n I_0 by direct
    /// quadrature, from far inside the ensemble (h = -8: A_r/A_n > 1, as the
    /// formula gives it) to its edge (h = 6).
    #[test]
    fn area_and_summits_match_direct_quadrature() {
        let s = &smooth();
        let area = 1e-8;
        for h in [-8.0, -6.09, -3.0, -1.0, 0.0, 0.5, 2.0, 4.0, 6.0] {
            let c = ContactCheck::at(s, Contact::Gw, area, h);
            let area_q = std::f64::consts::PI * s.eta * s.r * s.sigma * simpson(1, h);
            let count_q = s.eta * area * simpson(0, h);
            let (a, n) = (c.area_fraction.unwrap(), c.summits_in_contact.unwrap());
            assert!((a / area_q - 1.0).abs() < 1e-10, "h {h}: {a} vs {area_q}");
            assert!((n / count_q - 1.0).abs() < 1e-10, "h {h}: {n} vs {count_q}");
        }
    }

    /// The issue's example: the default scene's h_min at 0.05 m/s, -6.09
    /// sigma, has A_r/A_n about 0.64 on the smooth surface (past the limit);
    /// light contact at h = 1 is well inside it.
    #[test]
    fn the_default_scene_at_five_cm_per_second_is_past_the_area_limit() {
        let s = &smooth();
        let deep = ContactCheck::at(s, Contact::Gw, 1e-8, -6.09);
        assert!((deep.area_fraction.unwrap() - 0.64).abs() < 0.01);
        assert!(deep.past_area_limit() && !deep.too_few_summits());
        let light = ContactCheck::at(s, Contact::Gw, 1e-8, 1.0);
        assert!(light.area_fraction.unwrap() < 0.01 && !light.past_area_limit());
    }

    /// A 1 um^2 pad holds 18 summits of the smooth surface: never a statistic;
    /// the default pad has ~10 in contact at h = 3.9 sigma; past 38 sigma the
    /// count is 0, not a subnormal.
    #[test]
    fn few_summits_are_not_a_statistic() {
        let s = &smooth();
        let tiny = ContactCheck::at(s, Contact::Gw, 1e-12, -10.0);
        assert!((tiny.summits.unwrap() - 17.955).abs() < 1e-9 && tiny.too_few_summits());
        assert!(!ContactCheck::at(s, Contact::Gw, 1e-8, 3.7).too_few_summits());
        assert!(ContactCheck::at(s, Contact::Gw, 1e-8, 4.0).too_few_summits());
        let far = ContactCheck::at(s, Contact::Gw, 1e-8, 38.5);
        assert_eq!(
            (far.area_fraction, far.summits_in_contact),
            (Some(0.0), Some(0.0))
        );
        let sphere = ContactCheck::at(s, Contact::Sphere, 1e-8, -10.0);
        assert!(!sphere.past_area_limit() && !sphere.too_few_summits());
    }
}
