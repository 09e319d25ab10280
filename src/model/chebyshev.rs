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

/// A piecewise Chebyshev interpolant of one function on [lo, hi].
#[derive(Debug, Clone)]
pub struct ChebyshevTable {
    lo: f64,
    hi: f64,
    inv_width: f64,
    /// w / 2 = dh/dt
    half_width: f64,
    pieces: usize,
    stride: usize,
    coeffs: Vec<f64>,
}

/// The layout of a table: range, number of pieces and degree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// lower end of the range
    pub lo: f64,
    /// upper end of the range
    pub hi: f64,
    /// number of equal pieces
    pub pieces: usize,
    /// polynomial degree on each piece
    pub degree: usize,
}

impl Grid {
    /// All interpolation nodes, piece by piece (pieces * (degree + 1) of them).
    pub fn nodes(&self) -> Vec<f64> {
        let w = (self.hi - self.lo) / self.pieces as f64;
        let m = self.degree + 1;
        let mut out = Vec::with_capacity(self.pieces * m);
        for i in 0..self.pieces {
            let mid = self.lo + (i as f64 + 0.5) * w;
            for j in 0..m {
                let t = (std::f64::consts::PI * (j as f64 + 0.5) / m as f64).cos();
                out.push(mid + 0.5 * w * t);
            }
        }
        out
    }
}

impl ChebyshevTable {
    /// Builds the table from f at `grid.nodes()` (same order).
    pub fn from_values(grid: Grid, values: &[f64]) -> ChebyshevTable {
        let m = grid.degree + 1;
        assert_eq!(values.len(), grid.pieces * m, "one value per node");
        let basis = chebyshev_monomials(grid.degree);
        let mut coeffs = vec![0.0; grid.pieces * m];
        for i in 0..grid.pieces {
            let f = &values[i * m..(i + 1) * m];
            for (k, basis_k) in basis.iter().enumerate() {
                // a_k = (2/m) sum_j f_j cos(pi k (j + 1/2)/m), a_0 halved
                let mut a: f64 = f
                    .iter()
                    .enumerate()
                    .map(|(j, fj)| {
                        fj * (std::f64::consts::PI * k as f64 * (j as f64 + 0.5) / m as f64).cos()
                    })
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
        let w = (grid.hi - grid.lo) / grid.pieces as f64;
        ChebyshevTable {
            lo: grid.lo,
            hi: grid.hi,
            inv_width: 1.0 / w,
            half_width: 0.5 * w,
            pieces: grid.pieces,
            stride: m,
            coeffs,
        }
    }

    /// True when h is inside the tabulated range.
    #[inline]
    pub fn covers(&self, h: f64) -> bool {
        h >= self.lo && h <= self.hi
    }

    /// The tabulated range.
    pub fn range(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    #[inline]
    fn locate(&self, h: f64) -> (usize, f64) {
        let x = (h - self.lo) * self.inv_width;
        let i = (x as usize).min(self.pieces - 1);
        (i, 2.0 * (x - i as f64) - 1.0)
    }

    /// p(h); only meaningful when `covers(h)`.
    #[inline]
    pub fn eval(&self, h: f64) -> f64 {
        let (i, t) = self.locate(h);
        let c = &self.coeffs[i * self.stride..(i + 1) * self.stride];
        // Even and odd parts as two independent Horner chains in t^2 (half the
        // latency of one chain); plain mul + add, since f64::mul_add is a
        // software call on targets without FMA.
        let t2 = t * t;
        let (mut even, mut odd) = (0.0, 0.0);
        for (k, &ck) in c.iter().enumerate().rev() {
            if k % 2 == 0 {
                even = even * t2 + ck;
            } else {
                odd = odd * t2 + ck;
            }
        }
        even + t * odd
    }

    /// p(h) and p'(h).
    #[inline]
    pub fn eval_with_derivative(&self, h: f64) -> (f64, f64) {
        let (i, t) = self.locate(h);
        let c = &self.coeffs[i * self.stride..(i + 1) * self.stride];
        let (mut p, mut dp) = (0.0_f64, 0.0_f64);
        for &ck in c.iter().rev() {
            dp = dp * t + p;
            p = p * t + ck;
        }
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
        let anti = |i: usize, t: f64| {
            let c = &self.coeffs[i * self.stride..(i + 1) * self.stride];
            let mut acc = 0.0;
            for (k, &ck) in c.iter().enumerate().rev() {
                acc = acc * t + ck / (k as f64 + 1.0);
            }
            acc * t
        };
        let mut sum = 0.0;
        for i in ia..=ib {
            let t0 = if i == ia { ta } else { -1.0 };
            let t1 = if i == ib { tb } else { 1.0 };
            sum += anti(i, t1) - anti(i, t0);
        }
        sum * self.half_width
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
        let grid = Grid {
            lo: -3.0,
            hi: 5.0,
            pieces: 16,
            degree: 13,
        };
        let values: Vec<f64> = grid
            .nodes()
            .into_iter()
            .map(|h| (0.7 * h).sin() * (-0.1 * h * h).exp())
            .collect();
        let t = ChebyshevTable::from_values(grid, &values);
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
}
