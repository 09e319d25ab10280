//! The rows of threshold searches (`threshold`, the main job, `map --quantity v_crit`).

use crate::output::csv::Sci;
use crate::studies::Threshold;
use crate::studies::main_job::SceneReport;
use serde::Serialize;

/// The columns of a threshold search: in the rows of `threshold`, of the main
/// job's `thresholds.csv` and of `map --quantity v_crit`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ThresholdColumns {
    /// the sticking threshold v_c [m/s]: the geometric midpoint of the final
    /// bracket (NaN unless converged)
    pub v_crit: Sci,
    /// the final bracket's lower end, no rebound there [m/s] (NaN for a map's failed point)
    pub v_lo: Sci,
    /// the final bracket's upper end, a rebound there [m/s] (NaN for a map's failed point)
    pub v_hi: Sci,
    /// impacts simulated: 32 for the scan of the bracket, then one per bisection
    /// (0 for a map's failed point)
    pub iterations: usize,
    /// why the search stopped (`converged`, or why not), or `failed: ` and why a map's point failed
    pub termination: String,
}

impl ThresholdColumns {
    /// The columns of the search `t`.
    pub fn new(t: &Threshold) -> ThresholdColumns {
        ThresholdColumns {
            v_crit: Sci(t.v_crit),
            v_lo: Sci(t.v_lo),
            v_hi: Sci(t.v_hi),
            iterations: t.iterations,
            termination: t.termination.to_string(),
        }
    }

    /// The columns of a map's point that failed, with the reason.
    pub fn failed(why: &str) -> ThresholdColumns {
        ThresholdColumns {
            v_crit: Sci(f64::NAN),
            v_lo: Sci(f64::NAN),
            v_hi: Sci(f64::NAN),
            iterations: 0,
            termination: format!("failed: {why}"),
        }
    }
}

/// The surface a row is of (the first column of threshold rows).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SurfaceColumn {
    /// surface name (a row of the surfaces CSV)
    pub surface: String,
}

/// One row of `threshold --format csv`: the surface and its search.
pub type ThresholdRow = (SurfaceColumn, ThresholdColumns);

/// The row of threshold `t` of surface `surface`.
pub fn threshold_row(surface: &str, t: &Threshold) -> ThresholdRow {
    (
        SurfaceColumn {
            surface: surface.to_string(),
        },
        ThresholdColumns::new(t),
    )
}

/// The exact engine's threshold beside the ODE's (the main job).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExactThresholdColumn {
    /// the same search on the exact energy solution [m/s]; empty for a scene with
    /// rate-dependent terms (damping, viscoelastic summits), which has none
    pub v_crit_exact: Option<Sci>,
}

/// One row of the main job's `thresholds.csv`: a threshold row and the exact engine's v_c.
pub type JobThresholdRow = (SurfaceColumn, ThresholdColumns, ExactThresholdColumn);

/// The row of one scene of the main job.
pub fn job_threshold_row(r: &SceneReport) -> JobThresholdRow {
    let (surface, search) = threshold_row(&r.row.surface, &r.ode);
    let exact = ExactThresholdColumn {
        v_crit_exact: r.exact.as_ref().map(|t| Sci(t.v_crit)),
    };
    (surface, search, exact)
}
