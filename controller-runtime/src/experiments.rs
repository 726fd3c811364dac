//! The paper's experiments (Section 5.3), as data, and running them.

use controller_core::angle::Omega;
use controller_core::hybrid::Hybrid;
use controller_core::number::Number;
use controller_core::simulate::{
    ClosedLoop, Coordinates, DormandPrince, Hold, MeasurementNoise, Output, Rk4, Trajectory,
};
use controller_core::{
    AngleQuantities, ConfigError, Control, ControlError, ControlledSystem, Derived, Design,
    Enclosed, Gains, Limits, Polar, PolarSystem, StateQuantities,
};

use systems::{SystemA, SystemB};

/// Thresholds whose first crossing by ‖x‖ is reported, keyed in JSON as `1e-2` etc.
pub const THRESHOLDS: [f64; 3] = [1e-2, 1e-3, 1e-6];

/// The paper's target ξd.
pub const TARGET: [f64; 3] = [3.0, 2.0, 4.0];

/// ξ(0) of Sim A1, B1: on the line α = β = π/4.
pub const XI0_OMEGA: [f64; 3] = [1.0, 4.0, 6.0];

/// ξ(0) of Sim A2, B2: α ∈ Ω′.
pub const XI0_OPPOSITE: [f64; 3] = [1.0, -1.0, 2.0];

/// Which of the paper's systems.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum SystemKind {
    /// System A, eq. (52).
    A,
    /// System B, eq. (53).
    B,
}

impl SystemKind {
    /// The system's design arc Ω.
    pub fn omega(self) -> Omega {
        match self {
            SystemKind::A => SystemA::OMEGA,
            SystemKind::B => SystemB::OMEGA,
        }
    }

    /// The system's controller for `target` with `gains`.
    ///
    /// # Errors
    ///
    /// As the generated `new`: a gain or the target out of range, or β0 outside Ω.
    pub fn build(self, target: [f64; 3], gains: Gains) -> Result<PaperSystem, ConfigError> {
        Ok(match self {
            SystemKind::A => PaperSystem::A(SystemA::new(target, gains)?),
            SystemKind::B => PaperSystem::B(SystemB::new(target, gains)?),
        })
    }
}

/// One of the paper's systems, built ([`SystemKind::build`]): every trait method is the
/// generated system's.
#[derive(Clone, Debug, PartialEq)]
pub enum PaperSystem {
    /// System A, eq. (52).
    A(SystemA),
    /// System B, eq. (53).
    B(SystemB),
}

/// `$call` on whichever system `$self` holds, bound to `$system`.
macro_rules! each {
    ($self:expr, $system:ident => $call:expr) => {
        match $self {
            PaperSystem::A($system) => $call,
            PaperSystem::B($system) => $call,
        }
    };
}

impl ControlledSystem for PaperSystem {
    fn name(&self) -> &str {
        each!(self, s => s.name())
    }
    fn target(&self) -> [f64; 3] {
        each!(self, s => ControlledSystem::target(s))
    }
    fn gains(&self) -> Gains {
        each!(self, s => ControlledSystem::gains(s))
    }
    fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
        each!(self, s => ControlledSystem::g1(s, xi))
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        each!(self, s => ControlledSystem::g2(s, xi))
    }
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        each!(self, s => ControlledSystem::control(s, xi))
    }
    fn control_from_error(&self, x: &[f64; 3]) -> Result<Control, ControlError> {
        each!(self, s => ControlledSystem::control_from_error(s, x))
    }
}

impl PolarSystem for PaperSystem {
    fn omega(&self) -> Omega {
        each!(self, s => PolarSystem::omega(s))
    }
    fn beta0(&self) -> f64 {
        each!(self, s => PolarSystem::beta0(s))
    }
    fn polar(&self, xi: &[f64; 3]) -> Polar {
        each!(self, s => PolarSystem::polar(s, xi))
    }
    fn derived(&self, xi: &[f64; 3]) -> Derived {
        each!(self, s => PolarSystem::derived(s, xi))
    }
    fn design(&self, alpha: f64, beta: f64) -> Design {
        each!(self, s => PolarSystem::design(s, alpha, beta))
    }
}

impl Enclosed for PaperSystem {
    fn state_quantities<N: Number>(&self, xi: [N; 3]) -> StateQuantities<N> {
        each!(self, s => s.state_quantities(xi))
    }
    fn angle_quantities<N: Number>(&self, alpha: N, beta: N) -> AngleQuantities<N> {
        each!(self, s => s.angle_quantities(alpha, beta))
    }
}

/// How to integrate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Fixed-step RK4.
    Rk4 {
        /// The step.
        dt: f64,
    },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
}

impl Integrator {
    /// The integrator of the reproduction: RK4 at 1 ms. (Dormand–Prince at rtol 1e-10
    /// agrees to 1e-7 on the 15 s runs, but on the destabilised long run, whose vector
    /// field is rounding noise near the target, its step control rejects millions of
    /// steps.)
    pub const REPRODUCTION: Integrator = Integrator::Rk4 { dt: 1e-3 };
}

/// One run of the paper: a system, where it goes, with which gains, and how it is
/// simulated.
#[derive(Clone, Debug, PartialEq)]
pub struct Experiment {
    /// The run's name (the JSON summary's key).
    pub name: String,
    /// What the paper says of it.
    pub claim: &'static str,
    /// The system.
    pub system: SystemKind,
    /// ξd.
    pub target: [f64; 3],
    /// The gains.
    pub gains: Gains,
    /// How it is simulated: ξ(0), horizon, law, limits, hold, integrator, recording.
    pub simulation: Simulation,
}

impl Experiment {
    /// A 15 s run of the original law at the paper's gains, target and integrator.
    pub fn paper(name: &str, claim: &'static str, system: SystemKind, xi0: [f64; 3]) -> Self {
        Experiment {
            name: name.to_owned(),
            claim,
            system,
            target: TARGET,
            gains: Gains::PAPER,
            simulation: Simulation::paper(xi0),
        }
    }

    /// The same run with other gains.
    pub fn with_gains(self, gains: Gains) -> Self {
        Experiment { gains, ..self }
    }

    /// The same run for `horizon` seconds.
    pub fn for_seconds(mut self, horizon: f64) -> Self {
        self.simulation.horizon = horizon;
        self
    }

    /// The same run simulated otherwise.
    pub fn simulated(self, simulation: Simulation) -> Self {
        Experiment { simulation, ..self }
    }

    /// Simulates the run.
    pub fn run(&self) -> Result<Trajectory, ConfigError> {
        let system = self.system.build(self.target, self.gains)?;
        Ok(self.simulation.run(&system))
    }
}

/// How a run is simulated, whatever the system: from ξ(0) for `horizon` seconds, under
/// the hybrid law or the original one, within input limits or not, sampled through a
/// zero-order hold or continuous, integrating `coordinates` with `integrator`, a sample
/// recorded `every` seconds, the controller measuring the state exactly or through `noise`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Simulation {
    /// ξ(0).
    pub xi0: [f64; 3],
    /// The horizon, s.
    pub horizon: f64,
    /// The hybrid law (49), or the original one.
    pub hybrid: Option<Hybrid>,
    /// The input limits, if any.
    pub limits: Option<Limits>,
    /// The zero-order hold, if the control is sampled.
    pub hold: Option<Hold>,
    /// What is integrated.
    pub coordinates: Coordinates,
    /// How.
    pub integrator: Integrator,
    /// The recording interval, s.
    pub every: f64,
    /// White noise on the state the controller measures, if any.
    pub noise: Option<MeasurementNoise>,
}

impl Simulation {
    /// A 15 s run from `xi0` of the original law, integrating ξ by RK4 at 1 ms, a sample
    /// every 10 ms, the state measured exactly: how the paper's runs are simulated.
    pub fn paper(xi0: [f64; 3]) -> Self {
        Simulation {
            xi0,
            horizon: 15.0,
            hybrid: None,
            limits: None,
            hold: None,
            coordinates: Coordinates::Original,
            integrator: Integrator::REPRODUCTION,
            every: 0.01,
            noise: None,
        }
    }

    /// The closed loop of `system`, simulated, watching the crossings the summary reports.
    pub fn run<S: PolarSystem>(&self, system: &S) -> Trajectory {
        let mut closed_loop = ClosedLoop::new(system)
            .in_coordinates(self.coordinates)
            .watching(&THRESHOLDS);
        if let Some(hybrid) = self.hybrid {
            closed_loop = closed_loop.with_hybrid(hybrid);
        }
        if let Some(limits) = self.limits {
            closed_loop = closed_loop.with_limits(limits);
        }
        if let Some(hold) = self.hold {
            closed_loop = closed_loop.with_hold(hold);
        }
        if let Some(noise) = self.noise {
            closed_loop = closed_loop.with_noise(noise.sigma, noise.seed);
        }
        let output = Output::Every(self.every);
        match self.integrator {
            Integrator::Rk4 { dt } => Rk4 { dt }.run(&closed_loop, self.xi0, self.horizon, output),
            Integrator::DormandPrince { rtol, atol } => {
                DormandPrince::new(rtol, atol).run(&closed_loop, self.xi0, self.horizon, output)
            }
        }
    }
}

/// The runs of the paper's Section 5.3, in its order, and the precision study of the long
/// run (the original law integrated in the error coordinates x instead of ξ).
pub fn catalogue() -> Vec<Experiment> {
    use SystemKind::{A, B};
    let paper = Experiment::paper;
    let long = |name: &str, claim| paper(name, claim, B, XI0_OMEGA).for_seconds(60.0);
    let long_simulation = long("", "").simulation;
    vec![
        paper(
            "A1",
            "α, β ∈ Ω; errors → 0 without oscillation; u bounded → 0 (Fig. 2)",
            A,
            XI0_OMEGA,
        ),
        paper("A2", "α ∈ Ω′, β ∈ Ω; α ⊖ β → ±π (Fig. 4)", A, XI0_OPPOSITE),
        paper(
            "A3_m1",
            "m = 1: faster, less smooth path (Figs 7, 11a)",
            A,
            XI0_OMEGA,
        )
        .with_gains(Gains {
            m: 1,
            ..Gains::PAPER
        }),
        paper(
            "A3_m9",
            "m = 9: slightly slower, smoother path (Figs 8, 11a)",
            A,
            XI0_OMEGA,
        )
        .with_gains(Gains {
            m: 9,
            ..Gains::PAPER
        }),
        paper(
            "B1",
            "α, β ∈ Ω; errors → 0 without oscillation (Fig. 3)",
            B,
            XI0_OMEGA,
        ),
        paper("B2", "α ∈ Ω′; α ⊖ β → ±π (Fig. 5)", B, XI0_OPPOSITE),
        paper(
            "B3_c0.05",
            "c = 0.05: oscillates, u spikes at about 5 s as β nears π/2 (Fig. 9)",
            B,
            XI0_OMEGA,
        )
        .with_gains(Gains {
            c: 0.05,
            ..Gains::PAPER
        }),
        paper(
            "B3_c1",
            "c = 1: no overshoot, slower (the text on Fig. 10)",
            B,
            XI0_OMEGA,
        )
        .with_gains(Gains {
            c: 1.0,
            ..Gains::PAPER
        }),
        paper("B3_c2", "c = 2 (Fig. 10's caption)", B, XI0_OMEGA).with_gains(Gains {
            c: 2.0,
            ..Gains::PAPER
        }),
        long(
            "B1_long_original",
            "destabilises after ~18 s in double precision (Fig. 12)",
        ),
        long(
            "B1_long_hybrid",
            "switches after ~10 s, then x1 → 0 (Fig. 13)",
        )
        .simulated(Simulation {
            hybrid: Some(Hybrid::switch(1e-3).expect("a valid switch")),
            ..long_simulation
        }),
        long(
            "B1_long_original_error",
            "the original law, integrating x instead of ξ",
        )
        .simulated(Simulation {
            coordinates: Coordinates::Error,
            ..long_simulation
        }),
    ]
}
