//! The terminal tables (`--format table`, the default of `simulate`,
//! `threshold`, `surfaces` and `curves`) show the numbers of the CSV of the
//! same command under the right labels, each to the digits it prints (within
//! half a unit of its last printed digit).

mod common;
use common::BIN;
use std::collections::HashMap;
use std::process::Command;

/// stdout of the binary for `args` (it must succeed).
fn stdout(args: &[&str]) -> String {
    let out = Command::new(BIN).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The CSV of `args` with `--format csv`: one map column -> cell per row.
fn csv_rows(args: &[&str]) -> Vec<HashMap<String, String>> {
    let text = stdout(&[args, &["--format", "csv"]].concat());
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            header
                .iter()
                .cloned()
                .zip(r.iter().map(String::from))
                .collect()
        })
        .collect()
}

/// True when `printed` (a decimal as the table shows it, plain or with an
/// exponent) is `value` rounded to its last printed digit.
fn shows(printed: &str, value: f64) -> bool {
    let (mantissa, exponent) = match printed.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (printed, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    let unit = 10f64.powi(exponent - decimals);
    let got: f64 = printed.parse().unwrap();
    (got - value).abs() <= 0.5 * unit * (1.0 + 1e-9) + 1e-15 * value.abs()
}

/// The first token after `label` at the start of a line of `table`.
fn after<'a>(table: &'a str, label: &str) -> &'a str {
    let line = table
        .lines()
        .find(|l| l.starts_with(label) && l[label.len()..].starts_with(' '))
        .unwrap_or_else(|| panic!("no line '{label}' in\n{table}"));
    line[label.len()..].split_whitespace().next().unwrap()
}

fn check(table: &str, label: &str, value: &str) {
    let v: f64 = value.parse().unwrap();
    let printed = after(table, label);
    assert!(
        shows(printed, v),
        "'{label}' shows {printed}, the CSV has {value}\n{table}"
    );
}

#[test]
fn the_simulate_table_shows_the_rows_numbers() {
    for args in [
        &[
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "0.05",
            "--exact",
        ][..],
        &[
            "simulate",
            "--surface",
            "supersmooth",
            "--velocity",
            "0.1",
            "--mass",
            "3e-6",
            "--damping",
            "1",
        ],
        // stuck: e = 0 where the energy ratios are not
        &[
            "simulate",
            "--surface",
            "intermediate",
            "--velocity",
            "0.02",
            "--exact",
        ],
        &[
            "simulate",
            "--surfaces",
            concat!(env!("CARGO_MANIFEST_DIR"), "/cases/rough.csv"),
            "--surface",
            "rough",
            "--start-gap",
            "4e-8",
            "--velocity",
            "1",
            "--asperity",
            "kogut-etsion",
        ],
    ] {
        let table = stdout(args);
        let row = &csv_rows(args)[0];
        assert_eq!(after(&table, "surface"), row["surface"]);
        assert_eq!(after(&table, "outcome"), row["outcome"]);
        assert_eq!(after(&table, "reversals"), row["reversals"]);
        for (label, column) in [
            ("velocity", "velocity"),
            ("mass", "mass"),
            ("area", "area"),
            ("start gap", "start_gap"),
            ("e", "e"),
            ("e_energy", "e_energy"),
            ("e_paper", "e_paper"),
            ("h_min", "h_min"),
            ("h_final", "h_final"),
            ("contact time", "contact_time"),
            ("peak force", "peak_force"),
        ] {
            check(&table, label, &row[column]);
        }
        let stats = table.lines().find(|l| l.starts_with("stats")).unwrap();
        assert!(
            stats.contains(&format!(
                "{} evaluations, {} steps ({} rejected)",
                row["n_eval"], row["n_steps"], row["n_rejected"]
            )),
            "{stats}"
        );
        if let Some(e_exact) = row.get("e_exact") {
            let exact = table.lines().find(|l| l.starts_with("exact")).unwrap();
            let words: Vec<&str> = exact.split_whitespace().collect();
            assert_eq!(words[1], row["outcome_exact"]);
            let e = words[words.iter().position(|w| *w == "e").unwrap() + 2];
            assert!(shows(e, e_exact.parse().unwrap()), "{exact}");
        }
        if args.contains(&"kogut-etsion") {
            let plastic: f64 = row["plastic_work"].parse().unwrap();
            assert!(shows(after(&table, "plastic work"), plastic), "{table}");
        }
    }
}

#[test]
fn the_threshold_table_shows_the_rows_numbers() {
    let args = ["threshold", "--surface", "all"];
    let table = stdout(&args);
    let rows = csv_rows(&args);
    // a row a surface, then the note on the start gap
    let lines: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(lines.len(), rows.len() + 1, "{table}");
    assert!(lines[rows.len()].starts_with("start gap d0 = "), "{table}");
    let lines = &lines[..rows.len()];
    for (line, row) in lines.iter().zip(&rows) {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w[0], row["surface"]);
        for (i, column) in ["v_crit", "v_lo", "v_hi"].iter().enumerate() {
            assert!(shows(w[1 + i], row[*column].parse().unwrap()), "{line}");
        }
        assert_eq!(w[4], row["iterations"]);
        assert_eq!(w[5..].join(" "), row["termination"]);
    }
}

#[test]
fn the_surfaces_table_shows_the_rows_numbers() {
    let args = ["surfaces"];
    let table = stdout(&args);
    let rows = csv_rows(&args);
    let lines: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(lines.len(), rows.len());
    let columns = [
        "eta", "R", "sigma", "gamma", "K", "Y", "eps", "t", "nu", "|", "A0", "B0", "R0", "eps0",
        "t0",
    ];
    for (line, row) in lines.iter().zip(&rows) {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w[0], row["name"]);
        for (i, column) in columns.iter().enumerate() {
            if *column != "|" {
                assert!(
                    shows(w[1 + i], row[*column].parse().unwrap()),
                    "{column}: {} against {}",
                    w[1 + i],
                    row[*column]
                );
            }
        }
    }
}

#[test]
fn the_curves_table_shows_the_rows_numbers() {
    let args = ["curves", "--surface", "all", "--h", "2,0,-1.5"];
    let table = stdout(&args);
    let rows = csv_rows(&args);
    let lines: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(lines.len(), rows.len());
    for (line, row) in lines.iter().zip(&rows) {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w[0], row["surface"]);
        for (i, column) in ["h", "wd1", "wd2", "wd", "wl", "wr", "e"]
            .iter()
            .enumerate()
        {
            assert!(
                shows(w[1 + i], row[*column].parse().unwrap()),
                "{column}: {line}"
            );
        }
    }
}
