//! The lubricant meniscus (docs/MODEL.md, the lubricant meniscus): its hold
//! P_m and its work W_m against a sum over the wetted summits that shares no
//! GW integral with the law, the first bounce's energy balance, gamma_L = 0
//! against the law without the meniscus, the ODE against the exact solution.

use super::check::{Check, Size, list_phrase, scene_phrase, table1_phrase, worst};
use crate::dynamics::solver::DEFAULT_ACCURACY;
use crate::dynamics::{Outcome, Scene, SceneSpec, Terms, impact};
use crate::error::Result;
use crate::input::builtin_surfaces;
use crate::model::meniscus::Meniscus;
use crate::model::{Branch, Contact, Surface};
use crate::numerics::quadrature::{composite, gl8};
use rayon::prelude::*;
use std::f64::consts::PI;

/// The speeds of the impact checks [m/s], quick and full (all rebound once
/// on the three surfaces with the meniscus: its v_c is ~0.05 m/s).
const SPEEDS: (&[f64], &[f64]) = (&[0.1, 1.0], &[0.08, 0.1, 0.3, 1.0, 3.0]);

/// The sphere's speeds [m/s] (its v_c is far lower), quick and full.
const SPHERE_SPEEDS: (&[f64], &[f64]) = (&[2e-3, 0.1], &[1e-3, 2e-3, 1e-2, 0.1, 1.0]);

/// The scene with the default meniscus.
fn wet(s: &Surface, contact: Contact, adhesion: bool, viscoelastic: Option<f64>) -> Result<Scene> {
    Scene::new(
        s,
        &SceneSpec {
            contact,
            adhesion,
            meniscus: Some(Meniscus::default()),
            terms: Terms {
                viscoelastic,
                ..Terms::default()
            },
            ..SceneSpec::default()
        },
    )
}

/// The standard normal density.
fn phi(s: f64) -> f64 {
    (-0.5 * s * s).exp() / (2.0 * PI).sqrt()
}

/// integral_lo^inf f(s) phi(s) ds by Gauss-Legendre on panels of 0.1 sigma
/// over 14 sigma of the Gaussian (phi(7) = 9e-12 of phi(0), the tail beyond
/// is below 1e-12 of the integral's size).
fn gaussian(lo: f64, f: impl Fn(f64) -> f64) -> f64 {
    composite(gl8(), lo, lo.max(-7.0) + 14.0, |_| 0.1, |s| f(s) * phi(s))
}

/// The GW meniscus hold at h [N], summed over the summits: eta A_n phi(s) ds
/// summits at height s, each wetted one (s > h - t_m0) holding with
/// 2 pi R gamma_L (1 + cos theta).
fn hold_sum(s: &Surface, m: &Meniscus, area: f64, h: f64) -> f64 {
    let t_m0 = m.mobile_fraction * s.t / s.sigma;
    s.eta * area * m.summit_hold(s.r) * gaussian(h - t_m0, |_| 1.0)
}

/// P_m(h) of the law (its unload table less its load table, no adhesion)
/// against the summits' sum, and W_m of impacts against the sum integrated
/// from h_min out to h0; relative to the hold's scale and to W_m.
pub fn hold_and_work(size: Size) -> Result<Check> {
    let m = Meniscus::default();
    let area = SceneSpec::default().area;
    let speeds = pick(size, SPEEDS);
    let mut errors = Vec::new();
    for s in builtin_surfaces() {
        let scene = wet(&s, Contact::Gw, false, None)?;
        let (law, fs) = (scene.law(), scene.force_scale());
        let scale = s.eta * area * m.summit_hold(s.r);
        for k in -40..=40 {
            let h = k as f64 * 0.25;
            let p =
                (law.force(h, 0.0, Branch::Load, h) - law.force(h, 0.0, Branch::Unload, h)) * fs;
            errors.push((p - hold_sum(&s, &m, area, h)).abs() / scale);
        }
        let h0 = scene.dimless().h0;
        for &v in speeds {
            let r = impact(&scene, v, None)?;
            let w = r.meniscus_work.unwrap_or(f64::NAN);
            let want =
                s.sigma * composite(gl8(), r.h_min, h0, |_| 0.05, |h| hold_sum(&s, &m, area, h));
            errors.push((w - want).abs() / want);
        }
    }
    Ok(Check {
        check: "meniscus: hold P_m(h) and work W_m",
        reference: "the sum over the wetted summits (s > h - t_m0), each holding with 2 pi R gamma_L (1 + cos theta), by its own quadrature (no GW integral)",
        scenes: format!(
            "GW ensemble, elastic law, meniscus (gamma_L 0.024 N/m, theta 0, mobile fraction 1), no LJ adhesion, on {}; {}; h = -10 to 10 sigma by 0.25; W_m of impacts at {} m/s",
            table1_phrase(),
            scene_phrase(&SceneSpec::default()),
            list_phrase(speeds)
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 1e-10,
        error: "|P_m - sum| / (eta A_n 2 pi R gamma_L (1 + cos theta)) and |W_m - integral| / W_m; the tables' interpolation (~1e-13) and the quadratures (~1e-15)",
    })
}

/// KE_in - KE_out = pull-off work + W_m (+ viscous work with viscoelastic
/// summits) on single-bounce rebounds, the GW ensemble and the sphere, with
/// and without the LJ adhesion; relative to the impact energy.
pub fn energy_balance(size: Size) -> Result<Check> {
    let mut cases = Vec::new();
    for s in builtin_surfaces() {
        for (contact, speeds, visco) in [
            (Contact::Gw, pick(size, SPEEDS), 1e-9),
            (Contact::Sphere, pick(size, SPHERE_SPEEDS), 3e-5),
        ] {
            for adhesion in [true, false] {
                for a in [None, Some(visco)] {
                    cases.extend(speeds.iter().map(|&v| (s.clone(), contact, adhesion, a, v)));
                }
            }
        }
    }
    let errors = cases
        .par_iter()
        .map(|(s, contact, adhesion, a, v)| balance_error(s, *contact, *adhesion, *a, *v))
        .collect::<Result<Vec<_>>>()?;
    let errors: Vec<f64> = errors.into_iter().flatten().collect();
    Ok(Check {
        check: "meniscus: first-bounce energy balance",
        reference: "KE_in - KE_out = pull-off work + W_m (+ viscous work) (conservation of energy)",
        scenes: format!(
            "GW ensemble and sphere, elastic and viscoelastic summits (A = 1e-9 s; sphere 3e-5 s), meniscus (defaults), LJ adhesion on and off, on {}; {}; speeds {} m/s (GW), {} m/s (sphere); single-bounce rebounds only",
            table1_phrase(),
            scene_phrase(&SceneSpec::default()),
            list_phrase(pick(size, SPEEDS)),
            list_phrase(pick(size, SPHERE_SPEEDS))
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 2.0 * DEFAULT_ACCURACY,
        error: "|KE_in - KE_out - W_pull-off - W_m - W_viscous| / KE_in over single-bounce rebounds; the default accuracy on e, twice (KE goes as e^2)",
    })
}

/// The balance's error of one impact (`None` unless a single-bounce rebound).
/// The pull-off work is gamma's alone: the law's hysteresis less W_m.
fn balance_error(
    s: &Surface,
    contact: Contact,
    adhesion: bool,
    a: Option<f64>,
    v: f64,
) -> Result<Option<f64>> {
    let scene = wet(s, contact, adhesion, a)?;
    let r = impact(&scene, v, None)?;
    if r.outcome != Outcome::Rebound || r.reversals != 1 {
        return Ok(None);
    }
    let (law, h0) = (scene.law(), scene.dimless().h0);
    let joules = scene.force_scale() * s.sigma;
    let hysteresis = (law.work(r.h_min, h0, Branch::Load, None)
        - law.work(r.h_min, h0, Branch::Unload, Some(r.h_min)))
        * joules;
    let w_m = r.meniscus_work.unwrap_or(f64::NAN);
    let pull_off = hysteresis - w_m;
    let m = scene.spec().mass;
    let (ke_in, ke_out) = (0.5 * m * v * v, 0.5 * m * r.v_out * r.v_out);
    let viscous = r.viscous_work.unwrap_or(0.0);
    Ok(Some(
        (ke_in - ke_out - pull_off - w_m - viscous).abs() / ke_in,
    ))
}

/// gamma_L = 0 is the law without the meniscus: every number of impacts
/// (rebounds and a stuck case) bit for bit, and the ODE against the exact
/// solution with the meniscus (e to the default accuracy).
pub fn limits_and_engines(size: Size) -> Result<Check> {
    let speeds = pick(size, SPEEDS);
    let mut errors = Vec::new();
    for s in builtin_surfaces() {
        for adhesion in [true, false] {
            let plain = SceneSpec {
                adhesion,
                ..SceneSpec::default()
            };
            let dry = SceneSpec {
                meniscus: Some(Meniscus {
                    tension: 0.0,
                    ..Meniscus::default()
                }),
                ..plain.clone()
            };
            let (a, b) = (Scene::new(&s, &plain)?, Scene::new(&s, &dry)?);
            for &v in speeds.iter().chain(&[0.01]) {
                let (x, y) = (impact(&a, v, None)?, impact(&b, v, None)?);
                let same = format!("{x:?}")
                    == format!(
                        "{:?}",
                        crate::dynamics::Impact {
                            meniscus_work: None,
                            ..y
                        }
                    );
                // 0 when bit for bit, else infinitely past the tolerance
                errors.push(if same { 0.0 } else { f64::INFINITY });
            }
            let scene = wet(&s, Contact::Gw, adhesion, None)?;
            for &v in speeds {
                let (o, x) = (impact(&scene, v, None)?, crate::exact(&scene, v)?);
                errors.push((o.e - x.e).abs());
            }
        }
    }
    Ok(Check {
        check: "meniscus: gamma_L = 0 is no meniscus; ODE against exact",
        reference: "the law without the meniscus (every impact number bit for bit); the exact energy solution with it",
        scenes: format!(
            "GW ensemble, elastic law, LJ adhesion on and off, on {}; {}; {} m/s (and 0.01 m/s, stuck, for gamma_L = 0)",
            table1_phrase(),
            scene_phrase(&SceneSpec::default()),
            list_phrase(speeds)
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: DEFAULT_ACCURACY,
        error: "0 for an impact identical bit for bit (infinite otherwise), and |e - e_exact|; the default accuracy",
    })
}

/// The quick or full list.
fn pick(size: Size, (quick, full): (&'static [f64], &'static [f64])) -> &'static [f64] {
    match size {
        Size::Quick => quick,
        Size::Full => full,
    }
}
