//! The sticking threshold from the ODE against the exact energy solution.
//!
//! Both bisect on the outcome to rel_tol = 1e-6 from the same scan; their
//! brackets must overlap, so |v_c(ODE) - v_c(exact)| <= rel_tol v_c (each
//! midpoint is within rel_tol/2 of its own transition and the transitions
//! agree to the integrator's accuracy, ~1e-12 in energy).

mod common;
use gwimpact::studies::threshold::{Termination, find};
use gwimpact::{
    Engine, Outcome, Scene, SceneSpec, Surface, Terms, Threshold, builtin_surfaces, exact, impact,
    threshold,
};
use std::time::Duration;

const REL_TOL: f64 = 1e-6;

fn thresholds(surface: &Surface, spec: &SceneSpec) -> (Threshold, Threshold) {
    let scene = Scene::new(surface, spec).unwrap();
    let ode = threshold(&scene, 1e-3, 1.0, REL_TOL, Engine::Ode).unwrap();
    let ex = threshold(&scene, 1e-3, 1.0, REL_TOL, Engine::Exact).unwrap();
    (ode, ex)
}

#[test]
fn ode_threshold_matches_exact_threshold_for_all_surfaces() {
    for s in builtin_surfaces() {
        let (ode, ex) = thresholds(&s, &SceneSpec::default());
        assert_eq!(ode.termination, Termination::Converged);
        assert_eq!(ex.termination, Termination::Converged);
        assert!(
            (ode.v_crit - ex.v_crit).abs() <= REL_TOL * ex.v_crit,
            "{}: {} vs {}",
            s.name,
            ode.v_crit,
            ex.v_crit
        );
        assert!(ode.v_hi / ode.v_lo - 1.0 <= REL_TOL * 1.0001);
        // The defaults put v_c between 0.02 and 0.05 m/s for Table 1.
        assert!(
            ex.v_crit > 0.02 && ex.v_crit < 0.05,
            "{}: {}",
            s.name,
            ex.v_crit
        );
    }
}

#[test]
fn thresholds_agree_with_a_preload_where_the_slider_turns_just_past_the_start_gap() {
    // Regression: near threshold with a preload the slider passes h0 by ~1e-3 sigma
    // and would turn back inside one step; the crossing must still be caught.
    let s = &builtin_surfaces()[0];
    let spec = SceneSpec {
        terms: Terms {
            preload: Some(0.05),
            damping: None,
            viscoelastic: None,
        },
        ..SceneSpec::default()
    };
    let (ode, ex) = thresholds(s, &spec);
    assert!(
        (ode.v_crit - ex.v_crit).abs() <= REL_TOL * ex.v_crit,
        "{} vs {}",
        ode.v_crit,
        ex.v_crit
    );
}

#[test]
fn a_bracket_without_a_transition_says_so() {
    let s = &builtin_surfaces()[0];
    let scene = Scene::new(s, &SceneSpec::default()).unwrap();
    let rebounds = |v: f64| Ok(impact(&scene, v, None)?.outcome == Outcome::Rebound);
    let t = find(0.1, 1.0, REL_TOL, rebounds).unwrap();
    assert_eq!(t.termination, Termination::NoTransition { rebound: true });
    assert!(t.v_crit.is_nan());
    let t = find(1e-3, 0.01, REL_TOL, rebounds).unwrap();
    assert_eq!(t.termination, Termination::NoTransition { rebound: false });
    // A synthetic outcome with two changes is refused, not bisected.
    let t = find(1.0, 10.0, REL_TOL, |v| Ok(!(2.0..5.0).contains(&v))).unwrap();
    assert!(matches!(t.termination, Termination::MultipleTransitions(ref c) if c.len() == 2));
    let t = find(1.0, 10.0, REL_TOL, |v| Ok(v < 3.0)).unwrap();
    assert!(matches!(t.termination, Termination::Inverted(..)));
}

/// The potentials are built on first use; parallel tasks that all ask for them
/// at once (a threshold scan) must neither deadlock nor disagree. (With
/// `OnceLock::get_or_init` this hung: the build's own rayon tasks let a waiting
/// worker be handed another request for the same cell.) A watchdog bounds it
/// (~0.1 s): a deadlock fails the test.
#[test]
fn first_use_of_the_potentials_from_parallel_tasks_neither_deadlocks_nor_differs() {
    use rayon::prelude::*;
    common::within(
        Duration::from_secs(60),
        "potentials from rayon tasks",
        || {
            let s = &builtin_surfaces()[0];
            let speeds: Vec<f64> = (0..32).map(|k| 0.02 + 0.001 * k as f64).collect();
            let reference: Vec<f64> = {
                let scene = Scene::new(s, &SceneSpec::default()).unwrap();
                speeds
                    .iter()
                    .map(|&v| exact(&scene, v).unwrap().e)
                    .collect()
            };
            for _ in 0..10 {
                let scene = Scene::new(s, &SceneSpec::default()).unwrap();
                let e: Vec<f64> = speeds
                    .par_iter()
                    .map(|&v| exact(&scene, v).unwrap().e)
                    .collect();
                assert_eq!(e, reference);
            }
        },
    );
}

/// The sphere's time scale is ~3e4 times the ensemble's: with a time limit in
/// seconds fixed for the ensemble, slow rebounds just above its v_c were
/// called captured and the threshold came out too high (7.29277e-5 m/s for
/// supersmooth). Limits follow t_s now; the ODE and exact thresholds agree,
/// and the search says converged only when its lower end stuck rather than
/// ran into a limit.
///
/// Reference: v_c = 7.29254662266979e-5 m/s from the sphere's closed-form
/// potentials in mpmath (tests/data/sphere_threshold.py: the root of
/// E_unload(h_min) = E_unload(h0), no time stepping and no code of
/// gwimpact's); it must lie in both final brackets.
#[test]
fn sphere_threshold_matches_the_closed_form_reference_at_the_defaults() {
    const V_C: f64 = 7.29254662266979e-5;
    let s = builtin_surfaces()
        .into_iter()
        .find(|s| s.name == "supersmooth")
        .unwrap();
    let spec = SceneSpec {
        contact: gwimpact::Contact::Sphere,
        ..SceneSpec::default()
    };
    let scene = Scene::new(&s, &spec).unwrap();
    let ode = threshold(&scene, 1e-6, 1e-2, REL_TOL, Engine::Ode).unwrap();
    let ex = threshold(&scene, 1e-6, 1e-2, REL_TOL, Engine::Exact).unwrap();
    for t in [&ode, &ex] {
        assert_eq!(t.termination, Termination::Converged);
        assert!(t.v_lo < V_C && V_C < t.v_hi, "{t:?}");
    }
    // just above v_c the sphere rebounds (it used to be called captured)
    let r = impact(&scene, V_C * (1.0 + 1e-5), None).unwrap();
    assert_eq!(r.outcome, Outcome::Rebound);
}

/// A bracket end decided by a limit is not a threshold: with a time limit too
/// short for the slow escape just above v_c, the search says so.
#[test]
fn a_bracket_end_captured_by_a_limit_is_not_converged() {
    let s = &builtin_surfaces()[0];
    let spec = SceneSpec {
        max_time: Some(1e-6),
        ..SceneSpec::default()
    };
    let scene = Scene::new(s, &spec).unwrap();
    let t = threshold(&scene, 0.015, 1.0, REL_TOL, Engine::Ode).unwrap();
    assert!(
        matches!(
            t.termination,
            Termination::LowerEndCaptured(gwimpact::Limit::Time)
        ),
        "{:?}",
        t.termination
    );
}

/// A monitor that counts the impacts it sees.
#[derive(Default)]
struct Count(std::sync::atomic::AtomicU64);

impl gwimpact::studies::Monitor for Count {
    fn step(&self) {
        self.0.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }
}

/// The progress total of a search, `impacts(lo, hi, rel_tol)`, is the number
/// of impacts a converging search simulates (its `iterations`), and the
/// monitor sees each of them once.
#[test]
fn a_converging_search_simulates_the_impacts_its_progress_total_counts() {
    use gwimpact::studies::threshold::{impacts, threshold_by};
    let scene = Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap();
    for (lo, hi, rel_tol) in [(1e-3, 1.0, 1e-6), (1e-2, 0.1, 1e-3), (1e-4, 10.0, 1e-9)] {
        let count = Count::default();
        let t = threshold_by(&scene, lo, hi, rel_tol, Engine::Exact, &count).unwrap();
        assert_eq!(t.termination, Termination::Converged);
        let seen = count.0.load(std::sync::atomic::Ordering::Relaxed);
        assert_eq!(seen, t.iterations as u64, "[{lo}, {hi}] to {rel_tol}");
        assert_eq!(impacts(lo, hi, rel_tol), seen, "[{lo}, {hi}] to {rel_tol}");
    }
}
