//! `polar park --compare`: the steering laws side by side on the manoeuvres of
//! docs/robot.md, a table and a figure of every path.

use std::path::Path;

use controller_core::simulate::Hold;
use polar::park::steering::{
    comparison_table, Actuation, Law, Manoeuvre, ManoeuvreRuns, Run, SteeringError, VelocityLimits,
    MANOEUVRES,
};
use polar::plot::{self, PathPanel};

/// The table of every law on every manoeuvre, unlimited, then within `limits` (both
/// through `hold` if given), and compare.svg of the unlimited paths (the limited ones
/// are the same paths, re-timed).
pub(crate) fn run(
    out: &Path,
    horizon: f64,
    hold: Option<Hold>,
    limits: VelocityLimits,
) -> Result<(), String> {
    if !(horizon.is_finite() && horizon > 0.0) {
        return Err(format!("the horizon must be positive, got {horizon}"));
    }
    let all_runs = |actuation: Actuation| -> Vec<ManoeuvreRuns> {
        MANOEUVRES
            .iter()
            .map(|m| {
                let runs = Law::ALL.map(|law| (law, m.drive_through(law, horizon, &actuation)));
                (*m, runs.to_vec())
            })
            .collect()
    };
    let runs = all_runs(Actuation { limits: None, hold });
    let held = hold.map_or_else(String::new, |h| {
        format!(", (v, ω) held every {} s", h.period())
    });
    println!("Unlimited{held}:\n");
    print!("{}", comparison_table(&runs));
    println!("\nWithin {limits}{held}:\n");
    print!(
        "{}",
        comparison_table(&all_runs(Actuation {
            limits: Some(limits),
            hold
        }))
    );
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let panels: Vec<PathPanel> = runs.iter().map(|(m, laws)| panel(m, laws)).collect();
    let figure = out.join("compare.svg");
    plot::steering_paths(&figure, "Parking: five laws, four manoeuvres", &panels)
        .map_err(|e| e.to_string())?;
    println!("\n{} written", figure.display());
    Ok(())
}

/// A manoeuvre's panel: the path of every law defined for it.
pub(crate) fn panel(
    manoeuvre: &Manoeuvre,
    laws: &[(Law, Result<Run, SteeringError>)],
) -> PathPanel {
    let Manoeuvre { from, to } = manoeuvre;
    PathPanel {
        caption: format!(
            "({}, {}, {}) → ({}, {}, {})",
            from.x, from.y, from.theta, to.x, to.y, to.theta
        ),
        goal: *to,
        paths: laws
            .iter()
            .filter_map(|(law, run)| {
                run.as_ref()
                    .ok()
                    .map(|r| (law.name().to_owned(), r.poses()))
            })
            .collect(),
    }
}
