//! `polar reproduce`: every run of the paper's Section 5.3, with figures and summaries.

use std::path::PathBuf;
use std::time::Instant;

use controller_core::simulate::Sample;
use polar::reproduce::{reproduce, Progress};
use polar::summary::markdown;

use crate::Failure;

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

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    for dir in std::iter::once(&args.out).chain(&args.csv) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let started = Instant::now();
    let progress = |p: &Progress<'_>| {
        if args.quiet {
            return;
        }
        let last = p.trajectory.last().map_or(f64::NAN, Sample::error_norm);
        eprintln!(
            "[{:2}/{}] {:<24} {:>7.1} ms  ‖x(end)‖ = {last:.2e}{}",
            p.index + 1,
            p.count,
            p.experiment.name,
            p.elapsed.as_secs_f64() * 1e3,
            p.trajectory
                .stopped
                .map_or(String::new(), |e| format!("  stopped {e}")),
        );
    };
    let reproduction = reproduce(&args.out, args.csv.as_deref(), progress)?;
    println!("{}", markdown(&reproduction.summaries));
    if !args.quiet {
        eprintln!(
            "{} runs in {:.2} s; figures, summary.md and summary.json in {}",
            reproduction.runs.len(),
            started.elapsed().as_secs_f64(),
            args.out.display()
        );
    }
    Ok(())
}
