//! The studies with the air bearing (docs/MODEL.md section 14): `sweep`'s
//! rows are `simulate`'s bearing rows, `threshold` lists every change of
//! outcome along v_in, each at the stated accuracy and with the classes the
//! runs on its sides really have.
//!
//! The scene is section 14's: the smooth HDI on a 1.5e-9 m^2 pad with a
//! 500 kHz linear bearing, where between 0.015 and 0.025 m/s the slider first
//! touches (flies after one contact), then sticks at that contact in a band
//! about 6.5 % wide, then flies again.

use gwimpact::dynamics::{BearingSpec, Engine, impact_by};
use gwimpact::studies::transitions::transitions;
use gwimpact::studies::{Quiet, Regime};
use gwimpact::{Scene, SceneSpec, builtin_surfaces};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

/// The scene's flags on the command line.
const SCENE: [&str; 4] = ["--area", "1.5e-9", "--bearing-frequency", "5e5"];

fn scene() -> Scene {
    let spec = SceneSpec {
        area: 1.5e-9,
        bearing: Some(BearingSpec::linear(5e5, 0.05)),
        ..SceneSpec::default()
    };
    Scene::new(&builtin_surfaces()[0], &spec).unwrap()
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(BIN).args(args).output().unwrap()
}

#[test]
fn a_bearing_sweeps_rows_are_simulates_rows() {
    let out = run(&[
        &["sweep", "--surface", "smooth", "--v-min", "0.01"][..],
        &["--v-max", "0.05", "--points", "3"],
        &SCENE,
    ]
    .concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let sweep = String::from_utf8(out.stdout).unwrap();
    let mut lines = sweep.lines();
    let head = lines.next().unwrap();
    for col in ["contacts", "e_1", "settle_spacing", "balance_residual"] {
        assert!(head.split(',').any(|c| c == col), "{col} in {head}");
    }
    let speeds = ["0.01", "0.03", "0.05"];
    let mut outcomes = Vec::new();
    for (line, v) in lines.zip(speeds) {
        let sim = run(&[
            &[
                "simulate",
                "--surface",
                "smooth",
                "--velocity",
                v,
                "--format",
                "csv",
            ][..],
            &SCENE,
        ]
        .concat());
        let text = String::from_utf8(sim.stdout).unwrap();
        let mut sim_lines = text.lines();
        assert_eq!(sim_lines.next().unwrap(), head);
        // every column, the bearing's included, bit for bit
        assert_eq!(sim_lines.next().unwrap(), line, "{v} m/s");
        outcomes.push(line.split(',').nth(2).unwrap().to_string());
    }
    assert_eq!(outcomes, ["flies", "flies", "flies"]);
}

#[test]
fn threshold_lists_each_change_of_outcome_with_the_classes_on_its_sides() {
    let scene = scene();
    let rel_tol = 1e-6;
    let t = transitions(&scene, 0.015, 0.025, rel_tol, Engine::Ode, &Quiet).unwrap();
    let sides: Vec<_> = t.list.iter().map(|x| (x.below, x.above)).collect();
    assert_eq!(
        sides,
        [
            ((Regime::NoContact, 0), (Regime::Flies, 1)),
            ((Regime::Flies, 1), (Regime::Stuck, 1)),
            ((Regime::Stuck, 1), (Regime::Flies, 1)),
        ]
    );
    for x in &t.list {
        assert!(
            x.v_lo < x.v_hi && (x.v_hi - x.v_lo) / x.v_hi <= rel_tol,
            "{x:?}"
        );
        // the runs at the bracket's ends, made again here, are of the classes reported
        for (v, side) in [(x.v_lo, x.below), (x.v_hi, x.above)] {
            let r = impact_by(&scene, v, Engine::Ode).unwrap();
            let contacts = r.flight.unwrap().contacts;
            assert_eq!((Regime::of(&r).unwrap(), contacts), side, "{v} m/s");
        }
    }
    // the stuck band's width, as the module's note on the scan spacing says
    let band = t.list[2].velocity() / t.list[1].velocity() - 1.0;
    assert!((0.06..0.07).contains(&band), "{band}");
}

#[test]
fn threshold_without_a_change_of_outcome_fails_with_exit_1() {
    let out = run(&[
        &[
            "threshold",
            "--surface",
            "smooth",
            "--v-lo",
            "0.001",
            "--v-hi",
            "0.005",
        ][..],
        &SCENE,
    ]
    .concat());
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("no change of outcome in [0.001, 0.005] m/s for smooth"),
        "{err}"
    );
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("no contact over the whole bracket")
    );
}

#[test]
fn a_bearing_sweeps_figure_keys_its_outcome_bands() {
    let dir = std::env::temp_dir().join(format!("gwimpact-bearing-studies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("sweep.svg");
    let out = run(&[
        &[
            "sweep",
            "--surface",
            "smooth",
            "--v-min",
            "0.015",
            "--v-max",
            "0.025",
        ][..],
        &["--points", "40", "--plot", svg.to_str().unwrap()],
        &SCENE,
    ]
    .concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    for key in [
        "no contact (",
        "flies (",
        "stuck (",
        "e_1 (first contact",
        "contacts",
    ] {
        assert!(text.contains(key), "{key}");
    }
    assert!(!text.contains("bouncing ("), "no run bounces here");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `map` over a bearing axis and speed, in `dir`, with `extra` flags.
fn map_in(dir: &std::path::Path, quantity: &str, extra: &[&str]) -> std::process::Output {
    Command::new(BIN)
        .current_dir(dir)
        .args(["map", "--surface", "smooth", "--quantity", quantity])
        .args([
            "--x",
            "bearing-frequency=3e5:1e6:3:log",
            "--y",
            "velocity=0.015:0.05:2",
        ])
        .args(SCENE)
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn a_bearing_map_holds_each_points_run_and_its_shards_merge_to_it() {
    let dir = std::env::temp_dir().join(format!("gwimpact-bearing-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ok = |o: std::process::Output| {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr))
    };
    ok(map_in(
        &dir,
        "outcome",
        &["--out", "whole.csv", "--plot", "whole.svg"],
    ));
    ok(map_in(
        &dir,
        "outcome",
        &["--shard", "0/2", "--out", "a.csv"],
    ));
    ok(map_in(
        &dir,
        "outcome",
        &["--shard", "1/2", "--out", "b.csv"],
    ));
    ok(Command::new(BIN)
        .current_dir(&dir)
        .args(["merge", "a.csv", "b.csv", "--out", "merged.csv"])
        .output()
        .unwrap());
    let whole = std::fs::read_to_string(dir.join("whole.csv")).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("merged.csv")).unwrap(),
        whole
    );
    // each point is the bearing run simulate makes at its frequency and speed
    let rows: Vec<&str> = whole.lines().filter(|l| !l.starts_with('#')).collect();
    let head: Vec<&str> = rows[0].split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    assert_eq!(rows.len(), 1 + 6);
    let mut outcomes = Vec::new();
    for row in &rows[1..] {
        let cells: Vec<&str> = row.split(',').collect();
        let (f, v) = (cells[col("bearing_frequency")], cells[col("velocity")]);
        let sim = run(&[
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            v,
            "--area",
            "1.5e-9",
            "--bearing-frequency",
            f,
            "--format",
            "csv",
        ]);
        let text = String::from_utf8(sim.stdout).unwrap();
        let mut lines = text.lines();
        let sim_head: Vec<&str> = lines.next().unwrap().split(',').collect();
        let sim_row: Vec<&str> = lines.next().unwrap().split(',').collect();
        let at = |name: &str| sim_row[sim_head.iter().position(|h| *h == name).unwrap()];
        for name in ["outcome", "e", "h_min", "contacts", "e_1"] {
            assert_eq!(cells[col(name)], at(name), "{name} at {f} Hz, {v} m/s");
        }
        outcomes.push(cells[col("outcome")].to_string());
    }
    // the grid crosses from flying to sticking
    assert!(outcomes.iter().any(|o| o == "flies") && outcomes.iter().any(|o| o == "stuck"));
    // the outcome map is categorical: a key per class present, no colour bar
    let svg = std::fs::read_to_string(dir.join("whole.svg")).unwrap();
    assert!(svg.contains("outcome of the bearing run"));
    assert!(svg.contains("flies (") && svg.contains("stuck ("));
    for q in ["contacts", "e_1"] {
        ok(map_in(
            &dir,
            q,
            &["--out", &format!("{q}.csv"), "--plot", &format!("{q}.svg")],
        ));
        let bar = if q == "contacts" {
            "contacts [-]"
        } else {
            "e_1 = v_out / v_in at the zone"
        };
        assert!(
            std::fs::read_to_string(dir.join(format!("{q}.svg")))
                .unwrap()
                .contains(bar)
        );
    }
    assert!(!svg.contains("contacts [-]"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_bearings_map_quantities_need_it_and_v_crit_refuses_it() {
    let refused = |args: &[&str], want: &str| {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(want), "{err}");
    };
    let base = [
        "map",
        "--surface",
        "smooth",
        "--x",
        "sigma=1e-10:2e-10:2",
        "--y",
        "gamma=0.05:0.1:2",
    ];
    refused(
        &[&base[..], &["--quantity", "contacts", "--velocity", "0.03"]].concat(),
        "quantity = contacts: is a bearing run's: give --bearing-frequency",
    );
    refused(
        &[&base[..], &["--bearing-frequency", "5e5"]].concat(),
        "quantity = v_crit: is not defined with the air bearing",
    );
    refused(
        &[
            "map",
            "--surface",
            "smooth",
            "--x",
            "bearing-frequency=1e5:1e6:2",
            "--y",
            "velocity=0.01:0.1:2",
            "--quantity",
            "outcome",
        ],
        "is needed by the axis of --bearing-frequency",
    );
}

#[test]
fn fit_refuses_the_bearing_in_one_line() {
    let dir = std::env::temp_dir().join(format!("gwimpact-bearing-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = dir.join("e.csv");
    std::fs::write(&data, "velocity,e\n0.05,0.8\n0.1,0.9\n").unwrap();
    let out = Command::new(BIN)
        .args(["fit", "--surface", "smooth", "--fit", "gamma", "--data"])
        .arg(&data)
        .args(SCENE)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("switches on the air bearing, which a fit does not take"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
