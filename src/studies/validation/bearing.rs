//! The air bearing (docs/MODEL.md section 14): the damped oscillator in
//! closed form, f_b -> 0 against today's impact at the zone's edge, the
//! ODE against the exact engine over many contacts (zeta_b = 0), and the
//! energy balance on every run of a scan. All on section 14's 1500 um^2
//! pad on the smooth HDI.

use super::check::{Check, Size, list_phrase, worst};
use crate::dynamics::{BearingSpec, Flight, Scene, SceneSpec, StopRule, TracePoint, walk};
use crate::error::Result;
use crate::input::builtin_surfaces;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Section 14's pad [m^2].
const AREA: f64 = 1.5e-9;

/// The smooth HDI's scene on the pad with the bearing `b` and `spec`'s rest.
fn scene(b: BearingSpec, spec: SceneSpec) -> Result<Scene> {
    Scene::new(
        &builtin_surfaces()[0],
        &SceneSpec {
            area: AREA,
            bearing: Some(b),
            ..spec
        },
    )
}

/// (frequency [Hz], zeta) of the oscillator check, quick.
const OSCILLATORS_QUICK: &[(f64, f64)] = &[(1e5, 0.05)];
/// The same, full.
const OSCILLATORS_FULL: &[(f64, f64)] = &[
    (1e5, 0.0),
    (1e5, 0.05),
    (1e5, 0.3),
    (3e5, 0.05),
    (1e6, 0.05),
];

/// No contact, no adhesion: the trace of 20 periods against x(t) =
/// -(v/w_d) exp(-zeta w t) sin(w_d t) (its x over the amplitude v/w, its
/// speed over v).
pub fn oscillator(size: Size) -> Result<Check> {
    let cases = if size == Size::Quick {
        OSCILLATORS_QUICK
    } else {
        OSCILLATORS_FULL
    };
    let errors: Vec<f64> = cases
        .par_iter()
        .map(|&(f, zeta)| {
            // the amplitude 1e-4 m/s / w is far short of the zone's edge
            let v = 1e-4 * f / 1e5;
            let spec = SceneSpec {
                adhesion: false,
                horizon: Some(20.0 / f),
                ..SceneSpec::default()
            };
            let s = scene(BearingSpec::linear(f, zeta), spec)?;
            let mut trace: Vec<TracePoint> = Vec::new();
            walk(&s, v, StopRule::Horizon, Some(&mut trace))?;
            let (sigma, ts, vs) = (s.surface().sigma, s.time_scale(), s.velocity_scale());
            let h0 = s.dimless().h0;
            let w = 2.0 * PI * f;
            let wd = w * (1.0 - zeta * zeta).sqrt();
            Ok(worst(trace.iter().map(|p| {
                let t = p.sample.tau * ts;
                let decay = (-zeta * w * t).exp();
                let x = -(v / wd) * decay * (wd * t).sin();
                let xdot = -(v / wd) * decay * (wd * (wd * t).cos() - zeta * w * (wd * t).sin());
                let dx = ((p.sample.h - h0) * sigma - x).abs() / (v / w);
                let dv = (p.sample.v * vs - xdot).abs() / v;
                dx.max(dv)
            })))
        })
        .collect::<Result<_>>()?;
    let phrase: Vec<String> = cases
        .iter()
        .map(|(f, z)| format!("{} Hz zeta {z}", crate::error::show(*f)))
        .collect();
    Ok(Check {
        check: "air bearing: the damped oscillator",
        reference: "x(t) = -(v/w_d) exp(-zeta w t) sin(w_d t) (section 14)",
        scenes: format!(
            "smooth, area {} m^2, no adhesion, no contact, 20 periods: {}",
            crate::error::show(AREA),
            phrase.join(", ")
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 1e-8,
        error: "max over the trace of |x - x_exact| / (v/w) and |v - v_exact| / v_in: the default accuracy (1e-9 per step's speed) held over 20 periods of free flight, with 10x for its growth",
    })
}

/// The bearing frequencies [Hz] of the f_b -> 0 check (each half the one before).
const SMALL_FREQUENCIES: [f64; 2] = [4e3, 2e3];

/// The speeds [m/s] of the f_b -> 0 check, quick and full.
const LIMIT_SPEEDS: (&[f64], &[f64]) = (&[0.1], &[0.05, 0.1, 0.3, 1.0]);

/// The first contact's speeds at the zone's edge against today's impact's
/// (no bearing) at the same speed, at the default damping: the difference
/// falls as f_b, the bearing's damping c_b = 2 zeta_b sqrt(k_b m) ~ f_b
/// taking the largest share (the spring's force and work scale with
/// k_b ~ f_b^2, the rate at zeta_b = 0). Measured: the exponent of the
/// fall between the two frequencies.
pub fn small_frequency_limit(size: Size) -> Result<Check> {
    let speeds = if size == Size::Quick {
        LIMIT_SPEEDS.0
    } else {
        LIMIT_SPEEDS.1
    };
    let errors: Vec<f64> = speeds
        .par_iter()
        .map(|&v| {
            let spec = SceneSpec {
                area: AREA,
                ..SceneSpec::default()
            };
            let today = Scene::new(&builtin_surfaces()[0], &spec)?;
            let first = walk(&today, v, StopRule::AtStart, None)?.contacts[0];
            let gap = |f: f64| -> Result<f64> {
                // the horizon a tenth of a period: the first contact only
                let spec = SceneSpec {
                    horizon: Some(0.1 / f),
                    ..SceneSpec::default()
                };
                let zeta = crate::dynamics::bearing::DEFAULT_DAMPING_RATIO;
                let s = scene(BearingSpec::linear(f, zeta), spec)?;
                let c = walk(&s, v, StopRule::Flight, None)?.contacts[0];
                let v_in = v / s.velocity_scale();
                Ok(((c.v_in - first.v_in).abs() + (c.v_out - first.v_out).abs()) / v_in)
            };
            let (d1, d2) = (gap(SMALL_FREQUENCIES[0])?, gap(SMALL_FREQUENCIES[1])?);
            // the exponent p of d ~ f^p between the two frequencies
            let p = (d1 / d2).log2();
            Ok((p - 1.0).abs())
        })
        .collect::<Result<_>>()?;
    Ok(Check {
        check: "air bearing: f_b -> 0 is today's impact",
        reference: "today's impact (no bearing), its first stay's speeds at the zone's edge",
        scenes: format!(
            "smooth, area {} m^2, zeta 0.05, f_b = {} Hz, speeds {} m/s",
            crate::error::show(AREA),
            list_phrase(&SMALL_FREQUENCIES),
            list_phrase(speeds)
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 0.05,
        error: "|p - 1|, p the exponent of |dv_in| + |dv_out| ~ f_b^p between the two frequencies (the damping's c_b ~ f_b; the differences, 1e-6 of v_in and more, are far above the ODE's error)",
    })
}

/// (frequency [Hz], adhesion, speed [m/s]) of the engines check, quick.
const ENGINE_RUNS_QUICK: &[(f64, bool, f64)] = &[(5e5, true, 0.05), (1e6, false, 0.2)];
/// The same, full.
const ENGINE_RUNS_FULL: &[(f64, bool, f64)] = &[
    (5e5, true, 0.05),
    (1e6, false, 0.2),
    (3e5, false, 0.05),
    (1e6, true, 0.2),
    (3e5, true, 0.1),
];

/// zeta_b = 0: the ODE's contacts against the exact engine's, contact by
/// contact (the same outcome and count, or the check fails with NaN).
pub fn engines(size: Size) -> Result<Check> {
    let runs = if size == Size::Quick {
        ENGINE_RUNS_QUICK
    } else {
        ENGINE_RUNS_FULL
    };
    let errors: Vec<(f64, usize)> = runs
        .par_iter()
        .map(|&(f, adhesion, v)| {
            let spec = SceneSpec {
                adhesion,
                ..SceneSpec::default()
            };
            let s = scene(BearingSpec::linear(f, 0.0), spec)?;
            let ode = walk(&s, v, StopRule::Flight, None)?;
            let x = crate::dynamics::exact::solve(&s, v)?;
            if (ode.outcome, ode.contacts.len()) != (x.outcome, x.contacts.len()) {
                return Ok((f64::NAN, 0));
            }
            let v_in = v / s.velocity_scale();
            let d = |a: f64, b: f64| {
                if a.is_nan() && b.is_nan() {
                    0.0
                } else {
                    (a - b).abs()
                }
            };
            let e = worst(
                ode.contacts
                    .iter()
                    .zip(&x.contacts)
                    .map(|(o, c)| d(o.v_in, c.v_in).max(d(o.v_out, c.v_out)) / v_in),
            );
            Ok((e, x.contacts.len()))
        })
        .collect::<Result<_>>()?;
    let contacts: usize = errors.iter().map(|e| e.1).sum();
    let phrase: Vec<String> = runs
        .iter()
        .map(|(f, a, v)| {
            let adh = if *a { "" } else { " no adhesion" };
            format!("{} Hz{adh} {v} m/s", crate::error::show(*f))
        })
        .collect();
    Ok(Check {
        check: "air bearing: ODE against the exact engine over many contacts",
        reference: "the exact bearing run (zeta_b = 0: potentials and quadrature, no stepping)",
        scenes: format!(
            "smooth, area {} m^2, linear, zeta 0, {contacts} contacts in all: {}",
            crate::error::show(AREA),
            phrase.join(", ")
        ),
        cases: contacts,
        worst_error: worst(errors.iter().map(|e| e.0)),
        tolerance: 1e-8,
        error: "max |v_ode - v_exact| / v_in of every contact's speeds at the zone's edge, each crossing polished as an event: the ODE's error carried over hundreds of contacts (measured up to 1.0e-9 at the default accuracy 1e-9, docs/MODEL.md section 14)",
    })
}

/// The frequencies [Hz] and speeds [m/s] of the balance scan, quick and full.
const SCAN: (&[f64], &[f64], &[f64], &[f64]) = (
    &[3e5, 1e6],
    &[0.05, 0.2],
    &[1e5, 3e5, 1e6],
    &[0.01, 0.05, 0.1, 0.2, 0.5],
);

/// The energy balance m v_in^2/2 = m v^2/2 + U(d) - U(d_f) + every loss at
/// the end of every run of a scan (default damping): its residual over the
/// impact energy.
pub fn energy_balance(size: Size) -> Result<Check> {
    let (fs, vs) = if size == Size::Quick {
        (SCAN.0, SCAN.1)
    } else {
        (SCAN.2, SCAN.3)
    };
    let pairs: Vec<(f64, f64)> = fs
        .iter()
        .flat_map(|&f| vs.iter().map(move |&v| (f, v)))
        .collect();
    let errors: Vec<f64> = pairs
        .par_iter()
        .map(|&(f, v)| {
            let s = scene(
                BearingSpec::linear(f, crate::dynamics::bearing::DEFAULT_DAMPING_RATIO),
                SceneSpec::default(),
            )?;
            let run = walk(&s, v, StopRule::Flight, None)?;
            let flight = Flight::of(&s, v, &run);
            Ok(flight.balance_residual.abs() / (0.5 * s.spec().mass * v * v))
        })
        .collect::<Result<_>>()?;
    Ok(Check {
        check: "air bearing: the energy balance of every run",
        reference: "m v_in^2/2 = m v^2/2 + U(d) - U(d_f) + every loss (section 14)",
        scenes: format!(
            "smooth, area {} m^2, linear, zeta 0.05, f_b = {} Hz x speeds {} m/s",
            crate::error::show(AREA),
            list_phrase(fs),
            list_phrase(vs)
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 1e-9,
        error: "|residual| / (m v_in^2 / 2) at the end of the run: the integrator's energy error, at most the default accuracy 1e-9",
    })
}
