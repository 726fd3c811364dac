//! Runtime for generated polar-representation controllers.
//!
//! `polar_controller!` emits, for each declared system, a struct that implements
//! [`PolarSystem`]; this crate holds what that code calls and returns:
//!
//! - [`Gains`], [`Control`] and its [`Limits`], [`Polar`], and the typed errors [`ConfigError`] and
//!   [`ControlError`];
//! - [`angle`]: `arg`, ⊕, ⊖ and the arc Ω with its opposite Ω′;
//! - [`feasibility`]: the checks of one evaluation of the law, called by the generated
//!   `control`;
//! - [`PolarSystemExt`]: every system with nalgebra's `Vector3` states, `Vector2`
//!   inputs and the input matrix G(ξ) = [g1 g2];
//! - [`linear`]: the local behaviour near α = β = β0 (eqs. 44–46), H as a nalgebra
//!   [`Matrix2`](nalgebra::Matrix2);
//! - [`conditions`] (with `std`): the evaluators of assumptions A3–A11, the rank
//!   condition, the law's domain and the closed-loop identities (28), (30), (35) that the
//!   generated tests call;
//! - [`math`]: every elementary function generated code calls, so the same code can target
//!   `std` or a no-std math library.
//!
//! Features: `std` (default) for the simulator, the checks and std's math; `approx` for
//! approximate equality of [`Control`], [`Polar`] and [`Gains`] with the approx crate;
//! `serde` for serde's `Serialize` of [`Gains`], [`Control`], the hybrid `Mode`, the
//! simulator's `Coordinates`, `Sample` and `Trajectory`, and the errors (the modes and
//! coordinates in lowercase, an error as an object tagged with its `kind` in
//! snake_case), and `Deserialize` of all but [`ConfigError`], whose names are
//! `&'static str`.
//!
//! # Example
//!
//! ```
//! use controller_core::angle::{Branch, Omega};
//! use core::f64::consts::FRAC_PI_2;
//!
//! let omega = Omega::new(-FRAC_PI_2, FRAC_PI_2);
//! assert_eq!(omega.branch(2.5), Some(Branch::Opposite));
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

pub mod angle;
// with the `approx` dev-dependency in unit tests too, so they check the impls
#[cfg(any(feature = "approx", test))]
mod approximate;
#[cfg(feature = "std")]
pub mod conditions;
mod control;
mod enclosed;
mod error;
pub mod feasibility;
mod gains;
pub mod hybrid;
pub mod linear;
pub mod math;
#[cfg(feature = "std")]
pub mod simulate;
pub mod small_error;
mod system;
mod vectors;

/// The number types the condition quantities evaluate over: `f64`, dual numbers, intervals.
pub use controller_number as number;
/// The nalgebra whose types this crate's API takes and returns, so a user's version matches.
pub use nalgebra;

pub use control::{Control, Limits, Polar};
pub use controller_number::Readable;
pub use enclosed::{AngleQuantities, Enclosed, StateQuantities};
pub use error::{ConfigError, ControlError};
pub use gains::Gains;
pub use system::{ControlledSystem, Derived, Design, PolarSystem};
pub use vectors::PolarSystemExt;
