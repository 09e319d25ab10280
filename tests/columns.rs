//! docs/columns.md, the column dictionary, is generated here from the row
//! types: every CSV the program writes is a row struct (or a tuple of them)
//! serialized by serde, and the doc comment of each field is its column's
//! entry (the unit in brackets, `\[1\]` for a pure number; text, flags and
//! counters need none).
//!
//! The test runs the binary once for every file it writes (small inputs, a few
//! seconds in all) and checks that each header is exactly its groups' fields
//! in order (an optional field may be absent), so a column added anywhere
//! without a documented field fails here; then that docs/columns.md holds the
//! generated text. After a change to a row type or its doc comments,
//! regenerate the page with
//! `GWIMPACT_DOCS=update cargo test --release --test columns`.

mod common;
use common::BIN;

use std::path::Path;
use std::process::Command;

/// A group of columns: the fields of one row struct, in `file`.
struct Group {
    /// its heading and anchor in docs/columns.md
    title: &'static str,
    /// the struct's source, relative to the crate root
    file: &'static str,
    /// the struct's name
    name: &'static str,
}

/// The two parameter columns of a map row: `MapAxes` names them after the
/// parameters (custom `Serialize`), so they have no fields to read.
const AXES: &str = "map axes";

const GROUPS: &[Group] = &[
    group("impact", "src/output/rows/impact.rs", "ImpactRow"),
    group("scene", "src/output/rows/scene.rs", "SceneColumns"),
    group("solver", "src/output/rows/scene.rs", "SolverColumns"),
    group("surface", "src/output/rows/threshold.rs", "SurfaceColumn"),
    group(
        "threshold",
        "src/output/rows/threshold.rs",
        "ThresholdColumns",
    ),
    group(
        "exact threshold",
        "src/output/rows/threshold.rs",
        "ExactThresholdColumn",
    ),
    group("map impact", "src/output/rows/map.rs", "MapERow"),
    group("map validity", "src/output/rows/map.rs", "MapValidity"),
    group("trace", "src/output/rows/trace.rs", "TraceRow"),
    group("contacts", "src/output/rows/contacts.rs", "ContactRow"),
    group(
        "transition",
        "src/output/rows/transitions.rs",
        "TransitionRow",
    ),
    group("curves", "src/output/rows/tables.rs", "CurvesRow"),
    group("touchdown", "src/output/rows/touchdown.rs", "TouchdownRow"),
    group(
        "touchdown curves",
        "src/output/rows/touchdown.rs",
        "TouchdownCurveRow",
    ),
    group("ramp", "src/output/rows/ramp.rs", "RampRow"),
    group("ramp trace", "src/output/rows/ramp.rs", "RampTraceRow"),
    group("surfaces", "src/output/rows/tables.rs", "SurfaceRow"),
    group("work-precision", "src/studies/work_precision.rs", "Point"),
    group(
        "calibration",
        "src/studies/work_precision.rs",
        "Calibration",
    ),
    group("validation", "src/output/validation.rs", "ValidationRow"),
    group("fit parameter", "src/output/rows/fit.rs", "FitParamRow"),
    group("fit residual", "src/output/rows/fit.rs", "FitResidualRow"),
];

const fn group(title: &'static str, file: &'static str, name: &'static str) -> Group {
    Group { title, file, name }
}

/// One kind of output file: what it is, its groups in order, and the files
/// of the test's runs that are of this kind.
struct Output {
    what: &'static str,
    groups: &'static [&'static str],
    made: &'static [&'static str],
}

const OUTPUTS: &[Output] = &[
    Output {
        what: "`simulate --format csv` (the exact solution's columns with `--exact` only), \
               `sweep --out F`, the main job's `sweep_<scene>.csv`, `plastic.csv`, \
               `viscoelastic.csv`, `meniscus_with.csv` and `meniscus_without.csv`",
        groups: &["impact", "scene", "solver"],
        made: &[
            "simulate.out",
            "simulate_exact.out",
            "sweep.csv",
            "sweep_bearing.csv",
            "job/sweep_a.csv",
            "job/sweep_b.csv",
            "job/plastic.csv",
            "job/viscoelastic.csv",
            "job/meniscus_with.csv",
            "job/meniscus_without.csv",
            "job/bearing_scan.csv",
        ],
    },
    Output {
        what: "`simulate --trace F`: one row per accepted step and per located event",
        groups: &["trace"],
        made: &["trace.csv"],
    },
    Output {
        what: "`simulate --contacts F` (with `--bearing-frequency`): one row per contact of the bearing run",
        groups: &["contacts", "scene", "solver"],
        made: &["contacts.csv"],
    },
    Output {
        what: "`threshold --out F` (and `--format csv`)",
        groups: &["surface", "threshold", "scene", "solver"],
        made: &["threshold.csv"],
    },
    Output {
        what: "`threshold --out F` with `--bearing-frequency`: one row per change of outcome",
        groups: &["transition", "scene", "solver"],
        made: &["threshold_bearing.csv", "job/bearing_transitions.csv"],
    },
    Output {
        what: "the main job's `thresholds.csv`",
        groups: &["surface", "threshold", "exact threshold", "scene", "solver"],
        made: &["job/thresholds.csv"],
    },
    Output {
        what: "`map --out F` (`--quantity v_crit`, the default), `merge --out F`, the main \
               job's `map.csv` (after the `#` lines: [maps.md](maps.md#the-map-file))",
        groups: &[AXES, "threshold", "map validity", "scene", "solver"],
        made: &["map.csv", "merged.csv", "job/map.csv"],
    },
    Output {
        what: "`map --quantity e --out F`",
        groups: &[AXES, "map impact", "map validity", "scene", "solver"],
        made: &["map_e.csv", "map_e_velocity.csv"],
    },
    Output {
        what: "`map --quantity touchdown\\|takeoff\\|hysteresis --out F` (with `--bearing-frequency`): \
               each row `touchdown --out`'s for the point's scene, with `error`",
        groups: &[AXES, "touchdown", "map validity", "scene", "solver"],
        made: &["map_touchdown.csv"],
    },
    Output {
        what: "`curves --out F` (and `--format csv`), the main job's `curves.csv`",
        groups: &["curves"],
        made: &["curves.csv", "curves_kogut_etsion.csv", "job/curves.csv"],
    },
    Output {
        what: "`touchdown --out F` (and `--format csv`, with `--bearing-frequency`), the main job's `touchdown.csv`",
        groups: &["touchdown", "scene", "solver"],
        made: &["touchdown.csv", "job/touchdown.csv"],
    },
    Output {
        what: "`touchdown --curves F`, the main job's `touchdown_curves.csv`: the equilibrium curves, per surface and branch",
        groups: &["touchdown curves", "scene", "solver"],
        made: &["touchdown_curves.csv", "job/touchdown_curves.csv"],
    },
    Output {
        what: "`touchdown --ramp R --out F` (and `--format csv`), the main job's `touchdown_ramp.csv`: the slow ramp, per surface and rate",
        groups: &["ramp", "scene", "solver"],
        made: &["touchdown_ramp.csv", "job/touchdown_ramp.csv"],
    },
    Output {
        what: "`touchdown --ramp R --trace F`: the ramp's every accepted step",
        groups: &["ramp trace"],
        made: &["touchdown_ramp_trace.csv"],
    },
    Output {
        what: "`surfaces --format csv` (the first ten are the surfaces CSV's own columns)",
        groups: &["surfaces"],
        made: &["surfaces.out"],
    },
    Output {
        what: "`work-precision --out F`",
        groups: &["work-precision", "scene"],
        made: &["work_precision.csv"],
    },
    Output {
        what: "`work-precision --calibrate --out F`",
        groups: &["calibration", "scene"],
        made: &["calibration.csv"],
    },
    Output {
        what: "`fit --out F` (after the `#` lines: [fit.md](fit.md)), one row per fitted parameter",
        groups: &["fit parameter", "scene", "solver"],
        made: &["fit.csv"],
    },
    Output {
        what: "`fit --residuals F`, one row per measured speed",
        groups: &["fit residual"],
        made: &["fit_residuals.csv"],
    },
    Output {
        what: "`validate`'s `validation.csv`",
        groups: &["validation"],
        made: &["validation/validation.csv"],
    },
];

/// The runs that make every file of [`OUTPUTS`], in a temporary folder
/// (`> NAME` saves stdout as NAME).
const RUNS: &[&str] = &[
    "simulate --surface smooth --velocity 0.05 --format csv > simulate.out",
    "simulate --surface smooth --velocity 0.05 --exact --format csv > simulate_exact.out",
    "simulate --surface smooth --velocity 0.05 --trace trace.csv",
    "simulate --surface smooth --area 1.5e-9 --velocity 0.2 --bearing-frequency 1e6 \
     --contacts contacts.csv",
    "sweep --surface smooth --v-min 0.02 --v-max 0.05 --points 2 --out sweep.csv",
    "sweep --surface smooth --area 1.5e-9 --bearing-frequency 5e5 --v-min 0.01 --v-max 0.05 \
     --points 3 --out sweep_bearing.csv",
    "threshold --surface smooth --out threshold.csv",
    "threshold --surface smooth --area 1.5e-9 --bearing-frequency 5e5 --v-lo 0.015 \
     --v-hi 0.025 --out threshold_bearing.csv",
    "map --surface smooth --x sigma=1e-10:1e-9:2 --y gamma=0.09:0.09:1 --out map.csv",
    "map --surface smooth --x sigma=1e-10:1e-9:2 --y gamma=0.09:0.09:1 --shard 0/2 --out s0.csv",
    "map --surface smooth --x sigma=1e-10:1e-9:2 --y gamma=0.09:0.09:1 --shard 1/2 --out s1.csv",
    "merge s0.csv s1.csv --out merged.csv",
    "map --surface smooth --x sigma=1e-10:1e-9:2 --y gamma=0.09:0.09:1 --quantity e \
     --velocity 0.05 --out map_e.csv",
    "map --surface smooth --x velocity=0.02:0.05:2 --y gamma=0.09:0.09:1 --quantity e \
     --out map_e_velocity.csv",
    "map --surface smooth --area 1.5e-9 --bearing-frequency 5e5 --x bearing_frequency=2e5:5e5:2 \
     --y gamma=0.09:0.09:1 --quantity hysteresis --out map_touchdown.csv",
    "curves --surface smooth --h 0 --out curves.csv",
    "curves --surface smooth --h 0 --asperity kogut-etsion --out curves_kogut_etsion.csv",
    "touchdown --surface smooth --area 1.5e-9 --bearing-frequency 5e5 --points 20 \
     --out touchdown.csv --curves touchdown_curves.csv",
    "touchdown --surface smooth --area 1.5e-9 --bearing-frequency 5e5 --ramp 1e-3 \
     --out touchdown_ramp.csv --trace touchdown_ramp_trace.csv",
    "surfaces --format csv > surfaces.out",
    "work-precision --surface smooth --velocity 0.05 --repeats 1 --out work_precision.csv",
    "work-precision --surface smooth --calibrate --out calibration.csv",
    "validate --quick --out-dir validation",
    "fit --data fit_data.csv --surface smooth --fit gamma=0.05:0.15 --engine exact \
     --out fit.csv --residuals fit_residuals.csv",
    // a plain and a viscoelastic scene and a 2 x 2 map: every file of the main job
    "run scenes.csv --out-dir job --map-x sigma=1e-10:1e-9:2 --map-y gamma=0.01:0.2:2",
];

const SCENES: &str = "name,surface,v_min,v_max,points,viscoelastic\n\
                      a,smooth,0.01,1,2,\n\
                      b,smooth,0.01,1,2,1e-9\n";

/// Four measured speeds for the `fit` run (the values need not fit well).
const FIT_DATA: &str =
    "velocity,e,e_err\n0.05,0.65,0.01\n0.1,0.87,0.01\n0.3,0.97,0.01\n1,0.99,0.01\n";

/// One column as the source declares it.
#[derive(Debug)]
struct Field {
    column: String,
    unit: String,
    meaning: String,
    /// `skip_serializing_if`: the column may be absent
    optional: bool,
}

/// The fields of struct `g.name` in `g.file`, with their doc comments.
fn fields(g: &Group) -> Vec<Field> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(g.file);
    let src = std::fs::read_to_string(&path).unwrap();
    let head = format!("pub struct {}", g.name);
    let start = src
        .find(&format!("{head} {{"))
        .or_else(|| src.find(&format!("{head}<")))
        .unwrap_or_else(|| panic!("{} has no `{head}`", g.file));
    let body = &src[start..];
    let body = &body[body.find('{').unwrap() + 1..body.find("\n}").unwrap()];
    let (mut doc, mut optional, mut out) = (Vec::new(), false, Vec::new());
    for line in body.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(d) = line.strip_prefix("///") {
            doc.push(d.trim().to_string());
        } else if line.starts_with("#[") {
            optional |= line.contains("skip_serializing_if");
        } else {
            let decl = line.strip_prefix("pub ").unwrap_or(line);
            let (name, ty) = decl
                .trim_end_matches(',')
                .split_once(": ")
                .unwrap_or_else(|| panic!("{}: cannot read the field `{line}`", g.name));
            assert!(!doc.is_empty(), "{}.{name} has no doc comment", g.name);
            let (unit, meaning) = unit_and_meaning(&doc.join(" "), ty).unwrap_or_else(|| {
                panic!(
                    "{}.{name}: give its unit in brackets, [1] for a pure number",
                    g.name
                )
            });
            out.push(Field {
                column: name.to_string(),
                unit,
                meaning,
                optional,
            });
            (doc, optional) = (Vec::new(), false);
        }
    }
    out
}

/// The unit (the doc comment's first bracketed group that is not a link) and
/// the meaning (the rest); without brackets, what the type says, except for
/// a float, which must give its unit (`None`).
fn unit_and_meaning(doc: &str, ty: &str) -> Option<(String, String)> {
    let doc = doc.replace("\\[", "[").replace("\\]", "]");
    let bracket = doc.match_indices('[').find_map(|(i, _)| {
        let close = i + doc[i..].find(']')?;
        (!doc[i + 1..close].starts_with('`')).then_some((i, close))
    });
    if let Some((open, close)) = bracket {
        let meaning = format!("{}{}", doc[..open].trim_end(), &doc[close + 1..]);
        return Some((doc[open + 1..close].to_string(), meaning));
    }
    let unit = if ty.contains("bool") {
        "true/false"
    } else if ["u32", "u64", "usize"].iter().any(|t| ty.contains(t)) {
        "integer"
    } else if ["f64", "Sci", "Plain"].iter().any(|t| ty.contains(t)) {
        return None;
    } else {
        "text"
    };
    Some((unit.to_string(), doc))
}

fn anchor(title: &str) -> String {
    title.replace(' ', "-")
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The generated part of docs/columns.md.
fn dictionary() -> String {
    let mut out = String::from("| file | its columns, in this order |\n|---|---|\n");
    for o in OUTPUTS {
        let groups: Vec<String> = o
            .groups
            .iter()
            .map(|g| format!("[{g}](#{})", anchor(g)))
            .collect();
        out += &format!("| {} | {} |\n", o.what, groups.join(", "));
    }
    out += &format!(
        "\n### {AXES}\n\nThe first two columns of a map row (`MapAxes` in \
         src/output/rows/map.rs).\n\n| column | unit | meaning |\n|---|---|---|\n\
         | *x*, *y* | the parameter's SI unit | the point's values of the map's two \
         parameters, each column named after its parameter (e.g. `sigma`, `gamma`), in \
         exponent form; [maps.md](maps.md#axes) lists the parameters and their units |\n"
    );
    for g in GROUPS {
        out += &format!(
            "\n### {}\n\n`{}` in {}.\n\n| column | unit | meaning |\n|---|---|---|\n",
            g.title, g.name, g.file
        );
        for f in fields(g) {
            out += &format!(
                "| `{}` | {} | {} |\n",
                f.column,
                cell(&f.unit),
                cell(&f.meaning)
            );
        }
    }
    out
}

const BEGIN: &str =
    "<!-- columns: begin (generated from the row types; tests/columns.rs checks it) -->\n";
const END: &str = "<!-- columns: end -->";

#[test]
fn docs_columns_md_is_the_dictionary_of_the_row_types() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/columns.md");
    let page = std::fs::read_to_string(&path).unwrap();
    let start = page
        .find(BEGIN)
        .expect("docs/columns.md has the begin marker")
        + BEGIN.len();
    let stop = start + page[start..].find(END).expect("and the end marker");
    let generated = dictionary();
    if std::env::var("GWIMPACT_DOCS").is_ok_and(|v| v == "update") {
        let new = format!("{}{generated}{}", &page[..start], &page[stop..]);
        std::fs::write(&path, new).unwrap();
        return;
    }
    assert!(
        page[start..stop] == generated,
        "docs/columns.md is not the dictionary of the row types \
         (GWIMPACT_DOCS=update cargo test --release --test columns regenerates it)"
    );
}

/// The columns of a written CSV file: its first line that is not a `#` comment.
fn header(text: &str) -> Vec<String> {
    let line = text.lines().find(|l| !l.starts_with('#')).unwrap_or("");
    line.split(',').map(str::to_string).collect()
}

/// The axis parameters of a map file, from its first line (the command).
fn axes(text: &str) -> Vec<String> {
    let command = text.lines().next().unwrap_or("");
    ["--x ", "--y "]
        .iter()
        .map(|flag| {
            let at = command
                .find(flag)
                .expect("the map's command names its axes")
                + flag.len();
            command[at..].split('=').next().unwrap().to_string()
        })
        .collect()
}

#[test]
fn every_column_of_every_output_file_is_a_documented_field() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scenes.csv"), SCENES).unwrap();
    std::fs::write(dir.path().join("fit_data.csv"), FIT_DATA).unwrap();
    for run in RUNS {
        let (args, stdout) = match run.split_once(" > ") {
            Some((args, name)) => (args, Some(name)),
            None => (*run, None),
        };
        let out = Command::new(BIN)
            .args(args.split_whitespace())
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "gwimpact {args}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        if let Some(name) = stdout {
            std::fs::write(dir.path().join(name), &out.stdout).unwrap();
        }
    }
    // every CSV the main job and `validate` write is one of OUTPUTS
    for folder in ["job", "validation"] {
        for entry in std::fs::read_dir(dir.path().join(folder)).unwrap() {
            let name = format!("{folder}/{}", entry.unwrap().file_name().to_string_lossy());
            assert!(
                !name.ends_with(".csv") || OUTPUTS.iter().any(|o| o.made.contains(&name.as_str())),
                "{name} is not in the column dictionary (OUTPUTS)"
            );
        }
    }
    let declared: Vec<(&str, Vec<Field>)> = GROUPS.iter().map(|g| (g.title, fields(g))).collect();
    for o in OUTPUTS {
        for made in o.made {
            let text = std::fs::read_to_string(dir.path().join(made)).unwrap();
            let mut columns = header(&text).into_iter().peekable();
            for g in o.groups {
                if *g == AXES {
                    for param in axes(&text) {
                        assert_eq!(columns.next(), Some(param), "{made}: the map's axes");
                    }
                    continue;
                }
                let (_, fields) = declared.iter().find(|(t, _)| t == g).unwrap();
                for f in fields {
                    if columns.peek() == Some(&f.column) {
                        columns.next();
                    } else {
                        assert!(
                            f.optional,
                            "{made}: column `{}` of {g} missing (found {:?})",
                            f.column,
                            columns.peek()
                        );
                    }
                }
            }
            let rest: Vec<String> = columns.collect();
            assert!(
                rest.is_empty(),
                "{made}: columns {rest:?} are not documented fields of {:?}",
                o.groups
            );
        }
    }
}

/// Row structs that derive `Serialize` but are not written as rows of their
/// own, with the reason.
const NOT_ROWS: &[(&str, &str)] = &[(
    "Check",
    "a check's result; validation.csv writes it as ValidationRow",
)];

/// The `pub struct`s under `dir` that derive `Serialize`.
fn serialized_structs(dir: &Path, out: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            serialized_structs(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let src = std::fs::read_to_string(&path).unwrap();
            let mut derives = false;
            for line in src.lines().map(str::trim) {
                if line.starts_with("#[derive(") {
                    derives = line.contains("Serialize");
                } else if let Some(rest) = line.strip_prefix("pub struct ") {
                    if derives {
                        let name = rest.split(|c: char| !c.is_alphanumeric() && c != '_');
                        out.push(name.take(1).collect());
                    }
                    derives = false;
                } else if !line.starts_with("#[") && !line.starts_with("///") {
                    derives = false;
                }
            }
        }
    }
}

/// A new row type (a new command's CSV, say) fails here until it is a
/// group of the dictionary, and its files are in OUTPUTS.
#[test]
fn every_serialized_row_struct_is_in_the_dictionary() {
    let mut structs = Vec::new();
    serialized_structs(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut structs,
    );
    assert!(structs.iter().any(|s| s == "ImpactRow"), "{structs:?}");
    for name in structs {
        assert!(
            GROUPS.iter().any(|g| g.name == name) || NOT_ROWS.iter().any(|(n, _)| *n == name),
            "`{name}` derives Serialize but is not in the column dictionary (GROUPS in tests/columns.rs)"
        );
    }
}
