//! `POST /api/deploy` (multipart: the alternative's YAML as `alternative`,
//! zero or more `plugin` files) and `POST /api/retract?name=ALT`: checked
//! against the run's token, handed to the run's driver as control calls and
//! answered with `{"ok", "text", "report"}` — `text` is what `adaptask
//! deploy` / `retract` print, the report or the refusal with its reason.

use std::path::PathBuf;

use adaptask_coordinator::{ControlCall, ControlReply, DeployRequest};
use axum::Json;
use axum::extract::{Multipart, Query, State};
use axum::http::{HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use serde_json::json;

use crate::server::{App, Params, presented_token};

/// An answer the page shows as it is.
fn answer(code: StatusCode, text: impl Into<String>) -> Response {
    let text = text.into();
    (code, Json(json!({ "ok": code.is_success(), "text": text }))).into_response()
}

/// Refuses a request without the run's token, and any once the run ended.
fn admit(app: &App, headers: &HeaderMap, params: &Params) -> Result<(), Response> {
    match presented_token(headers, params) {
        Some(token) if app.token.matches(token) => {}
        Some(_) => {
            return Err(answer(
                StatusCode::UNAUTHORIZED,
                "refused: the token is not this run's (open the URL the run printed)",
            ));
        }
        None => {
            return Err(answer(
                StatusCode::UNAUTHORIZED,
                "refused: deploy and retract need the run's token (open the URL the run \
                 printed, or send `Authorization: Bearer <token>`)",
            ));
        }
    }
    if let Some(outcome) = app.shared.board().ended.clone() {
        return Err(answer(
            StatusCode::CONFLICT,
            format!("refused: the mission has ended ({outcome})"),
        ));
    }
    Ok(())
}

/// Hands `call` to the run and turns its reply into the answer.
async fn call(app: &App, call: ControlCall) -> Response {
    match app.calls.submit(call).await {
        Ok(ControlReply::Changed(report)) => (
            StatusCode::OK,
            Json(json!({ "ok": true, "text": report.to_string(), "report": report })),
        )
            .into_response(),
        Ok(ControlReply::Error { message }) => answer(StatusCode::UNPROCESSABLE_ENTITY, message),
        Ok(ControlReply::Status(_)) => answer(
            StatusCode::INTERNAL_SERVER_ERROR,
            "the run answered with its status instead of a report",
        ),
        Err(_) => answer(
            StatusCode::SERVICE_UNAVAILABLE,
            "the run stopped before it answered",
        ),
    }
}

/// `POST /api/deploy`.
pub(crate) async fn deploy(
    State(app): State<App>,
    Query(params): Query<Params>,
    headers: HeaderMap,
    mut form: Multipart,
) -> Response {
    if let Err(refused) = admit(&app, &headers, &params) {
        return refused;
    }
    let mut alternative: Option<(String, String)> = None;
    let mut plugins = Vec::new();
    loop {
        let field = match form.next_field().await {
            Ok(Some(field)) => field,
            Ok(None) => break,
            Err(e) => return answer(StatusCode::BAD_REQUEST, format!("a bad upload: {e}")),
        };
        let name = field.name().unwrap_or_default().to_string();
        let file = field.file_name().unwrap_or_default().to_string();
        let bytes = match field.bytes().await {
            Ok(bytes) => bytes,
            Err(e) => {
                return answer(
                    StatusCode::BAD_REQUEST,
                    format!("a bad upload of `{name}`: {e}"),
                );
            }
        };
        match name.as_str() {
            "alternative" if alternative.is_some() => {
                return answer(
                    StatusCode::BAD_REQUEST,
                    "give one `alternative` file, not several",
                );
            }
            "alternative" => {
                let Ok(text) = String::from_utf8(bytes.to_vec()) else {
                    return answer(
                        StatusCode::BAD_REQUEST,
                        format!(
                            "{}: the alternative is not UTF-8 text",
                            shown(&file, "alternative.yaml")
                        ),
                    );
                };
                alternative = Some((shown(&file, "alternative.yaml"), text));
            }
            "plugin" => {
                let stem = std::path::Path::new(&file)
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                if stem.is_empty() {
                    return answer(
                        StatusCode::BAD_REQUEST,
                        "a `plugin` file needs a file name (its stem names the plugin, e.g. trigger-bed-table.wasm)",
                    );
                }
                plugins.push((stem, bytes.to_vec()));
            }
            other => {
                return answer(
                    StatusCode::BAD_REQUEST,
                    format!(
                        "unknown field `{other}`: give the alternative as `alternative` and plugins as `plugin`"
                    ),
                );
            }
        }
    }
    let Some((path, yaml)) = alternative else {
        return answer(
            StatusCode::BAD_REQUEST,
            "no `alternative` file: upload the alternative's YAML as the field `alternative`",
        );
    };
    let request = DeployRequest {
        path: PathBuf::from(path),
        yaml,
        plugins,
    };
    call(&app, ControlCall::Deploy(request)).await
}

/// The uploaded file's name (errors are located in it), or `fallback`.
fn shown(file: &str, fallback: &str) -> String {
    let name = std::path::Path::new(file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if name.is_empty() {
        fallback.to_string()
    } else {
        name
    }
}

/// `POST /api/retract?name=ALT`.
pub(crate) async fn retract(
    State(app): State<App>,
    Query(params): Query<Params>,
    headers: HeaderMap,
) -> Response {
    if let Err(refused) = admit(&app, &headers, &params) {
        return refused;
    }
    match params.name.as_deref().map(str::trim) {
        Some(name) if !name.is_empty() => call(&app, ControlCall::Retract(name.to_string())).await,
        _ => answer(
            StatusCode::BAD_REQUEST,
            "name the alternative to retract: ?name=ALT",
        ),
    }
}
