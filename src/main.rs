//! `intact` command line: parse, run, map the outcome to an exit code
//! (0 success / all criteria pass, 1 a criterion fails, 2 bad input or error).
//!
//! A reader that stops reading (`intact … | head`) is not an error: the output ends quietly
//! and the exit code is the command's own (0 on success; a failed criterion keeps its 1).
//! `--quiet` leaves the warnings out of standard error (the JSON still carries them).

mod cli;

use clap::Parser;
use std::io::{ErrorKind, Write};
use std::process::ExitCode;

/// Writes to standard error; a closed or broken standard error loses the text, nothing more.
fn to_stderr(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    let quiet = cli.quiet;
    match cli::run(cli) {
        Ok(out) => {
            if !quiet {
                for w in &out.warnings {
                    to_stderr(&format!("warning: {w}\n"));
                }
            }
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(out.stdout.as_bytes())
                .and_then(|_| stdout.flush())
            {
                Ok(()) => {}
                Err(e) if e.kind() == ErrorKind::BrokenPipe => {}
                Err(e) => {
                    to_stderr(&format!("error: cannot write to standard output: {e}\n"));
                    return ExitCode::from(2);
                }
            }
            ExitCode::from(out.status.code())
        }
        Err(e) => {
            to_stderr(&format!("error: {}\n", cli::error_chain_text(&e)));
            ExitCode::from(2)
        }
    }
}
