//! The library's errors as Python exceptions, with the CLI's message
//! in the keywords' names (`Error::render(Naming::Keywords)`: `start_gap`,
//! `v_hi`, where the CLI prints `start-gap`, `--v-hi` after "error: ").
//!
//! ```text
//! Interrupted                              -> KeyboardInterrupt
//! Read (an input file)                     -> FileNotFoundError, PermissionError or OSError
//! other input errors (is_input_error)      -> ValueError
//! failed computations and writes           -> RuntimeError
//! ```

use gwimpact::error::{Error, Naming};
use pyo3::PyErr;
use pyo3::exceptions::{
    PyFileNotFoundError, PyKeyboardInterrupt, PyOSError, PyPermissionError, PyRuntimeError,
    PyValueError,
};
use std::io::ErrorKind;

/// The Python exception of `e`.
pub fn to_py(e: Error) -> PyErr {
    let message = e.render(Naming::Keywords);
    match &e {
        Error::Interrupted => PyKeyboardInterrupt::new_err(message),
        Error::Read { source, .. } => match source.kind() {
            ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
            ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
            _ => PyOSError::new_err(message),
        },
        _ if e.is_input_error() => PyValueError::new_err(message),
        _ => PyRuntimeError::new_err(message),
    }
}

/// A ValueError in the library's words for a value the library has no
/// [`Param`](gwimpact::error::Param) for: `invalid NAME = VALUE: REASON`.
pub fn invalid(name: &str, value: impl std::fmt::Display, reason: &str) -> PyErr {
    PyValueError::new_err(format!("invalid {name} = {value}: {reason}"))
}
