//! `intact serve`: the assessment service. One process: an HTTP API (axum on tokio) whose
//! handlers run their work on the rayon pool, a bounded job queue on a pool of its own, and a
//! store (SQLite, WAL) of every ship, job and result under the data folder, kept across
//! restarts. The command line stays as it is; both call the same library functions.
//!
//! [`auth`] (who may write and read), [`bundle`] (an upload's files, confined and bounded),
//! [`ships`] (a bundle checked and stored), [`store`], [`quick`] (the synchronous results),
//! [`jobs`], [`routes`] and [`openapi`].

pub mod auth;
pub mod bundle;
pub mod error;
pub mod jobs;
pub mod openapi;
pub mod quick;
pub mod routes;
pub mod ships;
pub mod store;

use error::ServiceError;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

/// How the service runs.
#[derive(Debug, Clone)]
pub struct ServeConfig {
    pub addr: SocketAddr,
    pub data_dir: PathBuf,
    pub token_file: PathBuf,
    /// Reads need the token too (always so when listening beyond loopback).
    pub protect_reads: bool,
    /// Threads that run the jobs.
    pub workers: usize,
    /// Largest request body (an upload), bytes.
    pub max_upload_bytes: usize,
    pub limits: bundle::BundleLimits,
    /// Jobs queued or running at once; more are refused with 429.
    pub queue_capacity: usize,
    pub job_time_limit: Duration,
}

/// Opens the store, binds `addr`, calls `on_listening` with the bound address (port 0 picks
/// one), and serves until the process ends.
pub fn serve(
    config: &ServeConfig,
    on_listening: impl FnOnce(SocketAddr),
) -> Result<(), ServiceError> {
    let token = auth::read_token(&config.token_file)?;
    let store = Arc::new(store::Store::open(&config.data_dir)?);
    let jobs = jobs::Jobs::new(
        store.clone(),
        config.workers,
        config.queue_capacity,
        config.job_time_limit,
    )
    .map_err(|e| ServiceError::Threads(e.to_string()))?;
    let state = Arc::new(routes::AppState {
        store,
        jobs,
        access: auth::Access {
            token,
            protect_reads: config.protect_reads || !config.addr.ip().is_loopback(),
        },
        limits: config.limits,
    });
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .thread_name("intact-http")
        .enable_io()
        .enable_time()
        .build()
        .map_err(|e| ServiceError::Threads(e.to_string()))?;
    let listener =
        std::net::TcpListener::bind(config.addr).map_err(|source| ServiceError::Bind {
            addr: config.addr,
            source,
        })?;
    let bound = listener.local_addr().map_err(ServiceError::Serve)?;
    listener
        .set_nonblocking(true)
        .map_err(ServiceError::Serve)?;
    let app = routes::router(state, config.max_upload_bytes);
    runtime.block_on(async move {
        let listener = tokio::net::TcpListener::from_std(listener).map_err(ServiceError::Serve)?;
        on_listening(bound);
        axum::serve(listener, app)
            .await
            .map_err(ServiceError::Serve)
    })
}
