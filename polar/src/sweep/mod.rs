//! The region of attraction (`polar sweep`): which initial states of a plane each law
//! brings to the target, how fast, and what the others have in common.
//!
//! Every cell of an N × N grid over a [`Plane`] of initial states ξ(0) is simulated with
//! Dormand–Prince (in ξ as measured, or in the error x: [`Settings::coordinates`]) and
//! sorted into a [`Category`]:
//!
//! - **converged**: the goal was reached within the horizon. For the original law the
//!   goal is ‖x‖ < `threshold` (1e-6). The hybrid law of Proposition 4 does not drive
//!   ‖x*‖ to 0 — it holds ‖x*‖ ≤ ε once in its local mode — so its goal is being in the
//!   local mode (u2 = 0, so x* stays put from then on) with ‖x*‖ ≤ ε and |x1| <
//!   `threshold`: that is, x1 → 0 and ‖x*‖ ≤ ε at the horizon.
//! - **not converged**: the run reached the horizon without reaching the goal.
//! - **stopped**: a control error ended the run (its [`ControlError`] is kept).
//! - **infeasible**: the controller is not defined at ξ(0): ρα = 0, α ∉ Ω ∪ Ω′, β ∉ Ω
//!   (eq. 48), or, for System B, sgn ξ1 ≠ sgn ξd1 (eq. 70). The hybrid law starts in its
//!   local mode when ρα(0) < ε, where the polar law is not needed.
//!
//! A run is integrated in chunks of `chunk` seconds and ends as soon as its goal is
//! reached: both goals are kept from then on (the original law's until rounding noise
//! takes over near the target, Fig. 12 — which is why it is "reached", not "held").
//!
//! # Example
//!
//! ```
//! use controller_core::simulate::Law;
//! use polar::experiments::{SystemKind, TARGET};
//! use polar::sweep::{sweep, Category, Grid, Plane, Settings};
//!
//! let grid = Grid::new(Plane::XI1_ALPHA, 2, TARGET);
//! let settings = Settings { horizon: 2.0, ..Settings::PAPER };
//! let result = sweep(SystemKind::B, Law::Original, &grid, &settings, || {})?;
//! assert_eq!(result.cells.len(), 4);
//! // α(0) = −π/2 and π/2 lie in neither Ω = (0, π/2) nor Ω′ = (−π, −π/2)
//! assert!(result.cells.iter().all(|c| c.outcome.category() == Category::Infeasible));
//! # Ok::<(), controller_core::ConfigError>(())
//! ```
//!
//! [`ControlError`]: controller_core::ControlError

mod grid;
mod report;
mod run;
#[cfg(test)]
mod tests;

pub use grid::{boundaries, distance_to_boundary, Axis, Grid, Plane};
pub use report::{
    time_span, BoundaryBin, ByCategory, Failures, GridJson, SettingsJson, SweepJson, SweepReport,
    TimeStats,
};
pub use run::{
    error_kind, law_name, outcome, sweep, sweep_system, Category, Cell, Infeasible, Outcome,
    Settings, Sweep,
};
