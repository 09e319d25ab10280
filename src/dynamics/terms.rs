//! Scene terms: the forces on the slider beside the interface's law, in the
//! integrator's units (h = d / sigma, V = h' = dh/dtau, forces in F_s).
//!
//! ```text
//! h'' = f(h, h'; branch, h_m) + sum_i F_i(h, h')        f: the Law (the interface alone)
//! U_i(h)  with  F_i(h, 0) = -dU_i/dh                    (a conservative term's potential)
//! D_i(h, h') = -(F_i(h, h') - F_i(h, 0)) h' >= 0        (the power a rate-dependent term takes)
//! ```
//! The preload (`F = -p`, `U = p h`) and the viscous damper (`F = -c_d h'`,
//! `D = c_d h'^2`) are the two of the library (docs/MODEL.md section 4); a
//! scene carries any number of terms ([`Scene::with_term`] adds one of one's
//! own), and the integrator carries the work of every rate-dependent one
//! as a state of its own (their totals are each stay's per-channel losses,
//! [`Losses::terms`](super::Losses::terms), and summed the run's
//! `damper_work`). The model layer knows nothing of
//! them: contact time, peak force and e_energy stay the interface's.
//!
//! [`Scene::with_term`]: super::Scene::with_term

use std::sync::Arc;

/// How the exact energy solution can use a term.
#[derive(Debug, Clone, PartialEq)]
pub enum ExactTerm {
    /// U = slope h: folded into the potential's linear coefficient (the
    /// preload), which the exact engine's bounds and roots handle
    Linear(f64),
    /// a conservative term whose potential ([`SceneTerm::potential`]) the
    /// exact engine adds to both branch potentials and marches (its force
    /// at rest must be monotone in h): the air bearing at zeta_b = 0, in the
    /// bearing's run (`exact/bearing.rs`); a scene without the bearing is refused
    Potential,
    /// the exact engine cannot solve a scene with it; why, in words that
    /// complete "which does not apply with ..." (e.g. "rate-dependent terms")
    Refused(String),
}

/// A force on the slider beside the interface's law (module documentation).
/// Signs: a positive force pushes the slider away from the disk (raises h).
pub trait SceneTerm: std::fmt::Debug + Send + Sync {
    /// F(h, v) in F_s at separation `h` \[sigma\] moving at `v` = dh/dtau
    /// \[v_s\]. The integrator adds it to the law's force in the order the
    /// scene holds its terms.
    fn force(&self, h: f64, v: f64) -> f64;

    /// The work of the rate-free part F(h, 0) as the slider moves from `from`
    /// to `to` (in F_s sigma), U(from) - U(to); `None` when the term has no
    /// potential (a pure damper). Exact and cheap: the integrator checks each
    /// step's energy with it.
    fn work(&self, from: f64, to: f64) -> Option<f64>;

    /// The potential U(h) in F_s sigma (any fixed zero), `None` when the term
    /// has none: the trace's mechanical energy adds it.
    fn potential(&self, h: f64) -> Option<f64>;

    /// True when the force depends on the speed: the integrator then carries
    /// the work it takes, the integral of [`SceneTerm::power`], as a state.
    fn rate_dependent(&self) -> bool {
        false
    }

    /// The power D(h, v) >= 0 the rate-dependent part takes from the slider
    /// (0 for a conservative term, the default).
    fn power(&self, _h: f64, _v: f64) -> f64 {
        0.0
    }

    /// ([`force`](Self::force), [`power`](Self::power)) in one call, for the
    /// integrator's right-hand side when this is the scene's one term and
    /// the state carries its work.
    fn force_and_power(&self, h: f64, v: f64) -> (f64, f64) {
        (self.force(h, v), self.power(h, v))
    }

    /// How the exact engine can use the term.
    fn exact(&self) -> ExactTerm;

    /// The h at and below which the force is undefined (`None`: defined
    /// everywhere, the default). A run whose integration fails within
    /// 1 % of the way from the start gap to it stops with
    /// [`Error::Singular`](crate::error::Error::Singular).
    fn floor(&self) -> Option<f64> {
        None
    }

    /// The force scale \[F_s\] of the term at rest (the preload's p), beside
    /// the law's attraction: the rest thresholds are 1e-9 of the largest.
    fn rest_scale(&self) -> f64 {
        0.0
    }

    /// A bound \[F_s sigma\] on the energy the term can give the slider on its
    /// way from the start gap `h0` into contact (the preload: its work down to
    /// h = -1, p (h0 + 1)); the integrator's speed bound adds it.
    fn energy_bound(&self, _h0: f64) -> f64 {
        0.0
    }

    /// The least of U over \[lo, hi\] \[F_s sigma\] (the zero of
    /// [`SceneTerm::potential`]; 0 for a term without a potential, which only
    /// takes energy), for a bearing run's per-leg speed bound (`leg_speed`).
    /// `None`, the default: the term cannot say, and the flight keeps the
    /// global bound, [`SceneTerm::energy_bound`]'s.
    fn lowest_potential(&self, _lo: f64, _hi: f64) -> Option<f64> {
        None
    }

    /// The term as a linear damped oscillator about a height, when it is one
    /// (the linear bearing): a bearing run's free flight is then integrated
    /// in its osculating frame (`osculating`). `None`, the default: it is not.
    fn harmonic(&self) -> Option<Harmonic> {
        None
    }
}

/// A term that is a linear damped oscillator about h_f (the linear bearing),
/// [`SceneTerm::harmonic`]: F = -k (h - h_f) - c h'. The reference
/// oscillation of a bearing run's free flight (`osculating`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// the flying height h_f
    pub h_f: f64,
    /// the stiffness k (omega^2 in the integrator's units)
    pub k: f64,
    /// the damping c (2 zeta omega)
    pub c: f64,
}

impl Harmonic {
    /// (alpha, w): the decay rate c/2 and the damped frequency sqrt(k - alpha^2).
    pub(super) fn rates(&self) -> (f64, f64) {
        let alpha = 0.5 * self.c;
        (alpha, (self.k - alpha * alpha).sqrt())
    }

    /// The constants (a, b) at s = 0 of the oscillation through (h, h'):
    /// a = x, b = (h' + alpha x) / w.
    pub(super) fn constants(&self, h: f64, v: f64) -> (f64, f64) {
        let (alpha, w) = self.rates();
        let x = h - self.h_f;
        (x, (v + alpha * x) / w)
    }

    /// One undamped period 2 pi / sqrt(k).
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.k.sqrt()
    }

    /// The lowest h of the oscillation through (h, h') with g = 0: h_f - R,
    /// R = sqrt(a^2 + b^2) bounding |x| from there on (a and b only decay).
    pub fn lowest(&self, h: f64, v: f64) -> f64 {
        let (a, b) = self.constants(h, v);
        self.h_f - a.hypot(b)
    }
}

/// The terms of one scene, in the order their forces are added.
pub type Terms = [Arc<dyn SceneTerm>];

/// The constant preload p = F_p / F_s towards the disk: F = -p, U = p h.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preload(pub f64);

impl SceneTerm for Preload {
    #[inline]
    fn force(&self, _h: f64, _v: f64) -> f64 {
        -self.0
    }

    #[inline]
    fn work(&self, from: f64, to: f64) -> Option<f64> {
        Some(-(self.0 * (to - from)))
    }

    fn potential(&self, h: f64) -> Option<f64> {
        Some(self.0 * h)
    }

    fn exact(&self) -> ExactTerm {
        ExactTerm::Linear(self.0)
    }

    fn rest_scale(&self) -> f64 {
        self.0
    }

    fn energy_bound(&self, h0: f64) -> f64 {
        self.0 * (h0 + 1.0)
    }

    /// U = p h is linear: its least value is at an end.
    fn lowest_potential(&self, lo: f64, hi: f64) -> Option<f64> {
        Some((self.0 * lo).min(self.0 * hi))
    }
}

/// The viscous damper c_d = c v_s / F_s: F = -c_d h', D = c_d h'^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damper(pub f64);

impl SceneTerm for Damper {
    #[inline]
    fn force(&self, _h: f64, v: f64) -> f64 {
        -(self.0 * v)
    }

    fn work(&self, _from: f64, _to: f64) -> Option<f64> {
        None
    }

    fn potential(&self, _h: f64) -> Option<f64> {
        None
    }

    fn rate_dependent(&self) -> bool {
        true
    }

    #[inline]
    fn power(&self, _h: f64, v: f64) -> f64 {
        self.0 * v * v
    }

    fn exact(&self) -> ExactTerm {
        ExactTerm::Refused("rate-dependent terms".into())
    }

    /// No potential: it only takes energy (U = 0 in the leg's bound).
    fn lowest_potential(&self, _lo: f64, _hi: f64) -> Option<f64> {
        Some(0.0)
    }
}
