//! The force on the slider, one module per asperity law behind one interface
//! ([`Law`]), in units of the scene's force scale F_s (positive repulsive) and
//! of sigma (docs/MODEL.md sections 4, 10 and 11).
//!
//! ```text
//! f(h, v; branch, h_m)    h the mean separation, v = dh/dtau, branch Load (approaching)
//!                         or Unload (separating), h_m the deepest approach so far
//! elastic.rs     the paper's law: f_load = A0 R0^-1/2 I_1.5 - (8/3) pi A0 B0 G,
//!                f_unload = f_load - 2 pi A0 B0 I_0 (GW tables), or the sphere's closed form
//! potential.rs   its potentials E_load, E_unload: the exact engine's own tables
//! plastic/       elastic-plastic summits (Kogut-Etsion, Thornton): the sphere's force, and
//!                the GW force as the elastic tables plus a correction over the yielded
//!                summits (correction.rs by quadrature, table.rs tabulated)
//! ```
//!
//! # What a law provides
//!
//! A law is one type implementing [`Law`]; [`law_of`] is the one place a
//! scene's law is chosen. The engines and the outputs ask the law, never which
//! law it is:
//!
//! - **its force by branch and history** ([`Law::force`]): what the integrator's
//!   right-hand side, the stick rule at each reversal, the traces and the figures
//!   evaluate; it may depend on the speed v (a rate-dependent law);
//! - **its works** ([`Law::work`]): the integral of the rate-free force along a
//!   stroke, exact where the law is tabulated, for e_energy and the first
//!   bounce's losses;
//! - **where it is not smooth** ([`Law::edge`], [`Law::kinks`]): the sphere's
//!   contact edge, where an ODE step is cut, and the points where the exact
//!   march must cut its steps;
//! - **whether the exact engine applies, and how** ([`Law::exact`]): by the
//!   potentials of a law without history, stroke by stroke for a law whose
//!   history changes only at reversals, or not at all for a rate-dependent one;
//! - **what it writes** ([`Law::yields`]): a law that yields reports the first
//!   bounce's plastic work (the `plastic_work` column and the note on stderr),
//!   computed from its works by `dynamics::impact`.
//!
//! Adding a law: a module here with a type that implements [`Law`], and one arm
//! in [`law_of`] (the option that selects it reaches it through `SceneSpec`).

pub mod elastic;
pub mod plastic;
pub mod potential;

pub use elastic::Elastic;
pub use plastic::{PlasticLaw, YIELD_TAIL};
pub use potential::Energy;

use super::coefficients::Coefficients;
use super::summit::{Asperity, Plastic};
use super::surface::Surface;
use std::sync::Arc;

/// Which branch of the force law acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// approaching (v < 0): f_load
    Load,
    /// separating (v > 0): f_unload = f_load - P
    Unload,
}

impl std::fmt::Display for Branch {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Branch::Load => "load",
            Branch::Unload => "unload",
        })
    }
}

/// The contact geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Greenwood-Williamson ensemble of asperities.
    Gw,
    /// One smooth sphere of the surface's summit radius R.
    Sphere,
}

impl std::fmt::Display for Contact {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Contact::Gw => "gw",
            Contact::Sphere => "sphere",
        })
    }
}

/// How the exact energy solution treats a law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExactMethod {
    /// No history and no rate: the potentials E_load, E_unload hold over the
    /// whole run, and the engine reads its own tables of them
    /// ([`Energy`], built from the GW integrals, not from the force tables).
    Potentials,
    /// The force depends on the deepest approach, which changes only at
    /// reversals: each stroke has a potential, and the engine marches its work
    /// integral, cut at the law's [`Law::kinks`].
    Strokes,
    /// The force depends on the speed: there is no potential, and the exact
    /// engine refuses the scene.
    Refused,
}

/// The force law of a scene (module documentation).
pub trait Law: std::fmt::Debug + Send + Sync {
    /// The contact geometry.
    fn contact(&self) -> Contact;

    /// The coefficients of the force's terms.
    fn coefficients(&self) -> &Coefficients;

    /// f(h, v; branch, deepest): the force at mean separation `h` moving at
    /// `v` = dh/dtau on `branch`, after the deepest approach `deepest`
    /// (`f64::INFINITY` before any contact; a law without history ignores it,
    /// a rate-independent one ignores `v`).
    fn force(&self, h: f64, v: f64, branch: Branch, deepest: f64) -> f64;

    /// integral_a^b f(h, 0; branch, deepest) dh (a <= b) along a stroke that
    /// follows the history `deepest`, or the virgin curve (deepest = h at
    /// every h) for `None`: the work of the rate-free force.
    fn work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> f64;

    /// Where a step must end after the deepest approach `deepest`, because the
    /// force has a kink or a jump there that the integrator would step over
    /// (the sphere's contact edge); `None` where the force is smooth enough.
    fn edge(&self, _deepest: f64) -> Option<f64> {
        None
    }

    /// Every point where the force is not smooth in h after the deepest
    /// approach `deepest` (`f64::INFINITY` before contact), where the exact
    /// march cuts its steps.
    fn kinks(&self, _deepest: f64) -> Vec<f64> {
        Vec::new()
    }

    /// How the exact engine solves an impact under this law.
    fn exact(&self) -> ExactMethod;

    /// True when summits yield: the force depends on the deepest approach and
    /// the first bounce's plastic work is reported.
    fn yields(&self) -> bool {
        false
    }
}

/// The law a scene's asperities obey (the one place a law is chosen): the
/// elastic law `elastic` itself, or its yielding variant for `surface`.
pub fn law_of(asperity: Asperity, surface: &Surface, elastic: Arc<Elastic>) -> Arc<dyn Law> {
    match Plastic::new(asperity, surface) {
        None => elastic,
        Some(summit) => Arc::new(PlasticLaw::new(elastic, summit)),
    }
}
