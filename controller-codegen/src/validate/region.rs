//! The rules on the `check` block: ranges that are intervals, a value for each declared
//! parameter and no other, and a target at which the controller can be built.

use controller_symbolic::Tape;

use crate::errors::Errors;
use controller_core::angle::Omega;

use crate::lower::{CheckRegion, LoweredCheck, System};
use crate::spec::Spec;

/// The `check` block as the generated tests use it, if its constants lowered and hold.
pub(super) fn check_region(
    spec: &Spec<'_>,
    lowered: &LoweredCheck,
    errors: &mut Errors,
) -> Option<CheckRegion> {
    let written = spec.check.as_ref()?;
    let regions: Vec<Option<[(f64, f64); 3]>> = lowered
        .regions
        .iter()
        .zip(&written.regions)
        .map(|(region, ranges)| {
            lift(std::array::from_fn(|k| {
                check_range(region[k], ranges[k].0, ranges[k].1, errors)
            }))
        })
        .collect();
    let params = check_params(spec, written, &lowered.params, errors);
    Some(CheckRegion {
        target: lift(lowered.target)?,
        regions: regions.into_iter().collect::<Option<_>>()?,
        params: params?,
    })
}

/// A `region` range `lo..hi` has lo < hi, e.g. `region: [5..1, 2.5..6, 4.5..8]` fails.
fn check_range(
    [lo, hi]: [Option<f64>; 2],
    lo_written: &syn::Expr,
    hi_written: &syn::Expr,
    errors: &mut Errors,
) -> Option<(f64, f64)> {
    let (a, b) = (lo?, hi?);
    if a >= b {
        errors.at(
            quote::quote!(#lo_written .. #hi_written),
            format_args!("a `region` range must have lo < hi, found {a}..{b}"),
        );
        return None;
    }
    Some((a, b))
}

/// `check`'s `params` give one constant for each declared parameter and name no other,
/// e.g. `params: { m: 1, e: 2 }` with `params: [m, d]` fails twice. The values, in
/// declaration order, if they hold.
fn check_params(
    spec: &Spec<'_>,
    written: &crate::spec::Check<'_>,
    values: &[Option<f64>],
    errors: &mut Errors,
) -> Option<Vec<f64>> {
    let mut valid = true;
    for (name, _) in &written.params {
        if !spec.params.contains(name) {
            errors.at(
                name,
                format_args!(
                    "`{name}` is not a declared parameter; `params` declares {}",
                    listed(&spec.params)
                ),
            );
            valid = false;
        }
    }
    for name in &spec.params {
        if !written.params.iter().any(|(given, _)| given == name) {
            errors.at_span(
                written.span,
                format_args!(
                    "`check` needs a value for the parameter `{name}`: `params: {{ {name}: .. }}`"
                ),
            );
            valid = false;
        }
    }
    let values: Option<Vec<f64>> = values.iter().copied().collect();
    values.filter(|_| valid)
}

/// `` `a`, `b` `` or "none".
fn listed(names: &[&syn::Ident]) -> String {
    if names.is_empty() {
        return "none".to_owned();
    }
    let quoted: Vec<String> = names.iter().map(|name| format!("`{name}`")).collect();
    quoted.join(", ")
}

/// `[Some(a), Some(b), Some(c)]` as `Some([a, b, c])`.
fn lift<T: Copy>(values: [Option<T>; 3]) -> Option<[T; 3]> {
    Some([values[0]?, values[1]?, values[2]?])
}

/// The `check` target is feasible: β0 = arg g*2(ξd) ∈ Ω, else every generated test would
/// fail to build the controller, e.g. `check: { target: [-3, 2, 4], .. }` for System B.
pub(super) fn check_beta0_at_target(spec: &Spec<'_>, system: &System, errors: &mut Errors) {
    let (Some(check), Some(written)) = (&system.check, &spec.check) else {
        return;
    };
    let a = &system.arena;
    let [_, g22, g23] = system.g2;
    let tape = Tape::new(a, &[g22, g23]);
    let mut env = vec![0.0; a.symbol_count()];
    for (var, value) in system.state.iter().zip(check.target) {
        env[a.as_var(*var).expect("a variable").index()] = value;
    }
    // g*2 may depend on parameters: the tests build the controller with `check`'s values
    for ((_, param), value) in system.params.iter().zip(&check.params) {
        env[a.as_var(*param).expect("a variable").index()] = *value;
    }
    let g = tape.eval(&env);
    let beta0 = controller_core::angle::arg(g[0], g[1]);
    let Omega { lo, hi } = system.omega;
    if !(system.omega.contains(beta0) && g[0].is_finite() && g[1].is_finite()) {
        let [t1, t2, t3] = written.target;
        let message = format!(
            "at the `check` target, β0 = arg g*2(ξd) = {beta0:.6} lies outside Ω = \
             ({lo:.6}, {hi:.6}): the controller cannot be built there"
        );
        errors.at(quote::quote!(#t1, #t2, #t3), message);
    }
}
