//! The interface force and its potential, in units of F_s (force) and F_s sigma (energy):
//! F_s = A_n K for the GW ensemble, K sqrt(R) sigma^1.5 for the sphere (see `scene`).
//!
//! Rough surface (GW ensemble, docs/MODEL.md section 3), positive = repulsive:
//! ```text
//! f_load(h)   = A0 R0^-1/2 I_1.5(h) - (8/3) pi A0 B0 G(h)
//! P(h)        = 2 pi A0 B0 I_0(h)                  (pull-off of all contacting asperities)
//! f_unload(h) = f_load(h) - P(h)
//! E_load(h)   = integral_h^inf f_load = A0 R0^-1/2 I_2.5(h)/2.5 - (8/3) pi A0 B0 Psi(h)
//! E_unload(h) = E_load(h) - 2 pi A0 B0 I_1(h)
//! ```
//! Smooth sphere of radius R (validation, docs/MODEL.md section 3), delta = -h sigma:
//! ```text
//! F_load = K sqrt(R) delta^1.5 - (8/3) pi R gamma g(|h|),   pull-off 2 pi R gamma while delta > 0
//! ```
//! Work done on the slider from a to b is E(a) - E(b).
//!
//! The GW force is read from Chebyshev tables on [-40, 40] and, deep in
//! contact, on [-1000, -40] (per surface, each piece built on first use,
//! [`super::gw_tables`]); beyond them the asymptotic series of [`super::gw`]
//! are evaluated directly. The potential is [`super::energy`].
//! With elastic-plastic asperities the force also depends on the deepest
//! approach so far ([`ForceLaw::force_at`], `plastic_force.rs`).

use super::chebyshev::ChebyshevTable;
use super::gw::{self, Adhesion};
use super::gw_tables::{self, LoadUnload};
use super::plastic::Plastic;
use super::plastic_table::CorrectionTable;
use super::quadrature::{composite, gl8};
use std::sync::Arc;

/// Which branch of the force law acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// approaching (v < 0): f_load
    Load,
    /// separating (v > 0): f_unload = f_load - P
    Unload,
}

impl std::fmt::Display for Branch {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Branch::Load => "load",
            Branch::Unload => "unload",
        })
    }
}

/// The contact geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Greenwood-Williamson ensemble of asperities.
    Gw,
    /// One smooth sphere of the surface's summit radius R.
    Sphere,
}

impl std::fmt::Display for Contact {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Contact::Gw => "gw",
            Contact::Sphere => "sphere",
        })
    }
}

/// Dimensionless coefficients of the three terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Hertz: A0 R0^-1/2 (GW) or 1 (sphere, whose force scale is K sqrt(R) sigma^1.5)
    pub hertz: f64,
    /// adhesion: (8/3) pi A0 B0 (GW) or (8/3) pi R gamma / F_s (sphere)
    pub adhesion: f64,
    /// pull-off: 2 pi A0 B0 (GW) or 2 pi R gamma / F_s (sphere)
    pub pull_off: f64,
    /// eps / sigma; `None` when there is no adhesion (gamma = 0)
    pub kernel: Option<Adhesion>,
}

impl Coefficients {
    /// The GW ensemble's coefficients from the groups A0, R0, eps0 and B0 =
    /// gamma / (K sigma) (0: no adhesion).
    pub fn gw(a0: f64, r0: f64, b0: f64, eps0: f64) -> Coefficients {
        Coefficients {
            hertz: a0 / r0.sqrt(),
            adhesion: 8.0 / 3.0 * std::f64::consts::PI * a0 * b0,
            pull_off: 2.0 * std::f64::consts::PI * a0 * b0,
            kernel: (b0 > 0.0).then_some(Adhesion { eps0 }),
        }
    }
}

/// The force law of one scene.
#[derive(Debug, Clone)]
pub struct ForceLaw {
    /// the geometry the law belongs to
    pub contact: Contact,
    /// its dimensionless coefficients
    pub coef: Coefficients,
    /// GW only: f_load and f_unload tables (f_unload absent without adhesion).
    tables: Option<LoadUnload>,
    /// GW only: the same deep in contact ([`gw_tables::FAR_GRID`]).
    far: Option<LoadUnload>,
    /// the yielding asperity law (`None`: elastic; see `plastic_force`)
    plastic: Option<Plastic>,
    /// GW with a yielding law: the table of its correction, shared by clones
    correction: Option<Arc<CorrectionTable>>,
}

impl ForceLaw {
    /// The force law (for GW with its tables, whose pieces are built as they are used).
    pub fn new(contact: Contact, coef: Coefficients) -> ForceLaw {
        let tables = (contact == Contact::Gw).then(|| gw_tables::force(&coef));
        let far = (contact == Contact::Gw).then(|| gw_tables::force_far(&coef));
        ForceLaw {
            contact,
            coef,
            tables,
            far,
            plastic: None,
            correction: None,
        }
    }

    /// The same law with yielding asperities (`None`: elastic).
    pub fn with_plastic(self, plastic: Option<Plastic>) -> ForceLaw {
        let correction = plastic
            .filter(|_| self.contact == Contact::Gw)
            .map(|p| Arc::new(CorrectionTable::new(p, self.coef)));
        ForceLaw {
            plastic,
            correction,
            ..self
        }
    }

    /// The yielding asperity law, if any.
    pub fn plastic(&self) -> Option<&Plastic> {
        self.plastic.as_ref()
    }

    /// The table of the GW elastic-plastic correction, if the law has one.
    pub(super) fn correction_table(&self) -> Option<&CorrectionTable> {
        self.correction.as_deref()
    }

    /// f_load(h).
    #[inline]
    pub fn load(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, _)) if t.covers(h) => t.eval(h),
            _ => self.outside_tables(h, Branch::Load),
        }
    }

    /// f_unload(h) = f_load(h) - P(h).
    #[inline]
    pub fn unload(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, None)) if t.covers(h) => t.eval(h),
            Some((_, Some(t))) if t.covers(h) => t.eval(h),
            _ => self.outside_tables(h, Branch::Unload),
        }
    }

    /// The force beyond the main tables: from the far tables deep in
    /// contact, else from the closed forms.
    fn outside_tables(&self, h: f64, branch: Branch) -> f64 {
        match branch_table(&self.far, branch) {
            Some(t) if t.covers(h) => t.eval(h),
            _ => match branch {
                Branch::Load => self.load_direct(h),
                Branch::Unload => self.load_direct(h) - self.pull_off_direct(h),
            },
        }
    }

    /// The force on `branch`.
    #[inline]
    pub fn force(&self, h: f64, branch: Branch) -> f64 {
        match branch {
            Branch::Load => self.load(h),
            Branch::Unload => self.unload(h),
        }
    }

    /// integral_a^b f(h, branch) dh (a <= b): exact on the tables' polynomial
    /// pieces (main and far), Gauss-Legendre (8 points, panels graded as
    /// |h|/8) beyond them; the closed antiderivative for the sphere.
    pub fn work(&self, a: f64, b: f64, branch: Branch) -> f64 {
        let (Some(table), Some(far)) = (
            branch_table(&self.tables, branch),
            branch_table(&self.far, branch),
        ) else {
            let e = |h| match branch {
                Branch::Load => self.energy_load_direct(h),
                Branch::Unload => self.energy_load_direct(h) - self.pull_off_work_direct(h),
            };
            return e(a) - e(b);
        };
        let exact = |t: &ChebyshevTable| {
            let (lo, hi) = t.range();
            t.integral(a.max(lo), b.min(hi))
        };
        let (lo, hi) = (far.range().0, table.range().1);
        let outside = |x: f64, y: f64| {
            if y <= x {
                return 0.0;
            }
            composite(
                gl8(),
                x,
                y,
                |h| (h.abs() / 8.0).max(0.5),
                |h| self.force(h, branch),
            )
        };
        outside(a, b.min(lo)) + exact(far) + exact(table) + outside(a.max(hi), b)
    }

    /// f_load from its definition (quadrature or series for GW; closed form for the sphere).
    pub fn load_direct(&self, h: f64) -> f64 {
        let c = &self.coef;
        let adhesion =
            |big: fn(&Adhesion, f64) -> f64| c.kernel.map_or(0.0, |adh| c.adhesion * big(&adh, h));
        match self.contact {
            Contact::Gw => c.hertz * gw::i_n(1.5, h) - adhesion(Adhesion::big_g),
            Contact::Sphere => c.hertz * (-h).max(0.0).powf(1.5) - adhesion(|a, h| a.g(h.abs())),
        }
    }

    /// P(h) from its definition.
    pub fn pull_off_direct(&self, h: f64) -> f64 {
        if self.coef.kernel.is_none() {
            return 0.0;
        }
        match self.contact {
            Contact::Gw => self.coef.pull_off * gw::i0_closed(h),
            Contact::Sphere if h < 0.0 => self.coef.pull_off,
            Contact::Sphere => 0.0,
        }
    }

    /// E_load(h) = integral_h^inf f_load, from its closed form (quadrature for GW).
    pub fn energy_load_direct(&self, h: f64) -> f64 {
        let c = &self.coef;
        match self.contact {
            Contact::Gw => {
                c.hertz * gw::i_n(2.5, h) / 2.5 - c.kernel.map_or(0.0, |a| c.adhesion * a.psi(h))
            }
            Contact::Sphere => {
                // integral_h^inf g(|h'|) dh' = Lam(h) for h >= 0, 2 Gam(inf) - Lam(-h) below
                let psi = |a: Adhesion| {
                    if h >= 0.0 {
                        a.lam(h)
                    } else {
                        2.0 * a.gam_inf() - a.lam(-h)
                    }
                };
                c.hertz * (-h).max(0.0).powf(2.5) / 2.5
                    - c.kernel.map_or(0.0, |a| c.adhesion * psi(a))
            }
        }
    }

    /// integral_h^inf P = 2 pi A0 B0 I_1(h) (GW) or pull-off * max(0, -h) (sphere).
    pub fn pull_off_work_direct(&self, h: f64) -> f64 {
        if self.coef.kernel.is_none() {
            return 0.0;
        }
        match self.contact {
            Contact::Gw => self.coef.pull_off * gw::i_n(1.0, h),
            Contact::Sphere => self.coef.pull_off * (-h).max(0.0),
        }
    }

    /// True when the unloading branch differs from the loading one.
    pub fn has_pull_off(&self) -> bool {
        self.coef.kernel.is_some() && self.coef.pull_off > 0.0
    }
}

/// The table of `branch` in a load/unload pair (the load table serves both
/// without adhesion).
pub(super) fn branch_table(tables: &Option<LoadUnload>, branch: Branch) -> Option<&ChebyshevTable> {
    let (load, unload) = tables.as_ref()?;
    Some(match (branch, unload) {
        (Branch::Unload, Some(u)) => u,
        _ => load,
    })
}
