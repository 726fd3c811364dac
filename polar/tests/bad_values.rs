//! Every flag that takes a number, given a bad one — negative, zero, huge, tiny, NaN,
//! infinite, not a number at all, a vector of the wrong length — ends quickly with a
//! documented exit code (docs/cli.md), no panic, and, when refused, a message that names
//! the flag.

use std::process::Command;
use std::time::{Duration, Instant};

use proptest::prelude::*;

/// The values a user may pass by mistake.
fn bad_value() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "0", "-0", "-1", "-1e-300", "1e-320", "5e-324", "1e308", "-1e308", "1e999", "nan",
            "NaN", "inf", "-inf", "", " ", "1,2", "1,2,3,4", "x", "0x10", "1e", "--", "3.5.1",
        ])
        .prop_map(str::to_owned),
        "[a-z]{1,6}",
        (-1e3f64..1e3).prop_map(|v| format!("-{}", v.abs())),
    ]
}

/// A command with one flag set to `value`, over a base that keeps a valid run short.
fn command(case: usize, value: &str) -> (Vec<String>, &'static str) {
    let simulate = [
        "simulate",
        "--system",
        "a",
        "--xi0",
        "1,4,6",
        "--horizon",
        "1",
    ];
    let dopri = [
        "simulate",
        "--system",
        "a",
        "--xi0",
        "1,4,6",
        "--integrator",
        "dopri",
    ];
    let park = ["park", "--from", "3,2,0", "--to", "0,0,0", "--horizon", "2"];
    let sweep = ["sweep", "--resolution", "2", "--horizon", "1", "--quiet"];
    let (base, flag): (&[&str], &'static str) = match case {
        0 => (&simulate[..5], "--horizon"),
        1 => (&simulate, "--dt"),
        2 => (&simulate, "--every"),
        3 => (&simulate, "--k1"),
        4 => (&simulate, "--k2"),
        5 => (&simulate, "--c"),
        6 => (&simulate, "--m"),
        7 => (&simulate, "--hybrid"),
        8 => (&simulate, "--sample-period"),
        9 => (&simulate, "--noise"),
        10 => (&simulate, "--max-steps"),
        11 => (&simulate, "--max-samples"),
        12 => (&simulate[..3], "--xi0"),
        13 => (&simulate, "--target"),
        14 => (&dopri, "--rtol"),
        15 => (&dopri, "--atol"),
        16 => (&park[..5], "--horizon"),
        17 => (&park, "--sample-period"),
        18 => (&sweep[..1], "--resolution"),
        19 => (&["sweep", "--resolution", "2", "--quiet"], "--horizon"),
        20 => (&sweep, "--span"),
        21 => (&sweep, "--eps"),
        22 => (&sweep, "--threshold"),
        23 => (&["analyze"], "--k1"),
        _ => (&["sampled"], "--count"),
    };
    let mut args: Vec<String> = base.iter().map(|s| (*s).to_owned()).collect();
    if case == 18 {
        args.extend(["--horizon", "1", "--quiet"].map(str::to_owned));
    }
    let out = std::env::temp_dir().join(format!("polar-bad-values-{}", std::process::id()));
    if matches!(args[0].as_str(), "park" | "sweep" | "sampled") {
        args.extend(["--out".to_owned(), out.display().to_string()]);
    }
    // `--flag=value`, so that a value starting with a dash stays the flag's
    args.push(format!("{flag}={value}"));
    (args, flag)
}

proptest! {
    // a fixed seed: CI sees the same cases every run
    #![proptest_config(ProptestConfig {
        cases: 150,
        rng_seed: proptest::test_runner::RngSeed::Fixed(2012),
        ..ProptestConfig::default()
    })]

    #[test]
    fn a_bad_value_ends_with_a_documented_code_naming_its_flag(
        case in 0usize..25,
        value in bad_value(),
    ) {
        let (args, flag) = command(case, &value);
        let started = Instant::now();
        let output = Command::new(env!("CARGO_BIN_EXE_polar")).args(&args).output().unwrap();
        let elapsed = started.elapsed();
        let stderr = String::from_utf8_lossy(&output.stderr);
        let code = output.status.code();
        prop_assert!(matches!(code, Some(0..=3)), "{args:?}: exit {code:?}: {stderr}");
        prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        prop_assert!(elapsed < Duration::from_secs(20), "{args:?} took {elapsed:?}");
        let bare = flag.trim_start_matches("--");
        if code == Some(2) {
            prop_assert!(
                stderr.contains(flag) || stderr.contains(&format!("{bare} must")),
                "{args:?} refused without naming {flag}: {stderr}"
            );
        }
    }
}
