//! `fit(velocity, e, e_err=None, surface=..., fit={...}, **scene)`: the
//! model's parameters fitted to measured e against speed, as `gwimpact fit`
//! computes them, returned as a dict.
//!
//! ```text
//! fit={"gamma": None}                     the parameter's valid range, linear
//! fit={"gamma": "log"}                    the valid range, log scale
//! fit={"gamma": (0.01, 1)}                bounds, linear
//! fit={"gamma": (0.01, 1, "log")}         bounds, log scale
//! ```

use crate::arrays::floats_1d;
use crate::columns::Columns;
use crate::detach::detached;
use crate::errors::{invalid, to_py};
use crate::scene::{self, one_surface};
use gwimpact::output::rows::{fit_residual_rows, fit_rows};
use gwimpact::studies::fit::{
    FitData, FitParam, FitSpec, Observed, curves as fit_curves, fit as compute, profile,
};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeWarning, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// A `fit` entry: the parameter `name` with None, "log", (lo, hi) or (lo, hi, "log").
fn fit_param(name: &str, value: &Bound<'_, PyAny>) -> PyResult<FitParam> {
    let form = || {
        PyTypeError::new_err(format!(
            "argument 'fit': the value of '{name}' must be None, \"log\", (lo, hi) or (lo, hi, \"log\")"
        ))
    };
    if value.is_none() {
        return FitParam::new(name, None, false).map_err(to_py);
    }
    if let Ok(text) = value.extract::<String>() {
        return match text.as_str() {
            "log" => FitParam::new(name, None, true).map_err(to_py),
            _ => Err(form()),
        };
    }
    if let Ok((lo, hi)) = value.extract::<(f64, f64)>() {
        return FitParam::new(name, Some((lo, hi)), false).map_err(to_py);
    }
    match value.extract::<(f64, f64, String)>() {
        Ok((lo, hi, scale)) if scale == "log" => {
            FitParam::new(name, Some((lo, hi)), true).map_err(to_py)
        }
        _ => Err(form()),
    }
}

/// The outcomes of the `outcome` argument: a list of "rebound" or "stuck".
fn outcomes(value: &Bound<'_, PyAny>) -> PyResult<Vec<Observed>> {
    let texts: Vec<String> = value.extract().map_err(|_| {
        PyTypeError::new_err(
            "argument 'outcome': must be a list of \"rebound\" or \"stuck\", one per speed",
        )
    })?;
    texts
        .iter()
        .map(|t| Observed::parse(t).map_err(to_py))
        .collect()
}

/// Fits 1 to 3 parameters of the surface and scene to measured restitution
/// by weighted least squares (Levenberg-Marquardt from the base values and
/// from a coarse scan of the bounds), as `gwimpact fit` does. Returns the
/// columns of `gwimpact fit --out` as arrays (parameter, estimate,
/// std_error, lo, hi, scale, start, at_bound, corr_1..3, then the fitted
/// scene's), and "correlation" (2-D), "chi2", "dof", "chi2_per_dof",
/// "v_crit" (NaN when not found), "identifiable", "warnings" (list of str,
/// each also a RuntimeWarning), "termination", "impacts", "residuals" (the
/// columns of `--residuals`). Bad input raises ValueError before any work.
///
/// velocity       the measured impact speeds [m/s], a 1-D array-like
/// e              the measured COR at each speed (0: stuck), a 1-D array-like
/// e_err          one standard deviation of each e; None (unweighted)
/// surface        a surface name (a row of `surfaces`, or of the built-in
///                Table 1) or a Surface: the base values
/// fit            {name: None | "log" | (lo, hi) | (lo, hi, "log")}: the
///                parameters (any map parameter but velocity, in SI units),
///                within their valid range by default, on a log scale with "log"
/// outcome        "rebound" or "stuck" per speed (stuck is e = 0); None (from e)
/// engine         "ode" or "exact" (the energy solution; no damping or
///                viscoelastic term) decides each impact; "ode"
/// v_lo           the low end of the fitted scene's v_c bracket [m/s]; 1e-3
/// v_hi           the high end of that bracket [m/s]; 1.0
/// rel_tol        that bracket's relative width at the end (dimensionless); 1e-6
/// curves         also return "curve" (velocity, e_fit, e_start over the
///                data's speeds) and, for one parameter, "profile" (the
///                parameter against chi2); False
#[doc = surfaces_keyword!()]
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
#[pyfunction]
#[pyo3(signature = (velocity, e, e_err = None, *, surface, fit, outcome = None, engine = "ode",
                    v_lo = 1e-3, v_hi = 1.0, rel_tol = 1e-6, curves = false, surfaces = None, **scene))]
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    velocity: &Bound<'py, PyAny>,
    e: &Bound<'py, PyAny>,
    e_err: Option<&Bound<'py, PyAny>>,
    surface: &Bound<'py, PyAny>,
    fit: &Bound<'py, PyDict>,
    outcome: Option<&Bound<'py, PyAny>>,
    engine: &str,
    v_lo: f64,
    v_hi: f64,
    rel_tol: f64,
    curves: bool,
    surfaces: Option<PathBuf>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let vs = floats_1d("velocity", "the impact speeds in m/s", velocity)?;
    let es = floats_1d("e", "the measured COR, one per speed", e)?;
    let errs = e_err
        .map(|s| floats_1d("e_err", "one standard deviation per speed", s))
        .transpose()?;
    let outcome = outcome.map(outcomes).transpose()?;
    let data =
        FitData::from_arrays(&vs, &es, errs.as_deref(), outcome.as_deref()).map_err(to_py)?;
    if let Some(w) = data.slip() {
        crate::warn(py, &py.get_type::<crate::InputWarning>(), &w)?;
    }
    if fit.is_empty() {
        return Err(invalid(
            "fit",
            "{}",
            "name 1 to 3 parameters, e.g. fit={\"gamma\": (0.01, 1, \"log\")}",
        ));
    }
    let params = fit
        .iter()
        .map(|(k, v)| fit_param(&k.extract::<String>()?, &v))
        .collect::<PyResult<Vec<_>>>()?;
    let spec = FitSpec {
        scene: scene::spec("fit", scene, true)?,
        surface: one_surface("fit", surface, surfaces.clone())?,
        params,
        data,
        engine: scene::engine(engine)?,
        v_lo,
        v_hi,
        rel_tol,
        surfaces_file: surfaces.map(|p| p.display().to_string()),
    };
    spec.check().map_err(to_py)?;
    let (r, curve, prof) = detached(py, |stop| {
        let r = compute(&spec, stop)?;
        let (curve, prof) = if curves {
            (fit_curves(&spec, &r, stop)?, profile(&spec, &r, stop)?)
        } else {
            (Vec::new(), Vec::new())
        };
        Ok((r, curve, prof))
    })?;
    let d = Columns::of(&fit_rows(&spec, &r))?.into_arrays(py)?;
    d.set_item(
        "correlation",
        PyArray2::from_vec2(py, &r.errors.correlation)?,
    )?;
    d.set_item("chi2", r.chi2)?;
    d.set_item("dof", r.dof)?;
    d.set_item("chi2_per_dof", r.chi2_per_dof)?;
    let vc = r.v_crit.as_ref().map_or(f64::NAN, |t| t.v_crit);
    d.set_item("v_crit", vc)?;
    d.set_item("identifiable", r.errors.identifiable)?;
    d.set_item("warnings", PyList::new(py, &r.warnings)?)?;
    d.set_item("termination", &r.termination)?;
    d.set_item("impacts", r.impacts)?;
    d.set_item(
        "residuals",
        Columns::of(&fit_residual_rows(&r))?.into_arrays(py)?,
    )?;
    if curves {
        let c = PyDict::new(py);
        let col = |k: usize| -> Vec<f64> { curve.iter().map(|t| [t.0, t.1, t.2][k]).collect() };
        for (k, name) in ["velocity", "e_fit", "e_start"].iter().enumerate() {
            c.set_item(name, PyArray1::from_vec(py, col(k)))?;
        }
        d.set_item("curve", c)?;
        if !prof.is_empty() {
            let p = PyDict::new(py);
            p.set_item(
                spec.params[0].param.name(),
                PyArray1::from_vec(py, prof.iter().map(|x| x.0).collect()),
            )?;
            p.set_item(
                "chi2",
                PyArray1::from_vec(py, prof.iter().map(|x| x.1).collect()),
            )?;
            d.set_item("profile", p)?;
        }
    }
    for w in &r.warnings {
        crate::warn(py, &py.get_type::<PyRuntimeWarning>(), w)?;
    }
    Ok(d)
}
