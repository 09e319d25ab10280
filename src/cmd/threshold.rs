//! `gwimpact threshold`: the sticking threshold v_c of one surface or all.

use super::{Format, PhysicsArgs, SolverArgs, SurfaceSource, emit};
use clap::Args;
use gwimpact::error::Result;
use gwimpact::impact::simulate;
use gwimpact::scene::{Scene, SceneSpec};
use gwimpact::simulate::Outcome;
use gwimpact::surface::select;
use gwimpact::threshold::{Termination, Threshold, find};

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

/// The ODE threshold of one surface.
pub fn ode_threshold(
    surface: &gwimpact::surface::Surface,
    spec: &SceneSpec,
    lo: f64,
    hi: f64,
    rel_tol: f64,
) -> Result<Threshold> {
    let law = Scene::new(surface, spec)?.force_law();
    find(lo, hi, rel_tol, |v| {
        let scene = Scene::new(surface, &spec.with_velocity(v))?;
        Ok(simulate(&scene, &law, None)?.outcome == Outcome::Rebound)
    })
}

pub fn run(a: ThresholdArgs) -> Result<()> {
    gwimpact::threshold::check(a.v_lo, a.v_hi, a.rel_tol)?;
    let surfaces = a.source.load()?;
    let chosen = select(&surfaces, &a.surface)?;
    let spec = a.physics.spec(&a.solver, a.v_lo)?;
    // Validate the scene of every surface before any work.
    for s in &chosen {
        Scene::new(s, &spec)?;
    }
    let mut results = Vec::new();
    for s in chosen {
        let t = ode_threshold(s, &spec, a.v_lo, a.v_hi, a.rel_tol)?;
        if t.termination != Termination::Converged {
            eprintln!("{}: {}", s.name, t.termination);
        }
        results.push((s.name.clone(), t));
    }
    let mut out = String::new();
    match a.format {
        Format::Csv => {
            out.push_str("surface,v_crit,v_lo,v_hi,iterations,termination\n");
            for (n, t) in &results {
                out.push_str(&format!(
                    "{n},{:e},{:e},{:e},{},\"{}\"\n",
                    t.v_crit, t.v_lo, t.v_hi, t.iterations, t.termination
                ));
            }
        }
        Format::Table => {
            out.push_str(&format!(
                "{:<14} {:>14} {:>14} {:>14} {:>6}  {}\n",
                "surface", "v_crit[m/s]", "v_lo", "v_hi", "iter", "termination"
            ));
            for (n, t) in &results {
                out.push_str(&format!(
                    "{n:<14} {:>14.8e} {:>14.8e} {:>14.8e} {:>6}  {}\n",
                    t.v_crit, t.v_lo, t.v_hi, t.iterations, t.termination
                ));
            }
        }
    }
    emit(None, out.as_bytes())
}
