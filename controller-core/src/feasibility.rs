//! The feasibility checks of one evaluation of the law (27), (31), in the order the
//! generated `control` and the interpreter run them: a finite state, ρα > 0, β ∈ Ω,
//! α ∈ Ω ∪ Ω′, then h1 g11 ≠ 0, ∂γ/∂β ≠ 0 and a finite result. Each failure is the
//! [`ControlError`] that says which, never a NaN in place of a control.
//!
//! The values may be `f32` or `f64`; they are widened to `f64`, exactly, for the tests
//! and the errors.
//!
//! # Example
//!
//! ```
//! use controller_core::angle::{Directions, Omega};
//! use controller_core::{feasibility, ControlError};
//! use core::f64::consts::FRAC_PI_2;
//!
//! let omega = Omega::new(-FRAC_PI_2, FRAC_PI_2);
//! let directions = Directions::of(&omega);
//! assert!(feasibility::polar(&directions, omega, 1.0, [1.0, 0.5], [-1.0, 0.2]).is_ok());
//! assert_eq!(
//!     feasibility::polar(&directions, omega, 0.0, [1.0, 0.5], [1.0, 0.0]),
//!     Err(ControlError::RhoAlphaZero)
//! );
//! ```

use crate::angle::{arg, Directions, Omega};
use crate::{Control, ControlError};

/// Every component of the measured `state` (ξ, or the error x) is finite.
///
/// # Errors
///
/// [`ControlError::NonFiniteState`] for the first component that is not.
#[inline]
pub fn state<S: Copy + Into<f64>>(state: &[S; 3]) -> Result<(), ControlError> {
    for (index, &value) in state.iter().enumerate() {
        let value: f64 = value.into();
        if !value.is_finite() {
            return Err(ControlError::NonFiniteState { index, value });
        }
    }
    Ok(())
}

/// The polar coordinates are in the law's domain: ρα > 0, β = arg g*2 ∈ Ω and
/// α = arg (x2, x3) ∈ Ω ∪ Ω′ (eqs. 16, 17), the arcs tested by the `directions` of
/// `omega`'s ends.
///
/// # Errors
///
/// [`ControlError::RhoAlphaZero`] (also for a NaN ρα), [`ControlError::BetaOutsideOmega`]
/// or [`ControlError::AlphaOutsideDomain`].
#[inline]
pub fn polar<S: Copy + Into<f64>>(
    directions: &Directions,
    omega: Omega,
    rho_alpha: S,
    [g22, g23]: [S; 2],
    [x2, x3]: [S; 2],
) -> Result<(), ControlError> {
    // ρα is a norm: zero, or NaN from an overflow, fails
    let rho_alpha: f64 = rho_alpha.into();
    if rho_alpha.is_nan() || rho_alpha <= 0.0 {
        return Err(ControlError::RhoAlphaZero);
    }
    let g2 = [g22.into(), g23.into()];
    if !directions.contains(g2) {
        let beta = arg(g2[0], g2[1]);
        return Err(ControlError::BetaOutsideOmega { beta, omega });
    }
    let x = [x2.into(), x3.into()];
    if directions.branch(x).is_none() {
        let alpha = arg(x[0], x[1]);
        return Err(ControlError::AlphaOutsideDomain { alpha, omega });
    }
    Ok(())
}

/// The control (u1, u2) of the law, if it is defined and finite: h1 g11 ≠ 0 and finite
/// (the divisor of eq. 31), ∂γ/∂β ≠ 0 (that of eq. 27).
///
/// # Errors
///
/// [`ControlError::InputGainVanishes`], [`ControlError::GammaDbetaVanishes`] or
/// [`ControlError::NonFiniteControl`].
#[inline]
pub fn control<S: Copy + Into<f64>>(
    u1: S,
    u2: S,
    h1_g11: S,
    gamma_dbeta: S,
) -> Result<Control<S>, ControlError> {
    let h1_g11_wide: f64 = h1_g11.into();
    if h1_g11_wide == 0.0 || !h1_g11_wide.is_finite() {
        return Err(ControlError::InputGainVanishes {
            h1_g11: h1_g11_wide,
        });
    }
    if gamma_dbeta.into() == 0.0 {
        return Err(ControlError::GammaDbetaVanishes);
    }
    let (u1_wide, u2_wide): (f64, f64) = (u1.into(), u2.into());
    if !(u1_wide.is_finite() && u2_wide.is_finite()) {
        return Err(ControlError::NonFiniteControl {
            u1: u1_wide,
            u2: u2_wide,
        });
    }
    Ok(Control { u1, u2 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::FRAC_PI_2;

    const OMEGA: Omega = Omega::new(-FRAC_PI_2, FRAC_PI_2);

    fn polar_at(rho_alpha: f64, g2: [f64; 2], x: [f64; 2]) -> Result<(), ControlError> {
        polar(&Directions::of(&OMEGA), OMEGA, rho_alpha, g2, x)
    }

    #[test]
    fn a_non_finite_state_component_is_named() {
        assert!(matches!(
            state(&[1.0, f64::NAN, 2.0]),
            Err(ControlError::NonFiniteState { index: 1, value }) if value.is_nan()
        ));
        assert!(matches!(
            state(&[1.0f32, 2.0, f32::INFINITY]),
            Err(ControlError::NonFiniteState { index: 2, value }) if value == f64::INFINITY
        ));
        assert_eq!(state(&[1.0, 2.0, 3.0]), Ok(()));
    }

    #[test]
    fn rho_alpha_must_be_positive() {
        for rho_alpha in [0.0, -1.0, f64::NAN] {
            assert_eq!(
                polar_at(rho_alpha, [1.0, 0.0], [1.0, 0.0]),
                Err(ControlError::RhoAlphaZero)
            );
        }
    }

    #[test]
    fn beta_outside_omega_and_alpha_on_its_boundary_are_errors() {
        assert!(matches!(
            polar_at(1.0, [-1.0, 0.0], [1.0, 0.0]),
            Err(ControlError::BetaOutsideOmega { .. })
        ));
        // α = π/2 lies on ∂Ω, in neither Ω nor Ω′
        assert!(matches!(
            polar_at(1.0, [1.0, 0.0], [0.0, 1.0]),
            Err(ControlError::AlphaOutsideDomain { .. })
        ));
        assert_eq!(polar_at(1.0, [1.0, 0.0], [-1.0, 0.3]), Ok(()));
    }

    #[test]
    fn the_control_needs_nonzero_divisors_and_a_finite_result() {
        assert_eq!(
            control(1.0, 2.0, 0.0, 1.0),
            Err(ControlError::InputGainVanishes { h1_g11: 0.0 })
        );
        assert_eq!(
            control(1.0, 2.0, 1.0, 0.0),
            Err(ControlError::GammaDbetaVanishes)
        );
        assert!(matches!(
            control(f64::INFINITY, 2.0, 1.0, 1.0),
            Err(ControlError::NonFiniteControl { .. })
        ));
        assert_eq!(
            control(1.0f32, 2.0, 1.0, 1.0),
            Ok(Control {
                u1: 1.0f32,
                u2: 2.0
            })
        );
    }
}
