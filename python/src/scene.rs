//! The scene keywords (the CLI's physics and solver flags, in SI units) and
//! the surface argument, turned into library values.
//!
//! ```text
//! keyword        CLI flag            default    unit / meaning
//! mass           --mass              1.6e-6     kg
//! area           --area              1e-8       m^2 (nominal contact area A_n)
//! start_gap      --start-gap         6.5e-9     m (start and rebound gap d0)
//! start_gap_sigma --start-gap-sigma  None       d0 in units of the surface's sigma (instead of start_gap)
//! contact        --contact           "gw"       "gw" (GW ensemble) or "sphere" (one sphere of radius R)
//! asperity       --asperity          "elastic"  "elastic", "kogut-etsion" or "thornton" (sphere only)
//! adhesion       --no-adhesion       True       False drops gamma's adhesion and pull-off (as gamma = 0; not the meniscus)
//! meniscus       --meniscus          False      the lubricant meniscus (needs the surface's t)
//! lubricant_tension --lubricant-tension None   N/m, the meniscus's gamma_L (None: 0.024; with meniscus only)
//! contact_angle  --contact-angle     None       deg, the meniscus's theta in [0, 90) (None: 0)
//! mobile_fraction --mobile-fraction  None       the film's mobile part (None: 1)
//! damping        --damping           None       N s/m (viscous, optional term)
//! preload        --preload           None       N (constant force towards the disk, optional term)
//! viscoelastic   --viscoelastic      None       s (the summits' dissipative constant A, optional;
//!                                               elastic asperities only)
//! bearing_frequency --bearing-frequency None   Hz, the air bearing (each run through its contacts; fit refuses it)
//! bearing_damping --bearing-damping  None       its damping ratio in [0, 1) (None: 0.05)
//! bearing_load   --bearing-load      None       N, its load (stiffening form; None: linear)
//! bearing_exponent --bearing-exponent None      its stiffening exponent (None: 1; with a load only)
//! horizon        --horizon           None       s, the end of a bearing run (None: 100 periods or max_time)
//! max_reversals  --max-reversals     1000       reversals before a run is called captured
//! max_time       --max-time          None       s of simulated time before a run is called captured
//!                                               (None: 1e-3 s or 1e6 time scales t_s, whichever is longer)
//! solver         --solver            "dop853"   "dop853", "dopri5" or "rk4"
//! rtol, atol     --rtol, --atol      1e-12, 1e-14  tolerances (dimensionless h and V)
//! step           --step              0.05       RK4 step in units of t_s
//! accuracy       --accuracy          1e-9       target |e - e_exact|: picks rtol, atol (rtol/atol override)
//! ```
//! The keywords, their kinds and defaults are the library's table
//! (`gwimpact::dynamics::params::SCENE_PARAMS`); values are checked by the
//! library (`Scene::new`), so messages match the CLI.
//! Scenes are cached by (surface, inputs): a scene owns its force tables
//! (~13 ms to build), so repeated calls on one scene cost only the impacts.

use crate::errors::invalid;
use crate::surface::PySurface;
use gwimpact::dynamics::options::Value;
use gwimpact::dynamics::params::{Group, SCENE_PARAMS, SceneParam, by_key};
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::error::{Error, Naming, Param};
use gwimpact::model::surface::select;
use gwimpact::{Engine, Scene, SceneOptions, SceneSpec, Surface, load_surfaces};
use pyo3::exceptions::{PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::path::PathBuf;
use std::sync::Mutex;

/// The keywords of `group`: the keys of its entries in the library's table
/// (`gwimpact::dynamics::params`), in the docs' order. Physics keywords every
/// study takes; solver keywords the studies that integrate.
fn keywords(group: Group) -> impl Iterator<Item = &'static SceneParam> {
    SCENE_PARAMS.iter().filter(move |p| p.group == group)
}

/// The defaults of every scene keyword, as `gwimpact.DEFAULTS`: the library's
/// own (`SceneSpec::default`, the default accuracy), None where absent is the
/// default.
pub fn defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    let mut o = SceneOptions {
        accuracy: Some(DEFAULT_ACCURACY),
        ..SceneOptions::from(&SceneSpec::default())
    };
    let spec = SceneSpec::default();
    for p in keywords(Group::Physics).chain(keywords(Group::Solver)) {
        let value = match p.value() {
            Value::Number(field) => (*field(&mut o)).into_pyobject(py)?.into_any(),
            Value::Count(field) => (*field(&mut o)).into_pyobject(py)?.into_any(),
            Value::Switch(field) => (*field(&mut o)).into_pyobject(py)?.into_any(),
            Value::Name(_) => match p.param {
                Param::Contact => spec.contact.to_string(),
                Param::Asperity => spec.asperity.to_string(),
                Param::Solver => spec.solver.method.to_string(),
                other => return Err(unhandled(&format!("{other:?}"))),
            }
            .into_pyobject(py)?
            .into_any(),
        };
        d.set_item(p.key, value)?;
    }
    Ok(d)
}

/// The error of a named keyword whose default this module does not know (a
/// bug: a new name in the table needs its default here).
fn unhandled(name: &str) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(format!(
        "internal error: keyword '{name}' has no default (python/src/scene.rs)"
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
        // only the table's keywords (those of DEFAULTS and the docs)
        let Some(p) = by_key(&key).filter(|p| p.group == Group::Physics || with_solver) else {
            return Err(PyTypeError::new_err(format!(
                "{function}() got an unexpected keyword argument '{key}'"
            )));
        };
        match p.value() {
            Value::Number(field) => {
                *field(&mut o) = if p.optional {
                    optional(&key, &v)?
                } else {
                    Some(get(&key, &v)?)
                }
            }
            Value::Count(field) => *field(&mut o) = Some(max_reversals(get(&key, &v)?)?),
            Value::Switch(field) => *field(&mut o) = Some(get(&key, &v)?),
            Value::Name(_) => o
                .set_text(&key, &get::<String>(&key, &v)?)
                .map_err(crate::errors::to_py)?,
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
        for w in spec.slips(Naming::Keywords) {
            crate::warn(py, &py.get_type::<crate::InputWarning>(), &w)?;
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
