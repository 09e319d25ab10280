//! `gwimpact simulate`: one impact, reported as a table or one CSV row.

use super::flags::{Format, PhysicsArgs, SolverArgs, SurfaceSource, check_outputs, one_surface};
use clap::Args;
use gwimpact::error::Param;
use gwimpact::error::Result;
use gwimpact::output::rows::{ImpactRow, trace_rows};
use gwimpact::output::text::impact_table;
use gwimpact::output::{csv_bytes, emit, write_atomic};
use gwimpact::{Scene, exact, impact};
use std::path::PathBuf;

#[derive(Args)]
pub struct SimulateArgs {
    /// surface name (see `gwimpact surfaces`)
    #[arg(long)]
    surface: String,
    /// impact speed v_in > 0 [m/s]
    #[arg(long, allow_hyphen_values = true)]
    velocity: f64,
    #[command(flatten)]
    physics: PhysicsArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// also solve the impact exactly (energy solution, no time stepping) and report it
    #[arg(long)]
    exact: bool,
    /// write the time history (every accepted step and event) to this CSV
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(a: SimulateArgs) -> Result<()> {
    gwimpact::dynamics::scene::check_speed(Param::Velocity, a.velocity)?;
    check_outputs(&[a.trace.as_deref()])?;
    let surfaces = a.source.load()?;
    let surface = one_surface(&surfaces, &a.surface, "simulate")?;
    let scene = Scene::new(surface, &a.physics.spec(a.solver.solver()?))?;
    if a.exact {
        scene
            .require_conservative("--exact")
            .map_err(|e| e.with_hint("leave out --damping or --exact"))?;
    }
    let mut trace = a.trace.as_ref().map(|_| Vec::new());
    let r = impact(&scene, a.velocity, trace.as_mut())?;
    if r.yield_check.is_significant() {
        eprintln!("{}", r.yield_check.warning());
    }
    if let (Some(path), Some(points)) = (&a.trace, &trace) {
        write_atomic(path, &csv_bytes(&trace_rows(&scene, a.velocity, points))?)?;
    }
    let x = if a.exact {
        Some(exact(&scene, a.velocity)?)
    } else {
        None
    };
    match a.format {
        Format::Csv => {
            let row = ImpactRow::new(&scene, &r);
            let row = match &x {
                Some(x) => row.with_exact(x),
                None => row,
            };
            emit(None, &csv_bytes(&[row])?)
        }
        Format::Table => emit(None, impact_table(&scene, &r, x.as_ref()).as_bytes()),
    }
}
