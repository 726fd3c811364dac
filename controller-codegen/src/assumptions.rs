//! The `#[cfg(test)]` module generated beside each system with a `check` block: one test
//! per condition (A3–A11, the rank condition, the law's domain), the derived quantities
//! against finite differences, and the Lyapunov identity V̇2 = −c k1 γ² (eq. 35) along
//! the true closed loop. Each test runs its `controller_core::conditions::Condition` on every
//! declared region and fails with the violation's message.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use controller_core::conditions::Condition;
use controller_symbolic::ExprId;

use crate::lower::CheckRegion;

/// The `check` block of the system `name`, as constants beside `OMEGA`: its target, its
/// regions and (for a system with parameters, of the struct `params_ty`) its parameter
/// values — what the generated tests check, for a caller to check the same.
pub(crate) fn check_constants(
    name: &Ident,
    params_ty: &Ident,
    params: &[(String, ExprId)],
    check_region: &CheckRegion,
) -> TokenStream {
    let CheckRegion {
        target,
        regions,
        params: values,
    } = check_region;
    let boxes = regions.iter().map(|region| {
        let ranges = region.iter().map(|(lo, hi)| quote!((#lo, #hi)));
        quote!([#(#ranges),*])
    });
    let count = regions.len();
    let params_constant = (!params.is_empty()).then(|| {
        let fields = params.iter().zip(values).map(|((param, _), value)| {
            let field = Ident::new(param, Span::call_site());
            quote!(#field: #value)
        });
        quote! {
            /// The `check` block's parameter values.
            pub const CHECK_PARAMS: #params_ty = #params_ty { #(#fields),* };
        }
    });
    quote! {
        impl #name {
            /// The `check` block's target: the generated tests check the system there,
            /// with the paper's gains.
            pub const CHECK_TARGET: [f64; 3] = [#(#target),*];

            /// The `check` block's regions of ξ, each `[(lo, hi); 3]` (one range per
            /// component; `controller_core::conditions::Region::new` takes one), on which
            /// the generated tests check the assumptions.
            pub const CHECK_REGIONS: [[(f64, f64); 3]; #count] = [#(#boxes),*];

            #params_constant
        }
    }
}

/// The test module for the system `name`: one test per condition, each checking it on
/// the `check` block's regions at its target with the paper's gains (and its parameter
/// values, for a system with parameters).
pub(crate) fn test_module(name: &Ident, params: &[(String, ExprId)]) -> TokenStream {
    let params_argument = (!params.is_empty()).then(|| quote!(, super::#name::CHECK_PARAMS));
    let module = format_ident!("{}_assumptions", snake_case(&name.to_string()));
    let conditions = quote!(::controller_core::conditions);
    let tests = Condition::ALL.iter().map(|condition| {
        let test = Ident::new(condition.test_name(), Span::call_site());
        let condition = Ident::new(condition.variant(), Span::call_site());
        quote! {
            #[test]
            fn #test() {
                check(#conditions::Condition::#condition);
            }
        }
    });
    quote! {
        /// The paper's assumptions, checked numerically on the declared `check` regions.
        #[cfg(test)]
        mod #module {
            // the tests run on the host, with std, even for a no-std crate
            extern crate std;

            /// Prints the reports of `condition` on every region, or fails with its
            /// violation.
            fn check(condition: #conditions::Condition) {
                let system = super::#name::new(
                    super::#name::CHECK_TARGET,
                    ::controller_core::Gains::PAPER
                    #params_argument
                )
                .expect("the `check` target is feasible");
                let regions = super::#name::CHECK_REGIONS.map(#conditions::Region::new);
                match #conditions::run_certified(condition, &system, &regions) {
                    ::core::result::Result::Ok(reports) => {
                        for report in reports {
                            std::println!("{report}");
                        }
                    }
                    ::core::result::Result::Err(violation) => std::panic!("{violation}"),
                }
            }

            #(#tests)*
        }
    }
}

/// `SystemA` → `system_a`, `SystemAReversed` → `system_a_reversed`, `HTTPServer` →
/// `http_server`: a word starts at an uppercase letter after a lowercase one or a digit,
/// or before a lowercase one after an uppercase one.
pub(crate) fn snake_case(name: &str) -> String {
    let chars: Vec<char> = name.chars().collect();
    let mut snake = String::with_capacity(name.len() + 4);
    for (i, &ch) in chars.iter().enumerate() {
        let previous = i.checked_sub(1).map(|k| chars[k]);
        let next = chars.get(i + 1);
        let starts_word = ch.is_uppercase()
            && previous.is_some_and(|p| {
                p.is_lowercase()
                    || p.is_ascii_digit()
                    || (p.is_uppercase() && next.is_some_and(|n| n.is_lowercase()))
            });
        if starts_word {
            snake.push('_');
        }
        snake.extend(ch.to_lowercase());
    }
    snake
}

#[cfg(test)]
mod tests {
    use super::snake_case;

    #[test]
    fn names_become_snake_case() {
        assert_eq!(snake_case("SystemA"), "system_a");
        assert_eq!(snake_case("Unicycle"), "unicycle");
        assert_eq!(snake_case("HTTPServer"), "http_server");
        assert_eq!(snake_case("SystemAReversed"), "system_a_reversed");
        assert_eq!(snake_case("SystemA32"), "system_a32");
    }
}
