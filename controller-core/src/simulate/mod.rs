//! Simulating a closed loop: any generated system, with the original or the hybrid law,
//! integrated in original coordinates ξ or in the error x = ξ − ξd.
//!
//! The integrators ([`Rk4`], [`DormandPrince`]) record a [`Sample`] per step or on an
//! output grid, and keep [`Statistics`] over every step: the first crossing of each
//! watched threshold by ‖x‖ and the peaks of |u1|, |u2|, located between steps on the
//! step's interpolant. The hybrid switch is an event: a step in which ρα reaches the
//! switching threshold is cut back to that instant, and the next step starts in the new
//! mode. Under measurement noise the measurement is held through a step, so a new one can
//! also move the mode at a step's start. A control error mid-run ends the run: the
//! [`Trajectory`] keeps the samples so far and says why it stopped.
//!
//! Two properties of the actuator loop combine with all of that. [`Limits`] scale the
//! law's control into |u1| ≤ L1, |u2| ≤ L2 by one factor ([`ClosedLoop::with_limits`]).
//! A zero-order [`Hold`] samples the controller ([`ClosedLoop::with_hold`]): it measures
//! (noise drawn, mode decided) and computes u only at t_k = kT, every step ends on those
//! instants, and inside a hold the plant is integrated with u fixed, so the statistics'
//! max |u| is over the held values and their crossings are located in the hold's steps.
//!
//! [`Limits`]: crate::Limits
//!
//! # Example
//!
//! ```
//! use controller_core::simulate::{ClosedLoop, Output, Rk4};
//! # use controller_core::{angle::Omega, Control, ControlError, ControlledSystem, Derived, Design, Gains, Polar, PolarSystem};
//! # struct Chained; // System A by hand, for the example
//! # impl ControlledSystem for Chained {
//! #     fn name(&self) -> &'static str { "A" }
//! #     fn target(&self) -> [f64; 3] { [3.0, 2.0, 4.0] }
//! #     fn gains(&self) -> Gains { Gains::PAPER }
//! #     fn g1(&self, _: &[f64; 3]) -> [f64; 3] { [1.0, 0.0, 0.0] }
//! #     fn g2(&self, xi: &[f64; 3]) -> [f64; 3] { [0.0, 1.0, xi[0]] }
//! #     fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
//! #         let p = self.polar(xi);
//! #         let (a, b, g) = (p.alpha, p.beta, Gains::PAPER);
//! #         let (s, c) = ((b - a).sin(), (b - a).cos().powi(3));
//! #         let gamma = |a: f64, b: f64| b.tan() - a.tan();
//! #         let u1 = -g.k1 * gamma(a, b) - g.k2 * c / a.cos().powi(2) * (s + a.cos() * b.cos() * gamma(a, self.beta0()) / g.c);
//! #         Ok(Control { u1, u2: -g.k2 * b.cos() * c * p.rho_alpha })
//! #     }
//! # }
//! # impl PolarSystem for Chained {
//! #     fn omega(&self) -> Omega { Omega::new(-1.5707963, 1.5707963) }
//! #     fn beta0(&self) -> f64 { 3f64.atan() }
//! #     fn derived(&self, xi: &[f64; 3]) -> Derived {
//! #         Derived { h1: 1.0 / (1.0 + xi[0] * xi[0]), h2: 0.0, lie_bracket: [0.0, 0.0, 1.0] }
//! #     }
//! #     fn design(&self, a: f64, b: f64) -> Design {
//! #         let gamma_dalpha = -1.0 / a.cos().powi(2);
//! #         Design { gamma: b.tan() - a.tan(), gamma_dalpha, gamma_dbeta: 1.0 / b.cos().powi(2), sin_over_gamma: a.cos() * b.cos() }
//! #     }
//! #     fn polar(&self, xi: &[f64; 3]) -> Polar {
//! #         let (x2, x3) = (xi[1] - 2.0, xi[2] - 4.0);
//! #         Polar { rho_alpha: x2.hypot(x3), alpha: x3.atan2(x2), rho_beta: xi[0].hypot(1.0), beta: xi[0].atan() }
//! #     }
//! # }
//! let run = Rk4 { dt: 1e-3 }.run(&ClosedLoop::new(&Chained), [1.0, 4.0, 6.0], 15.0, Output::Every(0.5));
//! assert!(run.stopped.is_none());
//! assert!(run.last().unwrap().error_norm() < 1e-5);
//!
//! // with nalgebra: an initial Vector3 goes in with `into()`, samples come out as vectors
//! use approx::assert_relative_eq;
//! use nalgebra::Vector3;
//! let xi0 = Vector3::new(1.0, 4.0, 6.0);
//! let run = Rk4 { dt: 1e-3 }.run(&ClosedLoop::new(&Chained), xi0.into(), 1.0, Output::Steps);
//! let last = run.last().unwrap();
//! assert_relative_eq!(last.x_vector(), last.xi_vector() - Vector3::new(3.0, 2.0, 4.0));
//! assert_relative_eq!(last.x_vector().norm(), last.error_norm());
//! ```

mod closed_loop;
mod dense;
mod dopri5;
mod drive;
mod hold;
mod noise;
mod rk4;
mod search;
mod statistics;
mod stops;
mod trajectory;

use core::fmt;

pub use closed_loop::{ClosedLoop, Coordinates, Law};
pub use dopri5::DormandPrince;
pub use hold::Hold;
pub use noise::{MeasurementNoise, NoiseSource};
pub use rk4::Rk4;
pub use statistics::{Crossing, Statistics};
pub use trajectory::{Sample, Trajectory};

use crate::error::ControlError;

/// Which instants a run records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    /// Every integration step.
    Steps,
    /// Every multiple of this interval (steps are shortened to land on them).
    Every(f64),
}

/// Why a run ended before its horizon.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SimulationError {
    /// When.
    pub t: f64,
    /// What stopped it.
    pub error: StopReason,
}

/// What ends a run early: the controller, or the integrator's step budget.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(untagged))]
pub enum StopReason {
    /// The controller is not defined at the state reached.
    Control(ControlError),
    /// An adaptive integrator made this many attempts, its most
    /// ([`DormandPrince::max_attempts`]), before the horizon.
    StepBudget {
        /// Accepted and rejected attempts.
        attempts: usize,
    },
}

impl StopReason {
    /// The controller's error, if that is what stopped the run.
    pub fn control_error(&self) -> Option<ControlError> {
        match self {
            StopReason::Control(error) => Some(*error),
            StopReason::StepBudget { .. } => None,
        }
    }
}

impl From<ControlError> for StopReason {
    fn from(error: ControlError) -> Self {
        StopReason::Control(error)
    }
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StopReason::Control(error) => error.fmt(f),
            StopReason::StepBudget { attempts } => write!(
                f,
                "the adaptive step control made {attempts} attempts, its most, before the \
                 horizon: the tolerances are too tight for this run (loosen rtol or atol)"
            ),
        }
    }
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at t = {:.6} s: {}", self.t, self.error)
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SimulationError {}
