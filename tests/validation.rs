//! `gwimpact validate`: the full catalogue passes and is what docs/validation.md
//! shows (regenerate it with `GWIMPACT_DOCS=update cargo test --release --test
//! validation` after a change that moves a check's numbers, and say why); the
//! command writes its three files and fails cleanly on a bad output folder.

use gwimpact::output::validation::{validate_command, validation_figure, validation_markdown};
use gwimpact::studies::validation::{Size, catalogue};

mod common;
use common::*;

#[test]
fn docs_validation_md_is_the_full_catalogue_as_it_runs_now() {
    let checks = catalogue(Size::Full).unwrap();
    for c in &checks {
        assert!(
            c.passed(),
            "{}: {:e} > {:e}",
            c.check,
            c.worst_error,
            c.tolerance
        );
    }
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    // what `gwimpact validate` (the default --out-dir) writes
    let command = validate_command(false, std::path::Path::new("validation"));
    let md = validation_markdown(&checks, &command);
    let svg = validation_figure(&checks, &gwimpact::output::plot::Layout::screen()).unwrap();
    if std::env::var("GWIMPACT_DOCS").is_ok_and(|v| v == "update") {
        std::fs::write(docs.join("validation.md"), &md).unwrap();
        std::fs::write(docs.join("validation.svg"), &svg).unwrap();
    }
    let on_disk = std::fs::read_to_string(docs.join("validation.md")).unwrap();
    assert!(
        on_disk == md,
        "docs/validation.md is not what `gwimpact validate` gives now (GWIMPACT_DOCS=update regenerates it)"
    );
    assert_eq!(
        std::fs::read_to_string(docs.join("validation.svg")).unwrap(),
        svg
    );
}

#[test]
fn validate_quick_writes_its_files_and_prints_every_check() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(BIN)
        .args(["validate", "--quick", "--out-dir"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let checks = catalogue(Size::Quick).unwrap().len();
    assert!(
        stdout.contains(&format!("{checks} of {checks} checks passed")),
        "{stdout}"
    );
    for f in ["validation.csv", "validation.md", "validation.svg"] {
        assert!(dir.path().join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(dir.path().join("validation.csv")).unwrap();
    let command = validate_command(true, dir.path());
    assert!(
        csv.starts_with(&format!(
            "# {command}\nnumber,check,reference,scenes,cases,worst_error,tolerance,ratio,passed,error\n"
        )),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), checks + 2);
    let md = std::fs::read_to_string(dir.path().join("validation.md")).unwrap();
    assert!(md.contains(&format!("Made by `{command}`")), "{md}");
}

#[test]
fn validate_refuses_an_output_folder_that_is_a_file() {
    check_all(vec![
        bad(
            &["validate", "--quick", "--out-dir", "f"],
            &["f: --out-dir is a file, not a folder"],
        )
        .file("f", "x"),
    ]);
}
