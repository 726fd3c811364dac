//! The laws side by side on the parking manoeuvres of `polar park`, and the table of
//! their measures.

use std::fmt::Write as _;

use controller_core::angle::wrap;
use controller_core::Gains;

use super::drive::{drive, Run};
use super::{
    Actuation, Aicardi, AicardiGains, ChainedRoute, Direct, LawGains, ParkKuipers,
    ParkKuipersGains, SteeringError, SteeringLaw, Textbook, TextbookGains, Vfo, VfoGains,
};
use crate::unicycle::Pose;
use systems::robots::unicycle::{UnicycleCircle, UnicycleHalfPlane};

/// The laws compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// The paper's law on System A through the chained-form map, paper's gains.
    ChainedForm,
    /// The paper's law on the unicycle declared directly, Ω = (−π/2, π/2), paper's gains.
    HalfPlane,
    /// The paper's law on the unicycle declared directly, Ω = (−π, π), paper's gains.
    Circle,
    /// Aicardi et al. (1995), [`AicardiGains::COMPARISON`].
    Aicardi,
    /// The textbook linear law, [`TextbookGains::SIEGWART`].
    Textbook,
    /// Michałek and Kozłowski's VFO controller, [`VfoGains::PUBLISHED`].
    Vfo,
    /// Park and Kuipers' graceful law as Nav2 runs it, [`ParkKuipersGains::NAV2`].
    ParkKuipers,
}

impl Law {
    /// Every law, in the table's order.
    pub const ALL: [Law; 7] = [
        Law::ChainedForm,
        Law::HalfPlane,
        Law::Circle,
        Law::Aicardi,
        Law::Textbook,
        Law::Vfo,
        Law::ParkKuipers,
    ];

    /// The law's key in JSON: polar-chained, polar-direct, polar-circle, aicardi,
    /// textbook, vfo, park-kuipers.
    pub fn key(self) -> &'static str {
        match self {
            Law::ChainedForm => "polar-chained",
            Law::HalfPlane => "polar-direct",
            Law::Circle => "polar-circle",
            Law::Aicardi => "aicardi",
            Law::Textbook => "textbook",
            Law::Vfo => "vfo",
            Law::ParkKuipers => "park-kuipers",
        }
    }

    /// The law of JSON key `key`, or `None`.
    pub fn from_key(key: &str) -> Option<Law> {
        Law::ALL.into_iter().find(|law| law.key() == key)
    }

    /// The law's name.
    pub fn name(self) -> &'static str {
        match self {
            Law::ChainedForm => "polar, chained form (System A)",
            Law::HalfPlane => "polar, direct, Ω = (−π/2, π/2)",
            Law::Circle => "polar, direct, Ω = (−π, π)",
            Law::Aicardi => "Aicardi et al. 1995",
            Law::Textbook => "textbook linear (Siegwart)",
            Law::Vfo => "VFO (Michałek, Kozłowski 2010)",
            Law::ParkKuipers => "Park–Kuipers (Nav2 graceful)",
        }
    }

    /// The law's gains in the untuned comparison.
    pub fn untuned_gains(self) -> LawGains {
        match self {
            Law::ChainedForm | Law::HalfPlane | Law::Circle => LawGains::Polar(Gains::PAPER),
            Law::Aicardi => LawGains::Aicardi(AicardiGains::COMPARISON),
            Law::Textbook => LawGains::Textbook(TextbookGains::SIEGWART),
            Law::Vfo => LawGains::Vfo(VfoGains::PUBLISHED),
            Law::ParkKuipers => LawGains::ParkKuipers(ParkKuipersGains::NAV2),
        }
    }

    /// The law at `gains` (of its own kind) for `manoeuvre`.
    fn build(
        self,
        manoeuvre: &Manoeuvre,
        gains: &LawGains,
    ) -> Result<Box<dyn SteeringLaw>, SteeringError> {
        let Manoeuvre { from, to } = *manoeuvre;
        let target = [wrap(to.theta), to.x, to.y];
        let goal_heading = to.theta;
        Ok(match (self, *gains) {
            (Law::ChainedForm, LawGains::Polar(gains)) => {
                Box::new(ChainedRoute::new(&from, &to, gains)?)
            }
            (Law::HalfPlane, LawGains::Polar(gains)) => Box::new(Direct::new(
                UnicycleHalfPlane::new(target, gains).map_err(SteeringError::Config)?,
                self.name(),
            )),
            (Law::Circle, LawGains::Polar(gains)) => Box::new(Direct::new(
                UnicycleCircle::new(target, gains).map_err(SteeringError::Config)?,
                self.name(),
            )),
            (Law::Aicardi, LawGains::Aicardi(gains)) => Box::new(Aicardi {
                gains,
                goal_heading,
            }),
            (Law::Textbook, LawGains::Textbook(gains)) => Box::new(Textbook::from_start(
                gains,
                goal_heading,
                &manoeuvre.start(),
            )?),
            (Law::Vfo, LawGains::Vfo(gains)) => Box::new(Vfo {
                gains,
                goal_heading,
            }),
            (Law::ParkKuipers, LawGains::ParkKuipers(gains)) => Box::new(ParkKuipers {
                gains,
                goal_heading,
            }),
            (law, gains) => unreachable!("{law:?} given the gains of another law: {gains:?}"),
        })
    }
}

/// A parking manoeuvre: from a pose to a goal pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Manoeuvre {
    /// The start pose.
    pub from: Pose,
    /// The goal pose.
    pub to: Pose,
}

/// The manoeuvres of `polar park`'s tests and of docs/robot.md (x, y, θ).
pub const MANOEUVRES: [Manoeuvre; 4] = [
    manoeuvre([3.0, 2.0, 0.0], [0.0, 0.0, 0.0]),
    manoeuvre([0.0, 0.0, 0.0], [2.0, 1.0, 0.5]),
    manoeuvre([-1.0, 3.0, 1.2], [1.5, 0.0, 0.0]),
    manoeuvre([0.0, 0.0, 3.0], [-2.0, 1.0, -2.6]),
];

const fn manoeuvre(from: [f64; 3], to: [f64; 3]) -> Manoeuvre {
    Manoeuvre {
        from: Pose {
            x: from[0],
            y: from[1],
            theta: from[2],
        },
        to: Pose {
            x: to[0],
            y: to[1],
            theta: to[2],
        },
    }
}

impl Manoeuvre {
    /// The start as an offset from the goal, its heading difference wrapped.
    pub fn start(&self) -> Pose {
        Pose {
            x: self.from.x - self.to.x,
            y: self.from.y - self.to.y,
            theta: wrap(self.from.theta - self.to.theta),
        }
    }

    /// Drives the manoeuvre under `law` for `horizon` seconds.
    ///
    /// # Errors
    ///
    /// [`SteeringError`] if the law is not defined for this manoeuvre at the start.
    pub fn drive(&self, law: Law, horizon: f64) -> Result<Run, SteeringError> {
        self.drive_through(law, horizon, &Actuation::default())
    }

    /// Drives the manoeuvre under `law` for `horizon` seconds, its (v, ω) through
    /// `actuation` (limits, a hold).
    ///
    /// # Errors
    ///
    /// [`SteeringError`] if the law is not defined for this manoeuvre at the start.
    pub fn drive_through(
        &self,
        law: Law,
        horizon: f64,
        actuation: &Actuation,
    ) -> Result<Run, SteeringError> {
        self.drive_with(law, &law.untuned_gains(), horizon, actuation)
    }

    /// Drives the manoeuvre under `law` at `gains` (of its own kind, as
    /// [`Law::untuned_gains`] gives them) for `horizon` seconds, through `actuation`.
    ///
    /// # Errors
    ///
    /// [`SteeringError`] if the law is not defined for this manoeuvre at the start.
    pub fn drive_with(
        &self,
        law: Law,
        gains: &LawGains,
        horizon: f64,
        actuation: &Actuation,
    ) -> Result<Run, SteeringError> {
        let steering = self.build_with(law, gains)?;
        Ok(drive(
            steering.as_ref(),
            self.to,
            self.start(),
            horizon,
            actuation,
        ))
    }

    /// The law at `gains` for this manoeuvre, defined at its start.
    ///
    /// # Errors
    ///
    /// [`SteeringError`] if the law is not defined for this manoeuvre at the start.
    pub fn build_with(
        &self,
        law: Law,
        gains: &LawGains,
    ) -> Result<Box<dyn SteeringLaw>, SteeringError> {
        let steering = law.build(self, gains)?;
        steering.velocity(&self.start())?;
        Ok(steering)
    }
}

/// A manoeuvre with each law's run on it, or why the law is not defined for it.
pub type ManoeuvreRuns = (Manoeuvre, Vec<(Law, Result<Run, SteeringError>)>);

/// A Markdown table of every law on every manoeuvre: time to within 1e-3 of the goal
/// (max of |x − xd|, |y − yd|, |θ ⊖ θd|, to the end), path length ∫|v| dt, max |v|,
/// max |ω|, ∫(v² + ω²) dt and the final error; a law not defined for a manoeuvre says why.
pub fn comparison_table(runs: &[ManoeuvreRuns]) -> String {
    let mut table = String::from(
        "| manoeuvre (x, y, θ) | law | within 1e-3 from [s] | path [m] | max \\|v\\| [m/s] \
         | max \\|ω\\| [rad/s] | ∫(v² + ω²) dt | final error |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (manoeuvre, laws) in runs {
        let Manoeuvre { from, to } = manoeuvre;
        let name = format!(
            "({}, {}, {}) → ({}, {}, {})",
            from.x, from.y, from.theta, to.x, to.y, to.theta
        );
        for (law, run) in laws {
            let _ = writeln!(table, "| {name} | {} | {} |", law.name(), row(run));
        }
    }
    table
}

fn row(run: &Result<Run, SteeringError>) -> String {
    let run = match run {
        Err(error) => return format!("not defined: {error} | | | | | "),
        Ok(run) => run,
    };
    let settled = run
        .settling_time(1e-3)
        .map_or_else(|| "never".to_owned(), |t| format!("{t:.2}"));
    let (v, omega) = run.peak_inputs();
    let end = match run.stopped {
        Some(error) => format!(
            "stopped at {:.2} s: {error}",
            run.steps.last().map_or(0.0, |s| s.t)
        ),
        None => format!("{:.1e}", run.final_error()),
    };
    format!(
        "{settled} | {:.2} | {v:.2} | {omega:.2} | {:.1} | {end}",
        run.path_length(),
        run.effort()
    )
}

/// The largest distance between two runs' positions at the same instants, over the
/// instants both recorded.
pub fn largest_separation(a: &Run, b: &Run) -> f64 {
    a.steps
        .iter()
        .zip(&b.steps)
        .map(|(p, q)| (p.offset.x - q.offset.x).hypot(p.offset.y - q.offset.y))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steering::VelocityLimits;
    use approx::assert_relative_eq;
    use controller_core::{ConfigError, ControlError};

    #[test]
    fn keys_read_back() {
        for law in Law::ALL {
            assert_eq!(Law::from_key(law.key()), Some(law));
        }
        assert_eq!(Law::from_key("VFO"), None);
        assert_eq!(Law::from_key(""), None);
    }

    #[test]
    fn every_law_parks_on_the_manoeuvres_it_is_defined_for() {
        for manoeuvre in MANOEUVRES {
            for law in Law::ALL {
                let Ok(run) = manoeuvre.drive(law, 60.0) else {
                    // only the half-plane declaration refuses one: the goal faces −x
                    assert_eq!((law, manoeuvre), (Law::HalfPlane, MANOEUVRES[3]));
                    continue;
                };
                assert!(run.stopped.is_none(), "{}: {:?}", law.name(), run.stopped);
                assert!(run.settling_time(1e-3).is_some(), "{}", law.name());
                // VFO's position error decays at kp − η = 0.2 /s at its published gains
                let bound = if law == Law::Vfo { 1e-4 } else { 1e-6 };
                assert!(
                    run.final_error() < bound,
                    "{}: {:e}",
                    law.name(),
                    run.final_error()
                );
            }
        }
    }

    /// β = θ on both routes and the laws agree: v = u2 / cos θ = u2 ρβ, and β̇ is steered
    /// alike, so the chained form and the direct declaration on Ω = (−π/2, π/2) drive one
    /// path.
    #[test]
    fn the_chained_form_and_the_half_plane_declaration_drive_one_path() {
        for manoeuvre in &MANOEUVRES[..3] {
            let chained = manoeuvre.drive(Law::ChainedForm, 30.0).unwrap();
            let direct = manoeuvre.drive(Law::HalfPlane, 30.0).unwrap();
            let separation = largest_separation(&chained, &direct);
            assert!(separation < 1e-9, "{manoeuvre:?}: {separation:e}");
        }
    }

    #[test]
    fn what_each_omega_allows() {
        let pose = |x, y, theta| Pose { x, y, theta };
        let goal = pose(0.0, 0.0, 0.0);
        // start and goal facing opposite ways: the chained form cannot, Ω = (−π, π) can
        let turning = Manoeuvre {
            from: pose(3.0, 2.0, 2.5),
            to: goal,
        };
        assert_eq!(
            turning.drive(Law::ChainedForm, 30.0).unwrap_err(),
            SteeringError::OppositeFacing
        );
        assert!(matches!(
            turning.drive(Law::HalfPlane, 30.0),
            Err(SteeringError::Control(
                ControlError::BetaOutsideOmega { .. }
            ))
        ));
        let run = turning.drive(Law::Circle, 30.0).unwrap();
        assert!(run.final_error() < 1e-6, "{:e}", run.final_error());
        // straight behind the goal, α = π: in Ω′ of the half-plane, which parks from
        // there; on Ω = (−π, π), Ω′ = {π} and γ is unbounded as α → π (A11): close to the
        // ray ω blows up, and on it the law spins the robot without parking
        let behind = |degrees: f64| {
            let bearing = degrees.to_radians();
            Manoeuvre {
                from: pose(2.0 * bearing.cos(), 2.0 * bearing.sin(), 0.3),
                to: goal,
            }
        };
        assert!(
            behind(180.0)
                .drive(Law::HalfPlane, 30.0)
                .unwrap()
                .final_error()
                < 1e-6
        );
        let on_the_ray = behind(180.0).drive(Law::Circle, 30.0).unwrap();
        assert!(
            on_the_ray.final_error() > 0.1,
            "{:e}",
            on_the_ray.final_error()
        );
        let near_the_ray = behind(179.0).drive(Law::Circle, 30.0).unwrap();
        assert!(near_the_ray.final_error() < 1e-3);
        assert!(
            near_the_ray.peak_inputs().1 > 1e3,
            "{:?}",
            near_the_ray.peak_inputs()
        );
        // a goal facing −x is outside Ω = (−π/2, π/2)
        assert!(matches!(
            MANOEUVRES[3].drive(Law::HalfPlane, 30.0),
            Err(SteeringError::Config(ConfigError::Beta0OutsideOmega { .. }))
        ));
    }

    #[test]
    fn limits_keep_every_law_s_path_and_hold_at_every_step() {
        // below Nav2's own 0.5 m/s, so that the limit binds on every law
        let limits = VelocityLimits::new(0.4, 0.9).unwrap();
        let limited = Actuation {
            limits: Some(limits),
            hold: None,
            ..Actuation::default()
        };
        for law in Law::ALL {
            let manoeuvre = MANOEUVRES[0];
            let free = manoeuvre.drive(law, 60.0).unwrap();
            let slow = manoeuvre.drive_through(law, 60.0, &limited).unwrap();
            // one factor on both inputs re-times the path (docs/theory.md): same length
            // (to 1e-4: the re-timed run is still creeping in when the horizon ends)
            let (slow_path, free_path) = (slow.path_length(), free.path_length());
            assert!(
                approx::relative_eq!(slow_path, free_path, max_relative = 1e-4),
                "{}: {slow_path} vs {free_path}",
                law.name()
            );
            for step in &slow.steps {
                assert!(step.velocity.v.abs() <= 0.4 + 1e-12, "{}", law.name());
                assert!(step.velocity.omega.abs() <= 0.9 + 1e-12, "{}", law.name());
            }
            let (t_free, t_slow) = (free.settling_time(1e-3), slow.settling_time(1e-3));
            assert!(t_slow > t_free, "{}: {t_slow:?} vs {t_free:?}", law.name());
        }
    }

    #[test]
    fn a_hold_keeps_v_and_omega_between_samples() {
        let hold = controller_core::simulate::Hold::new(0.0125).unwrap();
        let actuation = Actuation {
            limits: None,
            hold: Some(hold),
            ..Actuation::default()
        };
        let run = MANOEUVRES[1]
            .drive_through(Law::ChainedForm, 20.0, &actuation)
            .unwrap();
        // 1 ms does not divide 12.5 ms: 13 steps of 0.96 ms per sample
        let step = run.steps[1].t - run.steps[0].t;
        assert_relative_eq!(step, 0.0125 / 13.0, max_relative = 1e-12);
        for sample in run.steps.chunks(13) {
            assert!(sample.iter().all(|s| s.velocity == sample[0].velocity));
        }
        assert!(run.steps[13].velocity != run.steps[12].velocity);
        assert!(run.final_error() < 1e-3, "{:e}", run.final_error());
    }
}
