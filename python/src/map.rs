//! `map(surface, x=("sigma", values), y=("gamma", values), ...)`: v_c (or one
//! impact's outcome and COR) at every point of a grid over two parameters, as
//! `gwimpact map` computes it, over axes given by their values.
//!
//! ```text
//! point (j, k) = (x = xs[k], y = ys[j])   ->  the row of `gwimpact map` for that point
//! result[column]                          ->  2-D array shaped (len(ys), len(xs)): [j, k]
//! ```

use crate::arrays::floats_1d;
use crate::columns::Columns;
use crate::detach::watched;
use crate::errors::to_py;
use crate::progress::Progress;
use crate::scene::{self, one_surface};
use gwimpact::error::{Error, Param};
use gwimpact::output::rows::map_row;
use gwimpact::studies::map::{MapAxis, MapSpec, Quantity, map_each};
use pyo3::exceptions::{PyRuntimeWarning, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// An axis argument: a pair (parameter name, 1-D array-like of values).
fn axis(which: Param, arg: &str, value: &Bound<'_, PyAny>) -> PyResult<MapAxis> {
    let pair: (String, Bound<'_, PyAny>) = value.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "argument '{arg}': must be a pair (parameter name, values), e.g. (\"sigma\", numpy.geomspace(1e-10, 1e-9, 20))"
        ))
    })?;
    let values = floats_1d(arg, "the parameter's values, increasing", &pair.1)?;
    MapAxis::listed(which, &pair.0, &values).map_err(to_py)
}

/// v_c [m/s] (quantity "v_crit", searched as threshold() does) or one
/// impact at `velocity` (quantity "e") at every point of the grid x by y.
/// Runs in parallel with the GIL released; Ctrl-C stops it
/// (KeyboardInterrupt). Returns the columns of `gwimpact map` as 2-D arrays
/// shaped (len(y values), len(x values)): result[c][j, k] is the point
/// (x[k], y[j]). A point that fails keeps its row with the reason
/// (termination or error column) and a RuntimeWarning counts them.
///
/// surface        the base surface: a name (a row of `surfaces`, or of the
///                built-in Table 1) or a Surface; what no axis varies comes
///                from it and from the keywords
/// x              the x axis: a pair (parameter, increasing values in its SI
///                unit), the parameter a surface column (eta [1/m^2], R [m],
///                sigma [m], gamma [N/m], K [Pa], Y [Pa], eps [m], nu) or a
///                scene keyword (mass [kg], area [m^2], start_gap [m],
///                start_gap_sigma [sigma], damping [N s/m], preload [N],
///                viscoelastic [s], bearing_frequency [Hz], bearing_damping;
///                velocity [m/s] for quantity "e" and the bearing's)
/// y              the y axis, in the same form
/// quantity       "v_crit" (the sticking threshold) or "e" (one impact's
///                outcome and COR); with bearing_frequency "contacts", "e_1" or
///                "outcome" (a bearing run's, at a speed as "e"), and then its rows
///                have contacts and e_1; or "touchdown", "takeoff" or
///                "hysteresis" (d_TD, d_TO, d_TO - d_TD [m]: the folds as
///                touchdown() finds them, no run and no velocity; the rows
///                have its columns); "v_crit"
/// velocity       impact speed of quantity "e" [m/s] (unless velocity is an
///                axis); None
/// v_lo           the threshold bracket's low end [m/s]; 1e-3
/// v_hi           the threshold bracket's high end [m/s]; 1.0
/// rel_tol        the bracket's relative width at the end (dimensionless); 1e-6
/// engine         "ode" or "exact" (the energy solution; no damping or
///                viscoelastic term); "ode"
#[doc = surfaces_keyword!()]
#[doc = progress_keyword!()]
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
#[pyfunction]
#[pyo3(signature = (surface, x, y, *, quantity = "v_crit", velocity = None, v_lo = 1e-3, v_hi = 1.0,
                    rel_tol = 1e-6, engine = "ode", surfaces = None, progress = None, **scene))]
#[allow(clippy::too_many_arguments)]
pub fn map<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    quantity: &str,
    velocity: Option<f64>,
    v_lo: f64,
    v_hi: f64,
    rel_tol: f64,
    engine: &str,
    surfaces: Option<PathBuf>,
    progress: Option<&Bound<'py, PyAny>>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = MapSpec {
        scene: scene::spec("map", scene, true)?,
        x: axis(Param::XAxis, "x", x)?,
        y: axis(Param::YAxis, "y", y)?,
        quantity: Quantity::parse(quantity).map_err(to_py)?,
        velocity,
        v_lo,
        v_hi,
        rel_tol,
        engine: scene::engine(engine)?,
        surface: one_surface("map", surface, surfaces.clone())?,
        surfaces_file: surfaces.map(|p| p.display().to_string()),
    };
    spec.check().map_err(to_py)?;
    let mut progress = Progress::from_arg(progress, "map", spec.grid().len() as u64)?;
    let points = spec.grid().len();
    // each point's row goes into the columns as the map hands it on
    // (a chunk of points at a time), not into a Vec of points, then one of rows
    let (columns, failed) = watched(py, &mut progress, |stop| {
        let indices: Vec<usize> = (0..points).collect();
        let mut columns = Columns::default();
        let mut failed: Vec<String> = Vec::new();
        map_each(&spec, &indices, stop, |p| {
            failed.extend(p.failure());
            columns.push(&map_row(&spec, p)).map_err(|e| Error::Render {
                message: format!("a map row: {e}"),
            })
        })?;
        Ok((columns, failed))
    })?;
    let flat = columns.into_arrays(py)?;
    let shape = (spec.y.n, spec.x.n);
    let d = PyDict::new(py);
    for (name, column) in flat.iter() {
        d.set_item(name, column.call_method1("reshape", (shape,))?)?;
    }
    if let Some(first) = failed.first() {
        let text = format!(
            "{} of {} points failed (see the termination or error column); the first: {first}",
            failed.len(),
            points
        );
        crate::warn(py, &py.get_type::<PyRuntimeWarning>(), &text)?;
    }
    Ok(d)
}
