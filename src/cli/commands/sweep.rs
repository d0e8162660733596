//! `intact sweep plan | run | merge | slurm`. A case runs in this process through the same
//! parsing and code as `intact <command> … --json` (its command line is in the plan).

use crate::cli::args::{Cli, SweepArgs};
use crate::cli::{Outcome, Status};
use anyhow::Context;
use clap::Parser;
use intact::sweep::case::Case;
use intact::sweep::file::{read_sweep, SweepFile};
use intact::sweep::merge::{merge_results, merged_csv};
use intact::sweep::plan::{plan_sweep, read_plan, Plan};
use intact::sweep::run::{run_cases, CaseOutput};
use intact::sweep::shard::{parse_shard, shard_from_env};
use intact::sweep::slurm::{self, check_partition, check_time, SlurmOptions};
use intact::sweep::store::write_atomic;
use std::fmt::Write;
use std::path::Path;

pub fn run(args: SweepArgs) -> anyhow::Result<Outcome> {
    match args {
        SweepArgs::Plan { sweep, out, shards } => plan(&sweep, &out, shards),
        SweepArgs::Run { plan, shard, out } => run_plan(&plan, shard.as_deref(), &out),
        SweepArgs::Merge { dir, out, csv } => merge(&dir, &out, csv.as_deref()),
        SweepArgs::Slurm {
            plan,
            out,
            partition,
            time,
            cpus_per_task,
            submit,
        } => slurm_cmd(
            &plan,
            &out,
            SlurmOptions {
                partition,
                time,
                cpus_per_task,
            },
            submit,
        ),
    }
}

/// The command line of a case (after `intact`), as a user would type it.
pub(crate) fn case_args(case: &Case) -> Vec<String> {
    let i = &case.inputs;
    let mut a = vec![
        "--quiet".to_string(),
        i.command.clone(),
        case.ship_file.display().to_string(),
        "--json".into(),
    ];
    let mut opt = |flag: &str, v: Option<String>| {
        if let Some(v) = v {
            a.push(format!("--{flag}={v}"));
        }
    };
    opt("condition", i.condition.clone());
    opt("rules", case.rules_arg.clone());
    opt("drafts", i.draft_m.map(|d| format!("{d}:{d}:1")));
    opt("trim", i.trim_m.map(|t| t.to_string()));
    opt("seed", i.seed.map(|s| s.to_string()));
    opt("heels", i.heels.clone());
    opt("realisations", i.realisations.map(|r| r.to_string()));
    opt("duration", i.duration_s.map(|d| d.to_string()));
    opt("outside-range", i.outside_range.clone());
    if i.fixed_trim {
        a.push("--fixed-trim".into());
    }
    a
}

/// The case's command line, parsed and checked as `intact` does.
fn case_command(case: &Case) -> anyhow::Result<Cli> {
    let argv = std::iter::once("intact".to_string()).chain(case_args(case));
    Cli::try_parse_from(argv).map_err(|e| anyhow::anyhow!("{}", e.to_string().trim()))
}

/// The sweep-file key of a command-line flag named in an error.
fn key_of_error(message: &str) -> &'static str {
    const FLAGS: [(&str, &str); 8] = [
        ("--heels", "heels"),
        ("--realisations", "realisations"),
        ("--duration", "duration_s"),
        ("--outside-range", "outside_range"),
        ("--seed", "seeds"),
        ("--trim", "trims_m"),
        ("--drafts", "drafts_m"),
        ("--rules", "rules"),
    ];
    FLAGS
        .iter()
        .find(|(f, _)| message.contains(f))
        .map_or("command", |(_, k)| k)
}

/// Checks every case's command line as `intact` would (without running it).
fn check_cases(sweep: &SweepFile, plan: &Plan) -> anyhow::Result<()> {
    for case in &plan.cases {
        let checked = case_command(case).and_then(|cli| {
            crate::cli::config::Command::from_args(cli.command).map_err(anyhow::Error::new)
        });
        if let Err(e) = checked {
            let message = crate::cli::error_chain_text(&e);
            return Err(sweep
                .error_at(
                    key_of_error(&message),
                    format!("case {}: {message}", case.index),
                )
                .into());
        }
    }
    Ok(())
}

fn plan(sweep_path: &Path, out: &Path, shards: usize) -> anyhow::Result<Outcome> {
    let sweep = read_sweep(sweep_path)?;
    let plan = plan_sweep(&sweep, shards)?;
    check_cases(&sweep, &plan)?;
    let text = serde_json::to_string_pretty(&plan)? + "\n";
    write_atomic(out, text.as_bytes())?;
    let mut s = format!(
        "{} cases of `{}` in {} shard(s) → {}\n",
        plan.cases.len(),
        sweep.command.name(),
        plan.shards.len(),
        out.display()
    );
    for sh in &plan.shards {
        let _ = writeln!(
            s,
            "  shard {}/{}: {} cases, estimated cost {:.1}",
            sh.index,
            plan.shards.len(),
            sh.cases.len(),
            sh.cost
        );
    }
    Ok(Outcome::success(s, vec![]))
}

fn run_plan(plan_path: &Path, shard: Option<&str>, out: &Path) -> anyhow::Result<Outcome> {
    let flag = shard.map(parse_shard).transpose()?;
    let plan = read_plan(plan_path)?;
    let choice = match flag {
        Some(c) => Some(c),
        None => shard_from_env(|k| std::env::var(k).ok(), plan.shards.len())?,
    };
    let (selected, label): (Vec<usize>, String) = match choice {
        Some(c) if c.count != plan.shards.len() => anyhow::bail!(
            "--shard {}/{}: the plan has {} shards (plan it again with --shards {})",
            c.index,
            c.count,
            plan.shards.len(),
            c.count
        ),
        Some(c) => (
            plan.shards[c.index].cases.clone(),
            format!("shard {}/{}", c.index, c.count),
        ),
        None => ((0..plan.cases.len()).collect(), "all shards".into()),
    };
    let summary = run_cases(&plan, &selected, out, |case| {
        let cli = case_command(case).map_err(|e| e.to_string())?;
        let o = crate::cli::run(cli).map_err(|e| crate::cli::error_chain_text(&e))?;
        let exit_status = match o.status {
            Status::Success => 0,
            Status::CriterionFailed => 1,
            Status::BadInput => return Err("the command found bad input".into()),
        };
        Ok(CaseOutput {
            exit_status,
            json: o.stdout,
        })
    })
    .with_context(|| format!("running {} into {}", plan_path.display(), out.display()))?;
    let mut s = format!(
        "{label}: {} cases, ran {}, skipped {} (result already there), failed {} → {}\n",
        selected.len(),
        summary.ran.len(),
        summary.skipped.len(),
        summary.failed.len(),
        out.display()
    );
    for (i, why) in &summary.failed {
        let _ = writeln!(s, "  case {i} ({}): {why}", plan.cases[*i].id);
    }
    let status = if summary.failed.is_empty() {
        Status::Success
    } else {
        Status::BadInput
    };
    Ok(Outcome {
        stdout: s,
        warnings: vec![],
        status,
    })
}

fn merge(dir: &Path, out: &Path, csv: Option<&Path>) -> anyhow::Result<Outcome> {
    let m = merge_results(dir)?;
    let text = serde_json::to_string_pretty(&m)? + "\n";
    write_atomic(out, text.as_bytes())?;
    if let Some(c) = csv {
        write_atomic(c, merged_csv(&m)?.as_bytes())?;
    }
    let s = format!(
        "{} cases merged: {} pass, {} with a failed criterion → {}\n",
        m.summary.cases,
        m.summary.passed,
        m.summary.criterion_failed,
        out.display()
    );
    let status = if m.summary.criterion_failed == 0 {
        Status::Success
    } else {
        Status::CriterionFailed
    };
    Ok(Outcome {
        stdout: s,
        warnings: vec![],
        status,
    })
}

fn slurm_cmd(
    plan_path: &Path,
    out: &Path,
    opts: SlurmOptions,
    submit: bool,
) -> anyhow::Result<Outcome> {
    if let Some(t) = &opts.time {
        check_time(t)?;
    }
    if let Some(p) = &opts.partition {
        check_partition(p)?;
    }
    if opts.cpus_per_task == Some(0) {
        anyhow::bail!("--cpus-per-task 0: at least 1");
    }
    let plan = read_plan(plan_path)?;
    std::fs::create_dir_all(out)
        .with_context(|| format!("cannot make the folder {}", out.display()))?;
    let abs = |p: &Path| {
        std::fs::canonicalize(p).with_context(|| format!("cannot resolve {}", p.display()))
    };
    let exe = std::env::current_exe().context("cannot find the intact program")?;
    let (plan_abs, dir_abs) = (abs(plan_path)?, abs(out)?);
    let scripts = slurm::slurm_scripts(&exe, &plan_abs, &dir_abs, plan.shards.len(), &opts);
    let (array, merge) = slurm::script_paths(&dir_abs);
    write_atomic(&array, scripts.array.as_bytes())?;
    write_atomic(&merge, scripts.merge.as_bytes())?;
    let mut s = format!(
        "{} shards → {}\nmerge → {}\n",
        plan.shards.len(),
        array.display(),
        merge.display()
    );
    if submit {
        let ids = slurm::submit(&array, &merge)?;
        let _ = writeln!(
            s,
            "array job {}\nmerge job {}",
            ids.array_job, ids.merge_job
        );
    } else {
        let _ = writeln!(
            s,
            "submit with:\n  id=$(sbatch --parsable {})\n  sbatch --dependency=afterok:$id {}",
            array.display(),
            merge.display()
        );
    }
    Ok(Outcome::success(s, vec![]))
}
