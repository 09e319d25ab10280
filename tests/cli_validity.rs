//! Where the model holds and the usual slips, as the CLI says them
//! (docs/MODEL.md sections 8 and "Light contact and a statistic"): the
//! warnings on stderr, one line per limit for a study, and the columns.

mod common;
use common::BIN;

use std::process::Command;

/// Runs the binary with `args`: (exit code, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN)
        .args(args)
        .output()
        .expect("gwimpact runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A 1 um^2 pad holds 18 summits of the smooth surface: not a statistic.
#[test]
fn a_tiny_area_is_not_a_statistic() {
    let (code, out, err) = run(&[
        "simulate",
        "--surface",
        "smooth",
        "--velocity",
        "0.05",
        "--area",
        "1e-12",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning: the ensemble average is not a statistic: 18 summits on the area"),
        "{err}"
    );
    assert!(
        out.contains("about 18 of 18 summits in contact (not a statistic)"),
        "{out}"
    );
}

/// The side of the pad typed as its area, and grams typed as kg, are named.
#[test]
fn the_usual_slips_are_named() {
    let (_, _, err) = run(&[
        "simulate",
        "--surface",
        "smooth",
        "--velocity",
        "0.05",
        "--area",
        "100e-6",
    ]);
    assert!(
        err.contains("if 1e-4 m is the pad's side, its area is --area 1e-8"),
        "{err}"
    );
    let (_, _, err) = run(&[
        "simulate",
        "--surface",
        "smooth",
        "--velocity",
        "0.05",
        "--mass",
        "1.6e-3",
    ]);
    assert!(err.contains("1.6e-3 g would be --mass 1.6e-6"), "{err}");
    let (_, _, err) = run(&["simulate", "--surface", "smooth", "--velocity", "0.05"]);
    assert!(!err.contains("--area") && !err.contains("--mass"), "{err}");
}

/// A sweep warns once per limit, with the count, and writes the columns;
/// every row past the area limit has area_fraction > 0.1.
#[test]
fn a_sweep_counts_the_impacts_past_each_limit_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let (code, _, err) = run(&[
        "sweep",
        "--surface",
        "smooth",
        "--v-min",
        "0.003",
        "--v-max",
        "3",
        "--points",
        "20",
        "--log",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let area: Vec<&str> = err
        .lines()
        .filter(|l| l.contains("real contact area"))
        .collect();
    assert_eq!(
        area,
        [
            "warning: smooth: 20 of 20 impacts reach a real contact area above 10 % of the nominal at h_min (GW's light contact of independent summits past its validity; see the area_fraction column)"
        ]
    );
    assert_eq!(
        err.lines().filter(|l| l.contains("CEB yield")).count(),
        1,
        "{err}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (a, n) = (col("area_fraction"), col("summits_in_contact"));
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        let area: f64 = cells[a].parse().unwrap();
        let count: f64 = cells[n].parse().unwrap();
        assert!(
            area > 0.1 && count > 1e5 && count <= 17.955e12 * 1e-8,
            "{line}"
        );
    }
}

/// `threshold` echoes what differs from the default scene and the start gap
/// that sets v_c.
#[test]
fn threshold_echoes_the_scene_and_the_start_gap() {
    let (code, out, err) = run(&[
        "threshold",
        "--surface",
        "smooth",
        "--mass",
        "5e-6",
        "--damping",
        "1",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with("scene: mass 5e-6 kg, damping 1 N s/m (the rest as the defaults)\n"),
        "{out}"
    );
    assert!(out.contains("start gap d0 = 6.5e-9 m"), "{out}");
    assert!(
        err.contains(
            "warning: smooth: the impact at v_c is past the model's limits: A_r/A_n > 10 %"
        ),
        "{err}"
    );
}
