//! The command line, a module of the binary (not of the library): argument types (clap),
//! their checked configuration, and one function per command that returns the text to print
//! and the exit status. `main.rs` only parses and maps the outcome to an exit code.

pub mod args;
pub mod commands;
pub mod config;
pub mod pdf;
pub mod progress;
pub mod write;

pub use args::Cli;
/// The JSON envelope and the negative-zero cleaning are the library's, shared with the service.
pub use intact::report::json;
pub use intact::report::negative_zero as text;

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

    /// The same outcome with no number printed as a negative zero ([`text`]).
    fn without_negative_zeros(&self) -> Self {
        Self {
            stdout: text::without_negative_zeros(&self.stdout),
            warnings: self
                .warnings
                .iter()
                .map(|w| text::without_negative_zeros(w))
                .collect(),
            status: self.status,
        }
    }
}

/// The message of an error and of every cause below it, joined by ": ". A cause whose text
/// the message above it already contains (a `thiserror` message that writes its source) is
/// not repeated.
pub fn error_chain_text(e: &anyhow::Error) -> String {
    let mut text = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !c.is_empty() && !text.contains(&c) {
            text.push_str(": ");
            text.push_str(&c);
        }
    }
    text
}

/// Runs a parsed command line. An `Err` is bad input or a failed calculation (exit code 2).
pub fn run(cli: Cli) -> anyhow::Result<Outcome> {
    let cmd = config::Command::from_args(cli.command)?;
    let prints_file = cmd.prints_file();
    let observer = progress::observer(cli.quiet);
    let outcome = commands::run(cmd, observer.as_ref());
    drop(observer); // the last bar is cleared before anything is printed
    outcome.map(|o| {
        if prints_file {
            // a file's bytes, exactly as they would be written to disk
            let clean = o.without_negative_zeros();
            Outcome {
                stdout: o.stdout,
                ..clean
            }
        } else {
            o.without_negative_zeros()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::error_chain_text;
    use std::io::{Error, ErrorKind};

    #[test]
    fn the_chain_names_every_cause_once() {
        let e = anyhow::Error::new(Error::new(ErrorKind::NotFound, "no such file"))
            .context("writing the report to r.html");
        assert_eq!(
            error_chain_text(&e),
            "writing the report to r.html: no such file"
        );
        // a library error whose message already writes its source: not repeated
        let r = intact::rules::RuleError::Io {
            path: "x.toml".into(),
            source: Error::new(ErrorKind::NotFound, "no such file"),
        };
        let text = error_chain_text(&anyhow::Error::new(r).context("loading the rules"));
        assert_eq!(
            text,
            "loading the rules: x.toml: cannot read rule file: no such file"
        );
        // a library error that leaves its source out of its message: appended
        let w = crate::cli::write::WriteError {
            what: "the report",
            path: "d/r.html".into(),
            cause: Error::new(ErrorKind::NotFound, "the folder d does not exist"),
        };
        assert_eq!(
            error_chain_text(&anyhow::Error::new(w)),
            "cannot write the report to d/r.html: the folder d does not exist"
        );
    }
}
