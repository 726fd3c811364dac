//! The smooth control law for graceful motion of Park and Kuipers (ICRA 2011), composed
//! as Nav2's graceful controller composes it (`nav2_graceful_controller`,
//! `SmoothControlLaw`): what many ROS 2 robots run today.
//!
//! In the egocentric polar coordinates of the goal — r the distance to it, φ the goal's
//! heading and δ the robot's heading, both from the line of sight robot → goal — the
//! path's curvature is
//!
//! ```text
//! κ = −(1/r) [k_δ (δ − atan(−k_φ φ)) + (1 + k_φ / (1 + (k_φ φ)²)) sin δ],
//! ```
//!
//! which steers δ onto the manifold δ* = atan(−k_φ φ) at the rate ż = −k_δ (v/r) z,
//! z = δ − δ* (the paper's fast subsystem), while φ → 0 on it (the slow one). The speed
//! follows the curvature: v = v_max / (1 + β |κ|^λ), capped by v_max r / r_slow near the
//! goal, clamped to [v_min, v_max]; then ω = κ v, clamped to ±ω_max, with v reduced so
//! that the curvature is kept. Nav2's parameter names and defaults, with v_min = 0 so
//! that the law can stop.

use controller_core::angle::wrap;

use super::{SteeringError, SteeringLaw};
use crate::unicycle::{Pose, Velocity};

/// The law's parameters, under Nav2's names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParkKuipersGains {
    /// k_φ, the weight of the goal's heading in the manifold δ* = atan(−k_φ φ).
    pub k_phi: f64,
    /// k_δ, the rate at which δ is steered onto the manifold.
    pub k_delta: f64,
    /// β, how strongly the speed drops with the curvature.
    pub beta: f64,
    /// λ, the exponent of the curvature in the speed.
    pub lambda: f64,
    /// The largest forward speed, m/s.
    pub v_linear_max: f64,
    /// The least forward speed, m/s.
    pub v_linear_min: f64,
    /// The largest |ω|, rad/s.
    pub v_angular_max: f64,
    /// Within this distance of the goal the speed falls in proportion to it, m.
    pub slowdown_radius: f64,
}

impl ParkKuipersGains {
    /// Nav2's defaults, with `v_linear_min` 0 so that the law stops at the goal.
    pub const NAV2: ParkKuipersGains = ParkKuipersGains {
        k_phi: 2.0,
        k_delta: 1.0,
        beta: 0.4,
        lambda: 2.0,
        v_linear_max: 0.5,
        v_linear_min: 0.0,
        v_angular_max: 1.0,
        slowdown_radius: 1.5,
    };

    /// The paper's conditions: k_φ, k_δ > 0 (the manifold attracts and φ decays on it),
    /// β ≥ 0, λ > 0, and speeds with 0 ≤ v_min ≤ v_max, ω_max > 0 and r_slow > 0.
    pub fn stable(&self) -> bool {
        self.k_phi > 0.0
            && self.k_delta > 0.0
            && self.beta >= 0.0
            && self.lambda > 0.0
            && (0.0..=self.v_linear_max).contains(&self.v_linear_min)
            && self.v_angular_max > 0.0
            && self.slowdown_radius > 0.0
    }
}

/// The egocentric polar coordinates (r, φ, δ) of the goal, from the robot's `offset`
/// (pose − goal, world axes) and the goal's heading.
///
/// # Errors
///
/// [`SteeringError::AtGoalPosition`] at r = 0, where the line of sight is undefined.
pub fn egocentric(offset: &Pose, goal_heading: f64) -> Result<(f64, f64, f64), SteeringError> {
    let r = offset.x.hypot(offset.y);
    if r == 0.0 {
        return Err(SteeringError::AtGoalPosition);
    }
    // the line of sight robot → goal, goal − robot = −offset
    let sight = (-offset.y).atan2(-offset.x);
    let phi = wrap(goal_heading - sight);
    let delta = wrap(goal_heading + offset.theta - sight);
    Ok((r, phi, delta))
}

/// The Park–Kuipers law towards a goal heading θd.
#[derive(Clone, Copy, Debug)]
pub struct ParkKuipers {
    /// The parameters.
    pub gains: ParkKuipersGains,
    /// θd, rad.
    pub goal_heading: f64,
}

impl ParkKuipers {
    /// The curvature κ(r, φ, δ) of the path the law steers.
    pub fn curvature(&self, r: f64, phi: f64, delta: f64) -> f64 {
        let ParkKuipersGains { k_phi, k_delta, .. } = self.gains;
        let proportional = k_delta * (delta - (-k_phi * phi).atan());
        let feedback = (1.0 + k_phi / (1.0 + (k_phi * phi).powi(2))) * delta.sin();
        -(proportional + feedback) / r
    }
}

impl SteeringLaw for ParkKuipers {
    fn name(&self) -> &'static str {
        "Park–Kuipers (Nav2 graceful)"
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let (r, phi, delta) = egocentric(offset, self.goal_heading)?;
        let kappa = self.curvature(r, phi, delta);
        let g = self.gains;
        let v = g.v_linear_max / (1.0 + g.beta * kappa.abs().powf(g.lambda));
        let v = v
            .min(g.v_linear_max * r / g.slowdown_radius)
            .clamp(g.v_linear_min, g.v_linear_max);
        let omega = (kappa * v).clamp(-g.v_angular_max, g.v_angular_max);
        let v = if kappa == 0.0 { v } else { omega / kappa };
        Ok(Velocity { v, omega })
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;

    /// The pose after `t` seconds at constant (v, ω), exactly (an arc).
    fn along(offset: &Pose, goal_heading: f64, velocity: Velocity, t: f64) -> Pose {
        let theta = goal_heading + offset.theta;
        let turned = theta + velocity.omega * t;
        let (dx, dy) = if velocity.omega == 0.0 {
            (velocity.v * t * theta.cos(), velocity.v * t * theta.sin())
        } else {
            let radius = velocity.v / velocity.omega;
            (
                radius * (turned.sin() - theta.sin()),
                radius * (theta.cos() - turned.cos()),
            )
        };
        Pose {
            x: offset.x + dx,
            y: offset.y + dy,
            theta: offset.theta + velocity.omega * t,
        }
    }

    #[test]
    fn nav2s_defaults_meet_the_conditions_and_a_negative_gain_does_not() {
        assert!(ParkKuipersGains::NAV2.stable());
        let backwards = ParkKuipersGains {
            k_delta: -1.0,
            ..ParkKuipersGains::NAV2
        };
        assert!(!backwards.stable());
    }

    /// The paper's fast subsystem: along the robot's own motion under κ, the distance
    /// z = δ − atan(−k_φ φ) to the manifold decays as ż = −k_δ (v/r) z, whatever the
    /// speed (ω = κ v): checked by central differences of z along exact arcs.
    #[test]
    fn the_manifold_attracts_at_the_rate_k_delta_v_over_r() {
        let law = ParkKuipers {
            gains: ParkKuipersGains::NAV2,
            goal_heading: 0.4,
        };
        let z = |offset: &Pose| {
            let (_, phi, delta) = egocentric(offset, law.goal_heading).unwrap();
            wrap(delta - (-law.gains.k_phi * phi).atan())
        };
        for offset in [
            Pose {
                x: 3.0,
                y: 2.0,
                theta: 0.3,
            },
            Pose {
                x: -1.0,
                y: 2.5,
                theta: -2.0,
            },
            Pose {
                x: 0.4,
                y: -0.9,
                theta: 1.1,
            },
        ] {
            let (r, ..) = egocentric(&offset, law.goal_heading).unwrap();
            let velocity = law.velocity(&offset).unwrap();
            let h = 1e-5;
            let rate = (z(&along(&offset, law.goal_heading, velocity, h))
                - z(&along(&offset, law.goal_heading, velocity, -h)))
                / (2.0 * h);
            let expected = -law.gains.k_delta * velocity.v / r * z(&offset);
            assert_relative_eq!(rate, expected, max_relative = 1e-6, epsilon = 1e-9);
        }
    }

    #[test]
    fn speeds_stay_within_nav2s_limits_and_keep_the_curvature() {
        let law = ParkKuipers {
            gains: ParkKuipersGains::NAV2,
            goal_heading: 0.0,
        };
        for offset in [
            Pose {
                x: 3.0,
                y: 2.0,
                theta: 0.0,
            },
            Pose {
                x: 0.01,
                y: 0.02,
                theta: 2.0,
            },
            Pose {
                x: -5.0,
                y: 0.1,
                theta: 3.0,
            },
        ] {
            let (r, phi, delta) = egocentric(&offset, 0.0).unwrap();
            let Velocity { v, omega } = law.velocity(&offset).unwrap();
            assert!((0.0..=0.5).contains(&v), "{v}");
            assert!(omega.abs() <= 1.0, "{omega}");
            assert_relative_eq!(
                omega,
                law.curvature(r, phi, delta) * v,
                max_relative = 1e-12
            );
        }
        assert_eq!(
            law.velocity(&Pose {
                x: 0.0,
                y: 0.0,
                theta: 1.0
            }),
            Err(SteeringError::AtGoalPosition)
        );
    }
}
