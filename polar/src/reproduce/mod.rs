//! The paper's Section 5.3 reproduced: every run of the catalogue simulated, its
//! four-panel figure, the path figures (Figs. 6, 11), and summary.md and summary.json
//! written to one directory. `polar reproduce` is this module behind a command line.

use std::path::Path;
use std::time::{Duration, Instant};

use controller_core::simulate::Trajectory;

use crate::experiments::{catalogue, Experiment};
use crate::summary::{markdown, summarize, RunSummary};
use crate::{plot, table};

#[cfg(test)]
mod tests;

/// The path figures: file, title, and the runs drawn together.
pub const PATH_FIGURES: [(&str, &str, &[&str]); 4] = [
    (
        "paths_A1_A2.svg",
        "Paths of Sim A1 and A2 in ξ-space (Fig. 6a)",
        &["A1", "A2"],
    ),
    (
        "paths_B1_B2.svg",
        "Paths of Sim B1 and B2 in ξ-space (Fig. 6b)",
        &["B1", "B2"],
    ),
    (
        "paths_A3_m.svg",
        "Sim A1 and A3: m = 1, 3, 9 (Fig. 11a)",
        &["A3_m1", "A1", "A3_m9"],
    ),
    (
        "paths_B3_c.svg",
        "Sim B1 and B3: c = 0.05, 0.5, 1, 2 (Fig. 11b)",
        &["B3_c0.05", "B1", "B3_c1", "B3_c2"],
    ),
];

/// One run done, for a progress line.
pub struct Progress<'a> {
    /// Which run, from 0.
    pub index: usize,
    /// How many runs in all.
    pub count: usize,
    /// The run's experiment.
    pub experiment: &'a Experiment,
    /// Its trajectory.
    pub trajectory: &'a Trajectory,
    /// How long it took, with its figure.
    pub elapsed: Duration,
}

/// Every run of the catalogue, and their summaries.
pub struct Reproduction {
    /// Each experiment with its trajectory, in the catalogue's order.
    pub runs: Vec<(Experiment, Trajectory)>,
    /// Each run's summary, in the same order.
    pub summaries: Vec<RunSummary>,
}

/// Runs the catalogue into `out` (which must exist): a figure per run, the path figures,
/// summary.md and summary.json; with `csv`, each run's samples as `<name>.csv` there.
/// `progress` is called after each run.
///
/// # Errors
///
/// A run that cannot be built (its gains or target), or a file that cannot be written.
pub fn reproduce(
    out: &Path,
    csv: Option<&Path>,
    mut progress: impl FnMut(&Progress<'_>),
) -> Result<Reproduction, String> {
    let experiments = catalogue();
    let count = experiments.len();
    let mut runs: Vec<(Experiment, Trajectory)> = Vec::with_capacity(count);
    for (index, experiment) in experiments.into_iter().enumerate() {
        let clock = Instant::now();
        let trajectory = experiment
            .run()
            .map_err(|e| format!("{}: {e}", experiment.name))?;
        let figure = out.join(format!("{}.svg", experiment.name));
        let title = format!("Sim {}: {}", experiment.name, experiment.claim);
        plot::four_panel(&figure, &title, &trajectory).map_err(|e| e.to_string())?;
        if let Some(dir) = csv {
            let path = dir.join(format!("{}.csv", experiment.name));
            std::fs::write(&path, table::csv(&trajectory))
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        progress(&Progress {
            index,
            count,
            experiment: &experiment,
            trajectory: &trajectory,
            elapsed: clock.elapsed(),
        });
        runs.push((experiment, trajectory));
    }
    write_paths(out, &runs)?;
    let summaries: Vec<RunSummary> = runs
        .iter()
        .map(|(e, t)| summarize(e, e.system.omega(), t))
        .collect();
    write_summaries(out, &summaries)?;
    Ok(Reproduction { runs, summaries })
}

fn write_paths(out: &Path, runs: &[(Experiment, Trajectory)]) -> Result<(), String> {
    for (file, title, names) in PATH_FIGURES {
        let selected: Vec<(&str, &Trajectory)> = names
            .iter()
            .filter_map(|name| runs.iter().find(|(e, _)| e.name == *name))
            .map(|(e, t)| (e.name.as_str(), t))
            .collect();
        let target = runs[0].0.target;
        plot::paths(&out.join(file), title, target, &selected).map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn write_summaries(out: &Path, summaries: &[RunSummary]) -> Result<(), String> {
    let json = serde_json::json!({ "runs": summaries });
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    let write = |name: &str, contents: &str| {
        std::fs::write(out.join(name), contents).map_err(|e| format!("cannot write {name}: {e}"))
    };
    write("summary.json", &text)?;
    write("summary.md", &markdown(summaries))
}
