//! `System`: a controller of System A, System B or a declaration read at run time, and
//! the law (27), (31) evaluated for one state or an array of them.

use controller_core::simulate::Coordinates;
use controller_core::{ControlError, ControlledSystem, Gains, PolarSystem};
use controller_runtime::declared::{self, Declared};
use controller_runtime::settings::{Method, RunSettings};
use controller_runtime::BuildError;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::arrays::{self, vector3};
use crate::controller::{gains, with_system, Controller};
use crate::{args, errors};

/// A controller of a three-state, two-input driftless system by the polar law
/// (27), (31): System A, System B, or a declaration read with `System.from_spec`.
#[pyclass(subclass, frozen, module = "polar_controller")]
pub(crate) struct System {
    pub(crate) controller: Controller,
}

/// System A of the paper (eq. 52, the chained form; γ = tan β − tan α on Ω = (−π/2, π/2)).
#[pyclass(name = "SystemA", extends = System, frozen, module = "polar_controller")]
pub(crate) struct PySystemA;

/// System B of the paper (eq. 53, g2 = [0, 1, ξ1²]; γ = cot 2β − cot 2α on Ω = (0, π/2)).
#[pyclass(name = "SystemB", extends = System, frozen, module = "polar_controller")]
pub(crate) struct PySystemB;

/// An angle that is a number, else a `ControlError` naming it.
fn finite_angle(angle: f64, name: &str) -> PyResult<f64> {
    if angle.is_finite() {
        Ok(angle)
    } else {
        Err(errors::ControlError::new_err(format!(
            "{name} must be finite, got {angle}"
        )))
    }
}

/// `simulate`'s `hybrid`: the dead zone ε of the bare switch, or a band (eps_in, eps_out).
fn hybrid_switch(value: Option<&Bound<'_, PyAny>>) -> PyResult<(Option<f64>, Option<f64>)> {
    match value {
        None => Ok((None, None)),
        Some(value) if value.is_none() => Ok((None, None)),
        Some(value)
            if value.hasattr("__len__")? && !value.is_instance_of::<pyo3::types::PyString>() =>
        {
            let [eps_in, eps_out] = args::numbers::<2>(value, "hybrid")?;
            if !(eps_in.is_finite() && eps_in > 0.0 && eps_in <= eps_out && eps_out.is_finite()) {
                return Err(errors::config(format!(
                    "hybrid must be a band (eps_in, eps_out) with 0 < eps_in ≤ eps_out, both \
                     finite; got ({eps_in}, {eps_out})"
                )));
            }
            Ok((Some(eps_in), Some(eps_out)))
        }
        Some(value) => Ok((Some(args::real(value, "hybrid")?), None)),
    }
}

/// `control_batch`'s answer: U (N, 2) and ok (N,).
type Batch<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>);

/// The `#[new]` of a paper's system: `$py` a subclass of [`System`] for `$system`.
macro_rules! paper_system {
    ($py:ident, $system:ident, $variant:ident) => {
        #[pymethods]
        impl $py {
            #[new]
            #[pyo3(signature = (target, k1 = None, k2 = None, m = None, c = None))]
            fn new(
                target: &Bound<'_, PyAny>,
                k1: Option<&Bound<'_, PyAny>>,
                k2: Option<&Bound<'_, PyAny>>,
                m: Option<&Bound<'_, PyAny>>,
                c: Option<&Bound<'_, PyAny>>,
            ) -> PyResult<PyClassInitializer<Self>> {
                let target = vector3(target, "target")?;
                let system =
                    systems::$system::new(target, gains(k1, k2, m, c)?).map_err(errors::config)?;
                let base = System {
                    controller: Controller::$variant(system),
                };
                Ok(PyClassInitializer::from(base).add_subclass($py))
            }
        }
    };
}

paper_system!(PySystemA, SystemA, A);
paper_system!(PySystemB, SystemB, B);

/// The law at every row of `states`, into `u` (two per row) and `ok`; a row where the
/// controller is not defined is NaN in `u` and false in `ok`.
fn control_rows<S: ControlledSystem>(
    system: &S,
    states: numpy::ndarray::ArrayView2<'_, f64>,
    u: &mut [f64],
    ok: &mut [bool],
) {
    let write = |xi: [f64; 3], u: &mut [f64], ok: &mut bool| match system.control(&xi) {
        Ok(control) => {
            u[0] = control.u1;
            u[1] = control.u2;
            *ok = true;
        }
        Err(_) => {
            u[0] = f64::NAN;
            u[1] = f64::NAN;
            *ok = false;
        }
    };
    let outputs = u.chunks_exact_mut(2).zip(ok);
    match states.as_slice() {
        // C-contiguous, the common case: rows as plain triples
        Some(flat) => {
            for (xi, (u, ok)) in flat.chunks_exact(3).zip(outputs) {
                write([xi[0], xi[1], xi[2]], u, ok);
            }
        }
        None => {
            for (row, (u, ok)) in states.rows().into_iter().zip(outputs) {
                write([row[0], row[1], row[2]], u, ok);
            }
        }
    }
}

impl System {
    fn gains(&self) -> Gains {
        with_system!(&self.controller, system => system.gains())
    }

    fn target(&self) -> [f64; 3] {
        with_system!(&self.controller, system => system.target())
    }

    fn control_at(&self, xi: &[f64; 3]) -> Result<controller_core::Control, ControlError> {
        with_system!(&self.controller, system => system.control(xi))
    }
}

#[pymethods]
impl System {
    /// A system declared at run time: `text` is the body of a `polar_controller!` block
    /// (as in polar/specs/*.polar), its law derived now and interpreted; `params` the
    /// values of the parameters it declares, by name.
    #[staticmethod]
    #[pyo3(signature = (text, target, k1 = None, k2 = None, m = None, c = None, params = None))]
    fn from_spec(
        text: &Bound<'_, PyAny>,
        target: &Bound<'_, PyAny>,
        k1: Option<&Bound<'_, PyAny>>,
        k2: Option<&Bound<'_, PyAny>>,
        m: Option<&Bound<'_, PyAny>>,
        c: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<System> {
        let text = args::text(text, "text")?;
        let target = vector3(target, "target")?;
        let gains = gains(k1, k2, m, c)?;
        let params = match params {
            Some(params) if !params.is_none() => {
                let dict = params.cast::<PyDict>().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "params must be a dict of numbers by name, got {}",
                        params
                            .get_type()
                            .name()
                            .map_or_else(|_| "an object".to_owned(), |n| n.to_string())
                    ))
                })?;
                param_values(dict)?
            }
            _ => Vec::new(),
        };
        let system = declare(&text, target, gains, &params)?;
        let text = text.as_str();
        Ok(System {
            controller: Controller::Declared {
                system: Box::new(system),
                text: text.to_owned(),
                params,
            },
        })
    }

    /// The control (u1, u2) at the state `xi` (three numbers), by (27) and (31).
    ///
    /// Raises `ControlError`, with the reason, where the law is not defined.
    fn control(&self, xi: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
        let xi = vector3(xi, "xi")?;
        let control = self.control_at(&xi).map_err(errors::control)?;
        Ok((control.u1, control.u2))
    }

    /// The control at the error x = ξ − ξd, computed from x itself (no precision lost
    /// to the subtraction near the target).
    fn control_from_error(&self, x: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
        let x = vector3(x, "x")?;
        let control = with_system!(&self.controller, system => system.control_from_error(&x))
            .map_err(errors::control)?;
        Ok((control.u1, control.u2))
    }

    /// The control at every row of the (N, 3) array `states`, in one call with the GIL
    /// released: `(U, ok)`, U an (N, 2) float64 array, ok an (N,) bool array, the rows of
    /// U NaN where ok is false (where `control` would raise).
    fn control_batch<'py>(
        &self,
        py: Python<'py>,
        states: &Bound<'py, PyAny>,
    ) -> PyResult<Batch<'py>> {
        let states = arrays::states(states, "states")?;
        let view = states.as_array();
        let rows = view.nrows();
        let controller = &self.controller;
        let (u, ok) = py.detach(|| {
            let mut u = vec![0.0; 2 * rows];
            let mut ok = vec![false; rows];
            with_system!(controller, system => control_rows(system, view, &mut u, &mut ok));
            (u, ok)
        });
        let u = Array2::from_shape_vec((rows, 2), u)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok((u.into_pyarray(py), PyArray1::from_vec(py, ok)))
    }

    /// The polar coordinates at `xi`: ρα, α (eq. 7), ρβ, β (eq. 10), as a dict.
    ///
    /// Raises `ControlError` where they are undefined: a non-finite state, ρα = 0 (α has
    /// no value) or ρβ = 0 (β has none).
    fn polar<'py>(&self, py: Python<'py>, xi: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        let xi = vector3(xi, "xi")?;
        controller_core::feasibility::state(&xi).map_err(errors::control)?;
        let polar = with_system!(&self.controller, system => system.polar(&xi));
        if polar.rho_alpha == 0.0 {
            return Err(errors::control(ControlError::RhoAlphaZero));
        }
        if polar.rho_beta == 0.0 || !polar.rho_beta.is_finite() || !polar.beta.is_finite() {
            return Err(errors::ControlError::new_err(format!(
                "xi: ρβ = ‖g*2‖ = {}: β = arg g*2 is undefined here",
                controller_core::Readable(polar.rho_beta)
            )));
        }
        let dict = PyDict::new(py);
        dict.set_item("rho_alpha", polar.rho_alpha)?;
        dict.set_item("alpha", polar.alpha)?;
        dict.set_item("rho_beta", polar.rho_beta)?;
        dict.set_item("beta", polar.beta)?;
        Ok(dict)
    }

    /// γ(α, β) (the declared function, eq. 11).
    ///
    /// Raises `ControlError` where it is undefined (a non-finite angle, or γ not finite
    /// there, as tan at ±π/2).
    fn gamma(&self, alpha: &Bound<'_, PyAny>, beta: &Bound<'_, PyAny>) -> PyResult<f64> {
        let alpha = finite_angle(args::real(alpha, "alpha")?, "alpha")?;
        let beta = finite_angle(args::real(beta, "beta")?, "beta")?;
        let gamma = with_system!(&self.controller, system => system.design(alpha, beta).gamma);
        if gamma.is_finite() {
            Ok(gamma)
        } else {
            Err(errors::ControlError::new_err(format!(
                "alpha, beta: γ({alpha}, {beta}) = {gamma} is not finite: γ is undefined there"
            )))
        }
    }

    /// The system's name: `SystemA`, `SystemB`, or the declared struct's.
    #[getter]
    fn name(&self) -> String {
        with_system!(&self.controller, system => system.name().to_owned())
    }

    /// The target ξd, as a float64 array.
    #[getter(target)]
    fn target_array<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.target())
    }

    /// The gains as a dict: k1, k2, m, c.
    #[getter(gains)]
    fn gains_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let gains = self.gains();
        let dict = PyDict::new(py);
        dict.set_item("k1", gains.k1)?;
        dict.set_item("k2", gains.k2)?;
        dict.set_item("m", gains.m)?;
        dict.set_item("c", gains.c)?;
        Ok(dict)
    }

    /// The design arc Ω of β, `(lo, hi)`, rad.
    #[getter]
    fn omega(&self) -> (f64, f64) {
        let omega = with_system!(&self.controller, system => system.omega());
        (omega.lo, omega.hi)
    }

    /// β0 = arg g*2(ξd), the angle β converges to.
    #[getter]
    fn beta0(&self) -> f64 {
        with_system!(&self.controller, system => system.beta0())
    }

    /// The declaration's parameter values, by name (empty for System A and B).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        if let Controller::Declared { params, .. } = &self.controller {
            for (name, value) in params {
                dict.set_item(name, value)?;
            }
        }
        Ok(dict)
    }

    /// Simulates the closed loop from `xi0` for `horizon` seconds, as `polar simulate`
    /// does and with its defaults, the GIL released while it runs: a `Trajectory` with a
    /// sample every `every` seconds.
    ///
    /// `hybrid`: ε (or a band `(eps_in, eps_out)`) of the hybrid law (49), or None for
    /// the original law; `coordinates`: `"error"` integrates the error x, kept to full
    /// relative precision, `"original"` integrates ξ (the paper's runs); `integrator`:
    /// `"rk4"` at step `dt` or `"dopri"` (Dormand–Prince 5(4) at `rtol`, `atol`).
    /// Keywords only: `limits=(L1, L2)` scales the control into |u1| ≤ L1, |u2| ≤ L2;
    /// `sample_period=T` holds it through a zero-order hold; `noise=SIGMA`, `seed=N` adds
    /// seeded white noise to the state the controller measures; `max_steps`,
    /// `max_samples` bound the work (3e7 steps, 2e6 samples).
    ///
    /// Raises `ControlError` if the controller is not defined at `xi0`; `ConfigError` (a
    /// `ValueError`) or `TypeError` for a setting out of range, the message starting with
    /// its name. A run that stops early (the law undefined on the way) returns what it
    /// recorded, with the reason in `stopped`.
    #[pyo3(signature = (
        xi0, horizon = None, dt = None, every = None, hybrid = None, coordinates = None,
        integrator = None, *, rtol = None, atol = None, hysteresis = None, limits = None,
        sample_period = None, noise = None, seed = None, max_steps = None, max_samples = None,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        py: Python<'_>,
        xi0: &Bound<'_, PyAny>,
        horizon: Option<&Bound<'_, PyAny>>,
        dt: Option<&Bound<'_, PyAny>>,
        every: Option<&Bound<'_, PyAny>>,
        hybrid: Option<&Bound<'_, PyAny>>,
        coordinates: Option<&Bound<'_, PyAny>>,
        integrator: Option<&Bound<'_, PyAny>>,
        rtol: Option<&Bound<'_, PyAny>>,
        atol: Option<&Bound<'_, PyAny>>,
        hysteresis: Option<&Bound<'_, PyAny>>,
        limits: Option<&Bound<'_, PyAny>>,
        sample_period: Option<&Bound<'_, PyAny>>,
        noise: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        max_steps: Option<&Bound<'_, PyAny>>,
        max_samples: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::run::Trajectory> {
        let default = RunSettings::DEFAULT;
        let (hybrid, band_out) = hybrid_switch(hybrid)?;
        let hysteresis = match (band_out, args::optional_real(hysteresis, "hysteresis")?) {
            (Some(_), Some(_)) => {
                return Err(PyValueError::new_err(
                    "hysteresis is given twice: as hybrid=(eps_in, eps_out) and as hysteresis=",
                ))
            }
            (band, single) => band.or(single),
        };
        let coordinates = match coordinates.filter(|c| !c.is_none()) {
            None => default.coordinates,
            Some(name) => match args::text(name, "coordinates")?.as_str() {
                "original" => Coordinates::Original,
                "error" => Coordinates::Error,
                other => {
                    return Err(PyValueError::new_err(format!(
                        "coordinates must be \"original\" or \"error\", got {other:?}"
                    )))
                }
            },
        };
        let method = match integrator.filter(|i| !i.is_none()) {
            None => default.method,
            Some(name) => match args::text(name, "integrator")?.as_str() {
                "rk4" => Method::Rk4,
                "dopri" | "dopri5" | "dormand-prince" | "dormand_prince" => Method::DormandPrince,
                other => {
                    return Err(PyValueError::new_err(format!(
                        "integrator must be \"rk4\" (fixed step dt) or \"dopri\" (adaptive, \
                         rtol and atol), got {other:?}"
                    )))
                }
            },
        };
        let limits = match limits.filter(|l| !l.is_none()) {
            Some(limits) => Some(args::numbers::<2>(limits, "limits")?),
            None => None,
        };
        let settings = RunSettings {
            xi0: vector3(xi0, "xi0")?,
            horizon: args::real_or(horizon, "horizon", default.horizon)?,
            method,
            dt: args::real_or(dt, "dt", default.dt)?,
            rtol: args::real_or(rtol, "rtol", default.rtol)?,
            atol: args::real_or(atol, "atol", default.atol)?,
            every: args::real_or(every, "every", default.every)?,
            hybrid,
            hysteresis,
            limits,
            sample_period: args::optional_real(sample_period, "sample_period")?,
            coordinates,
            noise: args::optional_real(noise, "noise")?,
            seed: args::seed(seed, "seed")?,
            max_steps: args::real_or(max_steps, "max_steps", default.max_steps)?,
            max_samples: args::real_or(max_samples, "max_samples", default.max_samples)?,
        };
        crate::run::simulate(py, &self.controller, &settings)
    }

    /// Every assumption check the macro generates, on the declaration's `check` block
    /// (its target and regions, the paper's gains, its parameter values), as `cargo
    /// test` runs them: one dict per condition, in the order of the generated tests.
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        crate::checks::check(py, &self.controller)
    }

    fn __repr__(&self) -> String {
        let [x, y, z] = self.target();
        let g = self.gains();
        format!(
            "{}(target=[{x}, {y}, {z}], k1={}, k2={}, m={}, c={})",
            self.name(),
            g.k1,
            g.k2,
            g.m,
            g.c
        )
    }

    /// Pickled as what rebuilds it (for process pools and clusters).
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rebuild = py.import("polar_controller")?.getattr("_rebuild")?;
        let g = self.gains();
        let target = self.target().to_vec();
        let args = match &self.controller {
            Controller::A(_) => (
                "SystemA",
                None::<&str>,
                target,
                g.k1,
                g.k2,
                g.m,
                g.c,
                Vec::new(),
            ),
            Controller::B(_) => ("SystemB", None, target, g.k1, g.k2, g.m, g.c, Vec::new()),
            Controller::Declared { text, params, .. } => (
                "spec",
                Some(text.as_str()),
                target,
                g.k1,
                g.k2,
                g.m,
                g.c,
                params.clone(),
            ),
        };
        Ok((rebuild, args.into_pyobject(py)?))
    }
}

/// `{name: value}` as pairs, each value a number.
fn param_values(dict: &Bound<'_, PyDict>) -> PyResult<Vec<(String, f64)>> {
    dict.iter()
        .map(|(name, value)| {
            let name: String = name.extract().map_err(|_| {
                PyTypeError::new_err("params must have parameter names (str) as keys")
            })?;
            let value: f64 = value.extract().map_err(|_| {
                PyTypeError::new_err(format!("params: the parameter `{name}` must be a number"))
            })?;
            Ok((name, value))
        })
        .collect()
}

/// The declaration `text` with `params` bound, driving to `target` with `gains`.
fn declare(
    text: &str,
    target: [f64; 3],
    gains: Gains,
    params: &[(String, f64)],
) -> PyResult<Declared> {
    let mut law = declared::parse(text, "<spec>")
        .map_err(|e| errors::DeclarationError::new_err(e.to_string()))?;
    let params: Vec<(&str, f64)> = params
        .iter()
        .map(|(name, value)| (name.as_str(), *value))
        .collect();
    law.bind_params(&params).map_err(|e| {
        errors::DeclarationError::new_err(format!("params: {e} (give it in params={{...}})"))
    })?;
    Declared::new(law, target, gains).map_err(|error| match error {
        BuildError::NonFiniteParameter { .. } => errors::config(format!("params: {error}")),
        other => errors::config(other),
    })
}
