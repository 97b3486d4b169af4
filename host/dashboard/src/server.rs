//! The HTTP server: the page and its assets, the read-only API (`GET
//! /api/status`, `/api/mission`, `/api/stream`) that anyone who reaches the
//! address may use, and `POST /api/deploy` / `/api/retract`, which need the
//! run's token.

use std::convert::Infallible;
use std::sync::Arc;
use std::time::Duration;

use adaptask_coordinator::CallSubmitter;
use axum::Router;
use axum::extract::{DefaultBodyLimit, Query, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use futures_util::Stream;
use serde::Deserialize;

use crate::actions;
use crate::feed::Shared;
use crate::token::Token;

/// The largest upload (an alternative and its plugin components).
pub const MAX_UPLOAD_BYTES: usize = 64 << 20;

/// The longest a stream waits for a new frame before it sends the last one again.
const RESEND_AFTER: Duration = Duration::from_secs(1);

/// The most log lines one stream event carries (a late client catches up over several).
const LINES_PER_EVENT: usize = 500;

const INDEX_HTML: &str = include_str!("../assets/index.html");
const APP_JS: &str = include_str!("../assets/app.js");
const APP_CSS: &str = include_str!("../assets/app.css");

/// What every handler shares.
#[derive(Clone)]
pub(crate) struct App {
    pub shared: Arc<Shared>,
    pub token: Token,
    pub calls: CallSubmitter,
}

/// `?token=…`, `?name=…` (retract), `?after=…` (stream).
#[derive(Debug, Default, Deserialize)]
pub(crate) struct Params {
    pub token: Option<String>,
    pub name: Option<String>,
    pub after: Option<u64>,
}

pub(crate) fn router(app: App) -> Router {
    Router::new()
        .route(
            "/",
            get(|| async { asset(INDEX_HTML, "text/html; charset=utf-8") }),
        )
        .route(
            "/app.js",
            get(|| async { asset(APP_JS, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/app.css",
            get(|| async { asset(APP_CSS, "text/css; charset=utf-8") }),
        )
        .route("/api/status", get(status))
        .route("/api/mission", get(mission))
        .route("/api/stream", get(stream))
        .route("/api/deploy", post(actions::deploy))
        .route("/api/retract", post(actions::retract))
        .layer(DefaultBodyLimit::max(MAX_UPLOAD_BYTES))
        .with_state(app)
}

fn asset(body: &'static str, kind: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(kind)),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        body,
    )
        .into_response()
}

fn json(body: Arc<String>) -> Response {
    if body.is_empty() {
        return (
            StatusCode::SERVICE_UNAVAILABLE,
            "the run has not published its state yet",
        )
            .into_response();
    }
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        body.as_str().to_string(),
    )
        .into_response()
}

/// `GET /api/status`: what `adaptask status --json` prints, as of the last frame.
async fn status(State(app): State<App>) -> Response {
    let status = app.shared.board().status.clone();
    json(status)
}

/// `GET /api/mission`: the iHTN, the alternatives and the map.
async fn mission(State(app): State<App>) -> Response {
    let mission = app.shared.board().mission.clone();
    json(mission)
}

/// `GET /api/stream?after=SEQ`: server-sent events, one per frame, each
/// `{"frame": …, "log": [lines after SEQ]}`.
async fn stream(
    State(app): State<App>,
    Query(params): Query<Params>,
) -> Sse<impl Stream<Item = Result<Event, Infallible>>> {
    let published = app.shared.published.subscribe();
    let start = (app, published, params.after.unwrap_or(0), true);
    let events =
        futures_util::stream::unfold(start, |(app, mut published, seq, first)| async move {
            if !first {
                // A timeout sends the last frame again (the page sees the server is there).
                let _ = tokio::time::timeout(RESEND_AFTER, published.changed()).await;
            }
            published.borrow_and_update();
            let (frame, lines) = {
                let board = app.shared.board();
                let lines: Vec<_> = board
                    .log
                    .iter()
                    .filter(|l| l.seq > seq)
                    .take(LINES_PER_EVENT)
                    .cloned()
                    .collect();
                (board.frame.clone(), lines)
            };
            let seq = lines.last().map_or(seq, |l| l.seq);
            let frame = if frame.is_empty() {
                "null"
            } else {
                frame.as_str()
            };
            let lines = serde_json::to_string(&lines).unwrap_or_else(|_| "[]".to_string());
            let event = Event::default().data(format!(r#"{{"frame":{frame},"log":{lines}}}"#));
            Some((Ok(event), (app, published, seq, false)))
        });
    Sse::new(events).keep_alive(KeepAlive::default())
}

/// The token a request carries: `Authorization: Bearer …`, else `?token=`.
pub(crate) fn presented_token<'a>(headers: &'a HeaderMap, params: &'a Params) -> Option<&'a str> {
    headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.strip_prefix("Bearer "))
        .map(str::trim)
        .or(params.token.as_deref())
}
