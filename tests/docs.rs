//! The README and the pages in docs/ state what the program computes, and
//! stay in step with it: the claims table, the map's trends and the plastic
//! table are the text the main job writes into summary.md (for the built-in
//! surfaces and scenes), every number they quote from a computation is the
//! golden output's, and every relative link between the pages resolves.
//! (docs/validation.md is kept by tests/validation.rs, docs/columns.md by
//! tests/columns.rs.)

use gwimpact::input::{BUILTIN_SCENES, builtin_surfaces, parse_scenes};
use gwimpact::model::quasi_static::{separations, works};
use gwimpact::output::summary::{claims_table, map_trends};
use gwimpact::studies::claims;
use gwimpact::studies::main_job::{CURVE_GRID, Job, JobMap, MAP_X, MAP_Y, map_axes};
use gwimpact::studies::{Quiet, map::map};

/// The text of `page` (relative to the crate root).
fn read(page: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(page);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{page}: {e}"))
}

/// The text of `page` between `<!-- NAME: begin ... -->` and `<!-- NAME: end -->`.
fn generated(page: &str, name: &str) -> String {
    let text = read(page);
    let begin = format!("<!-- {name}: begin (generated; tests/docs.rs checks it) -->\n");
    let end = format!("<!-- {name}: end -->");
    let start = text
        .find(&begin)
        .unwrap_or_else(|| panic!("{page} has no {name} markers"))
        + begin.len();
    let stop = text[start..].find(&end).unwrap() + start;
    text[start..stop].to_string()
}

#[test]
fn the_claims_table_is_the_generated_one() {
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
        generated("docs/results.md", "claims"),
        table,
        "regenerate the table in docs/results.md from summary.md"
    );
}

#[test]
fn the_map_trends_are_the_main_jobs() {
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
        generated("docs/results.md", "map"),
        format!("{trends}\n"),
        "regenerate the sentence in docs/results.md from summary.md"
    );
}

#[test]
fn the_plastic_table_is_the_main_jobs() {
    use gwimpact::output::summary::quoted_table;
    use gwimpact::studies::plastic_comparison::compare;
    let row = &parse_scenes("built-in", BUILTIN_SCENES).unwrap()[0];
    let surfaces = builtin_surfaces();
    let base = surfaces.iter().find(|s| s.name == row.surface).unwrap();
    // the quoted impacts do not depend on the sweep: a short one
    let c = compare(base, &row.spec, (0.3, 3.0, 2), &Quiet).unwrap();
    assert_eq!(
        generated("docs/laws.md", "plastic"),
        quoted_table(&c),
        "regenerate the table in docs/laws.md from summary.md"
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

/// Every number the README and docs/results.md quote from a computation is
/// the golden output's, to the digits they print (a change that moves them
/// regenerates the golden files and so fails here until the pages say the same).
#[test]
fn the_pages_quote_the_golden_numbers() {
    let surfaces = ["smooth", "intermediate", "supersmooth"];
    let vc = |file: &str, s: &str| golden(file, Some(s), "v_crit");
    // (page, text it must hold)
    let mut quotes: Vec<(&str, String)> = surfaces
        .iter()
        .map(|s| {
            (
                "README.md",
                format!("| {s} | {} |", sig(vc("threshold", s), 6)),
            )
        })
        .collect();
    let gap = |d: &str| sig(vc(&format!("threshold_gap_{d}"), "smooth"), 5);
    quotes.push((
        "docs/results.md",
        format!(
            "v_c = {} m/s at d0 = 3 nm,\n{} at 6.5 nm, {} at 20 nm and {} at 1 um",
            gap("3nm"),
            gap("6.5nm"),
            gap("20nm"),
            gap("1um")
        ),
    ));
    quotes.push((
        "docs/results.md",
        format!(
            "raises v_c from {} to {} m/s",
            sig(vc("threshold", "smooth"), 4),
            sig(vc("threshold_damped", "smooth"), 4)
        ),
    ));
    quotes.push((
        "docs/results.md",
        format!("(v_c {} m/s)", sig(vc("threshold_preload", "smooth"), 4)),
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
    quotes.push((
        "docs/results.md",
        format!(
            "smooth {} and {}, intermediate {}\nand {}, supersmooth {} and {}.",
            sig(e_paper[0], 5),
            sig(e_paper[1], 5),
            sig(e_paper[2], 5),
            sig(e_paper[3], 5),
            sig(e_paper[4], 5),
            sig(e_paper[5], 5)
        ),
    ));
    let e = golden("simulate", None, "e");
    quotes.push((
        "README.md",
        format!(
            "gwimpact.simulate(\"smooth\", 0.05)[\"e\"]            # {e:?}, as `gwimpact simulate`"
        ),
    ));
    quotes.push((
        "README.md",
        format!(
            "gwimpact.threshold(\"smooth\")[\"v_crit\"]                  # {} m/s",
            sig(vc("threshold", "smooth"), 6)
        ),
    ));
    for (page, q) in &quotes {
        assert!(
            read(page).contains(q.as_str()),
            "{page} does not say (from tests/golden): {q}"
        );
    }
}

/// The pages a reader goes through: the README, docs/ and the other
/// Markdown files of the repository.
fn pages() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages = vec!["README.md".to_string()];
    for entry in std::fs::read_dir(root.join("docs")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().to_string();
        if name.ends_with(".md") {
            pages.push(format!("docs/{name}"));
        }
    }
    pages.extend(
        [
            "python/README.md",
            "benches/README_peer.md",
            "vendor/README.md",
            "tests/golden/README.md",
        ]
        .map(String::from),
    );
    pages.sort();
    pages
}

/// GitHub's anchor of a heading: lower case, punctuation other than `-` and
/// `_` dropped, spaces as `-`.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a page's headings (outside code blocks).
fn anchors(text: &str) -> Vec<String> {
    let mut in_code = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
        } else if !in_code && line.starts_with('#') {
            out.push(anchor(line.trim_start_matches('#')));
        }
    }
    out
}

/// The targets of a page's Markdown links and images, `](target)`, outside
/// code blocks.
fn links(text: &str) -> Vec<String> {
    let mut in_code = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        for (i, _) in line.match_indices("](") {
            if let Some(end) = line[i + 2..].find(')') {
                out.push(line[i + 2..i + 2 + end].to_string());
            }
        }
    }
    out
}

/// Every relative link of every page names a file that exists, and every
/// anchor (`#...`, on the page itself or another) one of that page's headings.
#[test]
fn every_link_between_the_pages_resolves() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut broken = Vec::new();
    for page in pages() {
        let dir = std::path::Path::new(&page).parent().unwrap().to_path_buf();
        for link in links(&read(&page)) {
            if link.contains("://") || link.starts_with("mailto:") {
                continue;
            }
            let (file, fragment) = link.split_once('#').unwrap_or((&link, ""));
            let target = if file.is_empty() {
                std::path::PathBuf::from(&page)
            } else {
                dir.join(file)
            };
            let path = root.join(&target);
            if !path.exists() {
                broken.push(format!("{page}: {link} (no such file)"));
            } else if !fragment.is_empty() {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                if !anchors(&text).iter().any(|a| a == fragment) {
                    broken.push(format!("{page}: {link} (no such heading)"));
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

/// The pages describe the program as it is, not the history of its
/// development: no issue numbers.
#[test]
fn the_pages_name_no_issues() {
    for page in pages() {
        for (n, line) in read(&page).lines().enumerate() {
            let lower = line.to_lowercase();
            let numbered = lower.match_indices("issue").any(|(i, w)| {
                let rest = lower[i + w.len()..].trim_start_matches(['s', ' ', '#']);
                rest.starts_with(|c: char| c.is_ascii_digit())
            });
            assert!(!numbered, "{page}:{}: names an issue: {line}", n + 1);
        }
    }
}

/// The README's commands, one per entry: its code blocks' lines starting
/// `gwimpact `, with their `\` continuation lines joined.
fn readme_commands() -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let (mut in_code, mut continued) = (false, false);
    for line in read("README.md").lines() {
        if line.starts_with("```") {
            in_code = !in_code;
            continued = false;
            continue;
        }
        if !in_code {
            continue;
        }
        let text = line.trim().trim_end_matches('\\').trim_end();
        if continued {
            let last = out.last_mut().expect("a continued command");
            last.push(' ');
            last.push_str(text);
        } else if text.starts_with("gwimpact ") {
            out.push(text.to_string());
        }
        continued = line.trim_end().ends_with('\\') && (continued || text.starts_with("gwimpact "));
    }
    out
}

/// Every README recipe that writes a table of many rows (sweep, map,
/// work-precision, fit) writes it to a file with `--out`, so that trying
/// one does not flood the terminal with CSV.
#[test]
fn the_readmes_table_commands_write_to_files() {
    let commands = readme_commands();
    let tables: Vec<&String> = commands
        .iter()
        .filter(|c| {
            ["sweep", "map", "work-precision", "fit"]
                .iter()
                .any(|t| c.starts_with(&format!("gwimpact {t} ")))
        })
        .collect();
    assert!(tables.len() >= 4, "{commands:?}");
    for c in tables {
        assert!(c.contains(" --out "), "no --out: {c}");
    }
}
