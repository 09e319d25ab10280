//! `gwimpact run`: the main job. For every scene of a scenes CSV (default: the
//! built-in `cases/scenes.csv`): a velocity sweep, the sticking threshold (ODE,
//! and exact where it applies), the dynamic/quasi-static comparison; plus the
//! paper's curves for the surfaces used. Writes CSVs, SVG figures and
//! `summary.md` into the output folder. Every row is checked before any work:
//! a bad one is an input error naming its line (exit 2) and nothing is written.
//! A scene whose computation fails is reported and the others are still
//! written (exit 1).

use super::progress;
use super::threshold::ode_threshold;
use clap::Args;
use gwimpact::error::{Error, Result};
use gwimpact::exact;
use gwimpact::impact::simulate;
use gwimpact::output::{csv_bytes, write_atomic};
use gwimpact::quasi_static::{Works, grid, works};
use gwimpact::report::ImpactRow;
use gwimpact::scene::Scene;
use gwimpact::scenes::{BUILTIN_SCENES, SceneRow, parse_scenes};
use gwimpact::simulate::Outcome;
use gwimpact::studies::{SweepSeries, claims, comparison_figure, curves_figure, sweep_figure};
use gwimpact::surface::{Surface, load_surfaces, select};
use gwimpact::sweep::{sweep, velocities};
use gwimpact::threshold::{Termination, Threshold, find};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct RunArgs {
    /// scenes CSV (default: the built-in cases/scenes.csv)
    scenes: Option<PathBuf>,
    /// output folder (created if missing)
    #[arg(long, default_value = "out")]
    out_dir: PathBuf,
    /// surfaces CSV the scenes refer to (default: the built-in Table 1)
    #[arg(long, value_name = "FILE")]
    surfaces: Option<PathBuf>,
    /// relative tolerance of the thresholds
    #[arg(long, allow_hyphen_values = true, default_value_t = 1e-6)]
    rel_tol: f64,
}

/// Speeds at which the summary quotes single impacts [m/s].
const QUOTED_SPEEDS: [f64; 5] = [0.03, 0.05, 0.1, 0.3, 1.0];

/// Everything one scene produced.
struct SceneResult {
    row: SceneRow,
    series: SweepSeries,
    ode: Threshold,
    exact: Option<Threshold>,
    quoted: Vec<ImpactRow>,
}

pub fn run(a: RunArgs) -> Result<()> {
    let (label, text) = match &a.scenes {
        None => (
            "cases/scenes.csv (built-in)".to_string(),
            BUILTIN_SCENES.to_string(),
        ),
        Some(p) => (p.display().to_string(), gwimpact::table_csv::read_text(p)?),
    };
    gwimpact::threshold::check_rel_tol(a.rel_tol)?;
    let rows = parse_scenes(&label, &text)?;
    let surfaces = load_surfaces(a.surfaces.as_deref())?;
    validate(&label, &rows, &surfaces)?;
    if a.out_dir.exists() && !a.out_dir.is_dir() {
        return Err(Error::Io {
            path: a.out_dir.display().to_string(),
            message: "--out-dir is a file, not a folder".into(),
        });
    }
    std::fs::create_dir_all(&a.out_dir).map_err(|e| Error::Io {
        path: a.out_dir.display().to_string(),
        message: e.to_string(),
    })?;
    progress::install_ctrlc();
    let started = std::time::Instant::now();

    let mut done = Vec::new();
    let mut failed: Vec<(String, String)> = Vec::new();
    for row in rows {
        if progress::CANCEL.load(std::sync::atomic::Ordering::Relaxed) {
            return Err(Error::Interrupted);
        }
        match run_scene(&row, &surfaces, &a.out_dir, a.rel_tol) {
            Ok(r) => done.push(r),
            Err(Error::Interrupted) => return Err(Error::Interrupted),
            Err(e) => {
                eprintln!("scene '{}' (line {}) failed: {e}", row.name, row.line);
                failed.push((row.name.clone(), e.to_string()));
            }
        }
    }

    // The paper's curves for every surface the scenes use (Figs. 3-6).
    let mut used: Vec<&Surface> = Vec::new();
    for r in &done {
        if let Ok(s) = select(&surfaces, &r.row.surface)
            && !used.iter().any(|u| u.name == s[0].name)
        {
            used.push(s[0]);
        }
    }
    let hs = grid(-3.0, 3.0, 121)?;
    let curves: Vec<(String, Vec<Works>)> = used
        .iter()
        .map(|s| {
            (
                s.name.clone(),
                hs.iter().map(|&h| works(&s.groups(), h)).collect(),
            )
        })
        .collect();
    if !curves.is_empty() {
        let mut csv = String::from("surface,h,wd1,wd2,wd,wl,wr,e\n");
        for (n, ws) in &curves {
            for w in ws {
                let _ = writeln!(
                    csv,
                    "{n},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
                    w.h, w.wd1, w.wd2, w.wd, w.wl, w.wr, w.e
                );
            }
        }
        write_atomic(&a.out_dir.join("curves.csv"), csv.as_bytes())?;
        write_atomic(
            &a.out_dir.join("curves.svg"),
            curves_figure(&curves)?.as_bytes(),
        )?;
    }
    if !done.is_empty() {
        let all: Vec<SweepSeries> = done.iter().map(|r| r.series.clone()).collect();
        let log = done.iter().all(|r| r.row.log);
        write_atomic(
            &a.out_dir.join("cor_vs_velocity.svg"),
            sweep_figure(&all, log)?.as_bytes(),
        )?;
        let thresholds: Vec<f64> = done
            .iter()
            .filter(|r| r.ode.termination == Termination::Converged)
            .map(|r| r.ode.v_crit)
            .collect();
        write_atomic(
            &a.out_dir.join("comparison.svg"),
            comparison_figure(&all, log, &thresholds)?.as_bytes(),
        )?;
        let mut csv =
            String::from("scene,surface,v_crit,v_lo,v_hi,iterations,termination,v_crit_exact\n");
        for r in &done {
            let _ = writeln!(
                csv,
                "{},{},{:e},{:e},{:e},{},\"{}\",{}",
                r.row.name,
                r.row.surface,
                r.ode.v_crit,
                r.ode.v_lo,
                r.ode.v_hi,
                r.ode.iterations,
                r.ode.termination,
                r.exact
                    .as_ref()
                    .map_or(String::new(), |t| format!("{:e}", t.v_crit))
            );
        }
        write_atomic(&a.out_dir.join("thresholds.csv"), csv.as_bytes())?;
    }
    let summary = summary(
        &label,
        &done,
        &failed,
        &curves,
        started.elapsed().as_secs_f64(),
    );
    write_atomic(&a.out_dir.join("summary.md"), summary.as_bytes())?;
    eprintln!(
        "wrote {} ({} scenes, {} failed) in {:.2} s",
        a.out_dir.display(),
        done.len(),
        failed.len(),
        started.elapsed().as_secs_f64()
    );
    if failed.is_empty() {
        Ok(())
    } else {
        // Every input was checked up front: what failed here is a computation (exit 1).
        Err(Error::Failed {
            what: label,
            message: format!(
                "{} of {} scenes failed: {}",
                failed.len(),
                failed.len() + done.len(),
                failed
                    .iter()
                    .map(|f| f.0.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })
    }
}

/// Checks every scene against the surfaces before any work or output, so a bad
/// row is a one-line input error with its file and line and nothing is written.
fn validate(label: &str, rows: &[SceneRow], surfaces: &[Surface]) -> Result<()> {
    for row in rows {
        let at = |e: Error| Error::Csv {
            file: label.to_string(),
            line: row.line,
            message: format!("scene '{}': {e}", row.name),
        };
        let surface = select(surfaces, &row.surface).map_err(at)?[0];
        Scene::new(surface, &row.spec).map_err(at)?;
        velocities(row.v_min, row.v_max, row.points, row.log).map_err(at)?;
    }
    Ok(())
}

fn run_scene(
    row: &SceneRow,
    surfaces: &[Surface],
    dir: &Path,
    rel_tol: f64,
) -> Result<SceneResult> {
    let surface = select(surfaces, &row.surface)?[0];
    let vs = velocities(row.v_min, row.v_max, row.points, row.log)?;
    let base = Scene::new(surface, &row.spec)?;
    let law = base.force_law();
    let bar = progress::bar(vs.len() as u64, &row.name);
    let results = sweep(
        surface,
        &row.spec,
        &law,
        &vs,
        &|| bar.inc(1),
        &progress::CANCEL,
    )?;
    bar.finish_and_clear();
    let rows: Vec<ImpactRow> = results.iter().map(|(s, r)| ImpactRow::new(s, r)).collect();
    write_atomic(
        &dir.join(format!("sweep_{}.csv", row.name)),
        &csv_bytes(&rows)?,
    )?;
    let ode = ode_threshold(surface, &row.spec, row.v_min, row.v_max, rel_tol)?;
    let exact = if base.is_conservative_between_reversals() {
        let energy = law.energy();
        Some(find(row.v_min, row.v_max, rel_tol, |v| {
            let s = Scene::new(surface, &row.spec.with_velocity(v))?;
            Ok(exact::solve(&energy, &s.dimless(), s.max_reversals).outcome == Outcome::Rebound)
        })?)
    } else {
        None
    };
    let quoted = QUOTED_SPEEDS
        .iter()
        .map(|&v| {
            let s = Scene::new(surface, &row.spec.with_velocity(v))?;
            Ok(ImpactRow::new(&s, &simulate(&s, &law, None)?))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(SceneResult {
        series: SweepSeries::new(&row.name, &results),
        row: row.clone(),
        ode,
        exact,
        quoted,
    })
}

fn ranges(r: &[(f64, f64)]) -> String {
    if r.is_empty() {
        return "none".into();
    }
    r.iter()
        .map(|(a, b)| format!("{a:.4}-{b:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn summary(
    label: &str,
    done: &[SceneResult],
    failed: &[(String, String)],
    curves: &[(String, Vec<Works>)],
    seconds: f64,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# gwimpact main job\n\nScenes: `{label}`, {} run, {} failed, {seconds:.2} s wall.\n",
        done.len(),
        failed.len()
    );
    let _ = writeln!(
        s,
        "## Sticking thresholds\n\nThe impact speed below which the slider does not come back (stuck or captured).\n"
    );
    let _ = writeln!(
        s,
        "| scene | surface | v_c (ODE) [m/s] | v_c (exact energy solution) [m/s] | status |\n|---|---|---|---|---|"
    );
    for r in done {
        let _ = writeln!(
            s,
            "| {} | {} | {:.6e} | {} | {} |",
            r.row.name,
            r.row.surface,
            r.ode.v_crit,
            r.exact
                .as_ref()
                .map_or("n/a (damping)".into(), |t| format!("{:.6e}", t.v_crit)),
            r.ode.termination
        );
    }
    let _ = writeln!(
        s,
        "\n## COR at selected speeds\n\n| scene | v_in [m/s] | outcome | e | e_energy | sqrt(e_paper) | h_min | reversals |\n|---|---|---|---|---|---|---|---|"
    );
    for r in done {
        for q in &r.quoted {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.6} | {:.6} | {} | {:.4} | {} |",
                r.row.name,
                q.velocity,
                q.outcome,
                q.e,
                q.e_energy,
                q.e_paper
                    .map_or("n/a".into(), |p| format!("{:.6}", p.max(0.0).sqrt())),
                q.h_min,
                q.reversals
            );
        }
    }
    let _ = writeln!(s, "\n## Dynamic against quasi-static COR\n");
    let _ = writeln!(
        s,
        "- `e` is the velocity ratio of the ODE, `e_energy` = sqrt(W_r/W_d) the energy ratio of the same force law at the simulated h_min, `sqrt(e_paper)` the paper's energy ratio (its bookkeeping adds the adhesion energy to the stored work)."
    );
    let _ = writeln!(
        s,
        "- Below v_c the slider does not come back: e = 0 by definition, and W_r < 0 so e_energy = 0 too; the paper's curve still gives a positive e_paper there (no quasi-static curve shows sticking or capture)."
    );
    let _ = writeln!(
        s,
        "- With damping, e < e_energy: the energy ratio at h_min does not see the damper's loss.\n"
    );
    let _ = writeln!(
        s,
        "| scene | speeds where e and e_energy differ by > 1e-6 | speeds where e and sqrt(e_paper) differ by > 0.05 |\n|---|---|---|"
    );
    for r in done {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            r.row.name,
            ranges(&r.series.energy_disagreement(1e-6)),
            ranges(&r.series.paper_disagreement(0.05))
        );
    }
    if !curves.is_empty() {
        let _ = writeln!(
            s,
            "\n## The paper's claims, checked on the reproduced curves (h in [-3, 3])\n\n| claim | holds | what the curves show |\n|---|---|---|"
        );
        for c in claims(curves) {
            let _ = writeln!(
                s,
                "| {} | {} | {} |",
                c.claim,
                if c.holds { "yes" } else { "no" },
                c.detail
            );
        }
    }
    if !failed.is_empty() {
        let _ = writeln!(s, "\n## Failed scenes\n");
        for (n, e) in failed {
            let _ = writeln!(s, "- {n}: {e}");
        }
    }
    let _ = writeln!(
        s,
        "\nFiles: `curves.csv`, `curves.svg` (Figs. 3-6), `sweep_<scene>.csv`, `cor_vs_velocity.svg`, `comparison.svg`, `thresholds.csv`."
    );
    s
}
