//! Bad scenes CSV files (`run FILE`), bad flags of `run`, and a `run` job
//! with one failing scene.
//!
//! See `tests/common/mod.rs` for what every case checks.

use std::time::Duration;

mod common;
use common::*;

/// `run s.csv --out-dir od` with `text` as s.csv.
fn scenes(text: impl AsRef<[u8]>, expect: &[&str]) -> Case {
    bad(&["run", "s.csv", "--out-dir", "od"], expect).file("s.csv", text)
}

/// A scenes file with one row, plus `column` = `value`.
fn scene_cell(column: &str, value: &str, expect: &[&str]) -> Case {
    scenes(
        format!("{SCENE_HEADER},{column}\n{SCENE_ROW},{value}\n"),
        expect,
    )
}

/// A scenes file whose one row is `row` (the five required columns).
fn scene_row(row: &str, expect: &[&str]) -> Case {
    scenes(format!("{SCENE_HEADER}\n{row}\n"), expect)
}

#[test]
fn run_scenes_csv_rejects_bad_files_and_headers() {
    check_all(vec![
        bad(
            &["run", "nofile.csv", "--out-dir", "od"],
            &["nofile.csv", "No such file"],
        ),
        scenes("", &["s.csv:1", "empty file"]),
        scenes(format!("{SCENE_HEADER}\n"), &["s.csv:1", "no scenes"]),
        scenes(
            "name,surface,v_min,v_max\na,smooth,0.01,1\n",
            &["s.csv:1", "missing column 'points'"],
        ),
        scenes(
            format!("{SCENE_HEADER},bogus\n{SCENE_ROW},1\n"),
            &[
                "s.csv:1",
                "unknown column 'bogus'",
                "expected name,surface,v_min,v_max,points",
            ],
        ),
        scenes(
            format!("{SCENE_HEADER}\na,smooth,0.01,1\n"),
            &["s.csv:2", "4 cells, the header has 5"],
        ),
        scenes(
            format!("{SCENE_HEADER}\n{SCENE_ROW},7\n"),
            &["s.csv:2", "6 cells, the header has 5"],
        ),
        scenes(
            [
                format!("{SCENE_HEADER}\n").as_bytes(),
                b"\xff,smooth,0.01,1,3\n",
            ]
            .concat(),
            &["s.csv:2", "UTF-8"],
        ),
        scenes(
            format!("{SCENE_HEADER}\n{SCENE_ROW}\n{SCENE_ROW}\n"),
            &["s.csv:3", "column 'name' = \"a\"", "duplicate scene name"],
        ),
        scene_row(
            ",smooth,0.01,1,3",
            &["s.csv:2", "column 'name'", "empty name"],
        ),
        scene_row(
            "a/b,smooth,0.01,1,3",
            &["s.csv:2", "column 'name' = \"a/b\"", "letters, digits"],
        ),
        scene_row(
            "../x,smooth,0.01,1,3",
            &["s.csv:2", "column 'name' = \"../x\""],
        ),
        scene_row(
            "a,,0.01,1,3",
            &["s.csv:2", "column 'surface'", "empty surface"],
        ),
        scene_row(
            "a,all,0.01,1,3",
            &["s.csv:2", "column 'surface' = \"all\"", "one surface"],
        ),
        scene_row(
            "a,nope,0.01,1,3",
            &["s.csv:2", "scene 'a'", "unknown surface 'nope'"],
        ),
        // flags of run
        bad(
            &["run", "s.csv", "--out-dir", "od", "--rel-tol", "0"],
            &["rel-tol = 0", "must be in [1e-14, 1)"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n")),
        bad(
            &["run", "s.csv", "--out-dir", "existing.csv"],
            &["existing.csv", "is a file, not a folder"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n")),
        bad(
            &["run", "s.csv", "--out-dir", "od", "--surfaces", "f.csv"],
            &["f.csv:1", "no surfaces"],
        )
        .file("s.csv", format!("{SCENE_HEADER}\n{SCENE_ROW}\n"))
        .file("f.csv", format!("{SURF_HEADER}\n")),
        // the main job's map axes: parsed and checked before any work
        bad(
            &["run", "--out-dir", "od", "--map-x", "foo=1:2:3"],
            &["map-x = foo=1:2:3", "unknown parameter 'foo'"],
        ),
        bad(
            &["run", "--out-dir", "od", "--map-y", "sigma=1e-10:1e-9:0"],
            &["map-y = sigma=1e-10:1e-9:0"],
        ),
        bad(
            &["run", "--out-dir", "od", "--map-y", "sigma=1e-10:1e-9:3"],
            &["map-y", "varies the same parameter as the x axis"],
        ),
        bad(
            &["run", "--out-dir", "od", "--map-x", "velocity=0.01:1:3"],
            &["map-x = velocity", "only for the quantity e"],
        ),
        // the built-in scenes against surfaces without theirs: the built-in file's line
        bad(
            &["run", "--out-dir", "od", "--surfaces", "f.csv"],
            &["cases/scenes.csv (built-in):7", "unknown surface 'smooth'"],
        )
        .file(
            "f.csv",
            format!("{SURF_HEADER}\n{}\n", surf_row("name", "other")),
        ),
        Case {
            args: vec![
                "run".into(),
                "s.csv".into(),
                "--out-dir".into(),
                "od".into(),
                "--rel-tol".into(),
                "tight".into(),
            ],
            ..usage(&[], "--rel-tol")
        },
    ]);
}

#[test]
fn run_scenes_csv_rejects_bad_cells() {
    check_all(vec![
        scene_row(
            "a,smooth,0.01,1,0",
            &["s.csv:2", "column 'points' = \"0\"", "whole number >= 1"],
        ),
        scene_row(
            "a,smooth,0.01,1,1.5",
            &["s.csv:2", "column 'points' = \"1.5\"", "whole number"],
        ),
        scene_row(
            "a,smooth,0.01,1,-3",
            &["s.csv:2", "column 'points' = \"-3\""],
        ),
        // a whole number, but more than a sweep takes
        scene_row(
            "a,smooth,0.01,1,1e9",
            &[
                "s.csv:2",
                "scene 'a'",
                "points = 1000000000",
                "at most 1000000 per sweep",
            ],
        ),
        scene_row(
            "a,smooth,0.01,1,abc",
            &["s.csv:2", "column 'points' = \"abc\"", "not a number"],
        ),
        scene_row(
            "a,smooth,0.01,1,",
            &["s.csv:2", "column 'points'", "empty cell"],
        ),
        scene_row(
            "a,smooth,1,0.01,3",
            &[
                "s.csv:2",
                "column 'v_max' = \"0.01\"",
                "must be > v_min = 1",
            ],
        ),
        scene_row(
            "a,smooth,0.1,0.1,1",
            &["s.csv:2", "column 'v_max' = \"0.1\"", "must be > v_min"],
        ),
        scene_row(
            "a,smooth,0,1,3",
            &["s.csv:2", "column 'v_min' = \"0\"", "must be > 0"],
        ),
        scene_row(
            "a,smooth,-0.01,1,3",
            &["s.csv:2", "column 'v_min' = \"-0.01\"", "must be > 0"],
        ),
        scene_row(
            "a,smooth,nan,1,3",
            &["s.csv:2", "column 'v_min' = \"nan\"", "not a finite number"],
        ),
        scene_row(
            "a,smooth,0.01,inf,3",
            &["s.csv:2", "column 'v_max' = \"inf\"", "not a finite number"],
        ),
        scene_row(
            "a,smooth,0.01,1e300,3",
            &["s.csv:2", "column 'v_max' = \"1e300\"", "at most 1000 m/s"],
        ),
        scene_cell(
            "asperity",
            "plastic",
            &[
                "s.csv:2",
                "asperity",
                "must be one of elastic, kogut-etsion, thornton",
            ],
        ),
        scene_cell(
            "asperity",
            "thornton",
            &[
                "s.csv:2",
                "scene 'a'",
                "asperity = thornton",
                "--contact sphere",
            ],
        ),
        scene_cell(
            "mass",
            "0",
            &[
                "s.csv:2",
                "scene 'a'",
                "mass = 0",
                "must be in [1e-12, 1] kg",
            ],
        ),
        scene_cell(
            "mass",
            "-1",
            &["s.csv:2", "mass = -1", "must be in [1e-12, 1] kg"],
        ),
        scene_cell(
            "area",
            "abc",
            &["s.csv:2", "column 'area' = \"abc\"", "not a number"],
        ),
        scene_cell(
            "start_gap",
            "1e-10",
            &["s.csv:2", "start-gap =", "inside contact"],
        ),
        scene_cell(
            "contact",
            "cube",
            &["s.csv:2", "column 'contact' = \"cube\"", "gw or sphere"],
        ),
        scene_cell(
            "adhesion",
            "maybe",
            &["s.csv:2", "column 'adhesion' = \"maybe\"", "true or false"],
        ),
        scene_cell(
            "log",
            "2",
            &["s.csv:2", "column 'log' = \"2\"", "true or false"],
        ),
        scene_cell(
            "solver",
            "euler",
            &[
                "s.csv:2",
                "column 'solver' = \"euler\"",
                "dopri5, dop853 or rk4",
            ],
        ),
        scene_cell(
            "rtol",
            "0",
            &["s.csv:2", "rtol = 0", "must be in [1e-14, 1)"],
        ),
        scene_cell(
            "atol",
            "2",
            &["s.csv:2", "atol = 2", "must be in [1e-16, 1)"],
        ),
        scene_cell(
            "max_reversals",
            "0",
            &[
                "s.csv:2",
                "column 'max_reversals' = \"0\"",
                "whole number in [1, 1e9]",
            ],
        ),
        scene_cell(
            "max_reversals",
            "1.5",
            &["s.csv:2", "column 'max_reversals' = \"1.5\""],
        ),
        scene_cell("max_time", "0", &["s.csv:2", "max-time = 0", "must be > 0"]),
        scene_cell(
            "damping",
            "-1",
            &["s.csv:2", "damping = -1", "must be in [0, 1000] N s/m"],
        ),
        scene_cell(
            "preload",
            "-1",
            &["s.csv:2", "preload = -1", "must be in [0, 1000] N"],
        ),
        scene_cell("preload", "NaN", &["s.csv:2", "column 'preload' = \"NaN\""]),
        // a bad second scene stops the job before the first one runs: nothing is written
        scenes(
            format!("{SCENE_HEADER},mass\n{SCENE_ROW},\nb,smooth,0.01,1,3,0\n"),
            &["s.csv:3", "scene 'b'", "mass = 0"],
        ),
    ]);
}

/// `run` with one good and one failing scene: the good one is written, the
/// failure is reported, and the exit code says a computation failed.
#[test]
fn run_with_a_failing_scene_exits_1_and_writes_the_others() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(
        dir.join("f.csv"),
        format!("{SURF_HEADER}\n{SURF_ROW}\n{FAILING_SURFACE}\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("s.csv"),
        format!(
            "{SCENE_HEADER},start_gap\ngood,smooth,0.01,1,3,\nbad,soft,0.5,1,2,{FAILING_START_GAP}\n"
        ),
    )
    .unwrap();
    let args: Vec<String> = [
        "run",
        "s.csv",
        "--out-dir",
        "od",
        "--surfaces",
        "f.csv",
        "--rel-tol",
        "1e-3",
        "--no-plastic",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let r = run_in(dir, &args, Duration::from_secs(60));
    assert_eq!(r.code, Some(1), "stderr: {}", r.stderr);
    assert!(r.stdout.is_empty());
    assert!(
        r.stderr.contains("scene 'bad' (line 3) failed"),
        "{}",
        r.stderr
    );
    let last = r.stderr.lines().last().unwrap();
    assert!(
        last.starts_with("error: s.csv: 1 of 2 scenes failed: bad"),
        "{last}"
    );
    assert!(dir.join("od/sweep_good.csv").is_file());
    assert!(!dir.join("od/plastic.csv").exists(), "--no-plastic");
    // the map's command names the surfaces file its surface came from
    let map = std::fs::read_to_string(dir.join("od/map.csv")).unwrap();
    let command = map.lines().next().unwrap();
    assert!(
        command.starts_with("# gwimpact map --surface smooth --surfaces f.csv --x "),
        "{command}"
    );
    assert!(!dir.join("od/sweep_bad.csv").exists());
    assert!(
        std::fs::read_to_string(dir.join("od/summary.md"))
            .unwrap()
            .contains("Failed scenes")
    );
}

/// The main job's map is the map `gwimpact map` makes with the command on the
/// first line of `map.csv`, byte for byte.
#[test]
fn the_main_jobs_map_is_the_map_its_first_line_makes() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(
        dir.join("s.csv"),
        format!("{SCENE_HEADER},damping\nd,smooth,0.01,1,3,0.5\n"),
    )
    .unwrap();
    let args: Vec<String> = [
        "run",
        "s.csv",
        "--out-dir",
        "od",
        "--rel-tol",
        "1e-4",
        "--map-x",
        "gamma=0.02:0.1:3",
        "--map-y",
        "mass=1e-6:4e-6:2:log",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let r = run_in(dir, &args, Duration::from_secs(120));
    assert_eq!(r.code, Some(0), "stderr: {}", r.stderr);
    let job_map = std::fs::read_to_string(dir.join("od/map.csv")).unwrap();
    assert!(dir.join("od/map.svg").is_file());
    let summary = std::fs::read_to_string(dir.join("od/summary.md")).unwrap();
    assert!(summary.contains("3 x 2 map around scene 'd'"), "{summary}");
    // scene d's damping is why it has no exact threshold
    assert!(
        summary.contains("| n/a (damping: rate-dependent) |"),
        "{summary}"
    );
    // the comparison of asperity laws, on a 5 nm variant of the scene's surface
    assert!(summary.contains("## Elastic against elastic-plastic asperities"));
    assert!(summary.contains("smooth-5nm (smooth with sigma = 5e-9 m)"));
    let plastic = std::fs::read_to_string(dir.join("od/plastic.csv")).unwrap();
    assert_eq!(
        plastic.lines().count(),
        1 + 4 * 40,
        "four sweeps of 40 speeds"
    );
    assert!(plastic.lines().nth(1).unwrap().contains(",elastic,"));
    assert!(dir.join("od/plastic.svg").is_file());
    let command = job_map.lines().next().unwrap();
    assert!(command.contains("--damping 0.5"), "{command}");
    let mut again: Vec<String> = command
        .strip_prefix("# gwimpact ")
        .unwrap()
        .split(' ')
        .map(String::from)
        .collect();
    again.extend(["--out".into(), "again.csv".into()]);
    let r = run_in(dir, &again, Duration::from_secs(120));
    assert_eq!(r.code, Some(0), "stderr: {}", r.stderr);
    assert_eq!(
        std::fs::read_to_string(dir.join("again.csv")).unwrap(),
        job_map
    );
    assert_eq!(
        job_map.lines().filter(|l| !l.starts_with('#')).count(),
        1 + 6
    );
}
