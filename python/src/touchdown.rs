//! `touchdown(surface, **scene)`: the quasi-static touchdown and takeoff of
//! a slider on its air bearing (docs/MODEL.md section 15), as `gwimpact
//! touchdown --out F.csv` computes and writes them.
//!
//! ```text
//! one row per surface ("all": each built-in or listed one)  ->  {column: array}
//! ramp=R or [R1, R2]: one row per (surface, rate)            ->  `--ramp ... --out`'s rows
//! refused inputs (no bearing, a plastic law, the sphere)    ->  ValueError, the CLI's line
//! a surface with no fold in the range searched              ->  RuntimeError, the CLI's line
//! past the model's limits at a fold or the landing          ->  ValidityWarning (YieldWarning)
//! ```

use crate::columns::Columns;
use crate::detach::released;
use crate::errors::to_py;
use crate::scene::{self, surfaces_of};
use crate::{ValidityWarning, YieldWarning, warn};
use gwimpact::Scene;
use gwimpact::error::Error;
use gwimpact::model::ModelLimit;
use gwimpact::output::rows::{RampRow, TouchdownRow, WithScene, with_scene};
use gwimpact::studies::touchdown::ramp::{Protocol, RampSpec, check_flags, run};
use gwimpact::studies::touchdown::{Folds, Holds, check, folds};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The quasi-static touchdown and takeoff of a slider on its air bearing
/// (bearing_frequency is needed), from the force tables (no run but the
/// ramp's): the rows of `gwimpact touchdown --out F.csv` as {column:
/// array}, one entry per surface. Lowering the flying height d_f, the
/// flying equilibrium ends at the touchdown fold (column touchdown = d_TD
/// [m]) and the slider lands in contact; raising it, the unload branch lets
/// go at the takeoff (takeoff = d_TO [m], takeoff_kind "fold" or
/// "release"); hysteresis = d_TO - d_TD [m]; the spacings and interface
/// forces at the touchdown fold, the landing and the takeoff, and where the
/// model holds at each (A_r / A_n, the summits in contact, the fraction
/// past yield), with the scene's columns.
///
/// surface        a surface name, "all" (the surfaces' rows one after the
///                other) or a Surface
#[doc = surfaces_keyword!()]
/// ramp           the slow ramp's rate R [m/s], a float or a list of them:
///                the flying height lowered at R from ramp_top through
///                touchdown to ramp_bottom and raised back, the slider's
///                motion on its bearing integrated; the rows are then those
///                of `gwimpact touchdown --ramp R[,R2,..] --out F.csv`, one
///                per surface and rate, in that order; None (the folds' rows)
/// ramp_top       the flying height the ramp starts and ends at [m], above
///                d_TD; None (d_TO + 0.2 (d_TO - d_TD))
/// ramp_bottom    the flying height the ramp turns at [m]; None
///                (d_TD - 0.2 (d_TO - d_TD))
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
///
/// The folds take the GW ensemble's elastic law (with the meniscus or not)
/// and the bearing's k_b / A_n (and P_b / A_n, preload / A_n); start_gap,
/// damping, bearing_damping, horizon and the solver do not enter them (the
/// scene is still checked as the CLI checks it). A ValueError says what is
/// refused (no bearing_frequency, contact="sphere", a plastic asperity law,
/// viscoelastic); a surface with no fold in the range searched raises a
/// RuntimeError naming the range (the CLI's exit 1). A ValidityWarning
/// (YieldWarning for yield) tells when a point of the path is past the
/// model's limits. A ramp_top or ramp_bottom without a ramp, a rate <= 0
/// or a ramp too slow for its run's budget (1e4 bearing periods) raise a
/// ValueError with the CLI's line.
#[pyfunction]
#[pyo3(signature = (surface, *, surfaces = None, ramp = None, ramp_top = None, ramp_bottom = None, **scene))]
pub fn touchdown<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    surfaces: Option<PathBuf>,
    ramp: Option<&Bound<'py, PyAny>>,
    ramp_top: Option<f64>,
    ramp_bottom: Option<f64>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let rates = rates_of(ramp)?;
    check_flags(&rates, ramp_top, ramp_bottom).map_err(to_py)?;
    let spec = scene::spec("touchdown", scene, true)?;
    check(&spec).map_err(to_py)?;
    let chosen = surfaces_of(surface, surfaces)?;
    let (rows, past) = released(py, || {
        // every scene is validated before any fold is searched, as the CLI does
        let scenes = chosen
            .iter()
            .map(|s| scene::scene(s, &spec))
            .collect::<gwimpact::Result<Vec<_>>>()?;
        let (mut done, mut past, mut failed) = (Vec::new(), Vec::new(), Vec::new());
        for scene in &scenes {
            match folds(scene) {
                Ok(f) => {
                    let (s, area) = (scene.surface(), scene.spec().area);
                    let named = [
                        ("the touchdown fold", f.touchdown),
                        ("the landing", f.landing),
                        ("the takeoff", f.takeoff),
                    ];
                    for (what, p) in named {
                        for l in Holds::at(s, area, p.spacing).limits() {
                            past.push((l, format!("{}: {what}: {}", s.name, l.label())));
                        }
                    }
                    done.push((scene, f));
                }
                Err(Error::Failed { message, .. }) => failed.push(message),
                Err(e) => return Err(e),
            }
        }
        if !failed.is_empty() {
            return Err(Error::Failed {
                what: "touchdown".into(),
                message: failed.join("; "),
            });
        }
        let rows = if rates.is_empty() {
            Rows::Folds(
                done.iter()
                    .flat_map(|(scene, f)| with_scene("", scene, [TouchdownRow::new(scene, f)]))
                    .collect(),
            )
        } else {
            Rows::Ramps(ramps(&done, &rates, ramp_top, ramp_bottom)?)
        };
        Ok((rows, past))
    })?;
    let d = match rows {
        Rows::Folds(rows) => Columns::of(&rows)?,
        Rows::Ramps(rows) => Columns::of(&rows)?,
    }
    .into_arrays(py)?;
    for (limit, text) in past {
        let category = match limit {
            ModelLimit::Yield => py.get_type::<YieldWarning>(),
            _ => py.get_type::<ValidityWarning>(),
        };
        let text = format!(
            "{text} (past the model's limits; see the *_area_fraction, *_summits and *_yield_fraction columns)"
        );
        warn(py, &category, &text)?;
    }
    Ok(d)
}

/// The rows returned: the folds' (no ramp) or the ramps'.
enum Rows {
    Folds(Vec<WithScene<TouchdownRow>>),
    Ramps(Vec<WithScene<RampRow>>),
}

/// `ramp`: None, one rate or a sequence of them.
fn rates_of(ramp: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<f64>> {
    match ramp {
        None => Ok(Vec::new()),
        Some(r) => match r.extract::<f64>() {
            Ok(rate) => Ok(vec![rate]),
            Err(_) => r.extract::<Vec<f64>>(),
        },
    }
}

/// The ramp's rows, as `gwimpact touchdown --ramp`: every (surface, rate)
/// protocol checked first (the run's budget among them), then each run
/// (no trace kept).
fn ramps(
    done: &[(&Scene, Folds)],
    rates: &[f64],
    top: Option<f64>,
    bottom: Option<f64>,
) -> gwimpact::Result<Vec<WithScene<RampRow>>> {
    let mut jobs = Vec::new();
    for (scene, folds) in done {
        for &rate in rates {
            let spec = RampSpec { rate, top, bottom };
            jobs.push((*scene, folds, rate, Protocol::new(scene, folds, &spec)?));
        }
    }
    let mut rows = Vec::new();
    for (scene, folds, rate, protocol) in &jobs {
        let r = run(scene, folds, protocol, false)?;
        rows.extend(with_scene(
            "",
            scene,
            [RampRow::new(scene, folds, &r, *rate)],
        ));
    }
    Ok(rows)
}
