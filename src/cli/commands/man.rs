//! `intact man [COMMAND…]`: the manual page (roff) of `intact` or of one of its commands,
//! generated from the argument types.

use crate::cli::{Cli, Outcome};
use clap::CommandFactory;

/// The command tree as the manual pages show it: built, so that each command is named
/// `intact-COMMAND` and its usage line `intact COMMAND …`.
pub fn command_tree() -> clap::Command {
    let mut cmd = Cli::command().disable_help_subcommand(true);
    cmd.build();
    cmd
}

pub fn run(path: &[String]) -> anyhow::Result<Outcome> {
    let mut cmd = command_tree();
    for (i, name) in path.iter().enumerate() {
        let Some(sub) = cmd.find_subcommand(name) else {
            let known: Vec<&str> = cmd.get_subcommands().map(|c| c.get_name()).collect();
            anyhow::bail!(
                "no command `intact {}`; commands{}: {}",
                path[..=i].join(" "),
                if i == 0 {
                    String::new()
                } else {
                    format!(" of `intact {}`", path[..i].join(" "))
                },
                known.join(", ")
            );
        };
        cmd = sub.clone();
    }
    let mut page = Vec::new();
    clap_mangen::Man::new(cmd)
        .source(format!("intact {}", env!("CARGO_PKG_VERSION")))
        .render(&mut page)?;
    Ok(Outcome::success(
        String::from_utf8_lossy(&page).into_owned(),
        vec![],
    ))
}
