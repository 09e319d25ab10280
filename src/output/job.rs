//! The files of the main job, written from its report: one sweep CSV per
//! scene, `thresholds.csv`, `curves.csv`, `map.csv`, `plastic.csv`,
//! `viscoelastic.csv` and the figures, `summary.md`.

use super::csv::csv_bytes;
use super::figures::{
    comparison_figure, curves_figure, map_figure, plastic_figure, sweep_figure, viscoelastic_figure,
};
use super::files::write_atomic;
use super::rows::{ImpactRow, curves_rows, job_threshold_row, map_file_bytes, with_scene};
use super::summary::summary;
use crate::dynamics::{Impact, Scene};
use crate::error::Result;
use crate::studies::SweepSeries;
use crate::studies::main_job::JobReport;
use std::path::Path;

/// Writes every file of `report` into `dir` (which must exist); `seconds` is
/// the job's wall time, quoted in the summary.
pub fn write_job(report: &JobReport, dir: &Path, seconds: f64) -> Result<()> {
    for r in &report.scenes {
        let sweep = std::iter::once((&r.scene, r.sweep.as_slice()));
        write_atomic(
            &dir.join(format!("sweep_{}.csv", r.row.name)),
            &sweeps_csv(&r.row.name, sweep)?,
        )?;
    }
    if !report.curves.is_empty() {
        write_atomic(
            &dir.join("curves.csv"),
            &csv_bytes(&curves_rows(&report.curves))?,
        )?;
        write_atomic(
            &dir.join("curves.svg"),
            curves_figure(&report.curves)?.as_bytes(),
        )?;
    }
    if !report.scenes.is_empty() {
        let all: Vec<SweepSeries> = report.scenes.iter().map(|r| r.series.clone()).collect();
        let log = report.log_axes();
        write_atomic(
            &dir.join("cor_vs_velocity.svg"),
            sweep_figure(&all, log)?.as_bytes(),
        )?;
        write_atomic(
            &dir.join("comparison.svg"),
            comparison_figure(&all, log)?.as_bytes(),
        )?;
        let rows: Vec<_> = report
            .scenes
            .iter()
            .flat_map(|r| with_scene(&r.row.name, &r.scene, [job_threshold_row(r)]))
            .collect();
        write_atomic(&dir.join("thresholds.csv"), &csv_bytes(&rows)?)?;
    }
    if let Some(c) = &report.plastic {
        let cases = c.cases.iter().map(|k| (&k.scene, k.sweep.as_slice()));
        write_atomic(&dir.join("plastic.csv"), &sweeps_csv("", cases)?)?;
        write_atomic(&dir.join("plastic.svg"), plastic_figure(c)?.as_bytes())?;
    }
    if let Some(c) = &report.viscoelastic {
        let cases = c.cases.iter().map(|k| (&k.scene, k.sweep.as_slice()));
        write_atomic(&dir.join("viscoelastic.csv"), &sweeps_csv(&c.name, cases)?)?;
        write_atomic(
            &dir.join("viscoelastic.svg"),
            viscoelastic_figure(c)?.as_bytes(),
        )?;
    }
    if let Some(m) = &report.map {
        write_atomic(&dir.join("map.csv"), &map_file_bytes(&m.spec, &m.points)?)?;
        write_atomic(&dir.join("map.svg"), map_figure(&m.values())?.as_bytes())?;
    }
    write_atomic(&dir.join("summary.md"), summary(report, seconds).as_bytes())
}

/// The CSV of one or several sweeps, one (scene, impacts) each, every row
/// with its scene's columns (named `name`): a scene's or a comparison's file.
fn sweeps_csv<'a>(
    name: &str,
    cases: impl Iterator<Item = (&'a Scene, &'a [Impact])>,
) -> Result<Vec<u8>> {
    let rows: Vec<_> = cases
        .flat_map(|(scene, sweep)| {
            with_scene(name, scene, sweep.iter().map(|i| ImpactRow::new(scene, i)))
        })
        .collect();
    csv_bytes(&rows)
}
