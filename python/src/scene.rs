//! The scene keywords (the CLI's physics and solver flags, in SI units) and
//! the surface argument, turned into library values.
//!
//! ```text
//! keyword        CLI flag            default    unit / meaning
//! mass           --mass              1.6e-6     kg
//! area           --area              1e-8       m^2 (nominal contact area A_n)
//! start_gap      --start-gap         6.5e-9     m (start and rebound gap d0)
//! contact        --contact           "gw"       "gw" (GW ensemble) or "sphere" (one sphere of radius R)
//! asperity       --asperity          "elastic"  "elastic", "kogut-etsion" or "thornton" (sphere only)
//! adhesion       --no-adhesion       True       False drops adhesion and pull-off (as gamma = 0)
//! damping        --damping           None       N s/m (viscous, optional term)
//! preload        --preload           None       N (constant force towards the disk, optional term)
//! viscoelastic   --viscoelastic      None       s (the summits' dissipative constant A, optional;
//!                                               elastic asperities only)
//! max_reversals  --max-reversals     1000       reversals before a run is called captured
//! max_time       --max-time          None       s of simulated time before a run is called captured
//!                                               (None: 1e-3 s or 1e6 time scales t_s, whichever is longer)
//! solver         --solver            "dop853"   "dop853", "dopri5" or "rk4"
//! rtol, atol     --rtol, --atol      1e-12, 1e-14  tolerances (dimensionless h and V)
//! step           --step              0.05       RK4 step in units of t_s
//! accuracy       --accuracy          1e-9       target |e - e_exact|: picks rtol, atol (rtol/atol override)
//! ```
//! Values are checked by the library (`Scene::new`), so messages match the CLI.
//! Scenes are cached by (surface, inputs): a scene owns its force tables
//! (~13 ms to build), so repeated calls on one scene cost only the impacts.

use crate::errors::invalid;
use crate::surface::PySurface;
use gwimpact::dynamics::scene::{
    DEFAULT_AREA, DEFAULT_MASS, DEFAULT_MAX_REVERSALS, DEFAULT_START_GAP,
};
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::error::{Error, Param};
use gwimpact::model::surface::select;
use gwimpact::{Engine, Scene, SceneOptions, SceneSpec, SolverSettings, Surface, load_surfaces};
use pyo3::exceptions::{PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::path::PathBuf;
use std::sync::Mutex;

/// The physics keywords, which every study takes (in the docs' order).
pub const PHYSICS: [&str; 11] = [
    "mass",
    "area",
    "start_gap",
    "contact",
    "asperity",
    "adhesion",
    "damping",
    "preload",
    "viscoelastic",
    "max_reversals",
    "max_time",
];

/// The solver keywords, which the studies that integrate take.
pub const SOLVER: [&str; 5] = ["solver", "rtol", "atol", "step", "accuracy"];

/// The defaults of [`PHYSICS`] and [`SOLVER`], as `gwimpact.DEFAULTS`; a
/// keyword without one is an error (the module does not load).
pub fn defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    let s = SolverSettings::default();
    for name in PHYSICS.iter().chain(&SOLVER) {
        let value = match *name {
            "mass" => DEFAULT_MASS.into_pyobject(py)?.into_any(),
            "area" => DEFAULT_AREA.into_pyobject(py)?.into_any(),
            "start_gap" => DEFAULT_START_GAP.into_pyobject(py)?.into_any(),
            "contact" => "gw".into_pyobject(py)?.into_any(),
            "asperity" => "elastic".into_pyobject(py)?.into_any(),
            "adhesion" => true.into_pyobject(py)?.to_owned().into_any(),
            "damping" | "preload" | "viscoelastic" | "max_time" => py.None().into_bound(py),
            "max_reversals" => DEFAULT_MAX_REVERSALS.into_pyobject(py)?.into_any(),
            "solver" => s.method.to_string().into_pyobject(py)?.into_any(),
            "rtol" => s.rtol.into_pyobject(py)?.into_any(),
            "atol" => s.atol.into_pyobject(py)?.into_any(),
            "step" => s.step.into_pyobject(py)?.into_any(),
            "accuracy" => DEFAULT_ACCURACY.into_pyobject(py)?.into_any(),
            _ => return Err(unhandled(name)),
        };
        d.set_item(name, value)?;
    }
    Ok(d)
}

/// The error of a keyword listed in [`PHYSICS`] or [`SOLVER`] that the code
/// does not handle (a bug: each list entry needs a default and a parser).
fn unhandled(name: &str) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(format!(
        "internal error: keyword '{name}' is listed but not handled (python/src/scene.rs)"
    ))
}

/// `value` as T, or a TypeError naming the keyword.
fn get<'a, 'py, T: FromPyObject<'a, 'py>>(key: &str, value: &'a Bound<'py, PyAny>) -> PyResult<T> {
    value.extract::<T>().map_err(|e| {
        let e: PyErr = e.into();
        PyTypeError::new_err(format!("argument '{key}': {}", e.value(value.py())))
    })
}

/// An optional number: None or a float.
fn optional(key: &str, value: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
    if value.is_none() {
        Ok(None)
    } else {
        get::<f64>(key, value).map(Some)
    }
}

/// The scene inputs of `kwargs` (the physics keywords, and the solver's when
/// `with_solver`), gathered into the library's options, which fill in the
/// defaults and the accuracy's tolerances as the CLI's flags do; `function`
/// names the caller in a TypeError for an unknown keyword.
pub fn spec(
    function: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
    with_solver: bool,
) -> PyResult<SceneSpec> {
    let mut o = SceneOptions::default();
    for (k, v) in kwargs.into_iter().flat_map(|d| d.iter()) {
        let key: String = k.extract()?;
        // only the listed keywords (those of DEFAULTS and the docs)
        if !(PHYSICS.contains(&key.as_str()) || with_solver && SOLVER.contains(&key.as_str())) {
            return Err(PyTypeError::new_err(format!(
                "{function}() got an unexpected keyword argument '{key}'"
            )));
        }
        let number =
            |o: &mut SceneOptions, x: f64| o.set_number(&key, x).map_err(crate::errors::to_py);
        let text =
            |o: &mut SceneOptions, t: String| o.set_text(&key, &t).map_err(crate::errors::to_py);
        match key.as_str() {
            "mass" | "area" | "start_gap" => number(&mut o, get(&key, &v)?)?,
            "damping" | "preload" | "viscoelastic" | "max_time" => {
                if let Some(x) = optional(&key, &v)? {
                    number(&mut o, x)?;
                }
            }
            "contact" | "asperity" => text(&mut o, get(&key, &v)?)?,
            "adhesion" => o.adhesion = Some(get(&key, &v)?),
            "max_reversals" => o.max_reversals = Some(max_reversals(get(&key, &v)?)?),
            "solver" => text(&mut o, get(&key, &v)?)?,
            "rtol" | "atol" | "step" => number(&mut o, get(&key, &v)?)?,
            "accuracy" => {
                if let Some(x) = optional(&key, &v)? {
                    number(&mut o, x)?;
                }
            }
            _ => return Err(unhandled(&key)),
        }
    }
    let spec = o.spec().map_err(crate::errors::to_py)?;
    // a solver keyword the chosen solver does not read: checked, then said;
    // an area or mass far from a slider's: the CLI's warning, with keywords
    if let Some(d) = kwargs {
        spec.solver.check().map_err(crate::errors::to_py)?;
        let py = d.py();
        for (name, value, why) in o.unused() {
            let category = py.get_type::<PyUserWarning>();
            crate::warn(py, &category, &format!("{name} = {value} is unused: {why}"))?;
        }
        for w in spec.slips() {
            let text = gwimpact::error::as_keywords(&w);
            crate::warn(py, &py.get_type::<crate::InputWarning>(), &text)?;
        }
    }
    Ok(spec)
}

/// The `engine` keyword: "ode" (any scene) or "exact" (the energy solution;
/// scenes without damping).
pub fn engine(name: &str) -> PyResult<Engine> {
    match name {
        "ode" => Ok(Engine::Ode),
        "exact" => Ok(Engine::Exact),
        _ => Err(invalid(
            "engine",
            gwimpact::error::one_line(name),
            "must be ode or exact",
        )),
    }
}

/// A reversal limit: values past u32 get the library's message for its range.
fn max_reversals(n: i64) -> PyResult<u32> {
    u32::try_from(n).map_err(|_| {
        crate::errors::to_py(Error::invalid(
            Param::MaxReversals,
            n,
            "must be in [1, 1e9]",
        ))
    })
}

/// The `surface` argument: a name (with `surfaces`, the CSV to look it up in,
/// or the built-in Table 1), "all" where allowed, or a `Surface`.
pub fn surfaces_of(
    surface: &Bound<'_, PyAny>,
    surfaces: Option<PathBuf>,
) -> PyResult<Vec<Surface>> {
    if let Ok(s) = surface.cast::<PySurface>() {
        return Ok(vec![s.get().inner.clone()]);
    }
    let Ok(name) = surface.cast::<PyString>() else {
        return Err(PyTypeError::new_err(format!(
            "argument 'surface': a surface name (str) or a gwimpact.Surface, not {}",
            surface.get_type().name()?
        )));
    };
    let name: String = name.extract()?;
    let name = name.as_str();
    let all = load_surfaces(surfaces.as_deref()).map_err(crate::errors::to_py)?;
    let chosen = select(&all, name).map_err(crate::errors::to_py)?;
    Ok(chosen.into_iter().cloned().collect())
}

/// The one surface of `surface` ("all" is refused: `function` takes one), as
/// the CLI's `simulate` and `work-precision` refuse it.
pub fn one_surface(
    function: &str,
    surface: &Bound<'_, PyAny>,
    surfaces: Option<PathBuf>,
) -> PyResult<Surface> {
    let list = surfaces_of(surface, surfaces.clone())?;
    if list.len() == 1 {
        return Ok(list.into_iter().next().expect("one surface"));
    }
    let all = load_surfaces(surfaces.as_deref()).map_err(crate::errors::to_py)?;
    let known: Vec<&str> = all.iter().map(|s| s.name.as_str()).collect();
    Err(crate::errors::to_py(Error::invalid(
        Param::SurfaceName,
        "all",
        &format!("{function} takes one surface (one of {})", known.join(", ")),
    )))
}

/// Scenes built lately, most recent last.
static SCENES: Mutex<Vec<(SceneSpec, Scene)>> = Mutex::new(Vec::new());

/// Scenes kept (each holds its force tables, about 1 MB).
const CACHED: usize = 16;

/// The scene of `surface` and `spec`: validated by the library, its force law
/// built once and kept for the next call with the same inputs.
pub fn scene(surface: &Surface, spec: &SceneSpec) -> gwimpact::Result<Scene> {
    let lock = || SCENES.lock().unwrap_or_else(|e| e.into_inner());
    let hit = lock()
        .iter()
        .find(|(s, scene)| s == spec && scene.surface() == surface)
        .map(|(_, scene)| scene.clone());
    if let Some(scene) = hit {
        return Ok(scene);
    }
    // built outside the lock: other threads' scenes need not wait for this one
    let scene = Scene::new(surface, spec)?;
    let mut cache = lock();
    if cache.len() >= CACHED {
        cache.remove(0);
    }
    cache.push((spec.clone(), scene.clone()));
    Ok(scene)
}
