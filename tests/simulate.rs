//! The impact simulator against the exact energy solution, the energy-ratio COR
//! and the closed-form limits of MODEL.md section 10.
//!
//! Tolerances: `--accuracy` promises |e - e_exact| <= DEFAULT_ACCURACY (1e-9) at
//! the default settings, and the tests hold e to it, against the exact solution
//! and against e_energy (which differs from e_exact only by the effect of the
//! ODE's own h_min, measured below 1e-10); h_min and h_final are held to the
//! same number relative to max(|h|, 1) (measured: at most 3.5e-11 over 3
//! surfaces x 400 speeds from 1e-3 to 10 m/s). The exact solution is accurate
//! to its tables, ~1e-14.

use approx::assert_relative_eq;
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::dynamics::{TraceKind, TracePoint};
use gwimpact::error::{Naming, Param};
use gwimpact::output::csv_bytes;
use gwimpact::output::rows::trace_rows;
use gwimpact::{
    Contact, Error, Impact, Limit, Method, Outcome, Scene, SceneSpec, SolverSettings, Surface,
    builtin_surfaces, exact, impact,
};

fn run(scene: &Scene, v: f64) -> Impact {
    impact(scene, v, None).unwrap()
}

fn default_scene(surface: &Surface) -> Scene {
    Scene::new(surface, &SceneSpec::default()).unwrap()
}

/// Thresholds of the three surfaces with the defaults, from the exact solution.
fn exact_threshold(surface: &Surface) -> f64 {
    let scene = default_scene(surface);
    let t = gwimpact::studies::threshold::find(1e-3, 1.0, 1e-9, |v| {
        Ok(exact(&scene, v)?.outcome == Outcome::Rebound)
    })
    .unwrap();
    t.v_crit
}

#[test]
fn velocity_ratio_matches_energy_ratio_on_rebounds() {
    for s in builtin_surfaces() {
        let scene = default_scene(&s);
        let mut rebounds = 0;
        for v in [0.035, 0.04, 0.05, 0.07, 0.1, 0.2, 0.5, 1.0, 2.0] {
            let r = run(&scene, v);
            if r.outcome == Outcome::Rebound {
                rebounds += 1;
                assert!(
                    (r.e - r.e_energy).abs() <= DEFAULT_ACCURACY,
                    "{} v = {v}: e = {} e_energy = {}",
                    s.name,
                    r.e,
                    r.e_energy
                );
                assert!(r.e > 0.0 && r.e < 1.0);
            }
        }
        assert!(rebounds >= 8, "{}: {rebounds} rebounds", s.name);
    }
}

#[test]
fn ode_agrees_with_the_exact_solution_on_rebounds_near_threshold_and_stuck_cases() {
    for s in builtin_surfaces() {
        let vc = exact_threshold(&s);
        let scene = default_scene(&s);
        let speeds = [
            0.002,
            0.01,
            0.02,
            0.03,
            vc * 0.99,
            vc * 1.001,
            vc * 1.01,
            0.05,
            0.1,
            0.3,
            1.0,
        ];
        let mut multi_reversal_stuck = 0;
        for v in speeds {
            let r = run(&scene, v);
            let x = exact(&scene, v).unwrap();
            assert_eq!(r.outcome, x.outcome, "{} v = {v}", s.name);
            assert_eq!(r.reversals, x.reversals, "{} v = {v}", s.name);
            assert!(
                (r.e - x.e).abs() <= DEFAULT_ACCURACY,
                "{} v = {v}: {} vs {}",
                s.name,
                r.e,
                x.e
            );
            assert!(
                (r.h_min - x.h_min).abs() <= DEFAULT_ACCURACY * x.h_min.abs().max(1.0),
                "{} v = {v}: h_min",
                s.name
            );
            assert!(
                (r.h_final - x.h_final).abs() <= DEFAULT_ACCURACY * x.h_final.abs().max(1.0),
                "{} v = {v}: h_final",
                s.name
            );
            if r.outcome == Outcome::Stuck && r.reversals >= 3 {
                multi_reversal_stuck += 1;
            }
        }
        assert!(
            multi_reversal_stuck >= 3,
            "{}: stuck cases with several reversals: {multi_reversal_stuck}",
            s.name
        );
        // Just above the threshold the slider rebounds slowly; just below it does not.
        let above = run(&scene, vc * 1.001);
        let below = run(&scene, vc * 0.99);
        assert_eq!(above.outcome, Outcome::Rebound, "{}", s.name);
        assert_ne!(below.outcome, Outcome::Rebound, "{}", s.name);
    }
}

#[test]
fn e_rises_like_the_square_root_of_the_excess_speed_above_threshold() {
    // e^2 ~ C (v - v_c): doubling the excess doubles e^2 to within the curvature, O(excess).
    let s = &builtin_surfaces()[0];
    let vc = exact_threshold(s);
    let scene = default_scene(s);
    let e2 = |x: f64| run(&scene, vc * (1.0 + x)).e.powi(2);
    let ratio = e2(2e-4) / e2(1e-4);
    assert!((ratio - 2.0).abs() < 0.01, "e^2 ratio {ratio}");
}

#[test]
fn smooth_sphere_reproduces_hertz_compression_and_contact_time() {
    for s in builtin_surfaces() {
        let spec = SceneSpec {
            contact: Contact::Sphere,
            adhesion: false,
            ..SceneSpec::default()
        };
        let scene = Scene::new(&s, &spec).unwrap();
        for v in [0.01, 0.1, 1.0] {
            let r = run(&scene, v);
            let delta_max = (5.0 * scene.spec().mass * v * v / (4.0 * s.k * s.r.sqrt())).powf(0.4);
            // MODEL.md section 10: 2 integral_0^1 (1 - x^2.5)^-1/2 dx = 2.943275 (to its 7 digits)
            let t_contact = 2.943275 * delta_max / v;
            assert_eq!(r.outcome, Outcome::Rebound);
            assert_relative_eq!(-r.d_min, delta_max, max_relative = 1e-6);
            assert_relative_eq!(r.contact_time, t_contact, max_relative = 1e-6);
            // Steps are cut at first touch (the Hertz force is only C^1 there), so the
            // integrator's accuracy holds: 1e-9 leaves an order of margin over what is seen.
            assert!((r.e - 1.0).abs() < 1e-9, "{} v = {v}: e = {}", s.name, r.e);
        }
    }
}

#[test]
fn no_adhesion_gives_e_one() {
    for s in builtin_surfaces() {
        let gamma0 = s.without_adhesion();
        let scene = default_scene(&gamma0);
        for v in [1e-3, 0.01, 0.1, 1.0] {
            let r = run(&scene, v);
            assert_eq!(r.outcome, Outcome::Rebound);
            assert!((r.e - 1.0).abs() < 1e-9, "{} v = {v}: e = {}", s.name, r.e);
            assert!((r.e_energy - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn capture_by_reversal_or_time_limit_is_reported_as_captured() {
    let s = &builtin_surfaces()[0];
    let spec = SceneSpec {
        max_reversals: 2,
        ..SceneSpec::default()
    };
    let r = run(&Scene::new(s, &spec).unwrap(), 0.03);
    assert_eq!(r.outcome, Outcome::Captured);
    assert_eq!(r.reversals, 2);
    // 0.03 m/s sticks after 4 reversals; stopped at 0.4 us it is still bouncing.
    let spec = SceneSpec {
        max_time: Some(4e-7),
        ..SceneSpec::default()
    };
    let r = run(&Scene::new(s, &spec).unwrap(), 0.03);
    assert_eq!(r.outcome, Outcome::Captured);
    assert!(
        r.reversals >= 1 && r.reversals < 4,
        "{} reversals",
        r.reversals
    );
}

#[test]
fn a_time_limit_before_first_contact_is_an_input_error() {
    // The slider has not arrived: that is no capture, the time limit is too short.
    let s = &builtin_surfaces()[0];
    let spec = SceneSpec {
        max_time: Some(1e-9),
        ..SceneSpec::default()
    };
    let scene = Scene::new(s, &spec).unwrap();
    let err = impact(&scene, 0.03, None).unwrap_err();
    // The library names the parameter (Param::MaxTime, "time limit"); the CLI
    // spelling "max-time" is what `render(Naming::Flags)` shows.
    assert!(
        matches!(
            err,
            Error::InvalidParameter {
                param: Param::MaxTime,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(
        err.is_input_error() && err.render(Naming::Flags).contains("max-time"),
        "{err}"
    );
}

#[test]
fn trace_has_every_step_and_the_events_and_conserves_energy_between_contacts() {
    let s = &builtin_surfaces()[0];
    let scene = default_scene(s);
    let velocity = 0.05;
    let mut trace: Vec<TracePoint> = Vec::new();
    let r = impact(&scene, velocity, Some(&mut trace)).unwrap();
    assert_eq!(trace.first().unwrap().kind, TraceKind::Start);
    assert_eq!(trace.last().unwrap().kind, TraceKind::Rebound);
    assert_eq!(
        trace
            .iter()
            .filter(|p| p.kind == TraceKind::Reversal)
            .count() as u32,
        r.reversals
    );
    assert!(trace.windows(2).all(|p| p[1].sample.tau >= p[0].sample.tau));
    let bytes = csv_bytes(&trace_rows(&scene, velocity, &trace)).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    assert!(text.starts_with("t,d,h,v,force,branch,kinetic_energy,energy_lost,kind\n"));
    // Lost energy never decreases (to the integrator's energy error, ~rtol per
    // step of KE_in: 1e-9 KE_in over the run) and ends at KE_in (1 - e^2).
    let lost: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(7).unwrap().parse().unwrap())
        .collect();
    let ke_in = 0.5 * scene.spec().mass * velocity.powi(2);
    assert!(
        lost.windows(2).all(|p| p[1] >= p[0] - 1e-9 * ke_in),
        "energy lost is monotone"
    );
    let expected = ke_in * (1.0 - r.e * r.e);
    assert!(
        (lost.last().unwrap() - expected).abs() < 1e-8 * ke_in,
        "{} vs {expected}",
        lost.last().unwrap()
    );
}

#[test]
fn dopri5_agrees_with_dop853_and_rk4_converges() {
    let s = &builtin_surfaces()[1];
    let scene = default_scene(s);
    let e = |solver: SolverSettings| run(&scene.with_solver(solver).unwrap(), 0.1).e;
    let reference = exact(&scene, 0.1).unwrap().e;
    let dopri = e(SolverSettings {
        method: Method::Dopri5,
        rtol: 1e-11,
        atol: 1e-13,
        ..SolverSettings::default()
    });
    assert!((dopri - reference).abs() < 1e-7);
    // RK4 is 4th order: halving the step cuts the error ~16x.
    let err = |step: f64| {
        (e(SolverSettings {
            method: Method::Rk4,
            step,
            ..SolverSettings::default()
        }) - reference)
            .abs()
    };
    let (e1, e2) = (err(4.0), err(2.0));
    assert!(e2 < e1 / 8.0 && e2 < 1e-5, "rk4 errors {e1:e} {e2:e}");
}

#[test]
fn yield_is_flagged_only_past_the_ceb_interference() {
    let s = &builtin_surfaces()[0];
    let dc = gwimpact::model::validity::critical_interference(s);
    assert!(
        (dc / s.sigma - 99.0).abs() < 1.0,
        "delta_c = {} sigma (MODEL.md: about 99)",
        dc / s.sigma
    );
    let scene = default_scene(s);
    let slow = run(&scene, 0.05);
    assert!(!slow.yield_check.is_significant() && slow.yield_check.fraction < 1e-100);
    let fast = run(&scene, 10.0);
    assert!(fast.h_min < -99.0);
    assert!(
        fast.yield_check.is_significant() && fast.yield_check.fraction > 0.1,
        "{:?}",
        fast.yield_check
    );
}

#[test]
fn the_rk4_step_limit_follows_the_time_limit() {
    // Regression: fixed-step RK4 used to stop at a constant 200000 steps per
    // stroke, first silently (reported as captured), then as an error ("Need
    // more than 200000 steps") near v_c, where the slow climb out of the
    // adhesive well lasts thousands of t_s. Now its limit is the time limit.
    let s = &builtin_surfaces()[0];
    let rk4 = |max_time| SceneSpec {
        solver: SolverSettings {
            method: Method::Rk4,
            step: 0.01,
            ..SolverSettings::default()
        },
        max_time,
        ..SceneSpec::default()
    };
    // Just above v_c the rebound takes ~4300 t_s: ~4.3e5 steps of 0.01 t_s,
    // more than the old limit, and it completes as the adaptive default does.
    let v = 0.0339417;
    let adaptive = impact(&Scene::new(s, &SceneSpec::default()).unwrap(), v, None).unwrap();
    let r = impact(&Scene::new(s, &rk4(None)).unwrap(), v, None).unwrap();
    assert_eq!(adaptive.outcome, Outcome::Rebound);
    assert_eq!(r.outcome, adaptive.outcome, "{r:?}");
    assert!(r.stats.n_steps > 200_000, "{}", r.stats.n_steps);
    // A time limit inside that climb (1.5e-6 s = 2900 t_s) ends it as a
    // capture by the time limit, not as an error.
    let r = impact(&Scene::new(s, &rk4(Some(1.5e-6))).unwrap(), v, None).unwrap();
    assert_eq!(r.limit, Some(gwimpact::Limit::Time), "{r:?}");
    assert!(r.stats.n_steps > 200_000, "{}", r.stats.n_steps);
}

#[test]
fn captured_runs_name_their_limit() {
    let s = &builtin_surfaces()[0];
    let spec = SceneSpec {
        max_reversals: 2,
        ..SceneSpec::default()
    };
    assert_eq!(
        run(&Scene::new(s, &spec).unwrap(), 0.03).limit,
        Some(Limit::Reversals)
    );
    let spec = SceneSpec {
        max_time: Some(4e-7),
        ..SceneSpec::default()
    };
    assert_eq!(
        run(&Scene::new(s, &spec).unwrap(), 0.03).limit,
        Some(Limit::Time)
    );
    assert_eq!(run(&default_scene(s), 0.05).limit, None);
}

/// A damper of 0 N s/m is no damper: the undamped impact, bit for bit (the
/// damped integration carries the damper's work as a third state, which
/// would change the step control).
#[test]
fn zero_damping_gives_the_undamped_numbers_bit_for_bit() {
    use gwimpact::Terms;
    for s in builtin_surfaces() {
        let zero = SceneSpec {
            terms: Terms {
                damping: Some(0.0),
                preload: None,
                viscoelastic: None,
            },
            ..SceneSpec::default()
        };
        let (a, b) = (default_scene(&s), Scene::new(&s, &zero).unwrap());
        for v in [0.01, 0.035, 0.1, 1.0, 10.0] {
            let (x, y) = (run(&a, v), run(&b, v));
            assert_eq!(
                (x.e, x.h_min, x.stats),
                (y.e, y.h_min, y.stats),
                "{} at {v}",
                s.name
            );
        }
    }
}
