//! Python values in: a state of three numbers, an (N, 3) array of states.

use numpy::{PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// `value` — a length-3 sequence of numbers or numpy array — as `[f64; 3]`.
pub(crate) fn vector3(value: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; 3]> {
    let entries: Vec<f64> = if let Ok(array) = value.extract::<PyReadonlyArray1<'_, f64>>() {
        array.as_array().to_vec()
    } else if value.is_instance_of::<pyo3::types::PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{what} must be three numbers, got a str"
        )));
    } else {
        value.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} must be three numbers (a sequence or a 1-D array), got {}",
                type_name(value)
            ))
        })?
    };
    <[f64; 3]>::try_from(entries.as_slice()).map_err(|_| {
        PyValueError::new_err(format!("{what} must have 3 entries, got {}", entries.len()))
    })
}

/// `value` as an (N, 3) float64 array: itself if it is one, else `numpy.asarray`'s copy.
pub(crate) fn states<'py>(
    value: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArray2<'py, f64>> {
    let array = match value.extract::<PyReadonlyArray2<'py, f64>>() {
        Ok(array) => array,
        Err(_) => {
            let numpy = value.py().import("numpy")?;
            let converted = numpy
                .call_method1("asarray", (value, "float64"))
                .map_err(|e| {
                    PyTypeError::new_err(format!("{what} must be an (N, 3) array of numbers: {e}"))
                })?;
            converted
                .extract::<PyReadonlyArray2<'py, f64>>()
                .map_err(|_| {
                    let ndim: usize = converted
                        .getattr("ndim")
                        .and_then(|n| n.extract())
                        .unwrap_or(0);
                    PyValueError::new_err(format!(
                        "{what} must be a 2-D (N, 3) array, got {ndim} dimension(s)"
                    ))
                })?
        }
    };
    let shape = array.shape();
    if shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{what} must have shape (N, 3), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    Ok(array)
}

fn type_name(value: &Bound<'_, PyAny>) -> String {
    value
        .get_type()
        .name()
        .map_or_else(|_| "an object".to_owned(), |name| name.to_string())
}
