//! The region of attraction (`polar sweep`): which initial states of a plane each law
//! brings to the target, how fast, and what the others have in common.
//!
//! Every cell of an N × N grid over a [`Plane`] of initial states ξ(0) is simulated with
//! Dormand–Prince (in ξ as measured, or in the error x: [`Settings::coordinates`]) and
//! sorted into a [`Category`]:
//!
//! - **converged**: the goal was reached within the horizon. For the original law the
//!   goal is ‖x‖ < `threshold` (1e-6). The hybrid law of Proposition 4 does not drive
//!   ‖x*‖ to 0 — it holds ‖x*‖ ≤ ε once in its local mode — so its goal is being in the
//!   local mode (u2 = 0, so x* stays put from then on) with ‖x*‖ ≤ ε and |x1| <
//!   `threshold`: that is, x1 → 0 and ‖x*‖ ≤ ε at the horizon.
//! - **not converged**: the run reached the horizon without reaching the goal.
//! - **stopped**: a control error ended the run (its [`ControlError`] is kept).
//! - **infeasible**: the controller is not defined at ξ(0): ρα = 0, α ∉ Ω ∪ Ω′, β ∉ Ω
//!   (eq. 48), or, for System B, sgn ξ1 ≠ sgn ξd1 (eq. 70). The hybrid law starts in its
//!   local mode when ρα(0) < ε, where the polar law is not needed.
//!
//! A run is integrated in chunks of `chunk` seconds and ends as soon as its goal is
//! reached: both goals are kept from then on (the original law's until rounding noise
//! takes over near the target, Fig. 12 — which is why it is "reached", not "held").
//!
//! # Example
//!
//! ```
//! use controller_core::simulate::Law;
//! use systems::experiments::{SystemKind, TARGET};
//! use systems::sweep::{sweep, Category, Grid, Plane, Settings};
//!
//! let grid = Grid::new(Plane::XI1_ALPHA, 2, TARGET);
//! let settings = Settings { horizon: 2.0, ..Settings::PAPER };
//! let result = sweep(SystemKind::B, Law::Original, &grid, &settings, || {})?;
//! assert_eq!(result.cells.len(), 4);
//! // α(0) = −π/2 and π/2 lie in neither Ω = (0, π/2) nor Ω′ = (−π, −π/2)
//! assert!(result.cells.iter().all(|c| c.outcome.category() == Category::Infeasible));
//! # Ok::<(), controller_core::ConfigError>(())
//! ```

use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::ops::Range;
use std::time::Instant;

use controller_core::angle::{ominus, oplus, Branch, Omega};
use controller_core::hybrid::Mode;
use controller_core::simulate::{ClosedLoop, Coordinates, DormandPrince, Law, Output, Sample};
use controller_core::{ConfigError, ControlError, Gains, PolarSystem};
use rayon::prelude::*;
use serde::Serialize;

use crate::experiments::SystemKind;
use crate::summary::GainsJson;
use crate::{SystemA, SystemB};

/// A plane of initial states ξ(0) around the target ξd.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plane {
    /// ξ1(0) ∈ ξd1 ± `half_width` across, α(0) ∈ (−π, π] up, at ρα(0) = `rho_alpha`:
    /// ξ(0) = [ξ1, ξd2 + ρα cos α, ξd3 + ρα sin α]. Shows Ω, Ω′ and the sign of ξ1.
    Xi1Alpha {
        /// Half the width of the ξ1 axis.
        half_width: f64,
        /// ρα(0) = ‖x*(0)‖.
        rho_alpha: f64,
    },
    /// ξ2(0) ∈ ξd2 ± `half_width` across, ξ3(0) ∈ ξd3 ± `half_width` up, ξ1(0) fixed.
    Xi2Xi3 {
        /// ξ1(0).
        xi1: f64,
        /// Half the width of both axes.
        half_width: f64,
    },
}

impl Plane {
    /// The default plane: ξ1(0) ∈ ξd1 ± 4 (so System B's ξ1 < 0 shows), ρα(0) = 1.
    pub const XI1_ALPHA: Plane = Plane::Xi1Alpha {
        half_width: 4.0,
        rho_alpha: 1.0,
    };

    /// The (ξ2, ξ3) plane through ξ1(0) = 1, the paper's, ±4 around the target (so both
    /// of the paper's initial states lie inside).
    pub const XI2_XI3: Plane = Plane::Xi2Xi3 {
        xi1: 1.0,
        half_width: 4.0,
    };

    /// The plane's name on the command line and in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            Plane::Xi1Alpha { .. } => "xi1-alpha",
            Plane::Xi2Xi3 { .. } => "xi2-xi3",
        }
    }
}

/// One axis of a grid: `cells` cells of equal width over `[lo, hi]`, sampled at their
/// centres: with a multiple of 4 cells, α(0) lands on none of 0, ±π/2, π (the ends of
/// Ω and Ω′ of both systems), and an even count keeps (ξ2, ξ3) off the target.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis {
    /// The coordinate's key: `xi1`, `alpha`, `xi2` or `xi3`.
    pub name: &'static str,
    /// The axis label, after the paper's symbol.
    pub label: &'static str,
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// The number of cells.
    pub cells: usize,
}

impl Axis {
    /// The centre of cell `k`.
    pub fn centre(&self, k: usize) -> f64 {
        self.lo + (k as f64 + 0.5) * (self.hi - self.lo) / self.cells as f64
    }
}

/// An N × N grid of initial states over a plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// The plane.
    pub plane: Plane,
    /// N: cells per axis.
    pub resolution: usize,
    /// ξd, the plane's centre.
    pub target: [f64; 3],
}

impl Grid {
    /// `resolution` × `resolution` cells over `plane` around `target`.
    pub fn new(plane: Plane, resolution: usize, target: [f64; 3]) -> Self {
        Grid {
            plane,
            resolution,
            target,
        }
    }

    /// The number of cells, N².
    pub fn cell_count(&self) -> usize {
        self.resolution * self.resolution
    }

    /// The axes: across, then up.
    pub fn axes(&self) -> [Axis; 2] {
        let n = self.resolution;
        let axis = |name, label, centre: f64, half: f64| Axis {
            name,
            label,
            lo: centre - half,
            hi: centre + half,
            cells: n,
        };
        let [xi1, xi2, xi3] = self.target;
        match self.plane {
            Plane::Xi1Alpha { half_width, .. } => [
                axis("xi1", "ξ1(0)", xi1, half_width),
                axis("alpha", "α(0) [rad]", 0.0, PI),
            ],
            Plane::Xi2Xi3 { half_width, .. } => [
                axis("xi2", "ξ2(0)", xi2, half_width),
                axis("xi3", "ξ3(0)", xi3, half_width),
            ],
        }
    }

    /// The plane coordinates of cell `index` (row by row, from the bottom left).
    pub fn point(&self, index: usize) -> (f64, f64) {
        let [across, up] = self.axes();
        let n = self.resolution;
        (across.centre(index % n), up.centre(index / n))
    }

    /// ξ(0) at plane coordinates `(u, v)`.
    pub fn xi0(&self, (u, v): (f64, f64)) -> [f64; 3] {
        let [_, xi2, xi3] = self.target;
        match self.plane {
            Plane::Xi1Alpha { rho_alpha, .. } => {
                [u, xi2 + rho_alpha * v.cos(), xi3 + rho_alpha * v.sin()]
            }
            Plane::Xi2Xi3 { xi1, .. } => [xi1, u, v],
        }
    }

    /// The plane coordinates of a state ξ: (ξ1, α) or (ξ2, ξ3), dropping ρα or ξ1.
    pub fn project(&self, xi: [f64; 3]) -> (f64, f64) {
        match self.plane {
            Plane::Xi1Alpha { .. } => (xi[0], alpha_of(xi, self.target)),
            Plane::Xi2Xi3 { .. } => (xi[1], xi[2]),
        }
    }
}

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
    /// System B with sgn ξ1(0) ≠ sgn ξd1: A5 fails across ξ1 = 0 (eq. 70).
    SignCondition,
    /// The law itself refuses ξ(0): ρα = 0, β ∉ Ω, α ∉ Ω ∪ Ω′, …
    Control(ControlError),
}

impl Infeasible {
    /// A short key for JSON and CSV.
    pub fn kind(&self) -> &'static str {
        match self {
            Infeasible::SignCondition => "sign_condition",
            Infeasible::Control(error) => error_kind(error),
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
    /// A control error ended the run.
    Stopped {
        /// When, s.
        t: f64,
        /// Which error.
        error: ControlError,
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
pub fn error_kind(error: &ControlError) -> &'static str {
    match error {
        ControlError::NonFiniteState { .. } => "non_finite_state",
        ControlError::RhoAlphaZero => "rho_alpha_zero",
        ControlError::BetaOutsideOmega { .. } => "beta_outside_omega",
        ControlError::AlphaOutsideDomain { .. } => "alpha_outside_domain",
        ControlError::InputGainVanishes { .. } => "input_gain_vanishes",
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

/// Ω of a system.
pub fn omega(system: SystemKind) -> Omega {
    match system {
        SystemKind::A => SystemA::OMEGA,
        SystemKind::B => SystemB::OMEGA,
    }
}

/// The angles where Ω and Ω′ end, in (−π, π], sorted: α on one of them lies in neither
/// (eq. 24), and γ(α, β) → ∞ as α nears the ends of Ω (A11).
pub fn boundaries(omega: Omega) -> Vec<f64> {
    let mut angles = vec![omega.lo, omega.hi, oplus(omega.lo, PI), oplus(omega.hi, PI)];
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    angles
}

/// The distance of α to the nearest end of Ω or Ω′, rad (NaN for α = NaN).
pub fn distance_to_boundary(alpha: f64, omega: Omega) -> f64 {
    if alpha.is_nan() {
        return f64::NAN;
    }
    let distances = boundaries(omega)
        .into_iter()
        .map(|b| ominus(alpha, b).abs());
    distances.fold(f64::INFINITY, f64::min)
}

/// Whether ξ(0) must have the sign of ξd1: System B's A5 (eq. 70).
fn has_sign_condition(system: SystemKind) -> bool {
    system == SystemKind::B
}

/// sgn a = sgn b, with 0 the sign of neither.
fn same_sign(a: f64, b: f64) -> bool {
    (a > 0.0 && b > 0.0) || (a < 0.0 && b < 0.0)
}

/// α = arg x* of ξ, or NaN where ρα = 0.
fn alpha_of(xi: [f64; 3], target: [f64; 3]) -> f64 {
    let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
    if x2 == 0.0 && x3 == 0.0 {
        f64::NAN
    } else {
        x3.atan2(x2)
    }
}

/// One system under one law: what it takes to run a cell.
struct Runner<'a, S> {
    system: &'a S,
    law: Law,
    settings: &'a Settings,
    sign_condition: bool,
}

impl<S: PolarSystem> Runner<'_, S> {
    /// Why the controller is not defined at ξ(0), if it is not.
    fn infeasibility(&self, xi0: [f64; 3]) -> Option<Infeasible> {
        let target = self.system.target();
        if self.sign_condition && !same_sign(xi0[0], target[0]) {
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
    /// The system.
    pub system: SystemKind,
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

/// Runs every cell of `grid`, in parallel on rayon's pool, calling `progress` after each.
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
    let started = Instant::now();
    let (target, gains) = (grid.target, settings.gains);
    let sign_condition = has_sign_condition(system);
    let cells = match system {
        SystemKind::A => {
            let system = SystemA::new(target, gains)?;
            run_cells(
                &runner(&system, law, settings, sign_condition),
                grid,
                &progress,
            )
        }
        SystemKind::B => {
            let system = SystemB::new(target, gains)?;
            run_cells(
                &runner(&system, law, settings, sign_condition),
                grid,
                &progress,
            )
        }
    };
    Ok(Sweep {
        system,
        law,
        grid: *grid,
        settings: *settings,
        cells,
        wall_time: started.elapsed().as_secs_f64(),
    })
}

fn runner<'a, S>(
    system: &'a S,
    law: Law,
    settings: &'a Settings,
    sign_condition: bool,
) -> Runner<'a, S> {
    Runner {
        system,
        law,
        settings,
        sign_condition,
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
    let sign_condition = has_sign_condition(system);
    Ok(match system {
        SystemKind::A => runner(
            &SystemA::new(target, settings.gains)?,
            law,
            settings,
            sign_condition,
        )
        .outcome(xi0),
        SystemKind::B => runner(
            &SystemB::new(target, settings.gains)?,
            law,
            settings,
            sign_condition,
        )
        .outcome(xi0),
    })
}

/// The span of the times to converge over several sweeps, in whole seconds (the whole
/// horizon if none converged): one colour scale for all their heat maps.
pub fn time_span(sweeps: &[Sweep]) -> Range<f64> {
    let times = sweeps
        .iter()
        .flat_map(|s| &s.cells)
        .filter_map(|c| match c.outcome {
            Outcome::Converged { t } => Some(t),
            _ => None,
        });
    let (lo, hi) = times.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
        (lo.min(t), hi.max(t))
    });
    if lo.is_finite() && hi.is_finite() {
        lo.floor()..hi.ceil().max(lo.floor() + 1.0)
    } else {
        let horizon = sweeps.first().map_or(1.0, |s| s.settings.horizon);
        0.0..horizon
    }
}

/// A value for each category.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ByCategory<T> {
    /// Reached the goal within the horizon.
    pub converged: T,
    /// Ran to the horizon without reaching it.
    pub not_converged: T,
    /// Ended by a control error.
    pub stopped: T,
    /// The controller is not defined at ξ(0).
    pub infeasible: T,
}

impl<T> ByCategory<T> {
    /// The value of `category`.
    pub fn get(&self, category: Category) -> &T {
        match category {
            Category::Converged => &self.converged,
            Category::NotConverged => &self.not_converged,
            Category::Stopped => &self.stopped,
            Category::Infeasible => &self.infeasible,
        }
    }

    fn get_mut(&mut self, category: Category) -> &mut T {
        match category {
            Category::Converged => &mut self.converged,
            Category::NotConverged => &mut self.not_converged,
            Category::Stopped => &mut self.stopped,
            Category::Infeasible => &mut self.infeasible,
        }
    }
}

/// The grid, as written to JSON.
#[derive(Clone, Debug, Serialize)]
pub struct GridJson {
    /// `xi1-alpha` or `xi2-xi3`.
    pub plane: &'static str,
    /// How ξ(0) is formed from the plane coordinates.
    pub state: String,
    /// N: the grid is N × N, sampled at cell centres.
    pub resolution: usize,
    /// The axes, across then up.
    pub axes: [Axis; 2],
    /// ξd.
    pub target: [f64; 3],
}

impl GridJson {
    fn of(grid: &Grid) -> Self {
        let state = match grid.plane {
            Plane::Xi1Alpha { rho_alpha, .. } => {
                format!("ξ(0) = [ξ1, ξd2 + ρα cos α, ξd3 + ρα sin α] with ρα(0) = {rho_alpha}")
            }
            Plane::Xi2Xi3 { xi1, .. } => format!("ξ(0) = [{xi1}, ξ2, ξ3]"),
        };
        GridJson {
            plane: grid.plane.name(),
            state,
            resolution: grid.resolution,
            axes: grid.axes(),
            target: grid.target,
        }
    }
}

/// Statistics of the times to converge, s.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct TimeStats {
    /// The fastest.
    pub min: f64,
    /// The median.
    pub median: f64,
    /// The slowest.
    pub max: f64,
}

/// What the feasible starts that did not converge (not converged or stopped) have in
/// common.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Failures {
    /// How many.
    pub count: usize,
    /// Where α(0) lies: `Omega`, `Omega'` or `neither`.
    pub alpha0_branch: BTreeMap<&'static str, usize>,
    /// The sign of ξ1(0): `positive`, `negative` or `zero`.
    pub xi1_sign: BTreeMap<&'static str, usize>,
    /// The control errors that stopped runs, by kind.
    pub stopped_by_error: BTreeMap<&'static str, usize>,
    /// The range of ξ1(0) among them.
    pub xi1_range: Option<[f64; 2]>,
    /// The median of the least ‖x‖ reached by the runs that ran to the horizon.
    pub median_closest_norm: Option<f64>,
    /// Runs that ran to the horizon having come within ten times the threshold.
    pub near_misses: usize,
    /// All feasible starts and the failures among them by the distance of α(0) to the
    /// nearest end of Ω or Ω′, with the median time to converge of each bin.
    pub alpha0_to_boundary: Vec<BoundaryBin>,
}

/// The feasible starts whose α(0) lies within a band of distances to the ends of Ω, Ω′.
#[derive(Clone, Debug, Serialize)]
pub struct BoundaryBin {
    /// The band, e.g. `π/32–π/16`.
    pub band: &'static str,
    /// Its upper edge, rad (the lower is the previous band's).
    pub below: f64,
    /// Feasible starts in the band.
    pub feasible: usize,
    /// Failures among them.
    pub failures: usize,
    /// The median time to converge of those that did, s.
    pub median_time: Option<f64>,
}

/// The bands of [`BoundaryBin`]: upper edges as fractions of π.
const BANDS: [(&str, f64); 5] = [
    ("0–π/32", 1.0 / 32.0),
    ("π/32–π/16", 1.0 / 16.0),
    ("π/16–π/8", 1.0 / 8.0),
    ("π/8–π/4", 1.0 / 4.0),
    ("π/4–π/2", 1.0 / 2.0),
];

/// One sweep's results, for `sweep.json`.
#[derive(Clone, Debug, Serialize)]
pub struct SweepReport {
    /// `"A"` or `"B"`.
    pub system: SystemKind,
    /// `original` or `hybrid`.
    pub law: &'static str,
    /// The hybrid dead zone ε (null for the original law).
    pub hybrid_eps: Option<f64>,
    /// What "converged" means for this law.
    pub goal: String,
    /// The grid.
    pub grid: GridJson,
    /// Cells per category; they add up to N².
    pub counts: ByCategory<usize>,
    /// Fractions of N² per category.
    pub fractions: ByCategory<f64>,
    /// The fraction converged among all starts.
    pub converged_of_all: f64,
    /// The fraction converged among the feasible starts (null if none is).
    pub converged_of_feasible: Option<f64>,
    /// The times to converge (null if none did).
    pub time_to_converge: Option<TimeStats>,
    /// What the failures have in common.
    pub failures: Failures,
    /// Infeasible starts by reason.
    pub infeasible_by_reason: BTreeMap<&'static str, usize>,
    /// Wall time of this sweep, s.
    pub wall_time_s: f64,
}

impl Sweep {
    /// Cells per category.
    pub fn counts(&self) -> ByCategory<usize> {
        let mut counts = ByCategory::default();
        for cell in &self.cells {
            *counts.get_mut(cell.outcome.category()) += 1;
        }
        counts
    }

    /// What "converged" means for this sweep's law.
    pub fn goal(&self) -> String {
        let (threshold, horizon) = (self.settings.threshold, self.settings.horizon);
        match self.law {
            Law::Original => format!("‖x‖ < {threshold:e} within {horizon} s"),
            Law::Hybrid(h) => format!(
                "x1 → 0 and ‖x*‖ ≤ ε = {:e} at {horizon} s: in the local mode (u2 = 0) \
                 with |x1| < {threshold:e}",
                h.eps_out
            ),
        }
    }

    /// The JSON report.
    pub fn report(&self) -> SweepReport {
        let counts = self.counts();
        let total = self.cells.len().max(1) as f64;
        let fraction = |n: usize| n as f64 / total;
        let feasible = self.cells.len() - counts.infeasible;
        SweepReport {
            system: self.system,
            law: law_name(self.law),
            hybrid_eps: match self.law {
                Law::Hybrid(h) => Some(h.eps_in),
                Law::Original => None,
            },
            goal: self.goal(),
            grid: GridJson::of(&self.grid),
            counts,
            fractions: ByCategory {
                converged: fraction(counts.converged),
                not_converged: fraction(counts.not_converged),
                stopped: fraction(counts.stopped),
                infeasible: fraction(counts.infeasible),
            },
            converged_of_all: fraction(counts.converged),
            converged_of_feasible: (feasible > 0)
                .then(|| counts.converged as f64 / feasible as f64),
            time_to_converge: self.time_stats(),
            failures: self.failures(),
            infeasible_by_reason: self.infeasible_by_reason(),
            wall_time_s: self.wall_time,
        }
    }

    fn time_stats(&self) -> Option<TimeStats> {
        let mut times: Vec<f64> = self
            .cells
            .iter()
            .filter_map(|c| match c.outcome {
                Outcome::Converged { t } => Some(t),
                _ => None,
            })
            .collect();
        times.sort_by(f64::total_cmp);
        Some(TimeStats {
            min: *times.first()?,
            median: median(&times)?,
            max: *times.last()?,
        })
    }

    fn failures(&self) -> Failures {
        let omega = omega(self.system);
        let failed = self.cells.iter().filter(|c| {
            matches!(
                c.outcome.category(),
                Category::NotConverged | Category::Stopped
            )
        });
        let mut failures = Failures::default();
        let mut closest = Vec::new();
        for cell in failed {
            failures.count += 1;
            *failures
                .alpha0_branch
                .entry(branch_name(omega.branch(cell.alpha0)))
                .or_default() += 1;
            *failures.xi1_sign.entry(sign_name(cell.xi0[0])).or_default() += 1;
            let [lo, hi] = failures
                .xi1_range
                .unwrap_or([f64::INFINITY, f64::NEG_INFINITY]);
            failures.xi1_range = Some([lo.min(cell.xi0[0]), hi.max(cell.xi0[0])]);
            match cell.outcome {
                Outcome::Stopped { error, .. } => {
                    *failures
                        .stopped_by_error
                        .entry(error_kind(&error))
                        .or_default() += 1;
                }
                Outcome::NotConverged { closest: c, .. } => {
                    failures.near_misses += usize::from(c < 10.0 * self.settings.threshold);
                    closest.push(c);
                }
                _ => {}
            }
        }
        closest.sort_by(f64::total_cmp);
        failures.median_closest_norm = median(&closest);
        failures.alpha0_to_boundary = self.boundary_bins();
        failures
    }

    fn boundary_bins(&self) -> Vec<BoundaryBin> {
        let omega = omega(self.system);
        let feasible: Vec<(f64, &Cell)> = self
            .cells
            .iter()
            .filter(|c| c.outcome.category() != Category::Infeasible)
            .map(|c| (distance_to_boundary(c.alpha0, omega), c))
            .collect();
        let mut lower = 0.0;
        let mut bins = Vec::new();
        for (band, upper) in BANDS {
            let below = upper * PI;
            let inside = feasible.iter().filter(|(d, _)| lower <= *d && *d < below);
            let mut times = Vec::new();
            let (mut count, mut failures) = (0, 0);
            for (_, cell) in inside {
                count += 1;
                match cell.outcome {
                    Outcome::Converged { t } => times.push(t),
                    _ => failures += 1,
                }
            }
            times.sort_by(f64::total_cmp);
            bins.push(BoundaryBin {
                band,
                below,
                feasible: count,
                failures,
                median_time: median(&times),
            });
            lower = below;
        }
        bins
    }

    fn infeasible_by_reason(&self) -> BTreeMap<&'static str, usize> {
        let mut reasons = BTreeMap::new();
        for cell in &self.cells {
            if let Outcome::Infeasible(reason) = cell.outcome {
                *reasons.entry(reason.kind()).or_default() += 1;
            }
        }
        reasons
    }

    /// The cells as CSV: plane coordinates, ξ(0), α(0), β(0), category and detail (the
    /// time to converge, the least ‖x‖, or the error's kind).
    pub fn csv(&self) -> String {
        let [across, up] = self.grid.axes();
        let mut text = format!(
            "across_{},up_{},xi1,xi2,xi3,alpha0,beta0,category,detail\n",
            across.name, up.name
        );
        for (index, cell) in self.cells.iter().enumerate() {
            let (u, v) = self.grid.point(index);
            let [xi1, xi2, xi3] = cell.xi0;
            let detail = match cell.outcome {
                Outcome::Converged { t } => format!("{t}"),
                Outcome::NotConverged { closest, .. } => format!("{closest:e}"),
                Outcome::Stopped { error, .. } => error_kind(&error).to_owned(),
                Outcome::Infeasible(reason) => reason.kind().to_owned(),
            };
            text += &format!(
                "{u},{v},{xi1},{xi2},{xi3},{},{},{},{detail}\n",
                cell.alpha0,
                cell.beta0,
                cell.outcome.category().key()
            );
        }
        text
    }
}

/// The median of sorted values.
fn median(sorted: &[f64]) -> Option<f64> {
    let n = sorted.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(sorted[n / 2]),
        _ => Some(0.5 * (sorted[n / 2 - 1] + sorted[n / 2])),
    }
}

fn branch_name(branch: Option<Branch>) -> &'static str {
    match branch {
        Some(Branch::Omega) => "Omega",
        Some(Branch::Opposite) => "Omega'",
        None => "neither",
    }
}

fn sign_name(value: f64) -> &'static str {
    if value > 0.0 {
        "positive"
    } else if value < 0.0 {
        "negative"
    } else {
        "zero"
    }
}

/// The settings, as written to JSON.
#[derive(Clone, Debug, Serialize)]
pub struct SettingsJson {
    /// The gains.
    pub gains: GainsJson,
    /// The horizon, s.
    pub horizon: f64,
    /// The goal's threshold.
    pub threshold: f64,
    /// `dormand-prince`.
    pub integrator: &'static str,
    /// `original` (ξ integrated, the law computed from ξ) or `error` (x).
    pub coordinates: &'static str,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// The interval at which the goal is checked, s.
    pub every: f64,
    /// The chunk after which a run may end early, s.
    pub chunk: f64,
}

impl SettingsJson {
    /// The JSON form of `settings`.
    pub fn of(settings: &Settings) -> Self {
        let g = settings.gains;
        SettingsJson {
            gains: GainsJson {
                k1: g.k1,
                k2: g.k2,
                m: g.m,
                c: g.c,
            },
            horizon: settings.horizon,
            threshold: settings.threshold,
            integrator: "dormand-prince",
            coordinates: match settings.coordinates {
                Coordinates::Original => "original",
                Coordinates::Error => "error",
            },
            rtol: settings.rtol,
            atol: settings.atol,
            every: settings.every,
            chunk: settings.chunk,
        }
    }
}

/// `sweep.json`.
#[derive(Clone, Debug, Serialize)]
pub struct SweepJson {
    /// How every run was simulated and judged.
    pub settings: SettingsJson,
    /// rayon's worker threads.
    pub threads: usize,
    /// Wall time of all the sweeps, s.
    pub wall_time_s: f64,
    /// One report per (system, law).
    pub sweeps: Vec<SweepReport>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller_core::hybrid::Hybrid;

    fn hybrid() -> Law {
        Law::Hybrid(Hybrid::switch(1e-3).unwrap())
    }

    fn quick() -> Settings {
        Settings {
            horizon: 20.0,
            ..Settings::PAPER
        }
    }

    #[test]
    fn cells_are_centred_and_cover_the_plane() {
        let grid = Grid::new(Plane::XI1_ALPHA, 4, [3.0, 2.0, 4.0]);
        let [xi1, alpha] = grid.axes();
        assert_eq!((xi1.lo, xi1.hi), (-1.0, 7.0));
        assert_eq!(grid.point(0), (0.0, -0.75 * PI));
        assert_eq!(grid.point(15), (6.0, 0.75 * PI));
        assert!((alpha.centre(2) - PI / 4.0).abs() < 1e-15);
        let xi0 = grid.xi0(grid.point(10));
        let (u, v) = grid.project(xi0);
        assert!(
            (u - 4.0).abs() < 1e-12 && (v - PI / 4.0).abs() < 1e-12,
            "{u}, {v}"
        );
    }

    #[test]
    fn the_xi2_xi3_plane_holds_xi1_fixed() {
        let grid = Grid::new(Plane::XI2_XI3, 8, [3.0, 2.0, 4.0]);
        assert_eq!(grid.xi0((4.0, 6.0)), [1.0, 4.0, 6.0]);
        assert_eq!(grid.axes()[1].lo, 0.0);
    }

    #[test]
    fn system_b_needs_the_sign_of_the_target() {
        let outcome = outcome(
            SystemKind::B,
            Law::Original,
            [3.0, 2.0, 4.0],
            &quick(),
            [-1.0, 4.0, 6.0],
        );
        assert_eq!(
            outcome.unwrap(),
            Outcome::Infeasible(Infeasible::SignCondition)
        );
    }

    #[test]
    fn the_singular_start_is_infeasible_for_the_original_law_only() {
        let at_target_plane = [1.0, 2.0, 4.0];
        let original = outcome(
            SystemKind::A,
            Law::Original,
            [3.0, 2.0, 4.0],
            &quick(),
            at_target_plane,
        );
        assert_eq!(
            original.unwrap(),
            Outcome::Infeasible(Infeasible::Control(ControlError::RhoAlphaZero))
        );
        // the hybrid law starts in its local mode and only has x1 to bring to 0
        let hybrid = outcome(
            SystemKind::A,
            hybrid(),
            [3.0, 2.0, 4.0],
            &quick(),
            at_target_plane,
        );
        assert!(matches!(hybrid.unwrap(), Outcome::Converged { t } if t < 6.0));
    }

    #[test]
    fn the_papers_start_converges_under_both_laws() {
        for system in [SystemKind::A, SystemKind::B] {
            for law in [Law::Original, hybrid()] {
                let result = outcome(system, law, [3.0, 2.0, 4.0], &quick(), [1.0, 4.0, 6.0]);
                assert!(
                    matches!(result.unwrap(), Outcome::Converged { t } if t > 5.0 && t < 20.0),
                    "{system:?} {}",
                    law_name(law)
                );
            }
        }
    }

    #[test]
    fn distances_to_the_ends_of_omega_and_its_opposite() {
        let (a, b) = (SystemA::OMEGA, SystemB::OMEGA);
        assert_eq!(boundaries(a).len(), 2);
        assert_eq!(boundaries(b).len(), 4);
        // −π, π is an end of System B's Ω′ = (−π, −π/2) but inside System A's
        assert!((distance_to_boundary(-3.0, b) - (PI - 3.0)).abs() < 1e-12);
        assert!((distance_to_boundary(PI, a) - PI / 2.0).abs() < 1e-12);
        assert!((distance_to_boundary(0.1, b) - 0.1).abs() < 1e-12);
        assert!(distance_to_boundary(f64::NAN, b).is_nan());
    }

    #[test]
    fn the_median_of_sorted_values() {
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[1.0, 2.0, 9.0]), Some(2.0));
        assert_eq!(median(&[1.0, 2.0, 4.0, 9.0]), Some(3.0));
    }

    #[test]
    fn a_small_sweep_adds_up_and_reports() {
        let grid = Grid::new(Plane::XI1_ALPHA, 4, [3.0, 2.0, 4.0]);
        let result = sweep(SystemKind::B, Law::Original, &grid, &quick(), || {}).unwrap();
        let counts = result.counts();
        let sum: usize = Category::ALL.iter().map(|&c| counts.get(c)).sum();
        assert_eq!(sum, 16);
        // α = ±3π/4 and ±π/4: only π/4 ∈ Ω and −3π/4 ∈ Ω′ are feasible, and not at ξ1 = 0
        assert_eq!(counts.infeasible, 16 - 2 * 3);
        let report = result.report();
        assert_eq!(report.infeasible_by_reason["alpha_outside_domain"], 6);
        assert_eq!(report.infeasible_by_reason["sign_condition"], 4);
        let fractions: f64 = Category::ALL.iter().map(|&c| report.fractions.get(c)).sum();
        assert!((fractions - 1.0).abs() < 1e-12);
        assert_eq!(result.csv().lines().count(), 17);
    }
}
