//! Viscoelastic summits (docs/MODEL.md section 12): the paper's law with the
//! Kuwabara-Kono dissipative term on every summit's Hertz force, clipped so
//! that it never pulls.
//!
//! One summit, compression delta, dissipative constant A \[s\]:
//! ```text
//! P = K sqrt(R) [ delta^1.5 + (3/2) A delta^0.5 d(delta)/dt ]_+       (adhesion added outside, unchanged)
//! ```
//! In the scene's units (delta in sigma, time in t_s, a = A / t_s) a summit
//! compressed by u = s - h at the slider's speed v = dh/dtau has
//! d(delta)/dtau = -v, and with b = -(3/2) a v its clipped bracket is
//! u^1.5 + u^0.5 max(b, -u). Over the GW ensemble the rate part of the force is
//! ```text
//! approach   (b >= 0):  hertz * b I_0.5(h)
//! separation (b = -c):  hertz * (J(h, c) - I_1.5(h)) = hertz * (R(h, c) - c I_0.5(h))
//!                       (by the form with the shorter window: clipped::separation)
//!                       J(h, c) = integral_{h+c}^inf [(s-h)^1.5 - c (s-h)^0.5] phi(s) ds
//!                       R(h, c) = integral_0^c sqrt(u) (c - u) phi(h + u) du
//! ```
//! (summits with u < c have stopped pushing: [`crate::model::gw::clipped`]); for the sphere
//! (u = -h, one summit) it is sqrt(u) max(b, -u) while u > 0. At v = 0 the rate
//! part is 0 exactly, so the stick rule and every work (e_energy, the losses)
//! are the paper's law's.
//!
//! The power it takes, D = -hertz * rate * v, is >= 0 on both branches (b and
//! v have opposite signs): the integrator carries its integral, the viscous
//! work, and the energy balance KE_in - KE_out = pull-off work + viscous work
//! (+ damper work) holds step by step. It includes the elastic energy a
//! clipped summit still holds when it stops pushing.
//!
//! References: Kuwabara & Kono, Jpn. J. Appl. Phys. 26 (1987) 1230;
//! Brilliantov, Spahn, Hertzsch & Poeschel, Phys. Rev. E 53 (1996) 5382;
//! Schwager & Poeschel, Phys. Rev. E 78 (2008) 051304.

use super::elastic::Elastic;
use super::law::{Branch, Contact, ExactMethod, Law, LawScales};
use crate::model::gw::clipped;
use std::sync::Arc;

/// The largest force (and power) the law returns, far beyond any state an
/// accepted step reaches (dimensionless; the sphere at 1000 m/s is ~1e13).
const FORCE_CAP: f64 = 1e200;

/// The largest [`Law::step_budget`]: 1e3 times the usual steps a stroke, the
/// budget of a = 1e3 (A = 1e3 t_s, the most overdamped summits tested); past it
/// a creeping stroke ends in the step-limit error rather than in hours of work.
pub const MAX_STEP_BUDGET: f64 = 1e3;

/// The paper's law with viscoelastic summits.
#[derive(Debug, Clone)]
pub struct Viscoelastic {
    /// the rate-free law (its tables, works and edges)
    elastic: Arc<Elastic>,
    /// the dissipative constant in units of the scene's time scale, a = A / t_s
    a: f64,
}

impl Viscoelastic {
    /// The law of dissipative constant `a` = A / t_s (> 0) on `elastic`.
    pub fn new(elastic: Arc<Elastic>, a: f64) -> Viscoelastic {
        Viscoelastic { elastic, a }
    }

    /// The rate part of the contact force at `h` moving at `v`, per unit of
    /// the Hertz coefficient (module documentation).
    #[inline]
    fn rate(&self, h: f64, v: f64) -> f64 {
        if v == 0.0 {
            // (what the arms below give, without the table: the stick rule's
            // and the energy check's rate-free force)
            return 0.0;
        }
        let b = -1.5 * self.a * v;
        match self.elastic.contact {
            Contact::Gw if b >= 0.0 => b * clipped::i_half(h),
            Contact::Gw => clipped::separation(h, -b),
            Contact::Sphere if h < 0.0 => (-h).sqrt() * b.max(h),
            Contact::Sphere => 0.0,
        }
    }
}

impl Law for Viscoelastic {
    fn contact(&self) -> Contact {
        self.elastic.contact
    }

    fn scales(&self) -> LawScales {
        self.elastic.scales()
    }

    #[inline]
    fn force(&self, h: f64, v: f64, branch: Branch, _deepest: f64) -> f64 {
        self.force_and_loss(h, v, branch, f64::INFINITY).0
    }

    /// (Both are held within +-1e200 (`FORCE_CAP`): a trial stage of a step far too
    /// long for an overdamped summit can reach speeds whose force overflows,
    /// and inf - inf in the solver's error estimate is a NaN that it can
    /// never reject its way out of; a huge finite force is rejected as usual.)
    #[inline]
    fn force_and_loss(&self, h: f64, v: f64, branch: Branch, _deepest: f64) -> (f64, f64) {
        let rate = self.elastic.coef.hertz * self.rate(h, v);
        let cap = |x: f64| x.clamp(-FORCE_CAP, FORCE_CAP);
        (cap(self.elastic.force(h, branch) + rate), cap(-rate * v))
    }

    /// max(1, a), at most [`MAX_STEP_BUDGET`]: an overdamped summit (a >> 1)
    /// creeps for ~a time scales with stable steps of ~1/a.
    fn step_budget(&self) -> f64 {
        self.a.clamp(1.0, MAX_STEP_BUDGET)
    }

    /// The rate-free force's work: the paper's law's.
    fn work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> f64 {
        Law::work(self.elastic.as_ref(), a, b, branch, deepest)
    }

    fn step_work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> Option<f64> {
        self.elastic.step_work(a, b, branch, deepest)
    }

    fn edge(&self, deepest: f64) -> Option<f64> {
        self.elastic.edge(deepest)
    }

    fn edge_ahead(&self, branch: Branch, h: f64, deepest: f64) -> Option<f64> {
        self.elastic.edge_ahead(branch, h, deepest)
    }

    fn kinks(&self, deepest: f64) -> Vec<f64> {
        self.elastic.kinks(deepest)
    }

    fn exact(&self) -> ExactMethod {
        ExactMethod::RateDependent("viscoelastic summits (their force depends on the speed)")
    }
}
