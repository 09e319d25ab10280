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
//! ```
//! Options are named as the scenes CSV's columns and the Python keywords
//! ([`OPTIONS`]); [`SceneOptions::set_text`] reads one from its text (a CSV
//! cell, a keyword's string).

use super::scene::{SceneSpec, Terms};
use super::solver::{DEFAULT_ACCURACY, Method, SolverSettings};
use crate::error::{Error, Param, Result};
use crate::model::{Asperity, Contact};

/// What an option holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// a number (SI units)
    Number,
    /// a whole number
    Count,
    /// one of a few names
    Name,
    /// true or false
    Flag,
}

/// The options by name (the scenes CSV's columns, the Python keywords), with
/// what each holds.
pub const OPTIONS: [(&str, Kind); 16] = [
    ("mass", Kind::Number),
    ("area", Kind::Number),
    ("start_gap", Kind::Number),
    ("contact", Kind::Name),
    ("asperity", Kind::Name),
    ("adhesion", Kind::Flag),
    ("damping", Kind::Number),
    ("preload", Kind::Number),
    ("viscoelastic", Kind::Number),
    ("max_reversals", Kind::Count),
    ("max_time", Kind::Number),
    ("solver", Kind::Name),
    ("rtol", Kind::Number),
    ("atol", Kind::Number),
    ("step", Kind::Number),
    ("accuracy", Kind::Number),
];

/// The kind of the option called `name`, if there is one.
pub fn kind(name: &str) -> Option<Kind> {
    OPTIONS.iter().find(|(n, _)| *n == name).map(|&(_, k)| k)
}

/// The parameter the option called `name` sets (its errors name it).
pub fn param(name: &str) -> Param {
    match name {
        "mass" => Param::Mass,
        "area" => Param::Area,
        "start_gap" => Param::StartGap,
        "contact" => Param::Contact,
        "asperity" => Param::Asperity,
        "adhesion" => Param::Adhesion,
        "damping" => Param::Damping,
        "preload" => Param::Preload,
        "viscoelastic" => Param::Viscoelastic,
        "max_reversals" => Param::MaxReversals,
        "max_time" => Param::MaxTime,
        "solver" => Param::Solver,
        "rtol" => Param::Rtol,
        "atol" => Param::Atol,
        "step" => Param::Step,
        "accuracy" => Param::Accuracy,
        _ => Param::SceneOption,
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
    /// contact geometry
    pub contact: Option<Contact>,
    /// the asperities' law
    pub asperity: Option<Asperity>,
    /// adhesion and pull-off on (false: as gamma = 0)
    pub adhesion: Option<bool>,
    /// viscous damping [N s/m] (absent: no damper)
    pub damping: Option<f64>,
    /// constant force towards the disk \[N\] (absent: none)
    pub preload: Option<f64>,
    /// the summits' viscoelastic constant A \[s\] (absent: elastic summits)
    pub viscoelastic: Option<f64>,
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
            start_gap: Some(spec.start_gap),
            contact: Some(spec.contact),
            asperity: Some(spec.asperity),
            adhesion: Some(spec.adhesion),
            damping: spec.terms.damping,
            preload: spec.terms.preload,
            viscoelastic: spec.terms.viscoelastic,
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
    /// them (module documentation). Only the accuracy and the solver's name
    /// are checked here; [`super::Scene::new`] checks the rest.
    pub fn spec(&self) -> Result<SceneSpec> {
        let d = SceneSpec::default();
        let base = SolverSettings::for_accuracy(self.accuracy.unwrap_or(DEFAULT_ACCURACY))?;
        Ok(SceneSpec {
            mass: self.mass.unwrap_or(d.mass),
            area: self.area.unwrap_or(d.area),
            start_gap: self.start_gap.unwrap_or(d.start_gap),
            contact: self.contact.unwrap_or(d.contact),
            asperity: self.asperity.unwrap_or(d.asperity),
            adhesion: self.adhesion.unwrap_or(d.adhesion),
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
        })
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

    /// Sets the number option `name` (a [`Kind::Number`] one) to `value`.
    pub fn set_number(&mut self, name: &str, value: f64) -> Result<()> {
        let slot = match name {
            "mass" => &mut self.mass,
            "area" => &mut self.area,
            "start_gap" => &mut self.start_gap,
            "damping" => &mut self.damping,
            "preload" => &mut self.preload,
            "viscoelastic" => &mut self.viscoelastic,
            "max_time" => &mut self.max_time,
            "rtol" => &mut self.rtol,
            "atol" => &mut self.atol,
            "step" => &mut self.step,
            "accuracy" => &mut self.accuracy,
            _ => return Err(unknown(name)),
        };
        *slot = Some(value);
        Ok(())
    }

    /// Sets the option `name` from its text (a CSV cell, a keyword's
    /// string): a number, a whole number, one of the names it takes, or
    /// true/false (also yes/no, 1/0). The error names the option by its
    /// parameter and says what is valid.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<()> {
        match kind(name) {
            Some(Kind::Number) => {
                let v = number(name, text)?;
                self.set_number(name, v)
            }
            Some(Kind::Count) => {
                let v = number(name, text)?;
                if v.fract() != 0.0 || !(1.0..=1e9).contains(&v) {
                    return Err(Error::invalid(
                        Param::MaxReversals,
                        text,
                        "must be a whole number in [1, 1e9]",
                    ));
                }
                self.max_reversals = Some(v as u32);
                Ok(())
            }
            Some(Kind::Flag) => {
                self.adhesion = Some(match text {
                    "true" | "yes" | "1" => true,
                    "false" | "no" | "0" => false,
                    _ => {
                        return Err(Error::invalid(
                            Param::Adhesion,
                            text,
                            "must be true or false",
                        ));
                    }
                });
                Ok(())
            }
            Some(Kind::Name) => match name {
                "contact" => {
                    self.contact = Some(contact(text)?);
                    Ok(())
                }
                "asperity" => {
                    self.asperity = Some(Asperity::parse(text).ok_or_else(|| {
                        Error::invalid(
                            Param::Asperity,
                            crate::error::one_line(text),
                            &format!("must be one of {}", Asperity::NAMES),
                        )
                    })?);
                    Ok(())
                }
                _ => {
                    self.solver = Some(text.parse::<Method>()?);
                    Ok(())
                }
            },
            None => Err(unknown(name)),
        }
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
    let known: Vec<&str> = OPTIONS.iter().map(|(n, _)| *n).collect();
    Error::invalid(
        Param::SceneOption,
        crate::error::one_line(name),
        &format!("unknown (one of {})", known.join(", ")),
    )
}
