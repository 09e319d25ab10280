//! The air bearing (docs/MODEL.md section 14): its closed forms and limits.
//!
//! - no contact, linear bearing, no adhesion: the damped oscillator
//!   x(t) = -(v_in / w_d) exp(-zeta w t) sin(w_d t), from a trace;
//! - zeta = 0 and no adhesion: no contact gives energy (every e_k <= 1);
//! - the run ends flies, stuck or bouncing, and a flight too small to reach
//!   the zone is certain at t = 0;
//! - the stiffening form's singular depth is a one-line error, not a NaN;
//! - the refusals (one line, exit 2).

use gwimpact::dynamics::{BearingSpec, StopRule, Stopped, TraceKind, TracePoint, walk};
use gwimpact::{Outcome, Scene, SceneSpec, builtin_surfaces};
use std::f64::consts::PI;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

/// The smooth surface's scene with the bearing `b` (and `spec`'s other inputs).
fn scene(b: BearingSpec, spec: SceneSpec) -> Scene {
    let spec = SceneSpec {
        bearing: Some(b),
        ..spec
    };
    Scene::new(&builtin_surfaces()[0], &spec).unwrap()
}

#[test]
fn without_contact_the_linear_bearing_is_the_damped_oscillator_in_closed_form() {
    // 1 mm/s at 100 kHz: amplitude v / w = 1.6 nm, the zone's edge is 5.7 nm
    // below d_f = 6.5 nm, so the slider never reaches it; no adhesion, so no
    // interface force at all (the summits' Hertz force is 0 out there).
    let (f, zeta, v) = (1e5, 0.05, 1e-3);
    let periods = 20.0;
    let spec = SceneSpec {
        adhesion: false,
        horizon: Some(periods / f),
        ..SceneSpec::default()
    };
    let s = scene(BearingSpec::linear(f, zeta), spec);
    let mut trace: Vec<TracePoint> = Vec::new();
    // the horizon rule: a trace of the whole motion (the flight rule would
    // end it at t = 0, certain)
    let run = walk(&s, v, StopRule::Horizon, Some(&mut trace)).unwrap();
    assert_eq!(run.stopped, Stopped::Horizon);
    assert!(run.contacts.is_empty(), "{:?}", run.contacts);

    let (sigma, ts) = (s.surface().sigma, s.time_scale());
    let vs = s.velocity_scale();
    let w = 2.0 * PI * f;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let h0 = s.dimless().h0;
    let (mut worst_x, mut worst_v) = (0.0_f64, 0.0_f64);
    for p in &trace {
        let t = p.sample.tau * ts;
        let decay = (-zeta * w * t).exp();
        let x = -(v / wd) * decay * (wd * t).sin();
        let xdot = -(v / wd) * decay * (wd * (wd * t).cos() - zeta * w * (wd * t).sin());
        worst_x = worst_x.max(((p.sample.h - h0) * sigma - x).abs());
        worst_v = worst_v.max((p.sample.v * vs - xdot).abs());
    }
    let amplitude = v / w;
    eprintln!(
        "oscillator over {periods} periods, {} trace rows: |x - x_exact| <= {:.2e} of the amplitude, |v - v_exact| <= {:.2e} of v_in",
        trace.len(),
        worst_x / amplitude,
        worst_v / v
    );
    // The promise of --accuracy 1e-9 (the default): speeds to 1e-9 of v_in,
    // here over 20 periods of free flight.
    assert!(worst_v <= 1e-9 * v, "{:.3e}", worst_v / v);
    assert!(worst_x <= 1e-9 * amplitude, "{:.3e}", worst_x / amplitude);
}

#[test]
fn a_disturbance_too_small_to_reach_the_zone_flies_at_once() {
    // (on the default 1e-8 m^2 pad the LJ tail at d_f, about the bearing's
    // restoring force there, pulls such a slider in: a 1500 um^2 pad)
    let spec = SceneSpec {
        area: 1.5e-9,
        ..SceneSpec::default()
    };
    let s = scene(BearingSpec::linear(3e5, 0.05), spec);
    let run = walk(&s, 5e-4, StopRule::Flight, None).unwrap();
    assert_eq!(run.outcome, Outcome::Flies);
    assert_eq!(run.stopped, Stopped::Flies);
    assert_eq!((run.reversals, run.contacts.len()), (0, 0));
    assert_eq!(run.timing.unwrap().stats.n_steps, 0);
}

#[test]
fn the_three_ends_of_a_bearing_run() {
    // section 14's sizes: a 1500 um^2 pad, bearings of 3e5 to 1e6 Hz
    let small = || SceneSpec {
        area: 1.5e-9,
        ..SceneSpec::default()
    };
    let flies = walk(
        &scene(BearingSpec::linear(1e6, 0.05), small()),
        0.2,
        StopRule::Flight,
        None,
    )
    .unwrap();
    assert_eq!(flies.outcome, Outcome::Flies);
    assert!(flies.contacts.len() > 1, "{}", flies.contacts.len());
    assert!(flies.h_final > gwimpact::dynamics::scene::MIN_START_H0);
    let stuck = walk(
        &scene(BearingSpec::linear(3e5, 0.05), small()),
        0.05,
        StopRule::Flight,
        None,
    )
    .unwrap();
    assert_eq!(stuck.outcome, Outcome::Stuck);
    assert!(stuck.h_final < gwimpact::dynamics::scene::MIN_START_H0);
    // no damping and no adhesion loss to speak of: still bouncing at the horizon
    let spec = SceneSpec {
        horizon: Some(5e-6),
        adhesion: false,
        ..small()
    };
    let bouncing = walk(
        &scene(BearingSpec::linear(1e6, 0.0), spec),
        0.2,
        StopRule::Flight,
        None,
    )
    .unwrap();
    assert_eq!(bouncing.outcome, Outcome::Bouncing);
    assert_eq!(bouncing.stopped, Stopped::Horizon);
    assert!(bouncing.contacts.len() >= 3, "{}", bouncing.contacts.len());
}

#[test]
fn without_damping_or_adhesion_no_contact_gives_energy() {
    // every contact's e_k = v_out / |v_in| at the zone's edge <= 1 to the
    // integrator's accuracy (the elastic law is conservative: e_k = 1 up to it)
    for (f, v) in [(3e5, 0.05), (1e6, 0.2), (1e6, 1.0)] {
        let spec = SceneSpec {
            area: 1.5e-9,
            adhesion: false,
            horizon: Some(20.0 / f),
            ..SceneSpec::default()
        };
        let run = walk(
            &scene(BearingSpec::linear(f, 0.0), spec),
            v,
            StopRule::Flight,
            None,
        )
        .unwrap();
        let closed: Vec<_> = run
            .contacts
            .iter()
            .filter(|c| c.v_out.is_finite())
            .collect();
        assert!(closed.len() >= 3, "f {f} v {v}: {} contacts", closed.len());
        for c in closed {
            let e = c.v_out / -c.v_in;
            assert!(e <= 1.0 + 1e-9, "f {f} v {v}: e_k = {e}");
            assert!(e >= 1.0 - 1e-9, "f {f} v {v}: e_k = {e} (no loss either)");
        }
    }
}

#[test]
fn the_stiffening_bearings_singular_depth_is_an_error_naming_h() {
    let out = Command::new(BIN)
        .args([
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "4",
            "--bearing-frequency",
            "1e5",
            "--bearing-load",
            "0.03",
            "--format",
            "csv",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("H = 4.749e-8 m") && err.contains("d = d_f - H = -4.099e-8 m"),
        "{err}"
    );
    assert!(!err.contains("NaN"), "{err}");
}

#[test]
fn bearing_inputs_out_of_range_are_refused_in_one_line() {
    let cases: [(&[&str], &str); 12] = [
        (&["--bearing-frequency", "0"], "bearing-frequency = 0"),
        (
            &["--bearing-frequency", "1e5", "--bearing-damping", "1"],
            "bearing-damping = 1",
        ),
        (
            &["--bearing-frequency", "1e5", "--bearing-damping", "-0.1"],
            "bearing-damping = -0.1",
        ),
        (
            &["--bearing-frequency", "1e5", "--bearing-load", "1e-4"],
            "not above the flying height",
        ),
        (
            &[
                "--bearing-frequency",
                "1e5",
                "--bearing-load",
                "0.03",
                "--bearing-exponent",
                "0",
            ],
            "bearing-exponent = 0",
        ),
        (
            &["--bearing-frequency", "1e5", "--bearing-exponent", "2"],
            "needs a load",
        ),
        (&["--bearing-damping", "0.1"], "which is off"),
        (
            &["--bearing-frequency", "1e5", "--horizon", "1"],
            "bearing periods",
        ),
        (
            &["--bearing-frequency", "1e5", "--start-gap", "5e-10"],
            "inside contact",
        ),
        // a horizon before the first contact's end names the horizon, not
        // the time limit it sets (and no overdamped summits without them)
        (
            &["--bearing-frequency", "1e5", "--horizon", "2e-8"],
            "invalid horizon = 2e-8 s",
        ),
        (
            &[
                "--bearing-frequency",
                "1e5",
                "--bearing-damping",
                "0",
                "--exact",
                "--horizon",
                "2e-8",
            ],
            "invalid horizon = 2e-8 s",
        ),
        (
            &["--bearing-frequency", "1e5", "--horizon", "6.5e-8"],
            "invalid horizon = 6.5e-8 s (1.2638e2 t_s): the slider is still on its first approach by then, in contact (h = -0.0215 sigma): raise it",
        ),
    ];
    for (args, says) in cases {
        let out = Command::new(BIN)
            .args(["simulate", "--surface", "smooth", "--velocity", "0.1"])
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("overdamped"), "{args:?}: {err}");
    }
    // (the studies take the bearing and fit refuses it: tests/bearing_studies.rs)
}

#[test]
fn the_energy_balance_closes_on_every_run_of_a_scan() {
    // m v_in^2/2 = m v^2/2 + U(d) - U(d_f) + every loss, at the end of each
    // run: linear and stiffening bearings, damped and not, with a preload and
    // a damper beside it, over speeds from no contact to several contacts
    let small = SceneSpec {
        area: 1.5e-9,
        ..SceneSpec::default()
    };
    let bearings = [
        BearingSpec::linear(3e5, 0.05),
        BearingSpec::linear(1e6, 0.05),
        BearingSpec::linear(1e6, 0.0),
        BearingSpec {
            frequency: 3e5,
            damping_ratio: 0.05,
            load: Some(0.1),
            exponent: 1.0,
        },
        BearingSpec {
            frequency: 1e6,
            damping_ratio: 0.02,
            load: Some(1.0),
            exponent: 2.0,
        },
    ];
    let extras = [
        SceneSpec { ..small.clone() },
        SceneSpec {
            terms: gwimpact::dynamics::scene::Terms {
                preload: Some(1e-4),
                damping: Some(1e-4),
                viscoelastic: None,
            },
            ..small.clone()
        },
    ];
    let mut worst = 0.0_f64;
    let mut runs = 0;
    for b in bearings {
        for spec in &extras {
            let spec = SceneSpec {
                horizon: Some(30.0 / b.frequency),
                ..spec.clone()
            };
            let s = scene(b, spec);
            for v in [1e-3, 0.01, 0.03, 0.1, 0.3] {
                let run = walk(&s, v, StopRule::Flight, None).unwrap();
                let f = gwimpact::dynamics::Flight::of(&s, v, &run);
                let ke_in = 0.5 * s.spec().mass * v * v;
                let rel = f.balance_residual.abs() / ke_in;
                assert!(
                    rel <= 1e-9,
                    "{b:?} v {v}: residual {rel:.3e} of KE_in ({:?})",
                    run.outcome
                );
                worst = worst.max(rel);
                runs += 1;
            }
        }
    }
    eprintln!("energy balance over {runs} runs: worst residual {worst:.2e} of KE_in");
}

#[test]
fn as_the_bearing_softens_the_first_contact_is_todays_impact_at_the_zone_edge() {
    // today's impact from d0 and its stay in the zone: the speeds at the edge
    let v = 0.2;
    let plain = Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap();
    let today = gwimpact::dynamics::run_by(&plain, v, gwimpact::Engine::Ode).unwrap();
    let (v_in0, v_out0) = (today.contacts[0].v_in, today.contacts[0].v_out);
    // The bearing's work over the approach is k x^2/2 ~ f_b^2 and its
    // damping's c_b integral v^2 dt ~ zeta f_b: with zeta = 0.05 the speeds
    // at the edge converge like f_b (first order), with zeta = 0 like f_b^2.
    let diff = |f: f64, zeta: f64| {
        let spec = SceneSpec {
            horizon: Some(1e-6),
            ..SceneSpec::default()
        };
        let run = walk(
            &scene(BearingSpec::linear(f, zeta), spec),
            v,
            StopRule::Flight,
            None,
        )
        .unwrap();
        let c = &run.contacts[0];
        ((c.v_in - v_in0).abs() / -v_in0).max((c.v_out - v_out0).abs() / v_out0)
    };
    for (zeta, order) in [(0.05, 1.0), (0.0, 2.0)] {
        let d: Vec<f64> = [1e5, 1e4, 1e3].iter().map(|&f| diff(f, zeta)).collect();
        eprintln!(
            "zeta {zeta}: first contact's relative speed difference at f_b = 1e5, 1e4, 1e3 Hz: {d:?}"
        );
        for w in d.windows(2) {
            let rate = (w[0] / w[1]).log10();
            assert!(
                (rate - order).abs() < 0.1,
                "zeta {zeta}: order {rate:.3} ({d:?})"
            );
        }
    }
}

#[test]
fn the_contacts_file_has_a_row_per_contact_of_the_runs_row() {
    let dir = std::env::temp_dir().join(format!("gwimpact-bearing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("contacts.csv");
    let out = Command::new(BIN)
        .args([
            "simulate",
            "--surface",
            "smooth",
            "--area",
            "1.5e-9",
            "--velocity",
            "0.2",
        ])
        .args([
            "--bearing-frequency",
            "1e6",
            "--format",
            "csv",
            "--contacts",
        ])
        .arg(&file)
        .output()
        .unwrap();
    assert!(out.status.success());
    let table = |text: &str| -> Vec<std::collections::HashMap<String, String>> {
        let mut lines = text.lines();
        let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        lines
            .map(|l| {
                head.iter()
                    .cloned()
                    .zip(l.split(',').map(String::from))
                    .collect()
            })
            .collect()
    };
    let row = &table(&String::from_utf8(out.stdout).unwrap())[0];
    let contacts = table(&std::fs::read_to_string(&file).unwrap());
    assert_eq!(row["outcome"], "flies");
    assert_eq!(row["contacts"].parse::<usize>().unwrap(), contacts.len());
    assert!(contacts.len() > 1);
    let e_1: f64 = row["e_1"].parse().unwrap();
    assert_eq!(contacts[0]["e"].parse::<f64>().unwrap(), e_1);
    assert_eq!(contacts[0]["bearing_frequency"], "1000000.0");
    // each contact ends before the next begins, the last at last_contact_time
    for w in contacts.windows(2) {
        let t_out: f64 = w[0]["t_out"].parse().unwrap();
        assert!(t_out < w[1]["t_in"].parse::<f64>().unwrap());
    }
    let last: f64 = contacts.last().unwrap()["t_out"].parse().unwrap();
    assert_eq!(last, row["last_contact_time"].parse::<f64>().unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The free flight's steps of a traced run from `v`: (start, end) of each
/// step, and its steps per bearing period `f` outside the zone.
fn flight_steps(s: &Scene, v: f64, f: f64) -> gwimpact::Result<(Vec<(f64, f64)>, f64)> {
    let mut trace: Vec<TracePoint> = Vec::new();
    walk(s, v, StopRule::Flight, Some(&mut trace))?;
    let h_c = gwimpact::dynamics::scene::MIN_START_H0;
    let pairs: Vec<_> = trace
        .windows(2)
        .map(|w| (w[0].sample.h, w[1].sample.h))
        .collect();
    let outside = trace
        .iter()
        .filter(|p| p.kind == TraceKind::Step && p.sample.h > h_c)
        .count() as f64;
    let periods = trace.last().unwrap().sample.tau * s.time_scale() * f;
    Ok((pairs, outside / periods))
}

#[test]
fn no_free_flight_step_jumps_into_the_zone() {
    // The step cap's guarantee (strokes.rs, `Simulator::flight_leg`, with
    // each leg's own speed bound, leg_speed.rs): a step from more than 8
    // sigma above the zone's edge h_c ends above it, and no step from above
    // h_c lands deeper than the 4 sigma over which the summits' forces
    // switch on. Traced runs (to 20 periods) of every surface, linear and
    // stiffening bearings, damping 0 and 0.05, the meniscus, slow to fast.
    let h_c = gwimpact::dynamics::scene::MIN_START_H0;
    let stiff = |frequency, exponent| BearingSpec {
        frequency,
        damping_ratio: 0.05,
        load: Some(0.05),
        exponent,
    };
    let bearings = [
        BearingSpec::linear(5e5, 0.05),
        BearingSpec::linear(1e6, 0.0),
        BearingSpec::linear(1e5, 0.05),
        stiff(3e5, 2.0),
        BearingSpec {
            load: Some(0.5),
            ..stiff(5e5, 0.5)
        },
    ];
    let mut runs = 0;
    for surface in &builtin_surfaces() {
        for b in bearings {
            for meniscus in [None, Some(gwimpact::model::Meniscus::default())] {
                let spec = SceneSpec {
                    area: 1.5e-9,
                    bearing: Some(b),
                    meniscus,
                    horizon: Some(20.0 / b.frequency),
                    ..SceneSpec::default()
                };
                let s = Scene::new(surface, &spec).unwrap();
                for v in [0.02, 0.1, 0.5] {
                    // the softer stiffening bearing at 0.5 m/s reaches its
                    // singular depth d_f - H: an input error, not a run
                    let Ok((pairs, _)) = flight_steps(&s, v, b.frequency) else {
                        assert!(b.load.is_some() && v == 0.5, "{b:?} {v}");
                        continue;
                    };
                    for (p, q) in pairs {
                        let at = format!("{} {b:?} {meniscus:?} {v} m/s: {p} -> {q}", surface.name);
                        if p > h_c {
                            assert!(q >= h_c - 4.0, "{at}");
                        }
                        if p > h_c + 8.0 {
                            assert!(q >= h_c, "{at}");
                        }
                    }
                    runs += 1;
                }
            }
        }
    }
    assert!(runs >= 84, "{runs} runs");
}

/// Accepted steps of a traced run in (a, b]: its steps, and the step that
/// ended each stroke, whose point the trace gives as the reversal it
/// located (`strokes.rs`: the event replaces the stroke's last step).
fn accepted_in(trace: &[TracePoint], (a, b): (f64, f64)) -> usize {
    trace
        .iter()
        .filter(|p| matches!(p.kind, TraceKind::Step | TraceKind::Reversal))
        .filter(|p| p.sample.tau > a && p.sample.tau <= b)
        .count()
}

#[test]
fn free_flight_at_accuracy_1e_8_costs_at_most_20_steps_a_period_on_a_small_swing() {
    // The target (<= 20 accepted steps a bearing period at
    // --accuracy 1e-8), where it holds: a contact-free flight (1 mm/s at
    // 100 kHz on the 1500 um^2 pad, no adhesion, the horizon rule), every
    // accepted step of the run counted (the solver's own count).
    let f = 1e5;
    let periods = 100.0;
    let spec = SceneSpec {
        area: 1.5e-9,
        adhesion: false,
        horizon: Some(periods / f),
        solver: gwimpact::SolverSettings::for_accuracy(1e-8).unwrap(),
        ..SceneSpec::default()
    };
    let s = scene(BearingSpec::linear(f, 0.05), spec);
    let run = walk(&s, 1e-3, StopRule::Horizon, None).unwrap();
    assert!(run.contacts.is_empty());
    let per_period = run.timing.unwrap().stats.n_steps as f64 / periods;
    eprintln!("small swing: {per_period} accepted steps a period (target <= 20)");
    assert!(per_period <= 20.0, "{per_period} steps a period");
}

#[test]
fn a_large_swings_free_flight_costs_the_solvers_steps() {
    // 0.5 m/s onto a 1500 um^2 pad on a 500 kHz bearing at --accuracy 1e-8:
    // 13 contacts, then it flies (traced on to the horizon); h swings over
    // [3, 48] sigma (d_f = 26.4) in the first period after the last contact.
    // Accepted steps in each of the 10 periods after it: 36 27 17 17 15 15
    // 13 13 12 11, mean 17.6 (the target: <= 20). The first two periods'
    // orbits reach within 8 sigma of the zone and take the direct state,
    // DOP853's own steps at rtol 1e-11 (the bare damped oscillator takes
    // 19.4 to 23.5 a period at that tolerance, tests/dop853_oscillator.rs);
    // from the third the orbit clears the zone and the flight takes the
    // osculating form (docs/MODEL.md section 14), whose steps follow the
    // adhesion's tail, not the oscillation. Before that form: 36 27 25 23
    // 24 24 23 22 22 22, mean 24.8.
    let f = 5e5;
    let spec = SceneSpec {
        area: 1.5e-9,
        solver: gwimpact::SolverSettings::for_accuracy(1e-8).unwrap(),
        ..SceneSpec::default()
    };
    let s = scene(BearingSpec::linear(f, 0.05), spec);
    let mut trace: Vec<TracePoint> = Vec::new();
    let run = walk(&s, 0.5, StopRule::Flight, Some(&mut trace)).unwrap();
    assert_eq!(run.contacts.len(), 13);
    let last = run.contacts.last().unwrap().tau_out;
    let period = 1.0 / (f * s.time_scale());
    let counts: Vec<usize> = (0..10)
        .map(|k| {
            let a = last + k as f64 * period;
            accepted_in(&trace, (a, a + period))
        })
        .collect();
    let mean = counts.iter().sum::<usize>() as f64 / 10.0;
    eprintln!(
        "large swing: {counts:?} accepted steps in the 10 periods after the last contact, mean {mean} (target <= 20)"
    );
    assert!(mean <= 20.0, "{counts:?}");
    // a regression bound on the direct state's first period (today's 36)
    assert!(counts[0] <= 40, "{counts:?}");
    // the swing decays, and so do the steps a period
    assert!(counts[9] < counts[0], "{counts:?}");
}

#[test]
fn the_osculating_flight_converges_where_the_direct_state_drifted() {
    // intermediate, 0.1 m/s onto the 1500 um^2 pad on a 500 kHz bearing: 6
    // contacts, then it flies, traced on to the horizon (100 periods, most
    // of them in the osculating form, docs/MODEL.md section 14). Its last h
    // at the default accuracy against at 1e-10, measured: 8.8e-12 relative.
    // With the direct state in that flight it was 5.9e-10 (23.788824016 at
    // the default, 23.788824002 at 1e-10), so the bound 1e-10 holds only for
    // the form that follows the oscillation's constants.
    let last_h = |solver: gwimpact::SolverSettings| {
        let spec = SceneSpec {
            area: 1.5e-9,
            bearing: Some(BearingSpec::linear(5e5, 0.05)),
            solver,
            ..SceneSpec::default()
        };
        let s = Scene::new(&builtin_surfaces()[1], &spec).unwrap();
        assert_eq!(s.surface().name, "intermediate");
        let mut trace: Vec<TracePoint> = Vec::new();
        let run = walk(&s, 0.1, StopRule::Flight, Some(&mut trace)).unwrap();
        assert_eq!(run.contacts.len(), 6);
        trace.last().unwrap().sample.h
    };
    let default = last_h(SceneSpec::default().solver);
    let fine = last_h(gwimpact::SolverSettings::for_accuracy(1e-10).unwrap());
    let drift = (default - fine).abs() / fine;
    eprintln!("last h {default} against {fine} at 1e-10: {drift:.2e} relative");
    assert!(drift <= 1e-10, "{drift:.2e}");
}
