//! The `progress` keyword of long calls: `True` draws a bar on `sys.stderr`
//! (as the CLI's bar: what, bar, done/total, elapsed, eta), a callable is
//! called as `f(done, total)`. `detach::watched` calls [`Progress::report`]
//! from the calling thread with the GIL held, at most every
//! [`REPORT`](crate::detach::REPORT), and [`Progress::finish`] once at the end.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyBool;
use std::time::{Duration, Instant};

/// What a call shows of its progress.
pub enum Progress {
    Off,
    Bar(Bar),
    Callback { f: Py<PyAny>, total: u64 },
}

impl Progress {
    /// The `progress` argument of a call of `total` units of work (`what`
    /// names them on the bar): None or False (off), True (a bar), or a callable.
    pub fn from_arg(
        value: Option<&Bound<'_, PyAny>>,
        what: &str,
        total: u64,
    ) -> PyResult<Progress> {
        let Some(v) = value.filter(|v| !v.is_none()) else {
            return Ok(Progress::Off);
        };
        if let Ok(b) = v.cast::<PyBool>() {
            return Ok(if b.is_true() {
                Progress::Bar(Bar::new(v.py(), what, total))
            } else {
                Progress::Off
            });
        }
        if v.is_callable() {
            return Ok(Progress::Callback {
                f: v.clone().unbind(),
                total,
            });
        }
        Err(PyTypeError::new_err(format!(
            "argument 'progress': must be True, False, None or a callable f(done, total), not {}",
            v.get_type().name()?
        )))
    }

    /// True unless off: the monitor then counts finished units.
    pub fn is_on(&self) -> bool {
        !matches!(self, Progress::Off)
    }

    /// `done` units are finished. All of them is left to [`Progress::finish`],
    /// so the end is reported once (a periodic report can see the last unit
    /// done before the call returns).
    pub fn report(&mut self, py: Python<'_>, done: u64) -> PyResult<()> {
        match self {
            Progress::Off => Ok(()),
            Progress::Bar(bar) if done < bar.total => bar.draw(py, done, false),
            Progress::Callback { f, total } if done < *total => {
                f.call1(py, (done, *total)).map(drop)
            }
            _ => Ok(()),
        }
    }

    /// The work is over, all of it done: the last report (the bar ends its line).
    pub fn finish(&mut self, py: Python<'_>) -> PyResult<()> {
        match self {
            Progress::Off => Ok(()),
            Progress::Bar(bar) => {
                let total = bar.total;
                bar.draw(py, total, true)
            }
            Progress::Callback { f, total } => f.call1(py, (*total, *total)).map(drop),
        }
    }

    /// The work stopped short (an error, Ctrl-C): a bar drawn in place ends
    /// its line, so that the error is printed below it.
    pub fn abandon(&mut self, py: Python<'_>) {
        if let Progress::Bar(bar) = self
            && bar.tty
            && bar.drawn
            && let Ok(e) = stderr(py)
        {
            // the call's own exception is what matters: a failed newline is dropped
            let _ = e.call_method1("write", ("\n",));
        }
    }
}

/// A text bar on `sys.stderr`: redrawn in place on a terminal, else a line
/// at most every [`Bar::LINES`] (for logs and notebooks).
pub struct Bar {
    what: String,
    total: u64,
    start: Instant,
    tty: bool,
    /// something was drawn (a line to end if the work stops short)
    drawn: bool,
    last_line: Option<Instant>,
}

impl Bar {
    /// Width of the bar in characters.
    const WIDTH: u64 = 40;
    /// Least time between two lines when stderr is not a terminal.
    const LINES: Duration = Duration::from_secs(1);

    fn new(py: Python<'_>, what: &str, total: u64) -> Bar {
        let tty = stderr(py)
            .and_then(|e| e.call_method0("isatty")?.extract::<bool>())
            .unwrap_or(false);
        Bar {
            what: what.to_string(),
            total,
            start: Instant::now(),
            tty,
            drawn: false,
            last_line: None,
        }
    }

    /// `{what} [=====>    ] done/total hh:mm:ss eta Ns`.
    fn line(&self, done: u64) -> String {
        let total = self.total.max(1);
        let filled = (Self::WIDTH * done.min(total) / total) as usize;
        let mut bar = "=".repeat(filled);
        if filled < Self::WIDTH as usize {
            bar.push('>');
        }
        let elapsed = self.start.elapsed().as_secs_f64();
        let eta = if done == 0 {
            "?".to_string()
        } else {
            format!(
                "{:.0}s",
                elapsed * (total - done.min(total)) as f64 / done as f64
            )
        };
        let s = elapsed as u64;
        format!(
            "{} [{bar:<w$}] {done}/{} {:02}:{:02}:{:02} eta {eta}",
            self.what,
            self.total,
            s / 3600,
            s / 60 % 60,
            s % 60,
            w = Self::WIDTH as usize
        )
    }

    fn draw(&mut self, py: Python<'_>, done: u64, last: bool) -> PyResult<()> {
        let text = if self.tty {
            format!("\r{}{}", self.line(done), if last { "\n" } else { "" })
        } else if last || self.last_line.is_none_or(|t| t.elapsed() >= Self::LINES) {
            self.last_line = Some(Instant::now());
            format!("{}\n", self.line(done))
        } else {
            return Ok(());
        };
        if let Ok(e) = stderr(py) {
            e.call_method1("write", (text,))?;
            e.call_method0("flush")?;
            self.drawn = true;
        }
        Ok(())
    }
}

/// `sys.stderr` (an error where there is none, e.g. under pythonw).
fn stderr(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let e = py.import("sys")?.getattr("stderr")?;
    if e.is_none() {
        return Err(PyTypeError::new_err("no sys.stderr"));
    }
    Ok(e)
}
