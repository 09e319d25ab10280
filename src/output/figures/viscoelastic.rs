//! Elastic against viscoelastic summits.

use super::*;

/// Elastic against viscoelastic summits (the main job's comparison): e
/// against speed for A and A = 0, with and without adhesion, beside the
/// paper's quasi-static sqrt(e_paper) (at the elastic impacts' h_min), the
/// peak of e(v) marked; and the share of the impact energy the first bounce
/// loses to the viscous term.
pub fn viscoelastic_figure(
    c: &crate::studies::viscoelastic_comparison::Comparison,
    layout: &Layout,
) -> Result<String> {
    let series = |pick: &dyn Fn(&crate::dynamics::Impact) -> Option<f64>, viscous_only: bool| {
        c.cases
            .iter()
            .enumerate()
            .filter(|(_, k)| !viscous_only || k.scene.spec().terms.viscoelastic.is_some())
            .map(|(index, k)| Series {
                label: k.label(),
                points: k
                    .sweep
                    .iter()
                    .filter_map(|i| pick(i).map(|y| (i.velocity, y)))
                    .collect(),
                style: if k.scene.spec().terms.viscoelastic.is_some() {
                    Style::Line
                } else {
                    Style::Dashed
                },
                colour: Some(index),
            })
            .collect::<Vec<_>>()
    };
    let mut cor = series(&|i| Some(i.e), false);
    // the elastic adhesive sweep's h_min gives the quasi-static curve
    cor.push(Series {
        label: "sqrt(e_paper) (quasi-static)".into(),
        points: c.cases[1]
            .sweep
            .iter()
            .filter_map(|i| i.e_paper.map(|p| (i.velocity, p.max(0.0).sqrt())))
            .collect(),
        style: Style::Points,
        colour: Some(c.cases.len()),
    });
    // where the viscoelastic adhesive case (the peak's) passes a limit
    cor.extend(limit_shades(&crate::studies::main_job::tally(
        &c.cases[0].sweep,
    )));
    let name = c.cases[0].scene.surface().name.clone();
    let mass = c.cases[0].scene.spec().mass;
    let markers = c.peak.map_or(Vec::new(), |p| {
        vec![(
            p.velocity,
            format!("peak e = {:.4} at {:.3} m/s", p.e, p.velocity),
        )]
    });
    let panels = [
        Panel {
            title: format!("{name}: COR against speed, viscoelastic summits"),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "e = v_out / v_in [-]".into(),
            series: cor,
            log_x: true,
            log_y: false,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers,
        },
        Panel {
            title: "viscous work at the first bounce".into(),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "W_v / (m v_in^2 / 2) [%]".into(),
            series: series(
                &|i| {
                    i.viscous_work
                        .map(|w| 100.0 * w / (0.5 * mass * i.velocity * i.velocity))
                },
                true,
            ),
            log_x: true,
            log_y: false,
            y_includes: Vec::new(),
            notes: Vec::new(),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}
