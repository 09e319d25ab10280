//! `gwimpact` for Python: the library's studies as functions that take the
//! CLI's flags as keywords (SI units, same names with `_` for `-`, same
//! defaults) and return the CLI's CSV columns as dicts.
//!
//! ```text
//! surfaces(path=None)                       -> {name: Surface}             gwimpact surfaces
//! velocities(v_min, v_max, points, log)     -> float64 array               (the sweep grid)
//! simulate(surface, velocity, **scene)      -> {column: scalar}            gwimpact simulate --format csv
//! contacts(surface, velocity, **scene)      -> {column: array}             gwimpact simulate --contacts F
//! sweep(surface, velocities, progress, **scene) -> {column: array}         gwimpact sweep
//! threshold(surface, progress, **scene)     -> {column: scalar}            gwimpact threshold --format csv
//!   (with the bearing: {column: array}, one per change of outcome)
//! curves(surface, h=None)                   -> {column: array}             gwimpact curves --format csv
//! map(surface, x=(name, values), y=..., progress) -> {column: 2-D array}  gwimpact map
//! work_precision(surface, velocity, progress) -> {column: array}           gwimpact work-precision
//! touchdown(surface, **scene)               -> {column: array}             gwimpact touchdown --out F (touchdown.rs)
//! fit(velocity, e, surface=, fit={...})     -> {column: array, ...}        gwimpact fit (fit.rs)
//! ```
//! The columns come from the library's serde row structs (`columns.rs`), so
//! they follow the CSV when it changes. Errors carry the CLI's message
//! (`errors.rs`); studies run with the GIL released and stop on Ctrl-C
//! (`detach.rs`), sweep, threshold, map and work_precision report progress
//! (`progress.rs`); scene
//! keywords are parsed in `scene.rs`, and every function's docstring lists
//! its keywords (the shared lists in `docs.rs`).

#[macro_use]
mod docs;

mod arrays;
mod columns;
mod detach;
mod errors;
mod fit;
mod map;
mod progress;
mod scene;
mod surface;
mod touchdown;

use arrays::floats_1d;
use columns::Columns;
use detach::{detached, released, watched};
use errors::to_py;
use gwimpact::dynamics::scene::check_speed;
use gwimpact::dynamics::{Flight, Impact, StopRule, walk};
use gwimpact::error::{Error, Param};
use gwimpact::model::Works;
use gwimpact::model::quasi_static::{check_h, separations, works};
use gwimpact::model::validity::speed_slip;
use gwimpact::model::{ModelLimit, Tally};
use gwimpact::output::rows::{
    ContactRow, ImpactRow, SceneColumns, SolverColumns, curves_rows, threshold_row, trace_rows,
    transition_rows, with_scene,
};
use gwimpact::studies::sweep::{MAX_POINTS, sweep_each};
use gwimpact::studies::threshold::{Termination, check, threshold_by};
use gwimpact::studies::transitions::transitions;
use gwimpact::studies::work_precision::{check_repeats, configurations_count, measure_by};
use gwimpact::{SolverSettings, impact, load_surfaces};
use numpy::{PyArray1, PyArrayMethods};
use progress::Progress;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use scene::{one_surface, surfaces_of};
use std::ffi::CString;
use std::path::PathBuf;
use surface::PySurface;

pyo3::create_exception!(
    gwimpact,
    ValidityWarning,
    PyUserWarning,
    "A result outside the model's limits: summits past yield, a real contact area above 10 % of the nominal, or too few summits for a statistic (docs/MODEL.md, where the model holds)."
);

pyo3::create_exception!(
    gwimpact,
    InputWarning,
    PyUserWarning,
    "An input far from a head-disk contact (an area, mass or speed), naming the likely unit slip."
);

pyo3::create_exception!(
    gwimpact,
    YieldWarning,
    ValidityWarning,
    "Summits driven past the CEB yield interference: the elastic model is past its validity (see the yield_fraction column)."
);

/// Issues `message` as a Python warning of `category`, pointing at the caller.
pub(crate) fn warn<'py>(
    py: Python<'py>,
    category: &Bound<'py, PyAny>,
    message: &str,
) -> PyResult<()> {
    let text = CString::new(message.replace('\0', " ")).expect("no NUL left");
    PyErr::warn(py, category, &text, 1)
}

/// {name: Surface}: the surfaces of a surfaces CSV, by name, in file order.
///
/// path           the CSV (columns name, eta, R, sigma, gamma, K, Y, eps, and
///                optionally t and nu, in SI units, as cases/surfaces.csv);
///                None: the built-in Table 1 (smooth, intermediate,
///                supersmooth)
#[pyfunction]
#[pyo3(signature = (path = None))]
fn surfaces(py: Python<'_>, path: Option<PathBuf>) -> PyResult<Bound<'_, PyDict>> {
    let list = load_surfaces(path.as_deref()).map_err(to_py)?;
    let d = PyDict::new(py);
    for s in list {
        d.set_item(s.name.clone(), PySurface { inner: s })?;
    }
    Ok(d)
}

/// A float64 array of speeds [m/s], the sweep grid of the CLI's
/// `--v-min --v-max --points [--log]`.
///
/// v_min          the first speed [m/s]
/// v_max          the last speed [m/s] (>= v_min)
/// points         the number of speeds (1 to 10^6)
/// log            geometric spacing (else even); False
#[pyfunction]
#[pyo3(signature = (v_min, v_max, points, log = false))]
fn velocities(
    py: Python<'_>,
    v_min: f64,
    v_max: f64,
    points: i64,
    log: bool,
) -> PyResult<Bound<'_, PyArray1<f64>>> {
    let points = usize::try_from(points)
        .map_err(|_| to_py(Error::invalid(Param::Points, points, "must be >= 1")))?;
    let vs = gwimpact::velocities(v_min, v_max, points, log).map_err(to_py)?;
    Ok(PyArray1::from_vec(py, vs))
}

/// One impact at speed `velocity` towards the disk: the row of `gwimpact
/// simulate --format csv` as {column: value} (floats, ints, bools, str; an
/// empty optional number is NaN).
///
/// surface        a surface name (a row of `surfaces`, or of the built-in
///                Table 1) or a Surface
/// velocity       impact speed towards the disk [m/s]
#[doc = surfaces_keyword!()]
/// exact          also solve the impact exactly (energy solution, no time
///                stepping; no damping or viscoelastic term): adds
///                outcome_exact, e_exact, h_min_exact, reversals_exact; False
/// trace          adds "trace": {t [s], d [m], h [sigma], v [m/s], force [N],
///                branch, kinetic_energy [J], energy_lost [J], kind: array},
///                one entry per accepted step and located event; False
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
///
/// e = v_out / v_in (0 unless rebound); e_energy = sqrt(W_r / W_d) at the
/// simulated h_min; e_paper = W_r*/W_d* (the paper's energy ratio, compare
/// with e^2). h in units of sigma, the rest SI. A YieldWarning tells when
/// summits pass yield.
///
/// With bearing_frequency the run is the air bearing's, through its
/// contacts until the slider flies, sticks or the horizon (as the CLI's
/// simulate): the row gains its outcome, contacts, e_1, last_contact_time,
/// settle_spacing and energy balance (`contacts` gives each contact).
#[pyfunction]
#[pyo3(signature = (surface, velocity, *, surfaces = None, exact = false, trace = false, **scene))]
fn simulate<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    velocity: f64,
    surfaces: Option<PathBuf>,
    exact: bool,
    trace: bool,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = scene::spec("simulate", scene, true)?;
    check_speed(Param::Velocity, velocity).map_err(to_py)?;
    if let Some(w) = speed_slip("velocity", velocity) {
        warn(py, &py.get_type::<InputWarning>(), &w)?;
    }
    let surface = one_surface("simulate", surface, surfaces)?;
    let (row, trace_rows, warning, contact) = released(py, || {
        let scene = scene::scene(&surface, &spec)?;
        if exact {
            scene
                .require_conservative("exact")
                .map_err(|e| e.with_hint("leave out damping, viscoelastic or exact"))?;
        }
        let mut points = trace.then(Vec::new);
        let r = match scene.bearing() {
            Some(_) => bearing_run(&scene, velocity, points.as_mut())?.0,
            None => impact(&scene, velocity, points.as_mut())?,
        };
        let mut row = ImpactRow::new(&scene, &r);
        if exact {
            row = row.with_exact(&gwimpact::exact(&scene, velocity)?);
        }
        let trace = points.map(|p| trace_rows(&scene, velocity, &p));
        // only the elastic law's warning; the plastic work is a column
        let warning = (r.losses.is_none() && r.yield_check.is_significant()).then(|| {
            let w = r.yield_check.warning();
            w.strip_prefix("warning: ").unwrap_or(&w).to_string()
        });
        let contact: Vec<String> = r
            .contact_check
            .warnings()
            .iter()
            .map(|w| w.strip_prefix("warning: ").unwrap_or(w).to_string())
            .collect();
        Ok((with_scene("", &scene, [row]), trace, warning, contact))
    })?;
    let d = Columns::of(&row)?.to_row(py, 0)?;
    if let Some(t) = trace_rows {
        d.set_item("trace", Columns::of(&t)?.into_arrays(py)?)?;
    }
    if let Some(w) = warning {
        warn(py, &py.get_type::<YieldWarning>(), &w)?;
    }
    for w in contact {
        warn(py, &py.get_type::<ValidityWarning>(), &w)?;
    }
    Ok(d)
}

/// The bearing run of `scene` at `velocity` [m/s], as the CLI's simulate
/// runs it: its impact (with the run's summary) and the run.
fn bearing_run(
    scene: &gwimpact::Scene,
    velocity: f64,
    trace: Option<&mut Vec<gwimpact::dynamics::TracePoint>>,
) -> gwimpact::Result<(Impact, gwimpact::dynamics::Run)> {
    let run = walk(scene, velocity, StopRule::Flight, trace)?;
    let r = Impact {
        flight: Some(Flight::of(scene, velocity, &run)),
        ..Impact::of(scene, velocity, &run)
    };
    Ok((r, run))
}

/// The contacts of one air-bearing run (bearing_frequency is needed): the
/// rows of `gwimpact simulate --contacts F.csv` as {column: array}, one
/// entry per stay in the contact zone (times and speeds at its edge, e_k,
/// h_min, peak force, contact time, losses, with the scene's columns). The
/// run is simulate's, so e[0] is its row's e_1.
///
/// surface        a surface name (a row of `surfaces`, or of the built-in
///                Table 1) or a Surface
/// velocity       impact speed towards the disk [m/s]
#[doc = surfaces_keyword!()]
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
#[pyfunction]
#[pyo3(signature = (surface, velocity, *, surfaces = None, **scene))]
fn contacts<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    velocity: f64,
    surfaces: Option<PathBuf>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = scene::spec("contacts", scene, true)?;
    check_speed(Param::Velocity, velocity).map_err(to_py)?;
    let surface = one_surface("contacts", surface, surfaces)?;
    let rows = released(py, || {
        let scene = scene::scene(&surface, &spec)?;
        if scene.bearing().is_none() {
            return Err(Error::invalid(
                Param::BearingFrequency,
                "None",
                "is needed by contacts, which lists a bearing run's contacts",
            ));
        }
        let (_, run) = bearing_run(&scene, velocity, None)?;
        Ok(with_scene(
            "",
            &scene,
            ContactRow::of(&scene, &run.contacts),
        ))
    })?;
    Columns::of(&rows)?.into_arrays(py)
}

/// One impact per speed, in parallel with the GIL released, in input
/// order: the rows of `gwimpact sweep` as {column: array} (float64, int64,
/// bool, or object arrays of str; an empty optional number is NaN), ready
/// for pandas.DataFrame. Ctrl-C stops it (KeyboardInterrupt).
///
/// surface        a surface name, "all" (the surfaces' rows one after the
///                other) or a Surface
/// velocities     the impact speeds [m/s], any 1-D array-like (at most 10^6)
/// engine         "ode" (the integration) or "exact" (the energy solution; no
///                damping or viscoelastic term; its time columns are NaN);
///                "ode"
#[doc = surfaces_keyword!()]
#[doc = progress_keyword!()]
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
#[pyfunction]
#[pyo3(signature = (surface, velocities, *, engine = "ode", surfaces = None, progress = None, **scene))]
fn sweep<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    velocities: &Bound<'py, PyAny>,
    engine: &str,
    surfaces: Option<PathBuf>,
    progress: Option<&Bound<'py, PyAny>>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = scene::spec("sweep", scene, true)?;
    let engine = scene::engine(engine)?;
    let vs = speeds(velocities)?;
    if let Some(w) = speed_slip("velocities", vs.iter().copied().fold(0.0, f64::max)) {
        warn(py, &py.get_type::<InputWarning>(), &w)?;
    }
    let chosen = surfaces_of(surface, surfaces)?;
    let total = (vs.len() * chosen.len()) as u64;
    let mut progress = Progress::from_arg(progress, "sweep", total)?;
    let (columns, warnings) = watched(py, &mut progress, |stop| {
        // every scene is validated (and its law built) before any impact
        let scenes = chosen
            .iter()
            .map(|s| scene::scene(s, &spec))
            .collect::<gwimpact::Result<Vec<_>>>()?;
        // each impact's row goes into the columns as the sweep hands it on
        // (CHUNK impacts at a time), not into a Vec of impacts, then one of rows
        let mut columns = Columns::default();
        let mut warnings = Vec::new();
        for scene in &scenes {
            let (sc, so) = (SceneColumns::new("", scene), SolverColumns::new(scene));
            let mut tally = Tally::default();
            sweep_each(scene, &vs, engine, stop, |r| {
                tally.add(r.velocity, &r.limits());
                columns
                    .push(&(ImpactRow::new(scene, r), &sc, &so))
                    .map_err(|e| Error::Render {
                        message: format!("a sweep row: {e}"),
                    })
            })?;
            for (l, w) in ModelLimit::ALL
                .iter()
                .zip(tally.lines(&scene.surface().name))
            {
                warnings.extend(w.map(|w| (*l, w)));
            }
        }
        Ok((columns, warnings))
    })?;
    let d = columns.into_arrays(py)?;
    for (limit, w) in warnings {
        let category = match limit {
            ModelLimit::Yield => py.get_type::<YieldWarning>(),
            _ => py.get_type::<ValidityWarning>(),
        };
        warn(py, &category, &w)?;
    }
    Ok(d)
}

/// The speeds of a sweep: a 1-D array of float64, each checked as an impact
/// speed, with the CLI's limits on their number.
fn speeds(velocities: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let vs = floats_1d("velocities", "a list or array of speeds in m/s", velocities)?;
    if vs.is_empty() {
        return Err(to_py(Error::invalid(Param::Points, 0, "must be >= 1")));
    }
    if vs.len() > MAX_POINTS {
        return Err(to_py(Error::invalid(
            Param::Points,
            vs.len(),
            &format!("at most {MAX_POINTS} per sweep (split the range)"),
        )));
    }
    for &v in &vs {
        check_speed(Param::Velocity, v).map_err(to_py)?;
    }
    Ok(vs)
}

/// The sticking threshold v_c [m/s] of one surface: the speed where the
/// outcome changes from stuck or captured (below) to rebound (above). A
/// 32-speed geometric scan of [v_lo, v_hi] then bisection in log v until
/// (v_hi - v_lo) / v_hi <= rel_tol. Returns the row of `gwimpact threshold
/// --format csv` (v_crit is NaN unless the search converged; a
/// RuntimeWarning says why).
///
/// surface        a surface name (a row of `surfaces`, or of the built-in
///                Table 1) or a Surface
/// v_lo           the bracket's low end [m/s]; 1e-3
/// v_hi           the bracket's high end [m/s]; 1.0
/// rel_tol        the bracket's relative width at the end (dimensionless); 1e-6
/// engine         "ode" or "exact" (the energy solution; no damping or
///                viscoelastic term) decides each impact; "ode"
///
/// With bearing_frequency, where sticking can be a band of speeds, it is
/// every change of outcome along v_in instead, as the CLI's threshold lists
/// them: {column: array}, one entry per transition (below and above: no
/// contact, flies, stuck or bouncing, with their contacts), and a
/// RuntimeWarning when there is none.
#[doc = surfaces_keyword!()]
#[doc = progress_keyword!()]
#[doc = physics_keywords!()]
#[doc = solver_keywords!()]
#[pyfunction]
#[pyo3(signature = (surface, *, v_lo = 1e-3, v_hi = 1.0, rel_tol = 1e-6, engine = "ode", surfaces = None, progress = None, **scene))]
#[allow(clippy::too_many_arguments)]
fn threshold<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    v_lo: f64,
    v_hi: f64,
    rel_tol: f64,
    engine: &str,
    surfaces: Option<PathBuf>,
    progress: Option<&Bound<'py, PyAny>>,
    scene: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = scene::spec("threshold", scene, true)?;
    let engine = scene::engine(engine)?;
    check(v_lo, v_hi, rel_tol).map_err(to_py)?;
    let surface = one_surface("threshold", surface, surfaces)?;
    if spec.bearing.is_some() {
        // at least the scan's runs (then the bisections of each change)
        let scan = gwimpact::studies::transitions::scan_points(v_lo, v_hi) as u64;
        let mut progress = Progress::from_arg(progress, "threshold", scan)?;
        let (t, rows) = watched(py, &mut progress, |stop| {
            let scene = scene::scene(&surface, &spec)?;
            let t = transitions(&scene, v_lo, v_hi, rel_tol, engine, stop)?;
            let rows = with_scene("", &scene, transition_rows(&surface.name, &t));
            Ok((t, rows))
        })?;
        if t.list.is_empty() {
            let category = py.get_type::<pyo3::exceptions::PyRuntimeWarning>();
            let msg = format!(
                "{}: no change of outcome in [{v_lo}, {v_hi}] m/s ({} over the whole bracket)",
                surface.name, t.first.0
            );
            warn(py, &category, &msg)?;
        }
        return Columns::of(&rows)?.into_arrays(py);
    }
    // the impacts of a converging search: the scan, then one per halving
    let total = gwimpact::studies::threshold::impacts(v_lo, v_hi, rel_tol);
    let mut progress = Progress::from_arg(progress, "threshold", total)?;
    let (t, row) = watched(py, &mut progress, |stop| {
        let scene = scene::scene(&surface, &spec)?;
        let t = threshold_by(&scene, v_lo, v_hi, rel_tol, engine, stop)?;
        let row = with_scene("", &scene, [threshold_row(&surface.name, &t)]);
        Ok((t, row))
    })?;
    if t.termination != Termination::Converged {
        let category = py.get_type::<pyo3::exceptions::PyRuntimeWarning>();
        warn(
            py,
            &category,
            &format!("{}: {}", surface.name, t.termination),
        )?;
    }
    Columns::of(&row)?.to_row(py, 0)
}

/// The paper's quasi-static works against mean separation h = d / sigma
/// (its Figs. 3-6), in units of A_n K sigma: W_d1*, W_d2*, W_d* = W_d1* +
/// W_d2*, W_l* = 2 pi A0 B0 I_1(h), W_r* = W_d* - W_l* and e_paper = W_r* /
/// W_d* (columns wd1, wd2, wd, wl, wr, e): the rows of `gwimpact curves
/// --format csv` as {column: array}.
///
/// surface        a surface name, "all" (the surfaces' rows one after the
///                other) or a Surface
/// h              the separations [sigma] (a number or a 1-D array-like,
///                |h| <= 1000); None: the grid of h_min, h_max, points
/// h_min          the grid's first h [sigma]; -3.0
/// h_max          the grid's last h [sigma]; 3.0
/// points         the grid's number of h (>= 2); 121
#[doc = surfaces_keyword!()]
#[pyfunction]
#[pyo3(signature = (surface, h = None, *, h_min = -3.0, h_max = 3.0, points = 121, surfaces = None))]
fn curves<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    h: Option<&Bound<'py, PyAny>>,
    h_min: f64,
    h_max: f64,
    points: i64,
    surfaces: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let hs = match h {
        Some(h) => {
            let np = py.import("numpy")?;
            let a =
                np.call_method1("atleast_1d", (np.call_method1("asarray", (h, "float64"))?,))?;
            let a = a.cast::<PyArray1<f64>>().map_err(|_| {
                PyValueError::new_err("argument 'h': must be a number or a 1-D list or array")
            })?;
            let hs = a.readonly().as_array().to_vec();
            if hs.is_empty() {
                return Err(to_py(Error::invalid(
                    Param::H,
                    "[]",
                    "empty list (give at least one h)",
                )));
            }
            for &x in &hs {
                check_h(Param::H, x).map_err(to_py)?;
            }
            hs
        }
        None => {
            let points = usize::try_from(points)
                .map_err(|_| to_py(Error::invalid(Param::Points, points, "must be >= 2")))?;
            let hs = separations(h_min, h_max, points).map_err(to_py)?;
            check_h(Param::HMin, h_min).map_err(to_py)?;
            check_h(Param::HMax, h_max).map_err(to_py)?;
            hs
        }
    };
    let chosen = surfaces_of(surface, surfaces)?;
    // sequential (the CLI's is parallel): 121 points of 3 surfaces take ~10 ms
    let rows = detached(py, |_| {
        let curves: Vec<(String, Vec<Works>)> = chosen
            .iter()
            .map(|s| {
                let g = s.groups();
                (s.name.clone(), hs.iter().map(|&h| works(&g, h)).collect())
            })
            .collect();
        Ok(curves_rows(&curves))
    })?;
    Columns::of(&rows)?.into_arrays(py)
}

/// Error of e and h_min against the exact energy solution (with damping or
/// viscoelastic summits, which have none: against Dop853 at rtol 1e-14; the
/// "reference" column says which), against the median wall time of one
/// impact [s] over `repeats` timed runs, for every integrator: dopri5 and
/// dop853 at rtol = atol = 1e-3 ... 1e-13 in half decades, rk4 at steps 4 ...
/// 4e-3 t_s. The rows of `gwimpact work-precision` as {column: array}. A
/// configuration that fails is left out with a RuntimeWarning. It takes the
/// physics keywords only (the integrators are what it varies).
///
/// surface        a surface name (a row of `surfaces`, or of the built-in
///                Table 1) or a Surface
/// velocity       impact speed towards the disk [m/s]
/// repeats        timed runs per configuration (the median is reported); 15
#[doc = surfaces_keyword!()]
#[doc = progress_keyword!()]
#[doc = physics_keywords!()]
#[pyfunction]
#[pyo3(signature = (surface, velocity, *, repeats = 15, surfaces = None, progress = None, **physics))]
#[allow(clippy::too_many_arguments)]
fn work_precision<'py>(
    py: Python<'py>,
    surface: &Bound<'py, PyAny>,
    velocity: f64,
    repeats: i64,
    surfaces: Option<PathBuf>,
    progress: Option<&Bound<'py, PyAny>>,
    physics: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = scene::spec("work_precision", physics, false)?;
    check_speed(Param::Velocity, velocity).map_err(to_py)?;
    let repeats = check_repeats(repeats).map_err(to_py)?;
    let surface = one_surface("work_precision", surface, surfaces)?;
    let spec = gwimpact::SceneSpec {
        solver: SolverSettings::default(),
        ..spec
    };
    let mut progress = Progress::from_arg(progress, "work_precision", configurations_count())?;
    let (points, failures, sc) = watched(py, &mut progress, |stop| {
        let scene = scene::scene(&surface, &spec)?;
        let (points, failures) = measure_by(&scene, velocity, repeats, stop)?;
        Ok((points, failures, SceneColumns::new("", &scene)))
    })?;
    let category = py.get_type::<pyo3::exceptions::PyRuntimeWarning>();
    for f in &failures {
        let text = format!("{} at {:e} left out: {}", f.solver, f.tolerance, f.reason);
        warn(py, &category, &text)?;
    }
    let rows: Vec<_> = points.iter().map(|p| (p, &sc)).collect();
    Columns::of(&rows)?.into_arrays(py)
}

/// Impact dynamics of a slider on an adhesive rough (Greenwood-Williamson)
/// surface: the gwimpact library's studies, with the CLI's flags as keywords
/// (SI units) and its CSV columns as dicts of numpy arrays.
#[pymodule(name = "gwimpact")]
fn gwimpact_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    // NumPy's C API, loaded now: rust-numpy loads it lazily on the first array
    // returned, and a Ctrl-C that lands in that import (slow on a busy machine)
    // made it panic (PanicException) instead of raising KeyboardInterrupt.
    numpy::PyArray1::<f64>::from_vec(py, Vec::new());
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DEFAULTS", scene::defaults(py)?)?;
    m.add("YieldWarning", py.get_type::<YieldWarning>())?;
    m.add("ValidityWarning", py.get_type::<ValidityWarning>())?;
    m.add("InputWarning", py.get_type::<InputWarning>())?;
    m.add_class::<PySurface>()?;
    m.add_function(wrap_pyfunction!(surfaces, m)?)?;
    m.add_function(wrap_pyfunction!(velocities, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(contacts, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(threshold, m)?)?;
    m.add_function(wrap_pyfunction!(curves, m)?)?;
    m.add_function(wrap_pyfunction!(map::map, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(work_precision, m)?)?;
    m.add_function(wrap_pyfunction!(touchdown::touchdown, m)?)?;
    Ok(())
}
