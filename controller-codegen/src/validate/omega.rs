//! The rule on Ω: an open arc inside the circle.

use std::f64::consts::PI;

use crate::errors::Errors;
use crate::spec::Spec;
use controller_core::angle::Omega;

/// `omega: (lo, hi)`: bounds in [−π, π] with lo ≠ hi, the arc counter-clockwise from lo to
/// hi (through ±π when lo > hi, as the Ω of the paper's Fig. 1 that straddle it); e.g.
/// `omega: (-PI / 2, 4)` and `omega: (1, 1)` fail. Ω, if the bounds lowered and hold.
pub(super) fn check_omega(
    spec: &Spec<'_>,
    [lo, hi]: [Option<f64>; 2],
    errors: &mut Errors,
) -> Option<Omega> {
    let (lo, hi) = (lo?, hi?);
    let mut valid = true;
    for (value, written) in [(lo, spec.omega.0[0]), (hi, spec.omega.0[1])] {
        if !(-PI..=PI).contains(&value) {
            errors.at(
                written,
                format_args!("the bounds of `omega` must lie in [−π, π], but this one is {value}"),
            );
            valid = false;
        }
    }
    let omega = Omega::new(lo, hi);
    if valid && omega.width() <= 0.0 {
        errors.at(
            spec.omega.1,
            format_args!(
                "`omega` must be an open arc (lo, hi) of positive width, counter-clockwise \
                 from lo to hi, found ({lo:.6}, {hi:.6})"
            ),
        );
        valid = false;
    }
    valid.then_some(omega)
}
