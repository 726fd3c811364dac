//! Sampled-data control of Sim A1 and B1: ‖x(15)‖ against the zero-order hold's period
//! T, and the longest period at which each still reaches ‖x‖ < 1e-3 by 15 s — is below
//! it at 15 s, not only dipping below on the way (the table and figure of
//! docs/sampled.md).
//!
//! Each run is the paper's (gains, ξ(0), ξd, 15 s) sampled every T, integrated by RK4 at
//! the longest step up to 1 ms that divides T, in the error coordinates x (at ‖x‖ ≈ 1e-6
//! the storage of ξ would round x by more than the 1e-5 these numbers are good to).
//!
//! # Example
//!
//! ```
//! use polar::experiments::SystemKind;
//! use polar::sampled::{run, GOAL};
//!
//! let sampled = run(SystemKind::A, 0.01)?;
//! assert!(sampled.first_time_below_goal.is_some_and(|t| t < 15.0));
//! assert!(sampled.reaches_goal());
//! # Ok::<(), controller_core::ConfigError>(())
//! ```

use controller_core::simulate::{Coordinates, Hold, Sample};
use controller_core::ConfigError;

use crate::experiments::{Experiment, Simulation, SystemKind, XI0_OMEGA};

/// The level ‖x‖ must fall below.
pub const GOAL: f64 = 1e-3;

/// The horizon, s: the paper's.
pub const HORIZON: f64 = 15.0;

/// The bisection's relative width when locating the longest period that reaches [`GOAL`].
const PERIOD_TOLERANCE: f64 = 1e-3;

/// One sampled run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SampledRun {
    /// The system.
    pub system: SystemKind,
    /// The period T, s.
    pub period: f64,
    /// ‖x(15)‖, or null if the run stopped before.
    pub norm_x_at_horizon: Option<f64>,
    /// The first time ‖x‖ < [`GOAL`], located inside its step (null if never).
    pub first_time_below_goal: Option<f64>,
    /// Why the run stopped early, if it did.
    pub stopped: Option<String>,
}

impl SampledRun {
    /// Whether ‖x(15)‖ < [`GOAL`].
    pub fn reaches_goal(&self) -> bool {
        self.norm_x_at_horizon.is_some_and(|norm| norm < GOAL)
    }
}

/// Sim A1 or B1 sampled every `period` seconds.
///
/// # Errors
///
/// [`ConfigError::SamplePeriod`] if the period is not positive and finite.
pub fn run(system: SystemKind, period: f64) -> Result<SampledRun, ConfigError> {
    let experiment = Experiment::paper("sampled", "", system, XI0_OMEGA).simulated(Simulation {
        hold: Some(Hold::new(period)?),
        coordinates: Coordinates::Error,
        horizon: HORIZON,
        ..Simulation::paper(XI0_OMEGA)
    });
    let trajectory = experiment.run()?;
    let at_horizon = trajectory.last().filter(|s| s.t == HORIZON);
    Ok(SampledRun {
        system,
        period,
        norm_x_at_horizon: at_horizon.map(Sample::error_norm),
        first_time_below_goal: trajectory.first_time_below(GOAL),
        stopped: trajectory.stopped.map(|e| e.to_string()),
    })
}

/// `count` periods spaced evenly in log T from 1 ms to 0.5 s.
pub fn periods(count: usize) -> Vec<f64> {
    let (lo, hi) = (1e-3f64.ln(), 0.5f64.ln());
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|i| (lo + (hi - lo) * i as f64 / last).exp())
        .collect()
}

/// The longest period at which `system` reaches [`GOAL`], located between the longest of
/// `runs` (its own, in increasing T) that reaches it with every shorter one, and the
/// next, by bisection to 0.1 %; `None` if the first does not reach it.
///
/// # Errors
///
/// As [`run`].
pub fn longest_period(system: SystemKind, runs: &[SampledRun]) -> Result<Option<f64>, ConfigError> {
    let reaching = runs.iter().take_while(|r| r.reaches_goal()).count();
    let (Some(last), next) = (
        reaching.checked_sub(1).map(|i| &runs[i]),
        runs.get(reaching),
    ) else {
        return Ok(None);
    };
    let Some(next) = next else {
        return Ok(Some(last.period));
    };
    let (mut lo, mut hi) = (last.period, next.period);
    while hi - lo > PERIOD_TOLERANCE * lo {
        let mid = (lo * hi).sqrt();
        if run(system, mid)?.reaches_goal() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(lo))
}

/// The sweep as a Markdown table: one row per period, a column pair per system.
pub fn markdown(a: &[SampledRun], b: &[SampledRun]) -> String {
    let mut text = String::from(
        "| T [s] | A1: ‖x(15)‖ | A1: t(‖x‖ < 1e-3) | B1: ‖x(15)‖ | B1: t(‖x‖ < 1e-3) |\n\
         |---|---|---|---|---|\n",
    );
    for (run_a, run_b) in a.iter().zip(b) {
        text += &format!(
            "| {:.4} | {} | {} | {} | {} |\n",
            run_a.period,
            norm(run_a),
            time(run_a),
            norm(run_b),
            time(run_b)
        );
    }
    text
}

fn norm(run: &SampledRun) -> String {
    match (run.norm_x_at_horizon, &run.stopped) {
        (Some(norm), _) => format!("{norm:.3e}"),
        (None, Some(_)) => "stopped".to_owned(),
        (None, None) => "—".to_owned(),
    }
}

fn time(run: &SampledRun) -> String {
    run.first_time_below_goal
        .map_or("—".to_owned(), |t| format!("{t:.3} s"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn periods_span_a_millisecond_to_half_a_second() {
        let periods = periods(5);
        assert_eq!(periods.len(), 5);
        assert_relative_eq!(periods[0], 1e-3, max_relative = 1e-12);
        assert_relative_eq!(periods[4], 0.5, max_relative = 1e-12);
        assert_relative_eq!(periods[2], (1e-3f64 * 0.5).sqrt(), max_relative = 1e-12);
    }

    #[test]
    fn a_bad_period_is_an_error() {
        assert!(matches!(
            run(SystemKind::A, -1.0),
            Err(ConfigError::SamplePeriod { period }) if period == -1.0
        ));
    }
}
