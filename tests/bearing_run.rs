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
