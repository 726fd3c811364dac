//! `polar analyze`: the local behaviour of the gains (eqs. 44–46), or gains for a desired
//! natural frequency and damping.

use crate::Failure;
use controller_core::linear::{tune, Complex, Linearization};
use controller_core::Gains;

/// Gains → H, eigenvalues, ω0, ζ; or `--omega0` and `--zeta` → gains.
#[derive(clap::Args)]
// a negative number is a value, answered by its own check (`--k1 -1`), not a flag
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// k1 (with --k2, --c: analyse these gains).
    #[arg(long, default_value_t = Gains::PAPER.k1)]
    k1: f64,
    /// k2 (also the k2 kept when tuning).
    #[arg(long, default_value_t = Gains::PAPER.k2)]
    k2: f64,
    /// c.
    #[arg(long, default_value_t = Gains::PAPER.c)]
    c: f64,
    /// m (odd).
    #[arg(long, default_value_t = Gains::PAPER.m)]
    m: u32,
    /// Desired natural frequency ω0, rad/s (with --zeta: tune instead of analyse).
    #[arg(long, requires = "zeta")]
    omega0: Option<f64>,
    /// Desired damping ratio ζ.
    #[arg(long, requires = "omega0")]
    zeta: Option<f64>,
    /// Print the gains, H, the eigenvalues, ω0 and ζ as one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let gains = match (args.omega0, args.zeta) {
        (Some(omega0), Some(zeta)) => {
            let gains = tune(omega0, zeta, args.k2, args.m)?;
            if args.json {
                return json(&gains);
            }
            println!(
                "gains for ω0 = {omega0}, ζ = {zeta} (keeping k2 = {}, m = {}):",
                args.k2, args.m
            );
            println!("  k1 = 2 ζ ω0 = {}\n  c = (k2/ω0)² = {}", gains.k1, gains.c);
            gains
        }
        _ => {
            let gains = Gains {
                k1: args.k1,
                k2: args.k2,
                m: args.m,
                c: args.c,
            };
            gains.validate()?;
            gains
        }
    };
    if args.json {
        return json(&gains);
    }
    print_linearization(&gains);
    Ok(())
}

/// The linearisation of `gains` on stdout as JSON: `gains`, `h` (rows), `eigenvalues`
/// (`re`, `im`), `omega0`, `zeta`.
fn json(gains: &Gains) -> Result<(), Failure> {
    let l = Linearization::of(gains);
    let h = [0, 1].map(|row| [l.h[(row, 0)], l.h[(row, 1)]]);
    let value = serde_json::json!({
        "gains": gains,
        "h": h,
        "eigenvalues": l.eigenvalues,
        "omega0": l.omega0,
        "zeta": l.zeta,
    });
    let text = serde_json::to_string_pretty(&value).map_err(|e| e.to_string())?;
    println!("{text}");
    Ok(())
}

fn print_linearization(gains: &Gains) {
    let l = Linearization::of(gains);
    println!(
        "gains: k1 = {}, k2 = {}, m = {}, c = {}",
        gains.k1, gains.k2, gains.m, gains.c
    );
    println!(
        "H = [[{:.6}, {:.6}], [{:.6}, {:.6}]]   (eq. 44, near α = β = β0)",
        l.h[(0, 0)],
        l.h[(0, 1)],
        l.h[(1, 0)],
        l.h[(1, 1)]
    );
    println!(
        "λ² + k1 λ + k2²/c = 0:  λ = {}, {}",
        complex(l.eigenvalues[0]),
        complex(l.eigenvalues[1])
    );
    println!(
        "ω0 = k2/√c = {:.6} rad/s,  ζ = k1 √c / (2 k2) = {:.6}",
        l.omega0, l.zeta
    );
    let kind = if l.zeta < 1.0 {
        "underdamped: α, β oscillate"
    } else {
        "overdamped or critical: no oscillation"
    };
    println!("{kind}; slowest decay rate {:.6} 1/s", -l.eigenvalues[0].re);
}

fn complex(z: Complex) -> String {
    if z.im == 0.0 {
        format!("{:.6}", z.re)
    } else {
        format!(
            "{:.6} {} {:.6}i",
            z.re,
            if z.im < 0.0 { '-' } else { '+' },
            z.im.abs()
        )
    }
}
