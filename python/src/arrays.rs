//! numpy in: 1-D float arrays from any array-like, checked for shape.

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `value` (any array-like) as float64 values; a ValueError naming argument
/// `arg` unless it is 1-D (`what` says what it should hold).
pub fn floats_1d(arg: &str, what: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let np = value.py().import("numpy")?;
    let a = np.call_method1("asarray", (value, "float64"))?;
    let a = a.cast::<PyArray1<f64>>().map_err(|_| {
        let shape = a
            .getattr("shape")
            .map(|s| s.to_string())
            .unwrap_or_default();
        PyValueError::new_err(format!(
            "argument '{arg}': must be 1-D ({what}), got shape {shape}"
        ))
    })?;
    Ok(a.readonly().as_array().to_vec())
}
