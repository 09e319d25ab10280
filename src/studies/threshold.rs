//! The sticking threshold v_c: the impact speed where the outcome changes from
//! stuck or captured (below) to rebound (above), docs/MODEL.md section 7.
//!
//! A geometric scan of the bracket [v_lo, v_hi] finds every change of outcome;
//! exactly one change from not-rebound to rebound is required. It is then
//! refined by bisection in log v until (v_hi - v_lo) / v_hi <= rel_tol. The
//! outcome is a step function of v, so bisection (one impact per halving) is
//! the natural root finder: no smoother bracketing method applies to a step.

use crate::dynamics::scene::check_speed;
use crate::dynamics::{Engine, Limit, Outcome, Scene, exact, impact};
use crate::error::{Error, Param, Result, show};
use crate::studies::{Monitor, Quiet};
use rayon::prelude::*;

/// The sticking threshold of `scene` in [lo, hi], each outcome decided by `engine`.
pub fn threshold(
    scene: &Scene,
    lo: f64,
    hi: f64,
    rel_tol: f64,
    engine: Engine,
) -> Result<Threshold> {
    threshold_by(scene, lo, hi, rel_tol, engine, &Quiet)
}

/// As [`threshold`]; `monitor` sees every impact (at most
/// [`impacts`]`(lo, hi, rel_tol)` of them) and can stop the search.
pub fn threshold_by(
    scene: &Scene,
    lo: f64,
    hi: f64,
    rel_tol: f64,
    engine: Engine,
    monitor: &dyn Monitor,
) -> Result<Threshold> {
    let watched = |v: f64, side: &dyn Fn(f64) -> Result<Side>| {
        if monitor.cancelled() {
            return Err(Error::Interrupted);
        }
        let s = side(v)?;
        monitor.step();
        Ok(s)
    };
    let t = match engine {
        Engine::Ode => find_sides(lo, hi, rel_tol, |v| {
            watched(v, &|v| {
                let r = impact(scene, v, None)?;
                Ok(Side::of(r.outcome, r.limit))
            })
        }),
        Engine::Exact => {
            scene.require_conservative("an exact threshold")?;
            find_sides(lo, hi, rel_tol, |v| {
                watched(v, &|v| {
                    let x = exact::solve(scene, v)?;
                    Ok(Side::of(x.outcome, x.limit))
                })
            })
        }
    }?;
    Ok(match t.termination {
        // Nothing holds the slider back without adhesion or preload: say so
        // instead of asking for a lower bracket.
        Termination::NoTransition { rebound: true }
            if !scene.spec().adhesion && scene.spec().terms.preload.is_none() =>
        {
            Threshold {
                termination: Termination::NothingSticks,
                ..t
            }
        }
        _ => t,
    })
}

/// The relative width of the final bracket unless the user says otherwise.
pub const DEFAULT_REL_TOL: f64 = 1e-6;

/// The lower end of the bracket unless the user says otherwise [m/s].
pub const DEFAULT_V_LO: f64 = 1e-3;

/// The upper end of the bracket unless the user says otherwise [m/s].
pub const DEFAULT_V_HI: f64 = 1.0;

/// Speeds tried by the initial scan.
pub const SCAN_POINTS: usize = 32;

/// The impacts a search of [lo, hi] to `rel_tol` simulates when it converges:
/// the scan's [`SCAN_POINTS`], then one per halving of the bracket in log v.
/// A bracket between scan speeds has v_hi / v_lo = r = (hi / lo)^(1 / 31);
/// a halving takes r to sqrt(r), until 1 - 1 / r <= rel_tol (as `bisect`
/// stops; it may stop one sooner where a and b become adjacent floats).
pub fn impacts(lo: f64, hi: f64, rel_tol: f64) -> u64 {
    let mut r = (hi / lo).powf(1.0 / (SCAN_POINTS - 1) as f64);
    let mut n = SCAN_POINTS as u64;
    while 1.0 - 1.0 / r > rel_tol && r > 1.0 + f64::EPSILON {
        r = r.sqrt();
        n += 1;
    }
    n
}

/// Why the search stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum Termination {
    /// one transition, refined to the requested tolerance
    Converged,
    /// the outcome is the same over the whole bracket
    NoTransition {
        /// the outcome everywhere: rebound (true) or not
        rebound: bool,
    },
    /// the scan saw several changes of outcome at these brackets
    MultipleTransitions(Vec<(f64, f64)>),
    /// one change, but from rebound (below) to no rebound (above)
    Inverted(f64, f64),
    /// the final bracket's lower end did not rebound because a limit ended
    /// its run (captured), not because it stuck: the transition found may be
    /// the limit's, not the threshold
    LowerEndCaptured(Limit),
    /// rebound everywhere, and without adhesion or preload nothing can stick
    NothingSticks,
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Termination::Converged => f.write_str("converged"),
            Termination::NoTransition { rebound: true } => f.write_str(
                "no transition: rebound over the whole bracket (move it down: lower v_lo)",
            ),
            Termination::NoTransition { rebound: false } => f.write_str(
                "no transition: no rebound over the whole bracket (move it up: raise v_hi)",
            ),
            Termination::LowerEndCaptured(limit) => write!(
                f,
                "the bracket's lower end was captured by the {limit} limit, not stuck (raise that limit)"
            ),
            Termination::NothingSticks => f.write_str(
                "no transition: without adhesion or preload nothing sticks, so there is no threshold to find",
            ),
            Termination::MultipleTransitions(c) => {
                let list: Vec<String> = c
                    .iter()
                    .map(|(a, b)| format!("[{a:.4e}, {b:.4e}]"))
                    .collect();
                write!(
                    f,
                    "{} changes of outcome, in {} (narrow the bracket)",
                    c.len(),
                    list.join(" ")
                )
            }
            Termination::Inverted(a, b) => write!(
                f,
                "the outcome changes from rebound to no rebound in [{a:.4e}, {b:.4e}]"
            ),
        }
    }
}

/// The result of a threshold search.
#[derive(Debug, Clone, PartialEq)]
pub struct Threshold {
    /// geometric midpoint of the final bracket (NaN unless converged)
    pub v_crit: f64,
    /// the final bracket's lower end: no rebound at v_lo
    pub v_lo: f64,
    /// its upper end: rebound at v_hi
    pub v_hi: f64,
    /// impacts simulated (scan included)
    pub iterations: usize,
    /// why the search stopped
    pub termination: Termination,
}

/// The tightest relative bracket width accepted: a few ulps of a speed (tighter
/// cannot be reached by bisection in floating point).
pub const MIN_REL_TOL: f64 = 1e-14;

/// Checks a search bracket and tolerance (what [`find`] refuses), before any work.
pub fn check(lo: f64, hi: f64, rel_tol: f64) -> Result<()> {
    check_speed(Param::VLo, lo)?;
    check_speed(Param::VHi, hi)?;
    if hi <= lo {
        return Err(Error::invalid(
            Param::VHi,
            show(hi),
            &format!(
                "must be > v-lo = {} (an empty or inverted bracket)",
                show(lo)
            ),
        ));
    }
    check_rel_tol(rel_tol)
}

/// Checks the relative width of the final bracket: in [[`MIN_REL_TOL`], 1).
pub fn check_rel_tol(rel_tol: f64) -> Result<()> {
    if !(MIN_REL_TOL..1.0).contains(&rel_tol) {
        return Err(Error::invalid(
            Param::RelTol,
            show(rel_tol),
            &format!("must be in [{MIN_REL_TOL:e}, 1)"),
        ));
    }
    Ok(())
}

/// How one impact decided its side of the bracket.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Side {
    /// the slider came back
    pub rebound: bool,
    /// the limit that ended a captured run (its "no rebound" is not sticking)
    pub limit: Option<Limit>,
}

impl Side {
    /// The side of an impact that ended as `outcome` (by `limit` when captured).
    pub fn of(outcome: Outcome, limit: Option<Limit>) -> Side {
        Side {
            rebound: outcome == Outcome::Rebound,
            limit,
        }
    }
}

/// Finds the transition of `rebounds(v)` in [lo, hi].
pub fn find(
    lo: f64,
    hi: f64,
    rel_tol: f64,
    rebounds: impl Fn(f64) -> Result<bool> + Sync,
) -> Result<Threshold> {
    find_sides(lo, hi, rel_tol, |v| {
        Ok(Side {
            rebound: rebounds(v)?,
            limit: None,
        })
    })
}

/// Finds the transition of `side(v).rebound` in [lo, hi]; a final bracket
/// whose lower end was captured by a limit is reported as such, not as converged.
pub fn find_sides(
    lo: f64,
    hi: f64,
    rel_tol: f64,
    side: impl Fn(f64) -> Result<Side> + Sync,
) -> Result<Threshold> {
    check(lo, hi, rel_tol)?;
    let n = SCAN_POINTS;
    let scan: Vec<f64> = (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect();
    let sides = scan
        .par_iter()
        .map(|&v| side(v))
        .collect::<Result<Vec<Side>>>()?;
    let changes: Vec<usize> = (1..n)
        .filter(|&i| sides[i].rebound != sides[i - 1].rebound)
        .collect();
    let fail = |termination| Threshold {
        v_crit: f64::NAN,
        v_lo: lo,
        v_hi: hi,
        iterations: n,
        termination,
    };
    match changes.as_slice() {
        [] => Ok(fail(Termination::NoTransition {
            rebound: sides[0].rebound,
        })),
        [i] if !sides[0].rebound => bisect(scan[i - 1], scan[*i], sides[i - 1], rel_tol, n, &side),
        [i] => Ok(fail(Termination::Inverted(scan[i - 1], scan[*i]))),
        _ => Ok(fail(Termination::MultipleTransitions(
            changes.iter().map(|&i| (scan[i - 1], scan[i])).collect(),
        ))),
    }
}

/// Bisection in log v of the bracket [a, b] (no rebound at a, whose side is
/// `side_a`; rebound at b) until (b - a) / b <= rel_tol; `iterations` so far.
fn bisect(
    mut a: f64,
    mut b: f64,
    mut side_a: Side,
    rel_tol: f64,
    mut iterations: usize,
    side: impl Fn(f64) -> Result<Side>,
) -> Result<Threshold> {
    while (b - a) / b > rel_tol {
        let m = (a * b).sqrt();
        if m <= a || m >= b {
            break; // a and b are adjacent floats: no narrower bracket exists
        }
        iterations += 1;
        let s = side(m)?;
        if s.rebound {
            b = m;
        } else {
            (a, side_a) = (m, s);
        }
    }
    Ok(Threshold {
        v_crit: (a * b).sqrt(),
        v_lo: a,
        v_hi: b,
        iterations,
        termination: match side_a.limit {
            None => Termination::Converged,
            Some(limit) => Termination::LowerEndCaptured(limit),
        },
    })
}
