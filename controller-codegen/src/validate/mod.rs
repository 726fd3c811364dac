//! Checking: the rules a declaration must satisfy, each reported at the user's token. Each
//! check opens with the rule and a declaration that breaks it.
//!
//! Two rounds: the rules on the names, Ω, the `check` block and the form of g1, g2 and γ,
//! reported together with the lowering's errors; then, on a declaration that passed them,
//! the rules that need the lowered expressions worked on (h1 ≢ 0, γ(β, β) ≡ 0, β0 at the
//! `check` target) — asked earlier they would only repeat a mistake already reported.

mod fields;
mod gamma;
mod names;
mod omega;
mod region;

use crate::errors::Errors;
use crate::lower::{Lowered, System};
use crate::spec::Spec;

/// Checks `lowered`, lowered from `spec` with the errors `errors`, into a [`System`],
/// reporting every failure of a round at once.
pub(crate) fn validate(
    spec: &Spec<'_>,
    lowered: Lowered,
    mut errors: Errors,
) -> syn::Result<System> {
    let system = declaration(spec, lowered, &mut errors);
    let mut system = errors.finish_some(system)?;
    let mut errors = Errors::default();
    fields::check_h1(spec, &mut system, &mut errors);
    gamma::check_on_diagonal(spec, &mut system, &mut errors);
    region::check_beta0_at_target(spec, &system, &mut errors);
    errors.finish(system)
}

/// The first round: the system, if every expression lowered and Ω is valid, with the
/// failures of the first round recorded in `errors`.
fn declaration(spec: &Spec<'_>, lowered: Lowered, errors: &mut Errors) -> Option<System> {
    names::check_names(spec, errors);
    let omega = omega::check_omega(spec, lowered.omega, errors);
    let check = lowered
        .check
        .as_ref()
        .and_then(|check| region::check_region(spec, check, errors));
    let ([Some(g11), Some(g12), Some(g13)], [Some(g21), Some(g22), Some(g23)], Some(gamma)) =
        (lowered.g1, lowered.g2, lowered.gamma)
    else {
        return None;
    };
    let system = System {
        arena: lowered.arena,
        state: lowered.state,
        params: lowered.params,
        target: lowered.target,
        g11,
        g2: [g21, g22, g23],
        alpha: lowered.alpha,
        beta: lowered.beta,
        gamma,
        omega: omega?,
        scalar: lowered.scalar,
        check,
    };
    fields::check_fields(spec, &system, [g12, g13], errors);
    gamma::check_depends_on_both(spec, &system, errors);
    Some(system)
}
