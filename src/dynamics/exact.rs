//! The exact energy solution: outcome, e and h_min with no time stepping.
//!
//! Without rate-dependent terms the kinetic energy along a stroke on one
//! branch is a function of h alone (docs/MODEL.md section 6):
//! ```text
//! U(h, branch) = E(h, branch) + p h                 (potential; work a -> b is U(a) - U(b))
//! KE(h)        = KE_start + U(h_start) - U(h)
//! ```
//! A stroke ends at the first root of KE past its start, or (outward) at h0.
//! The path is marched in small steps (0.05 sigma, wider past |h| = 40 where
//! everything varies slowly); in each step a root is caught either by the sign
//! of KE at its end or, for a KE that dips below zero and recovers inside the
//! step, by the sign change of dKE/dpath (= the force along the motion) that a
//! minimum needs. Roots and extrema are refined by bisection to a few ulps.
//! The stick rule is applied at each root with f = -dE/dh from the same
//! potential, so this path shares no code with the ODE's force tables.

use super::results::Outcome;
use super::scene::{Dimless, Scene, check_speed};
use crate::error::{Param, Result};
use crate::model::{Branch, Energy};

/// The result of the exact solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactRun {
    /// how the run ends
    pub outcome: Outcome,
    /// V_out (0 unless rebound)
    pub v_out: f64,
    /// e = V_out / V_in
    pub e: f64,
    /// first maximum approach, in sigma
    pub h_min: f64,
    /// reversals
    pub reversals: u32,
    /// where the run ends, in sigma
    pub h_final: f64,
}

/// How a stroke ends.
enum End {
    Root(f64),
    Reached(f64),
}

struct Path<'a> {
    energy: &'a Energy,
    branch: Branch,
    preload: f64,
    /// KE_start + U(h_start)
    total: f64,
    /// -1 inward, +1 outward
    dir: f64,
}

impl Path<'_> {
    /// (KE, dKE/dpath) at h.
    fn ke(&self, h: f64) -> (f64, f64) {
        let (e, de) = self.energy.eval(h, self.branch);
        let u = e + self.preload * h;
        let du = de + self.preload;
        (self.total - u, -self.dir * du)
    }

    /// Bisection for the sign change of KE (or, with `slope`, of dKE/dpath) between a and b.
    fn bisect(&self, mut a: f64, mut b: f64, slope: bool) -> f64 {
        let val = |h: f64| {
            let (k, d) = self.ke(h);
            if slope { d } else { k }
        };
        let positive_a = val(a) > 0.0;
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m == a || m == b {
                break;
            }
            if (val(m) > 0.0) == positive_a {
                a = m;
            } else {
                b = m;
            }
        }
        b
    }

    /// The first root of KE past `start`, or the arrival at `stop`.
    fn first_end(&self, start: f64, stop: Option<f64>) -> End {
        let mut a = start;
        let (mut ke_a, mut d_a) = self.ke(a);
        loop {
            let step = 0.05 * (a.abs() / 40.0).max(1.0);
            let mut b = a + self.dir * step;
            let last = stop.is_some_and(|s| self.dir * (b - s) >= 0.0);
            if let (true, Some(s)) = (last, stop) {
                b = s;
            }
            let (ke_b, d_b) = self.ke(b);
            if ke_b <= 0.0 {
                // Left bracket with KE > 0: a itself, or the maximum inside when KE(a) = 0.
                let left = if ke_a > 0.0 {
                    a
                } else {
                    self.bisect(a, b, true)
                };
                return End::Root(self.bisect(left, b, false));
            }
            if d_a < 0.0 && d_b > 0.0 {
                let m = self.bisect(a, b, true);
                if self.ke(m).0 <= 0.0 {
                    return End::Root(self.bisect(a, m, false));
                }
            }
            if last {
                return End::Reached(ke_b);
            }
            (a, ke_a, d_a) = (b, ke_b, d_b);
        }
    }
}

/// Solves the impact of `scene` at `velocity` [m/s] exactly; refuses scenes
/// with rate-dependent terms.
pub fn solve(scene: &Scene, velocity: f64) -> Result<ExactRun> {
    check_speed(Param::Velocity, velocity)?;
    scene.require_conservative("an exact impact")?;
    let v_in = velocity / scene.velocity_scale();
    Ok(solve_dimless(
        scene.energy(),
        &scene.dimless(),
        v_in,
        scene.spec().max_reversals,
    ))
}

/// The exact solution in dimensionless units (the scene's own potentials).
fn solve_dimless(energy: &Energy, scene: &Dimless, v_in: f64, max_reversals: u32) -> ExactRun {
    let p = scene.preload;
    let mut branch = Branch::Load;
    let mut h = scene.h0;
    let mut ke = 0.5 * v_in * v_in;
    let mut reversals = 0;
    let mut h_min = f64::NAN;
    let finish = |outcome, v_out: f64, h_min: f64, reversals, h_final| ExactRun {
        outcome,
        v_out,
        e: v_out / v_in,
        h_min,
        reversals,
        h_final,
    };
    loop {
        let (e_start, _) = energy.eval(h, branch);
        let path = Path {
            energy,
            branch,
            preload: p,
            total: ke + e_start + p * h,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
        };
        let stop = (branch == Branch::Unload).then_some(scene.h0);
        match path.first_end(h, stop) {
            End::Reached(ke_out) => {
                return finish(
                    Outcome::Rebound,
                    (2.0 * ke_out).sqrt(),
                    h_min,
                    reversals,
                    scene.h0,
                );
            }
            End::Root(hr) => {
                reversals += 1;
                if reversals == 1 {
                    h_min = hr;
                }
                let f_load = -energy.eval(hr, Branch::Load).1 - p;
                let f_unload = -energy.eval(hr, Branch::Unload).1 - p;
                branch = if f_unload > 0.0 {
                    Branch::Unload
                } else if f_load < 0.0 {
                    Branch::Load
                } else {
                    return finish(Outcome::Stuck, 0.0, h_min, reversals, hr);
                };
                if reversals >= max_reversals {
                    return finish(Outcome::Captured, 0.0, h_min, reversals, hr);
                }
                h = hr;
                ke = 0.0;
            }
        }
    }
}
