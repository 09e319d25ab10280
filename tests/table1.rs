//! The derived groups of Table 1 against the values the paper prints, to its rounding.

use gwimpact::Error;
use gwimpact::error::Param;
use gwimpact::input::surfaces::{builtin_surfaces, parse_surfaces};

/// (name, [A0, B0, R0, eps0, t0]) as printed in Table 1, with the printed
/// decimals (the table `gwimpact validate` checks too).
use gwimpact::studies::validation::TABLE1_PRINTED as PRINTED;

/// |computed - printed| must be at most half a unit in the printed last place
/// (plus 1e-9 relative slack for binary rounding of the printed decimal itself).
/// One entry is truncated, not rounded, in the paper (smooth B0, see below), so
/// it is checked as a truncation: printed <= computed < printed + one unit.
fn within_rounding(computed: f64, printed: f64, half_ulp: f64) -> bool {
    (computed - printed).abs() <= half_ulp * (1.0 + 1e-9)
}

fn within_truncation(computed: f64, printed: f64, unit: f64) -> bool {
    computed >= printed && computed < printed + unit
}

#[test]
fn derived_groups_match_table_1_to_the_printed_rounding() {
    let surfaces = builtin_surfaces();
    assert_eq!(surfaces.len(), 3);
    for (name, [a0, b0, r0, eps0, t0]) in PRINTED {
        let s = surfaces
            .iter()
            .find(|s| s.name == name)
            .expect("surface present");
        let g = s.groups();
        assert!(within_rounding(g.a0, a0, 0.0005e-3), "{name} A0 = {}", g.a0);
        if name == "smooth" {
            // 0.09 / (148.79e9 * 0.246e-9) = 24.5886e-4: the paper prints 24.588e-4 (truncated).
            assert!(
                within_truncation(g.b0, b0, 0.001e-4),
                "{name} B0 = {}",
                g.b0
            );
            assert!(
                !within_rounding(g.b0, b0, 0.0005e-4),
                "smooth B0 is a truncation in the paper"
            );
        } else {
            assert!(within_rounding(g.b0, b0, 0.0005e-4), "{name} B0 = {}", g.b0);
        }
        assert!(within_rounding(g.r0, r0, 0.5), "{name} R0 = {}", g.r0);
        assert!(
            within_rounding(g.eps0, eps0, 0.0005),
            "{name} eps0 = {}",
            g.eps0
        );
        // t0 is printed with 2 decimals for all three (3.25, 4.41, 6.87).
        assert!(within_rounding(g.t0, t0, 0.005), "{name} t0 = {}", g.t0);
    }
}

/// The raw inputs of Table 1 as MODEL.md section 1 prints them (eta [1/m^2],
/// R [m], sigma [m], gamma [N/m], K [Pa], Y [Pa], eps [m], t [m]), typed here,
/// not read from cases/surfaces.csv.
const RAW: [(&str, [f64; 8]); 3] = [
    (
        "smooth",
        [
            17.955e12, 7.561e-6, 0.246e-9, 0.09, 148.79e9, 2.5e9, 4e-10, 8e-10,
        ],
    ),
    (
        "intermediate",
        [
            17.983e12, 6.712e-6, 0.272e-9, 0.09, 148.79e9, 2.5e9, 4e-10, 12e-10,
        ],
    ),
    (
        "supersmooth",
        [
            18.183e12, 6.311e-6, 0.291e-9, 0.09, 148.79e9, 2.5e9, 4e-10, 20e-10,
        ],
    ),
];

/// The built-in surfaces (cases/surfaces.csv, compiled in) are Table 1, every
/// field of every surface, in the paper's order, with Poisson's ratio at its
/// default 0.3.
#[test]
fn the_builtin_surfaces_are_table_1() {
    let surfaces = builtin_surfaces();
    let names: Vec<&str> = surfaces.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["smooth", "intermediate", "supersmooth"]);
    for (s, (name, raw)) in surfaces.iter().zip(RAW) {
        assert_eq!(
            [s.eta, s.r, s.sigma, s.gamma, s.k, s.y, s.eps, s.t],
            raw,
            "{name}"
        );
        assert_eq!(s.nu, 0.3, "{name}");
    }
}

#[test]
fn surfaces_csv_errors_name_the_file_line_and_column() {
    let head = "name,eta,R,sigma,gamma,K,Y,eps,t\n";
    let cases = [
        ("", "empty file"),
        (head, "no surfaces"),
        (
            "name,eta,R,sigma,gamma,K,Y,t\nx,1,1,1,1,1,1,1\n",
            "missing column 'eps'",
        ),
        (
            "name,eta,R,sigma,gamma,K,Y,eps,t,extra\n",
            "unknown column 'extra'",
        ),
        (
            &format!("{head}a,1e13,7e-6,abc,0.09,1e11,2e9,4e-10,1e-9\n"),
            "f.csv:2: column 'sigma' = \"abc\": not a number",
        ),
        (
            &format!("{head}a,1e13,7e-6,NaN,0.09,1e11,2e9,4e-10,1e-9\n"),
            "column 'sigma' = \"NaN\"",
        ),
        (
            &format!("{head}a,1e13,7e-6,2e-10,0.09,-1e11,2e9,4e-10,1e-9\n"),
            // The row is named by its line; the parameter by its column (Param::Surface,
            // checked below).
            "f.csv:2: invalid K = -1e11: must be > 0",
        ),
        (
            &format!("{head}a,1e13,7e-6,2e-10,0.09,1e11,2e9,4e-10\n"),
            "f.csv:2: 8 cells, the header has 9",
        ),
        (
            &format!(
                "{head}a,1e13,7e-6,2e-10,0.09,1e11,2e9,4e-10,1e-9\na,1e13,7e-6,2e-10,0.09,1e11,2e9,4e-10,1e-9\n"
            ),
            "f.csv:3: column 'name' = \"a\": duplicate surface name",
        ),
        (
            &format!("{head}a,1e13,7e-6,2e-10,0.09,1e11,2e9,,1e-9\n"),
            "column 'eps' = \"\": empty cell",
        ),
        (
            &format!("{head}a,1e13,1e-10,2e-10,0.09,1e11,2e9,4e-11,1e-9\n"),
            "must be smaller than the summit radius",
        ),
    ];
    for (text, expected) in cases {
        let err = parse_surfaces("f.csv", text)
            .expect_err(expected)
            .to_string();
        assert!(
            err.contains(expected),
            "{err:?} does not contain {expected:?}"
        );
        assert!(!err.contains('\n'), "one line: {err:?}");
    }
    // The invalid value is the error's cause: column K of line 2, as given.
    let err = parse_surfaces(
        "f.csv",
        &format!("{head}a,1e13,7e-6,2e-10,0.09,-1e11,2e9,4e-10,1e-9\n"),
    )
    .unwrap_err();
    let Error::Csv {
        file, line, cause, ..
    } = &err
    else {
        panic!("not a CSV error: {err:?}");
    };
    assert_eq!((file.as_str(), *line), ("f.csv", 2), "{err:?}");
    assert!(
        matches!(
            cause.as_deref(),
            Some(Error::InvalidParameter {
                param: Param::Surface("K", _),
                value,
                ..
            }) if value == "-1e11"
        ),
        "{err:?}"
    );
}
