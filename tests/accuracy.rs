//! `--accuracy A` promises |e - e_ref| <= A at every speed the program
//! accepts. The promise rests on a calibration (rtol = A / ACCURACY_PER_RTOL,
//! SolverSettings::for_accuracy); this checks it on every family of scenes it
//! was made on, against a reference the integrator does not share:
//!
//! - the elastic ensemble and sphere, and the preloaded ensemble: the exact
//!   energy solution, at [`calibration_speeds`] (150 speeds from 0.3 v_c to
//!   1000 m/s and 50 just above v_c, where e ~ sqrt(v - v_c) is most
//!   sensitive), on the 3 surfaces of Table 1;
//! - the damped ensemble (no energy solution): Dop853 at rtol 1e-14, the
//!   same speeds;
//! - the Thornton and Kogut-Etsion spheres: the exact solution, the same
//!   speeds up to 100 m/s;
//! - the Kogut-Etsion ensemble on the 5 nm surface of `cases/rough.csv`
//!   (summits yield from 0.1 m/s): the exact solution, 40 speeds from 0.01
//!   to 10 m/s.
//!
//! Outcomes and reversal counts must agree with the reference's too.

use gwimpact::dynamics::solver::BEST_ACCURACY;
use gwimpact::model::summit::Asperity;
use gwimpact::studies::work_precision::calibration_speeds;
use gwimpact::{
    Contact, Engine, Outcome, Scene, SceneSpec, SolverSettings, Surface, Terms, builtin_surfaces,
    exact, impact, load_surfaces, threshold, velocities,
};
use rayon::prelude::*;

/// A family of scenes: its surfaces, its scene (at a solver) and its speeds.
/// Its reference is the exact solution, or a tight ODE run for a damped
/// scene, which has none.
struct Family {
    name: &'static str,
    surfaces: Vec<Surface>,
    spec: SceneSpec,
    speeds: Speeds,
}

/// Where a family is run.
enum Speeds {
    /// [`calibration_speeds`] around the scene's v_c, up to v_max [m/s]
    AroundVc(f64),
    /// `n` geometric speeds from `lo` to `hi` [m/s]
    Geometric(f64, f64, usize),
}

impl Speeds {
    fn of(&self, surface: &Surface, spec: &SceneSpec) -> Vec<f64> {
        match *self {
            Speeds::AroundVc(v_max) => around_v_c(surface, spec, v_max),
            Speeds::Geometric(lo, hi, n) => velocities(lo, hi, n, true).unwrap(),
        }
    }
}

/// [`calibration_speeds`] up to `v_max`, around the exact v_c of the scene
/// without its damper (the damper moves v_c little).
fn around_v_c(surface: &Surface, spec: &SceneSpec, v_max: f64) -> Vec<f64> {
    let conservative = SceneSpec {
        terms: Terms {
            damping: None,
            ..spec.terms
        },
        ..spec.clone()
    };
    let scene = Scene::new(surface, &conservative).unwrap();
    // (the sphere's v_c is ~8e-5 m/s, the ensemble's 3e-2)
    let v_c = threshold(&scene, 1e-7, 10.0, 1e-9, Engine::Exact)
        .unwrap()
        .v_crit;
    assert!(v_c.is_finite(), "{}: no threshold", surface.name);
    let mut speeds = calibration_speeds(v_c);
    speeds.retain(|&v| v <= v_max);
    assert!(
        speeds.len() > 150,
        "{}: {} speeds",
        surface.name,
        speeds.len()
    );
    speeds
}

fn families() -> Vec<Family> {
    let table1 = builtin_surfaces();
    let rough = load_surfaces(Some(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/rough.csv"
    ))))
    .unwrap();
    let base = SceneSpec::default();
    let family = |name, spec, v_max| Family {
        name,
        surfaces: table1.clone(),
        spec,
        speeds: Speeds::AroundVc(v_max),
    };
    let sphere = |asperity| SceneSpec {
        contact: Contact::Sphere,
        asperity,
        ..base.clone()
    };
    let terms = |preload, damping| SceneSpec {
        terms: Terms {
            preload,
            damping,
            viscoelastic: None,
        },
        ..base.clone()
    };
    vec![
        family("elastic GW", base.clone(), 1e3),
        family("elastic sphere", sphere(Asperity::Elastic), 1e3),
        family("preload 0.01 N", terms(Some(1e-2), None), 1e3),
        family("damping 1 N s/m", terms(None, Some(1.0)), 1e3),
        family("Thornton sphere", sphere(Asperity::Thornton), 100.0),
        family("Kogut-Etsion sphere", sphere(Asperity::KogutEtsion), 100.0),
        Family {
            name: "Kogut-Etsion GW, 5 nm",
            surfaces: rough,
            spec: SceneSpec {
                asperity: Asperity::KogutEtsion,
                start_gap: 4e-8,
                ..base.clone()
            },
            speeds: Speeds::Geometric(0.01, 10.0, 40),
        },
    ]
}

/// The largest |e - e_ref| of `family` at `accuracy`, over its surfaces and
/// speeds; panics where the outcome or the reversal count differs.
fn worst_error(family: &Family, accuracy: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for s in &family.surfaces {
        let spec = SceneSpec {
            solver: SolverSettings::for_accuracy(accuracy).unwrap(),
            ..family.spec.clone()
        };
        let scene = Scene::new(s, &spec).unwrap();
        let tight = scene
            .with_solver(SolverSettings {
                rtol: 1e-14,
                atol: 1e-16,
                ..spec.solver
            })
            .unwrap();
        let exact_reference = spec.terms.damping.is_none();
        let errors: Vec<f64> = family
            .speeds
            .of(s, &spec)
            .par_iter()
            .map(|&v| {
                let r = impact(&scene, v, None).unwrap();
                let (outcome, reversals, e) = if exact_reference {
                    let x = exact(&scene, v).unwrap();
                    (x.outcome, x.reversals, x.e)
                } else {
                    let x = impact(&tight, v, None).unwrap();
                    (x.outcome, x.reversals, x.e)
                };
                let at = format!("{} on {} at {v} m/s", family.name, s.name);
                assert_eq!(r.outcome, outcome, "{at}");
                assert_eq!(r.reversals, reversals, "{at}");
                if r.outcome == Outcome::Rebound {
                    (r.e - e).abs()
                } else {
                    0.0
                }
            })
            .collect();
        worst = errors.iter().fold(worst, |a, &b| a.max(b));
    }
    worst
}

#[test]
fn the_default_accuracy_holds_on_every_family_at_every_speed() {
    for family in families() {
        let worst = worst_error(&family, 1e-9);
        eprintln!(
            "{}: accuracy 1e-9: worst |e - e_ref| = {worst:e}",
            family.name
        );
        assert!(worst <= 1e-9, "{}: {worst:e}", family.name);
    }
}

#[test]
fn looser_and_the_best_accuracies_hold_too() {
    for family in families() {
        for a in [1e-6, 1e-8, BEST_ACCURACY] {
            let worst = worst_error(&family, a);
            eprintln!(
                "{}: accuracy {a:e}: worst |e - e_ref| = {worst:e}",
                family.name
            );
            assert!(worst <= a, "{} at accuracy {a:e}: {worst:e}", family.name);
        }
    }
}
