//! The paper's example systems, declared with `polar_controller!`, and the `polar`
//! program that reproduces its experiments.
//!
//! System A (first-order chained form, eq. 52) and System B (eq. 53) land with the macro
//! issue; the experiments and figures with the simulation issue.
