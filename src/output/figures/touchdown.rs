//! `touchdown --plot`: the equilibrium spacing d* against the flying height
//! d_f on both branches (docs/MODEL.md section 15), stable parts solid,
//! unstable dashed, the folds marked and the two jumps drawn: the loop.

use super::*;
use crate::model::force::Branch;
use crate::studies::touchdown::{CurvePoint, Folds, Holds};

/// One surface's panel: its curves, folds and where the model holds at the
/// deepest point of the path (the landing).
pub struct TouchdownPanel<'a> {
    /// the surface's name
    pub name: &'a str,
    /// its sigma \[m\] (the curves are dimensionless)
    pub sigma: f64,
    /// the folds
    pub folds: &'a Folds,
    /// the curves (`studies::touchdown::curves`)
    pub curves: &'a [CurvePoint],
    /// the model's limits at the landing
    pub landing: Holds,
}

/// nm per sigma-unit of `p`.
fn nm(sigma: f64, x: f64) -> f64 {
    x * sigma * 1e9
}

/// The points of `branch` where `keep(stable)` holds, and their neighbours
/// (so that the stable and unstable parts meet at the folds); NaN elsewhere
/// breaks the line.
fn part(p: &TouchdownPanel, branch: Branch, stable: bool) -> Vec<(f64, f64)> {
    let pts: Vec<&CurvePoint> = p.curves.iter().filter(|c| c.branch == branch).collect();
    let folds = p.folds;
    // the loop's flying heights, with a margin: the rest of the branch
    // (deep contact, where h_f falls far below d_TD) is left out
    let span = (folds.takeoff.flying - folds.touchdown.flying)
        .abs()
        .max(1.0);
    let (lo, hi) = (
        folds.touchdown.flying - 0.25 * span,
        folds.takeoff.flying + 0.25 * span,
    );
    (0..pts.len())
        .map(|i| {
            let near = |j: usize| pts.get(j).is_some_and(|c| c.stable == stable);
            let c = pts[i];
            let shown = near(i) || (i > 0 && near(i - 1)) || near(i + 1);
            if shown && (lo..=hi).contains(&c.flying) {
                (nm(p.sigma, c.flying), nm(p.sigma, c.spacing))
            } else {
                (f64::NAN, f64::NAN)
            }
        })
        .collect()
}

fn line(label: &str, points: Vec<(f64, f64)>, style: Style, colour: usize) -> Series {
    Series {
        label: label.into(),
        points,
        style,
        colour: Some(colour),
    }
}

/// Where the model holds at the landing, short enough to sit beside it.
fn landing_note(l: &Holds) -> String {
    let yielded = if l.yield_fraction * l.summits >= 1.0 {
        format!("{:.1} % yielded", 100.0 * l.yield_fraction)
    } else {
        "no yield".into()
    };
    format!(
        "{}landing: A_r/A_n {:.1} %, {} summits, {yielded}",
        if l.past() {
            "PAST THE MODEL'S LIMITS: "
        } else {
            ""
        },
        100.0 * l.area_fraction,
        crate::model::validity::count(l.summits),
    )
}

/// The panel of one surface (the ramp's figure draws over it).
pub(super) fn panel(p: &TouchdownPanel) -> Panel {
    let f = p.folds;
    let at = |flying: f64, spacing: f64| (nm(p.sigma, flying), nm(p.sigma, spacing));
    let td = at(f.touchdown.flying, f.touchdown.spacing);
    let land = at(f.landing.flying, f.landing.spacing);
    let to = at(f.takeoff.flying, f.takeoff.spacing);
    let flight = f.flight.map(|x| at(x.flying, x.spacing));
    // in at d_TD, held at the landing spacing until the unload branch holds
    // it (where the red curve starts), out at d_TO
    let held = at(f.unstick, f.landing.spacing);
    let mut jumps = vec![td, land, held, (f64::NAN, f64::NAN), to];
    jumps.extend(flight);
    let mut folds = vec![td, to];
    folds.extend(flight);
    folds.push(land);
    let l = &p.landing;
    let series = vec![
        line(
            "unload branch, stable",
            part(p, Branch::Unload, true),
            Style::Line,
            3,
        ),
        line(
            "unload branch, unstable",
            part(p, Branch::Unload, false),
            Style::Dashed,
            3,
        ),
        line(
            "load branch, stable",
            part(p, Branch::Load, true),
            Style::Line,
            0,
        ),
        line(
            "load branch, unstable",
            part(p, Branch::Load, false),
            Style::Dashed,
            0,
        ),
        line("path: jump in, held, jump out", jumps, Style::Dashed, 7),
        line(
            "touchdown, landing, takeoff, flight",
            folds,
            Style::Points,
            7,
        ),
    ];
    Panel {
        title: format!(
            "{}: touchdown {:.3} nm, takeoff {:.3} nm",
            p.name, td.0, to.0
        ),
        x_label: "flying height d_f [nm]".into(),
        y_label: "equilibrium spacing d* [nm]".into(),
        series,
        log_x: false,
        log_y: false,
        y_includes: Vec::new(),
        markers: vec![],
        notes: vec![
            (td.0, td.1, "touchdown".into()),
            (
                to.0,
                to.1,
                if f.release { "release" } else { "takeoff" }.into(),
            ),
            (land.0, land.1, landing_note(l)),
        ],
    }
}

/// The figure: one panel per surface, in one column.
pub fn touchdown_figure(panels: &[TouchdownPanel], layout: &Layout) -> Result<String> {
    let panels: Vec<Panel> = panels.iter().map(panel).collect();
    render_svg(&panels, 1, layout)
}
