//! A controller for a microcontroller: System A declared under `#![no_std]`, in double
//! precision and, for single-precision FPUs, in `f32` (`scalar: f32`).
//!
//! The generated code calls only `core` and `controller_core::math` (`math::f32` for the
//! single-precision one), which without its `std` feature forwards to `libm`; `.ci/run`
//! builds this crate that way (`cargo build -p embedded`). Its generated assumption tests
//! run on the host.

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

polar_controller! {
    /// System A in single precision: `control_from_error` takes the measured error x
    /// as `[f32; 3]` (an `f32` controller should be fed x, not ξ: see
    /// tests/tests/single_precision.rs).
    pub struct ChainedForm32 {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, 1, xi1],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (-PI / 2, PI / 2),
        scalar: f32,
        check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8] },
    }
}

/// One single-precision control step from a measured error x = ξ − ξd, zeros where the
/// state is infeasible.
pub fn step32(controller: &ChainedForm32, x: &[f32; 3]) -> (f32, f32) {
    match controller.control_from_error(x) {
        Ok(control) => (control.u1, control.u2),
        Err(_) => (0.0, 0.0),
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
