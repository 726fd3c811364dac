//! `polar robots`: the robots declared as published — the unicycle by both routes and
//! what each Ω allows, and the hopping robot in flight — with their figures.

use crate::Failure;
use std::path::PathBuf;

use controller_core::simulate::{ClosedLoop, Coordinates, Output, Rk4, Trajectory};
use controller_core::Gains;
use polar::park::steering::{largest_separation, Law, Manoeuvre, Run, SteeringError, MANOEUVRES};
use polar::park::unicycle::Pose;
use polar::plot;
use systems::robots::hopping::{HoppingRobot, HoppingRobotParams};

use crate::compare::panel;

/// Where to write the figures.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// Where to write unicycle_routes.svg and hopping.svg.
    #[arg(long, default_value = "robots")]
    out: PathBuf,
}

/// The paper's routes to a unicycle's parking.
const ROUTES: [Law; 3] = [Law::ChainedForm, Law::HalfPlane, Law::Circle];

/// The hopping robot's goal (l, ψ, θ), start, and parameters m, I, d.
const HOPPING_GOAL: [f64; 3] = [0.5, 0.0, 0.0];
const HOPPING_START: [f64; 3] = [1.0, 1.2, -0.6];
const HOPPING_PARAMS: HoppingRobotParams = HoppingRobotParams {
    m: 1.0,
    inertia: 1.0,
    d: 0.5,
};

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    unicycle_routes(args)?;
    bearings();
    hopping(args)
}

/// The two routes on `polar park`'s first manoeuvre, and a turn across θ = ±π/2 that only
/// Ω = (−π, π) can make.
fn unicycle_routes(args: &Args) -> Result<(), String> {
    let turning = Manoeuvre {
        from: Pose {
            x: 3.0,
            y: 2.0,
            theta: 2.5,
        },
        to: MANOEUVRES[0].to,
    };
    let mut panels = Vec::new();
    for manoeuvre in [MANOEUVRES[0], turning] {
        let runs: Vec<_> = ROUTES.map(|law| (law, manoeuvre.drive(law, 30.0))).to_vec();
        for (law, run) in &runs {
            println!("{}", describe(&manoeuvre, *law, run));
        }
        if let (Ok(chained), Ok(direct)) = (&runs[0].1, &runs[1].1) {
            println!(
                "  the chained form and the half-plane declaration: paths at most {:.1e} m apart",
                largest_separation(chained, direct)
            );
        }
        panels.push(panel(&manoeuvre, &runs));
    }
    let figure = args.out.join("unicycle_routes.svg");
    plot::steering_paths(
        &figure,
        "The unicycle: chained form and direct declarations",
        &panels,
    )
    .map_err(|e| e.to_string())?;
    println!("{} written\n", figure.display());
    Ok(())
}

/// One line on a route's run, or why it is not defined.
fn describe(manoeuvre: &Manoeuvre, law: Law, run: &Result<Run, SteeringError>) -> String {
    let Manoeuvre { from, to } = manoeuvre;
    let name = format!(
        "({}, {}, {}) → ({}, {}, {}), {}",
        from.x,
        from.y,
        from.theta,
        to.x,
        to.y,
        to.theta,
        law.name()
    );
    match run {
        Err(error) => format!("{name}: not defined: {error}"),
        Ok(run) => format!(
            "{name}: within 1e-3 from {} s, max |v| = {:.3}, max |ω| = {:.3}",
            run.settling_time(1e-3)
                .map_or_else(|| "never".to_owned(), |t| format!("{t:.2}")),
            run.peak_inputs().0,
            run.peak_inputs().1
        ),
    }
}

/// Starts 2 m from the goal (0, 0, 0) at bearings around it, heading 0.3: where each Ω
/// parks from, how fast, and at what turning rate.
fn bearings() {
    println!("| bearing of the start | Ω = (−π/2, π/2) | Ω = (−π, π) |\n|---|---|---|");
    for degrees in [
        0.0, 45.0, 90.0, 135.0, 150.0, 170.0, 175.0, 179.0, 180.0, -90.0,
    ] {
        let bearing: f64 = f64::to_radians(degrees);
        let manoeuvre = Manoeuvre {
            from: Pose {
                x: 2.0 * bearing.cos(),
                y: 2.0 * bearing.sin(),
                theta: 0.3,
            },
            to: MANOEUVRES[0].to,
        };
        let cell = |law: Law| match manoeuvre.drive(law, 30.0) {
            Err(error) => format!("not defined ({error})"),
            Ok(run) => match run.settling_time(1e-3) {
                Some(t) => format!("{t:.2} s, max \\|ω\\| = {:.3e}", run.peak_inputs().1),
                None => format!(
                    "does not park (error {:.2} at 30 s), max \\|ω\\| = {:.3e}",
                    run.final_error(),
                    run.peak_inputs().1
                ),
            },
        };
        println!(
            "| {degrees}° | {} | {} |",
            cell(Law::HalfPlane),
            cell(Law::Circle)
        );
    }
    println!();
}

/// The hopping robot from a stated start: its four-panel figure and measures.
fn hopping(args: &Args) -> Result<(), Failure> {
    let robot =
        HoppingRobot::new(HOPPING_GOAL, Gains::PAPER, HOPPING_PARAMS).map_err(|e| e.to_string())?;
    let run: Trajectory = Rk4 { dt: 1e-3 }.run(
        &ClosedLoop::new(&robot).in_coordinates(Coordinates::Error),
        HOPPING_START,
        15.0,
        Output::Every(0.01),
    );
    let last = run
        .last()
        .ok_or_else(|| "the hopping robot's run recorded nothing".to_owned())?;
    let low = run
        .samples
        .iter()
        .map(|s| s.xi[0])
        .fold(f64::INFINITY, f64::min);
    println!(
        "hopping robot (m, I, d) = (1, 1, 0.5), from (l, ψ, θ) = {HOPPING_START:?} to \
         {HOPPING_GOAL:?}: ‖x(15)‖ = {:.1e}, ‖x‖ < 1e-3 from {} s, min l + d = {:.3}, \
         max |u1| = {:.3}, max |u2| = {:.3}",
        last.error_norm(),
        run.first_time_below(1e-3)
            .map_or_else(|| "never".to_owned(), |t| format!("{t:.2}")),
        low + HOPPING_PARAMS.d,
        run.statistics.max_abs_u1,
        run.statistics.max_abs_u2
    );
    let figure = args.out.join("hopping.svg");
    plot::four_panel(
        &figure,
        "Hopping robot in flight: ξ = (l, ψ, θ), u = (l̇, ψ̇)",
        &run,
    )
    .map_err(|e| e.to_string())?;
    println!("{} written", figure.display());
    match run.stopped {
        Some(reason) => Err(Failure::Missed(format!(
            "the hopping robot's run stopped early: {reason}"
        ))),
        None => Ok(()),
    }
}
