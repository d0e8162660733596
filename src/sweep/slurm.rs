//! The Slurm job scripts of a sweep: a job array of one task per shard (each task runs
//! `intact sweep run`, which takes its shard from `SLURM_ARRAY_TASK_ID`), and the merge as a
//! job that starts after every task succeeded (`--dependency=afterok`).

use super::error::SweepError;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The `sbatch` options given on the command line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlurmOptions {
    pub partition: Option<String>,
    /// `HH:MM:SS`, checked by [`check_time`].
    pub time: Option<String>,
    pub cpus_per_task: Option<u32>,
}

/// The two scripts' text.
#[derive(Debug, Clone, PartialEq)]
pub struct SlurmScripts {
    pub array: String,
    pub merge: String,
}

/// Checks a `--time` value: `HH:MM:SS`, minutes and seconds below 60.
pub fn check_time(value: &str) -> Result<(), SweepError> {
    let parts: Vec<&str> = value.split(':').collect();
    let ok = parts.len() == 3
        && parts
            .iter()
            .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
        && parts[1].len() == 2
        && parts[2].len() == 2
        && parts[1] < "60"
        && parts[2] < "60";
    if ok {
        Ok(())
    } else {
        Err(SweepError::Option {
            flag: "time",
            value: value.to_string(),
            message: "expected HH:MM:SS (minutes and seconds below 60)".into(),
        })
    }
}

/// Checks a `--partition` value: letters, digits, `-`, `_`, `.` and `,` only.
pub fn check_partition(value: &str) -> Result<(), SweepError> {
    let ok = !value.is_empty()
        && value
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_.,".contains(&b));
    if ok {
        Ok(())
    } else {
        Err(SweepError::Option {
            flag: "partition",
            value: value.to_string(),
            message: "a partition name is letters, digits, - _ . and ,".into(),
        })
    }
}

/// A word quoted for the shell (single quotes).
fn quoted(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', r"'\''"))
}

/// The scripts that run `shards` shards of the plan at `plan` into `dir` with the program
/// `exe` (all absolute paths), then merge into `dir/result.json` and `dir/result.csv`.
pub fn slurm_scripts(
    exe: &Path,
    plan: &Path,
    dir: &Path,
    shards: usize,
    opts: &SlurmOptions,
) -> SlurmScripts {
    let mut common = String::new();
    if let Some(p) = &opts.partition {
        common.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &opts.time {
        common.push_str(&format!("#SBATCH --time={t}\n"));
    }
    let cpus = opts.cpus_per_task.unwrap_or(1);
    let array = format!(
        "#!/bin/sh\n\
         #SBATCH --job-name=intact-sweep\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --cpus-per-task={cpus}\n\
         #SBATCH --output={out}\n\
         {common}\
         # One task per shard: `sweep run` takes its shard from SLURM_ARRAY_TASK_ID.\n\
         export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-{cpus}}}\"\n\
         exec {exe} --quiet sweep run {plan} --out {dir}\n",
        last = shards.max(1) - 1,
        out = dir.join("slurm-%A_%a.out").display(),
        exe = quoted(exe),
        plan = quoted(plan),
        dir = quoted(dir),
    );
    let merge = format!(
        "#!/bin/sh\n\
         #SBATCH --job-name=intact-sweep-merge\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={out}\n\
         {common}\
         # Submitted with --dependency=afterok:<array job>: runs once every shard succeeded.\n\
         {exe} --quiet sweep merge {dir} --out {json} --csv {csv}\n\
         status=$?\n\
         # 1: a criterion fails in some case (the merge itself is done)\n\
         [ \"$status\" -le 1 ] && exit 0\n\
         exit \"$status\"\n",
        out = dir.join("slurm-merge-%j.out").display(),
        exe = quoted(exe),
        dir = quoted(dir),
        json = quoted(&dir.join("result.json")),
        csv = quoted(&dir.join("result.csv")),
    );
    SlurmScripts { array, merge }
}

/// Paths of the two scripts in `dir`.
pub fn script_paths(dir: &Path) -> (PathBuf, PathBuf) {
    (dir.join("sweep-array.sh"), dir.join("sweep-merge.sh"))
}

/// The ids of the submitted jobs.
#[derive(Debug, Clone, PartialEq)]
pub struct Submitted {
    pub array_job: String,
    pub merge_job: String,
}

/// Submits the array script, then the merge script dependent on it (`sbatch --parsable`).
pub fn submit(array_script: &Path, merge_script: &Path) -> Result<Submitted, SweepError> {
    let array_job = sbatch(&[], array_script)?;
    let merge_job = sbatch(&[format!("--dependency=afterok:{array_job}")], merge_script)?;
    Ok(Submitted {
        array_job,
        merge_job,
    })
}

fn sbatch(extra: &[String], script: &Path) -> Result<String, SweepError> {
    let err = |message: String| SweepError::Plan {
        path: script.to_path_buf(),
        message,
    };
    let out = Command::new("sbatch")
        .arg("--parsable")
        .args(extra)
        .arg(script)
        .output()
        .map_err(|e| err(format!("cannot run sbatch: {e}")))?;
    if !out.status.success() {
        return Err(err(format!(
            "sbatch failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    // `--parsable` prints `jobid` or `jobid;cluster`
    let text = String::from_utf8_lossy(&out.stdout);
    let id = text.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.bytes().all(|b| b.is_ascii_digit()) {
        return Err(err(format!("sbatch printed no job id: {:?}", text.trim())));
    }
    Ok(id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_array_has_a_task_per_shard_and_options_pass_through() {
        let opts = SlurmOptions {
            partition: Some("short".into()),
            time: Some("01:30:00".into()),
            cpus_per_task: Some(4),
        };
        let s = slurm_scripts(
            Path::new("/b/intact"),
            Path::new("/p/plan.json"),
            Path::new("/o it's"),
            7,
            &opts,
        );
        assert!(s.array.contains("#SBATCH --array=0-6\n"));
        assert!(s
            .array
            .contains("#SBATCH --partition=short\n#SBATCH --time=01:30:00\n"));
        assert!(s.array.contains("#SBATCH --cpus-per-task=4\n"));
        assert!(s
            .array
            .contains("exec '/b/intact' --quiet sweep run '/p/plan.json' --out '/o it'\\''s'\n"));
        assert!(s
            .merge
            .contains("sweep merge '/o it'\\''s' --out '/o it'\\''s/result.json'"));
    }

    #[test]
    fn time_and_partition_are_checked() {
        for ok in ["00:10:00", "100:00:59"] {
            assert!(check_time(ok).is_ok(), "{ok}");
        }
        for bad in ["10:00", "1:60:00", "a:00:00", "00:00:5", ""] {
            assert!(check_time(bad).is_err(), "{bad}");
        }
        assert!(check_partition("debug,long").is_ok());
        assert!(check_partition("x\n#SBATCH --mem=1").is_err());
    }
}
