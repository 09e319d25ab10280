//! `gwimpact touchdown`: the quasi-static touchdown and takeoff of a slider
//! on its air bearing (docs/MODEL.md section 15), of one surface or all.

use super::flags::{FigureWidth, Format, SceneArgs, SurfaceSource, check_figure, check_outputs};
use clap::Args;
use gwimpact::Scene;
use gwimpact::error::{Error, Param, Result};
use gwimpact::model::surface::select;
use gwimpact::output::figures::{TouchdownPanel, touchdown_figure};
use gwimpact::output::rows::{TouchdownRow, touchdown_curve_rows, touchdown_limits, with_scene};
use gwimpact::output::text::touchdown_table;
use gwimpact::output::{csv_bytes, emit, write_atomic, write_figure};
use gwimpact::studies::touchdown::{self, Holds};
use std::path::PathBuf;

#[derive(Args)]
pub struct TouchdownArgs {
    /// surface name, or `all`
    #[arg(long)]
    surface: String,
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// print a table or CSV
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// write the rows as CSV to this file (with the scene's columns)
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// write the equilibrium curves to this CSV: d* against d_f on both
    /// branches, stable or not (with the scene's columns)
    #[arg(long, value_name = "FILE.csv")]
    curves: Option<PathBuf>,
    /// spacings per branch and part of the curves (twice this per branch)
    #[arg(long, default_value_t = 400, allow_hyphen_values = true)]
    points: i64,
    /// draw d* against d_f on both branches, the folds and the jumps: the
    /// loop (SVG, PNG at 300 dpi or PDF, as the extension says)
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
}

/// The margin of the curves around the path \[sigma\].
const MARGIN: f64 = 1.0;

pub fn run(a: TouchdownArgs) -> Result<()> {
    if !(2..=100_000).contains(&a.points) {
        return Err(Error::invalid(
            Param::Points,
            a.points,
            "must be in [2, 100000]",
        ));
    }
    check_outputs(&[a.out.as_deref(), a.curves.as_deref(), a.plot.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    let surfaces = a.source.load()?;
    let spec = a.scene.spec()?;
    // Every scene is validated, and refused without a bearing, before any work.
    let scenes = select(&surfaces, &a.surface)?
        .into_iter()
        .map(|s| {
            let scene = Scene::new(s, &spec)?;
            touchdown::balance(&scene)?;
            Ok(scene)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut done = Vec::new();
    let mut failed = Vec::new();
    for scene in &scenes {
        match touchdown::folds(scene) {
            Ok(f) => done.push((scene, f)),
            Err(Error::Failed { message, .. }) => failed.push(message),
            Err(e) => return Err(e),
        }
    }
    let rows: Vec<_> = done
        .iter()
        .map(|(scene, f)| (TouchdownRow::new(scene, f), touchdown_limits(scene, f)))
        .collect();
    let n = a.points as usize;
    let curves: Vec<_> = done
        .iter()
        .map(|(scene, f)| {
            let b = touchdown::balance(scene)?;
            Ok(touchdown::curves(&b, f, n, MARGIN))
        })
        .collect::<Result<_>>()?;
    if !done.is_empty() {
        if let Some(path) = &a.plot {
            let panels: Vec<TouchdownPanel> = done
                .iter()
                .zip(&curves)
                .map(|((scene, f), c)| TouchdownPanel {
                    name: &scene.surface().name,
                    sigma: scene.surface().sigma,
                    folds: f,
                    curves: c,
                    landing: Holds::at(scene.surface(), scene.spec().area, f.landing.spacing),
                })
                .collect();
            write_figure(path, &touchdown_figure(&panels, &layout)?)?;
        }
        if let Some(path) = &a.curves {
            let rows: Vec<_> = done
                .iter()
                .zip(&curves)
                .flat_map(|((scene, _), c)| with_scene("", scene, touchdown_curve_rows(scene, c)))
                .collect();
            write_atomic(path, &csv_bytes(&rows)?)?;
        }
        let csv: Vec<_> = done
            .iter()
            .zip(&rows)
            .flat_map(|((scene, _), (r, _))| with_scene("", scene, [r.clone()]))
            .collect();
        match (a.format, &a.out) {
            (Format::Csv, _) | (_, Some(_)) => emit(a.out.as_deref(), &csv_bytes(&csv)?)?,
            (Format::Table, None) => emit(None, touchdown_table(&rows).as_bytes())?,
        }
    }
    if failed.is_empty() {
        return Ok(());
    }
    Err(Error::Failed {
        what: "touchdown".into(),
        message: failed.join("; "),
    })
}
