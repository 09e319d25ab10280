//! The flags several subcommands share, and what they turn into.

use clap::{Args, ValueEnum};
use gwimpact::dynamics::scene::DEFAULT_MAX_REVERSALS;
use gwimpact::error::{Error, Param, Result};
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

/// Physics flags of a scene (SI units).
#[derive(Args, Clone)]
pub struct PhysicsArgs {
    /// slider mass [kg]
    #[arg(long, allow_hyphen_values = true, default_value = "1.6e-6")]
    pub mass: f64,
    /// nominal contact area A_n [m^2]
    #[arg(long, allow_hyphen_values = true, default_value = "1e-8")]
    pub area: f64,
    /// start (and rebound) gap d0 [m]
    #[arg(long, allow_hyphen_values = true, default_value = "6.5e-9")]
    pub start_gap: f64,
    /// contact model: GW ensemble or one smooth sphere of radius R
    #[arg(long, value_enum, default_value_t = ContactArg::Gw)]
    pub contact: ContactArg,
    /// asperity (or sphere) law: elastic, or yielding past the surface's Y
    #[arg(long, value_enum, default_value_t = AsperityArg::Elastic)]
    pub asperity: AsperityArg,
    /// drop adhesion and pull-off (as gamma = 0)
    #[arg(long)]
    pub no_adhesion: bool,
    /// viscous damping c [N s/m] (optional term; rate-dependent)
    #[arg(long, allow_hyphen_values = true)]
    pub damping: Option<f64>,
    /// constant force towards the disk [N] (optional term)
    #[arg(long, allow_hyphen_values = true)]
    pub preload: Option<f64>,
    /// viscoelastic summits: the dissipative constant A [s] of the
    /// Kuwabara-Kono term on each summit's Hertz force (optional;
    /// rate-dependent; elastic asperities only)
    #[arg(long, allow_hyphen_values = true)]
    pub viscoelastic: Option<f64>,
    /// reversals before the run is called captured
    #[arg(long, allow_hyphen_values = true, default_value_t = DEFAULT_MAX_REVERSALS)]
    pub max_reversals: u32,
    /// simulated time before the run is called captured [s] [default: 1e-3 s or
    /// 1e6 time scales t_s, whichever is longer]
    #[arg(long, allow_hyphen_values = true)]
    pub max_time: Option<f64>,
}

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

/// Integrator flags.
#[derive(Args, Clone)]
pub struct SolverArgs {
    /// target accuracy of the COR, |e - e_exact|: picks Dop853's rtol and atol
    /// from the calibration (rtol = accuracy / 1000, atol = rtol / 100; 1e-9: rtol 1e-12, atol 1e-14; 1e-10 at best)
    #[arg(long, allow_hyphen_values = true, default_value = "1e-9")]
    pub accuracy: f64,
    /// time integrator: dopri5, dop853 or rk4 (fixed step) [default: dop853]
    #[arg(long)]
    pub solver: Option<String>,
    /// relative tolerance, for experts (overrides --accuracy) [default: from --accuracy]
    #[arg(long, allow_hyphen_values = true)]
    pub rtol: Option<f64>,
    /// absolute tolerance, dimensionless h and V, for experts (overrides
    /// --accuracy) [default: from --accuracy]
    #[arg(long, allow_hyphen_values = true)]
    pub atol: Option<f64>,
    /// fixed step for rk4, in units of the time scale t_s (unused by the
    /// other solvers: a warning says so) [default: 0.05]
    #[arg(long, allow_hyphen_values = true)]
    pub step: Option<f64>,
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
        o.accuracy = Some(self.solver.accuracy);
        if let Some(name) = &self.solver.solver {
            o.set_text("solver", name)?;
        }
        o.rtol = self.solver.rtol;
        o.atol = self.solver.atol;
        o.step = self.solver.step;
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
        for w in spec.slips() {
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

impl PhysicsArgs {
    /// The scene's options these flags give (the integrator's left to its defaults).
    pub fn options(&self) -> SceneOptions {
        SceneOptions {
            mass: Some(self.mass),
            area: Some(self.area),
            start_gap: Some(self.start_gap),
            contact: Some(match self.contact {
                ContactArg::Gw => Contact::Gw,
                ContactArg::Sphere => Contact::Sphere,
            }),
            asperity: Some(self.asperity.law()),
            adhesion: Some(!self.no_adhesion),
            damping: self.damping,
            preload: self.preload,
            viscoelastic: self.viscoelastic,
            max_reversals: Some(self.max_reversals),
            max_time: self.max_time,
            ..SceneOptions::default()
        }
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

/// Warns on stderr when the speed given with `--flag` is far above head-disk
/// practice (the rule Python shares: `gwimpact::model::validity::speed_slip`).
pub fn warn_if_fast(flag: &str, v: f64) {
    if let Some(w) = speed_slip(flag, v) {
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
    use clap::Parser;
    use gwimpact::dynamics::scene::{DEFAULT_AREA, DEFAULT_MASS, DEFAULT_START_GAP};
    use gwimpact::studies::threshold::{DEFAULT_REL_TOL, DEFAULT_V_HI, DEFAULT_V_LO};

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        scene: SceneArgs,
        #[command(flatten)]
        bracket: BracketArgs,
    }

    /// The defaults are written short for --help ("1.6e-6", not
    /// "0.0000016"): they must be the library's own.
    #[test]
    fn flag_defaults_are_the_library_defaults() {
        let f = Flags::parse_from(["x"]);
        assert_eq!(f.scene.physics.mass, DEFAULT_MASS);
        assert_eq!(f.scene.physics.area, DEFAULT_AREA);
        assert_eq!(f.scene.physics.start_gap, DEFAULT_START_GAP);
        assert_eq!(f.scene.physics.max_time, None);
        assert_eq!(f.scene.spec().unwrap(), SceneSpec::default());
        assert_eq!(f.bracket.v_lo, DEFAULT_V_LO);
        assert_eq!(f.bracket.v_hi, DEFAULT_V_HI);
        assert_eq!(f.bracket.rel_tol, DEFAULT_REL_TOL);
    }
}
