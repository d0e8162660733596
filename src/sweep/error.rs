//! Errors of the sweep file, the plan, a run and a merge: each names the file, and in the
//! sweep file the line and the key.

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum SweepError {
    #[error("{path}: cannot read: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// A defect of the sweep file at a line (1-based) and key.
    #[error("{path}:{line}: {key}: {message}")]
    File {
        path: PathBuf,
        line: usize,
        key: String,
        message: String,
    },
    /// A TOML syntax or type error, with the parser's own message.
    #[error("{path}:{line}: {message}")]
    Toml {
        path: PathBuf,
        line: usize,
        message: String,
    },
    #[error("{path}: {message}")]
    Plan { path: PathBuf, message: String },
    /// A command-line option's value refused.
    #[error("--{flag} {value:?}: {message}")]
    Option {
        flag: &'static str,
        value: String,
        message: String,
    },
    #[error("--shard {value:?}: {message}")]
    Shard { value: String, message: String },
    #[error("{path}: {message}")]
    Results { path: PathBuf, message: String },
    #[error("cannot write {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}
