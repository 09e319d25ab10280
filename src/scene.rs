//! A validated impact scene (SI in, dimensionless out).
//!
//! ```text
//! m d'' = F_s f(h, branch) - F_p - c d'          (MODEL.md section 5, plus optional terms)
//! t_s = sqrt(m sigma / F_s),  v_s = sigma / t_s,  tau = t / t_s,  V = v / v_s
//! h'' = f(h, branch) - p - c_d h',   p = F_p / F_s,  c_d = c v_s / F_s
//! F_s = A_n K (GW ensemble), K sqrt(R) sigma^1.5 (smooth sphere)
//! ```
//! F_p (preload, towards the disk) and c (viscous damping) are optional scene
//! terms; absent terms are never evaluated. Defaults (MODEL.md section 9) are
//! assumptions, printed with every table output.

use crate::error::{Error, Result, in_range, positive, show};
use crate::force::{Coefficients, Contact, ForceLaw};
use crate::gw::{self, Adhesion};
use crate::surface::Surface;
use std::f64::consts::PI;

/// Default slider mass [kg] (a pico slider).
pub const DEFAULT_MASS: f64 = 1.6e-6;
/// Default nominal contact area [m^2] (a 100 um square pad).
pub const DEFAULT_AREA: f64 = 1e-8;
/// Default start gap [m] (flying height for 1 Tbit/in^2).
pub const DEFAULT_START_GAP: f64 = 6.5e-9;
/// Default limit on reversals before a run is called captured.
pub const DEFAULT_MAX_REVERSALS: u32 = 1000;
/// Default limit on simulated time [s].
pub const DEFAULT_MAX_TIME: f64 = 1e-3;
/// A start gap is "inside contact" when more than this fraction of summits touch.
pub const MAX_START_CONTACT_FRACTION: f64 = 1e-3;
/// The h0 at which that fraction touches: I_0(h) = 1e-3 (pinned by a test below).
pub const MIN_START_H0: f64 = 3.090232306167813;

/// The time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Dormand-Prince 5(4), adaptive.
    Dopri5,
    /// Dormand-Prince 8(5,3), adaptive.
    Dop853,
    /// Classical Runge-Kutta 4, fixed step.
    Rk4,
}

impl std::str::FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Method> {
        match s {
            "dopri5" => Ok(Method::Dopri5),
            "dop853" => Ok(Method::Dop853),
            "rk4" => Ok(Method::Rk4),
            _ => Err(Error::invalid("solver", s, "must be dopri5, dop853 or rk4")),
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
            Method::Rk4 => "rk4",
        })
    }
}

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solver {
    pub method: Method,
    /// relative tolerance (adaptive methods)
    pub rtol: f64,
    /// absolute tolerance, dimensionless (h and V)
    pub atol: f64,
    /// fixed step in units of t_s (rk4 only)
    pub step: f64,
}

impl Default for Solver {
    /// Dop853 at rtol = 1e-12, atol = 1e-14: the cheapest setting that keeps
    /// |e - e_exact| below 1e-9 over a 3 x 3000-speed scan (README, work-precision).
    fn default() -> Self {
        Solver {
            method: Method::Dop853,
            rtol: 1e-12,
            atol: 1e-14,
            step: 0.05,
        }
    }
}

/// Optional physics terms.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Terms {
    /// viscous damping c [N s/m] (rate-dependent: no exact solution)
    pub damping: Option<f64>,
    /// constant force towards the disk [N]
    pub preload: Option<f64>,
}

/// Everything one impact needs, in SI units, validated by [`Scene::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub surface: Surface,
    /// slider mass [kg]
    pub mass: f64,
    /// nominal contact area [m^2]
    pub area: f64,
    /// start (and rebound) gap d0 [m]
    pub start_gap: f64,
    /// impact speed v_in > 0 [m/s]
    pub velocity: f64,
    pub contact: Contact,
    /// false drops the adhesion and the pull-off (as gamma = 0)
    pub adhesion: bool,
    pub terms: Terms,
    pub solver: Solver,
    pub max_reversals: u32,
    /// limit on simulated time [s]
    pub max_time: f64,
}

/// Scene inputs before validation; `Default` gives MODEL.md's defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneSpec {
    pub mass: f64,
    pub area: f64,
    pub start_gap: f64,
    pub velocity: f64,
    pub contact: Contact,
    pub adhesion: bool,
    pub terms: Terms,
    pub solver: Solver,
    pub max_reversals: u32,
    pub max_time: f64,
}

impl Default for SceneSpec {
    fn default() -> Self {
        SceneSpec {
            mass: DEFAULT_MASS,
            area: DEFAULT_AREA,
            start_gap: DEFAULT_START_GAP,
            velocity: 0.05,
            contact: Contact::Gw,
            adhesion: true,
            terms: Terms::default(),
            solver: Solver::default(),
            max_reversals: DEFAULT_MAX_REVERSALS,
            max_time: DEFAULT_MAX_TIME,
        }
    }
}

impl SceneSpec {
    /// The same settings at impact speed `v`.
    pub fn with_velocity(&self, v: f64) -> SceneSpec {
        SceneSpec {
            velocity: v,
            ..self.clone()
        }
    }
}

/// The scene in the units the integrator works in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimless {
    /// start gap h0 = d0 / sigma
    pub h0: f64,
    /// impact speed V_in = v_in / v_s
    pub v_in: f64,
    /// preload p = F_p / (A_n K), 0 when absent
    pub preload: f64,
    /// damping c_d = c v_s / (A_n K), `None` when absent
    pub damping: Option<f64>,
    /// time limit in units of t_s
    pub max_time: f64,
}

impl Scene {
    /// Validates `spec` for `surface`.
    pub fn new(surface: &Surface, spec: &SceneSpec) -> Result<Scene> {
        surface.validate()?;
        // Physical ranges, wide enough for any slider and pad, narrow enough that
        // the dimensionless scene stays representable.
        in_range("mass", spec.mass, 1e-12, 1.0, "kg")?;
        in_range("area", spec.area, 1e-14, 1e-2, "m^2")?;
        in_range("start-gap", spec.start_gap, 1e-12, 1e-5, "m")?;
        positive("velocity", spec.velocity)?;
        in_range(
            "velocity",
            spec.velocity,
            0.0,
            crate::sweep::MAX_VELOCITY,
            "m/s",
        )?;
        positive("max-time", spec.max_time)?;
        in_range("max-time", spec.max_time, 0.0, 10.0, "s")?;
        if !(1..=1_000_000_000).contains(&spec.max_reversals) {
            return Err(Error::invalid(
                "max-reversals",
                spec.max_reversals,
                "must be in [1, 1e9]",
            ));
        }
        let s = &spec.solver;
        for (name, v, lo) in [("rtol", s.rtol, 1e-14), ("atol", s.atol, 1e-16)] {
            if !(v >= lo && v < 1.0) {
                return Err(Error::invalid(
                    name,
                    show(v),
                    &format!("must be in [{lo:e}, 1)"),
                ));
            }
        }
        if s.method == Method::Rk4 {
            in_range("step", s.step, 1e-5, 10.0, "t_s")?;
        }
        if let Some(c) = spec.terms.damping {
            in_range("damping", c, 0.0, 1e3, "N s/m")?;
        }
        if let Some(p) = spec.terms.preload {
            in_range("preload", p, 0.0, 1e3, "N")?;
        }
        let h0 = spec.start_gap / surface.sigma;
        match spec.contact {
            Contact::Gw => {
                let touching = gw::i0_closed(h0);
                if touching > MAX_START_CONTACT_FRACTION {
                    return Err(Error::invalid(
                        "start-gap",
                        show(spec.start_gap),
                        &format!(
                            "inside contact: h0 = {h0:.3} sigma, {:.3}% of the summits touch (at most {}% allowed, i.e. start gap >= {:.3e} m)",
                            100.0 * touching,
                            100.0 * MAX_START_CONTACT_FRACTION,
                            MIN_START_H0 * surface.sigma
                        ),
                    ));
                }
            }
            Contact::Sphere => {} // any positive gap is outside contact
        }
        Ok(Scene {
            surface: surface.clone(),
            mass: spec.mass,
            area: spec.area,
            start_gap: spec.start_gap,
            velocity: spec.velocity,
            contact: spec.contact,
            adhesion: spec.adhesion && surface.gamma > 0.0,
            terms: spec.terms,
            solver: spec.solver,
            max_reversals: spec.max_reversals,
            max_time: spec.max_time,
        })
    }

    /// Force scale F_s [N]: A_n K for the GW ensemble; K sqrt(R) sigma^1.5 (one
    /// Hertz sphere pressed by sigma) for the sphere, so that its dimensionless
    /// force is O(1) too and the tolerances mean the same for both models.
    pub fn force_scale(&self) -> f64 {
        let s = &self.surface;
        match self.contact {
            Contact::Gw => self.area * s.k,
            Contact::Sphere => s.k * s.r.sqrt() * s.sigma.powf(1.5),
        }
    }

    /// Velocity scale v_s = sqrt(F_s sigma / m) [m/s].
    pub fn velocity_scale(&self) -> f64 {
        (self.force_scale() * self.surface.sigma / self.mass).sqrt()
    }

    /// Time scale t_s = sigma / v_s [s].
    pub fn time_scale(&self) -> f64 {
        self.surface.sigma / self.velocity_scale()
    }

    /// The dimensionless scene.
    pub fn dimless(&self) -> Dimless {
        let fs = self.force_scale();
        Dimless {
            h0: self.start_gap / self.surface.sigma,
            v_in: self.velocity / self.velocity_scale(),
            preload: self.terms.preload.map_or(0.0, |p| p / fs),
            damping: self.terms.damping.map(|c| c * self.velocity_scale() / fs),
            max_time: self.max_time / self.time_scale(),
        }
    }

    /// The coefficients of the force law of this scene (MODEL.md section 4).
    pub fn coefficients(&self) -> Coefficients {
        let s = &self.surface;
        let g = s.groups();
        let gamma = if self.adhesion { s.gamma } else { 0.0 };
        let kernel = (gamma > 0.0).then_some(Adhesion { eps0: g.eps0 });
        match self.contact {
            Contact::Gw => {
                let b0 = gamma / (s.k * s.sigma);
                Coefficients {
                    hertz: g.a0 / g.r0.sqrt(),
                    adhesion: 8.0 / 3.0 * PI * g.a0 * b0,
                    pull_off: 2.0 * PI * g.a0 * b0,
                    kernel,
                }
            }
            Contact::Sphere => {
                let fs = self.force_scale();
                Coefficients {
                    hertz: 1.0,
                    adhesion: 8.0 / 3.0 * PI * s.r * gamma / fs,
                    pull_off: 2.0 * PI * s.r * gamma / fs,
                    kernel,
                }
            }
        }
    }

    /// Builds the force law (tables included) for this scene.
    pub fn force_law(&self) -> ForceLaw {
        ForceLaw::new(self.contact, self.coefficients())
    }

    /// True when no rate-dependent term is present (the exact solution applies).
    pub fn is_conservative_between_reversals(&self) -> bool {
        self.terms.damping.is_none_or(|c| c == 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_start_h0_is_where_the_contact_fraction_is_reached() {
        assert!((gw::i0_closed(MIN_START_H0) / MAX_START_CONTACT_FRACTION - 1.0).abs() < 1e-13);
    }
}
