//! The paper's closed forms (62), (63) for System A and (72), (73) for System B, written
//! out by hand as a careful engineer would transcribe them.

use controller_core::{Control, Gains};

/// `(s, C) = (sin(β − α), cos^m(β − α))`.
fn sin_and_cos_m(alpha: f64, beta: f64, m: u32) -> (f64, f64) {
    ((beta - alpha).sin(), (beta - alpha).cos().powi(m as i32))
}

/// (ρα, α) of ξ relative to ξd.
fn polar(xi: &[f64; 3], target: &[f64; 3]) -> (f64, f64) {
    let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
    (x2.hypot(x3), x3.atan2(x2))
}

/// System A, eqs. (61)–(63), with β0 = atan ξd1.
pub fn system_a(xi: &[f64; 3], target: &[f64; 3], g: &Gains) -> Control {
    let (rho_alpha, alpha) = polar(xi, target);
    let (beta, beta0) = (xi[0].atan(), target[0].atan());
    let gamma = |a: f64, b: f64| b.tan() - a.tan();
    let (s, c_m) = sin_and_cos_m(alpha, beta, g.m);
    let u1 = -g.k1 * gamma(alpha, beta)
        - g.k2
            * (c_m / alpha.cos().powi(2))
            * (s + (1.0 / g.c) * alpha.cos() * beta.cos() * gamma(alpha, beta0));
    let u2 = -g.k2 * beta.cos() * c_m * rho_alpha;
    Control { u1, u2 }
}

/// System B, eqs. (71)–(73), with β0 = atan ξd1²; for ξ1 > 0 (√tan β = ξ1).
pub fn system_b(xi: &[f64; 3], target: &[f64; 3], g: &Gains) -> Control {
    let (rho_alpha, alpha) = polar(xi, target);
    let (beta, beta0) = ((xi[0] * xi[0]).atan(), (target[0] * target[0]).atan());
    let gamma = |a: f64, b: f64| 1.0 / (2.0 * b).tan() - 1.0 / (2.0 * a).tan();
    let (s, c_m) = sin_and_cos_m(alpha, beta, g.m);
    let bracket = -g.k1 * gamma(alpha, beta)
        + 2.0
            * g.k2
            * (s * c_m / (2.0 * alpha).sin().powi(2))
            * (1.0 + (1.0 / g.c) * gamma(alpha, beta0) / gamma(alpha, beta));
    let u1 = -(beta.sin().powi(2) / beta.tan().sqrt()) * bracket;
    let u2 = -g.k2 * beta.cos() * c_m * rho_alpha;
    Control { u1, u2 }
}
