//! Systems A (52) and B (53) of the paper, one beyond it, and System A with a defect.

use core::f64::consts::FRAC_PI_2;

use crate::angle::Omega;
use crate::conditions::closed_loop::cos_pow;
use crate::conditions::Region;
use crate::{Control, ControlError, ControlledSystem, Derived, Design, Gains, Polar, PolarSystem};

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];

/// The polar coordinates (6)–(11) about [`TARGET`] for g*2 = [g22, g23].
fn polar_about_target(xi: &[f64; 3], g22: f64, g23: f64) -> Polar {
    let (x2, x3) = (xi[1] - TARGET[1], xi[2] - TARGET[2]);
    Polar {
        rho_alpha: x2.hypot(x3),
        alpha: x3.atan2(x2),
        rho_beta: g22.hypot(g23),
        beta: g23.atan2(g22),
    }
}

/// `sys.polar(ξ)` where the law is defined: ρα > 0, β ∈ Ω, α ∈ Ω ∪ Ω′.
fn admissible<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<Polar, ControlError> {
    let (p, omega) = (sys.polar(xi), sys.omega());
    if p.rho_alpha == 0.0 {
        return Err(ControlError::RhoAlphaZero);
    }
    if !omega.contains(p.beta) {
        return Err(ControlError::BetaOutsideOmega {
            beta: p.beta,
            omega,
        });
    }
    if omega.branch(p.alpha).is_none() {
        return Err(ControlError::AlphaOutsideDomain {
            alpha: p.alpha,
            omega,
        });
    }
    Ok(p)
}

/// System A (52): g1 = [1, 0, 0], g2 = [0, 1, ξ1], γ = tan β − tan α (61).
pub(super) struct SystemA;

impl ControlledSystem for SystemA {
    fn name(&self) -> &'static str {
        "SystemA"
    }
    fn target(&self) -> [f64; 3] {
        TARGET
    }
    fn gains(&self) -> Gains {
        Gains::PAPER
    }
    fn g1(&self, _: &[f64; 3]) -> [f64; 3] {
        [1.0, 0.0, 0.0]
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        [0.0, 1.0, xi[0]]
    }
    /// The closed forms (62), (63).
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        let Polar {
            rho_alpha,
            alpha,
            beta,
            ..
        } = admissible(self, xi)?;
        let Gains { k1, k2, m, c } = self.gains();
        let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
        let (gamma, gamma0) = (
            self.design(alpha, beta).gamma,
            self.design(alpha, self.beta0()).gamma,
        );
        let inner = s + alpha.cos() * beta.cos() * gamma0 / c;
        Ok(Control {
            u1: -k1 * gamma - k2 * cos_m / alpha.cos().powi(2) * inner,
            u2: -k2 * beta.cos() * cos_m * rho_alpha,
        })
    }
}
impl SystemA {
    fn lie_bracket(&self, _xi: &[f64; 3]) -> [f64; 3] {
        [0.0, 0.0, 1.0]
    }
    fn h1(&self, xi: &[f64; 3]) -> f64 {
        1.0 / (1.0 + xi[0] * xi[0])
    }
    fn h2(&self, _xi: &[f64; 3]) -> f64 {
        0.0
    }
    fn gamma(&self, alpha: f64, beta: f64) -> f64 {
        beta.tan() - alpha.tan()
    }
    fn gamma_dalpha(&self, alpha: f64, _: f64) -> f64 {
        -1.0 / alpha.cos().powi(2)
    }
    fn gamma_dbeta(&self, _: f64, beta: f64) -> f64 {
        1.0 / beta.cos().powi(2)
    }
    fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
        alpha.cos() * beta.cos()
    }
}

impl PolarSystem for SystemA {
    fn omega(&self) -> Omega {
        Omega::new(-FRAC_PI_2, FRAC_PI_2)
    }
    fn beta0(&self) -> f64 {
        TARGET[0].atan()
    }

    fn polar(&self, xi: &[f64; 3]) -> Polar {
        polar_about_target(xi, 1.0, xi[0])
    }
    fn derived(&self, xi: &[f64; 3]) -> Derived {
        Derived {
            h1: SystemA::h1(self, xi),
            h2: SystemA::h2(self, xi),
            lie_bracket: SystemA::lie_bracket(self, xi),
        }
    }
    fn design(&self, alpha: f64, beta: f64) -> Design {
        Design {
            gamma: SystemA::gamma(self, alpha, beta),
            gamma_dalpha: SystemA::gamma_dalpha(self, alpha, beta),
            gamma_dbeta: SystemA::gamma_dbeta(self, alpha, beta),
            sin_over_gamma: SystemA::sin_over_gamma(self, alpha, beta),
        }
    }
}

/// System B (53): g1 = [1, 0, 0], g2 = [0, 1, ξ1²], γ = cot 2β − cot 2α (71).
pub(super) struct SystemB;

impl ControlledSystem for SystemB {
    fn name(&self) -> &'static str {
        "SystemB"
    }
    fn target(&self) -> [f64; 3] {
        TARGET
    }
    fn gains(&self) -> Gains {
        Gains::PAPER
    }
    fn g1(&self, _: &[f64; 3]) -> [f64; 3] {
        [1.0, 0.0, 0.0]
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        [0.0, 1.0, xi[0] * xi[0]]
    }
    /// The closed forms (72), (73), with s γ0/γ written (s/γ) γ0.
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        let Polar {
            rho_alpha,
            alpha,
            beta,
            ..
        } = admissible(self, xi)?;
        let Gains { k1, k2, m, c } = self.gains();
        let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
        let gamma0 = self.design(alpha, self.beta0()).gamma;
        let inner = s + self.design(alpha, beta).sin_over_gamma * gamma0 / c;
        let bracket = -k1 * self.design(alpha, beta).gamma
            + 2.0 * k2 * cos_m / (2.0 * alpha).sin().powi(2) * inner;
        Ok(Control {
            u1: -(beta.sin().powi(2) / beta.tan().sqrt()) * bracket,
            u2: -k2 * beta.cos() * cos_m * rho_alpha,
        })
    }
}
impl SystemB {
    fn lie_bracket(&self, xi: &[f64; 3]) -> [f64; 3] {
        [0.0, 0.0, 2.0 * xi[0]]
    }
    fn h1(&self, xi: &[f64; 3]) -> f64 {
        2.0 * xi[0] / (1.0 + xi[0].powi(4))
    }
    fn h2(&self, _xi: &[f64; 3]) -> f64 {
        0.0
    }
    fn gamma(&self, alpha: f64, beta: f64) -> f64 {
        1.0 / (2.0 * beta).tan() - 1.0 / (2.0 * alpha).tan()
    }
    fn gamma_dalpha(&self, alpha: f64, _: f64) -> f64 {
        2.0 / (2.0 * alpha).sin().powi(2)
    }
    fn gamma_dbeta(&self, _: f64, beta: f64) -> f64 {
        -2.0 / (2.0 * beta).sin().powi(2)
    }
    /// cot 2β − cot 2α = sin 2(α − β)/(sin 2α sin 2β), so s/γ = −sin 2α sin 2β / 2cos(β − α).
    fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
        -(2.0 * alpha).sin() * (2.0 * beta).sin() / (2.0 * (beta - alpha).cos())
    }
}

impl PolarSystem for SystemB {
    fn omega(&self) -> Omega {
        Omega::new(0.0, FRAC_PI_2)
    }
    fn beta0(&self) -> f64 {
        (TARGET[0] * TARGET[0]).atan()
    }

    fn polar(&self, xi: &[f64; 3]) -> Polar {
        polar_about_target(xi, 1.0, xi[0] * xi[0])
    }
    fn derived(&self, xi: &[f64; 3]) -> Derived {
        Derived {
            h1: SystemB::h1(self, xi),
            h2: SystemB::h2(self, xi),
            lie_bracket: SystemB::lie_bracket(self, xi),
        }
    }
    fn design(&self, alpha: f64, beta: f64) -> Design {
        Design {
            gamma: SystemB::gamma(self, alpha, beta),
            gamma_dalpha: SystemB::gamma_dalpha(self, alpha, beta),
            gamma_dbeta: SystemB::gamma_dbeta(self, alpha, beta),
            sin_over_gamma: SystemB::sin_over_gamma(self, alpha, beta),
        }
    }
}

/// The general law (27), (31) from a system's own h1, h2, γ and its partials.
pub(super) fn law_31<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<Control, ControlError> {
    let Polar {
        rho_alpha,
        alpha,
        rho_beta,
        beta,
    } = admissible(sys, xi)?;
    let (Gains { k1, k2, m, c }, beta0) = (sys.gains(), sys.beta0());
    let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
    let (g11, g21) = (sys.g1(xi)[0], sys.g2(xi)[0]);
    let (h1, h2) = (sys.derived(xi).h1, sys.derived(xi).h2);
    let gamma0 = sys.design(alpha, beta0).gamma;
    let bracket = -k1 * sys.design(alpha, beta).gamma
        + k2 * s * cos_m * sys.design(alpha, beta).gamma_dalpha
        + k2 / c
            * sys.design(alpha, beta).sin_over_gamma
            * gamma0
            * sys.design(alpha, beta0).gamma_dalpha
            * cos_m;
    let drift = (h2 + h1 * g21) * k2 * rho_alpha / rho_beta * cos_m;
    Ok(Control {
        u1: (bracket / sys.design(alpha, beta).gamma_dbeta + drift) / (h1 * g11),
        u2: -k2 * cos_m * rho_alpha / rho_beta,
    })
}

const SKEWED_TARGET: [f64; 3] = [1.0, 0.5, 1.0];
/// x2 > 0 (α ∈ Ω) and x2 < 0 (α ∈ Ω′), clear of x2 = 0 where α crosses ∂Ω.
pub(super) const SKEWED_REGIONS: [Region; 2] = [
    Region::new([(-1.0, 3.0), (0.75, 2.5), (-1.0, 3.0)]),
    Region::new([(-1.0, 3.0), (-1.5, 0.25), (-1.0, 3.0)]),
];

/// Beyond the paper: g11 = 2 + sin ξ2, g2 = [0.5 ξ3, 1 + 0.1 ξ3², ξ1 + 0.2 ξ2], so g21 ≠ 0
/// and h2 ≠ 0, with System A's γ and the general law (31). Its regions come close to
/// x2 = 0, where α crosses ∂Ω and u1 grows without bound.
pub(super) struct Skewed;

impl Skewed {
    /// (g22, g23).
    fn g2_star(xi: &[f64; 3]) -> (f64, f64) {
        (1.0 + 0.1 * xi[2] * xi[2], xi[0] + 0.2 * xi[1])
    }
}

impl ControlledSystem for Skewed {
    fn name(&self) -> &'static str {
        "Skewed"
    }
    fn target(&self) -> [f64; 3] {
        SKEWED_TARGET
    }
    fn gains(&self) -> Gains {
        Gains::PAPER
    }
    fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
        [2.0 + xi[1].sin(), 0.0, 0.0]
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        let (g22, g23) = Skewed::g2_star(xi);
        [0.5 * xi[2], g22, g23]
    }
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        law_31(self, xi)
    }
}
impl Skewed {
    /// g11 ∂g2/∂ξ1 − (∇g11 · g2, 0, 0) with ∇g11 = [0, cos ξ2, 0].
    fn lie_bracket(&self, xi: &[f64; 3]) -> [f64; 3] {
        let (g22, _) = Skewed::g2_star(xi);
        [-xi[1].cos() * g22, 0.0, 2.0 + xi[1].sin()]
    }
    /// ∂g*2/∂x1 = [0, 1].
    fn h1(&self, xi: &[f64; 3]) -> f64 {
        let (g22, g23) = Skewed::g2_star(xi);
        g22 / (g22 * g22 + g23 * g23)
    }
    /// ∂g*2/∂x* = [[0, 0.2 ξ3], [0.2, 0]], so b = [0.2 ξ3 g23, 0.2 g22].
    fn h2(&self, xi: &[f64; 3]) -> f64 {
        let (g22, g23) = Skewed::g2_star(xi);
        0.2 * (g22 * g22 - xi[2] * g23 * g23) / (g22 * g22 + g23 * g23)
    }
    fn gamma(&self, alpha: f64, beta: f64) -> f64 {
        SystemA.design(alpha, beta).gamma
    }
    fn gamma_dalpha(&self, alpha: f64, beta: f64) -> f64 {
        SystemA.design(alpha, beta).gamma_dalpha
    }
    fn gamma_dbeta(&self, alpha: f64, beta: f64) -> f64 {
        SystemA.design(alpha, beta).gamma_dbeta
    }
    fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
        SystemA.design(alpha, beta).sin_over_gamma
    }
}

impl PolarSystem for Skewed {
    fn omega(&self) -> Omega {
        SystemA.omega()
    }
    fn beta0(&self) -> f64 {
        let (g22, g23) = Skewed::g2_star(&SKEWED_TARGET);
        g23.atan2(g22)
    }
    fn polar(&self, xi: &[f64; 3]) -> Polar {
        let (g22, g23) = Skewed::g2_star(xi);
        let (x2, x3) = (xi[1] - SKEWED_TARGET[1], xi[2] - SKEWED_TARGET[2]);
        Polar {
            rho_alpha: x2.hypot(x3),
            alpha: x3.atan2(x2),
            rho_beta: g22.hypot(g23),
            beta: g23.atan2(g22),
        }
    }
    fn derived(&self, xi: &[f64; 3]) -> Derived {
        Derived {
            h1: Skewed::h1(self, xi),
            h2: Skewed::h2(self, xi),
            lie_bracket: Skewed::lie_bracket(self, xi),
        }
    }
    fn design(&self, alpha: f64, beta: f64) -> Design {
        Design {
            gamma: Skewed::gamma(self, alpha, beta),
            gamma_dalpha: Skewed::gamma_dalpha(self, alpha, beta),
            gamma_dbeta: Skewed::gamma_dbeta(self, alpha, beta),
            sin_over_gamma: Skewed::sin_over_gamma(self, alpha, beta),
        }
    }
}

/// One deliberate mistake in System A.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Defect {
    G11Zero,
    G2IndependentOfX1,
    BetaReturnsToBeta0,
    WrongBeta0,
    GammaExtraZero,
    GammaNotMonotone,
    NaiveSinOverGamma,
    WrongDiagonalLimit,
    GammaDbetaSign,
    WrongH2,
    WrongPolar,
    PerturbedU1,
    PerturbedU2,
}

/// System A with one [`Defect`]; every other method is System A's.
pub(super) struct Broken(pub(super) Defect);

impl ControlledSystem for Broken {
    fn name(&self) -> &'static str {
        "Broken"
    }
    fn target(&self) -> [f64; 3] {
        SystemA.target()
    }
    fn gains(&self) -> Gains {
        SystemA.gains()
    }
    fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
        match self.0 {
            Defect::G11Zero => [0.0, 0.0, 0.0],
            _ => SystemA.g1(xi),
        }
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        match self.0 {
            Defect::G2IndependentOfX1 => [0.0, 1.0, TARGET[0]],
            // g23 = 3 again at ξ1 = 2: β = β0 at x1 = −1 too
            Defect::BetaReturnsToBeta0 => [0.0, 1.0, 3.0 + (xi[0] - 3.0) * (xi[0] - 2.0)],
            _ => SystemA.g2(xi),
        }
    }
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        let u = SystemA.control(xi)?;
        Ok(match self.0 {
            Defect::PerturbedU1 => Control {
                u1: u.u1 * (1.0 + 1e-3),
                ..u
            },
            Defect::PerturbedU2 => Control {
                u2: u.u2 * (1.0 + 1e-3),
                ..u
            },
            _ => u,
        })
    }
}
impl Broken {
    fn lie_bracket(&self, xi: &[f64; 3]) -> [f64; 3] {
        match self.0 {
            Defect::G11Zero | Defect::G2IndependentOfX1 => [0.0; 3],
            Defect::BetaReturnsToBeta0 => [0.0, 0.0, 2.0 * xi[0] - 5.0],
            _ => SystemA.derived(xi).lie_bracket,
        }
    }
    fn h1(&self, xi: &[f64; 3]) -> f64 {
        SystemA.derived(xi).h1
    }
    fn h2(&self, xi: &[f64; 3]) -> f64 {
        match self.0 {
            Defect::WrongH2 => 0.1 * xi[0],
            _ => SystemA.derived(xi).h2,
        }
    }
    fn gamma(&self, alpha: f64, beta: f64) -> f64 {
        match self.0 {
            Defect::GammaExtraZero => SystemA.design(alpha, beta).gamma * (alpha - 0.2),
            Defect::GammaNotMonotone => SystemA.design(alpha, beta).gamma + 2.0 * alpha,
            _ => SystemA.design(alpha, beta).gamma,
        }
    }
    fn gamma_dalpha(&self, alpha: f64, beta: f64) -> f64 {
        match self.0 {
            Defect::GammaNotMonotone => SystemA.design(alpha, beta).gamma_dalpha + 2.0,
            _ => SystemA.design(alpha, beta).gamma_dalpha,
        }
    }
    fn gamma_dbeta(&self, alpha: f64, beta: f64) -> f64 {
        match self.0 {
            Defect::GammaDbetaSign => -SystemA.design(alpha, beta).gamma_dbeta,
            _ => SystemA.design(alpha, beta).gamma_dbeta,
        }
    }
    fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
        let exact = SystemA.design(alpha, beta).sin_over_gamma;
        match self.0 {
            Defect::NaiveSinOverGamma => (beta - alpha).sin() / Broken::gamma(self, alpha, beta),
            Defect::WrongDiagonalLimit if alpha == beta => -exact,
            _ => exact,
        }
    }
}

impl PolarSystem for Broken {
    fn omega(&self) -> Omega {
        SystemA.omega()
    }
    fn beta0(&self) -> f64 {
        match self.0 {
            Defect::WrongBeta0 => SystemA.beta0() + 1e-3,
            _ => SystemA.beta0(),
        }
    }

    fn polar(&self, xi: &[f64; 3]) -> Polar {
        let polar = SystemA.polar(xi);
        match self.0 {
            Defect::WrongPolar => Polar {
                alpha: xi[2].atan2(xi[1]),
                ..polar
            },
            _ => polar,
        }
    }
    fn derived(&self, xi: &[f64; 3]) -> Derived {
        Derived {
            h1: Broken::h1(self, xi),
            h2: Broken::h2(self, xi),
            lie_bracket: Broken::lie_bracket(self, xi),
        }
    }
    fn design(&self, alpha: f64, beta: f64) -> Design {
        Design {
            gamma: Broken::gamma(self, alpha, beta),
            gamma_dalpha: Broken::gamma_dalpha(self, alpha, beta),
            gamma_dbeta: Broken::gamma_dbeta(self, alpha, beta),
            sin_over_gamma: Broken::sin_over_gamma(self, alpha, beta),
        }
    }
}
