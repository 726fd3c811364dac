//! The `polar_controller!` procedural macro.
//!
//! It reads a declaration of a three-state, two-input driftless system (g1, g2, γ, Ω),
//! derives the polar-representation control law of Pazderski, Szulczyński and Kozłowski
//! (2012) at compile time and emits it as straight-line Rust calling `controller-core`
//! (which the calling crate must depend on). All the work is done by
//! `controller-codegen`; this crate only connects it to the compiler.
//!
//! ```text
//! polar_controller! {
//!     /// First-order chained system, eq. (52).
//!     pub struct SystemA {
//!         state: [xi1, xi2, xi3],
//!         g1: [1, 0, 0],
//!         g2: [0, 1, xi1],
//!         gamma: |alpha, beta| tan(beta) - tan(alpha),
//!         omega: (-PI / 2, PI / 2),
//!         check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8] },
//!     }
//! }
//! ```

use proc_macro::TokenStream;

/// Declares a system and generates its controller; see the crate documentation.
#[proc_macro]
pub fn polar_controller(input: TokenStream) -> TokenStream {
    controller_codegen::polar_controller(input.into()).into()
}
