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
//! param         the parameter errors name ([`Param`], with its names)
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
//! scenes CSV's columns name every entry.
//!
//! This module is the parameters' names and depends on nothing else in the
//! crate: `error.rs` names parameters by [`Param`] (re-exported there as
//! `error::Param`). What a parameter sets and how its value is checked, the
//! part that knows `SceneOptions` and builds errors, sits above it in
//! `options.rs` (`SceneParam::value`, `check`, `number`). Adding a
//! parameter is one entry here, its arm of `SceneParam::value`, its field in
//! `SceneOptions` and `SceneSpec`, and its physics.

/// A parameter the library validates, with its physical name, its command-line
/// flag and its unit (a scene parameter's are its entry of
/// [`SCENE_PARAMS`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// slider mass \[kg\]
    Mass,
    /// nominal contact area A_n [m^2]
    Area,
    /// start (and rebound) gap d0 \[m\]
    StartGap,
    /// start gap in units of the surface's sigma
    StartGapSigma,
    /// impact speed v_in [m/s]
    Velocity,
    /// limit on simulated time \[s\]
    MaxTime,
    /// limit on reversals
    MaxReversals,
    /// relative tolerance of the integrator
    Rtol,
    /// absolute tolerance of the integrator (dimensionless)
    Atol,
    /// fixed step of RK4 \[t_s\]
    Step,
    /// viscous damping c [N s/m]
    Damping,
    /// constant force towards the disk \[N\]
    Preload,
    /// the summits' viscoelastic dissipative constant A \[s\]
    Viscoelastic,
    /// the time integrator's name
    Solver,
    /// lowest speed of a sweep [m/s]
    VMin,
    /// highest speed of a sweep [m/s]
    VMax,
    /// number of grid points
    Points,
    /// lower end of a threshold bracket [m/s]
    VLo,
    /// upper end of a threshold bracket [m/s]
    VHi,
    /// relative width of a threshold's final bracket
    RelTol,
    /// lowest mean separation of a curve grid \[sigma\]
    HMin,
    /// highest mean separation of a curve grid \[sigma\]
    HMax,
    /// one mean separation of a curve list \[sigma\]
    H,
    /// timed runs per work-precision configuration
    Repeats,
    /// columns of a figure grid
    Columns,
    /// panels of a figure
    Panels,
    /// printed width of a figure (`--figure-width`) \[mm\]
    FigureWidth,
    /// the name of the surface to use
    SurfaceName,
    /// target accuracy |e - e_exact| of an impact
    Accuracy,
    /// a column of a surface (its name in the surfaces CSV, its unit)
    Surface(&'static str, &'static str),
    /// the x axis of a map (`PARAM=MIN:MAX:N[:log]`)
    XAxis,
    /// the y axis of a map
    YAxis,
    /// the asperity law (elastic, kogut-etsion, thornton)
    Asperity,
    /// the contact geometry (gw, sphere)
    Contact,
    /// adhesion and pull-off on or off
    Adhesion,
    /// the lubricant meniscus on or off
    Meniscus,
    /// the meniscus's liquid surface tension gamma_L [N/m]
    LubricantTension,
    /// the meniscus's contact angle theta \[degrees\]
    ContactAngle,
    /// the mobile fraction phi_m of the lubricant film
    MobileFraction,
    /// the air bearing's heave frequency f_b \[Hz\]
    BearingFrequency,
    /// the air bearing's damping ratio zeta_b
    BearingDamping,
    /// the air bearing's load P_b \[N\]
    BearingLoad,
    /// the air bearing's stiffening exponent n_b
    BearingExponent,
    /// the end of a bearing run \[s\]
    Horizon,
    /// the name of a scene option
    SceneOption,
    /// the x axis of the main job's map
    MapX,
    /// the y axis of the main job's map
    MapY,
    /// which points of a map this run computes (`K/N`)
    Shard,
    /// what a map shows at each point (v_crit or e)
    Quantity,
    /// the map files a merge reads
    MapFiles,
    /// a parameter to fit (`PARAM[=LO:HI][:log]`)
    Fit,
    /// a measured coefficient of restitution
    E,
    /// the standard deviation of a measured e
    EErr,
    /// a measurement's outcome (rebound or stuck)
    Outcome,
    /// the measurements of a fit
    Data,
    /// the file a study writes
    Out,
    /// continuing a map file
    Resume,
    /// drawing a study's figure from its file
    Plot,
    /// the trace file a run writes (every accepted step)
    Trace,
    /// the rate of a touchdown ramp [m/s]
    Ramp,
    /// the flying height a touchdown ramp starts and ends at \[m\]
    RampTop,
    /// the flying height a touchdown ramp turns at \[m\]
    RampBottom,
}

impl Param {
    /// The physical name used in the library's messages.
    pub fn name(self) -> &'static str {
        if let Some(p) = of(self) {
            return p.name;
        }
        match self {
            Param::Velocity => "impact speed",
            Param::VMin => "lowest speed",
            Param::VMax => "highest speed",
            Param::Points => "points",
            Param::VLo => "lower bracket end",
            Param::VHi => "upper bracket end",
            Param::RelTol => "relative bracket width",
            Param::HMin => "lowest mean separation",
            Param::HMax => "highest mean separation",
            Param::H => "mean separation",
            Param::Repeats => "repeats",
            Param::Columns => "columns",
            Param::Panels => "panels",
            Param::FigureWidth => "figure width",
            Param::SurfaceName => "surface",
            Param::Surface(column, _) => column,
            Param::XAxis => "x axis",
            Param::YAxis => "y axis",
            Param::SceneOption => "scene option",
            Param::MapX => "x axis of the main job's map",
            Param::MapY => "y axis of the main job's map",
            Param::Shard => "shard",
            Param::Quantity => "quantity",
            Param::MapFiles => "map files",
            Param::Fit => "fit",
            Param::E => "e",
            Param::EErr => "e_err",
            Param::Outcome => "outcome",
            Param::Data => "data",
            Param::Out => "output file",
            Param::Resume => "resume",
            Param::Plot => "plot",
            Param::Trace => "trace",
            Param::Ramp => "ramp rate",
            Param::RampTop => "ramp top",
            Param::RampBottom => "ramp bottom",
            scene => unreachable!("{scene:?} is a scene parameter (dynamics::params)"),
        }
    }

    /// The command-line spelling (the flag without its leading `--`).
    pub fn flag(self) -> &'static str {
        if let Some(p) = of(self) {
            return p.flag;
        }
        match self {
            Param::Velocity => "velocity",
            Param::VMin => "v-min",
            Param::VMax => "v-max",
            Param::VLo => "v-lo",
            Param::VHi => "v-hi",
            Param::RelTol => "rel-tol",
            Param::HMin => "h-min",
            Param::HMax => "h-max",
            Param::H => "h",
            Param::XAxis => "x",
            Param::YAxis => "y",
            Param::MapX => "map-x",
            Param::MapY => "map-y",
            Param::MapFiles => "FILE",
            Param::Out => "out",
            Param::Ramp => "ramp",
            Param::RampTop => "ramp-top",
            Param::RampBottom => "ramp-bottom",
            other => other.name(),
        }
    }

    /// The Python keyword: a scene parameter's key, else the flag in snake case.
    pub fn keyword(self) -> String {
        match of(self) {
            Some(p) => p.key.to_string(),
            None => self.flag().replace('-', "_"),
        }
    }

    /// The parameter as `naming` spells it where a message says what to type:
    /// `--start-gap` (flags), `start_gap` (keywords), `start gap` (physical).
    pub fn spelled(self, naming: Naming) -> String {
        match naming {
            Naming::Physical => self.name().to_string(),
            Naming::Flags => format!("--{}", self.flag()),
            Naming::Keywords => self.keyword(),
        }
    }

    /// The SI unit of the parameter ("" when it has none).
    pub fn unit(self) -> &'static str {
        if let Some(p) = of(self) {
            return p.unit;
        }
        match self {
            Param::Velocity | Param::VMin | Param::VMax | Param::VLo | Param::VHi => "m/s",
            Param::HMin | Param::HMax | Param::H => "sigma",
            Param::Ramp => "m/s",
            Param::RampTop | Param::RampBottom => "m",
            Param::Surface(_, unit) => unit,
            _ => "",
        }
    }
}

/// How parameters are spelled when an error is rendered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Naming {
    /// physical names, as the library's `Display` shows them (a parameter a
    /// message tells the user to set is spelled as its flag, `--contact`)
    Physical,
    /// command-line flags, as a user of the `gwimpact` binary typed them
    Flags,
    /// Python keywords: the flags' names in snake case (`start_gap`, `v_hi`),
    /// and every parameter a message names written so too
    Keywords,
}

/// Which flags of the command line a parameter is among (their --help order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// the physics of the scene (every command that runs impacts)
    Physics,
    /// the time integrator (the commands that integrate)
    Solver,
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
    /// The range of a number held to one ([`Valid::Range`], or
    /// [`Valid::Below`] whose upper end is excluded).
    pub fn range(&self) -> Option<(f64, f64)> {
        match self.valid {
            Valid::Range(lo, hi) | Valid::Below(lo, hi) => Some((lo, hi)),
            _ => None,
        }
    }
}

/// Every parameter of the scene, in the order of the docs, the Python keywords
/// and the scenes CSV (the command line puts `--accuracy` first among the
/// solver's flags).
pub const SCENE_PARAMS: [SceneParam; 26] = [
    SceneParam {
        param: Param::Mass,
        key: "mass",
        flag: "mass",
        name: "mass",
        unit: "kg",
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
        valid: Valid::Range(0.0, 1.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: None,
        help: "viscoelastic summits: the dissipative constant A [s] of the Kuwabara-Kono term on each summit's Hertz force (optional; rate-dependent; elastic asperities only)",
    },
    SceneParam {
        param: Param::BearingFrequency,
        key: "bearing_frequency",
        flag: "bearing-frequency",
        name: "bearing frequency",
        unit: "Hz",
        valid: Valid::Positive,
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("F"),
        help: "the air bearing: its heave frequency f_b [Hz] switches it on, a spring about the flying height d_f = d0 with k_b = m (2 pi f_b)^2; the run goes on through its contacts until the slider flies, sticks or the horizon (optional)",
    },
    SceneParam {
        param: Param::BearingDamping,
        key: "bearing_damping",
        flag: "bearing-damping",
        name: "bearing damping ratio",
        unit: "",
        valid: Valid::Below(0.0, 1.0),
        group: Group::Physics,
        optional: true,
        axis: true,
        cli_default: None,
        value_name: Some("Z"),
        help: "the bearing's damping ratio zeta_b in [0, 1): c_b = 2 zeta_b sqrt(k_b m) (with --bearing-frequency) [default: 0.05]",
    },
    SceneParam {
        param: Param::BearingLoad,
        key: "bearing_load",
        flag: "bearing-load",
        name: "bearing load",
        unit: "N",
        valid: Valid::Positive,
        group: Group::Physics,
        optional: true,
        axis: false,
        cli_default: None,
        value_name: Some("P"),
        help: "the bearing's load P_b [N]: the stiffening form P_b [(H/(H+x))^n - 1], H = n P_b / k_b (with --bearing-frequency; absent: the linear spring)",
    },
    SceneParam {
        param: Param::BearingExponent,
        key: "bearing_exponent",
        flag: "bearing-exponent",
        name: "bearing exponent",
        unit: "",
        valid: Valid::Positive,
        group: Group::Physics,
        optional: true,
        axis: false,
        cli_default: None,
        value_name: Some("N"),
        help: "the stiffening exponent n_b > 0 (with --bearing-load) [default: 1]",
    },
    SceneParam {
        param: Param::Horizon,
        key: "horizon",
        flag: "horizon",
        name: "horizon",
        unit: "s",
        valid: Valid::Positive,
        group: Group::Physics,
        optional: true,
        axis: false,
        cli_default: None,
        value_name: Some("T"),
        help: "the end of a bearing run [s], at most 1e4 bearing periods (with --bearing-frequency) [default: 100 bearing periods or the time limit, whichever is longer]",
    },
    SceneParam {
        param: Param::MaxReversals,
        key: "max_reversals",
        flag: "max-reversals",
        name: "reversal limit",
        unit: "",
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
