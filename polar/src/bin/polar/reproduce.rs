//! `polar reproduce`: every run of the paper's Section 5.3, with figures and summaries.

use crate::Failure;
use std::path::{Path, PathBuf};
use std::time::Instant;

use controller_core::simulate::{Sample, Trajectory};
use polar::experiments::{catalogue, Experiment};
use polar::summary::{markdown, summarize, RunSummary};
use polar::{plot, table};

/// Where to write.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// Output directory for the figures, summary.md and summary.json.
    #[arg(long, default_value = "reproduction")]
    out: PathBuf,
    /// Also write each run's samples as CSV here, one file per run (`A1.csv`, …): t, ξ,
    /// x, u1, u2, α, β, ρα and the hybrid mode, the data of the figures.
    #[arg(long, value_name = "DIR")]
    csv: Option<PathBuf>,
    /// Print no progress line per run on stderr.
    #[arg(long)]
    quiet: bool,
}

/// The paths figures: file, title, and the runs drawn together.
const PATH_FIGURES: [(&str, &str, &[&str]); 4] = [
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

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    for dir in std::iter::once(&args.out).chain(&args.csv) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let started = Instant::now();
    let experiments = catalogue();
    let mut runs: Vec<(Experiment, Trajectory)> = Vec::with_capacity(experiments.len());
    for (i, experiment) in experiments.into_iter().enumerate() {
        let clock = Instant::now();
        let trajectory = experiment
            .run()
            .map_err(|e| format!("{}: {e}", experiment.name))?;
        let figure = args.out.join(format!("{}.svg", experiment.name));
        let title = format!("Sim {}: {}", experiment.name, experiment.claim);
        plot::four_panel(&figure, &title, &trajectory).map_err(|e| e.to_string())?;
        if let Some(dir) = &args.csv {
            let path = dir.join(format!("{}.csv", experiment.name));
            std::fs::write(&path, table::csv(&trajectory))
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        if !args.quiet {
            let last = trajectory.last().map_or(f64::NAN, Sample::error_norm);
            eprintln!(
                "[{:2}/{}] {:<24} {:>7.1} ms  ‖x(end)‖ = {last:.2e}{}",
                i + 1,
                catalogue().len(),
                experiment.name,
                clock.elapsed().as_secs_f64() * 1e3,
                trajectory
                    .stopped
                    .map_or(String::new(), |e| format!("  stopped {e}")),
            );
        }
        runs.push((experiment, trajectory));
    }
    write_paths(&args.out, &runs)?;
    let summaries: Vec<RunSummary> = runs
        .iter()
        .map(|(e, t)| summarize(e, e.system.omega(), t))
        .collect();
    write_summaries(&args.out, &summaries)?;
    println!("{}", markdown(&summaries));
    if args.quiet {
        return Ok(());
    }
    eprintln!(
        "{} runs in {:.2} s; figures, summary.md and summary.json in {}",
        runs.len(),
        started.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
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
