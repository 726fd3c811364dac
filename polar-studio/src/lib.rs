//! The design studio (`polar studio`): one page, served on the user's own machine, to
//! write a run-time declaration and see its errors, its derived law, its conditions and
//! its closed loop, move the gains and export.
//!
//! The server is axum on tokio. Every asset is embedded in the binary ([`assets`]); the
//! API ([`api`]) reads the declaration afresh on each request and does its work off the
//! request thread, within a time budget. Bodies are limited to [`BODY_LIMIT`], and a
//! panic in a handler becomes a 500 without taking the server down. It binds to
//! loopback unless told otherwise.

pub mod api;
pub mod assets;

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::time::Duration;

use axum::extract::DefaultBodyLimit;
use axum::http::StatusCode;
use axum::routing::{get, post};
use axum::Router;
use tokio::net::TcpListener;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::timeout::TimeoutLayer;

/// The largest request body, bytes.
pub const BODY_LIMIT: usize = 64 * 1024;

/// The time budget of one request: past it the answer is 408.
pub const TIME_BUDGET: Duration = Duration::from_secs(30);

/// The port tried first.
pub const DEFAULT_PORT: u16 = 8765;

/// How many ports after the first are tried when it is taken.
pub const PORTS_TRIED: u16 = 100;

/// The studio's routes: the page and its assets, and the API.
pub fn router() -> Router {
    Router::new()
        .route("/", get(assets::index))
        .route("/assets/{name}", get(assets::asset))
        .route("/api/conditions", get(api::conditions))
        .route("/api/derive", post(api::derive))
        .route("/api/check", post(api::check))
        .route("/api/simulate", post(api::simulate))
        .route("/api/linearize", post(api::linearize))
        .route("/api/export", post(api::export))
        .fallback(assets::not_found)
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .layer(TimeoutLayer::with_status_code(
            StatusCode::REQUEST_TIMEOUT,
            TIME_BUDGET,
        ))
        .layer(CatchPanicLayer::new())
}

/// A listener on `host` at `port`, or at the next free port of the [`PORTS_TRIED`] after
/// it.
///
/// # Errors
///
/// No port of the range can be bound.
pub async fn bind(host: IpAddr, port: u16) -> std::io::Result<TcpListener> {
    let mut last = None;
    for port in (port..=port.saturating_add(PORTS_TRIED)).take(usize::from(PORTS_TRIED) + 1) {
        match TcpListener::bind(SocketAddr::new(host, port)).await {
            Ok(listener) => return Ok(listener),
            Err(error) => last = Some(error),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no port to try")))
}

/// Loopback, where the studio listens unless `--host` says otherwise.
pub const LOOPBACK: IpAddr = IpAddr::V4(Ipv4Addr::LOCALHOST);

/// Serves the studio on `listener` until the process ends.
///
/// # Errors
///
/// The server's own failure to accept connections.
pub async fn serve(listener: TcpListener) -> std::io::Result<()> {
    axum::serve(listener, router()).await
}
