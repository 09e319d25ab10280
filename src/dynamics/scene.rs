//! A validated impact scene (SI in, dimensionless out) that owns its force law.
//!
//! ```text
//! m d'' = F_s f(h, branch) - F_p - c d'          (docs/MODEL.md section 4)
//! t_s = sqrt(m sigma / F_s),  v_s = sigma / t_s,  tau = t / t_s,  V = v / v_s
//! h'' = f(h, branch) - p - c_d h',   p = F_p / F_s,  c_d = c v_s / F_s
//! F_s = A_n K (GW ensemble), K sqrt(R) sigma^1.5 (smooth sphere)
//! ```
//! F_p (preload, towards the disk) and c (viscous damping) are optional scene
//! terms; absent terms are never evaluated. Defaults (docs/MODEL.md section 9) are
//! assumptions, printed with every table output.
//!
//! [`SceneSpec`] holds the raw inputs (no impact speed: that is an argument of
//! each impact); [`Scene::new`] validates them once against a surface and
//! builds the force law, so a scene and its law cannot be mismatched and a
//! sweep over speeds never re-validates.

use super::bearing::{Bearing, BearingSpec, DEFAULT_HORIZON_PERIODS, MAX_HORIZON_PERIODS};
use super::solver::SolverSettings;
use super::terms::{Damper, ExactTerm, Preload, SceneTerm};
use crate::error::{Error, Message, Naming, Param, Result, in_range, positive, show};
use crate::model::force::law_of;
use crate::model::gw;
use crate::model::meniscus::{Hold, Meniscus};
use crate::model::quasi_static::{self, PaperTable};
use crate::model::summit::Adhesion;
use crate::model::validity;
use crate::model::{Asperity, Coefficients, Contact, Elastic, Energy, ExactMethod, Law, Surface};
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

/// Default slider mass \[kg\] (a pico slider).
pub const DEFAULT_MASS: f64 = 1.6e-6;
/// Default nominal contact area [m^2] (a 100 um square pad).
pub const DEFAULT_AREA: f64 = 1e-8;
/// Default start gap \[m\] (flying height for 1 Tbit/in^2).
pub const DEFAULT_START_GAP: f64 = 6.5e-9;
/// Default limit on reversals before a run is called captured.
pub const DEFAULT_MAX_REVERSALS: u32 = 1000;
/// Default limit on simulated time \[s\], unless [`DEFAULT_MAX_TIME_TS`] time
/// scales are longer.
pub const DEFAULT_MAX_TIME: f64 = 1e-3;
/// The default limit on simulated time in units of the scene's t_s: a slow
/// rebound just above v_c lasts thousands of t_s, so the limit follows the
/// scene's own time scale (docs/MODEL.md section 9). 1e-3 s is 1.9e6 t_s for
/// the default GW scene, but only ~60 t_s for the sphere (t_s ~ 1.6e-5 s).
pub const DEFAULT_MAX_TIME_TS: f64 = 1e6;
/// The longest time limit accepted \[s\].
pub const MAX_MAX_TIME: f64 = 1e4;
/// A start gap is "inside contact" when more than this fraction of summits touch.
pub const MAX_START_CONTACT_FRACTION: f64 = 1e-3;
/// The h0 at which that fraction touches: I_0(h) = 1e-3 (pinned by a test below).
pub const MIN_START_H0: f64 = 3.090232306167813;
/// The fastest impact accepted [m/s]: far past the model's elastic range (a few
/// m/s), and where the integrator still resolves the stroke.
pub const MAX_VELOCITY: f64 = 1e3;

/// Checks an impact speed: finite, > 0 and at most [`MAX_VELOCITY`].
pub fn check_speed(param: Param, v: f64) -> Result<f64> {
    positive(param, v)?;
    if v > MAX_VELOCITY {
        return Err(Error::invalid(
            param,
            show(v),
            &format!("at most {MAX_VELOCITY} m/s (an impact speed of the head on the disk)"),
        ));
    }
    Ok(v)
}

/// Checks `value` of the numeric input `param` against the range of its
/// entry in [`SCENE_PARAMS`](super::params::SCENE_PARAMS): wide enough for any
/// slider and pad, narrow enough that the dimensionless scene stays
/// representable. [`SceneSpec::check`] holds the inputs to it, and a map's
/// axes their values.
pub fn check_input(param: Param, value: f64) -> Result<f64> {
    super::params::of(param)
        .expect("a numeric scene input")
        .check(value)
}

/// Optional physics terms.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Terms {
    /// viscous damping c [N s/m] (rate-dependent: no exact solution)
    pub damping: Option<f64>,
    /// constant force towards the disk \[N\]
    pub preload: Option<f64>,
    /// the summits' viscoelastic dissipative constant A \[s\] (rate-dependent:
    /// no exact solution; docs/MODEL.md section 12)
    pub viscoelastic: Option<f64>,
}

/// Scene inputs before validation, in SI units; `Default` gives the defaults of docs/MODEL.md section 9.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneSpec {
    /// slider mass \[kg\]
    pub mass: f64,
    /// nominal contact area [m^2]
    pub area: f64,
    /// start (and rebound) gap d0 \[m\] (unused when `start_gap_sigma` is given)
    pub start_gap: f64,
    /// the start gap in units of the surface's sigma: d0 = N sigma on each
    /// surface the scene meets ([`SceneSpec::start_gap_on`])
    pub start_gap_sigma: Option<f64>,
    /// contact geometry
    pub contact: Contact,
    /// the asperities' (or the sphere's) law: elastic (the paper's), or yielding
    pub asperity: Asperity,
    /// false drops the adhesion and the pull-off (as gamma = 0); not the meniscus
    pub adhesion: bool,
    /// the lubricant meniscus (docs/MODEL.md section 13; it reads the
    /// surface's t); `None`: no meniscus
    pub meniscus: Option<Meniscus>,
    /// optional terms
    pub terms: Terms,
    /// integrator settings
    pub solver: SolverSettings,
    /// reversals before a run is called captured
    pub max_reversals: u32,
    /// limit on simulated time \[s\]; `None`: [`DEFAULT_MAX_TIME`] or
    /// [`DEFAULT_MAX_TIME_TS`] t_s, whichever is longer
    pub max_time: Option<f64>,
    /// the air bearing (docs/MODEL.md section 14); `None`: none, and nothing
    /// of it runs
    pub bearing: Option<BearingSpec>,
    /// the end of a bearing run \[s\]; `None`: the longer of
    /// [`DEFAULT_HORIZON_PERIODS`] bearing periods and the time limit (read
    /// with the bearing only: it is then the scene's time limit,
    /// [`Scene::max_time`])
    pub horizon: Option<f64>,
}

impl Default for SceneSpec {
    fn default() -> Self {
        SceneSpec {
            mass: DEFAULT_MASS,
            area: DEFAULT_AREA,
            start_gap: DEFAULT_START_GAP,
            start_gap_sigma: None,
            contact: Contact::Gw,
            asperity: Asperity::Elastic,
            adhesion: true,
            meniscus: None,
            terms: Terms::default(),
            solver: SolverSettings::default(),
            max_reversals: DEFAULT_MAX_REVERSALS,
            max_time: None,
            bearing: None,
            horizon: None,
        }
    }
}

impl SceneSpec {
    /// The warnings of an area or mass far from a slider's, naming the likely
    /// unit slip (docs/MODEL.md section 8; the area only for the GW
    /// ensemble, which uses it; invalid values are left to [`SceneSpec::check`]),
    /// the inputs spelled as `naming` says (the front end's flags or keywords).
    pub fn slips(&self, naming: Naming) -> Vec<String> {
        let valid = |x: f64| x.is_finite() && x > 0.0;
        let area = (self.contact == Contact::Gw && valid(self.area))
            .then(|| validity::area_slip(&Param::Area.spelled(naming), self.area))
            .flatten();
        let mass = valid(self.mass)
            .then(|| validity::mass_slip(&Param::Mass.spelled(naming), self.mass))
            .flatten();
        area.into_iter().chain(mass).collect()
    }

    /// The start gap d0 on `surface` \[m\]: N sigma when given in sigma, else
    /// `start_gap`.
    pub fn start_gap_on(&self, surface: &Surface) -> f64 {
        self.start_gap_sigma
            .map_or(self.start_gap, |n| n * surface.sigma)
    }

    /// Checks the inputs against `surface` (what [`Scene::new`] refuses), without
    /// building anything.
    pub fn check(&self, surface: &Surface) -> Result<()> {
        surface.validate()?;
        check_input(Param::Mass, self.mass)?;
        check_input(Param::Area, self.area)?;
        match self.start_gap_sigma {
            None => {
                check_input(Param::StartGap, self.start_gap)?;
            }
            Some(n) => {
                check_input(Param::StartGapSigma, n)?;
                let d0 = n * surface.sigma;
                check_input(Param::StartGap, d0).map_err(|e| {
                    Error::invalid_because(
                        Param::StartGapSigma,
                        show(n),
                        Message::from(format!("gives a start gap of {d0:.3e} m: "))
                            .append(e.reason()),
                    )
                })?;
            }
        }
        if let Some(t) = self.max_time {
            positive(Param::MaxTime, t)?;
            in_range(Param::MaxTime, t, 0.0, MAX_MAX_TIME)?;
        }
        if !(1..=1_000_000_000).contains(&self.max_reversals) {
            return Err(Error::invalid(
                Param::MaxReversals,
                self.max_reversals,
                "must be in [1, 1e9]",
            ));
        }
        self.solver.check()?;
        if let Some(c) = self.terms.damping {
            check_input(Param::Damping, c)?;
        }
        if let Some(p) = self.terms.preload {
            check_input(Param::Preload, p)?;
        }
        if let Some(a) = self.terms.viscoelastic {
            check_input(Param::Viscoelastic, a)?;
            if a != 0.0 && self.asperity != Asperity::Elastic {
                return Err(Error::invalid(
                    Param::Viscoelastic,
                    show(a),
                    &format!(
                        "is for elastic summits: viscoelastic and {} summits are not combined in this model",
                        self.asperity
                    ),
                ));
            }
        }
        if let Some(m) = &self.meniscus {
            self.check_meniscus(m, surface)?;
        }
        if let Some(b) = &self.bearing {
            self.check_bearing(b, surface)?;
        }
        if self.contact == Contact::Gw {
            // (any positive gap is outside the sphere's contact)
            self.check_start_outside_contact(surface)?;
            if self.asperity == Asperity::Thornton {
                return Err(Error::invalid_because(
                    Param::Asperity,
                    self.asperity,
                    Message::from("is the single sphere's law: use ")
                        .param(Param::Contact)
                        .then(" sphere, or kogut-etsion for the GW ensemble"),
                ));
            }
        }
        Ok(())
    }

    /// Refuses a meniscus the model does not have: its constants out of
    /// range (tension >= 0, angle in [0, 90) degrees, mobile fraction in [0,
    /// 1]), a surface without a film (t = 0, as a surfaces CSV without its t
    /// column gives), and elastic-plastic summits (the meniscus would act on
    /// the gap to the flattened tip, which this model does not follow).
    fn check_meniscus(&self, m: &Meniscus, surface: &Surface) -> Result<()> {
        check_input(Param::LubricantTension, m.tension)?;
        check_input(Param::ContactAngle, m.angle)?;
        check_input(Param::MobileFraction, m.mobile_fraction)?;
        if surface.t <= 0.0 {
            return Err(Error::invalid(
                Param::Meniscus,
                "on",
                &format!(
                    "needs the surface's lubricant thickness t, and {} has t = 0 (a surfaces CSV without a t column gives 0)",
                    surface.name
                ),
            ));
        }
        if self.asperity != Asperity::Elastic {
            return Err(Error::invalid(
                Param::Meniscus,
                "on",
                &format!(
                    "is for elastic (or viscoelastic) summits: the meniscus and {} summits are not combined in this model",
                    self.asperity
                ),
            ));
        }
        Ok(())
    }

    /// Refuses a bearing the model does not have: a frequency <= 0, a
    /// damping ratio outside [0, 1), a load or exponent <= 0, a stiffening
    /// form whose H = n P_b / k_b does not exceed d_f (its force would be
    /// undefined before the disk), and a horizon past
    /// [`MAX_HORIZON_PERIODS`] periods. (A start gap inside the contact
    /// zone is refused for every scene: [`SceneSpec::check`].)
    fn check_bearing(&self, b: &BearingSpec, surface: &Surface) -> Result<()> {
        check_input(Param::BearingFrequency, b.frequency)?;
        check_input(Param::BearingDamping, b.damping_ratio)?;
        if let Some(p) = b.load {
            check_input(Param::BearingLoad, p)?;
            check_input(Param::BearingExponent, b.exponent)?;
            let reach = b.reach(self.mass).unwrap_or(f64::NAN);
            let d_f = self.start_gap_on(surface);
            if reach <= d_f {
                return Err(Error::invalid(
                    Param::BearingLoad,
                    show(p),
                    &format!(
                        "gives H = n P_b / k_b = {reach:.3e} m, not above the flying height d_f = {d_f:.3e} m (the stiffening force is undefined at d = d_f - H): a larger load, exponent or a lower frequency"
                    ),
                ));
            }
        }
        if let Some(t) = self.horizon {
            positive(Param::Horizon, t)?;
            let periods = t / b.period();
            if periods > MAX_HORIZON_PERIODS {
                return Err(Error::invalid(
                    Param::Horizon,
                    show(t),
                    &format!(
                        "is {periods:.3e} bearing periods, more than the {MAX_HORIZON_PERIODS:.0e} a run may take (at most {} s at {} Hz)",
                        show(MAX_HORIZON_PERIODS * b.period()),
                        show(b.frequency)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// What differs from [`SceneSpec::default`], in words and SI units
    /// (e.g. "damping 1 N s/m"), for titles and summaries; empty for the defaults.
    pub fn differences(&self) -> Vec<String> {
        let d = SceneSpec::default();
        let mut out = Vec::new();
        let mut number = |name: &str, v: f64, default: f64, unit: &str| {
            if v != default {
                out.push(format!("{name} {} {unit}", show(v)));
            }
        };
        number("mass", self.mass, d.mass, "kg");
        if self.contact == Contact::Gw {
            number("area", self.area, d.area, "m^2");
        }
        match self.start_gap_sigma {
            None => number("start gap", self.start_gap, d.start_gap, "m"),
            Some(n) => out.push(format!("start gap {} sigma", show(n))),
        }
        if let Some(t) = self.max_time {
            out.push(format!("time limit {} s", show(t)));
        }
        if self.contact != d.contact {
            out.push(format!("{} contact", self.contact));
        }
        if self.asperity != d.asperity {
            out.push(format!("{} asperities", self.asperity));
        }
        if !self.adhesion {
            out.push("no adhesion".into());
        }
        if let Some(m) = &self.meniscus {
            out.push(format!(
                "meniscus gamma_L {} N/m, theta {} deg, mobile fraction {}",
                show(m.tension),
                show(m.angle),
                show(m.mobile_fraction)
            ));
        }
        if let Some(c) = self.terms.damping {
            out.push(format!("damping {} N s/m", show(c)));
        }
        if let Some(p) = self.terms.preload {
            out.push(format!("preload {} N", show(p)));
        }
        if let Some(a) = self.terms.viscoelastic {
            out.push(format!("viscoelastic A = {} s", show(a)));
        }
        if let Some(b) = &self.bearing {
            let form = match b.load {
                None => "linear".to_string(),
                Some(p) => format!("load {} N, exponent {}", show(p), show(b.exponent)),
            };
            out.push(format!(
                "bearing {} Hz, zeta {}, {form}",
                show(b.frequency),
                show(b.damping_ratio)
            ));
        }
        if let Some(t) = self.horizon {
            out.push(format!("horizon {} s", show(t)));
        }
        if self.max_reversals != d.max_reversals {
            out.push(format!("reversal limit {}", self.max_reversals));
        }
        let (s, ds) = (&self.solver, &d.solver);
        if s.method != ds.method || s.rtol != ds.rtol || s.atol != ds.atol {
            out.push(format!(
                "{} rtol {} atol {}",
                s.method,
                show(s.rtol),
                show(s.atol)
            ));
        }
        out
    }

    /// Refuses a start gap inside contact, naming the start gap as it was
    /// given (in m, or in sigma: then h0 = N).
    fn check_start_outside_contact(&self, surface: &Surface) -> Result<()> {
        let (h0, param, given) = match self.start_gap_sigma {
            None => (
                self.start_gap / surface.sigma,
                Param::StartGap,
                self.start_gap,
            ),
            Some(n) => (n, Param::StartGapSigma, n),
        };
        let touching = gw::i0_closed(h0);
        if touching > MAX_START_CONTACT_FRACTION {
            return Err(Error::invalid(
                param,
                show(given),
                &format!(
                    "inside contact: h0 = {h0:.3} sigma, {:.3}% of the summits touch (at most {}% allowed, i.e. start gap >= {:.3e} m)",
                    100.0 * touching,
                    100.0 * MAX_START_CONTACT_FRACTION,
                    MIN_START_H0 * surface.sigma
                ),
            ));
        }
        Ok(())
    }
}

/// The scene in the units the integrator works in (the impact speed apart).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimless {
    /// start gap h0 = d0 / sigma
    pub h0: f64,
    /// preload p = F_p / F_s, 0 when absent (the engines read the scene's
    /// terms, [`Scene::terms`], built from it: this is for reports)
    pub preload: f64,
    /// damping c_d = c v_s / F_s, `None` when absent or 0 (as `preload`)
    pub damping: Option<f64>,
    /// time limit in units of t_s
    pub max_time: f64,
    /// t_s \[s\] (to state limits in seconds)
    pub time_scale: f64,
}

/// A validated scene: a surface, the inputs, and the force law they define.
#[derive(Debug, Clone)]
pub struct Scene {
    surface: Surface,
    spec: SceneSpec,
    /// the paper's law of the scene (the tables every law builds on)
    elastic: Arc<Elastic>,
    /// the law the asperities obey (the elastic one itself, or one built on it)
    law: Arc<dyn Law>,
    /// the potentials, created on first use (exact solution, trace energies)
    energy: Arc<OnceLock<Energy>>,
    /// e_paper(h), its pieces built on first use (GW contact with adhesion only)
    paper: Option<Arc<PaperTable>>,
    /// F_s, v_s, t_s and the time limit, computed once
    scales: Scales,
    /// the scene in the integrator's units
    dimless: Dimless,
    /// the forces beside the law, in the order they are added
    terms: Vec<Arc<dyn SceneTerm>>,
    /// the rate-dependent ones among them (their work is a state of the integrator)
    lossy: Vec<Arc<dyn SceneTerm>>,
}

/// The scales of a scene (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Scales {
    /// F_s \[N\]
    force: f64,
    /// v_s [m/s]
    velocity: f64,
    /// t_s \[s\]
    time: f64,
    /// the limit on simulated time \[s\]
    max_time: f64,
}

impl Scales {
    /// The scales of `spec` on `surface` (docs/MODEL.md section 4), and the
    /// time limit: as given, or the longer of [`DEFAULT_MAX_TIME`] and
    /// [`DEFAULT_MAX_TIME_TS`] t_s.
    fn of(s: &Surface, spec: &SceneSpec) -> Scales {
        let force = force_scale(s, spec);
        let velocity = (force * s.sigma / spec.mass).sqrt();
        let time = s.sigma / velocity;
        let limit = spec
            .max_time
            .unwrap_or_else(|| DEFAULT_MAX_TIME.max(DEFAULT_MAX_TIME_TS * time));
        // a bearing run ends at its horizon
        let max_time = match &spec.bearing {
            None => limit,
            Some(b) => spec
                .horizon
                .unwrap_or_else(|| limit.max(DEFAULT_HORIZON_PERIODS * b.period())),
        };
        Scales {
            force,
            velocity,
            time,
            max_time,
        }
    }

    /// The dimensionless scene of `spec` on `surface` in these scales.
    fn dimless(&self, s: &Surface, spec: &SceneSpec) -> Dimless {
        let t = &spec.terms;
        Dimless {
            h0: spec.start_gap / s.sigma,
            preload: t.preload.map_or(0.0, |p| p / self.force),
            // a damper of 0 is no damper: the undamped integration, bit for bit
            damping: t
                .damping
                .filter(|&c| c != 0.0)
                .map(|c| c * self.velocity / self.force),
            max_time: self.max_time / self.time,
            time_scale: self.time,
        }
    }
}

impl Scene {
    /// Validates `spec` for `surface` and builds the force law (tables included).
    pub fn new(surface: &Surface, spec: &SceneSpec) -> Result<Scene> {
        let a = spec
            .terms
            .viscoelastic
            .map(|a| a / Scales::of(surface, spec).time);
        Scene::with_law(surface, spec, |elastic| {
            law_of(spec.asperity, a, surface, elastic)
        })
    }

    /// As [`Scene::new`], with the law that `law` makes from the scene's
    /// elastic law (which it may wrap or ignore): a law of one's own, behind
    /// the [`Law`] interface, runs through every engine and output.
    pub fn with_law(
        surface: &Surface,
        spec: &SceneSpec,
        law: impl FnOnce(Arc<Elastic>) -> Arc<dyn Law>,
    ) -> Result<Scene> {
        spec.check(surface)?;
        let spec = SceneSpec {
            adhesion: spec.adhesion && surface.gamma > 0.0,
            start_gap: spec.start_gap_on(surface),
            ..spec.clone()
        };
        let elastic = Arc::new(Elastic::new(spec.contact, coefficients(surface, &spec)));
        let law = law(elastic.clone());
        let paper = (spec.contact == Contact::Gw && spec.adhesion)
            .then(|| Arc::new(PaperTable::new(surface.groups())));
        let scales = Scales::of(surface, &spec);
        let dimless = scales.dimless(surface, &spec);
        let mut scene = Scene {
            scales,
            dimless,
            terms: Vec::new(),
            lossy: Vec::new(),
            surface: surface.clone(),
            spec,
            elastic,
            law,
            energy: Arc::new(OnceLock::new()),
            paper,
        };
        // the order of today's h'' = f - p - c_d h'
        if scene.spec.terms.preload.is_some() {
            scene.push_term(Arc::new(Preload(dimless.preload)));
        }
        if let Some(c) = dimless.damping {
            scene.push_term(Arc::new(Damper(c)));
        }
        if let Some(b) = scene.bearing() {
            scene.push_term(Arc::new(b));
        }
        Ok(scene)
    }

    /// The same scene with one more term, its force added after the others'
    /// (dimensionless: [`SceneTerm`]). At most
    /// [`MAX_CARRIED`](super::MAX_CARRIED) rate-dependent terms:
    /// a further one is refused.
    pub fn with_term(&self, term: Arc<dyn SceneTerm>) -> Result<Scene> {
        if term.rate_dependent() && self.lossy.len() >= super::run::MAX_CARRIED {
            return Err(Error::invalid(
                Param::Damping,
                format!("{term:?}"),
                &format!(
                    "is one rate-dependent scene term too many (at most {})",
                    super::run::MAX_CARRIED
                ),
            ));
        }
        let mut scene = self.clone();
        scene.push_term(term);
        Ok(scene)
    }

    fn push_term(&mut self, term: Arc<dyn SceneTerm>) {
        if term.rate_dependent() {
            self.lossy.push(term.clone());
        }
        self.terms.push(term);
    }

    /// The air bearing in the integrator's units (`None` without one).
    pub fn bearing(&self) -> Option<Bearing> {
        let s = &self.scales;
        self.spec.bearing.map(|b| {
            let scales = (s.force, self.surface.sigma, s.velocity);
            Bearing::new(&b, self.spec.mass, self.dimless.h0, scales)
        })
    }

    /// The forces on the slider beside the law, in the order they are added.
    pub fn terms(&self) -> &[Arc<dyn SceneTerm>] {
        &self.terms
    }

    /// The rate-dependent ones among [`Scene::terms`].
    pub fn lossy_terms(&self) -> &[Arc<dyn SceneTerm>] {
        &self.lossy
    }

    /// The linear potential's slope the exact engine folds in: the sum of
    /// the terms' [`ExactTerm::Linear`] slopes (the preload p; 0 without).
    pub fn exact_slope(&self) -> f64 {
        let mut slope = 0.0;
        for t in &self.terms {
            if let ExactTerm::Linear(p) = t.exact() {
                slope += p;
            }
        }
        slope
    }

    /// The same scene run with other integrator settings (the law is shared).
    pub fn with_solver(&self, solver: SolverSettings) -> Result<Scene> {
        solver.check()?;
        Ok(Scene {
            spec: SceneSpec {
                solver,
                ..self.spec.clone()
            },
            ..self.clone()
        })
    }

    /// The surface.
    pub fn surface(&self) -> &Surface {
        &self.surface
    }

    /// The validated inputs (`adhesion` is false when the surface has gamma = 0).
    pub fn spec(&self) -> &SceneSpec {
        &self.spec
    }

    /// The force law of this scene.
    pub fn law(&self) -> &dyn Law {
        self.law.as_ref()
    }

    /// The paper's law of this scene's surface and coefficients (the force
    /// tables every law builds on; the scene's own law when its asperities
    /// are elastic).
    pub fn elastic(&self) -> &Elastic {
        &self.elastic
    }

    /// The potentials of the force law (created on the first call; their
    /// table pieces are built as they are used, by sequential code, so
    /// waiting here never blocks on rayon work).
    pub fn energy(&self) -> &Energy {
        self.energy
            .get_or_init(|| Energy::new(self.elastic.clone()))
    }

    /// The paper's e_paper = W_r*/W_d* at h (GW contact only; `None` for the
    /// sphere): from the scene's [`PaperTable`], or 1 without adhesion (W_l* = 0).
    pub fn e_paper(&self, h: f64) -> Option<f64> {
        if self.spec.contact != Contact::Gw {
            return None;
        }
        Some(match &self.paper {
            Some(table) => table.e(h),
            None => {
                let groups = crate::model::Groups {
                    b0: 0.0,
                    ..self.surface.groups()
                };
                quasi_static::works(&groups, h).e
            }
        })
    }

    /// Force scale F_s \[N\]: A_n K for the GW ensemble; K sqrt(R) sigma^1.5 (one
    /// Hertz sphere pressed by sigma) for the sphere, so that its dimensionless
    /// force is O(1) too and the tolerances mean the same for both models.
    pub fn force_scale(&self) -> f64 {
        self.scales.force
    }

    /// Velocity scale v_s = sqrt(F_s sigma / m) [m/s].
    pub fn velocity_scale(&self) -> f64 {
        self.scales.velocity
    }

    /// Time scale t_s = sigma / v_s \[s\].
    pub fn time_scale(&self) -> f64 {
        self.scales.time
    }

    /// The dimensionless scene.
    pub fn dimless(&self) -> Dimless {
        self.dimless
    }

    /// The limit on simulated time \[s\]: as given, or the longer of
    /// [`DEFAULT_MAX_TIME`] and [`DEFAULT_MAX_TIME_TS`] t_s.
    pub fn max_time(&self) -> f64 {
        self.scales.max_time
    }

    /// True when no rate-dependent term is present (the exact solution applies;
    /// with elastic-plastic asperities each stroke has its own potential).
    pub fn is_conservative_between_reversals(&self) -> bool {
        self.lossy.is_empty() && !self.law.rate_dependent()
    }

    /// Refuses a scene with rate-dependent terms for `what` (which needs the
    /// exact energy solution).
    pub fn require_conservative(&self, what: &str) -> Result<()> {
        if let Some(b) = self.spec.bearing
            && b.damping_ratio > 0.0
        {
            return Err(Error::invalid(
                Param::BearingDamping,
                show(b.damping_ratio),
                &format!(
                    "{what} uses the exact solution, which does not apply with the bearing's damping (rate-dependent): set it to 0"
                ),
            ));
        }
        let refused = self.terms.iter().find_map(|t| match t.exact() {
            ExactTerm::Refused(why) => Some((t, why)),
            ExactTerm::Linear(_) | ExactTerm::Potential => None,
        });
        match refused {
            Some((t, why)) => Err(Error::invalid(
                Param::Damping,
                match self.spec.terms.damping {
                    Some(c) if t.rate_dependent() && c != 0.0 => show(c),
                    _ => format!("{t:?}"),
                },
                &format!("{what} uses the exact solution, which does not apply with {why}"),
            )),
            _ => match self.law.exact() {
                ExactMethod::RateDependent(why) => Err(Error::invalid(
                    Param::Viscoelastic,
                    show(self.spec.terms.viscoelastic.unwrap_or(f64::NAN)),
                    &format!("{what} uses the exact solution, which does not apply to {why}"),
                )),
                _ => Ok(()),
            },
        }
    }
}

fn force_scale(s: &Surface, spec: &SceneSpec) -> f64 {
    match spec.contact {
        Contact::Gw => spec.area * s.k,
        Contact::Sphere => s.k * s.r.sqrt() * s.sigma.powf(1.5),
    }
}

/// The coefficients of the force law of a scene (docs/MODEL.md sections 3 and 13).
fn coefficients(s: &Surface, spec: &SceneSpec) -> Coefficients {
    let g = s.groups();
    let gamma = if spec.adhesion { s.gamma } else { 0.0 };
    let kernel = (gamma > 0.0).then_some(Adhesion { eps0: g.eps0 });
    let fs = force_scale(s, spec);
    let meniscus = spec.meniscus.map(|m| Hold {
        // 2 pi (1 + cos theta) A0 B_L = N 2 pi R gamma_L (1 + cos theta) / (A_n K) for GW
        coef: match spec.contact {
            Contact::Gw => m.summit_hold(s.r) * s.eta / s.k,
            Contact::Sphere => m.summit_hold(s.r) / fs,
        },
        reach: m.mobile_fraction * s.t / s.sigma,
    });
    let c = match spec.contact {
        Contact::Gw => Coefficients::gw(g.a0, g.r0, gamma / (s.k * s.sigma), g.eps0),
        Contact::Sphere => Coefficients {
            hertz: 1.0,
            adhesion: 8.0 / 3.0 * PI * s.r * gamma / fs,
            pull_off: 2.0 * PI * s.r * gamma / fs,
            kernel,
            meniscus: None,
        },
    };
    Coefficients { meniscus, ..c }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_start_h0_is_where_the_contact_fraction_is_reached() {
        assert!((gw::i0_closed(MIN_START_H0) / MAX_START_CONTACT_FRACTION - 1.0).abs() < 1e-13);
    }
}
