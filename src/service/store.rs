//! The store: one SQLite database (WAL mode) under the data folder, holding the ships, the
//! jobs and their results; the bundles' files lie beside it (`ships/<ship_id>/`) and the
//! reports under `jobs/<job_id>/`. One connection behind a mutex: every statement runs
//! whole, so concurrent requests never interleave inside one.

use super::error::ServiceError;
use rusqlite::{params, Connection, OptionalExtension};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What a job is doing.
pub mod status {
    pub const QUEUED: &str = "queued";
    pub const RUNNING: &str = "running";
    pub const DONE: &str = "done";
    pub const FAILED: &str = "failed";
    pub const CANCELLED: &str = "cancelled";
}

/// The error a job left running when the service stopped is given on the next start.
pub const STOPPED_WHILE_RUNNING: &str = "the service stopped before the job finished";

/// A stored ship.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ShipRow {
    pub ship_id: String,
    pub name: String,
    /// `[identity] revision` of the ship file, when given.
    pub revision: Option<String>,
    /// `YYYY-MM-DD HH:MM UTC`.
    pub uploaded_at: String,
}

/// A stored job.
#[derive(Debug, Clone, PartialEq)]
pub struct JobRow {
    pub job_id: String,
    pub ship_id: String,
    pub kind: String,
    /// The options as JSON.
    pub options: String,
    pub status: String,
    pub progress: f64,
    /// The result as JSON text, once done.
    pub result: Option<String>,
    pub error: Option<String>,
}

pub struct Store {
    conn: Mutex<Connection>,
    pub data_dir: PathBuf,
}

const SCHEMA: &str = "
CREATE TABLE IF NOT EXISTS ships (
    ship_id TEXT PRIMARY KEY, name TEXT NOT NULL, revision TEXT, uploaded_at TEXT NOT NULL,
    seq INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS jobs (
    job_id TEXT PRIMARY KEY, ship_id TEXT NOT NULL REFERENCES ships(ship_id),
    kind TEXT NOT NULL, options TEXT NOT NULL, cache_key TEXT NOT NULL,
    status TEXT NOT NULL, progress REAL NOT NULL, result TEXT, error TEXT,
    seq INTEGER NOT NULL);
CREATE INDEX IF NOT EXISTS jobs_by_key ON jobs(cache_key, status);
";

impl Store {
    /// Opens (or creates) the store under `data_dir`; a job left queued or running by the
    /// last process is marked failed.
    pub fn open(data_dir: &Path) -> Result<Store, ServiceError> {
        for sub in ["", "ships", "jobs", "staging"] {
            let d = data_dir.join(sub);
            std::fs::create_dir_all(&d)
                .map_err(|source| ServiceError::DataDir { path: d, source })?;
        }
        let path = data_dir.join("intact.sqlite");
        let err = |source| ServiceError::Store {
            path: path.clone(),
            source,
        };
        let conn = Connection::open(&path).map_err(err)?;
        let mode: String = conn
            .pragma_update_and_check(None, "journal_mode", "WAL", |r| r.get(0))
            .map_err(err)?;
        if !mode.eq_ignore_ascii_case("wal") {
            return Err(ServiceError::NoWal {
                path: path.clone(),
                mode,
            });
        }
        conn.pragma_update(None, "foreign_keys", "ON")
            .map_err(err)?;
        conn.execute_batch(SCHEMA).map_err(err)?;
        conn.execute(
            "UPDATE jobs SET status = ?1, error = ?2 WHERE status IN (?3, ?4)",
            params![
                status::FAILED,
                STOPPED_WHILE_RUNNING,
                status::QUEUED,
                status::RUNNING
            ],
        )
        .map_err(err)?;
        Ok(Store {
            conn: Mutex::new(conn),
            data_dir: data_dir.to_path_buf(),
        })
    }

    fn conn(&self) -> std::sync::MutexGuard<'_, Connection> {
        // a panic while holding the lock leaves SQLite consistent (each statement is atomic)
        self.conn.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The folder of a ship's files.
    pub fn ship_dir(&self, ship_id: &str) -> PathBuf {
        self.data_dir.join("ships").join(ship_id)
    }

    /// The folder of a job's files.
    pub fn job_dir(&self, job_id: &str) -> PathBuf {
        self.data_dir.join("jobs").join(job_id)
    }

    pub fn ship(&self, ship_id: &str) -> rusqlite::Result<Option<ShipRow>> {
        self.conn()
            .query_row(
                "SELECT ship_id, name, revision, uploaded_at FROM ships WHERE ship_id = ?1",
                [ship_id],
                ship_row,
            )
            .optional()
    }

    /// Adds a ship; false when one of that id is stored already (nothing changes).
    pub fn add_ship(&self, row: &ShipRow) -> rusqlite::Result<bool> {
        let n = self.conn().execute(
            "INSERT OR IGNORE INTO ships (ship_id, name, revision, uploaded_at, seq)
             VALUES (?1, ?2, ?3, ?4, (SELECT COALESCE(MAX(seq), 0) + 1 FROM ships))",
            params![row.ship_id, row.name, row.revision, row.uploaded_at],
        )?;
        Ok(n == 1)
    }

    /// Every ship, in upload order.
    pub fn ships(&self) -> rusqlite::Result<Vec<ShipRow>> {
        let conn = self.conn();
        let mut st =
            conn.prepare("SELECT ship_id, name, revision, uploaded_at FROM ships ORDER BY seq")?;
        let rows = st.query_map([], ship_row)?;
        rows.collect()
    }

    /// Adds a queued job.
    pub fn add_job(&self, row: &JobRow, cache_key: &str) -> rusqlite::Result<()> {
        self.conn().execute(
            "INSERT INTO jobs (job_id, ship_id, kind, options, cache_key, status, progress, seq)
             VALUES (?1, ?2, ?3, ?4, ?5, ?6, 0, (SELECT COALESCE(MAX(seq), 0) + 1 FROM jobs))",
            params![
                row.job_id,
                row.ship_id,
                row.kind,
                row.options,
                cache_key,
                status::QUEUED
            ],
        )?;
        Ok(())
    }

    /// The first finished job of `cache_key`.
    pub fn done_job(&self, cache_key: &str) -> rusqlite::Result<Option<JobRow>> {
        self.conn()
            .query_row(
                &format!("{JOB_COLUMNS} WHERE cache_key = ?1 AND status = ?2 ORDER BY seq LIMIT 1"),
                params![cache_key, status::DONE],
                job_row,
            )
            .optional()
    }

    pub fn job(&self, job_id: &str) -> rusqlite::Result<Option<JobRow>> {
        self.conn()
            .query_row(
                &format!("{JOB_COLUMNS} WHERE job_id = ?1"),
                [job_id],
                job_row,
            )
            .optional()
    }

    /// Moves a job from status `from` to `to` (with `error`); false when it was not in `from`.
    pub fn transition(
        &self,
        job_id: &str,
        from: &[&str],
        to: &str,
        error: Option<&str>,
    ) -> rusqlite::Result<bool> {
        let conn = self.conn();
        let current: Option<String> = conn
            .query_row("SELECT status FROM jobs WHERE job_id = ?1", [job_id], |r| {
                r.get(0)
            })
            .optional()?;
        match current {
            Some(s) if from.contains(&s.as_str()) => {
                conn.execute(
                    "UPDATE jobs SET status = ?2, error = ?3 WHERE job_id = ?1",
                    params![job_id, to, error],
                )?;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// Stores a running job's result and marks it done; false when it is no longer running
    /// (cancelled, or failed by its time limit): the result is then dropped.
    pub fn finish(&self, job_id: &str, result: &str) -> rusqlite::Result<bool> {
        let n = self.conn().execute(
            "UPDATE jobs SET status = ?2, progress = 1, result = ?3 WHERE job_id = ?1 AND status = ?4",
            params![job_id, status::DONE, result, status::RUNNING],
        )?;
        Ok(n == 1)
    }

    pub fn set_progress(&self, job_id: &str, progress: f64) -> rusqlite::Result<()> {
        self.conn().execute(
            "UPDATE jobs SET progress = ?2 WHERE job_id = ?1 AND status = ?3",
            params![job_id, progress, status::RUNNING],
        )?;
        Ok(())
    }
}

const JOB_COLUMNS: &str =
    "SELECT job_id, ship_id, kind, options, status, progress, result, error FROM jobs";

fn ship_row(r: &rusqlite::Row) -> rusqlite::Result<ShipRow> {
    Ok(ShipRow {
        ship_id: r.get(0)?,
        name: r.get(1)?,
        revision: r.get(2)?,
        uploaded_at: r.get(3)?,
    })
}

fn job_row(r: &rusqlite::Row) -> rusqlite::Result<JobRow> {
    Ok(JobRow {
        job_id: r.get(0)?,
        ship_id: r.get(1)?,
        kind: r.get(2)?,
        options: r.get(3)?,
        status: r.get(4)?,
        progress: r.get(5)?,
        result: r.get(6)?,
        error: r.get(7)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(id: &str) -> JobRow {
        JobRow {
            job_id: id.into(),
            ship_id: "s".into(),
            kind: "report".into(),
            options: "{}".into(),
            status: status::QUEUED.into(),
            progress: 0.0,
            result: None,
            error: None,
        }
    }

    #[test]
    fn a_running_job_is_failed_on_reopening_and_a_done_one_kept() {
        let dir = tempfile::tempdir().unwrap();
        {
            let s = Store::open(dir.path()).unwrap();
            let ship = ShipRow {
                ship_id: "s".into(),
                name: "n".into(),
                revision: Some("B".into()),
                uploaded_at: "t".into(),
            };
            assert!(s.add_ship(&ship).unwrap());
            assert!(!s.add_ship(&ship).unwrap(), "stored once");
            s.add_job(&job("a"), "k1").unwrap();
            s.add_job(&job("b"), "k2").unwrap();
            assert!(s
                .transition("a", &[status::QUEUED], status::RUNNING, None)
                .unwrap());
            assert!(s
                .transition("b", &[status::QUEUED], status::RUNNING, None)
                .unwrap());
            assert!(s.finish("b", "{\"x\":1}").unwrap());
            // a cancelled job's late result is dropped
            s.add_job(&job("c"), "k3").unwrap();
            s.transition("c", &[status::QUEUED], status::CANCELLED, None)
                .unwrap();
            assert!(!s.finish("c", "{}").unwrap());
        }
        let s = Store::open(dir.path()).unwrap();
        let a = s.job("a").unwrap().unwrap();
        assert_eq!(a.status, status::FAILED);
        assert_eq!(a.error.as_deref(), Some(STOPPED_WHILE_RUNNING));
        let b = s.done_job("k2").unwrap().unwrap();
        assert_eq!(
            (b.job_id.as_str(), b.result.as_deref()),
            ("b", Some("{\"x\":1}"))
        );
        assert_eq!(s.job("c").unwrap().unwrap().status, status::CANCELLED);
        assert_eq!(s.ships().unwrap()[0].revision.as_deref(), Some("B"));
    }
}
