//! The exact solution of a bearing run (docs/MODEL.md section 14) with
//! zeta_b = 0 and no rate-dependent term. Each stroke is conservative, so
//! along it the kinetic energy is a function of h alone, with the terms'
//! potentials (the bearing's U_b, the preload's p h) added to both branch
//! potentials, and the time is its quadrature:
//! ```text
//! U(h, branch) = E(h, branch) + sum_i U_i(h)         (E: the elastic law's potential)
//! KE(h)        = T - U(h),   T = KE_start + U(h_start)
//! tau_b - tau_a = integral_a^b dh / sqrt(2 KE(h))    (V = dh/dtau, KE = V^2 / 2)
//! ```
//! The run is the walk both engines share (`stroke_walk`, [`StopRule::Flight`]):
//! contact by contact to the horizon, the stick rule at each root, the flight
//! certificate at the start and at the reversals outside the zone.
//!
//! **Roots.** Where the total force -dU/dh has a certain sign (deep in
//! contact, where the law's Hertz term beats what pulls and the bearing
//! pushes out; for the sphere above its contact edge and d_f) KE is
//! monotone along the path, and there is no root where it rises and one
//! where it falls (bracketed by trial points at twice the tangent's reach).
//! Elsewhere the path is marched in steps of [`NEAR_STEP`] inside and
//! within 1 sigma of the contact zone (where the law's force changes on
//! the scale sigma) and 1/8 of the distance to the zone's edge beyond (at
//! least 1 sigma: there only the LJ tail, which varies on the scale of
//! that distance, and the terms act); inside the law's table a step is
//! doubled (up to [`CLEAR_DOUBLINGS`] times) while KE certainly stays above
//! 0 on it, KE(a) - |x - a| M > margin with M a bound on |dU/dh| there
//! ([`Path::clear_step`]): such a step holds no root and no dip. A root is caught by the sign of KE at a step's end or, for a KE
//! that dips below zero and recovers inside the step, by the sign change
//! (falling to rising) of dKE/dpath that its minimum needs (a minimum where
//! the pushes and pulls on the slider balance: in a 10-contact run with
//! adhesion at 500 kHz, 9 of them, all on rebounds inside the zone;
//! [`dip`] decides it by regula falsi on dKE/dpath in a few evaluations);
//! it is refined
//! by bracketed Newton steps on KE (dKE/dh = -dU/dh comes with U) to
//! adjacent floats. A dip is missed only if the total force -dU/dh has two
//! zeros inside one step: two equilibria closer than the step, which the
//! bearing (linear or stiffening, strictly monotone) and the law make only
//! near a fold of the flying height (section 15), where a slider that
//! grazes the dip is the marginal case of a sticking threshold.
//!
//! **Times.** Each stroke is cut at the zone's edge (the stay's entry or
//! exit time) and at the law's kinks (the sphere's h = 0), and on each
//! stretch [a, b]
//! ```text
//! h = a + (b - a) sin^2(theta),  tau_b - tau_a = integral_0^(pi/2) |b - a| sin(2 theta) / sqrt(2 KE(h)) dtheta
//! ```
//! At a simple turning point (KE = 0 with a force F != 0 there, every
//! reversal) KE ~ |F| |h - root| ~ sin^2 (or cos^2), so the square root's
//! zero cancels against sin(2 theta) and the integrand is as smooth as the
//! potential (for a harmonic U between two turning points it is constant).
//! Each half, theta in [0, pi/4] and [pi/4, pi/2] (h from each end to the
//! middle, one turning point each), is integrated by adaptive Gauss-Kronrod
//! ([`crate::numerics::kronrod`], the 21-point rule) to [`QUAD_TOL`]
//! (1e-9) on the estimate |K21 - G10|, which is G10's error: K21,
//! returned, is far more accurate. Measured on the 38 stretches of a
//! 10-contact run with adhesion (500 kHz, 0.05 m/s), against K21 on 4
//! fixed panels per half: K21 within 4.2e-12 of the stretch's time and the
//! 15-point rule used before (at the same 1e-9 on |K15 - G7|) within
//! 3.5e-12, both worst on the slowest approach (KE = 9e-4 at the zone's
//! edge); the reference on 8 panels is up to 2.0e-12 from it (KE's rounding
//! near the turning points), so the two rules are equally good to within
//! that noise. K21 takes 42 to 84 evaluations a stretch,
//! the 15-point rule 60 to 120 (the 15-point rule against 32-point
//! Gauss-Legendre on four panels, measured before on these stretches and
//! those without adhesion: within 9.1e-13; with its estimate at 1e-8, one
//! stretch was 1.1e-11 off). The quadrature reads U alone
//! ([`Energy::value`]: no force, no slope). Tighter
//! estimates do not help: below about 1e-11 they reach KE's rounding
//! noise near the turning points, and the halvings then run to the panel
//! limit and add that noise up: with the estimate at 1e-11 on the whole
//! stretch, used before, the ODE at accuracy 1e-10 was up to 1.1e-10 of
//! the time off the last contact of a 500-contact run, and 3.3e-8 off the
//! end of a stroke that stops at a near-double turning point; with this
//! rule it agrees to 2.5e-12 and 8.5e-12 there (45 runs: the three
//! surfaces, 0.01 to 1 m/s, 500 kHz; one of them, intermediate at 1 m/s,
//! moved away from the ODE, 2.9e-11 -> 1.2e-10, within the ODE's own
//! error at that speed). A near-double
//! turning point (|F| small at the root: a slider that barely turns at the
//! top of a barrier) leaves a peak of width ~ sqrt(|F| / (c L)) in theta at
//! that end (KE ~ |F| (h - r) + c (h - r)^2, L = |b - a|), which the
//! halvings resolve at a cost of about log(1 / |F|) panels; an exact double
//! root (an equilibrium) is not reached in finite time and never ends a
//! stroke. Rounding limits the times: KE = T - U is exact only to
//! ~1e-16 |U| (at a node where it rounds to <= 0, within rounding of a
//! root, the integrand takes the root's linear KE, |F| |h - root|), and a
//! root is known to adjacent floats, in the last of which the slider spends
//! sqrt(2 ulp(h) / |F|) (about 3e-7 t_s at |F| = 1e-2 F_s): per stroke an
//! error of that order, far below the ODE's at its tightest tolerance.
//!
//! The horizon is a time: the stroke it falls in is cut where the time
//! reaches it (Newton on the time, dtau/dh = 1 / |V|, kept in a bracket),
//! and the run ends there (bouncing), as the ODE's.
//!
//! **Reuse.** A stroke's leg (its root, its stretches' times, its crossing
//! of the zone's edge) is a function of its branch and its start's h and V
//! alone: the potential is the same at every contact (zeta_b = 0, elastic
//! asperities), and the start's time only shifts it. The last leg of each
//! branch is kept, and a stroke that starts from the same state, bit for
//! bit, takes it again (the same inputs give the same outputs: the run is
//! the same to the last bit). This is every contact of a run without
//! losses (no adhesion: each rebound gives back what the approach took,
//! and the roots land on the same floats). The walk's checks (the flight
//! certificate at each reversal outside the zone, the interface's loss of
//! each stroke) climb over the same points at every such contact, so the
//! values of U they use are kept too ([`Timed::climb`]'s table): 5
//! evaluations per contact instead of 591 at 1 MHz, 0.2 m/s. With
//! adhesion each contact loses energy and every leg is computed: 311
//! evaluations per contact at 500 kHz, 0.05 m/s (342 before the barrier
//! bound let the certificate skip its climbs at a swing's top, 421 before
//! the cleared steps, 475 with the 15-point rule, 684 with it on the whole
//! stretch to 1e-11 and the dips bisected to adjacent floats), 252 of them
//! the four stretches' quadratures, the rest the two roots' marches and
//! refinement and the walk's checks.

use super::pieces::Bounds;
use crate::dynamics::certificate::FLIGHT_MARGIN;
use crate::dynamics::run::{Losses, Run, Stats, StopRule, Timing, TraceKind};
use crate::dynamics::scene::Scene;
use crate::dynamics::stroke_walk::zone_edge;
use crate::dynamics::stroke_walk::{
    self, Ask, Crossing, FirstBounce, Rules, StrokeDone, StrokeEngine, walk_strokes,
};
use crate::dynamics::terms::SceneTerm;
use crate::error::{Error, Param, Result};
use crate::model::{Branch, Energy, ExactMethod};
use crate::numerics::chebyshev::ChebyshevTable;
use crate::numerics::hermite::Sample;
use crate::numerics::roots::boundary;
use crate::numerics::{kronrod, sin_cos};
use std::cell::{Cell, RefCell};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
use std::sync::Arc;

/// The largest step of the march inside and within 1 sigma of the contact zone \[sigma\].
const NEAR_STEP: f64 = 0.25;

/// The most doublings of a march step that KE's bound clears ([`Path::clear_step`]):
/// 2^8 NEAR_STEP = 64 sigma, the reach of the law's table from the zone.
const CLEAR_DOUBLINGS: u32 = 8;

/// The relative tolerance of the time quadrature on each half of a stretch
/// (theta in [0, pi/4] and [pi/4, pi/2]: each holds one end and its
/// turning point) on its error estimate |K21 - G10|, which bounds G10's
/// error; K21, which is returned, is far better (module documentation: on
/// the 38 stretches of a 10-contact run with adhesion, K21 is within
/// 4.2e-12 of K21 on 4 fixed panels per half, the 15-point rule within
/// 3.5e-12, and the reference on 8 panels within 2.0e-12 of it).
const QUAD_TOL: f64 = 1e-9;

/// The relative tolerance on the time of the horizon's cut inside a
/// stretch ([`Path::at_time`]).
pub(crate) const TIME_TOL: f64 = 1e-11;

/// Steps of one stroke's march before it is an error (a stroke that never
/// turns: the potentials of a bearing run rise without bound both ways).
const MAX_STEPS: u32 = 1_000_000;

/// The potential of a bearing run: the elastic law's E on each branch and
/// the terms' potentials, with its evaluations counted.
struct Potential<'a> {
    energy: &'a Energy,
    terms: &'a [Arc<dyn SceneTerm>],
    evals: Cell<u64>,
    /// per branch (load, unload) and table piece, once asked: a bound on
    /// |dE/dh| from the piece up and the size of the terms there ([`Potential::slope_above`])
    pieces: [PieceBounds; 2],
    /// per load-table piece, once asked: a bound on the law's push -dE/dh
    /// over it (0 where it certainly pulls) and the size of its terms
    /// ([`Potential::push_work`])
    pushes: PieceBounds,
}

/// Per table piece, once asked: a bound and the size of the piece's terms
/// (for the margin against rounding).
type PieceBounds = RefCell<Vec<Option<(f64, f64)>>>;

/// What one table piece's coefficients bound ([`Bounds`]: E = c_0 + c_1 t +
/// rest on t in [-1, 1], |d rest/dt| <= the tail's slope), per unit of h
/// (dt/dh = 2/w).
struct PieceSlope {
    /// |dE/dh| <= (|c_1| + tail slope) 2/w
    steepest: f64,
    /// the push f = -dE/dh <= max(0, -c_1 + tail slope) 2/w
    push: f64,
    /// |c_0| + |c_1| + the tail's value bound: the size the margins scale with
    size: f64,
}

impl PieceSlope {
    fn of(table: &ChebyshevTable, i: usize) -> PieceSlope {
        let b = Bounds::piece(table, i, 0.0, 0.0);
        let (lo, hi) = table.piece_range(i);
        let dt_dh = 2.0 / (hi - lo);
        PieceSlope {
            steepest: (b.c1.abs() + b.tail.slope) * dt_dh,
            push: (b.tail.slope - b.c1).max(0.0) * dt_dh,
            size: b.c0.abs() + b.c1.abs() + b.tail.value,
        }
    }
}

impl<'a> Potential<'a> {
    /// The potential of `scene`'s bearing run, no evaluation yet.
    fn of(scene: &'a Scene) -> Potential<'a> {
        Potential {
            energy: scene.energy(),
            terms: scene.terms(),
            evals: Cell::new(0),
            pieces: Default::default(),
            pushes: Default::default(),
        }
    }

    /// (U, dU/dh) at h on `branch` (NaN below a stiffening bearing's floor).
    fn eval(&self, h: f64, branch: Branch) -> (f64, f64) {
        self.evals.set(self.evals.get() + 1);
        let (mut u, mut du) = self.energy.eval(h, branch);
        for t in self.terms {
            u += t.potential(h).unwrap_or(0.0);
            du -= t.force(h, 0.0);
        }
        (u, du)
    }

    /// A bound on |dE/dh| over the pieces i and above of `branch`'s table
    /// (h from piece i's start to the table's top), and the largest size of
    /// their terms (for the margin against rounding): the largest
    /// [`PieceSlope`] there. Kept per run, filled from the top down to the
    /// lowest piece asked.
    fn slope_above(&self, table: &ChebyshevTable, branch: Branch, i: usize) -> (f64, f64) {
        let mut above = self.pieces[usize::from(branch == Branch::Unload)].borrow_mut();
        if above.is_empty() {
            above.resize(table.piece_count(), None);
        }
        if let Some(known) = above[i] {
            return known;
        }
        let mut top = i;
        while top + 1 < above.len() && above[top + 1].is_none() {
            top += 1;
        }
        let mut bound = above.get(top + 1).copied().flatten().unwrap_or((0.0, 0.0));
        for k in (i..=top).rev() {
            let piece = PieceSlope::of(table, k);
            bound = (bound.0.max(piece.steepest), bound.1.max(piece.size));
            above[k] = Some(bound);
        }
        bound
    }

    /// (W, size): W >= the integral over [lo, hi] (inside the load table) of
    /// the law's push max(f, 0), f = -dE/dh, and the largest size of the
    /// pieces' terms there: each piece's [`PieceSlope::push`] times its part
    /// of [lo, hi].
    fn push_work(&self, table: &ChebyshevTable, lo: f64, hi: f64) -> (f64, f64) {
        let mut pushes = self.pushes.borrow_mut();
        if pushes.is_empty() {
            pushes.resize(table.piece_count(), None);
        }
        let (mut work, mut size) = (0.0, 0.0_f64);
        for i in table.locate(lo).0..=table.locate(hi).0 {
            let (a, b) = table.piece_range(i);
            let (push, v) = *pushes[i].get_or_insert_with(|| {
                let piece = PieceSlope::of(table, i);
                (piece.push, piece.size)
            });
            work += push * (hi.min(b) - lo.max(a)).max(0.0);
            size = size.max(v);
        }
        (work, size)
    }

    /// U at h on `branch`, the same bits as [`Potential::eval`]'s, without
    /// the slope ([`Energy::eval_energy`]): for the walk's climbs, whose
    /// values a march may also have read.
    fn eval_u(&self, h: f64, branch: Branch) -> f64 {
        self.with_terms(h, self.energy.eval_energy(h, branch))
    }

    /// E (the law's, at h) plus the terms' potentials there, summed in the
    /// terms' order as [`Potential::eval`] sums them; one evaluation counted.
    fn with_terms(&self, h: f64, e: f64) -> f64 {
        self.evals.set(self.evals.get() + 1);
        let mut u = e;
        for t in self.terms {
            u += t.potential(h).unwrap_or(0.0);
        }
        u
    }

    /// U alone at h on `branch`, for the time quadrature, which needs no
    /// slope ([`Energy::value`]: on the table the value's Horner sum alone,
    /// the same polynomial to rounding; outside it no force), nor the terms' forces.
    fn value(&self, h: f64, branch: Branch) -> f64 {
        self.with_terms(h, self.energy.value(h, branch))
    }
}

/// One stroke: `branch` with T = KE_start + U(h_start), moving `dir`.
struct Path<'a> {
    pot: &'a Potential<'a>,
    branch: Branch,
    total: f64,
    /// -1 inward, +1 outward
    dir: f64,
    /// the contact zone's edge (the march's step near it is [`NEAR_STEP`])
    edge: f64,
    /// where the total force's sign is certain
    signs: Signs,
}

/// Where the total force -dU/dh has a certain sign: > 0 at and below
/// `pushes_below` (the law's f - p > 0 there, [`Energy::certain_sign`], and
/// the bearing pushes out below d_f), < 0 at and above `pulls_above` (the
/// law's f - p <= 0 and the bearing pulls in above d_f; infinite for the GW
/// ensemble, whose Hertz term never vanishes).
#[derive(Debug, Clone, Copy)]
struct Signs {
    pushes_below: f64,
    pulls_above: f64,
}

impl Path<'_> {
    /// (KE, dKE/dh) at h.
    fn ke(&self, h: f64) -> (f64, f64) {
        let (u, du) = self.pot.eval(h, self.branch);
        (self.total - u, -du)
    }

    /// (KE, dKE/dpath) at h.
    fn ke_path(&self, h: f64) -> (f64, f64) {
        let (k, dk) = self.ke(h);
        (k, self.dir * dk)
    }

    /// The march's step from h where the sign of the total force is not
    /// certain (module documentation).
    fn step(&self, h: f64) -> f64 {
        let reach = h - self.edge;
        if reach < 1.0 {
            NEAR_STEP
        } else {
            (reach / 8.0).max(1.0)
        }
    }

    /// A step longer than [`Path::step`] from `a` (KE(a) = `ke`) over
    /// which KE certainly stays above 0, or None: the longest s = step 2^k
    /// (k = 1, ..., [`CLEAR_DOUBLINGS`]) inside the law's table with
    /// ```text
    /// ke - s M > margin,   M >= |dU/dh| on the step
    /// ```
    /// (KE(x) >= KE(a) - |x - a| max |dU/dh|). M is the table pieces' bound
    /// from the step's lower end up ([`Potential::slope_above`]) plus
    /// each term's largest |F| at the step's ends (a term's force at rest
    /// is monotone in h: what the exact engine asks of a potential term),
    /// with 1e-12 of itself; the margin is 1e-12 of the pieces' and T's
    /// sizes, far above the rounding of U.
    fn clear_step(&self, a: f64, ke: f64) -> Option<f64> {
        let table = self.pot.energy.table(self.branch)?;
        if !(ke > 0.0 && table.covers(a)) {
            return None;
        }
        let (mut clear, mut s) = (None, self.step(a));
        for _ in 0..CLEAR_DOUBLINGS {
            s *= 2.0;
            let x = a + self.dir * s;
            if !table.covers(x) {
                break;
            }
            let (slope, size) = self
                .pot
                .slope_above(table, self.branch, table.locate(a.min(x)).0);
            let terms: f64 = self
                .pot
                .terms
                .iter()
                .map(|t| t.force(a, 0.0).abs().max(t.force(x, 0.0).abs()))
                .sum();
            let m = (slope + terms) * (1.0 + 1e-12);
            if ke - s * m > 1e-12 * (size + self.total.abs()) {
                clear = Some(s);
            } else {
                break;
            }
        }
        clear
    }

    /// The first root of KE past `start` (KE(start) >= 0).
    ///
    /// Where the total force has a certain sign ([`Signs`]) KE is monotone
    /// along the path: where it rises the march jumps to the stretch's end
    /// (no root, no evaluation); where it falls (to infinity: the stretch
    /// is unbounded ahead) trial points at twice the tangent's reach, at
    /// least a step, bracket its one root. Elsewhere steps of [`Path::step`].
    fn root(&self, start: f64) -> Result<f64> {
        let (below, above) = (self.signs.pushes_below, self.signs.pulls_above);
        let mut a = start;
        let mut at_a = self.ke_path(a);
        for _ in 0..MAX_STEPS {
            let pushes = a <= below;
            let pulls = a >= above;
            // `clear`: KE certainly stays above 0 on the step (no root, no dip)
            let (x, clear) = if (pushes && self.dir > 0.0) || (pulls && self.dir < 0.0) {
                // KE rises to the stretch's end
                let x = if pushes {
                    below.next_up()
                } else {
                    above.next_down()
                };
                (x, false)
            } else if pushes || pulls {
                // KE falls for ever: one root ahead
                let reach = if at_a.1 < 0.0 {
                    2.0 * at_a.0 / -at_a.1
                } else {
                    0.0
                };
                (a + self.dir * reach.max(self.step(a)), false)
            } else {
                let (reach, clear) = match self.clear_step(a, at_a.0) {
                    Some(s) => (s, true),
                    None => (self.step(a), false),
                };
                let x = a + self.dir * reach;
                // not past the start of a stretch of certain sign
                let x = if self.dir < 0.0 {
                    x.max(below)
                } else {
                    x.min(above)
                };
                (x, clear)
            };
            let (x, at_x) = self.defined(a, x)?;
            if at_x.0 <= 0.0 {
                // a bracket whose near end has KE > 0: a, or the maximum
                // inside when the stroke starts at a root (KE(a) = 0)
                let good = if at_a.0 > 0.0 {
                    a
                } else {
                    self.bisect(a, x, true)
                };
                return Ok(self.refine(good, x));
            }
            if !clear
                && at_a.1 < 0.0
                && at_x.1 > 0.0
                && let Some(m) = self.dip((a, at_a), (x, at_x))
            {
                // a minimum inside the step where KE falls to 0
                return Ok(self.refine(a, m));
            }
            (a, at_a) = (x, at_x);
        }
        Err(Error::NonFinite {
            what: format!("an exact bearing stroke from h = {start} that does not turn"),
            tau: f64::NAN,
        })
    }

    /// x and (KE, dKE/dpath) there, or, where x is past a stiffening
    /// bearing's floor (KE undefined), the first defined point halving
    /// the way back to a; an error when there is none (a run that reaches
    /// the floor).
    fn defined(&self, a: f64, mut x: f64) -> Result<(f64, (f64, f64))> {
        for _ in 0..1100 {
            let at_x = self.ke_path(x);
            if at_x.0.is_finite() {
                return Ok((x, at_x));
            }
            let m = 0.5 * (a + x);
            if m == a || m == x {
                break;
            }
            x = m;
        }
        Err(Error::Singular {
            h: x,
            floor: self.floor(),
        })
    }

    /// Where the terms' forces are undefined (for the error), NaN if nowhere.
    fn floor(&self) -> f64 {
        self.pot
            .terms
            .iter()
            .find_map(|t| t.floor())
            .unwrap_or(f64::NAN)
    }

    /// A point with KE <= 0 near the minimum of KE between a and b, where
    /// dKE/dpath turns from falling (at a) to rising (at b), or None when
    /// KE stays above 0 there ([`dip`]).
    fn dip(&self, a: (f64, (f64, f64)), b: (f64, (f64, f64))) -> Option<f64> {
        dip(|h| self.ke_path(h), a, b)
    }

    /// Bisection between a and b to adjacent floats for the sign change of
    /// KE (or, with `slope`, of dKE/dpath); the end on b's side.
    fn bisect(&self, a: f64, b: f64, slope: bool) -> f64 {
        let val = |h: f64| {
            let (k, d) = self.ke_path(h);
            if slope { d } else { k }
        };
        let positive_a = val(a) > 0.0;
        boundary(a, b, |m| (val(m) > 0.0) == positive_a, 1100)
    }

    /// The root between `good` (KE > 0, or a start at KE = 0) and `bad`
    /// (KE <= 0): of the two adjacent floats around the sign change, the one
    /// with KE <= 0. Newton from `bad`, kept inside the bracket (else
    /// bisection); once its step is within 4 ulps the bracket is closed
    /// around the converged point (steps of 4 ulps, growing) and bisected:
    /// Newton from one side of a convex KE never moves the other end.
    fn refine(&self, mut good: f64, mut bad: f64) -> f64 {
        let (mut x, (mut k, mut dk)) = (bad, self.ke(bad));
        for _ in 0..60 {
            if !(dk != 0.0 && dk.is_finite()) {
                break;
            }
            let y = x - k / dk;
            if (y - x).abs() <= 4.0 * ulp(x) {
                break;
            }
            let y = if (y - good) * (bad - y) > 0.0 {
                y
            } else {
                0.5 * (good + bad)
            };
            if y == good || y == bad {
                break;
            }
            (k, dk) = self.ke(y);
            x = y;
            if k > 0.0 {
                good = x;
            } else {
                bad = x;
            }
        }
        // close the bracket around x from the side it is on
        let positive = k > 0.0;
        let other = if positive { bad } else { good };
        let towards = (other - x).signum();
        let mut d = 4.0 * ulp(x);
        for _ in 0..12 {
            let p = x + towards * d;
            if (p - good) * (bad - p) <= 0.0 {
                break;
            }
            if (self.ke(p).0 > 0.0) != positive {
                if positive {
                    bad = p;
                } else {
                    good = p;
                }
                break;
            }
            if positive {
                good = p;
            } else {
                bad = p;
            }
            d *= 4.0;
        }
        self.bisect(good, bad, false)
    }

    /// The time from a to b along the stroke (module documentation).
    fn time(&self, a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let l = b - a;
        // dKE/dh at the ends, for the rounding fallback below (rarely needed)
        let slopes = (Cell::new(None), Cell::new(None));
        let slope = |end: &Cell<Option<f64>>, h: f64| {
            let d = end.get().unwrap_or_else(|| self.ke(h).1);
            end.set(Some(d));
            d
        };
        let integrand = |theta: f64| {
            // the nodes repeat from stretch to stretch: remembered
            let (s, c) = sin_cos::sin_cos(theta);
            // h from the nearer end: b - l cos^2 is exact to rounding near b
            let near_a = s * s < 0.5;
            let h = if near_a { a + l * s * s } else { b - l * c * c };
            let mut k = self.total - self.pot.value(h, self.branch);
            if k.is_nan() || k <= 0.0 {
                // within rounding of a root: the nearer end's linear KE,
                // |dKE/dh| |h - end| = |dKE/dh| |l| sin^2 (cos^2 at b)
                k = if near_a {
                    slope(&slopes.0, a).abs() * l.abs() * s * s
                } else {
                    slope(&slopes.1, b).abs() * l.abs() * c * c
                };
            }
            2.0 * l.abs() * s * c / (2.0 * k).sqrt()
        };
        let half = |x: f64, y: f64| kronrod::integral(x, y, QUAD_TOL, integrand).value;
        half(0.0, FRAC_PI_4) + half(FRAC_PI_4, FRAC_PI_2)
    }

    /// Where between a and b (a stretch of the stroke) the time since a
    /// reaches `target` (less than the stretch's time): Newton on the time,
    /// dtau/dpath = 1 / |V|, kept inside the bracket.
    fn at_time(&self, a: f64, b: f64, target: f64) -> f64 {
        let (mut lo, mut hi) = (a, b);
        let mut x = 0.5 * (a + b);
        for _ in 0..100 {
            let t = self.time(a, x);
            if (t - target).abs() <= TIME_TOL * target {
                return x;
            }
            if t < target {
                lo = x;
            } else {
                hi = x;
            }
            let speed = (2.0 * self.ke(x).0.max(0.0)).sqrt();
            let y = x + self.dir * (target - t) * speed;
            let y = if (y - lo) * (hi - y) > 0.0 {
                y
            } else {
                0.5 * (lo + hi)
            };
            if y == lo || y == hi {
                return y;
            }
            x = y;
        }
        x
    }
}

/// The width of a bracket around KE's minimum below which KE's tangents at
/// its ends bound it \[sigma\] ([`dip`]): far below the scale on which the
/// law's force changes (sigma in and near the zone, the distance to it
/// beyond), so that KE is convex on the bracket around a simple minimum.
const DIP_LOCAL: f64 = 1e-3;

/// A point with KE <= 0 near the minimum of KE between a and b, where
/// dKE/dpath turns from falling (at a) to rising (at b) once (the march's
/// steps hold at most one equilibrium: module documentation), or None when
/// KE stays above 0 there. `ke_path(h)` gives (KE, dKE/dpath).
///
/// Illinois regula falsi on dKE/dpath keeps a bracket [lo, hi] around the
/// minimum; every iterate comes with its KE, and KE <= 0 at one ends the
/// search. Over a whole march step KE need not be convex (the bearing's
/// and Hertz's stiffness make it concave, the adhesion convex), so no
/// bound is read from the ends there. Once the bracket is narrower than
/// [`DIP_LOCAL`] it lies at a simple minimum (dKE/dpath crosses zero
/// there with KE'' > 0), where KE is convex and lies above its tangents at
/// both ends: KE >= KE(lo) - |dKE(lo)| w and KE >= KE(hi) - |dKE(hi)| w (w
/// = hi - lo), and once either bound is above 0 there is no root. A slider
/// with room to spare decides in a few evaluations; a graze is followed
/// to adjacent floats, where KE > 0 at both (else the search has ended):
/// no root.
fn dip(
    ke_path: impl Fn(f64) -> (f64, f64),
    (a, at_a): (f64, (f64, f64)),
    (b, at_b): (f64, (f64, f64)),
) -> Option<f64> {
    let (mut lo, mut at_lo, mut hi, mut at_hi) = (a, at_a, b, at_b);
    // the scale of the slope's values at the ends (Illinois halves one of them)
    let (mut d_lo, mut d_hi) = (at_lo.1, at_hi.1);
    let mut side = 0;
    for _ in 0..200 {
        let w = (hi - lo).abs();
        let floor = (at_lo.0 - at_lo.1.abs() * w).max(at_hi.0 - at_hi.1.abs() * w);
        if w <= DIP_LOCAL && floor > 0.0 {
            return None;
        }
        let z = (lo * d_hi - hi * d_lo) / (d_hi - d_lo);
        let z = if (z - lo) * (hi - z) > 0.0 {
            z
        } else {
            0.5 * (lo + hi)
        };
        if z == lo || z == hi {
            break;
        }
        let at_z = ke_path(z);
        if at_z.0 <= 0.0 {
            return Some(z);
        }
        if at_z.1 < 0.0 {
            (lo, at_lo, d_lo) = (z, at_z, at_z.1);
            if side == -1 {
                d_hi *= 0.5;
            }
            side = -1;
        } else {
            (hi, at_hi, d_hi) = (z, at_z, at_z.1);
            if side == 1 {
                d_lo *= 0.5;
            }
            side = 1;
        }
    }
    None
}

/// The spacing of floats at x.
fn ulp(x: f64) -> f64 {
    x.abs().next_up() - x.abs()
}

/// The exact bearing run as the walk's stroke engine.
struct Timed<'a> {
    pot: &'a Potential<'a>,
    /// the contact zone's edge
    edge: f64,
    /// where the law's force is not smooth (the time quadrature cuts there)
    kinks: Vec<f64>,
    /// the horizon (tau)
    max_time: f64,
    /// t_s \[s\] (to state the horizon in an error)
    time_scale: f64,
    signs: Signs,
    /// the last leg of each branch (load, unload)
    last: [Option<Leg>; 2],
    /// U at the last climbs' ends and starts, on each branch (load, unload)
    climbs: [RefCell<Vec<Climbs>>; 2],
    /// on loading E above its table never falls, with this bound on the
    /// join's mismatch ([`Energy::rises_above_table`])
    rises_above: Option<f64>,
}

/// U at one end of [`StrokeEngine::climb`] and at the starts seen with it.
struct Climbs {
    /// the end (bits)
    to: u64,
    /// U there
    u_to: f64,
    /// the starts (bits) and U there
    from: Vec<(u64, f64)>,
    /// where the next start is looked for first
    next: usize,
}

/// The most starts kept per end: the flight certificate's grid and polish
/// (`certificate::CELLS` + 2) with room to spare.
const MAX_CLIMBS: usize = 64;

/// The most ends kept per branch (the certificate's, and the interface
/// loss's: a stroke's end and the top of its part above the zone's edge).
const MAX_ENDS: usize = 4;

impl<'a> Timed<'a> {
    /// The engine of `scene`'s bearing run on `pot`.
    fn new(scene: &Scene, pot: &'a Potential<'a>) -> Timed<'a> {
        let dl = scene.dimless();
        // the bearing's force changes sign at d_f (the start gap)
        let h_f = dl.h0;
        let law_signs = scene.energy().certain_sign(scene.exact_slope());
        Timed {
            pot,
            edge: zone_edge(scene.law().contact()),
            kinks: scene.law().kinks(f64::INFINITY),
            max_time: dl.max_time,
            time_scale: dl.time_scale,
            signs: Signs {
                pushes_below: law_signs.repulsive_below.min(h_f),
                pulls_above: law_signs.attractive_above.max(h_f),
            },
            last: [None, None],
            climbs: Default::default(),
            rises_above: scene.energy().rises_above_table(),
        }
    }

    fn path(&self, branch: Branch, h: f64, ke: f64) -> Path<'_> {
        Path {
            pot: self.pot,
            branch,
            total: ke + self.pot.eval(h, branch).0,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
            edge: self.edge,
            signs: self.signs,
        }
    }

    /// The horizon ran out before the first reversal, at h: an input error
    /// (as the ODE's).
    fn too_short(&self, h: f64) -> Error {
        Error::invalid(
            Param::Horizon,
            format!(
                "{} s ({:.4e} t_s)",
                crate::error::show(self.max_time * self.time_scale),
                self.max_time
            ),
            &format!("the slider has not reached the disk by then (h = {h:.4} sigma): raise it"),
        )
    }
}

impl Timed<'_> {
    /// The leg of `branch` from h at speed v: its root and its stretches'
    /// times, the last leg of the branch again when it starts from the same
    /// state (bit for bit: the same inputs give the same leg).
    fn leg(&mut self, branch: Branch, h: f64, v: f64) -> Result<Leg> {
        let slot = usize::from(branch == Branch::Unload);
        let from = (h.to_bits(), v.to_bits());
        if let Some(leg) = &self.last[slot]
            && leg.from == from
        {
            return Ok(leg.clone());
        }
        let leg = self.new_leg(branch, h, v)?;
        self.last[slot] = Some(leg.clone());
        Ok(leg)
    }

    /// The leg from h at speed v, computed (module documentation).
    fn new_leg(&self, branch: Branch, h: f64, v: f64) -> Result<Leg> {
        let path = self.path(branch, h, 0.5 * v * v);
        let end = path.root(h)?;
        let along = |x: f64| path.dir * (x - h);
        // the zone's edge when the stroke crosses it (in on loading, out on
        // unloading), and the kinks strictly inside
        let inward = branch == Branch::Load;
        let crosses = (inward && h >= self.edge && end < self.edge)
            || (!inward && h < self.edge && end >= self.edge);
        let mut cuts: Vec<f64> = self
            .kinks
            .iter()
            .copied()
            .filter(|&k| along(k) > 0.0 && along(k) < along(end) && k != self.edge)
            .collect();
        if crosses {
            cuts.push(self.edge);
        }
        cuts.sort_by(|x, y| along(*x).total_cmp(&along(*y)));
        cuts.push(end);
        let mut stretches = Vec::with_capacity(cuts.len());
        let mut crossing = None;
        let mut a = h;
        for (i, b) in cuts.into_iter().enumerate() {
            stretches.push((b, path.time(a, b)));
            if crosses && b == self.edge && b != end {
                // KE >= 0 before the root; it may round below zero when the root grazes the edge
                crossing = Some((i, b, path.dir * (2.0 * path.ke(b).0.max(0.0)).sqrt()));
            }
            a = b;
        }
        if crosses && crossing.is_none() {
            // the root is on the edge itself
            crossing = Some((stretches.len() - 1, end, 0.0));
        }
        Ok(Leg {
            from: (h.to_bits(), v.to_bits()),
            stretches,
            crossing,
            inward,
        })
    }
}

/// One stroke's path and times, which depend on its branch and its start's
/// h and V alone (not on the start's time).
#[derive(Debug, Clone)]
struct Leg {
    /// the start's h and V, bit for bit
    from: (u64, u64),
    /// the end of each stretch (the last the root) and its time
    stretches: Vec<(f64, f64)>,
    /// where it crosses the zone's edge: after which stretch, h and V there
    crossing: Option<(usize, f64, f64)>,
    /// a crossing is inward (loading)
    inward: bool,
}

impl Leg {
    /// The crossing at time tau, if it is after stretch i.
    fn crossing_after(&self, i: usize, tau: f64) -> Option<Crossing> {
        let (_, h, v) = self.crossing.filter(|c| c.0 == i)?;
        let at = state(tau, h, v);
        Some(if self.inward {
            Crossing::In(at)
        } else {
            Crossing::Out(at)
        })
    }
}

impl StrokeEngine for Timed<'_> {
    /// The stroke from `from` to its root (a bearing run's strokes all end
    /// at one), timed stretch by stretch, or cut at the horizon.
    fn stroke(
        &mut self,
        (branch, _h_m): (Branch, f64),
        from: &Sample,
        ask: Ask,
    ) -> Result<StrokeDone> {
        let leg = self.leg(branch, from.h, from.v)?;
        let (mut a, mut tau) = (from.h, from.tau);
        let mut crossing = None;
        for (i, &(b, dt)) in leg.stretches.iter().enumerate() {
            if tau + dt > self.max_time {
                if ask.approach {
                    return Err(self.too_short(from.h));
                }
                let path = self.path(branch, from.h, 0.5 * from.v * from.v);
                let h = path.at_time(a, b, self.max_time - tau);
                let v = path.dir * (2.0 * path.ke(h).0.max(0.0)).sqrt();
                let at = state(self.max_time, h, v);
                return Ok(done(stroke_walk::End::TimeLimit(at), crossing));
            }
            tau += dt;
            crossing = crossing.or(leg.crossing_after(i, tau));
            a = b;
        }
        Ok(done(
            stroke_walk::End::Reversal(state(tau, a, 0.0)),
            crossing,
        ))
    }

    /// -dU/dh on both branches, the terms' forces included.
    fn at_rest(&self, h: f64, _h_m: f64) -> (f64, f64) {
        let f = |branch| -self.pot.eval(h, branch).1;
        (f(Branch::Load), f(Branch::Unload))
    }

    /// U(from) - U(to), from the values of U kept for the last few ends
    /// `to` on this branch (the flight certificate climbs from a grid of
    /// points to one h, the interface's loss between a stroke's ends: the
    /// same points at every contact of a run without losses).
    fn climb(&self, branch: Branch, from: f64, to: f64, _h_m: f64) -> f64 {
        let mut ends = self.climbs[usize::from(branch == Branch::Unload)].borrow_mut();
        let i = match ends.iter().position(|c| c.to == to.to_bits()) {
            Some(i) => i,
            None => {
                if ends.len() == MAX_ENDS {
                    ends.remove(0);
                }
                ends.push(Climbs {
                    to: to.to_bits(),
                    u_to: self.pot.eval_u(to, branch),
                    from: Vec::new(),
                    next: 0,
                });
                ends.len() - 1
            }
        };
        let c = &mut ends[i];
        let key = from.to_bits();
        // the starts come in the order they came last time: look first
        // after the last one found
        let found = match c.from.get(c.next) {
            Some(&(h, _)) if h == key => Some(c.next),
            _ => c.from.iter().position(|(h, _)| *h == key),
        };
        let u = match found {
            Some(j) => {
                c.next = j + 1;
                c.from[j].1
            }
            None => {
                let u = self.pot.eval_u(from, branch);
                if c.from.len() < MAX_CLIMBS {
                    c.from.push((key, u));
                }
                u
            }
        };
        u - c.u_to
    }

    /// max over h' in [h_c, h] of U(h') - U(h) on loading is at most
    /// ```text
    /// sum_i max(U_i(h_c) - U_i(h), 0) + integral_h_c^h max(f, 0) + join
    /// ```
    /// U_i the terms' potentials, convex (their forces at rest fall with h:
    /// the bearing, the preload), so highest at an end of [h_c, h]; E(h') -
    /// E(h) = integral_h'^h f <= the law's push over [h_c, h], bounded on
    /// the table piece by piece ([`Potential::push_work`]) and 0 above it,
    /// where E never falls, but for the join's mismatch (`rises_above`).
    /// With 1e-9 of itself and 1e-12 of the sizes against rounding. None
    /// where the zone's edge is below the table or E above it may fall.
    fn barrier_bound(&self, h_c: f64, h: f64, _h_m: f64) -> Option<f64> {
        let join = self.rises_above?;
        let table = self.pot.energy.table(Branch::Load)?;
        let (lo, top) = table.range();
        if h_c < lo || h <= h_c {
            return None;
        }
        let (push, size) = self.pot.push_work(table, h_c, h.min(top));
        let mut terms = 0.0;
        let mut term_size = 0.0_f64;
        for t in self.pot.terms {
            let (u_c, u_h) = (t.potential(h_c)?, t.potential(h)?);
            terms += (u_c - u_h).max(0.0);
            term_size = term_size.max(u_c.abs()).max(u_h.abs());
        }
        let join = if h > top { join } else { 0.0 };
        Some((push + join + terms) * (1.0 + 1e-9) + 1e-12 * (size + term_size))
    }

    /// f = -dE/dh from the law's potential alone.
    fn interface_at_rest(&self, h: f64, _h_m: f64) -> f64 {
        -self.pot.energy.eval(h, Branch::Load).1
    }

    /// Its stays' contact times are not computed (NaN); their entry and exit times are.
    fn timed(&self) -> bool {
        false
    }

    /// No trace: the exact solution has no steps.
    fn mark(&mut self, _s: &Sample, _branch: Branch, _h_m: f64, _kind: TraceKind) {}

    /// The end's time and the potential's evaluations (no losses: none is
    /// rate-dependent).
    fn complete(&mut self, run: &mut Run, end: &Sample, _first: &FirstBounce) {
        run.timing = Some(Timing {
            tau_end: end.tau,
            contact_time: f64::NAN,
            stats: Stats {
                n_eval: self.pot.evals.get(),
                ..Stats::default()
            },
        });
    }
}

/// A state at time tau (no acceleration carried).
fn state(tau: f64, h: f64, v: f64) -> Sample {
    Sample {
        tau,
        h,
        v,
        a: f64::NAN,
    }
}

/// A stroke that ended as `end`, crossing the zone's edge as `crossing`.
fn done(end: stroke_walk::End, crossing: Option<Crossing>) -> StrokeDone {
    StrokeDone {
        end,
        crossing,
        contact_time: None,
        losses: Losses::default(),
    }
}

/// The exact bearing run of `scene` (with the air bearing, zeta_b = 0 and no
/// rate-dependent term: `exact::solve` has checked) at V_in = `v_in`.
pub(super) fn solve(scene: &Scene, v_in: f64) -> Result<Run> {
    if scene.law().exact() != ExactMethod::ElasticPotentials {
        return Err(Error::invalid(
            Param::Asperity,
            scene.spec().asperity,
            "has no potential over a whole bearing run (its force depends on the deepest approach): the exact engine's bearing runs take the elastic asperities only",
        ));
    }
    let pot = Potential::of(scene);
    let dl = scene.dimless();
    let rules = Rules {
        h0: dl.h0,
        v_in,
        stop: StopRule::Flight,
        max_reversals: scene.spec().max_reversals,
        zone_edge: zone_edge(scene.law().contact()),
        margin: FLIGHT_MARGIN * 0.5 * v_in * v_in,
    };
    let mut engine = Timed::new(scene, &pot);
    walk_strokes(&mut engine, state(0.0, dl.h0, -v_in), &rules)
}

#[cfg(test)]
mod tests {
    use super::{Potential, Timed, dip};
    use crate::dynamics::BearingSpec;
    use crate::dynamics::certificate::{highest_climb, nodes};
    use crate::dynamics::stroke_walk::{StrokeEngine, zone_edge};
    use crate::model::{Branch, Contact};
    use crate::{Scene, SceneSpec, builtin_surfaces};

    /// The flight certificate's barrier bound is a bound: on the three
    /// surfaces with and without adhesion, on linear 100 kHz and 1 MHz
    /// bearings, for tops h from just above the zone to 120 sigma, every
    /// climb from 512 points of [h_c, h] to h, and the certificate's own
    /// search, is at most the bound; and where the swing's top is higher on
    /// the bearing than the zone's edge (U_b(h) > U_b(h_c), h beyond
    /// 2 d_f - h_c) the bound is within 4x the law's own push from h_c (the
    /// Hertz tail's, without adhesion) and 1e-9 of U_b(h): with adhesion,
    /// which pulls above h_c, 0 but for that margin, and the certificate is
    /// decided there without its 32 climbs.
    #[test]
    fn the_barrier_bound_holds_and_is_tight() {
        for surface in &builtin_surfaces() {
            for (frequency, adhesion) in [(1e5, true), (1e6, true), (1e6, false)] {
                let spec = SceneSpec {
                    area: 1.5e-9,
                    adhesion,
                    bearing: Some(BearingSpec::linear(frequency, 0.0)),
                    ..SceneSpec::default()
                };
                let scene = Scene::new(surface, &spec).unwrap();
                let pot = Potential::of(&scene);
                let engine = Timed::new(&scene, &pot);
                let h_c = zone_edge(Contact::Gw);
                for k in 1..=60 {
                    let h = h_c + 2.0 * k as f64;
                    let bound = engine.barrier_bound(h_c, h, f64::INFINITY).unwrap();
                    let climb = |x: f64| engine.climb(Branch::Load, x, h, f64::INFINITY);
                    let highest = (0..=512)
                        .map(|j| climb(h_c + (h - h_c) * j as f64 / 512.0))
                        .fold(0.0_f64, f64::max);
                    let search = highest_climb((h_c, h), nodes((h_c, h)).map(&climb), climb, |x| {
                        engine.at_rest(x, f64::INFINITY).0
                    });
                    let name = &surface.name;
                    assert!(
                        highest <= bound && search <= bound,
                        "{name} {frequency} {adhesion} h = {h}: {highest}, {search} > {bound}"
                    );
                    let d_f = scene.dimless().h0;
                    if h > 2.0 * d_f - h_c {
                        let u_b = |x| scene.terms()[0].potential(x).unwrap();
                        // the law's own climb from h_c: the Hertz tail's push
                        // without adhesion, negative (a pull) with it
                        let law = climb(h_c) - (u_b(h_c) - u_b(h));
                        let tight = 4.0 * law.max(0.0) + 1e-9 * u_b(h);
                        assert!(
                            bound <= tight,
                            "{name} {frequency} {adhesion} h = {h}: {bound} vs {tight}"
                        );
                    }
                }
            }
        }
    }

    /// The march's bound on |dE/dh| from a piece up holds: on both branches
    /// of the three surfaces with adhesion, from the zone's depth to the
    /// table's top, |dE/dh| at 64 points of every piece at and above piece
    /// i never exceeds slope_above(i), which is within 10x of the largest
    /// found (a bound, not a guess: the tail sum over the coefficients).
    #[test]
    fn the_slope_bound_from_a_piece_up_bounds_the_slope() {
        for surface in &builtin_surfaces() {
            let spec = SceneSpec {
                bearing: Some(BearingSpec::linear(5e5, 0.0)),
                ..SceneSpec::default()
            };
            let scene = Scene::new(surface, &spec).unwrap();
            let pot = Potential::of(&scene);
            for branch in [Branch::Load, Branch::Unload] {
                let table = scene.energy().table(branch).unwrap();
                let n = table.piece_count();
                let mut largest = 0.0_f64;
                for i in (table.locate(-12.0).0..n).rev() {
                    let (lo, hi) = table.piece_range(i);
                    for k in 0..64 {
                        let h = lo + (hi - lo) * (k as f64 + 0.5) / 64.0;
                        largest = largest.max(scene.energy().eval(h, branch).1.abs());
                    }
                    let (bound, _) = pot.slope_above(table, branch, i);
                    assert!(
                        largest <= bound,
                        "{} {branch:?} piece {i}: {largest} > {bound}",
                        surface.name
                    );
                    assert!(
                        bound <= 10.0 * largest,
                        "{} {branch:?} piece {i}: {bound} vs {largest}",
                        surface.name
                    );
                }
            }
        }
    }

    /// A step's KE (and its slope) as a quartic in the path x on [0, 1].
    fn quartic(c: [f64; 5]) -> impl Fn(f64) -> (f64, f64) {
        move |x: f64| {
            let ke = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
            let slope = c[1] + x * (2.0 * c[2] + x * (3.0 * c[3] + x * 4.0 * c[4]));
            (ke, slope)
        }
    }

    fn decide(c: [f64; 5]) -> Option<f64> {
        let f = quartic(c);
        dip(&f, (0.0, f(0.0)), (1.0, f(1.0)))
    }

    /// KE = 0.2 - 0.1 x - 1.5 x^2 + 2 x^4: concave at the step's start,
    /// its one minimum (x = 0.63) at -0.143. The tangents at the step's ends
    /// put a floor of 0.1 under it, which is no bound where KE is not convex:
    /// the root must be found.
    #[test]
    fn a_dip_below_zero_behind_a_concave_start_is_found() {
        let c = [0.2, -0.1, -1.5, 0.0, 2.0];
        let z = decide(c).expect("KE falls to -0.143 inside the step");
        assert!(quartic(c)(z).0 <= 0.0);
    }

    /// A parabola's minimum at x = 0.4: KE there is the constant k.
    fn graze(k: f64) -> [f64; 5] {
        [k + 0.16, -0.8, 1.0, 0.0, 0.0]
    }

    #[test]
    fn a_graze_is_decided_by_the_sign_of_ke_at_its_minimum() {
        for k in [1e-3, 1e-9, 1e-13] {
            assert_eq!(decide(graze(k)), None, "KE >= {k:e} on the step");
            let z = decide(graze(-k)).expect("KE dips to -k");
            assert!(quartic(graze(-k))(z).0 <= 0.0, "at {z}");
        }
    }

    #[test]
    fn room_to_spare_is_decided_without_a_root() {
        // KE >= 0.5 everywhere on the step
        assert_eq!(decide([0.66, -0.8, 1.0, 0.0, 0.0]), None);
    }
}
