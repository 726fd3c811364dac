//! The `polar` program's library: the paper's experiments, summaries, figures,
//! region-of-attraction sweeps, run-time declarations and parking, over the systems
//! declared in the [`systems`] crate.
//!
//! The declarations themselves live in `systems`, which depends on controller-core and
//! controller-macros alone; this crate adds the simulation catalogue, the plotting, the
//! sweeps and the interpreter of declarations read at run time.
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

pub mod park;
pub mod plot;
pub mod reproduce;
pub mod sampled;
pub mod sweep;
pub mod table;

// the run-time layer the Python front shares, under the paths the program has used
pub use controller_runtime::{
    declared, experiments, settings, start, summary, BuildError, CheckError, ReadError,
};

/// The tutorial of docs/tutorial.md, whose code this crate's doctests run.
#[doc = include_str!("../../docs/tutorial.md")]
pub mod tutorial {}
