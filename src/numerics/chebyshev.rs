//! Piecewise-polynomial tables: Chebyshev interpolation on equal pieces, stored
//! as monomials in the local variable for Horner evaluation.
//!
//! ```text
//! piece i covers [lo + i w, lo + (i+1) w],   t = 2 (h - h_i)/w - 1  in [-1, 1]
//! p_i(t) = sum_k a_k T_k(t)   through f at the Chebyshev points t_j = cos(pi (j + 1/2)/(d + 1))
//!        = sum_k c_k t^k      (monomials; conditioning is fine for d <= 16 on [-1, 1])
//! ```
//! For a function analytic in a Bernstein ellipse of parameter rho around the
//! piece the interpolation error falls like rho^-d; the GW integrals are entire,
//! so pieces of width 0.5 with d = 13 reach rounding (proven in `tests/`).
//!
//! References: Trefethen, *Approximation Theory and Approximation Practice*, ch. 4, 8.

use std::sync::{Arc, OnceLock};

/// The most coefficients a piece holds (degree <= 15).
pub const MAX_TERMS: usize = 16;

/// The terms of the GW tables' pieces (degree 13): evaluated as a
/// fixed-length array, so the loops of evaluation and integration unroll (the same operations in the
/// same order as the general loop: the same bits).
const UNROLLED_TERMS: usize = 14;

/// The values of the tabulated function at the nodes of piece i
/// ([`Layout::piece_nodes`], same order).
pub type PieceValues = dyn Fn(usize) -> Vec<f64> + Send + Sync;

/// A piecewise Chebyshev interpolant of one function on [lo, hi], each piece
/// built on first use.
///
/// A piece is computed from the function's values at its own nodes only, so
/// building one piece, or all of them in any order, gives the same coefficients.
/// Every thread that finds a piece unbuilt asks `values` for its node values
/// (a caching source lets such threads share the work, as `gw_tables` does),
/// then the coefficients are set once in the piece's `OnceLock`, whose
/// initialiser is a short sequential transform that waits on nothing: so no
/// thread ever waits on rayon work, and there is no deadlock.
#[derive(Clone)]
pub struct ChebyshevTable {
    layout: Layout,
    inv_width: f64,
    /// 2 / w = dt/dh
    two_inv_width: f64,
    /// w / 2 = dh/dt
    half_width: f64,
    /// degree + 1
    stride: usize,
    pieces: Box<[OnceLock<Piece>]>,
    values: Arc<PieceValues>,
}

impl std::fmt::Debug for ChebyshevTable {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let built = self.pieces.iter().filter(|p| p.get().is_some()).count();
        f.debug_struct("ChebyshevTable")
            .field("layout", &self.layout)
            .field("built", &built)
            .finish()
    }
}

/// How far a piece departs from its linear part c_0 + c_1 t on t in [-1, 1]:
/// |p(t) - c_0 - c_1 t| <= `value` and |p'(t) - c_1| <= `slope` (per unit of t),
/// from |t^k| <= 1: value = sum_{k>=2} |c_k|, slope = sum_{k>=2} k |c_k|.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tail {
    /// bound on the non-linear part of p
    pub value: f64,
    /// bound on the non-constant part of dp/dt
    pub slope: f64,
}

impl Tail {
    /// The tail of the monomial coefficients c (c_0, c_1 first).
    pub fn of(c: &[f64]) -> Tail {
        let (mut value, mut slope) = (0.0, 0.0);
        for (k, ck) in c.iter().enumerate().skip(2) {
            value += ck.abs();
            slope += k as f64 * ck.abs();
        }
        Tail { value, slope }
    }
}

/// One built piece: its monomial coefficients c_0..c_d (the rest of the array
/// unused) and their tail.
#[derive(Debug, Clone)]
struct Piece {
    c: [f64; MAX_TERMS],
    tail: Tail,
    /// the antiderivative's coefficients c_k / (k + 1) (times t once more)
    anti: [f64; MAX_TERMS],
    /// the antiderivative from t = -1 to 1
    full: f64,
}

impl Piece {
    /// integral_t0^t1 p(t) dt = sum_k c_k (t1^(k+1) - t0^(k+1)) / (k + 1),
    /// `span` = t1 - t0, without the cancellation of A(t1) - A(t0) for close
    /// t0, t1 (a short step's work would be the rounding of A):
    /// t1^(k+1) - t0^(k+1) = (t1 - t0) S_k with S_k = sum_{j<=k} t1^j t0^(k-j),
    /// summed by [`divided_sum`], so the error is relative to the integral
    /// itself. Over a whole piece (t0 = -1, t1 = 1) it is `full`.
    #[inline]
    fn definite(&self, terms: usize, t0: f64, t1: f64, span: f64) -> f64 {
        if t0 == -1.0 && t1 == 1.0 {
            return self.full;
        }
        let sum = match self.anti.first_chunk::<UNROLLED_TERMS>() {
            Some(fixed) if terms == UNROLLED_TERMS => divided_sum(fixed, t0, t1),
            _ => divided_sum(&self.anti[..terms], t0, t1),
        };
        span * sum
    }

    /// sum_k c_k t^(k+1) / (k + 1) over the first `terms` coefficients (only
    /// for `full`, once per piece built).
    fn antiderivative(&self, terms: usize, t: f64) -> f64 {
        let mut acc = 0.0;
        for &a in self.anti[..terms].iter().rev() {
            acc = acc * t + a;
        }
        acc * t
    }
}

/// The layout of a table: range, number of pieces and degree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// lower end of the range
    pub lo: f64,
    /// upper end of the range
    pub hi: f64,
    /// number of equal pieces
    pub pieces: usize,
    /// polynomial degree on each piece
    pub degree: usize,
}

impl Layout {
    /// The interpolation nodes of piece i: mid_i + (w/2) t_j at the Chebyshev
    /// points t_j (degree + 1 of them).
    pub fn piece_nodes(&self, i: usize) -> Vec<f64> {
        let w = (self.hi - self.lo) / self.pieces as f64;
        let m = self.degree + 1;
        let mid = self.lo + (i as f64 + 0.5) * w;
        (0..m).map(|j| mid + 0.5 * w * point(j, m)).collect()
    }
}

impl ChebyshevTable {
    /// A table of the function whose values at the nodes of piece i are
    /// `values(i)`; no piece is built yet.
    pub fn new(layout: Layout, values: impl Fn(usize) -> Vec<f64> + Send + Sync + 'static) -> Self {
        assert!(
            layout.degree < MAX_TERMS,
            "degree at most {}",
            MAX_TERMS - 1
        );
        let w = (layout.hi - layout.lo) / layout.pieces as f64;
        ChebyshevTable {
            layout,
            inv_width: 1.0 / w,
            two_inv_width: 2.0 / w,
            half_width: 0.5 * w,
            stride: layout.degree + 1,
            pieces: (0..layout.pieces).map(|_| OnceLock::new()).collect(),
            values: Arc::new(values),
        }
    }

    /// True when h is inside the tabulated range.
    #[inline]
    pub fn covers(&self, h: f64) -> bool {
        h >= self.layout.lo && h <= self.layout.hi
    }

    /// The tabulated range.
    pub fn range(&self) -> (f64, f64) {
        (self.layout.lo, self.layout.hi)
    }

    /// The number of pieces.
    pub fn piece_count(&self) -> usize {
        self.layout.pieces
    }

    /// The range [lo + i w, lo + (i+1) w] of piece i.
    pub fn piece_range(&self, i: usize) -> (f64, f64) {
        let w = 2.0 * self.half_width;
        (
            self.layout.lo + i as f64 * w,
            self.layout.lo + (i + 1) as f64 * w,
        )
    }

    /// The piece that evaluates h, and h's local variable t in it.
    #[inline]
    pub fn locate(&self, h: f64) -> (usize, f64) {
        let d = h - self.layout.lo;
        let x = d * self.inv_width;
        // through i64, not usize: on x86-64 f64 <-> i64 are one instruction
        // each, f64 <-> u64 a sequence on the path of every evaluation
        // (below 0 and NaN give 0)
        let i = (x as i64).clamp(0, self.layout.pieces as i64 - 1);
        // t = 2 (x - i) - 1 as 2x - (2i + 1): the same number (x - i is
        // exact, Sterbenz, and d (2/w) = 2x exactly), two operations fewer
        // on the path from i to t
        (i as usize, d * self.two_inv_width - (2 * i + 1) as f64)
    }

    /// The monomial coefficients c_0..c_d of piece i, p_i(t) = sum_k c_k t^k
    /// (the piece is built on the first call).
    #[inline]
    pub fn piece(&self, i: usize) -> &[f64] {
        &self.built(i).c[..self.stride]
    }

    /// The tail bound of piece i (built on the first call).
    #[inline]
    pub fn tail(&self, i: usize) -> Tail {
        self.built(i).tail
    }

    #[inline]
    fn built(&self, i: usize) -> &Piece {
        match self.pieces[i].get() {
            Some(p) => p,
            None => self.build(i),
        }
    }

    /// Builds piece i: its node values (outside the cell, see the type's
    /// comment), then its coefficients, set once.
    #[cold]
    #[inline(never)]
    fn build(&self, i: usize) -> &Piece {
        let f = (self.values)(i);
        self.pieces[i].get_or_init(|| self.coefficients(&f))
    }

    /// The piece interpolating `f`, its values at the piece's nodes.
    fn coefficients(&self, f: &[f64]) -> Piece {
        assert_eq!(f.len(), self.stride, "one value per node");
        let c = monomials(f);
        let mut anti = [0.0; MAX_TERMS];
        for (k, (a, ck)) in anti.iter_mut().zip(&c).enumerate().take(self.stride) {
            *a = ck / (k as f64 + 1.0);
        }
        let mut piece = Piece {
            c,
            tail: Tail::of(&c[..self.stride]),
            anti,
            full: 0.0,
        };
        piece.full =
            piece.antiderivative(self.stride, 1.0) - piece.antiderivative(self.stride, -1.0);
        piece
    }

    /// p(h); only meaningful when `covers(h)`.
    #[inline]
    pub fn eval(&self, h: f64) -> f64 {
        let (i, t) = self.locate(h);
        let c = &self.built(i).c;
        match c.first_chunk::<UNROLLED_TERMS>() {
            Some(fixed) if self.stride == UNROLLED_TERMS => horner_even_odd(fixed, t),
            _ => horner_even_odd(&c[..self.stride], t),
        }
    }

    /// p(h) and p'(h).
    #[inline]
    pub fn eval_with_derivative(&self, h: f64) -> (f64, f64) {
        let (i, t) = self.locate(h);
        let c = &self.built(i).c;
        let (p, dp) = match c.first_chunk::<UNROLLED_TERMS>() {
            Some(fixed) if self.stride == UNROLLED_TERMS => horner_with_derivative(fixed, t),
            _ => horner_with_derivative(&c[..self.stride], t),
        };
        (p, dp * self.inv_width * 2.0)
    }

    /// integral_a^b p(h) dh for lo <= a <= b <= hi, exactly (piece by piece,
    /// from the antiderivative sum_k c_k t^(k+1)/(k+1) times dh/dt = w/2).
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        if b <= a {
            return 0.0;
        }
        let (ia, ta) = self.locate(a);
        let (ib, tb) = self.locate(b);
        let mut sum = 0.0;
        for i in ia..=ib {
            sum += if i != ia && i != ib {
                self.built(i).full
            } else {
                let (lo, hi) = self.piece_range(i);
                let (t0, h0) = if i == ia { (ta, a) } else { (-1.0, lo) };
                let (t1, h1) = if i == ib { (tb, b) } else { (1.0, hi) };
                // the span in t from the span in h: t itself carries the
                // rounding of h - lo (~1e-14 on the GW tables), which a step
                // of 1e-16 sigma would be all of
                let span = (h1 - h0) * 2.0 * self.inv_width;
                self.built(i).definite(self.stride, t0, t1, span)
            };
        }
        sum * self.half_width
    }
}

/// The Chebyshev point t_j = cos(pi (j + 1/2)/m) of m (j < m).
pub fn point(j: usize, m: usize) -> f64 {
    (std::f64::consts::PI * (j as f64 + 0.5) / m as f64).cos()
}

/// sum_k c_k t^k with its even and odd parts as two independent Horner
/// chains in t^2 (half the latency of one chain); plain mul + add, since
/// f64::mul_add is a software call on targets without FMA. Each chain
/// starts at its leading coefficient rather than at 0 * t^2 + c_top: the
/// same number (no coefficient is -0: [`monomials`] sums onto +0), one
/// multiply and one add fewer on the path of every evaluation.
#[inline(always)]
fn horner_even_odd(c: &[f64], t: f64) -> f64 {
    let t2 = t * t;
    let (mut even, mut odd) = (0.0, 0.0);
    for (k, &ck) in c.iter().enumerate().rev() {
        let acc = if k % 2 == 0 { &mut even } else { &mut odd };
        *acc = if k + 2 >= c.len() { ck } else { *acc * t2 + ck };
    }
    even + t * odd
}

/// sum_k a_k S_k with S_k = sum_{j<=k} t1^j t0^(k-j) (`Piece::definite`),
/// from S_k = t1^2 S_(k-2) + t0^(k-1) (t1 + t0), S_0 = 1, S_1 = t1 + t0: two
/// independent chains (even and odd k) and two sums, half the latency of
/// S_k = t1 S_(k-1) + t0^k. It runs in every accepted step's energy check,
/// whose verdict the next step waits for: 5% of an impact's cycles.
#[inline(always)]
fn divided_sum(a: &[f64], t0: f64, t1: f64) -> f64 {
    let (t12, t02, u) = (t1 * t1, t0 * t0, t1 + t0);
    let (mut se, mut so) = (1.0, u);
    let (mut pe, mut po) = (t0 * u, t02 * u); // t0^(k-1) u for k = 2, 3
    let (mut sum_e, mut sum_o) = (a[0], if a.len() > 1 { a[1] * so } else { 0.0 });
    let mut k = 2;
    while k + 1 < a.len() {
        se = t12 * se + pe;
        so = t12 * so + po;
        sum_e += a[k] * se;
        sum_o += a[k + 1] * so;
        pe *= t02;
        po *= t02;
        k += 2;
    }
    if k < a.len() {
        se = t12 * se + pe;
        sum_e += a[k] * se;
    }
    sum_e + sum_o
}

/// sum_k c_k t^k and its derivative in t, by one Horner chain.
#[inline(always)]
fn horner_with_derivative(c: &[f64], t: f64) -> (f64, f64) {
    let (mut p, mut dp) = (0.0_f64, 0.0_f64);
    for &ck in c.iter().rev() {
        dp = dp * t + p;
        p = p * t + ck;
    }
    (p, dp)
}

/// The monomial coefficients c_0..c_d (d + 1 = m = `f.len()` <= [`MAX_TERMS`]) of
/// the polynomial through the values f_j at the Chebyshev points
/// t_j = cos(pi (j + 1/2)/m): a_k = (2/m) sum_j f_j cos(pi k (j + 1/2)/m), a_0
/// halved, then c = sum_k a_k T_k. The cosines and the T_k's monomials are
/// computed once per process for each m.
pub fn monomials(f: &[f64]) -> [f64; MAX_TERMS] {
    let m = f.len();
    assert!((1..=MAX_TERMS).contains(&m), "1 to {MAX_TERMS} values");
    static TRANSFORMS: [OnceLock<Transform>; MAX_TERMS] = [const { OnceLock::new() }; MAX_TERMS];
    let tr = TRANSFORMS[m - 1].get_or_init(|| Transform::new(m));
    let mut coeffs = [0.0; MAX_TERMS];
    for (k, (basis_k, cos_k)) in tr.basis.iter().zip(&tr.cos).enumerate() {
        let mut a: f64 = f.iter().zip(cos_k).map(|(fj, c)| fj * c).sum::<f64>() * 2.0 / m as f64;
        if k == 0 {
            a *= 0.5;
        }
        for (p, b) in basis_k.iter().enumerate() {
            coeffs[p] += a * b;
        }
    }
    coeffs
}

/// The cosines cos(pi k (j + 1/2)/m) and the monomials of T_0..T_(m-1).
struct Transform {
    cos: Vec<Vec<f64>>,
    basis: Vec<Vec<f64>>,
}

impl Transform {
    fn new(m: usize) -> Transform {
        let cos = (0..m)
            .map(|k| {
                (0..m)
                    .map(|j| (std::f64::consts::PI * k as f64 * (j as f64 + 0.5) / m as f64).cos())
                    .collect()
            })
            .collect();
        Transform {
            cos,
            basis: chebyshev_monomials(m - 1),
        }
    }
}

/// Monomial coefficients of T_0..T_d: basis[k][p] = coefficient of t^p in T_k.
fn chebyshev_monomials(d: usize) -> Vec<Vec<f64>> {
    let mut basis = vec![vec![0.0; d + 1]; d + 1];
    basis[0][0] = 1.0;
    if d >= 1 {
        basis[1][1] = 1.0;
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_reproduces_a_smooth_function_and_its_derivative() {
        let layout = Layout {
            lo: -3.0,
            hi: 5.0,
            pieces: 16,
            degree: 13,
        };
        let t = ChebyshevTable::new(layout, move |i| {
            let f = |h: f64| (0.7 * h).sin() * (-0.1 * h * h).exp();
            layout.piece_nodes(i).into_iter().map(f).collect()
        });
        for k in 0..=800 {
            let h = -3.0 + 8.0 * k as f64 / 800.0;
            let exact = (0.7 * h).sin() * (-0.1 * h * h).exp();
            let dexact = (0.7 * (0.7 * h).cos() - 0.2 * h * (0.7 * h).sin()) * (-0.1 * h * h).exp();
            let (p, dp) = t.eval_with_derivative(h);
            assert!((t.eval(h) - exact).abs() < 1e-14, "h = {h}");
            assert!((p - exact).abs() < 1e-14);
            assert!((dp - dexact).abs() < 1e-12, "h = {h}: {dp} vs {dexact}");
        }
    }

    /// The integral over a span far below the rounding of t (h - lo carries
    /// ~1e-14 on a table from -40): f dh to relative rounding, not a multiple
    /// of t's quantum (what A(t1) - A(t0) gave: 2.3e-18 for every step shorter
    /// than 1e-14 sigma, which made the energy check redo such steps until
    /// the step size underflowed); and across a piece boundary and over
    /// whole pieces as the antiderivative gives.
    #[test]
    fn short_spans_integrate_to_f_times_the_span() {
        let layout = Layout {
            lo: -40.0,
            hi: 40.0,
            pieces: 160,
            degree: 13,
        };
        let f = |h: f64| (0.7 * h).sin() + 2.0;
        let t = ChebyshevTable::new(layout, move |i| {
            layout.piece_nodes(i).into_iter().map(f).collect()
        });
        for (a, dh) in [
            (0.004242813806993, 6e-18),
            (0.3, 1e-16),
            (-17.2, 3e-15),
            (5.1, 1e-9),
        ] {
            let b = a + dh;
            let got = t.integral(a, b);
            let want = f(0.5 * (a + b)) * (b - a);
            assert!(
                (got - want).abs() <= 1e-12 * want.abs(),
                "[{a}, {a} + {dh}]: {got:e} vs {want:e}"
            );
        }
        let big_f = |h: f64| 2.0 * h - (0.7 * h).cos() / 0.7;
        for (a, b) in [(0.1, 0.75), (-3.3, 7.9), (-40.0, 40.0)] {
            let want = big_f(b) - big_f(a);
            assert!((t.integral(a, b) - want).abs() < 1e-12, "[{a}, {b}]");
        }
    }
}
