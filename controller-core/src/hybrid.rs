//! The hybrid controller of Proposition 4 (eq. 49): the polar law away from the
//! singular set ρα = 0, and a local law for x1 alone near it.

use crate::control::Control;
use crate::error::{ConfigError, ControlError};
use crate::system::ControlledSystem;

/// Which law the hybrid controller applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Mode {
    /// ρα large enough: the polar law (27), (31).
    Polar,
    /// ρα small: u1 = −(k1/g11) x1, u2 = 0 (eq. 49), which holds x* still and drives x1 → 0.
    Local,
}

/// The switching rule: enter [`Mode::Local`] when ρα < `eps_in`, return to
/// [`Mode::Polar`] when ρα > `eps_out`. `eps_in = eps_out` is the paper's bare switch;
/// `eps_out > eps_in` adds the hysteresis it suggests against chattering.
///
/// # Example
///
/// ```
/// use controller_core::hybrid::{Hybrid, Mode};
///
/// let hybrid = Hybrid::with_hysteresis(1e-3, 2e-3)?;
/// assert_eq!(hybrid.next_mode(Mode::Polar, 0.9e-3), Mode::Local);
/// assert_eq!(hybrid.next_mode(Mode::Local, 1.5e-3), Mode::Local); // inside the band
/// assert_eq!(hybrid.next_mode(Mode::Local, 2.1e-3), Mode::Polar);
/// # Ok::<(), controller_core::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hybrid {
    /// Enter the local law below this ρα.
    pub eps_in: f64,
    /// Leave the local law above this ρα.
    pub eps_out: f64,
}

impl Hybrid {
    /// The bare switch of Proposition 4 at ρα = `eps`.
    pub fn switch(eps: f64) -> Result<Self, ConfigError> {
        Self::with_hysteresis(eps, eps)
    }

    /// A switch with a hysteresis band `[eps_in, eps_out]`.
    pub fn with_hysteresis(eps_in: f64, eps_out: f64) -> Result<Self, ConfigError> {
        let valid = eps_in.is_finite() && eps_out.is_finite() && eps_in > 0.0 && eps_out >= eps_in;
        if valid {
            Ok(Hybrid { eps_in, eps_out })
        } else {
            Err(ConfigError::Hysteresis { eps_in, eps_out })
        }
    }

    /// The mode to start in at distance `rho_alpha`.
    pub fn initial_mode(&self, rho_alpha: f64) -> Mode {
        if rho_alpha < self.eps_in {
            Mode::Local
        } else {
            Mode::Polar
        }
    }

    /// The mode after `mode` at distance `rho_alpha`.
    pub fn next_mode(&self, mode: Mode, rho_alpha: f64) -> Mode {
        match mode {
            Mode::Polar if rho_alpha < self.eps_in => Mode::Local,
            Mode::Local if rho_alpha > self.eps_out => Mode::Polar,
            unchanged => unchanged,
        }
    }

    /// The control of `mode` at the state ξ with error x: the polar law (through
    /// `polar`, which computes it in the caller's coordinates) or eq. (49).
    pub fn control_in_mode<S: ControlledSystem>(
        system: &S,
        mode: Mode,
        xi: &[f64; 3],
        x: &[f64; 3],
        polar: impl FnOnce() -> Result<Control, ControlError>,
    ) -> Result<Control, ControlError> {
        match mode {
            Mode::Polar => polar(),
            Mode::Local => local_law(system.gains().k1, system.g1(xi)[0], x[0]),
        }
    }
}

/// The local law (49): u1 = −(k1/g11) x1, u2 = 0, which holds x* still and drives
/// x1 → 0.
///
/// # Errors
///
/// [`ControlError::G11Vanishes`] where g11 is 0 or not finite, or
/// [`ControlError::NonFiniteControl`].
pub fn local_law(k1: f64, g11: f64, x1: f64) -> Result<Control, ControlError> {
    if g11 == 0.0 || !g11.is_finite() {
        return Err(ControlError::G11Vanishes { g11 });
    }
    let u1 = -(k1 / g11) * x1;
    if !u1.is_finite() {
        return Err(ControlError::NonFiniteControl { u1, u2: 0.0 });
    }
    Ok(Control { u1, u2: 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_band_must_be_positive_and_ordered() {
        assert!(Hybrid::switch(1e-3).is_ok());
        for (eps_in, eps_out) in [
            (0.0, 1.0),
            (-1e-3, 1e-3),
            (2e-3, 1e-3),
            (f64::NAN, 1.0),
            (1e-3, f64::INFINITY),
        ] {
            let error = Hybrid::with_hysteresis(eps_in, eps_out).unwrap_err();
            assert!(error.to_string().contains("0 < ε_in ≤ ε_out"), "{error}");
        }
    }

    #[test]
    fn the_bare_switch_has_no_band() {
        let hybrid = Hybrid::switch(1e-3).unwrap();
        assert_eq!(hybrid.initial_mode(0.5e-3), Mode::Local);
        assert_eq!(hybrid.next_mode(Mode::Local, 1.0001e-3), Mode::Polar);
        assert_eq!(hybrid.next_mode(Mode::Polar, 0.9999e-3), Mode::Local);
        assert_eq!(hybrid.next_mode(Mode::Polar, 1e-3), Mode::Polar);
    }
}
