//! The scene's parameter table (`gwimpact::dynamics::params::SCENE_PARAMS`)
//! reaches every front end: each entry is a flag of every command that runs
//! impacts (its --help), an option of the scenes CSV, a Python keyword (the
//! docstrings of python/src/docs.rs and the stubs of python/gwimpact.pyi), a
//! map axis where the entry says so, and a line of the docs
//! (docs/commands.md, docs/python.md, docs/columns.md, docs/maps.md). The CLI,
//! the CSV reader and the Python keywords are made from the table, so this
//! checks what is derived end to end and what is written by hand against it.

use gwimpact::dynamics::options::Value;
use gwimpact::dynamics::params::{Group, SCENE_PARAMS, SceneParam};
use gwimpact::input::parse_scenes;
use gwimpact::studies::map::MapParam;
use gwimpact::{SceneOptions, SceneSpec};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn help(command: &str) -> String {
    let out = Command::new(BIN)
        .args([command, "--help"])
        .output()
        .unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout).unwrap()
}

/// A text for the option that changes the default scene (`None`: none found).
fn other_value(p: &SceneParam) -> Option<&'static str> {
    let candidates: &[&str] = match p.value() {
        Value::Number(_) => &["1e-7"],
        Value::Count(_) => &["7"],
        Value::Switch(_) => &["false", "true"],
        Value::Name(_) => &["sphere", "thornton", "rk4"],
    };
    candidates.iter().copied().find(|text| {
        let mut o = base(p.key);
        o.set_text(p.key, text).is_ok() && o.spec().is_ok_and(|s| s != base_spec(p.key))
    })
}

/// The meniscus's constants, which need the meniscus on.
const MENISCUS_CONSTANTS: [&str; 3] = ["lubricant_tension", "contact_angle", "mobile_fraction"];

/// The air bearing's constants and horizon, which need its frequency (the
/// exponent also its load).
const BEARING_CONSTANTS: [&str; 4] = [
    "bearing_damping",
    "bearing_load",
    "bearing_exponent",
    "horizon",
];

/// The options an option `key` is set on: the default ones, with the
/// meniscus on for its constants and the bearing for its.
fn base(key: &str) -> SceneOptions {
    let mut o = SceneOptions::default();
    if MENISCUS_CONSTANTS.contains(&key) {
        o.meniscus = Some(true);
    }
    if BEARING_CONSTANTS.contains(&key) {
        o.bearing_frequency = Some(1e5);
    }
    if key == "bearing_exponent" {
        o.bearing_load = Some(0.03);
    }
    o
}

/// The scene of [`base`].
fn base_spec(key: &str) -> SceneSpec {
    base(key).spec().unwrap()
}

/// A row of the scenes CSV with the one option column `key` set to `text`
/// (and the meniscus on for its constants).
fn scene_with(key: &str, text: &str) -> SceneSpec {
    let (extra, on) = if MENISCUS_CONSTANTS.contains(&key) {
        (",meniscus", ",true")
    } else if key == "bearing_exponent" {
        (",bearing_frequency,bearing_load", ",1e5,0.03")
    } else if BEARING_CONSTANTS.contains(&key) {
        (",bearing_frequency", ",1e5")
    } else {
        ("", "")
    };
    let csv =
        format!("name,surface,v_min,v_max,points,{key}{extra}\na,smooth,0.01,1,3,{text}{on}\n");
    parse_scenes("s.csv", &csv).unwrap()[0].spec.clone()
}

/// Where each parameter is missing; empty when every front end has every one.
fn missing() -> Vec<String> {
    let helps: Vec<(&str, String)> = ["simulate", "sweep", "threshold", "map", "fit"]
        .into_iter()
        .map(|c| (c, help(c)))
        .collect();
    let physics_only = help("work-precision");
    let commands = read("docs/commands.md");
    let python_md = read("docs/python.md");
    let columns = read("docs/columns.md");
    let maps = read("docs/maps.md");
    let docstrings = read("python/src/docs.rs");
    let stubs = read("python/gwimpact.pyi");
    let mut out = Vec::new();
    let mut lacks = |p: &SceneParam, what: &str| out.push(format!("{}: {what}", p.key));
    for p in &SCENE_PARAMS {
        let flag = format!("--{} ", p.flag);
        for (command, text) in &helps {
            if !text.contains(&flag) && !text.contains(&format!("--{}\n", p.flag)) {
                lacks(p, &format!("gwimpact {command} --help has no {flag}"));
            }
        }
        if p.group == Group::Physics && !physics_only.contains(&format!("--{}", p.flag)) {
            lacks(p, &format!("gwimpact work-precision --help has no {flag}"));
        }
        if !commands.contains(&format!("`--{}", p.flag)) && p.group == Group::Physics {
            lacks(p, "docs/commands.md (Physics flags) does not list it");
        }
        match other_value(p) {
            Some(text) if scene_with(p.key, text) != base_spec(p.key) => {}
            _ => lacks(p, "a scenes CSV column of it does not set it"),
        }
        if !columns.contains(&format!("`{}`", p.key)) {
            lacks(p, "docs/columns.md (Scenes CSV) does not list it");
        }
        if !docstrings.lines().any(|l| {
            l.trim_start()
                .trim_start_matches('"')
                .starts_with(&format!("{}  ", p.key))
        }) {
            lacks(p, "python/src/docs.rs has no docstring entry");
        }
        if !stubs.contains(&format!("    {}: ", p.key)) {
            lacks(p, "python/gwimpact.pyi has no keyword");
        }
        if !python_md.contains(&format!("`{}`", p.key)) {
            lacks(p, "docs/python.md does not list the keyword");
        }
        if p.axis {
            if MapParam::parse(p.key) != Some(MapParam::Scene(p.param)) {
                lacks(p, "it is not a map axis");
            }
            if !maps.contains(&format!("`{}`", p.key)) {
                lacks(p, "docs/maps.md (Axes) does not list it");
            }
            let words = |t: &str| {
                t.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .any(|w| w == p.key)
            };
            let map_help = &helps[3].1;
            let x_help = &map_help[map_help.find("the x axis").unwrap()..];
            let x_help = &x_help[..x_help.find("--y").unwrap()];
            if !words(x_help) {
                lacks(p, "map --help's --x does not list it");
            }
            if !stubs.contains(&format!("\"{}\"", p.key)) {
                lacks(p, "python/gwimpact.pyi's MapParamName does not list it");
            }
        }
    }
    out
}

#[test]
fn every_scene_parameter_reaches_every_front_end_and_the_docs() {
    let missing = missing();
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// The table's own consistency: one entry per parameter and key, flags the
/// keys in kebab case (a switch that turns off, `--no-adhesion`, apart), units and
/// ranges as the library's messages state them.
#[test]
fn the_table_names_each_parameter_once() {
    for (i, p) in SCENE_PARAMS.iter().enumerate() {
        for q in &SCENE_PARAMS[..i] {
            assert!(p.param != q.param && p.key != q.key, "{} twice", p.key);
        }
        let kebab = p.key.replace('_', "-");
        match p.value() {
            Value::Switch(_) => assert!(
                p.flag == kebab || p.flag == format!("no-{kebab}"),
                "{}: a switch's flag is its key or no-key",
                p.key
            ),
            _ => assert_eq!(p.flag, kebab),
        }
        assert_eq!(p.param.name(), p.name);
        assert_eq!(p.param.unit(), p.unit);
        assert_eq!(p.param.keyword(), p.key);
        if p.axis {
            assert!(
                matches!(p.value(), Value::Number(_)),
                "{}: an axis is a number",
                p.key
            );
        }
    }
}
