//! The paper's Figs. 3-6: the works and e_paper against separation.

use super::*;

/// The four panels of the paper's Figs. 3-6 (W_d*, W_l*, W_r*, e_paper against h).
pub fn curves_figure(curves: &[(String, Vec<Works>)], layout: &Layout) -> Result<String> {
    type Pick = fn(&Works) -> f64;
    let panel = |title: &str, y_label: &str, pick: Pick| Panel {
        title: title.into(),
        x_label: "mean separation h = d / sigma [-]".into(),
        y_label: y_label.into(),
        series: curves
            .iter()
            .map(|(name, w)| Series {
                label: name.clone(),
                points: w.iter().map(|w| (w.h, pick(w))).collect(),
                style: Style::Line,
                colour: None,
            })
            .collect(),
        log_x: false,
        log_y: false,
        y_includes: Vec::new(),
        notes: Vec::new(),
        markers: vec![],
    };
    let panels = [
        panel(
            "Fig. 3: deformation work W_d*",
            "W_d* = W_d / (A_n K sigma) [-]",
            |w| w.wd,
        ),
        panel(
            "Fig. 4: loss of work W_l*",
            "W_l* = W_l / (A_n K sigma) [-]",
            |w| w.wl,
        ),
        panel(
            "Fig. 5: restoration work W_r*",
            "W_r* = W_r / (A_n K sigma) [-]",
            |w| w.wr,
        ),
        panel(
            "Fig. 6: coefficient of restitution e_paper",
            "e_paper = W_r*/W_d* [-]",
            |w| w.e,
        ),
    ];
    let mut panels = panels.to_vec();
    if curves
        .iter()
        .any(|(_, ws)| ws.iter().any(|w| w.wp.is_some()))
    {
        panels.push(panel(
            "plastic work W_p* (load to h and back)",
            "W_p* = W_p / (A_n K sigma) [-]",
            |w| w.wp.unwrap_or(f64::NAN),
        ));
    }
    render_svg(&panels, 2, layout)
}
