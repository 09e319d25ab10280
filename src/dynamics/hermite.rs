//! Quintic Hermite interpolation of one integrator step, for event location.
//!
//! Through (h, v, a) at both ends of a step [tau0, tau0 + dt], with s = (tau - tau0)/dt:
//! ```text
//! h(s) = sum of the six quintic Hermite basis functions times h0, dt v0, dt^2 a0, h1, dt v1, dt^2 a1
//! ```
//! The interpolant is exact for quintics, so its error is O(dt^6); the located
//! event is then polished by re-integration (see `events`).

/// The state at one instant (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// dimensionless time tau = t / t_s
    pub tau: f64,
    /// mean separation h = d / sigma
    pub h: f64,
    /// velocity h' (positive away from the disk)
    pub v: f64,
    /// acceleration h''
    pub a: f64,
}

/// The quintic through two samples.
#[derive(Debug, Clone, Copy)]
pub struct Quintic {
    tau0: f64,
    dt: f64,
    c: [f64; 6],
}

impl Quintic {
    /// The interpolant between `p` and `q` (q.tau > p.tau).
    pub fn new(p: &Sample, q: &Sample) -> Quintic {
        let dt = q.tau - p.tau;
        let (y0, d0, s0) = (p.h, p.v * dt, p.a * dt * dt);
        let (y1, d1, s1) = (q.h, q.v * dt, q.a * dt * dt);
        // Monomial coefficients of the quintic Hermite interpolant on [0, 1].
        let c0 = y0;
        let c1 = d0;
        let c2 = 0.5 * s0;
        let c3 = 10.0 * (y1 - y0) - 6.0 * d0 - 4.0 * d1 - 1.5 * s0 + 0.5 * s1;
        let c4 = -15.0 * (y1 - y0) + 8.0 * d0 + 7.0 * d1 + 1.5 * s0 - s1;
        let c5 = 6.0 * (y1 - y0) - 3.0 * (d0 + d1) - 0.5 * s0 + 0.5 * s1;
        Quintic {
            tau0: p.tau,
            dt,
            c: [c0, c1, c2, c3, c4, c5],
        }
    }

    /// tau at step fraction s.
    pub fn tau(&self, s: f64) -> f64 {
        self.tau0 + s * self.dt
    }

    /// h, v and a at step fraction s.
    pub fn eval(&self, s: f64) -> (f64, f64, f64) {
        let c = &self.c;
        let h = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
        let dh = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
        let d2h = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
        (h, dh / self.dt, d2h / (self.dt * self.dt))
    }

    /// The s in [lo, hi] where `g(h, v)` crosses zero, given g(lo) and g(hi) of
    /// opposite sign (or g(hi) = 0): bisection refined to machine precision.
    pub fn root_in(&self, mut lo: f64, mut hi: f64, g: impl Fn(f64, f64) -> f64) -> f64 {
        let g_at = |s: f64| {
            let (h, v, _) = self.eval(s);
            g(h, v)
        };
        let glo = g_at(lo);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (g_at(mid) > 0.0) == (glo > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }

    /// [`Quintic::root_in`] over the whole step.
    pub fn root(&self, g: impl Fn(f64, f64) -> f64) -> f64 {
        self.root_in(0.0, 1.0, g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quintic_hermite_is_exact_for_a_quintic() {
        let f = |t: f64| {
            (
                1.0 - 2.0 * t + 0.5 * t.powi(3) - 0.3 * t.powi(5),
                -2.0 + 1.5 * t * t - 1.5 * t.powi(4),
                3.0 * t - 6.0 * t.powi(3),
            )
        };
        let sample = |t: f64| {
            let (h, v, a) = f(t);
            Sample { tau: t, h, v, a }
        };
        let q = Quintic::new(&sample(0.3), &sample(1.1));
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            let (h, v, a) = q.eval(s);
            let (he, ve, ae) = f(q.tau(s));
            assert!((h - he).abs() < 1e-13 && (v - ve).abs() < 1e-12 && (a - ae).abs() < 1e-11);
        }
    }
}
