//! The sticking threshold v_c: the impact speed where the outcome changes from
//! stuck or captured (below) to rebound (above), docs/MODEL.md section 7.
//!
//! A geometric scan of the bracket [v_lo, v_hi] finds every change of outcome;
//! exactly one change from not-rebound to rebound is required. It is then
//! refined by bisection in log v until (v_hi - v_lo) / v_hi <= rel_tol. The
//! outcome is a step function of v, so bisection (one impact per halving) is
//! the natural root finder: no smoother bracketing method applies to a step.

use crate::dynamics::scene::check_speed;
use crate::dynamics::{Outcome, Scene, exact, impact};
use crate::error::{Error, Param, Result, show};
use rayon::prelude::*;

/// Which solution decides each outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// the ODE integration ([`impact()`])
    Ode,
    /// the exact energy solution ([`exact::solve`]; no rate-dependent terms)
    Exact,
}

impl std::fmt::Display for Engine {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Engine::Ode => "ode",
            Engine::Exact => "exact",
        })
    }
}

/// The sticking threshold of `scene` in [lo, hi], each outcome decided by `engine`.
pub fn threshold(
    scene: &Scene,
    lo: f64,
    hi: f64,
    rel_tol: f64,
    engine: Engine,
) -> Result<Threshold> {
    match engine {
        Engine::Ode => find(lo, hi, rel_tol, |v| {
            Ok(impact(scene, v, None)?.outcome == Outcome::Rebound)
        }),
        Engine::Exact => {
            scene.require_conservative("an exact threshold")?;
            scene.energy(); // built once here, not by every task of the parallel scan
            find(lo, hi, rel_tol, |v| {
                Ok(exact::solve(scene, v)?.outcome == Outcome::Rebound)
            })
        }
    }
}

/// Speeds tried by the initial scan.
pub const SCAN_POINTS: usize = 32;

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
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Termination::Converged => f.write_str("converged"),
            Termination::NoTransition { rebound: true } => {
                f.write_str("no transition: rebound over the whole bracket (lower v-lo)")
            }
            Termination::NoTransition { rebound: false } => {
                f.write_str("no transition: no rebound over the whole bracket (raise v-hi)")
            }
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

/// Finds the transition of `rebounds(v)` in [lo, hi].
pub fn find(
    lo: f64,
    hi: f64,
    rel_tol: f64,
    rebounds: impl Fn(f64) -> Result<bool> + Sync,
) -> Result<Threshold> {
    check(lo, hi, rel_tol)?;
    let n = SCAN_POINTS;
    let scan: Vec<f64> = (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect();
    let outcomes = scan
        .par_iter()
        .map(|&v| rebounds(v))
        .collect::<Result<Vec<bool>>>()?;
    let changes: Vec<(f64, f64)> = (1..n)
        .filter(|&i| outcomes[i] != outcomes[i - 1])
        .map(|i| (scan[i - 1], scan[i]))
        .collect();
    let mut iterations = n;
    let fail = |termination| Threshold {
        v_crit: f64::NAN,
        v_lo: lo,
        v_hi: hi,
        iterations: n,
        termination,
    };
    match changes.as_slice() {
        [] => Ok(fail(Termination::NoTransition {
            rebound: outcomes[0],
        })),
        [(a, b)] if !outcomes[0] => {
            let (mut a, mut b) = (*a, *b);
            while (b - a) / b > rel_tol {
                let m = (a * b).sqrt();
                if m <= a || m >= b {
                    break; // a and b are adjacent floats: no narrower bracket exists
                }
                iterations += 1;
                if rebounds(m)? {
                    b = m;
                } else {
                    a = m;
                }
            }
            Ok(Threshold {
                v_crit: (a * b).sqrt(),
                v_lo: a,
                v_hi: b,
                iterations,
                termination: Termination::Converged,
            })
        }
        [(a, b)] => Ok(fail(Termination::Inverted(*a, *b))),
        _ => Ok(fail(Termination::MultipleTransitions(changes))),
    }
}
