//! The columns that say what a scene is, beside every row of its results.

use crate::dynamics::{Method, Scene, SceneSpec, SolverSettings};
use crate::model::Contact;
use serde::Serialize;

/// What a scene is, beside every row of its results (each field's doc comment
/// is its column's entry in docs/columns.md).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SceneColumns {
    /// the scene's name in the scenes table (empty for a scene given by flags)
    pub scene: String,
    /// `gw` (the GW ensemble) or `sphere` (one smooth sphere)
    pub contact: String,
    /// the asperities' law: `elastic` (the paper's Hertz law), `kogut-etsion` or `thornton`
    pub asperity: String,
    /// adhesion and pull-off on (`false` with `--no-adhesion` or gamma = 0)
    pub adhesion: bool,
    /// slider mass \[kg\]
    pub mass: f64,
    /// nominal contact area A_n [m^2] (GW only; empty for the sphere)
    pub area: Option<f64>,
    /// start (and rebound) gap d0 \[m\]
    pub start_gap: f64,
    /// the meniscus's liquid surface tension gamma_L [N/m] (`--meniscus` only,
    /// as are the next two; no column without it)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lubricant_tension: Option<f64>,
    /// the meniscus's contact angle theta \[deg\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_angle: Option<f64>,
    /// the film's mobile fraction phi_m \[1\] (t_m = phi_m t)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mobile_fraction: Option<f64>,
    /// the air bearing's heave frequency f_b \[Hz\] (`--bearing-frequency`
    /// only, as is the next; no column without it)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing_frequency: Option<f64>,
    /// the bearing's damping ratio zeta_b \[1\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing_damping: Option<f64>,
    /// the bearing's load P_b \[N\] (the stiffening form's, `--bearing-load`
    /// only, as is the next)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing_load: Option<f64>,
    /// the stiffening exponent n_b \[1\]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing_exponent: Option<f64>,
    /// viscous damping c [N s/m]; empty when the term is absent
    pub damping: Option<f64>,
    /// constant force towards the disk \[N\]; empty when absent
    pub preload: Option<f64>,
    /// the summits' dissipative constant A \[s\] (viscoelastic summits); empty when absent
    pub viscoelastic: Option<f64>,
    /// the time limit the run had \[s\] (default: 1e-3 s or 1e6 t_s, whichever is
    /// longer; NaN in a map row whose scene is invalid)
    pub max_time: f64,
    /// the reversal limit (then `captured`)
    pub max_reversals: u32,
}

impl SceneColumns {
    /// The columns of `scene`, named `name` (empty for a scene given by flags).
    pub fn new(name: &str, scene: &Scene) -> SceneColumns {
        SceneColumns::of(name, scene.spec(), scene.max_time())
    }

    /// The columns of the inputs `spec` with the time limit `max_time` \[s\]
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
            lubricant_tension: spec.meniscus.map(|m| m.tension),
            contact_angle: spec.meniscus.map(|m| m.angle),
            mobile_fraction: spec.meniscus.map(|m| m.mobile_fraction),
            damping: spec.terms.damping,
            preload: spec.terms.preload,
            viscoelastic: spec.terms.viscoelastic,
            bearing_frequency: spec.bearing.map(|b| b.frequency),
            bearing_damping: spec.bearing.map(|b| b.damping_ratio),
            bearing_load: spec.bearing.and_then(|b| b.load),
            bearing_exponent: spec.bearing.and_then(|b| b.load.map(|_| b.exponent)),
            max_time,
            max_reversals: spec.max_reversals,
        }
    }
}

/// The integrator a row was computed with.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SolverColumns {
    /// the integrator: `dop853`, `dopri5` or `rk4`
    pub solver: String,
    /// relative tolerance \[1\] (adaptive methods)
    pub rtol: f64,
    /// absolute tolerance \[1\] on the dimensionless h and V (adaptive methods)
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
