//! `polar`: reproduce the paper's experiments, simulate one run, analyse gains.

mod analyze;
mod args;
mod reproduce;
mod simulate;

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
    /// The linearisation of the gains (H, eigenvalues, ω0, ζ), or gains for ω0 and ζ.
    Analyze(analyze::Args),
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Reproduce(args) => reproduce::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Analyze(args) => analyze::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
