//! `gwimpact curves`: the paper's quasi-static energies and COR against h (Figs. 3-6).

use super::{Format, SurfaceSource, check_outputs, emit, parse_list};
use clap::Args;
use gwimpact::error::{Result, in_range};
use gwimpact::quasi_static::{Works, grid, works};
use gwimpact::studies::curves_figure;
use gwimpact::surface::select;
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
    /// draw the four panels of Figs. 3-6
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    source: SurfaceSource,
}

/// The largest |h| accepted: far outside the Gaussian summit heights, and a
/// compression of 1000 sigma is already past any shallow-cap asperity.
const MAX_H: f64 = 1000.0;

pub fn run(a: CurvesArgs) -> Result<()> {
    let hs = match &a.h {
        Some(list) => parse_list("h", list)?,
        None => grid(a.h_min, a.h_max, a.points)?,
    };
    let unit = "(mean separation in units of sigma)";
    if a.h.is_some() {
        for &h in &hs {
            in_range("h", h, -MAX_H, MAX_H, unit)?;
        }
    } else {
        in_range("h-min", a.h_min, -MAX_H, MAX_H, unit)?;
        in_range("h-max", a.h_max, -MAX_H, MAX_H, unit)?;
    }
    check_outputs(&[a.out.as_deref(), a.plot.as_deref()])?;
    let surfaces = a.source.load()?;
    let chosen = select(&surfaces, &a.surface)?;
    let curves: Vec<(String, Vec<Works>)> = chosen
        .iter()
        .map(|s| {
            let g = s.groups();
            (
                s.name.clone(),
                hs.par_iter().map(|&h| works(&g, h)).collect(),
            )
        })
        .collect();
    let figure = a
        .plot
        .as_ref()
        .map(|_| curves_figure(&curves))
        .transpose()?;
    let text = match (a.format, &a.out) {
        (Format::Csv, _) | (_, Some(_)) => csv(&curves),
        (Format::Table, None) => table(&curves),
    };
    if let (Some(path), Some(svg)) = (&a.plot, figure) {
        gwimpact::output::write_atomic(path, svg.as_bytes())?;
    }
    emit(a.out.as_deref(), text.as_bytes())
}

fn csv(curves: &[(String, Vec<Works>)]) -> String {
    let mut out = String::from("surface,h,wd1,wd2,wd,wl,wr,e\n");
    for (name, ws) in curves {
        for w in ws {
            out.push_str(&format!(
                "{name},{:e},{:e},{:e},{:e},{:e},{:e},{:e}\n",
                w.h, w.wd1, w.wd2, w.wd, w.wl, w.wr, w.e
            ));
        }
    }
    out
}

fn table(curves: &[(String, Vec<Works>)]) -> String {
    let mut out = format!(
        "{:<14} {:>8} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10}\n",
        "surface", "h", "W_d1*", "W_d2*", "W_d*", "W_l*", "W_r*", "e_paper"
    );
    for (name, ws) in curves {
        for w in ws {
            out.push_str(&format!(
                "{name:<14} {:>8.4} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>10.6}\n",
                w.h, w.wd1, w.wd2, w.wd, w.wl, w.wr, w.e
            ));
        }
    }
    out
}
