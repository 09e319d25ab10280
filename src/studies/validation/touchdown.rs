//! Touchdown and takeoff (docs/MODEL.md section 15): the folds of
//! `studies::touchdown` (force tables, the table derivative, bisection on the
//! fold function) against an independent route that shares none of it, and
//! the trends and the invariance the model promises.
//!
//! The reference ([`reference()`]): h_f(h) = h - x from the direct quadrature
//! of the GW integrals ([`Elastic::load_direct`], [`Elastic::hold_direct`]:
//! Gauss-Legendre, no tables), x found by bisection on the dynamics' own
//! bearing force ([`Bearing::spring`], not its closed inverse), the extrema
//! of h_f by golden section on its values (no derivative), the landing by
//! bisection. The extrema are stationary, so golden section's error in the
//! spacing (~1e-7 sigma here) enters d_f squared.

use super::check::{Check, Size, worst};
use crate::dynamics::{Bearing, BearingSpec, Scene, SceneSpec};
use crate::error::Result;
use crate::input::builtin_surfaces;
use crate::model::Surface;
use crate::model::force::{Branch, Elastic};
use crate::studies::touchdown::{Folds, folds};

/// The reference's path (dimensionless): the flying heights and spacings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// d_TD / sigma: the largest local minimum of h_f on the load branch
    pub touchdown: f64,
    /// its spacing
    pub touchdown_spacing: f64,
    /// the landing's spacing (load branch at d_TD, below the band)
    pub landing_spacing: f64,
    /// d_TO / sigma: the first local maximum of h_f on the unload branch
    /// above the landing (or its value there, a release)
    pub takeoff: f64,
    /// its spacing
    pub takeoff_spacing: f64,
}

/// The grid step of the reference's scan \[sigma\] (twice the method's, and
/// not aligned with it).
const GRID: f64 = 0.1;

/// The top of the reference's scan \[sigma\]: above every touchdown fold of
/// the checked scenes (bearings of 2e5 Hz and stiffer: folds below 10 sigma).
const TOP: f64 = 30.0;

/// The compression x at which `bearing` gives the force `f_b`: bisection
/// of F_b(h_f + x) = f_b over x in (-H, 1e6) (F_b falls with x). `None`
/// where no x gives it (the stiffening form cannot pull with its load).
fn compression(bearing: &Bearing, f_b: f64) -> Option<f64> {
    let at = |x: f64| bearing.spring(bearing.h_f + x);
    let mut lo = bearing.singular_h().map_or(-1e6, |s| s - bearing.h_f);
    let mut hi = 1e6;
    if at(hi) >= f_b || at(hi).is_nan() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if at(mid).is_nan() || at(mid) > f_b {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// h_f(h) on `branch` from direct quadrature.
fn flying(law: &Elastic, bearing: &Bearing, preload: f64, h: f64, branch: Branch) -> f64 {
    let f = match branch {
        Branch::Load => law.load_direct(h),
        Branch::Unload => law.load_direct(h) - law.hold_direct(h),
    };
    compression(bearing, preload - f).map_or(f64::NEG_INFINITY, |x| h - x)
}

/// The extremum of `g` in [a, b] (a minimum; maximise -g), by golden
/// section to 1e-9 sigma: its location and value.
fn golden(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut gc, mut gd) = (g(c), g(d));
    while b - a > 1e-9 {
        if gc < gd {
            (b, d, gd) = (d, c, gc);
            c = b - r * (b - a);
            gc = g(c);
        } else {
            (a, c, gc) = (c, d, gd);
            d = a + r * (b - a);
            gd = g(d);
        }
    }
    let x = 0.5 * (a + b);
    (x, g(x))
}

/// The path of `scene` by the independent route (module documentation);
/// `None` if the scan finds no fold.
pub fn reference(scene: &Scene) -> Option<Reference> {
    let law = scene.elastic();
    let bearing = scene.bearing()?;
    let p = scene.dimless().preload;
    let load = |h| flying(law, &bearing, p, h, Branch::Load);
    let unload = |h| flying(law, &bearing, p, h, Branch::Unload);
    let grid = |j: i64| TOP - GRID * j as f64 - 0.5 * GRID;
    // down from the top: the first grid point where h_f stops falling
    let mut j = 1;
    while load(grid(j + 1)) < load(grid(j)) {
        j += 1;
        if grid(j) < -20.0 {
            return None;
        }
    }
    let (td_h, td) = golden(load, grid(j + 1), grid(j - 1));
    // on down to the local maximum, then to where h_f falls below d_TD
    while load(grid(j + 1)) > load(grid(j)) {
        j += 1;
    }
    while load(grid(j)) >= td {
        j += 1;
        if grid(j) < -20.0 {
            return None;
        }
    }
    let (mut lo, mut hi) = (grid(j), grid(j - 1));
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if load(mid) < td {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let land = 0.5 * (lo + hi);
    // up from the landing on the unload branch: the first local maximum
    let step = |k: i64| land + GRID * k as f64;
    if unload(step(1)) <= unload(land) {
        return Some(Reference {
            touchdown: td,
            touchdown_spacing: td_h,
            landing_spacing: land,
            takeoff: unload(land),
            takeoff_spacing: land,
        });
    }
    let mut k = 1;
    while unload(step(k + 1)) > unload(step(k)) {
        k += 1;
        if step(k) > TOP {
            return None;
        }
    }
    let (to_h, minus_to) = golden(|h| -unload(h), step(k - 1), step(k + 1));
    Some(Reference {
        touchdown: td,
        touchdown_spacing: td_h,
        landing_spacing: land,
        takeoff: -minus_to,
        takeoff_spacing: to_h,
    })
}

/// The scene of the checks: `surface` on A_n = 1.5e-9 m^2 with a bearing
/// of `frequency` (stiffening with `load`, n_b = 1), the rest the defaults.
pub fn bearing_scene(
    surface: &Surface,
    area: f64,
    frequency: f64,
    load: Option<f64>,
) -> Result<Scene> {
    let spec = SceneSpec {
        area,
        bearing: Some(BearingSpec {
            frequency,
            damping_ratio: crate::dynamics::bearing::DEFAULT_DAMPING_RATIO,
            load,
            exponent: crate::dynamics::bearing::DEFAULT_EXPONENT,
        }),
        ..SceneSpec::default()
    };
    Scene::new(surface, &spec)
}

/// The checks' nominal area [m^2] (the bearing scene of docs/MODEL.md section 14).
pub const AREA: f64 = 1.5e-9;

/// A bearing of a check: f_b \[Hz\] and the stiffening form's load P_b \[N\].
type BearingCase = (f64, Option<f64>);

/// The bearings of the fold check, quick and full.
const BEARINGS: (&[BearingCase], &[BearingCase]) = (
    &[(5e5, None), (5e5, Some(0.5))],
    &[
        (2e5, None),
        (5e5, None),
        (1e6, None),
        (5e5, Some(0.5)),
        (1e6, Some(2.0)),
    ],
);

/// The error of `folds` against the reference, and its tolerance
/// (dimensionless, in sigma): the flying heights to the tables' error
/// bound, 1e-10 of the adhesion's scale over the bearing's stiffness, plus
/// golden section's 1e-12 (its spacing error 1e-9 squared, with |h_f''| of
/// order 1e3 at most); the spacings to 1e-5 sigma (golden section locates an
/// extremum to ~sqrt(rounding of h_f), 1e-7 sigma here).
pub fn errors(scene: &Scene, f: &Folds, r: &Reference) -> ([f64; 5], [f64; 5]) {
    let c = scene.elastic().coef;
    let k = scene.bearing().map_or(f64::NAN, |b| b.stiffness);
    let tol_d = 1e-10 * (c.adhesion + c.pull_off) / k + 1e-12;
    (
        [
            (f.touchdown.flying - r.touchdown).abs(),
            (f.takeoff.flying - r.takeoff).abs(),
            (f.touchdown.spacing - r.touchdown_spacing).abs(),
            (f.landing.spacing - r.landing_spacing).abs(),
            (f.takeoff.spacing - r.takeoff_spacing).abs(),
        ],
        [tol_d, tol_d, 1e-5, 1e-9, 1e-5],
    )
}

/// The worst ratio of the folds' errors against the reference to their
/// tolerances ([`errors`]); 0 when both find no touchdown fold (a bearing
/// stiffer than the interface's steepest attraction), NaN (a failure) when
/// only one does.
pub fn agreement(scene: &Scene) -> Result<f64> {
    let ratio = match (folds(scene), reference(scene)) {
        (Ok(f), Some(r)) => {
            let (e, t) = errors(scene, &f, &r);
            worst(e.iter().zip(t).map(|(e, t)| e / t))
        }
        (Err(crate::Error::Failed { .. }), None) => 0.0,
        (Err(e @ crate::Error::InvalidParameter { .. }), _) => return Err(e),
        _ => f64::NAN,
    };
    Ok(ratio)
}

/// Check: the folds against the reference on the three surfaces, linear
/// and stiffening bearings; the error is the worst ratio to its tolerance
/// ([`agreement`]).
pub fn folds_against_quadrature(size: Size) -> Result<Check> {
    let bearings = match size {
        Size::Quick => BEARINGS.0,
        Size::Full => BEARINGS.1,
    };
    let mut ratios = Vec::new();
    for s in builtin_surfaces() {
        for &(f_b, load) in bearings {
            let scene = bearing_scene(&s, AREA, f_b, load)?;
            ratios.push(agreement(&scene)?);
        }
    }
    let list: Vec<String> = bearings
        .iter()
        .map(|(f, l)| match l {
            None => format!("{f:e} Hz"),
            Some(p) => format!("{f:e} Hz with {p} N"),
        })
        .collect();
    Ok(Check {
        check: "touchdown and takeoff: the folds of the rest on the bearing",
        reference: "direct quadrature of the GW integrals, the bearing force inverted by bisection, golden section on h_f",
        scenes: format!(
            "3 surfaces, A_n = {AREA:e} m^2, bearings {}",
            list.join(", ")
        ),
        cases: ratios.len(),
        worst_error: worst(ratios),
        tolerance: 1.0,
        error: "worst of |error| / tolerance over d_TD, d_TO (tolerance: the tables' 1e-10 of the adhesion's scale over k) and the spacings (1e-5 sigma; the landing 1e-9)",
    })
}

/// Check: the hysteresis d_TO - d_TD shrinks as the bearing stiffens (2e5,
/// 5e5, 8e5 Hz) and as gamma falls (x 1, 0.8, 0.6), and two scenes
/// with the same k_b / A_n (mass and area doubled) have the same folds. The
/// error: the largest rise of the hysteresis along each sequence (relative;
/// 0 when it shrinks), and the relative difference of the doubled scene's
/// d_TD and d_TO (the same dimensionless problem, up to rounding of k and of
/// the bisection's last step, which enters d_f squared: 1e-12).
pub fn trends() -> Result<Check> {
    let mut errors = Vec::new();
    for s in builtin_surfaces() {
        let by = |f_b: f64, gamma: f64| -> Result<f64> {
            let surface = Surface { gamma, ..s.clone() };
            Ok(folds(&bearing_scene(&surface, AREA, f_b, None)?)?.hysteresis())
        };
        let stiffer = [2e5, 5e5, 8e5].map(|f| by(f, s.gamma));
        let weaker = [1.0, 0.8, 0.6].map(|x| by(5e5, x * s.gamma));
        for seq in [stiffer, weaker] {
            let seq = seq.into_iter().collect::<Result<Vec<f64>>>()?;
            for w in seq.windows(2) {
                errors.push(((w[1] - w[0]) / w[0]).max(0.0));
            }
        }
        let one = folds(&bearing_scene(&s, AREA, 5e5, None)?)?;
        let doubled = SceneSpec {
            mass: 2.0 * SceneSpec::default().mass,
            ..bearing_scene(&s, 2.0 * AREA, 5e5, None)?.spec().clone()
        };
        let two = folds(&Scene::new(&s, &doubled)?)?;
        for (a, b) in [
            (one.touchdown.flying, two.touchdown.flying),
            (one.takeoff.flying, two.takeoff.flying),
        ] {
            errors.push((a - b).abs() / a.abs());
        }
    }
    Ok(Check {
        check: "touchdown and takeoff: the trends and the k_b / A_n invariance",
        reference: "the model's promises: hysteresis falls with bearing stiffness and with gamma; only k_b / A_n enters",
        scenes: format!(
            "3 surfaces, A_n = {AREA:e} m^2: 2e5, 5e5, 8e5 Hz; gamma x 1, 0.8, 0.6 at 5e5 Hz; mass and area doubled"
        ),
        cases: errors.len(),
        worst_error: worst(errors),
        tolerance: 1e-12,
        error: "the largest relative rise of the hysteresis along a sequence (0 when it shrinks), and the relative difference of d_TD and d_TO between the scenes of the same k_b / A_n (rounding, entering squared)",
    })
}
