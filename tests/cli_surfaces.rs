//! Bad surfaces CSV files (`--surfaces FILE`): files, headers, cells and
//! unphysical values, also through the other commands.
//!
//! See `tests/common/mod.rs` for what every case checks.

mod common;
use common::*;

/// `surfaces --surfaces f.csv` with `text` as f.csv.
fn surf_file(text: impl AsRef<[u8]>, expect: &[&str]) -> Case {
    bad(
        &["surfaces", "--surfaces", "f.csv", "--format", "csv"],
        expect,
    )
    .file("f.csv", text)
}

/// A surfaces file whose one row has `column` = `value`.
fn surf_cell(column: &str, value: &str, expect: &[&str]) -> Case {
    surf_file(
        format!("{SURF_HEADER}\n{}\n", surf_row(column, value)),
        expect,
    )
}

#[test]
fn surfaces_csv_rejects_bad_files_and_headers() {
    check_all(vec![
        bad(
            &["surfaces", "--surfaces", "nofile.csv"],
            &["nofile.csv", "No such file"],
        ),
        bad(&["surfaces", "--surfaces", "adir"], &["adir"]).dir("adir"),
        surf_file("", &["f.csv:1", "empty file", "name,eta,R,sigma"]),
        surf_file("\n\n\n", &["f.csv:1", "empty file"]),
        surf_file("# only a comment\n", &["f.csv:1", "empty file"]),
        surf_file(",,,\n", &["f.csv:1", "names no column"]),
        surf_file(format!("{SURF_HEADER}\n"), &["f.csv:1", "no surfaces"]),
        surf_file(
            format!("NAME,eta,R,sigma,gamma,K,Y,eps,t\n{SURF_ROW}\n"),
            &["f.csv:1", "unknown column 'NAME'", "expected name,eta"],
        ),
        surf_file(
            format!(
                "name,eta,R,sigma,gamma,K,Y\n{}\n",
                SURF_ROW.rsplitn(3, ',').nth(2).unwrap()
            ),
            &["f.csv:1", "missing column 'eps'"],
        ),
        surf_file(
            format!("{SURF_HEADER},extra\n{SURF_ROW},1\n"),
            &["f.csv:1", "unknown column 'extra'"],
        ),
        surf_file(
            format!("name,name,R,sigma,gamma,K,Y,eps,t\n{SURF_ROW}\n"),
            &["f.csv:1", "column 'name' appears twice"],
        ),
        surf_file(
            format!("# comment\n\n{SURF_HEADER},x\n{SURF_ROW},1\n"),
            &["f.csv:3", "unknown column 'x'"],
        ),
        surf_file(
            format!("{}\n{SURF_ROW}\n", SURF_HEADER.replace(',', ";")),
            &["f.csv:1", "unknown column"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{SURF_ROW},1\n"),
            &["f.csv:2", "10 cells, the header has 9"],
        ),
        surf_file(
            format!(
                "{SURF_HEADER}\n{}\n",
                &SURF_ROW[..SURF_ROW.rfind(',').unwrap()]
            ),
            &["f.csv:2", "8 cells, the header has 9"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n\"smooth,17e12\n"),
            &["f.csv:2", "cells, the header has 9"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{SURF_ROW}\n{SURF_ROW}\n"),
            &[
                "f.csv:3",
                "column 'name' = \"smooth\"",
                "duplicate surface name",
            ],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "")),
            &["f.csv:2", "column 'name'", "empty name"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "all")),
            &["f.csv:2", "column 'name' = \"all\"", "reserved"],
        ),
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "my disk")),
            &["f.csv:2", "column 'name' = \"my disk\"", "letters, digits"],
        ),
        // a quoted cell holding a line break: the message stays on one line
        surf_file(
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "\"a\nb\"")),
            &["f.csv:2", "column 'name' = \"a\\nb\""],
        ),
        surf_file(
            format!("\"bad\ncolumn\",{SURF_HEADER}\n"),
            &["f.csv:1", "unknown column 'bad\\ncolumn'"],
        ),
        // line numbers stay right after blank lines, comments and CR LF endings
        surf_file(
            format!(
                "{SURF_HEADER}\n{SURF_ROW}\n\n# note\n\n{}\n",
                surf_row("t", "abc").replacen("smooth", "b", 1)
            ),
            &["f.csv:6", "column 't' = \"abc\""],
        ),
        surf_file(
            format!("{SURF_HEADER}\r\n{SURF_ROW}\r\n\r\nb,1,2\r\n"),
            &["f.csv:4", "3 cells"],
        ),
        // invalid UTF-8 on line 3
        surf_file(
            [
                format!("{SURF_HEADER}\n{SURF_ROW}\n").as_bytes(),
                b"b\xff\xfe,1,2\n",
            ]
            .concat(),
            &["f.csv:3", "UTF-8"],
        ),
    ]);
}

#[test]
fn surfaces_csv_rejects_bad_cells_and_unphysical_values() {
    check_all(vec![
        surf_cell(
            "eta",
            "abc",
            &["f.csv:2", "column 'eta' = \"abc\"", "not a number"],
        ),
        surf_cell("eta", "", &["f.csv:2", "column 'eta'", "empty cell"]),
        surf_cell(
            "sigma",
            "NaN",
            &["f.csv:2", "column 'sigma' = \"NaN\"", "not a finite number"],
        ),
        surf_cell(
            "K",
            "inf",
            &["f.csv:2", "column 'K' = \"inf\"", "not a finite number"],
        ),
        surf_cell("sigma", "0", &["f.csv:2", "sigma = 0", "must be > 0"]),
        surf_cell(
            "sigma",
            "-1e-9",
            &["f.csv:2", "sigma = -1e-9", "must be > 0"],
        ),
        surf_cell("R", "0", &["f.csv:2", "R = 0", "must be > 0"]),
        surf_cell(
            "gamma",
            "-0.09",
            &["f.csv:2", "gamma = -0.09", "must be >= 0"],
        ),
        surf_cell("Y", "0", &["f.csv:2", "Y = 0", "must be > 0"]),
        surf_cell("t", "-1e-9", &["f.csv:2", "t = -1e-9", "must be >= 0"]),
        surf_cell(
            "eta",
            "1e300",
            &["f.csv:2", "eta = 1e300", "must be in [1e6, 1e18] 1/m^2"],
        ),
        surf_cell(
            "R",
            "7.561",
            &["f.csv:2", "R = 7.561", "must be in [1e-8, 0.01] m"],
        ),
        surf_cell(
            "gamma",
            "50",
            &["f.csv:2", "gamma = 50", "must be in [0, 10] N/m"],
        ),
        surf_cell(
            "K",
            "1e-300",
            &["f.csv:2", "K = 1e-300", "must be in [100000, 1e13] Pa"],
        ),
        surf_cell("Y", "1e20", &["f.csv:2", "Y = 1e20", "must be in"]),
        surf_cell(
            "eps",
            "4e-7",
            &["f.csv:2", "eps = 4e-7", "must be in [1e-11, 1e-8] m"],
        ),
        surf_cell("t", "1", &["f.csv:2", "t = 1", "must be in [0, 1e-5] m"]),
        surf_file(
            format!("{SURF_HEADER}\nsmooth,17.955e12,5e-7,8e-7,0.09,148.79e9,2.5e9,4e-10,8e-10\n"),
            &[
                "f.csv:2",
                "sigma = 8e-7",
                "smaller than the summit radius R = 5e-7",
            ],
        ),
        // the same loader behind --surfaces of the other commands
        bad(
            &[
                "simulate",
                "--surfaces",
                "f.csv",
                "--surface",
                "smooth",
                "--velocity",
                "0.1",
            ],
            &["f.csv:2", "sigma = 0"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("sigma", "0")),
        ),
        bad(
            &["curves", "--surfaces", "f.csv", "--surface", "smooth"],
            &["f.csv:1", "missing column"],
        )
        .file("f.csv", "name,eta\nsmooth,1e13\n"),
        bad(
            &[
                "simulate",
                "--surfaces",
                "f.csv",
                "--surface",
                "smooth",
                "--velocity",
                "0.1",
            ],
            &["unknown surface 'smooth'", "known: other"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "other")),
        ),
    ]);
}

/// The table's header gives every dimensional input its unit (nu and the
/// groups after `|` are pure numbers).
#[test]
fn the_table_gives_every_input_its_unit() {
    let dir = tempfile::tempdir().unwrap();
    let run = run_in(
        dir.path(),
        &["surfaces".to_string()],
        std::time::Duration::from_secs(30),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let header = run.stdout.lines().next().unwrap();
    let inputs: Vec<&str> = header
        .split('|')
        .next()
        .unwrap()
        .split_whitespace()
        .collect();
    assert_eq!(
        inputs,
        [
            "name",
            "eta[1/m2]",
            "R[m]",
            "sigma[m]",
            "gamma[J/m2]",
            "K[Pa]",
            "Y[Pa]",
            "eps[m]",
            "t[m]",
            "nu"
        ]
    );
}
