//! `polar`: reproduce the paper's experiments, simulate and analyse controllers.

use std::process::ExitCode;

fn main() -> ExitCode {
    let command = std::env::args().nth(1);
    match command.as_deref() {
        Some("reproduce") => {
            eprintln!(
                "polar reproduce: not built yet; the simulator and the experiments of the \
                 paper's Section 5.3 land with the simulation issue"
            );
            ExitCode::from(2)
        }
        _ => {
            eprintln!("usage: polar reproduce [--out DIR]");
            ExitCode::from(2)
        }
    }
}
