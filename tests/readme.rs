//! The README states what the program computes: its claims table is the one
//! the main job writes into summary.md, for the built-in surfaces.

use gwimpact::input::builtin_surfaces;
use gwimpact::model::quasi_static::{grid, works};
use gwimpact::output::summary::claims_table;
use gwimpact::studies::claims;
use gwimpact::studies::main_job::CURVE_GRID;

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
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let begin = "<!-- claims: begin (generated; tests/readme.rs checks it) -->\n";
    let end = "<!-- claims: end -->";
    let start = readme.find(begin).expect("README has the claims markers") + begin.len();
    let stop = readme[start..].find(end).unwrap() + start;
    assert_eq!(
        &readme[start..stop],
        table,
        "regenerate the README table from summary.md"
    );
}
