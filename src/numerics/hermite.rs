//! Quintic Hermite interpolation of one integrator step, for event location.
//!
//! Through (h, v, a) at both ends of a step [tau0, tau0 + dt], with s = (tau - tau0)/dt:
//! ```text
//! h(s) = sum of the six quintic Hermite basis functions times h0, dt v0, dt^2 a0, h1, dt v1, dt^2 a1
//! ```
//! The interpolant is exact for quintics, so its error is O(dt^6); the located
//! event is then polished by re-integration (see `events`).

/// Width of the final bracket of [`Quintic::root_in`] in step fractions (a few
/// units in the last place of s ~ 1).
pub const ROOT_WIDTH: f64 = 4.0 * f64::EPSILON;

/// Most iterations of [`Quintic::root_in`] (as many as plain bisection needs to
/// reach [`ROOT_WIDTH`] from [0, 1], which the bisection fallback guarantees).
const MAX_ROOT_STEPS: usize = 60;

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
    /// opposite sign (or g(hi) = 0): the end of the final bracket on g(hi)'s side.
    ///
    /// Illinois (regula falsi that halves the retained end's value when the same
    /// end is kept twice, so both ends move; superlinear, order ~1.44), with a
    /// bisection whenever the secant point is not strictly inside, until the
    /// bracket is [`ROOT_WIDTH`] wide: ~10 evaluations instead of 60 bisections.
    pub fn root_in(&self, mut lo: f64, mut hi: f64, g: impl Fn(f64, f64) -> f64) -> f64 {
        let g_at = |s: f64| {
            let (h, v, _) = self.eval(s);
            g(h, v)
        };
        let (mut glo, mut ghi) = (g_at(lo), g_at(hi));
        let lo_positive = glo > 0.0;
        let mut kept = 0_i8; // +1: lo moved last (hi kept), -1: hi moved last
        for _ in 0..MAX_ROOT_STEPS {
            if hi - lo <= ROOT_WIDTH {
                break;
            }
            let mut s = hi - ghi * (hi - lo) / (ghi - glo);
            if !(s > lo && s < hi) {
                s = 0.5 * (lo + hi);
            }
            let gs = g_at(s);
            if (gs > 0.0) == lo_positive {
                (lo, glo) = (s, gs);
                if kept == 1 {
                    ghi *= 0.5;
                }
                kept = 1;
            } else {
                (hi, ghi) = (s, gs);
                if kept == -1 {
                    glo *= 0.5;
                }
                kept = -1;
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
    fn root_matches_bisection_and_is_cheap() {
        // h(s) of a quintic with one crossing of h = 0.3 in [0, 1]
        let p = Sample {
            tau: 0.0,
            h: 1.0,
            v: -2.0,
            a: 0.5,
        };
        let q = Sample {
            tau: 1.0,
            h: -0.4,
            v: -0.3,
            a: 2.0,
        };
        let qu = Quintic::new(&p, &q);
        let calls = std::cell::Cell::new(0);
        let s = qu.root(|h, _| {
            calls.set(calls.get() + 1);
            h - 0.3
        });
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if qu.eval(mid).0 - 0.3 > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        assert!((s - hi).abs() <= 2.0 * ROOT_WIDTH, "{s} vs {hi}");
        assert!(qu.eval(s).0 <= 0.3, "s is on g(hi)'s side");
        assert!(calls.get() <= 20, "{} evaluations", calls.get());
    }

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
