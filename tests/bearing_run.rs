//! A bearing run's ends and records (docs/MODEL.md section 14): the limits
//! that end it `bouncing`, the flies certificate, the loss columns that
//! close the energy balance from the files, the trace to the horizon.

use gwimpact::dynamics::{BearingSpec, Flight, Limit, StopRule, Stopped, walk};
use gwimpact::model::force::Elastic;
use gwimpact::model::{Branch, Contact, ExactMethod, Law, LawScales};
use gwimpact::{Outcome, Scene, SceneSpec, builtin_surfaces};
use std::sync::Arc;

fn linear(frequency: f64, damping_ratio: f64) -> BearingSpec {
    BearingSpec {
        frequency,
        damping_ratio,
        load: None,
        exponent: 1.0,
    }
}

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
    let spec = small(linear(5e5, 0.05));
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
    let s = Scene::new(&builtin_surfaces()[0], &small(linear(1.5e5, 0.05))).unwrap();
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
