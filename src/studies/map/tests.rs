//! Tests of the map library.
use super::*;
use crate::dynamics::{Engine, SceneOptions, SceneSpec};
use crate::error::{Param, Result};
use crate::input::builtin_surfaces;

fn axis(text: &str) -> Result<MapAxis> {
    MapAxis::parse(Param::XAxis, text)
}

fn spec(x: &str, y: &str) -> MapSpec {
    MapSpec {
        surface: builtin_surfaces()[0].clone(),
        scene: SceneSpec::default(),
        x: axis(x).unwrap(),
        y: MapAxis::parse(Param::YAxis, y).unwrap(),
        quantity: Quantity::VCrit,
        velocity: None,
        v_lo: 1e-3,
        v_hi: 1.0,
        rel_tol: 1e-6,
        engine: Engine::Ode,
        surfaces_file: None,
    }
}

#[test]
fn axes_parse_to_their_values_with_exact_ends() {
    let a = axis("sigma=1e-10:1e-9:5:log").unwrap();
    assert_eq!(a.param, MapParam::Surface("sigma"));
    let v = a.values();
    assert_eq!((v[0], v[4]), (1e-10, 1e-9));
    assert!((v[2] / (1e-10 * 10f64.sqrt()) - 1.0).abs() < 1e-15);
    let b = axis("gamma=0:0.2:3").unwrap();
    assert_eq!(b.values(), vec![0.0, 0.1, 0.2]);
    assert_eq!(b.to_string(), "gamma=0:0.2:3");
    assert_eq!(
        axis("start-gap=5e-9:1e-8:2").unwrap().to_string(),
        "start_gap=5e-9:1e-8:2"
    );
    assert_eq!(axis("mass=1e-6:1e-6:1").unwrap().values(), vec![1e-6]);
    // the canonical spec parses back to the same axis
    assert_eq!(axis(&a.to_string()).unwrap(), a);
}

#[test]
fn bad_axes_are_refused_as_a_whole() {
    for (text, says) in [
        ("sigma", "expected PARAM=MIN:MAX:N"),
        ("sigmaa=1:2:3", "unknown parameter 'sigmaa'"),
        ("t=0:1e-9:3", "unknown parameter 't'"),
        ("sigma=1e-10:1e-9", "expected PARAM=MIN:MAX:N"),
        ("sigma=1e-10:1e-9:3:lin", "only 'log'"),
        ("sigma=a:1e-9:3", "MIN 'a' is not a finite number"),
        ("sigma=1e-10:inf:3", "MAX 'inf'"),
        ("sigma=1e-10:1e-9:0", "N must be >= 1"),
        ("sigma=1e-10:1e-9:-2", "N '-2'"),
        ("sigma=1e-10:1e-9:1", "N = 1 is one value"),
        ("sigma=1e-9:1e-10:3", "MAX must be > MIN"),
        ("gamma=0:0.1:3:log", "a log axis needs MIN > 0"),
        ("sigma=0:1e-9:3", "must be in [1e-11, 1e-6] m"),
        ("sigma=-1e-10:1e-9:3", "(in --x sigma=-1e-10:1e-9:3)"),
        ("mass=1e-6:2:3", "must be in [1e-12, 1] kg"),
        ("velocity=0:1:3", "must be > 0"),
        ("damping=-1:1:3", "must be in [0, 1000] N s/m"),
        ("eps=4e-10:4.000000000000001e-10:10", "too close"),
    ] {
        let e = axis(text).unwrap_err();
        assert!(e.is_input_error(), "{text}");
        let m = e.render(crate::error::Naming::Flags);
        assert!(m.contains(says), "{text}: {m}");
    }
}

#[test]
fn scene_ranges_are_those_the_scene_accepts() {
    let s = builtin_surfaces()[0].clone();
    let ranged = crate::dynamics::params::SCENE_PARAMS
        .iter()
        .filter(|p| p.axis)
        .filter_map(|p| p.range().map(|(lo, hi)| (p.param, lo, hi)));
    for (param, lo, hi) in ranged {
        let p = MapParam::Scene(param);
        let at = |v: f64| {
            let (mut surface, mut options, mut velocity) =
                (s.clone(), SceneOptions::default(), None);
            // the meniscus's constants act with the meniscus on
            let meniscus = [
                Param::LubricantTension,
                Param::ContactAngle,
                Param::MobileFraction,
            ];
            if meniscus.contains(&param) {
                options.meniscus = Some(true);
            }
            // and the bearing's damping with the bearing on
            if param == Param::BearingDamping {
                options.bearing_frequency = Some(5e5);
            }
            p.set(v, &mut surface, &mut options, &mut velocity);
            options.spec().unwrap().check(&surface).is_ok()
        };
        let gap_ok = |v: f64| p != MapParam::Scene(Param::StartGap) || v >= 1e-9; // inside contact below
        // (the contact angle's and the bearing damping's upper ends are excluded: Valid::Below)
        let open = matches!(param, Param::ContactAngle | Param::BearingDamping);
        for v in [lo, hi] {
            if open && v == hi {
                assert!(!at(v) && p.check(v).is_err(), "{p:?} {v} refused");
                continue;
            }
            assert!(at(v) || !gap_ok(v), "{p:?} {v} accepted by the scene");
            assert!(p.check(v).is_ok());
        }
        let (below, above) = (if lo > 0.0 { lo * 0.999 } else { -1e-9 }, hi * 1.001);
        assert!(!at(below) && p.check(below).is_err(), "{p:?} {below}");
        assert!(!at(above) && p.check(above).is_err(), "{p:?} {above}");
    }
}

#[test]
fn shards_parse_and_partition_the_points() {
    let s = Shard::parse("2/3").unwrap();
    assert_eq!(s, Shard { k: 2, n: 3 });
    assert_eq!(s.to_string(), "2/3");
    assert!((0..9).filter(|&i| s.contains(i)).eq([2, 5, 8]));
    for bad in ["3/3", "1", "a/3", "1/0", "-1/3", "1/3/4"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn the_grid_runs_x_fastest_and_finds_its_points() {
    let g = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2").grid();
    assert_eq!(g.len(), 6);
    assert_eq!(g.at(4), (2e-10, 0.1));
    for i in 0..6 {
        let (x, y) = g.at(i);
        assert_eq!(g.index_of(x, y), Some(i));
    }
    assert_eq!(g.index_of(1.5e-10, 0.1), None);
}

#[test]
fn whole_map_inputs_are_checked_before_any_work() {
    let ok = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
    assert!(ok.check().is_ok());
    let refused = |m: MapSpec, says: &str| {
        let e = m.check().unwrap_err();
        assert!(e.is_input_error());
        assert!(e.to_string().contains(says), "{e}");
    };
    refused(
        spec("sigma=1e-10:3e-10:3", "sigma=1e-10:3e-10:3"),
        "same parameter",
    );
    refused(
        spec("sigma=1e-10:3e-10:1000", "gamma=0.05:0.1:1001"),
        "at most 1000000",
    );
    refused(
        spec("velocity=0.01:0.1:3", "gamma=0.05:0.1:2"),
        "only for the quantity e",
    );
    refused(
        MapSpec {
            velocity: Some(0.1),
            ..ok.clone()
        },
        "only with the quantity e",
    );
    refused(
        MapSpec {
            rel_tol: 0.0,
            ..ok.clone()
        },
        "relative bracket width",
    );
    refused(
        MapSpec {
            quantity: Quantity::E,
            ..ok.clone()
        },
        "needs an impact speed",
    );
    let mut e = spec("velocity=0.01:0.1:3", "gamma=0.05:0.1:2");
    e.quantity = Quantity::E;
    assert!(e.check().is_ok());
    refused(
        MapSpec {
            velocity: Some(0.1),
            ..e.clone()
        },
        "already an axis",
    );
    let mut damped = ok.clone();
    damped.scene.terms.damping = Some(1.0);
    assert!(damped.check().is_ok());
    refused(
        MapSpec {
            engine: Engine::Exact,
            ..damped
        },
        "exact engine",
    );
    refused(
        MapSpec {
            engine: Engine::Exact,
            ..spec("damping=0:1:3", "gamma=0.05:0.1:2")
        },
        "exact engine",
    );
    let mut heavy = ok.clone();
    heavy.scene.mass = 2.0;
    refused(heavy.clone(), "invalid mass = 2");
    // ... unless an axis sets the mass
    heavy.x = axis("mass=1e-6:2e-6:2").unwrap();
    assert!(heavy.check().is_ok());
}

#[test]
fn a_point_whose_scene_is_invalid_fails_alone() {
    let m = spec("sigma=2e-10:1e-6:2", "gamma=0.05:0.1:2");
    let grid = m.grid();
    let p = m.point(&grid, 1); // the start gap is inside contact at sigma = 1 um
    assert!(p.failure().unwrap().contains("inside contact"), "{p:?}");
    assert!(p.value().is_nan() && p.max_time.is_none());
    assert_eq!((p.x, p.y, p.spec.start_gap), (1e-6, 0.05, 6.5e-9));
}

#[test]
fn the_head_pins_the_settings_and_reads_back() {
    let mut m = spec("sigma=1e-10:3e-10:3:log", "mass=1e-6:2e-6:2");
    m.scene.terms.damping = Some(1.0);
    let head = m.head(Shard { k: 1, n: 4 });
    let lines: Vec<&str> = head.lines().collect();
    assert_eq!(
        lines[0],
        "# gwimpact map --surface smooth --x sigma=1e-10:3e-10:3:log --y mass=1e-6:2e-6:2 --quantity v_crit --v-lo 0.001 --v-hi 1 --rel-tol 1e-6 --engine ode --area 1e-8 --start-gap 6.5e-9 --damping 1 --contact gw --max-reversals 1000 --solver dop853 --rtol 1e-12 --atol 1e-14"
    );
    assert_eq!(lines[2], "# scene: damping 1 N s/m");
    assert_eq!(lines[3], "# base: sigma=2.46e-10 mass=1.6e-6");
    assert_eq!(lines[4], "# shard 1/4");
    let text = format!(
        "{head}sigma,mass,v_crit,termination,past_limits\n1e-10,1e-6,0.03,converged,none\n"
    );
    let f = MapFile::parse("f.csv", &text).unwrap();
    assert_eq!(f.shard, Some(Shard { k: 1, n: 4 }));
    assert_eq!(f.head.len(), 4);
    assert_eq!(f.grid.base, (Some(2.46e-10), Some(1.6e-6)));
    assert_eq!(f.grid.about, "damping 1 N s/m");
    // point 0 is not in shard 1/4
    let e = f
        .missing(&head, Shard { k: 1, n: 4 }, &f.header)
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("f.csv:7: point 0 belongs to shard 0/4"),
        "{e}"
    );
}

/// A synthetic map file of `m` holding the points `indices` (shard `shard`).
fn file_of(m: &MapSpec, shard: Shard, indices: &[usize]) -> String {
    let g = m.grid();
    let mut text = m.head(shard) + "sigma,gamma,v_crit,termination,note,past_limits\n";
    for &i in indices {
        let (x, y) = g.at(i);
        let past = PAST[i % PAST.len()];
        text += &format!(
            "{x:e},{y:e},{},converged,\"a, b\",{past}\n",
            0.01 * i as f64
        );
    }
    text
}

/// The `past_limits` cells of [`file_of`], by point index (modulo their number).
const PAST: [&str; 3] = ["area", "none", "yield summits"];

#[test]
fn the_limits_a_point_passed_read_back_and_files_of_version_1_are_refused_for_resume() {
    use crate::model::ModelLimit::{Area, Summits, Yield};
    let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
    let text = file_of(&m, Shard::ALL, &[0, 1, 2, 3, 4, 5]);
    let f = MapFile::parse("o.csv", &text).unwrap();
    assert_eq!(f.version, MAP_FILE_VERSION);
    let past = f.values().past;
    assert_eq!(past[0], Some(vec![Area]));
    assert_eq!(past[1], Some(vec![]));
    assert_eq!(past[2], Some(vec![Yield, Summits]));
    assert_eq!(past[3], Some(vec![Area]));
    // a name that is no limit is refused, with its line
    let bad = text.replace("yield summits", "yield plastic");
    let e = MapFile::parse("o.csv", &bad).unwrap_err();
    assert!(
        e.to_string().contains(
            "o.csv:8: past_limits 'yield plastic' is not a list of yield, area, summits (or none)"
        ),
        "{e}"
    );
    // version 1: no validity columns; read (nothing known of the limits), not resumed
    let old: String = text
        .lines()
        .map(|l| match l.rsplit_once(',') {
            Some((kept, _)) if !l.starts_with('#') => format!("{kept}\n"),
            _ => format!("{l}\n"),
        })
        .collect();
    let v1 = MapFile::parse("old.csv", &old).unwrap();
    assert_eq!(v1.version, 1);
    assert!(v1.values().past.iter().all(Option::is_none));
    let e = v1
        .missing(&m.head(Shard::ALL), Shard::ALL, &v1.header)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "old.csv:5: a map file of version 1 (without the validity columns yield_fraction ... past_limits): its rows cannot be continued with rows of version 2; write the map again to another --out (merge and --plot still read this file)"
    );
}

#[test]
fn shards_merge_into_the_whole_map_and_bad_sets_are_refused() {
    let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
    let whole = file_of(&m, Shard::ALL, &[0, 1, 2, 3, 4, 5]);
    let shard = |k: usize, idx: &[usize]| {
        MapFile::parse(&format!("s{k}.csv"), &file_of(&m, Shard { k, n: 3 }, idx)).unwrap()
    };
    let (s0, s1, s2) = (shard(0, &[0, 3]), shard(1, &[1, 4]), shard(2, &[2, 5]));
    let files = [s2.clone(), s0.clone(), s1.clone()];
    let merged = merge(&files).unwrap();
    assert_eq!(String::from_utf8(merged.bytes()).unwrap(), whole);
    assert_eq!(merged.values().values[4], 0.04);
    let refused = |files: &[MapFile], says: &str| {
        let e = merge(files).unwrap_err();
        assert!(e.is_input_error());
        assert!(e.to_string().contains(says), "{e}");
    };
    refused(
        &[s0.clone(), s1.clone()],
        "2 of 6 points are in none of the files, the first point 2 (sigma = 3e-10, gamma = 0.05); missing points of shard 2/3",
    );
    refused(
        &[s0.clone(), s1.clone(), s2.clone(), s1.clone()],
        "s1.csv:7: point 1 appears twice (first at s1.csv:7)",
    );
    let other = MapSpec {
        rel_tol: 1e-8,
        ..m.clone()
    };
    let odd = MapFile::parse("o.csv", &file_of(&other, Shard { k: 2, n: 3 }, &[2, 5])).unwrap();
    refused(
        &[s0.clone(), s1.clone(), odd],
        "o.csv:1: its settings differ from those of s0.csv (the file has '--rel-tol 1e-8' where s0.csv has '--rel-tol 1e-6')",
    );
    let four = MapFile::parse("f.csv", &file_of(&m, Shard { k: 2, n: 4 }, &[2])).unwrap();
    refused(
        &[s0.clone(), four],
        "is a shard of 4 where s0.csv is a shard of 3",
    );
    refused(&[], "give the map files");
}

#[test]
fn bad_map_files_are_refused_with_their_line() {
    let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
    let good = file_of(&m, Shard::ALL, &[0, 1]);
    for (text, says) in [
        ("a,b\n1,2\n".to_string(), "f.csv:1: not a map file"),
        (
            good.replace("1e-10,", "1.5e-10,"),
            "f.csv:6: sigma = 1.5e-10, gamma = 5e-2 is not a point",
        ),
        (
            good.replace("sigma,gamma", "gamma,sigma"),
            "f.csv:5: the header does not start with sigma,gamma",
        ),
        (
            good.replace("termination", "t"),
            "f.csv:5: the header has no column 'termination'",
        ),
        (
            good.clone() + "1e-10,0.1,0.1\n",
            "f.csv:8: not a row of this map",
        ),
        (
            good.clone() + "1e-10,0.1",
            "f.csv:8: the last line is incomplete",
        ),
        (
            good.replace("--x sigma=1e-10:3e-10:3", "--x sigma=0:3e-10:3"),
            "f.csv:1: settings: invalid sigma = 0",
        ),
    ] {
        let e = MapFile::parse("f.csv", &text).unwrap_err();
        assert!(e.to_string().contains(says), "{says}: {e}");
    }
    assert_eq!(complete_lines("a\nb"), ("a\n", true));
    assert_eq!(complete_lines("a\n"), ("a\n", false));
}

#[test]
fn power_laws_are_fitted_along_either_axis() {
    let m = spec("sigma=1e-10:1e-9:4:log", "gamma=0.05:0.2:3:log");
    let mut g = MapValues::new(&m);
    let grid = m.grid();
    for i in 0..grid.len() {
        let (x, y) = grid.at(i);
        g.values[i] = 3.0 * y.powf(0.8) * x.powf(-0.25);
    }
    g.values[0] = f64::NAN; // a failed point is left out
    for (w, p) in g.power_law(false) {
        assert!((p - 0.8).abs() < 1e-12, "sigma = {w}: {p}");
    }
    let along_x = g.power_law(true);
    assert_eq!(along_x.len(), 3);
    assert_eq!(along_x[2].0, 0.2);
    assert!(along_x.iter().all(|(_, p)| (p + 0.25).abs() < 1e-12));
}

#[test]
fn resume_finds_the_missing_points_and_refuses_other_settings() {
    let m = spec("sigma=1e-10:3e-10:3", "gamma=0.05:0.1:2");
    let header = "sigma,gamma,v_crit,termination,note,past_limits";
    let head = m.head(Shard::ALL);
    let f = MapFile::parse("o.csv", &file_of(&m, Shard::ALL, &[0, 1, 4])).unwrap();
    assert_eq!(f.missing(&head, Shard::ALL, header).unwrap(), vec![2, 3, 5]);
    assert!(
        !MapFile::parse("o.csv", &file_of(&m, Shard::ALL, &[1, 0]))
            .unwrap()
            .in_order()
    );
    let other = MapSpec {
        v_hi: 2.0,
        ..m.clone()
    };
    let e = f
        .missing(&other.head(Shard::ALL), Shard::ALL, header)
        .unwrap_err();
    assert!(e.to_string().contains("o.csv:1: written with other settings (the file has '--v-hi 1' where this run has '--v-hi 2')"), "{e}");
    let e = f.missing(&head, Shard { k: 0, n: 2 }, header).unwrap_err();
    assert!(
        e.to_string()
            .contains("holds the whole map, not shard 0/2 (resume it without --shard)"),
        "{e}"
    );
    let e = f
        .missing(&head, Shard::ALL, "sigma,gamma,v_crit")
        .unwrap_err();
    assert!(e.to_string().contains("o.csv:5: its header differs"), "{e}");
}

#[test]
fn listed_axes_hold_their_values_and_refuse_bad_ones() {
    let a = MapAxis::listed(Param::XAxis, "sigma", &[1e-10, 3e-10, 1e-9]).unwrap();
    assert_eq!(a.values(), vec![1e-10, 3e-10, 1e-9]);
    assert_eq!(
        (a.param, a.min, a.max, a.n),
        (MapParam::Surface("sigma"), 1e-10, 1e-9, 3)
    );
    assert_eq!(a.to_string(), "sigma=[1e-10,3e-10,1e-9]");
    let listed = |name: &str, vs: &[f64]| {
        MapAxis::listed(Param::XAxis, name, vs)
            .unwrap_err()
            .to_string()
    };
    for (msg, says) in [
        (
            listed("sigmaa", &[1e-10]),
            "unknown parameter 'sigmaa' (one of eta",
        ),
        (listed("sigma", &[]), "no values"),
        (
            listed("sigma", &[2e-10, 1e-10]),
            "values must increase (2e-10 is followed by 1e-10)",
        ),
        (listed("sigma", &[1e-10, 1e-10]), "values must increase"),
        (listed("sigma", &[1e-10, 1.0]), "must be in [1e-11, 1e-6] m"),
        (listed("gamma", &[0.1, f64::NAN]), "gamma"),
    ] {
        assert!(msg.contains(says), "{msg:?} lacks {says:?}");
    }
}

/// A map over listed values is the map over the spaced axis with those values.
#[test]
fn a_listed_axis_maps_as_the_spaced_one() {
    let spaced = spec("sigma=1e-10:1e-9:3:log", "gamma=0.02:0.1:2");
    let mut listed = spaced.clone();
    listed.x = MapAxis::listed(Param::XAxis, "sigma", &spaced.x.values()).unwrap();
    listed.y = MapAxis::listed(Param::YAxis, "gamma", &spaced.y.values()).unwrap();
    listed.rel_tol = 1e-3;
    let spaced = MapSpec {
        rel_tol: 1e-3,
        ..spaced
    };
    let (a, b) = (
        map(&spaced, &crate::studies::Quiet).unwrap(),
        map(&listed, &crate::studies::Quiet).unwrap(),
    );
    assert_eq!(a, b);
    assert_eq!(a.len(), 6);
}

/// A map over sigma that reaches a start gap inside contact is refused
/// before any work, naming where it starts: 6.5 nm / 3.09 = 2.10 nm, so the
/// first of the 30 log-spaced sigmas past it is 2.27 nm.
#[test]
fn a_start_gap_inside_contact_is_refused_before_work() {
    let m = spec("sigma=2e-10:3e-9:30:log", "gamma=0.05:0.1:2");
    assert!(m.check().is_ok()); // map() computes it, the points failing alone
    let why = m.check_start_gap().unwrap_err().to_string();
    assert!(
        why.contains("the start gap is inside contact from sigma = 2.2670e-9 on"),
        "{why}"
    );
    assert!(
        spec("sigma=2e-10:2e-9:30:log", "gamma=0.05:0.1:2")
            .check()
            .is_ok()
    );
}
