//! The exact energy solution: outcome, e and h_min with no time stepping (a
//! [`Run`] without its time history).
//!
//! Without rate-dependent terms the kinetic energy along a stroke on one
//! branch is a function of h alone (docs/MODEL.md section 6):
//! ```text
//! U(h, branch) = E(h, branch) + p h                 (potential; work a -> b is U(a) - U(b))
//! KE(h)        = T - U(h),   T = KE_start + U(h_start)
//! ```
//! A stroke ends at the first root of KE past its start, or (outward) at h0.
//!
//! **Inside the GW tables** (|h| <= 40) U is a polynomial on each piece,
//! U = sum_k c_k s^k with s in [-1, 1] (E's coefficients, p h added to c_0 and
//! c_1), and since |s^k| <= 1 its coefficients bound it:
//! ```text
//! KE > 0 on the piece          if  T - c_0 - |c_1| - sum_{k>=2} |c_k| > 0
//! U monotone, dU/ds ~ sign c_1  if  |c_1| > sum_{k>=2} k |c_k|
//! ```
//! (each with a margin of 1e-12 of the size of the terms, for rounding). A
//! piece where KE > 0 is certain is passed with no evaluation; on a monotone
//! piece KE rises along the path (no root, no evaluation) or falls (one
//! evaluation at the far end decides); any other piece is re-expanded on its
//! halves, q(sigma) = U(m + r sigma), and each half judged the same way, down
//! to `MAX_DEPTH` (16) halvings, past which it is one step of the march below. A
//! root is refined by Newton's method on KE, whose derivative -(dE/dh + p) the
//! table gives with E, kept inside the bracket (else bisection) and finished
//! float by float. At 0.05 m/s on the smooth HDI a rebound takes 11
//! evaluations.
//!
//! **Outside the tables and for the sphere** (closed forms, no coefficients)
//! the path is split where the sign of f - p is certain on both branches:
//! deep in contact, h <= h_r = -((3/4 adhesion + pull_off + p) / hertz)^(2/3),
//! the Hertz term beats everything that pulls (f - p > 0), and the sphere out
//! of contact pulls (f - p < 0 for h >= 0 when adhesion or a pressing preload
//! acts; f - p = 0 when neither does); the bound is proved at
//! `Elastic::repulsive_below`. On such a stretch KE is monotone along the
//! path: where it rises or stays there is no root and nothing is evaluated;
//! where it falls, a trial point brackets the one root (deep in contact just
//! past where a (-h)^2.5 potential would have it, else at twice the tangent's
//! reach) and Newton's method (as on the tables) refines it: five or six
//! evaluations at any depth. Between them the path is marched in steps of
//! 0.05 sigma (widened by |h|/40 past |h| = 40), or as far as KE certainly
//! stays above half its value (KE / (2F), F a bound on |f - p| there); in
//! each short step a root is caught either by the sign of KE at its end or,
//! for a KE that dips below zero and recovers inside the step, by the sign
//! change of dKE/dpath (= the force along the motion) that a minimum needs.
//! Roots and extrema there are refined by bisection to adjacent floats.
//!
//! The stick rule is applied at each root with f = -dE/dh from the same
//! potential, so this path shares no code with the ODE's force tables.
//!
//! Elastic-plastic asperities have a potential per stroke only (the history
//! changes at each reversal): `march.rs` marches each stroke's work integral.
//! `walk.rs` makes both the stroke engine of the walk the ODE shares
//! (`dynamics::stroke_walk`: stroke to stroke, the stick rule, the stays in
//! the contact zone); `pieces.rs` the bounds on one table piece.

use super::run::Run;
use super::scene::{Dimless, Scene, check_speed};
use super::terms::ExactTerm;
use crate::error::{Error, Param, Result};
use crate::model::{Branch, CertainSign, Contact, Energy, ExactMethod};
use crate::numerics::chebyshev::ChebyshevTable;
use crate::numerics::roots::boundary;
use pieces::{Bounds, Local, Verdict};
use walk::End;

/// Halvings of a table piece before its judgement falls back to a step of the march.
const MAX_DEPTH: u32 = 16;

/// The power of the potential's leading term deep in contact: the Hertz
/// force's (-h)^1.5, integrated.
const HERTZ_POWER: f64 = 2.5;

struct Path<'a> {
    energy: &'a Energy,
    /// the GW table of this branch (None for the sphere)
    table: Option<&'a ChebyshevTable>,
    branch: Branch,
    preload: f64,
    /// KE_start + U(h_start)
    total: f64,
    /// -1 inward, +1 outward
    dir: f64,
    /// where the sign of f - p is certain on both branches
    signs: CertainSign,
}

impl Path<'_> {
    /// (KE, dKE/dh) at h: KE = T - (E + p h), dKE/dh = -(dE/dh + p).
    fn ke(&self, h: f64) -> (f64, f64) {
        let (e, de) = self.energy.eval(h, self.branch);
        (self.total - (e + self.preload * h), -(de + self.preload))
    }

    /// (KE, dKE/dpath) at h.
    fn ke_path(&self, h: f64) -> (f64, f64) {
        let (k, dk) = self.ke(h);
        (k, self.dir * dk)
    }

    /// The first root of KE past `start`, or the arrival at `stop`.
    fn first_end(&self, start: f64, stop: Option<f64>) -> End {
        let limit = stop.unwrap_or(self.dir * f64::INFINITY);
        let mut a = start;
        loop {
            let (b, root) = match self.table_span(a, limit) {
                Some((table, b)) => (b, self.scan_table(table, a, b)),
                None => {
                    let b = self.outside_end(a, limit);
                    (b, self.outside(a, b))
                }
            };
            if let Some(r) = root {
                return End::Root(r);
            }
            if b == limit {
                return End::Reached(self.ke(b).0);
            }
            a = b;
        }
    }

    /// Where the path from a towards `limit` leaves the table, when it runs inside it.
    fn table_span(&self, a: f64, limit: f64) -> Option<(&ChebyshevTable, f64)> {
        let table = self.table?;
        let (lo, hi) = table.range();
        let inside = table.covers(a) && !(self.dir > 0.0 && a == hi || self.dir < 0.0 && a == lo);
        let b = if self.dir > 0.0 {
            limit.min(hi)
        } else {
            limit.max(lo)
        };
        inside.then_some((table, b))
    }

    /// The end of the stretch outside the table that starts at a: the table's
    /// edge ahead, or `limit`.
    fn outside_end(&self, a: f64, limit: f64) -> f64 {
        match self.table.map(|t| t.range()) {
            Some((_, hi)) if self.dir < 0.0 && a > hi => limit.max(hi),
            Some((lo, _)) if self.dir > 0.0 && a < lo => limit.min(lo),
            _ => limit,
        }
    }

    /// The first root from a to b outside the tables (b may be infinite),
    /// stretch by stretch: where f - p has a certain sign s
    /// ([`Energy::certain_sign`]), dKE/dpath = dir (f - p) has the sign of
    /// dir s, so KE either rises or stays (no root, no evaluation) or falls
    /// (at most one root: [`Path::falling_root`]); elsewhere the march.
    fn outside(&self, a: f64, b: f64) -> Option<f64> {
        let (below, above) = (self.signs.repulsive_below, self.signs.attractive_above);
        let edges = if self.dir < 0.0 {
            [above, below]
        } else {
            [below, above]
        };
        let mut x = a;
        for edge in edges.into_iter().chain([b]) {
            // the next stretch, x to y, along the path and not past b
            let y = if self.dir < 0.0 {
                edge.max(b).min(x)
            } else {
                edge.min(b).max(x)
            };
            if y == x {
                continue;
            }
            let mid = 0.5 * (x + y);
            let sign = if mid <= below {
                1.0
            } else if mid >= above {
                -1.0
            } else {
                0.0
            };
            let flat = sign < 0.0 && self.signs.flat_above;
            let root = if sign == 0.0 {
                self.march(x, y)
            } else if self.dir * sign < 0.0 && !flat {
                self.falling_root(x, y)
            } else {
                None
            };
            if root.is_some() {
                return root;
            }
            x = y;
        }
        None
    }

    /// The root of a KE that falls strictly along the path from a (KE(a) >= 0)
    /// towards b (b may be infinite), if it has one before b: trial points
    /// from the last point with KE > 0 (see [`Path::trial_reach`]), then
    /// [`Path::newton`] in the bracket.
    fn falling_root(&self, a: f64, b: f64) -> Option<f64> {
        let (mut good, (mut k, mut d)) = (a, self.ke_path(a));
        if k <= 0.0 {
            return Some(a);
        }
        loop {
            let reach = if d < 0.0 {
                self.trial_reach(good, k / -d)
            } else {
                0.0
            };
            let step = reach.max(march_step(good));
            let x = if self.dir < 0.0 {
                (good - step).max(b)
            } else {
                (good + step).min(b)
            };
            let at_x = self.ke(x);
            if at_x.0 <= 0.0 {
                return Some(self.newton(good, x, at_x));
            }
            if x == b {
                return None;
            }
            (good, k, d) = (x, at_x.0, self.dir * at_x.1);
        }
    }

    /// How far past x (KE > 0 there, falling at the tangent's reach r = KE /
    /// |dKE/dpath|) the next trial point of [`Path::falling_root`] goes.
    ///
    /// Inward below `repulsive_below` the potential rises as the Hertz term's
    /// (-h)^2.5 (with lower powers of -h): for U - U(x) = C (a^2.5 - a_x^2.5),
    /// a = -h, with the slope at x, the root is at
    /// a = a_x (1 + 2.5 r / a_x)^(1/2.5). The trial goes 1% past it, so that
    /// it brackets the root and [`Path::newton`] starts next to it (the
    /// tangent overshoots a convex U by far: at 30 m/s on the smooth HDI the
    /// root is at h = -922, but twice the tangent's reach from the table's
    /// edge lands at h = -81600, and Newton took 14 evaluations to come back
    /// from there). Where the
    /// model falls short the trial is a new start, closer.
    ///
    /// Elsewhere (the sphere's adhesive pull out of contact) twice the
    /// tangent's reach: a concave KE is bracketed by the first trial, a
    /// convex one within a few, as the reach at least doubles the distance
    /// covered each time the tangent falls short.
    fn trial_reach(&self, x: f64, r: f64) -> f64 {
        if self.dir < 0.0 && x < 0.0 && x <= self.signs.repulsive_below {
            let a = -x;
            1.01 * a * ((1.0 + HERTZ_POWER * r / a).powf(1.0 / HERTZ_POWER) - 1.0)
        } else {
            2.0 * r
        }
    }

    /// The march from a to b (b may be infinite): the first root, if any.
    ///
    /// A step is 0.05 sigma (widened by |h|/40 past |h| = 40), or longer
    /// where KE cannot fall to zero: with |dKE/dh| = |f - p| <= F on the
    /// stretch ([`Energy::force_bound`]), KE stays above KE(a)/2 for
    /// KE(a) / (2 F) past a, and such a step needs no root search. (On the
    /// sphere's stretch between h_r and its contact edge this took an impact
    /// from 136 evaluations to 14, the roots included.)
    fn march(&self, mut a: f64, b: f64) -> Option<f64> {
        let mut at_a = self.ke_path(a);
        let bound = self.energy.force_bound(a.min(b), self.preload);
        loop {
            let base = march_step(a);
            let clear = 0.5 * at_a.0 / bound;
            let step = base.max(clear);
            let mut x = a + self.dir * step;
            let last = self.dir * (x - b) >= 0.0;
            if last {
                x = b;
            }
            let at_x = self.ke_path(x);
            if clear < base
                && let Some(r) = self.step_root(a, at_a, x, at_x)
            {
                return Some(r);
            }
            if last {
                return None;
            }
            (a, at_a) = (x, at_x);
        }
    }

    /// The root of one step [a, b] of the march, given (KE, dKE/dpath) at both ends.
    fn step_root(
        &self,
        a: f64,
        (ke_a, d_a): (f64, f64),
        b: f64,
        (ke_b, d_b): (f64, f64),
    ) -> Option<f64> {
        if ke_b <= 0.0 {
            // Left bracket with KE > 0: a itself, or the maximum inside when KE(a) = 0.
            let left = if ke_a > 0.0 {
                a
            } else {
                self.bisect(a, b, true)
            };
            return Some(self.bisect(left, b, false));
        }
        if d_a < 0.0 && d_b > 0.0 {
            let m = self.bisect(a, b, true);
            if self.ke(m).0 <= 0.0 {
                return Some(self.bisect(a, m, false));
            }
        }
        None
    }

    /// Bisection for the sign change of KE (or, with `slope`, of dKE/dpath) between a and b.
    fn bisect(&self, a: f64, b: f64, slope: bool) -> f64 {
        let val = |h: f64| {
            let (k, d) = self.ke_path(h);
            if slope { d } else { k }
        };
        let positive_a = val(a) > 0.0;
        boundary(a, b, |m| (val(m) > 0.0) == positive_a, 200)
    }

    /// The first root of KE on the table between a and b, piece by piece.
    fn scan_table(&self, table: &ChebyshevTable, a: f64, b: f64) -> Option<f64> {
        let last = table.piece_count() - 1;
        // The piece the path enters from a (at a boundary, the one ahead).
        let (mut i, _) = table.locate(a);
        let (lo, hi) = table.piece_range(i);
        if self.dir < 0.0 && a <= lo && i > 0 {
            i -= 1;
        } else if self.dir > 0.0 && a >= hi && i < last {
            i += 1;
        }
        let mut x = a;
        loop {
            let (lo, hi) = table.piece_range(i);
            let far = if self.dir > 0.0 { hi.min(b) } else { lo.max(b) };
            if self.dir * (far - x) > 0.0 {
                let bounds = Bounds::piece(table, i, self.preload, self.total);
                let root = self.decide(&bounds, x, far, || {
                    self.split(&Local::piece(table, i, &bounds), x, far, 0)
                });
                if root.is_some() {
                    return root;
                }
                x = far;
            }
            if x == b || (self.dir > 0.0 && i == last) || (self.dir < 0.0 && i == 0) {
                return None;
            }
            i = if self.dir > 0.0 { i + 1 } else { i - 1 };
        }
    }

    /// What `b` decides about KE on a stretch; with KE(from) >= 0:
    /// KE > 0 is certain if T - c0 - |c1| - tail > 0; U is monotone if
    /// |c1| > tail slope, and then dKE/dpath = -dir dU/dh has the sign of -dir c1.
    fn verdict(&self, b: &Bounds) -> Verdict {
        if self.total - b.c0 - b.c1.abs() - b.tail.value > b.margin {
            return Verdict::Clear;
        }
        if b.c1.abs() <= b.tail.slope + b.slope_margin {
            return Verdict::Unknown;
        }
        if -self.dir * b.c1 > 0.0 {
            Verdict::Clear
        } else {
            Verdict::Falls
        }
    }

    /// The first root of KE from `from` to `to` by the verdict of `b`
    /// (one evaluation at most), or by `unknown` when the bounds do not decide.
    fn decide(
        &self,
        b: &Bounds,
        from: f64,
        to: f64,
        unknown: impl FnOnce() -> Option<f64>,
    ) -> Option<f64> {
        match self.verdict(b) {
            Verdict::Clear => None,
            Verdict::Falls => {
                let at_to = self.ke(to);
                (at_to.0 <= 0.0).then(|| self.newton(from, to, at_to))
            }
            Verdict::Unknown => unknown(),
        }
    }

    /// The first root of KE from `from` to `to` (inside [q.lo, q.hi]), where
    /// KE(from) >= 0 is known: by the bounds of q, else on q's halves, else
    /// (past [`MAX_DEPTH`] halvings) as one step of the march.
    fn judge(&self, q: &Local, from: f64, to: f64, depth: u32) -> Option<f64> {
        self.decide(&q.bounds(), from, to, || {
            if depth >= MAX_DEPTH {
                self.step_root(from, self.ke_path(from), to, self.ke_path(to))
            } else {
                self.split(q, from, to, depth)
            }
        })
    }

    /// `judge` on q re-expanded on the stretch itself, or, if it is all of q, on its halves.
    fn split(&self, q: &Local, from: f64, to: f64, depth: u32) -> Option<f64> {
        let (lo, hi) = (from.min(to), from.max(to));
        if lo > q.lo || hi < q.hi {
            return self.judge(&q.on(lo, hi), from, to, depth + 1);
        }
        let mid = 0.5 * (from + to);
        let first = q.on(from.min(mid), from.max(mid));
        let second = q.on(mid.min(to), mid.max(to));
        self.judge(&first, from, mid, depth + 1)
            .or_else(|| self.judge(&second, mid, to, depth + 1))
    }

    /// The root between `good` (KE > 0, or the stroke's start) and `bad`
    /// (KE <= 0, with (KE, KE') there): of two adjacent floats around a sign
    /// change of KE, the one with KE <= 0 (as bisection to adjacent floats
    /// gives). Newton's method from `bad`, x <- x - KE / KE', each step kept
    /// inside the bracket (else bisection), then float by float once a step
    /// is within 4 ulps: from y, or from x itself when y falls on or past
    /// the bracket's end there (Newton from one side of a convex KE never
    /// moves `good`, and its last step can round onto `bad`; bisecting the
    /// whole bracket then cost ~45 evaluations deep in contact).
    fn newton(&self, mut good: f64, mut bad: f64, (mut k, mut dk): (f64, f64)) -> f64 {
        let mut x = bad;
        for _ in 0..100 {
            let y = x - k / dk;
            let inside = (y - good) * (bad - y) > 0.0;
            if (y - x).abs() <= 4.0 * ulp(x) {
                return if inside {
                    self.by_floats(y, self.ke(y).0 > 0.0, good, bad)
                } else {
                    self.by_floats(x, k > 0.0, good, bad)
                };
            }
            let y = if inside { y } else { 0.5 * (good + bad) };
            if y == good || y == bad {
                return bad;
            }
            (k, dk) = self.ke(y);
            x = y;
            if k > 0.0 {
                good = y;
            } else {
                bad = y;
            }
        }
        self.bisect(good, bad, false)
    }

    /// From x in [good, bad] (`positive`: KE(x) > 0), the adjacent pair
    /// around the sign change of KE, one float at a time (bisection if that
    /// takes long).
    fn by_floats(&self, mut x: f64, mut positive: bool, mut good: f64, mut bad: f64) -> f64 {
        let towards = |from: f64, to: f64| {
            if to > from {
                from.next_up()
            } else {
                from.next_down()
            }
        };
        for _ in 0..16 {
            // Walk towards the other sign; the pair is found at the first change.
            let (next, end) = if positive {
                good = x;
                (towards(x, bad), bad)
            } else {
                bad = x;
                (towards(x, good), good)
            };
            if next == end {
                return bad;
            }
            let next_positive = self.ke(next).0 > 0.0;
            if next_positive != positive {
                return if positive { next } else { x };
            }
            (x, positive) = (next, next_positive);
        }
        self.bisect(good, bad, false)
    }
}

/// The march's step at h: 0.05 sigma, widened by |h|/40 past |h| = 40 (also
/// the least a trial point of [`Path::falling_root`] moves).
fn march_step(h: f64) -> f64 {
    0.05 * (h.abs() / 40.0).max(1.0)
}

/// The spacing of floats at x.
fn ulp(x: f64) -> f64 {
    x.abs().next_up() - x.abs()
}

/// Solves the impact of `scene` at `velocity` [m/s] exactly; refuses scenes
/// with rate-dependent terms. With the air bearing (zeta_b = 0) the run is
/// the bearing's (`bearing.rs`): through its contacts until it flies,
/// sticks or reaches the horizon, timed.
pub fn solve(scene: &Scene, velocity: f64) -> Result<Run> {
    check_speed(Param::Velocity, velocity)?;
    scene.require_conservative("an exact impact")?;
    let v_in = velocity / scene.velocity_scale();
    if scene.bearing().is_some() {
        return bearing::solve(scene, v_in).map_err(|e| match e {
            Error::Singular { h, .. } => super::impact::singular(scene, velocity, h),
            e => e,
        });
    }
    if let Some(t) = scene
        .terms()
        .iter()
        .find(|t| t.exact() == ExactTerm::Potential)
    {
        return Err(Error::invalid(
            Param::Velocity,
            velocity,
            &format!(
                "is an exact impact with the scene term {t:?}, whose potential the exact engine marches in a bearing run only"
            ),
        ));
    }
    if scene.law().exact() == ExactMethod::Strokes {
        return march::solve(
            scene.law(),
            &scene.dimless(),
            scene.exact_slope(),
            v_in,
            scene.spec().max_reversals,
        );
    }
    solve_dimless(
        scene.energy(),
        &scene.dimless(),
        (scene.law().contact(), scene.exact_slope()),
        v_in,
        scene.spec().max_reversals,
    )
}

/// The strokes of the exact solution on the scene's own potentials, with
/// the linear potential p h of the scene's terms.
struct Potentials<'a> {
    energy: &'a Energy,
    p: f64,
    signs: CertainSign,
}

impl Potentials<'_> {
    /// The stroke from h with kinetic energy ke on `branch`.
    fn path(&self, branch: Branch, h: f64, ke: f64) -> Path<'_> {
        let (e_start, _) = self.energy.eval(h, branch);
        Path {
            energy: self.energy,
            table: self.energy.table(branch),
            branch,
            preload: self.p,
            total: ke + e_start + self.p * h,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            signs: self.signs,
        }
    }
}

impl walk::Strokes for Potentials<'_> {
    fn end(&self, branch: Branch, h: f64, ke: f64, _h_m: f64, stop: Option<f64>) -> End {
        self.path(branch, h, ke).first_end(h, stop)
    }

    fn ke_at(&self, branch: Branch, h: f64, ke: f64, _h_m: f64, to: f64) -> f64 {
        self.path(branch, h, ke).ke(to).0
    }

    /// f = -dE/dh from the same potential.
    fn force(&self, h: f64, branch: Branch, _h_m: f64) -> f64 {
        -self.energy.eval(h, branch).1
    }
}

/// The exact solution in dimensionless units (the scene's own potentials),
/// with the linear potential p h of the scene's terms ([`Scene::exact_slope`]);
/// its stays are those of the `contact` zone.
fn solve_dimless(
    energy: &Energy,
    scene: &Dimless,
    (contact, p): (Contact, f64),
    v_in: f64,
    max_reversals: u32,
) -> Result<Run> {
    let strokes = Potentials {
        energy,
        p,
        signs: energy.certain_sign(p),
    };
    walk::walk(&strokes, scene, (contact, p), v_in, max_reversals)
}

mod bearing;
mod march;
mod pieces;
mod walk;
