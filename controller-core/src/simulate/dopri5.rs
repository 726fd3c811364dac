//! The Dormand–Prince 5(4) embedded Runge–Kutta method with step-size control.

use crate::control::Control;
use crate::error::ControlError;
use crate::simulate::closed_loop::Held;
use crate::simulate::drive::{drive, Step};
use crate::simulate::{ClosedLoop, Output, StopReason, Trajectory};
use crate::system::ControlledSystem;

/// Coefficients aᵢⱼ, row i holding the weights of k₁ … kᵢ₋₁ (the nodes cᵢ are not
/// needed: the closed loop is autonomous).
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Fifth-order weights (the last row of `A`: the method is first-same-as-last).
const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];

/// Fifth- minus fourth-order weights: the local error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Adaptive Dormand–Prince 5(4): each step's local error is kept below
/// `atol + rtol·|y|` per component (root mean square over the components).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DormandPrince {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// The first step tried.
    pub initial_step: f64,
    /// The largest step allowed.
    pub max_step: f64,
    /// The most attempts (accepted and rejected steps) a run may make: past them it
    /// stops with [`StopReason::StepBudget`] instead of grinding on.
    pub max_attempts: usize,
}

impl DormandPrince {
    /// The attempts a run may make unless told otherwise: ten million, a minute or so of
    /// work for a compiled law.
    pub const MAX_ATTEMPTS: usize = 10_000_000;

    /// Tolerances `rtol`, `atol`, starting from a step of 1e-4 s, at most 0.1 s, within
    /// [`Self::MAX_ATTEMPTS`] attempts.
    pub fn new(rtol: f64, atol: f64) -> Self {
        DormandPrince {
            rtol,
            atol,
            initial_step: 1e-4,
            max_step: 0.1,
            max_attempts: Self::MAX_ATTEMPTS,
        }
    }

    /// Simulates `closed_loop` from ξ0 for `horizon` seconds.
    ///
    /// # Panics
    ///
    /// If a tolerance is negative or not finite, both are zero, or a step bound is not
    /// positive; or as [`Output`] and the horizon require.
    pub fn run<S: ControlledSystem>(
        &self,
        closed_loop: &ClosedLoop<'_, S>,
        xi0: [f64; 3],
        horizon: f64,
        output: Output,
    ) -> Trajectory {
        let DormandPrince {
            rtol,
            atol,
            initial_step,
            max_step,
            ..
        } = *self;
        assert!(
            rtol.is_finite() && atol.is_finite() && rtol >= 0.0 && atol >= 0.0 && rtol + atol > 0.0,
            "tolerances must be finite, non-negative and not both zero: rtol {rtol}, atol {atol}"
        );
        assert!(
            initial_step > 0.0 && max_step > 0.0,
            "step bounds must be positive"
        );
        let mut stepper = Stepper {
            method: *self,
            h: self.initial_step,
            attempts: 0,
        };
        drive(closed_loop, xi0, horizon, output, &mut stepper)
    }
}

/// The method with its current step proposal and the attempts made so far.
struct Stepper {
    method: DormandPrince,
    h: f64,
    attempts: usize,
}

impl Stepper {
    /// One attempt of size `h`: the fifth-order solution and the scaled error norm.
    fn attempt<S: ControlledSystem>(
        &self,
        closed_loop: &ClosedLoop<'_, S>,
        y: &[f64; 3],
        k1: [f64; 3],
        held: Held,
        h: f64,
    ) -> Result<([f64; 3], f64), ControlError> {
        let mut k = [[0.0; 3]; 7];
        k[0] = k1;
        for i in 1..7 {
            let stage =
                [0, 1, 2].map(|d| y[d] + h * (0..i).map(|j| A[i][j] * k[j][d]).sum::<f64>());
            k[i] = closed_loop.velocity(&stage, held)?;
        }
        let next = [0, 1, 2].map(|d| y[d] + h * (0..7).map(|j| B[j] * k[j][d]).sum::<f64>());
        let mut sum = 0.0;
        for d in 0..3 {
            let error = h * (0..7).map(|j| E[j] * k[j][d]).sum::<f64>();
            let scale = self.method.atol + self.method.rtol * y[d].abs().max(next[d].abs());
            // a component that is exactly zero with atol = 0 has nothing to control
            if scale > 0.0 || error != 0.0 {
                sum += (error / scale).powi(2);
            }
        }
        Ok((next, (sum / 3.0).sqrt()))
    }
}

impl Step for Stepper {
    fn step<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h_max: f64,
        rejected: &mut usize,
    ) -> Result<([f64; 3], f64), StopReason> {
        let k1 = closed_loop.velocity_under(state, control);
        let smallest = 1e-14 * h_max.max(1.0);
        loop {
            self.attempts += 1;
            if self.attempts > self.method.max_attempts {
                return Err(StopReason::StepBudget {
                    attempts: self.method.max_attempts,
                });
            }
            let h = self.h.min(self.method.max_step).min(h_max);
            match self.attempt(closed_loop, state, k1, held, h) {
                Ok((next, error)) if error <= 1.0 => {
                    let proposal = h * (0.9 * error.powf(-0.2)).clamp(0.2, 5.0);
                    // a step cut short to land on an output time keeps its longer proposal
                    self.h = if h < self.h {
                        self.h.max(proposal)
                    } else {
                        proposal
                    };
                    return Ok((next, h));
                }
                // below the smallest step the error is accepted whatever it is (a blown-up
                // state then stops the run at its next control)
                Ok((next, _)) if h <= smallest => return Ok((next, h)),
                // a non-finite estimate (an overflow in a stage) shrinks the step hard
                Ok((_, error)) => {
                    let factor = if error.is_finite() {
                        (0.9 * error.powf(-0.2)).clamp(0.2, 1.0)
                    } else {
                        0.2
                    };
                    self.h = h * factor;
                }
                // a stage crossed into an infeasible state: retry shorter
                Err(_) if h > smallest => self.h = 0.25 * h,
                Err(error) => return Err(error.into()),
            }
            *rejected += 1;
        }
    }

    fn step_exactly<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h: f64,
    ) -> Result<[f64; 3], ControlError> {
        let k1 = closed_loop.velocity_under(state, control);
        Ok(self.attempt(closed_loop, state, k1, held, h)?.0)
    }
}
