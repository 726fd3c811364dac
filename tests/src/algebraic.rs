//! The same laws with no trigonometric call: α = atan2(x3, x2) and β = atan2(g23, g22)
//! give cos α = x2/ρα, sin α = x3/ρα, tan α = x3/x2 (and likewise for β), so every
//! function of the angles is algebraic. The limit a code generator can approach.

use controller_core::{Control, Gains};

/// System A: tan β = ξ1, cos β = 1/√(1 + ξ1²), tan β0 = ξd1.
pub fn system_a(xi: &[f64; 3], target: &[f64; 3], g: &Gains) -> Control {
    let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
    let rho = (x2 * x2 + x3 * x3).sqrt();
    let cos_beta = 1.0 / (1.0 + xi[0] * xi[0]).sqrt();
    let (cos_alpha, sin_alpha) = (x2 / rho, x3 / rho);
    let sin_beta = xi[0] * cos_beta;
    let s = sin_beta * cos_alpha - cos_beta * sin_alpha;
    let c_m = (cos_beta * cos_alpha + sin_beta * sin_alpha).powi(g.m as i32);
    let tan_alpha = x3 / x2;
    let gamma = xi[0] - tan_alpha;
    let gamma0 = target[0] - tan_alpha;
    let u1 = -g.k1 * gamma
        - g.k2 * (c_m / (cos_alpha * cos_alpha)) * (s + cos_alpha * cos_beta * gamma0 / g.c);
    Control {
        u1,
        u2: -g.k2 * cos_beta * c_m * rho,
    }
}

/// System B (ξ1 > 0): tan β = ξ1², cot 2φ = (1 − tan²φ)/(2 tan φ), sin²β/√tan β =
/// ξ1³/(1 + ξ1⁴), sin² 2α = 4 x2² x3² / ρα⁴.
pub fn system_b(xi: &[f64; 3], target: &[f64; 3], g: &Gains) -> Control {
    let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
    let rho2 = x2 * x2 + x3 * x3;
    let rho = rho2.sqrt();
    let xi1_2 = xi[0] * xi[0];
    let one_plus = 1.0 + xi1_2 * xi1_2;
    let cos_beta = 1.0 / one_plus.sqrt();
    let sin_beta = xi1_2 * cos_beta;
    let (cos_alpha, sin_alpha) = (x2 / rho, x3 / rho);
    let s = sin_beta * cos_alpha - cos_beta * sin_alpha;
    let c_m = (cos_beta * cos_alpha + sin_beta * sin_alpha).powi(g.m as i32);
    let cot_2alpha = (x2 * x2 - x3 * x3) / (2.0 * x2 * x3);
    let t0 = target[0] * target[0];
    let gamma = (1.0 - xi1_2 * xi1_2) / (2.0 * xi1_2) - cot_2alpha;
    let gamma0 = (1.0 - t0 * t0) / (2.0 * t0) - cot_2alpha;
    let sin2_2alpha = 4.0 * x2 * x2 * x3 * x3 / (rho2 * rho2);
    let bracket =
        -g.k1 * gamma + 2.0 * g.k2 * (s * c_m / sin2_2alpha) * (1.0 + gamma0 / (g.c * gamma));
    let u1 = -(xi1_2 * xi[0] / one_plus) * bracket;
    Control {
        u1,
        u2: -g.k2 * cos_beta * c_m * rho,
    }
}
