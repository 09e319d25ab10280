//! The flags several subcommands share, and what they turn into.

use clap::builder::EnumValueParser;
use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches, ValueEnum, value_parser};
use gwimpact::dynamics::options::Value;
use gwimpact::dynamics::params::{Group, SCENE_PARAMS, SceneParam};
use gwimpact::error::{Error, Naming, Param, Result};
use gwimpact::model::Asperity;
use gwimpact::model::surface::select;
use gwimpact::model::validity::speed_slip;
use gwimpact::output::FigureFormat;
use gwimpact::output::job::FigureFiles;
use gwimpact::output::plot::Layout;
use gwimpact::{Contact, SceneOptions, SceneSpec, Surface, load_surfaces};
use std::path::{Path, PathBuf};

/// Output format of results on stdout.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// aligned columns for the terminal
    Table,
    /// CSV (the same columns as the files)
    Csv,
}

/// Where surfaces come from.
#[derive(Args, Clone)]
pub struct SurfaceSource {
    /// CSV of surfaces, one row each, columns name, eta [1/m^2] summit density,
    /// R [m] summit radius, sigma [m] rms summit height, gamma [J/m^2] surface
    /// energy, K [Pa] Hertz constant (4/3) E*, Y [Pa] yield strength, eps [m]
    /// LJ equilibrium spacing, t [m] lubricant thickness (listed, not used by
    /// the model), optionally nu Poisson's ratio (0.3 when absent) [default:
    /// the built-in Table 1, cases/surfaces.csv]
    #[arg(long, value_name = "FILE")]
    pub surfaces: Option<PathBuf>,
}

impl SurfaceSource {
    /// The surfaces of the file, or the built-in ones.
    pub fn load(&self) -> Result<Vec<Surface>> {
        load_surfaces(self.surfaces.as_deref())
    }
}

/// Contact geometry flag.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ContactArg {
    Gw,
    Sphere,
}

/// Asperity law flag.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AsperityArg {
    /// Hertz (the paper's model)
    Elastic,
    /// Kogut-Etsion loading, Hertzian unloading about a residual (GW or sphere)
    KogutEtsion,
    /// Thornton's elastic-perfectly plastic sphere (--contact sphere)
    Thornton,
}

/// Physics flags of a scene (SI units): the [`Group::Physics`] entries of
/// [`SCENE_PARAMS`], each a flag with the entry's help and default.
#[derive(Clone)]
pub struct PhysicsArgs {
    /// the options given on the command line (absent: the library's defaults)
    given: Given,
}

/// Solver flags: the [`Group::Solver`] entries of [`SCENE_PARAMS`]
/// (`--accuracy` first).
#[derive(Clone)]
pub struct SolverArgs {
    /// the options given on the command line
    given: Given,
}

/// The scene options a group of flags gave: the values, and the names that
/// the library reads from their text (the solver's, whose error is the
/// library's).
#[derive(Clone, Default)]
struct Given {
    options: SceneOptions,
    names: Vec<(&'static str, String)>,
}

/// The entries of `group`, in --help order: the table's, with `--accuracy`
/// first among the solver's flags (the one most users set).
fn entries(group: Group) -> Vec<&'static SceneParam> {
    let mut list: Vec<&SceneParam> = SCENE_PARAMS.iter().filter(|p| p.group == group).collect();
    list.sort_by_key(|p| p.param != Param::Accuracy);
    list
}

/// The flag of one entry: `--FLAG <KEY>` with the entry's help and default
/// (a switch: `--no-FLAG`); numbers may start with '-' (the library refuses
/// them with its own message).
fn flag(p: &'static SceneParam) -> Arg {
    let arg = Arg::new(p.key).long(p.flag).help(p.help);
    let valued = |arg: Arg| {
        let arg = arg
            .value_name(p.value_name.map_or(p.key.to_uppercase(), str::to_string))
            .action(ArgAction::Set);
        match p.cli_default {
            Some(d) => arg.default_value(d),
            None => arg,
        }
    };
    match p.value() {
        Value::Switch(_) => arg.action(ArgAction::SetTrue),
        Value::Number(_) => valued(arg)
            .allow_hyphen_values(true)
            .value_parser(value_parser!(f64)),
        Value::Count(_) => valued(arg)
            .allow_hyphen_values(true)
            .value_parser(value_parser!(u32)),
        Value::Name(_) => match p.param {
            Param::Contact => valued(arg).value_parser(EnumValueParser::<ContactArg>::new()),
            Param::Asperity => valued(arg).value_parser(EnumValueParser::<AsperityArg>::new()),
            _ => valued(arg).value_parser(value_parser!(String)),
        },
    }
}

impl Given {
    /// The flags of `group`.
    fn augment(cmd: Command, group: Group) -> Command {
        cmd.args(entries(group).into_iter().map(flag))
    }

    /// What the command line gave of `group` (a default clap filled in is
    /// left to the library, whose value it is: flag_defaults_are_the_library_defaults).
    fn read(m: &ArgMatches, group: Group) -> Given {
        let mut g = Given::default();
        for p in entries(group) {
            if m.value_source(p.key) != Some(ValueSource::CommandLine) {
                continue;
            }
            let o = &mut g.options;
            match p.value() {
                Value::Number(field) => *field(o) = m.get_one::<f64>(p.key).copied(),
                Value::Count(field) => *field(o) = m.get_one::<u32>(p.key).copied(),
                Value::Switch(field) => *field(o) = Some(!p.flag.starts_with("no-")),
                Value::Name(_) => match p.param {
                    Param::Contact => {
                        o.contact = m.get_one::<ContactArg>(p.key).map(|c| c.contact());
                    }
                    Param::Asperity => {
                        o.asperity = m.get_one::<AsperityArg>(p.key).map(|a| a.law());
                    }
                    _ => {
                        if let Some(text) = m.get_one::<String>(p.key) {
                            g.names.push((p.key, text.clone()));
                        }
                    }
                },
            }
        }
        g
    }
}

/// `clap::Args` for a group of flags made from the table.
macro_rules! table_args {
    ($type:ty, $group:expr) => {
        impl FromArgMatches for $type {
            fn from_arg_matches(m: &ArgMatches) -> std::result::Result<Self, clap::Error> {
                Ok(Self {
                    given: Given::read(m, $group),
                })
            }
            fn update_from_arg_matches(
                &mut self,
                m: &ArgMatches,
            ) -> std::result::Result<(), clap::Error> {
                *self = Self::from_arg_matches(m)?;
                Ok(())
            }
        }
        impl Args for $type {
            fn augment_args(cmd: Command) -> Command {
                Given::augment(cmd, $group)
            }
            fn augment_args_for_update(cmd: Command) -> Command {
                Given::augment(cmd, $group)
            }
        }
    };
}
table_args!(PhysicsArgs, Group::Physics);
table_args!(SolverArgs, Group::Solver);

/// The bracket of a threshold search (`threshold`, `map --quantity v_crit`).
#[derive(Args, Clone)]
pub struct BracketArgs {
    /// lower end of the bracket [m/s]
    #[arg(long, allow_hyphen_values = true, default_value = "1e-3")]
    pub v_lo: f64,
    /// upper end of the bracket [m/s]
    #[arg(long, allow_hyphen_values = true, default_value = "1")]
    pub v_hi: f64,
    /// relative width of the final bracket
    #[arg(long, allow_hyphen_values = true, default_value = "1e-6")]
    pub rel_tol: f64,
}

/// The flags of a scene: physics and integrator, one group that every
/// command running impacts flattens.
#[derive(Args, Clone)]
pub struct SceneArgs {
    #[command(flatten)]
    pub physics: PhysicsArgs,
    #[command(flatten)]
    pub solver: SolverArgs,
}

impl SceneArgs {
    /// The scene's options as the flags give them.
    pub fn options(&self) -> Result<SceneOptions> {
        let mut o = self.physics.options();
        let mut solver = self.solver.given.options.clone();
        for p in entries(Group::Solver) {
            if let (Some(from), Some(to)) = (p.number(&mut solver), p.number(&mut o)) {
                *to = *from;
            }
        }
        for (key, text) in &self.solver.given.names {
            o.set_text(key, text)?;
        }
        Ok(o)
    }

    /// The scene's inputs (validated by `Scene::new`); warns on stderr of a
    /// solver flag the chosen solver does not use, once its value is checked,
    /// and of an area or mass far from a slider's (the likely unit slip;
    /// `SceneSpec::slips`).
    pub fn spec(&self) -> Result<SceneSpec> {
        let o = self.options()?;
        let spec = o.spec()?;
        spec.solver.check()?;
        for (name, value, why) in o.unused() {
            eprintln!("warning: --{name} {value} is unused: {why}");
        }
        for w in spec.slips(Naming::Flags) {
            eprintln!("warning: {w}");
        }
        Ok(spec)
    }
}

impl AsperityArg {
    /// The library's law.
    pub fn law(self) -> Asperity {
        match self {
            AsperityArg::Elastic => Asperity::Elastic,
            AsperityArg::KogutEtsion => Asperity::KogutEtsion,
            AsperityArg::Thornton => Asperity::Thornton,
        }
    }
}

impl ContactArg {
    /// The library's geometry.
    pub fn contact(self) -> Contact {
        match self {
            ContactArg::Gw => Contact::Gw,
            ContactArg::Sphere => Contact::Sphere,
        }
    }
}

impl PhysicsArgs {
    /// The scene's options these flags give (the integrator's left to its
    /// defaults; the physics group has no names read from text).
    pub fn options(&self) -> SceneOptions {
        self.given.options.clone()
    }
}

/// Which solution computes each impact.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum EngineArg {
    /// the ODE integration (any scene)
    Ode,
    /// the exact energy solution: no time stepping (no damping)
    Exact,
}

/// `--engine`, as sweep, threshold, map and fit take it.
#[derive(Args, Clone, Copy)]
pub struct EngineFlag {
    /// which solution computes each impact (exact: no time stepping, no damping)
    #[arg(long = "engine", value_name = "ENGINE", value_enum, default_value_t = EngineArg::Ode)]
    choice: EngineArg,
}

impl EngineFlag {
    /// The library's engine.
    pub fn engine(self) -> gwimpact::Engine {
        match self.choice {
            EngineArg::Ode => gwimpact::Engine::Ode,
            EngineArg::Exact => gwimpact::Engine::Exact,
        }
    }
}

/// Parses "3,2,0.5,-1" into numbers; `param` names it in errors.
pub fn parse_list(param: Param, text: &str) -> Result<Vec<f64>> {
    if text.trim().is_empty() {
        return Err(Error::invalid(
            param,
            "\"\"",
            "empty list (give comma-separated numbers, e.g. 3,0,-1.5)",
        ));
    }
    text.split(',')
        .enumerate()
        .map(|(i, t)| {
            let t = t.trim();
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(Error::invalid(
                    param,
                    format!("\"{text}\""),
                    &format!("entry {} (\"{t}\") is not a finite number", i + 1),
                )),
            }
        })
        .collect()
}

/// Refuses output paths that cannot be written (missing folder, a folder) before
/// any work, so a failing command creates no file and leaves existing ones intact.
/// Makes the output folder `dir` (and its parents) unless it is there;
/// refuses a path that is a file.
pub fn make_out_dir(dir: &Path) -> Result<()> {
    let refuse = |reason: String| gwimpact::error::Error::OutputPath {
        path: dir.to_path_buf(),
        reason,
    };
    if dir.exists() && !dir.is_dir() {
        return Err(refuse("--out-dir is a file, not a folder".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| refuse(e.to_string()))
}

pub fn check_outputs(paths: &[Option<&Path>]) -> Result<()> {
    for p in paths.iter().flatten() {
        gwimpact::output::check_writable(p)?;
    }
    Ok(())
}

/// Refuses a figure path whose extension is not .svg, .png or .pdf (or a PNG
/// or PDF without a font to set its text in), before any work.
pub fn check_figure(path: Option<&Path>) -> Result<()> {
    path.map_or(Ok(()), |p| FigureFormat::check(p).map(|_| ()))
}

/// `--figure-width`, on every command that draws a figure.
#[derive(Args, Clone)]
pub struct FigureWidth {
    /// printed width of the figure: single (89 mm, one journal column),
    /// double (183 mm, a page's width) or a width in mm (40 to 420), its text
    /// at 8 pt [default: the screen size, 560 x 420 px panels]
    #[arg(long = "figure-width", value_name = "single|double|MM")]
    width: Option<String>,
}

impl FigureWidth {
    /// The figure's layout (checked before any work).
    pub fn layout(&self) -> Result<Layout> {
        self.width
            .as_deref()
            .map_or(Ok(Layout::screen()), Layout::parse)
    }
}

/// A job's figure format (`run`, `validate`).
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FigureFormatArg {
    /// SVG as drawn
    Svg,
    /// PNG at 300 dpi of the figure's size
    Png,
    /// vector PDF, the text embedded
    Pdf,
}

/// `--figure-format` and `--figure-width` of a job that writes several figures.
#[derive(Args, Clone)]
pub struct JobFigures {
    /// the format of the figures' files (their names end in .svg, .png or .pdf)
    #[arg(long, value_enum, default_value_t = FigureFormatArg::Svg)]
    figure_format: FigureFormatArg,
    #[command(flatten)]
    width: FigureWidth,
}

impl JobFigures {
    /// The format and size of the figures, checked before any work (a PNG or
    /// PDF needs a sans-serif font); `example` names a figure of the job in
    /// the error.
    pub fn files(&self, example: &Path) -> Result<FigureFiles> {
        let format = match self.figure_format {
            FigureFormatArg::Svg => FigureFormat::Svg,
            FigureFormatArg::Png => FigureFormat::Png,
            FigureFormatArg::Pdf => FigureFormat::Pdf,
        };
        FigureFormat::check(&example.with_extension(format.extension()))?;
        Ok(FigureFiles {
            format,
            layout: self.width.layout()?,
        })
    }
}

/// Warns on stderr when the speed given as `param`'s flag is far above
/// head-disk practice (the rule Python shares: `gwimpact::model::validity::speed_slip`).
pub fn warn_if_fast(param: Param, v: f64) {
    if let Some(w) = speed_slip(&param.spelled(Naming::Flags), v) {
        eprintln!("warning: {w}");
    }
}

/// The one surface named `name` (`all` is refused: `command` takes one surface).
pub fn one_surface<'a>(surfaces: &'a [Surface], name: &str, command: &str) -> Result<&'a Surface> {
    if name == "all" {
        let known: Vec<&str> = surfaces.iter().map(|s| s.name.as_str()).collect();
        return Err(Error::invalid(
            Param::SurfaceName,
            name,
            &format!("{command} takes one surface (one of {})", known.join(", ")),
        ));
    }
    Ok(select(surfaces, name)?[0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{CommandFactory, Parser};
    use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
    use gwimpact::studies::threshold::{DEFAULT_REL_TOL, DEFAULT_V_HI, DEFAULT_V_LO};

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        scene: SceneArgs,
        #[command(flatten)]
        bracket: BracketArgs,
    }

    /// The library's defaults as options (the accuracy's too).
    fn library_defaults() -> SceneOptions {
        SceneOptions {
            accuracy: Some(DEFAULT_ACCURACY),
            ..SceneOptions::from(&SceneSpec::default())
        }
    }

    /// The defaults are written short for --help ("1.6e-6", not
    /// "0.0000016"): each must be the library's own.
    #[test]
    fn flag_defaults_are_the_library_defaults() {
        let f = Flags::parse_from(["x"]);
        assert_eq!(f.scene.spec().unwrap(), SceneSpec::default());
        for p in SCENE_PARAMS {
            let Some(text) = p.cli_default else { continue };
            let mut given = SceneOptions::default();
            given.set_text(p.key, text).unwrap();
            let mut expected = SceneOptions::default();
            let mut d = library_defaults();
            match p.value() {
                Value::Number(field) => *field(&mut expected) = *field(&mut d),
                Value::Count(field) => *field(&mut expected) = *field(&mut d),
                Value::Switch(field) => *field(&mut expected) = *field(&mut d),
                Value::Name(_) => {
                    expected = given.clone();
                    let spec = given.spec().unwrap();
                    assert_eq!(spec, SceneSpec::default(), "--{} {text}", p.flag);
                }
            }
            assert_eq!(given, expected, "--{} {text}", p.flag);
        }
        assert_eq!(f.bracket.v_lo, DEFAULT_V_LO);
        assert_eq!(f.bracket.v_hi, DEFAULT_V_HI);
        assert_eq!(f.bracket.rel_tol, DEFAULT_REL_TOL);
    }

    /// Every entry of the table is a flag with its help, and a number given
    /// on the command line reaches its option.
    #[test]
    fn every_scene_parameter_is_a_flag_that_sets_its_option() {
        let cmd = Flags::command();
        for p in SCENE_PARAMS {
            let arg = cmd
                .get_arguments()
                .find(|a| a.get_long() == Some(p.flag))
                .unwrap_or_else(|| panic!("no flag --{}", p.flag));
            assert_eq!(
                arg.get_help().map(|h| h.to_string()).as_deref(),
                Some(p.help)
            );
            if let Value::Number(field) = p.value() {
                let f = Flags::parse_from(["x", &format!("--{}", p.flag), "0.25"]);
                let mut o = f.scene.options().unwrap();
                assert_eq!(*field(&mut o), Some(0.25), "--{}", p.flag);
            }
        }
        let f = Flags::parse_from([
            "x",
            "--no-adhesion",
            "--solver",
            "rk4",
            "--contact",
            "sphere",
        ]);
        let o = f.scene.options().unwrap();
        assert_eq!(
            (o.adhesion, o.solver, o.contact),
            (
                Some(false),
                Some(gwimpact::Method::Rk4),
                Some(Contact::Sphere)
            )
        );
    }
}
