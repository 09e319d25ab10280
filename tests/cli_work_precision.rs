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
