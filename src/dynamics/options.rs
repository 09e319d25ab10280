//! The scene's inputs as a front end gathers them, each optional: the
//! command line's flags, the Python keywords, a row of the scenes CSV and a
//! point of a map all fill a [`SceneOptions`], and [`SceneOptions::spec`]
//! turns it into the [`SceneSpec`] that [`super::Scene::new`] validates, in
//! one way for all of them:
//!
//! ```text
//! absent option          -> its default (docs/MODEL.md section 9; SceneSpec::default)
//! accuracy A             -> Dop853 at rtol = A / 1000, atol = rtol / 100 (SolverSettings::for_accuracy;
//!                           absent: DEFAULT_ACCURACY), then solver, rtol and atol override it
//! damping, preload,      -> the optional terms (absent: the term is left out)
//! viscoelastic
//! start_gap_sigma N      -> start gap N sigma of the surface the scene meets (SceneSpec::start_gap_on;
//!                           exclusive with start_gap)
//! meniscus true          -> the lubricant meniscus, its lubricant_tension, contact_angle and
//!                           mobile_fraction given or their defaults (model::meniscus); any of
//!                           these three without meniscus true is refused (it would do nothing)
//! ```
//! Options are named as the scenes CSV's columns and the Python keywords
//! (their keys in [`SCENE_PARAMS`]); [`SceneOptions::set_text`] reads one
//! from its text (a CSV cell, a keyword's string).

use super::bearing::{BearingSpec, DEFAULT_DAMPING_RATIO, DEFAULT_EXPONENT};
use super::params::{SCENE_PARAMS, SceneParam, Valid, by_key};
use super::scene::{SceneSpec, Terms};
use super::solver::{DEFAULT_ACCURACY, Method, SolverSettings};
use crate::error::{Error, Message, Param, Result, in_range, one_line, positive, show};
use crate::model::meniscus::Meniscus;
use crate::model::{Asperity, Contact};

/// The parameter the option called `name` sets (its errors name it).
pub fn param(name: &str) -> Param {
    by_key(name).map_or(Param::SceneOption, |p| p.param)
}

/// What a scene parameter holds, and the field of [`SceneOptions`] it sets.
#[derive(Debug, Clone, Copy)]
pub enum Value {
    /// a number in SI units
    Number(fn(&mut SceneOptions) -> &mut Option<f64>),
    /// a whole number
    Count(fn(&mut SceneOptions) -> &mut Option<u32>),
    /// true or false (on the command line, `--no-FLAG` sets false)
    Switch(fn(&mut SceneOptions) -> &mut Option<bool>),
    /// one of a few names, read from its text
    Name(fn(&mut SceneOptions, &str) -> Result<()>),
}

/// What the entries of [`SCENE_PARAMS`] set and how they are checked: the
/// part of a parameter that knows [`SceneOptions`] and builds [`Error`]s
/// (the table itself, the names, depends on neither).
impl SceneParam {
    /// What it holds and which field of [`SceneOptions`] it sets.
    pub fn value(&self) -> Value {
        match self.param {
            Param::Mass => Value::Number(|o| &mut o.mass),
            Param::Area => Value::Number(|o| &mut o.area),
            Param::StartGap => Value::Number(|o| &mut o.start_gap),
            Param::StartGapSigma => Value::Number(|o| &mut o.start_gap_sigma),
            Param::Contact => Value::Name(|o, text| {
                o.contact = Some(contact(text)?);
                Ok(())
            }),
            Param::Asperity => Value::Name(|o, text| {
                o.asperity = Some(Asperity::parse(text).ok_or_else(|| {
                    Error::invalid(
                        Param::Asperity,
                        one_line(text),
                        &format!("must be one of {}", Asperity::NAMES),
                    )
                })?);
                Ok(())
            }),
            Param::Adhesion => Value::Switch(|o| &mut o.adhesion),
            Param::Meniscus => Value::Switch(|o| &mut o.meniscus),
            Param::LubricantTension => Value::Number(|o| &mut o.lubricant_tension),
            Param::ContactAngle => Value::Number(|o| &mut o.contact_angle),
            Param::MobileFraction => Value::Number(|o| &mut o.mobile_fraction),
            Param::Damping => Value::Number(|o| &mut o.damping),
            Param::Preload => Value::Number(|o| &mut o.preload),
            Param::Viscoelastic => Value::Number(|o| &mut o.viscoelastic),
            Param::BearingFrequency => Value::Number(|o| &mut o.bearing_frequency),
            Param::BearingDamping => Value::Number(|o| &mut o.bearing_damping),
            Param::BearingLoad => Value::Number(|o| &mut o.bearing_load),
            Param::BearingExponent => Value::Number(|o| &mut o.bearing_exponent),
            Param::Horizon => Value::Number(|o| &mut o.horizon),
            Param::MaxReversals => Value::Count(|o| &mut o.max_reversals),
            Param::MaxTime => Value::Number(|o| &mut o.max_time),
            Param::Solver => Value::Name(|o, text| {
                o.solver = Some(text.parse::<Method>()?);
                Ok(())
            }),
            Param::Rtol => Value::Number(|o| &mut o.rtol),
            Param::Atol => Value::Number(|o| &mut o.atol),
            Param::Step => Value::Number(|o| &mut o.step),
            Param::Accuracy => Value::Number(|o| &mut o.accuracy),
            other => unreachable!("{other:?} has no entry in SCENE_PARAMS"),
        }
    }

    /// Checks a number against [`SceneParam::valid`].
    pub fn check(&self, v: f64) -> Result<f64> {
        match self.valid {
            Valid::Range(lo, hi) => in_range(self.param, v, lo, hi),
            Valid::Below(lo, hi) => {
                // in_range's finiteness check, then [lo, hi) in one message
                in_range(self.param, v, f64::NEG_INFINITY, f64::INFINITY)?;
                if !(lo..hi).contains(&v) {
                    let unit = match self.unit {
                        "" => String::new(),
                        u => format!(" {u}"),
                    };
                    return Err(Error::invalid(
                        self.param,
                        show(v),
                        &format!("must be in [{}, {}){unit}", show(lo), show(hi)),
                    ));
                }
                Ok(v)
            }
            Valid::Positive => positive(self.param, v),
            Valid::Elsewhere => Ok(v),
        }
    }

    /// The number field of `options` this parameter sets (`None`: not a number).
    pub fn number<'a>(&self, options: &'a mut SceneOptions) -> Option<&'a mut Option<f64>> {
        match self.value() {
            Value::Number(field) => Some(field(options)),
            _ => None,
        }
    }
}

/// A scene's inputs, each optional (module documentation).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneOptions {
    /// slider mass \[kg\]
    pub mass: Option<f64>,
    /// nominal contact area [m^2]
    pub area: Option<f64>,
    /// start (and rebound) gap \[m\]
    pub start_gap: Option<f64>,
    /// the start gap in units of the surface's sigma (exclusive with `start_gap`)
    pub start_gap_sigma: Option<f64>,
    /// contact geometry
    pub contact: Option<Contact>,
    /// the asperities' law
    pub asperity: Option<Asperity>,
    /// adhesion and pull-off on (false: as gamma = 0)
    pub adhesion: Option<bool>,
    /// the lubricant meniscus on (absent or false: none)
    pub meniscus: Option<bool>,
    /// the meniscus's gamma_L [N/m] (absent: [`crate::model::meniscus::DEFAULT_TENSION`])
    pub lubricant_tension: Option<f64>,
    /// the meniscus's contact angle \[degrees\] (absent: 0)
    pub contact_angle: Option<f64>,
    /// the film's mobile fraction (absent: 1)
    pub mobile_fraction: Option<f64>,
    /// viscous damping [N s/m] (absent: no damper)
    pub damping: Option<f64>,
    /// constant force towards the disk \[N\] (absent: none)
    pub preload: Option<f64>,
    /// the summits' viscoelastic constant A \[s\] (absent: elastic summits)
    pub viscoelastic: Option<f64>,
    /// the air bearing's frequency f_b \[Hz\] (absent: no bearing)
    pub bearing_frequency: Option<f64>,
    /// its damping ratio (absent: [`DEFAULT_DAMPING_RATIO`])
    pub bearing_damping: Option<f64>,
    /// its load P_b \[N\] (absent: the linear spring)
    pub bearing_load: Option<f64>,
    /// its stiffening exponent (absent: [`DEFAULT_EXPONENT`])
    pub bearing_exponent: Option<f64>,
    /// the end of a bearing run \[s\] (absent: the rule of [`SceneSpec::horizon`])
    pub horizon: Option<f64>,
    /// reversals before a run is called captured
    pub max_reversals: Option<u32>,
    /// limit on simulated time \[s\] (absent: the default rule of [`SceneSpec::max_time`])
    pub max_time: Option<f64>,
    /// the integrator (absent: the accuracy's, Dop853)
    pub solver: Option<Method>,
    /// relative tolerance (absent: the accuracy's)
    pub rtol: Option<f64>,
    /// absolute tolerance, dimensionless (absent: the accuracy's)
    pub atol: Option<f64>,
    /// RK4 step \[t_s\]
    pub step: Option<f64>,
    /// target |e - e_exact| (absent: [`DEFAULT_ACCURACY`])
    pub accuracy: Option<f64>,
}

/// Every option set to the inputs of `spec` (their `spec()` is `spec` again).
impl From<&SceneSpec> for SceneOptions {
    fn from(spec: &SceneSpec) -> SceneOptions {
        SceneOptions {
            mass: Some(spec.mass),
            area: Some(spec.area),
            start_gap: spec.start_gap_sigma.is_none().then_some(spec.start_gap),
            start_gap_sigma: spec.start_gap_sigma,
            contact: Some(spec.contact),
            asperity: Some(spec.asperity),
            adhesion: Some(spec.adhesion),
            meniscus: Some(spec.meniscus.is_some()),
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
            horizon: spec.horizon,
            max_reversals: Some(spec.max_reversals),
            max_time: spec.max_time,
            solver: Some(spec.solver.method),
            rtol: Some(spec.solver.rtol),
            atol: Some(spec.solver.atol),
            step: Some(spec.solver.step),
            accuracy: None,
        }
    }
}

impl SceneOptions {
    /// The scene's inputs: the defaults where an option is absent, and the
    /// solver settings of the accuracy with solver, rtol and atol overriding
    /// them (module documentation). Only the accuracy, the solver's name
    /// and a start gap given twice (in m and in sigma) are refused here;
    /// [`super::Scene::new`] checks the rest.
    pub fn spec(&self) -> Result<SceneSpec> {
        let d = SceneSpec::default();
        if let (Some(_), Some(n)) = (self.start_gap, self.start_gap_sigma) {
            return Err(Error::invalid(
                Param::StartGapSigma,
                show(n),
                "the start gap is given twice, in sigma and in m: give one of them",
            ));
        }
        let base = SolverSettings::for_accuracy(self.accuracy.unwrap_or(DEFAULT_ACCURACY))?;
        let meniscus = self.meniscus()?;
        let bearing = self.bearing()?;
        Ok(SceneSpec {
            mass: self.mass.unwrap_or(d.mass),
            area: self.area.unwrap_or(d.area),
            start_gap: self.start_gap.unwrap_or(d.start_gap),
            start_gap_sigma: self.start_gap_sigma,
            contact: self.contact.unwrap_or(d.contact),
            asperity: self.asperity.unwrap_or(d.asperity),
            adhesion: self.adhesion.unwrap_or(d.adhesion),
            meniscus,
            terms: Terms {
                damping: self.damping,
                preload: self.preload,
                viscoelastic: self.viscoelastic,
            },
            solver: SolverSettings {
                method: self.solver.unwrap_or(base.method),
                rtol: self.rtol.unwrap_or(base.rtol),
                atol: self.atol.unwrap_or(base.atol),
                step: self.step.unwrap_or(d.solver.step),
            },
            max_reversals: self.max_reversals.unwrap_or(d.max_reversals),
            max_time: self.max_time,
            bearing,
            horizon: self.horizon,
        })
    }

    /// The meniscus the options ask for: `None` unless `meniscus` is true,
    /// its constants as given or their defaults; a constant given without
    /// it is refused (it would change nothing).
    fn meniscus(&self) -> Result<Option<Meniscus>> {
        let constants = [
            (Param::LubricantTension, self.lubricant_tension),
            (Param::ContactAngle, self.contact_angle),
            (Param::MobileFraction, self.mobile_fraction),
        ];
        if self.meniscus != Some(true) {
            if let Some((param, Some(v))) = constants.iter().find(|(_, v)| v.is_some()) {
                return Err(Error::invalid_because(
                    *param,
                    show(*v),
                    Message::from("is the meniscus's, which is off: switch it on (")
                        .param(Param::Meniscus)
                        .then(")"),
                ));
            }
            return Ok(None);
        }
        let d = Meniscus::default();
        Ok(Some(Meniscus {
            tension: self.lubricant_tension.unwrap_or(d.tension),
            angle: self.contact_angle.unwrap_or(d.angle),
            mobile_fraction: self.mobile_fraction.unwrap_or(d.mobile_fraction),
        }))
    }

    /// The bearing the options ask for: `None` without its frequency; its
    /// other constants (and the horizon) without the frequency are refused,
    /// and so is an exponent without a load (each would change nothing).
    fn bearing(&self) -> Result<Option<BearingSpec>> {
        let Some(frequency) = self.bearing_frequency else {
            let others = [
                (Param::BearingDamping, self.bearing_damping),
                (Param::BearingLoad, self.bearing_load),
                (Param::BearingExponent, self.bearing_exponent),
                (Param::Horizon, self.horizon),
            ];
            if let Some((param, Some(v))) = others.iter().find(|(_, v)| v.is_some()) {
                return Err(Error::invalid_because(
                    *param,
                    show(*v),
                    Message::from("is the air bearing's, which is off: give its frequency (")
                        .param(Param::BearingFrequency)
                        .then(")"),
                ));
            }
            return Ok(None);
        };
        if let (None, Some(n)) = (self.bearing_load, self.bearing_exponent) {
            return Err(Error::invalid(
                Param::BearingExponent,
                show(n),
                "is the stiffening form's, which needs a load (bearing_load); without one the bearing is a linear spring",
            ));
        }
        Ok(Some(BearingSpec {
            frequency,
            damping_ratio: self.bearing_damping.unwrap_or(DEFAULT_DAMPING_RATIO),
            load: self.bearing_load,
            exponent: self.bearing_exponent.unwrap_or(DEFAULT_EXPONENT),
        }))
    }

    /// The solver options given that the chosen solver does not read, as
    /// (option, its value as written, why) for a front end to warn of: rk4
    /// takes fixed steps and ignores rtol and atol; dopri5 and dop853 choose
    /// their own steps and ignore step. Such values are still checked
    /// ([`SolverSettings::check`]).
    pub fn unused(&self) -> Vec<(&'static str, String, String)> {
        let method = self.solver.unwrap_or(Method::Dop853);
        let given = if method == Method::Rk4 {
            vec![("rtol", self.rtol), ("atol", self.atol)]
        } else {
            vec![("step", self.step)]
        };
        let why = if method == Method::Rk4 {
            "rk4 takes fixed steps (rtol and atol are the adaptive solvers')".to_string()
        } else {
            format!("{method} chooses its own steps (step is rk4's)")
        };
        given
            .into_iter()
            .filter_map(|(name, v)| v.map(|v| (name, crate::error::show(v), why.clone())))
            .collect()
    }

    /// Sets the number option `name` (one whose value is a
    /// [`Value::Number`]) to `value`.
    pub fn set_number(&mut self, name: &str, value: f64) -> Result<()> {
        match by_key(name).and_then(|p| p.number(self)) {
            Some(field) => {
                *field = Some(value);
                Ok(())
            }
            None => Err(unknown(name)),
        }
    }

    /// Sets the option `name` from its text (a CSV cell, a keyword's
    /// string): a number, a whole number, one of the names it takes, or
    /// true/false (also yes/no, 1/0). The error names the option by its
    /// parameter and says what is valid.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<()> {
        let Some(p) = by_key(name) else {
            return Err(unknown(name));
        };
        match p.value() {
            Value::Number(field) => *field(self) = Some(number(name, text)?),
            Value::Count(field) => {
                let v = number(name, text)?;
                if v.fract() != 0.0 || !(1.0..=1e9).contains(&v) {
                    return Err(Error::invalid(
                        p.param,
                        text,
                        "must be a whole number in [1, 1e9]",
                    ));
                }
                *field(self) = Some(v as u32);
            }
            Value::Switch(field) => {
                *field(self) = Some(match text {
                    "true" | "yes" | "1" => true,
                    "false" | "no" | "0" => false,
                    _ => return Err(Error::invalid(p.param, text, "must be true or false")),
                });
            }
            Value::Name(set) => set(self, text)?,
        }
        Ok(())
    }
}

/// The contact geometry called `name`: gw or sphere.
pub fn contact(name: &str) -> Result<Contact> {
    match name {
        "gw" => Ok(Contact::Gw),
        "sphere" => Ok(Contact::Sphere),
        _ => Err(Error::invalid(
            Param::Contact,
            crate::error::one_line(name),
            "must be gw or sphere",
        )),
    }
}

/// The number in `text` (finite), or an error naming option `name`.
fn number(name: &str, text: &str) -> Result<f64> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(Error::invalid(
            param(name),
            text,
            &format!("{v} is not a finite number"),
        )),
        Err(_) => Err(Error::invalid(param(name), text, "not a number")),
    }
}

fn unknown(name: &str) -> Error {
    let known: Vec<&str> = SCENE_PARAMS.iter().map(|p| p.key).collect();
    Error::invalid(
        Param::SceneOption,
        crate::error::one_line(name),
        &format!("unknown (one of {})", known.join(", ")),
    )
}
