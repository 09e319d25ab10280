//! The interface every law implements ([`Law`]), and the names it speaks in:
//! the branch of the force law that acts, the contact geometry, and how the
//! exact engine treats a law. (What a law provides: the documentation of
//! [`super`].)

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
    /// The law is the scene's elastic law (the paper's): no history and no
    /// rate, the potentials E_load, E_unload hold over the whole run, and the
    /// engine reads the elastic law's energy tables
    /// ([`Energy`](super::Energy), built from the GW integrals, not from the
    /// force tables; `Scene::energy`). A law of its own force may not answer
    /// this: its potentials are not those tables.
    ElasticPotentials,
    /// The force depends on the deepest approach, which changes only at
    /// reversals: each stroke has a potential, and the engine marches its work
    /// integral, cut at the law's [`Law::kinks`].
    Strokes,
    /// The force depends on the speed (the law is rate-dependent: the one
    /// place this is said): there is no potential, and the exact engine
    /// refuses the scene, with this reason completing "which does not apply
    /// to ..." (e.g. "viscoelastic summits (their force depends on the speed)").
    RateDependent(&'static str),
}

/// The scales of a law that the engines set their thresholds by
/// (dimensionless: forces in F_s, energies in F_s sigma).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawScales {
    /// the largest attractive force (the adhesion's or the pull-off hold's
    /// coefficient), 0 without adhesion: 1e-9 of it (or of a constant force
    /// beside it) is the rest threshold of a damped slider's h''
    pub attraction: f64,
    /// the repulsive force's coefficient (the Hertz term's): the rest
    /// threshold's scale when nothing attracts
    pub repulsion: f64,
    /// a bound on the energy the attraction can give the slider on its way
    /// into contact (twice the adhesive well's depth; 0 without adhesion):
    /// the speed bound V_max^2 = V_in^2 + 2 (this + the terms' energy) sets the
    /// free-flight step cap and the viscous work's offset
    pub well: f64,
    /// true when the unloading branch differs from the loading one (a
    /// pull-off hold): e_energy's W_r and the pull-off work are then computed
    pub pull_off: bool,
}

/// The force law of a scene (module documentation).
pub trait Law: std::fmt::Debug + Send + Sync {
    /// The contact geometry.
    fn contact(&self) -> Contact;

    /// The scales the engines set thresholds by ([`LawScales`]).
    fn scales(&self) -> LawScales;

    /// f(h, v; branch, deepest): the force at mean separation `h` moving at
    /// `v` = dh/dtau on `branch`, after the deepest approach `deepest`
    /// (`f64::INFINITY` before any contact; a law without history ignores it,
    /// a rate-independent one ignores `v`).
    fn force(&self, h: f64, v: f64, branch: Branch, deepest: f64) -> f64;

    /// [`Law::force`] and the power its rate-dependent part takes from the
    /// slider, D = (f(h, 0) - f(h, v)) v >= 0 (0 for a rate-independent law,
    /// the default): the integrator carries the integral of D as a state,
    /// the viscous work, and checks each step's energy with it.
    #[inline]
    fn force_and_loss(&self, h: f64, v: f64, branch: Branch, deepest: f64) -> (f64, f64) {
        (self.force(h, v, branch, deepest), 0.0)
    }

    /// How many times the default budget of steps a stroke may take
    /// (`integrator::MIN_STEPS_PER_STROKE`): 1, or more for a law whose own
    /// time scale makes the explicit integrator's stable step short (an
    /// overdamped summit creeps over ~a time scales with steps of ~1/a).
    fn step_budget(&self) -> f64 {
        1.0
    }

    /// integral_a^b f(h, 0; branch, deepest) dh (a <= b) along a stroke that
    /// follows the history `deepest`, or the virgin curve (deepest = h at
    /// every h) for `None`: the work of the rate-free force.
    fn work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> f64;

    /// [`Law::work`] over one integrator step from `a` to `b`, where it is
    /// exact and cheap (read off tables or a closed form, no quadrature):
    /// the integrator checks each step's energy against it (for a
    /// rate-dependent law with the viscous work it carries). `None` where it
    /// is not (the step goes unchecked).
    fn step_work(&self, _a: f64, _b: f64, _branch: Branch, _deepest: Option<f64>) -> Option<f64> {
        None
    }

    /// Where a step must end after the deepest approach `deepest`, because the
    /// force has a kink or a jump there that the integrator would step over
    /// (the sphere's contact edge); `None` where the force is smooth enough.
    fn edge(&self, _deepest: f64) -> Option<f64> {
        None
    }

    /// Where a stroke on `branch` that starts at `h` must cut its step: the
    /// law's [`Law::edge`] (the default), or for a force with more than one
    /// jump on a branch (the sphere's unloading with the meniscus: the contact
    /// edge, then the film's edge), the next one the stroke meets.
    fn edge_ahead(&self, _branch: Branch, _h: f64, deepest: f64) -> Option<f64> {
        self.edge(deepest)
    }

    /// Every point where the force is not smooth in h after the deepest
    /// approach `deepest` (`f64::INFINITY` before contact), where the exact
    /// march cuts its steps.
    fn kinks(&self, _deepest: f64) -> Vec<f64> {
        Vec::new()
    }

    /// How the exact engine solves an impact under this law (and whether
    /// the law is rate-dependent: [`ExactMethod::RateDependent`]).
    fn exact(&self) -> ExactMethod;

    /// True when summits yield: the force depends on the deepest approach and
    /// the first bounce's plastic work is reported.
    fn yields(&self) -> bool {
        false
    }

    /// The deepest approach \[sigma\] down to which the law's force and works
    /// are what it promises (`f64::NEG_INFINITY`, the default: everywhere);
    /// an impact that goes deeper is refused (`dynamics::impact`).
    fn reach(&self) -> f64 {
        f64::NEG_INFINITY
    }
}

impl dyn Law + '_ {
    /// True when the force depends on the speed ([`ExactMethod::RateDependent`]):
    /// its losses are the `viscous_work`, and the exact engine refuses it.
    pub fn rate_dependent(&self) -> bool {
        matches!(self.exact(), ExactMethod::RateDependent(_))
    }
}
