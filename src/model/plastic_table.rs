//! A table of the GW elastic-plastic correction C(h_m, u), u = h - h_m
//! ([`super::plastic_correction`]), per scene, each cell built on first use.
//!
//! C is entire in h_m (h_m enters only through phi(h_m + z)), so the h_m
//! direction is cut into equal pieces of width 1 on [-S_MAX, H_top], where
//! H_top = s_tail - d_y and I_0(s_tail) = YIELD_TAIL (above it nothing has
//! yielded and C is not evaluated). In u, C is smooth except where a point
//! where F(z, u) is not smooth in z crosses one that is fixed: the edge of
//! the elastic tip (z = u) or of the flattened one (z - d_r(z) = u) meets a
//! kink z = w d_y of the law. So u is cut at
//! ```text
//! u_b in {0} U {w d_y, q(w d_y -), q(w d_y +)},   q(z) = z - d_r(z),  w in kinks
//! ```
//! (those below 2 S_MAX = 20, the widest z range of a cell), and on each
//! side of a break C is a smooth function plus terms (u - u_b)^(k/2). The
//! pieces next to a break are mapped by u = u_b + L t^2, which makes those
//! terms polynomials in t, and are `fine` wide (the LJ kernel's width eps0
//! sets the scale of C next to a break where d_r jumps); widths then double
//! up to [`PANEL`] away from the breaks, and beyond u = 20 (no summit in
//! contact, only the adhesion tail) up to u = [`U_TOP`] each piece is as
//! wide as its distance from 0. Every piece is at least its own width away
//! from the next break, so the degree-15 interpolants converge alike.
//!
//! A cell (one h_m piece x one u piece) holds the tensor-product interpolant
//! through C at 16 x 16 Chebyshev nodes, as monomials in both local
//! variables, for loading and (with adhesion) unloading. Its node values
//! come from one set of summit-height nodes per u node, summed with
//! phi(h_m + z_i) for all 16 h_m nodes at once.

use super::chebyshev::{MAX_TERMS, monomials, point};
use super::force::Coefficients;
use super::plastic::Plastic;
use super::plastic_correction::{S_MAX, nodes, tail_height};
use std::sync::OnceLock;

/// Nodes per direction of a cell (degree 15).
const N: usize = MAX_TERMS;

/// Width of the h_m pieces [sigma].
const H_WIDTH: f64 = 1.0;

/// Widest u piece below u = 20 [sigma].
const PANEL: f64 = 1.0;

/// Where the u pieces end; beyond it C is evaluated directly.
pub const U_TOP: f64 = 1280.0;

/// How the local variable t in [-1, 1] of a u piece [lo, hi] maps to u.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Map {
    /// u = lo + (hi - lo) (t + 1) / 2
    Linear,
    /// u = lo + (hi - lo) ((t + 1) / 2)^2: next to a break at lo
    FromLo,
    /// u = hi - (hi - lo) ((t + 1) / 2)^2: next to a break at hi
    FromHi,
}

#[derive(Debug, Clone, Copy)]
struct UPiece {
    lo: f64,
    hi: f64,
    map: Map,
}

impl UPiece {
    /// The local variable t in [-1, 1] of u.
    #[inline]
    fn local(&self, u: f64) -> f64 {
        let x = (u - self.lo) / (self.hi - self.lo);
        match self.map {
            Map::Linear => 2.0 * x - 1.0,
            Map::FromLo => 2.0 * x.max(0.0).sqrt() - 1.0,
            Map::FromHi => 2.0 * (1.0 - x).max(0.0).sqrt() - 1.0,
        }
    }

    /// u at the local variable t.
    fn at(&self, t: f64) -> f64 {
        let (l, x) = (self.hi - self.lo, 0.5 * (t + 1.0));
        match self.map {
            Map::Linear => self.lo + l * x,
            Map::FromLo => self.lo + l * x * x,
            Map::FromHi => self.hi - l * x * x,
        }
    }
}

/// One cell's interpolants, c[a N + b] the coefficient of t_h^a t_u^b.
struct Cell {
    load: Box<[f64; N * N]>,
    unload: Option<Box<[f64; N * N]>>,
}

/// The correction table of one scene (module documentation).
pub struct CorrectionTable {
    law: Plastic,
    coef: Coefficients,
    /// lower end of the h_m range and its number of pieces
    h_lo: f64,
    h_pieces: usize,
    /// above this h_m nothing has yielded: s_tail - d_y
    h_top: f64,
    u_pieces: Vec<UPiece>,
    /// cells[i * u_pieces.len() + j]: h_m piece i, u piece j
    cells: Box<[OnceLock<Cell>]>,
}

impl std::fmt::Debug for CorrectionTable {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let built = self.cells.iter().filter(|c| c.get().is_some()).count();
        f.debug_struct("CorrectionTable")
            .field("h_pieces", &self.h_pieces)
            .field("u_pieces", &self.u_pieces.len())
            .field("built", &built)
            .finish()
    }
}

impl CorrectionTable {
    /// The table of `law` with coefficients `coef`; no cell is built yet.
    pub fn new(law: Plastic, coef: Coefficients) -> CorrectionTable {
        let h_lo = -S_MAX;
        let h_top = tail_height() - law.d_y;
        let h_pieces = ((h_top - h_lo) / H_WIDTH).ceil().max(0.0) as usize;
        let fine = coef.kernel.map_or(PANEL, |k| (FINE * k.eps0).min(PANEL));
        let u_pieces = u_pieces(&breaks(&law), fine);
        let cells = (0..h_pieces * u_pieces.len())
            .map(|_| OnceLock::new())
            .collect();
        CorrectionTable {
            law,
            coef,
            h_lo,
            h_pieces,
            h_top,
            u_pieces,
            cells,
        }
    }

    /// C(h_m, u) on `unload`ing or loading, or `None` outside the table
    /// (h_m below -S_MAX or above the top piece, u beyond [`U_TOP`]).
    #[inline]
    pub fn eval(&self, h_m: f64, u: f64, unload: bool) -> Option<f64> {
        let (i, t_h) = self.locate_h(h_m)?;
        if !(0.0..U_TOP).contains(&u) {
            return None;
        }
        let j = self.u_pieces.partition_point(|p| p.hi <= u);
        let t_u = self.u_pieces[j].local(u);
        Some(eval2(self.coefficients(i, j, unload), t_h, t_u))
    }

    /// integral_a^b C(h, 0) dh along the virgin curve (h_m = h), or `None`
    /// when [a, b] leaves the table; exact on the interpolant.
    pub fn virgin_integral(&self, a: f64, b: f64, unload: bool) -> Option<f64> {
        let b = b.min(self.h_top);
        if b <= a {
            return Some(0.0);
        }
        let (i0, t0) = self.locate_h(a)?;
        let (i1, t1) = self.locate_h(b)?;
        let t_u = self.u_pieces[0].local(0.0);
        let mut sum = 0.0;
        for i in i0..=i1 {
            let p = collapse_u(self.coefficients(i, 0, unload), t_u);
            let lo = if i == i0 { t0 } else { -1.0 };
            let hi = if i == i1 { t1 } else { 1.0 };
            sum += 0.5 * H_WIDTH * integral(&p, lo, hi);
        }
        Some(sum)
    }

    /// integral over u from u0 to u1 (0 <= u0 <= u1) of C(h_m, u) at a fixed
    /// deepest approach h_m (one stroke), or `None` when it leaves the
    /// table; exact on the interpolant (in the mapped pieces
    /// du = L (t + 1)/2 dt).
    pub fn stroke_integral(&self, h_m: f64, u0: f64, u1: f64, unload: bool) -> Option<f64> {
        if h_m >= self.h_top || u1 <= u0 {
            return Some(0.0);
        }
        let (i, t_h) = self.locate_h(h_m)?;
        if u1 >= U_TOP {
            return None;
        }
        let first = self.u_pieces.partition_point(|p| p.hi <= u0);
        let mut sum = 0.0;
        for (j, piece) in self.u_pieces.iter().enumerate().skip(first) {
            if piece.lo >= u1 {
                break;
            }
            let p = collapse_h(self.coefficients(i, j, unload), t_h);
            let (ta, tb) = (piece.local(u0.max(piece.lo)), piece.local(u1.min(piece.hi)));
            let l = piece.hi - piece.lo;
            sum += match piece.map {
                Map::Linear => 0.5 * l * integral(&p, ta, tb),
                Map::FromLo => l * integral(&times_jacobian(&p), ta, tb),
                Map::FromHi => l * integral(&times_jacobian(&p), tb, ta),
            };
        }
        Some(sum)
    }

    /// The u breaks (ascending, 0 first): where C is not smooth in u.
    pub fn breaks(&self) -> Vec<f64> {
        breaks(&self.law)
    }

    /// The h_m piece of `h_m` and its local variable, if inside the table.
    #[inline]
    fn locate_h(&self, h_m: f64) -> Option<(usize, f64)> {
        let x = (h_m - self.h_lo) / H_WIDTH;
        if self.h_pieces == 0 || !(x >= 0.0 && x <= self.h_pieces as f64) {
            return None;
        }
        let i = (x as usize).min(self.h_pieces - 1);
        Some((i, 2.0 * (x - i as f64) - 1.0))
    }

    /// The interpolant of cell (i, j) on the branch asked (built on first use).
    #[inline]
    fn coefficients(&self, i: usize, j: usize, unload: bool) -> &[f64; N * N] {
        let cell = self.cells[i * self.u_pieces.len() + j].get_or_init(|| self.build(i, j));
        match (&cell.unload, unload) {
            (Some(c), true) => c,
            _ => &cell.load,
        }
    }

    /// The cell of h_m piece i and u piece j, from C at its nodes.
    #[cold]
    #[inline(never)]
    fn build(&self, i: usize, j: usize) -> Cell {
        let (a, b) = (
            self.h_lo + i as f64 * H_WIDTH,
            self.h_lo + (i + 1) as f64 * H_WIDTH,
        );
        let hs: Vec<f64> = (0..N)
            .map(|k| a + 0.5 * H_WIDTH * (point(k, N) + 1.0))
            .collect();
        // z range: every summit that has yielded for some h_m of the piece
        let (z_lo, z_hi) = (self.law.d_y.max(-S_MAX - b), S_MAX - a);
        let with_unload = self.coef.kernel.is_some();
        let (mut load, mut unload) = ([[0.0; N]; N], [[0.0; N]; N]);
        for l in 0..N {
            let u = self.u_pieces[j].at(point(l, N));
            let q = nodes(&self.law, &self.coef, u, z_lo, z_hi);
            for (k, &h_m) in hs.iter().enumerate() {
                (load[k][l], unload[k][l]) = q.at(h_m);
            }
        }
        Cell {
            load: tensor(&load),
            unload: with_unload.then(|| tensor(&unload)),
        }
    }
}

/// The first u piece's width in units of eps0 (module documentation).
const FINE: f64 = 2.0;

/// The u breaks of the law below 2 S_MAX, ascending, 0 first.
fn breaks(law: &Plastic) -> Vec<f64> {
    let q = |z: f64| z - law.residual(z);
    let mut b = vec![0.0];
    for w in law.kinks() {
        let z = w * law.d_y;
        b.extend([z, q(z * (1.0 - 1e-12)), q(z * (1.0 + 1e-12))]);
    }
    b.retain(|&x| (0.0..2.0 * S_MAX).contains(&x));
    b.sort_by(f64::total_cmp);
    // merge breaks closer than rounding (q = z wherever d_r = 0)
    b.dedup_by(|x, y| (*x - *y).abs() <= 1e-9 * (1.0 + y.abs()));
    b
}

/// The u pieces between consecutive `breaks` and on to [`U_TOP`]: graded from
/// each break, `fine` wide next to it (mapped towards it), doubling up to
/// [`PANEL`]; from the last break on to 20 graded from that break only;
/// beyond 20, each piece as wide as its distance from 0.
fn u_pieces(breaks: &[f64], fine: f64) -> Vec<UPiece> {
    let smooth = 2.0 * S_MAX;
    let piece = |lo: f64, hi: f64, map: Map| UPiece { lo, hi, map };
    let mut out = Vec::new();
    let mut ends = breaks.to_vec();
    ends.push(smooth);
    let last = ends.len() - 2;
    for (n, w) in ends.windows(2).enumerate() {
        let (mut lo, mut hi) = (w[0], w[1]);
        let mut width = fine.min(0.5 * (hi - lo));
        let mut right = Vec::new();
        let mut map = Map::FromLo;
        if n == last {
            // one-sided: the far end is no break
            while hi - lo > 1.5 * width {
                out.push(piece(lo, lo + width, map));
                (lo, map, width) = (lo + width, Map::Linear, (2.0 * width).min(PANEL));
            }
            out.push(piece(lo, hi, map));
            continue;
        }
        while hi - lo > 2.0 * width {
            out.push(piece(lo, lo + width, map));
            right.push(piece(
                hi - width,
                hi,
                if map == Map::FromLo { Map::FromHi } else { map },
            ));
            (lo, hi, map, width) = (
                lo + width,
                hi - width,
                Map::Linear,
                (2.0 * width).min(PANEL),
            );
        }
        // the middle, in two halves (each touches a break if nothing else does)
        let mid = 0.5 * (lo + hi);
        let (l, r) = if map == Map::FromLo {
            (Map::FromLo, Map::FromHi)
        } else {
            (map, map)
        };
        out.extend([piece(lo, mid, l), piece(mid, hi, r)]);
        out.extend(right.into_iter().rev());
    }
    let mut lo = smooth;
    while lo < U_TOP {
        out.push(piece(lo, 2.0 * lo, Map::Linear));
        lo *= 2.0;
    }
    out
}

/// The monomial coefficients of the tensor-product interpolant through
/// v[k][l] at the Chebyshev nodes (t_h = point k, t_u = point l).
fn tensor(v: &[[f64; N]; N]) -> Box<[f64; N * N]> {
    // along u for each h node, then along h for each u power
    let along_u: Vec<[f64; N]> = v.iter().map(|row| monomials(row)).collect();
    let mut c = Box::new([0.0; N * N]);
    for b in 0..N {
        let column: Vec<f64> = along_u.iter().map(|r| r[b]).collect();
        for (a, x) in monomials(&column).iter().enumerate() {
            c[a * N + b] = *x;
        }
    }
    c
}

/// The monomials in t_u of c at a fixed t_h: sum_a t_h^a c[a N + b].
fn collapse_h(c: &[f64; N * N], t_h: f64) -> [f64; N] {
    let mut p = [0.0; N];
    for row in c.chunks_exact(N).rev() {
        for (pb, x) in p.iter_mut().zip(row) {
            *pb = *pb * t_h + x;
        }
    }
    p
}

/// The monomials in t_h of c at a fixed t_u: sum_b c[a N + b] t_u^b.
fn collapse_u(c: &[f64; N * N], t_u: f64) -> [f64; N] {
    let mut p = [0.0; N];
    for (pa, row) in p.iter_mut().zip(c.chunks_exact(N)) {
        *pa = row.iter().rev().fold(0.0, |acc, x| acc * t_u + x);
    }
    p
}

/// p(t) (t + 1)/2 as monomials (one degree more).
fn times_jacobian(p: &[f64; N]) -> [f64; N + 1] {
    let mut q = [0.0; N + 1];
    for (k, pk) in p.iter().enumerate() {
        q[k] += 0.5 * pk;
        q[k + 1] += 0.5 * pk;
    }
    q
}

/// integral_t0^t1 sum_k c_k t^k dt.
fn integral(c: &[f64], t0: f64, t1: f64) -> f64 {
    let anti = |t: f64| {
        c.iter()
            .enumerate()
            .rev()
            .fold(0.0, |acc, (k, ck)| acc * t + ck / (k as f64 + 1.0))
            * t
    };
    anti(t1) - anti(t0)
}

/// sum_a t_h^a sum_b c[a N + b] t_u^b.
#[inline]
fn eval2(c: &[f64; N * N], t_h: f64, t_u: f64) -> f64 {
    let mut pu = [1.0; N];
    for b in 1..N {
        pu[b] = pu[b - 1] * t_u;
    }
    let mut acc = 0.0;
    for row in c.chunks_exact(N).rev() {
        let inner: f64 = row.iter().zip(&pu).map(|(x, p)| x * p).sum();
        acc = acc * t_h + inner;
    }
    acc
}
