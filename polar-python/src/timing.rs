//! The Rust side of the speed comparison (bench/control_batch.py): the law over the same
//! states in a plain Rust loop, timed in Rust, so the Python front's cost per state is
//! measured against it in one run.

use std::hint::black_box;
use std::time::Instant;

use controller_core::ControlledSystem;
use pyo3::prelude::*;

use crate::arrays;
use crate::controller::with_system;
use crate::system::System;

/// The fastest of `repeats` passes of `system.control` over the rows of `states` held in
/// a Rust `Vec`, in seconds per state.
#[pyfunction]
#[pyo3(name = "_time_control_loop", signature = (system, states, repeats = 5))]
pub(crate) fn time_control_loop(
    py: Python<'_>,
    system: &Bound<'_, System>,
    states: &Bound<'_, PyAny>,
    repeats: usize,
) -> PyResult<f64> {
    let array = arrays::states(states, "states")?;
    let rows: Vec<[f64; 3]> = array
        .as_array()
        .rows()
        .into_iter()
        .map(|row| [row[0], row[1], row[2]])
        .collect();
    let controller = &system.get().controller;
    let seconds = py.detach(|| with_system!(controller, system => fastest(system, &rows, repeats)));
    Ok(seconds / rows.len().max(1) as f64)
}

fn fastest<S: ControlledSystem>(system: &S, rows: &[[f64; 3]], repeats: usize) -> f64 {
    (0..repeats.max(1))
        .map(|_| {
            let start = Instant::now();
            for xi in rows {
                let _ = black_box(system.control(black_box(xi)));
            }
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}
