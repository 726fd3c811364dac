//! How a cell is run and judged: the settings, the outcomes, and the parallel sweep.

use std::time::Instant;

use controller_core::hybrid::Mode;
use controller_core::simulate::{
    ClosedLoop, Coordinates, DormandPrince, Law, Output, Sample, StopReason,
};
use controller_core::{ConfigError, ControlError, Gains, PolarSystem};
use rayon::prelude::*;

use super::grid::{alpha_of, Grid};
use controller_core::angle::Omega;

use crate::experiments::SystemKind;
use crate::start;

/// How each run is simulated and judged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The gains.
    pub gains: Gains,
    /// The horizon, s.
    pub horizon: f64,
    /// The original law's goal ‖x‖ < threshold, and the hybrid's |x1| < threshold.
    pub threshold: f64,
    /// Dormand–Prince relative tolerance.
    pub rtol: f64,
    /// Dormand–Prince absolute tolerance.
    pub atol: f64,
    /// The interval at which the goal is checked, s.
    pub every: f64,
    /// The length of each integration chunk after which a run may end early, s.
    pub chunk: f64,
    /// What is integrated, and what the law is computed from: ξ as measured (the
    /// paper's runs, whose rounding near the target destabilises the original law, Fig.
    /// 12) or the error x itself.
    pub coordinates: Coordinates,
}

impl Settings {
    /// The paper's gains; 30 s; ‖x‖ < 1e-6; rtol 1e-8, atol 1e-12; checked every 0.1 s,
    /// in chunks of 1 s; integrating ξ.
    pub const PAPER: Settings = Settings {
        gains: Gains::PAPER,
        horizon: 30.0,
        threshold: 1e-6,
        rtol: 1e-8,
        atol: 1e-12,
        every: 0.1,
        chunk: 1.0,
        coordinates: Coordinates::Original,
    };
}

/// Why the controller is not defined at ξ(0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Infeasible {
    /// ξ(0) on the other side of h1 g11 = 0 than ξd: for System B, sgn ξ1(0) ≠ sgn ξd1
    /// (eq. 70; see `controller_runtime::start::target_side`).
    SignCondition,
    /// The law itself refuses ξ(0): ρα = 0, β ∉ Ω, α ∉ Ω ∪ Ω′, …
    Control(ControlError),
}

impl Infeasible {
    /// A short key for JSON and CSV.
    pub fn kind(&self) -> &'static str {
        match self {
            Infeasible::SignCondition => "sign_condition",
            Infeasible::Control(error) => error_kind(&StopReason::Control(*error)),
        }
    }
}

/// What became of one initial state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The goal was first seen at `t`, s.
    Converged {
        /// The time, s.
        t: f64,
    },
    /// The horizon came first.
    NotConverged {
        /// The least ‖x‖ seen.
        closest: f64,
        /// ‖x‖ at the horizon.
        last: f64,
    },
    /// A control error (or the integrator's step budget) ended the run.
    Stopped {
        /// When, s.
        t: f64,
        /// Which error.
        error: StopReason,
    },
    /// The controller is not defined at ξ(0).
    Infeasible(Infeasible),
}

impl Outcome {
    /// The outcome's category.
    pub fn category(&self) -> Category {
        match self {
            Outcome::Converged { .. } => Category::Converged,
            Outcome::NotConverged { .. } => Category::NotConverged,
            Outcome::Stopped { .. } => Category::Stopped,
            Outcome::Infeasible(_) => Category::Infeasible,
        }
    }
}

/// The four kinds of outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// The goal was reached within the horizon.
    Converged,
    /// The horizon came first.
    NotConverged,
    /// A control error ended the run.
    Stopped,
    /// The controller is not defined at ξ(0).
    Infeasible,
}

impl Category {
    /// Every category, in report order.
    pub const ALL: [Category; 4] = [
        Category::Converged,
        Category::NotConverged,
        Category::Stopped,
        Category::Infeasible,
    ];

    /// The category's key in JSON and CSV.
    pub fn key(&self) -> &'static str {
        match self {
            Category::Converged => "converged",
            Category::NotConverged => "not_converged",
            Category::Stopped => "stopped",
            Category::Infeasible => "infeasible",
        }
    }
}

/// A short key for a control error.
pub fn error_kind(error: &StopReason) -> &'static str {
    let StopReason::Control(error) = error else {
        return "step_budget";
    };
    match error {
        ControlError::NonFiniteState { .. } => "non_finite_state",
        ControlError::RhoAlphaZero => "rho_alpha_zero",
        ControlError::BetaOutsideOmega { .. } => "beta_outside_omega",
        ControlError::AlphaOutsideDomain { .. } => "alpha_outside_domain",
        ControlError::InputGainVanishes { .. } => "input_gain_vanishes",
        ControlError::G11Vanishes { .. } => "g11_vanishes",
        ControlError::GammaDbetaVanishes => "gamma_dbeta_vanishes",
        ControlError::NonFiniteControl { .. } => "non_finite_control",
    }
}

/// The name of a law: `original` or `hybrid`.
pub fn law_name(law: Law) -> &'static str {
    match law {
        Law::Original => "original",
        Law::Hybrid(_) => "hybrid",
    }
}

/// One system under one law: what it takes to run a cell.
struct Runner<'a, S> {
    system: &'a S,
    law: Law,
    settings: &'a Settings,
}

impl<S: PolarSystem> Runner<'_, S> {
    /// Why the controller is not defined at ξ(0), if it is not.
    fn infeasibility(&self, xi0: [f64; 3]) -> Option<Infeasible> {
        if start::target_side(self.system, &xi0).is_err() {
            return Some(Infeasible::SignCondition);
        }
        let closed_loop = self.closed_loop();
        let mode = closed_loop.initial_mode(&closed_loop.state_of(xi0));
        if mode == Some(Mode::Local) {
            return None;
        }
        closed_loop
            .control(&closed_loop.state_of(xi0), None)
            .err()
            .map(Infeasible::Control)
    }

    fn closed_loop(&self) -> ClosedLoop<'_, S> {
        let closed_loop = ClosedLoop::new(self.system).in_coordinates(self.settings.coordinates);
        match self.law {
            Law::Original => closed_loop,
            Law::Hybrid(hybrid) => closed_loop.with_hybrid(hybrid),
        }
    }

    /// Whether a sample meets the law's goal.
    fn reached(&self, sample: &Sample) -> bool {
        let threshold = self.settings.threshold;
        match self.law {
            Law::Original => sample.error_norm() < threshold,
            Law::Hybrid(hybrid) => {
                sample.mode == Some(Mode::Local)
                    && sample.rho_alpha <= hybrid.eps_out
                    && sample.x[0].abs() < threshold
            }
        }
    }

    /// Simulates from ξ(0) chunk by chunk until the goal, a control error or the horizon.
    fn outcome(&self, xi0: [f64; 3]) -> Outcome {
        if let Some(reason) = self.infeasibility(xi0) {
            return Outcome::Infeasible(reason);
        }
        let closed_loop = self.closed_loop();
        let method = DormandPrince::new(self.settings.rtol, self.settings.atol);
        let output = Output::Every(self.settings.every);
        let (mut start, mut state) = (0.0, xi0);
        let (mut closest, mut last) = (f64::INFINITY, f64::NAN);
        while self.settings.horizon - start > 1e-9 {
            let span = self.settings.chunk.min(self.settings.horizon - start);
            let run = method.run(&closed_loop, state, span, output);
            if let Some(sample) = run.samples.iter().find(|s| self.reached(s)) {
                return Outcome::Converged {
                    t: start + sample.t,
                };
            }
            closest = run
                .samples
                .iter()
                .map(Sample::error_norm)
                .fold(closest, f64::min);
            if let Some(stop) = run.stopped {
                let (t, error) = (start + stop.t, stop.error);
                return Outcome::Stopped { t, error };
            }
            // a chunk restarts from ξ, which in error coordinates rounds x to ~1e-16
            // absolute: far below the goal's 1e-6
            let Some(end) = run.last() else { break };
            (state, last, start) = (end.xi, end.error_norm(), start + span);
        }
        Outcome::NotConverged { closest, last }
    }

    /// The cell at ξ(0).
    fn cell(&self, xi0: [f64; 3]) -> Cell {
        let target = self.system.target();
        Cell {
            xi0,
            alpha0: alpha_of(xi0, target),
            beta0: self.system.polar(&xi0).beta,
            outcome: self.outcome(xi0),
        }
    }
}

/// What became of one initial state of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// ξ(0).
    pub xi0: [f64; 3],
    /// α(0) = arg x*(0) (NaN where ρα(0) = 0).
    pub alpha0: f64,
    /// β(0) = arg g*2(ξ(0)).
    pub beta0: f64,
    /// The outcome.
    pub outcome: Outcome,
}

/// A finished sweep of one system under one law.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The system's name: `A` or `B` for the paper's, the declared name otherwise.
    pub system: String,
    /// Its design arc Ω.
    pub omega: Omega,
    /// The law.
    pub law: Law,
    /// The grid.
    pub grid: Grid,
    /// How each cell was run.
    pub settings: Settings,
    /// The cells, in [`Grid::point`] order.
    pub cells: Vec<Cell>,
    /// Wall time of the sweep, s.
    pub wall_time: f64,
}

/// Runs every cell of `grid` for System A or B, in parallel on rayon's pool, calling
/// `progress` after each.
///
/// # Errors
///
/// [`ConfigError`] if the gains or the target are invalid for the system.
pub fn sweep(
    system: SystemKind,
    law: Law,
    grid: &Grid,
    settings: &Settings,
    progress: impl Fn() + Sync,
) -> Result<Sweep, ConfigError> {
    let name = format!("{system:?}");
    let system = system.build(grid.target, settings.gains)?;
    Ok(sweep_system(&system, &name, law, grid, settings, progress))
}

/// Runs every cell of `grid` for `system` (built for the grid's target and the settings'
/// gains), named `name`, in parallel on rayon's pool, calling `progress` after each.
pub fn sweep_system<S: PolarSystem + Sync>(
    system: &S,
    name: &str,
    law: Law,
    grid: &Grid,
    settings: &Settings,
    progress: impl Fn() + Sync,
) -> Sweep {
    let started = Instant::now();
    let cells = run_cells(&runner(system, law, settings), grid, &progress);
    Sweep {
        system: name.to_owned(),
        omega: system.omega(),
        law,
        grid: *grid,
        settings: *settings,
        cells,
        wall_time: started.elapsed().as_secs_f64(),
    }
}

fn runner<'a, S>(system: &'a S, law: Law, settings: &'a Settings) -> Runner<'a, S> {
    Runner {
        system,
        law,
        settings,
    }
}

fn run_cells<S: PolarSystem + Sync>(
    runner: &Runner<'_, S>,
    grid: &Grid,
    progress: &(impl Fn() + Sync),
) -> Vec<Cell> {
    (0..grid.cell_count())
        .into_par_iter()
        .map(|index| {
            let cell = runner.cell(grid.xi0(grid.point(index)));
            progress();
            cell
        })
        .collect()
}

/// The outcome of one run from ξ(0), as a sweep would judge it.
///
/// # Errors
///
/// [`ConfigError`] if the gains or the target are invalid for the system.
pub fn outcome(
    system: SystemKind,
    law: Law,
    target: [f64; 3],
    settings: &Settings,
    xi0: [f64; 3],
) -> Result<Outcome, ConfigError> {
    let system = system.build(target, settings.gains)?;
    Ok(runner(&system, law, settings).outcome(xi0))
}
