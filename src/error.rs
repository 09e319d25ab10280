//! The one error type of the library, and the range checks that produce its
//! commonest variant.
//!
//! Every variant names what was wrong and its value. Parameters are named by
//! [`Param`]: the library's own messages (`Display`) use physical names
//! ("start gap", "time limit"); a front end renders the same error in its own
//! spelling with [`Error::render`] (the command line: [`Naming::Flags`],
//! "start-gap", "max-time"). A parameter a message tells the user to set
//! ("use --contact sphere") is kept as a [`Param`] in its [`Message`], so that
//! each front end spells it too. Exit codes follow [`Error::is_input_error`].

use std::path::PathBuf;
use std::sync::Arc;
use thiserror::Error;

pub use crate::dynamics::params::{Naming, Param};

/// The text of a message, with the parameters it tells the user to set kept as
/// parameters: `Message::from("use ").param(Param::Contact).then(" sphere")`
/// reads "use --contact sphere" on the command line, "use contact sphere" in
/// Python ([`Message::render`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Message(Vec<Piece>);

/// One piece of a [`Message`].
#[derive(Debug, Clone, PartialEq)]
enum Piece {
    Text(String),
    Param(Param),
}

impl Message {
    /// The message with `text` appended.
    pub fn then(mut self, text: &str) -> Self {
        match self.0.last_mut() {
            Some(Piece::Text(last)) => last.push_str(text),
            _ => self.0.push(Piece::Text(text.to_string())),
        }
        self
    }

    /// The message with `param` appended, spelled as the front end names what to type.
    pub fn param(mut self, param: Param) -> Self {
        self.0.push(Piece::Param(param));
        self
    }

    /// The message with `other` appended.
    pub fn append(mut self, other: Message) -> Self {
        for piece in other.0 {
            self = match piece {
                Piece::Text(t) => self.then(&t),
                Piece::Param(p) => self.param(p),
            };
        }
        self
    }

    /// Whether the message says nothing.
    pub fn is_empty(&self) -> bool {
        self.0
            .iter()
            .all(|p| matches!(p, Piece::Text(t) if t.is_empty()))
    }

    /// The text with each parameter spelled as `naming` says: `--contact`
    /// (flags, and the library's own `Display`), `contact` (keywords).
    pub fn render(&self, naming: Naming) -> String {
        self.0
            .iter()
            .map(|piece| match (piece, naming) {
                (Piece::Text(t), _) => t.clone(),
                (Piece::Param(p), Naming::Keywords) => p.keyword(),
                (Piece::Param(p), Naming::Physical | Naming::Flags) => format!("--{}", p.flag()),
            })
            .collect()
    }
}

impl std::fmt::Display for Message {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render(Naming::Physical))
    }
}

impl From<&str> for Message {
    fn from(text: &str) -> Self {
        Message::default().then(text)
    }
}

impl From<&String> for Message {
    fn from(text: &String) -> Self {
        Message::from(text.as_str())
    }
}

impl From<String> for Message {
    fn from(text: String) -> Self {
        Message(vec![Piece::Text(text)])
    }
}

/// Everything the library can refuse or fail at.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter outside its valid range.
    #[error("invalid {} = {}: {reason}{}", .param.name(), one_line(.value), hint_suffix(.hint, Naming::Physical))]
    InvalidParameter {
        /// which parameter
        param: Param,
        /// the value as given
        value: String,
        /// what would be valid
        reason: Message,
        /// what the user can do about it
        hint: Option<Message>,
    },
    /// A CSV file that cannot be read as the expected table.
    #[error("{}:{line}: {}", one_line(.file), csv_message(.message, .cause.as_deref(), Naming::Physical))]
    Csv {
        /// the file as named by the user
        file: String,
        /// the line (from 1)
        line: u64,
        /// what is wrong, or the context of `cause` (may be empty)
        message: Message,
        /// the error of the value on this line, if there is one
        #[source]
        cause: Option<Box<Error>>,
    },
    /// A surface name not among those loaded.
    #[error("unknown surface '{}' (known: {known})", one_line(.name))]
    UnknownSurface {
        /// the name asked for
        name: String,
        /// the names loaded, comma-separated
        known: String,
    },
    /// An input file that could not be read.
    #[error("{}: {source}", one_line(&.path.display().to_string()))]
    Read {
        /// the file
        path: PathBuf,
        /// why
        source: std::io::Error,
    },
    /// An output path refused before any work (its folder is missing, it is a folder).
    #[error("{}: {reason}", one_line(&.path.display().to_string()))]
    OutputPath {
        /// the path
        path: PathBuf,
        /// why it cannot be written
        reason: String,
    },
    /// An output file that could not be written.
    #[error("{}: {source}", one_line(&.path.display().to_string()))]
    Write {
        /// the file (`<stdout>` for standard output)
        path: PathBuf,
        /// why
        source: std::io::Error,
    },
    /// A figure that could not be drawn.
    #[error("cannot draw the figure: {message}")]
    Render {
        /// the drawing library's message
        message: String,
    },
    /// The ODE solver gave up; `stage` says where.
    #[error("integration failed during {stage}: {source}")]
    Integration {
        /// the stroke or step that failed
        stage: String,
        /// ode_solvers' error
        #[source]
        source: ode_solvers::dop_shared::IntegrationError,
    },
    /// A computation produced a non-finite number.
    #[error("non-finite {what} at tau = {tau}")]
    NonFinite {
        /// the quantity
        what: String,
        /// dimensionless time where it happened
        tau: f64,
    },
    /// A run came to where a scene term's force is undefined (the stiffening
    /// bearing's d = d_f - H), h and that floor in sigma; `dynamics::walk`
    /// names the term's inputs in SI.
    #[error(
        "the run reached h = {h} sigma, where a scene term's force is undefined below h = {floor} sigma"
    )]
    Singular {
        /// the deepest h the integrator reached
        h: f64,
        /// where the force is undefined
        floor: f64,
    },
    /// The run was interrupted by the user.
    #[error("interrupted")]
    Interrupted,
    /// Some of several computations failed (each reported before); `what` names the job.
    #[error("{what}: {message}")]
    Failed {
        /// the job
        what: String,
        /// which parts failed
        message: String,
    },
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, Error>;

/// An error kept as the outcome of one part of a study (a fitted scene's
/// threshold, a map point), in a result that is cloned and compared: shared,
/// and equal to another failure that says the same.
#[derive(Debug, Clone)]
pub struct Failure(Arc<Error>);

impl Failure {
    /// The error.
    pub fn error(&self) -> &Error {
        &self.0
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure(Arc::new(e))
    }
}

impl PartialEq for Failure {
    fn eq(&self, other: &Self) -> bool {
        self.0.to_string() == other.0.to_string()
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

fn hint_suffix(hint: &Option<Message>, naming: Naming) -> String {
    hint.as_ref()
        .map_or(String::new(), |h| format!(" ({})", h.render(naming)))
}

fn csv_message(message: &Message, cause: Option<&Error>, naming: Naming) -> String {
    let message = one_line(&message.render(naming));
    match cause {
        None => message,
        Some(c) if message.is_empty() => c.render(naming),
        Some(c) => format!("{message}: {}", c.render(naming)),
    }
}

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
    /// Shorthand for [`Error::InvalidParameter`] without a hint.
    pub fn invalid(param: Param, value: impl std::fmt::Display, reason: &str) -> Self {
        Error::invalid_because(param, value, reason.into())
    }

    /// [`Error::invalid`] with a reason that names parameters to set.
    pub fn invalid_because(param: Param, value: impl std::fmt::Display, reason: Message) -> Self {
        Error::InvalidParameter {
            param,
            value: value.to_string(),
            reason,
            hint: None,
        }
    }

    /// The same error with the axes of a map named as the main job's
    /// (`XAxis` -> `MapX`, `YAxis` -> `MapY`).
    pub fn as_job_map(self) -> Self {
        match self {
            Error::InvalidParameter {
                param,
                value,
                reason,
                hint,
            } => Error::InvalidParameter {
                param: match param {
                    Param::XAxis => Param::MapX,
                    Param::YAxis => Param::MapY,
                    p => p,
                },
                value,
                reason,
                hint,
            },
            other => other,
        }
    }

    /// The same error with `hint` (what to do about it) added to an invalid parameter.
    pub fn with_hint(self, text: impl Into<Message>) -> Self {
        match self {
            Error::InvalidParameter {
                param,
                value,
                reason,
                ..
            } => Error::InvalidParameter {
                param,
                value,
                reason,
                hint: Some(text.into()),
            },
            other => other,
        }
    }

    /// The reason part of an invalid parameter (what would be valid); the whole
    /// message for other errors.
    pub fn reason(&self) -> Message {
        match self {
            Error::InvalidParameter { reason, .. } => reason.clone(),
            other => other.to_string().into(),
        }
    }

    /// The message with parameters spelled as `naming` says.
    pub fn render(&self, naming: Naming) -> String {
        match (self, naming) {
            (
                Error::InvalidParameter {
                    param,
                    value,
                    reason,
                    hint,
                },
                Naming::Flags | Naming::Keywords,
            ) => format!(
                "invalid {} = {}: {}{}",
                if naming == Naming::Keywords {
                    param.keyword()
                } else {
                    param.flag().to_string()
                },
                one_line(value),
                reason.render(naming),
                hint_suffix(hint, naming)
            ),
            (
                Error::Csv {
                    file,
                    line,
                    message,
                    cause,
                },
                _,
            ) => format!(
                "{}:{line}: {}",
                one_line(file),
                csv_message(message, cause.as_deref(), naming)
            ),
            _ => self.to_string(),
        }
    }

    /// Names the impact a failed integration belongs to (its surface and
    /// speed), so that a sweep's or a threshold's failure says which one.
    pub fn at_impact(self, surface: &str, velocity: f64) -> Self {
        match self {
            Error::Integration { stage, source } => Error::Integration {
                stage: format!("{stage} ({surface} at {} m/s)", show(velocity)),
                source,
            },
            other => other,
        }
    }

    /// Whether this is a write to a pipe whose reader has gone (`gwimpact ... | head`):
    /// the command line then ends quietly, as command-line tools do.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, Error::Write { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
    }

    /// True for errors in what the user gave (exit code 2), false for failed
    /// computations and failed writes (1).
    pub fn is_input_error(&self) -> bool {
        matches!(
            self,
            Error::InvalidParameter { .. }
                | Error::Csv { .. }
                | Error::UnknownSurface { .. }
                | Error::Read { .. }
                | Error::OutputPath { .. }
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
pub fn positive(param: Param, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(param, value, "must be a finite number"));
    }
    if value <= 0.0 {
        return Err(Error::invalid(param, show(value), "must be > 0"));
    }
    Ok(value)
}

/// Checks that `value` is finite and >= 0.
pub fn non_negative(param: Param, value: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(param, value, "must be a finite number"));
    }
    if value < 0.0 {
        return Err(Error::invalid(param, show(value), "must be >= 0"));
    }
    Ok(value)
}

/// Checks that `value` is finite and in [lo, hi]; the parameter's unit follows
/// the bounds in the message.
pub fn in_range(param: Param, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if !value.is_finite() {
        return Err(Error::invalid(param, value, "must be a finite number"));
    }
    if !(lo..=hi).contains(&value) {
        let unit = match param.unit() {
            "" => String::new(),
            u => format!(" {u}"),
        };
        return Err(Error::invalid(
            param,
            show(value),
            &format!("must be in [{}, {}]{unit}", show(lo), show(hi)),
        ));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_name_the_python_keywords_where_flags_name_the_cli_flags() {
        let e = Error::invalid(Param::StartGap, "0", "must be > 0").with_hint(
            Message::from("see ")
                .param(Param::VHi)
                .then(" and ")
                .param(Param::Contact)
                .then(" sphere"),
        );
        assert_eq!(
            e.render(Naming::Flags),
            "invalid start-gap = 0: must be > 0 (see --v-hi and --contact sphere)"
        );
        assert_eq!(
            e.render(Naming::Keywords),
            "invalid start_gap = 0: must be > 0 (see v_hi and contact sphere)"
        );
        assert_eq!(
            e.to_string(),
            "invalid start gap = 0: must be > 0 (see --v-hi and --contact sphere)"
        );
    }

    #[test]
    fn a_file_message_naming_a_flag_is_spelled_by_each_front_end() {
        let e = Error::Csv {
            file: "m.csv".into(),
            line: 1,
            message: Message::from("holds shard 1/2 (resume it with ")
                .param(Param::Shard)
                .then(" 1/2)"),
            cause: None,
        };
        assert_eq!(
            e.render(Naming::Flags),
            "m.csv:1: holds shard 1/2 (resume it with --shard 1/2)"
        );
        assert_eq!(e.to_string(), e.render(Naming::Flags));
        assert_eq!(
            e.render(Naming::Keywords),
            "m.csv:1: holds shard 1/2 (resume it with shard 1/2)"
        );
    }

    #[test]
    fn parameters_are_named_physically_by_the_library_and_by_flag_for_the_cli() {
        let e = in_range(Param::StartGap, 0.0, 1e-12, 1e-5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid start gap = 0: must be in [1e-12, 1e-5] m"
        );
        assert_eq!(
            e.render(Naming::Flags),
            "invalid start-gap = 0: must be in [1e-12, 1e-5] m"
        );
        let csv = Error::Csv {
            file: "s.csv".into(),
            line: 3,
            message: "scene 'a'".into(),
            cause: Some(Box::new(e.with_hint("raise it"))),
        };
        assert_eq!(
            csv.render(Naming::Flags),
            "s.csv:3: scene 'a': invalid start-gap = 0: must be in [1e-12, 1e-5] m (raise it)"
        );
        assert!(csv.is_input_error());
    }
}
