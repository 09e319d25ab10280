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
//! A panic in the work (a bug) comes back as a RuntimeError, never across
//! the boundary.

use crate::errors::to_py;
use gwimpact::studies::Monitor;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How often the waiting thread checks for signals.
const POLL: Duration = Duration::from_millis(20);

/// The monitor handed to the studies: no progress, stopped by the flag.
#[derive(Default)]
pub struct Stop(AtomicBool);

impl Monitor for Stop {
    fn cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Runs `work` with the GIL released; Ctrl-C raises KeyboardInterrupt (and
/// stops the work, where it takes the monitor).
pub fn detached<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Stop) -> gwimpact::Result<T> + Send,
{
    let stop = Stop::default();
    let mut signal: Option<PyErr> = None;
    let outcome = py.detach(|| {
        std::thread::scope(|s| {
            let (done, finished) = mpsc::channel::<()>();
            let stop = &stop;
            let worker = s.spawn(move || {
                let r = work(stop);
                let _ = done.send(());
                r
            });
            while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(POLL) {
                if signal.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    signal = Some(e);
                    stop.0.store(true, Ordering::Relaxed);
                }
            }
            worker.join()
        })
    });
    match (outcome, signal) {
        // the signal handler's exception (KeyboardInterrupt), whatever the work made of it
        (_, Some(e)) => Err(e),
        (Ok(r), None) => r.map_err(to_py),
        (Err(panic), None) => Err(bug(panic)),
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
