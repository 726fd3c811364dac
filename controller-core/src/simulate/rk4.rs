//! The classical fourth-order Runge–Kutta method with a fixed step.

use crate::control::Control;
use crate::error::ControlError;
use crate::simulate::closed_loop::Held;
use crate::simulate::drive::{axpy, drive, Step};
use crate::simulate::{ClosedLoop, Output, StopReason, Trajectory};
use crate::system::ControlledSystem;

/// Fixed-step RK4 (shortened only to land on an output time or the horizon). Under a
/// zero-order hold of period T the step is the longest no longer than `dt` that divides
/// T, so every sampling instant is a step's end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rk4 {
    /// The step.
    pub dt: f64,
}

impl Rk4 {
    /// Simulates `closed_loop` from ξ0 for `horizon` seconds.
    ///
    /// # Panics
    ///
    /// If `dt` is not positive and finite, or as [`Output`] and the horizon require.
    pub fn run<S: ControlledSystem>(
        &self,
        closed_loop: &ClosedLoop<'_, S>,
        xi0: [f64; 3],
        horizon: f64,
        output: Output,
    ) -> Trajectory {
        assert!(
            self.dt.is_finite() && self.dt > 0.0,
            "the RK4 step must be positive, got {}",
            self.dt
        );
        let dt = closed_loop
            .hold
            .map_or(self.dt, |hold| hold.sub_step(self.dt));
        drive(closed_loop, xi0, horizon, output, &mut Rk4 { dt })
    }
}

impl Step for Rk4 {
    fn step<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h_max: f64,
        _rejected: &mut usize,
    ) -> Result<([f64; 3], f64), StopReason> {
        // a remainder within rounding of one step is taken as that step
        let h = if h_max <= self.dt * (1.0 + 1e-9) {
            h_max
        } else {
            self.dt
        };
        Ok((self.step_exactly(closed_loop, state, control, held, h)?, h))
    }

    fn step_exactly<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h: f64,
    ) -> Result<[f64; 3], ControlError> {
        let f = |s: &[f64; 3]| closed_loop.velocity(s, held);
        let k1 = closed_loop.velocity_under(state, control);
        let k2 = f(&axpy(state, 0.5 * h, &k1))?;
        let k3 = f(&axpy(state, 0.5 * h, &k2))?;
        let k4 = f(&axpy(state, h, &k3))?;
        Ok([0, 1, 2].map(|i| state[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])))
    }
}
