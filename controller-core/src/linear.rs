//! Local behaviour near α = β = β0 (eqs. 44–46): the matrix H, its eigenvalues, the
//! natural frequency ω0 and damping ζ, gains from a desired ω0 and ζ, and a numerical
//! Jacobian of the closed-loop angle dynamics (eqs. 30, 34) to compare with H.

use nalgebra::{Matrix2, Vector2};

use crate::error::ConfigError;
use crate::gains::Gains;
use crate::math;
use crate::system::PolarSystem;

/// A complex number `re + i·im`, for eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// The linearised (α̃, β̃) dynamics of the paper's eq. (44)–(46).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Linearization {
    /// H = [[k2, −k2], [k1 + k2 (1 + 1/c), −k1 − k2]], acting on (α̃, β̃).
    pub h: Matrix2<f64>,
    /// The roots of λ² + k1 λ + k2²/c = 0, the one with the larger real part first.
    pub eigenvalues: [Complex; 2],
    /// Natural frequency ω0 = k2/√c.
    pub omega0: f64,
    /// Damping ratio ζ = k1 √c / (2 k2).
    pub zeta: f64,
}

impl Linearization {
    /// The linearisation for `gains` (valid where ∂γ/∂α = −∂γ/∂β at (β0, β0)).
    ///
    /// The eigenvalues come from the characteristic polynomial itself, trace −k1 and
    /// determinant k2²/c, not from the entries of H: with k1 ≫ k2 the determinant of H
    /// is a difference of nearly equal products.
    ///
    /// # Example
    ///
    /// ```
    /// use approx::assert_relative_eq;
    /// use controller_core::{linear::Linearization, Gains};
    /// use nalgebra::Matrix2;
    ///
    /// let paper = Linearization::of(&Gains::PAPER); // λ² + 3λ + 2: roots −1, −2
    /// assert_eq!(paper.h, Matrix2::new(1.0, -1.0, 6.0, -4.0));
    /// assert_eq!([paper.eigenvalues[0].re, paper.eigenvalues[1].re], [-1.0, -2.0]);
    /// assert_relative_eq!(paper.h.trace(), -Gains::PAPER.k1);
    /// ```
    pub fn of(gains: &Gains) -> Self {
        let Gains { k1, k2, c, .. } = *gains;
        Linearization {
            h: Matrix2::new(k2, -k2, k1 + k2 * (1.0 + 1.0 / c), -k1 - k2),
            eigenvalues: quadratic_roots(-k1, k2 * k2 / c),
            omega0: k2 / math::sqrt(c),
            zeta: k1 * math::sqrt(c) / (2.0 * k2),
        }
    }
}

/// The gains with natural frequency `omega0` and damping `zeta` for a chosen `k2` and
/// `m`: k1 = 2ζω0 and c = (k2/ω0)², inverting ω0 = k2/√c, ζ = k1√c/(2k2).
///
/// # Example
///
/// ```
/// use approx::assert_abs_diff_eq;
/// use controller_core::{linear::{tune, Linearization}, Gains};
///
/// let gains = tune(2f64.sqrt(), 3.0 / (2.0 * 2f64.sqrt()), 1.0, 3)?;
/// let paper = Gains::PAPER;
/// assert_abs_diff_eq!(gains.k1, paper.k1, epsilon = 1e-12);
/// assert_abs_diff_eq!(gains.c, paper.c, epsilon = 1e-12);
/// # Ok::<(), controller_core::ConfigError>(())
/// ```
pub fn tune(omega0: f64, zeta: f64, k2: f64, m: u32) -> Result<Gains, ConfigError> {
    for (name, value) in [("omega0", omega0), ("zeta", zeta)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(ConfigError::Gain { name, value });
        }
    }
    let gains = Gains {
        k1: 2.0 * zeta * omega0,
        k2,
        m,
        c: (k2 / omega0) * (k2 / omega0),
    };
    match gains.validate() {
        Err(ConfigError::Gain { name, .. }) if name != "k2" => Err(ConfigError::Tuned {
            omega0,
            zeta,
            k1: gains.k1,
            c: gains.c,
        }),
        other => other.map(|()| gains),
    }
}

/// The eigenvalues of a 2×2 matrix, the one with the larger real part first.
///
/// # Example
///
/// ```
/// use approx::assert_relative_eq;
/// use controller_core::linear::eigenvalues;
/// use nalgebra::Matrix2;
///
/// // a rotation by 90° scaled by 2: ±2i
/// let [upper, lower] = eigenvalues(&Matrix2::new(0.0, -2.0, 2.0, 0.0));
/// assert_relative_eq!(upper.im, 2.0);
/// assert_relative_eq!(lower.im, -2.0);
/// assert_eq!([upper.re, lower.re], [0.0, 0.0]);
/// ```
pub fn eigenvalues(m: &Matrix2<f64>) -> [Complex; 2] {
    let det = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
    quadratic_roots(m.trace(), det)
}

/// The roots of λ² − trace λ + det = 0, the one with the larger real part first.
///
/// Real roots: the one of larger magnitude, trace/2 ± √(trace²/4 − det) with the sign of
/// trace, adds numbers of one sign; the other is det divided by it (Vieta), where
/// trace/2 ∓ √… would cancel when trace² ≫ |det|.
fn quadratic_roots(trace: f64, det: f64) -> [Complex; 2] {
    let half = trace / 2.0;
    let discriminant = half * half - det;
    if discriminant < 0.0 {
        let root = math::sqrt(-discriminant);
        return [
            Complex { re: half, im: root },
            Complex {
                re: half,
                im: -root,
            },
        ];
    }
    let root = math::sqrt(discriminant);
    let large = if half < 0.0 { half - root } else { half + root };
    let small = if large == 0.0 { 0.0 } else { det / large };
    let real = |re| Complex { re, im: 0.0 };
    if large >= small {
        [real(large), real(small)]
    } else {
        [real(small), real(large)]
    }
}

/// (α̇, β̇) of the closed loop at the angles (α, β): α̇ = −k2 s C (eq. 30) and β̇ from
/// V̇2 = −c k1 γ² (eqs. 31–34), β̇ = (−k1 γ + k2 s C γα + (k2/c)(s/γ) γ0 γ0α C) / γβ.
pub fn angle_dynamics<S: PolarSystem>(system: &S, alpha: f64, beta: f64) -> [f64; 2] {
    let Gains { k1, k2, m, c } = system.gains();
    let beta0 = system.beta0();
    let s = math::sin(beta - alpha);
    let cos_m = math::powi(math::cos(beta - alpha), m as i32);
    let (at, at_beta0) = (system.design(alpha, beta), system.design(alpha, beta0));
    let coupling = k2 * s * cos_m * at.gamma_dalpha;
    let singular = k2 / c * at.sin_over_gamma * at_beta0.gamma * at_beta0.gamma_dalpha * cos_m;
    let beta_rate = (-k1 * at.gamma + coupling + singular) / at.gamma_dbeta;
    [-k2 * s * cos_m, beta_rate]
}

/// The Jacobian ∂(α̇, β̇)/∂(α, β) of [`angle_dynamics`] at (α, β), by central
/// differences: near α = β = β0 it is H (eq. 44).
pub fn jacobian<S: PolarSystem>(system: &S, alpha: f64, beta: f64) -> Matrix2<f64> {
    const H: f64 = 1e-6;
    let column = |da: f64, db: f64| {
        let plus = Vector2::from(angle_dynamics(system, alpha + da, beta + db));
        let minus = Vector2::from(angle_dynamics(system, alpha - da, beta - db));
        (plus - minus) / (2.0 * H)
    };
    Matrix2::from_columns(&[column(H, 0.0), column(0.0, H)])
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use nalgebra::Matrix2;

    use super::*;

    /// The root of p(λ) = λ² + k1 λ + d in (−2d/k1, 0), by bisection down to adjacent
    /// floats: independent of any closed form. p changes sign there when k1² > 4d, and p
    /// evaluates to within ~ε·d near the root, where its slope is ~k1, so the root is
    /// found to a few ulps.
    /// |p(λ)| for p(λ) = λ² + k1 λ + d, relative to the sizes of its terms: ≈ 1e-16 at a
    /// root, whatever formula gave it.
    fn residual(lambda: Complex, k1: f64, d: f64) -> f64 {
        let Complex { re, im } = lambda;
        let real = re * re - im * im + k1 * re + d;
        let imaginary = 2.0 * re * im + k1 * im;
        let size = re * re + im * im + k1 * re.hypot(im) + d;
        real.hypot(imaginary) / size
    }

    fn small_root_by_bisection(k1: f64, d: f64) -> f64 {
        let p = |x: f64| x * (x + k1) + d;
        let (mut lo, mut hi) = (-2.0 * d / k1, 0.0);
        assert!(p(lo) < 0.0 && p(hi) > 0.0, "no sign change");
        loop {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                return mid;
            }
            if p(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }

    #[test]
    fn the_small_eigenvalue_does_not_cancel_when_k1_is_large() {
        // k1² ≫ k2²/c: trace/2 + √(trace²/4 − det) loses ~9 digits at k1 = 1e4 (1.1e-9
        // relative at c = 1), all but one at k1 = 1e6; and det taken from H's entries
        // instead of k2²/c loses ~12 at c = 3
        for (k1, k2, c) in [
            (1e4, 1.0, 1.0),
            (1e4, 1.0, 3.0),
            (1e6, 1.0, 1.0),
            (3.0, 1.0, 0.5),
        ] {
            let gains = Gains { k1, k2, m: 3, c };
            let [slow, fast] = Linearization::of(&gains).eigenvalues;
            let exact = small_root_by_bisection(k1, k2 * k2 / c);
            assert_relative_eq!(slow.re, exact, epsilon = 0.0, max_relative = 1e-14);
            assert!(residual(fast, k1, k2 * k2 / c) < 1e-15, "{fast:?}");
            assert_eq!((slow.im, fast.im), (0.0, 0.0));
        }
    }

    #[test]
    fn eigenvalues_of_a_matrix_keep_the_small_one() {
        // diag(1e4, 1e-4): trace/2 − √(trace²/4 − det) cancels to ~1e-9 relative
        let [large, small] = eigenvalues(&Matrix2::new(1e4, 0.0, 0.0, 1e-4));
        assert_relative_eq!(large.re, 1e4, max_relative = 1e-15);
        assert_relative_eq!(small.re, 1e-4, epsilon = 0.0, max_relative = 1e-14);
        // negative trace, larger real part first
        let [first, second] = eigenvalues(&Matrix2::new(-1e-4, 0.0, 0.0, -1e4));
        assert_relative_eq!(first.re, -1e-4, epsilon = 0.0, max_relative = 1e-14);
        assert_relative_eq!(second.re, -1e4, max_relative = 1e-15);
        // a zero trace and a zero matrix
        let [plus, minus] = eigenvalues(&Matrix2::new(0.0, 1.0, 4.0, 0.0));
        assert_eq!((plus.re, minus.re), (2.0, -2.0));
        let [a, b] = eigenvalues(&Matrix2::zeros());
        assert_eq!((a.re, a.im, b.re, b.im), (0.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn a_frequency_whose_gains_overflow_is_refused_by_its_own_name() {
        for (omega0, zeta) in [(1e-60, 1.0), (1e308, 1.0), (1.0, 1e200)] {
            let error = tune(omega0, zeta, 1.0, 3).expect_err("out of range");
            assert!(matches!(error, ConfigError::Tuned { .. }), "{error}");
            assert!(error.to_string().starts_with("omega0 = "), "{error}");
        }
        assert!(matches!(
            tune(-1.0, 1.0, 1.0, 3),
            Err(ConfigError::Gain { name: "omega0", .. })
        ));
        assert!(matches!(
            tune(1.0, 1.0, 0.0, 3),
            Err(ConfigError::Gain { name: "k2", .. })
        ));
    }

    #[test]
    fn h_has_the_characteristic_polynomial() {
        let gains = Gains {
            k1: 0.5,
            k2: 0.7,
            m: 1,
            c: 2.0,
        };
        let linear = Linearization::of(&gains);
        assert!(linear.zeta < 1.0);
        assert_relative_eq!(linear.h.trace(), -gains.k1, max_relative = 1e-15);
        assert_relative_eq!(
            linear.h.determinant(),
            gains.k2 * gains.k2 / gains.c,
            max_relative = 1e-14
        );
        // underdamped (ζ < 1): a complex pair −k1/2 ± i ω0 √(1 − ζ²)
        let [upper, lower] = linear.eigenvalues;
        let damped = linear.omega0 * (1.0 - linear.zeta * linear.zeta).sqrt();
        let d = gains.k2 * gains.k2 / gains.c;
        assert!(residual(upper, gains.k1, d) < 1e-15, "{upper:?}");
        assert_relative_eq!(upper.im, damped, max_relative = 1e-14);
        assert_relative_eq!(lower.im, -damped, max_relative = 1e-14);
    }
}
