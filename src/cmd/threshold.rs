//! `gwimpact threshold`: the sticking threshold v_c of one surface or all.

use super::flags::{BracketArgs, EngineFlag, Format, SceneArgs, SurfaceSource, check_outputs};
use clap::Args;
use gwimpact::error::{Error, Result, show};
use gwimpact::model::surface::select;
use gwimpact::output::rows::{threshold_row, with_scene};
use gwimpact::output::text::threshold_table;
use gwimpact::output::{csv_bytes, emit};
use gwimpact::studies::threshold::{Termination, check};
use gwimpact::{Scene, threshold};
use std::path::PathBuf;

#[derive(Args)]
pub struct ThresholdArgs {
    /// surface name, or `all`
    #[arg(long)]
    surface: String,
    #[command(flatten)]
    bracket: BracketArgs,
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    engine: EngineFlag,
    #[command(flatten)]
    source: SurfaceSource,
    /// print a table or CSV; the iter column counts the impacts simulated
    /// (32 for the scan of the bracket, then one per bisection)
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// write the rows as CSV to this file (with the scene's columns)
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
}

pub fn run(a: ThresholdArgs) -> Result<()> {
    check(a.bracket.v_lo, a.bracket.v_hi, a.bracket.rel_tol)?;
    check_outputs(&[a.out.as_deref()])?;
    let surfaces = a.source.load()?;
    let spec = a.scene.spec()?;
    // Every scene is validated before any work.
    let scenes = select(&surfaces, &a.surface)?
        .into_iter()
        .map(|s| Scene::new(s, &spec))
        .collect::<Result<Vec<_>>>()?;
    let mut results = Vec::new();
    let mut failed = Vec::new();
    for scene in &scenes {
        let t = threshold(
            scene,
            a.bracket.v_lo,
            a.bracket.v_hi,
            a.bracket.rel_tol,
            a.engine.engine(),
        )?;
        let name = scene.surface().name.clone();
        if t.termination != Termination::Converged {
            eprintln!("{name}: {}", t.termination);
            failed.push(name.clone());
        }
        results.push((name, t));
    }
    let rows: Vec<_> = scenes
        .iter()
        .zip(&results)
        .flat_map(|(scene, (n, t))| with_scene("", scene, [threshold_row(n, t)]))
        .collect();
    match (a.format, &a.out) {
        (Format::Csv, _) | (_, Some(_)) => emit(a.out.as_deref(), &csv_bytes(&rows)?)?,
        (Format::Table, None) => emit(None, threshold_table(&results).as_bytes())?,
    }
    if failed.is_empty() {
        return Ok(());
    }
    Err(Error::Failed {
        what: "threshold".into(),
        message: format!(
            "no converged threshold in [{}, {}] m/s for {} (see above)",
            show(a.bracket.v_lo),
            show(a.bracket.v_hi),
            failed.join(", ")
        ),
    })
}
