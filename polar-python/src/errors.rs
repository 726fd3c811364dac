//! The module's exceptions, each a `ValueError`, and the Rust errors they carry.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    polar_controller,
    ControlError,
    PyValueError,
    "The controller is not defined at this state; the message says why (ρα = 0, β ∉ Ω, \
     α in neither Ω nor Ω′, h1 g11 = 0, ∂γ/∂β = 0, a non-finite state or result)."
);

create_exception!(
    polar_controller,
    ConfigError,
    PyValueError,
    "A controller that cannot be built: a gain out of range, a non-finite target or \
     parameter, β0 outside Ω, or simulation settings out of range."
);

create_exception!(
    polar_controller,
    DeclarationError,
    PyValueError,
    "Text that is not a valid `polar_controller!` declaration, one mistake per line as \
     `<spec>:line:column: message`, or a parameter missing or unknown."
);

/// A Rust `ControlError` as the Python one, its message the Rust side's.
pub(crate) fn control(error: controller_core::ControlError) -> PyErr {
    ControlError::new_err(error.to_string())
}

/// A Rust `ConfigError` (or a settings message) as the Python one.
pub(crate) fn config(error: impl ToString) -> PyErr {
    ConfigError::new_err(error.to_string())
}

/// Why a run cannot start: a gain or target out of range (`ConfigError`), or the
/// controller undefined at ξ(0) (`ControlError`, the message starting with `xi0`).
pub(crate) fn start(error: controller_runtime::start::StartError) -> PyErr {
    match error {
        controller_runtime::start::StartError::Config(error) => config(error),
        infeasible => ControlError::new_err(infeasible.to_string()),
    }
}
