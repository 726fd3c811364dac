//! `polar check --spec FILE`: the conditions the macro's generated tests check, on a
//! declaration read at run time, one line per condition; `--certificate OUT.json` writes
//! the proof of the certified ones, `--verify CERT.json` re-checks one.

use crate::Failure;
use std::path::PathBuf;

use polar::declared;

/// A declaration file with a `check` block.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// A declaration: the body of a `polar_controller!` block with a `check` block (see
    /// polar/specs/).
    #[arg(long)]
    spec: PathBuf,
    /// Writes the proof of the certified conditions (boxes tiling each set, with the
    /// enclosure of each bounded quantity) as JSON.
    #[arg(long, value_name = "OUT.json", conflicts_with = "verify")]
    certificate: Option<PathBuf>,
    /// Re-checks a certificate written by `--certificate` against the declaration,
    /// instead of checking the conditions.
    #[arg(long, value_name = "CERT.json")]
    verify: Option<PathBuf>,
}

/// Prints `ok` or `FAILED` per condition with its report or violation; an error if any
/// condition fails.
pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let origin = args.spec.display().to_string();
    let text =
        std::fs::read_to_string(&args.spec).map_err(|e| format!("cannot read {origin}: {e}"))?;
    let law = declared::parse(&text, &origin)?;
    if let Some(path) = &args.verify {
        return verify(law, path);
    }
    let (outcomes, certificate) = declared::certify(law)?;
    if let Some(path) = &args.certificate {
        let json = serde_json::to_string_pretty(&certificate).map_err(|e| e.to_string())?;
        std::fs::write(path, json + "\n")
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let boxes: usize = certificate.conditions.iter().map(|e| e.boxes.len()).sum();
        println!(
            "certificate: {} entries, {boxes} boxes, in {}",
            certificate.conditions.len(),
            path.display()
        );
    }
    let mut failed = Vec::new();
    for (condition, outcome) in &outcomes {
        let name = condition.test_name();
        match outcome {
            Ok(reports) => {
                for (i, report) in reports.iter().enumerate() {
                    let region = match reports.len() {
                        1 => String::new(),
                        n => format!(" [region {} of {n}]", i + 1),
                    };
                    println!("ok      {name}{region}: {report}");
                }
            }
            Err(violation) => {
                println!("FAILED  {name}: {violation}");
                failed.push(name);
            }
        }
    }
    if failed.is_empty() {
        println!("{} conditions hold on {origin}", outcomes.len());
        return Ok(());
    }
    Err(Failure::Missed(format!(
        "{} of {} conditions fail: {}",
        failed.len(),
        outcomes.len(),
        failed.join(", ")
    )))
}

/// Re-checks the certificate at `path` for `law`.
fn verify(law: declared::Interpreter, path: &PathBuf) -> Result<(), Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let certificate = serde_json::from_str(&text)
        .map_err(|e| format!("{} is not a certificate: {e}", path.display()))?;
    // a certificate that does not hold is a failed check, not unreadable input
    let boxes = declared::verify(law, &certificate).map_err(|error| match error {
        polar::CheckError::Certificate(_) => Failure::Missed(error.to_string()),
        other => Failure::from(other),
    })?;
    println!("certificate {} verified: {boxes} boxes", path.display());
    Ok(())
}
