//! The outputs of `gwimpact validate`: the terminal table, `validation.csv`,
//! `validation.md` and the figure (worst error over tolerance per check).

use super::plot::{Panel, Series, Style, render_svg};
use crate::error::Result;
use crate::studies::validation::Check;
use std::fmt::Write as _;

/// Where a check whose worst error is 0 is drawn on the figure's log axis.
const FIGURE_FLOOR: f64 = 1e-6;

/// One row of `validation.csv`: the check, numbered, and whether it passed
/// (the csv crate cannot flatten a nested struct, so the fields are copied).
#[derive(Debug, Clone, serde::Serialize)]
pub struct ValidationRow<'a> {
    /// the check's number in the catalogue (the figure's x)
    pub number: usize,
    /// what is checked
    pub check: &'a str,
    /// what it is checked against
    pub reference: &'a str,
    /// cases compared
    pub cases: usize,
    /// the largest error over the cases [as the error column says]
    pub worst_error: f64,
    /// the largest error allowed [as the error column says]
    pub tolerance: f64,
    /// worst_error / tolerance \[1\]
    pub ratio: f64,
    /// worst_error <= tolerance
    pub passed: bool,
    /// how the error is measured and why the tolerance is what it is
    pub error: &'a str,
}

/// The rows of `validation.csv`.
pub fn validation_rows(checks: &[Check]) -> Vec<ValidationRow<'_>> {
    checks
        .iter()
        .enumerate()
        .map(|(i, c)| ValidationRow {
            number: i + 1,
            check: c.check,
            reference: c.reference,
            cases: c.cases,
            worst_error: c.worst_error,
            tolerance: c.tolerance,
            ratio: c.worst_error / c.tolerance,
            passed: c.passed(),
            error: c.error,
        })
        .collect()
}

fn verdict(passed: bool) -> &'static str {
    if passed { "ok" } else { "FAILED" }
}

/// The table on stdout: number, verdict, worst, tolerance, cases, check.
pub fn validation_table(checks: &[Check]) -> String {
    let mut out = format!(
        "{:>2}  {:6}  {:>10}  {:>10}  {:>6}  check\n",
        "#", "result", "worst", "tolerance", "cases"
    );
    for r in validation_rows(checks) {
        let _ = writeln!(
            out,
            "{:>2}  {:6}  {:>10.2e}  {:>10.2e}  {:>6}  {}",
            r.number,
            verdict(r.passed),
            r.worst_error,
            r.tolerance,
            r.cases,
            r.check
        );
    }
    let failed = checks.iter().filter(|c| !c.passed()).count();
    let _ = writeln!(
        out,
        "{} of {} checks passed{}",
        checks.len() - failed,
        checks.len(),
        if failed > 0 {
            format!("; {failed} FAILED")
        } else {
            String::new()
        }
    );
    out
}

/// `validation.md`: the command, then one section of the table per check
/// with its reference and how its error is measured.
pub fn validation_markdown(checks: &[Check], command: &str) -> String {
    let mut out = String::from("# Validation\n\n");
    let _ = writeln!(
        out,
        "Made by `{command}` (gwimpact {}). Each check compares gwimpact with a \
         reference it does not share and holds the worst error to a tolerance \
         justified by the method's own error.\n",
        env!("CARGO_PKG_VERSION")
    );
    out.push_str("![worst error over tolerance per check](validation.svg)\n\n");
    out.push_str("| # | check | reference | cases | worst error | tolerance | result |\n");
    out.push_str("|---|---|---|---|---|---|---|\n");
    let rows = validation_rows(checks);
    for r in &rows {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {:.2e} | {:.2e} | {} |",
            r.number,
            r.check,
            r.reference,
            r.cases,
            r.worst_error,
            r.tolerance,
            verdict(r.passed)
        );
    }
    out.push_str("\nHow each error is measured, and why its tolerance is what it is:\n\n");
    for r in &rows {
        let _ = writeln!(out, "{}. {}: {}.", r.number, r.check, r.error);
    }
    out
}

/// The figure: worst error over tolerance per check (log scale), the line
/// at 1 that a check must stay under.
pub fn validation_figure(checks: &[Check]) -> Result<String> {
    let rows = validation_rows(checks);
    let n = rows.len() as f64;
    let points: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.number as f64, r.ratio.max(FIGURE_FLOOR)))
        .collect();
    let notes = rows
        .iter()
        .map(|r| {
            (
                r.number as f64,
                r.ratio.max(FIGURE_FLOOR),
                r.number.to_string(),
            )
        })
        .collect();
    let panel = Panel {
        title: "gwimpact validate: worst error / tolerance per check".into(),
        x_label: format!("check (numbered as in validation.md; 0 drawn at {FIGURE_FLOOR:e})"),
        y_label: "worst error / tolerance".into(),
        series: vec![
            Series {
                label: "checks".into(),
                points,
                style: Style::Points,
                colour: None,
            },
            Series {
                label: "tolerance (pass below)".into(),
                points: vec![(0.5, 1.0), (n + 0.5, 1.0)],
                style: Style::Dashed,
                colour: None,
            },
        ],
        log_x: false,
        log_y: true,
        markers: vec![],
        notes,
    };
    render_svg(&[panel], 1)
}
