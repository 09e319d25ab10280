//! What a map computes (MapSpec), its points, and the parallel loop over them.

use super::axes::*;
use crate::dynamics::params::{self, SCENE_PARAMS};
use crate::dynamics::scene::{MAX_MAX_TIME, MAX_START_CONTACT_FRACTION, MIN_START_H0, check_speed};
use crate::dynamics::{Engine, Impact, Method, Outcome, Scene, SceneOptions, SceneSpec, impact_by};
use crate::error::{Error, Failure, Message, Param, Result, in_range, positive, show};
use crate::model::gw::i0_closed;
use crate::model::surface::DEFAULT_NU;
use crate::model::{Asperity, ModelLimit, Surface};
use crate::studies::monitor::Monitor;
use crate::studies::sweep::MAX_POINTS;
use crate::studies::threshold::{self, Termination, Threshold};
use crate::studies::touchdown::{self, Folds, Holds};
use rayon::prelude::*;

/// Everything a map is made of: the base scene and what varies.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// the base surface (its name is kept at every point)
    pub surface: Surface,
    /// the base scene inputs (the flags)
    pub scene: SceneSpec,
    /// the parameter along x (fastest in the file)
    pub x: MapAxis,
    /// the parameter along y
    pub y: MapAxis,
    /// what is computed at each point
    pub quantity: Quantity,
    /// the impact speed of `--quantity e` [m/s] (`None` when velocity is an axis)
    pub velocity: Option<f64>,
    /// lower end of the threshold bracket [m/s]
    pub v_lo: f64,
    /// upper end of the threshold bracket [m/s]
    pub v_hi: f64,
    /// relative width of the threshold's final bracket
    pub rel_tol: f64,
    /// which solution decides each impact
    pub engine: Engine,
    /// the surfaces CSV the base surface was read from, as the user named it
    /// (`None`: the built-in Table 1); the command line says it
    pub surfaces_file: Option<String>,
}

impl MapSpec {
    /// Refuses, before any work, whatever is invalid as such (see the module
    /// documentation); the axes were checked when parsed.
    pub fn check(&self) -> Result<()> {
        if self.x.param == self.y.param {
            return Err(Error::invalid(
                Param::YAxis,
                &self.y,
                "varies the same parameter as the x axis",
            ));
        }
        self.check_gap_axes()?;
        let points = self.x.n.saturating_mul(self.y.n);
        if points > MAX_POINTS {
            return Err(Error::invalid(
                Param::YAxis,
                &self.y,
                &format!(
                    "{} x {} = {points} points: at most {MAX_POINTS} per map (split it into several)",
                    self.x.n, self.y.n
                ),
            ));
        }
        self.check_quantity()?;
        self.check_fixed()?;
        self.check_law()?;
        self.check_meniscus()?;
        if self.engine == Engine::Exact && !self.quantity.of_the_folds() {
            self.check_exact()?;
        }
        Ok(())
    }

    /// With an axis over sigma or the start gap, every point's start gap must
    /// be outside contact (at most [`MAX_START_CONTACT_FRACTION`] of the
    /// summits touch: h0 = d0 / sigma >= [`MIN_START_H0`]): a grid that
    /// reaches inside is refused before any work, naming the first point (in
    /// grid order: the smallest gap in sigma along an increasing axis). Not
    /// part of [`MapSpec::check`]: [`map`] computes such a grid, each point
    /// inside contact failing alone; `gwimpact map` refuses it up front.
    pub fn check_start_gap(&self) -> Result<()> {
        let sets_gap = |p: MapParam| {
            matches!(
                p,
                MapParam::Scene(Param::StartGap | Param::StartGapSigma)
                    | MapParam::Surface("sigma")
            )
        };
        let Some((axis, which)) = self.axes().into_iter().find(|(a, _)| sets_gap(a.param)) else {
            return Ok(());
        };
        let grid = self.grid();
        for index in 0..grid.len() {
            let (x, y) = grid.at(index);
            let (surface, spec, _) = self.inputs(x, y);
            let h0 = spec
                .start_gap_sigma
                .unwrap_or(spec.start_gap / surface.sigma);
            if i0_closed(h0) > MAX_START_CONTACT_FRACTION {
                let value = if std::ptr::eq(axis, &self.x) { x } else { y };
                return Err(Error::invalid(
                    which,
                    axis,
                    &format!(
                        "the start gap is inside contact from {} = {value:.4e} on (start gap {} m, sigma {:.4e} m: h0 = {h0:.3} sigma, below {MIN_START_H0:.3}); end the axis before it or raise the start gap",
                        axis.param.name(),
                        show(spec.start_gap_on(&surface)),
                        surface.sigma
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The start gap is given once, in m or in sigma: not along both axes,
    /// and not along an axis in m when the base scene gives it in sigma.
    fn check_gap_axes(&self) -> Result<()> {
        let gap = MapParam::Scene(Param::StartGap);
        let sigma = MapParam::Scene(Param::StartGapSigma);
        if self.varies(gap) && self.varies(sigma) {
            return Err(Error::invalid(
                Param::YAxis,
                &self.y,
                "the start gap is given once: vary it in m or in sigma, not both",
            ));
        }
        match (
            self.scene.start_gap_sigma,
            self.axes().iter().find(|(a, _)| a.param == gap),
        ) {
            (Some(n), Some((axis, which))) => Err(Error::invalid(
                *which,
                axis,
                &format!(
                    "varies the start gap in m, which the base scene gives in sigma ({} sigma): give one of them",
                    show(n)
                ),
            )),
            _ => Ok(()),
        }
    }

    /// The axes (x first) with their error names.
    fn axes(&self) -> [(&MapAxis, Param); 2] {
        [(&self.x, Param::XAxis), (&self.y, Param::YAxis)]
    }

    /// True when an axis varies `p`.
    pub fn varies(&self, p: MapParam) -> bool {
        self.x.param == p || self.y.param == p
    }

    /// True when the map's points have the air bearing (the base scene's).
    fn has_bearing(&self) -> bool {
        self.scene.bearing.is_some()
    }

    fn check_quantity(&self) -> Result<()> {
        let q = self.quantity;
        if q.of_the_folds() {
            return self.check_folds();
        }
        // a bearing axis varies the base's bearing (so that every row, the
        // header's sample too, has the bearing's columns)
        let bearing_axis = [Param::BearingFrequency, Param::BearingDamping]
            .into_iter()
            .find(|&p| self.varies(MapParam::Scene(p)));
        if let Some(p) = bearing_axis
            && !self.has_bearing()
        {
            return Err(Error::invalid_because(
                Param::BearingFrequency,
                "absent",
                Message::from("is needed by the axis of ")
                    .param(p)
                    .then(" (it varies the base's bearing): give ")
                    .param(Param::BearingFrequency)
                    .then(" F"),
            ));
        }
        if q.of_the_bearing() && !self.has_bearing() {
            return Err(Error::invalid_because(
                Param::Quantity,
                q,
                Message::from("is a bearing run's: give ")
                    .param(Param::BearingFrequency)
                    .then(" F"),
            ));
        }
        if q == Quantity::VCrit && self.has_bearing() {
            return Err(Error::invalid(
                Param::Quantity,
                q,
                "is not defined with the air bearing (sticking can be a band of speeds): map its outcome at a speed instead (--quantity outcome), or list the changes of outcome with threshold",
            ));
        }
        match (self.quantity, self.velocity) {
            (Quantity::VCrit, v) => {
                for (axis, which) in self.axes() {
                    if axis.param == MapParam::Velocity {
                        return Err(Error::invalid(
                            which,
                            axis,
                            "velocity is an axis only for the quantity e (v_crit is searched over speed)",
                        ));
                    }
                }
                if let Some(v) = v {
                    return Err(Error::invalid(
                        Param::Velocity,
                        show(v),
                        "an impact speed is given only with the quantity e (v_crit is searched over speed)",
                    ));
                }
                threshold::check(self.v_lo, self.v_hi, self.rel_tol)
            }
            (_, Some(v)) if self.varies(MapParam::Velocity) => Err(Error::invalid(
                Param::Velocity,
                show(v),
                "velocity is already an axis",
            )),
            (_, Some(v)) => check_speed(Param::Velocity, v).map(|_| ()),
            (_, None) if self.varies(MapParam::Velocity) => Ok(()),
            (q, None) => Err(Error::invalid_because(
                Param::Quantity,
                q,
                Message::from("needs an impact speed: give ")
                    .param(Param::Velocity)
                    .then(" V, or make velocity an axis"),
            )),
        }
    }

    /// The folds' quantities: the scene `touchdown` takes (refused in its
    /// words: without a bearing, a law other than the GW elastic one,
    /// viscoelastic summits), no speed and no engine (no run: the force
    /// tables), and axes only over what enters the static balance.
    fn check_folds(&self) -> Result<()> {
        touchdown::check(&self.scene)?;
        for (axis, which) in self.axes() {
            let why = match axis.param {
                MapParam::Velocity => {
                    "velocity is no axis of the folds (quasi-static: no impact, no speed)"
                }
                MapParam::Scene(Param::Viscoelastic) => touchdown::NOT_STATIC,
                MapParam::Scene(Param::StartGap | Param::StartGapSigma) => {
                    "the start gap does not enter the folds (the flying height is what touchdown and takeoff vary): vary a parameter of the surface, the slider or the bearing"
                }
                MapParam::Scene(Param::Damping | Param::BearingDamping) => {
                    "damping does not enter the folds (a static balance): vary a parameter of the surface, the slider or the bearing"
                }
                _ => continue,
            };
            return Err(Error::invalid(which, axis, why));
        }
        if let Some(v) = self.velocity {
            return Err(Error::invalid(
                Param::Velocity,
                show(v),
                "an impact speed is not an input of the folds (quasi-static: no run)",
            ));
        }
        if self.engine != Engine::Ode {
            return Err(Error::invalid(
                Param::Quantity,
                self.quantity,
                "is found from the force tables, with no run: the exact engine does not apply (leave it out)",
            ));
        }
        Ok(())
    }

    /// The scene's numeric inputs that no axis varies and that are present
    /// ([`scene_values`]).
    fn fixed_scene_values(&self) -> Vec<(MapParam, f64)> {
        scene_values(&self.scene, |p| self.varies(p))
    }

    /// Checks the scene inputs no axis varies, each in its own range (whether
    /// they fit the surface is each point's business).
    fn check_fixed(&self) -> Result<()> {
        let s = &self.scene;
        for (p, v) in self.fixed_scene_values() {
            p.check(v)?;
        }
        if let Some(t) = s.max_time {
            positive(Param::MaxTime, t)?;
            in_range(Param::MaxTime, t, 0.0, MAX_MAX_TIME)?;
        }
        if !(1..=1_000_000_000).contains(&s.max_reversals) {
            return Err(Error::invalid(
                Param::MaxReversals,
                s.max_reversals,
                "must be in [1, 1e9]",
            ));
        }
        s.solver.check()
    }

    /// Viscoelastic summits are elastic ones (`SceneSpec::check` refuses the
    /// pair for one scene): a map that would give every point a viscoelastic
    /// term and a plastic law is refused before any work, naming the axis.
    fn check_law(&self) -> Result<()> {
        let law = self.scene.asperity;
        if law == Asperity::Elastic {
            return Ok(());
        }
        let why = format!(
            "viscoelastic summits are elastic: viscoelastic and {law} summits are not combined in this model"
        );
        for (axis, which) in self.axes() {
            if axis.param == MapParam::Scene(Param::Viscoelastic) {
                return Err(Error::invalid(
                    which,
                    axis,
                    &format!("varies the viscoelastic term, but {why}"),
                ));
            }
        }
        match self.scene.terms.viscoelastic {
            Some(a) if a != 0.0 => Err(Error::invalid(Param::Viscoelastic, show(a), &why)),
            _ => Ok(()),
        }
    }

    /// An axis of the meniscus's constants needs the meniscus (the base
    /// scene's `meniscus`), and the meniscus elastic summits: refused before
    /// any work, naming the axis (each point would be refused alike).
    fn check_meniscus(&self) -> Result<()> {
        const CONSTANTS: [Param; 3] = [
            Param::LubricantTension,
            Param::ContactAngle,
            Param::MobileFraction,
        ];
        for (axis, which) in self.axes() {
            let MapParam::Scene(p) = axis.param else {
                continue;
            };
            if CONSTANTS.contains(&p) && self.scene.meniscus.is_none() {
                return Err(Error::invalid_because(
                    which,
                    axis,
                    Message::from(
                        "varies a constant of the meniscus, which is off: switch it on (",
                    )
                    .param(Param::Meniscus)
                    .then(")"),
                ));
            }
        }
        if self.scene.meniscus.is_some() && self.scene.asperity != Asperity::Elastic {
            return Err(Error::invalid(
                Param::Meniscus,
                "on",
                &format!(
                    "is for elastic (or viscoelastic) summits: the meniscus and {} summits are not combined in this model",
                    self.scene.asperity
                ),
            ));
        }
        Ok(())
    }

    /// The exact solution has no rate-dependent terms: refuse damping and
    /// viscoelastic summits up front.
    fn check_exact(&self) -> Result<()> {
        for (axis, which) in self.axes() {
            let what = match axis.param {
                MapParam::Scene(Param::Damping) => "damping",
                MapParam::Scene(Param::Viscoelastic) => "viscoelastic summits",
                _ => continue,
            };
            return Err(Error::invalid(
                which,
                axis,
                &format!(
                    "the exact engine does not apply with {what} (a rate-dependent term): use the ODE engine"
                ),
            ));
        }
        check_exact_terms(&self.scene)
    }

    /// The grid of the two axes.
    pub fn grid(&self) -> Grid {
        Grid::new(&self.x, &self.y)
    }

    /// The inputs of the point at (x, y): the base surface, scene and speed
    /// with the two parameters set (the scene's through its options, as every
    /// front end gives them).
    pub fn inputs(&self, x: f64, y: f64) -> (Surface, SceneSpec, Option<f64>) {
        let (mut surface, mut options, mut velocity) = (
            self.surface.clone(),
            SceneOptions::from(&self.scene),
            self.velocity,
        );
        self.x
            .param
            .set(x, &mut surface, &mut options, &mut velocity);
        self.y
            .param
            .set(y, &mut surface, &mut options, &mut velocity);
        let spec = options
            .spec()
            .expect("the options of a valid scene with numbers changed");
        (surface, spec, velocity)
    }

    /// Computes point `index` of `grid` (this spec's grid). Never fails: a
    /// failure is the point's result.
    pub fn point(&self, grid: &Grid, index: usize) -> MapPoint {
        let (x, y) = grid.at(index);
        let (surface, spec, velocity) = self.inputs(x, y);
        let scene = match Scene::new(&surface, &spec) {
            Ok(s) => s,
            Err(e) => {
                return MapPoint {
                    index,
                    x,
                    y,
                    spec,
                    max_time: None,
                    velocity,
                    result: Err(e.into()),
                    at_v_crit: None,
                };
            }
        };
        let result = match (self.quantity, velocity) {
            (q, _) if q.of_the_folds() => touchdown::folds(&scene).map(|folds| {
                PointResult::Folds(Box::new(FoldsPoint {
                    folds,
                    surface: scene.surface().clone(),
                    force_scale: scene.force_scale(),
                }))
            }),
            (q, Some(v)) if q.at_a_speed() => {
                impact_by(&scene, v, self.engine).map(|r| PointResult::E(Box::new(r)))
            }
            _ => threshold::threshold(&scene, self.v_lo, self.v_hi, self.rel_tol, self.engine)
                .map(PointResult::VCrit),
        }
        .map_err(Failure::from);
        // where the model holds at the threshold: the impact at v_c (one more
        // impact; unknown where it fails)
        let at_v_crit = match &result {
            Ok(PointResult::VCrit(t)) if t.termination == Termination::Converged => {
                impact_by(&scene, t.v_crit, self.engine).ok().map(Box::new)
            }
            _ => None,
        };
        MapPoint {
            index,
            x,
            y,
            spec: scene.spec().clone(),
            max_time: Some(scene.max_time()),
            velocity,
            result,
            at_v_crit,
        }
    }

    /// The base point: each axis parameter's value in the base surface and
    /// scene (`None` where the base has none).
    pub fn base_point(&self) -> (Option<f64>, Option<f64>) {
        let at = |a: &MapAxis| a.param.base(&self.surface, &self.scene, self.velocity);
        (at(&self.x), at(&self.y))
    }

    /// What differs in the base scene from the default one (the axes'
    /// parameters left out), e.g. "damping 1 N s/m"; empty for the defaults.
    pub fn about(&self) -> String {
        let mut options = SceneOptions::from(&self.scene);
        for p in [self.x.param, self.y.param] {
            if let MapParam::Scene(p) = p {
                let entry = params::of(p).expect("a map's scene parameter has an entry");
                *entry.number(&mut options).expect("a number") = None;
                if p == Param::StartGapSigma {
                    options.start_gap = None;
                }
                if p == Param::BearingFrequency {
                    // the bearing's other constants need its frequency
                    options.bearing_damping = None;
                    options.bearing_load = None;
                    options.bearing_exponent = None;
                    options.horizon = None;
                }
            }
        }
        let spec = options
            .spec()
            .expect("the options of a valid scene with numbers removed");
        SceneSpec {
            solver: self.scene.solver,
            ..spec
        }
        .differences()
        .join(", ")
    }

    /// The settings as the command that makes this map (the parameters an
    /// axis varies left out; numbers round-trip).
    pub fn command(&self) -> String {
        let mut c = format!("gwimpact map --surface {}", self.surface.name);
        if let Some(f) = &self.surfaces_file {
            c.push_str(&format!(" --surfaces {f}"));
        }
        c.push_str(&format!(
            " --x {} --y {} --quantity {}",
            self.x, self.y, self.quantity
        ));
        let mut flag = |name: &str, value: String| c.push_str(&format!(" --{name} {value}"));
        match self.quantity {
            Quantity::VCrit => {
                flag("v-lo", show(self.v_lo));
                flag("v-hi", show(self.v_hi));
                flag("rel-tol", show(self.rel_tol));
            }
            _ => {
                if let Some(v) = self.velocity {
                    flag("velocity", show(v));
                }
            }
        }
        if !self.quantity.of_the_folds() {
            flag("engine", self.engine.to_string());
        }
        for (p, v) in self.fixed_scene_values() {
            flag(p.param().flag(), show(v));
        }
        c.push_str(&scene_flags(&self.scene));
        c
    }

    /// The comment lines that open the map's file (each "# ...\n"): the
    /// command, the base surface's values, what differs from the default scene,
    /// the base point, and for a shard of several `# shard K/N`.
    pub fn head(&self, shard: Shard) -> String {
        let s = &self.surface;
        let surface = format!(
            "surface {}: eta={} R={} sigma={} gamma={} K={} Y={} eps={} t={}",
            s.name,
            show(s.eta),
            show(s.r),
            show(s.sigma),
            show(s.gamma),
            show(s.k),
            show(s.y),
            show(s.eps),
            show(s.t)
        );
        // nu is a column only some files have: named where it is not the default
        let surface = if s.nu == DEFAULT_NU {
            surface
        } else {
            format!("{surface} nu={}", show(s.nu))
        };
        let about = match self.about().as_str() {
            "" => "scene: defaults".to_string(),
            a => format!("scene: {a}"),
        };
        let (bx, by) = self.base_point();
        let base: Vec<String> = [(&self.x, bx), (&self.y, by)]
            .iter()
            .filter_map(|(a, v)| v.map(|v| format!(" {}={}", a.param.name(), show(v))))
            .collect();
        let mut lines = vec![
            self.command(),
            surface,
            about,
            format!("base:{}", base.concat()),
        ];
        if shard.n > 1 {
            lines.push(format!("shard {shard}"));
        }
        lines.iter().map(|l| format!("# {l}\n")).collect()
    }
}

/// What one point computed.
#[derive(Debug, Clone, PartialEq)]
pub enum PointResult {
    /// the threshold search (converged or not: see its termination)
    VCrit(Threshold),
    /// the impact (boxed: an impact is several times a threshold's size)
    E(Box<Impact>),
    /// the quasi-static folds (the quantities touchdown, takeoff, hysteresis)
    Folds(Box<FoldsPoint>),
}

/// One point's folds, with what their row needs of its scene (`touchdown
/// --out`'s row is made of the folds, the surface, the scene's inputs and
/// its force scale).
#[derive(Debug, Clone, PartialEq)]
pub struct FoldsPoint {
    /// the folds (dimensionless)
    pub folds: Folds,
    /// the point's surface (the axes' values set)
    pub surface: Surface,
    /// the force scale F_s = A_n K \[N\]
    pub force_scale: f64,
}

impl FoldsPoint {
    /// The value of the folds' quantity `q` \[m\]: d_TD, d_TO or d_TO -
    /// d_TD (NaN for a quantity of a run), as `touchdown`'s row has it.
    pub fn value(&self, q: Quantity) -> f64 {
        let sigma = self.surface.sigma;
        match q {
            Quantity::Touchdown => self.folds.touchdown.flying * sigma,
            Quantity::Takeoff => self.folds.takeoff.flying * sigma,
            Quantity::Hysteresis => self.folds.hysteresis() * sigma,
            _ => f64::NAN,
        }
    }

    /// Where the model holds at the touchdown fold, the landing and the
    /// takeoff (nominal area `area` [m^2]).
    pub fn holds(&self, area: f64) -> [Holds; 3] {
        let f = &self.folds;
        [f.touchdown, f.landing, f.takeoff].map(|p| Holds::at(&self.surface, area, p.spacing))
    }

    /// The limits passed at any of the three points, in [`ModelLimit::ALL`]'s order.
    pub fn limits(&self, area: f64) -> Vec<ModelLimit> {
        let holds = self.holds(area);
        ModelLimit::ALL
            .into_iter()
            .filter(|l| holds.iter().any(|h| h.limits().contains(l)))
            .collect()
    }
}

/// One point of a map, computed.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    /// its index in the grid (x fastest)
    pub index: usize,
    /// the x parameter's value
    pub x: f64,
    /// the y parameter's value
    pub y: f64,
    /// the point's scene inputs (as validated when the scene could be built:
    /// adhesion off for gamma = 0)
    pub spec: SceneSpec,
    /// the scene's time limit \[s\]; `None` when the scene is invalid
    pub max_time: Option<f64>,
    /// the impact speed (quantity e) [m/s]
    pub velocity: Option<f64>,
    /// the result, or why the point failed (its scene is invalid, the computation failed)
    pub result: std::result::Result<PointResult, Failure>,
    /// quantity v_crit: the impact at the converged v_c, for where the model
    /// holds there (`None` otherwise, or where it failed)
    pub at_v_crit: Option<Box<Impact>>,
}

impl MapPoint {
    /// Why the point failed: an error, or a threshold search that did not
    /// converge (its termination); `None` for a good point.
    pub fn failure(&self) -> Option<String> {
        match &self.result {
            Err(e) => Some(e.to_string()),
            Ok(PointResult::VCrit(t)) if t.termination != Termination::Converged => {
                Some(t.termination.to_string())
            }
            Ok(_) => None,
        }
    }

    /// The impact's outcome (quantity e); `None` for v_c and when failed.
    pub fn outcome(&self) -> Option<Outcome> {
        match &self.result {
            Ok(PointResult::E(r)) => Some(r.outcome),
            _ => None,
        }
    }

    /// The impact whose h_min says where the model holds at this point: the
    /// point's impact (quantity e) or the impact at v_c (quantity v_crit).
    pub fn checked_impact(&self) -> Option<&Impact> {
        match &self.result {
            Ok(PointResult::E(r)) => Some(r),
            _ => self.at_v_crit.as_deref(),
        }
    }

    /// The limits of the model passed at [`MapPoint::checked_impact`], or
    /// for the folds at the touchdown fold, the landing or the takeoff
    /// ([`FoldsPoint::limits`]); `None` where there is no such impact.
    pub fn past_limits(&self) -> Option<Vec<ModelLimit>> {
        match &self.result {
            Ok(PointResult::Folds(f)) => Some(f.limits(self.spec.area)),
            _ => self.checked_impact().map(Impact::limits),
        }
    }

    /// The value a figure shows: v_c (NaN unless converged) or e; NaN when
    /// failed (and for the folds, which have three: [`MapPoint::value_of`]).
    pub fn value(&self) -> f64 {
        match &self.result {
            Ok(PointResult::VCrit(t)) => t.v_crit,
            Ok(PointResult::E(r)) => r.e,
            Ok(PointResult::Folds(_)) | Err(_) => f64::NAN,
        }
    }

    /// The value a figure of `quantity` shows: [`MapPoint::value`] for v_c
    /// and e; a bearing run's contacts (also for its outcome, whose class
    /// they complete) or e_1; NaN when failed.
    pub fn value_of(&self, quantity: Quantity) -> f64 {
        let flight = match &self.result {
            Ok(PointResult::E(r)) => r.flight,
            _ => None,
        };
        match quantity {
            Quantity::VCrit | Quantity::E => self.value(),
            Quantity::Contacts | Quantity::Outcome => {
                flight.map_or(f64::NAN, |f| f.contacts as f64)
            }
            Quantity::E1 => flight.map_or(f64::NAN, |f| f.e_1),
            Quantity::Touchdown | Quantity::Takeoff | Quantity::Hysteresis => match &self.result {
                Ok(PointResult::Folds(f)) => f.value(quantity),
                _ => f64::NAN,
            },
        }
    }
}

/// Points computed in parallel at a time by [`map_each`]: enough for every
/// core (each point also runs its own parallel threshold scan), few enough
/// that rows reach the file every second or so and Ctrl-C loses little.
pub const MAP_CHUNK: usize = 64;

/// Computes the points `indices` (ascending, of `spec`'s grid) and hands each
/// to `each` in that order: [`MAP_CHUNK`] points in parallel at a time. When
/// the monitor asks to stop, the points finished before the first one not
/// started are still handed on, then the result is `Err(Interrupted)`.
pub fn map_each(
    spec: &MapSpec,
    indices: &[usize],
    monitor: &dyn Monitor,
    mut each: impl FnMut(&MapPoint) -> Result<()>,
) -> Result<()> {
    let grid = spec.grid();
    for chunk in indices.chunks(MAP_CHUNK) {
        let points: Vec<Option<MapPoint>> = chunk
            .par_iter()
            .map(|&i| {
                if monitor.cancelled() {
                    return None;
                }
                let p = spec.point(&grid, i);
                monitor.step();
                Some(p)
            })
            .collect();
        for p in &points {
            match p {
                Some(p) => each(p)?,
                None => return Err(Error::Interrupted),
            }
        }
    }
    Ok(())
}

/// Every point of `spec`'s map, in order (after [`MapSpec::check`]).
pub fn map(spec: &MapSpec, monitor: &dyn Monitor) -> Result<Vec<MapPoint>> {
    spec.check()?;
    let indices: Vec<usize> = (0..spec.grid().len()).collect();
    let mut out = Vec::with_capacity(indices.len());
    map_each(spec, &indices, monitor, |p| {
        out.push(p.clone());
        Ok(())
    })?;
    Ok(out)
}

/// Refuses the exact engine for a scene with a rate-dependent term (damping or
/// viscoelastic summits, the first one given and not zero), as map and fit do.
pub(crate) fn check_exact_terms(s: &SceneSpec) -> Result<()> {
    let rate = [
        (Param::Damping, s.terms.damping),
        (Param::Viscoelastic, s.terms.viscoelastic),
    ];
    match rate.into_iter().find(|(_, v)| v.is_some_and(|v| v != 0.0)) {
        Some((param, Some(v))) => Err(Error::invalid(
            param,
            show(v),
            "the exact engine does not apply with rate-dependent terms: use the ODE engine",
        )),
        _ => Ok(()),
    }
}

/// The scene's numeric inputs a map can vary that are present (mass, area,
/// the start gap in m or in sigma, and damping, preload and viscoelastic when
/// given), without those `varied` says a map axis or a fit sets.
pub(crate) fn scene_values(
    s: &SceneSpec,
    varied: impl Fn(MapParam) -> bool,
) -> Vec<(MapParam, f64)> {
    let mut options = SceneOptions::from(s);
    SCENE_PARAMS
        .iter()
        .filter(|p| p.axis)
        .filter_map(|p| {
            let v = (*p.number(&mut options)?)?;
            let param = MapParam::Scene(p.param);
            (!varied(param)).then_some((param, v))
        })
        .collect()
}

/// The flags of a scene's settings other than its numeric parameters (those
/// a map axis or a fit can vary): contact, asperity, reversal and time
/// limits, solver, `--no-adhesion`, `--meniscus` and the bearing's load,
/// exponent and horizon, as the command lines of map and fit
/// files give them (" --name value" each).
pub(crate) fn scene_flags(s: &SceneSpec) -> String {
    let mut c = String::new();
    let mut flag = |name: &str, value: String| c.push_str(&format!(" --{name} {value}"));
    flag("contact", s.contact.to_string());
    if s.asperity != crate::model::Asperity::Elastic {
        flag("asperity", s.asperity.to_string());
    }
    flag("max-reversals", s.max_reversals.to_string());
    if let Some(t) = s.max_time {
        flag("max-time", show(t));
    }
    flag("solver", s.solver.method.to_string());
    flag("rtol", show(s.solver.rtol));
    flag("atol", show(s.solver.atol));
    if s.solver.method == Method::Rk4 {
        flag("step", show(s.solver.step));
    }
    // the bearing's settings no axis varies (its frequency and damping are
    // numbers a map varies: `scene_values`)
    if let Some(b) = s.bearing
        && let Some(load) = b.load
    {
        flag("bearing-load", show(load));
        flag("bearing-exponent", show(b.exponent));
    }
    if let Some(t) = s.horizon {
        flag("horizon", show(t));
    }
    if !s.adhesion {
        c.push_str(" --no-adhesion");
    }
    if s.meniscus.is_some() {
        c.push_str(" --meniscus");
    }
    c
}
