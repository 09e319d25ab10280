//! The rows of every CSV the program writes, one serde struct per table.
//!
//! Column names are the field names (renamed where a CSV column is spelled
//! differently). Units: SI unless the name says sigma (h_min, h_final, h).
//! A row of a scene's results is written with the scene beside it, as the
//! tuple `(row, SceneColumns, SolverColumns)` (the csv crate writes a tuple of
//! structs as one record, headers included), so that every file says what it
//! is once it has left its folder.

use super::csv::{Plain, Sci};
use crate::dynamics::{Impact, Method, Run, Scene, SceneSpec, SolverSettings, TracePoint};
use crate::model::{Branch, Contact, Surface, Works};
use crate::studies::Threshold;
use crate::studies::main_job::SceneReport;
use serde::Serialize;

/// One CSV row of `simulate` and `sweep` (SI units unless the name says sigma).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ImpactRow {
    /// surface name
    pub surface: String,
    /// impact speed [m/s]
    pub velocity: f64,
    /// rebound, stuck or captured
    pub outcome: String,
    /// velocity-ratio COR
    pub e: f64,
    /// sqrt(W_r / W_d)
    pub e_energy: f64,
    /// the paper's energy ratio; empty for the sphere
    pub e_paper: Option<f64>,
    /// first maximum approach \[sigma\]
    pub h_min: f64,
    /// the same \[m\]
    pub d_min: f64,
    /// reversals
    pub reversals: u32,
    /// where the run ended \[sigma\]
    pub h_final: f64,
    /// first-bounce contact time \[s\]
    pub contact_time: f64,
    /// f_load(h_min) F_s \[N\]
    pub peak_force: f64,
    /// right-hand-side evaluations
    pub n_eval: u64,
    /// accepted steps
    pub n_steps: u64,
    /// rejected steps
    pub n_rejected: u64,
    /// rebound speed [m/s]
    pub v_out: f64,
    /// fraction of contacting summits past yield at h_min
    pub yield_fraction: f64,
    /// number of summits past yield at h_min
    pub yield_count: f64,
    /// first-bounce plastic work \[J\] (0 for the elastic law)
    pub plastic_work: f64,
    /// `reversals` or `time` for a captured run, empty otherwise
    pub captured_by: String,
    /// the exact solution's outcome (`simulate --exact` only, like the next three)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome_exact: Option<String>,
    /// the exact solution's e
    #[serde(skip_serializing_if = "Option::is_none")]
    pub e_exact: Option<Plain>,
    /// the exact solution's h_min \[sigma\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_min_exact: Option<Plain>,
    /// the exact solution's reversals
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reversals_exact: Option<u32>,
}

/// What a scene is, beside every row of its results.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SceneColumns {
    /// the scene's name in the scenes table (empty for a scene given by flags)
    pub scene: String,
    /// gw or sphere
    pub contact: String,
    /// elastic, kogut-etsion or thornton
    pub asperity: String,
    /// adhesion and pull-off on
    pub adhesion: bool,
    /// slider mass \[kg\]
    pub mass: f64,
    /// nominal contact area [m^2] (GW only; empty for the sphere)
    pub area: Option<f64>,
    /// start gap d0 \[m\]
    pub start_gap: f64,
    /// viscous damping c [N s/m]; empty when the term is absent
    pub damping: Option<f64>,
    /// constant force towards the disk \[N\]; empty when absent
    pub preload: Option<f64>,
    /// simulated-time limit \[s\]
    pub max_time: f64,
    /// reversal limit
    pub max_reversals: u32,
}

impl SceneColumns {
    /// The columns of `scene`, named `name` (empty for a scene given by flags).
    pub fn new(name: &str, scene: &Scene) -> SceneColumns {
        SceneColumns::of(name, scene.spec(), scene.max_time())
    }

    /// The columns of the inputs `spec` with the time limit `max_time` [s]
    /// (NaN where the scene is invalid and has none), named `name`.
    pub fn of(name: &str, spec: &SceneSpec, max_time: f64) -> SceneColumns {
        SceneColumns {
            scene: name.to_string(),
            contact: spec.contact.to_string(),
            asperity: spec.asperity.to_string(),
            adhesion: spec.adhesion,
            mass: spec.mass,
            area: (spec.contact == Contact::Gw).then_some(spec.area),
            start_gap: spec.start_gap,
            damping: spec.terms.damping,
            preload: spec.terms.preload,
            max_time,
            max_reversals: spec.max_reversals,
        }
    }
}

/// The integrator a row was computed with.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SolverColumns {
    /// dopri5, dop853 or rk4
    pub solver: String,
    /// relative tolerance (adaptive methods)
    pub rtol: f64,
    /// absolute tolerance, dimensionless (adaptive methods)
    pub atol: f64,
    /// fixed step \[t_s\] (rk4; empty otherwise)
    pub step: Option<f64>,
}

impl SolverColumns {
    /// The integrator settings of `scene`.
    pub fn new(scene: &Scene) -> SolverColumns {
        SolverColumns::of(&scene.spec().solver)
    }

    /// The columns of the settings `s`.
    pub fn of(s: &SolverSettings) -> SolverColumns {
        SolverColumns {
            solver: s.method.to_string(),
            rtol: s.rtol,
            atol: s.atol,
            step: (s.method == Method::Rk4).then_some(s.step),
        }
    }
}

/// A row of a scene's results with the scene's columns beside it.
pub type WithScene<T> = (T, SceneColumns, SolverColumns);

/// `rows` of scene `scene` (named `name`), each with the scene's columns.
pub fn with_scene<T>(
    name: &str,
    scene: &Scene,
    rows: impl IntoIterator<Item = T>,
) -> Vec<WithScene<T>> {
    let (sc, so) = (SceneColumns::new(name, scene), SolverColumns::new(scene));
    rows.into_iter()
        .map(|r| (r, sc.clone(), so.clone()))
        .collect()
}

impl ImpactRow {
    /// The row of impact `r` of `scene`.
    pub fn new(scene: &Scene, r: &Impact) -> ImpactRow {
        ImpactRow {
            surface: scene.surface().name.clone(),
            velocity: r.velocity,
            outcome: r.outcome.to_string(),
            e: r.e,
            e_energy: r.e_energy,
            e_paper: r.e_paper,
            h_min: r.h_min,
            d_min: r.d_min,
            reversals: r.reversals,
            h_final: r.h_final,
            contact_time: r.contact_time,
            peak_force: r.peak_force,
            n_eval: r.stats.n_eval,
            n_steps: r.stats.n_steps,
            n_rejected: r.stats.n_rejected,
            v_out: r.v_out,
            yield_fraction: r.yield_check.fraction,
            yield_count: r.yield_check.count,
            plastic_work: r.losses.map_or(0.0, |l| l.1),
            captured_by: r.limit.map_or(String::new(), |l| l.to_string()),
            outcome_exact: None,
            e_exact: None,
            h_min_exact: None,
            reversals_exact: None,
        }
    }

    /// The same row with the exact solution's columns.
    pub fn with_exact(self, x: &Run) -> ImpactRow {
        ImpactRow {
            outcome_exact: Some(x.outcome.to_string()),
            e_exact: Some(Plain(x.e)),
            h_min_exact: Some(Plain(x.h_min)),
            reversals_exact: Some(x.reversals),
            ..self
        }
    }
}

/// The columns of a threshold search: in the rows of `threshold`, of the main
/// job's `thresholds.csv` and of `map --quantity v_crit`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ThresholdColumns {
    /// v_c [m/s] (NaN unless converged)
    pub v_crit: Sci,
    /// final bracket, no rebound [m/s] (NaN for a map's failed point)
    pub v_lo: Sci,
    /// final bracket, rebound [m/s] (NaN for a map's failed point)
    pub v_hi: Sci,
    /// impacts simulated (0 for a map's failed point)
    pub iterations: usize,
    /// why the search stopped (`converged`), or `failed: ` and why a map's point failed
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
    /// surface name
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
    /// the exact solution's threshold [m/s]; empty with damping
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

/// One row of `curves.csv`: the paper's quasi-static works at one h.
#[derive(Debug, Clone, Serialize)]
pub struct CurvesRow {
    /// surface name
    pub surface: String,
    /// mean separation \[sigma\]
    pub h: Sci,
    /// W_d1*
    pub wd1: Sci,
    /// W_d2*
    pub wd2: Sci,
    /// W_d* = W_d1* + W_d2*
    pub wd: Sci,
    /// W_l*
    pub wl: Sci,
    /// W_r*
    pub wr: Sci,
    /// e_paper = W_r* / W_d*
    pub e: Sci,
    /// W_p*, the plastic work (`curves --asperity` with a yielding law only)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wp: Option<Sci>,
}

/// The rows of named curves, surface after surface.
pub fn curves_rows(curves: &[(String, Vec<Works>)]) -> Vec<CurvesRow> {
    curves
        .iter()
        .flat_map(|(name, ws)| {
            ws.iter().map(move |w| CurvesRow {
                surface: name.clone(),
                h: Sci(w.h),
                wd1: Sci(w.wd1),
                wd2: Sci(w.wd2),
                wd: Sci(w.wd),
                wl: Sci(w.wl),
                wr: Sci(w.wr),
                e: Sci(w.e),
                wp: w.wp.map(Sci),
            })
        })
        .collect()
}

/// One row of `surfaces --format csv`: the inputs and the derived groups.
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct SurfaceRow {
    /// surface name
    pub name: String,
    /// summit density [1/m^2]
    pub eta: Sci,
    /// summit radius \[m\]
    pub R: Sci,
    /// rms summit height \[m\]
    pub sigma: Sci,
    /// surface energy [J/m^2]
    pub gamma: Sci,
    /// composite modulus \[Pa\]
    pub K: Sci,
    /// yield strength \[Pa\]
    pub Y: Sci,
    /// LJ equilibrium spacing \[m\]
    pub eps: Sci,
    /// lubricant thickness \[m\] (not used by the model)
    pub t: Sci,
    /// Poisson's ratio
    pub nu: Sci,
    /// A0 = eta R sigma
    pub A0: Sci,
    /// B0 = gamma / (K sigma)
    pub B0: Sci,
    /// R0 = R / sigma
    pub R0: Sci,
    /// eps0 = eps / sigma
    pub eps0: Sci,
    /// t0 = t / sigma
    pub t0: Sci,
}

impl SurfaceRow {
    /// The row of `s`.
    pub fn new(s: &Surface) -> SurfaceRow {
        let g = s.groups();
        SurfaceRow {
            name: s.name.clone(),
            eta: Sci(s.eta),
            R: Sci(s.r),
            sigma: Sci(s.sigma),
            gamma: Sci(s.gamma),
            K: Sci(s.k),
            Y: Sci(s.y),
            eps: Sci(s.eps),
            t: Sci(s.t),
            nu: Sci(s.nu),
            A0: Sci(g.a0),
            B0: Sci(g.b0),
            R0: Sci(g.r0),
            eps0: Sci(g.eps0),
            t0: Sci(g.t0),
        }
    }
}

mod map;
mod trace;
pub use map::*;
pub use trace::*;
