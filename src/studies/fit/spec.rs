//! What a fit is made of (FitSpec): the base surface and scene, the
//! parameters it varies, the measurements, the engine; checked as a whole.

use super::data::FitData;
use super::params::FitParam;
use crate::dynamics::{Engine, Scene, SceneOptions, SceneSpec};
use crate::error::{Error, Message, Param, Result, show};
use crate::model::Surface;
use crate::studies::map::MapParam;
use crate::studies::map::{check_exact_terms, scene_flags, scene_values};
use crate::studies::threshold;

/// At most this many parameters are fitted at once (the scan's grid grows as
/// its power, and three is already more than e(v) pins down in most scenes).
pub const MAX_FIT_PARAMS: usize = 3;

/// The e accuracy of the exact engine: its energy tables agree with
/// Dop853 at 1e-13 to 1.4e-13 (README, work-precision); 1e-13 is taken.
pub const EXACT_ACCURACY: f64 = 1e-13;

/// Everything a fit is made of.
#[derive(Debug, Clone, PartialEq)]
pub struct FitSpec {
    /// the base surface: what is not fitted comes from it, and the fit starts from its values
    pub surface: Surface,
    /// the base scene inputs
    pub scene: SceneSpec,
    /// the fitted parameters, in the order given
    pub params: Vec<FitParam>,
    /// the measurements
    pub data: FitData,
    /// which solution computes each impact
    pub engine: Engine,
    /// lower end of the fitted scene's threshold bracket [m/s]
    pub v_lo: f64,
    /// upper end of the bracket [m/s]
    pub v_hi: f64,
    /// relative width of the threshold's final bracket
    pub rel_tol: f64,
    /// the surfaces CSV the base surface was read from (`None`: built-in)
    pub surfaces_file: Option<String>,
}

impl FitSpec {
    /// Refuses, before any work: the air bearing, no parameter or more than [`MAX_FIT_PARAMS`],
    /// a parameter twice, the exact engine with a rate-dependent term (fitted
    /// or fixed), a bracket that is not one, and a starting scene that is not
    /// valid.
    pub fn check(&self) -> Result<()> {
        if let Some(b) = self.scene.bearing {
            // (the fitted curve e(v) and its v_c are single impacts' notions)
            return Err(Error::invalid(
                Param::BearingFrequency,
                crate::error::show(b.frequency),
                "switches on the air bearing, which a fit does not take: it fits single impacts' e(v) and v_c, while a bearing run's first contact feels the bearing and sticking can be a band of speeds (fit without the bearing, or compare e_1 from a sweep)",
            ));
        }
        if self.params.is_empty() || self.params.len() > MAX_FIT_PARAMS {
            return Err(Error::invalid_because(
                Param::Fit,
                format!("{} parameters", self.params.len()),
                Message::from(format!("fit 1 to {MAX_FIT_PARAMS} parameters (one "))
                    .param(Param::Fit)
                    .then(" each)"),
            ));
        }
        for (i, p) in self.params.iter().enumerate() {
            if self.params[..i].iter().any(|q| q.param == p.param) {
                return Err(Error::invalid(
                    Param::Fit,
                    p.spec(),
                    &format!("{} is fitted twice", p.param.name()),
                ));
            }
        }
        if self.engine == Engine::Exact {
            self.check_exact()?;
        }
        threshold::check(self.v_lo, self.v_hi, self.rel_tol)?;
        self.scene(&self.start()).map(|_| ())
    }

    /// The exact solution has no rate-dependent terms.
    fn check_exact(&self) -> Result<()> {
        for p in &self.params {
            if matches!(
                p.param,
                MapParam::Scene(Param::Damping | Param::Viscoelastic)
            ) {
                return Err(Error::invalid(
                    Param::Fit,
                    p.spec(),
                    "the exact engine does not apply with a rate-dependent term: use the ODE engine",
                ));
            }
        }
        check_exact_terms(&self.scene)
    }

    /// Where the fit starts: each parameter's value in the base surface and
    /// scene, moved into its bounds; an absent optional term (damping,
    /// preload, viscoelastic) starts in the middle of its bounds.
    pub fn start(&self) -> Vec<f64> {
        self.params
            .iter()
            .map(|p| match p.param.base(&self.surface, &self.scene, None) {
                Some(v) => v.clamp(p.lo, p.hi),
                None => p.at_unit(0.5),
            })
            .collect()
    }

    /// The surface and scene inputs with the fitted parameters at `values`.
    pub fn inputs(&self, values: &[f64]) -> Result<(Surface, SceneSpec)> {
        let mut surface = self.surface.clone();
        let mut options = SceneOptions::from(&self.scene);
        let mut velocity = None;
        for (p, &v) in self.params.iter().zip(values) {
            p.param.set(v, &mut surface, &mut options, &mut velocity);
        }
        Ok((surface, options.spec()?))
    }

    /// The scene with the fitted parameters at `values` (an error where that
    /// combination is invalid, e.g. sigma >= R).
    pub fn scene(&self, values: &[f64]) -> Result<Scene> {
        let (surface, spec) = self.inputs(values)?;
        Scene::new(&surface, &spec)
    }

    /// The accuracy of one impact's e: the exact engine's, or for the ODE the
    /// calibration's rule accuracy = 1000 rtol (`--accuracy`).
    pub fn accuracy(&self) -> f64 {
        match self.engine {
            Engine::Exact => EXACT_ACCURACY,
            Engine::Ode => 1000.0 * self.scene.solver.rtol,
        }
    }

    /// The settings as the command that makes this fit (numbers round-trip;
    /// the data file as the user named it, `<arrays>` when given as arrays).
    pub fn command(&self) -> String {
        let data = self.data.file.as_deref().unwrap_or("<arrays>");
        let mut c = format!("gwimpact fit --data {data} --surface {}", self.surface.name);
        if let Some(f) = &self.surfaces_file {
            c.push_str(&format!(" --surfaces {f}"));
        }
        for p in &self.params {
            c.push_str(&format!(" --fit {}", p.spec()));
        }
        let mut flag = |name: &str, value: String| c.push_str(&format!(" --{name} {value}"));
        flag("engine", self.engine.to_string());
        flag("v-lo", show(self.v_lo));
        flag("v-hi", show(self.v_hi));
        flag("rel-tol", show(self.rel_tol));
        let fitted = |p: MapParam| self.params.iter().any(|f| f.param == p);
        for (p, v) in scene_values(&self.scene, fitted) {
            flag(p.param().flag(), show(v));
        }
        c.push_str(&scene_flags(&self.scene));
        c
    }
}
