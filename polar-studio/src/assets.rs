//! The page and its assets, embedded in the binary: nothing is read from disk, so no URL
//! reaches a file.

use axum::extract::Path;
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};

/// The page.
const INDEX: &str = include_str!("../assets/index.html");

/// Every asset by name, with its media type: the script, the style, and the declaration
/// the editor opens with (System A, polar/specs/system_a.polar).
const ASSETS: [(&str, &str, &str); 3] = [
    (
        "studio.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/studio.js"),
    ),
    (
        "studio.css",
        "text/css; charset=utf-8",
        include_str!("../assets/studio.css"),
    ),
    (
        "example.polar",
        "text/plain; charset=utf-8",
        include_str!("../../polar/specs/system_a.polar"),
    ),
];

/// `GET /`.
pub async fn index() -> Response {
    ([(header::CONTENT_TYPE, "text/html; charset=utf-8")], INDEX).into_response()
}

/// `GET /assets/{name}`: an embedded asset, or 404 for any other name.
pub async fn asset(Path(name): Path<String>) -> Response {
    match ASSETS.iter().find(|(known, ..)| *known == name) {
        Some((_, media, text)) => ([(header::CONTENT_TYPE, *media)], *text).into_response(),
        None => not_found().await,
    }
}

/// Any other path.
pub async fn not_found() -> Response {
    (StatusCode::NOT_FOUND, "not found").into_response()
}
