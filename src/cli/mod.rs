//! The command line: argument types (clap), their checked configuration, and one function
//! per command that returns the text to print and the exit status. `main.rs` only parses
//! and maps the outcome to an exit code.

pub mod args;
pub mod commands;
pub mod config;

pub use args::Cli;

/// Exit status of a command: 0 success / all criteria pass, 1 a criterion fails,
/// 2 bad input or error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Success,
    CriterionFailed,
    /// The command printed its findings, but the input is bad (e.g. a defective mesh).
    BadInput,
}

impl Status {
    pub fn code(self) -> u8 {
        match self {
            Status::Success => 0,
            Status::CriterionFailed => 1,
            Status::BadInput => 2,
        }
    }
}

/// What a command produced.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub stdout: String,
    /// Warnings for standard error.
    pub warnings: Vec<String>,
    pub status: Status,
}

impl Outcome {
    pub fn success(stdout: String, warnings: Vec<String>) -> Self {
        Self {
            stdout,
            warnings,
            status: Status::Success,
        }
    }
}

/// Runs a parsed command line. An `Err` is bad input or a failed calculation (exit code 2).
pub fn run(cli: Cli) -> anyhow::Result<Outcome> {
    let cmd = config::Command::from_args(cli.command)?;
    commands::run(cmd)
}
