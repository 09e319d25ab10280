//! The rows of map files (`gwimpact map`, `merge`).

use super::scene::{SceneColumns, SolverColumns};
use super::threshold::ThresholdColumns;
use super::touchdown::TouchdownRow;
use crate::dynamics::{Impact, Outcome};
use crate::model::ModelLimit;
use crate::output::csv::{Sci, sci_opt};
use crate::studies::map::{MapPoint, PointResult};
use serde::Serialize;

/// The two parameter columns that open a map row, named after the
/// parameters (e.g. `sigma,gamma`), in exponent form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapAxes {
    /// the x parameter's column name
    pub x_name: &'static str,
    /// its value
    pub x: f64,
    /// the y parameter's column name
    pub y_name: &'static str,
    /// its value
    pub y: f64,
}

impl Serialize for MapAxes {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("MapAxes", 2)?;
        st.serialize_field(self.x_name, &Sci(self.x))?;
        st.serialize_field(self.y_name, &Sci(self.y))?;
        st.end()
    }
}

/// The columns of a `map --quantity e` point: one impact.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MapERow {
    /// impact speed [m/s] (no column when velocity is an axis: the axis column holds it)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub velocity: Option<f64>,
    /// `rebound`, `stuck`, `captured` (as in the impact rows), or `failed`
    pub outcome: PointOutcome,
    /// velocity-ratio COR v_out / v_in \[1\] (NaN for a failed point)
    pub e: f64,
    /// sqrt(W_r / W_d) \[1\] (NaN for a failed point)
    pub e_energy: f64,
    /// first maximum approach \[sigma\] (NaN for a failed point)
    pub h_min: f64,
    /// located reversals (empty for a failed point)
    pub reversals: Option<u32>,
    /// the first bounce's meniscus work \[J\] (as in the impact rows; NaN for
    /// a failed point; `--meniscus` only, no column without it)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub meniscus_work: Option<f64>,
    /// a bearing run's stays in the contact zone (as in the impact rows;
    /// empty for a failed point; with the bearing only, as is `e_1`)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contacts: Option<Option<usize>>,
    /// a bearing run's first contact's v_out / v_in at the zone's edge \[1\]
    /// (0: it stuck inside; NaN: no contact, or a failed point)
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sci_opt")]
    pub e_1: Option<f64>,
    /// why the point failed; empty otherwise
    pub error: String,
}

/// A map point's outcome: its impact's (named as [`Outcome`] is), or
/// `failed` where the point has no impact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PointOutcome {
    /// [`Outcome::Rebound`]
    Rebound,
    /// [`Outcome::Stuck`]
    Stuck,
    /// [`Outcome::Captured`]
    Captured,
    /// [`Outcome::Flies`] (a bearing run)
    Flies,
    /// [`Outcome::Bouncing`] (a bearing run)
    Bouncing,
    /// the point failed (its `error` says why)
    Failed,
}

impl PointOutcome {
    /// The impact's outcome; `None` for a failed point.
    pub fn impact(self) -> Option<Outcome> {
        match self {
            PointOutcome::Rebound => Some(Outcome::Rebound),
            PointOutcome::Stuck => Some(Outcome::Stuck),
            PointOutcome::Captured => Some(Outcome::Captured),
            PointOutcome::Flies => Some(Outcome::Flies),
            PointOutcome::Bouncing => Some(Outcome::Bouncing),
            PointOutcome::Failed => None,
        }
    }
}

impl From<Outcome> for PointOutcome {
    fn from(o: Outcome) -> PointOutcome {
        match o {
            Outcome::Rebound => PointOutcome::Rebound,
            Outcome::Stuck => PointOutcome::Stuck,
            Outcome::Captured => PointOutcome::Captured,
            Outcome::Flies => PointOutcome::Flies,
            Outcome::Bouncing => PointOutcome::Bouncing,
        }
    }
}

/// The quantity's columns of a map row.
#[derive(Debug, Clone, PartialEq)]
pub enum MapQuantityRow {
    /// `--quantity v_crit`: as a `threshold` row
    VCrit(ThresholdColumns),
    /// `--quantity e`
    E(MapERow),
    /// `--quantity touchdown|takeoff|hysteresis`: as a `touchdown --out`
    /// row, with its `error` column (boxed: it is several times the others)
    Folds(Box<TouchdownRow>),
}

impl Serialize for MapQuantityRow {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            MapQuantityRow::VCrit(r) => r.serialize(s),
            MapQuantityRow::E(r) => r.serialize(s),
            MapQuantityRow::Folds(r) => r.serialize(s),
        }
    }
}

/// Where the model holds at a map point (docs/MODEL.md, where the model
/// holds): the checks of its impact (quantity e) or of the impact at v_c
/// (quantity v_crit), as in the impact rows; empty where there is no such
/// impact (a failed point, a v_c not converged). The folds' quantities:
/// the checks at the landing (the quasi-static path's deepest point, its
/// h_min), and the limits passed at the touchdown fold, the landing or the
/// takeoff (the row's own columns give each of the three).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MapValidity {
    /// fraction of the contacting summits past the CEB yield interference at h_min \[1\] (sphere: 0 or 1)
    pub yield_fraction: Option<f64>,
    /// number of summits past the CEB yield interference at h_min \[1\] (sphere: 0 or 1)
    pub yield_count: Option<f64>,
    /// real contact area fraction A_r / A_n = pi A0 I_1(h_min) at h_min \[1\] (empty for the sphere)
    pub area_fraction: Option<f64>,
    /// summits in contact at h_min, eta A_n I_0(h_min) \[1\] (empty for the sphere)
    pub summits_in_contact: Option<f64>,
    /// the model's limits the impact passed, by name: `yield` (elastic law
    /// only), `area`, `summits`, separated by spaces; `none` for none
    pub past_limits: Option<PastLimits>,
}

impl MapValidity {
    /// The columns of point `p`.
    pub fn of(p: &MapPoint) -> MapValidity {
        use crate::model::force::Contact;
        use crate::model::validity::{ContactCheck, YieldCheck};
        if let Ok(PointResult::Folds(f)) = &p.result {
            let (s, area, h) = (&f.surface, p.spec.area, f.folds.landing.spacing);
            let y = YieldCheck::at(s, Contact::Gw, area, h);
            let c = ContactCheck::at(s, Contact::Gw, area, h);
            return MapValidity {
                yield_fraction: Some(y.fraction),
                yield_count: Some(y.count),
                area_fraction: c.area_fraction,
                summits_in_contact: c.summits_in_contact,
                past_limits: p.past_limits().map(PastLimits),
            };
        }
        let i = p.checked_impact();
        let contact = |f: fn(&Impact) -> Option<f64>| i.and_then(f);
        MapValidity {
            yield_fraction: i.map(|i| i.yield_check.fraction),
            yield_count: i.map(|i| i.yield_check.count),
            area_fraction: contact(|i| i.contact_check.area_fraction),
            summits_in_contact: contact(|i| i.contact_check.summits_in_contact),
            past_limits: p.past_limits().map(PastLimits),
        }
    }
}

/// The limits a point passed, written by name (`none` for none).
#[derive(Debug, Clone, PartialEq)]
pub struct PastLimits(pub Vec<ModelLimit>);

impl Serialize for PastLimits {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let names: Vec<&str> = self.0.iter().map(|l| l.name()).collect();
        match names.as_slice() {
            [] => s.serialize_str("none"),
            _ => s.serialize_str(&names.join(" ")),
        }
    }
}

/// The scene columns of a map row without those an axis already holds: a
/// map over `mass` has one `mass` column, the first (earlier versions
/// repeated it among the scene columns; `MapFile::parse` reads such files).
#[derive(Debug, Clone, PartialEq)]
pub struct MapScene {
    /// the point's scene
    pub columns: SceneColumns,
    /// the two axes' column names (scene columns named so are left out)
    pub axes: [&'static str; 2],
}

impl Serialize for MapScene {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("MapScene", 12)?;
        // every field named once: a field added to SceneColumns fails to
        // compile in the pattern
        // (the meniscus's and the bearing's columns, in the middle, only when present)
        macro_rules! fields {
            ($($f:ident),* ; $($o:ident),* ; $($g:ident),*) => {
                let SceneColumns { $($f,)* $($o,)* $($g),* } = &self.columns;
                $(
                    if !self.axes.contains(&stringify!($f)) {
                        st.serialize_field(stringify!($f), $f)?;
                    }
                )*
                $(
                    if let Some(v) = $o && !self.axes.contains(&stringify!($o)) {
                        st.serialize_field(stringify!($o), v)?;
                    }
                )*
                $(
                    if !self.axes.contains(&stringify!($g)) {
                        st.serialize_field(stringify!($g), $g)?;
                    }
                )*
            };
        }
        fields!(
            scene,
            contact,
            asperity,
            adhesion,
            mass,
            area,
            start_gap;
            lubricant_tension,
            contact_angle,
            mobile_fraction,
            bearing_frequency,
            bearing_damping,
            bearing_load,
            bearing_exponent;
            damping,
            preload,
            viscoelastic,
            max_time,
            max_reversals
        );
        st.end()
    }
}

/// One row of a map: the two parameters, the quantity, where the model
/// holds, the point's scene (each column once).
pub type MapRow = (
    MapAxes,
    MapQuantityRow,
    MapValidity,
    MapScene,
    SolverColumns,
);

/// The row of point `p` of map `spec`. The scene columns are the point's
/// (with the axes' values); `max_time` is NaN where the point's scene is invalid.
pub fn map_row(spec: &crate::studies::map::MapSpec, p: &crate::studies::map::MapPoint) -> MapRow {
    let axes = MapAxes {
        x_name: spec.x.param.name(),
        x: p.x,
        y_name: spec.y.param.name(),
        y: p.y,
    };
    // a failed point's row has the bearing's columns when its map's rows do
    let bearing = spec.scene.bearing.is_some();
    let quantity =
        match (&p.result, spec.quantity) {
            (Ok(PointResult::VCrit(t)), _) => MapQuantityRow::VCrit(ThresholdColumns::new(t)),
            (Ok(PointResult::Folds(f)), _) => MapQuantityRow::Folds(Box::new(TouchdownRow {
                error: Some(String::new()),
                ..TouchdownRow::of(&f.surface, &p.spec, f.force_scale, &f.folds)
            })),
            (Err(why), q) if q.of_the_folds() => MapQuantityRow::Folds(Box::new(
                TouchdownRow::failed(&spec.surface.name, &p.spec, &why.to_string()),
            )),
            (Ok(PointResult::E(r)), _) => MapQuantityRow::E(MapERow {
                velocity: spec.velocity.map(|_| r.velocity),
                outcome: r.outcome.into(),
                e: r.e,
                e_energy: r.e_energy,
                h_min: r.h_min,
                reversals: Some(r.reversals),
                meniscus_work: r.meniscus_work,
                contacts: r.flight.map(|f| Some(f.contacts)),
                e_1: r.flight.map(|f| f.e_1),
                error: String::new(),
            }),
            (Err(why), crate::studies::map::Quantity::VCrit) => {
                MapQuantityRow::VCrit(ThresholdColumns::failed(&why.to_string()))
            }
            (Err(why), _) => MapQuantityRow::E(MapERow {
                velocity: spec.velocity,
                outcome: PointOutcome::Failed,
                e: f64::NAN,
                e_energy: f64::NAN,
                h_min: f64::NAN,
                reversals: None,
                meniscus_work: spec.scene.meniscus.map(|_| f64::NAN),
                contacts: bearing.then_some(None),
                e_1: bearing.then_some(f64::NAN),
                error: why.to_string(),
            }),
        };
    let scene = MapScene {
        columns: SceneColumns::of("", &p.spec, p.max_time.unwrap_or(f64::NAN)),
        axes: [axes.x_name, axes.y_name],
    };
    let solver = SolverColumns::of(&p.spec.solver);
    (axes, quantity, MapValidity::of(p), scene, solver)
}

/// The CSV header line of map `spec` (no newline): the two parameters, the
/// quantity's columns, the scene columns.
pub fn map_header(spec: &crate::studies::map::MapSpec) -> crate::error::Result<String> {
    let (x, y) = spec.grid().at(0);
    let sample = crate::studies::map::MapPoint {
        index: 0,
        x,
        y,
        spec: spec.scene.clone(),
        max_time: None,
        velocity: spec.velocity,
        // (a failed point has the columns of any other: no need to compute one)
        result: Err(crate::error::Error::Failed {
            what: "the map's header".into(),
            message: "a sample point, not computed".into(),
        }
        .into()),
        at_v_crit: None,
    };
    let bytes = crate::output::csv::csv_bytes(&[map_row(spec, &sample)])?;
    let text = String::from_utf8_lossy(&bytes);
    Ok(text.lines().next().unwrap_or("").to_string())
}

/// A whole map file: the head of `spec` (unsharded), the header, the rows of
/// `points` (in the order given), as `gwimpact map --out` writes it.
pub fn map_file_bytes(
    spec: &crate::studies::map::MapSpec,
    points: &[crate::studies::map::MapPoint],
) -> crate::error::Result<Vec<u8>> {
    let rows: Vec<MapRow> = points.iter().map(|p| map_row(spec, p)).collect();
    let mut bytes = spec.head(crate::studies::map::Shard::ALL).into_bytes();
    bytes.extend(crate::output::csv::csv_bytes(&rows)?);
    Ok(bytes)
}
