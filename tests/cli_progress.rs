//! The progress bar: drawn on a terminal only by default; `GWIMPACT_PROGRESS=always`
//! draws it into a log (one line per draw, at most two a second) with the
//! stage's name and its count rising to the length; `never` hides it.

mod common;
use common::BIN;
use std::process::Command;

/// stderr of a sweep of `points` speeds (30000: ~1-3 s, drawn several times)
/// with the variable set as given (`None`: unset).
fn sweep_stderr(progress: Option<&str>, points: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let mut c = Command::new(BIN);
    c.args([
        "sweep",
        "--surface",
        "smooth",
        "--v-min",
        "0.01",
        "--v-max",
        "1",
        "--points",
        points,
        "--out",
    ])
    .arg(dir.path().join("s.csv"))
    .env_remove("GWIMPACT_PROGRESS");
    if let Some(p) = progress {
        c.env("GWIMPACT_PROGRESS", p);
    }
    let out = c.output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stderr).unwrap()
}

/// (position, length) of each bar line of `stderr` for stage `what`.
fn bar_lines(stderr: &str, what: &str) -> Vec<(u64, u64)> {
    stderr
        .lines()
        .filter(|l| l.starts_with(&format!("{what} [")))
        .map(|l| {
            let counts = l
                .split_once("] ")
                .unwrap()
                .1
                .split_whitespace()
                .next()
                .unwrap();
            let (pos, len) = counts.split_once('/').unwrap();
            (pos.parse().unwrap(), len.parse().unwrap())
        })
        .collect()
}

#[test]
fn the_forced_bar_counts_the_impacts_of_its_stage() {
    let stderr = sweep_stderr(Some("always"), "30000");
    let lines = bar_lines(&stderr, "sweep");
    assert!(lines.len() >= 2, "{stderr}");
    assert_eq!(lines[0], (0, 30000), "the first draw at once");
    assert!(lines.iter().all(|&(_, len)| len == 30000));
    assert!(lines.windows(2).all(|w| w[1].0 >= w[0].0), "{lines:?}");
    assert!(lines.iter().any(|&(pos, _)| pos > 0), "{lines:?}");
    assert!(
        stderr
            .lines()
            .last()
            .unwrap()
            .starts_with("wrote 30000 rows")
    );
}

#[test]
fn no_bar_unless_on_a_terminal_or_forced() {
    for progress in [None, Some("never"), Some("auto")] {
        let stderr = sweep_stderr(progress, "2000");
        assert!(
            bar_lines(&stderr, "sweep").is_empty(),
            "{progress:?}: {stderr}"
        );
    }
}
