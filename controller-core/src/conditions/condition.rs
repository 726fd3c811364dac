//! The conditions the generated tests check, one test each, named with the condition's
//! tag first (`a3_…`, `rank_…`, `beta_in_omega`) so a failure names what failed.

use super::angles::{
    a6_gamma_vanishes_only_on_the_diagonal, a7_gamma_partials_nonvanishing,
    a8_sin_over_gamma_has_a_nonzero_limit, gamma_partials_match_finite_differences,
};
use super::certify;
use super::closed_loop::{lyapunov_identity, lyapunov_identity_exact, polar_dynamics};
use super::derivatives::{gamma_partials_match_dual_numbers, h1_h2_match_dual_numbers};
use super::feasible::{alpha_in_omega_or_opposite, beta_in_omega};
use super::fields::{
    a3_input_fields_nonvanishing, a4_g2_depends_on_x1, a5_beta_unique_at_target,
    h1_h2_match_finite_differences, polar_coordinates_match_definitions,
};
use super::growth::{
    a10_gamma_second_partials_bounded, a11_gamma_unbounded_at_the_ends_of_omega,
    a9_gamma_partials_bounded,
};
use super::rank::rank_lie_bracket_spans;
use super::report::{violation, Report, Violation};
use super::sampling::Region;
use crate::enclosed::Enclosed;
use crate::system::PolarSystem;

/// States sampled per region by the checks over states.
pub const REGION_SAMPLES: usize = 1000;
/// Grid points per angle for the checks over (α, β).
pub const ANGLE_SAMPLES: usize = 200;

/// The set a condition is checked over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Domain {
    /// States ξ of the `check` regions.
    States,
    /// Angles (α, β) of Ω ∪ Ω′ × Ω.
    Angles,
}

/// Defines [`Condition`] and its table from one row per condition: the variant, its tag
/// (the generated test's prefix), the generated test's name, the set it is checked
/// over, and its statement.
macro_rules! conditions {
    ($($(#[$doc:meta])* $variant:ident $tag:literal $test:literal, $domain:ident, $statement:literal;)*) => {
        /// A condition of the paper, or an identity of the derived law, checked numerically.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize))]
        pub enum Condition {
            $($(#[$doc])* $variant,)*
        }

        impl Condition {
            /// Every condition, in the order the generated tests are written.
            pub const ALL: &'static [Condition] = &[$(Condition::$variant,)*];

            /// The variant's name, as the generated tests spell it (`A3`, `Rank`).
            pub const fn variant(self) -> &'static str {
                match self {
                    $(Condition::$variant => stringify!($variant),)*
                }
            }

            /// The tag: the generated test's prefix, the certificate's `tag` (`a3`, `rank`).
            pub const fn tag(self) -> &'static str {
                match self {
                    $(Condition::$variant => $tag,)*
                }
            }

            /// The name of its generated test, its tag first.
            pub const fn test_name(self) -> &'static str {
                match self {
                    $(Condition::$variant => $test,)*
                }
            }

            /// What it requires, as the docs state it.
            pub const fn statement(self) -> &'static str {
                match self {
                    $(Condition::$variant => $statement,)*
                }
            }

            /// The set it is checked over.
            pub const fn domain(self) -> Domain {
                match self {
                    $(Condition::$variant => Domain::$domain,)*
                }
            }
        }
    };
}

conditions! {
    /// A3: |g11| > M1 > 0 and ‖g*2‖ > M1 > 0 on the region.
    A3 "a3" "a3_input_fields_nonvanishing", States, "|g11| > M1 > 0 and ‖g*2‖ > M1 > 0 on the region";
    /// A4: ∂g*2/∂x1 ≠ 0 on the region and on the line x* = 0 through the target.
    A4 "a4" "a4_g2_depends_on_x1", States, "∂g*2/∂x1 ≠ 0 on the region and on the line x* = 0 through the target";
    /// A5: β returns to β0 only at x1 = 0.
    A5 "a5" "a5_beta_unique_at_target", States, "β returns to β0 only at x1 = 0";
    /// A6: γ = 0 only on α = β (in Ω) and α = β ⊕ π (in Ω′).
    A6 "a6" "a6_gamma_vanishes_only_on_the_diagonal", Angles, "γ = 0 only on α = β (in Ω) and α = β ⊕ π (in Ω′)";
    /// A7: |∂γ/∂α| > M2 > 0 and |∂γ/∂β| > M3 > 0, on the diagonal too.
    A7 "a7" "a7_gamma_partials_nonvanishing", Angles, "|∂γ/∂α| > M2 > 0 and |∂γ/∂β| > M3 > 0, on the diagonal too";
    /// A8: sin(β − α)/γ finite, with a nonzero limit on the diagonal.
    A8 "a8" "a8_sin_over_gamma_has_a_nonzero_limit", Angles, "sin(β − α)/γ finite, with a nonzero limit on the diagonal";
    /// A9: ∂γ/∂α and ∂γ/∂β bounded on the checked set.
    A9 "a9" "a9_gamma_partials_bounded", Angles, "∂γ/∂α and ∂γ/∂β bounded on the checked set";
    /// A10: the second partials of γ bounded on the checked set.
    A10 "a10" "a10_gamma_second_partials_bounded", Angles, "the second partials of γ bounded on the checked set";
    /// A11: γ → ∞ as α → ∂Ω (and ∂Ω′).
    A11 "a11" "a11_gamma_unbounded_at_the_ends_of_omega", Angles, "γ → ∞ as α → ∂Ω (and ∂Ω′)";
    /// rank[g1, g2, [g1, g2]] = 3, i.e. h1 ≠ 0, on the region and on x* = 0.
    Rank "rank" "rank_lie_bracket_spans", States, "rank[g1, g2, [g1, g2]] = 3, i.e. h1 ≠ 0, on the region and on x* = 0";
    /// β = arg g*2 ∈ Ω at every state of the region.
    BetaInOmega "beta_in_omega" "beta_in_omega", States, "β = arg g*2 ∈ Ω at every state of the region";
    /// ρα > 0 and α ∈ Ω ∪ Ω′ at every state of the region.
    AlphaInOmegaOrOpposite "alpha_in_omega_or_opposite" "alpha_in_omega_or_opposite", States, "ρα > 0 and α ∈ Ω ∪ Ω′ at every state of the region";
    /// ∂γ/∂α, ∂γ/∂β and the second partials equal dual-number derivatives of γ.
    GammaPartials "gamma_partials" "gamma_partials_match_dual_numbers", Angles, "∂γ/∂α, ∂γ/∂β and the second partials equal dual-number derivatives of γ";
    /// h1 and h2 equal eqs. (14), (15) with dual-number derivatives of g2.
    H1H2 "h1_h2" "h1_h2_match_dual_numbers", States, "h1 and h2 equal eqs. (14), (15) with dual-number derivatives of g2";
    /// ρα, α, ρβ, β equal eqs. (6)–(11).
    Polar "polar" "polar_coordinates_match_definitions", States, "ρα, α, ρβ, β equal eqs. (6)–(11)";
    /// V̇2 = −c k1 γ² (35) along the closed loop.
    Lyapunov "lyapunov" "lyapunov_identity", States, "V̇2 = −c k1 γ² (35) along the closed loop";
    /// ρ̇α (28) and α̇ (30) along the closed loop.
    PolarDynamics "polar_dynamics" "polar_dynamics", States, "ρ̇α (28) and α̇ (30) along the closed loop";
}

impl Condition {
    /// Whether it is checked over the states of a region (else over the angles).
    pub const fn over_states(self) -> bool {
        matches!(self.domain(), Domain::States)
    }

    /// The condition whose tag is `tag`.
    pub fn from_tag(tag: &str) -> Option<Condition> {
        Condition::ALL.iter().copied().find(|c| c.tag() == tag)
    }
}

/// Checks `condition` for `sys` on every region of `regions` (once, for a condition over
/// the angles), with [`REGION_SAMPLES`] states or [`ANGLE_SAMPLES`] angles per axis: the
/// reports, or the first violation, naming its region when there are several.
///
/// # Example
///
/// ```
/// use controller_core::conditions::{run, Condition, Region};
/// use controller_core::PolarSystem;
/// # fn demo<S: PolarSystem>(system: &S) {
/// let regions = [Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)])];
/// match run(Condition::A3, system, &regions) {
///     Ok(reports) => println!("{}", reports[0]),
///     Err(violation) => panic!("{violation}"),
/// }
/// # }
/// ```
pub fn run<S: PolarSystem>(
    condition: Condition,
    sys: &S,
    regions: &[Region],
) -> Result<Vec<Report>, Violation> {
    let Some(first) = regions.first() else {
        let message = "no region to check on".to_owned();
        return Err(violation(condition.test_name(), message));
    };
    if !condition.over_states() {
        return check_on(condition, sys, first).map(|report| vec![report]);
    }
    regions
        .iter()
        .enumerate()
        .map(|(index, region)| {
            check_on(condition, sys, region).map_err(|mut violation| {
                if regions.len() > 1 {
                    violation.message +=
                        &format!(" [region {} of {}: {region}]", index + 1, regions.len());
                }
                violation
            })
        })
        .collect()
}

/// Checks `condition` for `sys` on `regions` as the generated tests do: by branch and
/// bound over the whole set where the condition is certified ([`certify::CERTIFIED`]: a
/// pass is a proof, a failure a witness or "undecided within the budget"), the derived
/// quantities against dual numbers, the rest by sampling as [`run`].
pub fn run_certified<S: Enclosed>(
    condition: Condition,
    sys: &S,
    regions: &[Region],
) -> Result<Vec<Report>, Violation> {
    run_with_certificate(condition, sys, regions).map(|(reports, _)| reports)
}

/// [`run_certified`], with the certificate entries of a proof (none for a condition
/// checked by sampling).
///
/// # Errors
///
/// The violation, as [`run_certified`].
pub fn run_with_certificate<S: Enclosed>(
    condition: Condition,
    sys: &S,
    regions: &[Region],
) -> Result<(Vec<Report>, Vec<certify::Entry>), Violation> {
    if let Some(outcome) = certify::certify(condition, sys, regions) {
        let entries = outcome?;
        if condition == Condition::A6 {
            // γ = 0 on the diagonal itself, at the sampled points (the proof assumes it)
            run(condition, sys, regions)?;
        }
        return Ok((vec![certify::report(condition, &entries)], entries));
    }
    sampled_or_dual(condition, sys, regions).map(|reports| (reports, Vec::new()))
}

/// The conditions not certified: the derived quantities against dual numbers, the rest
/// sampled.
fn sampled_or_dual<S: Enclosed>(
    condition: Condition,
    sys: &S,
    regions: &[Region],
) -> Result<Vec<Report>, Violation> {
    match condition {
        Condition::H1H2 => regions
            .iter()
            .map(|region| h1_h2_match_dual_numbers(sys, region, REGION_SAMPLES))
            .collect(),
        Condition::GammaPartials => {
            gamma_partials_match_dual_numbers(sys, ANGLE_SAMPLES / 4).map(|r| vec![r])
        }
        Condition::Lyapunov => regions
            .iter()
            .map(|region| lyapunov_identity_exact(sys, region, REGION_SAMPLES))
            .collect(),
        _ => run(condition, sys, regions),
    }
}

/// `condition` on `region` (which the conditions over the angles do not use).
fn check_on<S: PolarSystem>(
    condition: Condition,
    sys: &S,
    region: &Region,
) -> Result<Report, Violation> {
    let (n, grid) = (REGION_SAMPLES, ANGLE_SAMPLES);
    match condition {
        Condition::A3 => a3_input_fields_nonvanishing(sys, region, n),
        Condition::A4 => a4_g2_depends_on_x1(sys, region, n),
        Condition::A5 => a5_beta_unique_at_target(sys, region, n),
        Condition::A6 => a6_gamma_vanishes_only_on_the_diagonal(sys, grid),
        Condition::A7 => a7_gamma_partials_nonvanishing(sys, grid),
        Condition::A8 => a8_sin_over_gamma_has_a_nonzero_limit(sys, grid),
        Condition::A9 => a9_gamma_partials_bounded(sys, grid),
        Condition::A10 => a10_gamma_second_partials_bounded(sys, grid),
        Condition::A11 => a11_gamma_unbounded_at_the_ends_of_omega(sys, grid),
        Condition::Rank => rank_lie_bracket_spans(sys, region, n),
        Condition::BetaInOmega => beta_in_omega(sys, region, n),
        Condition::AlphaInOmegaOrOpposite => alpha_in_omega_or_opposite(sys, region),
        Condition::GammaPartials => gamma_partials_match_finite_differences(sys, grid),
        Condition::H1H2 => h1_h2_match_finite_differences(sys, region, n),
        Condition::Polar => polar_coordinates_match_definitions(sys, region, n),
        Condition::Lyapunov => lyapunov_identity(sys, region, n),
        Condition::PolarDynamics => polar_dynamics(sys, region, n),
    }
}
