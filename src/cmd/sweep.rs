//! `gwimpact sweep`: COR against impact speed for one surface or all.

use super::{PhysicsArgs, SolverArgs, SurfaceSource, check_outputs, emit, progress};
use clap::Args;
use gwimpact::error::Result;
use gwimpact::report::ImpactRow;
use gwimpact::scene::Scene;
use gwimpact::studies::{SweepSeries, sweep_figure};
use gwimpact::surface::select;
use gwimpact::sweep::{sweep, velocities};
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
    let chosen = select(&surfaces, &a.surface)?;
    let spec = a.physics.spec(&a.solver, vs[0])?;
    // Validate the scene once before any work (the first speed stands for all).
    for s in &chosen {
        Scene::new(s, &spec)?;
    }
    progress::install_ctrlc();
    let bar = progress::bar((vs.len() * chosen.len()) as u64, "sweep");
    let mut rows = Vec::new();
    let mut series = Vec::new();
    for s in chosen {
        let law = Scene::new(s, &spec)?.force_law();
        let results = sweep(s, &spec, &law, &vs, &|| bar.inc(1), &progress::CANCEL)?;
        rows.extend(results.iter().map(|(scene, r)| ImpactRow::new(scene, r)));
        let past_yield = results
            .iter()
            .filter(|(_, r)| r.yield_check.is_significant())
            .count();
        if past_yield > 0 {
            bar.suspend(|| {
                eprintln!(
                    "warning: {}: {past_yield} of {} impacts drive summits past the CEB yield interference (elastic model past its validity; see the yield_fraction column)",
                    s.name,
                    results.len()
                )
            });
        }
        series.push(SweepSeries::new(&s.name, &results));
    }
    bar.finish_and_clear();
    let csv = gwimpact::output::csv_bytes(&rows)?;
    if let Some(path) = &a.plot {
        gwimpact::output::write_atomic(path, sweep_figure(&series, a.log)?.as_bytes())?;
    }
    emit(a.out.as_deref(), &csv)
}
