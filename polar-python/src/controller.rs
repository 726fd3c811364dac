//! The controller behind a Python `System`: System A, System B or a declaration read at
//! run time, and the dispatch that runs the same code on each.

use controller_core::Gains;
use controller_runtime::declared::Declared;
use pyo3::prelude::*;

use crate::{args, errors};

/// The controller behind a [`System`].
pub(crate) enum Controller {
    /// System A (eq. 52), compiled.
    A(systems::SystemA),
    /// System B (eq. 53), compiled.
    B(systems::SystemB),
    /// A declaration read at run time, interpreted; with its text and parameter values,
    /// to check it and to rebuild it.
    Declared {
        system: Box<Declared>,
        text: String,
        params: Vec<(String, f64)>,
    },
}

/// `$body` with `$system` bound to the controller's concrete system: one monomorphised
/// copy per system, no dynamic dispatch in the loops.
macro_rules! with_system {
    ($controller:expr, $system:ident => $body:expr) => {
        match $controller {
            $crate::controller::Controller::A($system) => $body,
            $crate::controller::Controller::B($system) => $body,
            $crate::controller::Controller::Declared { system, .. } => {
                let $system: &::controller_runtime::declared::Declared = system;
                $body
            }
        }
    };
}
pub(crate) use with_system;

/// The gains, validated: k1, k2, c > 0 and finite, m a positive odd integer; an argument
/// not given (or None) takes the paper's value.
pub(crate) fn gains(
    k1: Option<&Bound<'_, PyAny>>,
    k2: Option<&Bound<'_, PyAny>>,
    m: Option<&Bound<'_, PyAny>>,
    c: Option<&Bound<'_, PyAny>>,
) -> PyResult<Gains> {
    let paper = Gains::PAPER;
    let gains = Gains {
        k1: args::real_or(k1, "k1", paper.k1)?,
        k2: args::real_or(k2, "k2", paper.k2)?,
        m: args::exponent(m, "m", paper.m)?,
        c: args::real_or(c, "c", paper.c)?,
    };
    gains.validate().map_err(errors::config)?;
    Ok(gains)
}
