//! The parking comparison's robustness study, one seeded run at a time, so that a
//! scheduler of the caller's choice (dask, a process pool) can spread the runs; the
//! runs, the seeds and the statistics are the Rust CLI's (`polar park --robustness`).

use controller_core::Readable;
use polar_park::steering::{
    robustness_table, Case, Law, LawGains, Manoeuvre, Outcome, Perturbation, Robustness,
    VelocityLimits, MANOEUVRES, MAX_RUNS, MAX_STEPS, STEP,
};
use polar_park::unicycle::Pose;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::{args, errors};

/// A pose as (x, y, θ).
type Triple = (f64, f64, f64);

/// Every law's key and name, in the table's order.
#[pyfunction]
#[pyo3(name = "_park_laws")]
pub(crate) fn laws() -> Vec<(&'static str, &'static str)> {
    Law::ALL.iter().map(|law| (law.key(), law.name())).collect()
}

/// Every perturbation's key, in the table's order.
#[pyfunction]
#[pyo3(name = "_park_perturbations")]
pub(crate) fn perturbations() -> Vec<String> {
    Perturbation::ALL.iter().map(Perturbation::key).collect()
}

/// The comparison's manoeuvres, as (start, goal) poses.
#[pyfunction]
#[pyo3(name = "_park_manoeuvres")]
pub(crate) fn manoeuvres() -> Vec<(Triple, Triple)> {
    let triple = |p: Pose| (p.x, p.y, p.theta);
    MANOEUVRES
        .iter()
        .map(|m| (triple(m.from), triple(m.to)))
        .collect()
}

/// The law's untuned gains, by name.
#[pyfunction]
#[pyo3(name = "_park_untuned_gains")]
pub(crate) fn untuned_gains<'py>(
    py: Python<'py>,
    law: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let law = law_of(law)?;
    let dict = PyDict::new(py);
    for (name, value) in law.untuned_gains().named() {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

/// The perturbation's key as the study writes it (`gain-1.0` is `gain-1`).
#[pyfunction]
#[pyo3(name = "_park_perturbation_key")]
pub(crate) fn perturbation_key(perturbation: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(perturbation_of(perturbation)?.key())
}

/// The seeds of a study of `runs` runs under `perturbation`: 0 … runs − 1, or 0 alone for
/// a gain error, which no seed changes.
#[pyfunction]
#[pyo3(name = "_park_seeds")]
pub(crate) fn seeds(perturbation: &Bound<'_, PyAny>, runs: &Bound<'_, PyAny>) -> PyResult<u64> {
    let perturbation = perturbation_of(perturbation)?;
    let runs = whole(runs, "runs")?;
    match usize::try_from(runs) {
        Ok(runs @ 1..=MAX_RUNS) => Ok(perturbation.seeds(runs).end),
        _ => Err(PyValueError::new_err(format!(
            "runs must be from 1 to {MAX_RUNS}, got {runs}"
        ))),
    }
}

/// One seeded run: `law` at `gains` (its untuned gains, with the ones given replaced)
/// from `start` to `goal` under `perturbation` within `limits` for `horizon` seconds, as
/// (its time to stay within 0.01 of the goal or None, its path length).
#[pyfunction]
#[pyo3(
    name = "_park_outcome",
    signature = (law, start, goal, perturbation, seed, gains, horizon, limits)
)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn outcome(
    py: Python<'_>,
    law: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    perturbation: &Bound<'_, PyAny>,
    seed: &Bound<'_, PyAny>,
    gains: Option<&Bound<'_, PyAny>>,
    horizon: &Bound<'_, PyAny>,
    limits: &Bound<'_, PyAny>,
) -> PyResult<(Option<f64>, Option<f64>)> {
    let law = law_of(law)?;
    let manoeuvre = Manoeuvre {
        from: pose(start, "start")?,
        to: pose(goal, "goal")?,
    };
    let perturbation = perturbation_of(perturbation)?;
    let seed = whole(seed, "seed")?;
    let gains = named_gains(law, gains)?;
    let horizon = args::real(horizon, "horizon")?;
    if !(horizon.is_finite() && horizon > 0.0 && horizon / STEP <= MAX_STEPS) {
        return Err(PyValueError::new_err(format!(
            "horizon must be positive and at most {} s, got {}",
            MAX_STEPS * STEP,
            Readable(horizon)
        )));
    }
    let [v, omega] = args::numbers::<2>(limits, "limits")?;
    let limits =
        VelocityLimits::new(v, omega).map_err(|e| errors::config(format!("limits: {e}")))?;
    let Outcome { time, path } =
        py.detach(|| Outcome::of(law, &gains, &manoeuvre, perturbation, seed, horizon, limits));
    Ok((time, path))
}

/// The statistics of a study's runs, as `polar park --robustness` reports them: runs,
/// success rate, the median and 95th-percentile time (nearest rank) and the median path
/// of the successful runs (None when none succeeded).
#[pyfunction]
#[pyo3(name = "_park_summary")]
pub(crate) fn summary<'py>(
    py: Python<'py>,
    outcomes: Vec<RunPair>,
) -> PyResult<Bound<'py, PyDict>> {
    let study = checked(outcomes)?;
    let percentiles = study.time_percentiles();
    let dict = PyDict::new(py);
    dict.set_item("runs", study.runs())?;
    dict.set_item("success_rate", study.success_rate())?;
    dict.set_item("median_time", percentiles.map(|p| p.0))?;
    dict.set_item("p95_time", percentiles.map(|p| p.1))?;
    dict.set_item("path", study.median_path())?;
    Ok(dict)
}

/// The study's table as `polar park --robustness` prints it: one row per law and
/// perturbation, the runs of every manoeuvre pooled. Each case is (law, start, goal,
/// perturbation, outcomes).
#[pyfunction]
#[pyo3(name = "_park_table")]
pub(crate) fn table(cases: Vec<Bound<'_, PyAny>>) -> PyResult<String> {
    let mut study: Vec<Case> = Vec::with_capacity(cases.len());
    for case in cases {
        let (law, start, goal, perturbation, outcomes): StudyCase<'_> = case.extract()?;
        study.push((
            law_of(&law)?,
            Manoeuvre {
                from: pose(&start, "start")?,
                to: pose(&goal, "goal")?,
            },
            perturbation_of(&perturbation)?,
            checked(outcomes)?,
        ));
    }
    Ok(robustness_table(&study))
}

/// One run as Python gives it: (time or None, path or None).
type RunPair = (Option<f64>, Option<f64>);

/// One case of a study as Python gives it.
type StudyCase<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Vec<RunPair>,
);

/// Runs that can be outcomes: at least one; each time (if any) finite and not negative,
/// each path (if any) the same, and a success with a path.
fn checked(outcomes: Vec<RunPair>) -> PyResult<Robustness> {
    if outcomes.is_empty() {
        return Err(PyValueError::new_err("outcomes must hold at least one run"));
    }
    let length = |value: Option<f64>| value.is_none_or(|v| v.is_finite() && v >= 0.0);
    let mut study = Robustness::default();
    for (time, path) in outcomes {
        if !(length(time) && length(path)) || (time.is_some() && path.is_none()) {
            return Err(PyValueError::new_err(format!(
                "outcomes must be (time, path) pairs of finite, non-negative numbers or \
                 None (a success with a path), got ({time:?}, {path:?})"
            )));
        }
        study.outcomes.push(Outcome { time, path });
    }
    Ok(study)
}

/// A whole number ≥ 0 below 2⁶⁴ that must be given: None is a `TypeError`.
fn whole(value: &Bound<'_, PyAny>, name: &str) -> PyResult<u64> {
    args::seed(Some(value), name)?
        .ok_or_else(|| PyTypeError::new_err(format!("{name} must be an integer, got NoneType")))
}

/// The law of key `value`.
fn law_of(value: &Bound<'_, PyAny>) -> PyResult<Law> {
    let key = args::text(value, "law")?;
    Law::from_key(&key).ok_or_else(|| {
        let keys: Vec<&str> = Law::ALL.iter().map(|law| law.key()).collect();
        PyValueError::new_err(format!(
            "law must be one of {}, got {key:?}",
            keys.join(", ")
        ))
    })
}

/// The perturbation of key `value`.
fn perturbation_of(value: &Bound<'_, PyAny>) -> PyResult<Perturbation> {
    let key = args::text(value, "perturbation")?;
    Perturbation::from_key(&key).ok_or_else(|| {
        PyValueError::new_err(format!(
            "perturbation must be one of {} (or gain-F for any positive F), got {key:?}",
            perturbations().join(", ")
        ))
    })
}

/// (x, y, θ) as a pose.
fn pose(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Pose> {
    let [x, y, theta] = args::numbers::<3>(value, name)?;
    if !(x.is_finite() && y.is_finite() && theta.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name} must be finite, got ({}, {}, {})",
            Readable(x),
            Readable(y),
            Readable(theta)
        )));
    }
    Ok(Pose { x, y, theta })
}

/// The law's untuned gains with those of the dict `gains` (name → number) replaced.
fn named_gains(law: Law, gains: Option<&Bound<'_, PyAny>>) -> PyResult<LawGains> {
    let untuned = law.untuned_gains();
    let Some(gains) = gains.filter(|g| !g.is_none()) else {
        return Ok(untuned);
    };
    let dict = gains
        .cast::<PyDict>()
        .map_err(|_| PyTypeError::new_err("gains must be a dict of name → number"))?;
    let mut named = Vec::with_capacity(dict.len());
    for (name, value) in dict.iter() {
        named.push((args::text(&name, "gains")?, args::real(&value, "gains")?));
    }
    untuned
        .with_named(named.iter().map(|(name, value)| (name.as_str(), *value)))
        .map_err(|e| errors::config(format!("gains: {e}")))
}
