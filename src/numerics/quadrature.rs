//! Gauss-Legendre quadrature on graded composite panels.
//!
//! ```text
//! integral_a^b f(u) du  ~=  sum_panels (w/2) sum_i w_i f(mid + (w/2) x_i)
//! ```
//! with the n-point Gauss-Legendre nodes x_i, weights w_i on [-1, 1] (exact for
//! polynomials of degree 2n - 1). Nodes are computed once by Newton's method on
//! the Legendre recurrence (Golub-Welsch accuracy, ~1 ulp).
//!
//! References: Davis & Rabinowitz, *Methods of Numerical Integration*, 2nd ed., ch. 2.

use std::sync::OnceLock;

/// Gauss-Legendre rule on [-1, 1].
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    /// nodes on [-1, 1], ascending
    pub nodes: Vec<f64>,
    /// the weight of each node
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    /// The n-point rule (n >= 1).
    pub fn new(n: usize) -> Self {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            // Tricomi's initial guess, then Newton on P_n.
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (p, d) = legendre(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre(n, x);
            if d != 0.0 {
                dp = d;
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        GaussLegendre { nodes, weights }
    }

    /// integral of f over [a, b] with this rule on one panel.
    #[inline]
    pub fn panel(&self, a: f64, b: f64, f: &mut impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut sum = 0.0;
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            sum += w * f(mid + half * x);
        }
        sum * half
    }
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// The 20-point rule used for the GW integrals (exact to degree 39).
pub fn gl20() -> &'static GaussLegendre {
    static RULE: OnceLock<GaussLegendre> = OnceLock::new();
    RULE.get_or_init(|| GaussLegendre::new(20))
}

/// The 8-point rule used to integrate the tabulated force (exact to degree 15).
pub fn gl8() -> &'static GaussLegendre {
    static RULE: OnceLock<GaussLegendre> = OnceLock::new();
    RULE.get_or_init(|| GaussLegendre::new(8))
}

/// Composite rule on [a, b]: panels no wider than `width(u)` at their left end.
///
/// `width` lets the caller grade panels towards a nearby singularity (for a pole
/// at distance r from u, a width of about r/2 keeps the Bernstein-ellipse
/// convergence rate of every panel the same).
pub fn composite(
    rule: &GaussLegendre,
    a: f64,
    b: f64,
    width: impl Fn(f64) -> f64,
    mut f: impl FnMut(f64) -> f64,
) -> f64 {
    let mut sum = 0.0;
    let mut left = a;
    while left < b {
        let w = width(left).max(1e-3 * (b - a));
        let right = if left + 1.01 * w >= b { b } else { left + w };
        sum += rule.panel(left, right, &mut f);
        left = right;
    }
    sum
}

/// integral_a^b f, split at a, b and the `cuts` inside [a, b] (where f is
/// not smooth), each piece on 8-point Gauss-Legendre panels graded
/// geometrically towards both of its ends.
pub fn graded(mut cuts: Vec<f64>, a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    cuts.extend([a, b]);
    cuts.retain(|&x| (a..=b).contains(&x));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts.windows(2)
        .map(|w| {
            let (x0, x1) = (w[0], w[1]);
            let mid = 0.5 * (x0 + x1);
            composite(gl8(), x0, mid, |u| 0.5 * (u - x0) + 1e-9, &f)
                + composite(gl8(), mid, x1, |u| 0.5 * (x1 - u).max(1e-9), &f)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let rule = GaussLegendre::new(8);
        for k in 0..16 {
            let exact = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            let got = rule.panel(-1.0, 1.0, &mut |x: f64| x.powi(k));
            assert!((got - exact).abs() < 1e-15, "x^{k}: {got} vs {exact}");
        }
        let wsum: f64 = gl20().weights.iter().sum();
        assert!((wsum - 2.0).abs() < 1e-14);
    }

    #[test]
    fn composite_integrates_a_graded_rational_function() {
        // integral_0^1 1/(0.01 + u) du = ln(101)
        let got = composite(gl20(), 0.0, 1.0, |u| 0.5 * (0.01 + u), |u| 1.0 / (0.01 + u));
        assert!((got - 101f64.ln()).abs() < 1e-14, "{got}");
    }
}
