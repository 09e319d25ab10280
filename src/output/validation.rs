//! The outputs of `gwimpact validate`: the terminal table, `validation.csv`,
//! `validation.md` and the figure (worst error over tolerance per check).

use super::plot::{Layout, Panel, Series, Style, render_svg};
use crate::error::Result;
use crate::studies::validation::Check;
use std::fmt::Write as _;
use std::path::Path;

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
    /// which scenes the check runs (surfaces, contact, law, adhesion,
    /// speeds, and what else differs from the defaults), or which arguments
    /// for a check of a pure function
    pub scenes: &'a str,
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
            scenes: &c.scenes,
            cases: c.cases,
            worst_error: c.worst_error,
            tolerance: c.tolerance,
            ratio: c.worst_error / c.tolerance,
            passed: c.passed(),
            error: c.error,
        })
        .collect()
}

/// The command line of a run, as `validation.csv`'s first line and
/// `validation.md` state it: `gwimpact validate [--quick] --out-dir DIR`
/// (DIR single-quoted for the shell when it holds anything but letters,
/// digits and `_-./:+,@%=`).
pub fn validate_command(quick: bool, out_dir: &Path) -> String {
    let dir = out_dir.display().to_string();
    let plain = !dir.is_empty()
        && dir
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-./:+,@%=".contains(c));
    let dir = if plain {
        dir
    } else {
        format!("'{}'", dir.replace('\'', r"'\''"))
    };
    format!(
        "gwimpact validate{} --out-dir {dir}",
        if quick { " --quick" } else { "" }
    )
}

/// `validation.csv`: the line `# COMMAND`, then the header and one row per check.
pub fn validation_csv(checks: &[Check], command: &str) -> Result<Vec<u8>> {
    let mut out = format!("# {command}\n").into_bytes();
    out.extend(super::csv_bytes(&validation_rows(checks))?);
    Ok(out)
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

/// `validation.md`: the command, the table (one row per check), then per
/// check the scenes it runs and how its error is measured.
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
    out.push_str("\nThe scenes each check runs (defaults where not said: Dop853 at rtol 1e-12, atol 1e-14):\n\n");
    for r in &rows {
        let _ = writeln!(out, "{}. {}: {}.", r.number, r.check, r.scenes);
    }
    out.push_str("\nHow each error is measured, and why its tolerance is what it is:\n\n");
    for r in &rows {
        let _ = writeln!(out, "{}. {}: {}.", r.number, r.check, r.error);
    }
    out
}

/// The figure: worst error over tolerance per check (log scale), the line
/// at 1 that a check must stay under.
pub fn validation_figure(checks: &[Check], layout: &Layout) -> Result<String> {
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
        // two decades above the tolerance line, where the legend goes (not over
        // a check drawn at the floor)
        y_includes: vec![100.0],
        markers: vec![],
        notes,
    };
    render_svg(&[panel], 1, layout)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_names_quick_and_quotes_an_odd_folder() {
        assert_eq!(
            validate_command(false, Path::new("validation")),
            "gwimpact validate --out-dir validation"
        );
        assert_eq!(
            validate_command(true, Path::new("/tmp/a b/it's")),
            r"gwimpact validate --quick --out-dir '/tmp/a b/it'\''s'"
        );
    }
}
