//! Subcommands, one file each, and the flags they share.

mod curves;
mod progress;
mod run;
mod simulate;
mod surfaces;
mod sweep;
mod threshold;
mod work_precision;

use clap::{Args, Parser, Subcommand, ValueEnum};
use gwimpact::error::{Error, Result};
use gwimpact::force::Contact;
use gwimpact::scene::{self, Method, SceneSpec, Solver, Terms};
use gwimpact::surface::{self, Surface};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "gwimpact",
    version,
    about = "Impact dynamics of a slider on an adhesive rough (Greenwood-Williamson) surface"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the surfaces (Table 1) with their dimensionless groups
    Surfaces(surfaces::SurfacesArgs),

    /// The paper's quasi-static work curves and COR against mean separation (Figs. 3-6)
    Curves(curves::CurvesArgs),
    /// The main job: sweeps, thresholds, comparison and the paper's curves for a scenes CSV
    Run(run::RunArgs),
    /// Simulate one impact
    Simulate(simulate::SimulateArgs),
    /// COR against impact speed (parallel sweep)
    Sweep(sweep::SweepArgs),
    /// The sticking threshold: the speed below which the slider does not come back
    Threshold(threshold::ThresholdArgs),
    /// Error against run time for every integrator and tolerance
    WorkPrecision(work_precision::WorkPrecisionArgs),
}

/// Runs the chosen subcommand.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Surfaces(a) => surfaces::run(a),

        Command::Curves(a) => curves::run(a),
        Command::Run(a) => run::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Threshold(a) => threshold::run(a),
        Command::WorkPrecision(a) => work_precision::run(a),
    }
}

/// Output format of results on stdout.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    Table,
    Csv,
}

/// Where surfaces come from.
#[derive(Args, Clone)]
pub struct SurfaceSource {
    /// CSV of surfaces (columns name,eta,R,sigma,gamma,K,Y,eps,t); default: the built-in Table 1
    #[arg(long, value_name = "FILE")]
    pub surfaces: Option<PathBuf>,
}

impl SurfaceSource {
    pub fn load(&self) -> Result<Vec<Surface>> {
        surface::load_surfaces(self.surfaces.as_deref())
    }
}

/// Contact geometry flag.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ContactArg {
    Gw,
    Sphere,
}

/// Physics flags of a scene (SI units).
#[derive(Args, Clone)]
pub struct PhysicsArgs {
    /// slider mass [kg]
    #[arg(long, allow_hyphen_values = true, default_value_t = scene::DEFAULT_MASS)]
    pub mass: f64,
    /// nominal contact area A_n [m^2]
    #[arg(long, allow_hyphen_values = true, default_value_t = scene::DEFAULT_AREA)]
    pub area: f64,
    /// start (and rebound) gap d0 [m]
    #[arg(long, allow_hyphen_values = true, default_value_t = scene::DEFAULT_START_GAP)]
    pub start_gap: f64,
    /// contact model: GW ensemble or one smooth sphere of radius R
    #[arg(long, value_enum, default_value_t = ContactArg::Gw)]
    pub contact: ContactArg,
    /// drop adhesion and pull-off (as gamma = 0)
    #[arg(long)]
    pub no_adhesion: bool,
    /// viscous damping c [N s/m] (optional term; rate-dependent)
    #[arg(long, allow_hyphen_values = true)]
    pub damping: Option<f64>,
    /// constant force towards the disk [N] (optional term)
    #[arg(long, allow_hyphen_values = true)]
    pub preload: Option<f64>,
    /// reversals before the run is called captured
    #[arg(long, allow_hyphen_values = true, default_value_t = scene::DEFAULT_MAX_REVERSALS)]
    pub max_reversals: u32,
    /// simulated time before the run is called captured [s]
    #[arg(long, allow_hyphen_values = true, default_value_t = scene::DEFAULT_MAX_TIME)]
    pub max_time: f64,
}

/// Integrator flags.
#[derive(Args, Clone)]
pub struct SolverArgs {
    /// time integrator: dopri5, dop853 or rk4 (fixed step)
    #[arg(long, default_value = "dop853")]
    pub solver: String,
    /// relative tolerance
    #[arg(long, allow_hyphen_values = true, default_value_t = Solver::default().rtol)]
    pub rtol: f64,
    /// absolute tolerance (dimensionless h and V)
    #[arg(long, allow_hyphen_values = true, default_value_t = Solver::default().atol)]
    pub atol: f64,
    /// fixed step for rk4, in units of t_s
    #[arg(long, allow_hyphen_values = true, default_value_t = Solver::default().step)]
    pub step: f64,
}

impl SolverArgs {
    pub fn solver(&self) -> Result<Solver> {
        Ok(Solver {
            method: self.solver.parse::<Method>()?,
            rtol: self.rtol,
            atol: self.atol,
            step: self.step,
        })
    }
}

impl PhysicsArgs {
    /// The scene spec at `velocity` (validated later by `Scene::new`).
    pub fn spec(&self, solver: &SolverArgs, velocity: f64) -> Result<SceneSpec> {
        Ok(SceneSpec {
            mass: self.mass,
            area: self.area,
            start_gap: self.start_gap,
            velocity,
            contact: match self.contact {
                ContactArg::Gw => Contact::Gw,
                ContactArg::Sphere => Contact::Sphere,
            },
            adhesion: !self.no_adhesion,
            terms: Terms {
                damping: self.damping,
                preload: self.preload,
            },
            solver: solver.solver()?,
            max_reversals: self.max_reversals,
            max_time: self.max_time,
        })
    }
}

/// Parses "3,2,0.5,-1" into numbers; `flag` names it in errors.
pub fn parse_list(flag: &str, text: &str) -> Result<Vec<f64>> {
    if text.trim().is_empty() {
        return Err(Error::invalid(
            flag,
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
                    flag,
                    format!("\"{text}\""),
                    &format!("entry {} (\"{t}\") is not a finite number", i + 1),
                )),
            }
        })
        .collect()
}

/// Refuses output paths that cannot be written (missing folder, a folder) before
/// any work, so a failing command creates no file and leaves existing ones intact.
pub fn check_outputs(paths: &[Option<&std::path::Path>]) -> Result<()> {
    for p in paths.iter().flatten() {
        gwimpact::output::check_writable(p)?;
    }
    Ok(())
}

/// The one surface named `name` (`all` is refused: `command` takes one surface).
pub fn one_surface<'a>(surfaces: &'a [Surface], name: &str, command: &str) -> Result<&'a Surface> {
    if name == "all" {
        let known: Vec<&str> = surfaces.iter().map(|s| s.name.as_str()).collect();
        return Err(Error::invalid(
            "surface",
            name,
            &format!("{command} takes one surface (one of {})", known.join(", ")),
        ));
    }
    Ok(surface::select(surfaces, name)?[0])
}

/// Writes `bytes` to `path` atomically, or to stdout when `path` is None.
pub fn emit(path: Option<&std::path::Path>, bytes: &[u8]) -> Result<()> {
    match path {
        Some(p) => gwimpact::output::write_atomic(p, bytes),
        None => {
            use std::io::Write;
            let mut out = std::io::stdout().lock();
            out.write_all(bytes)
                .and_then(|_| out.flush())
                .map_err(|e| Error::Io {
                    path: "<stdout>".into(),
                    message: e.to_string(),
                })
        }
    }
}

/// Formats a number for tables: 6 significant digits.
pub fn sig(v: f64) -> String {
    if v == 0.0 || (1e-3..1e5).contains(&v.abs()) {
        format!("{:.6}", v)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        format!("{v:.5e}")
    }
}
