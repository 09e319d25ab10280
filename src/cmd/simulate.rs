//! `gwimpact simulate`: one impact, reported as a table or one CSV row.

use super::{
    Format, PhysicsArgs, SolverArgs, SurfaceSource, check_outputs, emit, one_surface, sig,
};
use clap::Args;
use gwimpact::error::Result;
use gwimpact::impact::{Impact, simulate};
use gwimpact::report::{ImpactRow, trace_csv};
use gwimpact::scene::Scene;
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
    gwimpact::sweep::check_speed("velocity", a.velocity)?;
    check_outputs(&[a.trace.as_deref()])?;
    let surfaces = a.source.load()?;
    let surface = one_surface(&surfaces, &a.surface, "simulate")?;
    let scene = Scene::new(surface, &a.physics.spec(&a.solver, a.velocity)?)?;
    if a.exact && !scene.is_conservative_between_reversals() {
        return Err(gwimpact::error::Error::invalid(
            "damping",
            gwimpact::error::show(scene.terms.damping.unwrap_or(0.0)),
            "--exact needs a scene without rate-dependent terms (leave out --damping or --exact)",
        ));
    }
    let law = scene.force_law();
    let mut trace = a.trace.as_ref().map(|_| Vec::new());
    let impact = simulate(&scene, &law, trace.as_mut())?;
    if impact.yield_check.is_significant() {
        eprintln!("{}", impact.yield_check.warning());
    }
    if let (Some(path), Some(points)) = (&a.trace, &trace) {
        gwimpact::output::write_atomic(path, &trace_csv(&scene, &law, points)?)?;
    }
    let row = ImpactRow::new(&scene, &impact);
    let exact = if a.exact {
        Some(gwimpact::exact::solve(
            &law.energy(),
            &scene.dimless(),
            scene.max_reversals,
        ))
    } else {
        None
    };
    match a.format {
        Format::Csv => {
            let mut csv =
                String::from_utf8_lossy(&gwimpact::output::csv_bytes(&[row])?).into_owned();
            if let Some(x) = exact {
                // Append the exact solution's columns to the header and the row.
                let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
                lines[0].push_str(",outcome_exact,e_exact,h_min_exact,reversals_exact");
                lines[1].push_str(&format!(
                    ",{},{},{},{}",
                    x.outcome, x.e, x.h_min, x.reversals
                ));
                csv = lines.join("\n") + "\n";
            }
            emit(None, csv.as_bytes())
        }
        Format::Table => {
            let mut text = table(&scene, &impact);
            if let Some(x) = exact {
                text.push_str(&format!(
                    "exact          {} e = {:.10} h_min = {:.8} reversals {}   (|e - e_exact| = {:.2e})\n",
                    x.outcome, x.e, x.h_min, x.reversals, (impact.e - x.e).abs()
                ));
            }
            emit(None, text.as_bytes())
        }
    }
}

fn table(scene: &Scene, r: &Impact) -> String {
    let d = scene.dimless();
    let mut lines = vec![
        format!("surface        {}", scene.surface.name),
        format!(
            "velocity       {} m/s   (V_in = {} v_s, v_s = {} m/s, t_s = {} s)",
            sig(scene.velocity),
            sig(d.v_in),
            sig(scene.velocity_scale()),
            sig(scene.time_scale())
        ),
        format!(
            "mass           {} kg{}",
            sig(scene.mass),
            default_note(scene.mass, gwimpact::scene::DEFAULT_MASS)
        ),
        format!(
            "area           {} m^2{}",
            sig(scene.area),
            default_note(scene.area, gwimpact::scene::DEFAULT_AREA)
        ),
        format!(
            "start gap      {} m = {} sigma{}",
            sig(scene.start_gap),
            sig(d.h0),
            default_note(scene.start_gap, gwimpact::scene::DEFAULT_START_GAP)
        ),
        format!(
            "contact        {:?}, adhesion {}",
            scene.contact,
            if scene.adhesion { "on" } else { "off" }
        ),
        format!(
            "solver         {} rtol {} atol {}",
            scene.solver.method,
            sig(scene.solver.rtol),
            sig(scene.solver.atol)
        ),
        format!(
            "outcome        {}{}",
            r.outcome,
            r.limit
                .map_or(String::new(), |l| format!(" (by the {l} limit)"))
        ),
        format!("e              {:.10}", r.e),
        format!("e_energy       {:.10}", r.e_energy),
    ];
    if let Some(ep) = r.e_paper {
        lines.push(format!(
            "e_paper        {:.10}   (energy ratio; sqrt = {})",
            ep,
            sig(ep.max(0.0).sqrt())
        ));
    }
    lines.extend([
        format!(
            "h_min          {:.8} sigma   (d_min = {} m)",
            r.h_min,
            sig(r.d_min)
        ),
        format!("reversals      {}", r.reversals),
        format!("h_final        {:.8} sigma", r.h_final),
        format!("contact time   {} s", sig(r.contact_time)),
        format!("peak force     {} N", sig(r.peak_force)),
        format!(
            "yield          delta_c = {} m; {} of contacting summits past it at h_min",
            sig(r.yield_check.delta_c),
            sig(r.yield_check.fraction)
        ),
        format!("stats          {}", r.stats),
    ]);
    lines.join("\n") + "\n"
}

fn default_note(value: f64, default: f64) -> &'static str {
    if value == default { "   (default)" } else { "" }
}
