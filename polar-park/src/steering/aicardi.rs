//! The Lyapunov-based polar law of Aicardi, Casalino, Bicchi and Balestrino, "Closed loop
//! steering of unicycle-like vehicles via Lyapunov techniques", IEEE Robotics &
//! Automation Magazine 2(1), 1995 — the law the paper extends.
//!
//! In the goal's frame, with e the distance to the goal, δ the bearing of goal − robot
//! and α = δ − φ the goal's bearing from the robot's heading φ, the unicycle reads
//! ė = −v cos α, α̇ = −ω + v sin α / e, δ̇ = v sin α / e, and the law
//!
//! ```text
//! v = γ e cos α,   ω = k α + γ (cos α sin α / α) (α + h δ)
//! ```
//!
//! makes V = ½ (e² + α² + h δ²) decrease: V̇ = −γ e² cos²α − k α² (γ, h, k > 0). The
//! robot drives backwards wherever cos α < 0.

use controller_core::angle::wrap;

use super::{goal_in_goal_frame, SteeringError, SteeringLaw};
use crate::unicycle::{Pose, Velocity};

/// The gains γ, h, k of Aicardi et al. (1995), all positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AicardiGains {
    /// γ: the speed gain, v = γ e cos α.
    pub gamma: f64,
    /// h: the weight of the goal's bearing δ in V.
    pub h: f64,
    /// k: the turning gain on α.
    pub k: f64,
}

impl AicardiGains {
    /// The gains of the comparison: γ = 1 as the paper's k2 = 1 sets the speed,
    /// k = 3 as its k1 = 3 the turning, h = 2.
    pub const COMPARISON: AicardiGains = AicardiGains {
        gamma: 1.0,
        h: 2.0,
        k: 3.0,
    };
}

/// Aicardi et al.'s law towards a goal heading θd.
#[derive(Clone, Copy, Debug)]
pub struct Aicardi {
    /// The gains.
    pub gains: AicardiGains,
    /// θd, rad.
    pub goal_heading: f64,
}

impl SteeringLaw for Aicardi {
    fn name(&self) -> &'static str {
        "Aicardi et al. 1995"
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let (e, delta, phi) = goal_in_goal_frame(offset, self.goal_heading)?;
        let alpha = wrap(delta - phi);
        let AicardiGains { gamma, h, k } = self.gains;
        Ok(Velocity {
            v: gamma * e * alpha.cos(),
            omega: k * alpha + gamma * alpha.cos() * sin_over(alpha) * (alpha + h * delta),
        })
    }
}

/// sin α / α, 1 at α = 0.
fn sin_over(alpha: f64) -> f64 {
    if alpha.abs() < 1e-6 {
        1.0 - alpha * alpha / 6.0
    } else {
        alpha.sin() / alpha
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// V = ½ (e² + α² + h δ²) decreases as V̇ = −γ e² cos²α − k α² along the law: a finite
    /// difference of V along the robot's own motion, at a few poses.
    #[test]
    fn the_lyapunov_function_decreases_as_published() {
        let law = Aicardi {
            gains: AicardiGains::COMPARISON,
            goal_heading: 0.4,
        };
        let AicardiGains { gamma, h, k } = law.gains;
        let lyapunov = |offset: &Pose| {
            let (e, delta, phi) = goal_in_goal_frame(offset, law.goal_heading).unwrap();
            let alpha = wrap(delta - phi);
            (0.5 * (e * e + alpha * alpha + h * delta * delta), e, alpha)
        };
        for offset in [
            Pose {
                x: 3.0,
                y: 2.0,
                theta: 0.3,
            },
            Pose {
                x: -1.0,
                y: 0.5,
                theta: -2.0,
            },
            Pose {
                x: 0.2,
                y: -1.5,
                theta: 1.0,
            },
        ] {
            let velocity = law.velocity(&offset).unwrap();
            let theta = law.goal_heading + offset.theta;
            let dt = 1e-6;
            let moved = Pose {
                x: offset.x + dt * velocity.v * theta.cos(),
                y: offset.y + dt * velocity.v * theta.sin(),
                theta: offset.theta + dt * velocity.omega,
            };
            let (v0, e, alpha) = lyapunov(&offset);
            let rate = (lyapunov(&moved).0 - v0) / dt;
            let published = -gamma * e * e * alpha.cos().powi(2) - k * alpha * alpha;
            assert_relative_eq!(rate, published, max_relative = 1e-4);
        }
    }

    #[test]
    fn the_goal_position_is_refused() {
        let law = Aicardi {
            gains: AicardiGains::COMPARISON,
            goal_heading: 0.0,
        };
        let at_goal = Pose {
            x: 0.0,
            y: 0.0,
            theta: 0.5,
        };
        assert_eq!(law.velocity(&at_goal), Err(SteeringError::AtGoalPosition));
    }
}
