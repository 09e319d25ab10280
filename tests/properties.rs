//! Property tests.
//!
//! (a) Random physically sensible surfaces and scenes through
//!     `gwimpact::impact`: no panic, no error, every output finite,
//!     0 <= e <= 1 + 1e-9, 0 <= e_energy <= 1, outcome consistent with e, and
//!     no energy created: the ODE agrees with the exact energy solution in
//!     outcome and reversal count, and in e to the accuracy `--accuracy` promises
//!     by default (DEFAULT_ACCURACY, 1e-9; measured over 2000 such scenes: at
//!     most 2.6e-10, median 2.4e-13).
//! (b) Random bytes and mutated CSV text through both CSV loaders: `Ok` or a
//!     one-line `Err`, never a panic; what is accepted is what the text says
//!     (read again by a plain reader of the test's own) and physically sensible.

mod common;
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::input::scenes::{BUILTIN_SCENES, parse_scenes};
use gwimpact::input::surfaces::{BUILTIN_SURFACES, parse_surfaces};
use gwimpact::output::rows::ImpactRow;
use gwimpact::{Contact, Outcome, Scene, SceneSpec, Surface, exact, impact};
use proptest::prelude::*;

/// A value spread evenly in log10 between `lo` and `hi`.
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|x| 10f64.powf(x))
}

/// Surfaces in the ranges of real head-disk interfaces (Table 1 sits inside).
fn surface() -> impl Strategy<Value = Surface> {
    (
        log_uniform(1e12, 1e14),                       // eta [1/m^2]
        log_uniform(1e-6, 50e-6),                      // R [m]
        log_uniform(0.1e-9, 3e-9),                     // sigma [m]
        prop_oneof![1 => Just(0.0), 3 => 0.0..0.5f64], // gamma [N/m], 0 included
        log_uniform(1e10, 5e11),                       // K [Pa]
        0.2e-9..0.6e-9f64,                             // eps [m]
    )
        .prop_map(|(eta, r, sigma, gamma, k, eps)| Surface {
            name: "random".into(),
            eta,
            r,
            sigma,
            gamma,
            k,
            y: 2.5e9,
            eps,
            t: 1e-9,
            nu: 0.3,
        })
}

/// A surface, a scene on it and an impact speed: h0 = start gap / sigma in [8, 60].
fn scene() -> impl Strategy<Value = (Surface, SceneSpec, f64)> {
    (
        surface(),
        log_uniform(1e-7, 1e-4), // mass [kg]
        log_uniform(1e-9, 1e-7), // area [m^2]
        log_uniform(1e-3, 3.0),  // velocity [m/s]
        8.0..60.0f64,            // h0 [sigma]
    )
        .prop_map(|(s, mass, area, velocity, h0)| {
            let spec = SceneSpec {
                mass,
                area,
                start_gap: h0 * s.sigma,
                contact: Contact::Gw,
                ..SceneSpec::default()
            };
            (s, spec, velocity)
        })
}

proptest! {
    // Each case builds the force tables (~30 ms): a modest number of cases.
    #![proptest_config(common::proptest_config(48))]

    #[test]
    fn random_impacts_are_finite_bounded_and_match_the_exact_solution((surface, spec, velocity) in scene()) {
        let scene = Scene::new(&surface, &spec).expect("a sensible scene is valid");
        let r = impact(&scene, velocity, None)
            .unwrap_or_else(|e| panic!("impact failed on {surface:?} {spec:?} v = {velocity}: {e}"));

        // Every output field finite.
        let row = ImpactRow::new(&scene, &r);
        let fields = [
            ("velocity", row.velocity), ("e", row.e), ("e_energy", row.e_energy),
            ("e_paper", row.e_paper.unwrap_or(0.0)), ("h_min", row.h_min), ("d_min", row.d_min),
            ("h_final", row.h_final), ("contact_time", row.contact_time), ("peak_force", row.peak_force),
            ("v_out", row.v_out), ("yield_fraction", row.yield_fraction), ("yield_count", row.yield_count),
            ("time", r.time), ("delta_c", r.yield_check.delta_c),
        ];
        for (name, v) in fields {
            prop_assert!(v.is_finite(), "{} = {} on {:?} {:?} v = {}", name, v, surface, spec, velocity);
        }

        // e is V_out / V_in of an energy-conserving (or -losing) stroke pair: at
        // most 1, up to the accuracy `--accuracy` promises (a rebound with no
        // loss, gamma = 0, ends at e = 1 to within it).
        prop_assert!(r.e >= 0.0 && r.e <= 1.0 + DEFAULT_ACCURACY, "e = {}", r.e);
        prop_assert!(r.e_energy >= 0.0 && r.e_energy <= 1.0, "e_energy = {}", r.e_energy);
        if r.outcome == Outcome::Rebound {
            prop_assert!(r.e > 0.0, "rebound with e = {}", r.e);
        } else {
            prop_assert!(r.e == 0.0, "{} with e = {}", r.outcome, r.e);
        }

        // No energy created: the exact energy solution of the same force law.
        let x = exact(&scene, velocity)
            .unwrap_or_else(|e| panic!("exact failed on {surface:?} {spec:?} v = {velocity}: {e}"));
        prop_assert!(x.e >= 0.0 && x.e <= 1.0 + 1e-12, "e_exact = {}", x.e);
        prop_assert_eq!(
            r.outcome, x.outcome,
            "ODE {} (e = {}), exact {} (e = {}) on {:?} {:?} v = {}", r.outcome, r.e, x.outcome, x.e, surface, spec, velocity
        );
        prop_assert_eq!(r.reversals, x.reversals, "reversals on {:?} {:?} v = {}", surface, spec, velocity);
        prop_assert!((r.e - x.e).abs() <= DEFAULT_ACCURACY, "e = {}, e_exact = {}", r.e, x.e);
    }
}

/// Text pieces the mutations insert: separators, quotes, comments and numbers
/// that are odd, huge, negative or not numbers.
const TOKENS: &[&str] = &[
    ",",
    "\n",
    "\r\n",
    "\"",
    "#",
    ";",
    " ",
    "",
    "0",
    "-1",
    "1e300",
    "-1e300",
    "1e-300",
    "NaN",
    "inf",
    "-inf",
    "abc",
    "1.5",
    "1e9",
    "4294967296",
    "18446744073709551616",
    "true",
    "false",
    "sphere",
    "rk4",
    "all",
    "a/b",
    "smooth",
    "\u{feff}",
    "é",
    "\0",
    "name",
    "points",
    "v_min",
    "sigma",
];

/// The CSV texts the mutations start from.
fn base_texts() -> Vec<String> {
    let all_columns = "name,surface,mass,area,start_gap,v_min,v_max,points,log,contact,adhesion,damping,preload,solver,rtol,atol,max_reversals,max_time\n\
                       s1,smooth,1.6e-6,1e-8,6.5e-9,0.003,3,20,true,gw,true,2e-3,0.05,rk4,1e-8,1e-10,100,1e-3\n";
    vec![
        BUILTIN_SURFACES.to_string(),
        BUILTIN_SCENES.to_string(),
        all_columns.to_string(),
    ]
}

#[derive(Debug, Clone)]
enum Mutation {
    Delete(usize),
    Insert(usize, usize),
    /// replace the cell around a position with a token
    Cell(usize, usize),
    DuplicateLine(usize),
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::Delete),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(i, t)| Mutation::Insert(i, t)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(i, t)| Mutation::Cell(i, t)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        any::<usize>().prop_map(Mutation::Truncate),
    ]
}

/// The largest char boundary of `s` at or below `i % (len + 1)`.
fn boundary(s: &str, i: usize) -> usize {
    let mut i = i % (s.len() + 1);
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &mut String, m: &Mutation) {
    match *m {
        Mutation::Delete(i) => {
            let i = boundary(text, i);
            if i < text.len() {
                text.remove(i);
            }
        }
        Mutation::Insert(i, t) => {
            let i = boundary(text, i);
            text.insert_str(i, TOKENS[t]);
        }
        Mutation::Cell(i, t) => {
            let i = boundary(text, i);
            let start = text[..i].rfind([',', '\n']).map_or(0, |p| p + 1);
            let end = text[i..].find([',', '\n']).map_or(text.len(), |p| i + p);
            text.replace_range(start..end, TOKENS[t]);
        }
        Mutation::DuplicateLine(i) => {
            let lines: Vec<&str> = text.split_inclusive('\n').collect();
            if !lines.is_empty() {
                let k = i % lines.len();
                let mut out: String = lines[..=k].concat();
                out.push_str(lines[k]);
                out.push_str(&lines[k + 1..].concat());
                *text = out;
            }
        }
        Mutation::Truncate(i) => {
            let i = boundary(text, i);
            text.truncate(i);
        }
    }
}

/// A data row as the plain reader sees it: its line (from 1) and its cells.
type PlainRow = (u64, Vec<String>);

/// The data rows of a CSV text as a plain reader of its own sees them, when
/// the text is simple enough for one (no quotes, CR, BOM or NUL): the header's
/// cells and each data row's line (from 1) and cells, split on ',' and
/// trimmed; lines that are empty or start with '#' are skipped. `None` for a
/// text it does not read.
fn plain_rows(text: &str) -> Option<(Vec<String>, Vec<PlainRow>)> {
    if text.contains(['"', '\r', '\u{feff}', '\0']) {
        return None;
    }
    let cells = |l: &str| -> Vec<String> {
        l.split(',')
            .map(|c| {
                c.trim_matches(|x: char| x.is_ascii_whitespace())
                    .to_string()
            })
            .collect()
    };
    let mut lines = text
        .split('\n')
        .enumerate()
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let header = cells(lines.next()?.1);
    let rows = lines.map(|(i, l)| (i as u64 + 1, cells(l))).collect();
    Some((header, rows))
}

/// The cell of `column` in a plain row (`None` when the header lacks it).
fn plain_cell<'a>(header: &[String], row: &'a [String], column: &str) -> Option<&'a str> {
    let i = header.iter().position(|h| h == column)?;
    row.get(i).map(String::as_str)
}

/// An error: one line, naming the file.
fn check_error(e: &gwimpact::Error, file: &str) -> Result<(), TestCaseError> {
    let msg = e.to_string();
    prop_assert!(
        !msg.contains('\n') && !msg.contains('\r'),
        "multi-line error {:?}",
        msg
    );
    prop_assert!(
        msg.starts_with(file),
        "error does not name the file: {:?}",
        msg
    );
    Ok(())
}

/// Both loaders on `text`: no panic (a panic fails the test), errors on one
/// line naming the file, and what is accepted is what the text says: every
/// accepted row is a data row of the plain reader ([`plain_rows`]), at its
/// line, with every value read from its own cell, and physically sensible
/// (MODEL.md section 1: positive inputs, gamma and t >= 0, sigma and eps below
/// R; a scene's speeds 0 < v_min < v_max, at least one point).
fn check_loaders(text: &str) -> Result<(), TestCaseError> {
    let plain = plain_rows(text);
    match parse_surfaces("f.csv", text) {
        Ok(surfaces) => {
            prop_assert!(!surfaces.is_empty());
            for s in &surfaces {
                let raw = [s.eta, s.r, s.sigma, s.k, s.y, s.eps];
                prop_assert!(raw.iter().all(|v| v.is_finite() && *v > 0.0), "{:?}", s);
                prop_assert!(
                    s.gamma >= 0.0 && s.t >= 0.0 && (0.0..=0.5).contains(&s.nu),
                    "{:?}",
                    s
                );
                prop_assert!(s.sigma < s.r && s.eps < s.r, "{:?}", s);
            }
            if let Some((header, rows)) = &plain {
                prop_assert_eq!(rows.len(), surfaces.len(), "rows of {:?}", text);
                for (s, (_, row)) in surfaces.iter().zip(rows) {
                    let cell = |c: &str| plain_cell(header, row, c);
                    prop_assert_eq!(Some(s.name.as_str()), cell("name"));
                    for (column, v) in [
                        ("eta", s.eta),
                        ("R", s.r),
                        ("sigma", s.sigma),
                        ("gamma", s.gamma),
                        ("K", s.k),
                        ("Y", s.y),
                        ("eps", s.eps),
                    ] {
                        let read: Option<f64> = cell(column).and_then(|c| c.parse().ok());
                        prop_assert_eq!(read, Some(v), "{} of {:?}", column, text);
                    }
                    // the optional columns: absent or empty, their defaults
                    for (column, v, default) in [("t", s.t, 0.0), ("nu", s.nu, 0.3)] {
                        let read = cell(column)
                            .filter(|c| !c.is_empty())
                            .map_or(Some(default), |c| c.parse().ok());
                        prop_assert_eq!(read, Some(v), "{} of {:?}", column, text);
                    }
                }
            }
        }
        Err(e) => check_error(&e, "f.csv")?,
    }
    match parse_scenes("s.csv", text) {
        Ok(scenes) => {
            prop_assert!(!scenes.is_empty());
            for r in &scenes {
                prop_assert!(r.points >= 1, "points = {}", r.points);
                prop_assert!(
                    r.v_min > 0.0 && r.v_min < r.v_max && r.v_max.is_finite(),
                    "{:?}",
                    r
                );
                prop_assert!(
                    !r.name.is_empty() && !r.name.contains(['/', '\\', '\n']),
                    "name {:?}",
                    r.name
                );
            }
            if let Some((header, rows)) = &plain {
                prop_assert_eq!(rows.len(), scenes.len(), "rows of {:?}", text);
                for (r, (line, row)) in scenes.iter().zip(rows) {
                    let cell = |c: &str| plain_cell(header, row, c);
                    prop_assert_eq!(r.line, *line, "line of {:?}", r);
                    prop_assert_eq!(Some(r.name.as_str()), cell("name"));
                    prop_assert_eq!(Some(r.surface.as_str()), cell("surface"));
                    let number = |c: &str| cell(c).and_then(|t| t.parse::<f64>().ok());
                    prop_assert_eq!(number("v_min"), Some(r.v_min));
                    prop_assert_eq!(number("v_max"), Some(r.v_max));
                    prop_assert_eq!(number("points"), Some(r.points as f64));
                    if let Some(m) = cell("mass").filter(|c| !c.is_empty()) {
                        prop_assert_eq!(m.parse::<f64>().ok(), Some(r.spec.mass));
                    }
                }
            }
        }
        Err(e) => check_error(&e, "s.csv")?,
    }
    Ok(())
}

proptest! {
    #![proptest_config(common::proptest_config(2000))]

    #[test]
    fn loaders_never_panic_on_random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_loaders(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn loaders_never_panic_on_random_csv_like_text(
        base in 0..3usize,
        mutations in proptest::collection::vec(mutation(), 0..12),
    ) {
        let mut text = base_texts()[base].clone();
        for m in &mutations {
            apply(&mut text, m);
        }
        check_loaders(&text)?;
    }

    #[test]
    fn loaders_never_panic_on_random_token_tables(
        header in proptest::collection::vec(0..TOKENS.len(), 0..20),
        rows in proptest::collection::vec(proptest::collection::vec(0..TOKENS.len(), 0..20), 0..4),
        which_header in 0..3usize,
    ) {
        let mut text = match which_header {
            0 => "name,eta,R,sigma,gamma,K,Y,eps,t\n".to_string(),
            1 => "name,surface,v_min,v_max,points,mass,start_gap,solver,max_reversals\n".to_string(),
            _ => header.iter().map(|&t| TOKENS[t]).collect::<Vec<_>>().join(",") + "\n",
        };
        for row in &rows {
            text.push_str(&row.iter().map(|&t| TOKENS[t]).collect::<Vec<_>>().join(","));
            text.push('\n');
        }
        check_loaders(&text)?;
    }
}
