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
//! [`render_svg`] has no figure title, so the title (surface, speed, outcome, e, and the
//! numbers that apply to the contact model) is written above its grid, which is nested
//! unchanged in the document.

use super::plot::{Panel, Series, Style, render_svg};
use crate::dynamics::hermite::{Quintic, Sample};
use crate::dynamics::{Impact, Limit, Outcome, Scene, TraceKind, TracePoint};
use crate::error::{Error, Result};
use crate::model::{Branch, Contact};

/// Traces longer than this many rows are decimated before drawing.
pub const MAX_DRAWN: usize = 5000;

/// Buckets of a decimated trace (each keeps at most 8 rows, events apart).
const BUCKETS: usize = 500;

/// Longest drawn piece of a step, as a fraction of the span of each quantity: about 7 px
/// of a panel, long enough that plotters' rounding to whole pixels does not show as steps.
const SEGMENT: f64 = 0.015;

/// Least distance between consecutive drawn points of the path, as a fraction of the
/// spans of the panel's two axes (about 6 to 9 px).
const MIN_GAP: f64 = 0.02;

/// Most pieces one integrator step is drawn in.
const MAX_PIECES: usize = 16;

/// Samples of each branch of the force law.
const LAW_SAMPLES: usize = 160;

/// How far the law is drawn past the visited range of h, as a fraction of that range.
const LAW_MARGIN: f64 = 0.05;

/// Longest line of the title's second part, in characters.
const DETAIL_WIDTH: usize = 120;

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

/// One drawn state in SI units: time \[s\], gap \[m\], speed [m/s], force \[N\].
#[derive(Debug, Clone, Copy)]
struct Row {
    t: f64,
    d: f64,
    v: f64,
    f: f64,
    branch: Branch,
    kind: TraceKind,
}

/// A unit of display: its size in SI and its name.
#[derive(Debug, Clone)]
struct Unit {
    size: f64,
    name: String,
}

/// The units and labels shared by the panels.
struct Frame<'a> {
    scene: &'a Scene,
    impact: &'a Impact,
    time: Unit,
    force: Unit,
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
/// Fails with [`Error::Render`] if the figure cannot be drawn.
pub fn impact_figure(scene: &Scene, impact: &Impact, trace: &[TracePoint]) -> Result<String> {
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
    };
    let panels = [
        frame.force_gap(&law, &rows),
        frame.gap_time(&rows),
        frame.speed_time(&rows),
        frame.force_time(&rows),
    ];
    let svg = render_svg(&panels, 2)?;
    with_title(&svg, &title(scene, impact))
}

/// Indices of the rows drawn: all of a short trace; of a long one, every event row and per
/// bucket the first, the last and the extremes of gap, speed and force.
fn decimate(trace: &[TracePoint]) -> Vec<usize> {
    if trace.len() <= MAX_DRAWN {
        return (0..trace.len()).collect();
    }
    let picks: [fn(&TracePoint) -> f64; 3] = [|p| p.sample.h, |p| p.sample.v, |p| p.force];
    let mut keep = vec![false; trace.len()];
    let width = trace.len().div_ceil(BUCKETS);
    for (b, chunk) in trace.chunks(width).enumerate() {
        let base = b * width;
        keep[base] = true;
        keep[base + chunk.len() - 1] = true;
        for pick in picks {
            let (low, high) = extremes(chunk.iter().map(pick));
            keep[base + low] = true;
            keep[base + high] = true;
        }
    }
    (0..trace.len())
        .filter(|&i| keep[i] || trace[i].kind != TraceKind::Step)
        .collect()
}

/// Positions of the least and the greatest value (the first of equals; NaN never wins).
fn extremes(values: impl Iterator<Item = f64>) -> (usize, usize) {
    let (mut low, mut high) = ((0, f64::INFINITY), (0, f64::NEG_INFINITY));
    for (i, v) in values.enumerate() {
        if v < low.1 {
            low = (i, v);
        }
        if v > high.1 {
            high = (i, v);
        }
    }
    (low.0, high.0)
}

/// The scales from the dimensionless trace to SI.
struct Si {
    ts: f64,
    vs: f64,
    fs: f64,
    sigma: f64,
}

impl Si {
    /// A row of the state `s` with `force` (dimensionless) on `branch`.
    fn row(&self, s: &Sample, force: f64, branch: Branch, kind: TraceKind) -> Row {
        Row {
            t: s.tau * self.ts,
            d: s.h * self.sigma,
            v: s.v * self.vs,
            f: force * self.fs,
            branch,
            kind,
        }
    }
}

/// The kept rows of the trace in SI units. Where the branch switches, an extra row of the
/// same state carries the force of the new branch, so that the path drops (or rises) by
/// P(h) at the reversal. In a trace that is not decimated, a step longer than
/// [`SEGMENT`] of the span of t, h, v or f is drawn through points inside it, on the
/// quintic Hermite through (h, h', h'') at its ends (the interpolant the event location
/// uses), with the force of the step's branch at each.
fn rows(scene: &Scene, trace: &[TracePoint], kept: &[usize]) -> Vec<Row> {
    let si = Si {
        ts: scene.time_scale(),
        vs: scene.velocity_scale(),
        fs: scene.force_scale(),
        sigma: scene.surface().sigma,
    };
    let dense = kept.len() == trace.len();
    let spans = spans(trace);
    let law = scene.law();
    let mut out = Vec::with_capacity(kept.len() + 8);
    for (k, &i) in kept.iter().enumerate() {
        let p = &trace[i];
        if let Some(&j) = k.checked_sub(1).map(|k| &kept[k]) {
            let q = &trace[j];
            let q_force = law.force(q.sample.h, p.branch);
            if q.branch != p.branch {
                out.push(si.row(&q.sample, q_force, p.branch, TraceKind::Step));
            }
            if dense {
                let (a, b) = ((q.sample, q_force), (p.sample, p.force));
                let n = pieces(a, b, spans);
                for s in between(scene, &q.sample, &p.sample, p.branch, n) {
                    let force = law.force(s.h, p.branch);
                    out.push(si.row(&s, force, p.branch, TraceKind::Step));
                }
            }
        }
        out.push(si.row(&p.sample, p.force, p.branch, p.kind));
    }
    out
}

/// The spans of tau, h, v and f over the trace.
fn spans(trace: &[TracePoint]) -> [f64; 4] {
    let span = |pick: fn(&TracePoint) -> f64| {
        let (lo, hi) = extremes(trace.iter().map(pick));
        trace.get(hi).map_or(0.0, pick) - trace.get(lo).map_or(0.0, pick)
    };
    [
        span(|p| p.sample.tau),
        span(|p| p.sample.h),
        span(|p| p.sample.v),
        span(|p| p.force),
    ]
}

/// Pieces to draw the step from `a` to `b` (state and force) in: each at most [`SEGMENT`]
/// of every span, and at most [`MAX_PIECES`].
fn pieces(a: (Sample, f64), b: (Sample, f64), spans: [f64; 4]) -> usize {
    let (p, q) = (a.0, b.0);
    let steps = [q.tau - p.tau, q.h - p.h, q.v - p.v, b.1 - a.1];
    let widest = steps
        .iter()
        .zip(spans)
        .filter(|(_, span)| *span > 0.0)
        .map(|(step, span)| step.abs() / span)
        .fold(0.0, f64::max);
    ((widest / SEGMENT).ceil() as usize).clamp(1, MAX_PIECES)
}

/// The `n - 1` states inside the step from `p` to `q` on `branch`, evenly spaced in time,
/// on the quintic Hermite through both ends with h'' = f(h, branch) - p - c_d h'.
fn between(scene: &Scene, p: &Sample, q: &Sample, branch: Branch, n: usize) -> Vec<Sample> {
    if n < 2 || q.tau.partial_cmp(&p.tau) != Some(std::cmp::Ordering::Greater) {
        return Vec::new();
    }
    let dl = scene.dimless();
    let accel = |s: &Sample| Sample {
        a: scene.law().force(s.h, branch) - dl.preload - dl.damping.map_or(0.0, |c| c * s.v),
        ..*s
    };
    let quintic = Quintic::new(&accel(p), &accel(q));
    (1..n)
        .map(|m| {
            let s = m as f64 / n as f64;
            let (h, v, a) = quintic.eval(s);
            Sample {
                tau: quintic.tau(s),
                h,
                v,
                a,
            }
        })
        .collect()
}

/// The range of h the impact visited: the trace's, or h_min to h0 without a trace.
fn visited(scene: &Scene, impact: &Impact, trace: &[TracePoint]) -> (f64, f64) {
    let hs = trace.iter().map(|p| p.sample.h).filter(|h| h.is_finite());
    match hs.fold(None, |b: Option<(f64, f64)>, h| {
        Some(b.map_or((h, h), |(lo, hi)| (lo.min(h), hi.max(h))))
    }) {
        Some(range) => range,
        None => (impact.h_min, scene.dimless().h0),
    }
}

/// (d \[m\], f_load \[N\], f_unload \[N\]) over the visited range of h plus a margin.
fn law_curves(scene: &Scene, lo: f64, hi: f64) -> Vec<(f64, f64, f64)> {
    let margin = LAW_MARGIN * (hi - lo).max(1.0);
    let (lo, hi) = (lo - margin, hi + margin);
    let (law, fs, sigma) = (scene.law(), scene.force_scale(), scene.surface().sigma);
    (0..LAW_SAMPLES)
        .map(|k| {
            let h = lo + (hi - lo) * k as f64 / (LAW_SAMPLES - 1) as f64;
            (h * sigma, law.load(h) * fs, law.unload(h) * fs)
        })
        .collect()
}

/// The SI prefix that puts `largest` in [1, 1000) (or the smallest prefix offered).
fn prefixed(largest: f64, base: &str) -> Unit {
    const PREFIXES: [(f64, &str); 5] = [
        (1.0, ""),
        (1e-3, "m"),
        (1e-6, "u"),
        (1e-9, "n"),
        (1e-12, "p"),
    ];
    let (size, prefix) = PREFIXES
        .into_iter()
        .find(|&(size, _)| largest >= size)
        .unwrap_or(PREFIXES[PREFIXES.len() - 1]);
    Unit {
        size,
        name: format!("{prefix}{base}"),
    }
}

/// A value with 4 significant digits and its prefixed unit, e.g. "68.27 ns".
fn quantity(value: f64, base: &str) -> String {
    let unit = prefixed(value.abs(), base);
    format!("{} {}", significant(value / unit.size), unit.name)
}

/// A number with 4 significant digits, trailing zeros dropped (scientific outside [1e-3, 1e5)).
fn significant(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let exp = v.abs().log10().floor() as i32;
    if !(-3..5).contains(&exp) {
        return format!("{v:.3e}");
    }
    let s = format!("{v:.*}", (3 - exp).max(0) as usize);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').into()
    } else {
        s
    }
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
        let label = if self.scene.law().has_pull_off() {
            curves.push((f64::NAN, f64::NAN));
            curves.extend(law.iter().map(|l| (l.0 * 1e9, l.2 / fu)));
            "law: f_load, f_unload = f_load - P"
        } else {
            "law: f_load = f_unload (no adhesion)"
        };
        let mut series = vec![line(label, curves, Style::Dashed, colour::LAW)];
        let xy = |r: &Row| (r.d * 1e9, r.f / fu);
        series.extend(path(rows, xy, true));
        series.extend(self.events(rows, xy, true));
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
        self.time_panel("gap against time", self.gap_label(), rows, xy, vec![])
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
        self.time_panel(title, y_label, rows, xy, vec![reference])
    }

    /// Panel 4: the interface force against time.
    fn force_time(&self, rows: &[Row]) -> Panel {
        let (tu, fu) = (self.time.size, self.force.size);
        let xy = |r: &Row| (r.t / tu, r.f / fu);
        self.time_panel("force against time", self.force_label(), rows, xy, vec![])
    }

    /// A panel of one quantity against time: `extra` first, then the path and its events
    /// (explained by the first panel's legend).
    fn time_panel(
        &self,
        title: &str,
        y_label: String,
        rows: &[Row],
        xy: impl Fn(&Row) -> (f64, f64),
        extra: Vec<Series>,
    ) -> Panel {
        let mut series = extra;
        series.extend(path(rows, &xy, false));
        series.extend(self.events(rows, xy, false));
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

/// The title: a headline (surface, speed, outcome, e), then the details that apply.
fn title(scene: &Scene, impact: &Impact) -> Vec<String> {
    let spec = scene.spec();
    let outcome = match (impact.outcome, impact.limit) {
        (Outcome::Captured, Some(Limit::Reversals)) => {
            format!("captured at the limit of {} reversals", spec.max_reversals)
        }
        (Outcome::Captured, Some(Limit::Time)) => {
            format!("captured at the time limit {}", quantity(impact.time, "s"))
        }
        (outcome, _) => outcome.to_string(),
    };
    let e = match impact.outcome {
        Outcome::Rebound => format!("{:.4}", impact.e),
        _ => "0 (no rebound)".into(),
    };
    let headline = format!(
        "{}: impact at {} m/s, {outcome}, e = {e}",
        scene.surface().name,
        significant(impact.velocity),
    );
    let mut lines = vec![headline];
    lines.extend(wrap(&details(scene, impact), DETAIL_WIDTH));
    lines
}

/// The numbers of one impact that apply to its scene, in reading order.
fn details(scene: &Scene, impact: &Impact) -> Vec<String> {
    let (spec, surface) = (scene.spec(), scene.surface());
    let nm = |d: f64| significant(d * 1e9);
    let mut parts = vec![match spec.contact {
        Contact::Gw => "GW contact".to_string(),
        Contact::Sphere => format!("sphere contact, R = {} um", significant(surface.r * 1e6)),
    }];
    if !spec.adhesion {
        parts.push("no adhesion".into());
    }
    if let Some(c) = spec.terms.damping {
        parts.push(format!("damping {} N s/m", significant(c)));
    }
    if let Some(p) = spec.terms.preload {
        parts.push(format!("preload {} (not in F)", quantity(p, "N")));
    }
    parts.push(format!("e_energy = {:.4}", impact.e_energy));
    if let Some(p) = impact.e_paper {
        parts.push(format!("e_paper = {p:.4} (sqrt {:.4})", p.sqrt()));
    }
    parts.push(match spec.contact {
        Contact::Gw => format!(
            "h_min = {} sigma (d_min = {} nm)",
            significant(impact.h_min),
            nm(impact.d_min)
        ),
        Contact::Sphere => format!("d_min = {} nm", nm(impact.d_min)),
    });
    let n = impact.reversals;
    parts.push(format!("{n} reversal{}", if n == 1 { "" } else { "s" }));
    parts.push(format!("peak force {}", quantity(impact.peak_force, "N")));
    let law = scene.law();
    if law.has_pull_off() {
        let p = (law.load(impact.h_min) - law.unload(impact.h_min)) * scene.force_scale();
        let name = match spec.contact {
            Contact::Gw => "P(h_min)",
            Contact::Sphere => "2 pi R gamma",
        };
        parts.push(format!("loop height {name} = {}", quantity(p, "N")));
    }
    parts.push(format!(
        "contact time {}",
        quantity(impact.contact_time, "s")
    ));
    let y = &impact.yield_check;
    parts.push(match spec.contact {
        Contact::Gw if y.is_significant() => format!(
            "{} summits past yield (delta_c = {} nm)",
            significant(y.count),
            nm(y.delta_c)
        ),
        Contact::Gw => "no summit past yield".into(),
        Contact::Sphere if y.is_significant() => {
            format!("sphere past yield (delta_c = {} nm)", nm(y.delta_c))
        }
        Contact::Sphere => format!("sphere within yield (delta_c = {} nm)", nm(y.delta_c)),
    });
    parts
}

/// Joins `parts` with ", " into lines of at most `width` characters (a longer part stands alone).
fn wrap(parts: &[String], width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for part in parts {
        match lines.last_mut() {
            Some(last) if last.len() + 2 + part.len() <= width => {
                last.push_str(", ");
                last.push_str(part);
            }
            _ => lines.push(part.clone()),
        }
    }
    lines
}

/// Height of the headline and of each further title line, in pixels.
const TITLE_LINES: (u32, u32) = (30, 20);

/// `svg` (a document of [`render_svg`]) nested below the title `lines`, the first as a headline.
fn with_title(svg: &str, lines: &[String]) -> Result<String> {
    let size = |name: &str| -> Option<u32> {
        let open = &svg[svg.find("<svg")?..];
        let open = &open[..open.find('>')?];
        let start = open.find(&format!(" {name}=\""))? + name.len() + 3;
        open[start..].split('"').next()?.parse().ok()
    };
    let (Some(width), Some(height)) = (size("width"), size("height")) else {
        return Err(Error::Render {
            message: "the panel grid has no SVG width and height".into(),
        });
    };
    let top = TITLE_LINES.0 + TITLE_LINES.1 * lines.len().saturating_sub(1) as u32 + 6;
    let total = height + top;
    let mut out = format!(
        "<svg width=\"{width}\" height=\"{total}\" viewBox=\"0 0 {width} {total}\" xmlns=\"http://www.w3.org/2000/svg\">\n\
         <rect x=\"0\" y=\"0\" width=\"{width}\" height=\"{total}\" fill=\"#FFFFFF\" stroke=\"none\"/>\n"
    );
    for (k, text) in lines.iter().enumerate() {
        let (y, size, weight) = match k {
            0 => (22, 19, "bold"),
            _ => (TITLE_LINES.0 + TITLE_LINES.1 * k as u32 - 4, 14, "normal"),
        };
        out.push_str(&format!(
            "<text x=\"{}\" y=\"{y}\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"{size}\" font-weight=\"{weight}\" fill=\"#000000\">{}</text>\n",
            width / 2,
            escape(text)
        ));
    }
    out.push_str(&format!("<g transform=\"translate(0,{top})\">\n"));
    out.push_str(svg.trim_end());
    out.push_str("\n</g>\n</svg>\n");
    Ok(out)
}

/// Text escaped for an SVG element's content.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic trace of `n` steps: h and v oscillate, with an event every 1000 rows.
    fn trace(n: usize) -> Vec<TracePoint> {
        (0..n)
            .map(|i| {
                let tau = i as f64 * 0.01;
                TracePoint {
                    sample: Sample {
                        tau,
                        h: tau.cos() * (1.0 + tau),
                        v: -tau.sin(),
                        a: 0.0,
                    },
                    branch: Branch::Load,
                    force: (3.0 * tau).sin(),
                    kind: if i % 1000 == 0 {
                        TraceKind::Reversal
                    } else {
                        TraceKind::Step
                    },
                }
            })
            .collect()
    }

    #[test]
    fn a_short_trace_is_drawn_whole() {
        assert_eq!(decimate(&trace(MAX_DRAWN)).len(), MAX_DRAWN);
    }

    #[test]
    fn decimation_keeps_events_ends_and_extremes() {
        let t = trace(40_000);
        let kept = decimate(&t);
        assert!(kept.len() <= 8 * BUCKETS + 40, "{}", kept.len());
        assert!(kept.windows(2).all(|w| w[0] < w[1]));
        assert_eq!((kept[0], *kept.last().unwrap()), (0, t.len() - 1));
        for i in (0..t.len()).step_by(1000) {
            assert!(kept.contains(&i), "event {i}");
        }
        let picks: [fn(&TracePoint) -> f64; 3] = [|p| p.sample.h, |p| p.sample.v, |p| p.force];
        for pick in picks {
            let (lo, hi) = extremes(t.iter().map(pick));
            assert!(kept.contains(&lo) && kept.contains(&hi));
        }
    }

    #[test]
    fn units_take_the_prefix_of_the_largest_value() {
        assert_eq!(prefixed(4.25, "N").name, "N");
        assert_eq!(prefixed(0.029, "N").name, "mN");
        assert_eq!(prefixed(4.08e-7, "s").name, "ns");
        assert_eq!(prefixed(1.04e-5, "s").name, "us");
        assert_eq!(prefixed(0.0, "s").name, "ps");
        assert_eq!(quantity(6.827e-8, "s"), "68.27 ns");
        assert_eq!(significant(0.05), "0.05");
        assert_eq!(significant(-6.0867), "-6.087");
    }

    #[test]
    fn the_title_wraps_its_details_and_escapes_text() {
        let parts: Vec<String> = ["a".repeat(70), "b".repeat(40), "c".repeat(30)].into();
        let lines = wrap(&parts, DETAIL_WIDTH);
        assert_eq!(lines.len(), 2);
        assert!(lines.iter().all(|l| l.len() <= DETAIL_WIDTH));
        let svg = r#"<svg width="10" height="20" viewBox="0 0 10 20"></svg>"#;
        let titled = with_title(svg, &["a < b & c".into()]).unwrap();
        assert!(titled.contains("a &lt; b &amp; c"));
        assert!(
            titled.starts_with(r#"<svg width="10" height="56""#),
            "{titled}"
        );
        assert!(with_title("<p/>", &[]).is_err());
    }
}
