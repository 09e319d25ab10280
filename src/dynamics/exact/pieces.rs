//! Bounds on one table piece of the potential, and what they decide.

use crate::numerics::chebyshev::{ChebyshevTable, MAX_TERMS, Tail};

/// Rounding margin of the coefficient bounds, relative to the scale of the piece.
pub(super) const MARGIN: f64 = 1e-12;

/// What the coefficients say about U on a stretch, s in [-1, 1]:
/// U = c0 + c1 s + rest with |rest| <= tail.value and |d rest/ds| <= tail.slope.
#[derive(Clone, Copy)]
pub(super) struct Bounds {
    pub(super) c0: f64,
    pub(super) c1: f64,
    pub(super) tail: Tail,
    /// rounding margin of the value bound
    pub(super) margin: f64,
    /// rounding margin of the slope bound (per unit of s)
    pub(super) slope_margin: f64,
}

impl Bounds {
    /// U = E + p h on piece i of `table`, with p h = p (mid + (w/2) s) in c0 and c1,
    /// and margins of [`MARGIN`] times the size of its terms.
    pub(super) fn piece(table: &ChebyshevTable, i: usize, preload: f64, total: f64) -> Bounds {
        let c = table.piece(i);
        let (lo, hi) = table.piece_range(i);
        let tail = table.tail(i);
        let c0 = c[0] + preload * 0.5 * (lo + hi);
        let c1 = c[1] + preload * 0.5 * (hi - lo);
        let slope = c1.abs() + tail.slope;
        Bounds {
            c0,
            c1,
            tail,
            margin: MARGIN * (total.abs() + c0.abs() + tail.value + slope),
            slope_margin: MARGIN * slope,
        }
    }
}

/// What the bounds decide about KE on a stretch whose start has KE >= 0.
pub(super) enum Verdict {
    /// no root: KE > 0 throughout, or KE rises along the path
    Clear,
    /// KE falls along the path: a root iff KE <= 0 at the far end
    Falls,
    /// neither is certain
    Unknown,
}

/// U on [lo, hi] as sum_k c[k] s^k, s = (2h - lo - hi) / (hi - lo) in [-1, 1].
#[derive(Clone, Copy)]
pub(super) struct Local {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) n: usize,
    pub(super) c: [f64; MAX_TERMS],
    /// the piece's value margin (U keeps its size on a part of the piece)
    pub(super) margin: f64,
    /// the slope margin, per unit of this s
    pub(super) slope_margin: f64,
}

impl Local {
    /// U on piece i of `table` (c0 and c1 as in `bounds`).
    pub(super) fn piece(table: &ChebyshevTable, i: usize, bounds: &Bounds) -> Local {
        let e = table.piece(i);
        let (lo, hi) = table.piece_range(i);
        let mut c = [0.0; MAX_TERMS];
        c[..e.len()].copy_from_slice(e);
        (c[0], c[1]) = (bounds.c0, bounds.c1);
        Local {
            lo,
            hi,
            n: e.len(),
            c,
            margin: bounds.margin,
            slope_margin: bounds.slope_margin,
        }
    }

    /// The bounds of this polynomial.
    pub(super) fn bounds(&self) -> Bounds {
        Bounds {
            c0: self.c[0],
            c1: self.c[1],
            tail: Tail::of(&self.c[..self.n]),
            margin: self.margin,
            slope_margin: self.slope_margin,
        }
    }

    /// The same U on [a, b] (inside [lo, hi]): q(sigma) = p(m + r sigma) with
    /// [m - r, m + r] the image of [a, b] in s, by Taylor shift (synthetic
    /// division, p(m + x) = sum_j d_j x^j) and the scaling d_j r^j.
    pub(super) fn on(&self, a: f64, b: f64) -> Local {
        let to_s = |h: f64| (2.0 * h - self.lo - self.hi) / (self.hi - self.lo);
        let (sa, sb) = (to_s(a), to_s(b));
        let (m, r) = (0.5 * (sa + sb), 0.5 * (sb - sa));
        let n = self.n;
        let mut c = self.c;
        for i in 0..n {
            for j in (i..n - 1).rev() {
                c[j] += m * c[j + 1];
            }
        }
        let mut rk = 1.0;
        for ck in &mut c[..n] {
            *ck *= rk;
            rk *= r;
        }
        Local {
            lo: a,
            hi: b,
            c,
            slope_margin: self.slope_margin * r,
            ..*self
        }
    }
}
