//! A sweep on a real Slurm: a single-node cluster on 127.0.0.1 (Debian's slurmctld, slurmd
//! and munge; `proctrack/linuxproc`, no cgroups, no accounting, state under a temporary
//! folder) started here, a small sweep submitted with `intact sweep slurm --submit`, waited
//! for, and its merged result compared byte for byte with the same plan run on this machine.
//!
//! Skipped with a message when Slurm is not installed (or not run as root, which slurmd
//! needs); under `CI=true` that is a failure (`.ci/run` installs the packages).

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn found(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Why the test cannot run here, if it cannot.
fn missing() -> Option<String> {
    for p in [
        "sbatch",
        "squeue",
        "scontrol",
        "sinfo",
        "slurmctld",
        "slurmd",
        "munged",
        "munge",
    ] {
        if !found(p) {
            return Some(format!("`{p}` is not installed (apt-get install --no-install-recommends slurmctld slurmd slurm-client munge)"));
        }
    }
    let uid = Command::new("id").arg("-u").output().ok()?;
    if String::from_utf8_lossy(&uid.stdout).trim() != "0" {
        return Some("slurmd must run as root".into());
    }
    None
}

fn sh(cmd: &mut Command) -> Output {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}: {:?}\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// The daemons started for the test, stopped (by their PID files) when dropped.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
    pid_files: Vec<PathBuf>,
}

impl Drop for Cluster {
    fn drop(&mut self) {
        for f in &self.pid_files {
            if let Ok(pid) = std::fs::read_to_string(f) {
                let _ = Command::new("kill").arg(pid.trim()).status();
            }
        }
    }
}

fn munge_works() -> bool {
    Command::new("sh")
        .args(["-c", "munge -n 2>/dev/null | unmunge >/dev/null 2>&1"])
        .status()
        .is_ok_and(|s| s.success())
}

impl Cluster {
    fn start(dir: &Path) -> Cluster {
        let mut pid_files = Vec::new();
        if !munge_works() {
            // no systemd: munged runs as the munge user, its socket folder made first
            sh(Command::new("sh").args([
                "-c",
                "mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge",
            ]));
            sh(Command::new("runuser").args(["-u", "munge", "--", "munged"]));
            pid_files.push(PathBuf::from("/run/munge/munged.pid"));
            assert!(munge_works(), "munged started but does not answer");
        }
        let state = dir.join("state");
        let spool = dir.join("spool");
        std::fs::create_dir_all(&state).unwrap();
        std::fs::create_dir_all(&spool).unwrap();
        // the node as slurmd sees it (else it has 1 MB of memory), named localhost
        let probe = sh(Command::new("slurmd").arg("-C"));
        let node_line = String::from_utf8_lossy(&probe.stdout)
            .lines()
            .next()
            .unwrap()
            .to_string();
        let rest = node_line.split_once(' ').map_or("", |(_, r)| r);
        let d = dir.display();
        let conf_text = format!(
            "ClusterName=intacttest\n\
             SlurmctldHost=localhost(127.0.0.1)\n\
             SlurmctldPort={ctld}\n\
             SlurmdPort={slurmd}\n\
             AuthType=auth/munge\n\
             SlurmUser=root\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             SlurmctldLogFile={d}/slurmctld.log\n\
             SlurmdLogFile={d}/slurmd.log\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             SchedulerParameters=batch_sched_delay=0\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             MailProg=/bin/true\n\
             ReturnToService=2\n\
             NodeName=localhost NodeAddr=127.0.0.1 {rest}\n\
             PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n",
            ctld = free_port(),
            slurmd = free_port(),
        );
        let conf = dir.join("slurm.conf");
        std::fs::write(&conf, conf_text).unwrap();
        let cluster = Cluster {
            dir: dir.to_path_buf(),
            conf: conf.clone(),
            pid_files: {
                pid_files.push(dir.join("slurmd.pid"));
                pid_files.push(dir.join("slurmctld.pid"));
                pid_files
            },
        };
        sh(Command::new("slurmctld").env("SLURM_CONF", &conf));
        sh(Command::new("slurmd")
            .args(["-N", "localhost"])
            .env("SLURM_CONF", &conf));
        let t0 = Instant::now();
        loop {
            let out = cluster
                .client("sinfo")
                .args(["-h", "-o", "%T"])
                .output()
                .unwrap();
            if String::from_utf8_lossy(&out.stdout).trim() == "idle" {
                break;
            }
            assert!(
                t0.elapsed() < Duration::from_secs(60),
                "the node never became idle:\n{}",
                cluster.logs()
            );
            std::thread::sleep(Duration::from_millis(300));
        }
        cluster
    }

    fn client(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    fn logs(&self) -> String {
        ["slurmctld.log", "slurmd.log"]
            .iter()
            .map(|f| {
                format!(
                    "== {f}\n{}",
                    std::fs::read_to_string(self.dir.join(f)).unwrap_or_default()
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// The `JobState` of every job of `id` (the tasks of an array), as `scontrol` shows them.
    fn states(&self, id: &str) -> Vec<String> {
        let out = self
            .client("scontrol")
            .args(["show", "job", id])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout)
            .split_whitespace()
            .filter_map(|w| w.strip_prefix("JobState=").map(str::to_string))
            .collect()
    }
}

fn intact(args: &[&str], cwd: &Path, conf: Option<&Path>) -> String {
    let mut c = Command::new(env!("CARGO_BIN_EXE_intact"));
    c.args(args).current_dir(cwd);
    if let Some(conf) = conf {
        c.env("SLURM_CONF", conf);
    }
    let out = c.output().unwrap();
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{args:?}: {:?}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn a_sweep_on_slurm_merges_to_the_local_run() {
    if let Some(why) = missing() {
        if std::env::var("CI").as_deref() == Ok("true") {
            panic!("CI=true and the Slurm test cannot run: {why}");
        }
        eprintln!("skipped: {why}");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let cluster = Cluster::start(&dir.join("cluster"));
    let ship = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/ship.toml");
    std::fs::write(
        dir.join("SWEEP.toml"),
        format!(
            "command = \"assess\"\nships = [{:?}]\nconditions = [\"design\", \"light\"]\nrules = [\"builtin:default\", \"builtin:is2008-general\"]\n",
            ship.display().to_string()
        ),
    )
    .unwrap();
    intact(
        &[
            "sweep",
            "plan",
            "SWEEP.toml",
            "--out",
            "plan.json",
            "--shards",
            "3",
        ],
        dir,
        None,
    );
    let submitted = intact(
        &[
            "sweep",
            "slurm",
            "plan.json",
            "--out",
            "cluster-results",
            "--time",
            "00:10:00",
            "--submit",
        ],
        dir,
        Some(&cluster.conf),
    );
    let id_after = |label: &str| {
        submitted
            .lines()
            .find_map(|l| l.strip_prefix(label))
            .unwrap_or_else(|| panic!("no {label:?} in {submitted}"))
            .trim()
            .to_string()
    };
    let (array, merge) = (id_after("array job "), id_after("merge job "));
    let t0 = Instant::now();
    loop {
        let a = cluster.states(&array);
        let m = cluster.states(&merge);
        let bad = |s: &String| {
            !matches!(
                s.as_str(),
                "PENDING" | "RUNNING" | "COMPLETING" | "COMPLETED" | "CONFIGURING"
            )
        };
        assert!(
            !a.iter().chain(&m).any(bad),
            "array {a:?}, merge {m:?}\n{}\n{}",
            std::fs::read_dir(dir.join("cluster-results"))
                .unwrap()
                .filter_map(|e| e.ok())
                .filter(|e| e.file_name().to_string_lossy().starts_with("slurm-"))
                .map(|e| std::fs::read_to_string(e.path()).unwrap_or_default())
                .collect::<String>(),
            cluster.logs()
        );
        if m == ["COMPLETED"] {
            assert_eq!(a.len(), 3, "{a:?}");
            assert!(a.iter().all(|s| s == "COMPLETED"), "{a:?}");
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(300),
            "the jobs did not finish: {a:?} {m:?}\n{}",
            cluster.logs()
        );
        std::thread::sleep(Duration::from_millis(500));
    }
    intact(&["sweep", "run", "plan.json", "--out", "local"], dir, None);
    intact(
        &[
            "sweep",
            "merge",
            "local",
            "--out",
            "local.json",
            "--csv",
            "local.csv",
        ],
        dir,
        None,
    );
    let read = |p: &str| std::fs::read(dir.join(p)).unwrap();
    assert_eq!(read("cluster-results/result.json"), read("local.json"));
    assert_eq!(read("cluster-results/result.csv"), read("local.csv"));
    drop(cluster);
}
