//! Runtime for generated polar-representation controllers.
//!
//! Code emitted by `polar_controller!` calls the [`math`] module for every elementary
//! function, so the same generated code can target `std` or a no-std math library.
//! Angles, gains, errors, integrators and the hybrid controller of Proposition 4 follow.

#![cfg_attr(not(feature = "std"), no_std)]

pub mod math;
