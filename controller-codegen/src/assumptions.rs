//! The `#[cfg(test)]` module generated beside each system with a `check` block: one test
//! per assumption (A3–A8), the derived quantities against finite differences, and the
//! Lyapunov identity V̇2 = −c k1 γ² (eq. 35) along the true closed loop. Each test calls
//! a check of `controller_core::check` and fails with that check's message.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use crate::lower::CheckRegion;

/// States sampled from the region per check.
const REGION_SAMPLES: usize = 1000;

/// Grid points per angle for the checks over (α, β).
const ANGLE_SAMPLES: usize = 200;

/// The checks: test name, and whether it samples the region (else the angle grid).
const CHECKS: [(&str, bool); 11] = [
    ("a3_input_fields_nonvanishing", true),
    ("a4_g2_depends_on_x1", true),
    ("a5_beta_unique_at_target", true),
    ("a6_gamma_vanishes_only_on_the_diagonal", false),
    ("a7_gamma_partials_nonvanishing", false),
    ("a8_sin_over_gamma_has_a_nonzero_limit", false),
    ("gamma_partials_match_finite_differences", false),
    ("h1_h2_match_finite_differences", true),
    ("polar_coordinates_match_definitions", true),
    ("lyapunov_identity", true),
    ("polar_dynamics", true),
];

/// The test module for the system `name`, checked at `target` over `region`.
pub(crate) fn test_module(name: &Ident, check_region: CheckRegion) -> TokenStream {
    let CheckRegion { target, region } = check_region;
    let module = format_ident!("{}_assumptions", snake_case(&name.to_string()));
    let check = quote!(::controller_core::check);
    let ranges = region.map(|(lo, hi)| quote!((#lo, #hi)));
    let tests = CHECKS.iter().map(|&(test, samples_region)| {
        let test = Ident::new(test, Span::call_site());
        let arguments = if samples_region {
            quote!(&system(), &REGION, #REGION_SAMPLES)
        } else {
            quote!(&system(), #ANGLE_SAMPLES)
        };
        quote! {
            #[test]
            fn #test() {
                match #check::#test(#arguments) {
                    ::core::result::Result::Ok(report) => std::println!("{report}"),
                    ::core::result::Result::Err(violation) => std::panic!("{violation}"),
                }
            }
        }
    });
    quote! {
        /// The paper's assumptions, checked numerically on the declared `check` region.
        #[cfg(test)]
        mod #module {
            // the tests run on the host, with std, even for a no-std crate
            extern crate std;

            const REGION: #check::Region = #check::Region::new([#(#ranges),*]);

            fn system() -> super::#name {
                super::#name::new([#(#target),*], ::controller_core::Gains::PAPER)
                    .expect("the `check` target is feasible")
            }

            #(#tests)*
        }
    }
}

/// `SystemA` → `system_a`.
fn snake_case(name: &str) -> String {
    let mut snake = String::with_capacity(name.len() + 4);
    let mut previous_upper = true;
    for ch in name.chars() {
        if ch.is_uppercase() && !previous_upper {
            snake.push('_');
        }
        previous_upper = ch.is_uppercase();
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
        assert_eq!(snake_case("HTTPServer"), "httpserver");
    }
}
