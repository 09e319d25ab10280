//! Bad input to `gwimpact sweep`: velocity ranges, sizes and output paths.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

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
