//! Python arguments read by name: a `TypeError` for the wrong kind of value and a
//! `ValueError` for one out of range, each message starting with the argument's name.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt, PyString};

/// `value` as a float: a Python or numpy number (not a bool, not a string).
pub(crate) fn real(value: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if value.is_instance_of::<PyBool>() || value.is_instance_of::<PyString>() {
        return Err(not_a(name, "a number", value));
    }
    value
        .extract::<f64>()
        .map_err(|_| not_a(name, "a number", value))
}

/// `value` as a float, or `default` when the argument was not given.
pub(crate) fn real_or(value: Option<&Bound<'_, PyAny>>, name: &str, default: f64) -> PyResult<f64> {
    value.map_or(Ok(default), |value| real(value, name))
}

/// `value` as a float, None staying None.
pub(crate) fn optional_real(value: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<f64>> {
    match value {
        Some(value) if !value.is_none() => real(value, name).map(Some),
        _ => Ok(None),
    }
}

/// `value` as a Python integer (not a bool, not a float that happens to be whole).
fn integer<'py>(value: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyInt>> {
    if value.is_instance_of::<PyBool>() {
        return Err(not_a(name, "an integer", value));
    }
    if let Ok(int) = value.cast::<PyInt>() {
        return Ok(int.clone());
    }
    // numpy integers convert through __index__
    match value.call_method0("__index__") {
        Ok(index) => Ok(index.cast_into::<PyInt>()?),
        Err(_) => Err(not_a(name, "an integer", value)),
    }
}

/// The exponent `m`: a positive odd integer (that it is odd is the gains' rule).
pub(crate) fn exponent(
    value: Option<&Bound<'_, PyAny>>,
    name: &str,
    default: u32,
) -> PyResult<u32> {
    let Some(value) = value else {
        return Ok(default);
    };
    let int = integer(value, name)?;
    int.extract::<u32>().map_err(|_| {
        crate::errors::config(format!(
            "{name} must be a positive odd integer, got {}",
            repr(value)
        ))
    })
}

/// A seed: an integer in [0, 2⁶⁴).
pub(crate) fn seed(value: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<u64>> {
    match value {
        Some(value) if !value.is_none() => {
            let int = integer(value, name)?;
            int.extract::<u64>().map(Some).map_err(|_| {
                PyValueError::new_err(format!(
                    "{name} must be a non-negative integer below 2**64, got {}",
                    repr(value)
                ))
            })
        }
        _ => Ok(None),
    }
}

/// `value` as `N` numbers: any sequence (a tuple, a list, a 1-D array) of that length.
pub(crate) fn numbers<const N: usize>(value: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; N]> {
    if value.is_instance_of::<PyString>() {
        return Err(not_a(name, &format!("{N} numbers"), value));
    }
    let length = value
        .len()
        .map_err(|_| not_a(name, &format!("{N} numbers"), value))?;
    if length != N {
        return Err(PyValueError::new_err(format!(
            "{name} must have {N} entries, got {length}"
        )));
    }
    let mut entries = [0.0; N];
    for (i, entry) in entries.iter_mut().enumerate() {
        let item = value.get_item(i)?;
        *entry = real(&item, name).map_err(|_| not_a(name, &format!("{N} numbers"), value))?;
    }
    Ok(entries)
}

/// `value` as a string.
pub(crate) fn text(value: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    value
        .cast::<PyString>()
        .map(ToString::to_string)
        .map_err(|_| not_a(name, "a str", value))
}

/// `TypeError: {name} must be {what}, got {type}`.
fn not_a(name: &str, what: &str, value: &Bound<'_, PyAny>) -> PyErr {
    let kind = value
        .get_type()
        .name()
        .map_or_else(|_| "an object".to_owned(), |name| name.to_string());
    PyTypeError::new_err(format!("{name} must be {what}, got {kind}"))
}

fn repr(value: &Bound<'_, PyAny>) -> String {
    value
        .repr()
        .map_or_else(|_| "a value".to_owned(), |r| r.to_string())
}
