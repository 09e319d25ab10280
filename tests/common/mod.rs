//! Harness shared by the `cli_*` tests, which feed bad input to every path of
//! the `gwimpact` binary: flags of every subcommand, the surfaces CSV
//! (`--surfaces FILE`) and the scenes CSV (`run FILE`).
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

// Each `cli_*` test binary compiles this module and uses only part of it.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

pub const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

/// Content of the pre-existing output file every case finds in its folder.
pub const EXISTING: &str = "previous,output\n1,2\n";

pub const SURF_HEADER: &str = "name,eta,R,sigma,gamma,K,Y,eps,t";
pub const SURF_ROW: &str = "smooth,17.955e12,7.561e-6,0.246e-9,0.09,148.79e9,2.5e9,4e-10,8e-10";
pub const SCENE_HEADER: &str = "name,surface,v_min,v_max,points";
pub const SCENE_ROW: &str = "a,smooth,0.01,1,3";

/// Header of `simulate --format csv` (and `sweep`), as documented.
pub const IMPACT_HEADER: &str = "surface,velocity,outcome,e,e_energy,e_paper,h_min,d_min,reversals,h_final,contact_time,peak_force,n_eval,n_steps";

/// A surface that is inside every accepted range but so rough at the scale of
/// its summits (sigma = 1e-11 m) that, from the largest start gap
/// [`FAILING_START_GAP`] (1e6 sigma), the free flight needs more than the
/// 200000 steps a stroke may take at the free-flight step cap (4 sigma per
/// step): the integrator gives up, a failed computation (exit 1), not an
/// input error. (At the default gap it computes: 1.3e9 sigma deep at 1 m/s.)
pub const FAILING_SURFACE: &str = "soft,1e6,1e-8,1e-11,0,1e5,1e9,1e-11,0";

/// The start gap [m] at which [`FAILING_SURFACE`] fails.
pub const FAILING_START_GAP: &str = "1e-5";

pub struct Case {
    pub args: Vec<String>,
    pub files: Vec<(String, Vec<u8>)>,
    pub dirs: Vec<String>,
    pub code: i32,
    pub expect: Vec<String>,
    /// a clap usage error: several lines allowed, `expect` must appear somewhere
    pub usage: bool,
}

/// A library error case: exit 2 and one `error:` line holding every string of `expect`.
pub fn bad(args: &[&str], expect: &[&str]) -> Case {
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
pub fn usage(args: &[&str], flag: &str) -> Case {
    Case {
        usage: true,
        ..bad(args, &[flag])
    }
}

impl Case {
    pub fn file(mut self, name: &str, contents: impl AsRef<[u8]>) -> Case {
        self.files
            .push((name.to_string(), contents.as_ref().to_vec()));
        self
    }
    pub fn dir(mut self, name: &str) -> Case {
        self.dirs.push(name.to_string());
        self
    }
    pub fn code(mut self, code: i32) -> Case {
        self.code = code;
        self
    }
}

/// Every file under `dir` (relative path -> bytes), hidden ones included.
pub fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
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

pub struct Run {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

/// Runs the binary in `dir`, killing it after `limit`.
pub fn run_in(dir: &Path, args: &[String], limit: Duration) -> Run {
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

/// `args` as owned strings, as [`run_in`] takes them.
pub fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// Runs `gwimpact args` in `dir` (at most 300 s), requires exit 0, and
/// returns its stdout.
pub fn ok_in(dir: &Path, args: &[&str]) -> String {
    let r = run_in(dir, &strings(args), Duration::from_secs(300));
    assert_eq!(r.code, Some(0), "gwimpact {args:?} failed: {}", r.stderr);
    r.stdout
}

/// Runs `gwimpact args` in `dir` to its end (output discarded) and returns
/// its peak resident set [kB] with its exit status. The peak is the child's
/// VmHWM (its resident set's high-water mark, from /proc/PID/status), read
/// every 5 ms while it runs: the kernel's own mark, so the last reading
/// before it exits is at most the true peak and close to it.
#[cfg(target_os = "linux")]
pub fn peak_rss_kb(dir: &Path, args: &[&str]) -> (u64, std::process::ExitStatus) {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let status = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        // read before asking whether it ended: a zombie has no VmHWM line
        if let Ok(text) = std::fs::read_to_string(&status)
            && let Some(line) = text.lines().find(|l| l.starts_with("VmHWM:"))
        {
            let kb: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
            peak = peak.max(kb);
        }
        if let Some(exit) = child.try_wait().unwrap() {
            return (peak, exit);
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Checks one failing case; returns a description of what is wrong, if anything.
pub fn check(case: &Case) -> Option<String> {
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
pub fn check_all(cases: Vec<Case>) {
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
pub fn with_defaults(command: &str, defaults: &[(&str, &str)], extra: &[&str]) -> Vec<String> {
    let mut args = vec![command.to_string()];
    for (flag, value) in defaults {
        if !extra.contains(flag) {
            args.extend([flag.to_string(), value.to_string()]);
        }
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

/// The good surfaces row with `column` set to `value`.
pub fn surf_row(column: &str, value: &str) -> String {
    let cols: Vec<&str> = SURF_HEADER.split(',').collect();
    let i = cols.iter().position(|c| *c == column).unwrap();
    let mut cells: Vec<&str> = SURF_ROW.split(',').collect();
    cells[i] = value;
    cells.join(",")
}

/// Runs `body` on its own thread and waits at most `limit` for it: a body that
/// deadlocks fails the test (with `what` in the message) instead of hanging
/// the run. A panic in the body is the test's panic.
pub fn within<T: Send + 'static>(
    limit: Duration,
    what: &str,
    body: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    let worker = std::thread::spawn(move || {
        let _ = tx.send(body());
    });
    match rx.recv_timeout(limit) {
        Ok(value) => value,
        Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => match worker.join() {
            Err(panic) => std::panic::resume_unwind(panic),
            Ok(()) => unreachable!("the body sent no value and did not panic"),
        },
        Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
            panic!("{what}: not done within {limit:?} (a deadlock?)")
        }
    }
}

/// The seed of the property tests' random cases unless `PROPTEST_RNG_SEED`
/// names another: the same cases in every run (CI is reproducible; a failure
/// shrinks into the test's `.proptest-regressions` file and is re-run first).
/// `PROPTEST_RNG_SEED=<n> cargo test --release` explores other cases.
pub const PROPTEST_SEED: u64 = 20_261_220;

/// proptest's configuration with `cases` cases and [`PROPTEST_SEED`].
pub fn proptest_config(cases: u32) -> proptest::test_runner::Config {
    let config = proptest::test_runner::Config::with_cases(cases);
    if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
        return config;
    }
    proptest::test_runner::Config {
        rng_seed: proptest::test_runner::RngSeed::Fixed(PROPTEST_SEED),
        ..config
    }
}

/// A bad-input case of `gwimpact touchdown` on the smooth HDI with a
/// 5e5 Hz bearing on A_n = 1.5e-9 m^2 and the `extra` flags (the touchdown
/// and ramp tests' scene).
pub fn td(extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: with_defaults(
            "touchdown",
            &[
                ("--surface", "smooth"),
                ("--area", "1.5e-9"),
                ("--bearing-frequency", "5e5"),
            ],
            extra,
        ),
        ..bad(&[], expect)
    }
}
