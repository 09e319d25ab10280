//! The estimate of a heavily damped impact's cost (`dynamics::creep`) against
//! the evaluations the run takes, and the warning it gives.

use gwimpact::dynamics::creep::{WARN_EVALS, creep_cost, warning};
use gwimpact::{Scene, SceneSpec, Terms, builtin_surfaces, impact};

fn damped(c: f64) -> SceneSpec {
    SceneSpec {
        terms: Terms {
            damping: Some(c),
            preload: None,
            viscoelastic: None,
        },
        ..SceneSpec::default()
    }
}

/// Where the creep dominates (>= 1e5 evaluations measured, at 100 to 1000
/// N s/m on the three built-in surfaces), the estimate is 0.5 to 1.1 times
/// the count: it leaves out the steps of the free flight before the creep,
/// of the last approach to rest and those the accuracy shortens (measured
/// 0.64 to 0.99). Where the estimate is past the step limit of a stroke the
/// run fails, as the warning says; where it stays below 1e5 so does the run.
#[test]
fn the_creep_estimate_follows_the_measured_evaluations() {
    let mut checked = 0;
    for s in builtin_surfaces() {
        for c in [100.0, 300.0, 1000.0] {
            let scene = Scene::new(&s, &damped(c)).unwrap();
            for v in [0.01, 0.1, 1.0] {
                let (est, _) = creep_cost(&scene, v).unwrap();
                let what = format!("{} at {c} N s/m, {v} m/s: estimate {est:.0}", s.name);
                let warned = warning(&scene, &[v]);
                assert_eq!(warned.is_some(), est >= WARN_EVALS, "{what}");
                match impact(&scene, v, None) {
                    Ok(r) => {
                        let n = r.stats.n_eval as f64;
                        if n >= WARN_EVALS {
                            let ratio = est / n;
                            assert!((0.5..=1.1).contains(&ratio), "{what}, measured {n}");
                            checked += 1;
                        } else {
                            assert!(est < WARN_EVALS, "{what}, measured {n}");
                        }
                    }
                    Err(e) => {
                        assert!(
                            e.to_string().contains("Need more than 200000 steps"),
                            "{what}: {e}"
                        );
                        assert!(warned.unwrap().contains("the run fails"), "{what}");
                    }
                }
            }
        }
    }
    assert!(checked >= 9, "{checked} impacts past 1e5 evaluations");
}

/// No damper, or a light one, no estimate past the threshold and no warning.
#[test]
fn undamped_and_lightly_damped_scenes_draw_no_warning() {
    for s in builtin_surfaces() {
        let plain = Scene::new(&s, &SceneSpec::default()).unwrap();
        assert!(creep_cost(&plain, 0.1).is_none());
        assert!(warning(&plain, &[0.001, 0.1, 10.0]).is_none());
        let light = Scene::new(&s, &damped(1.0)).unwrap();
        assert!(
            warning(&light, &[0.001, 0.01, 0.1, 1.0, 10.0]).is_none(),
            "{}",
            s.name
        );
    }
}
