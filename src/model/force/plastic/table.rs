//! A table of the GW elastic-plastic correction C(h_m, u), u = h - h_m
//! ([`super::correction`]), per scene, each row and cell built on
//! first use.
//!
//! C is entire in h_m (h_m enters only through phi(h_m + z)), so the h_m
//! direction is cut into rows of width 1 on [[`FLOOR`], H_top], where
//! H_top = s_tail - d_y and I_0(s_tail) = YIELD_TAIL (above it nothing has
//! yielded and C is not evaluated). A row's yielded summits lie in
//! z in [z_lo, z_hi] = [max(d_y, -S_MAX - b), S_MAX - a] (h_m in [a, b]).
//! In u, C is smooth except where a point where F(z, u) is not smooth in z
//! crosses one that is fixed: the edge of the elastic tip (z = u) or of the
//! flattened one (q(z) = u, q(z) = z - d_r(z)) meets a kink z_k = w d_y of the
//! law inside [z_lo, z_hi]. So each row cuts u at
//! ```text
//! u_b in {0} U {z_k, q(z_k -), q(z_k +)},   z_k in [z_lo, z_hi]
//! ```
//! and on each side of a break C is a smooth function plus terms
//! (u - u_b)^(k/2). The pieces next to a break are mapped by u = u_b + L t^2,
//! which makes those terms polynomials in t. Widths: `fine` next to a break
//! (2 eps0 with adhesion: the LJ kernel sets the scale where d_r jumps),
//! doubling away from it, and never wider than what C's shape allows there:
//! ```text
//! KAPPA q'(z_e)   where the flattened tip's edge z_e = q^-1(u) lies in [z_lo, z_hi]
//! PANEL           where the elastic tip's edge z = u lies in [z_lo, z_hi]
//! max(PANEL, D)   elsewhere, D the piece's distance from those two ranges of u
//! ```
//! Where an edge crosses the row's summits C follows phi(h_m + z_e), which
//! changes on the scale 1 in z, so on the scale q' in u for the flattened
//! tip's edge (q' falls like sqrt(d_y / z) past full plasticity) and 1 for the
//! elastic tip's. Elsewhere every summit of weight is either in contact on
//! both sides of u or out of it, and C is analytic at least as far as D: a
//! piece no wider than D interpolates like one whose nearest singularity is
//! its width away (16 Chebyshev nodes converge like 5.8^-15). That holds past
//! u = z_hi too, where no yielded summit is in contact and only the adhesion
//! tail is left, on to [`U_TOP`] + |a|. (Until 2026-12-23 the u pieces were at
//! most PANEL wide up to z_hi, about 2 |h_m| pieces a row, and the tail's
//! pieces as wide as their distance from u = 0: on a deep row the first tail
//! piece was |h_m| wide while C changes on the scale 10 there, so a trace's
//! unloading force past z_hi was wrong by up to 92 times at 27 m/s.)
//!
//! On the virgin curve (u = 0) each row has a one-dimensional interpolant
//! through C(h_m, 0) at 16 Chebyshev nodes in h_m instead, from one set of
//! summit-height nodes: a deep impact's approach crosses thousands of rows
//! (22675 at 1000 m/s on the smooth HDI) and needs nothing else of them.
//!
//! A cell (one row x one u piece) holds the tensor-product interpolant
//! through C at 16 x 16 Chebyshev nodes, as monomials in both local
//! variables, for loading and (with adhesion) unloading. Its node values
//! come from one set of summit-height nodes per u node, summed with
//! phi(h_m + z_i) for all 16 h_m nodes at once.

use super::correction::{S_MAX, nodes, tail_height};
use crate::model::coefficients::Coefficients;
use crate::model::summit::{Asperity, Plastic};
use crate::numerics::chebyshev::{MAX_TERMS, monomials, point};
use crate::numerics::roots::rising_root;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Nodes per direction of a cell (degree 15).
const N: usize = MAX_TERMS;

/// Width of the h_m rows [sigma].
const H_WIDTH: f64 = 1.0;

/// The deepest h_m tabulated \[sigma\]: 2^15, past the deepest approach of
/// the built-in surfaces at the 1000 m/s speed limit (h_min = -22675 on the
/// smooth HDI with the default slider, the deepest of the three). Rows are
/// built on first use, so a scene pays only for the depth it reaches; an
/// impact that goes deeper is refused ([`crate::Law::reach`]).
pub const FLOOR: f64 = -32768.0;

/// Widest u piece where the elastic tip's edge crosses the row's summits
/// \[sigma\].
const PANEL: f64 = 0.5;

/// The widest u piece where the flattened tip's edge is in the row, in units
/// of q'(z_e) (module documentation).
const KAPPA: f64 = 0.5;

/// A row's u pieces end at U_TOP + |a| or beyond; past that C is evaluated
/// directly.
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

/// One row's interpolants of C(h_m, 0), p[a] the coefficient of t_h^a.
struct Virgin {
    load: [f64; N],
    unload: Option<[f64; N]>,
}

/// One h_m row: its u pieces and their cells.
struct Row {
    u_pieces: Vec<UPiece>,
    cells: Box<[OnceLock<Cell>]>,
}

/// The correction table of one scene (module documentation).
pub struct CorrectionTable {
    law: Plastic,
    coef: Coefficients,
    /// number of h_m rows from [`FLOOR`]
    h_pieces: usize,
    /// above this h_m nothing has yielded: s_tail - d_y
    h_top: f64,
    /// the width of a u piece next to a break, at most
    fine: f64,
    /// the rows' u pieces and cells, and their virgin-curve interpolants,
    /// each built on first use and boxed: 16 bytes a row until then (0.5 MB
    /// each for the 33 000 rows; inline, the virgin ones alone took 8.7 MB)
    rows: Box<[OnceLock<Box<Row>>]>,
    virgin: Box<[OnceLock<Box<Virgin>>]>,
}

impl std::fmt::Debug for CorrectionTable {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let rows = self.rows.iter().filter_map(|r| r.get());
        let built: usize = rows
            .map(|r| r.cells.iter().filter(|c| c.get().is_some()).count())
            .sum();
        f.debug_struct("CorrectionTable")
            .field("h_pieces", &self.h_pieces)
            .field("built cells", &built)
            .finish()
    }
}

/// What a correction table depends on: the summit law (its kind and onset)
/// and the force's coefficients, as bits.
type TableKey = (bool, u64, [u64; 4]);

impl CorrectionTable {
    /// The table of `law` with coefficients `coef`, shared by every scene
    /// with the same ones (a map over the slider's mass or start gap visits
    /// one surface: its points share one table and the cells it has built).
    /// Up to 64 tables are kept, then the cache starts afresh; a table lives
    /// on while a scene holds it.
    pub fn shared(law: Plastic, coef: Coefficients) -> Arc<CorrectionTable> {
        static CACHE: Mutex<Option<HashMap<TableKey, Arc<CorrectionTable>>>> = Mutex::new(None);
        let key = (
            law.law == Asperity::Thornton,
            law.d_y.to_bits(),
            [
                coef.hertz.to_bits(),
                coef.adhesion.to_bits(),
                coef.pull_off.to_bits(),
                coef.kernel.map_or(u64::MAX, |k| k.eps0.to_bits()),
            ],
        );
        let mut guard = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        let tables = guard.get_or_insert_with(HashMap::new);
        if tables.len() >= 64 && !tables.contains_key(&key) {
            tables.clear();
        }
        tables
            .entry(key)
            .or_insert_with(|| Arc::new(CorrectionTable::new(law, coef)))
            .clone()
    }

    /// The table of `law` with coefficients `coef`; nothing is built yet.
    pub fn new(law: Plastic, coef: Coefficients) -> CorrectionTable {
        let h_top = tail_height() - law.d_y;
        let h_pieces = ((h_top - FLOOR) / H_WIDTH).ceil().max(0.0) as usize;
        let fine = coef
            .kernel
            .map_or(FINE_MAX, |k| (FINE * k.eps0).min(FINE_MAX));
        CorrectionTable {
            law,
            coef,
            h_pieces,
            h_top,
            fine,
            rows: (0..h_pieces).map(|_| OnceLock::new()).collect(),
            virgin: (0..h_pieces).map(|_| OnceLock::new()).collect(),
        }
    }

    /// C(h_m, u) on `unload`ing or loading, or `None` outside the table
    /// (h_m below -1000 or above the top row, u past the row's last piece).
    #[inline]
    pub fn eval(&self, h_m: f64, u: f64, unload: bool) -> Option<f64> {
        let (i, t_h) = self.locate_h(h_m)?;
        if u == 0.0 {
            return Some(horner(self.virgin_row(i, unload), t_h));
        }
        let row = self.row(i);
        if !(u >= 0.0 && u < row.u_pieces.last()?.hi) {
            return None;
        }
        let j = row.u_pieces.partition_point(|p| p.hi <= u);
        let t_u = row.u_pieces[j].local(u);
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
        let mut sum = 0.0;
        for i in i0..=i1 {
            let lo = if i == i0 { t0 } else { -1.0 };
            let hi = if i == i1 { t1 } else { 1.0 };
            sum += 0.5 * H_WIDTH * integral(self.virgin_row(i, unload), lo, hi);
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
        let row = self.row(i);
        if u1 >= row.u_pieces.last()?.hi {
            return None;
        }
        let first = row.u_pieces.partition_point(|p| p.hi <= u0);
        let mut sum = 0.0;
        for (j, piece) in row.u_pieces.iter().enumerate().skip(first) {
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

    /// The u breaks (ascending, 0 first) after the deepest approach h_m:
    /// where C(h_m, .) is not smooth.
    pub fn breaks(&self, h_m: f64) -> Vec<f64> {
        let (z_lo, z_hi) = self.z_range(h_m, h_m);
        breaks(&self.law, z_lo, z_hi)
    }

    /// The yielded summits' z range for deepest approaches in [a, b].
    fn z_range(&self, a: f64, b: f64) -> (f64, f64) {
        (self.law.d_y.max(-S_MAX - b), S_MAX - a)
    }

    /// The yielded summits' z range of row i.
    fn row_z_range(&self, i: usize) -> (f64, f64) {
        let a = row_start(i);
        self.z_range(a, a + H_WIDTH)
    }

    /// The h_m row of `h_m` and its local variable, if inside the table. The
    /// local variable is measured from the row's own start (an integer, exact):
    /// from [`FLOOR`] it would carry the rounding of h_m + 32768, 3.6e-12
    /// sigma, a staircase in the force and an error in a step's work that does
    /// not shrink with the step (which the integrator's energy check rejects
    /// until the step underflows).
    #[inline]
    fn locate_h(&self, h_m: f64) -> Option<(usize, f64)> {
        let x = (h_m - FLOOR) / H_WIDTH;
        if self.h_pieces == 0 || !(x >= 0.0 && x <= self.h_pieces as f64) {
            return None;
        }
        let i = (x as usize).min(self.h_pieces - 1);
        Some((i, 2.0 * (h_m - row_start(i)) / H_WIDTH - 1.0))
    }

    /// Row i (built on first use): its u pieces, no cell yet.
    #[inline]
    fn row(&self, i: usize) -> &Row {
        self.rows[i].get_or_init(|| {
            let a = row_start(i);
            let (z_lo, z_hi) = self.z_range(a, a + H_WIDTH);
            let cap = |u0: f64, u1: f64| self.width_cap(u0, u1, z_lo, z_hi);
            let u_pieces = u_pieces(
                &breaks(&self.law, z_lo, z_hi),
                z_hi,
                U_TOP + a.abs(),
                self.fine,
                &cap,
            );
            let cells = (0..u_pieces.len()).map(|_| OnceLock::new()).collect();
            Box::new(Row { u_pieces, cells })
        })
    }

    /// The widest u piece over [u0, u1] (module documentation): [`KAPPA`]
    /// q'(z_e) where the flattened tip's edge z_e (q(z_e) = u) lies in
    /// [z_lo, z_hi] for some u of the piece, [`PANEL`] where the elastic tip's
    /// edge z = u does, else the piece's distance from both ranges (at least
    /// PANEL). Within a piece the flattened edge stays in one fit (the breaks
    /// are at the fits' ends), where q' falls with z, so the smallest q' is at
    /// the piece's upper end clipped to the edge's range [q(z_lo), q(z_hi)];
    /// q' is the smaller one-sided difference there.
    fn width_cap(&self, u0: f64, u1: f64, z_lo: f64, z_hi: f64) -> f64 {
        let q = |z: f64| z - self.law.residual(z);
        let (q_lo, q_hi) = (q(z_lo), q(z_hi));
        let (lo, hi) = (u0.min(u1), u0.max(u1));
        if hi < q_lo || lo > q_hi {
            if hi >= z_lo && lo <= z_hi {
                return PANEL;
            }
            let distance = |a: f64, b: f64| (a - hi).max(lo - b).max(0.0);
            return distance(q_lo, q_hi).min(distance(z_lo, z_hi)).max(PANEL);
        }
        let u = u0.max(u1).clamp(q_lo, q_hi);
        // a width cap needs no more than six digits of the edge
        let edge = rising_root(|z| q(z) - u, z_lo, z_hi, 1e-8);
        let z = edge.unwrap_or(if u <= q_lo { z_lo } else { z_hi });
        let dz = 1e-6 * (1.0 + z.abs());
        let slope = ((q(z + dz) - q(z)) / dz).min((q(z) - q(z - dz)) / dz);
        (KAPPA * slope).clamp(1e-6, PANEL)
    }

    /// Row i's interpolant of C(h_m, 0) on the branch asked (built on first
    /// use, from one set of summit-height nodes at u = 0).
    #[inline]
    fn virgin_row(&self, i: usize, unload: bool) -> &[f64; N] {
        let v = self.virgin[i].get_or_init(|| {
            let (z_lo, z_hi) = self.row_z_range(i);
            let q = nodes(&self.law, &self.coef, 0.0, z_lo, z_hi);
            let (mut load, mut unload) = ([0.0; N], [0.0; N]);
            for (k, h_m) in h_nodes(i).into_iter().enumerate() {
                (load[k], unload[k]) = q.at(h_m);
            }
            Box::new(Virgin {
                load: monomials(&load),
                unload: self.coef.kernel.is_some().then(|| monomials(&unload)),
            })
        });
        match (&v.unload, unload) {
            (Some(p), true) => p,
            _ => &v.load,
        }
    }

    /// The interpolant of cell (i, j) on the branch asked (built on first use).
    #[inline]
    fn coefficients(&self, i: usize, j: usize, unload: bool) -> &[f64; N * N] {
        let row = self.row(i);
        let cell = row.cells[j].get_or_init(|| self.build(i, &row.u_pieces[j]));
        match (&cell.unload, unload) {
            (Some(c), true) => c,
            _ => &cell.load,
        }
    }

    /// The cell of h_m row i and u piece `piece`, from C at its nodes.
    #[cold]
    #[inline(never)]
    fn build(&self, i: usize, piece: &UPiece) -> Cell {
        let hs = h_nodes(i);
        let (z_lo, z_hi) = self.row_z_range(i);
        let with_unload = self.coef.kernel.is_some();
        let (mut load, mut unload) = ([[0.0; N]; N], [[0.0; N]; N]);
        for l in 0..N {
            let u = piece.at(point(l, N));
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

/// The deepest approach where row i starts (an integer, exact).
#[inline]
fn row_start(i: usize) -> f64 {
    FLOOR + i as f64 * H_WIDTH
}

/// Row i's Chebyshev nodes in h_m, those of its cells and of its virgin
/// interpolant.
fn h_nodes(i: usize) -> [f64; N] {
    let a = row_start(i);
    std::array::from_fn(|k| a + 0.5 * H_WIDTH * (point(k, N) + 1.0))
}

/// The u piece next to a break is at most this many eps0 wide...
const FINE: f64 = 2.0;

/// ... and at most this wide [sigma] (where d_r jumps, at w = 6 and 110, C
/// changes fast on both sides of the two breaks q(z_k -+)).
const FINE_MAX: f64 = 0.125;

/// The u breaks of a row whose yielded summits lie in [z_lo, z_hi],
/// ascending, 0 first: for each kink z_k of the law in that range, z_k and
/// q(z_k -+), q(z) = z - d_r(z) (module documentation).
fn breaks(law: &Plastic, z_lo: f64, z_hi: f64) -> Vec<f64> {
    let q = |z: f64| z - law.residual(z);
    let mut b = vec![0.0];
    for w in law.kinks() {
        let z = w * law.d_y;
        if (z_lo..=z_hi).contains(&z) {
            b.extend([z, q(z * (1.0 - 1e-12)), q(z * (1.0 + 1e-12))]);
        }
    }
    b.retain(|&x| x >= 0.0);
    b.sort_by(f64::total_cmp);
    // merge breaks closer than rounding (q = z wherever d_r = 0)
    b.dedup_by(|x, y| (*x - *y).abs() <= 1e-9 * (1.0 + y.abs()));
    b
}

/// The u pieces of a row: between consecutive `breaks` graded from both ends,
/// from the last break on to `smooth` (= z_hi) from that break only, each
/// next to a break at most `fine` wide (and mapped towards it), widths
/// doubling away from it, never over `cap(lo, hi)` of the piece; past `smooth`
/// on to `end` the same from `smooth`, starting [`PANEL`] wide.
fn u_pieces(
    breaks: &[f64],
    smooth: f64,
    end: f64,
    fine: f64,
    cap: &impl Fn(f64, f64) -> f64,
) -> Vec<UPiece> {
    let mut out = Vec::new();
    let mut ends = breaks.to_vec();
    if smooth > *ends.last().unwrap_or(&0.0) {
        ends.push(smooth);
    }
    let last = ends.len().saturating_sub(2);
    for (n, w) in ends.windows(2).enumerate() {
        let (x0, x1) = (w[0], w[1]);
        if n == last {
            out.extend(graded_side(x0, x1, fine, cap));
            continue;
        }
        let mid = 0.5 * (x0 + x1);
        out.extend(graded_side(x0, mid, fine, cap));
        let mut right = graded_side(x1, mid, fine, cap);
        right.reverse();
        out.extend(right);
    }
    let last = *ends.last().expect("0 is a break");
    if end > last {
        out.extend(graded_side(last, end, PANEL, cap));
    }
    out
}

/// Pieces from the break `from` towards `to` (either side): the first mapped
/// towards `from`, at most `fine` wide, then doubling, each no wider than
/// its `cap` (which is at most [`PANEL`] near the row's summits); what is left at the end, up to 1.5 widths, is one
/// piece or, if wider than one width, two halves.
fn graded_side(from: f64, to: f64, fine: f64, cap: &impl Fn(f64, f64) -> f64) -> Vec<UPiece> {
    let dir = if to >= from { 1.0 } else { -1.0 };
    let piece = |a: f64, b: f64, map: Map| {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        UPiece { lo, hi, map }
    };
    let near = if dir > 0.0 { Map::FromLo } else { Map::FromHi };
    let mut out = Vec::new();
    let (mut pos, mut map) = (from, near);
    let mut width = fine.min(cap(from, from));
    while (to - pos).abs() > 1e-12 * (1.0 + to.abs()) {
        width = width.min(cap(pos, pos + dir * width));
        let left = (to - pos).abs();
        if left <= width {
            out.push(piece(pos, to, map));
            break;
        }
        if left <= 1.5 * width {
            let half = pos + 0.5 * (to - pos);
            out.extend([piece(pos, half, map), piece(half, to, Map::Linear)]);
            break;
        }
        out.push(piece(pos, pos + dir * width, map));
        pos += dir * width;
        map = Map::Linear;
        width *= 2.0;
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

/// sum_a p[a] t^a.
#[inline]
fn horner(p: &[f64; N], t: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, x| acc * t + x)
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
