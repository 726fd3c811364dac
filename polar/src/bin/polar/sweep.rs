//! `polar sweep`: the region of attraction of both systems under both laws, over a grid
//! of initial states, with heat maps and `sweep.json`.

use crate::Failure;
use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use controller_core::hybrid::Hybrid;
use controller_core::simulate::Law;
use controller_core::{ControlledSystem, Readable};
use polar::declared::{self, Declared};
use polar::experiments::SystemKind;
use polar::plot;
use polar::settings::must_be_positive;
use polar::sweep::{
    law_name, sweep, sweep_system, time_span, Category, Grid, Plane, Settings, SettingsJson, Sweep,
    SweepJson,
};

use crate::args::{CoordinatesName, Vector3};

/// The most threads a sweep may start.
const MAX_JOBS: usize = 256;

/// The widest half-width of the plane's ξ axes.
const MAX_SPAN: f64 = 1e6;

/// The most goal checks (horizon / 0.1 s) one run of the sweep may record.
const MAX_SAMPLES_PER_RUN: f64 = 1e7;

/// Which plane of initial states.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum PlaneName {
    /// ξ1(0) across, α(0) up, at ρα(0) = 1.
    #[value(name = "xi1-alpha")]
    Xi1Alpha,
    /// ξ2(0) across, ξ3(0) up, at ξ1(0) = 1.
    #[value(name = "xi2-xi3")]
    Xi2Xi3,
}

/// The grid, the horizon and where to write.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// The plane of initial states.
    #[arg(long, value_enum, default_value = "xi1-alpha")]
    plane: PlaneName,
    /// N: simulate an N × N grid of initial states.
    #[arg(long, default_value_t = 100)]
    resolution: usize,
    /// The horizon, s.
    #[arg(long, default_value_t = Settings::PAPER.horizon)]
    horizon: f64,
    /// The target ξd.
    #[arg(long, default_value = "3,2,4", allow_hyphen_values = true)]
    target: Vector3,
    /// Half the width of the plane's ξ axes, around ξd.
    #[arg(long, default_value_t = 4.0)]
    span: f64,
    /// The goal: ‖x‖ below this (the hybrid law: |x1| below this, ‖x*‖ ≤ ε).
    #[arg(long, default_value_t = Settings::PAPER.threshold)]
    threshold: f64,
    /// Integrate, and compute the law from, `original` coordinates ξ (as the paper's
    /// runs, where rounding near the target destabilises the original law) or the
    /// `error` x = ξ − ξd.
    #[arg(long, value_enum, default_value_t = CoordinatesName::Original)]
    coordinates: CoordinatesName,
    /// The hybrid law's dead zone ε (a bare switch).
    #[arg(long, default_value_t = 1e-3)]
    eps: f64,
    /// A declaration (the body of a `polar_controller!` block, see polar/specs/) to sweep
    /// instead of System A and B: its law derived and interpreted at run time.
    #[arg(long)]
    spec: Option<PathBuf>,
    /// A value for a parameter the --spec declaration declares, `NAME=VALUE`; once per
    /// parameter.
    #[arg(long = "param", value_name = "NAME=VALUE", value_parser = crate::args::parse_param, requires = "spec")]
    params: Vec<(String, f64)>,
    /// Output directory for the heat maps, the per-cell CSVs and sweep.json.
    #[arg(long, default_value = "sweep")]
    out: PathBuf,
    /// The most cells (resolution²) a sweep may have: each is a run of every system and
    /// law, and each is kept (1e5, ten times the default grid, is about a minute of
    /// work on two cores).
    #[arg(long, value_name = "N", default_value_t = 1e5)]
    max_cells: f64,
    /// Simulate on N threads (default: one per core).
    #[arg(long, value_name = "N")]
    jobs: Option<NonZeroUsize>,
    /// Print no progress lines on stderr.
    #[arg(long)]
    quiet: bool,
}

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let (grid, settings, hybrid) = configuration(args)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(jobs) = args.jobs {
        pool = pool.num_threads(jobs.get());
    }
    let pool = pool
        .build()
        .map_err(|e| format!("cannot start the threads: {e}"))?;
    pool.install(|| sweep_all(args, &grid, &settings, hybrid))
}

/// Both systems under both laws, on the current thread pool, and their outputs.
fn sweep_all(args: &Args, grid: &Grid, settings: &Settings, hybrid: Hybrid) -> Result<(), Failure> {
    let started = Instant::now();
    let mut sweeps = Vec::new();
    match &args.spec {
        Some(path) => {
            let system = declared_system(path, &args.params, grid, settings)?;
            for law in [Law::Original, Law::Hybrid(hybrid)] {
                let name = format!("{}, {} law", system.name(), law_name(law));
                sweeps.push(with_progress(&name, grid, args.quiet, |progress| {
                    Ok(sweep_system(
                        &system,
                        system.name(),
                        law,
                        grid,
                        settings,
                        progress,
                    ))
                })?);
            }
        }
        None => {
            for system in [SystemKind::A, SystemKind::B] {
                for law in [Law::Original, Law::Hybrid(hybrid)] {
                    let name = format!("System {system:?}, {} law", law_name(law));
                    sweeps.push(with_progress(&name, grid, args.quiet, |progress| {
                        sweep(system, law, grid, settings, progress)
                            .map_err(|e| Failure::Usage(format!("--target {}: {e}", args.target)))
                    })?);
                }
            }
        }
    }
    let wall_time = started.elapsed().as_secs_f64();
    write_outputs(&args.out, &sweeps, settings, wall_time)?;
    println!("{}", table(&sweeps, wall_time));
    if args.quiet {
        return Ok(());
    }
    eprintln!(
        "{} runs in {wall_time:.1} s on {} threads; heat maps, CSVs and sweep.json in {}",
        sweeps.len() * grid.cell_count(),
        rayon::current_num_threads(),
        args.out.display()
    );
    Ok(())
}

/// The grid, the settings and the hybrid switch the flags describe.
fn configuration(args: &Args) -> Result<(Grid, Settings, Hybrid), Failure> {
    let positive = |name: &str, value: f64| {
        must_be_positive(value).map_err(|why| Failure::Usage(format!("--{name} {why}")))
    };
    if args.jobs.is_some_and(|jobs| jobs.get() > MAX_JOBS) {
        return Err(Failure::Usage(format!(
            "--jobs must be at most {MAX_JOBS}, got {}",
            args.jobs.map_or(0, NonZeroUsize::get)
        )));
    }
    if args.resolution == 0 {
        return Err(Failure::Usage("--resolution must be at least 1".to_owned()));
    }
    let cells = (args.resolution as f64).powi(2);
    if cells > args.max_cells {
        return Err(Failure::Usage(format!(
            "--resolution {} asks for {cells:.3e} cells per sweep, more than the bound {:e} \
             (raise it with --max-cells)",
            args.resolution, args.max_cells
        )));
    }
    let samples = args.horizon / Settings::PAPER.every;
    if samples > MAX_SAMPLES_PER_RUN {
        return Err(Failure::Usage(format!(
            "--horizon {} s asks for {samples:.3e} goal checks per run, more than the bound \
             {MAX_SAMPLES_PER_RUN:e}",
            Readable(args.horizon)
        )));
    }
    let half_width = positive("span", args.span)?;
    if half_width > MAX_SPAN {
        return Err(Failure::Usage(format!(
            "--span {} is wider than the bound {MAX_SPAN:e}: the plane's axes and heat maps \
             need a span they can divide",
            Readable(half_width)
        )));
    }
    let plane = match args.plane {
        PlaneName::Xi1Alpha => Plane::Xi1Alpha {
            half_width,
            rho_alpha: 1.0,
        },
        PlaneName::Xi2Xi3 => Plane::Xi2Xi3 {
            xi1: 1.0,
            half_width,
        },
    };
    let settings = Settings {
        horizon: positive("horizon", args.horizon)?,
        threshold: positive("threshold", args.threshold)?,
        coordinates: args.coordinates.into(),
        ..Settings::PAPER
    };
    let hybrid = Hybrid::switch(positive("eps", args.eps)?)
        .map_err(|e| Failure::Usage(format!("--eps: {e}")))?;
    let grid = Grid::new(plane, args.resolution, args.target.0);
    Ok((grid, settings, hybrid))
}

/// The declaration in `path` with `params` bound, for the grid's target and the gains.
fn declared_system(
    path: &Path,
    params: &[(String, f64)],
    grid: &Grid,
    settings: &Settings,
) -> Result<Declared, Failure> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {origin}: {e}"))?;
    let mut law = declared::parse(&text, &origin)?;
    let params: Vec<(&str, f64)> = params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    law.bind_params(&params)
        .map_err(|e| Failure::Usage(format!("--param: {e} (give it as NAME=VALUE)")))?;
    Ok(Declared::new(law, grid.target, settings.gains)?)
}

/// One sweep named `name`, run by `run` with a progress callback that reports on stderr
/// every tenth of the grid unless `quiet`.
fn with_progress(
    name: &str,
    grid: &Grid,
    quiet: bool,
    run: impl FnOnce(&(dyn Fn() + Sync)) -> Result<Sweep, Failure>,
) -> Result<Sweep, Failure> {
    let total = grid.cell_count();
    let step = total.div_ceil(10);
    let done = AtomicUsize::new(0);
    if !quiet {
        eprintln!("{name}: {total} runs");
    }
    let progress = || {
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        if !quiet && (n % step == 0 || n == total) {
            eprintln!(
                "  {name}: {n}/{total} ({:.0} %)",
                100.0 * n as f64 / total as f64
            );
        }
    };
    let result = run(&progress)?;
    if !quiet {
        eprintln!("  {name}: done in {:.1} s", result.wall_time);
    }
    Ok(result)
}

/// The file stem of a sweep: `A_original`.
fn stem(sweep: &Sweep) -> String {
    format!("{}_{}", sweep.system, law_name(sweep.law))
}

fn write_outputs(
    out: &Path,
    sweeps: &[Sweep],
    settings: &Settings,
    wall_time: f64,
) -> Result<(), String> {
    let write = |name: &str, contents: &str| {
        std::fs::write(out.join(name), contents).map_err(|e| format!("cannot write {name}: {e}"))
    };
    let times = time_span(sweeps);
    for sweep in sweeps {
        let stem = stem(sweep);
        plot::heatmap(&out.join(format!("{stem}.svg")), sweep, times.clone())
            .map_err(|e| e.to_string())?;
        write(&format!("{stem}.csv"), &sweep.csv())?;
    }
    let json = SweepJson {
        settings: SettingsJson::of(settings),
        threads: rayon::current_num_threads(),
        wall_time_s: wall_time,
        sweeps: sweeps.iter().map(Sweep::report).collect(),
    };
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    write("sweep.json", &text)
}

/// The table on stdout: one row per (system, law).
fn table(sweeps: &[Sweep], wall_time: f64) -> String {
    let mut text = String::from(
        "| system | law | converged | not converged | stopped | infeasible | of all | of feasible | median t | wall |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for sweep in sweeps {
        let report = sweep.report();
        let count = |c: Category| *report.counts.get(c);
        let percent =
            |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{:.1} %", 100.0 * v));
        text += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1} s |\n",
            sweep.system,
            report.law,
            count(Category::Converged),
            count(Category::NotConverged),
            count(Category::Stopped),
            count(Category::Infeasible),
            percent(Some(report.converged_of_all)),
            percent(report.converged_of_feasible),
            report
                .time_to_converge
                .map_or("—".to_owned(), |t| format!("{:.1} s", t.median)),
            report.wall_time_s,
        );
    }
    let mut laws = Vec::new();
    for sweep in sweeps.iter().filter(|s| s.system == sweeps[0].system) {
        laws.push(format!("{} law: {}", law_name(sweep.law), sweep.goal()));
    }
    text += &format!("\nconverged means, for the {}", laws.join("; for the "));
    text + &format!("\nwall time {wall_time:.1} s")
}
