//! Bad input to `gwimpact threshold`: brackets and tolerances.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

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
