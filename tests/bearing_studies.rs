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
        bearing: Some(BearingSpec {
            frequency: 5e5,
            damping_ratio: 0.05,
            load: None,
            exponent: 1.0,
        }),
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
