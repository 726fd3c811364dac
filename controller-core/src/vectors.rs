//! States, inputs and vector fields as nalgebra vectors, for code that keeps its states in
//! `Vector3<f64>`: [`PolarSystemExt`] on every [`PolarSystem`], and `Control` ⇄ `Vector2`.
//!
//! [`PolarSystem`] itself takes `&[f64; 3]`, which a `Vector3<f64>` lends without copying
//! (`xi.as_ref()`), and the simulator's `[f64; 3]` states convert both ways with `into()`.

use nalgebra::{Matrix3x2, Scalar, Vector2, Vector3};

use crate::control::Control;
use crate::error::ControlError;
use crate::system::PolarSystem;

/// u = [u1, u2].
///
/// # Example
///
/// ```
/// use controller_core::Control;
/// use nalgebra::Vector2;
///
/// let u = Vector2::from(Control { u1: 1.5, u2: -0.5 });
/// assert_eq!(u, Vector2::new(1.5, -0.5));
/// assert_eq!(Control::from(u), Control { u1: 1.5, u2: -0.5 });
/// ```
impl<S: Scalar> From<Control<S>> for Vector2<S> {
    fn from(control: Control<S>) -> Self {
        Vector2::new(control.u1, control.u2)
    }
}

/// [u1, u2] as a [`Control`].
impl<S: Scalar> From<Vector2<S>> for Control<S> {
    fn from(u: Vector2<S>) -> Self {
        let [u1, u2] = u.into();
        Control { u1, u2 }
    }
}

/// A [`PolarSystem`] with nalgebra vectors: states ξ and errors x as `Vector3<f64>`, the
/// inputs as `Vector2<f64>`, and the input matrix G(ξ) = [g1(ξ) g2(ξ)] of ẋ = G(ξ) u
/// (eq. 1). Implemented for every system; bring it into scope to use it.
///
/// # Example
///
/// ```
/// use approx::assert_relative_eq;
/// use controller_core::PolarSystemExt;
/// use nalgebra::{Vector2, Vector3};
/// # use controller_core::{angle::Omega, Control, ControlError, ControlledSystem, Derived, Design, Gains, Polar, PolarSystem};
/// # struct Chained; // System A by hand, for the example
/// # impl ControlledSystem for Chained {
/// #     fn name(&self) -> &'static str { "A" }
/// #     fn target(&self) -> [f64; 3] { [3.0, 2.0, 4.0] }
/// #     fn gains(&self) -> Gains { Gains::PAPER }
/// #     fn g1(&self, _: &[f64; 3]) -> [f64; 3] { [1.0, 0.0, 0.0] }
/// #     fn g2(&self, xi: &[f64; 3]) -> [f64; 3] { [0.0, 1.0, xi[0]] }
/// #     fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
/// #         let p = self.polar(xi);
/// #         let (a, b, g) = (p.alpha, p.beta, Gains::PAPER);
/// #         let (s, c) = ((b - a).sin(), (b - a).cos().powi(3));
/// #         let gamma = |a: f64, b: f64| b.tan() - a.tan();
/// #         let u1 = -g.k1 * gamma(a, b) - g.k2 * c / a.cos().powi(2) * (s + a.cos() * b.cos() * gamma(a, self.beta0()) / g.c);
/// #         Ok(Control { u1, u2: -g.k2 * b.cos() * c * p.rho_alpha })
/// #     }
/// # }
/// # impl PolarSystem for Chained {
/// #     fn omega(&self) -> Omega { Omega::new(-1.5707963, 1.5707963) }
/// #     fn beta0(&self) -> f64 { 3f64.atan() }
/// #     fn derived(&self, xi: &[f64; 3]) -> Derived {
/// #         Derived { h1: 1.0 / (1.0 + xi[0] * xi[0]), h2: 0.0, lie_bracket: [0.0, 0.0, 1.0] }
/// #     }
/// #     fn design(&self, a: f64, b: f64) -> Design {
/// #         let gamma_dalpha = -1.0 / a.cos().powi(2);
/// #         Design { gamma: b.tan() - a.tan(), gamma_dalpha, gamma_dbeta: 1.0 / b.cos().powi(2), sin_over_gamma: a.cos() * b.cos() }
/// #     }
/// #     fn polar(&self, xi: &[f64; 3]) -> Polar {
/// #         let (x2, x3) = (xi[1] - 2.0, xi[2] - 4.0);
/// #         Polar { rho_alpha: x2.hypot(x3), alpha: x3.atan2(x2), rho_beta: xi[0].hypot(1.0), beta: xi[0].atan() }
/// #     }
/// # }
/// let system = Chained; // System A (eq. 52): g1 = [1, 0, 0], g2 = [0, 1, ξ1]
/// let xi = Vector3::new(2.0, 3.0, 5.5);
///
/// let u: Vector2<f64> = system.control_vector(&xi)?;
/// let from_error = system.control_from_error_vector(&(xi - system.target_vector()))?;
/// assert_relative_eq!(u, from_error, max_relative = 1e-12);
///
/// // ξ̇ = G(ξ) u = g1 u1 + g2 u2
/// let g = system.input_matrix(&xi);
/// assert_eq!(g.column(1), Vector3::new(0.0, 1.0, 2.0));
/// assert_relative_eq!(system.closed_loop_rate(&xi)?, Vector3::new(u.x, u.y, 2.0 * u.y));
///
/// // the trait's own methods borrow the vector as an array
/// assert!(system.polar(xi.as_ref()).rho_alpha > 0.0);
/// # Ok::<(), ControlError>(())
/// ```
pub trait PolarSystemExt: PolarSystem {
    /// The target ξd.
    fn target_vector(&self) -> Vector3<f64> {
        self.target().into()
    }

    /// G(ξ) = [g1(ξ) g2(ξ)], so that ξ̇ = G(ξ) u (eq. 1).
    fn input_matrix(&self, xi: &Vector3<f64>) -> Matrix3x2<f64> {
        let (g1, g2) = (self.g1(xi.as_ref()), self.g2(xi.as_ref()));
        Matrix3x2::from_columns(&[g1.into(), g2.into()])
    }

    /// The control law u = [u1, u2] at the state ξ (eqs. 27, 31).
    fn control_vector(&self, xi: &Vector3<f64>) -> Result<Vector2<f64>, ControlError> {
        self.control(xi.as_ref()).map(Vector2::from)
    }

    /// The control law at the error x = ξ − ξd, as
    /// [`ControlledSystem::control_from_error`](crate::ControlledSystem::control_from_error).
    fn control_from_error_vector(&self, x: &Vector3<f64>) -> Result<Vector2<f64>, ControlError> {
        self.control_from_error(x.as_ref()).map(Vector2::from)
    }

    /// ξ̇ = G(ξ) u(ξ) under the original law (27), (31): the closed loop's vector field.
    fn closed_loop_rate(&self, xi: &Vector3<f64>) -> Result<Vector3<f64>, ControlError> {
        Ok(self.input_matrix(xi) * self.control_vector(xi)?)
    }
}

impl<S: PolarSystem + ?Sized> PolarSystemExt for S {}
