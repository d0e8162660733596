//! `intact` command line: parse, run, map the outcome to an exit code
//! (0 success / all criteria pass, 1 a criterion fails, 2 bad input or error).

use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = intact::cli::Cli::parse();
    match intact::cli::run(cli) {
        Ok(out) => {
            for w in &out.warnings {
                eprintln!("warning: {w}");
            }
            let mut stdout = std::io::stdout().lock();
            if stdout
                .write_all(out.stdout.as_bytes())
                .and_then(|_| stdout.flush())
                .is_err()
            {
                return ExitCode::from(2);
            }
            ExitCode::from(out.status.code())
        }
        Err(e) => {
            eprintln!("error: {}", intact::cli::error_chain_text(&e));
            ExitCode::from(2)
        }
    }
}
