//! The potentials of the paper's law (docs/MODEL.md section 6, the exact solution):
//!
//! ```text
//! E_load(h)   = integral_h^inf f_load  = A0 R0^-1/2 I_2.5(h)/2.5 - (8/3) pi A0 B0 Psi(h)
//! E_unload(h) = integral_h^inf f_unload = E_load(h) - 2 pi A0 B0 I_1(h)  [- coef I_1(h - t_m0), the meniscus]
//! ```
//! Work done on the slider from a to b is E(a) - E(b). GW potentials are read
//! from their own Chebyshev tables (built from Psi and I_2.5, I_1, not from the
//! force tables, so the exact solution shares no table with the ODE); outside
//! the tables and for the sphere, from the closed forms of [`Elastic`].

use super::elastic::Elastic;
use super::elastic::branch_table;
use super::law::{Branch, Contact};
use crate::model::gw::integrals as gw;
use crate::model::gw::tables::{self as gw_tables, LoadUnload};
use crate::numerics::chebyshev::ChebyshevTable;
use std::sync::Arc;

/// Where the sign of f - p is certain on both branches, p a constant force
/// towards the disk (the slope of a linear potential p h beside the law).
#[derive(Debug, Clone, Copy)]
pub struct CertainSign {
    /// f - p > 0 for every h <= this
    pub repulsive_below: f64,
    /// f - p <= 0 for every h >= this (infinite when nowhere)
    pub attractive_above: f64,
    /// f - p = 0 above `attractive_above` (no force and p = 0 there)
    pub flat_above: bool,
}

/// The potentials E_load, E_unload of a force law.
#[derive(Debug, Clone)]
pub struct Energy {
    law: Arc<Elastic>,
    tables: Option<LoadUnload>,
}

impl Energy {
    /// The potential of `law`: tables for GW (built here), closed forms for the sphere.
    pub fn new(law: Arc<Elastic>) -> Energy {
        let tables = (law.contact == Contact::Gw).then(|| gw_tables::potential(&law.coef));
        Energy { law, tables }
    }

    /// The table of E on `branch` (GW only; the load table serves both
    /// branches without adhesion). [`Energy::eval`] reads it where it covers h.
    pub fn table(&self, branch: Branch) -> Option<&ChebyshevTable> {
        branch_table(&self.tables, branch)
    }

    /// The stretches where the sign of f - p is certain on both branches
    /// ([`Elastic::repulsive_below`], [`Elastic::attractive_above_0`]).
    pub fn certain_sign(&self, p: f64) -> CertainSign {
        let above = self.law.attractive_above_0(p);
        CertainSign {
            repulsive_below: self.law.repulsive_below(p),
            attractive_above: above.map_or(f64::INFINITY, |_| 0.0),
            flat_above: above == Some(false),
        }
    }

    /// A bound on |f - p| for h >= `lo` on both branches ([`Elastic::force_bound`]).
    pub fn force_bound(&self, lo: f64, p: f64) -> f64 {
        self.law.force_bound(lo, p)
    }

    /// E on `branch` and dE/dh (= -f): from the table, else from the closed
    /// forms (deep in contact the series, not a far table: the exact solution
    /// is the reference, and where the stored energy is large against the
    /// kinetic one it needs the series' last bits, tests/exact_fast.rs).
    pub fn eval(&self, h: f64, branch: Branch) -> (f64, f64) {
        if let Some(table) = self.table(branch)
            && table.covers(h)
        {
            return table.eval_with_derivative(h);
        }
        let mut f = self.law.load_direct(h);
        if branch == Branch::Unload {
            f -= self.law.hold_direct(h);
        }
        (self.direct(h, branch), -f)
    }

    /// E on `branch` from the closed forms (outside the table, and the
    /// sphere's everywhere).
    fn direct(&self, h: f64, branch: Branch) -> f64 {
        let mut e = self.law.energy_load_direct(h);
        if branch == Branch::Unload {
            e -= self.law.hold_work_direct(h);
        }
        e
    }

    /// Some(jump) when on loading the potential above its table never falls
    /// as h grows, E(x) <= E(y) for top <= x <= y (GW: I_2.5 is 0 there by
    /// definition, [`gw::i_n`], and Psi's series falls term by term,
    /// [`gw::psi_falls_from`]; E is 0 there without adhesion), with `jump`
    /// at least |E_table(top) - E_direct(top)|, the join's mismatch; None
    /// for the sphere (no table) or a series that may rise.
    pub fn rises_above_table(&self) -> Option<f64> {
        let table = self.table(Branch::Load)?;
        let top = table.range().1;
        let falls = self
            .law
            .coef
            .kernel
            .is_none_or(|adh| gw::psi_falls_from(&adh, top));
        let jump = (table.eval(top) - self.law.energy_load_direct(top)).abs();
        (falls && top >= gw::ASYMPTOTIC_H).then_some(2.0 * jump)
    }

    /// [`Energy::eval`]'s E, the same bits, without dE/dh where that costs
    /// its own evaluation (the closed forms' force series): for the values of
    /// E that a march or a check also reads from `eval`.
    pub fn eval_energy(&self, h: f64, branch: Branch) -> f64 {
        if let Some(table) = self.table(branch)
            && table.covers(h)
        {
            return table.eval_with_derivative(h).0;
        }
        self.direct(h, branch)
    }

    /// E on `branch` alone (what [`Energy::eval`] gives with dE/dh, and on
    /// the table its value sum alone): for a quadrature of a function of E,
    /// which needs no force.
    pub fn value(&self, h: f64, branch: Branch) -> f64 {
        if let Some(table) = self.table(branch)
            && table.covers(h)
        {
            return table.eval(h);
        }
        self.direct(h, branch)
    }
}
