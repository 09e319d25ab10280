//! Every scene of `cases/extreme.csv` (impact speeds from 1e-5 to 10 m/s, stiff,
//! adhesion-free, 10x adhesion, tiny and huge start gaps, sigma, R and eps at
//! the ends of their physical ranges, sphere contact, heavy damping, limits)
//! must end as the file expects within a bounded number of steps, with every
//! output finite, 0 <= e <= 1, no energy created, and ODE = exact where the
//! exact solution applies.
//!
//! Tolerances: `--accuracy` promises |e - e_exact| <= DEFAULT_ACCURACY (1e-9) at
//! the default settings, for any scene the program accepts; these scenes hold
//! e to it against the exact solution and against e_energy, and h_min to it
//! relative to max(|h_min|, 1) (the largest |e - e_energy| is printed by
//! `--nocapture`). e <= 1 + DEFAULT_ACCURACY: a loss-free rebound ends at
//! e = 1 to within the same error.

use gwimpact::dynamics::scene::check_speed;
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::error::Param;
use gwimpact::output::rows::ImpactRow;
use gwimpact::{
    Contact, Outcome, Scene, SceneSpec, Surface, Terms, builtin_surfaces, exact, impact,
};

/// The integrator's step limit per stroke. The library's constant
/// (`dynamics::integrator::MAX_STEPS_PER_STROKE`) is private since the
/// reorganisation; this mirrors its value (see also "Need more than 200000
/// steps" in tests/simulate.rs).
const MAX_STEPS_PER_STROKE: u32 = 200_000;

struct Case {
    name: String,
    surface: Surface,
    spec: SceneSpec,
    velocity: f64,
    expect: String,
}

fn cases() -> Vec<Case> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/extreme.csv")).unwrap();
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let header = reader.headers().unwrap().clone();
    let surfaces = builtin_surfaces();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            let get = |c: &str| {
                r.get(header.iter().position(|h| h == c).unwrap())
                    .unwrap()
                    .trim()
                    .to_string()
            };
            let num = |c: &str| (!get(c).is_empty()).then(|| get(c).parse::<f64>().unwrap());
            let base = surfaces.iter().find(|s| s.name == get("surface")).unwrap();
            let surface = Surface {
                sigma: num("sigma").unwrap_or(base.sigma),
                r: num("R").unwrap_or(base.r),
                gamma: num("gamma").unwrap_or(base.gamma),
                eps: num("eps").unwrap_or(base.eps),
                ..base.clone()
            };
            let d = SceneSpec::default();
            let spec = SceneSpec {
                mass: num("mass").unwrap_or(d.mass),
                area: num("area").unwrap_or(d.area),
                start_gap: num("start_gap").unwrap_or(d.start_gap),
                contact: if get("contact") == "sphere" {
                    Contact::Sphere
                } else {
                    Contact::Gw
                },
                adhesion: get("adhesion") != "false",
                terms: Terms {
                    damping: num("damping"),
                    preload: num("preload"),
                    viscoelastic: None,
                },
                max_reversals: num("max_reversals").map_or(d.max_reversals, |v| v as u32),
                ..d
            };
            Case {
                name: get("name"),
                surface,
                spec,
                velocity: num("velocity").unwrap(),
                expect: get("expect"),
            }
        })
        .collect()
}

fn finite_row(row: &ImpactRow) -> bool {
    [
        row.velocity,
        row.e,
        row.e_energy,
        row.h_min,
        row.d_min,
        row.h_final,
        row.contact_time,
        row.peak_force,
        row.v_out,
        row.yield_fraction,
        row.yield_count,
    ]
    .iter()
    .chain(row.e_paper.iter())
    .all(|v| v.is_finite())
}

#[test]
fn every_extreme_scene_ends_as_expected_with_sound_outputs() {
    let cases = cases();
    assert!(cases.len() >= 20, "{} scenes", cases.len());
    let mut worst: f64 = 0.0;
    for c in cases {
        // The scene and its impact speed are validated together, before any run.
        let checked = Scene::new(&c.surface, &c.spec)
            .and_then(|s| check_speed(Param::Velocity, c.velocity).map(|_| s));
        let scene = match checked {
            Ok(s) => s,
            Err(e) => {
                assert_eq!(c.expect, "error", "{}: unexpected error {e}", c.name);
                let msg = e.to_string();
                assert!(
                    e.is_input_error() && !msg.contains('\n') && msg.contains('='),
                    "{}: unclear error {msg}",
                    c.name
                );
                continue;
            }
        };
        assert_ne!(c.expect, "error", "{}: expected an input error", c.name);
        let r = impact(&scene, c.velocity, None).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let row = ImpactRow::new(&scene, &r);
        eprintln!(
            "{:28} {:9} e={:.6} ee={:.6} hmin={:.3} rev={} steps={} ev={}",
            c.name,
            r.outcome.to_string(),
            r.e,
            r.e_energy,
            r.h_min,
            r.reversals,
            r.stats.n_steps,
            r.stats.n_eval
        );
        assert_eq!(r.outcome.to_string(), c.expect, "{}: {:?}", c.name, row);
        worst = worst.max(if scene.is_conservative_between_reversals() {
            (r.e - r.e_energy).abs()
        } else {
            0.0
        });
        assert!(finite_row(&row), "{}: non-finite output {row:?}", c.name);
        assert!(
            r.stats.n_steps <= u64::from(MAX_STEPS_PER_STROKE) * u64::from(r.reversals + 1),
            "{}: {} steps",
            c.name,
            r.stats.n_steps
        );
        assert!(
            r.stats.n_steps < 200_000,
            "{}: {} steps",
            c.name,
            r.stats.n_steps
        );
        assert!(
            (0.0..=1.0 + DEFAULT_ACCURACY).contains(&r.e),
            "{}: e = {}",
            c.name,
            r.e
        );
        assert!(
            (0.0..=1.0).contains(&r.e_energy),
            "{}: e_energy = {}",
            c.name,
            r.e_energy
        );
        assert_eq!(
            r.e > 0.0,
            r.outcome == Outcome::Rebound,
            "{}: e and outcome",
            c.name
        );
        // Energy never created: the rebound carries at most the stored-minus-lost work.
        if r.outcome == Outcome::Rebound {
            if scene.is_conservative_between_reversals() {
                assert!(
                    (r.e - r.e_energy).abs() <= DEFAULT_ACCURACY,
                    "{}: e {} e_energy {}",
                    c.name,
                    r.e,
                    r.e_energy
                );
            } else {
                assert!(
                    r.e <= r.e_energy + 1e-9,
                    "{}: damping must only take energy: {} > {}",
                    c.name,
                    r.e,
                    r.e_energy
                );
            }
        }
        if scene.is_conservative_between_reversals() {
            let x = exact(&scene, c.velocity).unwrap_or_else(|e| panic!("{}: {e}", c.name));
            assert_eq!(
                (r.outcome, r.reversals),
                (x.outcome, x.reversals),
                "{}: ODE vs exact",
                c.name
            );
            assert!(
                (r.e - x.e).abs() <= DEFAULT_ACCURACY,
                "{}: e {} vs exact {}",
                c.name,
                r.e,
                x.e
            );
            assert!(
                (r.h_min - x.h_min).abs() <= DEFAULT_ACCURACY * x.h_min.abs().max(1.0),
                "{}: h_min {} vs {}",
                c.name,
                r.h_min,
                x.h_min
            );
        }
        if c.name.contains("past_yield") {
            assert!(
                r.yield_check.is_significant(),
                "{}: must warn about yield",
                c.name
            );
        }
        if c.name.starts_with("gamma_zero") {
            assert!(
                (r.e - 1.0).abs() <= DEFAULT_ACCURACY,
                "{}: e = {}",
                c.name,
                r.e
            );
        }
    }
    eprintln!("largest |e - e_energy| over the conservative scenes: {worst:e}");
}
