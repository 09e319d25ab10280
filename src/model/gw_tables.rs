//! The Chebyshev tables of the GW force and potential, built once per surface.
//!
//! ```text
//! force:     f_load = hertz I_1.5       - adhesion G,    f_unload = f_load - pull_off I_0
//! potential: E_load = hertz I_2.5 / 2.5 - adhesion Psi,  E_unload = E_load - pull_off I_1
//! ```
//! on [`TABLE_GRID`] (h in [-40, 40], pieces of width 0.5, degree 13). The
//! universal integrals I_n are computed at the nodes once per process; the
//! eps0-dependent convolutions G and Psi once per table, in parallel.

use super::chebyshev::{ChebyshevTable, Grid};
use super::force::Coefficients;
use super::gw::{self, ASYMPTOTIC_H, Adhesion};
use rayon::prelude::*;
use std::sync::OnceLock;

/// The grid of every GW table: pieces of width 0.5, degree 13.
pub const TABLE_GRID: Grid = Grid {
    lo: -ASYMPTOTIC_H,
    hi: ASYMPTOTIC_H,
    pieces: 160,
    degree: 13,
};

/// A loading-branch table and, with adhesion, an unloading one.
pub type LoadUnload = (ChebyshevTable, Option<ChebyshevTable>);

/// Values of a universal GW integral at the table nodes, computed once per process.
///
/// Not `get_or_init`: the values are computed with rayon, and a rayon worker
/// blocked in `get_or_init` (or one that, while waiting for its own parallel
/// build, is handed a task asking for the same cell) deadlocks. A thread that
/// finds the cell empty computes the values itself; the first to finish keeps
/// them (all copies are identical: the computation is deterministic).
fn node_values(cell: &'static OnceLock<Vec<f64>>, n: f64) -> &'static [f64] {
    if let Some(v) = cell.get() {
        return v;
    }
    let values = TABLE_GRID
        .nodes()
        .par_iter()
        .map(|&h| gw::i_n(n, h))
        .collect();
    let _ = cell.set(values);
    cell.get().expect("the cell was set just above")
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

/// The tables of f_load and f_unload.
pub fn force(c: &Coefficients) -> LoadUnload {
    tables(c, nodes_i15(), 1.0, |adh, h| adh.big_g(h), nodes_i0())
}

/// The tables of E_load and E_unload.
pub fn potential(c: &Coefficients) -> LoadUnload {
    tables(c, nodes_i25(), 2.5, |adh, h| adh.psi(h), nodes_i1())
}

/// The load and unload tables of a GW quantity
/// `hertz * I_n / n_div - adhesion * conv + (unload only) - pull_off * I_pull`,
/// from the universal node values of I_n and I_pull; no unload table without adhesion.
fn tables(
    c: &Coefficients,
    i_n: &[f64],
    n_div: f64,
    conv: impl Fn(&Adhesion, f64) -> f64 + Sync,
    i_pull: &[f64],
) -> LoadUnload {
    let hertz: Vec<f64> = i_n.iter().map(|i| c.hertz * i / n_div).collect();
    let Some(adh) = c.kernel else {
        return (ChebyshevTable::from_values(TABLE_GRID, &hertz), None);
    };
    let conv: Vec<f64> = TABLE_GRID
        .nodes()
        .par_iter()
        .map(|&h| conv(&adh, h))
        .collect();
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
        ChebyshevTable::from_values(TABLE_GRID, &load),
        Some(ChebyshevTable::from_values(TABLE_GRID, &unload)),
    )
}
