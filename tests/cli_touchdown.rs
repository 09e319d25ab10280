//! `gwimpact touchdown`: its bad input (one line, exit 2, before any work),
//! a scene with no fold (one line naming the range searched, exit 1), and its
//! files.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

#[test]
fn touchdown_rejects_bad_input_before_any_work() {
    check_all(vec![
        Case {
            args: vec!["touchdown".into(), "--surface".into(), "smooth".into()],
            ..bad(&[], &["bearing-frequency = none", "is required"])
        },
        td(&["--bearing-frequency", "0"], &["bearing-frequency = 0"]),
        td(
            &["--contact", "sphere"],
            &["contact = sphere", "GW ensemble only"],
        ),
        td(
            &["--asperity", "kogut-etsion"],
            &["asperity = kogut-etsion", "elastic law only"],
        ),
        td(&["--viscoelastic", "1e-9"], &["viscoelastic = ", "static"]),
        td(&["--points", "1"], &["points = 1", "[2, 100000]"]),
        td(&["--surface", "nope"], &["unknown surface 'nope'"]),
        td(&["--plot", "f.txt"], &["f.txt"]),
        // no fold: the study has no answer (exit 1), one line with the range
        Case {
            code: 1,
            ..td(
                &["--surface", "supersmooth", "--bearing-frequency", "1e6"],
                &["no touchdown fold", "for spacings d* in [", "] m"],
            )
        },
    ]);
}

#[test]
fn touchdown_writes_its_table_rows_curves_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n);
    let out = std::process::Command::new(BIN)
        .args(["touchdown", "--surface", "all", "--area", "1.5e-9"])
        .args(["--bearing-frequency", "5e5", "--points", "50"])
        .arg("--out")
        .arg(p("t.csv"))
        .arg("--curves")
        .arg(p("c.csv"))
        .arg("--plot")
        .arg(p("t.svg"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = std::fs::read_to_string(p("t.csv")).unwrap();
    assert_eq!(rows.lines().count(), 4, "{rows}");
    assert!(rows.starts_with("surface,stiffness_per_area,touchdown,takeoff,hysteresis,"));
    let curves = std::fs::read_to_string(p("c.csv")).unwrap();
    // 3 surfaces x 2 branches x (50 + 49) spacings, and the header
    assert_eq!(curves.lines().count(), 1 + 3 * 2 * 99);
    let svg = std::fs::read_to_string(p("t.svg")).unwrap();
    assert!(svg.contains("touchdown") && svg.contains("landing: A_r/A_n"));
    let table = std::process::Command::new(BIN)
        .args(["touchdown", "--surface", "smooth", "--area", "1.5e-9"])
        .args(["--bearing-frequency", "5e5"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&table.stdout);
    // the smooth HDI's values of docs/MODEL.md section 15
    assert!(
        text.contains("1.853844") && text.contains("7.319326"),
        "{text}"
    );
    assert!(text.contains("landing A_r/A_n 7.845 %"), "{text}");
}
