//! `gwimpact surfaces`: the raw inputs and derived groups of every surface.

use super::{Format, SurfaceSource, emit, sig};
use clap::Args;
use gwimpact::error::Result;

#[derive(Args)]
pub struct SurfacesArgs {
    #[command(flatten)]
    source: SurfaceSource,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(a: SurfacesArgs) -> Result<()> {
    let surfaces = a.source.load()?;
    let mut out = String::new();
    match a.format {
        Format::Csv => {
            out.push_str("name,eta,R,sigma,gamma,K,Y,eps,t,A0,B0,R0,eps0,t0\n");
            for s in &surfaces {
                let g = s.groups();
                let cells = [
                    s.eta, s.r, s.sigma, s.gamma, s.k, s.y, s.eps, s.t, g.a0, g.b0, g.r0, g.eps0,
                    g.t0,
                ];
                let cells: Vec<String> = cells.iter().map(|v| format!("{v:e}")).collect();
                out.push_str(&format!("{},{}\n", s.name, cells.join(",")));
            }
        }
        Format::Table => {
            out.push_str(&format!(
                "{:<14} {:>11} {:>11} {:>11} {:>6} {:>11} {:>9} {:>9} {:>9} | {:>10} {:>10} {:>9} {:>7} {:>6}\n",
                "name", "eta[1/m2]", "R[m]", "sigma[m]", "gamma", "K[Pa]", "Y[Pa]", "eps[m]", "t[m]", "A0", "B0", "R0", "eps0", "t0"
            ));
            for s in &surfaces {
                let g = s.groups();
                out.push_str(&format!(
                    "{:<14} {:>11.4e} {:>11.4e} {:>11.4e} {:>6} {:>11.4e} {:>9.2e} {:>9.2e} {:>9.2e} | {:>10.4e} {:>10.4e} {:>9.0} {:>7.4} {:>6.3}\n",
                    s.name, s.eta, s.r, s.sigma, sig(s.gamma), s.k, s.y, s.eps, s.t, g.a0, g.b0, g.r0, g.eps0, g.t0
                ));
            }
        }
    }
    emit(None, out.as_bytes())
}
