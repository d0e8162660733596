//! `intact completions SHELL`: the shell completion script, generated from the argument types.

use crate::cli::{Cli, Outcome};
use clap::CommandFactory;

pub fn run(shell: clap_complete::Shell) -> Outcome {
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "intact", &mut script);
    Outcome::success(String::from_utf8_lossy(&script).into_owned(), vec![])
}
