//! The studio's API, called in process through the router (no socket): a valid
//! declaration, a violating one, a typo, the closed loop, exports, and junk.

use approx::assert_relative_eq;
use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;

/// System A (eq. 52) with a `check` block, as polar/specs/system_a.polar declares it.
const SYSTEM_A: &str = include_str!("../../polar/specs/system_a.polar");

/// `body` POSTed to `path`: the status and the JSON answer (Null when it is not JSON).
async fn post(path: &str, body: Value) -> (StatusCode, Value) {
    send(
        Request::post(path)
            .header("content-type", "application/json")
            .body(Body::from(body.to_string()))
            .unwrap(),
    )
    .await
}

async fn send(request: Request<Body>) -> (StatusCode, Value) {
    let response = polar_studio::router().oneshot(request).await.unwrap();
    let status = response.status();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

/// Every condition's status, by tag.
async fn statuses(spec: &str) -> Vec<(String, String)> {
    let (status, answer) = post("/api/check", json!({ "spec": spec })).await;
    assert_eq!(status, StatusCode::OK, "{answer}");
    (answer["checks"].as_array().unwrap().iter())
        .map(|row| {
            (
                row["tag"].as_str().unwrap().to_owned(),
                row["status"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

#[tokio::test]
async fn the_derived_law_is_the_papers() {
    let (status, answer) = post("/api/derive", json!({ "spec": SYSTEM_A })).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(answer["name"], "SystemA");
    let law = answer["law"].as_str().unwrap();
    // eq. (62): System A's h1 = 1/(1 + ξ1²), h2 = 0
    assert!(law.contains("h1 = 1 / (1 + xi1^2)"), "{law}");
    assert!(law.contains("h2 = 0"), "{law}");
    assert!(law.contains(" ops ("), "{law}");
    assert_eq!(answer["target"], json!([3.0, 2.0, 4.0]));
    // the suggested start lies in the first check region, and a run starts there
    let start: [f64; 3] = serde_json::from_value(answer["start"].clone()).unwrap();
    let region = [(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)];
    assert!(start
        .iter()
        .zip(region)
        .all(|(x, (lo, hi))| (lo..hi).contains(x)));
    let mut request = run(3.0);
    request["xi0"] = json!(start);
    assert_eq!(post("/api/simulate", request).await.0, StatusCode::OK);
}

#[tokio::test]
async fn the_conditions_are_listed_by_tag() {
    let (status, answer) = send(Request::get("/api/conditions").body(Body::empty()).unwrap()).await;
    assert_eq!(status, StatusCode::OK);
    let tags: Vec<&str> = (answer["conditions"].as_array().unwrap().iter())
        .map(|c| c["tag"].as_str().unwrap())
        .collect();
    // the same tags, in the same order, as the verdicts of /api/check
    let checked: Vec<String> = statuses(SYSTEM_A)
        .await
        .into_iter()
        .map(|(t, _)| t)
        .collect();
    assert_eq!(tags, checked);
    assert_eq!(&tags[..5], ["a3", "a4", "a5", "a6", "a7"]);
}

#[tokio::test]
async fn a_valid_declaration_passes_every_condition() {
    let statuses = statuses(SYSTEM_A).await;
    for tag in ["a3", "a4", "a5", "a6", "a7"] {
        assert!(statuses.iter().any(|(t, _)| t == tag), "no {tag}");
    }
    for (tag, status) in &statuses {
        assert_eq!(status, "pass", "{tag}");
    }
}

#[tokio::test]
async fn a_g11_that_changes_sign_fails_a3() {
    // g11 = ξ1 − 3 vanishes at ξ1 = 3, inside the region's 1..5
    let spec = SYSTEM_A.replace("g1: [1, 0, 0]", "g1: [xi1 - 3, 0, 0]");
    let statuses = statuses(&spec).await;
    let a3 = statuses.iter().find(|(tag, _)| tag == "a3").unwrap();
    assert_eq!(a3.1, "fail");
}

#[tokio::test]
async fn an_unknown_function_is_named_at_its_token() {
    let spec = SYSTEM_A.replace("tan(beta) - tan(alpha)", "tan(beta) - tna(alpha)");
    let (status, answer) = post("/api/derive", json!({ "spec": spec })).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    let errors = answer["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 1, "{answer}");
    let line = spec.lines().position(|l| l.contains("tna(")).unwrap() + 1;
    let column = spec.lines().nth(line - 1).unwrap().find("tna").unwrap() + 1;
    assert_eq!(errors[0]["line"], line);
    assert_eq!(errors[0]["column"], column);
    assert!(errors[0]["message"].as_str().unwrap().contains("`tna`"));
}

fn run(k1: f64) -> Value {
    json!({
        "spec": SYSTEM_A, "k1": k1, "k2": 1.0, "m": 3, "c": 0.5,
        "xi0": [1.0, 4.0, 6.0], "horizon": 15.0,
    })
}

#[tokio::test]
async fn the_closed_loop_converges_and_moves_with_k1() {
    let (status, paper) = post("/api/simulate", run(3.0)).await;
    assert_eq!(status, StatusCode::OK, "{paper}");
    let t = paper["t"].as_array().unwrap();
    assert!(t.len() <= 602 && t.len() > 100, "{}", t.len());
    assert_relative_eq!(t.last().unwrap().as_f64().unwrap(), 15.0, epsilon = 1e-9);
    // the paper's Sim A1 reaches ‖x‖ < 1e-3 well within 15 s
    let final_norm = paper["final_norm"].as_f64().unwrap();
    assert!(final_norm < 1e-3, "{final_norm}");
    let norm = paper["norm"].as_array().unwrap();
    let start = norm[0].as_f64().unwrap();
    // ‖ξ(0) − ξd‖ = ‖(1, 4, 6) − (3, 2, 4)‖ = √12
    assert_relative_eq!(start, 12f64.sqrt(), max_relative = 1e-12);
    let (_, faster) = post("/api/simulate", run(6.0)).await;
    assert_ne!(faster["final_norm"], paper["final_norm"]);
}

#[tokio::test]
async fn an_infeasible_start_is_refused_with_its_reason() {
    // x* = (ξ2 − 2, ξ3 − 4) = 0 with x1 ≠ 0: ρα = 0, where the law is not defined
    let mut request = run(3.0);
    request["xi0"] = json!([1.0, 2.0, 4.0]);
    let (status, answer) = post("/api/simulate", request).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(
        answer["error"].as_str().unwrap().contains("xi0"),
        "{answer}"
    );
}

#[tokio::test]
async fn linearisation_gives_omega0_and_zeta() {
    let body = json!({ "k1": 3.0, "k2": 1.0, "m": 3, "c": 0.5 });
    let (status, answer) = post("/api/linearize", body).await;
    assert_eq!(status, StatusCode::OK);
    // eqs. (45), (46): ω0 = k2/√c, ζ = k1√c/(2 k2)
    assert_relative_eq!(
        answer["omega0"].as_f64().unwrap(),
        2f64.sqrt(),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        answer["zeta"].as_f64().unwrap(),
        3.0 * 0.5f64.sqrt() / 2.0,
        max_relative = 1e-12
    );
    let body = json!({ "k1": 3.0, "k2": 1.0, "m": 3, "c": 0.5, "omega0": 2.0, "zeta": 0.7 });
    let (_, tuned) = post("/api/linearize", body).await;
    // k1 = 2ζω0, c = (k2/ω0)²
    assert_relative_eq!(
        tuned["gains"]["k1"].as_f64().unwrap(),
        2.8,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        tuned["gains"]["c"].as_f64().unwrap(),
        0.25,
        max_relative = 1e-12
    );
}

#[tokio::test]
async fn exports_are_the_block_the_c_and_the_python() {
    let export = |kind: &str| post("/api/export", json!({ "spec": SYSTEM_A, "kind": kind }));
    let (_, block) = export("macro").await;
    let text = block["files"][0]["text"].as_str().unwrap();
    assert!(text.starts_with("polar_controller! {\n") && text.contains("g2: [0, 1, xi1]"));
    let (_, c) = export("c").await;
    let names: Vec<&str> = (c["files"].as_array().unwrap().iter())
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["system_a.h", "system_a.c"]);
    let (_, rust) = export("rust").await;
    let expanded = rust["files"][0]["text"].as_str().unwrap();
    assert!(expanded.contains("struct SystemA") && expanded.contains("fn control"));
    let (_, python) = export("python").await;
    let script = python["files"][0]["text"].as_str().unwrap();
    assert!(
        script.contains("pc.System.from_spec(SPEC, [3.0, 2.0, 4.0])"),
        "{script}"
    );
    let (status, _) = export("fortran").await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
}

#[tokio::test]
async fn junk_is_answered_and_the_server_goes_on() {
    let product = vec!["xi1"; 3000].join(" * ");
    let junk = [
        String::new(),
        "{".repeat(5000),
        format!("\0\0\0{SYSTEM_A}"),
        SYSTEM_A.replace("g2: [0, 1, xi1]", &format!("g2: [0, 1, {product}]")),
        SYSTEM_A.repeat(20),
        "struct S { state: [a, b, c] ".repeat(400),
    ];
    for text in &junk {
        for path in ["/api/derive", "/api/check", "/api/export"] {
            let (status, _) = post(path, json!({ "spec": text, "kind": "c" })).await;
            assert!(status.is_client_error(), "{path}: {status}");
        }
    }
    for path in [
        "/../../etc/passwd",
        "/assets/..%2F..%2FCargo.toml",
        "/assets/",
        "/api",
    ] {
        let (status, _) = send(Request::get(path).body(Body::empty()).unwrap()).await;
        assert_eq!(status, StatusCode::NOT_FOUND, "{path}");
    }
    let (status, _) = post("/api/derive", json!({ "spec": "x".repeat(70_000) })).await;
    assert_eq!(status, StatusCode::PAYLOAD_TOO_LARGE);
    let (status, _) = send(
        Request::post("/api/derive")
            .header("content-type", "application/json")
            .body(Body::from("{not json"))
            .unwrap(),
    )
    .await;
    assert!(status.is_client_error());
    assert!(statuses(SYSTEM_A).await.iter().all(|(_, s)| s == "pass"));
}

#[tokio::test]
async fn the_page_and_its_assets_are_embedded() {
    let (status, _) = send(Request::get("/").body(Body::empty()).unwrap()).await;
    assert_eq!(status, StatusCode::OK);
    for asset in [
        "/assets/studio.js",
        "/assets/studio.css",
        "/assets/example.polar",
    ] {
        let response = polar_studio::router()
            .oneshot(Request::get(asset).body(Body::empty()).unwrap())
            .await
            .unwrap();
        assert_eq!(response.status(), StatusCode::OK, "{asset}");
    }
}

#[tokio::test]
async fn it_listens_on_loopback_by_default() {
    let listener = polar_studio::bind(polar_studio::LOOPBACK, 0).await.unwrap();
    assert!(listener.local_addr().unwrap().ip().is_loopback());
}
