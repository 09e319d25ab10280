//! Progress bars (on a terminal, or as log lines when [`PROGRESS_VAR`] says
//! `always`) and the Ctrl-C flag, as a study `Monitor`.

use gwimpact::studies::Monitor;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle, TermLike};
use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set by Ctrl-C; long loops check it and stop.
static CANCEL: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C handler once (a second Ctrl-C still stops the process at once).
pub fn install_ctrlc() {
    let _ = ctrlc::set_handler(|| {
        if CANCEL.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
    });
}

/// The variable that decides when bars are drawn: `auto` (or unset: on a
/// terminal only), `always` (also when stderr is a file or a pipe, one line
/// per draw, twice a second: for logs and tests), `never`.
pub const PROGRESS_VAR: &str = "GWIMPACT_PROGRESS";

/// Where a bar is drawn, as [`PROGRESS_VAR`] says.
fn target() -> ProgressDrawTarget {
    match std::env::var(PROGRESS_VAR).as_deref() {
        Ok("always") => ProgressDrawTarget::term_like(Box::new(LogLines::default())),
        Ok("never") => ProgressDrawTarget::hidden(),
        _ if std::io::stderr().is_terminal() => ProgressDrawTarget::stderr(),
        _ => ProgressDrawTarget::hidden(),
    }
}

/// A draw target for a log: a draw of the bar is one line on stderr, the
/// first at once and then at most one every half second (cursor moves and
/// clears are dropped).
#[derive(Debug, Default)]
struct LogLines {
    last: Mutex<Option<std::time::Instant>>,
}

impl TermLike for LogLines {
    fn width(&self) -> u16 {
        100
    }
    fn move_cursor_up(&self, _: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_down(&self, _: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_right(&self, _: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn move_cursor_left(&self, _: usize) -> std::io::Result<()> {
        Ok(())
    }
    fn write_line(&self, s: &str) -> std::io::Result<()> {
        self.write_str(s)
    }
    fn write_str(&self, s: &str) -> std::io::Result<()> {
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        if s.trim().is_empty() || last.is_some_and(|t| t.elapsed().as_secs_f64() < 0.5) {
            return Ok(());
        }
        *last = Some(std::time::Instant::now());
        writeln!(std::io::stderr(), "{s}")
    }
    fn clear_line(&self) -> std::io::Result<()> {
        Ok(())
    }
    fn flush(&self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}

/// A bar of `len` steps on stderr ([`target`]).
fn bar(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(len), target());
    if let Ok(style) =
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

/// The command line's monitor: one bar per stage, stopped by Ctrl-C.
#[derive(Default)]
pub struct Progress {
    bar: Mutex<Option<ProgressBar>>,
}

impl Progress {
    /// A monitor with the Ctrl-C handler installed.
    pub fn new() -> Progress {
        install_ctrlc();
        Progress::default()
    }

    /// Prints `line` on stderr without tearing the bar.
    pub fn note(&self, line: &str) {
        match &*self.bar.lock().unwrap_or_else(|e| e.into_inner()) {
            Some(b) => b.suspend(|| eprintln!("{line}")),
            None => eprintln!("{line}"),
        }
    }
}

impl Monitor for Progress {
    fn begin(&self, what: &str, len: u64) {
        *self.bar.lock().unwrap_or_else(|e| e.into_inner()) = Some(bar(len, what));
    }

    fn end(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|e| e.into_inner()).take() {
            b.finish_and_clear();
        }
    }

    fn step(&self) {
        if let Some(b) = &*self.bar.lock().unwrap_or_else(|e| e.into_inner()) {
            b.inc(1);
        }
    }

    fn cancelled(&self) -> bool {
        CANCEL.load(Ordering::Relaxed)
    }
}
