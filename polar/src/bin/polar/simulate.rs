//! `polar simulate`: one run from flags, written as CSV, JSON and a figure.

use crate::Failure;
use std::path::PathBuf;

use controller_core::simulate::Trajectory;
use controller_core::{ControlledSystem, Gains, PolarSystem};
use polar::declared::{self, Declared};
use polar::experiments::{Experiment, Simulation, SystemKind};
use polar::plot;
use polar::settings::{Method, RunSettings};
use polar::start;
use polar::summary::{summarize, summarize_run, Label};

use crate::args::{CoordinatesName, SystemName, Vector3};

/// The integrator: `--integrator rk4|dopri`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum IntegratorName {
    /// Fixed-step RK4 (--dt).
    Rk4,
    /// Adaptive Dormand–Prince 5(4) (--rtol, --atol).
    Dopri,
}

/// One run of System A or B, or of a system declared in a file.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["system", "spec"])))]
pub(crate) struct Args {
    /// The system: `a` (eq. 52) or `b` (eq. 53).
    #[arg(long, value_enum, ignore_case = true)]
    system: Option<SystemName>,
    /// A file declaring the system, as the body of a `polar_controller!` block (see
    /// polar/specs/): its law is derived and interpreted at run time.
    #[arg(long, conflicts_with = "system")]
    spec: Option<PathBuf>,
    /// A value for a parameter the --spec declaration declares, `NAME=VALUE`; once per
    /// parameter.
    #[arg(long = "param", value_name = "NAME=VALUE", value_parser = crate::args::parse_param, requires = "spec")]
    params: Vec<(String, f64)>,
    /// The initial state ξ(0), e.g. `1,4,6` (or `-1,4,6`).
    #[arg(long, allow_hyphen_values = true)]
    xi0: Vector3,
    /// The target ξd.
    #[arg(long, default_value = "3,2,4", allow_hyphen_values = true)]
    target: Vector3,
    /// Gain k1.
    #[arg(long, default_value_t = Gains::PAPER.k1)]
    k1: f64,
    /// Gain k2.
    #[arg(long, default_value_t = Gains::PAPER.k2)]
    k2: f64,
    /// Exponent m (odd).
    #[arg(long, default_value_t = Gains::PAPER.m)]
    m: u32,
    /// Gain c.
    #[arg(long, default_value_t = Gains::PAPER.c)]
    c: f64,
    /// The horizon, s.
    #[arg(long, default_value_t = RunSettings::DEFAULT.horizon)]
    horizon: f64,
    /// `rk4` (fixed step --dt) or `dopri` (adaptive, --rtol, --atol).
    #[arg(long, value_enum, default_value_t = IntegratorName::Rk4)]
    integrator: IntegratorName,
    /// RK4 step, s: at most --every and --sample-period, where steps end.
    #[arg(long, default_value_t = RunSettings::DEFAULT.dt)]
    dt: f64,
    /// Dormand–Prince relative tolerance, in [1e-13, 1].
    #[arg(long, default_value_t = RunSettings::DEFAULT.rtol)]
    rtol: f64,
    /// Dormand–Prince absolute tolerance.
    #[arg(long, default_value_t = RunSettings::DEFAULT.atol)]
    atol: f64,
    /// Use the hybrid law with this dead zone ε (Proposition 4).
    #[arg(long)]
    hybrid: Option<f64>,
    /// Leave the dead zone only above this ρα (hysteresis; needs --hybrid).
    #[arg(long, requires = "hybrid")]
    hysteresis: Option<f64>,
    /// Limit |u1| to this: the law's control is scaled by one factor
    /// s = min(1, L1/|u1|, L2/|u2|) (needs --limit-u2).
    #[arg(long, requires = "limit_u2", allow_hyphen_values = true)]
    limit_u1: Option<f64>,
    /// Limit |u2| to this (needs --limit-u1).
    #[arg(long, requires = "limit_u1", allow_hyphen_values = true)]
    limit_u2: Option<f64>,
    /// Sample the controller through a zero-order hold of this period, s: u computed
    /// from the state at t_k = kT and held until t_k + T.
    #[arg(long, allow_hyphen_values = true)]
    sample_period: Option<f64>,
    /// Integrate the `error` x = ξ − ξd, kept to full relative precision however small,
    /// or the `original` coordinates ξ, whose storage rounds x to ulp(ξ) (the paper's
    /// runs; see docs/reproduction.md on the 60 s run of B1).
    #[arg(long, value_enum, default_value_t = CoordinatesName::Error)]
    coordinates: CoordinatesName,
    /// Add white noise of this standard deviation to each component of the state the
    /// controller measures, drawn anew at every integration step.
    #[arg(long, value_name = "SIGMA")]
    noise: Option<f64>,
    /// The seed of the measurement noise: equal seeds give equal runs (needs --noise;
    /// 0 unless given).
    #[arg(long, value_name = "N", requires = "noise")]
    seed: Option<u64>,
    /// Recording interval, s: at most the horizon, at most --max-samples of them.
    #[arg(long, default_value_t = RunSettings::DEFAULT.every)]
    every: f64,
    /// The most fixed steps (horizon / dt) or sampling instants (horizon / period) a run
    /// may take.
    #[arg(long, value_name = "N", default_value_t = RunSettings::MAX_STEPS)]
    max_steps: f64,
    /// The most samples (horizon / every) a run may record.
    #[arg(long, value_name = "N", default_value_t = RunSettings::MAX_SAMPLES)]
    max_samples: f64,
    /// Write the samples as CSV here.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write the samples and a summary as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write the four-panel figure here.
    #[arg(long)]
    svg: Option<PathBuf>,
}

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let simulation = simulation(args)?;
    let gains = gains(args);
    let (summary, trajectory, title) = match (&args.spec, args.system.map(SystemKind::from)) {
        (Some(path), _) => {
            let origin = path.display().to_string();
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("cannot read {origin}: {e}"))?;
            let mut law = declared::parse(&text, &origin)?;
            let params: Vec<(&str, f64)> = args
                .params
                .iter()
                .map(|(name, value)| (name.as_str(), *value))
                .collect();
            law.bind_params(&params)
                .map_err(|e| Failure::Usage(format!("--param: {e} (give it as NAME=VALUE)")))?;
            let system = Declared::new(law, args.target.0, gains)?;
            start::check(&system, &simulation).map_err(infeasible_start)?;
            let trajectory = simulation.run(&system);
            let label = Label {
                name: "simulate",
                system: system.name(),
                target: args.target.0,
                gains,
            };
            let summary = summarize_run(&label, &simulation, system.omega(), &trajectory);
            let title = format!("{} from {:?}", system.name(), simulation.xi0);
            (summary, trajectory, title)
        }
        (None, Some(kind)) => {
            let experiment = Experiment {
                target: args.target.0,
                gains,
                ..Experiment::paper("simulate", "", kind, simulation.xi0).simulated(simulation)
            };
            start::check_experiment(&experiment).map_err(infeasible_start)?;
            let trajectory = experiment.run()?;
            let summary = summarize(&experiment, kind.omega(), &trajectory);
            let title = format!("System {kind:?} from {:?}", experiment.simulation.xi0);
            (summary, trajectory, title)
        }
        (None, None) => return Err(Failure::Usage("give --system or --spec".to_owned())),
    };
    if let Some(path) = &args.csv {
        std::fs::write(path, polar::table::csv(&trajectory))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &args.json {
        let json = serde_json::json!({ "summary": summary, "samples": samples_json(&trajectory) });
        let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &args.svg {
        plot::four_panel(path, &title, &trajectory).map_err(|e| e.to_string())?;
    }
    println!(
        "{}",
        serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?
    );
    match trajectory.stopped {
        Some(error) => Err(Failure::Missed(format!("the run stopped early {error}"))),
        None => Ok(()),
    }
}

/// A start the controller is not defined at, or a gain or target out of range: named as
/// the flags that set them.
fn infeasible_start(error: start::StartError) -> Failure {
    match error {
        start::StartError::Infeasible(why) => Failure::Usage(format!("--xi0 {why}")),
        config => Failure::Usage(config.to_string()),
    }
}

/// How the flags say to simulate, validated as Python's `simulate` validates its keywords.
fn simulation(args: &Args) -> Result<Simulation, Failure> {
    let settings = RunSettings {
        xi0: args.xi0.0,
        horizon: args.horizon,
        method: match args.integrator {
            IntegratorName::Rk4 => Method::Rk4,
            IntegratorName::Dopri => Method::DormandPrince,
        },
        dt: args.dt,
        rtol: args.rtol,
        atol: args.atol,
        every: args.every,
        hybrid: args.hybrid,
        hysteresis: args.hysteresis,
        limits: args.limit_u1.zip(args.limit_u2).map(|(u1, u2)| [u1, u2]),
        sample_period: args.sample_period,
        coordinates: args.coordinates.into(),
        noise: args.noise,
        seed: args.seed,
        max_steps: args.max_steps,
        max_samples: args.max_samples,
    };
    settings
        .simulation()
        .map_err(|error| Failure::Usage(error.for_cli()))
}

fn gains(args: &Args) -> Gains {
    Gains {
        k1: args.k1,
        k2: args.k2,
        m: args.m,
        c: args.c,
    }
}

fn samples_json(trajectory: &Trajectory) -> serde_json::Value {
    trajectory
        .samples
        .iter()
        .map(|s| {
            serde_json::json!({
                "t": s.t, "xi": s.xi, "x": s.x, "u1": s.control.u1, "u2": s.control.u2,
                "alpha": s.alpha, "beta": s.beta, "rho_alpha": s.rho_alpha,
                "mode": s.mode,
            })
        })
        .collect()
}
