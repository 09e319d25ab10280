//! The Chebyshev tables of the GW force and potential, each piece built on first use.
//!
//! ```text
//! force:     f_load = hertz I_1.5       - adhesion G,    f_unload = f_load - pull_off I_0
//! potential: E_load = hertz I_2.5 / 2.5 - adhesion Psi,  E_unload = E_load - pull_off I_1
//! ```
//! With the lubricant meniscus the unload tables also hold its term, minus
//! coef I_0(h - t_m0) and minus coef I_1(h - t_m0) (docs/MODEL.md section
//! 13; node values from the closed forms, no quadrature), and they exist then
//! even without adhesion.
//! on [`TABLE_LAYOUT`] (h in [-40, 40], pieces of width 0.5, degree 13). A piece
//! is built from the values at its own 14 nodes, so a scene pays only for the
//! pieces its impacts visit (about 0.2 ms of quadrature each, twice that while
//! the universal integrals are not yet known) and the coefficients are the same
//! whatever the order of first use. Values at the nodes are cached node by
//! node: the universal integrals I_n once per process, the eps0-dependent
//! convolutions G and Psi once per table pair (shared by its load and unload
//! tables). Threads that need the same piece at once (a parallel sweep) share
//! its nodes; each computes its nodes by plain sequential code and never waits
//! on rayon work. Deep in contact, on [`FAR_LAYOUT`] (h in [-1000, -40], pieces
//! of width 8), far force tables interpolate the closed-form series, whose
//! node values cost no quadrature, so fast impacts read tables too.

use super::generated::universal as gw_universal;
use super::integrals::{self as gw, ASYMPTOTIC_H};
use crate::model::coefficients::Coefficients;
use crate::model::summit::Adhesion;
use crate::numerics::chebyshev::{ChebyshevTable, Layout};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// The number of pieces of every GW table.
const PIECES: usize = 160;

/// The nodes of each piece (degree + 1).
const NODES: usize = 14;

/// The grid of every GW table: pieces of width 0.5, degree 13.
pub const TABLE_LAYOUT: Layout = Layout {
    lo: -ASYMPTOTIC_H,
    hi: ASYMPTOTIC_H,
    pieces: PIECES,
    degree: NODES - 1,
};

/// The grid of the far tables, deep in contact where the closed forms are
/// asymptotic series: h in [-1000, -40], pieces of width 8, degree 13 (the
/// quantities are analytic there on the scale |h|: the nearest singularity,
/// near h = 0, is at least 40 away from a piece of half-width 4).
pub const FAR_LAYOUT: Layout = Layout {
    lo: -1000.0,
    hi: -ASYMPTOTIC_H,
    pieces: 120,
    degree: NODES - 1,
};

/// A loading-branch table and, with adhesion, an unloading one.
pub type LoadUnload = (ChebyshevTable, Option<ChebyshevTable>);

/// Values of one function at the nodes of [`TABLE_LAYOUT`], each computed on first use.
struct NodeCache([PieceNodes; PIECES]);

/// The values at the nodes of one piece, and the next node no thread has started.
struct PieceNodes {
    next: AtomicUsize,
    values: [OnceLock<f64>; NODES],
}

impl NodeCache {
    const fn new() -> NodeCache {
        NodeCache(
            [const {
                PieceNodes {
                    next: AtomicUsize::new(0),
                    values: [const { OnceLock::new() }; NODES],
                }
            }; PIECES],
        )
    }

    /// f at the nodes of piece i. Threads that need the same piece share it:
    /// each computes the next node no one has started, sequentially, until none
    /// is left, and then waits only for nodes that others are computing.
    fn piece(&self, i: usize, f: impl Fn(f64) -> f64) -> Vec<f64> {
        let p = &self.0[i];
        let nodes = TABLE_LAYOUT.piece_nodes(i);
        let value = |j: usize| *p.values[j].get_or_init(|| f(nodes[j]));
        loop {
            let j = p.next.fetch_add(1, Ordering::Relaxed);
            if j >= NODES {
                break;
            }
            value(j);
        }
        (0..NODES).map(value).collect()
    }
}

/// A universal GW integral I_n at the nodes, stored ([`gw_universal`]: the
/// values `gw::i_n` gives, generated once and checked bit for bit by a
/// unit test below), so no process pays their quadrature.
struct Universal {
    n: f64,
    values: &'static [f64; gw_universal::LEN],
}

impl Universal {
    /// I_n at the nodes of piece i.
    fn piece(&self, i: usize) -> Vec<f64> {
        self.values[i * NODES..(i + 1) * NODES].to_vec()
    }
}

const _: () = assert!(gw_universal::LEN == PIECES * NODES, "one value per node");

static I0: Universal = Universal {
    n: 0.0,
    values: &gw_universal::I0,
};
static I1: Universal = Universal {
    n: 1.0,
    values: &gw_universal::I1,
};
static I15: Universal = Universal {
    n: 1.5,
    values: &gw_universal::I15,
};
static I25: Universal = Universal {
    n: 2.5,
    values: &gw_universal::I25,
};

/// The tables of f_load and f_unload.
pub fn force(c: &Coefficients) -> LoadUnload {
    tables(c, FORCE)
}

/// The tables of E_load and E_unload.
pub fn potential(c: &Coefficients) -> LoadUnload {
    tables(c, POTENTIAL)
}

/// The far tables ([`FAR_LAYOUT`]) of f_load and f_unload.
pub fn force_far(c: &Coefficients) -> LoadUnload {
    far_tables(c, FORCE)
}

/// The quantity of the force tables.
const FORCE: Quantity = Quantity {
    i_n: &I15,
    n_div: 1.0,
    conv: gw::big_g,
    i_pull: &I0,
};

/// The quantity of the potential tables.
const POTENTIAL: Quantity = Quantity {
    i_n: &I25,
    n_div: 2.5,
    conv: gw::psi,
    i_pull: &I1,
};

/// The far tables of a quantity: node values from its closed forms (the
/// series of [`gw`]), each piece built on first use.
fn far_tables(c: &Coefficients, q: Quantity) -> LoadUnload {
    let c = *c;
    let value = move |h: f64, unload: bool| {
        let mut v = c.hertz * gw::i_n(q.i_n.n, h) / q.n_div;
        if let Some(a) = c.kernel {
            v -= c.adhesion * (q.conv)(&a, h);
            if unload {
                v -= c.pull_off * gw::i_n(q.i_pull.n, h);
            }
        }
        if unload {
            v -= meniscus(&c, q, h);
        }
        v
    };
    let table = move |unload: bool| {
        ChebyshevTable::new(FAR_LAYOUT, move |i| {
            let nodes = FAR_LAYOUT.piece_nodes(i);
            nodes.into_iter().map(|h| value(h, unload)).collect()
        })
    };
    (table(false), c.has_unload().then(|| table(true)))
}

/// The meniscus's term of a quantity at h: coef I_0(h - t_m0) (force) or coef
/// I_1(h - t_m0) (potential); 0 without the meniscus.
fn meniscus(c: &Coefficients, q: Quantity, h: f64) -> f64 {
    c.meniscus.map_or(0.0, |m| {
        let x = h - m.reach;
        let i = if q.i_pull.n == 0.0 {
            gw::i0_closed(x)
        } else {
            gw::i_n(q.i_pull.n, x)
        };
        m.coef * i
    })
}

/// A GW quantity `hertz * I_n / n_div - adhesion * conv + (unload only) - pull_off * I_pull`.
#[derive(Clone, Copy)]
struct Quantity {
    i_n: &'static Universal,
    n_div: f64,
    conv: fn(&Adhesion, f64) -> f64,
    i_pull: &'static Universal,
}

/// The per-piece node values of a quantity for one set of coefficients.
struct Values {
    c: Coefficients,
    q: Quantity,
    /// the convolution at the nodes (unused without adhesion), shared by every law of the same eps0
    conv: Arc<NodeCache>,
}

impl Values {
    /// hertz * I_n / n_div at the nodes of piece i.
    fn hertz(&self, i: usize) -> Vec<f64> {
        let (c, q) = (&self.c, &self.q);
        q.i_n
            .piece(i)
            .iter()
            .map(|v| c.hertz * v / q.n_div)
            .collect()
    }

    /// The loading branch at the nodes of piece i: hertz - adhesion * conv.
    fn load(&self, i: usize, adh: Adhesion) -> Vec<f64> {
        let conv = self.conv.piece(i, |h| (self.q.conv)(&adh, h));
        let adhesion = self.c.adhesion;
        self.hertz(i)
            .iter()
            .zip(conv)
            .map(|(hz, g)| hz - adhesion * g)
            .collect()
    }

    /// The unloading branch at the nodes of piece i: load - pull_off * I_pull
    /// (with adhesion) - the meniscus's term (with it).
    fn unload(&self, i: usize, adh: Option<Adhesion>) -> Vec<f64> {
        let pull_off = self.c.pull_off;
        let mut v: Vec<f64> = match adh {
            Some(adh) => self
                .load(i, adh)
                .iter()
                .zip(self.q.i_pull.piece(i))
                .map(|(f, v)| f - pull_off * v)
                .collect(),
            None => self.hertz(i),
        };
        if self.c.meniscus.is_some() {
            for (v, h) in v.iter_mut().zip(TABLE_LAYOUT.piece_nodes(i)) {
                *v -= meniscus(&self.c, self.q, h);
            }
        }
        v
    }
}

/// The load and unload tables of a GW quantity; no unload table without
/// adhesion and meniscus.
fn tables(c: &Coefficients, q: Quantity) -> LoadUnload {
    let values = Arc::new(Values {
        c: *c,
        q,
        conv: shared_conv(q.n_div == 1.0, c.kernel.map_or(0.0, |a| a.eps0)),
    });
    let adh = c.kernel;
    let unload = c.has_unload().then(|| {
        let for_unload = values.clone();
        ChebyshevTable::new(TABLE_LAYOUT, move |i| for_unload.unload(i, adh))
    });
    let load = match adh {
        Some(adh) => ChebyshevTable::new(TABLE_LAYOUT, move |i| values.load(i, adh)),
        None => ChebyshevTable::new(TABLE_LAYOUT, move |i| values.hertz(i)),
    };
    (load, unload)
}

/// The convolution caches of the laws made so far, by (force or potential, eps0):
/// G and Psi depend on the surface only through eps0 = eps / sigma, so the laws
/// of a map that varies gamma, K, mass, ... share their node values (up to 1024
/// caches are kept, then they start afresh). The lock is held only to look up.
fn shared_conv(force: bool, eps0: f64) -> Arc<NodeCache> {
    use std::collections::HashMap;
    use std::sync::Mutex;
    /// (force or potential, eps0 bits) -> the convolution's node values
    type Caches = HashMap<(bool, u64), Arc<NodeCache>>;
    static CACHE: Mutex<Option<Caches>> = Mutex::new(None);
    let mut guard = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    let map = guard.get_or_insert_with(HashMap::new);
    if map.len() > 1024 {
        map.clear();
    }
    map.entry((force, eps0.to_bits()))
        .or_insert_with(|| Arc::new(NodeCache::new()))
        .clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stored universal values are exactly what `gw::i_n` computes at the
    /// nodes (if it changes, regenerate them: `examples/universal_nodes.rs`).
    #[test]
    fn the_stored_universal_values_are_what_i_n_computes() {
        for u in [&I0, &I1, &I15, &I25] {
            for i in 0..PIECES {
                for (j, h) in TABLE_LAYOUT.piece_nodes(i).into_iter().enumerate() {
                    let want = gw::i_n(u.n, h);
                    let got = u.values[i * NODES + j];
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "I_{} at h = {h}: {got} vs {want}",
                        u.n
                    );
                }
            }
        }
    }
}
