//! `gwimpact work-precision`: error against run time for every integrator.

use super::{PhysicsArgs, SolverArgs, SurfaceSource, check_outputs, emit, one_surface};
use clap::Args;
use gwimpact::error::{Error, Result};
use gwimpact::output::{csv_bytes, write_atomic};
use gwimpact::scene::{Scene, Solver};
use gwimpact::work_precision::{figure, measure};
use std::path::PathBuf;

#[derive(Args)]
pub struct WorkPrecisionArgs {
    /// surface name
    #[arg(long)]
    surface: String,
    /// impact speed [m/s]
    #[arg(long, allow_hyphen_values = true)]
    velocity: f64,
    #[command(flatten)]
    physics: PhysicsArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// timed runs per configuration (the median is reported)
    #[arg(long, allow_hyphen_values = true, default_value_t = 15)]
    repeats: usize,
    /// write the CSV here instead of stdout
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// draw the log-log error against time diagram
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// The most timed runs per configuration (49 configurations are measured).
const MAX_REPEATS: usize = 1000;

pub fn run(a: WorkPrecisionArgs) -> Result<()> {
    gwimpact::sweep::check_speed("velocity", a.velocity)?;
    if !(1..=MAX_REPEATS).contains(&a.repeats) {
        return Err(Error::invalid(
            "repeats",
            a.repeats,
            &format!("must be in [1, {MAX_REPEATS}]"),
        ));
    }
    if let Some(c) = a.physics.damping.filter(|&c| c != 0.0) {
        return Err(Error::invalid(
            "damping",
            gwimpact::error::show(c),
            "work-precision compares with the exact solution, which rate-dependent terms exclude (leave out --damping)",
        ));
    }
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    let surfaces = a.source.load()?;
    let surface = one_surface(&surfaces, &a.surface, "work-precision")?;
    let defaults = SolverArgs {
        solver: "dop853".into(),
        rtol: Solver::default().rtol,
        atol: Solver::default().atol,
        step: 0.05,
    };
    let scene = Scene::new(surface, &a.physics.spec(&defaults, a.velocity)?)?;
    let law = scene.force_law();
    let (points, failures) = measure(&scene, &law, a.repeats)?;
    for f in &failures {
        eprintln!(
            "warning: {} at {:e} left out: {}",
            f.solver, f.tolerance, f.reason
        );
    }
    if let Some(path) = &a.plot {
        let title = format!("{} at {} m/s", surface.name, a.velocity);
        write_atomic(path, figure(&points, &title)?.as_bytes())?;
    }
    emit(a.out.as_deref(), &csv_bytes(&points)?)
}
