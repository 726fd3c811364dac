//! Local behaviour near α = β = β0 (eqs. 44–46): the matrix H, its eigenvalues, the
//! natural frequency ω0 and damping ζ, gains from a desired ω0 and ζ, and a numerical
//! Jacobian of the closed-loop angle dynamics (eqs. 30, 34) to compare with H.

use crate::error::ConfigError;
use crate::gains::Gains;
use crate::math;
use crate::system::PolarSystem;

/// A complex number `re + i·im`, for eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// The linearised (α̃, β̃) dynamics of the paper's eq. (44)–(46).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearization {
    /// H = [[k2, −k2], [k1 + k2 (1 + 1/c), −k1 − k2]].
    pub h: [[f64; 2]; 2],
    /// The roots of λ² + k1 λ + k2²/c = 0.
    pub eigenvalues: [Complex; 2],
    /// Natural frequency ω0 = k2/√c.
    pub omega0: f64,
    /// Damping ratio ζ = k1 √c / (2 k2).
    pub zeta: f64,
}

impl Linearization {
    /// The linearisation for `gains` (valid where ∂γ/∂α = −∂γ/∂β at (β0, β0)).
    ///
    /// # Example
    ///
    /// ```
    /// use controller_core::{linear::Linearization, Gains};
    ///
    /// let paper = Linearization::of(&Gains::PAPER); // λ² + 3λ + 2: roots −1, −2
    /// assert_eq!([paper.eigenvalues[0].re, paper.eigenvalues[1].re], [-1.0, -2.0]);
    /// ```
    pub fn of(gains: &Gains) -> Self {
        let Gains { k1, k2, c, .. } = *gains;
        let h = [[k2, -k2], [k1 + k2 * (1.0 + 1.0 / c), -k1 - k2]];
        Linearization {
            h,
            eigenvalues: eigenvalues(&h),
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
/// use controller_core::{linear::{tune, Linearization}, Gains};
///
/// let gains = tune(2f64.sqrt(), 3.0 / (2.0 * 2f64.sqrt()), 1.0, 3)?;
/// let paper = Gains::PAPER;
/// assert!((gains.k1 - paper.k1).abs() < 1e-12 && (gains.c - paper.c).abs() < 1e-12);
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
    gains.validate()?;
    Ok(gains)
}

/// The eigenvalues of a 2×2 matrix, the one with the larger real part first.
pub fn eigenvalues(m: &[[f64; 2]; 2]) -> [Complex; 2] {
    let trace = m[0][0] + m[1][1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let discriminant = trace * trace / 4.0 - det;
    let half = trace / 2.0;
    if discriminant >= 0.0 {
        let root = math::sqrt(discriminant);
        [
            Complex {
                re: half + root,
                im: 0.0,
            },
            Complex {
                re: half - root,
                im: 0.0,
            },
        ]
    } else {
        let root = math::sqrt(-discriminant);
        [
            Complex { re: half, im: root },
            Complex {
                re: half,
                im: -root,
            },
        ]
    }
}

/// (α̇, β̇) of the closed loop at the angles (α, β): α̇ = −k2 s C (eq. 30) and β̇ from
/// V̇2 = −c k1 γ² (eqs. 31–34), β̇ = (−k1 γ + k2 s C γα + (k2/c)(s/γ) γ0 γ0α C) / γβ.
pub fn angle_dynamics<S: PolarSystem>(system: &S, alpha: f64, beta: f64) -> [f64; 2] {
    let Gains { k1, k2, m, c } = system.gains();
    let beta0 = system.beta0();
    let s = math::sin(beta - alpha);
    let cos_m = math::powi(math::cos(beta - alpha), m as i32);
    let gamma = system.gamma(alpha, beta);
    let gamma0 = system.gamma(alpha, beta0);
    let coupling = k2 * s * cos_m * system.gamma_dalpha(alpha, beta);
    let singular = k2 / c
        * system.sin_over_gamma(alpha, beta)
        * gamma0
        * system.gamma_dalpha(alpha, beta0)
        * cos_m;
    let beta_rate = (-k1 * gamma + coupling + singular) / system.gamma_dbeta(alpha, beta);
    [-k2 * s * cos_m, beta_rate]
}

/// The Jacobian ∂(α̇, β̇)/∂(α, β) of [`angle_dynamics`] at (α, β), by central differences.
pub fn jacobian<S: PolarSystem>(system: &S, alpha: f64, beta: f64) -> [[f64; 2]; 2] {
    const H: f64 = 1e-6;
    let column = |da: f64, db: f64| {
        let plus = angle_dynamics(system, alpha + da, beta + db);
        let minus = angle_dynamics(system, alpha - da, beta - db);
        [
            (plus[0] - minus[0]) / (2.0 * H),
            (plus[1] - minus[1]) / (2.0 * H),
        ]
    };
    let (d_alpha, d_beta) = (column(H, 0.0), column(0.0, H));
    [[d_alpha[0], d_beta[0]], [d_alpha[1], d_beta[1]]]
}
