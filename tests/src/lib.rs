//! Workspace-level tests of the toolkit: the paper's closed forms against generated code,
//! reproduction of its experiments, and compile-fail cases of the macro (in `tests/`).
//!
//! This library holds the references those tests and the benchmarks share: the paper's
//! closed-form laws written out by hand, once with its trigonometry and once without.

pub mod algebraic;
pub mod paper;

/// The paper's target ξd = [3, 2, 4].
pub const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
