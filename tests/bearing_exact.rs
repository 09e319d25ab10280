//! The exact engine's bearing runs (docs/MODEL.md section 14: zeta_b = 0, no
//! rate-dependent term) against the ODE, contact by contact: the outcome,
//! the number of contacts and reversals identical, and every contact's
//! speeds at the zone's edge, h_min and entry and exit times to the
//! accuracy of the ODE (the reference here is the exact run).

use gwimpact::dynamics::{BearingSpec, Flight, Run, SolverSettings, StopRule, walk};
use gwimpact::studies::work_precision::{EntryReference, calibrate_contacts};
use gwimpact::{Scene, SceneSpec, builtin_surfaces, exact};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

fn scene(surface: usize, b: BearingSpec, spec: SceneSpec) -> Scene {
    let spec = SceneSpec {
        bearing: Some(b),
        ..spec
    };
    Scene::new(&builtin_surfaces()[surface], &spec).unwrap()
}

/// Section 14's pad, 1500 um^2, with or without adhesion.
fn pad(adhesion: bool) -> SceneSpec {
    SceneSpec {
        area: 1.5e-9,
        adhesion,
        ..SceneSpec::default()
    }
}

/// The worst differences between the ODE's and the exact run's contacts.
#[derive(Debug, Default, Clone, Copy)]
struct Worst {
    /// speeds at the zone's edge, over V_in
    speed: f64,
    /// e_k = v_out,k / |v_in,k| against the exact e of a contact entered
    /// at the ODE's v_in,k (its own error: [`EntryReference`])
    given_entry: f64,
    /// e_k = v_out,k / |v_in,k| against the exact run's
    e_k: f64,
    /// the same scaled by |v_in,k| / V_in
    e_k_scaled: f64,
    /// h_min,k over 1 + |h_min,k|
    h_min: f64,
    /// entry and exit times over the run's end time
    time: f64,
}

fn compare(ode: &Run, ex: &Run, v_in: f64) -> Worst {
    assert_eq!(ode.outcome, ex.outcome);
    assert_eq!(ode.contacts.len(), ex.contacts.len());
    assert_eq!(ode.reversals, ex.reversals);
    let tau_end = ex.timing.unwrap().tau_end;
    let mut w = Worst::default();
    // both NaN (a contact that stuck has no exit) is agreement
    let d = |a: f64, b: f64| {
        assert_eq!(a.is_nan(), b.is_nan(), "{a} vs {b}");
        if a.is_nan() { 0.0 } else { (a - b).abs() }
    };
    for (o, x) in ode.contacts.iter().zip(&ex.contacts) {
        w.speed = w
            .speed
            .max(d(o.v_in, x.v_in).max(d(o.v_out, x.v_out)) / v_in);
        let de = d(o.v_out / -o.v_in, x.v_out / -x.v_in);
        w.e_k = w.e_k.max(de);
        w.e_k_scaled = w.e_k_scaled.max(de * -x.v_in / v_in);
        w.h_min = w.h_min.max(d(o.h_min, x.h_min) / (1.0 + x.h_min.abs()));
        w.time = w
            .time
            .max(d(o.tau_in, x.tau_in).max(d(o.tau_out, x.tau_out)) / tau_end);
    }
    w
}

/// Both engines on `s` at `v` [m/s]: the worst differences, the contacts.
fn both(s: &Scene, v: f64) -> (Worst, usize) {
    let ode = walk(s, v, StopRule::Flight, None).unwrap();
    let ex = exact(s, v).unwrap();
    let mut w = compare(&ode, &ex, v / s.velocity_scale());
    let entry = EntryReference::new(s, v, &ex).unwrap().unwrap();
    for o in ode.contacts.iter().filter(|o| !o.v_out.is_nan()) {
        let e = entry.e(o.v_in).unwrap().unwrap();
        w.given_entry = w.given_entry.max((o.v_out / -o.v_in - e).abs());
    }
    (w, ex.contacts.len())
}

#[test]
fn ode_and_exact_agree_contact_by_contact_over_many_contacts() {
    let stiffening = BearingSpec {
        load: Some(0.2),
        ..BearingSpec::linear(5e5, 0.0)
    };
    let cases = [
        // no adhesion: every contact gives back what it took, to the reversal limit
        (
            "smooth, 1 MHz, no adhesion, 0.2 m/s",
            0,
            BearingSpec::linear(1e6, 0.0),
            pad(false),
            0.2,
        ),
        (
            "smooth, 300 kHz, no adhesion, 0.05 m/s",
            0,
            BearingSpec::linear(3e5, 0.0),
            pad(false),
            0.05,
        ),
        // the pull-off takes a share of each contact until the slider sticks
        (
            "smooth, 500 kHz, 0.05 m/s",
            0,
            BearingSpec::linear(5e5, 0.0),
            pad(true),
            0.05,
        ),
        (
            "rough, 1 MHz, 0.2 m/s",
            1,
            BearingSpec::linear(1e6, 0.0),
            pad(true),
            0.2,
        ),
        (
            "supersmooth, 1 MHz, 0.1 m/s",
            2,
            BearingSpec::linear(1e6, 0.0),
            pad(true),
            0.1,
        ),
        (
            "smooth, stiffening 0.2 N, 500 kHz, 0.05 m/s",
            0,
            stiffening,
            pad(true),
            0.05,
        ),
        (
            "smooth, stiffening 0.2 N, no adhesion, 0.1 m/s",
            0,
            stiffening,
            pad(false),
            0.1,
        ),
    ];
    let mut worst = Worst::default();
    let mut fewest = usize::MAX;
    for (name, surface, b, spec, v) in cases {
        let (w, contacts) = both(&scene(surface, b, spec), v);
        eprintln!("{name}: {contacts} contacts, worst {w:?}");
        fewest = fewest.min(contacts);
        worst = Worst {
            speed: worst.speed.max(w.speed),
            given_entry: worst.given_entry.max(w.given_entry),
            e_k: worst.e_k.max(w.e_k),
            e_k_scaled: worst.e_k_scaled.max(w.e_k_scaled),
            h_min: worst.h_min.max(w.h_min),
            time: worst.time.max(w.time),
        };
    }
    eprintln!("over all: {worst:?}");
    assert!(fewest >= 10, "{fewest}");
    // The ODE at the default accuracy A = 1e-9 against the exact runs. Each
    // zone crossing is polished as an event (strokes.rs zone_crossing), so
    // the speeds at the zone's edge carry the integrator's error (measured
    // 1.0e-9 of V_in over up to 500 contacts). --accuracy's promise is each
    // contact's e_k to A given its entry speed (the calibration scan,
    // `calibration_scan`: worst 0.022 A over 20042 contacts at 1e-6 to
    // 1e-10); against the exact run, e_k also carries e's sensitivity to the
    // entry speed times the run's error in it, which is unbounded at the
    // sticking threshold (docs/MODEL.md section 14). These runs stay away
    // from it: e_k is measured within 4.7e-11 of the exact run's, before the
    // crossing's polish 3.8e-8, so 20 A V_in / |v_in,k| holds here. h_min is
    // a located reversal (measured 1.9e-9 of 1 + |h_min|), the times
    // (measured 1.4e-10 of the run's end).
    assert!(worst.given_entry <= 1e-9, "{worst:?}");
    assert!(worst.speed <= 1e-8, "{worst:?}");
    assert!(worst.e_k_scaled <= 20.0 * 1e-9, "{worst:?}");
    assert!(worst.h_min <= 1e-8, "{worst:?}");
    assert!(worst.time <= 1e-9, "{worst:?}");
}

#[test]
fn the_exact_runs_energy_balance_closes_to_rounding() {
    // no loss but the interface's, which the walk sums from the same
    // potentials: the balance's residual is rounding, on every run
    for (surface, b, spec, v) in [
        (0, BearingSpec::linear(5e5, 0.0), pad(true), 0.05),
        (1, BearingSpec::linear(1e6, 0.0), pad(true), 0.2),
        (0, BearingSpec::linear(1e6, 0.0), pad(false), 0.2),
    ] {
        let s = scene(surface, b, spec);
        let run = exact(&s, v).unwrap();
        let f = Flight::of(&s, v, &run);
        let ke_in = 0.5 * s.spec().mass * v * v;
        eprintln!(
            "{:?}, {} contacts: residual {:.2e} of KE_in",
            run.outcome,
            f.contacts,
            f.balance_residual / ke_in
        );
        assert!(
            f.balance_residual.abs() <= 1e-12 * ke_in,
            "{}",
            f.balance_residual / ke_in
        );
    }
}

#[test]
fn a_slider_that_cannot_reach_the_zone_flies_at_once_in_both_engines() {
    let s = scene(0, BearingSpec::linear(3e5, 0.0), pad(true));
    let ex = exact(&s, 5e-4).unwrap();
    let ode = walk(&s, 5e-4, StopRule::Flight, None).unwrap();
    assert_eq!((ex.outcome, ex.reversals), (ode.outcome, ode.reversals));
    assert_eq!(ex.outcome, gwimpact::Outcome::Flies);
    assert!(ex.contacts.is_empty());
}

#[test]
fn the_horizon_ends_both_engines_at_the_same_state() {
    // no adhesion: bouncing; the horizon falls inside a stroke
    let spec = SceneSpec {
        horizon: Some(7.3e-6),
        ..pad(false)
    };
    let s = scene(0, BearingSpec::linear(1e6, 0.0), spec);
    let ode = walk(&s, 0.2, StopRule::Flight, None).unwrap();
    let ex = exact(&s, 0.2).unwrap();
    let v_in = 0.2 / s.velocity_scale();
    compare(&ode, &ex, v_in);
    assert_eq!(ex.outcome, gwimpact::Outcome::Bouncing);
    let (to, tx) = (ode.timing.unwrap().tau_end, ex.timing.unwrap().tau_end);
    assert!((to - tx).abs() <= 1e-9 * tx, "{to} vs {tx}");
    assert!(
        (ode.h_final - ex.h_final).abs() <= 1e-8,
        "{} vs {}",
        ode.h_final,
        ex.h_final
    );
    assert!(
        (ode.v_final - ex.v_final).abs() <= 1e-8 * v_in,
        "{} vs {}",
        ode.v_final,
        ex.v_final
    );
}

#[test]
fn exact_with_the_bearings_damping_is_refused_in_one_line() {
    let out = Command::new(BIN)
        .args([
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "0.05",
            "--area",
            "1.5e-9",
        ])
        .args(["--bearing-frequency", "5e5", "--exact"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("bearing-damping = 0.05") && err.contains("--bearing-damping 0"),
        "{err}"
    );
    // at zeta_b = 0 it runs, and reports the exact run beside the ODE's
    let out = Command::new(BIN)
        .args([
            "simulate",
            "--surface",
            "smooth",
            "--velocity",
            "0.05",
            "--area",
            "1.5e-9",
        ])
        .args([
            "--bearing-frequency",
            "5e5",
            "--bearing-damping",
            "0",
            "--exact",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.lines()
            .any(|l| l.starts_with("exact") && l.contains("stuck")),
        "{text}"
    );
}

/// The calibration scan's scenes (zeta_b = 0, the exact engine's domain):
/// the three surfaces, f_b 1e5, 3e5 and 1e6 Hz, a linear bearing and a
/// stiffening one (n_b = 1, P_b = k_b H with H = 50 nm at every f_b, so
/// that 1 m/s stays clear of its singular depth d_f - H), with adhesion
/// (without it, runs that bounce to the horizon at 1e5 Hz can hit a panic
/// of c85cce1's free flight, reported, not fixed here); named.
fn calibration_scenes() -> Vec<(String, Scene)> {
    let mut scenes = Vec::new();
    for surface in 0..3 {
        for f in [1e5, 3e5, 1e6] {
            let k_b = SceneSpec::default().mass * (2.0 * std::f64::consts::PI * f).powi(2);
            for load in [None, Some(k_b * 5e-8)] {
                let b = BearingSpec {
                    load,
                    ..BearingSpec::linear(f, 0.0)
                };
                let s = scene(surface, b, pad(true));
                let kind = if load.is_some() {
                    "stiffening"
                } else {
                    "linear"
                };
                let name = format!("{}, {f:e} Hz, {kind}", s.surface().name);
                scenes.push((name, s));
            }
        }
    }
    scenes
}

/// The whole scan (docs/MODEL.md section 14): `cargo test --release --test
/// bearing_exact -- --ignored --nocapture calibration_scan`.
#[test]
#[ignore = "the calibration scan (minutes): run by hand"]
fn calibration_scan() {
    let named = calibration_scenes();
    let scenes: Vec<Scene> = named.iter().map(|n| n.1.clone()).collect();
    let speeds = gwimpact::velocities(0.01, 1.0, 7, true).unwrap();
    let rows = calibrate_contacts(&scenes, &speeds, &[1e-6, 1e-7, 1e-8, 1e-9, 1e-10]).unwrap();
    for r in &rows {
        let (i, v, k) = r.worst_at;
        eprintln!(
            "accuracy {:e}: given its entry worst {:.3e} ({:.3} A), median {:.3e}, {} contacts, {} unreached; in the run worst {:.3e} ({:.2} A), median {:.3e}, worst scaled {:.3e}, entry speeds' worst relative error {:.3e} ({:.2} A); {} contacts, {} mismatches; run's worst at {} {v} m/s contact {k}",
            r.accuracy,
            r.worst_error_given_entry,
            r.worst_error_given_entry / r.accuracy,
            r.median_error_given_entry,
            r.checked_given_entry,
            r.unreached,
            r.worst_error_e_k,
            r.worst_error_e_k / r.accuracy,
            r.median_error_e_k,
            r.worst_scaled_error_e_k,
            r.worst_entry_error,
            r.worst_entry_error / r.accuracy,
            r.contacts,
            r.mismatches,
            named[i].0
        );
    }
    for r in &rows {
        // the promise: every contact's e_k to A given its entry speed, over
        // every contact (none left without a reference, so the worst is
        // not of an empty list)
        assert!(r.checked_given_entry > 0 && r.unreached == 0, "{r:?}");
        assert!(r.worst_error_given_entry <= r.accuracy, "{r:?}");
    }
}

#[test]
fn the_entry_reference_returns_the_exact_runs_own_e_k_at_its_entry_speeds() {
    // EntryReference at the exact run's own v_in,k must give back its e_k:
    // the same engine from h0 at V'^2 = v_in,k^2 - (v_in,1^2 - V^2), the
    // flight conserving energy exactly at zeta_b = 0, so only rounding in
    // V' separates them, amplified by e's sensitivity to its entry speed
    // (v dln e/dv up to ~1e3 near the sticking contact): ~1e-13 expected
    let s = scene(0, BearingSpec::linear(5e5, 0.0), pad(true));
    let v = 0.05;
    let ex = exact(&s, v).unwrap();
    let entry = EntryReference::new(&s, v, &ex).unwrap().unwrap();
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for c in ex.contacts.iter().filter(|c| !c.v_out.is_nan()) {
        let e = entry
            .e(c.v_in)
            .unwrap()
            .expect("the run's own entry is reached");
        worst = worst.max((e - c.v_out / -c.v_in).abs());
        checked += 1;
    }
    eprintln!("{checked} contacts, worst {worst:.2e}");
    assert!(checked >= 5, "{checked} contacts left the zone");
    assert!(worst <= 1e-11, "{worst:e}");
}

#[test]
fn a_run_without_losses_computes_its_legs_once() {
    // no adhesion: every rebound gives back what its approach took, each
    // stroke starts from the state (bit for bit) of the last one on its
    // branch, and its leg is taken again (exact/bearing.rs, Reuse); what
    // is left per contact is the walk's flight certificate at each
    // reversal outside the zone (a count of evaluations, not a timing)
    let s = scene(0, BearingSpec::linear(1e6, 0.0), pad(false));
    let run = exact(&s, 0.2).unwrap();
    let n = run.contacts.len() as u64;
    let evals = run.timing.unwrap().stats.n_eval;
    eprintln!("{n} contacts, {evals} evaluations");
    assert_eq!(n, 500);
    assert!(evals < 100 * n, "{evals} evaluations for {n} contacts");
    // from the second on (the first approach starts at d_f, the later
    // ones at the top of the flight) the contacts are the same contact
    let first = &run.contacts[1];
    for c in &run.contacts[2..] {
        assert_eq!(
            (c.v_in, c.v_out, c.h_min),
            (first.v_in, first.v_out, first.h_min)
        );
    }
}

/// Where the run's error in the entry speeds (the scan's worst relative
/// error in v_in,k) comes from, on the scan's worst run (supersmooth, 3e5 Hz,
/// linear, 1 m/s: 417 contacts, stuck). To first order the relative error
/// r_k of v_in,k obeys
/// ```text
/// r_out,k = (1 + s_k) r_k + c_k        s_k = dln e / dln v at v_in,k, c_k the contact's own error
/// r_k+1   = r_out,k + l_k              l_k the flight leg's (exit to entry, against the exact leg's)
/// r_m     = G_0 r_1 + sum_k G_k (c_k + l_k),   G_k = prod_{k<j<m} (1 + s_j)
/// ```
/// so each contact's and each leg's own error reaches the last entry m
/// multiplied by the run's gain G_k (about 250 from the first contact, as
/// e falls towards the sticking threshold). The test checks that the budget
/// closes and prints its parts: `cargo test --release --test bearing_exact
/// -- --ignored --nocapture entry_speed_error_budget`.
#[test]
#[ignore = "a diagnosis of calibration_scan (seconds): run by hand"]
fn entry_speed_error_budget() {
    let (name, s) = calibration_scenes().swap_remove(14);
    let v = 1.0;
    let x = exact(&s, v).unwrap();
    let entry = EntryReference::new(&s, v, &x).unwrap().unwrap();
    // the last contact that left the zone (the scan's worst entry is there)
    let m = x
        .contacts
        .iter()
        .rposition(|c| c.v_out.is_finite())
        .unwrap();
    let log_e = |v_in: f64| entry.e(v_in).unwrap().unwrap().ln();
    let d = 1e-5;
    let sens: Vec<f64> = x.contacts[..=m]
        .iter()
        .map(|c| (log_e(c.v_in * (1.0 + d)) - log_e(c.v_in * (1.0 - d))) / (2.0 * d))
        .collect();
    let mut gain = vec![1.0; m + 1];
    for k in (0..m.saturating_sub(1)).rev() {
        gain[k] = gain[k + 1] * (1.0 + sens[k + 1]);
    }
    // |v_in,k+1| / v_out,k: the flight leg's ratio (below 1 by the tail's loss)
    let ratio = |r: &Run, k: usize| -r.contacts[k + 1].v_in / r.contacts[k].v_out;
    eprintln!(
        "{name}, {v} m/s: budget of the entry speed of contact {}",
        m + 1
    );
    for accuracy in [1e-8, 1e-9, 1e-10] {
        let rtol = accuracy / gwimpact::dynamics::solver::ACCURACY_PER_RTOL;
        let solver = SolverSettings {
            rtol,
            atol: rtol / 100.0,
            ..SolverSettings::default()
        };
        let ode = walk(&s.with_solver(solver).unwrap(), v, StopRule::Flight, None).unwrap();
        assert_eq!(
            (ode.outcome, ode.contacts.len()),
            (x.outcome, x.contacts.len())
        );
        let r = |k: usize| ode.contacts[k].v_in / x.contacts[k].v_in - 1.0;
        let first = r(0) * gain[0] * (1.0 + sens[0]);
        let (mut contacts, mut legs, mut worst_leg) = (0.0, 0.0, 0.0f64);
        for (k, g) in gain.iter().enumerate().take(m) {
            let (o, c) = (&ode.contacts[k], &x.contacts[k]);
            let own = (o.v_out / -o.v_in) / entry.e(o.v_in).unwrap().unwrap() - 1.0;
            // the exact leg's ratio moves with v_out,k: take that share out
            let slope = (k + 2 <= m).then(|| {
                (ratio(&x, k + 1) / ratio(&x, k)).ln() / (x.contacts[k + 1].v_out / c.v_out).ln()
            });
            let leg = ratio(&ode, k) / ratio(&x, k)
                - 1.0
                - slope.unwrap_or(0.0) * (o.v_out / c.v_out - 1.0);
            contacts += own * g;
            legs += leg * g;
            worst_leg = worst_leg.max(leg.abs());
        }
        let predicted = first + contacts + legs;
        eprintln!(
            "accuracy {accuracy:e}: r_{} = {:+.3e} ({:+.1} A), budget {predicted:+.3e} = first entry {first:+.2e} + contacts {contacts:+.3e} + flight legs {legs:+.3e}; gain from contact 1 {:.0}, worst leg {worst_leg:.2e} ({:.1} rtol)",
            m + 1,
            r(m),
            r(m) / accuracy,
            gain[0],
            worst_leg / rtol
        );
        // first order in r (~1e-6): the budget closes to far better than 1 %
        assert!(
            (predicted - r(m)).abs() <= 1e-2 * r(m).abs(),
            "{predicted} vs {}",
            r(m)
        );
    }
}
