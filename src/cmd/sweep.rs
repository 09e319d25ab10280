//! `gwimpact sweep`: COR against impact speed for one surface or all.

use super::flags::{PhysicsArgs, SolverArgs, SurfaceSource, check_outputs};
use super::progress::Progress;
use clap::Args;
use gwimpact::error::Result;
use gwimpact::model::surface::select;
use gwimpact::output::figures::sweep_figure;
use gwimpact::output::rows::ImpactRow;
use gwimpact::output::{csv_bytes, emit, write_atomic};
use gwimpact::studies::{Monitor, SweepSeries};
use gwimpact::{Scene, sweep, velocities};
use std::path::PathBuf;

#[derive(Args)]
pub struct SweepArgs {
    /// surface name, or `all`
    #[arg(long)]
    surface: String,
    /// lowest impact speed [m/s]
    #[arg(long, allow_hyphen_values = true)]
    v_min: f64,
    /// highest impact speed [m/s]
    #[arg(long, allow_hyphen_values = true)]
    v_max: f64,
    /// number of speeds
    #[arg(long, allow_hyphen_values = true)]
    points: usize,
    /// geometric spacing (and a log velocity axis in the plot)
    #[arg(long)]
    log: bool,
    #[command(flatten)]
    physics: PhysicsArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// write the rows here instead of stdout
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// draw e, e_energy and sqrt(e_paper) against speed, threshold marked
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(a: SweepArgs) -> Result<()> {
    let vs = velocities(a.v_min, a.v_max, a.points, a.log)?;
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    let surfaces = a.source.load()?;
    let spec = a.physics.spec(a.solver.solver()?);
    // Every scene is validated (and its law built) before any impact.
    let scenes = select(&surfaces, &a.surface)?
        .into_iter()
        .map(|s| Scene::new(s, &spec))
        .collect::<Result<Vec<_>>>()?;
    let progress = Progress::new();
    progress.begin("sweep", (vs.len() * scenes.len()) as u64);
    let mut rows = Vec::new();
    let mut series = Vec::new();
    for scene in &scenes {
        let impacts = sweep(scene, &vs, &progress)?;
        rows.extend(impacts.iter().map(|r| ImpactRow::new(scene, r)));
        let past_yield = impacts
            .iter()
            .filter(|r| r.yield_check.is_significant())
            .count();
        let name = &scene.surface().name;
        if past_yield > 0 {
            progress.note(&format!(
                "warning: {name}: {past_yield} of {} impacts drive summits past the CEB yield interference (elastic model past its validity; see the yield_fraction column)",
                impacts.len()
            ));
        }
        series.push(SweepSeries::new(name, &impacts));
    }
    progress.end();
    let csv = csv_bytes(&rows)?;
    if let Some(path) = &a.plot {
        write_atomic(path, sweep_figure(&series, a.log)?.as_bytes())?;
    }
    emit(a.out.as_deref(), &csv)
}
