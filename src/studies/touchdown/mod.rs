//! Touchdown and takeoff: the folds of the slider's static equilibrium on
//! its air bearing as the flying height d_f is lowered and raised
//! (docs/MODEL.md section 15), from the force tables, no time stepping.
//!
//! ```text
//! balance.rs   h_f(h) on each branch, the fold function q(h), the bound above which no fold is
//! curves.rs    the equilibrium curves d* against d_f on both branches, stable and unstable parts
//! job.rs       the main job's study: the three built-in surfaces on a stated bearing
//! ramp.rs      the slow ramp: d_f lowered through touchdown and raised through takeoff, integrated
//! ```
//!
//! The path (dimensionless, h = d / sigma):
//! ```text
//! touchdown  lowering h_f from far above, the flying equilibrium (load branch, q < 0 from
//!            h = +inf down) ends at the largest root h_TD of q_load: d_TD = h_f,load(h_TD)
//! landing    the slider jumps in to the stable load-branch equilibrium at the same flying
//!            height: the largest root h_L < h_TD of h_f,load(h) = d_TD below the band where
//!            q_load > 0 (the deepest point of the quasi-static path)
//! takeoff    raising h_f from d_TD, the slider sticks at h_L until the unload branch holds it
//!            (h_f = h_f,unload(h_L)), then follows that branch out while it is stable, to the
//!            first root h_TO >= h_L of q_unload: d_TO = h_f,unload(h_TO); if the unload branch
//!            is unstable at h_L already, it lets go there (a release): d_TO = h_f,unload(h_L)
//! hysteresis d_TO - d_TD
//! ```
//! The unload branch of the GW elastic law does not depend on the deepest
//! approach: at h every summit still in contact (s > h) holds with its
//! pull-off, whatever the depth it was pressed to, so pressed in to h_L the
//! slider unloads along f_unload(h) for every h >= h_L (docs/MODEL.md
//! section 15, the decision and its arithmetic).
//!
//! The search: q is sampled on a grid of [`STEP`] sigma from the ceiling
//! ([`Balance::fold_ceiling`]: no fold can be above it) down to [`FLOOR`];
//! each sign change is refined by bisection to [`ROOT_TOL`]. A band of q > 0
//! narrower than the grid step can be missed (two folds that close nearly
//! meet: the loop they would add is of the order of the band's width cubed).
//! Accuracy: d_f is stationary at a fold, so the spacing's error enters it
//! squared; d_TD and d_TO carry the tables' error in f divided by the
//! bearing's stiffness, df / k_loc (the tables hold f to 1e-10 of the
//! adhesion's scale, measured ~1e-14: tests/touchdown.rs compares with
//! direct quadrature).

mod balance;
mod curves;
pub mod job;
pub mod ramp;

pub use balance::Balance;
pub use curves::{CurvePoint, curves};

use crate::dynamics::scene::MIN_START_H0;
use crate::dynamics::{Scene, SceneSpec};
use crate::error::{Error, Message, Param, Result};
use crate::model::force::{Branch, Contact};
use crate::model::validity::{ContactCheck, YieldCheck};
use crate::model::{Asperity, ModelLimit, Surface};

/// The grid step of the search for sign changes of q \[sigma\].
pub const STEP: f64 = 0.05;

/// The deepest spacing searched \[sigma\] (the force tables' end; far past
/// yield on every surface of Table 1).
pub const FLOOR: f64 = -40.0;

/// The bisection's tolerance on a fold's or the landing's spacing \[sigma\].
pub const ROOT_TOL: f64 = 1e-12;

/// One point of the path: the flying height, the spacing and the interface
/// force there (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// h_f = d_f / sigma
    pub flying: f64,
    /// h = d* / sigma
    pub spacing: f64,
    /// the interface force f(h) on the point's branch \[F_s\]
    pub force: f64,
}

/// The quasi-static path of one scene (dimensionless; module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Folds {
    /// the touchdown fold (load branch): d_TD and its spacing
    pub touchdown: Point,
    /// where the slider lands at d_TD (load branch)
    pub landing: Point,
    /// the flying height h_f,unload(h_L) at which the unload branch holds
    /// the slider at the landing spacing: raised from d_TD to here it is held
    /// (stuck), and from here it moves out
    pub unstick: f64,
    /// the takeoff (unload branch): d_TO and its spacing
    pub takeoff: Point,
    /// true when the takeoff is a release at the landing spacing (the
    /// unload branch is unstable there), not a fold
    pub release: bool,
    /// where the slider flies after the takeoff (load branch at d_TO;
    /// `None` if no flying equilibrium holds it there)
    pub flight: Option<Point>,
    /// the spacings searched \[sigma\]: [`FLOOR`] and the load branch's ceiling
    pub searched: (f64, f64),
}

impl Folds {
    /// d_TO - d_TD \[sigma\].
    pub fn hysteresis(&self) -> f64 {
        self.takeoff.flying - self.touchdown.flying
    }
}

/// Refuses, before any work, a scene whose folds are not defined: without a
/// bearing, or with a law other than the GW elastic one (exit 2). What
/// [`balance`] checks, on the scene's inputs (a map checks its base scene).
pub fn check(spec: &SceneSpec) -> Result<()> {
    if spec.bearing.is_none() {
        return Err(Error::invalid_because(
            Param::BearingFrequency,
            "none",
            Message::from("is required: touchdown and takeoff are the folds of the slider's rest on its air bearing (set ")
                .param(Param::BearingFrequency)
                .then(")"),
        ));
    }
    if spec.contact != Contact::Gw {
        return Err(Error::invalid(
            Param::Contact,
            spec.contact,
            "touchdown and takeoff are computed for the GW ensemble only",
        ));
    }
    if spec.asperity != Asperity::Elastic {
        return Err(Error::invalid(
            Param::Asperity,
            spec.asperity,
            "touchdown and takeoff are computed for the elastic law only (the folds of a law with history depend on the path)",
        ));
    }
    if let Some(a) = spec.terms.viscoelastic {
        return Err(Error::invalid(Param::Viscoelastic, a, NOT_STATIC));
    }
    Ok(())
}

/// Why viscoelastic summits are refused (also a map's axis over them).
pub const NOT_STATIC: &str = "touchdown and takeoff are static: viscoelastic summits have no static branch of their own (leave it out)";

/// The balance of `scene`: refused as [`check`] refuses its inputs (exit 2).
pub fn balance(scene: &Scene) -> Result<Balance<'_>> {
    check(scene.spec())?;
    let bearing = scene
        .bearing()
        .expect("a scene whose inputs have a bearing has one");
    Ok(Balance {
        law: scene.elastic(),
        bearing,
        preload: scene.dimless().preload,
    })
}

/// The folds of `scene` (module documentation). A scene whose path has no
/// fold in the range searched is [`Error::Failed`] (exit 1), naming it.
pub fn folds(scene: &Scene) -> Result<Folds> {
    let b = balance(scene)?;
    let sigma = scene.surface().sigma;
    let top = b.fold_ceiling(Branch::Load);
    let no = |what: &str, lo: f64, hi: f64| Error::Failed {
        what: "touchdown".into(),
        message: format!(
            "{}: no {what} for spacings d* in [{:.4e}, {:.4e}] m",
            scene.surface().name,
            lo * sigma,
            hi * sigma
        ),
    };
    let load = |h| b.fold_function(h, Branch::Load);
    // the largest band of q_load > 0: its top is the touchdown fold
    let Some((in_band, above)) = scan(load, top, FLOOR, |q| q >= 0.0) else {
        return Err(no(
            "touchdown fold: the flying equilibrium is stable all the way in (the bearing is stiffer than the interface's steepest attraction)",
            FLOOR,
            top,
        ));
    };
    let h_td = bisect(|h| load(h) >= 0.0, in_band, above);
    let d_td = b.flying_height(h_td, Branch::Load);
    // below the band, the load branch again rises with h; it lands where h_f = d_TD
    let Some((_, last_in)) = scan(load, in_band, FLOOR, |q| q < 0.0) else {
        return Err(no(
            "stable contact to land in below the touchdown fold",
            FLOOR,
            h_td,
        ));
    };
    let land_at = |h| b.flying_height(h, Branch::Load) < d_td;
    let Some((below, above)) = scan(|h| h, last_in, FLOOR, land_at) else {
        return Err(no(
            "stable contact to land in below the touchdown fold",
            FLOOR,
            h_td,
        ));
    };
    let h_l = bisect(land_at, below, above);
    // the takeoff: the first fold of the unload branch at or above h_L
    let unload = |h| b.fold_function(h, Branch::Unload);
    let ceiling = b.fold_ceiling(Branch::Unload).max(h_l);
    let (h_to, release) = if unload(h_l) >= 0.0 {
        (h_l, true)
    } else {
        let Some((past, before)) = scan(unload, h_l, ceiling, |q| q >= 0.0) else {
            return Err(no("takeoff fold on the unload branch", h_l, ceiling));
        };
        (bisect(|h| unload(h) >= 0.0, past, before), false)
    };
    let point = |h: f64, branch| Point {
        flying: b.flying_height(h, branch),
        spacing: h,
        force: b.force(h, branch),
    };
    let takeoff = point(h_to, Branch::Unload);
    let flight = flight(&b, h_td, takeoff.flying).map(|h| point(h, Branch::Load));
    Ok(Folds {
        touchdown: point(h_td, Branch::Load),
        landing: Point {
            flying: d_td,
            ..point(h_l, Branch::Load)
        },
        unstick: b.flying_height(h_l, Branch::Unload),
        takeoff,
        release,
        flight,
        searched: (FLOOR, top),
    })
}

/// The flying equilibrium at `flying` (load branch, above the touchdown
/// fold `h_td`, where h_f rises with h to h_f ~ h): `None` if `flying` is
/// below d_TD.
fn flight(b: &Balance, h_td: f64, flying: f64) -> Option<f64> {
    let above = |h| b.flying_height(h, Branch::Load) >= flying;
    if above(h_td) {
        return None;
    }
    let mut hi = h_td + 1.0;
    while !above(hi) {
        hi = h_td + 2.0 * (hi - h_td);
        if hi > 1e9 {
            return None;
        }
    }
    Some(bisect(above, hi, h_td))
}

/// Walks the grid of [`STEP`] from `from` towards `to` (either way) and
/// returns the first grid point where `found(q)` holds with the point before
/// it (where it did not), or `None` if `found` never holds. `from` itself is
/// the point before the first step.
fn scan(
    q: impl Fn(f64) -> f64,
    from: f64,
    to: f64,
    found: impl Fn(f64) -> bool,
) -> Option<(f64, f64)> {
    let dir = (to - from).signum();
    let steps = ((to - from).abs() / STEP).ceil() as usize;
    let mut before = from;
    for j in 1..=steps {
        let h = if j == steps {
            to
        } else {
            from + dir * STEP * j as f64
        };
        if found(q(h)) {
            return Some((h, before));
        }
        before = h;
    }
    None
}

/// The boundary between `yes` (where `inside` holds) and `no` (where it does
/// not), by bisection to [`ROOT_TOL`] (the end at the `yes` side).
fn bisect(inside: impl Fn(f64) -> bool, mut yes: f64, mut no: f64) -> f64 {
    while (yes - no).abs() > ROOT_TOL * (1.0 + yes.abs()) {
        let mid = 0.5 * (yes + no);
        if inside(mid) {
            yes = mid;
        } else {
            no = mid;
        }
    }
    yes
}

/// Where the model holds at one point of the path (docs/MODEL.md section
/// 8): light contact, a statistic, yield.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Holds {
    /// the real contact area fraction A_r / A_n
    pub area_fraction: f64,
    /// the summits in contact, eta A_n I_0(h)
    pub summits: f64,
    /// the fraction of the contacting summits past yield
    pub yield_fraction: f64,
    /// the summits on the nominal area, eta A_n
    pub total_summits: f64,
    /// the spacing h checked \[sigma\]
    pub spacing: f64,
}

impl Holds {
    /// The checks at spacing `h` \[sigma\] on `surface` with nominal area `area` [m^2].
    pub fn at(surface: &Surface, area: f64, h: f64) -> Holds {
        let light = ContactCheck::at(surface, Contact::Gw, area, h);
        Holds {
            area_fraction: light.area_fraction.unwrap_or(f64::NAN),
            summits: light.summits_in_contact.unwrap_or(f64::NAN),
            yield_fraction: YieldCheck::at(surface, Contact::Gw, area, h).fraction,
            total_summits: light.summits.unwrap_or(f64::NAN),
            spacing: h,
        }
    }

    /// The limits passed, in [`ModelLimit::ALL`]'s order: A_r / A_n above
    /// [`AREA_LIMIT`](crate::model::validity::AREA_LIMIT), at least one
    /// summit past yield (as an impact's check counts it), or too few summits
    /// for the force to be an average: in the contact zone (h below
    /// [`MIN_START_H0`], where 1e-3 of the summits touch) fewer than
    /// [`MIN_SUMMITS_IN_CONTACT`](crate::model::validity::MIN_SUMMITS_IN_CONTACT)
    /// in contact; outside it (a flying slider, held by the LJ tail of every
    /// summit) fewer than [`MIN_SUMMITS`](crate::model::validity::MIN_SUMMITS) in all.
    pub fn limits(&self) -> Vec<ModelLimit> {
        use crate::model::validity::{AREA_LIMIT, MIN_SUMMITS, MIN_SUMMITS_IN_CONTACT};
        let few = if self.spacing < MIN_START_H0 {
            self.summits < MIN_SUMMITS_IN_CONTACT
        } else {
            self.total_summits < MIN_SUMMITS
        };
        let past = [
            self.yield_fraction * self.summits >= 1.0,
            self.area_fraction > AREA_LIMIT,
            few,
        ];
        ModelLimit::ALL
            .into_iter()
            .zip(past)
            .filter_map(|(l, p)| p.then_some(l))
            .collect()
    }

    /// True past one of the limits ([`Holds::limits`]).
    pub fn past(&self) -> bool {
        !self.limits().is_empty()
    }
}
