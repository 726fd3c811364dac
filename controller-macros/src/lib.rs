//! The `polar_controller!` procedural macro.
//!
//! It reads a declaration of a three-state, two-input driftless system (g1, g2, γ, Ω),
//! derives the polar-representation control law of Pazderski, Szulczyński and Kozłowski
//! (2012) with `controller-symbolic`, and emits it as straight-line Rust that calls
//! `controller-core`. The macro itself lands with the macro issue; this crate holds its
//! place in the workspace.
