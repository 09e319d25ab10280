//! The scene's parameters, each defined once: [`SCENE_PARAMS`].
//!
//! One entry holds everything a front end needs to offer a parameter of the
//! scene, and every front end is made from the table:
//!
//! ```text
//! entry field   what reads it
//! key           the scenes CSV column (input/scenes.rs), the Python keyword
//!               (python/src/scene.rs), the map axis (studies/map/axes.rs),
//!               the option's name (SceneOptions::set_text)
//! flag          the command-line flag (src/cmd/flags.rs builds the clap
//!               arguments from the table) and Param::flag
//! name, unit    the library's messages (Param::name, Param::unit) and the
//!               titles (SceneSpec::differences)
//! value         which field of SceneOptions it sets, and what it holds
//! valid         the range SceneSpec::check and a map axis hold it to
//! group, help,  the command line's --help (its group, its line, its
//! cli_default   [default: ...]); Python's DEFAULTS are the library's own
//!               (SceneSpec::default), and a test holds the CLI's text to them
//! optional      absent is an input of its own (None in Python): the term is
//!               left out, or a rule applies
//! axis          a map can vary it (and a fit fit it)
//! ```
//! What cannot be derived is tested against the table (tests/params.rs): the
//! Python docstrings and stubs, docs/commands.md, docs/python.md and the
//! scenes CSV's columns name every entry. Adding a parameter is one entry
//! here, its field in [`SceneOptions`] and [`super::SceneSpec`], and its
//! physics.

use super::options::{SceneOptions, contact};
use super::solver::Method;
use crate::error::{Error, Param, Result, in_range, one_line, positive};
use crate::model::Asperity;

/// Which flags of the command line a parameter is among (their --help order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// the physics of the scene (every command that runs impacts)
    Physics,
    /// the time integrator (the commands that integrate)
    Solver,
}

/// What a parameter holds, and the field of [`SceneOptions`] it sets.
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

/// The values a number accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Valid {
    /// finite and in [lo, hi] (in the parameter's unit)
    Range(f64, f64),
    /// finite and in [lo, hi), hi excluded (the meniscus's contact angle: a
    /// wetting film, theta < 90 degrees)
    Below(f64, f64),
    /// finite and > 0
    Positive,
    /// checked with the settings it belongs to (the solver's, the time limit's
    /// own rule in `SceneSpec::check`)
    Elsewhere,
}

/// One parameter of the scene (module documentation).
#[derive(Debug, Clone, Copy)]
pub struct SceneParam {
    /// the parameter errors name
    pub param: Param,
    /// the CSV column, Python keyword and map axis (snake case)
    pub key: &'static str,
    /// the command-line flag without its `--` (the key in kebab case; a
    /// switch's flag turns it off when it starts with `no-` (`no-adhesion`),
    /// on otherwise (`meniscus`))
    pub flag: &'static str,
    /// the physical name the library's messages use
    pub name: &'static str,
    /// the SI unit ("" when it has none)
    pub unit: &'static str,
    /// what it holds and where it goes
    pub value: Value,
    /// the values it accepts (numbers)
    pub valid: Valid,
    /// the command line's group of flags
    pub group: Group,
    /// absent is an input of its own (Python takes None)
    pub optional: bool,
    /// a map axis can vary it
    pub axis: bool,
    /// the default as --help writes it (`None`: the flag may be absent)
    pub cli_default: Option<&'static str>,
    /// the value's name in --help (`None`: the key in capitals)
    pub value_name: Option<&'static str>,
    /// the flag's line of --help
    pub help: &'static str,
}

impl SceneParam {
    /// Checks a number against [`SceneParam::valid`].
    pub fn check(&self, v: f64) -> Result<f64> {
        match self.valid {
            Valid::Range(lo, hi) => in_range(self.param, v, lo, hi),
            Valid::Below(lo, hi) => {
                in_range(self.param, v, lo, hi)?;
                if v == hi {
                    return Err(Error::invalid(
                        self.param,
                        crate::error::show(v),
                        &format!(
                            "must be in [{}, {}) {}",
                            crate::error::show(lo),
                            crate::error::show(hi),
                            self.unit
                        ),
                    ));
                }
                Ok(v)
            }
            Valid::Positive => positive(self.param, v),
            Valid::Elsewhere => Ok(v),
        }
    }

    /// The range of a number held to one ([`Valid::Range`], or
    /// [`Valid::Below`] whose upper end is excluded).
    pub fn range(&self) -> Option<(f64, f64)> {
        match self.valid {
            Valid::Range(lo, hi) | Valid::Below(lo, hi) => Some((lo, hi)),
            _ => None,
        }
    }

    /// The number field of `options` this parameter sets (`None`: not a number).
    pub fn number<'a>(&self, options: &'a mut SceneOptions) -> Option<&'a mut Option<f64>> {
        match self.value {
            Value::Number(field) => Some(field(options)),
            _ => None,
        }
    }
}

/// Every parameter of the scene, in the order of the docs, the Python keywords
/// and the scenes CSV (the command line puts `--accuracy` first among the
/// solver's flags).
pub const SCENE_PARAMS: [SceneParam; 21] = [
    SceneParam {
        param: Param::Mass,
        key: "mass",
        flag: "mass",
        name: "mass",
        unit: "kg",
        value: Value::Number(|o| &mut o.mass),
        valid: Valid::Range(1e-12, 1.0),
        group: Group::Physics,
        optional: false,
        axis: true,
        cli_default: Some("1.6e-6"),
        value_name: None,
        help: "slider mass [kg]",
    },
    SceneParam {
        param: Param::Area,
        key: "area",
        flag: "area",
        name: "area",
        unit: "m^2",
        value: Value::Number(|o| &mut o.area),
        valid: Valid::Range(1e-14, 1e-2),
        group: Group::Physics,
        optional: false,
        axis: true,
        cli_default: Some("1e-8"),
        value_name: None,
        help: "nominal contact area A_n [m^2]",
    },
    SceneParam {
        param: Param::StartGap,
        key: "start_gap",
        flag: "start-gap",
        name: "start gap",
        unit: "m",
        value: Value::Number(|o| &mut o.start_gap),
        valid: Valid::Range(1e-12, 1e-5),
        group: Group::Physics,
        optional: false,
        axis: true,
        cli_default: Some("6.5e-9"),
        value_name: None,
        help: "start (and rebound) gap d0 [m]",
    },
    SceneParam {
        param: Param::StartGapSigma,
        key: "start_gap_sigma",
        flag: "start-gap-sigma",
        name: "start gap in sigma",
        unit: "sigma",
        value: Value::Number(|o| &mut o.start_gap_sigma),
        valid: Valid::Positive,
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("N"),
        help: "start (and rebound) gap d0 in units of the surface's sigma: d0 = N sigma (instead of --start-gap; a map over sigma keeps the gap in units of the roughness)",
    },
    SceneParam {
        param: Param::Contact,
        key: "contact",
        flag: "contact",
        name: "contact",
        unit: "",
        value: Value::Name(|o, text| {
            o.contact = Some(contact(text)?);
            Ok(())
        }),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: false,
        axis: false,
        cli_default: Some("gw"),
        value_name: None,
        help: "contact model: GW ensemble or one smooth sphere of radius R",
    },
    SceneParam {
        param: Param::Asperity,
        key: "asperity",
        flag: "asperity",
        name: "asperity",
        unit: "",
        value: Value::Name(|o, text| {
            o.asperity = Some(Asperity::parse(text).ok_or_else(|| {
                Error::invalid(
                    Param::Asperity,
                    one_line(text),
                    &format!("must be one of {}", Asperity::NAMES),
                )
            })?);
            Ok(())
        }),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: false,
        axis: false,
        cli_default: Some("elastic"),
        value_name: None,
        help: "asperity (or sphere) law: elastic, or yielding past the surface's Y",
    },
    SceneParam {
        param: Param::Adhesion,
        key: "adhesion",
        flag: "no-adhesion",
        name: "adhesion",
        unit: "",
        value: Value::Switch(|o| &mut o.adhesion),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "drop gamma's adhesion and pull-off (as gamma = 0; not the meniscus: with --meniscus, the meniscus alone)",
    },
    SceneParam {
        param: Param::Meniscus,
        key: "meniscus",
        flag: "meniscus",
        name: "meniscus",
        unit: "",
        value: Value::Switch(|o| &mut o.meniscus),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "the lubricant meniscus: on separation every summit within the surface's film t holds with 2 pi R gamma_L (1 + cos theta) (optional; needs the surface's t)",
    },
    SceneParam {
        param: Param::LubricantTension,
        key: "lubricant_tension",
        flag: "lubricant-tension",
        name: "lubricant tension",
        unit: "N/m",
        value: Value::Number(|o| &mut o.lubricant_tension),
        valid: Valid::Range(0.0, 1.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("G"),
        help: "the meniscus's liquid surface tension gamma_L [N/m] (with --meniscus) [default: 0.024, perfluoropolyether]",
    },
    SceneParam {
        param: Param::ContactAngle,
        key: "contact_angle",
        flag: "contact-angle",
        name: "contact angle",
        unit: "deg",
        value: Value::Number(|o| &mut o.contact_angle),
        valid: Valid::Below(0.0, 90.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("T"),
        help: "the meniscus's contact angle theta [degrees], in [0, 90) (with --meniscus) [default: 0]",
    },
    SceneParam {
        param: Param::MobileFraction,
        key: "mobile_fraction",
        flag: "mobile-fraction",
        name: "mobile fraction",
        unit: "",
        value: Value::Number(|o| &mut o.mobile_fraction),
        valid: Valid::Range(0.0, 1.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("F"),
        help: "the mobile part of the film, t_m = F t (with --meniscus) [default: 1]",
    },
    SceneParam {
        param: Param::Damping,
        key: "damping",
        flag: "damping",
        name: "damping",
        unit: "N s/m",
        value: Value::Number(|o| &mut o.damping),
        valid: Valid::Range(0.0, 1e3),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: None,
        help: "viscous damping c [N s/m] (optional term; rate-dependent)",
    },
    SceneParam {
        param: Param::Preload,
        key: "preload",
        flag: "preload",
        name: "preload",
        unit: "N",
        value: Value::Number(|o| &mut o.preload),
        valid: Valid::Range(0.0, 1e3),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: None,
        help: "constant force towards the disk [N] (optional term)",
    },
    SceneParam {
        param: Param::Viscoelastic,
        key: "viscoelastic",
        flag: "viscoelastic",
        name: "viscoelastic",
        unit: "s",
        value: Value::Number(|o| &mut o.viscoelastic),
        valid: Valid::Range(0.0, 1.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: None,
        help: "viscoelastic summits: the dissipative constant A [s] of the Kuwabara-Kono term on each summit's Hertz force (optional; rate-dependent; elastic asperities only)",
    },
    SceneParam {
        param: Param::MaxReversals,
        key: "max_reversals",
        flag: "max-reversals",
        name: "reversal limit",
        unit: "",
        value: Value::Count(|o| &mut o.max_reversals),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: false,
        axis: false,
        cli_default: Some("1000"),
        value_name: None,
        help: "reversals before the run is called captured",
    },
    SceneParam {
        param: Param::MaxTime,
        key: "max_time",
        flag: "max-time",
        name: "time limit",
        unit: "s",
        value: Value::Number(|o| &mut o.max_time),
        valid: Valid::Elsewhere,
        group: Group::Physics,
        optional: true,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "simulated time before the run is called captured [s] [default: 1e-3 s or 1e6 time scales t_s, whichever is longer]",
    },
    SceneParam {
        param: Param::Solver,
        key: "solver",
        flag: "solver",
        name: "solver",
        unit: "",
        value: Value::Name(|o, text| {
            o.solver = Some(text.parse::<Method>()?);
            Ok(())
        }),
        valid: Valid::Elsewhere,
        group: Group::Solver,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "time integrator: dopri5, dop853 or rk4 (fixed step) [default: dop853]",
    },
    SceneParam {
        param: Param::Rtol,
        key: "rtol",
        flag: "rtol",
        name: "relative tolerance",
        unit: "",
        value: Value::Number(|o| &mut o.rtol),
        valid: Valid::Elsewhere,
        group: Group::Solver,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "relative tolerance, for experts (overrides --accuracy) [default: from --accuracy]",
    },
    SceneParam {
        param: Param::Atol,
        key: "atol",
        flag: "atol",
        name: "absolute tolerance",
        unit: "",
        value: Value::Number(|o| &mut o.atol),
        valid: Valid::Elsewhere,
        group: Group::Solver,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "absolute tolerance, dimensionless h and V, for experts (overrides --accuracy) [default: from --accuracy]",
    },
    SceneParam {
        param: Param::Step,
        key: "step",
        flag: "step",
        name: "RK4 step",
        unit: "t_s",
        value: Value::Number(|o| &mut o.step),
        valid: Valid::Elsewhere,
        group: Group::Solver,
        optional: false,
        axis: false,
        cli_default: None,
        value_name: None,
        help: "fixed step for rk4, in units of the time scale t_s (unused by the other solvers: a warning says so) [default: 0.05]",
    },
    SceneParam {
        param: Param::Accuracy,
        key: "accuracy",
        flag: "accuracy",
        name: "accuracy",
        unit: "",
        value: Value::Number(|o| &mut o.accuracy),
        valid: Valid::Elsewhere,
        group: Group::Solver,
        optional: true,
        axis: false,
        cli_default: Some("1e-9"),
        value_name: None,
        help: "target accuracy of the COR, |e - e_exact|: picks Dop853's rtol and atol from the calibration (rtol = accuracy / 1000, atol = rtol / 100; 1e-9: rtol 1e-12, atol 1e-14; 1e-10 at best)",
    },
];

/// The entry of `param`, if it is a scene parameter.
pub fn of(param: Param) -> Option<&'static SceneParam> {
    SCENE_PARAMS.iter().find(|p| p.param == param)
}

/// The entry called `key` (its CSV column, its Python keyword).
pub fn by_key(key: &str) -> Option<&'static SceneParam> {
    SCENE_PARAMS.iter().find(|p| p.key == key)
}
