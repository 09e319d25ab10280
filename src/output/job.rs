//! The files of the main job, written from its report: one sweep CSV per
//! scene, `thresholds.csv`, `curves.csv`, `map.csv`, `plastic.csv`,
//! `viscoelastic.csv`, `meniscus_with.csv`, `meniscus_without.csv`,
//! `bearing_scan.csv`, `bearing_transitions.csv` and the figures, `summary.md`.

use super::csv::csv_bytes;
use super::figure_file::{FigureFormat, figure_bytes};
use super::figures::{
    SweepLayout, comparison_figure, curves_figure, map_figure, meniscus_figure, plastic_figure,
    sweep_figure, viscoelastic_figure,
};
use super::files::write_atomic;
use super::plot::Layout;
use super::rows::{ImpactRow, curves_rows, job_threshold_row, map_file_bytes, with_scene};
use super::summary::summary;
use crate::dynamics::{Impact, Scene};
use crate::error::Result;
use crate::studies::SweepSeries;
use crate::studies::main_job::JobReport;
use std::path::Path;

/// The figures of a job (the main job, `validate`): the format and size they
/// are written in, the same for all.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureFiles {
    /// SVG, PNG or PDF
    pub format: FigureFormat,
    /// the screen size or a printed width
    pub layout: Layout,
}

impl Default for FigureFiles {
    /// SVG at the screen size, as the jobs always wrote them.
    fn default() -> Self {
        Self {
            format: FigureFormat::Svg,
            layout: Layout::screen(),
        }
    }
}

impl FigureFiles {
    /// The extension of the figures' files: svg, png or pdf.
    pub fn extension(&self) -> &'static str {
        self.format.extension()
    }

    /// Writes the figure `svg` as `dir/stem.<extension>`.
    pub fn write(&self, dir: &Path, stem: &str, svg: &str) -> Result<()> {
        let path = dir.join(format!("{stem}.{}", self.extension()));
        write_atomic(&path, &figure_bytes(self.format, svg)?)
    }

    /// `text` (a summary that names the figures `*.svg`) naming them with
    /// this extension: every `.svg` of the job's texts is a figure's name.
    pub fn rename_in(&self, text: &str) -> String {
        text.replace(".svg", &format!(".{}", self.extension()))
    }
}

/// Writes every file of `report` into `dir` (which must exist), the figures
/// as `figures` says; `seconds` is the job's wall time, quoted in the summary.
pub fn write_job(
    report: &JobReport,
    dir: &Path,
    seconds: f64,
    figures: &FigureFiles,
) -> Result<()> {
    let layout = &figures.layout;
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
        figures.write(dir, "curves", &curves_figure(&report.curves, layout)?)?;
    }
    if !report.scenes.is_empty() {
        let all: Vec<SweepSeries> = report.scenes.iter().map(|r| r.series.clone()).collect();
        let log = report.log_axes();
        // every scene in one panel: six rows of two would be 6 x 2 panels
        let sweeps = sweep_figure(&all, log, SweepLayout::Overlay, layout)?;
        figures.write(dir, "cor_vs_velocity", &sweeps)?;
        figures.write(dir, "comparison", &comparison_figure(&all, log, layout)?)?;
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
        figures.write(dir, "plastic", &plastic_figure(c, layout)?)?;
    }
    if let Some(c) = &report.viscoelastic {
        let cases = c.cases.iter().map(|k| (&k.scene, k.sweep.as_slice()));
        write_atomic(&dir.join("viscoelastic.csv"), &sweeps_csv(&c.name, cases)?)?;
        figures.write(dir, "viscoelastic", &viscoelastic_figure(c, layout)?)?;
    }
    if let Some(c) = &report.meniscus {
        // two files: the rows with the meniscus carry its columns, those without do not
        let with = c
            .surfaces
            .iter()
            .map(|k| (&k.with.scene, k.with.sweep.as_slice()));
        let without = c
            .surfaces
            .iter()
            .map(|k| (&k.without.scene, k.without.sweep.as_slice()));
        write_atomic(&dir.join("meniscus_with.csv"), &sweeps_csv("", with)?)?;
        write_atomic(&dir.join("meniscus_without.csv"), &sweeps_csv("", without)?)?;
        figures.write(dir, "meniscus", &meniscus_figure(c, layout)?)?;
    }
    if !report.touchdown.is_empty() {
        write_touchdown(&report.touchdown, dir, figures)?;
    }
    if let Some(b) = &report.bearing {
        write_bearing(b, dir, figures)?;
    }
    if let Some(m) = &report.map {
        write_atomic(&dir.join("map.csv"), &map_file_bytes(&m.spec, &m.points)?)?;
        figures.write(dir, "map", &map_figure(&m.values(), layout)?)?;
    }
    let text = figures.rename_in(&summary(report, seconds));
    write_atomic(&dir.join("summary.md"), text.as_bytes())
}

/// The touchdown study's files: `touchdown.csv` (one row per surface),
/// `touchdown_curves.csv` and the figure `touchdown`.
fn write_touchdown(
    cases: &[crate::studies::touchdown::job::Case],
    dir: &Path,
    figures: &FigureFiles,
) -> Result<()> {
    use crate::output::figures::{TouchdownPanel, touchdown_figure};
    use crate::output::rows::{TouchdownRow, touchdown_curve_rows};
    use crate::studies::touchdown::Holds;
    let rows: Vec<_> = cases
        .iter()
        .flat_map(|c| with_scene("", &c.scene, [TouchdownRow::new(&c.scene, &c.folds)]))
        .collect();
    write_atomic(&dir.join("touchdown.csv"), &csv_bytes(&rows)?)?;
    let curves: Vec<_> = cases
        .iter()
        .flat_map(|c| with_scene("", &c.scene, touchdown_curve_rows(&c.scene, &c.curves)))
        .collect();
    write_atomic(&dir.join("touchdown_curves.csv"), &csv_bytes(&curves)?)?;
    let panels: Vec<TouchdownPanel> = cases
        .iter()
        .map(|c| TouchdownPanel {
            name: &c.scene.surface().name,
            sigma: c.scene.surface().sigma,
            folds: &c.folds,
            curves: &c.curves,
            landing: Holds::at(
                c.scene.surface(),
                c.scene.spec().area,
                c.folds.landing.spacing,
            ),
        })
        .collect();
    figures.write(
        dir,
        "touchdown",
        &touchdown_figure(&panels, &figures.layout)?,
    )?;
    write_touchdown_ramp(cases, dir, figures)
}

/// The job's ramp: `touchdown_ramp.csv` (its row) and the figure
/// `touchdown_ramp` (spacing against d_f over the quasi-static loop).
fn write_touchdown_ramp(
    cases: &[crate::studies::touchdown::job::Case],
    dir: &Path,
    figures: &FigureFiles,
) -> Result<()> {
    use crate::output::figures::{RampPanel, TouchdownPanel, ramp_figure};
    use crate::output::rows::RampRow;
    use crate::studies::touchdown::Holds;
    use crate::studies::touchdown::job::RAMP_RATE;
    let Some((c, run)) = cases.iter().find_map(|c| c.ramp.as_ref().map(|r| (c, r))) else {
        return Ok(());
    };
    let row = RampRow::new(&c.scene, &c.folds, run, RAMP_RATE);
    write_atomic(
        &dir.join("touchdown_ramp.csv"),
        &csv_bytes(&with_scene("", &c.scene, [row]))?,
    )?;
    let (s, area) = (c.scene.surface(), c.scene.spec().area);
    let panel = RampPanel {
        loop_: TouchdownPanel {
            name: &s.name,
            sigma: s.sigma,
            folds: &c.folds,
            curves: &c.curves,
            landing: Holds::at(s, area, c.folds.landing.spacing),
        },
        run,
        rate: RAMP_RATE,
        deepest: Holds::at(s, area, run.h_min),
    };
    figures.write(
        dir,
        "touchdown_ramp",
        &ramp_figure(&[panel], &figures.layout)?,
    )
}

/// The bearing scene's files: `bearing_scan.csv` (the sweep's rows, with
/// outcome, contacts and e_1), `bearing_transitions.csv` (`threshold`'s
/// rows with the bearing) and the figure `bearing`.
fn write_bearing(
    b: &crate::studies::bearing_job::BearingJob,
    dir: &Path,
    figures: &FigureFiles,
) -> Result<()> {
    use crate::output::impact_figure::bearing_job_figure;
    use crate::output::rows::transition_rows;
    let scan = std::iter::once((&b.scene, b.scan.as_slice()));
    write_atomic(&dir.join("bearing_scan.csv"), &sweeps_csv("", scan)?)?;
    let name = &b.scene.surface().name;
    let rows = with_scene("", &b.scene, transition_rows(name, &b.transitions));
    write_atomic(&dir.join("bearing_transitions.csv"), &csv_bytes(&rows)?)?;
    figures.write(dir, "bearing", &bearing_job_figure(b, &figures.layout)?)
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
