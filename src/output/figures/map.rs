//! The heat map of a map of v_c, e, a bearing run's quantities or the folds.

use super::*;
use crate::dynamics::Outcome;
use crate::error::show;
use crate::model::ModelLimit;
use crate::output::plot::{Boundary, HeatMap, Marks, Region, render_heatmap};
use crate::studies::Regime;
use crate::studies::map::{MapAxis, MapValues, Quantity};

/// Colours of the stuck and captured points of a COR map: outside viridis
/// (dark blue to yellow) and apart from the grey of failed points.
const STUCK: (u8, u8, u8) = (178, 24, 43);
const CAPTURED: (u8, u8, u8) = (244, 165, 130);

/// Colours of an outcome map's classes, in [`Regime::ALL`]'s order: those of
/// the sweep figure's bands (the plots' palette's cyan, green, orange, brown).
const REGIME_COLOURS: [(u8, u8, u8); 4] =
    [(23, 190, 207), (44, 160, 44), (255, 127, 14), (140, 86, 75)];

/// The heat map of a map (`gwimpact map --plot`, `merge --plot`): the values
/// as colours (v_c in m/s, or e), labelled contour lines, a colour bar, the axes
/// in the parameters' units (lengths up to a micrometre in nm; log where the
/// axis is), the base surface's point
/// marked; grey cells are points without a value (failed, or no converged v_c).
/// A COR map colours only the rebounds by e: stuck and captured points (no
/// rebound, so no e to speak of: their rows say e = 0) are regions of their
/// own colours, named in the key with their counts, and the sticking boundary
/// (between rebound and no rebound) is drawn dashed.
pub fn map_figure(map: &MapValues, layout: &Layout) -> Result<String> {
    let (what, z_label, grey) = words(map);
    let title = match map.about.as_str() {
        "" => format!("{}: {what}", map.surface),
        about => format!("{} ({about}): {what}", map.surface),
    };
    // the folds' flying heights in nm, as the axes' lengths
    let scale = if map.quantity.of_the_folds() {
        1e9
    } else {
        1.0
    };
    let mut z: Vec<f64> = map.values.iter().map(|v| v * scale).collect();
    let (region_of, regions, boundary) = match map.quantity {
        Quantity::E => outcome_regions(map),
        Quantity::Outcome => regime_regions(map),
        _ => (Vec::new(), Vec::new(), None),
    };
    for (z, r) in z.iter_mut().zip(&region_of) {
        if r.is_some() {
            *z = f64::NAN;
        }
    }
    render_heatmap(
        &HeatMap {
            title,
            x_label: axis_label(&map.x),
            y_label: axis_label(&map.y),
            z_label: z_label.into(),
            xs: shown_values(&map.x),
            ys: shown_values(&map.y),
            log_x: map.x.log,
            log_y: map.y.log,
            z,
            contours: true,
            marker: (
                map.base.0.map(|v| v * shown_unit(&map.x).1),
                map.base.1.map(|v| v * shown_unit(&map.y).1),
                format!("{} (base)", map.surface),
            ),
            note: notes(map, grey).join("; "),
            region_of,
            regions,
            boundary,
            marks: limit_marks(map),
        },
        layout,
    )
}

/// The unit an axis is drawn in and its factor from SI: lengths up to a
/// micrometre (roughness, gaps) in nm, so that their ticks read 0.1, 0.2,
/// 0.5, 1 rather than 1e-10 ... 1e-9; the rest in their units.
fn shown_unit(a: &MapAxis) -> (&'static str, f64) {
    match a.param.unit() {
        "m" if a.min.abs().max(a.max.abs()) <= 1e-6 => ("nm", 1e9),
        unit => (unit, 1.0),
    }
}

/// An axis's label: the parameter and the unit it is drawn in.
fn axis_label(a: &MapAxis) -> String {
    match shown_unit(a).0 {
        "" => a.param.name().to_string(),
        unit => format!("{} [{unit}]", a.param.name()),
    }
}

/// An axis's values in the unit it is drawn in.
fn shown_values(a: &MapAxis) -> Vec<f64> {
    let scale = shown_unit(a).1;
    a.values().iter().map(|v| v * scale).collect()
}

/// What the map shows (for the title), the colour bar's label, and what its
/// grey cells are.
fn words(map: &MapValues) -> (String, &'static str, &'static str) {
    match map.quantity {
        Quantity::VCrit => (
            "sticking threshold v_c".to_string(),
            "v_c [m/s]",
            "without a converged v_c (see the termination column)",
        ),
        Quantity::E => (
            at_speed(map, "COR e"),
            "e = v_out / v_in [-] (rebounds)",
            "failed (see the error column)",
        ),
        Quantity::Contacts => (
            at_speed(map, "contacts of the bearing run"),
            "contacts [-]",
            "failed (see the error column)",
        ),
        Quantity::E1 => (
            at_speed(map, "first contact's e_1"),
            "e_1 = v_out / v_in at the zone's edge [-]",
            "without a contact, or failed (see the error column)",
        ),
        // (no colour bar: every point is a region of its class)
        Quantity::Outcome => (
            at_speed(map, "outcome of the bearing run"),
            "",
            "failed (see the error column)",
        ),
        Quantity::Touchdown => (
            "touchdown flying height d_TD (quasi-static)".to_string(),
            "d_TD [nm]",
            NO_FOLD,
        ),
        Quantity::Takeoff => (
            "takeoff flying height d_TO (quasi-static)".to_string(),
            "d_TO [nm]",
            NO_FOLD,
        ),
        Quantity::Hysteresis => (
            "hysteresis d_TO - d_TD (quasi-static)".to_string(),
            "d_TO - d_TD [nm]",
            NO_FOLD,
        ),
    }
}

/// What the grey cells of a map of the folds are.
const NO_FOLD: &str = "without a fold in the range searched, or failed (see the error column)";

/// `what`, at the map's speed when it has one (velocity not an axis).
fn at_speed(map: &MapValues, what: &str) -> String {
    match map.velocity {
        Some(v) => format!("{what} at v_in = {} m/s", show(v)),
        None => what.to_string(),
    }
}

/// An outcome map's regions: every point with a run is in the region of its
/// class ([`Regime`]: no contact, flies, stuck, bouncing; the map's values
/// are the contacts, so a flight with none is `no contact`), each a discrete
/// colour keyed with its count; failed points stay grey.
fn regime_regions(map: &MapValues) -> (Vec<Option<usize>>, Vec<Region>, Option<Boundary>) {
    let class = |o: &Option<Outcome>, contacts: f64| {
        Some(match (*o)? {
            Outcome::Flies if contacts == 0.0 => Regime::NoContact,
            Outcome::Flies => Regime::Flies,
            Outcome::Stuck => Regime::Stuck,
            _ => Regime::Bouncing,
        })
    };
    let region_of: Vec<Option<usize>> = map
        .outcomes
        .iter()
        .zip(&map.values)
        .map(|(o, &c)| class(o, c).map(|r| r as usize))
        .collect();
    let regions = Regime::ALL
        .iter()
        .enumerate()
        .map(|(k, regime)| {
            let n = region_of.iter().filter(|r| **r == Some(k)).count();
            Region {
                label: if n > 0 {
                    format!("{regime} ({n})")
                } else {
                    String::new()
                },
                colour: REGIME_COLOURS[k],
            }
        })
        .collect();
    (region_of, regions, None)
}

/// The notes under the map: how many points are grey (`grey` says what they
/// are), and whether the base point lies outside the map.
fn notes(map: &MapValues, grey: &str) -> Vec<String> {
    let missing = map.values.iter().filter(|v| !v.is_finite()).count();
    let mut notes = Vec::new();
    if missing > 0 {
        notes.push(format!(
            "grey: {missing} of {} points {grey}",
            map.values.len()
        ));
    }
    let inside = |a: &MapAxis, v: Option<f64>| v.is_none_or(|v| (a.min..=a.max).contains(&v));
    if !inside(&map.x, map.base.0) || !inside(&map.y, map.base.1) {
        notes.push(format!("the base {} lies outside the map", map.surface));
    }
    notes
}

/// A COR map's regions: per point, the region it lies in (stuck or
/// captured; `None` for a rebound or a failed point), the regions (keyed
/// with their counts where there are some, the colour still reserved), and
/// the sticking boundary where the map has both sides of it.
fn outcome_regions(map: &MapValues) -> (Vec<Option<usize>>, Vec<Region>, Option<Boundary>) {
    let kinds = [(Outcome::Stuck, STUCK), (Outcome::Captured, CAPTURED)];
    let region_of: Vec<Option<usize>> = map
        .outcomes
        .iter()
        .map(|o| kinds.iter().position(|(k, _)| Some(*k) == *o))
        .collect();
    let regions = kinds
        .iter()
        .enumerate()
        .map(|(k, (kind, colour))| {
            let n = region_of.iter().filter(|r| **r == Some(k)).count();
            Region {
                label: if n > 0 {
                    format!("{kind} ({n})")
                } else {
                    String::new()
                },
                colour: *colour,
            }
        })
        .collect();
    let side: Vec<f64> = map
        .outcomes
        .iter()
        .map(|o| match o {
            Some(Outcome::Rebound) => 1.0,
            Some(_) => 0.0,
            None => f64::NAN,
        })
        .collect();
    let boundary = (side.contains(&1.0) && side.contains(&0.0)).then(|| Boundary {
        label: "sticking boundary".into(),
        side,
    });
    (region_of, regions, boundary)
}

/// The cells past a limit of the model (at the point's impact, or at the
/// impact at v_c), hatched, with a key that counts them per limit; `None`
/// where no point is past one.
fn limit_marks(map: &MapValues) -> Option<Marks> {
    let past = |p: &Option<Vec<ModelLimit>>| p.as_ref().is_some_and(|l| !l.is_empty());
    let cells: Vec<bool> = map.past.iter().map(past).collect();
    let marked = cells.iter().filter(|m| **m).count();
    if marked == 0 {
        return None;
    }
    let per_limit: Vec<String> = ModelLimit::ALL
        .into_iter()
        .filter_map(|l| {
            let n = map.past.iter().flatten().filter(|p| p.contains(&l)).count();
            (n > 0).then(|| format!("{}: {n}", l.label()))
        })
        .collect();
    let at = match map.quantity {
        Quantity::VCrit => " at v_c",
        q if q.of_the_folds() => " at the touchdown fold, landing or takeoff",
        _ => "",
    };
    Some(Marks {
        label: format!(
            "hatched: past the model's limits{at} ({} of {} points)",
            per_limit.join(", "),
            cells.len()
        ),
        cells,
    })
}
