//! `touchdown --ramp R --plot`: the spacing against the flying height over
//! a slow ramp (docs/MODEL.md section 15), the way down and the way up in
//! two colours, drawn over the quasi-static loop of `touchdown --plot`
//! (its panel, [`super::touchdown`]), the dynamic touchdown and takeoff
//! marked where the slider entered and last left the contact zone.

use super::touchdown::{TouchdownPanel, panel};
use super::*;
use crate::dynamics::scene::MIN_START_H0;
use crate::studies::touchdown::Holds;
use crate::studies::touchdown::ramp::{RampPoint, RampRun};

/// One surface's ramp over its quasi-static loop.
pub struct RampPanel<'a> {
    /// the loop (folds, curves, the landing's limits)
    pub loop_: TouchdownPanel<'a>,
    /// the ramp's run (its trace kept)
    pub run: &'a RampRun,
    /// its rate [m/s]
    pub rate: f64,
    /// where the model holds at the deepest point of the ramp
    pub deepest: Holds,
}

/// The trace's points on one leg, thinned: a point is kept when it is more
/// than 1/1000 of the figure's span from the last one kept in either
/// coordinate (the jumps keep every step, the slow creep few).
fn thinned(points: &[RampPoint], up: bool, sigma: f64, span: (f64, f64)) -> Vec<(f64, f64)> {
    let nm = |x: f64| x * sigma * 1e9;
    let mut out: Vec<(f64, f64)> = Vec::new();
    let leg: Vec<&RampPoint> = points.iter().filter(|p| p.up == up).collect();
    for (i, p) in leg.iter().enumerate() {
        let xy = (nm(p.flying), nm(p.spacing));
        let far = out.last().is_none_or(|l| {
            (xy.0 - l.0).abs() > span.0 / 1000.0 || (xy.1 - l.1).abs() > span.1 / 1000.0
        });
        if far || i + 1 == leg.len() {
            out.push(xy);
        }
    }
    out
}

/// The figure: one panel per surface, in one column.
pub fn ramp_figure(panels: &[RampPanel], layout: &Layout) -> Result<String> {
    let panels: Vec<Panel> = panels.iter().map(ramp_panel).collect();
    render_svg(&panels, 1, layout)
}

fn ramp_panel(p: &RampPanel) -> Panel {
    let sigma = p.loop_.sigma;
    let nm = |x: f64| x * sigma * 1e9;
    let mut base = panel(&p.loop_);
    let r = p.run;
    let span_x = nm(r.protocol.top - r.protocol.bottom).abs().max(1e-3);
    let span_y = nm(r.protocol.top - r.h_min).abs().max(1e-3);
    let leg = |up: bool, label: &str, colour: usize| Series {
        label: label.into(),
        points: thinned(&r.trace, up, sigma, (span_x, span_y)),
        style: Style::Line,
        colour: Some(colour),
    };
    let edge = nm(MIN_START_H0);
    let marks: Vec<(f64, f64)> = [r.touchdown, r.takeoff]
        .into_iter()
        .flatten()
        .map(|h| (nm(h), edge))
        .collect();
    let show = |h: Option<f64>| h.map_or("none".to_string(), |h| format!("{:.3}", nm(h)));
    let d = &p.deepest;
    let deepest = format!(
        "ramp down (deepest: A_r/A_n {:.1} %{})",
        100.0 * d.area_fraction,
        if d.past() { ", PAST LIMITS" } else { "" }
    );
    base.series.extend([
        leg(false, &deepest, 1),
        leg(true, "ramp up", 2),
        Series {
            label: format!(
                "dynamic touchdown {}, takeoff {} nm",
                show(r.touchdown),
                show(r.takeoff)
            ),
            points: marks,
            style: Style::Points,
            colour: Some(4),
        },
    ]);
    // the ramp's spacing is the slider's, not an equilibrium's
    base.y_label = "spacing d [nm] (the curves: equilibria d*)".into();
    base.title = format!(
        "{}, ramp {:e} m/s over the quasi-static loop",
        p.loop_.name, p.rate
    );
    base
}
