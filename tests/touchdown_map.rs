//! `gwimpact map --quantity touchdown|takeoff|hysteresis`: every cell is the
//! row `gwimpact touchdown --out` writes for that point's scene, digit for
//! digit (a linear and a stiffening bearing); a point with no fold keeps its
//! row with touchdown's message (exit 1, as a threshold with no answer);
//! shards merge byte for byte; the figure is in nm; what makes no sense is
//! refused in one line, with touchdown's words where touchdown refuses it.
//!
//! See `tests/common/mod.rs` for what every refusal case checks.

mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::Path;

/// One CSV file's rows (after its `#` lines) as {column: text}.
fn rows(text: &str) -> Vec<BTreeMap<String, String>> {
    let body: String = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let mut r = csv::Reader::from_reader(body.as_bytes());
    let header = r.headers().unwrap().clone();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            header
                .iter()
                .zip(rec.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

/// The built-in surface `name`'s row of `gwimpact surfaces --format csv`
/// (its own columns) with column `column` set to `value` (as the map's CSV writes it): a
/// surfaces CSV of the one surface a map point computes.
fn surface_with(dir: &Path, name: &str, column: &str, value: &str) -> String {
    let all = ok_in(dir, &["surfaces", "--format", "csv"]);
    let mut lines = all.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines
        .find(|l| l.starts_with(&format!("{name},")))
        .unwrap()
        .split(',')
        .collect();
    // the surface's own columns (name to nu), not the derived groups after them
    let own = header.iter().position(|h| *h == "nu").unwrap() + 1;
    let k = header.iter().position(|h| *h == column).unwrap();
    let mut row: Vec<String> = row[..own].iter().map(|s| s.to_string()).collect();
    row[k] = value.to_string();
    format!("{}\n{}\n", header[..own].join(","), row.join(","))
}

/// Checks that every row of map file `map` equals, in every column both
/// files have, the row `gwimpact touchdown --out` writes for its point:
/// `point_flags(row)` gives the point's flags and surfaces CSV. Returns the
/// number of columns compared per row.
fn cell_for_cell(
    dir: &Path,
    map: &str,
    point: impl Fn(&BTreeMap<String, String>) -> (Vec<String>, String),
) -> usize {
    let text = std::fs::read_to_string(dir.join(map)).unwrap();
    // the axes' columns open the header: written in exponent form by the
    // map, as the scene's columns write them by touchdown (compared as numbers)
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    let axes: Vec<&str> = header.split(',').take(2).collect();
    let mut compared = 0;
    for (k, m) in rows(&text).iter().enumerate() {
        let (flags, surfaces) = point(m);
        let file = format!("s{k}.csv");
        std::fs::write(dir.join(&file), surfaces).unwrap();
        let mut args = strings(&["touchdown", "--surfaces", &file, "--out", "t.csv"]);
        args.extend(flags);
        let r = run_in(dir, &args, std::time::Duration::from_secs(60));
        if !m["error"].is_empty() {
            // no fold: touchdown has no row (exit 1) and says what the map's row says
            assert_eq!(r.code, Some(1), "{}", r.stderr);
            assert!(
                r.stderr.contains(&m["error"]),
                "touchdown said {} where the map's row says {}",
                r.stderr,
                m["error"]
            );
            for c in ["touchdown", "takeoff", "hysteresis", "landing_spacing"] {
                assert_eq!(m[c], "NaN", "{c}");
            }
            continue;
        }
        assert_eq!(r.code, Some(0), "touchdown {args:?}: {}", r.stderr);
        let t = &rows(&std::fs::read_to_string(dir.join("t.csv")).unwrap())[0];
        let common: Vec<&String> = t.keys().filter(|c| m.contains_key(*c)).collect();
        for c in &common {
            if axes.contains(&c.as_str()) {
                let number = |s: &str| s.parse::<f64>().unwrap();
                assert_eq!(number(&m[*c]), number(&t[*c]), "row {k}, axis {c}");
            } else {
                assert_eq!(m[*c], t[*c], "row {k}, column {c}");
            }
        }
        compared = common.len();
    }
    compared
}

/// The flag of the map's axis column `c` with the value `row` holds.
fn flag(row: &BTreeMap<String, String>, c: &str) -> [String; 2] {
    [format!("--{}", c.replace('_', "-")), row[c].clone()]
}

#[test]
fn every_cell_is_the_number_touchdown_prints_for_its_scene() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // a linear bearing: frequency against gamma; 1e6 Hz at the lowest gamma has no fold
    ok_or_1(
        d,
        &[
            "map",
            "--surface",
            "smooth",
            "--x",
            "bearing_frequency=2e5:1e6:3:log",
            "--y",
            "gamma=0.06:0.12:2",
            "--quantity",
            "hysteresis",
            "--bearing-frequency",
            "5e5",
            "--area",
            "1.5e-9",
            "--out",
            "linear.csv",
        ],
        1,
    );
    let n = cell_for_cell(d, "linear.csv", |m| {
        let mut f = strings(&["--surface", "smooth", "--area", "1.5e-9"]);
        f.extend(flag(m, "bearing_frequency"));
        (f, surface_with(d, "smooth", "gamma", &m["gamma"]))
    });
    // the folds' 21 columns but the surface's name, where the model holds
    // at each of the three points among them, and the scene's columns
    assert!(n >= 30, "{n} columns compared");
    let linear = std::fs::read_to_string(d.join("linear.csv")).unwrap();
    assert!(
        rows(&linear).iter().any(|r| !r["error"].is_empty()),
        "the map has its point with no fold"
    );
    // a stiffening bearing: mass against frequency on another surface
    ok_or_1(
        d,
        &[
            "map",
            "--surface",
            "intermediate",
            "--x",
            "mass=1e-6:3e-6:2",
            "--y",
            "bearing_frequency=3e5:6e5:2",
            "--quantity",
            "takeoff",
            "--bearing-frequency",
            "5e5",
            "--bearing-load",
            "0.5",
            "--area",
            "1.5e-9",
            "--out",
            "stiff.csv",
        ],
        0,
    );
    let stiff = std::fs::read_to_string(d.join("stiff.csv")).unwrap();
    // the settings line says the stiffening form (what no axis varies)
    assert!(
        stiff
            .lines()
            .next()
            .unwrap()
            .contains("--bearing-load 0.5 --bearing-exponent 1"),
        "{stiff}"
    );
    cell_for_cell(d, "stiff.csv", |m| {
        let mut f = strings(&[
            "--surface",
            "intermediate",
            "--area",
            "1.5e-9",
            "--bearing-load",
            "0.5",
        ]);
        f.extend(flag(m, "mass"));
        f.extend(flag(m, "bearing_frequency"));
        (f, surface_with(d, "intermediate", "name", "intermediate"))
    });
}

/// Runs `args` in `dir` and requires exit `code`.
fn ok_or_1(dir: &Path, args: &[impl AsRef<str>], code: i32) -> String {
    let args: Vec<String> = args.iter().map(|a| a.as_ref().to_string()).collect();
    let r = run_in(dir, &args, std::time::Duration::from_secs(120));
    assert_eq!(r.code, Some(code), "gwimpact {args:?}: {}", r.stderr);
    r.stderr
}

#[test]
fn shards_merge_byte_for_byte_and_the_figure_is_in_nm() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let base = [
        "map",
        "--surface",
        "smooth",
        "--x",
        "bearing_frequency=2e5:8e5:4:log",
        "--y",
        "sigma=2e-10:3e-10:3",
        "--quantity",
        "touchdown",
        "--bearing-frequency",
        "5e5",
        "--area",
        "1.5e-9",
    ];
    let with = |extra: &[&str]| -> Vec<String> {
        base.iter().chain(extra).map(|a| a.to_string()).collect()
    };
    ok_or_1(d, &with(&["--out", "whole.csv", "--plot", "whole.svg"]), 0);
    for k in 0..3 {
        let shard = format!("{k}/3");
        let out = format!("part{k}.csv");
        ok_or_1(d, &with(&["--shard", &shard, "--out", &out]), 0);
    }
    ok_or_1(
        d,
        &[
            "merge",
            "part2.csv",
            "part0.csv",
            "part1.csv",
            "--out",
            "merged.csv",
            "--plot",
            "merged.svg",
        ],
        0,
    );
    let whole = std::fs::read(d.join("whole.csv")).unwrap();
    assert_eq!(whole, std::fs::read(d.join("merged.csv")).unwrap());
    assert_eq!(rows(&String::from_utf8(whole).unwrap()).len(), 12);
    for svg in ["whole.svg", "merged.svg"] {
        let svg = std::fs::read_to_string(d.join(svg)).unwrap();
        assert!(svg.contains("d_TD [nm]"), "the colour bar's label");
        assert!(svg.contains("touchdown flying height d_TD"), "the title");
    }
}

fn td_map(extra: &[&str], expect: &[&str]) -> Case {
    Case {
        args: with_defaults(
            "map",
            &[
                ("--surface", "smooth"),
                ("--x", "bearing_frequency=2e5:8e5:3"),
                ("--y", "gamma=0.06:0.12:3"),
                ("--quantity", "hysteresis"),
                ("--bearing-frequency", "5e5"),
                ("--area", "1.5e-9"),
                ("--out", "out.csv"),
            ],
            extra,
        ),
        ..bad(&[], expect)
    }
}

#[test]
fn what_makes_no_sense_for_the_folds_is_refused_in_one_line() {
    check_all(vec![
        // touchdown's own refusals, in its words
        Case {
            args: strings(&[
                "map",
                "--surface",
                "smooth",
                "--x",
                "mass=1e-6:2e-6:2",
                "--y",
                "gamma=0.06:0.12:2",
                "--quantity",
                "touchdown",
                "--out",
                "out.csv",
            ]),
            ..bad(&[], &["bearing-frequency = none", "is required"])
        },
        td_map(
            &["--contact", "sphere"],
            &["contact = sphere", "GW ensemble only"],
        ),
        td_map(
            &["--asperity", "kogut-etsion"],
            &["asperity = kogut-etsion", "elastic law only"],
        ),
        td_map(&["--viscoelastic", "1e-9"], &["viscoelastic = ", "static"]),
        td_map(
            &["--y", "viscoelastic=1e-9:2e-9:2"],
            &["invalid y = viscoelastic=", "static"],
        ),
        // what has no place in a static balance
        td_map(
            &["--y", "velocity=0.01:0.1:2"],
            &["invalid y = velocity=", "no axis of the folds"],
        ),
        td_map(&["--velocity", "0.1"], &["velocity = 0.1", "not an input"]),
        td_map(
            &["--y", "start_gap=5e-9:7e-9:2"],
            &["invalid y = start_gap=", "does not enter the folds"],
        ),
        td_map(
            &["--y", "bearing_damping=0:0.5:2"],
            &["invalid y = bearing_damping=", "does not enter the folds"],
        ),
        td_map(
            &["--engine", "exact"],
            &["quantity = hysteresis", "exact engine does not apply"],
        ),
    ]);
}
