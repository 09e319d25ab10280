//! Elastic against elastic-plastic asperities.

use super::*;

/// Elastic against elastic-plastic asperities (the main job's comparison):
/// e against speed for every case, and the share of the impact energy that
/// the first bounce puts into plastic work for the yielding cases.
pub fn plastic_figure(
    c: &crate::studies::plastic_comparison::Comparison,
    layout: &Layout,
) -> Result<String> {
    use crate::model::Asperity;
    // Where two cases coincide (below yield, or with and without adhesion
    // for the plastic work), one is dashed and drawn over the other, so that
    // both stay visible; each case keeps its colour in both panels.
    let lines = |dashed: &dyn Fn(&crate::studies::plastic_comparison::Case) -> bool,
                 keep: &dyn Fn(&crate::studies::plastic_comparison::Case) -> bool,
                 pick: &dyn Fn(&crate::dynamics::Impact) -> f64| {
        let mut series: Vec<Series> = c
            .cases
            .iter()
            .enumerate()
            .filter(|(_, k)| keep(k))
            .map(|(index, k)| Series {
                label: k.label(),
                points: k.sweep.iter().map(|i| (i.velocity, pick(i))).collect(),
                style: if dashed(k) {
                    Style::Dashed
                } else {
                    Style::Line
                },
                colour: Some(index),
            })
            .collect();
        series.sort_by_key(|s| s.style == Style::Dashed);
        series
    };
    let elastic =
        |k: &crate::studies::plastic_comparison::Case| k.scene.spec().asperity == Asperity::Elastic;
    let mass = c.cases.first().map_or(1.0, |k| k.scene.spec().mass);
    let s = &c.surface;
    let panels = [
        Panel {
            title: format!("{}: COR against speed", s.name),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "e = v_out / v_in [-]".into(),
            series: {
                // the speeds where any case passes a limit of the model
                let mut e = lines(&elastic, &|_| true, &|i| i.e);
                let all: Vec<_> = c
                    .cases
                    .iter()
                    .flat_map(|k| k.sweep.iter().cloned())
                    .collect();
                e.extend(limit_shades(&crate::studies::main_job::tally(&all)));
                e
            },
            log_x: true,
            log_y: false,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers: vec![],
        },
        Panel {
            title: "plastic work at the first bounce".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "W_p / (m v_in^2 / 2) [%]".into(),
            series: lines(&|k| !k.scene.spec().adhesion, &|k| !elastic(k), &|i| {
                100.0 * i.plastic_share(mass).unwrap_or(0.0)
            }),
            log_x: true,
            log_y: false,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}
