//! The studio's API, JSON in and out. Each request carries the declaration's text and is
//! read afresh; the work runs on tokio's blocking pool, so the server keeps answering.
//!
//! - `POST /api/derive` `{spec}`: the errors (line, column, message, as `polar check
//!   --spec` prints them), or the derived law as the generated documentation prints it;
//! - `POST /api/check` `{spec}`: every condition of `polar check --spec`, by tag;
//! - `POST /api/simulate` `{spec, k1, k2, m, c, xi0, target?, horizon, hybrid?}`: the
//!   closed loop by RK4 at 1 ms, the run-time (JIT) law, decimated for drawing;
//! - `POST /api/linearize` `{k1, k2, c, omega0?, zeta?}`: ω0 and ζ of the gains (eqs.
//!   44–46), and the gains for a given ω0, ζ;
//! - `POST /api/export` `{spec, kind}`: the declaration as a `polar_controller!` block,
//!   the Rust it expands to, the C99 of `polar export`, or a Python snippet.

use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::Json;
use controller_core::conditions::{Condition, Region};
use controller_core::linear::{self, Linearization};
use controller_core::{ControlledSystem, Gains};
use controller_runtime::declared::{self, Declared, Interpreter};
use controller_runtime::settings::RunSettings;
use controller_runtime::{start, ReadError};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// Where errors say the text came from.
const ORIGIN: &str = "spec";

/// The most points of a drawn series: a panel is 600 pixels wide.
pub const POINTS: usize = 600;

/// A request that carries a declaration.
#[derive(Deserialize)]
pub struct Spec {
    /// The declaration: the body of a `polar_controller!` block.
    pub spec: String,
}

/// One mistake in a declaration.
#[derive(Debug, Serialize, PartialEq)]
pub struct Mistake {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1.
    pub column: usize,
    /// What is wrong, as the CLI says it.
    pub message: String,
}

/// An answer of the API: 200 with the value, 422 with the mistakes or the reason, or
/// 500 when the work itself failed.
pub enum Answer {
    /// The work was done.
    Done(Value),
    /// The declaration does not read.
    Mistakes(Vec<Mistake>),
    /// The request cannot be answered, and why.
    Refused(String),
    /// The work panicked: a fault of the studio, not of the request.
    Failed,
}

impl IntoResponse for Answer {
    fn into_response(self) -> Response {
        match self {
            Answer::Done(value) => (StatusCode::OK, Json(value)).into_response(),
            Answer::Mistakes(mistakes) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                Json(json!({ "errors": mistakes })),
            )
                .into_response(),
            Answer::Refused(reason) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                Json(json!({ "error": reason })),
            )
                .into_response(),
            Answer::Failed => (
                StatusCode::INTERNAL_SERVER_ERROR,
                Json(json!({ "error": "the studio failed on this request" })),
            )
                .into_response(),
        }
    }
}

/// `work` on tokio's blocking pool; a panic in it is a 500, not a lost server.
async fn off_thread(work: impl FnOnce() -> Answer + Send + 'static) -> Answer {
    tokio::task::spawn_blocking(work)
        .await
        .unwrap_or(Answer::Failed)
}

/// The mistakes of a declaration that does not read.
fn mistakes(error: ReadError) -> Vec<Mistake> {
    let diagnostics = match error {
        ReadError::Tokens(diagnostic) => vec![diagnostic],
        ReadError::Declaration(diagnostics) => diagnostics,
    };
    (diagnostics.into_iter())
        .map(|d| Mistake {
            line: d.line,
            column: d.column,
            message: d.message,
        })
        .collect()
}

/// `GET /api/conditions`: every condition's tag and statement, in the generated tests'
/// order, for the page to list before the verdicts come.
pub async fn conditions() -> Json<Value> {
    let rows: Vec<Value> = (Condition::ALL.iter())
        .map(|c| json!({ "tag": c.tag(), "test": c.test_name(), "statement": c.statement() }))
        .collect();
    Json(json!({ "conditions": rows }))
}

/// `POST /api/derive`: the law, the `check` target, and a start in the first `check`
/// region where the law is defined (for the page's ξ(0)).
pub async fn derive(Json(request): Json<Spec>) -> Answer {
    off_thread(move || {
        let law = match declared::describe(&request.spec, ORIGIN) {
            Ok(law) => law,
            Err(error) => return Answer::Mistakes(mistakes(error)),
        };
        let interpreter = match declared::parse(&request.spec, ORIGIN) {
            Ok(interpreter) => interpreter,
            Err(error) => return Answer::Mistakes(mistakes(error)),
        };
        let name = interpreter.name().to_owned();
        let target = interpreter.check().map(|(target, _)| target);
        Answer::Done(json!({
            "name": name,
            "law": law,
            "target": target,
            "start": feasible_start(interpreter),
        }))
    })
    .await
}

/// Points per axis of the grid searched for a start.
const START_GRID: usize = 5;

/// The first point of a grid over the `check` regions (cell centres, region by region)
/// where a run at the paper's gains can start, if any.
fn feasible_start(mut law: Interpreter) -> Option<[f64; 3]> {
    let (target, boxes) = law.check()?;
    let boxes = boxes.to_vec();
    law.bind_check_params();
    let system = Declared::new(law, target, Gains::PAPER).ok()?;
    let cell =
        |(lo, hi): (f64, f64), i: usize| lo + (i as f64 + 0.5) / START_GRID as f64 * (hi - lo);
    boxes.iter().find_map(|ranges| {
        (0..START_GRID.pow(3)).find_map(|k| {
            let index = [
                k / (START_GRID * START_GRID),
                k / START_GRID % START_GRID,
                k % START_GRID,
            ];
            let xi0 = [0, 1, 2].map(|axis| cell(ranges[axis], index[axis]));
            let settings = RunSettings {
                xi0,
                ..RunSettings::DEFAULT
            };
            let simulation = settings.simulation().ok()?;
            start::check(&system, &simulation).ok().map(|()| xi0)
        })
    })
}

/// `POST /api/check`: every condition, with its tag, its statement, `pass` or `fail`,
/// and its report or violation. A declaration that cannot be checked (no `check` block,
/// an infeasible target) fails every condition, undecided, with the reason.
pub async fn check(Json(request): Json<Spec>) -> Answer {
    off_thread(move || {
        let law = match declared::parse(&request.spec, ORIGIN) {
            Ok(law) => law,
            Err(error) => return Answer::Mistakes(mistakes(error)),
        };
        let regions: Vec<String> = law
            .check()
            .map(|(_, boxes)| {
                (boxes.iter())
                    .map(|r| Region::new(*r).to_string())
                    .collect()
            })
            .unwrap_or_default();
        let rows: Vec<Value> = match declared::check(law) {
            Ok(outcomes) => (outcomes.into_iter())
                .map(|(condition, outcome)| {
                    let (status, message) = match outcome {
                        Ok(reports) => (
                            "pass",
                            (reports.iter().map(ToString::to_string))
                                .collect::<Vec<_>>()
                                .join("; "),
                        ),
                        Err(violation) => ("fail", violation.to_string()),
                    };
                    json!({
                        "tag": condition.tag(),
                        "test": condition.test_name(),
                        "statement": condition.statement(),
                        "status": status,
                        "message": message,
                        "regions": regions,
                    })
                })
                .collect(),
            Err(error) => (Condition::ALL.iter())
                .map(|condition| {
                    json!({
                        "tag": condition.tag(),
                        "test": condition.test_name(),
                        "statement": condition.statement(),
                        "status": "fail",
                        "message": format!("undecided: {error}"),
                        "regions": regions,
                    })
                })
                .collect(),
        };
        Answer::Done(json!({ "checks": rows }))
    })
    .await
}

/// What `POST /api/simulate` takes.
#[derive(Deserialize)]
pub struct SimulateRequest {
    /// The declaration.
    pub spec: String,
    /// k1.
    pub k1: f64,
    /// k2.
    pub k2: f64,
    /// m, odd.
    pub m: u32,
    /// c.
    pub c: f64,
    /// ξ(0).
    pub xi0: [f64; 3],
    /// ξd; the declaration's `check` target when not given.
    pub target: Option<[f64; 3]>,
    /// The horizon, s.
    pub horizon: f64,
    /// The hybrid law's threshold ε, if the law is hybrid.
    pub hybrid: Option<f64>,
    /// The declaration's parameters, by name.
    #[serde(default)]
    pub params: Vec<(String, f64)>,
}

/// `POST /api/simulate`: the closed loop as `polar simulate --spec` runs it, decimated to
/// at most [`POINTS`] samples: t, ξ, u and ‖x‖, and ‖x(T)‖.
pub async fn simulate(Json(request): Json<SimulateRequest>) -> Answer {
    off_thread(move || match run(&request) {
        Ok(value) => Answer::Done(value),
        Err(answer) => answer,
    })
    .await
}

fn run(request: &SimulateRequest) -> Result<Value, Answer> {
    let mut law =
        declared::parse(&request.spec, ORIGIN).map_err(|e| Answer::Mistakes(mistakes(e)))?;
    let target = controlled_target(&law, request.target)?;
    bind_params(&mut law, &request.params)?;
    let gains = Gains {
        k1: request.k1,
        k2: request.k2,
        m: request.m,
        c: request.c,
    };
    let system = Declared::new(law, target, gains).map_err(|e| Answer::Refused(e.to_string()))?;
    // recorded as often as drawn, never more often than the step
    let every = (request.horizon / POINTS as f64).max(RunSettings::DEFAULT.dt);
    let settings = RunSettings {
        xi0: request.xi0,
        horizon: request.horizon,
        hybrid: request.hybrid,
        every: if every.is_finite() {
            every
        } else {
            RunSettings::DEFAULT.every
        },
        ..RunSettings::DEFAULT
    };
    let simulation = settings
        .simulation()
        .map_err(|e| Answer::Refused(e.to_string()))?;
    start::check(&system, &simulation).map_err(|e| Answer::Refused(e.to_string()))?;
    let trajectory = simulation.run(&system);
    let stride = trajectory.samples.len().div_ceil(POINTS).max(1);
    let drawn: Vec<_> = (trajectory.samples.iter().step_by(stride))
        .chain(trajectory.samples.last())
        .collect();
    let norm = |x: &[f64; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let last = trajectory.last().map(|s| norm(&s.x));
    Ok(json!({
        "t": drawn.iter().map(|s| s.t).collect::<Vec<_>>(),
        "xi": drawn.iter().map(|s| s.xi).collect::<Vec<_>>(),
        "u": drawn.iter().map(|s| [s.control.u1, s.control.u2]).collect::<Vec<_>>(),
        "norm": drawn.iter().map(|s| norm(&s.x)).collect::<Vec<_>>(),
        "final_norm": last,
        "stopped": trajectory.stopped.map(|e| e.to_string()),
        "target": target,
        "name": system.name(),
    }))
}

/// The target of a run: the one given, else the declaration's `check` target.
fn controlled_target(law: &Interpreter, given: Option<[f64; 3]>) -> Result<[f64; 3], Answer> {
    given
        .or_else(|| law.check().map(|(target, _)| target))
        .ok_or_else(|| {
            Answer::Refused("no target: give one, or a `check` block with a target".to_owned())
        })
}

/// The declaration's parameters bound: the given values, else its `check` values.
fn bind_params(law: &mut Interpreter, params: &[(String, f64)]) -> Result<(), Answer> {
    if params.is_empty() {
        law.bind_check_params();
        return Ok(());
    }
    let values: Vec<(&str, f64)> = params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    law.bind_params(&values).map_err(Answer::Refused)
}

/// What `POST /api/linearize` takes.
#[derive(Deserialize)]
pub struct LinearizeRequest {
    /// k1.
    pub k1: f64,
    /// k2.
    pub k2: f64,
    /// m.
    pub m: u32,
    /// c.
    pub c: f64,
    /// A desired natural frequency, for the gains that give it.
    pub omega0: Option<f64>,
    /// A desired damping, with `omega0`.
    pub zeta: Option<f64>,
}

/// `POST /api/linearize`: ω0 = k2/√c and ζ = k1√c/(2k2) (eqs. 45, 46) of the gains, and,
/// given ω0 and ζ, the gains with them (k2 and m kept), as `polar analyze` gives them.
pub async fn linearize(Json(request): Json<LinearizeRequest>) -> Answer {
    let gains = Gains {
        k1: request.k1,
        k2: request.k2,
        m: request.m,
        c: request.c,
    };
    if let Err(error) = gains.validate() {
        return Answer::Refused(error.to_string());
    }
    let Linearization { omega0, zeta, .. } = Linearization::of(&gains);
    let tuned = match (request.omega0, request.zeta) {
        (Some(omega0), Some(zeta)) => match linear::tune(omega0, zeta, gains.k2, gains.m) {
            Ok(g) => json!({ "k1": g.k1, "k2": g.k2, "m": g.m, "c": g.c }),
            Err(error) => return Answer::Refused(error.to_string()),
        },
        _ => Value::Null,
    };
    Answer::Done(json!({ "omega0": omega0, "zeta": zeta, "gains": tuned }))
}

/// What `POST /api/export` takes.
#[derive(Deserialize)]
pub struct ExportRequest {
    /// The declaration.
    pub spec: String,
    /// `macro`, `rust`, `c` or `python`.
    pub kind: String,
}

/// `POST /api/export`: `{files: [{name, text}]}`.
pub async fn export(Json(request): Json<ExportRequest>) -> Answer {
    off_thread(move || {
        let spec = request.spec;
        let files = match request.kind.as_str() {
            "macro" | "python" => {
                let law = match declared::parse(&spec, ORIGIN) {
                    Ok(law) => law,
                    Err(error) => return Answer::Mistakes(mistakes(error)),
                };
                if request.kind == "macro" {
                    let text = format!("polar_controller! {{\n{}\n}}\n", spec.trim_end());
                    vec![(format!("{}.rs", law.name()), text)]
                } else {
                    vec![(format!("{}.py", law.name()), python_snippet(&spec, &law))]
                }
            }
            "rust" => match declared::expand_rust(&spec, ORIGIN) {
                Ok(text) => vec![("expanded.rs".to_owned(), text)],
                Err(error) => return Answer::Mistakes(mistakes(error)),
            },
            "c" => match declared::export_c(&spec, ORIGIN) {
                Ok(export) => vec![
                    (format!("{}.h", export.stem), export.header),
                    (format!("{}.c", export.stem), export.source),
                ],
                Err(error) => return Answer::Mistakes(mistakes(error)),
            },
            other => {
                return Answer::Refused(format!(
                    "kind must be macro, rust, c or python, got {other:?}"
                ))
            }
        };
        let files: Vec<Value> = (files.into_iter())
            .map(|(name, text)| json!({ "name": name, "text": text }))
            .collect();
        Answer::Done(json!({ "files": files }))
    })
    .await
}

/// A Python script that builds the declaration with `polar_controller` at its `check`
/// target and runs it from the middle of its first `check` region.
fn python_snippet(spec: &str, law: &Interpreter) -> String {
    let (target, start) = law.check().map_or(([0.0; 3], [1.0; 3]), |(target, boxes)| {
        let middle = boxes
            .first()
            .map_or([1.0; 3], |ranges| ranges.map(|(lo, hi)| 0.5 * (lo + hi)));
        (target, middle)
    });
    // a JSON string is a Python string literal
    let quoted = serde_json::to_string(spec).unwrap_or_default();
    format!(
        "import polar_controller as pc\n\n\
         SPEC = {quoted}\n\n\
         system = pc.System.from_spec(SPEC, {target:?})\n\
         run = system.simulate({start:?})\n\
         print(run.summary)\n"
    )
}
