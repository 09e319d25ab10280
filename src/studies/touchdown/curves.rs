//! The equilibrium curves: the spacing d* against the flying height d_f on
//! both branches, sampled on a grid of spacings (h_f(h) is a function of h
//! alone, [`super::Balance`]), each point marked stable or not.

use super::{Balance, Folds};
use crate::model::force::Branch;

/// One point of an equilibrium curve (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    /// the branch
    pub branch: Branch,
    /// h = d* / sigma
    pub spacing: f64,
    /// h_f = d_f / sigma (-inf where no flying height holds the slider)
    pub flying: f64,
    /// the interface force f(h) \[F_s\]
    pub force: f64,
    /// q(h) < 0: the equilibrium is stable
    pub stable: bool,
}

/// The equilibrium curves of `folds`: per branch, `points` spacings evenly
/// from a little below the deepest point of the path (the landing or the
/// takeoff) to a little above the touchdown fold, and as many on from there
/// to a little above the flight after takeoff (which can be far out): the
/// whole loop and both folds, with the margin `margin` \[sigma\].
pub fn curves(b: &Balance, folds: &Folds, points: usize, margin: f64) -> Vec<CurvePoint> {
    let lo = folds.landing.spacing.min(folds.takeoff.spacing) - margin;
    let mid = folds.touchdown.spacing + margin;
    let hi = folds.flight.map_or(mid, |f| f.spacing + margin).max(mid);
    let n = points.max(2);
    let even = move |a: f64, z: f64| (0..n).map(move |i| a + (z - a) * i as f64 / (n - 1) as f64);
    let hs: Vec<f64> = even(lo, mid)
        .chain(even(mid, hi).skip(1).filter(move |_| hi > mid))
        .collect();
    [Branch::Load, Branch::Unload]
        .into_iter()
        .flat_map(|branch| {
            hs.iter().map(move |&h| CurvePoint {
                branch,
                spacing: h,
                flying: b.flying_height(h, branch),
                force: b.force(h, branch),
                stable: b.fold_function(h, branch) < 0.0,
            })
        })
        .collect()
}
