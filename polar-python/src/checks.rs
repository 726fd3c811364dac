//! `System.check`: the assumption checks of the generated tests, as a list of dicts.

use controller_core::conditions::{self, Condition, Report, Violation};
use controller_core::Gains;
use controller_runtime::declared;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use systems::{SystemA, SystemB};

use crate::controller::Controller;
use crate::errors;

/// Every condition checked on the declaration's `check` block, one dict each.
pub(crate) fn check<'py>(
    py: Python<'py>,
    controller: &Controller,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let outcomes: Vec<declared::Outcome> = match controller {
        Controller::A(_) => {
            let system =
                SystemA::new(SystemA::CHECK_TARGET, Gains::PAPER).map_err(errors::config)?;
            py.detach(|| {
                run_all(
                    &system,
                    &SystemA::CHECK_REGIONS.map(conditions::Region::new),
                )
            })
        }
        Controller::B(_) => {
            let system =
                SystemB::new(SystemB::CHECK_TARGET, Gains::PAPER).map_err(errors::config)?;
            py.detach(|| {
                run_all(
                    &system,
                    &SystemB::CHECK_REGIONS.map(conditions::Region::new),
                )
            })
        }
        Controller::Declared { text, .. } => {
            let law = declared::parse(text, "<spec>")
                .map_err(|e| errors::DeclarationError::new_err(e.to_string()))?;
            py.detach(|| declared::check(law))
                .map_err(|e| errors::DeclarationError::new_err(e.to_string()))?
        }
    };
    outcomes
        .iter()
        .map(|(condition, outcome)| outcome_dict(py, *condition, outcome))
        .collect()
}

fn run_all<S: controller_core::Enclosed>(
    system: &S,
    regions: &[conditions::Region],
) -> Vec<declared::Outcome> {
    Condition::ALL
        .iter()
        .copied()
        .map(|condition| {
            (
                condition,
                conditions::run_certified(condition, system, regions),
            )
        })
        .collect()
}

/// `{"test", "assumption", "passed", "message", "reports"}`: the generated test's name,
/// the assumption or equation, whether it holds, the violation's message (or the reports
/// as text), and per region the samples, the skipped ones and the bounds observed.
fn outcome_dict<'py>(
    py: Python<'py>,
    condition: Condition,
    outcome: &Result<Vec<Report>, Violation>,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("test", condition.test_name())?;
    match outcome {
        Ok(reports) => {
            let assumption = reports.first().map_or("", |r| r.assumption);
            dict.set_item("assumption", assumption)?;
            dict.set_item("passed", true)?;
            let text: Vec<String> = reports.iter().map(ToString::to_string).collect();
            dict.set_item("message", text.join("; "))?;
            let reports: Vec<Bound<'py, PyDict>> = reports
                .iter()
                .enumerate()
                .map(|(region, report)| report_dict(py, region, report))
                .collect::<PyResult<_>>()?;
            dict.set_item("reports", reports)?;
        }
        Err(violation) => {
            dict.set_item("assumption", violation.assumption)?;
            dict.set_item("passed", false)?;
            dict.set_item("message", violation.to_string())?;
            dict.set_item("reports", Vec::<Bound<'py, PyDict>>::new())?;
        }
    }
    Ok(dict)
}

fn report_dict<'py>(
    py: Python<'py>,
    region: usize,
    report: &Report,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("region", region)?;
    dict.set_item("samples", report.samples)?;
    dict.set_item("skipped", report.skipped)?;
    // proved on the whole set by interval enclosures; `samples` then counts its boxes
    dict.set_item("proved", report.proved)?;
    let bounds = PyDict::new(py);
    for bound in &report.bounds {
        bounds.set_item(bound.name, bound.value)?;
    }
    dict.set_item("bounds", bounds)?;
    Ok(dict)
}
