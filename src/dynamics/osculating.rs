//! A linear bearing's free flight by variation of constants: the solver
//! integrates the slowly moving constants of the damped oscillation, not the
//! oscillation itself (docs/MODEL.md section 14, "free flight").
//!
//! ```text
//! h'' = -k x - c h' + g(h, h')        x = h - h_f,  g = the law's force + the conservative terms'
//! alpha = c/2,  w = sqrt(k - alpha^2),  s = tau - tau_0 (the solver run's start),  theta = w s
//! x  = a cos(theta) + b sin(theta)                              (osculating: both hold at every s)
//! h' = -(alpha a - w b) cos(theta) - (alpha b + w a) sin(theta)
//! a' = -alpha a - g sin(theta) / w,    b' = -alpha b + g cos(theta) / w
//! P' = g h'                           (the work of g since tau_0)
//! W_b = E(tau_0) - E(s) + P,   E = h'^2 / 2 + k x^2 / 2          (the bearing damper's work)
//! ```
//! With g = 0, a and b only decay as e^{-alpha s}: the solver's steps follow
//! g, which far above the contact zone is the adhesion's weak tail, rather
//! than the oscillation. Its local error scales with g / (k x), so at the
//! same tolerance the steps are longer and the flight more accurate than the
//! direct h'' it replaces.
//!
//! The error norm is relative, per component. a and b each pass through 0
//! (b is 0 at a reversal without damping), where a relative tolerance on
//! their own size would be no tolerance at all, so the state carries them
//! offset by K = R_0 + h_f, R_0 = sqrt(a_0^2 + b_0^2) their size at the
//! run's start: a + K and b + K lie in [h_f, 2 R_0 + h_f] while the
//! amplitude stays below R_0, as it does (the flight's energy never grows but
//! for the adhesion's pull, a small part of it). So x is held to rtol K,
//! about what the direct state's rtol |h| holds it to at the top of the
//! swing, and never tighter than rtol h_f when the swing has died away
//! (where a tolerance on R_0 alone would ask for ever more steps to follow a
//! motion of nothing). P is offset by k K^2 / 2, the energy of a swing of K,
//! as the direct state's works are (a stroke's `work_scale`). The
//! offsets cost a few bits of the constants' 53.
//!
//! Samples reach the stroke's recorder as (tau, h, h', h''), h'' from the
//! derivative at the step's end (no evaluation of its own), so the events,
//! the energy check and the trace work as for the direct state: the energy
//! check's dE becomes P's step less the exact work of g, a check on the path.

use super::terms::Harmonic;
use nalgebra::SVector;

/// The reference oscillation of one solver run from (tau_0, h_0, h'_0).
#[derive(Debug, Clone, Copy)]
pub struct Frame {
    /// the oscillator
    osc: Harmonic,
    /// alpha = c / 2
    alpha: f64,
    /// the damped frequency w = sqrt(k - alpha^2)
    w: f64,
    /// the run's start
    tau0: f64,
    /// the constants' offset, K = R_0 + h_f
    offset: f64,
    /// E(tau_0) less P's offset k K^2 / 2
    p_base: f64,
}

impl Frame {
    /// The frame of a run starting at `tau0` in (`h`, `v`), and the state
    /// (a + K, b + K, k K^2 / 2) there.
    pub fn start(osc: Harmonic, tau0: f64, h: f64, v: f64) -> (Frame, SVector<f64, 3>) {
        let (alpha, w) = osc.rates();
        let (a, b) = osc.constants(h, v);
        let offset = a.hypot(b) + osc.h_f;
        let p0 = 0.5 * osc.k * offset * offset;
        let frame = Frame {
            osc,
            alpha,
            w,
            tau0,
            offset,
            p_base: frame_energy(osc.k, a, v) - p0,
        };
        (frame, SVector::from([a + offset, b + offset, p0]))
    }

    /// (h, h', a, b, sin theta, cos theta) of the state `y` at `tau`.
    #[inline]
    fn unpack(&self, tau: f64, y: &SVector<f64, 3>) -> (f64, f64, f64, f64, f64, f64) {
        let (a, b) = (y[0] - self.offset, y[1] - self.offset);
        let (sin, cos) = (self.w * (tau - self.tau0)).sin_cos();
        let x = a * cos + b * sin;
        let v = -(self.alpha * a - self.w * b) * cos - (self.alpha * b + self.w * a) * sin;
        (self.osc.h_f + x, v, a, b, sin, cos)
    }

    /// The bearing's force -k x - c h'.
    #[inline]
    fn bearing(&self, h: f64, v: f64) -> f64 {
        -self.osc.k * (h - self.osc.h_f) - self.osc.c * v
    }

    /// The damper's work since tau_0 at (h, h') where P's state is `p`.
    pub fn damper_work(&self, h: f64, v: f64, p: f64) -> f64 {
        p + self.p_base - frame_energy(self.osc.k, h - self.osc.h_f, v)
    }

    /// The state's derivative at `tau` into `dy`: a', b' and P' from g, the
    /// acceleration `accel(h, h')` less the bearing's force.
    #[inline]
    pub fn derivative(
        &self,
        tau: f64,
        y: &SVector<f64, 3>,
        accel: impl FnOnce(f64, f64) -> f64,
        dy: &mut SVector<f64, 3>,
    ) {
        let (h, v, a, b, sin, cos) = self.unpack(tau, y);
        let g = accel(h, v) - self.bearing(h, v);
        dy[0] = -self.alpha * a - g * sin / self.w;
        dy[1] = -self.alpha * b + g * cos / self.w;
        dy[2] = g * v;
    }

    /// A step's end at `tau`: (h, h', h''), with g read back from the
    /// derivative `dy` there (the solver's last evaluation), so that h''
    /// costs no evaluation.
    pub fn sample(&self, tau: f64, y: &SVector<f64, 3>, dy: &SVector<f64, 3>) -> (f64, f64, f64) {
        let (h, v, a, b, sin, cos) = self.unpack(tau, y);
        let g = self.w * ((dy[1] + self.alpha * b) * cos - (dy[0] + self.alpha * a) * sin);
        (h, v, self.bearing(h, v) + g)
    }
}

/// E = h'^2 / 2 + k x^2 / 2, the oscillator's energy.
fn frame_energy(k: f64, x: f64, v: f64) -> f64 {
    0.5 * (v * v + k * x * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The orbit's lowest point: the amplitude from a turning point, and
    /// from d_f at speed w R.
    #[test]
    fn the_lowest_point_is_the_amplitude_below_h_f() {
        let osc = Harmonic {
            h_f: 20.0,
            k: 0.04,
            c: 0.0,
        };
        assert_eq!(osc.lowest(23.0, 0.0), 17.0);
        assert!((osc.lowest(20.0, -0.2 * 4.0) - 16.0).abs() < 1e-14);
    }

    /// With g = 0 the constants only decay, and (h, h') is the closed-form
    /// damped oscillation from the start state.
    #[test]
    fn the_frame_is_the_damped_oscillation() {
        let osc = Harmonic {
            h_f: 20.0,
            k: 0.04,
            c: 0.02,
        };
        let (h0, v0, tau0) = (23.0, -1.5, 7.0);
        let (frame, y) = Frame::start(osc, tau0, h0, v0);
        let (h, v, ..) = frame.unpack(tau0, &y);
        assert!((h - h0).abs() < 1e-14 * h0 && (v - v0).abs() < 1e-14);
        assert!(frame.damper_work(h0, v0, y[2]).abs() <= 4.0 * f64::EPSILON * y[2]);
        // decay the constants by hand: y_i(s) = (y_i - K) e^{-alpha s} + K
        let s: f64 = 13.0;
        let decay = (-frame.alpha * s).exp();
        let ys = SVector::from([
            (y[0] - frame.offset) * decay + frame.offset,
            (y[1] - frame.offset) * decay + frame.offset,
            y[2],
        ]);
        let (h, v, ..) = frame.unpack(tau0 + s, &ys);
        // closed form: x = e^{-alpha s} (x0 cos ws + (v0 + alpha x0)/w sin ws)
        let (x0, w, al) = (h0 - 20.0, frame.w, frame.alpha);
        let x = decay * (x0 * (w * s).cos() + (v0 + al * x0) / w * (w * s).sin());
        let dx = 1e-6;
        let xp =
            |t: f64| (-al * t).exp() * (x0 * (w * t).cos() + (v0 + al * x0) / w * (w * t).sin());
        let vx = (xp(s + dx) - xp(s - dx)) / (2.0 * dx);
        assert!((h - 20.0 - x).abs() < 1e-13, "{h} {x}");
        assert!((v - vx).abs() < 1e-8, "{v} {vx}");
    }
}
