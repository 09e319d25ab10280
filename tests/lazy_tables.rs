//! The lazily built GW tables against the eager build they replaced.
//!
//! `eager` below is the former `gw_tables` build, kept here verbatim in its
//! arithmetic: every node value computed first (in parallel), then every
//! piece's Chebyshev coefficients from them. Each lazily built piece must carry
//! the very same bits, for the force and the potential tables of the three
//! built-in surfaces, with adhesion and without, and whatever the order in
//! which the pieces are first touched.

use gwimpact::model::gw::tables::{self as gw_tables, TABLE_LAYOUT};
use gwimpact::model::gw::{self, big_g, psi};
use gwimpact::model::summit::Adhesion;
use gwimpact::model::{Coefficients, Contact};
use gwimpact::numerics::chebyshev::ChebyshevTable;
use gwimpact::{Scene, SceneSpec, builtin_surfaces};
use rayon::prelude::*;
use std::f64::consts::PI;

/// All nodes of the table grid, piece by piece (the former `Grid::nodes`).
fn nodes() -> Vec<f64> {
    let g = TABLE_LAYOUT;
    let w = (g.hi - g.lo) / g.pieces as f64;
    let m = g.degree + 1;
    let mut out = Vec::with_capacity(g.pieces * m);
    for i in 0..g.pieces {
        let mid = g.lo + (i as f64 + 0.5) * w;
        for j in 0..m {
            let t = (PI * (j as f64 + 0.5) / m as f64).cos();
            out.push(mid + 0.5 * w * t);
        }
    }
    out
}

/// Monomial coefficients of T_0..T_d (the former `chebyshev_monomials`).
fn chebyshev_monomials(d: usize) -> Vec<Vec<f64>> {
    let mut basis = vec![vec![0.0; d + 1]; d + 1];
    basis[0][0] = 1.0;
    basis[1][1] = 1.0;
    for k in 2..=d {
        for p in 0..=d {
            let shifted = if p > 0 {
                2.0 * basis[k - 1][p - 1]
            } else {
                0.0
            };
            basis[k][p] = shifted - basis[k - 2][p];
        }
    }
    basis
}

/// The coefficients of every piece from the values at every node (the former
/// `ChebyshevTable::from_values`).
fn from_values(values: &[f64]) -> Vec<f64> {
    let g = TABLE_LAYOUT;
    let m = g.degree + 1;
    let basis = chebyshev_monomials(g.degree);
    let mut coeffs = vec![0.0; g.pieces * m];
    for i in 0..g.pieces {
        let f = &values[i * m..(i + 1) * m];
        for (k, basis_k) in basis.iter().enumerate() {
            let mut a: f64 = f
                .iter()
                .enumerate()
                .map(|(j, fj)| fj * (PI * k as f64 * (j as f64 + 0.5) / m as f64).cos())
                .sum::<f64>()
                * 2.0
                / m as f64;
            if k == 0 {
                a *= 0.5;
            }
            for (p, b) in basis_k.iter().enumerate() {
                coeffs[i * m + p] += a * b;
            }
        }
    }
    coeffs
}

/// The former eager `gw_tables::tables`: load and (with adhesion) unload coefficients.
fn eager(
    c: &Coefficients,
    n: f64,
    n_div: f64,
    conv: fn(&Adhesion, f64) -> f64,
    n_pull: f64,
) -> (Vec<f64>, Option<Vec<f64>>) {
    let nodes = nodes();
    let i_n: Vec<f64> = nodes.par_iter().map(|&h| gw::i_n(n, h)).collect();
    let i_pull: Vec<f64> = nodes.par_iter().map(|&h| gw::i_n(n_pull, h)).collect();
    let hertz: Vec<f64> = i_n.iter().map(|i| c.hertz * i / n_div).collect();
    let Some(adh) = c.kernel else {
        return (from_values(&hertz), None);
    };
    let conv: Vec<f64> = nodes.par_iter().map(|&h| conv(&adh, h)).collect();
    let load: Vec<f64> = hertz
        .iter()
        .zip(&conv)
        .map(|(hz, g)| hz - c.adhesion * g)
        .collect();
    let unload: Vec<f64> = load
        .iter()
        .zip(&i_pull)
        .map(|(f, i)| f - c.pull_off * i)
        .collect();
    (from_values(&load), Some(from_values(&unload)))
}

/// Every piece of `lazy`, touched in `order`, equals `eager` bit for bit.
fn assert_same_bits(what: &str, lazy: &ChebyshevTable, eager: &[f64], order: &[usize]) {
    let m = TABLE_LAYOUT.degree + 1;
    for &i in order {
        let got = lazy.piece(i);
        let want = &eager[i * m..(i + 1) * m];
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            assert_eq!(
                g.to_bits(),
                w.to_bits(),
                "{what}: piece {i} coefficient {k}: lazy {g:e}, eager {w:e}"
            );
        }
    }
}

/// The coefficients of the default GW scene of each built-in surface, with adhesion and without.
fn coefficients() -> Vec<(String, Coefficients)> {
    let mut out = Vec::new();
    for s in builtin_surfaces() {
        for adhesion in [true, false] {
            let spec = SceneSpec {
                adhesion,
                ..SceneSpec::default()
            };
            let scene = Scene::new(&s, &spec).unwrap();
            assert_eq!(scene.elastic().contact, Contact::Gw);
            out.push((
                format!("{} adhesion {adhesion}", s.name),
                scene.elastic().coef,
            ));
        }
    }
    out
}

/// Pieces in an order that is neither ascending nor descending (a stride
/// coprime to the number of pieces).
fn scrambled() -> Vec<usize> {
    let n = TABLE_LAYOUT.pieces;
    (0..n).map(|k| (k * 37 + 11) % n).collect()
}

#[test]
fn lazy_pieces_are_bit_identical_to_the_eager_build() {
    let ascending: Vec<usize> = (0..TABLE_LAYOUT.pieces).collect();
    for (name, c) in coefficients() {
        let adhesion = c.kernel.is_some();
        let kinds: [(&str, gw_tables::LoadUnload, _); 2] = [
            (
                "force",
                gw_tables::force(&c),
                eager(&c, 1.5, 1.0, big_g, 0.0),
            ),
            (
                "potential",
                gw_tables::potential(&c),
                eager(&c, 2.5, 2.5, psi, 1.0),
            ),
        ];
        for (kind, (load, unload), (e_load, e_unload)) in kinds {
            // The unload table first and in a scrambled order: its pieces share
            // the cached convolution with the load table.
            assert_eq!(unload.is_some(), adhesion, "{name} {kind}");
            assert_eq!(e_unload.is_some(), adhesion);
            if let (Some(u), Some(e_u)) = (&unload, &e_unload) {
                assert_same_bits(&format!("{name} {kind} unload"), u, e_u, &scrambled());
            }
            assert_same_bits(&format!("{name} {kind} load"), &load, &e_load, &ascending);
        }
    }
}

#[test]
fn pieces_built_concurrently_are_the_same() {
    // Four threads touch the pieces of one table pair at once, two by two in
    // the same order (so that they share the nodes of each piece, as the
    // workers of a sweep do); every thread sees the eager coefficients.
    let (name, c) = coefficients().swap_remove(0);
    let (load, unload) = gw_tables::force(&c);
    let unload = unload.expect("adhesion");
    let (e_load, e_unload) = eager(&c, 1.5, 1.0, big_g, 0.0);
    let e_unload = e_unload.expect("adhesion");
    let orders = [(0..TABLE_LAYOUT.pieces).rev().collect(), scrambled()];
    std::thread::scope(|s| {
        for t in 0..4 {
            let order: &Vec<usize> = &orders[t % 2];
            let (load, unload, e_load, e_unload, name) =
                (&load, &unload, &e_load, &e_unload, &name);
            s.spawn(move || {
                let what = format!("{name} thread {t}");
                assert_same_bits(&what, load, e_load, order);
                assert_same_bits(&what, unload, e_unload, order);
            });
        }
    });
}
