//! Bad input to `gwimpact work-precision`: repeats, scenes and output paths.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

fn wp(extra: &[&str], expect: &[&str]) -> Case {
    let args = with_defaults(
        "work-precision",
        &[("--surface", "smooth"), ("--velocity", "0.1")],
        extra,
    );
    Case {
        args,
        ..bad(&[], expect)
    }
}

#[test]
fn work_precision_rejects_bad_repeats_and_scenes() {
    check_all(vec![
        wp(
            &["--repeats", "0"],
            &["repeats = 0", "must be in [1, 1000]"],
        ),
        // used to run for ever (49 configurations x 1e12 timed runs)
        wp(
            &["--repeats", "1000000000000"],
            &["repeats = 1000000000000", "must be in [1, 1000]"],
        ),
        wp(&["--velocity", "0"], &["velocity = 0", "must be > 0"]),
        wp(
            &["--velocity", "1e300"],
            &["velocity = 1e300", "at most 1000 m/s"],
        ),
        bad(
            &[
                "work-precision",
                "--surface",
                "smooth",
                "--calibrate",
                "--viscoelastic",
                "1e-10",
            ],
            &["viscoelastic = 1e-10", "exact solution"],
        ),
        wp(
            &["--surface", "all"],
            &["surface = all", "takes one surface"],
        ),
        wp(&["--surface", "nope"], &["unknown surface 'nope'"]),
        wp(&["--mass", "0"], &["mass = 0"]),
        wp(
            &["--repeats", "1", "--out", "missing/w.csv"],
            &["missing/w.csv", "does not exist"],
        ),
        wp(
            &[
                "--repeats",
                "1",
                "--out",
                "w.csv",
                "--plot",
                "missing/w.svg",
            ],
            &["missing/w.svg", "does not exist"],
        ),
        Case {
            args: vec![
                "work-precision".into(),
                "--surface".into(),
                "smooth".into(),
                "--velocity".into(),
                "0.1".into(),
                "--rtol".into(),
                "1e-3".into(),
            ],
            ..usage(&[], "--rtol")
        },
        Case {
            args: vec![
                "work-precision".into(),
                "--surface".into(),
                "smooth".into(),
                "--velocity".into(),
                "0.1".into(),
                "--repeats".into(),
                "-1".into(),
            ],
            ..usage(&[], "--repeats")
        },
    ]);
}

/// The CSV a command prints: its header and rows of cells.
fn csv_of(args: &[&str]) -> (Vec<String>, Vec<Vec<String>>) {
    let out = std::process::Command::new(BIN).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Every row of the diagram is the impact of its solver setting against the
/// exact solution, as the library computes them one by one: the error columns
/// to the bit, the counters exactly, the outcome check, and a positive time.
#[test]
fn work_precision_rows_are_the_impacts_they_name() {
    use gwimpact::{Method, Scene, SceneSpec, SolverSettings, builtin_surfaces, exact, impact};
    let (header, rows) = csv_of(&[
        "work-precision",
        "--surface",
        "smooth",
        "--velocity",
        "0.05",
        "--repeats",
        "1",
    ]);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert_eq!(
        rows.len(),
        2 * 21 + 7,
        "21 tolerances each for dopri5 and dop853, 7 RK4 steps"
    );
    let scene = Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap();
    let x = exact(&scene, 0.05).unwrap();
    for row in &rows {
        let number = |name: &str| row[col(name)].parse::<f64>().unwrap();
        let method: Method = row[col("solver")].parse().unwrap();
        let tol = number("tolerance");
        let solver = match method {
            Method::Rk4 => SolverSettings {
                method,
                step: tol,
                ..SolverSettings::default()
            },
            _ => SolverSettings {
                method,
                rtol: tol,
                atol: tol,
                ..SolverSettings::default()
            },
        };
        let r = impact(&scene.with_solver(solver).unwrap(), 0.05, None).unwrap();
        let what = format!("{method} {tol:e}");
        assert_eq!(number("error_e"), (r.e - x.e).abs(), "{what}");
        assert_eq!(number("error_h_min"), (r.h_min - x.h_min).abs(), "{what}");
        assert_eq!(row[col("n_eval")], r.stats.n_eval.to_string(), "{what}");
        assert_eq!(row[col("n_steps")], r.stats.n_steps.to_string(), "{what}");
        let matches = r.outcome == x.outcome && r.reversals == x.reversals;
        assert_eq!(row[col("outcome_matches")], matches.to_string(), "{what}");
        let t = number("wall_time_s");
        assert!(t > 0.0 && t < 1.0, "{what}: {t}");
    }
}

/// `--calibrate`: at each target accuracy, the worst and median |e - e_exact|
/// over the calibration speeds around the exact v_c, recomputed here impact by
/// impact; every promised accuracy (>= BEST_ACCURACY) holds, with no outcome mismatch.
#[test]
fn the_calibration_rows_are_recomputed_and_hold_their_promise() {
    use gwimpact::dynamics::solver::BEST_ACCURACY;
    use gwimpact::studies::work_precision::calibration_speeds;
    use gwimpact::{
        Engine, Outcome, Scene, SceneSpec, SolverSettings, builtin_surfaces, exact, impact,
    };
    let (header, rows) = csv_of(&["work-precision", "--surface", "smooth", "--calibrate"]);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert_eq!(rows.len(), 6);
    let scene = Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap();
    let v_c = gwimpact::threshold(&scene, 1e-4, 10.0, 1e-9, Engine::Exact)
        .unwrap()
        .v_crit;
    let speeds = calibration_speeds(v_c);
    for row in &rows {
        let number = |name: &str| row[col(name)].parse::<f64>().unwrap();
        let accuracy = number("accuracy");
        let rtol = accuracy / gwimpact::dynamics::solver::ACCURACY_PER_RTOL;
        assert_eq!(number("rtol"), rtol);
        let s = scene
            .with_solver(SolverSettings {
                rtol,
                atol: rtol / 100.0,
                ..SolverSettings::default()
            })
            .unwrap();
        let mut errors: Vec<f64> = Vec::new();
        for &v in &speeds {
            let (r, x) = (impact(&s, v, None).unwrap(), exact(&s, v).unwrap());
            assert_eq!((r.outcome, r.reversals), (x.outcome, x.reversals));
            if r.outcome == Outcome::Rebound {
                errors.push((r.e - x.e).abs());
            }
        }
        errors.sort_by(f64::total_cmp);
        assert_eq!(row[col("rebounds")], errors.len().to_string());
        assert_eq!(row[col("mismatches")], "0");
        assert_eq!(number("worst_error_e"), *errors.last().unwrap());
        assert_eq!(number("median_error_e"), errors[errors.len() / 2]);
        if accuracy >= BEST_ACCURACY {
            assert!(number("worst_error_e") <= accuracy, "{row:?}");
        }
    }
}

/// A scene with rate-dependent terms has no exact solution: its diagram is
/// measured against Dop853 at rtol 1e-14, and says so (column and stderr);
/// at the tightest tolerances the errors fall to the reference's own level.
#[test]
fn a_viscoelastic_scene_is_measured_against_the_reference_ode() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gwimpact"))
        .args([
            "work-precision",
            "--surface",
            "smooth",
            "--velocity",
            "0.3",
            "--viscoelastic",
            "1e-10",
            "--repeats",
            "1",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("reference ODE solution"), "{stderr}");
    let text = String::from_utf8_lossy(&out.stdout);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.iter().all(|r| r[col("reference")] == "ode rtol 1e-14"));
    // Dop853 at rtol 1e-12 against the reference at 1e-14: within the accuracy rtol 1e-12 promises (1e-9)
    let at = rows
        .iter()
        .find(|r| r[col("solver")] == "dop853" && r[col("tolerance")] == "1e-12")
        .unwrap();
    let err: f64 = at[col("error_e")].parse().unwrap();
    assert!(err < 1e-9, "{err}");
}
