//! The work-precision diagram of the solvers.

use super::*;

/// The log-log work-precision diagram: error of e and of h_min against run
/// time, one line per solver.
pub fn work_precision_figure(points: &[Point], title: &str, layout: &Layout) -> Result<String> {
    let mut names: Vec<Method> = Vec::new();
    for p in points {
        if !names.contains(&p.solver) {
            names.push(p.solver);
        }
    }
    let series = |pick: fn(&Point) -> f64| -> Vec<Series> {
        names
            .iter()
            .map(|n| Series {
                label: n.to_string(),
                points: points
                    .iter()
                    .filter(|p| p.solver == *n)
                    .map(|p| (p.wall_time_s, pick(p)))
                    .collect(),
                style: Style::LinePoints,
                colour: None,
            })
            .collect()
    };
    // The points labelled with their tolerance (rtol = atol) at whole
    // decades, and every RK4 step (in t_s), so that labels do not pile up.
    let decade = |t: f64| (t.log10() - t.log10().round()).abs() < 1e-9;
    // Dop853's (the default's) first: where labels would overlap, the
    // plot keeps the first (`legible_notes`).
    let notes = |pick: fn(&Point) -> f64| -> Vec<(f64, f64, String)> {
        let mut labelled: Vec<&Point> = points
            .iter()
            .filter(|p| p.solver == Method::Rk4 || decade(p.tolerance))
            .collect();
        labelled.sort_by_key(|p| p.solver != Method::Dop853);
        labelled
            .iter()
            .map(|p| (p.wall_time_s, pick(p), format!("{:.1e}", p.tolerance)))
            .map(|(x, y, t)| (x, y, t.replace(".0e", "e")))
            .collect()
    };
    let panels = [
        Panel {
            title: format!("{title}: error of e"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|e - e_exact| [-] (labels: tolerance, or rk4 step in t_s)".into(),
            series: series(|p| p.error_e),
            log_x: true,
            log_y: true,
            y_includes: Vec::new(),
            notes: notes(|p| p.error_e),
            markers: vec![],
        },
        Panel {
            title: format!("{title}: error of h_min"),
            x_label: "wall time per impact [s] (median)".into(),
            y_label: "|h_min - h_min,exact| [sigma]".into(),
            series: series(|p| p.error_h_min),
            log_x: true,
            log_y: true,
            y_includes: Vec::new(),
            notes: notes(|p| p.error_h_min),
            markers: vec![],
        },
    ];
    render_svg(&panels, 2, layout)
}
