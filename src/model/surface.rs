//! Surfaces: the raw inputs of the paper's Table 1 and their dimensionless groups.
//!
//! ```text
//! A0 = eta R sigma      B0 = gamma / (K sigma)      R0 = R / sigma
//! eps0 = eps / sigma    t0 = t / sigma
//! ```
//! (docs/MODEL.md section 1.) Reading surfaces from CSV is `input::surfaces`.

use crate::error::{Error, Param, Result, in_range, non_negative, positive, show};

/// The columns a surfaces file must have, in order.
pub const SURFACE_COLUMNS: [&str; 8] = ["name", "eta", "R", "sigma", "gamma", "K", "Y", "eps"];

/// The columns a surfaces file may have: `t` (reported only, 0 when absent)
/// and `nu` ([`DEFAULT_NU`] when absent).
pub const OPTIONAL_SURFACE_COLUMNS: [&str; 2] = ["t", "nu"];

/// The physical range accepted for each raw input (column, lowest, highest, unit).
/// Wide on purpose (real head-disk surfaces sit well inside): a value outside is
/// a unit mistake, not a surface.
pub const SURFACE_RANGES: [(&str, f64, f64, &str); 9] = [
    ("eta", 1e6, 1e18, "1/m^2"),
    ("R", 1e-8, 1e-2, "m"),
    ("sigma", 1e-11, 1e-6, "m"),
    ("gamma", 0.0, 10.0, "N/m"),
    ("K", 1e5, 1e13, "Pa"),
    ("Y", 1e5, 1e12, "Pa"),
    ("eps", 1e-11, 1e-8, "m"),
    ("t", 0.0, 1e-5, "m"),
    ("nu", 0.0, 0.5, ""),
];

/// Poisson's ratio of a surface whose CSV has no `nu` column.
pub const DEFAULT_NU: f64 = 0.3;

/// The [`Param`] of a surface column (its name and unit from [`SURFACE_RANGES`]).
pub fn column_param(column: &'static str) -> Param {
    let unit = SURFACE_RANGES
        .iter()
        .find(|r| r.0 == column)
        .map_or("", |r| r.3);
    Param::Surface(column, unit)
}

/// One combined head-disk surface, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// the name it is selected by (letters, digits, '-', '_', '.')
    pub name: String,
    /// asperity density [1/m^2]
    pub eta: f64,
    /// asperity summit radius \[m\]
    pub r: f64,
    /// standard deviation of summit heights \[m\]
    pub sigma: f64,
    /// surface energy [N/m]; 0 turns adhesion off
    pub gamma: f64,
    /// Hertz constant K = (4/3) E* \[Pa\]
    pub k: f64,
    /// yield strength \[Pa\] (the yield check and the elastic-plastic laws)
    pub y: f64,
    /// equilibrium intermolecular distance \[m\]
    pub eps: f64,
    /// lubricant thickness \[m\] (reported only)
    pub t: f64,
    /// Poisson's ratio (the CEB hardness factor and the elastic-plastic laws;
    /// [`DEFAULT_NU`] when the CSV has no `nu` column)
    pub nu: f64,
}

/// The dimensionless groups of a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groups {
    /// A0 = eta R sigma
    pub a0: f64,
    /// B0 = gamma / (K sigma)
    pub b0: f64,
    /// R0 = R / sigma
    pub r0: f64,
    /// eps0 = eps / sigma
    pub eps0: f64,
    /// t0 = t / sigma
    pub t0: f64,
}

impl Surface {
    /// Checks every field: positive (gamma and t may be 0), inside
    /// [`SURFACE_RANGES`], and sigma and eps below the summit radius.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [
            ("eta", self.eta),
            ("R", self.r),
            ("sigma", self.sigma),
            ("K", self.k),
            ("Y", self.y),
            ("eps", self.eps),
        ] {
            positive(column_param(name), value)?;
        }
        non_negative(column_param("gamma"), self.gamma)?;
        non_negative(column_param("t"), self.t)?;
        non_negative(column_param("nu"), self.nu)?;
        for (name, value) in [("sigma", self.sigma), ("eps", self.eps)] {
            if value >= self.r {
                let why = if name == "sigma" {
                    " (GW asperities are shallow caps)"
                } else {
                    ""
                };
                return Err(Error::invalid(
                    column_param(name),
                    show(value),
                    &format!(
                        "must be smaller than the summit radius R = {}{why}",
                        show(self.r)
                    ),
                ));
            }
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
            ("nu", self.nu),
        ] {
            if let Some(&(_, lo, hi, _)) = SURFACE_RANGES.iter().find(|r| r.0 == name) {
                in_range(column_param(name), value, lo, hi)?;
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
