//! `System.simulate`: the closed loop run as `polar simulate` runs it, and its
//! `Trajectory` of numpy arrays with the same summary as `polar simulate --json`.

use controller_core::hybrid::Mode;
use controller_core::{ControlledSystem, PolarSystem};
use controller_runtime::declared::Declared;
use controller_runtime::experiments::{Experiment, Simulation, SystemKind};
use controller_runtime::settings::RunSettings;
use controller_runtime::start;
use controller_runtime::summary::{summarize, summarize_run, Label, RunSummary};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::controller::Controller;
use crate::errors;

/// Simulates `controller`'s closed loop as `settings` say, the GIL released while it runs.
pub(crate) fn simulate(
    py: Python<'_>,
    controller: &Controller,
    settings: &RunSettings,
) -> PyResult<Trajectory> {
    let simulation = settings.simulation().map_err(errors::config)?;
    let (summary, trajectory) = match controller {
        Controller::A(system) => run_paper(py, SystemKind::A, system, simulation)?,
        Controller::B(system) => run_paper(py, SystemKind::B, system, simulation)?,
        Controller::Declared { system, .. } => {
            let system: &Declared = system;
            start::check(system, &simulation).map_err(errors::start)?;
            let trajectory = py.detach(|| simulation.run(system));
            let label = Label {
                name: "simulate",
                system: system.name(),
                target: system.target(),
                gains: system.gains(),
            };
            let summary = summarize_run(&label, &simulation, system.omega(), &trajectory);
            (summary, trajectory)
        }
    };
    Trajectory::new(py, &summary, &trajectory)
}

/// A run of System A or B, named and checked as `polar simulate --system` runs it.
fn run_paper<S: PolarSystem + Sync>(
    py: Python<'_>,
    kind: SystemKind,
    system: &S,
    simulation: Simulation,
) -> PyResult<(RunSummary, controller_core::simulate::Trajectory)> {
    let experiment = Experiment {
        target: system.target(),
        gains: system.gains(),
        ..Experiment::paper("simulate", "", kind, simulation.xi0).simulated(simulation)
    };
    start::check_experiment(&experiment).map_err(errors::start)?;
    let trajectory = py.detach(|| simulation.run(system));
    Ok((
        summarize(&experiment, system.omega(), &trajectory),
        trajectory,
    ))
}

/// A simulated run: the recorded samples as numpy arrays, one row per sample, and the
/// numbers `polar simulate --json` reports as `summary`.
#[pyclass(frozen, module = "polar_controller")]
pub(crate) struct Trajectory {
    /// Time, s: (N,).
    #[pyo3(get)]
    t: Py<PyArray1<f64>>,
    /// The state ξ: (N, 3).
    #[pyo3(get)]
    xi: Py<PyArray2<f64>>,
    /// The error x = ξ − ξd: (N, 3).
    #[pyo3(get)]
    x: Py<PyArray2<f64>>,
    /// The control (u1, u2) applied: (N, 2).
    #[pyo3(get)]
    u: Py<PyArray2<f64>>,
    /// α = arg x*: (N,).
    #[pyo3(get)]
    alpha: Py<PyArray1<f64>>,
    /// β = arg g*2: (N,).
    #[pyo3(get)]
    beta: Py<PyArray1<f64>>,
    /// ρα = ‖x*‖: (N,).
    #[pyo3(get)]
    rho_alpha: Py<PyArray1<f64>>,
    /// The law applied: `"polar"` or `"local"` (the hybrid law's dead zone): (N,) str.
    #[pyo3(get)]
    mode: Py<PyAny>,
    /// The summary, a dict with the keys and numbers of `polar simulate --json`'s.
    #[pyo3(get)]
    summary: Py<PyAny>,
    /// Why the run stopped before its horizon, or None.
    #[pyo3(get)]
    stopped: Option<String>,
    /// Integration steps taken.
    #[pyo3(get)]
    steps: usize,
    samples: usize,
    end: f64,
}

impl Trajectory {
    fn new(
        py: Python<'_>,
        summary: &RunSummary,
        run: &controller_core::simulate::Trajectory,
    ) -> PyResult<Self> {
        let samples = &run.samples;
        let column = |f: &dyn Fn(&controller_core::simulate::Sample) -> f64| {
            PyArray1::from_vec(py, samples.iter().map(f).collect()).unbind()
        };
        let matrix = |width: usize, f: &dyn Fn(&controller_core::simulate::Sample) -> Vec<f64>| {
            let flat: Vec<f64> = samples.iter().flat_map(f).collect();
            Array2::from_shape_vec((samples.len(), width), flat)
                .map(|array| array.into_pyarray(py).unbind())
                .map_err(|e| PyValueError::new_err(e.to_string()))
        };
        let modes: Vec<&str> = samples
            .iter()
            .map(|s| match s.mode {
                Some(Mode::Local) => "local",
                Some(Mode::Polar) | None => "polar",
            })
            .collect();
        let numpy = py.import("numpy")?;
        let mode = numpy
            .call_method1("array", (PyList::new(py, modes)?, "<U5"))?
            .unbind();
        let json =
            serde_json::to_string(summary).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let summary = py.import("json")?.call_method1("loads", (json,))?.unbind();
        Ok(Trajectory {
            t: column(&|s| s.t),
            xi: matrix(3, &|s| s.xi.to_vec())?,
            x: matrix(3, &|s| s.x.to_vec())?,
            u: matrix(2, &|s| vec![s.control.u1, s.control.u2])?,
            alpha: column(&|s| s.alpha),
            beta: column(&|s| s.beta),
            rho_alpha: column(&|s| s.rho_alpha),
            mode,
            summary,
            stopped: run.stopped.map(|e| e.to_string()),
            steps: run.steps,
            samples: samples.len(),
            end: samples.last().map_or(0.0, |s| s.t),
        })
    }
}

#[pymethods]
impl Trajectory {
    /// The number of samples.
    fn __len__(&self) -> usize {
        self.samples
    }

    fn __repr__(&self) -> String {
        let stopped = self
            .stopped
            .as_ref()
            .map_or(String::new(), |why| format!(", stopped: {why}"));
        format!(
            "Trajectory({} samples to t = {} s{stopped})",
            self.samples, self.end
        )
    }
}
