//! `gwimpact threshold`: the sticking threshold v_c of one surface or all.

use super::flags::{BracketArgs, EngineFlag, Format, SceneArgs, SurfaceSource, check_outputs};
use super::heavy_damping::{self, Bound};
use clap::Args;
use gwimpact::dynamics::impact_by;
use gwimpact::error::{Error, Result, show};
use gwimpact::model::surface::select;
use gwimpact::output::rows::{threshold_row, transition_rows, with_scene};
use gwimpact::output::text::{threshold_table, transitions_table};
use gwimpact::output::{csv_bytes, emit};
use gwimpact::studies::threshold::{Termination, Threshold, check, impacts};
use gwimpact::studies::{self, Quiet};
use gwimpact::{Scene, SceneSpec, threshold};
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

/// The table, with what differs from the default scene above it (as `run`'s
/// summary says) and the start gap that sets v_c below it.
fn table(spec: &SceneSpec, results: &[(String, Threshold)]) -> String {
    let diff = spec.differences();
    let head = if diff.is_empty() {
        String::new()
    } else {
        format!("scene: {} (the rest as the defaults)\n", diff.join(", "))
    };
    format!(
        "{head}{}start gap d0 = {} m: with no restoring force a rebound means back at d0, so v_c depends on d0 (docs/results.md, v_c against the start gap)\n",
        threshold_table(results),
        show(spec.start_gap)
    )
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
    if spec.bearing.is_some() {
        return transitions(&a, &scenes);
    }
    let (lo, hi) = (a.bracket.v_lo, a.bracket.v_hi);
    for scene in &scenes {
        let ends = [(lo, "slower"), (hi, "faster")].map(|(v, end)| Bound {
            scene,
            velocity: v,
            at: format!("{} m/s (the bracket's {end} end)", show(v)),
        });
        let then = format!(
            "the search runs about {} impacts",
            impacts(lo, hi, a.bracket.rel_tol)
        );
        if let Some(w) = heavy_damping::warning(ends.into(), &then) {
            eprintln!("warning: {}: {w}", scene.surface().name);
        }
    }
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
        } else {
            let at = impact_by(scene, t.v_crit, a.engine.engine())?;
            let past: Vec<String> = at.limits().iter().map(|l| l.label()).collect();
            if !past.is_empty() {
                eprintln!(
                    "warning: {name}: the impact at v_c is past the model's limits: {} (docs/MODEL.md, where the model holds)",
                    past.join(", ")
                );
            }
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
        (Format::Table, None) => emit(None, table(&spec, &results).as_bytes())?,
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

/// With the air bearing: every change of outcome along v_in in the bracket
/// ([`gwimpact::studies::transitions`]), one row per transition; exit 1 when
/// a surface has none (as a threshold search with no answer).
fn transitions(a: &ThresholdArgs, scenes: &[Scene]) -> Result<()> {
    let (lo, hi, tol) = (a.bracket.v_lo, a.bracket.v_hi, a.bracket.rel_tol);
    let mut results = Vec::new();
    let mut rows = Vec::new();
    for scene in scenes {
        let t = studies::transitions::transitions(scene, lo, hi, tol, a.engine.engine(), &Quiet)?;
        let name = scene.surface().name.clone();
        rows.extend(with_scene("", scene, transition_rows(&name, &t)));
        results.push((name, t));
    }
    match (a.format, &a.out) {
        (Format::Csv, _) | (_, Some(_)) => emit(a.out.as_deref(), &csv_bytes(&rows)?)?,
        (Format::Table, None) => emit(None, transitions_table(&results).as_bytes())?,
    }
    let none: Vec<&str> = results
        .iter()
        .filter(|(_, t)| t.list.is_empty())
        .map(|(n, _)| n.as_str())
        .collect();
    if none.is_empty() {
        return Ok(());
    }
    Err(Error::Failed {
        what: "threshold".into(),
        message: format!(
            "no change of outcome in [{}, {}] m/s for {} (the bearing run is the same class over the whole bracket: widen it)",
            show(lo),
            show(hi),
            none.join(", ")
        ),
    })
}
