//! What a long study reports its progress to, and asks whether to stop
//! (the command line's progress bar and Ctrl-C; Python's interrupt check).

/// What a long study reports to, and asks whether to stop.
pub trait Monitor: Sync {
    /// A named stage of `len` units of work begins.
    fn begin(&self, _what: &str, _len: u64) {}
    /// The stage begun last is over.
    fn end(&self) {}
    /// One unit of work (an impact) finished.
    fn step(&self) {}
    /// True when the user asked to stop; the study then returns `Error::Interrupted`.
    fn cancelled(&self) -> bool {
        false
    }
}

/// A monitor that shows nothing and never stops.
pub struct Quiet;

impl Monitor for Quiet {}
