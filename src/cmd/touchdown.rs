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
use gwimpact::studies::touchdown::{self, Holds, ramp};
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
    /// run the slow ramp at this rate R [m/s], or at several
    /// (comma-separated: one row each, the convergence table): d_f lowered
    /// from --ramp-top through touchdown to --ramp-bottom and raised back,
    /// the slider's motion integrated; the table, --out and --plot are then
    /// the ramp's (docs/MODEL.md section 15)
    #[arg(
        long,
        value_name = "R[,R..]",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    ramp: Vec<f64>,
    /// the flying height the ramp starts and ends at \[m\] (default
    /// d_TO + 0.2 (d_TO - d_TD); must be above d_TD)
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    ramp_top: Option<f64>,
    /// the flying height the ramp turns at \[m\] (default d_TD - 0.2 (d_TO - d_TD))
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    ramp_bottom: Option<f64>,
    /// write the ramp's trace (t, d_f, spacing, speed, force, leg) to this
    /// CSV, every accepted step (one rate)
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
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
    ramp_checks(&a)?;
    check_outputs(&[
        a.out.as_deref(),
        a.curves.as_deref(),
        a.plot.as_deref(),
        a.trace.as_deref(),
    ])?;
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
    if !done.is_empty() && !a.ramp.is_empty() {
        ramps(&a, &done, &curves, &layout)?;
    } else if !done.is_empty() {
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
    if !done.is_empty()
        && let Some(path) = &a.curves
    {
        let rows: Vec<_> = done
            .iter()
            .zip(&curves)
            .flat_map(|((scene, _), c)| with_scene("", scene, touchdown_curve_rows(scene, c)))
            .collect();
        write_atomic(path, &csv_bytes(&rows)?)?;
    }
    if failed.is_empty() {
        return Ok(());
    }
    Err(Error::Failed {
        what: "touchdown".into(),
        message: failed.join("; "),
    })
}

/// The ramp's flags, checked before any work: the library's checks
/// ([`ramp::check_flags`]), the trace without a rate, and a figure or trace
/// of one rate only.
fn ramp_checks(a: &TouchdownArgs) -> Result<()> {
    ramp::check_flags(&a.ramp, a.ramp_top, a.ramp_bottom)?;
    if let (true, Some(t)) = (a.ramp.is_empty(), &a.trace) {
        return Err(ramp::needs_rate(Param::Trace, t.display().to_string()));
    }
    if a.ramp.len() > 1 && (a.plot.is_some() || a.trace.is_some()) {
        return Err(Error::invalid(
            Param::Ramp,
            a.ramp
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>()
                .join(","),
            "--plot and --trace draw one ramp: give one rate",
        ));
    }
    Ok(())
}

/// `--ramp`: every (surface, rate) checked first (the budget among them),
/// then run; the table or `--out` rows, `--trace`, and `--plot` over the
/// quasi-static loop.
fn ramps(
    a: &TouchdownArgs,
    done: &[(&Scene, touchdown::Folds)],
    curves: &[Vec<touchdown::CurvePoint>],
    layout: &gwimpact::output::plot::Layout,
) -> Result<()> {
    use gwimpact::output::figures::{RampPanel, ramp_figure};
    use gwimpact::output::rows::{RampRow, ramp_trace_rows};
    use gwimpact::output::text::ramp_table;
    use touchdown::ramp::{Protocol, RampSpec, run};
    let mut jobs = Vec::new();
    for (scene, folds) in done {
        for &rate in &a.ramp {
            let spec = RampSpec {
                rate,
                top: a.ramp_top,
                bottom: a.ramp_bottom,
            };
            jobs.push((*scene, folds, rate, Protocol::new(scene, folds, &spec)?));
        }
    }
    let keep = a.plot.is_some() || a.trace.is_some();
    let runs = jobs
        .iter()
        .map(|(scene, folds, _, p)| run(scene, folds, p, keep))
        .collect::<Result<Vec<_>>>()?;
    if let Some(path) = &a.trace {
        let rows: Vec<_> = jobs
            .iter()
            .zip(&runs)
            .flat_map(|((scene, ..), r)| ramp_trace_rows(scene, &r.trace))
            .collect();
        write_atomic(path, &csv_bytes(&rows)?)?;
    }
    if let Some(path) = &a.plot {
        let panels: Vec<RampPanel> = jobs
            .iter()
            .zip(&runs)
            .zip(curves)
            .map(|(((scene, folds, rate, _), r), c)| RampPanel {
                loop_: TouchdownPanel {
                    name: &scene.surface().name,
                    sigma: scene.surface().sigma,
                    folds,
                    curves: c,
                    landing: Holds::at(scene.surface(), scene.spec().area, folds.landing.spacing),
                },
                run: r,
                rate: *rate,
                deepest: Holds::at(scene.surface(), scene.spec().area, r.h_min),
            })
            .collect();
        write_figure(path, &ramp_figure(&panels, layout)?)?;
    }
    let rows: Vec<_> = jobs
        .iter()
        .zip(&runs)
        .map(|((scene, folds, rate, _), r)| (*scene, RampRow::new(scene, folds, r, *rate)))
        .collect();
    match (a.format, &a.out) {
        (Format::Csv, _) | (_, Some(_)) => {
            let csv: Vec<_> = rows
                .iter()
                .flat_map(|(scene, r)| with_scene("", scene, [r.clone()]))
                .collect();
            emit(a.out.as_deref(), &csv_bytes(&csv)?)
        }
        (Format::Table, None) => {
            let rows: Vec<_> = rows.into_iter().map(|(_, r)| r).collect();
            emit(None, ramp_table(&rows).as_bytes())
        }
    }
}
