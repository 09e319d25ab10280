//! A bearing run's ends and records (docs/MODEL.md section 14): the limits
//! that end it `bouncing`, the flies certificate, the loss columns that
//! close the energy balance from the files, the trace to the horizon.

use gwimpact::dynamics::{BearingSpec, Flight, Limit, StopRule, Stopped, walk};
use gwimpact::model::force::Elastic;
use gwimpact::model::{Branch, Contact, ExactMethod, Law, LawScales};
use gwimpact::{Outcome, Scene, SceneSpec, builtin_surfaces};
use std::sync::Arc;

/// The smooth surface on a 1500 um^2 pad (section 14's sizes) with the bearing `b`.
fn small(b: BearingSpec) -> SceneSpec {
    SceneSpec {
        area: 1.5e-9,
        bearing: Some(b),
        ..SceneSpec::default()
    }
}

/// The elastic law with a step budget `budget` times the usual one a stroke.
#[derive(Debug)]
struct Budgeted {
    law: Arc<Elastic>,
    budget: f64,
}

impl Law for Budgeted {
    fn contact(&self) -> Contact {
        self.law.contact()
    }
    fn scales(&self) -> LawScales {
        self.law.scales()
    }
    fn force(&self, h: f64, v: f64, branch: Branch, deepest: f64) -> f64 {
        Law::force(&*self.law, h, v, branch, deepest)
    }
    fn step_budget(&self) -> f64 {
        self.budget
    }
    fn work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> f64 {
        Law::work(&*self.law, a, b, branch, deepest)
    }
    fn step_work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> Option<f64> {
        self.law.step_work(a, b, branch, deepest)
    }
    fn exact(&self) -> ExactMethod {
        self.law.exact()
    }
}

#[test]
fn a_bearing_run_at_its_step_budget_is_bouncing_and_says_so() {
    // 1e-4 of the usual budget: 20 accepted steps a stroke, fewer than the
    // 64 a stroke this run takes on average (383 steps, 6 strokes)
    let spec = small(BearingSpec::linear(5e5, 0.05));
    let surface = &builtin_surfaces()[0];
    let budgeted =
        |budget| Scene::with_law(surface, &spec, |law| Arc::new(Budgeted { law, budget })).unwrap();
    let full = walk(&budgeted(1.0), 0.05, StopRule::Flight, None).unwrap();
    assert_eq!(full.outcome, Outcome::Flies);
    let s = budgeted(1e-4);
    let run = walk(&s, 0.05, StopRule::Flight, None).unwrap();
    assert_eq!(run.outcome, Outcome::Bouncing);
    assert_eq!(
        (run.limit, run.stopped),
        (Some(Limit::Steps), Stopped::StepBudget)
    );
    assert_eq!(Limit::Steps.to_string(), "step budget");
    // it ended where the budget ran out, the balance closed there
    let f = Flight::of(&s, 0.05, &run);
    let ke_in = 0.5 * s.spec().mass * 0.05 * 0.05;
    assert!(
        f.balance_residual.abs() <= 1e-9 * ke_in,
        "{:e}",
        f.balance_residual
    );
    // today's impact (no bearing) with the same budget: an error, as it was
    let plain = SceneSpec {
        bearing: None,
        ..spec.clone()
    };
    let s = Scene::with_law(surface, &plain, |law| {
        Arc::new(Budgeted { law, budget: 1e-4 })
    })
    .unwrap();
    let err = walk(&s, 0.05, StopRule::AtStart, None).unwrap_err();
    assert!(err.to_string().contains("step"), "{err}");
}

#[test]
fn a_horizon_just_past_a_zone_exit_ends_the_run_there() {
    // The step that leaves the zone after the first contact ends on the
    // horizon (the solver cuts its last step to the time limit), and the
    // zone crossing starts a new leg at the limit itself. That leg used to
    // run on past the limit, and the run panicked in an event's polish (a
    // step ending before it began); now it ends at the limit, bouncing.
    let surface = &builtin_surfaces()[0];
    let v = 0.5;
    let open = Scene::new(surface, &small(BearingSpec::linear(5e5, 0.05))).unwrap();
    let first = walk(&open, v, StopRule::Flight, None).unwrap();
    assert!(first.contacts.len() > 1);
    let exit = first.contacts[0].tau_out * open.time_scale();
    let ke_in = 0.5 * open.spec().mass * v * v;
    for past in [0.0, 1e-8, 1e-6, 1e-4, 1e-3] {
        let spec = SceneSpec {
            horizon: Some(exit * (1.0 + past)),
            ..small(BearingSpec::linear(5e5, 0.05))
        };
        let s = Scene::new(surface, &spec).unwrap();
        let run = walk(&s, v, StopRule::Flight, None).unwrap();
        assert_eq!(run.outcome, Outcome::Bouncing, "{past:e}");
        assert_eq!(run.limit, Some(Limit::Time), "{past:e}");
        assert_eq!(run.contacts.len(), 1, "{past:e}");
        let f = Flight::of(&s, v, &run);
        assert!(
            f.balance_residual.abs() <= 1e-9 * ke_in,
            "{past:e}: {:e}",
            f.balance_residual
        );
    }
}

/// U(h) - U(h_c) on the first loading branch [F_s sigma]: the law's E_load
/// and the conservative terms' potentials.
fn rise(s: &Scene, h_c: f64, h: f64) -> f64 {
    let mut w = -s.law().work(h_c, h, Branch::Load, None);
    for t in s.terms() {
        w -= t.work(h_c, h).unwrap_or(0.0);
    }
    w
}

#[test]
fn the_flies_certificate_sees_the_barrier_between_the_slider_and_the_zone() {
    // 150 kHz on the 1500 um^2 pad: the LJ tail outpulls the bearing just
    // outside the zone, so U rises from h_c to a barrier near 12 sigma and
    // falls to d_f. At 0.5 m/s the run flies after 16 contacts, certified
    // at a reversal between the barrier and d_f where E_f = U(h) is above
    // U(h_c) (the simple test E_f < U(h_c) fails) but below the barrier.
    let s = Scene::new(
        &builtin_surfaces()[0],
        &small(BearingSpec::linear(1.5e5, 0.05)),
    )
    .unwrap();
    let h_c = gwimpact::dynamics::scene::MIN_START_H0;
    let run = walk(&s, 0.5, StopRule::Flight, None).unwrap();
    assert_eq!((run.outcome, run.contacts.len()), (Outcome::Flies, 16));
    let v_in = 0.5 / s.velocity_scale();
    let margin = 1e-6 * 0.5 * v_in * v_in;
    let e_f = rise(&s, h_c, run.h_final);
    assert!(run.h_final > h_c && run.v_final == 0.0);
    assert!(e_f > margin, "the simple test holds too: {e_f:e}");
    let barrier = (0..=400)
        .map(|k| rise(&s, h_c, h_c + (run.h_final - h_c) * f64::from(k) / 400.0))
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(e_f < barrier - margin, "{e_f:e} vs the barrier {barrier:e}");
    // at the bottom of a flight, between the barrier and d_f
    assert!(run.h_final < s.dimless().h0);
}

/// The rows of a CSV text as maps from column to text.
fn table(text: &str) -> Vec<std::collections::HashMap<String, String>> {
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
}

#[test]
fn the_energy_balance_closes_from_the_files_alone() {
    // every loss in its own column: the bearing's damping, a damper and a
    // preload beside it, on the 1500 um^2 pad at 0.1 m/s (several contacts)
    let dir = std::env::temp_dir().join(format!("gwimpact-balance-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("contacts.csv");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gwimpact"))
        .args(["simulate", "--surface", "smooth", "--area", "1.5e-9"])
        .args(["--velocity", "0.1", "--bearing-frequency", "1e6"])
        .args(["--damping", "1e-4", "--preload", "1e-4", "--format", "csv"])
        .arg("--contacts")
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let row = &table(&String::from_utf8(out.stdout).unwrap())[0];
    let contacts = table(&std::fs::read_to_string(&file).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
    let num = |r: &std::collections::HashMap<String, String>, c: &str| -> f64 {
        r[c].parse()
            .unwrap_or_else(|_| panic!("{c} = {:?}", r.get(c)))
    };
    let losses = [
        "pull_off_loss",
        "plastic_loss",
        "tail_loss",
        "bearing_damping_loss",
        "damper_loss",
        "viscous_loss",
    ];
    let (m, v) = (num(row, "mass"), num(row, "velocity"));
    let ke_in = 0.5 * m * v * v;
    let v_final = num(row, "v_final");
    let spent: f64 = losses.iter().map(|c| num(row, c)).sum();
    let residual = ke_in - (0.5 * m * v_final * v_final + num(row, "potential_change") + spent);
    eprintln!(
        "{} contacts, {}: residual from the columns {residual:.3e} J ({:.2e} of KE_in), the row's {}",
        contacts.len(),
        row["outcome"],
        residual / ke_in,
        row["balance_residual"]
    );
    // the columns' balance is the row's residual to rounding, and closes to
    // the accuracy (1e-9 of KE_in, the default --accuracy)
    assert!((residual - num(row, "balance_residual")).abs() <= 1e-14 * ke_in);
    assert!(residual.abs() <= 1e-9 * ke_in, "{:.3e}", residual / ke_in);
    assert!(contacts.len() >= 2, "{}", contacts.len());
    // the bearing's damping and the damper take c_b and c_d of the same
    // integral of v^2 dt: their ratio is c_b / c_d (c_b = 2 zeta m w)
    let c_b = 2.0 * 0.05 * m * 2.0 * std::f64::consts::PI * 1e6;
    let ratio = num(row, "bearing_damping_loss") / num(row, "damper_loss");
    assert!(
        (ratio / (c_b / 1e-4) - 1.0).abs() < 1e-9,
        "{ratio} vs {}",
        c_b / 1e-4
    );
    // each loss is >= 0, the contacts' share of it no more than the run's
    for c in losses {
        let total = num(row, c);
        let share: f64 = contacts.iter().map(|r| num(r, c)).sum();
        assert!(total >= 0.0 && share >= 0.0, "{c}: {total} {share}");
        assert!(
            share <= total * (1.0 + 1e-12) + 1e-30,
            "{c}: {share} > {total}"
        );
    }
    assert!(num(row, "pull_off_loss") > 0.0 && num(row, "tail_loss") > 0.0);
    // the flight's certainty came at the run's end (no trace)
    assert_eq!(row["outcome"], "flies");
    assert!(num(row, "certain_time") > num(row, "last_contact_time"));
}

#[test]
fn with_a_trace_the_run_goes_on_to_the_horizon() {
    use gwimpact::dynamics::{TraceKind, TracePoint};
    for (f, v, outcome) in [(1e6, 0.2, Outcome::Flies), (3e5, 0.05, Outcome::Stuck)] {
        let s = Scene::new(&builtin_surfaces()[0], &small(BearingSpec::linear(f, 0.05))).unwrap();
        let alone = walk(&s, v, StopRule::Flight, None).unwrap();
        let mut trace: Vec<TracePoint> = Vec::new();
        let traced = walk(&s, v, StopRule::Flight, Some(&mut trace)).unwrap();
        assert_eq!((alone.outcome, traced.outcome), (outcome, outcome));
        // certain when the run alone ended; the trace to the horizon
        let end = alone.timing.unwrap().tau_end;
        assert_eq!(alone.certain_tau, end);
        assert_eq!(traced.certain_tau, end);
        let last = trace.last().unwrap();
        assert_eq!(last.sample.tau, s.dimless().max_time, "f {f}");
        assert_eq!(traced.timing.unwrap().tau_end, s.dimless().max_time);
        // the same contacts: none after the end became certain
        // (as text: a stay that did not end has NaN exit fields)
        assert_eq!(
            format!("{:?}", alone.contacts),
            format!("{:?}", traced.contacts)
        );
        let certain = trace
            .iter()
            .filter(|p| p.kind == TraceKind::Flies || p.kind == TraceKind::Stuck)
            .count();
        assert!(certain >= 1);
        assert!(trace.iter().all(|p| p.sample.tau <= s.dimless().max_time));
        assert!(trace.len() > 10);
    }
}

#[test]
fn a_bearing_runs_plot_draws_the_spacing_and_the_contacts_loops() {
    let dir = std::env::temp_dir().join(format!("gwimpact-flight-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("run.svg");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gwimpact"))
        .args(["simulate", "--surface", "smooth", "--area", "1.5e-9"])
        .args(["--velocity", "0.05", "--bearing-frequency", "5e5", "--plot"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&file).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    for text in [
        "flies after 3 contacts (certain at 4.736 us)",
        "spacing against time (to 11.84 us; the run goes on to 1.328 ms)",
        "d_f (flying height)",
        "d_c (the contact zone",
        "entries (moving in)",
        "force against gap over the contacts",
        "contact 3",
        // where the model holds (section 15)
        "past GW's light contact",
    ] {
        assert!(svg.contains(text), "{text}");
    }
}
