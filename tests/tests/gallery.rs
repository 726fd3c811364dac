//! The gallery of `tests/gallery`: declarations that each break one condition inside their
//! `check` region, beside a valid twin of each. Its `cargo test` runs here, end to end, and
//! every broken declaration must fail the generated test named with its condition's tag,
//! with a message that says what failed, while every twin passes all its tests.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// Broken declaration (its test module), the test that must fail, and a part of the
/// message that failure must carry.
const BROKEN: [(&str, &str, &str); 19] = [
    (
        "broken_a3_g11_sign",
        "a3_input_fields_nonvanishing",
        "A3 violated: g11 changes sign on region [1, 5] × [2.5, 6] × [4.5, 8]: certified positive",
    ),
    (
        "broken_a3_g2_zero",
        "a3_input_fields_nonvanishing",
        "A3 violated: undecided within the budget of 20000 enclosures: g_star_norm ∈ [0,",
    ),
    (
        "broken_a4",
        "a4_g2_depends_on_x1",
        "A4 violated: undecided within the budget of 20000 enclosures: g_star_dxi1_norm ∈ [0,",
    ),
    (
        "broken_a5",
        "a5_beta_unique_at_target",
        "so it vanishes in between, at x1 = -1 (ξ1 = 2)",
    ),
    (
        "broken_a5_target_outside",
        "a5_beta_unique_at_target",
        "the target's ξ1 = 7 lies outside the region's ξ1-range [1, 5]",
    ),
    (
        "broken_a6",
        "a6_gamma_vanishes_only_on_the_diagonal",
        "A6 violated: undecided within the budget of 20000 enclosures: gamma ∈",
    ),
    (
        "broken_a6_even_zero",
        "a6_gamma_vanishes_only_on_the_diagonal",
        "of α in Ω′, β in Ω, clear of the ends by 2 % of |Ω|",
    ),
    (
        "broken_a7",
        "a7_gamma_partials_nonvanishing",
        "A7 violated: undecided within the budget of 20000 enclosures: gamma_dalpha ∈",
    ),
    (
        "broken_a9",
        "a9_gamma_partials_bounded",
        "A9 violated: undecided within the budget of 20000 enclosures: gamma_dalpha ∈ [-inf, inf] on the box [0,",
    ),
    (
        "broken_a9_pole",
        "a9_gamma_partials_bounded",
        "A9 violated: undecided within the budget of 20000 enclosures: gamma_dalpha ∈ [-inf, inf]",
    ),
    (
        "broken_a11",
        "a11_gamma_unbounded_at_the_ends_of_omega",
        "|γ(α, β)| does not grow without bound as α → -1.5708",
    ),
    (
        "broken_rank",
        "rank_lie_bracket_spans",
        "rank violated: lie_bracket_det changes sign on region [0.5, 5] × [2.5, 6] × [4.5, 8]",
    ),
    (
        "broken_beta_in_omega",
        "beta_in_omega",
        "β ∈ Ω violated: beta_omega_clearance violates its rule (Positive) at ξ = (",
    ),
    (
        "broken_alpha_domain",
        "alpha_in_omega_or_opposite",
        "alpha_gap_clearance violates its rule (NonNegative) at ξ = (",
    ),
    (
        "broken_a5",
        "a4_g2_depends_on_x1",
        "A4 violated: undecided within the budget of 20000 enclosures: g_star_dxi1_norm ∈ [0,",
    ),
    (
        "broken_a3_narrow_dip",
        "a3_input_fields_nonvanishing",
        "A3 violated: g11 changes sign on region [1, 5] × [2.5, 6] × [4.5, 8]",
    ),
    (
        "broken_rank_ripple",
        "rank_lie_bracket_spans",
        "rank violated: lie_bracket_det changes sign",
    ),
    (
        "broken_alpha_around_target",
        "alpha_in_omega_or_opposite",
        "minus the tube |x2|, |x3| ≤ 2e-9 around x* = 0",
    ),
    (
        "broken_a4_params",
        "a4_g2_depends_on_x1",
        "g_star_dxi1_norm ∈ [0, 5e-324]",
    ),
];

/// The generated tests of each declaration.
const TESTS_PER_SYSTEM: usize = 17;

/// What the gallery's `cargo test` printed: each test's outcome, and each failure's message.
struct Outcomes {
    passed: BTreeMap<String, bool>,
    messages: BTreeMap<String, String>,
}

fn run_gallery() -> Outcomes {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("gallery/Cargo.toml");
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("gallery");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let output = Command::new(cargo)
        .args(["test", "--locked", "--no-fail-fast", "--manifest-path"])
        .arg(&manifest)
        .env("CARGO_TARGET_DIR", &target)
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains("test result:"),
        "the gallery did not build:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    parse(&stdout)
}

/// `test module::name ... ok|FAILED` lines, and the text under `---- module::name stdout ----`.
fn parse(stdout: &str) -> Outcomes {
    let mut passed = BTreeMap::new();
    for line in stdout.lines() {
        if let Some(rest) = line.strip_prefix("test ") {
            if let Some((name, outcome)) = rest.split_once(" ... ") {
                passed.insert(name.to_owned(), outcome == "ok");
            }
        }
    }
    let mut messages = BTreeMap::new();
    for section in stdout.split("---- ").skip(1) {
        if let Some((name, body)) = section.split_once(" stdout ----") {
            messages.insert(name.to_owned(), body.to_owned());
        }
    }
    Outcomes { passed, messages }
}

#[test]
fn every_broken_declaration_fails_its_condition_and_every_twin_passes() {
    let outcomes = run_gallery();
    for (system, test, fragment) in BROKEN {
        let name = format!("{system}_assumptions::{test}");
        assert_eq!(outcomes.passed.get(&name), Some(&false), "{name} must fail");
        let message = &outcomes.messages[&name];
        assert!(message.contains(fragment), "{name}: {message}");
    }
    let twins: Vec<&String> = outcomes
        .passed
        .keys()
        .filter(|name| name.starts_with("valid_"))
        .collect();
    let broken = BROKEN.iter().map(|(system, ..)| system);
    let systems: std::collections::BTreeSet<&&str> = broken.collect();
    assert_eq!(twins.len(), systems.len() * TESTS_PER_SYSTEM);
    for name in twins {
        let message = outcomes.messages.get(name.as_str());
        assert!(outcomes.passed[name], "{name} must pass: {message:?}");
    }
}
