//! The `polar` program's library, by wings: [`reproduce`] (the paper's experiments,
//! figures and summaries), [`park`] (a differential-drive robot and the steering laws it
//! is compared with), [`sweep`] (regions of attraction), [`sampled`] (sampled-data
//! control) and [`plot`] (every figure), over the systems declared in the [`systems`]
//! crate.
//!
//! The declarations themselves live in `systems`, which depends on controller-core and
//! controller-macros alone. The catalogue of experiments, the run-time declarations, the
//! settings and the summaries come from controller-runtime, which the Python front
//! shares, and are re-exported here under the paths the program has used.
//!
//! # Example
//!
//! ```
//! use polar::experiments::{catalogue, SystemKind};
//!
//! let experiment = catalogue()
//!     .into_iter()
//!     .find(|experiment| experiment.system == SystemKind::A)
//!     .unwrap();
//! assert!(experiment.simulation.horizon > 0.0);
//! ```

pub mod plot;
pub mod reproduce;
pub mod sampled;
pub mod sweep;
pub mod table;

/// The parking robot and its steering laws (the polar-park crate, which the Python front
/// shares), under the paths they have had.
pub use polar_park as park;
/// The steering laws `polar park --compare` drives.
pub use polar_park::steering;

// the run-time layer the Python front shares, under the paths the program has used
pub use controller_runtime::{
    declared, experiments, settings, start, summary, BuildError, CheckError, ReadError,
};

/// The tutorial of docs/tutorial.md, whose code this crate's doctests run.
#[doc = include_str!("../../docs/tutorial.md")]
pub mod tutorial {}
