//! The figure of one impact: the force against the gap (both branches of the
//! law and the path taken, i.e. the hysteresis loop), and the gap, the speed and
//! the force against time, with the located events marked in every panel.
//!
//! ```text
//! force against gap   F_s f_load(h) and F_s f_unload(h) over the visited h plus a margin (dashed),
//!                     the path F_s f(h, acting branch) from the trace (solid), which drops by
//!                     F_s P(h) where a reversal switches load -> unload (and rises on unload -> load)
//! against time        d = h sigma, v = V v_s, F = F_s f at t = tau t_s (as `trace_rows`)
//! ```
//! Units follow the data: the gap in nm, the speed in m/s, the time and the force with the
//! SI prefix that puts their largest value in [1, 1000). A trace longer than [`MAX_DRAWN`]
//! rows is decimated: every event row is kept, and per bucket of rows the first, the last
//! and those of least and greatest gap, speed and force. Between the rows of a trace that
//! is not decimated the path follows each step's quintic Hermite (the interpolant of the
//! event location), and every path leaves out points closer than about 7 px to the last one
//! drawn (plotters rounds each vertex to a whole pixel, so denser points draw as stairs).
//!
//! `render_svg` has no figure title, so the title (surface, speed, outcome, e, and the
//! numbers that apply to the contact model) is written above its grid, which is nested
//! unchanged in the document.

use super::plot::{Layout, Panel, Series, Style, render_panels};
use crate::dynamics::{Impact, Outcome, Scene, TraceKind, TracePoint};
use crate::error::Result;
use crate::model::{Branch, Contact};

/// Least distance between consecutive drawn points of the path, as a fraction of the
/// spans of the panel's two axes (about 6 to 9 px).
const MIN_GAP: f64 = 0.02;

/// Palette indices (the plot module's Tableau 10).
mod colour {
    /// the path while approaching, on f_load: orange
    pub const APPROACH: usize = 1;
    /// the path while separating, on f_unload: blue
    pub const SEPARATION: usize = 0;
    /// the force law, and reference lines: grey
    pub const LAW: usize = 7;
    /// the start: green
    pub const START: usize = 2;
    /// reversals: purple
    pub const REVERSAL: usize = 4;
    /// the sphere's contact edges: cyan
    pub const EDGE: usize = 9;
    /// the end (rebound, stuck, captured): red
    pub const END: usize = 3;
}

/// The units and labels shared by the panels.
struct Frame<'a> {
    scene: &'a Scene,
    impact: &'a Impact,
    time: Unit,
    force: Unit,
    /// the panels in one column (a printed single width): the first panel's
    /// legend names the law and the path only, the events are named in the
    /// second's (six entries at 8 pt fill a panel 81 mm wide)
    narrow: bool,
}

/// The figure of one impact of `scene` (its [`Impact`] and the trace that
/// [`impact`](crate::dynamics::impact()) collected) as an SVG document:
///
/// 1. force against gap: f_load and f_unload (dashed, over the visited gaps plus a margin)
///    and the path taken (solid), so the hysteresis loop shows;
/// 2. gap d \[nm\] against time; 3. speed v \[m/s\] against time; 4. interface force against time.
///
/// Every panel marks the located events (start, reversals, sphere contact edges, and the end:
/// rebound, stuck or captured) as coloured dots, explained in the first panel's legend. The
/// title gives the surface, impact speed, outcome and e, then the numbers that apply to the
/// scene's contact model (e_paper and summits past yield for GW only). An empty trace draws
/// the law alone.
///
/// Fails with [`Error::Render`](crate::error::Error::Render) if the figure cannot be drawn.
pub fn impact_figure(
    scene: &Scene,
    impact: &Impact,
    trace: &[TracePoint],
    layout: &Layout,
) -> Result<String> {
    let rows = rows(scene, trace, &decimate(trace));
    let (lo, hi) = visited(scene, impact, trace);
    let law = law_curves(scene, lo, hi);
    let t_max = rows.iter().map(|r| r.t.abs()).fold(0.0, f64::max);
    let f_max = rows
        .iter()
        .map(|r| r.f.abs())
        .chain(law.iter().flat_map(|l| [l.1.abs(), l.2.abs()]))
        .fold(0.0, f64::max);
    let frame = Frame {
        scene,
        impact,
        time: prefixed(t_max, "s"),
        force: prefixed(f_max, "N"),
        narrow: layout.grid(2).0 == 1,
    };
    let panels = [
        frame.force_gap(&law, &rows),
        frame.gap_time(&rows),
        frame.speed_time(&rows),
        frame.force_time(&rows),
    ];
    let svg = render_panels(&panels, 2, layout)?;
    let (headline, details) = title(scene, impact);
    with_title(&svg, &headline, &details, layout.heading_sizes()).map(|svg| layout.finish(svg))
}

impl Frame<'_> {
    /// The gap axis label: GW mean separation (with sigma) or the sphere's gap.
    fn gap_label(&self) -> String {
        match self.scene.spec().contact {
            Contact::Gw => format!(
                "mean separation d [nm]   (sigma = {} nm)",
                significant(self.scene.surface().sigma * 1e9)
            ),
            Contact::Sphere => "gap d [nm]   (d < 0: compression)".into(),
        }
    }

    /// The time axis label.
    fn time_label(&self) -> String {
        format!("time t [{}]", self.time.name)
    }

    /// The force axis label.
    fn force_label(&self) -> String {
        format!("interface force F [{}]   (+ repulsive)", self.force.name)
    }

    /// Panel 1: both branches of the law, the path taken, the events.
    fn force_gap(&self, law: &[(f64, f64, f64)], rows: &[Row]) -> Panel {
        let fu = self.force.size;
        let mut curves: Vec<(f64, f64)> = law.iter().map(|l| (l.0 * 1e9, l.1 / fu)).collect();
        // the short labels where the legend would otherwise span the panel
        let label = if self.scene.law().scales().pull_off {
            curves.push((f64::NAN, f64::NAN));
            curves.extend(law.iter().map(|l| (l.0 * 1e9, l.2 / fu)));
            match (self.narrow, self.scene.spec().meniscus.is_some()) {
                (false, false) => "law: f_load, f_unload = f_load - P",
                (false, true) => "law: f_load, f_unload = f_load - P - P_m (meniscus)",
                (true, _) => "law: f_load, f_unload",
            }
        } else {
            match self.narrow {
                false => "law: f_load = f_unload (no adhesion)",
                true => "law: f_load = f_unload",
            }
        };
        let mut series = vec![line(label, curves, Style::Dashed, colour::LAW)];
        let xy = |r: &Row| (r.d * 1e9, r.f / fu);
        series.extend(path(rows, xy, true));
        series.extend(self.events(rows, xy, !self.narrow));
        Panel {
            title: "force against gap".into(),
            x_label: self.gap_label(),
            y_label: self.force_label(),
            series,
            ..Panel::default()
        }
    }

    /// Panel 2: the gap against time.
    fn gap_time(&self, rows: &[Row]) -> Panel {
        let tu = self.time.size;
        let xy = |r: &Row| (r.t / tu, r.d * 1e9);
        let title = "gap against time";
        self.time_panel(title, self.gap_label(), rows, xy, vec![], self.narrow)
    }

    /// Panel 3: the speed against time, with +v_in for reference (where e = 1 would end).
    fn speed_time(&self, rows: &[Row]) -> Panel {
        let tu = self.time.size;
        let xy = |r: &Row| (r.t / tu, r.v);
        let t_end = rows.last().map_or(0.0, |r| r.t / tu);
        let v_in = self.impact.velocity;
        let reference = line(
            "",
            vec![(0.0, v_in), (t_end, v_in)],
            Style::Dashed,
            colour::LAW,
        );
        let title = "speed against time (dashed: +v_in, e = 1)";
        let y_label = "speed v [m/s]   (+ away from the disk)".to_string();
        self.time_panel(title, y_label, rows, xy, vec![reference], false)
    }

    /// Panel 4: the interface force against time.
    fn force_time(&self, rows: &[Row]) -> Panel {
        let (tu, fu) = (self.time.size, self.force.size);
        let xy = |r: &Row| (r.t / tu, r.f / fu);
        let title = "force against time";
        self.time_panel(title, self.force_label(), rows, xy, vec![], false)
    }

    /// A panel of one quantity against time: `extra` first, then the path and its events
    /// (explained by the first panel's legend, or by this one's when `events_named`).
    fn time_panel(
        &self,
        title: &str,
        y_label: String,
        rows: &[Row],
        xy: impl Fn(&Row) -> (f64, f64),
        extra: Vec<Series>,
        events_named: bool,
    ) -> Panel {
        let mut series = extra;
        series.extend(path(rows, &xy, false));
        series.extend(self.events(rows, xy, events_named));
        Panel {
            title: title.into(),
            x_label: self.time_label(),
            y_label,
            series,
            ..Panel::default()
        }
    }

    /// One dot series per kind of event present, legend labels only when `labelled`.
    fn events(&self, rows: &[Row], xy: impl Fn(&Row) -> (f64, f64), labelled: bool) -> Vec<Series> {
        let kinds = [
            TraceKind::Start,
            TraceKind::Reversal,
            TraceKind::Edge,
            TraceKind::Rebound,
            TraceKind::Stuck,
            TraceKind::Captured,
        ];
        kinds
            .into_iter()
            .filter_map(|kind| {
                let mut points: Vec<(f64, f64)> =
                    rows.iter().filter(|r| r.kind == kind).map(&xy).collect();
                // A run captured at the reversal limit ends on a reversal row.
                if kind == TraceKind::Captured
                    && points.is_empty()
                    && self.impact.outcome == Outcome::Captured
                {
                    points.extend(rows.last().map(&xy));
                }
                let (label, colour) = self.event_style(kind, points.len());
                let label = if labelled { label } else { String::new() };
                (!points.is_empty()).then(|| line(&label, points, Style::Points, colour))
            })
            .collect()
    }

    /// Legend label and colour of an event kind seen `count` times.
    fn event_style(&self, kind: TraceKind, count: usize) -> (String, usize) {
        let plural = if count == 1 { "" } else { "s" };
        match kind {
            TraceKind::Step => (String::new(), colour::LAW),
            TraceKind::Start => ("start".into(), colour::START),
            TraceKind::Reversal => (format!("reversal{plural} (v = 0)"), colour::REVERSAL),
            TraceKind::Edge => (format!("contact edge{plural} (d = 0)"), colour::EDGE),
            TraceKind::Rebound => ("rebound (back at d0)".into(), colour::END),
            TraceKind::Stuck => ("stuck (at rest)".into(), colour::END),
            TraceKind::Captured => ("captured (run ends)".into(), colour::END),
            TraceKind::Flies => ("flies (certain)".into(), colour::END),
            TraceKind::Bouncing => ("bouncing (horizon)".into(), colour::END),
        }
    }
}

/// The path in two series, approaching (on f_load) and separating (on f_unload); each run
/// on one branch starts at the last row of the run before, so the path stays connected.
/// Inside a run, a row closer than [`MIN_GAP`] to the last one drawn is left out (events,
/// and the ends of runs, never), as plotters rounds every vertex to a whole pixel.
fn path(rows: &[Row], xy: impl Fn(&Row) -> (f64, f64), labelled: bool) -> Vec<Series> {
    let extent = |pick: fn(&(f64, f64)) -> f64| {
        let values = rows.iter().map(|r| pick(&xy(r)));
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        if hi > lo { hi - lo } else { 1.0 }
    };
    let (x_span, y_span) = (extent(|p| p.0), extent(|p| p.1));
    let apart = |a: (f64, f64), b: (f64, f64)| {
        ((a.0 - b.0) / x_span).hypot((a.1 - b.1) / y_span) >= MIN_GAP
    };
    let (mut load, mut unload) = (Vec::new(), Vec::new());
    for (i, r) in rows.iter().enumerate() {
        let points: &mut Vec<(f64, f64)> = match r.branch {
            Branch::Load => &mut load,
            Branch::Unload => &mut unload,
        };
        let here = xy(r);
        let previous = i.checked_sub(1).map(|j| &rows[j]);
        let last_of_run = rows.get(i + 1).is_none_or(|n| n.branch != r.branch);
        if let Some(p) = previous.filter(|p| p.branch != r.branch) {
            if !points.is_empty() {
                points.push((f64::NAN, f64::NAN));
            }
            points.push(xy(p));
            points.push(here);
        } else if r.kind != TraceKind::Step
            || last_of_run
            || points.last().is_none_or(|&last| apart(last, here))
        {
            points.push(here);
        }
    }
    let label = |text: &'static str| if labelled { text } else { "" };
    [
        (label("approaching, on f_load"), load, colour::APPROACH),
        (label("separating, on f_unload"), unload, colour::SEPARATION),
    ]
    .into_iter()
    .filter(|(_, points, _)| !points.is_empty())
    .map(|(text, points, c)| line(text, points, Style::Line, c))
    .collect()
}

/// A series in a given palette colour.
fn line(label: &str, points: Vec<(f64, f64)>, style: Style, colour: usize) -> Series {
    Series {
        label: label.into(),
        points,
        style,
        colour: Some(colour),
    }
}

mod flight;
mod title;
mod trace;
pub use flight::{SpacingRun, bearing_job_figure, flight_figure, spacing_panel};
use title::{title, with_title};
pub use trace::MAX_DRAWN;
use trace::{Row, Unit, decimate, law_curves, prefixed, rows, significant, visited};
#[cfg(test)]
mod tests;
