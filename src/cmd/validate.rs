//! `gwimpact validate`: runs the catalogue of correctness checks
//! (`studies::validation`), prints its table and writes validation.csv,
//! validation.md and validation.svg; exit 1 if any check fails.

use super::flags::{JobFigures, make_out_dir};
use clap::Args;
use gwimpact::error::{Error, Result};
use gwimpact::output::validation::{
    validate_command, validation_csv, validation_figure, validation_markdown, validation_table,
};
use gwimpact::output::{emit, write_atomic};
use gwimpact::studies::validation::{Size, catalogue};
use std::path::PathBuf;

#[derive(Args)]
pub struct ValidateArgs {
    /// fewer cases of every check (under a minute on 2 cores), as CI runs it
    #[arg(long)]
    quick: bool,
    /// the folder for validation.csv, validation.md and validation.svg (or
    /// .png, .pdf: --figure-format)
    #[arg(long, default_value = "validation", value_name = "DIR")]
    out_dir: PathBuf,
    #[command(flatten)]
    figures: JobFigures,
}

pub fn run(a: ValidateArgs) -> Result<()> {
    let figures = a.figures.files(&a.out_dir.join("validation.svg"))?;
    make_out_dir(&a.out_dir)?;
    let started = std::time::Instant::now();
    let size = if a.quick { Size::Quick } else { Size::Full };
    let checks = catalogue(size)?;
    let command = validate_command(a.quick, &a.out_dir);
    write_atomic(
        &a.out_dir.join("validation.csv"),
        &validation_csv(&checks, &command)?,
    )?;
    write_atomic(
        &a.out_dir.join("validation.md"),
        figures
            .rename_in(&validation_markdown(&checks, &command))
            .as_bytes(),
    )?;
    let figure = validation_figure(&checks, &figures.layout)?;
    figures.write(&a.out_dir, "validation", &figure)?;
    emit(None, validation_table(&checks).as_bytes())?;
    eprintln!(
        "wrote {}/validation.csv, .md and .{} in {:.1} s",
        a.out_dir.display(),
        figures.extension(),
        started.elapsed().as_secs_f64()
    );
    let failed: Vec<&str> = checks
        .iter()
        .filter(|c| !c.passed())
        .map(|c| c.check)
        .collect();
    if failed.is_empty() {
        return Ok(());
    }
    Err(Error::Failed {
        what: "validate".into(),
        message: format!("{} check(s) failed: {}", failed.len(), failed.join("; ")),
    })
}
