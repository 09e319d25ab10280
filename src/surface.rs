//! Surfaces: the raw inputs of the paper's Table 1 and their dimensionless groups.
//!
//! ```text
//! A0 = eta R sigma      B0 = gamma / (K sigma)      R0 = R / sigma
//! eps0 = eps / sigma    t0 = t / sigma
//! ```
//! (MODEL.md section 1.) The built-in table is `cases/surfaces.csv`, compiled in.

use crate::error::{Error, Result};
use crate::table_csv::CsvTable;

/// The built-in copy of `cases/surfaces.csv`.
pub const BUILTIN_SURFACES: &str = include_str!("../cases/surfaces.csv");

/// Column names of a surfaces file, in order.
pub const SURFACE_COLUMNS: [&str; 9] = ["name", "eta", "R", "sigma", "gamma", "K", "Y", "eps", "t"];

/// The physical range accepted for each raw input (column, lowest, highest, unit).
/// Wide on purpose (real head-disk surfaces sit well inside): a value outside is
/// a unit mistake, not a surface.
pub const SURFACE_RANGES: [(&str, f64, f64, &str); 8] = [
    ("eta", 1e6, 1e18, "1/m^2"),
    ("R", 1e-8, 1e-2, "m"),
    ("sigma", 1e-11, 1e-6, "m"),
    ("gamma", 0.0, 10.0, "N/m"),
    ("K", 1e5, 1e13, "Pa"),
    ("Y", 1e5, 1e12, "Pa"),
    ("eps", 1e-11, 1e-8, "m"),
    ("t", 0.0, 1e-5, "m"),
];

/// One combined head-disk surface, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    pub name: String,
    /// asperity density [1/m^2]
    pub eta: f64,
    /// asperity summit radius [m]
    pub r: f64,
    /// standard deviation of summit heights [m]
    pub sigma: f64,
    /// surface energy [N/m]; 0 turns adhesion off
    pub gamma: f64,
    /// Hertz constant K = (4/3) E* [Pa]
    pub k: f64,
    /// yield strength [Pa] (validity check only)
    pub y: f64,
    /// equilibrium intermolecular distance [m]
    pub eps: f64,
    /// lubricant thickness [m] (reported only)
    pub t: f64,
}

/// The dimensionless groups of a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groups {
    pub a0: f64,
    pub b0: f64,
    pub r0: f64,
    pub eps0: f64,
    pub t0: f64,
}

impl Surface {
    /// Checks every field; `what` names the source in messages.
    pub fn validate(&self) -> Result<()> {
        let field = |f: &str| format!("surface '{}' {f}", self.name);
        for (name, value) in [
            ("eta", self.eta),
            ("R", self.r),
            ("sigma", self.sigma),
            ("K", self.k),
            ("Y", self.y),
            ("eps", self.eps),
        ] {
            crate::error::positive(&field(name), value)?;
        }
        crate::error::non_negative(&field("gamma"), self.gamma)?;
        crate::error::non_negative(&field("t"), self.t)?;
        if self.sigma >= self.r {
            return Err(Error::invalid(
                &field("sigma"),
                crate::error::show(self.sigma),
                &format!(
                    "must be smaller than the summit radius R = {} (GW asperities are shallow caps)",
                    crate::error::show(self.r)
                ),
            ));
        }
        if self.eps >= self.r {
            return Err(Error::invalid(
                &field("eps"),
                crate::error::show(self.eps),
                &format!(
                    "must be smaller than the summit radius R = {}",
                    crate::error::show(self.r)
                ),
            ));
        }
        for (name, value) in [
            ("eta", self.eta),
            ("R", self.r),
            ("sigma", self.sigma),
            ("gamma", self.gamma),
            ("K", self.k),
            ("Y", self.y),
            ("eps", self.eps),
            ("t", self.t),
        ] {
            if let Some(&(_, lo, hi, unit)) = SURFACE_RANGES.iter().find(|r| r.0 == name) {
                crate::error::in_range(&field(name), value, lo, hi, unit)?;
            }
        }
        Ok(())
    }

    /// A0, B0, R0, eps0, t0.
    pub fn groups(&self) -> Groups {
        Groups {
            a0: self.eta * self.r * self.sigma,
            b0: self.gamma / (self.k * self.sigma),
            r0: self.r / self.sigma,
            eps0: self.eps / self.sigma,
            t0: self.t / self.sigma,
        }
    }

    /// Surface energy set to zero (no adhesion anywhere).
    pub fn without_adhesion(&self) -> Surface {
        Surface {
            gamma: 0.0,
            ..self.clone()
        }
    }
}

/// Parses a surfaces CSV (columns [`SURFACE_COLUMNS`]); `file` names it in errors.
pub fn parse_surfaces(file: &str, text: &str) -> Result<Vec<Surface>> {
    let table = CsvTable::parse(file, text, &SURFACE_COLUMNS, &[])?;
    if table.rows.is_empty() {
        return Err(Error::Csv {
            file: file.to_string(),
            line: 1,
            message: "no surfaces: the file has a header but no rows".into(),
        });
    }
    let mut surfaces: Vec<Surface> = Vec::new();
    for row in &table.rows {
        let name = table.text(row, "name").to_string();
        if name.is_empty() {
            return Err(table.cell_error(row, "name", "", "empty name"));
        }
        if surfaces.iter().any(|s| s.name == name) {
            return Err(table.cell_error(row, "name", &name, "duplicate surface name"));
        }
        // The name is typed after --surface and printed unquoted in CSV output.
        if !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
        {
            return Err(table.cell_error(
                row,
                "name",
                &name,
                "may hold only letters, digits, '-', '_' and '.'",
            ));
        }
        if name == "all" {
            return Err(table.cell_error(
                row,
                "name",
                &name,
                "'all' is reserved (--surface all selects every surface)",
            ));
        }
        let num = |c: &str| table.required_number(row, c);
        let surface = Surface {
            name: name.clone(),
            eta: num("eta")?,
            r: num("R")?,
            sigma: num("sigma")?,
            gamma: num("gamma")?,
            k: num("K")?,
            y: num("Y")?,
            eps: num("eps")?,
            t: num("t")?,
        };
        surface.validate().map_err(|e| Error::Csv {
            file: file.to_string(),
            line: row.line,
            message: e.to_string(),
        })?;
        surfaces.push(surface);
    }
    Ok(surfaces)
}

/// The three surfaces of Table 1.
pub fn builtin_surfaces() -> Vec<Surface> {
    parse_surfaces("cases/surfaces.csv (built-in)", BUILTIN_SURFACES)
        .expect("the built-in surfaces table is valid")
}

/// Loads surfaces from `path`, or the built-in table when `None`.
pub fn load_surfaces(path: Option<&std::path::Path>) -> Result<Vec<Surface>> {
    match path {
        None => Ok(builtin_surfaces()),
        Some(p) => {
            let text = crate::table_csv::read_text(p)?;
            parse_surfaces(&p.display().to_string(), &text)
        }
    }
}

/// The surfaces named by `name` ("all" selects every one).
pub fn select<'a>(surfaces: &'a [Surface], name: &str) -> Result<Vec<&'a Surface>> {
    if name == "all" {
        return Ok(surfaces.iter().collect());
    }
    surfaces
        .iter()
        .find(|s| s.name == name)
        .map(|s| vec![s])
        .ok_or_else(|| Error::UnknownSurface {
            name: name.to_string(),
            known: surfaces
                .iter()
                .map(|s| s.name.as_str())
                .chain(["all"])
                .collect::<Vec<_>>()
                .join(", "),
        })
}
