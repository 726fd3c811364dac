//! The linear polar law of the robotics textbooks — Siegwart and Nourbakhsh,
//! *Introduction to Autonomous Mobile Robots* (2004), Section 3.6.2.4; Corke, *Robotics,
//! Vision and Control* ("moving to a pose") — the one robotics code libraries ship as
//! "move to pose".
//!
//! With ρ the distance to the goal, α the goal's bearing from the robot's heading and
//! β = −θ − α (the goal's heading taken as 0; here −φ − α with φ = θ − θd):
//!
//! ```text
//! v = kρ ρ,   ω = kα α + kβ β,
//! ```
//!
//! locally exponentially stable for kρ > 0, kβ < 0, kα − kρ > 0, and the robot keeps its
//! direction of travel when kα + 5/3 kβ − 2/π kρ > 0 (Siegwart's "strong stability"
//! condition). **Reversing:** the law drives forward only, for α ∈ (−π/2, π/2]; a goal
//! behind the robot is reached backwards by redefining its forward direction once, at the
//! start (Siegwart): the law runs on the robot and the goal turned by π (α ⊖ π, the same
//! β = −φ − α) and v is negated. Negating v alone, with α and β kept, is a known bug of
//! a widely used implementation (PythonRobotics issue #877, fixed in pull request #1168).

use controller_core::angle::wrap;

use super::{goal_in_goal_frame, SteeringError, SteeringLaw};
use crate::unicycle::{Pose, Velocity};

/// The gains kρ, kα, kβ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextbookGains {
    /// kρ > 0.
    pub k_rho: f64,
    /// kα, with kα − kρ > 0.
    pub k_alpha: f64,
    /// kβ < 0.
    pub k_beta: f64,
}

impl TextbookGains {
    /// Siegwart and Nourbakhsh's example gains, (kρ, kα, kβ) = (3, 8, −1.5): stable
    /// (kα − kρ = 5) and strongly so (kα + 5/3 kβ − 2/π kρ = 3.59).
    pub const SIEGWART: TextbookGains = TextbookGains {
        k_rho: 3.0,
        k_alpha: 8.0,
        k_beta: -1.5,
    };

    /// kρ > 0, kβ < 0, kα − kρ > 0: the closed loop linearised at the goal is stable.
    pub fn stable(&self) -> bool {
        self.k_rho > 0.0 && self.k_beta < 0.0 && self.k_alpha - self.k_rho > 0.0
    }
}

/// The textbook law towards a goal heading θd, in the direction chosen at the start.
#[derive(Clone, Copy, Debug)]
pub struct Textbook {
    /// The gains.
    pub gains: TextbookGains,
    /// θd, rad.
    pub goal_heading: f64,
    /// Whether the robot drives backwards (the goal was behind it at the start).
    pub backwards: bool,
}

impl Textbook {
    /// The law from `start` (an offset from the goal), driving backwards if the goal is
    /// behind the robot there.
    ///
    /// # Errors
    ///
    /// [`SteeringError::AtGoalPosition`] at the goal's position.
    pub fn from_start(
        gains: TextbookGains,
        goal_heading: f64,
        start: &Pose,
    ) -> Result<Self, SteeringError> {
        let (_, delta, phi) = goal_in_goal_frame(start, goal_heading)?;
        let alpha = wrap(delta - phi);
        Ok(Textbook {
            gains,
            goal_heading,
            backwards: alpha.abs() > std::f64::consts::FRAC_PI_2,
        })
    }
}

impl SteeringLaw for Textbook {
    fn name(&self) -> &'static str {
        "textbook linear (Siegwart)"
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let (rho, delta, phi) = goal_in_goal_frame(offset, self.goal_heading)?;
        let (alpha, sign) = match self.backwards {
            false => (wrap(delta - phi), 1.0),
            true => (wrap(delta - phi - std::f64::consts::PI), -1.0),
        };
        let beta = wrap(-wrap(phi) - alpha);
        let TextbookGains {
            k_rho,
            k_alpha,
            k_beta,
        } = self.gains;
        Ok(Velocity {
            v: sign * k_rho * rho,
            omega: k_alpha * alpha + k_beta * beta,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn siegwarts_gains_meet_the_stability_condition_and_others_do_not() {
        assert!(TextbookGains::SIEGWART.stable());
        let slow_turn = TextbookGains {
            k_alpha: 2.0,
            ..TextbookGains::SIEGWART
        };
        assert!(!slow_turn.stable());
    }

    /// Siegwart's closed loop in (ρ, α, β): ρ̇ = −kρ ρ cos α, α̇ = kρ sin α − kα α − kβ β,
    /// β̇ = −kρ sin α — held against a finite difference along the robot's motion.
    #[test]
    fn the_polar_closed_loop_is_siegwarts() {
        let law = Textbook {
            gains: TextbookGains::SIEGWART,
            goal_heading: -0.3,
            backwards: false,
        };
        let TextbookGains {
            k_rho,
            k_alpha,
            k_beta,
        } = law.gains;
        let polar = |offset: &Pose| {
            let (rho, delta, phi) = goal_in_goal_frame(offset, law.goal_heading).unwrap();
            let alpha = wrap(delta - phi);
            [rho, alpha, wrap(-phi - alpha)]
        };
        let offset = Pose {
            x: -2.0,
            y: -1.0,
            theta: 0.2,
        };
        let velocity = law.velocity(&offset).unwrap();
        let theta = law.goal_heading + offset.theta;
        let dt = 1e-7;
        let moved = Pose {
            x: offset.x + dt * velocity.v * theta.cos(),
            y: offset.y + dt * velocity.v * theta.sin(),
            theta: offset.theta + dt * velocity.omega,
        };
        let ([rho, alpha, beta], after) = (polar(&offset), polar(&moved));
        let rates = [0, 1, 2].map(|i| (after[i] - [rho, alpha, beta][i]) / dt);
        assert_relative_eq!(rates[0], -k_rho * rho * alpha.cos(), max_relative = 1e-5);
        assert_relative_eq!(
            rates[1],
            k_rho * alpha.sin() - k_alpha * alpha - k_beta * beta,
            max_relative = 1e-5
        );
        assert_relative_eq!(rates[2], -k_rho * alpha.sin(), max_relative = 1e-5);
    }

    #[test]
    fn a_goal_behind_the_robot_is_reached_backwards() {
        // facing +x with the goal 3 m behind: α = π, so the law reverses straight back
        let start = Pose {
            x: 3.0,
            y: 0.0,
            theta: 0.0,
        };
        let law = Textbook::from_start(TextbookGains::SIEGWART, 0.0, &start).unwrap();
        assert!(law.backwards);
        let velocity = law.velocity(&start).unwrap();
        assert_relative_eq!(velocity.v, -9.0);
        assert_relative_eq!(velocity.omega, 0.0);
    }
}
