//! The `gwimpact` command line: parses flags, calls the library, writes files,
//! and maps errors to exit codes (0 success, 2 usage or input error, 1 failed computation,
//! 130 interrupted by Ctrl-C). A closed pipe on stdout (`gwimpact ... | head`) ends
//! it quietly with 0, as command-line tools do.

mod cmd;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cmd::Cli::parse();
    match cmd::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(gwimpact::error::Error::Interrupted) => {
            eprintln!("interrupted: no output written (earlier files are intact)");
            ExitCode::from(130)
        }
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.render(gwimpact::error::Naming::Flags));
            ExitCode::from(if e.is_input_error() { 2 } else { 1 })
        }
    }
}
