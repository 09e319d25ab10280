//! The interface force and its potential, in units of F_s (force) and F_s sigma (energy):
//! F_s = A_n K for the GW ensemble, K sqrt(R) sigma^1.5 for the sphere (see `scene`).
//!
//! Rough surface (GW ensemble, MODEL.md section 4), positive = repulsive:
//! ```text
//! f_load(h)   = A0 R0^-1/2 I_1.5(h) - (8/3) pi A0 B0 G(h)
//! P(h)        = 2 pi A0 B0 I_0(h)                  (pull-off of all contacting asperities)
//! f_unload(h) = f_load(h) - P(h)
//! E_load(h)   = integral_h^inf f_load = A0 R0^-1/2 I_2.5(h)/2.5 - (8/3) pi A0 B0 Psi(h)
//! E_unload(h) = E_load(h) - 2 pi A0 B0 I_1(h)
//! ```
//! Smooth sphere of radius R (validation, MODEL.md section 7), delta = -h sigma:
//! ```text
//! F_load = K sqrt(R) delta^1.5 - (8/3) pi R gamma g(|h|),   pull-off 2 pi R gamma while delta > 0
//! ```
//! Work done on the slider from a to b is E(a) - E(b).
//!
//! The GW force is read from [`Table`]s on [-40, 40] (built once per surface);
//! outside it the asymptotic series of [`crate::gw`] are evaluated directly.
//! The energy tables are built only when asked for (the exact solution, a trace).

use crate::gw::{self, ASYMPTOTIC_H, Adhesion};
use crate::quadrature::{composite, gl8};
use crate::table::{Grid, Table};
use rayon::prelude::*;
use std::sync::OnceLock;

/// The grid of every GW table: pieces of width 0.5, degree 13.
pub const TABLE_GRID: Grid = Grid {
    lo: -ASYMPTOTIC_H,
    hi: ASYMPTOTIC_H,
    pieces: 160,
    degree: 13,
};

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

/// The force law of one scene.
#[derive(Debug, Clone)]
pub struct ForceLaw {
    pub contact: Contact,
    pub coef: Coefficients,
    /// GW only: f_load and f_unload tables (f_unload absent without adhesion).
    tables: Option<(Table, Option<Table>)>,
}

/// Values of a universal GW integral at the table nodes, computed once per process.
fn node_values(cell: &'static OnceLock<Vec<f64>>, n: f64) -> &'static [f64] {
    cell.get_or_init(|| {
        TABLE_GRID
            .nodes()
            .par_iter()
            .map(|&h| gw::i_n(n, h))
            .collect()
    })
}

fn nodes_i0() -> &'static [f64] {
    static C: OnceLock<Vec<f64>> = OnceLock::new();
    node_values(&C, 0.0)
}
fn nodes_i1() -> &'static [f64] {
    static C: OnceLock<Vec<f64>> = OnceLock::new();
    node_values(&C, 1.0)
}
fn nodes_i15() -> &'static [f64] {
    static C: OnceLock<Vec<f64>> = OnceLock::new();
    node_values(&C, 1.5)
}
fn nodes_i25() -> &'static [f64] {
    static C: OnceLock<Vec<f64>> = OnceLock::new();
    node_values(&C, 2.5)
}

/// Values of an eps0-dependent convolution at the table nodes.
fn conv_nodes(f: impl Fn(f64) -> f64 + Sync) -> Vec<f64> {
    TABLE_GRID.nodes().par_iter().map(|&h| f(h)).collect()
}

/// The load and unload tables of a GW quantity
/// `hertz * I_n / n_div - adhesion * conv + (unload only) - pull_off * I_pull`,
/// from the universal node values of I_n and I_pull; no unload table without adhesion.
fn gw_tables(
    c: &Coefficients,
    i_n: &[f64],
    n_div: f64,
    conv: impl Fn(&Adhesion, f64) -> f64 + Sync,
    i_pull: &[f64],
) -> (Table, Option<Table>) {
    let hertz: Vec<f64> = i_n.iter().map(|i| c.hertz * i / n_div).collect();
    let Some(adh) = c.kernel else {
        return (Table::from_values(TABLE_GRID, &hertz), None);
    };
    let conv = conv_nodes(|h| conv(&adh, h));
    let load: Vec<f64> = hertz
        .iter()
        .zip(&conv)
        .map(|(hz, g)| hz - c.adhesion * g)
        .collect();
    let unload: Vec<f64> = load
        .iter()
        .zip(i_pull)
        .map(|(f, i)| f - c.pull_off * i)
        .collect();
    (
        Table::from_values(TABLE_GRID, &load),
        Some(Table::from_values(TABLE_GRID, &unload)),
    )
}

impl ForceLaw {
    /// Builds the force law (and, for GW, its tables).
    pub fn new(contact: Contact, coef: Coefficients) -> ForceLaw {
        let tables = (contact == Contact::Gw).then(|| {
            // f_load = hertz I_1.5 - adhesion G,  f_unload = f_load - pull_off I_0
            gw_tables(&coef, nodes_i15(), 1.0, |adh, h| adh.big_g(h), nodes_i0())
        });
        ForceLaw {
            contact,
            coef,
            tables,
        }
    }

    /// f_load(h).
    #[inline]
    pub fn load(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, _)) if t.covers(h) => t.eval(h),
            _ => self.load_direct(h),
        }
    }

    /// f_unload(h) = f_load(h) - P(h).
    #[inline]
    pub fn unload(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, None)) if t.covers(h) => t.eval(h),
            Some((_, Some(t))) if t.covers(h) => t.eval(h),
            _ => self.load_direct(h) - self.pull_off_direct(h),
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

    /// integral_a^b f(h, branch) dh (a <= b): exact on the table's polynomial
    /// pieces, Gauss-Legendre (8 points, panels graded as |h|/8) on the
    /// asymptotic sides; the closed antiderivative for the sphere.
    pub fn work(&self, a: f64, b: f64, branch: Branch) -> f64 {
        let table = match (&self.tables, branch) {
            (None, _) => {
                let e = |h| match branch {
                    Branch::Load => self.energy_load_direct(h),
                    Branch::Unload => self.energy_load_direct(h) - self.pull_off_work_direct(h),
                };
                return e(a) - e(b);
            }
            (Some((_, Some(u))), Branch::Unload) => u,
            (Some((t, _)), _) => t,
        };
        let (lo, hi) = table.range();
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
        outside(a, b.min(lo)) + table.integral(a.max(lo), b.min(hi)) + outside(a.max(hi), b)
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

    /// The potential of this force law: tables for GW, closed forms for the sphere.
    pub fn energy(&self) -> Energy {
        let tables = (self.contact == Contact::Gw).then(|| {
            // E_load = hertz I_2.5 / 2.5 - adhesion Psi,  E_unload = E_load - pull_off I_1
            gw_tables(
                &self.coef,
                nodes_i25(),
                2.5,
                |adh, h| adh.psi(h),
                nodes_i1(),
            )
        });
        Energy {
            law: self.clone(),
            tables,
        }
    }
}

/// The potentials E_load, E_unload of a force law (work from a to b is E(a) - E(b)).
#[derive(Debug, Clone)]
pub struct Energy {
    law: ForceLaw,
    tables: Option<(Table, Option<Table>)>,
}

impl Energy {
    /// E on `branch` and dE/dh (= -f).
    pub fn eval(&self, h: f64, branch: Branch) -> (f64, f64) {
        if let Some((load, unload)) = &self.tables {
            let table = match (branch, unload) {
                (Branch::Unload, Some(u)) => u,
                _ => load,
            };
            if table.covers(h) {
                return table.eval_with_derivative(h);
            }
        }
        let law = &self.law;
        let mut e = law.energy_load_direct(h);
        let mut f = law.load_direct(h);
        if branch == Branch::Unload {
            e -= law.pull_off_work_direct(h);
            f -= law.pull_off_direct(h);
        }
        (e, -f)
    }
}
