//! Typed errors: a bad configuration and an infeasible state each say what is wrong.

use core::fmt;

use crate::angle::Omega;
use crate::Gains;
use controller_number::Readable;

/// Why a controller could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "snake_case"))]
pub enum ConfigError {
    /// A gain outside [`crate::Gains::RANGE`] (not positive, not finite, or so small or
    /// large that the law overflows).
    Gain {
        /// `k1`, `k2` or `c`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// Gains tuned for ω0 and ζ (eqs. 45, 46) that fall outside [`crate::Gains::RANGE`].
    Tuned {
        /// The natural frequency asked for.
        omega0: f64,
        /// The damping asked for.
        zeta: f64,
        /// k1 = 2ζω0.
        k1: f64,
        /// c = (k2/ω0)².
        c: f64,
    },
    /// `m` must be odd (`m = 2k + 1`, so cos^m keeps the sign of cos) and fit an `i32`.
    Exponent {
        /// The value given.
        m: u32,
    },
    /// A component of the target ξd is NaN or infinite.
    NonFiniteTarget {
        /// Index of the component (0-based).
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A physical parameter of the declaration is NaN or infinite.
    NonFiniteParameter {
        /// The parameter's name, as declared.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A hybrid switch needs `0 < eps_in ≤ eps_out`, both finite.
    Hysteresis {
        /// Threshold to enter the local law.
        eps_in: f64,
        /// Threshold to leave it.
        eps_out: f64,
    },
    /// An input limit must be positive and finite.
    Limit {
        /// `u1` or `u2`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A zero-order hold's sampling period must be positive and finite.
    SamplePeriod {
        /// The value given.
        period: f64,
    },
    /// β0 = arg g*2 at the target lies outside Ω: the law (31) needs γ(α, β0).
    Beta0OutsideOmega {
        /// The value of β0.
        beta0: f64,
        /// The design interval.
        omega: Omega,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::Gain { name, value } => {
                write!(
                    f,
                    "{name} must be positive, in [{:e}, {:e}], got {}",
                    Gains::RANGE.0,
                    Gains::RANGE.1,
                    Readable(*value)
                )
            }
            ConfigError::Tuned {
                omega0,
                zeta,
                k1,
                c,
            } => write!(
                f,
                "omega0 = {} and zeta = {} give k1 = 2ζω0 = {} and c = (k2/ω0)² = {}: a gain \
                 outside [{:e}, {:e}]",
                Readable(*omega0),
                Readable(*zeta),
                Readable(*k1),
                Readable(*c),
                Gains::RANGE.0,
                Gains::RANGE.1
            ),
            ConfigError::Exponent { m } => {
                write!(f, "m must be odd (m = 2k + 1) and below 2³¹, got {m}")
            }
            ConfigError::NonFiniteTarget { index, value } => {
                write!(
                    f,
                    "target component {} is not finite: {}",
                    index + 1,
                    Readable(*value)
                )
            }
            ConfigError::NonFiniteParameter { name, value } => {
                write!(f, "parameter `{name}` is not finite: {}", Readable(*value))
            }
            ConfigError::Hysteresis { eps_in, eps_out } => write!(
                f,
                "a hybrid switch needs 0 < ε_in ≤ ε_out, both finite; got ε_in = {}, \
                 ε_out = {}",
                Readable(*eps_in),
                Readable(*eps_out)
            ),
            ConfigError::Limit { name, value } => {
                write!(
                    f,
                    "the limit on |{name}| must be positive and finite, got {}",
                    Readable(*value)
                )
            }
            ConfigError::SamplePeriod { period } => write!(
                f,
                "the sampling period must be positive and finite, got {}",
                Readable(*period)
            ),
            ConfigError::Beta0OutsideOmega { beta0, omega } => write!(
                f,
                "β0 = arg g*2 at the target = {beta0:.6} lies outside Ω = {omega}: \
                 this target is infeasible for the system"
            ),
        }
    }
}

/// Why no control could be computed at a state.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "snake_case"))]
pub enum ControlError {
    /// A component of the measured state ξ is NaN or infinite.
    NonFiniteState {
        /// Index of the component (0-based).
        index: usize,
        /// The value measured.
        value: f64,
    },
    /// ρα = ‖x*‖ = 0: α = arg x* is undefined (the singularity of the polar
    /// representation, eq. 7).
    RhoAlphaZero,
    /// β = arg g*2(x) lies outside Ω.
    BetaOutsideOmega {
        /// The value of β.
        beta: f64,
        /// The design interval.
        omega: Omega,
    },
    /// α lies in neither Ω nor Ω′ (on a boundary or outside both; eq. 48).
    AlphaOutsideDomain {
        /// The value of α.
        alpha: f64,
        /// The design interval.
        omega: Omega,
    },
    /// h1 g11 = 0 (or is not finite): u1 does not act on β here (assumptions A3, A4).
    InputGainVanishes {
        /// The value of h1 g11.
        h1_g11: f64,
    },
    /// g11 = 0 (or is not finite) here: u1 does not act on x1 (assumption A3).
    G11Vanishes {
        /// The value of g11.
        g11: f64,
    },
    /// ∂γ/∂β = 0 here (assumption A7).
    GammaDbetaVanishes,
    /// The law evaluated to a non-finite value (an overflow near a singularity).
    NonFiniteControl {
        /// The value of u1.
        u1: f64,
        /// The value of u2.
        u2: f64,
    },
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::NonFiniteState { index, value } => {
                write!(
                    f,
                    "component {} of the measured state is not finite: {}",
                    index + 1,
                    Readable(*value)
                )
            }
            ControlError::RhoAlphaZero => {
                write!(f, "ρα = ‖x*‖ = 0: α is undefined where x2 = x3 = 0")
            }
            ControlError::BetaOutsideOmega { beta, omega } => {
                write!(f, "β = arg g*2 = {beta:.6} lies outside Ω = {omega}")
            }
            ControlError::AlphaOutsideDomain { alpha, omega } => write!(
                f,
                "α = {alpha:.6} lies in neither Ω = {omega} nor Ω′ = (Ω ⊕ π) − Ω"
            ),
            ControlError::InputGainVanishes { h1_g11 } => write!(
                f,
                "h1·g11 = {} here: u1 does not act on β (assumptions A3, A4)",
                Readable(*h1_g11)
            ),
            ControlError::G11Vanishes { g11 } => {
                write!(
                    f,
                    "g11 = {} here: u1 does not act on x1 (assumption A3)",
                    Readable(*g11)
                )
            }
            ControlError::GammaDbetaVanishes => {
                write!(f, "∂γ/∂β = 0 here (assumption A7)")
            }
            ControlError::NonFiniteControl { u1, u2 } => {
                write!(
                    f,
                    "the control is not finite here: u1 = {}, u2 = {}",
                    Readable(*u1),
                    Readable(*u2)
                )
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ConfigError {}

#[cfg(feature = "std")]
impl std::error::Error for ControlError {}
