//! The exact energy solution of a law whose force depends on the deepest
//! approach (the elastic-plastic laws: [`ExactMethod::Strokes`](crate::model::ExactMethod)).
//!
//! Between two reversals the history is fixed (h_m, the deepest approach so
//! far; on a stroke that goes deeper the force follows the virgin curve, which
//! the law takes as min(h_m, h)), so each stroke has a potential
//! and the kinetic energy is a function of the path alone:
//! ```text
//! KE(h) = KE_start + integral_start^h (f(h'; h_m, branch) - p) dh'    (h along the stroke)
//! ```
//! The path is marched in steps of 0.05 sigma (widened by 1/40 of the distance
//! to the nearest of the points below), cut at every
//! point where the force is not smooth (h_m, the sphere's contact edge -d_r,
//! its yield kinks, h = 0), each step's work taken from the law's closed form
//! or tables where it has them (`Law::step_work`: the sphere everywhere, the
//! ensemble where its elastic tables reach), else from the law's own work
//! integral (`Law::work`: the ensemble deeper than h = -1000, where the
//! correction changes on the scale 1 inside steps hundreds of sigma wide).
//! A root of KE is caught by the sign of KE at a step's end, or, for a KE that
//! dips below zero and recovers inside a step, by the sign change of the force
//! along the motion that such a minimum needs; it is refined by bracketed
//! Newton steps on KE (whose derivative is the force) down to adjacent floats.
//! The stick rule at each root uses the same force with the updated history.
//! Nothing here shares the ODE's time stepping; the force law and its step
//! work are shared (both are checked against adaptive quadrature of the force
//! on their own, in `model::force::plastic`).

use super::walk::{End, Strokes, walk};
use crate::dynamics::run::Run;
use crate::dynamics::scene::Dimless;
use crate::error::Result;
use crate::model::{Branch, Law};
use crate::numerics::roots::boundary;

/// The march's step near contact [sigma].
const STEP: f64 = 0.05;

/// One stroke: the law on one branch with a fixed history, moving `dir`.
struct Stroke<'a> {
    law: &'a dyn Law,
    branch: Branch,
    h_m: f64,
    preload: f64,
    dir: f64,
}

impl Stroke<'_> {
    /// dKE/dh = f - p.
    fn slope(&self, h: f64) -> f64 {
        self.law.force(h, 0.0, self.branch, self.h_m) - self.preload
    }

    /// KE gained moving from a to b (either order): integral_a^b (f - p) dh
    /// (dKE = h'' dh whichever way the slider moves): the law's step work
    /// where it has one (closed form or exact on its tables), else its work
    /// integral.
    fn gain(&self, a: f64, b: f64) -> f64 {
        let (lo, hi, sign) = if a <= b { (a, b, 1.0) } else { (b, a, -1.0) };
        let deepest = Some(self.h_m);
        let work = self
            .law
            .step_work(lo, hi, self.branch, deepest)
            .unwrap_or_else(|| self.law.work(lo, hi, self.branch, deepest));
        sign * work - self.preload * (b - a)
    }

    /// Where the march must cut: the points where the force is not smooth.
    fn kinks(&self) -> Vec<f64> {
        self.law.kinks(self.h_m)
    }

    /// Marches from `start` with kinetic energy `ke` until KE = 0 or, moving
    /// out, h reaches `stop`.
    fn walk(&self, start: f64, mut ke: f64, stop: Option<f64>) -> End {
        let kinks = self.kinks();
        let mut a = start;
        loop {
            // widened with the distance to the nearest kink (where the LJ
            // term and the contact edge vary on the scale of a few sigma)
            let near = kinks
                .iter()
                .fold(f64::INFINITY, |m, k| m.min((a - k).abs()));
            let mut b = a + self.dir * (STEP + near / 40.0);
            for &k in &kinks {
                if (k - a) * self.dir > 1e-15 * (1.0 + a.abs()) && (k - b) * self.dir < 0.0 {
                    b = k;
                }
            }
            let last = stop.is_some_and(|h0| (b - h0) * self.dir >= 0.0);
            if let (true, Some(h0)) = (last, stop) {
                b = h0;
            }
            let end = ke + self.gain(a, b);
            if end <= 0.0 {
                return End::Root(self.root(a, ke, b));
            }
            // a minimum inside the step: the force along the motion turns from
            // against it to with it
            let along = |h: f64| self.dir * self.slope(h);
            if along(a) < 0.0 && along(b) > 0.0 {
                let m = boundary(a, b, |h| along(h) < 0.0, 200);
                if ke + self.gain(a, m) <= 0.0 {
                    return End::Root(self.root(a, ke, m));
                }
            }
            if last {
                return End::Reached(end);
            }
            (a, ke) = (b, end);
        }
    }

    /// The root of KE in (a, b] (KE(a) = `ke` > 0 >= KE(b)): Newton steps on
    /// KE(x) = ke + integral_a^x (f - p), kept inside the bracket.
    fn root(&self, a: f64, ke: f64, b: f64) -> f64 {
        let k = |x: f64| ke + self.gain(a, x);
        let (mut good, mut bad) = (a, b);
        let mut x = b;
        for _ in 0..200 {
            let kx = k(x);
            if kx > 0.0 {
                good = x;
            } else {
                bad = x;
            }
            if (bad - good).abs() <= 2.0 * f64::EPSILON * (1.0 + good.abs()) {
                break;
            }
            let d = self.slope(x);
            let next = x - kx / d;
            let inside = (next - good) * (next - bad) < 0.0;
            x = if inside && d != 0.0 {
                next
            } else {
                0.5 * (good + bad)
            };
        }
        bad
    }
}

/// The strokes of an elastic-plastic law, with the linear potential p h of
/// the scene's terms.
struct Marched<'a> {
    law: &'a dyn Law,
    p: f64,
}

impl Marched<'_> {
    /// The stroke on `branch` with the history h_m.
    fn stroke(&self, branch: Branch, h_m: f64) -> Stroke<'_> {
        Stroke {
            law: self.law,
            branch,
            h_m,
            preload: self.p,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
        }
    }
}

impl Strokes for Marched<'_> {
    fn end(&self, branch: Branch, h: f64, ke: f64, h_m: f64, stop: Option<f64>) -> End {
        self.stroke(branch, h_m).walk(h, ke, stop)
    }

    /// KE at `to`: the stroke's gain from h, cut at the kinks in between (as
    /// the march cuts its steps).
    fn ke_at(&self, branch: Branch, h: f64, ke: f64, h_m: f64, to: f64) -> f64 {
        let stroke = self.stroke(branch, h_m);
        let mut cuts: Vec<f64> = stroke
            .kinks()
            .into_iter()
            .filter(|k| (k - h) * (k - to) < 0.0)
            .collect();
        cuts.sort_by(|a, b| (stroke.dir * (a - b)).total_cmp(&0.0));
        let mut a = h;
        let mut ke = ke;
        for b in cuts.into_iter().chain([to]) {
            ke += stroke.gain(a, b);
            a = b;
        }
        ke
    }

    fn force(&self, h: f64, branch: Branch, h_m: f64) -> f64 {
        self.law.force(h, 0.0, branch, h_m)
    }
}

/// The exact solution of `law` (elastic-plastic) in dimensionless units,
/// with the linear potential p h of the scene's terms ([`crate::dynamics::Scene::exact_slope`]).
pub(super) fn solve(
    law: &dyn Law,
    scene: &Dimless,
    p: f64,
    v_in: f64,
    max_reversals: u32,
) -> Result<Run> {
    let strokes = Marched { law, p };
    walk(&strokes, scene, (law.contact(), p), v_in, max_reversals)
}
