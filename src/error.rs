//! The one error type of the library. Every variant names what was wrong and its value.

use thiserror::Error;

/// Everything the library can refuse or fail at.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter outside its valid range.
    #[error("invalid {name} = {}: {reason}", one_line(.value))]
    InvalidParameter {
        name: String,
        value: String,
        reason: String,
    },
    /// A CSV file that cannot be read as the expected table.
    #[error("{}:{line}: {}", one_line(.file), one_line(.message))]
    Csv {
        file: String,
        line: u64,
        message: String,
    },
    /// A surface name not among those loaded.
    #[error("unknown surface '{}' (known: {known})", one_line(.name))]
    UnknownSurface { name: String, known: String },
    /// A file that could not be read or written.
    #[error("{}: {}", one_line(.path), one_line(.message))]
    Io { path: String, message: String },
    /// The ODE solver gave up; `stage` says where.
    #[error("integration failed during {stage}: {source}")]
    Integration {
        stage: String,
        #[source]
        source: ode_solvers::dop_shared::IntegrationError,
    },
    /// A computation produced a non-finite number.
    #[error("non-finite {what} at tau = {tau}")]
    NonFinite { what: String, tau: f64 },
    /// The run was interrupted by the user.
    #[error("interrupted")]
    Interrupted,
    /// Some of several computations failed (each reported before); `what` names the job.
    #[error("{what}: {message}")]
    Failed { what: String, message: String },
}

pub type Result<T> = std::result::Result<T, Error>;

/// `text` with control characters (newlines above all) escaped, so that an
/// error naming what the user typed stays on one line.
pub fn one_line(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(name: &str, value: impl std::fmt::Display, reason: &str) -> Self {
        Error::InvalidParameter {
            name: name.to_string(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }

    /// True for errors in what the user gave (exit code 2), false for failed computations (1).
    pub fn is_input_error(&self) -> bool {
        matches!(
            self,
            Error::InvalidParameter { .. }
                | Error::Csv { .. }
                | Error::UnknownSurface { .. }
                | Error::Io { .. }
        )
    }
}

/// A number as a message shows it: plain when short, else in exponent form
/// (so 1e300 is not printed as 301 digits, nor 1e-9 as 0.000000001).
pub fn show(value: f64) -> String {
    if value == 0.0 || !value.is_finite() || (1e-3..1e6).contains(&value.abs()) {
        value.to_string()
    } else {
        format!("{value:e}")
    }
}

/// Checks that `value` is finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(name, value, "must be a finite number"));
    }
    if value <= 0.0 {
        return Err(Error::invalid(name, show(value), "must be > 0"));
    }
    Ok(value)
}

/// Checks that `value` is finite and >= 0.
pub fn non_negative(name: &str, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(name, value, "must be a finite number"));
    }
    if value < 0.0 {
        return Err(Error::invalid(name, show(value), "must be >= 0"));
    }
    Ok(value)
}

/// Checks that `value` is finite and in [lo, hi]; `unit` is appended to the bounds in messages.
pub fn in_range(name: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(name, value, "must be a finite number"));
    }
    if !(lo..=hi).contains(&value) {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        return Err(Error::invalid(
            name,
            show(value),
            &format!("must be in [{}, {}]{unit}", show(lo), show(hi)),
        ));
    }
    Ok(value)
}
