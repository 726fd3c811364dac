//! The rules on the vector fields g1 and g2 (eq. 2, assumptions A3 and A4, the rank
//! condition).

use controller_symbolic::ExprId;

use crate::errors::Errors;
use crate::lower::System;
use crate::spec::Spec;

/// g1 = [g11, 0, 0] (eq. 2), the first input acting on x1 alone (`g1: [1, 0, xi2]` fails);
/// A3: |g11| > 0 (`g1: [0, 0, 0]` fails) and ‖g*2‖ > 0 (`g2: [1, 0, 0]` fails, and then A4
/// cannot be asked); A4 (see [`check_a4`]).
pub(super) fn check_fields(
    spec: &Spec<'_>,
    system: &System,
    g1_rest: [ExprId; 2],
    errors: &mut Errors,
) {
    let arena = &system.arena;
    for (value, written) in g1_rest.iter().zip(&spec.g1[1..]) {
        if arena.as_constant(*value) != Some(0.0) {
            errors.at(
                written,
                "`g1` must have the form `[g11, 0, 0]`: this entry must be 0",
            );
        }
    }
    if arena.as_constant(system.g11) == Some(0.0) {
        errors.at(
            spec.g1[0],
            "`g11` is identically zero, but assumption A3 requires |g11| > 0",
        );
    }
    let [_, g22, g23] = spec.g2;
    if system.g2[1..]
        .iter()
        .all(|&g| arena.as_constant(g) == Some(0.0))
    {
        let message = "`g22` and `g23` are identically zero, but assumption A3 requires ‖g*2‖ > 0";
        errors.at(quote::quote!(#g22, #g23), message);
    } else {
        check_a4(spec, system, errors);
    }
}

/// A4: ∂g*2/∂x1 ≠ 0, e.g. `g2: [0, 1, xi2]` fails: g*2 must depend on the first state.
fn check_a4(spec: &Spec<'_>, system: &System, errors: &mut Errors) {
    let xi1 = system.arena.as_var(system.state[0]).expect("a variable");
    if !system.g2[1..]
        .iter()
        .any(|&g| system.arena.depends_on(g, xi1))
    {
        let message = format!(
            "neither `g22` nor `g23` depends on `{}`, but assumption A4 requires ∂g*2/∂x1 ≠ 0",
            spec.state[0]
        );
        let [_, g22, g23] = spec.g2;
        errors.at(quote::quote!(#g22, #g23), message);
    }
}

/// The rank condition: h1 ≢ 0, i.e. g22 ∂g23/∂x1 − g23 ∂g22/∂x1 ≢ 0 (eq. 14). For example
/// `g2: [0, exp(xi1), exp(xi1) * xi2]` fails: ξ1 scales g*2 without turning it, so u1
/// cannot steer β and det[g1, g2, [g1, g2]] = g11² ρβ² h1 vanishes everywhere.
pub(super) fn check_h1(spec: &Spec<'_>, system: &mut System, errors: &mut Errors) {
    let a = &mut system.arena;
    let xi1 = a.as_var(system.state[0]).expect("a variable");
    let [_, g22, g23] = system.g2;
    // ‖g*2‖ ≡ 0 or g*2 independent of ξ1 is reported by the first round already
    if !(a.depends_on(g22, xi1) || a.depends_on(g23, xi1)) {
        return;
    }
    let (d22, d23) = (a.diff(g22, xi1), a.diff(g23, xi1));
    let first = a.mul(g22, d23);
    let second = a.mul(g23, d22);
    let numerator = a.sub(first, second);
    if a.as_constant(numerator) == Some(0.0) {
        let [_, g22, g23] = spec.g2;
        let message = format!(
            "h1 ≡ 0: `g22` ∂g23/∂{0} − `g23` ∂g22/∂{0} simplifies to 0, so {0} scales g*2 \
             without turning it and u1 cannot steer β; the rank condition \
             rank[g1, g2, [g1, g2]] = 3 (det = g11² ρβ² h1) fails everywhere",
            spec.state[0]
        );
        errors.at(quote::quote!(#g22, #g23), message);
    }
}
