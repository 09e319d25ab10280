//! Bad input to `gwimpact curves`: grids, `--h` lists and output paths.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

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
        curves(
            &["--asperity", "thornton"],
            &["asperity = thornton", "use kogut-etsion"],
        ),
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
