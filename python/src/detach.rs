//! Long computations with the GIL released, stopped by Ctrl-C.
//!
//! Python runs signal handlers only on its main thread, and only when that
//! thread asks. So the work runs on a scoped worker thread (whose rayon tasks
//! fill the pool) while the calling thread waits with the GIL released,
//! taking it back every [`POLL`] to call `PyErr_CheckSignals`. A pending
//! KeyboardInterrupt sets the monitor's flag; the study sees it in
//! `Monitor::cancelled` before its next impact and returns
//! `Error::Interrupted`, and the caller re-raises the KeyboardInterrupt.
//! Called from another Python thread, the check is a no-op (as in Python).
//!
//! The same waiting thread reports progress, when asked (`progress=True`: a
//! bar on `sys.stderr`; `progress=f`: `f(done, total)`): the studies count
//! finished impacts (or map points) in the monitor, and every [`REPORT`] the
//! waiting thread, holding the GIL only for that, passes the count on; once
//! more at the end with done = total. The Python code of a callback thus runs
//! on the calling thread, never on a worker; an exception it raises stops the
//! work as Ctrl-C does and is the call's exception. With progress off the
//! monitor does not count (one flag test per impact).
//!
//! A panic in the work (a bug) comes back as a RuntimeError, never across
//! the boundary.

use crate::errors::to_py;
use crate::progress::Progress;
use gwimpact::studies::Monitor;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How often the waiting thread checks for signals.
const POLL: Duration = Duration::from_millis(20);

/// How often, at most, progress is reported while the work runs.
pub const REPORT: Duration = Duration::from_millis(100);

/// The monitor handed to the studies: stopped by the flag, counting the
/// finished units of work when progress is shown.
#[derive(Default)]
pub struct Stop {
    stop: AtomicBool,
    counting: bool,
    done: AtomicU64,
}

impl Monitor for Stop {
    fn step(&self) {
        if self.counting {
            self.done.fetch_add(1, Ordering::Relaxed);
        }
    }

    fn cancelled(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// Runs `work` with the GIL released; Ctrl-C raises KeyboardInterrupt (and
/// stops the work, where it takes the monitor).
pub fn detached<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Stop) -> gwimpact::Result<T> + Send,
{
    watched(py, &mut Progress::Off, work)
}

/// As [`detached`], reporting the monitor's count of finished units to
/// `progress` (see the module's notes); an exception of the report stops the
/// work and is returned.
pub fn watched<T, F>(py: Python<'_>, progress: &mut Progress, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Stop) -> gwimpact::Result<T> + Send,
{
    let stop = Stop {
        counting: progress.is_on(),
        ..Stop::default()
    };
    // the first exception of a signal handler or of the progress report
    let mut raised: Option<PyErr> = None;
    let outcome = py.detach(|| {
        std::thread::scope(|s| {
            let (done, finished) = mpsc::channel::<()>();
            let stop = &stop;
            let worker = s.spawn(move || {
                let r = work(stop);
                let _ = done.send(());
                r
            });
            let (mut reported, mut last) = (0, Instant::now());
            while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(POLL) {
                if raised.is_some() {
                    continue; // stopping: wait for the worker
                }
                let count = stop.done.load(Ordering::Relaxed);
                let report = count != reported && last.elapsed() >= REPORT;
                let r = Python::attach(|py| {
                    py.check_signals()?;
                    if report {
                        progress.report(py, count)?;
                    }
                    Ok::<_, PyErr>(())
                });
                if report {
                    (reported, last) = (count, Instant::now());
                }
                if let Err(e) = r {
                    raised = Some(e);
                    stop.stop.store(true, Ordering::Relaxed);
                }
            }
            worker.join()
        })
    });
    let result = match (outcome, raised) {
        // the signal handler's (KeyboardInterrupt) or the callback's exception,
        // whatever the work made of it
        (_, Some(e)) => Err(e),
        (Ok(r), None) => r.map_err(to_py),
        (Err(panic), None) => Err(bug(panic)),
    };
    match result {
        Ok(value) => progress.finish(py).map(|_| value),
        Err(e) => {
            progress.abandon(py);
            Err(e)
        }
    }
}

/// Runs a short computation (one impact) with the GIL released, without the
/// watching thread: the library cannot stop it midway anyway.
pub fn released<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> gwimpact::Result<T> + Send,
{
    match py.detach(|| std::panic::catch_unwind(AssertUnwindSafe(work))) {
        Ok(r) => r.map_err(to_py),
        Err(panic) => Err(bug(panic)),
    }
}

/// A panic (a bug) as a RuntimeError with its message.
fn bug(panic: Box<dyn std::any::Any + Send>) -> PyErr {
    let text = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".to_string());
    PyRuntimeError::new_err(format!(
        "internal error (a bug in gwimpact, please report it): {text}"
    ))
}
