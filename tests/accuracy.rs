//! `--accuracy A` promises |e - e_exact| <= A. The promise rests on a
//! calibration (rtol = A / 1000, SolverSettings::for_accuracy); this checks it over 3
//! surfaces x 200 speeds from 0.3 v_c to 30 v_c, with a cluster just above
//! v_c where e ~ sqrt(v - v_c) is most sensitive, against the exact solution.

use gwimpact::studies::work_precision::calibration_speeds;
use gwimpact::{
    Engine, Outcome, Scene, SceneSpec, SolverSettings, builtin_surfaces, exact, impact, threshold,
};
use rayon::prelude::*;

fn worst_error(accuracy: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for s in builtin_surfaces() {
        let spec = SceneSpec {
            solver: SolverSettings::for_accuracy(accuracy).unwrap(),
            ..SceneSpec::default()
        };
        let scene = Scene::new(&s, &spec).unwrap();
        let v_c = threshold(&scene, 1e-3, 1.0, 1e-9, Engine::Exact)
            .unwrap()
            .v_crit;
        let errors: Vec<f64> = calibration_speeds(v_c)
            .par_iter()
            .map(|&v| {
                let (r, x) = (impact(&scene, v, None).unwrap(), exact(&scene, v).unwrap());
                assert_eq!(r.outcome, x.outcome, "{} at {v}", s.name);
                assert_eq!(r.reversals, x.reversals, "{} at {v}", s.name);
                if r.outcome == Outcome::Rebound {
                    (r.e - x.e).abs()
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
fn the_default_accuracy_holds_from_0_3_to_30_v_c() {
    let worst = worst_error(1e-9);
    eprintln!("accuracy 1e-9: worst |e - e_exact| = {worst:e}");
    assert!(worst <= 1e-9, "{worst:e}");
}

#[test]
fn looser_accuracies_hold_too() {
    for a in [1e-6, 1e-7, 1e-8] {
        let worst = worst_error(a);
        eprintln!("accuracy {a:e}: worst |e - e_exact| = {worst:e}");
        assert!(worst <= a, "accuracy {a:e}: {worst:e}");
    }
}
