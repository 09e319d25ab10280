//! The figure of a bearing run (docs/MODEL.md section 14): the spacing
//! against time, with the flying height d_f, the contact zone's edge d_c and
//! each contact's entry and exit marked; and the force against the gap over
//! the contacts (their loops, one colour each). The spacing panel takes one
//! run or several ([`SpacingRun`], [`spacing_panel`]): the main job draws
//! three speeds on it.

use super::title::{light_contact, with_title};
use super::trace::{Row, decimate, prefixed, quantity, rows, significant};
use super::{colour, line};
use crate::dynamics::{Flight, Impact, Scene, Stay, TraceKind, TracePoint};
use crate::error::Result;
use crate::output::plot::{Layout, Panel, Series, Style, render_panels};

/// One run on the spacing panel.
pub struct SpacingRun<'a> {
    /// its legend label (empty: none)
    pub label: String,
    /// its trace (`dynamics::walk` with a trace)
    pub trace: &'a [TracePoint],
    /// its contacts (`Run::contacts`)
    pub contacts: &'a [Stay],
}

/// Labels of the panel's reference lines and marks.
const D_F: &str = "d_f (flying height)";
const D_C: &str = "d_c (the contact zone's edge)";

/// How far past the last event (a contact's end, or the end becoming
/// certain) the spacing panel goes: the free flight after it is the
/// bearing's ring-down, the same to the horizon.
const SHOWN_PAST_EVENTS: f64 = 2.5;

/// The spacing d \[nm\] against time of `runs` of `scene`, d_f and d_c
/// dashed, each contact's entry (orange) and exit (blue) at d_c, and where
/// each run's end became certain (red); up to `SHOWN_PAST_EVENTS` (2.5) times
/// the last event's time (the panel's title says when that is short of the
/// horizon).
pub fn spacing_panel(scene: &Scene, runs: &[SpacingRun]) -> Panel {
    let sigma = scene.surface().sigma;
    let ts = scene.time_scale();
    let horizon = runs
        .iter()
        .filter_map(|r| r.trace.last())
        .map(|p| p.sample.tau * ts)
        .fold(0.0, f64::max);
    let last_event = runs
        .iter()
        .flat_map(|r| {
            let contacts = r.contacts.iter().map(|c| c.tau_out.max(c.tau_in));
            let certain = r
                .trace
                .iter()
                .filter(|p| is_certain(p.kind))
                .map(|p| p.sample.tau);
            contacts.chain(certain.take(1))
        })
        .fold(0.0, f64::max)
        * ts;
    let t_max = if last_event > 0.0 {
        horizon.min(SHOWN_PAST_EVENTS * last_event)
    } else {
        horizon
    };
    let unit = prefixed(t_max, "s");
    let (d_f, d_c) = (scene.spec().start_gap * 1e9, zone_edge(scene) * 1e9);
    let flat = |label: &str, d: f64, c: usize| {
        line(
            label,
            vec![(0.0, d), (t_max / unit.size, d)],
            Style::Dashed,
            c,
        )
    };
    let mut series = vec![flat(D_F, d_f, colour::LAW), flat(D_C, d_c, colour::END)];
    let several = runs.len() > 1;
    for (k, run) in runs.iter().enumerate() {
        let drawn = rows(scene, run.trace, &decimate(run.trace));
        let points = drawn
            .iter()
            .filter(|r| r.t <= t_max)
            .map(|r| (r.t / unit.size, r.d * 1e9))
            .collect();
        let style = if several {
            Style::Keyed(k)
        } else {
            Style::Line
        };
        let c = if several { [0, 2, 4, 5, 6][k % 5] } else { 0 };
        series.push(line(&run.label, points, style, c));
    }
    let at = |tau: f64| (tau * ts / unit.size, d_c);
    let entries: Vec<_> = runs
        .iter()
        .flat_map(|r| r.contacts.iter().map(|c| at(c.tau_in)))
        .collect();
    let exits: Vec<_> = runs
        .iter()
        .flat_map(|r| r.contacts.iter().filter(|c| c.tau_out.is_finite()))
        .map(|c| at(c.tau_out))
        .collect();
    let certain: Vec<_> = runs
        .iter()
        .flat_map(|r| r.trace.iter().filter(|p| is_certain(p.kind)).take(1))
        .map(|p| (p.sample.tau * ts / unit.size, p.sample.h * sigma * 1e9))
        .collect();
    for (label, points, c) in [
        ("entries (moving in)", entries, colour::APPROACH),
        ("exits (moving out)", exits, colour::SEPARATION),
        ("end certain", certain, colour::END),
    ] {
        if !points.is_empty() {
            series.push(line(label, points, Style::Points, c));
        }
    }
    Panel {
        title: if t_max < horizon {
            format!(
                "spacing against time (to {}; the run goes on to {})",
                quantity(t_max, "s"),
                quantity(horizon, "s")
            )
        } else {
            "spacing against time".into()
        },
        x_label: format!("time t [{}]", unit.name),
        y_label: "mean separation d [nm]".into(),
        series,
        ..Panel::default()
    }
}

/// A trace row where the outcome became certain.
fn is_certain(kind: TraceKind) -> bool {
    matches!(kind, TraceKind::Flies | TraceKind::Stuck)
}

/// d_c \[m\]: the contact zone's edge in h times sigma.
fn zone_edge(scene: &Scene) -> f64 {
    crate::dynamics::scene::MIN_START_H0 * scene.surface().sigma
}

/// The force against the gap inside the contact zone, one loop per contact
/// (the trace's rows from its entry to its exit).
fn loops_panel(scene: &Scene, contacts: &[Stay], drawn: &[Row]) -> Panel {
    let ts = scene.time_scale();
    let f_max = drawn.iter().map(|r| r.f.abs()).fold(0.0, f64::max);
    let unit = prefixed(f_max, "N");
    let mut series: Vec<Series> = Vec::new();
    for (k, c) in contacts.iter().enumerate() {
        let (t_in, t_out) = (c.tau_in * ts, c.tau_out * ts);
        let inside = |r: &&Row| r.t >= t_in && (t_out.is_nan() || r.t <= t_out);
        let points = drawn
            .iter()
            .filter(inside)
            .map(|r| (r.d * 1e9, r.f / unit.size))
            .collect();
        // the first five and the last contact named
        let named = k < 5 || k + 1 == contacts.len();
        let label = if named {
            format!("contact {}", k + 1)
        } else {
            String::new()
        };
        let c = [0, 1, 2, 4, 5, 6, 8, 9][k % 8];
        series.push(line(&label, points, Style::Line, c));
    }
    Panel {
        title: "force against gap over the contacts (each a loop)".into(),
        x_label: "mean separation d [nm]".into(),
        y_label: format!("interface force F [{}]   (+ repulsive)", unit.name),
        series,
        ..Panel::default()
    }
}

/// The figure of the bearing run of `scene` (its [`Impact`] of the first
/// bounce, its [`Flight`] and contacts, and its trace) as an SVG document:
/// the spacing panel and the contacts' loops, under a title that gives the
/// outcome and where the model holds at the deepest approach (docs/MODEL.md section 8:
/// light contact, the summit count, yield).
pub fn flight_figure(
    scene: &Scene,
    (impact, flight): (&Impact, &Flight),
    contacts: &[Stay],
    trace: &[TracePoint],
    layout: &Layout,
) -> Result<String> {
    let drawn = rows(scene, trace, &decimate(trace));
    let run = SpacingRun {
        label: String::new(),
        trace,
        contacts,
    };
    let panels = [
        spacing_panel(scene, &[run]),
        loops_panel(scene, contacts, &drawn),
    ];
    let svg = render_panels(&panels, 2, layout)?;
    let spec = scene.spec();
    let bearing = spec.bearing.map_or(String::new(), |b| {
        format!(
            "bearing {} kHz, zeta_b = {}",
            significant(b.frequency / 1e3),
            significant(b.damping_ratio)
        )
    });
    let n = flight.contacts;
    let headline = vec![
        format!(
            "{}: bearing run at {} m/s",
            scene.surface().name,
            significant(impact.velocity)
        ),
        bearing,
        format!(
            "{} after {n} contact{}{}",
            impact.outcome,
            if n == 1 { "" } else { "s" },
            if flight.certain_time.is_finite() {
                format!(" (certain at {})", quantity(flight.certain_time, "s"))
            } else {
                String::new()
            }
        ),
    ];
    let mut details = vec![
        format!("A_n = {} m^2", significant(spec.area)),
        format!("e_1 = {}", significant(flight.e_1)),
        format!("first approach h_min = {} sigma", significant(impact.h_min)),
    ];
    details.extend(light_contact(impact));
    let y = &impact.yield_check;
    details.push(if y.is_significant() {
        format!("{} summits past yield", significant(y.count))
    } else {
        "no summit past yield".into()
    });
    with_title(&svg, &headline, &details, layout.heading_sizes()).map(|svg| layout.finish(svg))
}

/// The main job's bearing figure ([`crate::studies::bearing_job`]): the
/// spacing against time of its three shown runs on one panel, and the scan's
/// outcome bands with e_1 and its contacts against speed (the sweep figure's
/// bearing panels), under a title that gives the scene, the transitions,
/// today's v_c without the bearing and where the model holds over the scan
/// (section 15: light contact, the summit count, yield).
pub fn bearing_job_figure(
    job: &crate::studies::bearing_job::BearingJob,
    layout: &Layout,
) -> Result<String> {
    use crate::studies::Regime;
    use crate::studies::bearing_job::{V_HI, V_LO};
    use crate::studies::main_job::tally;
    let scene = &job.scene;
    let runs: Vec<SpacingRun> = job
        .shown
        .iter()
        .map(|r| {
            let n = r.impact.flight.map_or(0, |f| f.contacts);
            SpacingRun {
                label: format!(
                    "{} m/s: {}, {n} contact{}{}",
                    significant(r.impact.velocity),
                    r.impact.outcome,
                    if n == 1 { "" } else { "s" },
                    r.note
                ),
                trace: &r.trace,
                contacts: &r.contacts,
            }
        })
        .collect();
    let [e_1, contacts] = crate::output::figures::bearing_panels(&job.series, &job.series, true);
    let mut panels = vec![spacing_panel(scene, &runs), e_1, contacts];
    // the loops of the run with the most contacts (the last shown)
    if let Some(r) = job.shown.last().filter(|r| !r.contacts.is_empty()) {
        let drawn = rows(scene, &r.trace, &decimate(&r.trace));
        panels.push(Panel {
            title: format!(
                "force against gap over the {} contacts at {} m/s",
                r.contacts.len(),
                significant(r.impact.velocity)
            ),
            ..loops_panel(scene, &r.contacts, &drawn)
        });
    }
    let svg = render_panels(&panels, 2, layout)?;
    let spec = scene.spec();
    let bearing = spec.bearing.map_or(String::new(), |b| {
        format!(
            "bearing {} kHz, zeta_b = {}",
            significant(b.frequency / 1e3),
            significant(b.damping_ratio)
        )
    });
    let (lo, hi) = job.contacts_range();
    let headline = vec![
        format!(
            "{}: the main job's bearing scene, {} to {} m/s",
            scene.surface().name,
            significant(V_LO),
            significant(V_HI)
        ),
        bearing,
        format!(
            "{} changes of outcome, {lo} to {hi} contacts{}",
            job.transitions.list.len(),
            if job.outcomes().iter().any(|&(g, _)| g == Regime::Bouncing) {
                ""
            } else {
                ", none still bouncing at the horizon"
            }
        ),
    ];
    let mut details = vec![
        format!("A_n = {} m^2", significant(spec.area)),
        format!(
            "without the bearing (first bounce from d0): v_c = {} m/s",
            significant(job.without.v_crit)
        ),
    ];
    // where the model holds at each speed's first approach (section 15)
    let t = tally(&job.scan);
    let past: Vec<String> = crate::model::ModelLimit::ALL
        .into_iter()
        .filter(|&l| t.count(l) > 0)
        .map(|l| format!("{}: {} of {} speeds", l.label(), t.count(l), t.total))
        .collect();
    if past.is_empty() {
        details.push("the scan's first approaches are within the model's limits".into());
    } else {
        details.push(
            "past the model's limits at the first approach (A_r/A_n > 10 % is past light contact)"
                .into(),
        );
        details.extend(past);
    }
    with_title(&svg, &headline, &details, layout.heading_sizes()).map(|svg| layout.finish(svg))
}
