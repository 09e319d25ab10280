//! `gwimpact simulate`: one impact, reported as a table or one CSV row.

use super::flags::{
    FigureWidth, Format, SceneArgs, SurfaceSource, check_figure, check_outputs, one_surface,
    warn_if_fast,
};
use clap::Args;
use gwimpact::dynamics::creep;
use gwimpact::dynamics::{Flight, Impact, StopRule, walk};
use gwimpact::error::Param;
use gwimpact::error::{Error, Result};
use gwimpact::output::impact_figure::{flight_figure, impact_figure};
use gwimpact::output::rows::{ContactRow, ImpactRow, trace_rows, with_scene};
use gwimpact::output::text::{flight_lines, impact_table};
use gwimpact::output::{csv_bytes, emit, write_atomic, write_figure};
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
    scene: SceneArgs,
    #[command(flatten)]
    source: SurfaceSource,
    /// also solve the impact exactly (energy solution, no time stepping) and report it
    #[arg(long)]
    exact: bool,
    /// write the time history to this CSV, one row per accepted step and per
    /// located event: t [s], d [m] gap, h = d/sigma, v [m/s] (positive away
    /// from the disk), force [N] on the acting branch (positive repulsive),
    /// branch (load/unload), kinetic_energy [J], energy_lost [J] so far, kind
    /// (step, start, reversal, edge, rebound, stuck, captured; a bearing run's
    /// flies and bouncing); a bearing run's trace goes on to the horizon even
    /// after its end is certain
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
    /// draw the impact: force against gap on both branches with the path taken
    /// (the hysteresis loop, events marked), and gap and speed against time
    /// (SVG, PNG at 300 dpi or PDF, as the extension says)
    /// (a bearing run: the spacing against time with d_f, the contact zone's
    /// edge and each contact's entry and exit, and the contacts' force-gap loops)
    #[arg(long, value_name = "FILE.svg|png|pdf")]
    plot: Option<PathBuf>,
    /// with the air bearing: write its contacts to this CSV, one row per
    /// stay in the contact zone (times, speeds at the zone's edge, e_k,
    /// h_min, peak force, contact time, losses) with the scene's columns
    #[arg(long, value_name = "FILE.csv")]
    contacts: Option<PathBuf>,
    #[command(flatten)]
    figure: FigureWidth,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(a: SimulateArgs) -> Result<()> {
    gwimpact::dynamics::scene::check_speed(Param::Velocity, a.velocity)?;
    warn_if_fast(Param::Velocity, a.velocity);
    check_outputs(&[a.trace.as_deref(), a.plot.as_deref(), a.contacts.as_deref()])?;
    check_figure(a.plot.as_deref())?;
    let layout = a.figure.layout()?;
    let surfaces = a.source.load()?;
    let surface = one_surface(&surfaces, &a.surface, "simulate")?;
    let scene = Scene::new(surface, &a.scene.spec()?)?;
    if a.exact {
        scene
            .require_conservative("--exact")
            .map_err(|e| {
                e.with_hint(if scene.bearing().is_some() {
                    "set --bearing-damping 0 and leave out --damping and --viscoelastic, or leave out --exact"
                } else {
                    "leave out --damping, --viscoelastic or --exact"
                })
            })?;
    }
    if let Some(w) = creep::warning(&scene, &[a.velocity]) {
        eprintln!("warning: {w}");
    }
    let mut trace = (a.trace.is_some() || a.plot.is_some()).then(Vec::new);
    if a.contacts.is_some() && scene.bearing().is_none() {
        return Err(Error::invalid(
            Param::BearingFrequency,
            "absent",
            "is needed by --contacts, which lists a bearing run's contacts",
        ));
    }
    let mut contacts = None;
    let (r, flight) = if scene.bearing().is_some() {
        // the air bearing's run: through its contacts until it flies, sticks or the horizon
        let run = walk(&scene, a.velocity, StopRule::Flight, trace.as_mut())?;
        if let Some(path) = &a.contacts {
            let rows = ContactRow::of(&scene, &run.contacts);
            write_atomic(path, &csv_bytes(&with_scene("", &scene, rows))?)?;
        }
        let flight = Flight::of(&scene, a.velocity, &run);
        contacts = Some(run.contacts.clone());
        (Impact::of(&scene, a.velocity, &run), Some(flight))
    } else {
        (impact(&scene, a.velocity, trace.as_mut())?, None)
    };
    if let Some(note) = r.yield_note(scene.spec().mass) {
        eprintln!("{note}");
    }
    for w in r.contact_check.warnings() {
        eprintln!("{w}");
    }
    if let (Some(path), Some(points)) = (&a.trace, &trace) {
        write_atomic(path, &csv_bytes(&trace_rows(&scene, a.velocity, points))?)?;
    }
    if let (Some(path), Some(points)) = (&a.plot, &trace) {
        let svg = match (&flight, &contacts) {
            (Some(f), Some(c)) => flight_figure(&scene, (&r, f), c, points, &layout)?,
            _ => impact_figure(&scene, &r, points, &layout)?,
        };
        write_figure(path, &svg)?;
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
            let row = match &flight {
                Some(f) => row.with_flight(f),
                None => row,
            };
            emit(None, &csv_bytes(&with_scene("", &scene, [row]))?)
        }
        Format::Table => {
            let mut text = impact_table(&scene, &r, x.as_ref());
            if let Some(f) = &flight {
                text.push_str(&flight_lines(f));
            }
            emit(None, text.as_bytes())
        }
    }
}
