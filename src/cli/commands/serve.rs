//! `intact serve`: starts the service and prints the address it listens on; returns only
//! when it cannot start or stops.

use crate::cli::Outcome;
use intact::service::{serve, ServeConfig};
use std::io::Write;

pub fn run(config: &ServeConfig) -> anyhow::Result<Outcome> {
    serve(config, |addr| {
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "intact serve: listening on http://{addr}");
        let _ = out.flush();
    })?;
    Ok(Outcome::success(String::new(), vec![]))
}
