//! The Python front: the `polar_controller` module.
//!
//! `System` is a controller — System A or B of the paper (`SystemA`, `SystemB`,
//! compiled by `polar_controller!`) or a declaration read at run time
//! (`System.from_spec`) — with the control law (27), (31) for one state or for an
//! array of them, the closed-loop simulation and the assumption checks. The Python
//! package (`python/polar_controller`) re-exports these and adds what is plainer written
//! in Python.

mod args;
mod arrays;
mod checks;
mod controller;
mod errors;
mod intervals;
mod linear;
mod park;
mod run;
mod system;
mod timing;

use pyo3::prelude::*;

/// The native half of `polar_controller`.
#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add("ControlError", py.get_type::<errors::ControlError>())?;
    module.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    module.add(
        "DeclarationError",
        py.get_type::<errors::DeclarationError>(),
    )?;
    module.add_class::<system::System>()?;
    module.add_class::<system::PySystemA>()?;
    module.add_class::<system::PySystemB>()?;
    module.add_class::<run::Trajectory>()?;
    module.add_function(wrap_pyfunction!(linear::linearization, module)?)?;
    module.add_function(wrap_pyfunction!(linear::tune, module)?)?;
    module.add_function(wrap_pyfunction!(timing::time_control_loop, module)?)?;
    module.add_function(wrap_pyfunction!(intervals::enclose, module)?)?;
    module.add_function(wrap_pyfunction!(park::laws, module)?)?;
    module.add_function(wrap_pyfunction!(park::perturbations, module)?)?;
    module.add_function(wrap_pyfunction!(park::manoeuvres, module)?)?;
    module.add_function(wrap_pyfunction!(park::untuned_gains, module)?)?;
    module.add_function(wrap_pyfunction!(park::seeds, module)?)?;
    module.add_function(wrap_pyfunction!(park::perturbation_key, module)?)?;
    module.add_function(wrap_pyfunction!(park::outcome, module)?)?;
    module.add_function(wrap_pyfunction!(park::summary, module)?)?;
    module.add_function(wrap_pyfunction!(park::table, module)?)?;
    module.add("_PARK_SUCCESS", polar_park::steering::SUCCESS)?;
    Ok(())
}
