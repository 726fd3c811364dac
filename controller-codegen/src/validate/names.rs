//! The rules on names: the law's own names are reserved, and no two quantities share one.

use crate::errors::Errors;
use crate::spec::Spec;

/// Names the generated law uses for its own quantities; a state or an angle may not take
/// them, so the documentation of the law is unambiguous.
const RESERVED: [&str; 7] = ["k1", "k2", "c", "beta0", "rho_alpha", "rho_beta", "cos_m"];

/// No state or angle takes a reserved name (`state: [k1, xi2, xi3]` fails), no angle a
/// state's or a target's (`|xi1_d, beta| …` fails), no state another state's target
/// (`state: [x, x_d, y]` fails), and no parameter any of these.
pub(super) fn check_names(spec: &Spec<'_>, errors: &mut Errors) {
    let states: Vec<String> = spec.state.iter().map(ToString::to_string).collect();
    for name in spec
        .state
        .iter()
        .chain([&spec.gamma.alpha, &spec.gamma.beta])
    {
        if RESERVED.contains(&name.to_string().as_str()) {
            errors.at(
                name,
                format_args!("`{name}` is reserved for the generated law; choose another name"),
            );
        }
    }
    let targets: Vec<String> = states.iter().map(|name| format!("{name}_d")).collect();
    for angle in [spec.gamma.alpha, spec.gamma.beta] {
        let name = angle.to_string();
        if states.contains(&name) || targets.contains(&name) {
            let what = if states.contains(&name) {
                "a state"
            } else {
                "a state's target"
            };
            errors.at(
                angle,
                format_args!("the angle `{angle}` has the name of {what}; choose another name"),
            );
        }
    }
    check_param_names(spec, &states, &targets, errors);
    for name in spec.state {
        if states.contains(&format!("{name}_d")) {
            errors.at(
                name,
                format_args!("`{name}_d` names the target of `{name}`; rename that state"),
            );
        }
    }
}

/// A parameter may not take a state's name, a target's, an angle's or one of the law's,
/// e.g. `params: [xi1]` with `state: [xi1, xi2, xi3]` fails.
fn check_param_names(spec: &Spec<'_>, states: &[String], targets: &[String], errors: &mut Errors) {
    let angles = [spec.gamma.alpha.to_string(), spec.gamma.beta.to_string()];
    for param in &spec.params {
        let name = param.to_string();
        let clash = if states.contains(&name) {
            Some("a state")
        } else if targets.contains(&name) {
            Some("a state's target")
        } else if angles.contains(&name) {
            Some("an angle of `gamma`")
        } else if RESERVED.contains(&name.as_str()) {
            Some("a quantity of the generated law")
        } else {
            None
        };
        if let Some(what) = clash {
            errors.at(
                param,
                format_args!("the parameter `{name}` has the name of {what}; choose another name"),
            );
        }
    }
}
