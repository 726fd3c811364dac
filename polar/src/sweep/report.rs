//! Statistics of finished sweeps, and their JSON and CSV forms.

use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::ops::Range;

use controller_core::angle::Branch;
use controller_core::simulate::{Coordinates, Law};
use controller_core::Gains;
use serde::Serialize;

use super::grid::{distance_to_boundary, Axis, Grid, Plane};
use super::run::{error_kind, law_name, Category, Cell, Outcome, Settings, Sweep};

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
    /// `"A"` or `"B"`, or the name of a system declared at run time.
    pub system: String,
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
            system: self.system.clone(),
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
        let omega = self.omega;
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
        let omega = self.omega;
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
    pub gains: Gains,
    /// The horizon, s.
    pub horizon: f64,
    /// The goal's threshold.
    pub threshold: f64,
    /// `dormand-prince`.
    pub integrator: &'static str,
    /// `original` (ξ integrated, the law computed from ξ) or `error` (x).
    pub coordinates: Coordinates,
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
        SettingsJson {
            gains: settings.gains,
            horizon: settings.horizon,
            threshold: settings.threshold,
            integrator: "dormand-prince",
            coordinates: settings.coordinates,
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

    #[test]
    fn the_median_of_sorted_values() {
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[1.0, 2.0, 9.0]), Some(2.0));
        assert_eq!(median(&[1.0, 2.0, 4.0, 9.0]), Some(3.0));
    }
}
