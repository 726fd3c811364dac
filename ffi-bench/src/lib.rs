//! The exported C and the generated Rust behind one C signature,
//! `int control(const void *ctl, const double xi[3], double u[2])`: the exported
//! `system_a_control` itself, and the generated `SystemA::control` wrapped as the same
//! `extern "C"` function. A caller holding either as a [`Control`] pointer cannot tell
//! them apart, so timing one against the other compares the controllers, not the calls.
//!
//! `cargo bench -p ffi-bench` measures them side by side (docs/performance.md).

// the one crate of the workspace that needs `unsafe`: it dereferences the pointers a C
// signature passes, and calls C
#![allow(unsafe_code)]

use std::ffi::{c_int, c_void};

use controller_core::{ControlError, ControlledSystem, Gains};
use systems::{SystemA, SystemB};

/// The C signature both back ends are called through.
pub type Control = unsafe extern "C" fn(*const c_void, *const f64, *mut f64) -> c_int;

extern "C" {
    fn harness_system_a_new(target: *const f64) -> *mut c_void;
    fn harness_system_b_new(target: *const f64) -> *mut c_void;
    fn harness_free(ctl: *mut c_void);
    fn system_a_control(ctl: *const c_void, xi: *const f64, u: *mut f64) -> c_int;
    fn system_b_control(ctl: *const c_void, xi: *const f64, u: *mut f64) -> c_int;
}

/// Which of the paper's systems.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum System {
    /// System A (eq. 52).
    A,
    /// System B (eq. 53).
    B,
}

/// A controller of one back end, at a target with the paper's gains, and its control
/// function.
pub struct Controller {
    ctl: *mut c_void,
    control: Control,
    free: unsafe fn(*mut c_void),
}

impl Controller {
    /// The exported C controller of `system` at `target`, or `None` where its init
    /// refuses the target.
    pub fn c(system: System, target: [f64; 3]) -> Option<Self> {
        // SAFETY: `target` is three readable doubles; the C returns NULL or a controller
        // it allocated, freed by `harness_free` alone.
        let ctl = unsafe {
            match system {
                System::A => harness_system_a_new(target.as_ptr()),
                System::B => harness_system_b_new(target.as_ptr()),
            }
        };
        let control: Control = match system {
            System::A => system_a_control,
            System::B => system_b_control,
        };
        (!ctl.is_null()).then_some(Controller {
            ctl,
            control,
            free: free_c,
        })
    }

    /// The generated Rust controller of `system` at `target`, behind the same signature.
    pub fn rust(system: System, target: [f64; 3]) -> Option<Self> {
        let (ctl, control, free): (*mut c_void, Control, unsafe fn(*mut c_void)) = match system {
            System::A => (
                Box::into_raw(Box::new(SystemA::new(target, Gains::PAPER).ok()?)).cast(),
                rust_control::<SystemA>,
                free_rust::<SystemA>,
            ),
            System::B => (
                Box::into_raw(Box::new(SystemB::new(target, Gains::PAPER).ok()?)).cast(),
                rust_control::<SystemB>,
                free_rust::<SystemB>,
            ),
        };
        Some(Controller { ctl, control, free })
    }

    /// The controller and its control function, for a caller to call as C would.
    pub fn parts(&self) -> (*const c_void, Control) {
        (self.ctl, self.control)
    }

    /// The control at `xi`: the error code (0 on success) and u.
    pub fn control(&self, xi: &[f64; 3]) -> (c_int, [f64; 2]) {
        let mut u = [0.0; 2];
        // SAFETY: `ctl` is the live controller `control` expects, `xi` three readable
        // doubles, `u` two writable ones.
        let code = unsafe { (self.control)(self.ctl, xi.as_ptr(), u.as_mut_ptr()) };
        (code, u)
    }
}

impl Drop for Controller {
    fn drop(&mut self) {
        // SAFETY: `ctl` was made by the constructor `free` belongs to, and is freed once.
        unsafe { (self.free)(self.ctl) }
    }
}

unsafe fn free_c(ctl: *mut c_void) {
    // SAFETY: the caller passes a controller the C allocated.
    unsafe { harness_free(ctl) }
}

unsafe fn free_rust<S>(ctl: *mut c_void) {
    // SAFETY: the caller passes a `Box<S>` turned into a raw pointer.
    drop(unsafe { Box::from_raw(ctl.cast::<S>()) });
}

/// The code the exported header gives `error`.
fn code(error: ControlError) -> c_int {
    match error {
        ControlError::NonFiniteState { .. } => 1,
        ControlError::RhoAlphaZero => 2,
        ControlError::BetaOutsideOmega { .. } => 3,
        ControlError::AlphaOutsideDomain { .. } => 4,
        ControlError::InputGainVanishes { .. } => 5,
        ControlError::GammaDbetaVanishes => 6,
        _ => 7,
    }
}

/// The generated `S::control` as `int control(const void *ctl, const double xi[3],
/// double u[2])`.
///
/// # Safety
///
/// `ctl` points to a live `S`, `xi` to three readable doubles, `u` to two writable ones.
unsafe extern "C" fn rust_control<S: ControlledSystem>(
    ctl: *const c_void,
    xi: *const f64,
    u: *mut f64,
) -> c_int {
    // SAFETY: as the caller promises.
    let (system, xi) = unsafe { (&*ctl.cast::<S>(), &*xi.cast::<[f64; 3]>()) };
    match system.control(xi) {
        Ok(control) => {
            // SAFETY: as the caller promises.
            unsafe {
                *u = control.u1;
                *u.add(1) = control.u2;
            }
            0
        }
        Err(error) => code(error),
    }
}
