//! The cost of a heavily damped impact, estimated before it is run.
//!
//! With a damper the slider obeys h'' = f(h) - p - c_d h' (dimensionless,
//! c_d = c v_s / F_s = c t_s / m). The damper's eigenvalue -c_d limits an
//! explicit step: Dop853 (Dopri5) is stable only for c_d dt below about
//! [`Explicit::reach`], so wherever the slider creeps, each unit of time
//! costs at least c_d / reach steps of [`Explicit::evals`] evaluations,
//! whatever the accuracy asked (the stiffness detection is off:
//! `integrator`).
//!
//! An overdamped slider creeps on its way in: the damper stops its free
//! flight after a gap V_in / c_d, and from there the attraction pulls it at
//! the speed where damping and force balance, h' = (f - p) / c_d, until f - p
//! no longer pulls (contact) or the creeping speed falls below the rest
//! speed (`strokes`: 1e-9 of the largest speed). So
//! ```text
//! h_s     = h0 - V_in / c_d                      (where the free flight ends)
//! tau     = integral_{h_e}^{h_s} c_d / |f_load(h) - p| dh
//! steps  ~= integral dtau / dt,   dt = reach / c_d, or the free flight's
//!           step cap 4 / (largest speed) where that is shorter (above the
//!           contact zone, [`Simulator::step_cap`])
//! evals  ~= evals_per_step * steps
//! ```
//! with |f - p| floored at c_d v_rest (below it the slider counts as at
//! rest). The estimate counts the creep in only (an impact that reaches
//! contact by free flight creeps little), and checks itself against the
//! measured counts (tests/creep.rs).

use super::integrator::MIN_STEPS_PER_STROKE;
use super::run::StopRule;
use super::scene::Scene;
use super::solver::Method;
use super::stroke_walk::CONTACT_ZONE_H;
use super::strokes::Simulator;
use crate::model::Branch;

/// An explicit method's stability on the damper's eigenvalue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Explicit {
    /// c_d dt of its accepted steps where stability, not accuracy, sets them
    /// (measured on y' = -y by the unit test below)
    pub reach: f64,
    /// evaluations per accepted step
    pub evals: f64,
}

impl Explicit {
    /// The method's stability, `None` for fixed-step RK4 (its cost is set by its step).
    pub fn of(method: Method) -> Option<Explicit> {
        match method {
            Method::Dop853 => Some(Explicit {
                reach: DOP853_REACH,
                evals: 12.0,
            }),
            Method::Dopri5 => Some(Explicit {
                reach: DOPRI5_REACH,
                evals: 6.0,
            }),
            Method::Rk4 => None,
        }
    }
}

/// Dop853's mean c_d dt where stability sets its steps (6.39 measured on
/// y' = -y with the integrator's controller; its stability region reaches a
/// little further along the negative real axis).
const DOP853_REACH: f64 = 6.4;

/// The same for Dopri5 (3.31 measured).
const DOPRI5_REACH: f64 = 3.3;

/// Creep steps of the quadrature per sigma (the force varies on the scale sigma).
const CELLS_PER_SIGMA: f64 = 100.0;

/// The deepest h the quadrature goes to: well inside contact, where the
/// Hertz term has long overcome any attraction.
const DEEPEST: f64 = -40.0;

/// The estimated evaluations of the creep into contact of an impact of
/// `scene` at `velocity` [m/s], and the dimensionless creep time; `None`
/// without a damper or for RK4.
pub fn creep_cost(scene: &Scene, velocity: f64) -> Option<(f64, f64)> {
    let dl = scene.dimless();
    let c = dl.damping?;
    let method = Explicit::of(scene.spec().solver.method)?;
    let sim = Simulator {
        law: scene.law(),
        terms: scene.terms(),
        lossy: scene.lossy_terms(),
        scene: dl,
        v_in: velocity / scene.velocity_scale(),
        solver: scene.spec().solver,
        max_reversals: scene.spec().max_reversals,
        stop: StopRule::AtStart,
        bearing: scene.spec().bearing.is_some(),
    };
    let pull = |h: f64| sim.accel((Branch::Load, f64::INFINITY), h, 0.0);
    let floor = c * 1e-9 * sim.v_in;
    let (stable, cap) = (method.reach / c, sim.step_cap());
    let dh = 1.0 / CELLS_PER_SIGMA;
    let (mut tau, mut steps) = (0.0, 0.0);
    let mut h = dl.h0 - sim.v_in / c;
    while h > DEEPEST {
        let f = pull(h - 0.5 * dh);
        if f >= -floor {
            break;
        }
        let dtau = c * dh / -f;
        let step = if h > CONTACT_ZONE_H {
            stable.min(cap)
        } else {
            stable
        };
        tau += dtau;
        steps += dtau / step;
        h -= dh;
    }
    Some((method.evals * steps, tau))
}

/// Impacts estimated to take more evaluations than this draw a warning (an
/// undamped or lightly damped impact takes about 1e3).
pub const WARN_EVALS: f64 = 1e5;

/// The warning before a run of `scene` at `velocities` [m/s] whose creep
/// ([`creep_cost`]) is estimated past [`WARN_EVALS`] evaluations at some
/// speed: what the damper costs and why, and whether a stroke will reach the
/// step limit (where the run fails).
pub fn warning(scene: &Scene, velocities: &[f64]) -> Option<String> {
    let c = scene.spec().terms.damping?;
    let method = Explicit::of(scene.spec().solver.method)?;
    let costs: Vec<f64> = velocities
        .iter()
        .filter_map(|&v| creep_cost(scene, v).map(|(evals, _)| evals))
        .collect();
    let worst = costs.iter().copied().fold(0.0, f64::max);
    if worst < WARN_EVALS {
        return None;
    }
    let total: f64 = costs.iter().sum();
    let limit = f64::from(MIN_STEPS_PER_STROKE) * scene.law().step_budget();
    let fails = if worst / method.evals > limit {
        format!("; past {limit:.0} steps in one stroke the run fails, so expect errors")
    } else {
        String::new()
    };
    let per = if costs.len() > 1 {
        format!(
            "up to {worst:.1e} evaluations per impact ({total:.1e} for the {} speeds)",
            costs.len()
        )
    } else {
        format!("about {worst:.1e} evaluations")
    };
    Some(format!(
        "damping {c} N s/m overdamps the slider: the explicit solver's steps are held to \
         c dt / m < {:.1} by its stability, so the creep into contact takes {per} \
         (an undamped impact takes about 1e3){fails}",
        method.reach
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ode_solvers::{Dop853, Dopri5, OutputType, System, Vector1};

    struct Decay(f64);

    impl System<f64, Vector1<f64>> for Decay {
        fn system(&self, _t: f64, y: &Vector1<f64>, dy: &mut Vector1<f64>) {
            dy[0] = -self.0 * y[0];
        }
    }

    /// On y' = -lambda y with y kept at order 1 by a large atol (so accuracy
    /// never limits the step), the mean lambda dt of the accepted steps is
    /// the method's reach, within 10 %.
    #[test]
    fn the_reach_is_what_the_methods_step_at() {
        let lambda = 1e4;
        let (t1, tol) = (10.0, 1e-2);
        let y0 = Vector1::new(1.0);
        // the controllers of `integrator` (Hairer's), stiffness detection off
        let (n_max, off) = (u32::MAX, u32::MAX);
        let s853 = Dop853::from_param(
            Decay(lambda),
            0.0,
            t1,
            0.0,
            y0,
            tol,
            1.0,
            0.9,
            0.0,
            0.333,
            6.0,
            t1,
            0.0,
            n_max,
            off,
            OutputType::Sparse,
        )
        .integrate()
        .unwrap();
        let s5 = Dopri5::from_param(
            Decay(lambda),
            0.0,
            t1,
            0.0,
            y0,
            tol,
            1.0,
            0.9,
            0.04,
            0.2,
            10.0,
            t1,
            0.0,
            n_max,
            off,
            OutputType::Sparse,
        )
        .integrate()
        .unwrap();
        for (stats, method) in [(s853, Method::Dop853), (s5, Method::Dopri5)] {
            let e = Explicit::of(method).unwrap();
            let steps = f64::from(stats.accepted_steps);
            let reach = lambda * t1 / steps;
            assert!(
                (reach / e.reach - 1.0).abs() < 0.1,
                "{method:?}: lambda dt = {reach} against {}",
                e.reach
            );
            let evals = f64::from(stats.num_eval) / (steps + f64::from(stats.rejected_steps));
            assert!(
                (evals / e.evals - 1.0).abs() < 0.05,
                "{method:?}: {evals} per step"
            );
        }
    }
}
