//! `polar park`: a differential-drive robot parked by System A's controller.

use crate::Failure;
use std::fmt::Write as _;
use std::path::PathBuf;

use controller_core::simulate::Hold;
use controller_core::Gains;
use controller_core::Readable;
use polar::park::steering::{self, Actuation, Law, VelocityLimits, MAX_RUNS, MAX_STEPS, STEP};
use polar::park::unicycle::Pose;
use polar::park::{Manoeuvre, Parking};
use polar::plot;
use polar::settings::must_be_positive;

use crate::args::Vector3;
use crate::compare;

/// A parking manoeuvre, poses as `x,y,θ` (metres, radians).
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// The start pose, e.g. `0,0,0`.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "compare")]
    from: Option<Vector3>,
    /// The goal pose, e.g. `2,1,0.5`.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "compare")]
    to: Option<Vector3>,
    /// Instead of one manoeuvre, compare the laws (the paper's by both routes, Aicardi et
    /// al. 1995, the textbook linear law, VFO, Park–Kuipers as Nav2 runs it) on the four
    /// manoeuvres of docs/robot.md: print their table and write compare.svg.
    #[arg(long, conflicts_with_all = ["from", "to"])]
    compare: bool,
    /// With --compare, also write every row of every table to FILE as JSON.
    #[arg(long, value_name = "FILE", requires = "compare")]
    json: Option<PathBuf>,
    /// With --compare, tune every law's gains for one objective on the four manoeuvres,
    /// within the limits of the second table: J = Σ (time to 1e-3 + W ∫(v² + ω²) dt), by
    /// Nelder–Mead, each law's gains kept within its published stability conditions.
    #[arg(long, requires = "compare")]
    tune: bool,
    /// W, the weight of the effort in --tune's objective.
    #[arg(
        long,
        value_name = "W",
        default_value_t = 0.1,
        allow_hyphen_values = true
    )]
    weight: f64,
    /// The most Nelder–Mead iterations per law for --tune.
    #[arg(long, value_name = "N", default_value_t = 80)]
    iterations: u64,
    /// With --compare, tune (as --tune), then run every law at its tuned gains on the
    /// four manoeuvres under pose noise (σ 1 cm, 0.01 rad), a hold and a one-sample delay
    /// of up to 0.2 s, and v, ω scaled by 0.9 and 1.1: success rate, median and
    /// 95th-percentile time, path.
    #[arg(long, requires = "compare")]
    robustness: bool,
    /// With --compare, take every law's tuned gains from FILE, the --json of an earlier
    /// --tune or --robustness run, instead of tuning them again (as --tune, without
    /// its iterations; J and every run use this run's limits and horizon).
    #[arg(long, value_name = "FILE", requires = "compare")]
    tuned_gains: Option<PathBuf>,
    /// Seeded runs per law, manoeuvre and perturbation for --robustness.
    #[arg(long, value_name = "N", default_value_t = 100)]
    runs: usize,
    /// How long to drive, s (30 s for one manoeuvre, 60 s with --compare: Park–Kuipers
    /// at Nav2's speeds needs up to 39 s).
    #[arg(long)]
    horizon: Option<f64>,
    /// The largest |v|, m/s (with --limit-omega): both inputs scaled by one factor, which
    /// keeps the path and re-times it. With --compare, the limits of its second table
    /// (1 m/s unless given).
    #[arg(long, requires = "limit_omega", allow_hyphen_values = true)]
    limit_v: Option<f64>,
    /// The largest |ω|, rad/s (with --limit-v; with --compare 1 rad/s unless given).
    #[arg(long, requires = "limit_v", allow_hyphen_values = true)]
    limit_omega: Option<f64>,
    /// Compute (v, ω) every T seconds and hold it in between (a zero-order hold).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    sample_period: Option<f64>,
    /// Where to write path.svg, inputs.svg and parking.csv (compare.svg with --compare).
    #[arg(long, default_value = "parking")]
    out: PathBuf,
}

/// The most Nelder–Mead iterations per law: 7 laws × 1000 × 4 manoeuvres of 60 s is
/// about ten minutes of work.
const MAX_ITERATIONS: u64 = 1000;

/// The tolerance on the pose error that counts as parked.
const PARKED: f64 = 1e-3;

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let horizon = args
        .horizon
        .unwrap_or(if args.compare { 60.0 } else { 30.0 });
    bound_the_drive(horizon, args.sample_period)?;
    let hold = args
        .sample_period
        .map(|period| {
            Hold::new(period).map_err(|e| Failure::Usage(format!("--sample-period: {e}")))
        })
        .transpose()?;
    let limits = match (args.limit_v, args.limit_omega) {
        (Some(v), Some(omega)) => Some(VelocityLimits::new(v, omega).map_err(limit_flag)?),
        _ => None,
    };
    if args.compare {
        let limits = match limits {
            Some(limits) => limits,
            None => VelocityLimits::new(1.0, 1.0)?,
        };
        if !(args.weight.is_finite() && args.weight >= 0.0) {
            return Err(Failure::Usage(format!(
                "--weight must be finite and not negative, got {}",
                Readable(args.weight)
            )));
        }
        if !(1..=MAX_ITERATIONS).contains(&args.iterations) {
            return Err(Failure::Usage(format!(
                "--iterations must be from 1 to {MAX_ITERATIONS}, got {}",
                args.iterations
            )));
        }
        if !(1..=MAX_RUNS).contains(&args.runs) {
            return Err(Failure::Usage(format!(
                "--runs must be from 1 to {MAX_RUNS}, got {}",
                args.runs
            )));
        }
        let given = match &args.tuned_gains {
            Some(file) => Some((
                compare::read_tuned_gains(file).map_err(Failure::Input)?,
                file.clone(),
            )),
            None => None,
        };
        let tuning = (args.tune || args.robustness || given.is_some()).then_some(compare::Tuning {
            weight: args.weight,
            iterations: args.iterations,
            robustness: args.robustness.then_some(args.runs),
            given,
        });
        return Ok(compare::run(
            &args.out,
            horizon,
            hold,
            limits,
            tuning,
            args.json.as_deref(),
        )?);
    }
    let (Some(from), Some(to)) = (args.from, args.to) else {
        return Err(Failure::Usage(
            "a manoeuvre needs --from and --to (or --compare)".to_owned(),
        ));
    };
    let pose = |Vector3([x, y, theta]): Vector3| Pose { x, y, theta };
    let parking = match (limits, hold) {
        (None, None) => Manoeuvre {
            from: pose(from),
            to: pose(to),
            gains: Gains::PAPER,
            horizon,
        }
        .drive()
        .map_err(|e| Failure::Usage(format!("--from {} --to {}: {e}", from, to)))?,
        // limits and a hold act on the robot's own (v, ω): the chained-form route's law
        // driven through them
        (limits, hold) => {
            let manoeuvre = steering::Manoeuvre {
                from: pose(from),
                to: pose(to),
            };
            let actuation = Actuation {
                limits,
                hold,
                ..Actuation::default()
            };
            let run = manoeuvre
                .drive_through(Law::ChainedForm, horizon, &actuation)
                .map_err(|e| Failure::Usage(format!("--from {} --to {}: {e}", from, to)))?;
            Parking::from(&run)
        }
    };
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let title = format!("Parking from {:?} to {:?}", from.0, to.0);
    plot::parking_path(&args.out.join("path.svg"), &title, &parking).map_err(|e| e.to_string())?;
    plot::parking_inputs(&args.out.join("inputs.svg"), &title, &parking)
        .map_err(|e| e.to_string())?;
    let csv_path = args.out.join("parking.csv");
    std::fs::write(&csv_path, csv(&parking))
        .map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
    let (v, omega) = parking.peak_inputs();
    let settled = parking.settling_time(PARKED);
    println!(
        "final pose error {:.2e} (max of |x − xd|, |y − yd|, |θ ⊖ θd|); within {PARKED:e} \
         {}; max |v| = {v:.3} m/s, max |ω| = {omega:.3} rad/s; path.svg, inputs.svg and \
         parking.csv in {}",
        parking.final_error(),
        settled.map_or_else(|| "never".to_owned(), |t| format!("from {t:.2} s")),
        args.out.display()
    );
    match (&parking.stopped, settled) {
        (Some(reason), _) => Err(Failure::Missed(format!("the run stopped early {reason}"))),
        (None, None) => Err(Failure::Missed(format!(
            "the robot is not within {PARKED:e} of the goal by the horizon, {} s (final pose \
             error {:.2e}): give a longer --horizon",
            horizon,
            parking.final_error()
        ))),
        (None, Some(_)) => Ok(()),
    }
}

/// A horizon that is positive and, at the drive's step, at most [`MAX_STEPS`] steps; a
/// sampling period within the horizon.
pub(crate) fn bound_the_drive(horizon: f64, sample_period: Option<f64>) -> Result<(), Failure> {
    must_be_positive(horizon).map_err(|why| Failure::Usage(format!("--horizon {why}")))?;
    let mut step = STEP;
    if let Some(period) = sample_period {
        must_be_positive(period).map_err(|why| Failure::Usage(format!("--sample-period {why}")))?;
        if period > horizon {
            return Err(Failure::Usage(format!(
                "--sample-period {} s is longer than the horizon {} s",
                Readable(period),
                Readable(horizon)
            )));
        }
        step = step.min(period);
    }
    let steps = horizon / step;
    if steps > MAX_STEPS {
        // the flag that made the count: a sampling period shorter than the step, or the
        // horizon
        let culprit = if step < STEP {
            "--sample-period"
        } else {
            "--horizon"
        };
        return Err(Failure::Usage(format!(
            "{culprit}: a horizon of {} s at steps of {} s asks for {steps:.3e} recorded \
             steps, more than the bound {MAX_STEPS:e}",
            Readable(horizon),
            Readable(step)
        )));
    }
    Ok(())
}

/// A velocity limit out of range, named as its flag.
fn limit_flag(message: String) -> Failure {
    let flag = if message.contains("|v|") {
        "--limit-v"
    } else {
        "--limit-omega"
    };
    Failure::Usage(format!("{flag}: {message}"))
}

fn csv(parking: &Parking) -> String {
    let mut text = String::from("t,x,y,theta,v,omega\n");
    for s in &parking.steps {
        let row = [
            s.t,
            s.pose.x,
            s.pose.y,
            s.pose.theta,
            s.velocity.v,
            s.velocity.omega,
        ];
        let row: Vec<String> = row.map(|v| Readable(v).to_string()).to_vec();
        let _ = writeln!(text, "{}", row.join(","));
    }
    text
}
