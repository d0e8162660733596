//! The HTTP API: each handler parses the request, runs its work on a worker thread (never on
//! the async runtime) and answers JSON; errors are `{"error": …}` with their status.

use super::auth::Access;
use super::bundle::{BundleLimits, SHIP_FILE};
use super::error::ApiError;
use super::jobs::{JobRequest, JobView, Jobs};
use super::quick::{assess_json, AssessRequest};
use super::ships::add_bundle;
use super::store::{status, Store};
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Path, Request, State};
use axum::http::{header, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::de::DeserializeOwned;
use std::sync::Arc;

/// What every handler shares.
pub struct AppState {
    pub store: Arc<Store>,
    pub jobs: Jobs,
    pub access: Access,
    pub limits: BundleLimits,
}

type Shared = State<Arc<AppState>>;

/// Every route of the service; `max_upload_bytes` bounds a request's body.
pub fn router(state: Arc<AppState>, max_upload_bytes: usize) -> Router {
    Router::new()
        .route("/healthz", get(|| async { "ok\n" }))
        .route("/api/v1/openapi.json", get(openapi))
        .route("/api/v1/ships", get(list_ships).post(upload))
        .route("/api/v1/ships/{id}/assess", post(assess))
        .route("/api/v1/ships/{id}/jobs", post(submit_job))
        .route("/api/v1/jobs/{id}", get(job).delete(cancel_job))
        .route("/api/v1/jobs/{id}/report.html", get(report_html))
        .layer(middleware::from_fn_with_state(state.clone(), authorise))
        .layer(DefaultBodyLimit::max(max_upload_bytes))
        .with_state(state)
}

async fn authorise(State(s): Shared, req: Request, next: Next) -> Response {
    match s.access.check(&req) {
        Ok(()) => next.run(req).await,
        Err(e) => e.into_response(),
    }
}

/// Runs `f` on the rayon pool and awaits its answer; a panic is a 500, not a lost worker.
pub async fn on_worker<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    let (tx, rx) = tokio::sync::oneshot::channel();
    rayon::spawn(move || {
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f))
            .unwrap_or_else(|_| Err(ApiError::internal("the computation panicked")));
        let _ = tx.send(r);
    });
    rx.await
        .unwrap_or_else(|_| Err(ApiError::internal("the worker ended without an answer")))
}

/// A JSON body (empty: the type's default), a 400 naming what is wrong.
fn body<T: DeserializeOwned + Default>(bytes: &[u8]) -> Result<T, ApiError> {
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Ok(T::default());
    }
    serde_json::from_slice(bytes).map_err(|e| ApiError::bad(format!("the request body: {e}")))
}

async fn openapi() -> Response {
    json_text(StatusCode::OK, super::openapi::document().to_string())
}

fn json_text(status: StatusCode, text: String) -> Response {
    (status, [(header::CONTENT_TYPE, "application/json")], text).into_response()
}

async fn upload(State(s): Shared, bytes: Bytes) -> Result<Response, ApiError> {
    let added = on_worker(move || add_bundle(&s.store, &bytes, &s.limits)).await?;
    let code = if added.new {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((code, Json(added.ship)).into_response())
}

async fn list_ships(State(s): Shared) -> Result<Response, ApiError> {
    let ships = on_worker(move || Ok(s.store.ships()?)).await?;
    Ok(Json(serde_json::json!({ "ships": ships })).into_response())
}

async fn assess(
    State(s): Shared,
    Path(id): Path<String>,
    bytes: Bytes,
) -> Result<Response, ApiError> {
    let req: AssessRequest = body(&bytes)?;
    let text = on_worker(move || {
        if s.store.ship(&id)?.is_none() {
            return Err(ApiError::not_found("ship", &id));
        }
        let dir = s.store.ship_dir(&id);
        assess_json(&dir.join(SHIP_FILE), &req).map_err(|mut e| {
            e.message = e.message.replace(&format!("{}/", dir.display()), "");
            e
        })
    })
    .await?;
    Ok(json_text(StatusCode::OK, text))
}

async fn submit_job(
    State(s): Shared,
    Path(id): Path<String>,
    bytes: Bytes,
) -> Result<Response, ApiError> {
    let req: JobRequest = serde_json::from_slice(&bytes)
        .map_err(|e| ApiError::bad(format!("the request body: {e}")))?;
    let runtime = tokio::runtime::Handle::current();
    let (code, submitted) = on_worker(move || s.jobs.submit(&id, &req, &runtime)).await?;
    Ok((code, Json(submitted)).into_response())
}

async fn job(State(s): Shared, Path(id): Path<String>) -> Result<Response, ApiError> {
    let view = on_worker(move || {
        let row = s
            .store
            .job(&id)?
            .ok_or_else(|| ApiError::not_found("job", &id))?;
        JobView::of(row, s.jobs.progress(&id))
    })
    .await?;
    Ok(Json(view).into_response())
}

async fn cancel_job(State(s): Shared, Path(id): Path<String>) -> Result<Response, ApiError> {
    let view = on_worker(move || {
        let row = s
            .store
            .job(&id)?
            .ok_or_else(|| ApiError::not_found("job", &id))?;
        if !s.store.transition(
            &id,
            &[status::QUEUED, status::RUNNING],
            status::CANCELLED,
            None,
        )? {
            return Err(ApiError::new(
                StatusCode::CONFLICT,
                format!(
                    "job {id:?} is {}: only a queued or running job can be cancelled",
                    row.status
                ),
            ));
        }
        let row = s
            .store
            .job(&id)?
            .ok_or_else(|| ApiError::not_found("job", &id))?;
        JobView::of(row, None)
    })
    .await?;
    Ok(Json(view).into_response())
}

async fn report_html(State(s): Shared, Path(id): Path<String>) -> Result<Response, ApiError> {
    let html = on_worker(move || {
        let row = s
            .store
            .job(&id)?
            .ok_or_else(|| ApiError::not_found("job", &id))?;
        if row.kind != "report" {
            return Err(ApiError::not_found("report of job", &id));
        }
        if row.status != status::DONE {
            return Err(ApiError::new(
                StatusCode::CONFLICT,
                format!(
                    "job {id:?} is {}: its report is there once it is done",
                    row.status
                ),
            ));
        }
        std::fs::read_to_string(s.store.job_dir(&id).join("report.html"))
            .map_err(|e| ApiError::internal(format!("reading the report: {e}")))
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "text/html; charset=utf-8")], html).into_response())
}
