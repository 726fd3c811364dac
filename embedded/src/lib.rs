//! A controller for a microcontroller: System A declared under `#![no_std]`.
//!
//! The generated code calls only `core` and `controller_core::math`, which without its
//! `std` feature forwards to `libm`; `.ci/run` builds this crate that way
//! (`cargo build -p embedded`). Its generated assumption tests run on the host.

#![no_std]

use controller_macros::polar_controller;

polar_controller! {
    /// System A (eq. 52), for a target without an operating system.
    pub struct ChainedForm {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, 1, xi1],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (-PI / 2, PI / 2),
        check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8] },
    }
}

/// One control step from a measured state, as firmware would call it: the inputs, or
/// zeros where the state is infeasible (the error says why; a firmware would log it).
pub fn step(controller: &ChainedForm, xi: &[f64; 3]) -> (f64, f64) {
    match controller.control(xi) {
        Ok(control) => (control.u1, control.u2),
        Err(_) => (0.0, 0.0),
    }
}
