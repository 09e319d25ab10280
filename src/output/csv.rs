//! The one way the program writes CSV: serde row structs ([`super::rows`])
//! through the `csv` crate, with two number formats.
//!
//! ```text
//! f64 field       shortest round-trip decimal (serde; ryu):  0.03394166906086319
//! Sci(f64)        shortest round-trip exponent form ({:e}):   3.394166906086319e-2
//! Plain(f64)      Rust's Display ({}):                        0, 0.5, 1e-7
//! ```
//! Every format round-trips (parsing gives back the same f64).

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
