//! The linearisation (44)–(46) and gains from a desired ω0 and ζ.

use controller_core::linear::{self, Linearization};
use controller_core::Gains;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::controller::gains;
use crate::{args, errors};

/// H, the eigenvalues as (re, im), ω0, ζ.
type Parts<'py> = (Bound<'py, PyArray2<f64>>, [(f64, f64); 2], f64, f64);

/// H (2×2, on (α̃, β̃), eq. 44), the eigenvalues as complex numbers (the one with the
/// larger real part first), ω0 = k2/√c and ζ = k1√c/(2k2) (eqs. 45, 46).
#[pyfunction]
#[pyo3(name = "_linearization")]
pub(crate) fn linearization<'py>(
    py: Python<'py>,
    k1: &Bound<'py, PyAny>,
    k2: &Bound<'py, PyAny>,
    c: &Bound<'py, PyAny>,
) -> PyResult<Parts<'py>> {
    let gains = gains(Some(k1), Some(k2), None, Some(c))?;
    let l = Linearization::of(&gains);
    let h = Array2::from_shape_fn((2, 2), |(row, column)| l.h[(row, column)]);
    let eigenvalues = l.eigenvalues.map(|z| (z.re, z.im));
    Ok((h.into_pyarray(py), eigenvalues, l.omega0, l.zeta))
}

/// The gains with natural frequency `omega0` and damping `zeta`, keeping `k2` and `m`:
/// k1 = 2ζω0, c = (k2/ω0)², as a dict (k1, k2, m, c).
#[pyfunction]
#[pyo3(signature = (omega0, zeta, k2 = None, m = None))]
pub(crate) fn tune<'py>(
    py: Python<'py>,
    omega0: &Bound<'py, PyAny>,
    zeta: &Bound<'py, PyAny>,
    k2: Option<&Bound<'py, PyAny>>,
    m: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let omega0 = args::real(omega0, "omega0")?;
    let zeta = args::real(zeta, "zeta")?;
    let k2 = args::real_or(k2, "k2", Gains::PAPER.k2)?;
    let m = args::exponent(m, "m", Gains::PAPER.m)?;
    let gains = linear::tune(omega0, zeta, k2, m).map_err(errors::config)?;
    let dict = PyDict::new(py);
    dict.set_item("k1", gains.k1)?;
    dict.set_item("k2", gains.k2)?;
    dict.set_item("m", gains.m)?;
    dict.set_item("c", gains.c)?;
    Ok(dict)
}
