//! Numerical checks of the paper's assumptions A3–A11, the rank condition, the law's
//! domain and the closed-loop identities (28), (30), (35), generic over any
//! [`PolarSystem`](crate::PolarSystem).
//!
//! `polar_controller!` emits into the user's crate one `#[cfg(test)]` test per
//! [`Condition`], named with its tag first (`a3_…`, `rank_…`, `beta_in_omega`); each calls
//! [`run`] on the declared `check` regions and fails with the [`Violation`]: the
//! condition, the worst state, the value and the bound.
//!
//! A check tests the condition on its whole set, not at its samples. States ξ come from a
//! Halton sequence over each [`Region`], angles from midpoint grids over Ω ∪ Ω′ × Ω clear
//! of the ends by 2 % of |Ω| (where γ has its poles, A11), with the diagonal α = β,
//! α = β ⊕ π added. A quantity that must not vanish may not change sign on a connected
//! set (the zero is located by bisection), and its smallest magnitude, refined from the
//! lowest samples by Nelder–Mead steps inside the set, must exceed 1e-6 of its largest;
//! a bound that must hold above is refined from the highest samples and the peaks of the
//! grid. A region that leaves the law's domain is a failure, never a skip.
//!
//! | condition | set | requires |
//! |---|---|---|
//! | [`a3_input_fields_nonvanishing`] | region | g finite, g1 = [g11, 0, 0]; g11 of one sign, min \|g11\|, min ‖g*2‖ > 1e-6 · max |
//! | [`a4_g2_depends_on_x1`] | region, and the line x* = 0 through ξd | min ‖∂g*2/∂x1‖ > 1e-6 · max (central differences) |
//! | [`a5_beta_unique_at_target`] | x1 over the region's range, which holds ξd1 | (arg g*2 ⊖ β0)/x1 of one sign and away from 0 on each side of x1 = 0 |
//! | [`a6_gamma_vanishes_only_on_the_diagonal`] | Ω ∪ Ω′ × Ω | sign changes of γ(·, β) only around β, β ⊕ π; no even zero off the diagonal; γ = 0 on it |
//! | [`a7_gamma_partials_nonvanishing`] | Ω ∪ Ω′ × Ω and the diagonal | ∂γ/∂α, ∂γ/∂β of one sign on each part, min \|·\| > 1e-6 · max |
//! | [`a8_sin_over_gamma_has_a_nonzero_limit`] | Ω ∪ Ω′ × Ω and the diagonal | finite; = sin(β − α)/γ to 1e-9; limit cos(β − α)/γβ to 1e-6, nonzero, continuous |
//! | [`a9_gamma_partials_bounded`] | Ω ∪ Ω′ × Ω | refined max \|∂γ/∂α\|, \|∂γ/∂β\| finite, ≤ 1e3 · the sampled max |
//! | [`a10_gamma_second_partials_bounded`] | Ω ∪ Ω′ × Ω | as A9, for the second partials (differences of the first) |
//! | [`a11_gamma_unbounded_at_the_ends_of_omega`] | α → each end of Ω ∪ Ω′, 7 values of β | \|γ\| grows with every decade of distance, its growth kept |
//! | [`rank_lie_bracket_spans`] | region, and the line x* = 0 | [g1, g2] = differences; det[g1, g2, [g1, g2]] = g11² ρβ² h1 of one sign, away from 0 |
//! | [`beta_in_omega`] | region | the refined extremes of β = arg g*2 inside Ω |
//! | [`alpha_in_omega_or_opposite`] | region (exactly) | x* ≠ 0, and α's arc holds no end of Ω ∪ Ω′ |
//! | [`gamma_partials_match_finite_differences`] | Ω ∪ Ω′ × Ω | ∂γ/∂α, ∂γ/∂β = 4th-order differences of γ to 1e-6 |
//! | [`h1_h2_match_finite_differences`] | region | h1, h2 = eqs. (14), (15) from differences of g2 to 1e-6 |
//! | [`polar_coordinates_match_definitions`] | region | ρα, α, ρβ, β = eqs. (6)–(11) to 1e-12 |
//! | [`lyapunov_identity`] | region | the law defined everywhere; V̇2 = −c k1 γ² (35) to 1e-6 along the closed loop |
//! | [`polar_dynamics`] | region | the law defined everywhere; ρ̇α (28) and α̇ (30) to 1e-6 |
//!
//! Comparisons are relative with a floor of 1 unless stated. [`run`] takes
//! [`REGION_SAMPLES`] states per region and [`ANGLE_SAMPLES`] angles per axis.
//!
//! # Example
//!
//! ```
//! use controller_core::conditions::Region;
//!
//! let region = Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)]);
//! let samples: Vec<[f64; 3]> = region.samples(100).collect();
//! assert_eq!(samples.len(), 100);
//! assert!(samples.iter().all(|xi| region.contains(xi)));
//! ```

mod angles;
mod bound;
pub mod certify;
mod closed_loop;
mod condition;
mod derivatives;
mod difference;
mod feasible;
mod fields;
mod growth;
mod rank;
mod refine;
mod report;
mod sampling;
#[cfg(test)]
mod tests;

pub use angles::{
    a6_gamma_vanishes_only_on_the_diagonal, a7_gamma_partials_nonvanishing,
    a8_sin_over_gamma_has_a_nonzero_limit, gamma_partials_match_finite_differences,
};
pub use closed_loop::{lyapunov_identity, lyapunov_identity_exact, polar_dynamics};
pub use condition::{
    run, run_certified, run_with_certificate, Condition, Domain, ANGLE_SAMPLES, REGION_SAMPLES,
};
pub use derivatives::{gamma_partials_match_dual_numbers, h1_h2_match_dual_numbers};
pub use feasible::{alpha_in_omega_or_opposite, beta_in_omega};
pub use fields::{
    a3_input_fields_nonvanishing, a4_g2_depends_on_x1, a5_beta_unique_at_target,
    h1_h2_match_finite_differences, polar_coordinates_match_definitions,
};
pub use growth::{
    a10_gamma_second_partials_bounded, a11_gamma_unbounded_at_the_ends_of_omega,
    a9_gamma_partials_bounded,
};
pub use rank::{distribution_matrix, rank_lie_bracket_spans};
pub use report::{Bound, Report, Violation};
pub use sampling::{Region, Samples};
