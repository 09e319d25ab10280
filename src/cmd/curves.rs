//! `gwimpact curves`: the paper's quasi-static energies and COR against h (Figs. 3-6).

use super::flags::{
    AsperityArg, FigureWidth, Format, SurfaceSource, check_figure, check_outputs, parse_list,
};
use clap::Args;
use gwimpact::error::{Param, Result};
use gwimpact::model::Asperity;
use gwimpact::model::Works;
use gwimpact::model::quasi_static::{check_h, plastic_law, plastic_work, separations, works};
use gwimpact::model::surface::select;
use gwimpact::output::figures::curves_figure;
use gwimpact::output::rows::curves_rows;
use gwimpact::output::text::curves_table;
use gwimpact::output::{csv_bytes, emit, write_figure};
use rayon::prelude::*;
use std::path::PathBuf;

#[derive(Args)]
pub struct CurvesArgs {
    /// surface name, or `all`
    #[arg(long)]
    surface: String,
    /// largest mean separation h = d/sigma
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    h_max: f64,
    /// smallest mean separation
    #[arg(long, default_value_t = -3.0, allow_hyphen_values = true)]
    h_min: f64,
    /// grid points from h-min to h-max
    #[arg(long, allow_hyphen_values = true, default_value_t = 121)]
    points: usize,
    /// evaluate at exactly these h (comma-separated) instead of the grid
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    h: Option<String>,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// write the CSV here (instead of stdout)
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// draw the four panels of Figs. 3-6 (and W_p* with --asperity)
    /// (SVG, PNG at 300 dpi or PDF, as the extension says)
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
    /// add the plastic work W_p* of this asperity law (kogut-etsion; GW ensemble)
    #[arg(long, value_enum, default_value_t = AsperityArg::Elastic)]
    asperity: AsperityArg,
    #[command(flatten)]
    source: SurfaceSource,
}

pub fn run(a: CurvesArgs) -> Result<()> {
    let hs = match &a.h {
        Some(list) => parse_list(Param::H, list)?,
        None => separations(a.h_min, a.h_max, a.points)?,
    };
    if a.h.is_some() {
        for &h in &hs {
            check_h(Param::H, h)?;
        }
    } else {
        check_h(Param::HMin, a.h_min)?;
        check_h(Param::HMax, a.h_max)?;
    }
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    let asperity = a.asperity.law();
    let surfaces = a.source.load()?;
    let chosen = select(&surfaces, &a.surface)?;
    let curves: Vec<(String, Vec<Works>)> = chosen
        .iter()
        .map(|s| {
            let g = s.groups();
            let law = (asperity != Asperity::Elastic)
                .then(|| plastic_law(s, asperity))
                .transpose()?;
            let at = |h: f64| Works {
                wp: law.as_ref().map(|l| plastic_work(l.as_ref(), h)),
                ..works(&g, h)
            };
            Ok((s.name.clone(), hs.par_iter().map(|&h| at(h)).collect()))
        })
        .collect::<Result<_>>()?;
    let figure = a
        .plot
        .as_ref()
        .map(|_| curves_figure(&curves, &layout))
        .transpose()?;
    let text = match (a.format, &a.out) {
        (Format::Csv, _) | (_, Some(_)) => csv_bytes(&curves_rows(&curves))?,
        (Format::Table, None) => curves_table(&curves).into_bytes(),
    };
    if let (Some(path), Some(svg)) = (&a.plot, figure) {
        write_figure(path, &svg)?;
    }
    emit(a.out.as_deref(), &text)
}
