//! Golden outputs: the numbers the program gives at its defaults (and one scene
//! per asperity law), pinned bit for bit.
//!
//! Each case runs the built binary with the arguments of [`CASES`] and compares
//! its output, byte for byte, with `tests/golden/<name>.csv` (CSV numbers are
//! written as the shortest decimal that reads back to the same f64, so equal
//! bytes are equal bits). `tests/golden/README.md` states where each file came
//! from: the command, the commit, and the independent check it passed when it
//! was made (`tests/golden/check.py`). The numbers the README and docs/results.md
//! quote are tied to these files by `tests/docs.rs`.
//!
//! A change meant to move numbers regenerates the files in the same commit and
//! says why and by how much:
//!
//! ```text
//! GWIMPACT_GOLDEN=update cargo test --release --test golden
//! ```

use std::path::{Path, PathBuf};
use std::process::Command;

/// (file name, arguments): every command writes its CSV to stdout.
pub const CASES: &[(&str, &[&str])] = &[
    // the v_c table of the README (threshold at the defaults)
    (
        "threshold",
        &["threshold", "--surface", "all", "--format", "csv"],
    ),
    // the main job's damped and preloaded scenes (its bracket, 0.003 to 3 m/s)
    (
        "threshold_damped",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--damping",
            "1",
            "--v-lo",
            "0.003",
            "--v-hi",
            "3",
            "--format",
            "csv",
        ],
    ),
    (
        "threshold_preload",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--preload",
            "0.05",
            "--v-lo",
            "0.003",
            "--v-hi",
            "3",
            "--format",
            "csv",
        ],
    ),
    // v_c against the start gap (docs/results.md: 3 nm, 6.5 nm, 20 nm, 1 um)
    (
        "threshold_gap_3nm",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--start-gap",
            "3e-9",
            "--max-time",
            "1",
            "--format",
            "csv",
        ],
    ),
    (
        "threshold_gap_6.5nm",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--start-gap",
            "6.5e-9",
            "--max-time",
            "1",
            "--format",
            "csv",
        ],
    ),
    (
        "threshold_gap_20nm",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--start-gap",
            "2e-8",
            "--max-time",
            "1",
            "--format",
            "csv",
        ],
    ),
    (
        "threshold_gap_1um",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--start-gap",
            "1e-6",
            "--max-time",
            "1",
            "--format",
            "csv",
        ],
    ),
    // one impact at the defaults, with the exact solution beside it (the
    // README's and the Python example's e)
    (
        "simulate",
        &[
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "0.05",
            "--exact",
            "--format",
            "csv",
        ],
    ),
    // COR against speed at the defaults, every surface
    (
        "sweep",
        &[
            "sweep",
            "--surface",
            "all",
            "--v-min",
            "0.003",
            "--v-max",
            "3",
            "--points",
            "25",
            "--log",
        ],
    ),
    // e_paper at h = 0 and h = -1 (docs/results.md), and the works around them
    (
        "curves",
        &[
            "curves",
            "--surface",
            "all",
            "--h",
            "0,-1",
            "--format",
            "csv",
        ],
    ),
    // the elastic sphere
    (
        "simulate_sphere",
        &[
            "simulate",
            "--surface",
            "smooth",
            "--contact",
            "sphere",
            "--velocity",
            "0.01",
            "--exact",
            "--format",
            "csv",
        ],
    ),
    // Kogut-Etsion on the 5 nm surface (GW) and on the sphere
    (
        "simulate_kogut_etsion",
        &[
            "simulate",
            "--surfaces",
            "@cases/rough.csv",
            "--surface",
            "rough",
            "--start-gap",
            "4e-8",
            "--velocity",
            "1",
            "--asperity",
            "kogut-etsion",
            "--exact",
            "--format",
            "csv",
        ],
    ),
    (
        "sweep_kogut_etsion",
        &[
            "sweep",
            "--surfaces",
            "@cases/rough.csv",
            "--surface",
            "rough",
            "--start-gap",
            "4e-8",
            "--asperity",
            "kogut-etsion",
            "--v-min",
            "0.01",
            "--v-max",
            "10",
            "--points",
            "9",
            "--log",
        ],
    ),
    (
        "threshold_kogut_etsion",
        &[
            "threshold",
            "--surfaces",
            "@cases/rough.csv",
            "--surface",
            "rough",
            "--start-gap",
            "4e-8",
            "--asperity",
            "kogut-etsion",
            "--format",
            "csv",
        ],
    ),
    (
        "simulate_kogut_etsion_sphere",
        &[
            "simulate",
            "--surface",
            "smooth",
            "--contact",
            "sphere",
            "--asperity",
            "kogut-etsion",
            "--velocity",
            "0.3",
            "--exact",
            "--format",
            "csv",
        ],
    ),
    // Thornton's sphere, without adhesion (his closed form) and with it
    (
        "sweep_thornton",
        &[
            "sweep",
            "--surface",
            "smooth",
            "--contact",
            "sphere",
            "--asperity",
            "thornton",
            "--no-adhesion",
            "--v-min",
            "0.001",
            "--v-max",
            "3",
            "--points",
            "9",
            "--log",
        ],
    ),
    (
        "threshold_thornton",
        &[
            "threshold",
            "--surface",
            "smooth",
            "--contact",
            "sphere",
            "--asperity",
            "thornton",
            "--v-lo",
            "1e-5",
            "--v-hi",
            "1",
            "--format",
            "csv",
        ],
    ),
];

/// The folder of the golden files.
pub fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// The arguments of a case, `@path` made absolute from the crate root.
fn arguments(args: &[&str]) -> Vec<String> {
    args.iter()
        .map(|a| match a.strip_prefix('@') {
            Some(p) => Path::new(env!("CARGO_MANIFEST_DIR"))
                .join(p)
                .to_string_lossy()
                .into_owned(),
            None => a.to_string(),
        })
        .collect()
}

/// What the binary writes to stdout for `args` (it must succeed).
fn output(args: &[&str]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_gwimpact"))
        .args(arguments(args))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gwimpact {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// The first line where two texts differ, for the failure message.
fn first_difference(want: &[u8], got: &[u8]) -> String {
    let (w, g) = (String::from_utf8_lossy(want), String::from_utf8_lossy(got));
    for (i, (a, b)) in w.lines().zip(g.lines()).enumerate() {
        if a != b {
            return format!("line {}:\n  golden: {a}\n  now:    {b}", i + 1);
        }
    }
    format!(
        "{} lines golden, {} now",
        w.lines().count(),
        g.lines().count()
    )
}

#[test]
fn every_output_is_its_golden_file_bit_for_bit() {
    let update = std::env::var("GWIMPACT_GOLDEN").is_ok_and(|v| v == "update");
    let mut moved = Vec::new();
    for (name, args) in CASES {
        let got = output(args);
        let path = golden_dir().join(format!("{name}.csv"));
        if update {
            std::fs::write(&path, &got).unwrap();
            continue;
        }
        let want = std::fs::read(&path).unwrap_or_else(|e| {
            panic!("{}: {e} (GWIMPACT_GOLDEN=update makes it)", path.display())
        });
        if want != got {
            moved.push(format!("{name}: {}", first_difference(&want, &got)));
        }
    }
    assert!(
        moved.is_empty(),
        "outputs moved from tests/golden (a change meant to move numbers regenerates them and says why):\n{}",
        moved.join("\n")
    );
}

#[test]
fn every_golden_file_belongs_to_a_case_and_has_its_provenance() {
    let readme = std::fs::read_to_string(golden_dir().join("README.md")).unwrap();
    for entry in std::fs::read_dir(golden_dir()).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if let Some(stem) = name.strip_suffix(".csv") {
            assert!(
                CASES.iter().any(|(n, _)| *n == stem),
                "{name} is no case of tests/golden.rs"
            );
            assert!(
                readme.contains(&format!("`{name}`")),
                "tests/golden/README.md does not state where {name} came from"
            );
        }
    }
}
