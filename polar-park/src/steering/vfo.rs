//! The vector-field-orientation (VFO) controller of Michałek and Kozłowski, "Vector-Field-
//! Orientation Feedback Control Method for a Differentially Driven Vehicle", IEEE Trans.
//! Control Systems Technology 18(1), 2010, for the posture problem: from the same group as
//! the seed paper, and its natural rival.
//!
//! With the position error e* = [xd − x, yd − y] and the goal's direction g*d =
//! [cos θd, sin θd], the convergence field is
//!
//! ```text
//! h* = kp e* + v*,   v* = −η σ ‖e*‖ g*d,
//! θa = atan2(σ h3, σ h2),   ea = θa − θ,
//! ω = ka ea + θ̇a,           v = h*ᵀ [cos θ, sin θ],
//! ```
//!
//! with θ̇a = (ḣ3 h2 − h3 ḣ2) / ‖h*‖² from ḣ* = kp ė* + v̇*, ė* = −v [cos θ, sin θ] and
//! v̇* = −η σ (e*ᵀ ė* / ‖e*‖) g*d. The orientation error then obeys ėa = −ka ea: the
//! heading is put on the field first, and the position follows it. σ = +1 drives forward;
//! 0 < η < kp keeps h* from vanishing away from the goal, and ka > kp turns the heading
//! onto the field faster than the position converges. At e* = 0 the field's direction is
//! the goal's heading, and the robot only turns.

use controller_core::angle::wrap;

use super::{SteeringError, SteeringLaw};
use crate::unicycle::{Pose, Velocity};

/// The VFO parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VfoGains {
    /// kp > 0, the gain of the position error.
    pub k_p: f64,
    /// ka > kp, the gain of the orientation error.
    pub k_a: f64,
    /// η ∈ (0, kp), the weight of the field's pull along the goal's heading.
    pub eta: f64,
}

impl VfoGains {
    /// kp = 1, ka = 2 kp, η = 0.8 kp: the parameter synthesis the VFO papers use in their
    /// examples (ka above kp, η just below it).
    pub const PUBLISHED: VfoGains = VfoGains {
        k_p: 1.0,
        k_a: 2.0,
        eta: 0.8,
    };

    /// kp > 0, ka > kp and 0 < η < kp.
    pub fn stable(&self) -> bool {
        self.k_p > 0.0 && self.k_a > self.k_p && self.eta > 0.0 && self.eta < self.k_p
    }
}

/// The VFO law towards a goal heading θd, driving forward (σ = +1).
#[derive(Clone, Copy, Debug)]
pub struct Vfo {
    /// The parameters.
    pub gains: VfoGains,
    /// θd, rad.
    pub goal_heading: f64,
}

/// The robot's heading θ and its error from the field's direction, ea = θa ⊖ θ.
struct Orientation {
    theta: f64,
    error: f64,
}

impl Vfo {
    /// θ and ea at `offset`, with e* and h* there.
    fn orientation(&self, offset: &Pose) -> (Orientation, [f64; 2], [f64; 2]) {
        let VfoGains { k_p, eta, .. } = self.gains;
        let e = [-offset.x, -offset.y];
        let norm = e[0].hypot(e[1]);
        let goal = [self.goal_heading.cos(), self.goal_heading.sin()];
        let h = [0, 1].map(|i| k_p * e[i] - eta * norm * goal[i]);
        let theta = self.goal_heading + offset.theta;
        let theta_a = if norm == 0.0 {
            self.goal_heading
        } else {
            h[1].atan2(h[0])
        };
        let orientation = Orientation {
            theta,
            error: wrap(theta_a - theta),
        };
        (orientation, e, h)
    }

    /// The orientation error ea = θa ⊖ θ at `offset`.
    pub fn orientation_error(&self, offset: &Pose) -> f64 {
        self.orientation(offset).0.error
    }
}

impl SteeringLaw for Vfo {
    fn name(&self) -> &'static str {
        "VFO (Michałek, Kozłowski 2010)"
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let VfoGains { k_p, k_a, eta } = self.gains;
        let (orientation, e, h) = self.orientation(offset);
        let norm = e[0].hypot(e[1]);
        if norm == 0.0 {
            return Ok(Velocity {
                v: 0.0,
                omega: k_a * orientation.error,
            });
        }
        let heading = [orientation.theta.cos(), orientation.theta.sin()];
        let v = h[0] * heading[0] + h[1] * heading[1];
        let goal = [self.goal_heading.cos(), self.goal_heading.sin()];
        let e_rate = heading.map(|c| -v * c);
        let norm_rate = (e[0] * e_rate[0] + e[1] * e_rate[1]) / norm;
        let h_rate = [0, 1].map(|i| k_p * e_rate[i] - eta * norm_rate * goal[i]);
        // θ̇a is scale-free: both h* and ḣ* over ‖e*‖, so that ‖h*‖² cannot underflow
        let (h, h_rate) = (h.map(|c| c / norm), h_rate.map(|c| c / norm));
        let theta_a_rate = (h_rate[1] * h[0] - h[1] * h_rate[0]) / (h[0] * h[0] + h[1] * h[1]);
        Ok(Velocity {
            v,
            omega: k_a * orientation.error + theta_a_rate,
        })
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;

    #[test]
    fn the_published_gains_meet_the_conditions_and_others_do_not() {
        assert!(VfoGains::PUBLISHED.stable());
        let slow_turn = VfoGains {
            k_a: 0.5,
            ..VfoGains::PUBLISHED
        };
        assert!(!slow_turn.stable());
        let strong_pull = VfoGains {
            eta: 1.2,
            ..VfoGains::PUBLISHED
        };
        assert!(!strong_pull.stable());
    }

    /// The VFO identity: along the robot's motion under the law, ėa = −ka ea exactly (ω
    /// carries θ̇a); checked by central differences of ea along the motion, integrated in
    /// small Euler steps of the law's own (v, ω).
    #[test]
    fn the_orientation_error_decays_at_the_rate_ka() {
        let law = Vfo {
            gains: VfoGains::PUBLISHED,
            goal_heading: -0.6,
        };
        let step = |offset: &Pose, t: f64| {
            let velocity = law.velocity(offset).unwrap();
            let theta = law.goal_heading + offset.theta;
            Pose {
                x: offset.x + t * velocity.v * theta.cos(),
                y: offset.y + t * velocity.v * theta.sin(),
                theta: offset.theta + t * velocity.omega,
            }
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
            let h = 1e-6;
            let rate = (law.orientation_error(&step(&offset, h))
                - law.orientation_error(&step(&offset, -h)))
                / (2.0 * h);
            let expected = -law.gains.k_a * law.orientation_error(&offset);
            assert_relative_eq!(rate, expected, max_relative = 1e-5, epsilon = 1e-8);
        }
    }

    #[test]
    fn at_the_goal_position_the_robot_only_turns_to_the_goal_heading() {
        let law = Vfo {
            gains: VfoGains::PUBLISHED,
            goal_heading: 0.5,
        };
        let velocity = law
            .velocity(&Pose {
                x: 0.0,
                y: 0.0,
                theta: 0.25,
            })
            .unwrap();
        assert_eq!(velocity.v, 0.0);
        assert_relative_eq!(velocity.omega, -2.0 * 0.25);
    }
}
