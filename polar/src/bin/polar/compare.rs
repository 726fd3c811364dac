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
/// are the same paths, re-timed); with `json`, every row of both tables there.
pub(crate) fn run(
    out: &Path,
    horizon: f64,
    hold: Option<Hold>,
    limits: VelocityLimits,
    json: Option<&Path>,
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
    let limited = all_runs(Actuation {
        limits: Some(limits),
        hold,
    });
    let held = hold.map_or_else(String::new, |h| {
        format!(", (v, ω) held every {} s", h.period())
    });
    println!("Unlimited{held}:\n");
    print!("{}", comparison_table(&runs));
    println!("\nWithin {limits}{held}:\n");
    print!("{}", comparison_table(&limited));
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let panels: Vec<PathPanel> = runs.iter().map(|(m, laws)| panel(m, laws)).collect();
    let figure = out.join("compare.svg");
    let title = format!("Parking: {} laws, four manoeuvres", Law::ALL.len());
    plot::steering_paths(&figure, &title, &panels).map_err(|e| e.to_string())?;
    println!("\n{} written", figure.display());
    if let Some(path) = json {
        let rows: Vec<serde_json::Value> = (runs.iter().map(|r| (r, None)))
            .chain(limited.iter().map(|r| (r, Some(limits))))
            .flat_map(|((manoeuvre, laws), limits)| {
                laws.iter()
                    .map(move |(law, run)| json_row(manoeuvre, *law, run, limits))
            })
            .collect();
        let text = serde_json::to_string_pretty(&serde_json::json!({ "rows": rows }))
            .map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("{} written", path.display());
    }
    Ok(())
}

/// One row of `--json`: the law on the manoeuvre, within `limits` or not. A law not
/// defined for the manoeuvre has null measures and its reason in `error`.
fn json_row(
    manoeuvre: &Manoeuvre,
    law: Law,
    run: &Result<Run, SteeringError>,
    limits: Option<VelocityLimits>,
) -> serde_json::Value {
    let Manoeuvre { from, to } = manoeuvre;
    let gains: serde_json::Map<String, serde_json::Value> = law
        .gains()
        .into_iter()
        .map(|(name, value)| (name.to_owned(), value.into()))
        .collect();
    let mut row = serde_json::json!({
        "law": law.key(),
        "from": [from.x, from.y, from.theta],
        "to": [to.x, to.y, to.theta],
        "gains": gains,
        "tuned": false,
        "limits": limits.map(|l| [l.v(), l.omega()]),
    });
    let measures = match run {
        Ok(run) => {
            let (max_v, max_omega) = run.peak_inputs();
            serde_json::json!({
                "time_to_1e-3": run.settling_time(1e-3),
                "path": run.path_length(),
                "max_v": max_v,
                "max_omega": max_omega,
                "effort": run.effort(),
                "final_error": run.final_error(),
                "stopped": run.stopped.map(|e| e.to_string()),
            })
        }
        Err(error) => serde_json::json!({
            "time_to_1e-3": null,
            "path": null,
            "max_v": null,
            "max_omega": null,
            "effort": null,
            "final_error": null,
            "error": error.to_string(),
        }),
    };
    if let (Some(row), serde_json::Value::Object(measures)) = (row.as_object_mut(), measures) {
        row.extend(measures);
    }
    row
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
