//! `gwimpact work-precision`: error against run time for every integrator.

use super::flags::{
    PhysicsArgs, SurfaceSource, check_outputs, check_svg, one_surface, warn_if_fast,
};
use clap::Args;
use gwimpact::error::{Error, Param, Result};
use gwimpact::output::figures::work_precision_figure;
use gwimpact::output::rows::{SceneColumns, WorkPrecisionRow};
use gwimpact::output::{csv_bytes, emit, write_atomic};
use gwimpact::studies::work_precision::measure;
use gwimpact::{Scene, Solver};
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
    gwimpact::dynamics::scene::check_speed(Param::Velocity, a.velocity)?;
    warn_if_fast("velocity", a.velocity);
    if !(1..=MAX_REPEATS).contains(&a.repeats) {
        return Err(Error::invalid(
            Param::Repeats,
            a.repeats,
            &format!("must be in [1, {MAX_REPEATS}]"),
        ));
    }
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    check_svg(a.plot.as_deref())?;
    let surfaces = a.source.load()?;
    let surface = one_surface(&surfaces, &a.surface, "work-precision")?;
    let scene = Scene::new(surface, &a.physics.spec(Solver::default()))?;
    scene
        .require_conservative("work-precision")
        .map_err(|e| e.with_hint("leave out --damping"))?;
    let (points, failures) = measure(&scene, a.velocity, a.repeats)?;
    for f in &failures {
        eprintln!(
            "warning: {} at {:e} left out: {}",
            f.solver, f.tolerance, f.reason
        );
    }
    if let Some(path) = &a.plot {
        let title = format!("{} at {} m/s", surface.name, a.velocity);
        write_atomic(path, work_precision_figure(&points, &title)?.as_bytes())?;
    }
    let sc = SceneColumns::new("", &scene);
    let rows: Vec<_> = points
        .iter()
        .map(|p| (WorkPrecisionRow::new(p), &sc))
        .collect();
    emit(a.out.as_deref(), &csv_bytes(&rows)?)
}
