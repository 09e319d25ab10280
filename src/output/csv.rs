//! The one way the program writes CSV: serde row structs ([`super::rows`])
//! through the `csv` crate, with two number formats.
//!
//! ```text
//! f64 field       shortest round-trip decimal (serde; ryu):  0.03394166906086319
//!                 (ryu switches to exponent form below 1e-5:  1.25e-7)
//! Sci(f64), sci   shortest round-trip exponent form ({:e}):   3.394166906086319e-2
//! Plain(f64)      Rust's Display ({}), never an exponent:     0, 0.5, 0.0000001
//! ```
//! Every format round-trips (parsing gives back the same f64). A column
//! whose values span decades down past 1e-5 (works in J, times in s, lengths
//! in m) is written in exponent form (`Sci`, or `#[serde(serialize_with =
//! "sci")]` on an f64 field) so that every row of it reads alike.

use crate::error::{Error, Result};
use serde::{Serialize, Serializer};

/// A number written in exponent form (`{:e}`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sci(pub f64);

impl Serialize for Sci {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(&format_args!("{:e}", self.0))
    }
}

/// Writes an f64 field in exponent form, as [`Sci`] does
/// (`#[serde(serialize_with = "sci")]`).
pub fn sci<S: Serializer>(v: &f64, s: S) -> std::result::Result<S::Ok, S::Error> {
    Sci(*v).serialize(s)
}

/// Writes an `Option<f64>` field in exponent form (empty for `None`).
pub fn sci_opt<S: Serializer>(v: &Option<f64>, s: S) -> std::result::Result<S::Ok, S::Error> {
    v.map(Sci).serialize(s)
}

/// A number written by `Display` (`{}`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plain(pub f64);

impl Serialize for Plain {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(&self.0)
    }
}

/// Serializes `rows` as CSV (header from the first row's field names).
pub fn csv_bytes<T: Serialize>(rows: &[T]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(csv_error)?;
    }
    w.into_inner().map_err(|e| csv_error(e.into_error()))
}

fn csv_error(e: impl std::fmt::Display) -> Error {
    Error::Render {
        message: format!("CSV: {e}"),
    }
}
