//! The jobs: the long computations, queued (a bounded queue), run on the worker pool (never
//! on the async runtime), stored with their results. A job of the same ship, kind, options
//! and tool version as a finished one is that one. A job past its time limit is marked
//! failed and a cancelled one cancelled at once; the computation itself is not interrupted
//! (the library's stages cannot stop part-way), its late result is dropped.

use super::error::{chain_text, ApiError};
use super::quick::rule_set;
use super::store::{status, JobRow, Store};
use crate::progress::Progress;
use crate::report::booklet::{booklet, KgDrafts};
use crate::report::json::assess_json_text;
use crate::report::{date::report_date, render_booklet, Extras};
use axum::http::StatusCode;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// What a job computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum JobKind {
    /// The booklet (`intact report`): HTML at `/api/v1/jobs/{id}/report.html`; the result is
    /// the assessment's JSON with the dynamics and the limiting-KG curve.
    Report,
    /// The assessment with the limiting-KG curve (`kg_drafts_m`, default as the report's).
    KgLimit,
}

/// A job's options (every one optional).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JobOptions {
    /// A built-in criteria rule set; none: the default.
    pub rules: Option<String>,
    /// The conditions; none: every condition.
    #[serde(default)]
    pub conditions: Vec<String>,
    /// Drafts of the limiting-KG curve, m; none: 0.6·d to min(1.1·d, D − 0.5).
    pub kg_drafts_m: Option<Vec<f64>>,
}

/// The body of `POST /api/v1/ships/{id}/jobs`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JobRequest {
    pub kind: JobKind,
    #[serde(default)]
    pub options: JobOptions,
}

/// The answer to a job's submission.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct Submitted {
    pub job_id: String,
    pub status: String,
}

/// A job as `GET /api/v1/jobs/{id}` shows it.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct JobView {
    pub job_id: String,
    pub ship_id: String,
    pub kind: String,
    pub status: String,
    /// 0 to 1: the share of the current stage's steps done.
    pub progress: f64,
    pub result: Option<serde_json::Value>,
    pub error: Option<String>,
}

impl JobView {
    pub fn of(row: JobRow, live: Option<f64>) -> Result<Self, ApiError> {
        let result = match &row.result {
            Some(t) => Some(serde_json::from_str(t).map_err(ApiError::internal)?),
            None => None,
        };
        Ok(Self {
            progress: if row.status == status::RUNNING {
                live.unwrap_or(row.progress)
            } else {
                row.progress
            },
            job_id: row.job_id,
            ship_id: row.ship_id,
            kind: row.kind,
            status: row.status,
            result,
            error: row.error,
        })
    }
}

/// The queue and the workers.
pub struct Jobs {
    store: Arc<Store>,
    pool: rayon::ThreadPool,
    /// Jobs queued or running.
    in_flight: Arc<AtomicUsize>,
    capacity: usize,
    time_limit: Duration,
    live: Arc<Mutex<HashMap<String, Arc<Steps>>>>,
}

/// Cache key: the ship, the kind, the options and the tool's version.
fn cache_key(ship_id: &str, kind: JobKind, options: &JobOptions) -> String {
    let text = serde_json::json!({
        "ship": ship_id, "kind": kind, "options": options, "version": env!("CARGO_PKG_VERSION"),
    })
    .to_string();
    format!("{:x}", Sha256::digest(text.as_bytes()))
}

impl Jobs {
    pub fn new(
        store: Arc<Store>,
        workers: usize,
        capacity: usize,
        time_limit: Duration,
    ) -> Result<Self, rayon::ThreadPoolBuildError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(workers)
            .thread_name(|i| format!("intact-job-{i}"))
            .build()?;
        Ok(Self {
            store,
            pool,
            in_flight: Arc::new(AtomicUsize::new(0)),
            capacity,
            time_limit,
            live: Default::default(),
        })
    }

    /// Queues `req` on the ship `ship_id` (a blocking call: the store); a finished job of the
    /// same key is returned instead. `runtime` runs the time-limit watch.
    pub fn submit(
        &self,
        ship_id: &str,
        req: &JobRequest,
        runtime: &tokio::runtime::Handle,
    ) -> Result<(StatusCode, Submitted), ApiError> {
        if self.store.ship(ship_id)?.is_none() {
            return Err(ApiError::not_found("ship", ship_id));
        }
        check_options(&req.options)?;
        let key = cache_key(ship_id, req.kind, &req.options);
        if let Some(done) = self.store.done_job(&key)? {
            return Ok((
                StatusCode::OK,
                Submitted {
                    job_id: done.job_id,
                    status: done.status,
                },
            ));
        }
        if self
            .in_flight
            .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| {
                (n < self.capacity).then_some(n + 1)
            })
            .is_err()
        {
            return Err(ApiError::new(
                StatusCode::TOO_MANY_REQUESTS,
                format!(
                    "the job queue is full ({} jobs); try again later",
                    self.capacity
                ),
            ));
        }
        let job_id = new_job_id(&key);
        let row = JobRow {
            job_id: job_id.clone(),
            ship_id: ship_id.to_string(),
            kind: serde_json::to_value(req.kind)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default(),
            options: serde_json::to_string(&req.options).map_err(ApiError::internal)?,
            status: status::QUEUED.into(),
            progress: 0.0,
            result: None,
            error: None,
        };
        if let Err(e) = self.store.add_job(&row, &key) {
            self.in_flight.fetch_sub(1, Ordering::SeqCst);
            return Err(e.into());
        }
        let steps = Arc::new(Steps::default());
        self.live
            .lock()
            .unwrap()
            .insert(job_id.clone(), steps.clone());
        let run = Run {
            store: self.store.clone(),
            in_flight: self.in_flight.clone(),
            live: self.live.clone(),
            job_id: job_id.clone(),
            ship_id: ship_id.to_string(),
            kind: req.kind,
            options: req.options.clone(),
            steps,
            time_limit: self.time_limit,
            runtime: runtime.clone(),
        };
        self.pool.spawn(move || run.run());
        Ok((
            StatusCode::ACCEPTED,
            Submitted {
                job_id,
                status: status::QUEUED.into(),
            },
        ))
    }

    /// The live progress of a running job.
    pub fn progress(&self, job_id: &str) -> Option<f64> {
        self.live.lock().unwrap().get(job_id).map(|s| s.fraction())
    }
}

/// Options that cannot run: refused before queueing.
fn check_options(o: &JobOptions) -> Result<(), ApiError> {
    rule_set(o.rules.as_deref())?;
    if let Some(d) = &o.kg_drafts_m {
        if d.is_empty() || d.len() > 200 || d.iter().any(|x| !x.is_finite() || *x <= 0.0) {
            return Err(ApiError::bad(
                "options.kg_drafts_m: 1 to 200 drafts, each a finite number above zero (m)",
            ));
        }
    }
    Ok(())
}

fn new_job_id(key: &str) -> String {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let h = Sha256::digest(format!("{key}/{now}/{}/{n}", std::process::id()).as_bytes());
    format!("{:x}", h)[..32].to_string()
}

/// The steps of the current stage: a [`Progress`] observer.
#[derive(Debug, Default)]
struct Steps {
    total: AtomicU64,
    done: AtomicU64,
}

impl Steps {
    fn fraction(&self) -> f64 {
        let t = self.total.load(Ordering::Relaxed);
        if t == 0 {
            0.0
        } else {
            (self.done.load(Ordering::Relaxed) as f64 / t as f64).min(1.0)
        }
    }
}

impl Progress for Steps {
    fn begin(&self, _stage: &str, steps: u64) {
        self.done.store(0, Ordering::Relaxed);
        self.total.store(steps, Ordering::Relaxed);
    }
    fn step(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }
}

/// One job on a worker.
struct Run {
    store: Arc<Store>,
    in_flight: Arc<AtomicUsize>,
    live: Arc<Mutex<HashMap<String, Arc<Steps>>>>,
    job_id: String,
    ship_id: String,
    kind: JobKind,
    options: JobOptions,
    steps: Arc<Steps>,
    time_limit: Duration,
    runtime: tokio::runtime::Handle,
}

impl Run {
    fn run(self) {
        let started = self
            .store
            .transition(&self.job_id, &[status::QUEUED], status::RUNNING, None)
            .unwrap_or(false);
        if started {
            self.watch_time_limit();
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                compute(
                    &self.store,
                    &self.job_id,
                    &self.ship_id,
                    self.kind,
                    &self.options,
                    self.steps.as_ref(),
                )
            }))
            .unwrap_or_else(|_| Err("the computation panicked".to_string()));
            let _ = match outcome {
                Ok(result) => self.store.finish(&self.job_id, &result).map(|_| ()),
                Err(e) => self
                    .store
                    .transition(&self.job_id, &[status::RUNNING], status::FAILED, Some(&e))
                    .map(|_| ()),
            };
        }
        self.live.lock().unwrap().remove(&self.job_id);
        self.in_flight.fetch_sub(1, Ordering::SeqCst);
    }

    /// Marks the job failed when it still runs after the time limit.
    fn watch_time_limit(&self) {
        let (store, id, limit) = (self.store.clone(), self.job_id.clone(), self.time_limit);
        self.runtime.spawn(async move {
            tokio::time::sleep(limit).await;
            let msg = format!("the job ran past its time limit of {} s", limit.as_secs());
            let _ = tokio::task::spawn_blocking(move || {
                store.transition(&id, &[status::RUNNING], status::FAILED, Some(&msg))
            })
            .await;
        });
    }
}

/// The job's result as JSON text, or why it failed.
fn compute(
    store: &Store,
    job_id: &str,
    ship_id: &str,
    kind: JobKind,
    o: &JobOptions,
    progress: &dyn Progress,
) -> Result<String, String> {
    let ship_dir = store.ship_dir(ship_id);
    let ship_path = ship_dir.join(super::bundle::SHIP_FILE);
    let rules = rule_set(o.rules.as_deref()).map_err(|e| e.message)?;
    let kg = match &o.kg_drafts_m {
        Some(d) => KgDrafts::Given(d.clone()),
        None => KgDrafts::Auto,
    };
    let relative = |t: String| t.replace(&format!("{}/", ship_dir.display()), "");
    let b = booklet(&ship_path, &rules, vec![], &o.conditions, &kg, progress)
        .map_err(|e| relative(chain_text(&e)))?;
    let json = assess_json_text(&b.assessed.warnings, &b.assessed.assessment)
        .map_err(|e| e.to_string())?;
    if kind == JobKind::Report {
        let x = Extras {
            date: report_date()?,
        };
        let html = render_booklet(&b.assessed.assessment, &x, Some(&b.tables))
            .map_err(|e| chain_text(&e))?;
        write_report(&store.job_dir(job_id), &html)
            .map_err(|e| format!("writing the report: {e}"))?;
    }
    Ok(json)
}

/// Writes `report.html` into `dir` through a temporary file, so no half-written report is
/// ever served.
fn write_report(dir: &Path, html: &str) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let tmp = dir.join("report.html.part");
    std::fs::write(&tmp, html)?;
    std::fs::rename(tmp, dir.join("report.html"))
}
