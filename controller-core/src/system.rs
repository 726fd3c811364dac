//! The interface every generated system implements, so runtime code (the simulator, the
//! hybrid controller, the assumption checks) works with any of them.

use crate::angle::Omega;
use crate::control::{Control, Polar};
use crate::error::ControlError;
use crate::gains::Gains;

/// What the simulator needs of a controlled system ẋ = g1(x) u1 + g2(x) u2: its vector
/// fields, its target and gains, and its control law.
///
/// Implemented by the structs `polar_controller!` generates (with [`PolarSystem`] on
/// top). States are in the original coordinates ξ; the error is x = ξ − ξd (eq. 54).
pub trait ControlledSystem {
    /// The system's name, as declared.
    fn name(&self) -> &str;

    /// The target ξd.
    fn target(&self) -> [f64; 3];

    /// The gains the controller was built with.
    fn gains(&self) -> Gains;

    /// The vector field g1(ξ) = [g11, 0, 0].
    fn g1(&self, xi: &[f64; 3]) -> [f64; 3];

    /// The vector field g2(ξ) = [g21, g22, g23].
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3];

    /// The control law u2 (eq. 27), u1 (eq. 31) at the state ξ.
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError>;

    /// The control law at the error x = ξ − ξd, computing ρα and α from x itself rather
    /// than from ξ − ξd, which cancels when x is small. This default forms ξ and calls
    /// [`ControlledSystem::control`]; generated systems override it.
    fn control_from_error(&self, x: &[f64; 3]) -> Result<Control, ControlError> {
        let target = self.target();
        self.control(&[x[0] + target[0], x[1] + target[1], x[2] + target[2]])
    }
}

/// What the paper derives from g1 and g2 at a state ξ: h1, h2 and the Lie bracket.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
    /// h1 = (g22 ∂g23/∂x1 − g23 ∂g22/∂x1) / ρβ² (eq. 14).
    pub h1: f64,
    /// h2 = g*2ᵀ J (∂g*2/∂x*) g*2 / ρβ² (eq. 15).
    pub h2: f64,
    /// The Lie bracket [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2; with g1 and g2 it spans R³
    /// exactly where h1 ≠ 0 (det[g1, g2, [g1, g2]] = g11² ρβ² h1).
    pub lie_bracket: [f64; 3],
}

/// The design function γ and what the law takes from it, at one (α, β).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// γ(α, β).
    pub gamma: f64,
    /// ∂γ/∂α.
    pub gamma_dalpha: f64,
    /// ∂γ/∂β.
    pub gamma_dbeta: f64,
    /// sin(β − α) / γ(α, β), finite across its removable singularity on α = β and
    /// α = β ⊕ π (where it takes its limit, see assumption A8).
    pub sin_over_gamma: f64,
}

/// A [`ControlledSystem`] with its derived polar-representation controller laid open:
/// what the assumption checks and the linearisation need on top of simulation — Ω, β0,
/// the polar coordinates, the [`Derived`] quantities at a state and the [`Design`]
/// function at a pair of angles.
pub trait PolarSystem: ControlledSystem {
    /// The design interval Ω of β.
    fn omega(&self) -> Omega;

    /// β0 = arg g*2 at the target (x = 0).
    fn beta0(&self) -> f64;

    /// The polar coordinates of ξ (eqs. 6–11).
    fn polar(&self, xi: &[f64; 3]) -> Polar;

    /// h1, h2 and the Lie bracket at ξ (eqs. 14, 15).
    fn derived(&self, xi: &[f64; 3]) -> Derived;

    /// γ, its partials and s/γ at (α, β).
    fn design(&self, alpha: f64, beta: f64) -> Design;
}
