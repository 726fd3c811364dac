//! `polar park --compare`: the steering laws side by side on the manoeuvres of
//! docs/robot.md, a table and a figure of every path.

use std::path::{Path, PathBuf};

use controller_core::simulate::Hold;
use polar::park::steering::{
    comparison_table, robustness_table, tune, Actuation, Case, Law, LawGains, Manoeuvre,
    ManoeuvreRuns, Objective, Perturbation, Robustness, Run, SteeringError, Tuned, VelocityLimits,
    MANOEUVRES, SUCCESS,
};
use polar::plot::{self, PathPanel};
use rayon::prelude::*;

/// How `--tune` tunes: the weight of the effort and the iterations per law; with
/// `robustness`, the seeded runs of each perturbation at the tuned gains.
#[derive(Clone, Debug)]
pub(crate) struct Tuning {
    /// w in J = Σ t₁₀⁻³ + w ∫(v² + ω²) dt.
    pub(crate) weight: f64,
    /// Nelder–Mead iterations per law.
    pub(crate) iterations: u64,
    /// Seeded runs per law, manoeuvre and perturbation for `--robustness`.
    pub(crate) robustness: Option<usize>,
    /// Every law's gains as an earlier run tuned them, and the file they came from: no
    /// tuning then.
    pub(crate) given: Option<([LawGains; 7], PathBuf)>,
}

/// The table of every law on every manoeuvre, unlimited, then within `limits` (both
/// through `hold` if given), and compare.svg of the unlimited paths (the limited ones
/// are the same paths, re-timed); with `tuning`, every law tuned within `limits`, its
/// table at the tuned gains and compare_tuned.svg of their paths; with `json`, every row
/// of every table there.
pub(crate) fn run(
    out: &Path,
    horizon: f64,
    hold: Option<Hold>,
    limits: VelocityLimits,
    tuning: Option<Tuning>,
    json: Option<&Path>,
) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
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
        ..Actuation::default()
    };
    let runs = all_runs(
        &untuned,
        Actuation {
            hold,
            ..Actuation::default()
        },
    );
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
    if let Some(Tuning {
        weight,
        iterations,
        robustness,
        given,
    }) = tuning
    {
        let objective = Objective {
            manoeuvres: MANOEUVRES.to_vec(),
            weight,
            horizon,
            limits,
            hold,
        };
        let (tuned, how): (Vec<Tuned>, String) = match given {
            Some((gains, file)) => (
                (Law::ALL.par_iter().zip(gains))
                    .map(|(&law, gains)| Tuned::given(law, gains, &objective))
                    .collect(),
                format!("gains read from {}", file.display()),
            ),
            None => (
                (Law::ALL.par_iter())
                    .map(|&law| tune(law, &objective, iterations))
                    .collect::<Result<_, _>>()?,
                format!("{iterations} Nelder–Mead iterations at most"),
            ),
        };
        println!(
            "\nTuned within {limits}, {horizon} s each, for J = Σ (t to 1e-3 + {weight} \
             ∫(v² + ω²) dt) over the manoeuvres each law is defined for ({how}):\n"
        );
        print!("{}", tuned_table(&tuned));
        let gains: [LawGains; 7] = std::array::from_fn(|i| tuned[i].tuned.0);
        let tuned_runs = all_runs(&gains, within);
        println!("\nAt the tuned gains, within {limits}{held}:\n");
        print!("{}", comparison_table(&tuned_runs));
        add_rows(&tuned_runs, &gains, Some(limits), true);
        let panels: Vec<PathPanel> = tuned_runs.iter().map(|(m, laws)| panel(m, laws)).collect();
        let figure = out.join("compare_tuned.svg");
        let title = format!("Parking: every law tuned within {limits}");
        plot::steering_paths(&figure, &title, &panels).map_err(|e| e.to_string())?;
        println!("\n{} written", figure.display());
        if let Some(runs) = robustness {
            let study = robustness_study(&gains, runs, horizon, limits);
            println!(
                "\nRobustness at the tuned gains, within {limits}: {runs} seeded runs per \
                 manoeuvre and perturbation (one for a gain error), a success within \
                 {SUCCESS} of the goal by {horizon} s; times and paths of the successful \
                 runs, over the four manoeuvres:\n"
            );
            print!("{}", robustness_table(&study));
            for (law, manoeuvre, perturbation, outcome) in &study {
                let gains = &gains[Law::ALL.iter().position(|l| l == law).expect("a law")];
                rows.push(robustness_row(
                    manoeuvre,
                    *law,
                    gains,
                    limits,
                    *perturbation,
                    outcome,
                ));
            }
        }
    }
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

/// Every law at its `gains` on every manoeuvre under every perturbation, `runs` seeds
/// each, in parallel.
fn robustness_study(
    gains: &[LawGains; 7],
    runs: usize,
    horizon: f64,
    limits: VelocityLimits,
) -> Vec<Case> {
    let cases: Vec<(usize, Manoeuvre, Perturbation)> = (0..Law::ALL.len())
        .flat_map(|i| {
            MANOEUVRES
                .iter()
                .flat_map(move |m| Perturbation::ALL.map(|p| (i, *m, p)))
        })
        .collect();
    cases
        .into_par_iter()
        .map(|(i, manoeuvre, perturbation)| {
            let law = Law::ALL[i];
            let outcome = Robustness::of(
                law,
                &gains[i],
                &manoeuvre,
                perturbation,
                runs,
                horizon,
                limits,
            );
            (law, manoeuvre, perturbation, outcome)
        })
        .collect()
}

/// Every law's gains from the rows of an earlier run's `--json` at its tuned gains
/// (`"tuned": true`), by their names; a law without such a row, or whose gains its law
/// refuses, is an error.
pub(crate) fn read_tuned_gains(path: &Path) -> Result<[LawGains; 7], String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    let rows = json["rows"]
        .as_array()
        .ok_or_else(|| format!("{}: no \"rows\" array", path.display()))?;
    let gains_of = |law: Law| -> Result<LawGains, String> {
        let row = (rows.iter())
            .find(|row| row["law"] == law.key() && row["tuned"] == true)
            .ok_or_else(|| format!("{}: no tuned row of law {}", path.display(), law.key()))?;
        let named = row["gains"].as_object().ok_or_else(|| {
            format!(
                "{}: the tuned gains of {} are not an object",
                path.display(),
                law.key()
            )
        })?;
        let mut values = Vec::with_capacity(named.len());
        for (name, value) in named {
            let value = value.as_f64().ok_or_else(|| {
                format!(
                    "{}: {} gain {name} is not a number",
                    path.display(),
                    law.key()
                )
            })?;
            values.push((name.as_str(), value));
        }
        (law.untuned_gains().with_named(values))
            .map_err(|e| format!("{}: the tuned gains of {}: {e}", path.display(), law.key()))
    };
    let gains: Vec<LawGains> = Law::ALL
        .into_iter()
        .map(gains_of)
        .collect::<Result<_, _>>()?;
    Ok(std::array::from_fn(|i| gains[i]))
}

/// What every row of `--json` starts with: the law, the manoeuvre, the gains by name,
/// whether they are tuned, and the limits (null for none).
fn row_head(
    manoeuvre: &Manoeuvre,
    law: Law,
    gains: &LawGains,
    limits: Option<VelocityLimits>,
    tuned: bool,
) -> serde_json::Map<String, serde_json::Value> {
    let Manoeuvre { from, to } = manoeuvre;
    let gains: serde_json::Map<String, serde_json::Value> = gains
        .named()
        .into_iter()
        .map(|(name, value)| (name.to_owned(), value.into()))
        .collect();
    serde_json::Map::from_iter([
        ("law".to_owned(), law.key().into()),
        (
            "from".to_owned(),
            serde_json::json!([from.x, from.y, from.theta]),
        ),
        ("to".to_owned(), serde_json::json!([to.x, to.y, to.theta])),
        ("gains".to_owned(), gains.into()),
        ("tuned".to_owned(), tuned.into()),
        (
            "limits".to_owned(),
            serde_json::json!(limits.map(|l| [l.v(), l.omega()])),
        ),
    ])
}

/// One row of `--json` for the robustness study.
fn robustness_row(
    manoeuvre: &Manoeuvre,
    law: Law,
    gains: &LawGains,
    limits: VelocityLimits,
    perturbation: Perturbation,
    outcome: &Robustness,
) -> serde_json::Value {
    let mut row = row_head(manoeuvre, law, gains, Some(limits), true);
    let percentiles = outcome.time_percentiles();
    row.extend([
        ("perturbation".to_owned(), perturbation.key().into()),
        ("runs".to_owned(), outcome.runs().into()),
        ("success_rate".to_owned(), outcome.success_rate().into()),
        (
            "median_time_to_1e-2".to_owned(),
            percentiles.map(|p| p.0).into(),
        ),
        (
            "p95_time_to_1e-2".to_owned(),
            percentiles.map(|p| p.1).into(),
        ),
        ("path".to_owned(), outcome.median_path().into()),
    ]);
    row.into()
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
    let mut row = row_head(manoeuvre, law, gains, limits, tuned);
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
    if let serde_json::Value::Object(measures) = measures {
        row.extend(measures);
    }
    row.into()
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
