//! The README states what the program computes: its claims table and the
//! trends of the main job's map are the text the main job writes into
//! summary.md, for the built-in surfaces and scenes.

use gwimpact::input::{BUILTIN_SCENES, builtin_surfaces, parse_scenes};
use gwimpact::model::quasi_static::{separations, works};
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
    let hs = separations(lo, hi, n).unwrap();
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
        .values(),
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

/// The cell `column` of the row of `surface` (the first row when `None`) in
/// the golden file `tests/golden/<file>.csv`.
fn golden(file: &str, surface: Option<&str>, column: &str) -> f64 {
    let path = format!("{}/tests/golden/{file}.csv", env!("CARGO_MANIFEST_DIR"));
    let mut reader = csv::Reader::from_path(&path).unwrap();
    let header = reader.headers().unwrap().clone();
    let at = |c: &str| header.iter().position(|h| h == c).unwrap();
    reader
        .records()
        .map(|r| r.unwrap())
        .find(|r| surface.is_none_or(|s| &r[at("surface")] == s))
        .map(|r| r[at(column)].parse().unwrap())
        .unwrap_or_else(|| panic!("{file}.csv has no row of {surface:?}"))
}

/// `x` with `n` significant digits in fixed notation (0.0339417, 0.038140).
fn sig(x: f64, n: i32) -> String {
    let decimals = (n - 1 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// Every number the README quotes from a computation is the golden output's,
/// to the digits it prints (a change that moves them regenerates the golden
/// files and so fails here until the README says the same).
#[test]
fn the_readme_quotes_the_golden_numbers() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let surfaces = ["smooth", "intermediate", "supersmooth"];
    let vc = |file: &str, s: &str| golden(file, Some(s), "v_crit");
    let mut quotes: Vec<String> = surfaces
        .iter()
        .map(|s| format!("| {s} | {} |", sig(vc("threshold", s), 6)))
        .collect();
    let gap = |d: &str| sig(vc(&format!("threshold_gap_{d}"), "smooth"), 5);
    quotes.push(format!(
        "v_c = {} m/s at d0 = 3 nm,\n{} at 6.5 nm, {} at 20 nm and {} at 1 um",
        gap("3nm"),
        gap("6.5nm"),
        gap("20nm"),
        gap("1um")
    ));
    quotes.push(format!(
        "raises v_c from {} to {} m/s",
        sig(vc("threshold", "smooth"), 4),
        sig(vc("threshold_damped", "smooth"), 4)
    ));
    quotes.push(format!(
        "(v_c {} m/s)",
        sig(vc("threshold_preload", "smooth"), 4)
    ));
    // curves.csv holds h = 0 then h = -1 for each surface
    let e_paper: Vec<f64> = {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/curves.csv");
        let mut reader = csv::Reader::from_path(path).unwrap();
        reader
            .records()
            .map(|r| r.unwrap()[7].parse().unwrap())
            .collect()
    };
    quotes.push(format!(
        "smooth {} and {}, intermediate {}\nand {}, supersmooth {} and {}.",
        sig(e_paper[0], 5),
        sig(e_paper[1], 5),
        sig(e_paper[2], 5),
        sig(e_paper[3], 5),
        sig(e_paper[4], 5),
        sig(e_paper[5], 5)
    ));
    let e = golden("simulate", None, "e");
    quotes.push(format!(
        "gwimpact.simulate(\"smooth\", 0.05)[\"e\"]            # {e:?}, as `gwimpact simulate`"
    ));
    quotes.push(format!(
        "gwimpact.threshold(\"smooth\")[\"v_crit\"]                  # {} m/s",
        sig(vc("threshold", "smooth"), 6)
    ));
    for q in &quotes {
        assert!(
            readme.contains(q.as_str()),
            "the README does not say (from tests/golden): {q}"
        );
    }
}
