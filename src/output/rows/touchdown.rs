//! `touchdown --out F` and `--curves F`: the quasi-static touchdown and
//! takeoff of a slider on its air bearing (docs/MODEL.md section 15), with
//! the scene's columns beside each row.

use crate::dynamics::{Scene, SceneSpec};
use crate::model::Surface;
use crate::model::force::Branch;
use crate::output::csv::{sci, sci_opt};
use crate::studies::touchdown::{CurvePoint, Folds, Holds, Point};
use serde::Serialize;

/// One surface's touchdown and takeoff. Where the model holds is given at
/// the touchdown fold, the landing and the takeoff (`*_area_fraction`,
/// `*_summits`, `*_yield_fraction`; docs/MODEL.md section 8).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TouchdownRow {
    /// surface name (a row of the surfaces CSV)
    pub surface: String,
    /// the bearing's stiffness per nominal area k_b / A_n [N/m^3]: with
    /// the surface, what sets the folds (with P_b / A_n and p / A_n)
    #[serde(serialize_with = "sci")]
    pub stiffness_per_area: f64,
    /// the touchdown flying height d_TD \[m\]: lowering d_f, the flying
    /// equilibrium (load branch) ends here and the slider jumps in
    #[serde(serialize_with = "sci")]
    pub touchdown: f64,
    /// the takeoff flying height d_TO \[m\]: raising d_f, the contact
    /// equilibrium (unload branch) ends here and the slider jumps out
    #[serde(serialize_with = "sci")]
    pub takeoff: f64,
    /// d_TO - d_TD \[m\]
    #[serde(serialize_with = "sci")]
    pub hysteresis: f64,
    /// `fold` (the unload branch's fold) or `release` (the unload branch is
    /// unstable where the slider landed: it lets go there)
    pub takeoff_kind: String,
    /// the spacing d* at the touchdown fold \[m\]
    #[serde(serialize_with = "sci")]
    pub touchdown_spacing: f64,
    /// the interface force there \[N\] (positive repulsive)
    pub touchdown_force: f64,
    /// the spacing the slider lands at, at d_f = d_TD (load branch; the
    /// deepest point of the path) \[m\]
    #[serde(serialize_with = "sci")]
    pub landing_spacing: f64,
    /// the interface force there \[N\]
    pub landing_force: f64,
    /// the spacing at the takeoff \[m\] (unload branch)
    #[serde(serialize_with = "sci")]
    pub takeoff_spacing: f64,
    /// the interface force there \[N\] (the pull-off hold included)
    pub takeoff_force: f64,
    /// where the slider flies after the takeoff, at d_f = d_TO \[m\] (empty:
    /// no flying equilibrium there)
    #[serde(serialize_with = "sci_opt")]
    pub flight_spacing: Option<f64>,
    /// the real contact area fraction A_r / A_n at the touchdown fold \[1\]
    pub touchdown_area_fraction: f64,
    /// the summits in contact there \[1\]
    pub touchdown_summits: f64,
    /// the fraction of them past yield \[1\]
    pub touchdown_yield_fraction: f64,
    /// A_r / A_n at the landing (the deepest point) \[1\]
    pub landing_area_fraction: f64,
    /// the summits in contact there \[1\]
    pub landing_summits: f64,
    /// the fraction of them past yield \[1\]
    pub landing_yield_fraction: f64,
    /// A_r / A_n at the takeoff \[1\]
    pub takeoff_area_fraction: f64,
    /// the summits in contact there \[1\]
    pub takeoff_summits: f64,
    /// the fraction of them past yield \[1\]
    pub takeoff_yield_fraction: f64,
    /// a map's row (`map --quantity touchdown|takeoff|hysteresis`): why the
    /// point failed (no fold in the range searched, an invalid scene), empty
    /// otherwise; `touchdown --out` has no such column
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// Whether the model's limits ([`Holds::past`]) are passed at the touchdown
/// fold, the landing and the takeoff of `folds` (the table's warnings).
pub fn touchdown_limits(scene: &Scene, folds: &Folds) -> [bool; 3] {
    let (s, area) = (scene.surface(), scene.spec().area);
    [folds.touchdown, folds.landing, folds.takeoff].map(|p| Holds::at(s, area, p.spacing).past())
}

impl TouchdownRow {
    /// The row of `folds` of `scene`.
    pub fn new(scene: &Scene, folds: &Folds) -> TouchdownRow {
        TouchdownRow::of(scene.surface(), scene.spec(), scene.force_scale(), folds)
    }

    /// The row of `folds` of the scene of `s` and `spec` whose force scale
    /// is `fs` \[N\] (what [`TouchdownRow::new`] reads of a scene).
    pub fn of(s: &Surface, spec: &SceneSpec, fs: f64, folds: &Folds) -> TouchdownRow {
        let (sigma, area) = (s.sigma, spec.area);
        let holds = |p: &Point| Holds::at(s, area, p.spacing);
        let (td, land, to) = (
            holds(&folds.touchdown),
            holds(&folds.landing),
            holds(&folds.takeoff),
        );
        TouchdownRow {
            surface: s.name.clone(),
            stiffness_per_area: stiffness_per_area(spec),
            touchdown: folds.touchdown.flying * sigma,
            takeoff: folds.takeoff.flying * sigma,
            hysteresis: folds.hysteresis() * sigma,
            takeoff_kind: if folds.release { "release" } else { "fold" }.into(),
            touchdown_spacing: folds.touchdown.spacing * sigma,
            touchdown_force: folds.touchdown.force * fs,
            landing_spacing: folds.landing.spacing * sigma,
            landing_force: folds.landing.force * fs,
            takeoff_spacing: folds.takeoff.spacing * sigma,
            takeoff_force: folds.takeoff.force * fs,
            flight_spacing: folds.flight.map(|f| f.spacing * sigma),
            touchdown_area_fraction: td.area_fraction,
            touchdown_summits: td.summits,
            touchdown_yield_fraction: td.yield_fraction,
            landing_area_fraction: land.area_fraction,
            landing_summits: land.summits,
            landing_yield_fraction: land.yield_fraction,
            takeoff_area_fraction: to.area_fraction,
            takeoff_summits: to.summits,
            takeoff_yield_fraction: to.yield_fraction,
            error: None,
        }
    }

    /// A map's row of a point of surface `name` and scene `spec` that
    /// failed (`why`): every number NaN (the scene's stiffness kept), the
    /// reason in `error`.
    pub fn failed(name: &str, spec: &SceneSpec, why: &str) -> TouchdownRow {
        let nan = f64::NAN;
        TouchdownRow {
            surface: name.into(),
            stiffness_per_area: stiffness_per_area(spec),
            touchdown: nan,
            takeoff: nan,
            hysteresis: nan,
            takeoff_kind: String::new(),
            touchdown_spacing: nan,
            touchdown_force: nan,
            landing_spacing: nan,
            landing_force: nan,
            takeoff_spacing: nan,
            takeoff_force: nan,
            flight_spacing: None,
            touchdown_area_fraction: nan,
            touchdown_summits: nan,
            touchdown_yield_fraction: nan,
            landing_area_fraction: nan,
            landing_summits: nan,
            landing_yield_fraction: nan,
            takeoff_area_fraction: nan,
            takeoff_summits: nan,
            takeoff_yield_fraction: nan,
            error: Some(why.into()),
        }
    }
}

/// k_b / A_n of the scene's bearing [N/m^3] (NaN without one).
fn stiffness_per_area(spec: &SceneSpec) -> f64 {
    spec.bearing
        .map_or(f64::NAN, |b| b.stiffness(spec.mass) / spec.area)
}

/// One point of an equilibrium curve (`touchdown --curves`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TouchdownCurveRow {
    /// surface name
    pub surface: String,
    /// `load` (approaching; the flying branch and touchdown) or `unload`
    /// (separating, every contacting summit holding with its pull-off; takeoff)
    pub branch: String,
    /// the equilibrium spacing d* \[m\]
    #[serde(serialize_with = "sci")]
    pub spacing: f64,
    /// the flying height d_f that holds the slider at d* \[m\] (-inf where
    /// none does: the stiffening bearing cannot pull that hard)
    #[serde(serialize_with = "sci")]
    pub flying_height: f64,
    /// the interface force at d* on the branch \[N\]
    pub force: f64,
    /// true where the equilibrium is stable (dF/dd < 0)
    pub stable: bool,
    /// A_r / A_n at d* \[1\] (past 10 %: GW's independent summits no longer hold)
    pub area_fraction: f64,
}

/// The rows of the curves `points` of `scene`.
pub fn touchdown_curve_rows(scene: &Scene, points: &[CurvePoint]) -> Vec<TouchdownCurveRow> {
    let s = scene.surface();
    let (sigma, fs, area) = (s.sigma, scene.force_scale(), scene.spec().area);
    points
        .iter()
        .map(|p| TouchdownCurveRow {
            surface: s.name.clone(),
            branch: match p.branch {
                Branch::Load => "load",
                Branch::Unload => "unload",
            }
            .into(),
            spacing: p.spacing * sigma,
            flying_height: p.flying * sigma,
            force: p.force * fs,
            stable: p.stable,
            area_fraction: Holds::at(s, area, p.spacing).area_fraction,
        })
        .collect()
}
