//! `polar park --compare`: the steering laws side by side on the manoeuvres of
//! docs/robot.md, a table and a figure of every path.

use std::path::Path;

use controller_core::simulate::Hold;
use polar::park::steering::{
    comparison_table, tune, Actuation, Law, LawGains, Manoeuvre, ManoeuvreRuns, Objective, Run,
    SteeringError, Tuned, VelocityLimits, MANOEUVRES,
};
use polar::plot::{self, PathPanel};
use rayon::prelude::*;

/// How `--tune` tunes: the weight of the effort and the iterations per law.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tuning {
    /// w in J = Σ t₁₀⁻³ + w ∫(v² + ω²) dt.
    pub(crate) weight: f64,
    /// Nelder–Mead iterations per law.
    pub(crate) iterations: u64,
}

/// The table of every law on every manoeuvre, unlimited, then within `limits` (both
/// through `hold` if given), and compare.svg of the unlimited paths (the limited ones
/// are the same paths, re-timed); with `tuning`, every law tuned within `limits` and its
/// table at the tuned gains; with `json`, every row of every table there.
pub(crate) fn run(
    out: &Path,
    horizon: f64,
    hold: Option<Hold>,
    limits: VelocityLimits,
    tuning: Option<Tuning>,
    json: Option<&Path>,
) -> Result<(), String> {
    if !(horizon.is_finite() && horizon > 0.0) {
        return Err(format!("the horizon must be positive, got {horizon}"));
    }
    let untuned = Law::ALL.map(Law::untuned_gains);
    let all_runs = |gains: &[LawGains; 7], actuation: Actuation| -> Vec<ManoeuvreRuns> {
        MANOEUVRES
            .iter()
            .map(|m| {
                let runs = Law::ALL
                    .iter()
                    .zip(gains)
                    .map(|(&law, gains)| (law, m.drive_with(law, gains, horizon, &actuation)));
                (*m, runs.collect())
            })
            .collect()
    };
    let within = Actuation {
        limits: Some(limits),
        hold,
    };
    let runs = all_runs(&untuned, Actuation { limits: None, hold });
    let limited = all_runs(&untuned, within);
    let held = hold.map_or_else(String::new, |h| {
        format!(", (v, ω) held every {} s", h.period())
    });
    println!("Unlimited{held}:\n");
    print!("{}", comparison_table(&runs));
    println!("\nWithin {limits}{held}:\n");
    print!("{}", comparison_table(&limited));
    let mut rows: Vec<serde_json::Value> = Vec::new();
    let mut add_rows = |tables: &[ManoeuvreRuns], gains: &[LawGains; 7], limits, tuned| {
        for (manoeuvre, laws) in tables {
            for ((law, run), gains) in laws.iter().zip(gains) {
                rows.push(json_row(manoeuvre, *law, run, gains, limits, tuned));
            }
        }
    };
    add_rows(&runs, &untuned, None, false);
    add_rows(&limited, &untuned, Some(limits), false);
    if let Some(Tuning { weight, iterations }) = tuning {
        let objective = Objective {
            manoeuvres: MANOEUVRES.to_vec(),
            weight,
            horizon,
            limits,
        };
        let tuned: Vec<Tuned> = Law::ALL
            .par_iter()
            .map(|&law| tune(law, &objective, iterations))
            .collect::<Result<_, _>>()?;
        println!(
            "\nTuned within {limits}, {horizon} s each, for J = Σ (t to 1e-3 + {weight} \
             ∫(v² + ω²) dt) over the manoeuvres each law is defined for ({iterations} \
             Nelder–Mead iterations at most):\n"
        );
        print!("{}", tuned_table(&tuned));
        let gains: [LawGains; 7] = std::array::from_fn(|i| tuned[i].tuned.0);
        let tuned_runs = all_runs(&gains, within);
        println!("\nAt the tuned gains, within {limits}{held}:\n");
        print!("{}", comparison_table(&tuned_runs));
        add_rows(&tuned_runs, &gains, Some(limits), true);
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let panels: Vec<PathPanel> = runs.iter().map(|(m, laws)| panel(m, laws)).collect();
    let figure = out.join("compare.svg");
    let title = format!("Parking: {} laws, four manoeuvres", Law::ALL.len());
    plot::steering_paths(&figure, &title, &panels).map_err(|e| e.to_string())?;
    println!("\n{} written", figure.display());
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&serde_json::json!({ "rows": rows }))
            .map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("{} written", path.display());
    }
    Ok(())
}

/// Each law's J untuned and tuned, and its tuned gains.
fn tuned_table(tuned: &[Tuned]) -> String {
    let mut table = String::from(
        "| law | J untuned | J tuned | iterations | tuned gains |\n|---|---|---|---|---|\n",
    );
    for t in tuned {
        let gains: Vec<String> = t
            .tuned
            .0
            .named()
            .iter()
            .map(|(name, value)| format!("{name} = {value:.3}"))
            .collect();
        table += &format!(
            "| {} | {:.2} | {:.2} | {} | {} |\n",
            t.law.name(),
            t.untuned.1,
            t.tuned.1,
            t.iterations,
            gains.join(", ")
        );
    }
    table
}

/// One row of `--json`: the law on the manoeuvre, within `limits` or not. A law not
/// defined for the manoeuvre has null measures and its reason in `error`.
fn json_row(
    manoeuvre: &Manoeuvre,
    law: Law,
    run: &Result<Run, SteeringError>,
    gains: &LawGains,
    limits: Option<VelocityLimits>,
    tuned: bool,
) -> serde_json::Value {
    let Manoeuvre { from, to } = manoeuvre;
    let gains: serde_json::Map<String, serde_json::Value> = gains
        .named()
        .into_iter()
        .map(|(name, value)| (name.to_owned(), value.into()))
        .collect();
    let mut row = serde_json::json!({
        "law": law.key(),
        "from": [from.x, from.y, from.theta],
        "to": [to.x, to.y, to.theta],
        "gains": gains,
        "tuned": tuned,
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
