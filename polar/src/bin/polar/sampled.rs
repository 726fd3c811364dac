//! `polar sampled`: Sim A1 and B1 through a zero-order hold, ‖x(15)‖ against its period.

use crate::Failure;
use std::path::PathBuf;

use polar::experiments::SystemKind;
use polar::plot::{self, SweepSeries};
use polar::sampled::{longest_period, markdown, periods, run, SampledRun};

/// The most periods: each is a run of both systems.
const MAX_COUNT: usize = 1000;

/// Where to write, and how many periods.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// Output directory for sampled.svg, sampled.md and sampled.json.
    #[arg(long, default_value = "sampled")]
    out: PathBuf,
    /// Periods from 1 ms to 0.5 s, spaced evenly in log T.
    #[arg(long, default_value_t = 28)]
    count: usize,
}

pub(crate) fn run_sweep(args: &Args) -> Result<(), Failure> {
    if !(2..=MAX_COUNT).contains(&args.count) {
        return Err(Failure::Usage(format!(
            "--count must be between 2 and {MAX_COUNT}, got {}",
            args.count
        )));
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let periods = periods(args.count);
    let sweep = |system| -> Result<(Vec<SampledRun>, Option<f64>), String> {
        let runs = periods
            .iter()
            .map(|&period| run(system, period))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        let longest = longest_period(system, &runs).map_err(|e| e.to_string())?;
        Ok((runs, longest))
    };
    let (a, longest_a) = sweep(SystemKind::A)?;
    let (b, longest_b) = sweep(SystemKind::B)?;
    let longest = |t: Option<f64>| t.map_or("none".to_owned(), |t| format!("{t:.4} s"));
    let text = format!(
        "{}\nLongest period reaching ‖x‖ < 1e-3 by 15 s: A1 {}, B1 {}\n",
        markdown(&a, &b),
        longest(longest_a),
        longest(longest_b)
    );
    let series = [
        SweepSeries {
            label: "Sim A1",
            runs: &a,
            longest: longest_a,
        },
        SweepSeries {
            label: "Sim B1",
            runs: &b,
            longest: longest_b,
        },
    ];
    let title = "Sim A1, B1 through a zero-order hold: ‖x(15 s)‖ against T";
    plot::sampled(&args.out.join("sampled.svg"), title, &series).map_err(|e| e.to_string())?;
    let json = serde_json::json!({
        "A1": { "runs": a, "longest_period": longest_a },
        "B1": { "runs": b, "longest_period": longest_b },
    });
    let json = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    for (name, contents) in [("sampled.md", &text), ("sampled.json", &json)] {
        let path = args.out.join(name);
        std::fs::write(&path, contents)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    print!("{text}");
    Ok(())
}
