//! The README states what the program computes: its claims table and the
//! trends of the main job's map are the text the main job writes into
//! summary.md, for the built-in surfaces and scenes.

use gwimpact::input::{BUILTIN_SCENES, builtin_surfaces, parse_scenes};
use gwimpact::model::quasi_static::{grid, works};
use gwimpact::output::summary::{claims_table, map_trends};
use gwimpact::studies::claims;
use gwimpact::studies::main_job::{CURVE_GRID, Job, JobMap, MAP_X, MAP_Y, map_axes};
use gwimpact::studies::{Quiet, map::map};

/// The README's text between `<!-- NAME: begin ... -->` and `<!-- NAME: end -->`.
fn generated(name: &str) -> String {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let begin = format!("<!-- {name}: begin (generated; tests/readme.rs checks it) -->\n");
    let end = format!("<!-- {name}: end -->");
    let start = readme.find(&begin).expect("README has the markers") + begin.len();
    let stop = readme[start..].find(&end).unwrap() + start;
    readme[start..stop].to_string()
}

#[test]
fn the_readme_claims_table_is_the_generated_one() {
    let (lo, hi, n) = CURVE_GRID;
    let hs = grid(lo, hi, n).unwrap();
    let curves: Vec<_> = builtin_surfaces()
        .iter()
        .map(|s| {
            (
                s.name.clone(),
                hs.iter().map(|&h| works(&s.groups(), h)).collect(),
            )
        })
        .collect();
    let table = claims_table(&claims(&curves));
    assert_eq!(
        generated("claims"),
        table,
        "regenerate the README table from summary.md"
    );
}

#[test]
fn the_readme_map_trends_are_the_main_jobs() {
    let job = Job {
        label: "built-in".into(),
        scenes: parse_scenes("built-in", BUILTIN_SCENES).unwrap(),
        surfaces: builtin_surfaces(),
        rel_tol: 1e-6,
        map: Some(map_axes(MAP_X, MAP_Y).unwrap()),
        plastic: false,
        surfaces_file: None,
    };
    let spec = job.map_spec().unwrap().unwrap();
    let points = map(&spec, &Quiet).unwrap();
    let scene = job.scenes[0].name.clone();
    let trends = map_trends(
        &JobMap {
            scene,
            spec,
            points,
        }
        .grid(),
    );
    assert_eq!(
        generated("map"),
        format!("{trends}\n"),
        "regenerate the README sentence from summary.md"
    );
}

#[test]
fn the_readme_plastic_table_is_the_main_jobs() {
    use gwimpact::output::summary::quoted_table;
    use gwimpact::studies::plastic_comparison::compare;
    let row = &parse_scenes("built-in", BUILTIN_SCENES).unwrap()[0];
    let surfaces = builtin_surfaces();
    let base = surfaces.iter().find(|s| s.name == row.surface).unwrap();
    // the quoted impacts do not depend on the sweep: a short one
    let c = compare(base, &row.spec, (0.3, 3.0, 2), &Quiet).unwrap();
    assert_eq!(
        generated("plastic"),
        quoted_table(&c),
        "regenerate the README table from summary.md"
    );
}
