//! `gwimpact threshold`: the sticking threshold v_c of one surface or all.

use super::flags::{Format, PhysicsArgs, SolverArgs, SurfaceSource};
use clap::Args;
use gwimpact::error::Result;
use gwimpact::model::surface::select;
use gwimpact::output::rows::ThresholdRow;
use gwimpact::output::text::threshold_table;
use gwimpact::output::{csv_bytes, emit};
use gwimpact::studies::threshold::{Termination, check};
use gwimpact::{Engine, Scene, threshold};

#[derive(Args)]
pub struct ThresholdArgs {
    /// surface name, or `all`
    #[arg(long)]
    surface: String,
    /// lower end of the bracket [m/s]
    #[arg(long, allow_hyphen_values = true, default_value_t = 1e-3)]
    v_lo: f64,
    /// upper end of the bracket [m/s]
    #[arg(long, allow_hyphen_values = true, default_value_t = 1.0)]
    v_hi: f64,
    /// relative width of the final bracket
    #[arg(long, allow_hyphen_values = true, default_value_t = 1e-6)]
    rel_tol: f64,
    #[command(flatten)]
    physics: PhysicsArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    source: SurfaceSource,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(a: ThresholdArgs) -> Result<()> {
    check(a.v_lo, a.v_hi, a.rel_tol)?;
    let surfaces = a.source.load()?;
    let spec = a.physics.spec(a.solver.solver()?);
    // Every scene is validated before any work.
    let scenes = select(&surfaces, &a.surface)?
        .into_iter()
        .map(|s| Scene::new(s, &spec))
        .collect::<Result<Vec<_>>>()?;
    let mut results = Vec::new();
    for scene in &scenes {
        let t = threshold(scene, a.v_lo, a.v_hi, a.rel_tol, Engine::Ode)?;
        let name = scene.surface().name.clone();
        if t.termination != Termination::Converged {
            eprintln!("{name}: {}", t.termination);
        }
        results.push((name, t));
    }
    match a.format {
        Format::Csv => {
            let rows: Vec<ThresholdRow> = results
                .iter()
                .map(|(n, t)| ThresholdRow::new(n, t))
                .collect();
            emit(None, &csv_bytes(&rows)?)
        }
        Format::Table => emit(None, threshold_table(&results).as_bytes()),
    }
}
