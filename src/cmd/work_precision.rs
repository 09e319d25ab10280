//! `gwimpact work-precision`: error against run time for every integrator.

use super::{PhysicsArgs, SolverArgs, SurfaceSource, emit};
use clap::Args;
use gwimpact::error::{Result, positive};
use gwimpact::output::{csv_bytes, write_atomic};
use gwimpact::scene::Scene;
use gwimpact::surface::select;
use gwimpact::work_precision::{figure, measure};
use std::path::PathBuf;

#[derive(Args)]
pub struct WorkPrecisionArgs {
    /// surface name
    #[arg(long)]
    surface: String,
    /// impact speed [m/s]
    #[arg(long)]
    velocity: f64,
    #[command(flatten)]
    physics: PhysicsArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// timed runs per configuration (the median is reported)
    #[arg(long, default_value_t = 15)]
    repeats: usize,
    /// write the CSV here instead of stdout
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// draw the log-log error against time diagram
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(a: WorkPrecisionArgs) -> Result<()> {
    positive("velocity", a.velocity)?;
    let surfaces = a.source.load()?;
    let surface = select(&surfaces, &a.surface)?[0];
    let defaults = SolverArgs {
        solver: "dop853".into(),
        rtol: 1e-10,
        atol: 1e-12,
        step: 0.05,
    };
    let scene = Scene::new(surface, &a.physics.spec(&defaults, a.velocity)?)?;
    let law = scene.force_law();
    let points = measure(&scene, &law, a.repeats)?;
    if let Some(path) = &a.plot {
        let title = format!("{} at {} m/s", surface.name, a.velocity);
        write_atomic(path, figure(&points, &title)?.as_bytes())?;
    }
    emit(a.out.as_deref(), &csv_bytes(&points)?)
}
