//! What runs a polar-representation controller outside the compiler: a system declared
//! at run time (the `polar_controller!` language read from text, its law derived and
//! compiled to machine code), the paper's experiments and simulation settings, whether a
//! run can start, and run summaries.
//!
//! The `polar` program and the Python front both build on this crate; it has no command
//! line, plotting or thread pool of its own.
//!
//! # Example
//!
//! ```
//! use controller_core::{ControlledSystem, Gains};
//! use controller_runtime::declared::{self, Declared};
//!
//! let law = declared::parse(
//!     "struct Chained { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, xi1],
//!      gamma: |alpha, beta| tan(beta) - tan(alpha), omega: (-PI / 2, PI / 2) }",
//!     "chained.polar",
//! )?;
//! let system = Declared::new(law, [3.0, 2.0, 4.0], Gains::PAPER)?;
//! let control = system.control(&[1.0, 4.0, 6.0])?;
//! assert!(control.u1.is_finite() && control.u2.is_finite());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod declared;
pub mod error;
pub mod experiments;
mod nesting;
pub mod settings;
pub mod start;
pub mod summary;

pub use error::{BuildError, CheckError, Diagnostic, ReadError};
pub use nesting::MAX_NESTING;
