//! The scenes table of the main job (`cases/scenes.csv`): one row per scene.
//!
//! Columns: name, surface, mass \[kg\], area [m^2], start_gap \[m\], v_min, v_max
//! [m/s], points, log, contact (gw|sphere), asperity (elastic|kogut-etsion|
//! thornton), adhesion (true|false), damping
//! [N s/m], preload \[N\], solver, rtol, atol, max_reversals, max_time \[s\].
//! Required: name, surface, v_min, v_max, points. An empty cell takes the
//! default; an empty damping or preload cell leaves that term out.

use super::csv_table::{CsvRow, CsvTable};
use crate::dynamics::scene::check_speed;
use crate::dynamics::{Method, SceneSpec, Solver, Terms};
use crate::error::{Param, Result};
use crate::model::{Asperity, Contact};
use crate::studies::main_job::SceneRow;
use crate::studies::sweep::MAX_POINTS;

/// The built-in copy of `cases/scenes.csv`.
pub const BUILTIN_SCENES: &str = include_str!("../../cases/scenes.csv");

const REQUIRED: [&str; 5] = ["name", "surface", "v_min", "v_max", "points"];
const OPTIONAL: [&str; 14] = [
    "mass",
    "area",
    "start_gap",
    "log",
    "contact",
    "asperity",
    "adhesion",
    "damping",
    "preload",
    "solver",
    "rtol",
    "atol",
    "max_reversals",
    "max_time",
];

/// Parses a scenes CSV; `file` names it in errors.
pub fn parse_scenes(file: &str, text: &str) -> Result<Vec<SceneRow>> {
    let t = CsvTable::parse(file, text, &REQUIRED, &OPTIONAL)?;
    if t.rows.is_empty() {
        return Err(t.file_error("no scenes: the file has a header but no rows"));
    }
    let mut out: Vec<SceneRow> = Vec::new();
    for row in &t.rows {
        let name = scene_name(&t, row, &out)?;
        let surface = surface_name(&t, row)?;
        let points = t.required_number(row, "points")?;
        if points.fract() != 0.0 || !(1.0..=MAX_POINTS as f64).contains(&points) {
            return Err(t.cell_error(
                row,
                "points",
                t.text(row, "points"),
                &format!("must be a whole number in [1, {MAX_POINTS}]"),
            ));
        }
        let (v_min, v_max) = speeds(&t, row)?;
        out.push(SceneRow {
            name,
            surface,
            spec: spec(&t, row)?,
            v_min,
            v_max,
            points: points as usize,
            log: boolean(&t, row, "log", false)?,
            line: row.line,
        });
    }
    Ok(out)
}

/// The scene's name: present, unique, and usable in a file name.
fn scene_name(t: &CsvTable, row: &CsvRow, before: &[SceneRow]) -> Result<String> {
    let name = t.text(row, "name").to_string();
    if name.is_empty() {
        return Err(t.cell_error(row, "name", "", "empty name"));
    }
    if before.iter().any(|s| s.name == name) {
        return Err(t.cell_error(row, "name", &name, "duplicate scene name"));
    }
    // The name becomes a file name (sweep_<name>.csv) and a table cell.
    if name.starts_with('.')
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
    {
        return Err(t.cell_error(
            row,
            "name",
            &name,
            "may hold only letters, digits, '-', '_' and '.' (not first): it names output files",
        ));
    }
    Ok(name)
}

/// The surface's name: one surface, not `all`.
fn surface_name(t: &CsvTable, row: &CsvRow) -> Result<String> {
    let surface = t.text(row, "surface").to_string();
    if surface.is_empty() {
        return Err(t.cell_error(row, "surface", "", "empty surface"));
    }
    if surface == "all" {
        return Err(t.cell_error(
            row,
            "surface",
            &surface,
            "a scene takes one surface (one row per surface)",
        ));
    }
    Ok(surface)
}

/// (v_min, v_max): impact speeds with v_min < v_max.
fn speeds(t: &CsvTable, row: &CsvRow) -> Result<(f64, f64)> {
    let v_min = t.required_number(row, "v_min")?;
    let v_max = t.required_number(row, "v_max")?;
    for (column, param, v) in [("v_min", Param::VMin, v_min), ("v_max", Param::VMax, v_max)] {
        if let Err(e) = check_speed(param, v) {
            return Err(t.cell_error(row, column, t.text(row, column), &e.reason()));
        }
    }
    if v_max <= v_min {
        return Err(t.cell_error(
            row,
            "v_max",
            t.text(row, "v_max"),
            &format!(
                "must be > v_min = {} (the sweep and threshold range)",
                t.text(row, "v_min")
            ),
        ));
    }
    Ok((v_min, v_max))
}

/// The scene inputs of a row; empty cells take the defaults.
fn spec(t: &CsvTable, row: &CsvRow) -> Result<SceneSpec> {
    let d = SceneSpec::default();
    let num_or =
        |c: &str, default: f64| -> Result<f64> { Ok(t.number(row, c)?.unwrap_or(default)) };
    let max_rev = num_or("max_reversals", f64::from(d.max_reversals))?;
    if max_rev.fract() != 0.0 || !(1.0..=1e9).contains(&max_rev) {
        return Err(t.cell_error(
            row,
            "max_reversals",
            t.text(row, "max_reversals"),
            "must be a whole number in [1, 1e9]",
        ));
    }
    let solver = Solver {
        method: match t.text(row, "solver") {
            "" => d.solver.method,
            m => m
                .parse::<Method>()
                .map_err(|e| t.cell_error(row, "solver", m, &e.reason()))?,
        },
        rtol: num_or("rtol", d.solver.rtol)?,
        atol: num_or("atol", d.solver.atol)?,
        step: d.solver.step,
    };
    Ok(SceneSpec {
        mass: num_or("mass", d.mass)?,
        area: num_or("area", d.area)?,
        start_gap: num_or("start_gap", d.start_gap)?,
        contact: match t.text(row, "contact") {
            "" | "gw" => Contact::Gw,
            "sphere" => Contact::Sphere,
            c => return Err(t.cell_error(row, "contact", c, "must be gw or sphere")),
        },
        asperity: match t.text(row, "asperity") {
            "" => Asperity::Elastic,
            a => Asperity::parse(a).ok_or_else(|| {
                t.cell_error(
                    row,
                    "asperity",
                    a,
                    &format!("must be one of {}", Asperity::NAMES),
                )
            })?,
        },
        adhesion: boolean(t, row, "adhesion", true)?,
        terms: Terms {
            damping: t.number(row, "damping")?,
            preload: t.number(row, "preload")?,
        },
        solver,
        max_reversals: max_rev as u32,
        max_time: t.number(row, "max_time")?,
    })
}

fn boolean(t: &CsvTable, row: &CsvRow, column: &str, default: bool) -> Result<bool> {
    match t.text(row, column) {
        "" => Ok(default),
        "true" | "yes" | "1" => Ok(true),
        "false" | "no" | "0" => Ok(false),
        other => Err(t.cell_error(row, column, other, "must be true or false")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_asperity_column_is_optional_and_read() {
        let text = "name,surface,v_min,v_max,points,contact,asperity\n\
                    a,smooth,0.01,1,3,,\n\
                    b,smooth,0.01,1,3,sphere,thornton\n\
                    c,smooth,0.01,1,3,,kogut-etsion\n";
        let rows = parse_scenes("s.csv", text).unwrap();
        let laws: Vec<Asperity> = rows.iter().map(|r| r.spec.asperity).collect();
        assert_eq!(
            laws,
            [Asperity::Elastic, Asperity::Thornton, Asperity::KogutEtsion]
        );
        assert_eq!(rows[1].spec.contact, Contact::Sphere);
    }
}
