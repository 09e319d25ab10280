//! Bad input on every path of the `gwimpact` binary: flags of every subcommand,
//! the surfaces CSV (`--surfaces FILE`) and the scenes CSV (`run FILE`).
//!
//! Every case runs the built binary in a fresh temporary folder and checks:
//! - the exit code: 2 for usage or input errors, 1 for a computation that
//!   failed, never 101 (a panic), and no hang (each run is killed after 30 s);
//! - stderr: for library errors exactly one line `error: ...` (warnings may
//!   come before it) holding every expected substring (field, value, what is
//!   valid; `FILE:LINE` for CSV errors); for clap's own usage errors (several
//!   lines by design) the flag name;
//! - nothing on stdout;
//! - the folder afterwards: no new file (no half-written output, no temporary
//!   sibling left), every pre-existing file (among them `existing.csv`, which
//!   many cases name as `--out`) byte for byte as before.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

/// Content of the pre-existing output file every case finds in its folder.
const EXISTING: &str = "previous,output\n1,2\n";

const SURF_HEADER: &str = "name,eta,R,sigma,gamma,K,Y,eps,t";
const SURF_ROW: &str = "smooth,17.955e12,7.561e-6,0.246e-9,0.09,148.79e9,2.5e9,4e-10,8e-10";
const SCENE_HEADER: &str = "name,surface,v_min,v_max,points";
const SCENE_ROW: &str = "a,smooth,0.01,1,3";

/// Header of `simulate --format csv` (and `sweep`), as documented.
const IMPACT_HEADER: &str = "surface,velocity,outcome,e,e_energy,e_paper,h_min,d_min,reversals,h_final,contact_time,peak_force,n_eval,n_steps";

/// A surface that is inside every accepted range but so soft and so rough at
/// the scale of its summits that the integrator gives up at 1 m/s: a failed
/// computation (exit 1), not an input error.
const FAILING_SURFACE: &str = "soft,1e6,1e-8,1e-11,0,1e5,1e9,1e-11,0";

struct Case {
    args: Vec<String>,
    files: Vec<(String, Vec<u8>)>,
    dirs: Vec<String>,
    code: i32,
    expect: Vec<String>,
    /// a clap usage error: several lines allowed, `expect` must appear somewhere
    usage: bool,
}

/// A library error case: exit 2 and one `error:` line holding every string of `expect`.
fn bad(args: &[&str], expect: &[&str]) -> Case {
    Case {
        args: args.iter().map(|s| s.to_string()).collect(),
        files: Vec::new(),
        dirs: Vec::new(),
        code: 2,
        expect: expect.iter().map(|s| s.to_string()).collect(),
        usage: false,
    }
}

/// A clap usage error: exit 2 and the flag named in stderr.
fn usage(args: &[&str], flag: &str) -> Case {
    Case {
        usage: true,
        ..bad(args, &[flag])
    }
}

impl Case {
    fn file(mut self, name: &str, contents: impl AsRef<[u8]>) -> Case {
        self.files
            .push((name.to_string(), contents.as_ref().to_vec()));
        self
    }
    fn dir(mut self, name: &str) -> Case {
        self.dirs.push(name.to_string());
        self
    }
    fn code(mut self, code: i32) -> Case {
        self.code = code;
        self
    }
}

/// Every file under `dir` (relative path -> bytes), hidden ones included.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let rel = path.strip_prefix(root).unwrap().display().to_string();
            if path.is_dir() {
                out.insert(format!("{rel}/"), Vec::new());
                walk(root, &path, out);
            } else {
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the binary in `dir`, killing it after `limit`.
fn run_in(dir: &Path, args: &[String], limit: Duration) -> Run {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the gwimpact binary runs");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code: status.and_then(|s| s.code()),
        stdout: String::from_utf8_lossy(&t_out.join().unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&t_err.join().unwrap()).into_owned(),
    }
}

/// Checks one failing case; returns a description of what is wrong, if anything.
fn check(case: &Case) -> Option<String> {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(dir.join("existing.csv"), EXISTING).unwrap();
    for d in &case.dirs {
        std::fs::create_dir_all(dir.join(d)).unwrap();
    }
    for (name, bytes) in &case.files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    let before = snapshot(dir);
    let r = run_in(dir, &case.args, Duration::from_secs(30));
    let after = snapshot(dir);
    let what = format!("gwimpact {:?}", case.args);
    let mut problems = Vec::new();
    match r.code {
        None => problems.push("hung (killed after 30 s)".to_string()),
        Some(101) => problems.push("panicked (exit 101)".to_string()),
        Some(c) if c != case.code => {
            problems.push(format!("exit code {c}, expected {}", case.code))
        }
        _ => {}
    }
    if r.stderr.contains("panicked") {
        problems.push("stderr reports a panic".into());
    }
    if !r.stdout.is_empty() {
        problems.push(format!("printed to stdout: {:?}", r.stdout));
    }
    if case.usage {
        for e in &case.expect {
            if !r.stderr.contains(e.as_str()) {
                problems.push(format!("stderr does not name {e:?}"));
            }
        }
    } else {
        let lines: Vec<&str> = r.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        let errors: Vec<&&str> = lines.iter().filter(|l| !l.starts_with("warning")).collect();
        match errors.as_slice() {
            [line] => {
                if !line.starts_with("error: ") {
                    problems.push(format!(
                        "stderr line does not start with 'error: ': {line:?}"
                    ));
                }
                for e in &case.expect {
                    if !line.contains(e.as_str()) {
                        problems.push(format!("error line {line:?} lacks {e:?}"));
                    }
                }
            }
            _ => problems.push(format!("stderr is not one error line: {:?}", r.stderr)),
        }
    }
    if before != after {
        let added: Vec<&String> = after.keys().filter(|k| !before.contains_key(*k)).collect();
        let changed: Vec<&String> = before
            .keys()
            .filter(|k| after.get(*k) != before.get(*k))
            .collect();
        problems.push(format!(
            "files changed: new {added:?}, modified or removed {changed:?}"
        ));
    }
    (!problems.is_empty()).then(|| {
        format!(
            "{what}:\n    {}\n    stderr: {:?}",
            problems.join("\n    "),
            r.stderr
        )
    })
}

/// Runs every case and fails with all problems at once.
fn check_all(cases: Vec<Case>) {
    let n = cases.len();
    let failures: Vec<String> = cases.iter().filter_map(check).collect();
    assert!(
        failures.is_empty(),
        "{} of {n} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// `command` with `extra`, plus each (flag, value) of `defaults` that `extra` does not give.
fn with_defaults(command: &str, defaults: &[(&str, &str)], extra: &[&str]) -> Vec<String> {
    let mut args = vec![command.to_string()];
    for (flag, value) in defaults {
        if !extra.contains(flag) {
            args.extend([flag.to_string(), value.to_string()]);
        }
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

/// `simulate --surface smooth --velocity 0.1`, changed by `extra`.
fn sim(extra: &[&str]) -> Vec<String> {
    with_defaults(
        "simulate",
        &[("--surface", "smooth"), ("--velocity", "0.1")],
        extra,
    )
}

fn sim_bad(extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: sim(extra),
        ..bad(&[], expect)
    }
}

fn sim_usage(extra: &[&str], flag: &str) -> Case {
    Case {
        args: sim(extra),
        ..usage(&[], flag)
    }
}

#[test]
fn simulate_rejects_non_positive_and_non_finite_scene_values() {
    check_all(vec![
        sim_bad(&["--velocity", "0"], &["velocity = 0", "must be > 0"]),
        sim_bad(&["--velocity", "-1"], &["velocity = -1", "must be > 0"]),
        sim_bad(
            &["--velocity", "-1e-3"],
            &["velocity = -0.001", "must be > 0"],
        ),
        sim_bad(&["--velocity", "nan"], &["velocity = NaN", "finite"]),
        sim_bad(&["--velocity", "inf"], &["velocity = inf", "finite"]),
        sim_bad(&["--velocity", "-inf"], &["velocity = -inf", "finite"]),
        sim_bad(&["--mass", "0"], &["mass = 0", "must be in [1e-12, 1] kg"]),
        sim_bad(
            &["--mass", "-1e-6"],
            &["mass = -1e-6", "must be in [1e-12, 1] kg"],
        ),
        sim_bad(&["--mass", "NaN"], &["mass = NaN", "finite"]),
        sim_bad(
            &["--area", "0"],
            &["area = 0", "must be in [1e-14, 0.01] m^2"],
        ),
        sim_bad(
            &["--area", "-1e-8"],
            &["area = -1e-8", "must be in [1e-14, 0.01] m^2"],
        ),
        sim_bad(&["--area", "inf"], &["area = inf", "finite"]),
        sim_bad(
            &["--start-gap", "0"],
            &["start-gap = 0", "must be in [1e-12, 1e-5] m"],
        ),
        sim_bad(
            &["--start-gap", "-6.5e-9"],
            &["start-gap = -6.5e-9", "must be in [1e-12, 1e-5] m"],
        ),
        sim_bad(&["--max-time", "0"], &["max-time = 0", "must be > 0"]),
        sim_bad(&["--max-time", "inf"], &["max-time = inf", "finite"]),
        sim_bad(
            &["--max-reversals", "0"],
            &["max-reversals = 0", "must be in [1, 1e9]"],
        ),
        sim_bad(
            &["--damping", "-1"],
            &["damping = -1", "must be in [0, 1000] N s/m"],
        ),
        sim_bad(&["--damping", "inf"], &["damping = inf", "finite"]),
        sim_bad(
            &["--preload", "-0.05"],
            &["preload = -0.05", "must be in [0, 1000] N"],
        ),
    ]);
}

#[test]
fn simulate_rejects_values_outside_physical_range() {
    check_all(vec![
        sim_bad(
            &["--velocity", "1e300"],
            &["velocity = 1e300", "at most 1000 m/s"],
        ),
        sim_bad(
            &["--velocity", "1001"],
            &["velocity = 1001", "at most 1000 m/s"],
        ),
        // 0.1 nm is less than one sigma of the smooth surface: inside contact
        sim_bad(
            &["--start-gap", "1e-10"],
            &["start-gap =", "inside contact"],
        ),
    ]);
}

#[test]
fn simulate_rejects_bad_solver_settings() {
    check_all(vec![
        sim_bad(
            &["--solver", "euler"],
            &["solver = euler", "dopri5, dop853 or rk4"],
        ),
        sim_bad(&["--solver", ""], &["solver = ", "dopri5, dop853 or rk4"]),
        sim_bad(&["--rtol", "0"], &["rtol = 0", "must be in [1e-14, 1)"]),
        sim_bad(&["--rtol", "2"], &["rtol = 2", "must be in [1e-14, 1)"]),
        sim_bad(&["--atol", "nan"], &["atol = NaN", "must be in [1e-16, 1)"]),
        sim_bad(
            &["--atol", "-1e-12"],
            &["atol = -", "must be in [1e-16, 1)"],
        ),
        sim_bad(
            &["--solver", "rk4", "--step", "0"],
            &["step = 0", "must be in [1e-5, 10] t_s"],
        ),
        sim_bad(
            &["--solver", "rk4", "--step", "-0.1"],
            &["step = -0.1", "must be in [1e-5, 10] t_s"],
        ),
    ]);
}

#[test]
fn simulate_rejects_bad_surface_names_and_combinations() {
    check_all(vec![
        sim_bad(
            &["--surface", "bogus"],
            &[
                "unknown surface 'bogus'",
                "known: smooth, intermediate, supersmooth",
            ],
        ),
        sim_bad(
            &["--surface", "all"],
            &["surface = all", "takes one surface", "smooth"],
        ),
        // what the user typed is echoed with control characters escaped: still one line
        sim_bad(&["--surface", "a\nb"], &["unknown surface 'a\\nb'"]),
        sim_bad(&["--solver", "x\ny"], &["solver = x\\ny"]),
        sim_bad(
            &["--damping", "1e-3", "--exact"],
            &["damping = 0.001", "--exact"],
        ),
        sim_bad(
            &["--trace", "missing/t.csv"],
            &["missing/t.csv", "folder missing does not exist"],
        ),
        sim_bad(&["--trace", "adir"], &["adir", "is a folder"]).dir("adir"),
        // the trace is refused before any work, so no file appears
        sim_bad(
            &["--damping", "1e-3", "--exact", "--trace", "t.csv"],
            &["damping = 0.001"],
        ),
    ]);
}

#[test]
fn simulate_usage_errors_exit_2_and_name_the_flag() {
    check_all(vec![
        sim_usage(&["--velocity", "abc"], "--velocity"),
        usage(&["simulate", "--surface", "smooth"], "--velocity"),
        usage(&["simulate", "--velocity", "0.1"], "--surface"),
        sim_usage(&["--bogus"], "--bogus"),
        sim_usage(&["--format", "xml"], "--format"),
        sim_usage(&["--contact", "cube"], "--contact"),
        sim_usage(&["--max-reversals", "-1"], "--max-reversals"),
        sim_usage(&["--max-reversals", "1.5"], "--max-reversals"),
        sim_usage(&["--mass", "1kg"], "--mass"),
        usage(&["simulat"], "simulat"),
        usage(&[], "Usage"),
    ]);
}

fn sweep_args(v_min: &str, v_max: &str, points: &str, extra: &[&str]) -> Vec<String> {
    let mut a = with_defaults("sweep", &[("--surface", "smooth")], extra);
    a.extend(["--v-min", v_min, "--v-max", v_max, "--points", points].map(String::from));
    a
}

fn sweep_bad(v_min: &str, v_max: &str, points: &str, extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: sweep_args(v_min, v_max, points, extra),
        ..bad(&[], expect)
    }
}

#[test]
fn sweep_rejects_bad_ranges_and_absurd_sizes() {
    check_all(vec![
        sweep_bad("0.01", "1", "0", &[], &["points = 0", "must be >= 1"]),
        sweep_bad(
            "0.01",
            "1",
            "1000000000",
            &[],
            &["points = 1000000000", "at most 1000000"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "18446744073709551615",
            &[],
            &["points = 18446744073709551615", "at most 1000000"],
        ),
        sweep_bad(
            "1",
            "0.01",
            "3",
            &[],
            &["v-max = 0.01", "must be >= v-min = 1"],
        ),
        sweep_bad("0", "1", "3", &[], &["v-min = 0", "must be > 0"]),
        sweep_bad("-0.1", "1", "3", &[], &["v-min = -0.1", "must be > 0"]),
        sweep_bad("nan", "1", "3", &[], &["v-min = NaN", "finite"]),
        sweep_bad("0.1", "inf", "3", &[], &["v-max = inf", "finite"]),
        sweep_bad(
            "0.1",
            "1e300",
            "3",
            &[],
            &["v-max = 1e300", "at most 1000 m/s"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--surface", "nope"],
            &["unknown surface 'nope'"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--mass", "0"],
            &["mass = 0", "must be in [1e-12, 1] kg"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--solver", "foo"],
            &["solver = foo", "dopri5, dop853 or rk4"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--rtol", "1"],
            &["rtol = 1", "must be in [1e-14, 1)"],
        ),
        // a bad input with --out naming an existing file: the file stays as it was
        sweep_bad("0", "1", "3", &["--out", "existing.csv"], &["v-min = 0"]),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--out", "missing/x.csv"],
            &["missing/x.csv", "does not exist"],
        ),
        // the plot path is fine but --out is not: neither file may appear
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--plot", "p.svg", "--out", "missing/x.csv"],
            &["missing/x.csv", "does not exist"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--plot", "missing/p.svg"],
            &["missing/p.svg", "does not exist"],
        ),
        sweep_bad(
            "0.01",
            "1",
            "3",
            &["--out", "adir"],
            &["adir", "is a folder"],
        )
        .dir("adir"),
        Case {
            args: sweep_args("0.01", "1", "1e30", &[]),
            ..usage(&[], "--points")
        },
        Case {
            args: sweep_args("0.01", "1", "-3", &[]),
            ..usage(&[], "--points")
        },
        Case {
            args: sweep_args("0.01", "1", "1.5", &[]),
            ..usage(&[], "--points")
        },
        usage(
            &[
                "sweep",
                "--surface",
                "smooth",
                "--v-min",
                "0.01",
                "--v-max",
                "1",
            ],
            "--points",
        ),
    ]);
}

fn thr(extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: with_defaults("threshold", &[("--surface", "smooth")], extra),
        ..bad(&[], expect)
    }
}

#[test]
fn threshold_rejects_bad_brackets_and_tolerances() {
    check_all(vec![
        thr(&["--v-lo", "0"], &["v-lo = 0", "must be > 0"]),
        thr(&["--v-lo", "-1"], &["v-lo = -1", "must be > 0"]),
        thr(&["--v-hi", "nan"], &["v-hi = NaN", "finite"]),
        thr(
            &["--v-lo", "1", "--v-hi", "0.1"],
            &["v-hi = 0.1", "must be > v-lo = 1"],
        ),
        thr(
            &["--v-lo", "0.1", "--v-hi", "0.1"],
            &["v-hi = 0.1", "must be > v-lo = 0.1"],
        ),
        thr(&["--v-hi", "1e300"], &["v-hi = 1e300", "at most 1000 m/s"]),
        thr(
            &["--rel-tol", "0"],
            &["rel-tol = 0", "must be in [1e-14, 1)"],
        ),
        thr(
            &["--rel-tol", "1"],
            &["rel-tol = 1", "must be in [1e-14, 1)"],
        ),
        thr(
            &["--rel-tol", "-1e-6"],
            &["rel-tol = -1e-6", "must be in [1e-14, 1)"],
        ),
        // used to bisect forever: the bracket cannot get that narrow in floating point
        thr(
            &["--rel-tol", "1e-300"],
            &["rel-tol = 1e-300", "must be in [1e-14, 1)"],
        ),
        thr(&["--surface", "nope"], &["unknown surface 'nope'"]),
        thr(&["--mass", "0"], &["mass = 0"]),
        // fine for smooth (3.25 sigma), inside contact for intermediate: refused before any work
        thr(
            &["--surface", "all", "--start-gap", "0.8e-9"],
            &["start-gap =", "inside contact"],
        ),
        Case {
            args: vec![
                "threshold".into(),
                "--surface".into(),
                "smooth".into(),
                "--format".into(),
                "json".into(),
            ],
            ..usage(&[], "--format")
        },
        Case {
            args: vec![
                "threshold".into(),
                "--surface".into(),
                "smooth".into(),
                "--v-lo".into(),
                "slow".into(),
            ],
            ..usage(&[], "--v-lo")
        },
    ]);
}

fn curves(extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: with_defaults("curves", &[("--surface", "smooth")], extra),
        ..bad(&[], expect)
    }
}

#[test]
fn curves_rejects_bad_grids_and_lists() {
    check_all(vec![
        curves(&["--points", "0"], &["points = 0", "must be >= 2"]),
        curves(&["--points", "1"], &["points = 1", "must be >= 2"]),
        curves(
            &["--points", "1000000000"],
            &["points = 1000000000", "at most 1000000"],
        ),
        curves(
            &["--h-min", "3", "--h-max", "-3"],
            &["h-max = -3", "must be > h-min = 3"],
        ),
        curves(
            &["--h-min", "1", "--h-max", "1"],
            &["h-max = 1", "must be > h-min = 1"],
        ),
        curves(&["--h-min", "nan"], &["h-min = NaN", "finite"]),
        curves(&["--h-max", "inf"], &["h-max = inf", "finite"]),
        curves(
            &["--h-min", "-1e300"],
            &["h-min = -1e300", "must be in [-1000, 1000]"],
        ),
        curves(
            &["--h", "1e300"],
            &["h = 1e300", "must be in [-1000, 1000]"],
        ),
        curves(&["--h", ""], &["h = \"\"", "empty list"]),
        curves(&["--h", "1,,2"], &["h = \"1,,2\"", "entry 2"]),
        curves(
            &["--h", "1,abc"],
            &["entry 2 (\"abc\")", "not a finite number"],
        ),
        curves(
            &["--h", "nan"],
            &["entry 1 (\"nan\")", "not a finite number"],
        ),
        curves(&["--h", "-1,inf"], &["entry 2 (\"inf\")"]),
        curves(&["--surface", "nope"], &["unknown surface 'nope'"]),
        curves(
            &["--out", "missing/c.csv"],
            &["missing/c.csv", "does not exist"],
        ),
        curves(&["--out", "existing.csv", "--points", "0"], &["points = 0"]),
        curves(
            &["--plot", "missing/c.svg"],
            &["missing/c.svg", "does not exist"],
        ),
        Case {
            args: vec![
                "curves".into(),
                "--surface".into(),
                "smooth".into(),
                "--format".into(),
                "xml".into(),
            ],
            ..usage(&[], "--format")
        },
        Case {
            args: vec![
                "curves".into(),
                "--surface".into(),
                "smooth".into(),
                "--points".into(),
                "-1".into(),
            ],
            ..usage(&[], "--points")
        },
        usage(&["curves"], "--surface"),
    ]);
}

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
        wp(
            &["--damping", "1e-3"],
            &["damping = 0.001", "exact solution"],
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

/// The good surfaces row with `column` set to `value`.
fn surf_row(column: &str, value: &str) -> String {
    let cols: Vec<&str> = SURF_HEADER.split(',').collect();
    let i = cols.iter().position(|c| *c == column).unwrap();
    let mut cells: Vec<&str> = SURF_ROW.split(',').collect();
    cells[i] = value;
    cells.join(",")
}

/// `surfaces --surfaces f.csv` with `text` as f.csv.
fn surf_file(text: impl AsRef<[u8]>, expect: &[&str]) -> Case {
    bad(
        &["surfaces", "--surfaces", "f.csv", "--format", "csv"],
        expect,
    )
    .file("f.csv", text)
}

/// A surfaces file whose one row has `column` = `value`.
fn surf_cell(column: &str, value: &str, expect: &[&str]) -> Case {
    surf_file(
        format!("{SURF_HEADER}\n{}\n", surf_row(column, value)),
        expect,
    )
}

#[test]
fn surfaces_csv_rejects_bad_files_and_headers() {
    check_all(vec![
        bad(
            &["surfaces", "--surfaces", "nofile.csv"],
            &["nofile.csv", "No such file"],
        ),
        bad(&["surfaces", "--surfaces", "adir"], &["adir"]).dir("adir"),
        surf_file("", &["f.csv:1", "empty file", "name,eta,R,sigma"]),
        surf_file("\n\n\n", &["f.csv:1", "empty file"]),
        surf_file("# only a comment\n", &["f.csv:1", "empty file"]),
        surf_file(",,,\n", &["f.csv:1", "names no column"]),
        surf_file(format!("{SURF_HEADER}\n"), &["f.csv:1", "no surfaces"]),
        surf_file(
            format!("NAME,eta,R,sigma,gamma,K,Y,eps,t\n{SURF_ROW}\n"),
            &["f.csv:1", "unknown column 'NAME'", "expected name,eta"],
        ),
        surf_file(
            format!(
                "name,eta,R,sigma,gamma,K,Y,eps\n{}\n",
                &SURF_ROW[..SURF_ROW.rfind(',').unwrap()]
            ),
            &["f.csv:1", "missing column 't'"],
        ),
        surf_file(
            format!("{SURF_HEADER},extra\n{SURF_ROW},1\n"),
            &["f.csv:1", "unknown column 'extra'"],
        ),
        surf_file(
            format!("name,name,R,sigma,gamma,K,Y,eps,t\n{SURF_ROW}\n"),
            &["f.csv:1", "column 'name' appears twice"],
        ),
        surf_file(
            format!("# comment\n\n{SURF_HEADER},x\n{SURF_ROW},1\n"),
            &["f.csv:3", "unknown column 'x'"],
        ),
        surf_file(
            format!("{}\n{SURF_ROW}\n", SURF_HEADER.replace(',', ";")),
            &["f.csv:1", "unknown column"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{SURF_ROW},1\n"),
            &["f.csv:2", "10 cells, the header has 9"],
        ),
        surf_file(
            format!(
                "{SURF_HEADER}\n{}\n",
                &SURF_ROW[..SURF_ROW.rfind(',').unwrap()]
            ),
            &["f.csv:2", "8 cells, the header has 9"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n\"smooth,17e12\n"),
            &["f.csv:2", "cells, the header has 9"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{SURF_ROW}\n{SURF_ROW}\n"),
            &[
                "f.csv:3",
                "column 'name' = \"smooth\"",
                "duplicate surface name",
            ],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "")),
            &["f.csv:2", "column 'name'", "empty name"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "all")),
            &["f.csv:2", "column 'name' = \"all\"", "reserved"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "my disk")),
            &["f.csv:2", "column 'name' = \"my disk\"", "letters, digits"],
        ),
        // a quoted cell holding a line break: the message stays on one line
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "\"a\nb\"")),
            &["f.csv:2", "column 'name' = \"a\\nb\""],
        ),
        surf_file(
            format!("\"bad\ncolumn\",{SURF_HEADER}\n"),
            &["f.csv:1", "unknown column 'bad\\ncolumn'"],
        ),
        // line numbers stay right after blank lines, comments and CR LF endings
        surf_file(
            format!(
                "{SURF_HEADER}\n{SURF_ROW}\n\n# note\n\n{}\n",
                surf_row("t", "abc").replacen("smooth", "b", 1)
            ),
            &["f.csv:6", "column 't' = \"abc\""],
        ),
        surf_file(
            format!("{SURF_HEADER}\r\n{SURF_ROW}\r\n\r\nb,1,2\r\n"),
            &["f.csv:4", "3 cells"],
        ),
        // invalid UTF-8 on line 3
        surf_file(
            [
                format!("{SURF_HEADER}\n{SURF_ROW}\n").as_bytes(),
                b"b\xff\xfe,1,2\n",
            ]
            .concat(),
            &["f.csv:3", "UTF-8"],
        ),
    ]);
}

#[test]
fn surfaces_csv_rejects_bad_cells_and_unphysical_values() {
    check_all(vec![
        surf_cell(
            "eta",
            "abc",
            &["f.csv:2", "column 'eta' = \"abc\"", "not a number"],
        ),
        surf_cell("eta", "", &["f.csv:2", "column 'eta'", "empty cell"]),
        surf_cell(
            "sigma",
            "NaN",
            &["f.csv:2", "column 'sigma' = \"NaN\"", "not a finite number"],
        ),
        surf_cell(
            "K",
            "inf",
            &["f.csv:2", "column 'K' = \"inf\"", "not a finite number"],
        ),
        surf_cell("sigma", "0", &["f.csv:2", "sigma = 0", "must be > 0"]),
        surf_cell(
            "sigma",
            "-1e-9",
            &["f.csv:2", "sigma = -1e-9", "must be > 0"],
        ),
        surf_cell("R", "0", &["f.csv:2", "R = 0", "must be > 0"]),
        surf_cell(
            "gamma",
            "-0.09",
            &["f.csv:2", "gamma = -0.09", "must be >= 0"],
        ),
        surf_cell("Y", "0", &["f.csv:2", "Y = 0", "must be > 0"]),
        surf_cell("t", "-1e-9", &["f.csv:2", "t = -1e-9", "must be >= 0"]),
        surf_cell(
            "eta",
            "1e300",
            &["f.csv:2", "eta = 1e300", "must be in [1e6, 1e18] 1/m^2"],
        ),
        surf_cell(
            "R",
            "7.561",
            &["f.csv:2", "R = 7.561", "must be in [1e-8, 0.01] m"],
        ),
        surf_cell(
            "gamma",
            "50",
            &["f.csv:2", "gamma = 50", "must be in [0, 10] N/m"],
        ),
        surf_cell(
            "K",
            "1e-300",
            &["f.csv:2", "K = 1e-300", "must be in [100000, 1e13] Pa"],
        ),
        surf_cell("Y", "1e20", &["f.csv:2", "Y = 1e20", "must be in"]),
        surf_cell(
            "eps",
            "4e-7",
            &["f.csv:2", "eps = 4e-7", "must be in [1e-11, 1e-8] m"],
        ),
        surf_cell("t", "1", &["f.csv:2", "t = 1", "must be in [0, 1e-5] m"]),
        surf_file(
            format!("{SURF_HEADER}\nsmooth,17.955e12,5e-7,8e-7,0.09,148.79e9,2.5e9,4e-10,8e-10\n"),
            &[
                "f.csv:2",
                "sigma = 8e-7",
                "smaller than the summit radius R = 5e-7",
            ],
        ),
        // the same loader behind --surfaces of the other commands
        bad(
            &[
                "simulate",
                "--surfaces",
                "f.csv",
                "--surface",
                "smooth",
                "--velocity",
                "0.1",
            ],
            &["f.csv:2", "sigma = 0"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("sigma", "0")),
        ),
        bad(
            &["curves", "--surfaces", "f.csv", "--surface", "smooth"],
            &["f.csv:1", "missing column"],
        )
        .file("f.csv", "name,eta\nsmooth,1e13\n"),
        bad(
            &[
                "simulate",
                "--surfaces",
                "f.csv",
                "--surface",
                "smooth",
                "--velocity",
                "0.1",
            ],
            &["unknown surface 'smooth'", "known: other"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "other")),
        ),
    ]);
}

/// `run s.csv --out-dir od` with `text` as s.csv.
fn scenes(text: impl AsRef<[u8]>, expect: &[&str]) -> Case {
    bad(&["run", "s.csv", "--out-dir", "od"], expect).file("s.csv", text)
}

/// A scenes file with one row, plus `column` = `value`.
fn scene_cell(column: &str, value: &str, expect: &[&str]) -> Case {
    scenes(
        format!("{SCENE_HEADER},{column}\n{SCENE_ROW},{value}\n"),
        expect,
    )
}

/// A scenes file whose one row is `row` (the five required columns).
fn scene_row(row: &str, expect: &[&str]) -> Case {
    scenes(format!("{SCENE_HEADER}\n{row}\n"), expect)
}

#[test]
fn run_scenes_csv_rejects_bad_files_and_headers() {
    check_all(vec![
        bad(
            &["run", "nofile.csv", "--out-dir", "od"],
            &["nofile.csv", "No such file"],
        ),
        scenes("", &["s.csv:1", "empty file"]),
        scenes(format!("{SCENE_HEADER}\n"), &["s.csv:1", "no scenes"]),
        scenes(
            "name,surface,v_min,v_max\na,smooth,0.01,1\n",
            &["s.csv:1", "missing column 'points'"],
        ),
        scenes(
            format!("{SCENE_HEADER},bogus\n{SCENE_ROW},1\n"),
            &[
                "s.csv:1",
                "unknown column 'bogus'",
                "expected name,surface,v_min,v_max,points",
            ],
        ),
        scenes(
            format!("{SCENE_HEADER}\na,smooth,0.01,1\n"),
            &["s.csv:2", "4 cells, the header has 5"],
        ),
        scenes(
            format!("{SCENE_HEADER}\n{SCENE_ROW},7\n"),
            &["s.csv:2", "6 cells, the header has 5"],
        ),
        scenes(
            [
                format!("{SCENE_HEADER}\n").as_bytes(),
                b"\xff,smooth,0.01,1,3\n",
            ]
            .concat(),
            &["s.csv:2", "UTF-8"],
        ),
        scenes(
            format!("{SCENE_HEADER}\n{SCENE_ROW}\n{SCENE_ROW}\n"),
            &["s.csv:3", "column 'name' = \"a\"", "duplicate scene name"],
        ),
        scene_row(
            ",smooth,0.01,1,3",
            &["s.csv:2", "column 'name'", "empty name"],
        ),
        scene_row(
            "a/b,smooth,0.01,1,3",
            &["s.csv:2", "column 'name' = \"a/b\"", "letters, digits"],
        ),
        scene_row(
            "../x,smooth,0.01,1,3",
            &["s.csv:2", "column 'name' = \"../x\""],
        ),
        scene_row(
            "a,,0.01,1,3",
            &["s.csv:2", "column 'surface'", "empty surface"],
        ),
        scene_row(
            "a,all,0.01,1,3",
            &["s.csv:2", "column 'surface' = \"all\"", "one surface"],
        ),
        scene_row(
            "a,nope,0.01,1,3",
            &["s.csv:2", "scene 'a'", "unknown surface 'nope'"],
        ),
        // flags of run
        bad(
            &["run", "s.csv", "--out-dir", "od", "--rel-tol", "0"],
            &["rel-tol = 0", "must be in [1e-14, 1)"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n")),
        bad(
            &["run", "s.csv", "--out-dir", "existing.csv"],
            &["existing.csv", "is a file, not a folder"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n")),
        bad(
            &["run", "s.csv", "--out-dir", "od", "--surfaces", "f.csv"],
            &["f.csv:1", "no surfaces"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n"))
        .file("f.csv", format!("{SURF_HEADER}\n")),
        // the built-in scenes against surfaces without theirs: the built-in file's line
        bad(
            &["run", "--out-dir", "od", "--surfaces", "f.csv"],
            &["cases/scenes.csv (built-in):5", "unknown surface 'smooth'"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "other")),
        ),
        Case {
            args: vec![
                "run".into(),
                "s.csv".into(),
                "--out-dir".into(),
                "od".into(),
                "--rel-tol".into(),
                "tight".into(),
            ],
            ..usage(&[], "--rel-tol")
        },
    ]);
}

#[test]
fn run_scenes_csv_rejects_bad_cells() {
    check_all(vec![
        scene_row(
            "a,smooth,0.01,1,0",
            &[
                "s.csv:2",
                "column 'points' = \"0\"",
                "whole number in [1, 1000000]",
            ],
        ),
        scene_row(
            "a,smooth,0.01,1,1.5",
            &["s.csv:2", "column 'points' = \"1.5\"", "whole number"],
        ),
        scene_row(
            "a,smooth,0.01,1,-3",
            &["s.csv:2", "column 'points' = \"-3\""],
        ),
        scene_row(
            "a,smooth,0.01,1,1e9",
            &[
                "s.csv:2",
                "column 'points' = \"1e9\"",
                "whole number in [1, 1000000]",
            ],
        ),
        scene_row(
            "a,smooth,0.01,1,abc",
            &["s.csv:2", "column 'points' = \"abc\"", "not a number"],
        ),
        scene_row(
            "a,smooth,0.01,1,",
            &["s.csv:2", "column 'points'", "empty cell"],
        ),
        scene_row(
            "a,smooth,1,0.01,3",
            &[
                "s.csv:2",
                "column 'v_max' = \"0.01\"",
                "must be > v_min = 1",
            ],
        ),
        scene_row(
            "a,smooth,0.1,0.1,1",
            &["s.csv:2", "column 'v_max' = \"0.1\"", "must be > v_min"],
        ),
        scene_row(
            "a,smooth,0,1,3",
            &["s.csv:2", "column 'v_min' = \"0\"", "must be > 0"],
        ),
        scene_row(
            "a,smooth,-0.01,1,3",
            &["s.csv:2", "column 'v_min' = \"-0.01\"", "must be > 0"],
        ),
        scene_row(
            "a,smooth,nan,1,3",
            &["s.csv:2", "column 'v_min' = \"nan\"", "not a finite number"],
        ),
        scene_row(
            "a,smooth,0.01,inf,3",
            &["s.csv:2", "column 'v_max' = \"inf\"", "not a finite number"],
        ),
        scene_row(
            "a,smooth,0.01,1e300,3",
            &["s.csv:2", "column 'v_max' = \"1e300\"", "at most 1000 m/s"],
        ),
        scene_cell(
            "mass",
            "0",
            &[
                "s.csv:2",
                "scene 'a'",
                "mass = 0",
                "must be in [1e-12, 1] kg",
            ],
        ),
        scene_cell(
            "mass",
            "-1",
            &["s.csv:2", "mass = -1", "must be in [1e-12, 1] kg"],
        ),
        scene_cell(
            "area",
            "abc",
            &["s.csv:2", "column 'area' = \"abc\"", "not a number"],
        ),
        scene_cell(
            "start_gap",
            "1e-10",
            &["s.csv:2", "start-gap =", "inside contact"],
        ),
        scene_cell(
            "contact",
            "cube",
            &["s.csv:2", "column 'contact' = \"cube\"", "gw or sphere"],
        ),
        scene_cell(
            "adhesion",
            "maybe",
            &["s.csv:2", "column 'adhesion' = \"maybe\"", "true or false"],
        ),
        scene_cell(
            "log",
            "2",
            &["s.csv:2", "column 'log' = \"2\"", "true or false"],
        ),
        scene_cell(
            "solver",
            "euler",
            &[
                "s.csv:2",
                "column 'solver' = \"euler\"",
                "dopri5, dop853 or rk4",
            ],
        ),
        scene_cell(
            "rtol",
            "0",
            &["s.csv:2", "rtol = 0", "must be in [1e-14, 1)"],
        ),
        scene_cell(
            "atol",
            "2",
            &["s.csv:2", "atol = 2", "must be in [1e-16, 1)"],
        ),
        scene_cell(
            "max_reversals",
            "0",
            &[
                "s.csv:2",
                "column 'max_reversals' = \"0\"",
                "whole number in [1, 1e9]",
            ],
        ),
        scene_cell(
            "max_reversals",
            "1.5",
            &["s.csv:2", "column 'max_reversals' = \"1.5\""],
        ),
        scene_cell("max_time", "0", &["s.csv:2", "max-time = 0", "must be > 0"]),
        scene_cell(
            "damping",
            "-1",
            &["s.csv:2", "damping = -1", "must be in [0, 1000] N s/m"],
        ),
        scene_cell(
            "preload",
            "-1",
            &["s.csv:2", "preload = -1", "must be in [0, 1000] N"],
        ),
        scene_cell("preload", "NaN", &["s.csv:2", "column 'preload' = \"NaN\""]),
        // a bad second scene stops the job before the first one runs: nothing is written
        scenes(
            format!("{SCENE_HEADER},mass\n{SCENE_ROW},\nb,smooth,0.01,1,3,0\n"),
            &["s.csv:3", "scene 'b'", "mass = 0"],
        ),
    ]);
}

/// A computation that fails (the integrator gives up) exits 1 with one line,
/// and leaves outputs as they were.
#[test]
fn computation_failure_exits_1_and_leaves_outputs_untouched() {
    let surfaces = format!("{SURF_HEADER}\n{FAILING_SURFACE}\n");
    check_all(vec![
        bad(
            &[
                "simulate",
                "--surfaces",
                "f.csv",
                "--surface",
                "soft",
                "--velocity",
                "1",
                "--trace",
                "t.csv",
            ],
            &["integration failed"],
        )
        .file("f.csv", &surfaces)
        .code(1),
        bad(
            &[
                "sweep",
                "--surfaces",
                "f.csv",
                "--surface",
                "soft",
                "--v-min",
                "0.5",
                "--v-max",
                "1",
                "--points",
                "2",
                "--out",
                "existing.csv",
                "--plot",
                "p.svg",
            ],
            &["integration failed"],
        )
        .file("f.csv", &surfaces)
        .code(1),
    ]);
}

/// `run` with one good and one failing scene: the good one is written, the
/// failure is reported, and the exit code says a computation failed.
#[test]
fn run_with_a_failing_scene_exits_1_and_writes_the_others() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(
        dir.join("f.csv"),
        format!("{SURF_HEADER}\n{SURF_ROW}\n{FAILING_SURFACE}\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("s.csv"),
        format!("{SCENE_HEADER}\ngood,smooth,0.01,1,3\nbad,soft,0.5,1,2\n"),
    )
    .unwrap();
    let args: Vec<String> = [
        "run",
        "s.csv",
        "--out-dir",
        "od",
        "--surfaces",
        "f.csv",
        "--rel-tol",
        "1e-3",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let r = run_in(dir, &args, Duration::from_secs(60));
    assert_eq!(r.code, Some(1), "stderr: {}", r.stderr);
    assert!(r.stdout.is_empty());
    assert!(
        r.stderr.contains("scene 'bad' (line 3) failed"),
        "{}",
        r.stderr
    );
    let last = r.stderr.lines().last().unwrap();
    assert!(
        last.starts_with("error: s.csv: 1 of 2 scenes failed: bad"),
        "{last}"
    );
    assert!(dir.join("od/sweep_good.csv").is_file());
    assert!(!dir.join("od/sweep_bad.csv").exists());
    assert!(
        std::fs::read_to_string(dir.join("od/summary.md"))
            .unwrap()
            .contains("Failed scenes")
    );
}

/// Runs a command expected to succeed in `dir`; returns stdout.
fn ok_in(dir: &Path, args: &[&str]) -> String {
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let r = run_in(dir, &args, Duration::from_secs(60));
    assert_eq!(r.code, Some(0), "gwimpact {args:?} failed: {}", r.stderr);
    r.stdout
}

#[test]
fn valid_inputs_succeed_with_documented_headers() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();

    let out = ok_in(dir, &["surfaces", "--format", "csv"]);
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("name,eta,R,sigma,gamma,K,Y,eps,t,A0,B0,R0,eps0,t0")
    );
    assert_eq!(lines.count(), 3);

    // a surfaces file with a byte order mark, comments, blank lines and CR LF endings
    std::fs::write(
        dir.join("f.csv"),
        format!(
            "\u{feff}# my surfaces\r\n{SURF_HEADER}\r\n\r\n{SURF_ROW}\r\n{}\r\n",
            surf_row("name", "zero-gamma").replace(",0.09,", ",0,")
        ),
    )
    .unwrap();
    let out = ok_in(dir, &["surfaces", "--surfaces", "f.csv", "--format", "csv"]);
    assert_eq!(out.lines().count(), 3, "{out}");
    assert!(out.lines().nth(2).unwrap().starts_with("zero-gamma,"));

    let out = ok_in(
        dir,
        &[
            "curves",
            "--surface",
            "smooth",
            "--points",
            "3",
            "--format",
            "csv",
        ],
    );
    assert_eq!(out.lines().next(), Some("surface,h,wd1,wd2,wd,wl,wr,e"));
    assert_eq!(out.lines().count(), 4);
    let out = ok_in(
        dir,
        &[
            "curves",
            "--surface",
            "all",
            "--h",
            "-1e-3, 0,2.5",
            "--format",
            "csv",
        ],
    );
    assert_eq!(out.lines().count(), 1 + 3 * 3);

    let out = ok_in(
        dir,
        &[
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "0.05",
            "--format",
            "csv",
        ],
    );
    assert!(
        out.lines().next().unwrap().starts_with(IMPACT_HEADER),
        "{out}"
    );
    assert_eq!(out.lines().count(), 2);

    // --out replaces an existing file; nothing on stdout, no temporary left
    std::fs::write(dir.join("existing.csv"), EXISTING).unwrap();
    let out = ok_in(
        dir,
        &[
            "sweep",
            "--surface",
            "smooth",
            "--v-min",
            "0.02",
            "--v-max",
            "0.2",
            "--points",
            "3",
            "--log",
            "--out",
            "existing.csv",
        ],
    );
    assert!(out.is_empty());
    let csv = std::fs::read_to_string(dir.join("existing.csv")).unwrap();
    assert!(csv.starts_with(IMPACT_HEADER), "{csv}");
    assert_eq!(csv.lines().count(), 4);

    let out = ok_in(
        dir,
        &[
            "threshold",
            "--surface",
            "smooth",
            "--rel-tol",
            "1e-3",
            "--format",
            "csv",
        ],
    );
    assert!(out.contains("surface,v_crit,v_lo,v_hi,iterations"), "{out}");
    assert!(out.contains("converged"), "{out}");

    let out = ok_in(
        dir,
        &[
            "work-precision",
            "--surface",
            "smooth",
            "--velocity",
            "0.1",
            "--repeats",
            "1",
            "--out",
            "wp.csv",
        ],
    );
    assert!(out.is_empty());
    assert!(
        std::fs::read_to_string(dir.join("wp.csv"))
            .unwrap()
            .starts_with("solver,tolerance,error_e")
    );

    std::fs::write(
        dir.join("s.csv"),
        format!("# one small scene\n{SCENE_HEADER},log\n{SCENE_ROW},true\n"),
    )
    .unwrap();
    let out = ok_in(
        dir,
        &["run", "s.csv", "--out-dir", "od", "--rel-tol", "1e-3"],
    );
    assert!(out.is_empty());
    for f in ["summary.md", "sweep_a.csv", "thresholds.csv", "curves.csv"] {
        assert!(dir.join("od").join(f).is_file(), "run did not write {f}");
    }

    let names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        !names.iter().any(|n| n.contains(".tmp-")),
        "temporary file left: {names:?}"
    );
}
