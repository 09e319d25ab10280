//! With and without the lubricant meniscus.

use super::*;

/// With and without the lubricant meniscus (the main job's comparison): e
/// against speed on each surface, solid with the meniscus and dashed
/// without (one legend entry per surface, so that the legend fits in the
/// corner the curves leave empty; the v_c are in the summary's table); and the share of the impact
/// energy the meniscus takes on the first bounce of a rebound. Shaded: where
/// the sweeps with the meniscus pass a limit of the model.
pub fn meniscus_figure(
    c: &crate::studies::meniscus_comparison::Comparison,
    layout: &Layout,
) -> Result<String> {
    let mut cor = Vec::new();
    let mut share = Vec::new();
    let mut all = Vec::new();
    for (index, k) in c.surfaces.iter().enumerate() {
        let name = &k.surface().name;
        for (case, with) in [(&k.with, true), (&k.without, false)] {
            // one legend entry per surface (the solid line's); the style says which case
            cor.push(Series {
                label: if with { name.clone() } else { String::new() },
                points: case.sweep.iter().map(|i| (i.velocity, i.e)).collect(),
                style: if with { Style::Line } else { Style::Dashed },
                colour: Some(index),
            });
        }
        let mass = k.with.scene.spec().mass;
        share.push(Series {
            label: name.clone(),
            points: k
                .with
                .sweep
                .iter()
                .filter(|i| i.outcome == crate::dynamics::Outcome::Rebound)
                .filter_map(|i| {
                    i.meniscus_work.map(|w| {
                        (
                            i.velocity,
                            100.0 * w / (0.5 * mass * i.velocity * i.velocity),
                        )
                    })
                })
                .collect(),
            style: Style::Line,
            colour: Some(index),
        });
        all.extend(k.with.sweep.iter().cloned());
    }
    cor.extend(limit_shades(&crate::studies::main_job::tally(&all)));
    let panels = [
        Panel {
            title: "e against speed: solid with the meniscus, dashed without".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "e = v_out / v_in [-]".into(),
            series: cor,
            log_x: true,
            log_y: false,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers: vec![],
        },
        Panel {
            title: "meniscus work at the first bounce (rebounds)".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "W_m / (m v_in^2 / 2) [%]".into(),
            series: share,
            log_x: true,
            log_y: true,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}
