//! `gwimpact fit`: the model's parameters fitted to measured e against speed.

use super::flags::{
    BracketArgs, EngineFlag, FigureWidth, SceneArgs, SurfaceSource, check_figure, check_outputs,
    one_surface,
};
use super::progress::Progress;
use clap::Args;
use gwimpact::error::Result;
use gwimpact::input::csv_table::read_text;
use gwimpact::output::fit_figure::fit_figure;
use gwimpact::output::fit_report::{fit_params_bytes, fit_residuals_bytes, fit_text};
use gwimpact::output::{emit, write_atomic, write_figure};
use gwimpact::studies::fit::{FitData, FitParam, FitSpec, curves, fit, profile};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args)]
pub struct FitArgs {
    /// the measurements: CSV with columns velocity [m/s] and e, optionally
    /// e_err (one standard deviation, on every row; absent: unweighted) and
    /// outcome (rebound or stuck; a stuck measurement is e = 0)
    #[arg(long, value_name = "FILE.csv")]
    data: PathBuf,
    /// the base surface: the fit starts from its values, and what is not
    /// fitted comes from it (and from the flags)
    #[arg(long)]
    surface: String,
    /// a parameter to fit, once per parameter (1 to 3): any map axis
    /// parameter but velocity (eta, R, sigma, gamma, K, Y, eps, nu, mass,
    /// area, start_gap, damping, preload, viscoelastic), within LO:HI
    /// [default: its valid range], on a log scale with :log
    #[arg(
        long = "fit",
        value_name = "PARAM[=LO:HI][:log]",
        required = true,
        allow_hyphen_values = true
    )]
    fit: Vec<String>,
    /// the bracket of the fitted scene's threshold search
    #[command(flatten)]
    bracket: BracketArgs,
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    engine: EngineFlag,
    #[command(flatten)]
    source: SurfaceSource,
    /// write one row per fitted parameter (estimate, std_error, bounds,
    /// correlations, then the fitted scene), the settings and results in
    /// comment lines
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// write one row per measurement: e, the fitted and the starting e, the residual
    #[arg(long, value_name = "FILE.csv")]
    residuals: Option<PathBuf>,
    /// draw the data (error bars) against the fitted and starting e(v), v_c
    /// marked, the residuals, and for one parameter the profile of chi^2
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
}

/// The fit's inputs from the flags, checked as a whole before any work.
fn spec(a: &FitArgs) -> Result<FitSpec> {
    let params = a
        .fit
        .iter()
        .map(|t| FitParam::parse(t))
        .collect::<Result<Vec<_>>>()?;
    let file = a.data.display().to_string();
    let data = FitData::parse(&file, &read_text(&a.data)?)?;
    if let Some(w) = data.slip() {
        eprintln!("warning: {w}");
    }
    let surfaces = a.source.load()?;
    let spec = FitSpec {
        surface: one_surface(&surfaces, &a.surface, "fit")?.clone(),
        scene: a.scene.spec()?,
        params,
        data,
        engine: a.engine.engine(),
        v_lo: a.bracket.v_lo,
        v_hi: a.bracket.v_hi,
        rel_tol: a.bracket.rel_tol,
        surfaces_file: a.source.surfaces.as_ref().map(|p| p.display().to_string()),
    };
    spec.check()?;
    Ok(spec)
}

pub fn run(a: FitArgs) -> Result<()> {
    let spec = spec(&a)?;
    check_outputs(&[a.out.as_deref(), a.residuals.as_deref(), a.plot.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    let started = Instant::now();
    let progress = Progress::new();
    let r = fit(&spec, &progress)?;
    let seconds = started.elapsed().as_secs_f64();
    if let Some(p) = &a.out {
        write_atomic(p, &fit_params_bytes(&spec, &r)?)?;
    }
    if let Some(p) = &a.residuals {
        write_atomic(p, &fit_residuals_bytes(&spec, &r)?)?;
    }
    if let Some(p) = &a.plot {
        let curve = curves(&spec, &r, &progress)?;
        let profile = profile(&spec, &r, &progress)?;
        write_figure(p, &fit_figure(&spec, &r, &curve, &profile, &layout)?)?;
    }
    emit(None, fit_text(&spec, &r).as_bytes())?;
    for w in &r.warnings {
        eprintln!("warning: {w}");
    }
    eprintln!(
        "fit: {} parameters to {} measurements, {} impacts in {seconds:.2} s",
        spec.params.len(),
        spec.data.points.len(),
        r.impacts
    );
    Ok(())
}
