//! `polar`: reproduce the paper's experiments, simulate one run, analyse gains, sweep a
//! region of attraction or a sampling period, park a robot, compare steering laws, run
//! the robots.

mod analyze;
mod args;
mod check;
mod compare;
mod export;
mod park;
mod reproduce;
mod robots;
mod sampled;
mod simulate;
mod studio;
mod sweep;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Polar-representation controllers for nonholonomic systems (Pazderski, Szulczyński,
/// Kozłowski 2012): reproduce the paper, simulate, analyse.
#[derive(Parser)]
#[command(name = "polar", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every experiment of the paper's Section 5.3; write figures and summaries.
    Reproduce(reproduce::Args),
    /// Simulate one run of System A or B.
    Simulate(Box<simulate::Args>),
    /// Check a declaration read at run time: every condition the macro's generated tests
    /// check, at its `check` target, on its `check` regions.
    Check(check::Args),
    /// The linearisation of the gains (H, eigenvalues, ω0, ζ), or gains for ω0 and ζ.
    Analyze(analyze::Args),
    /// The region of attraction: both systems under both laws from a grid of initial
    /// states; heat maps and sweep.json.
    ///
    /// Each start is sorted as converged (by its time to converge), not converged within
    /// the horizon, stopped by a control error, or infeasible (the controller is not
    /// defined at t = 0). The original law converges when ‖x‖ < 1e-6; the hybrid law
    /// holds ‖x*‖ ≤ ε instead of driving it to 0, so it converges when x1 → 0 (|x1| <
    /// 1e-6) with ‖x*‖ ≤ ε in its local mode.
    Sweep(sweep::Args),
    /// Sim A1 and B1 through a zero-order hold: ‖x(15)‖ against the period T from 1 ms to
    /// 0.5 s, and the longest T still reaching ‖x‖ < 1e-3 by 15 s (SVG, Markdown, JSON).
    Sampled(sampled::Args),
    /// Park a differential-drive robot (a unicycle mapped to System A): its path with
    /// the heading along the way, and its inputs v, ω, as SVG and CSV; or, with
    /// --compare, the steering laws side by side.
    Park(park::Args),
    /// The robots declared as published: the unicycle by both routes, what each Ω
    /// allows, and the hopping robot in flight; their figures.
    Robots(robots::Args),
    /// Export a declaration (or System A or B) as C99: `<name>.h` and `<name>.c`, the
    /// same law from the same schedule as the generated Rust, in double and float.
    Export(export::Args),
    /// The design studio: one page on this machine to write a declaration and see its
    /// errors, its derived law, its conditions and its closed loop, move the gains and
    /// export. It listens on 127.0.0.1 unless --host is given.
    Studio(studio::Args),
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Reproduce(args) => reproduce::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Check(args) => check::run(&args),
        Command::Analyze(args) => analyze::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::Sampled(args) => sampled::run_sweep(&args),
        Command::Park(args) => park::run(&args),
        Command::Robots(args) => robots::run(&args),
        Command::Export(args) => export::run(&args),
        Command::Studio(args) => studio::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", failure.message());
            ExitCode::from(failure.code())
        }
    }
}

/// Why a command did not finish; its exit code says which (docs/cli.md's table).
#[derive(Debug)]
pub(crate) enum Failure {
    /// The command ran but missed its aim — a run stopped early, a goal not reached, a
    /// condition that fails: exit code 1.
    Missed(String),
    /// A flag's value out of range, or work past a bound: exit code 2, as clap's own
    /// usage errors.
    Usage(String),
    /// Input that cannot be read or output that cannot be written: exit code 3.
    Input(String),
}

impl Failure {
    fn code(&self) -> u8 {
        match self {
            Failure::Missed(_) => 1,
            Failure::Usage(_) => 2,
            Failure::Input(_) => 3,
        }
    }

    fn message(&self) -> &str {
        match self {
            Failure::Missed(message) | Failure::Usage(message) | Failure::Input(message) => message,
        }
    }
}

impl From<polar::ReadError> for Failure {
    fn from(error: polar::ReadError) -> Self {
        Failure::Input(error.to_string())
    }
}

impl From<polar::CheckError> for Failure {
    fn from(error: polar::CheckError) -> Self {
        Failure::Input(error.to_string())
    }
}

impl From<controller_core::ConfigError> for Failure {
    fn from(error: controller_core::ConfigError) -> Self {
        Failure::Usage(error.to_string())
    }
}

impl From<polar::BuildError> for Failure {
    fn from(error: polar::BuildError) -> Self {
        Failure::Usage(error.to_string())
    }
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure::Input(message)
    }
}
