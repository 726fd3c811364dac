//! The certified conditions on declarations read at run time: a feature from 1e-2 down
//! to 1e-6 wide that breaks a condition inside a region 3.5 wide fails that condition;
//! steep, scaled and wrapped valid declarations, and a region around the target, pass
//! every condition; certificates verify, and forged ones do not.

use controller_core::conditions::certify::{state_quantity, Certificate};
use controller_core::conditions::{Condition, Region};
use controller_core::Gains;
use polar::declared::{self, Declared};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A declaration of System A's shape with the given fields, γ, Ω, target and region.
fn spec(g1: &str, g2: &str, gamma: &str, omega: &str, target: &str, region: &str) -> String {
    format!(
        "struct Declared {{ state: [xi1, xi2, xi3], g1: {g1}, g2: {g2}, \
         gamma: |alpha, beta| {gamma}, omega: {omega}, \
         check: {{ target: {target}, region: {region} }} }}"
    )
}

const TAN: &str = "tan(beta) - tan(alpha)";
const HALF: &str = "(-PI / 2, PI / 2)";
const TARGET: &str = "[3, 2, 4]";
const REGION: &str = "[1..5, 2.5..6, 4.5..8]";

/// System A with `g1`, `g2` replaced, on the paper's region.
fn with_fields(g1: &str, g2: &str) -> String {
    spec(g1, g2, TAN, HALF, TARGET, REGION)
}

/// The tags of the conditions that fail on `text`.
fn failing(text: &str) -> Vec<&'static str> {
    let law = declared::parse(text, "test.polar").expect("a declaration");
    let outcomes = declared::check(law).expect("checkable");
    outcomes
        .iter()
        .filter(|(_, outcome)| outcome.is_err())
        .map(|(condition, _)| condition.tag())
        .collect()
}

#[test]
fn a_dip_of_g11_below_zero_fails_a3_at_every_width() {
    // 1 − 2 exp(−k (ξ2 − c)²) < 0 on |ξ2 − c| < √(ln 2 / k): 1.7e-2 … 1.7e-6 wide
    for k in ["1e4", "1e8", "1e12"] {
        let g1 = format!("[1 - 2 * exp(-{k} * (xi2 - 4.123).powi(2)), 0, 0]");
        let failed = failing(&with_fields(&g1, "[0, 1, xi1]"));
        assert!(failed.contains(&"a3"), "k = {k}: {failed:?}");
    }
}

#[test]
fn a_zero_touched_without_a_sign_change_fails_a3() {
    let failed = failing(&with_fields(
        "[10 * (xi2 - 4.123).powi(2), 0, 0]",
        "[0, 1, xi1]",
    ));
    assert!(failed.contains(&"a3"), "{failed:?}");
}

#[test]
fn a_ripple_in_h1_fails_the_rank_condition() {
    // ∂g23/∂ξ1 = 1 + 200 cos(1e4 ξ1) changes sign every 3e-4
    let failed = failing(&with_fields(
        "[1, 0, 0]",
        "[0, 1, xi1 + 0.02 * sin(1e4 * xi1)]",
    ));
    assert!(
        failed.contains(&"rank") && failed.contains(&"a4"),
        "{failed:?}"
    );
}

#[test]
fn a_zero_of_gamma_off_the_diagonal_fails_a6() {
    // γ vanishes on two lines α = 0.5 ± 8e-6 for every β
    let gamma = "(tan(beta) - tan(alpha)) * (1 - 2 * exp(-1e10 * (alpha - 0.5).powi(2)))";
    let failed = failing(&spec(
        "[1, 0, 0]",
        "[0, 1, xi1]",
        gamma,
        HALF,
        TARGET,
        REGION,
    ));
    assert!(failed.contains(&"a6"), "{failed:?}");
}

#[test]
fn a_pole_of_the_partials_inside_omega_fails_a9() {
    // γ = tan β − tan α + 1e-6 (β − α)/(α − 0.3): a pole on the line α = 0.3
    let gamma = "tan(beta) - tan(alpha) + 1e-6 * (beta - alpha) / (alpha - 0.3)";
    let failed = failing(&spec(
        "[1, 0, 0]",
        "[0, 1, xi1]",
        gamma,
        HALF,
        TARGET,
        REGION,
    ));
    assert!(failed.contains(&"a9"), "{failed:?}");
}

#[test]
fn beta_leaving_omega_on_a_strip_one_millionth_wide_fails_beta_in_omega() {
    // g22 = 1 − 2 exp(−10¹² (ξ2 − c)²) < 0 on a strip 1.7e-6 wide: β > π/2 there
    let g2 = "[0, 1 - 2 * exp(-1e12 * (xi2 - 4.123).powi(2)), xi1]";
    let gamma = "cot(2 * beta) - cot(2 * alpha)";
    let failed = failing(&spec("[1, 0, 0]", g2, gamma, "(0, PI / 2)", TARGET, REGION));
    assert!(failed.contains(&"beta_in_omega"), "{failed:?}");
}

#[test]
fn steep_scaled_and_wrapped_valid_declarations_pass_every_condition() {
    let valid = [
        with_fields("[1, 0, 0]", "[0, 1, xi1 + 0.3 * tanh(100 * (xi1 - 2.2))]"),
        with_fields(
            "[1 + 0.5 * exp(-1e4 * (xi2 - 4).powi(2)), 0, 0]",
            "[0, 1, xi1]",
        ),
        with_fields("[1, 0, 0]", "[0, 1, xi1 + 1e-5 * sin(1e4 * xi1)]"),
        with_fields("[1000, 0, 0]", "[0, 1000, 1000 * xi1]"),
        with_fields("[0.001, 0, 0]", "[0, 0.001, 0.001 * xi1]"),
        spec(
            "[1, 0, 0]",
            "[0, -1, xi1]",
            TAN,
            "(PI / 2, -PI / 2)",
            TARGET,
            REGION,
        ),
        spec(
            "[1, 0, 0]",
            "[0, 1, xi1]",
            TAN,
            HALF,
            "[0.5, 0, 0]",
            "[-1..2, -1..1, -1..1]",
        ),
    ];
    for text in &valid {
        assert_eq!(failing(text), Vec::<&str>::new(), "{text}");
    }
}

/// The certificate of a valid declaration, its law read again for verification.
fn certified(text: &str) -> Certificate {
    let law = declared::parse(text, "test.polar").unwrap();
    let (outcomes, certificate) = declared::certify(law).unwrap();
    assert!(outcomes.iter().all(|(_, o)| o.is_ok()));
    certificate
}

fn verify(text: &str, certificate: &Certificate) -> Result<usize, String> {
    let law = declared::parse(text, "test.polar").unwrap();
    declared::verify(law, certificate).map_err(|e| e.to_string())
}

#[test]
fn a_certificate_verifies_and_every_forgery_is_caught() {
    let text = spec(
        "[1, 0, 0]",
        "[0, 1, xi1]",
        TAN,
        HALF,
        "[0.5, 0, 0]",
        "[-1..2, -1..1, -1..1]",
    );
    let certificate = certified(&text);
    assert!(verify(&text, &certificate).unwrap() > 0);
    let json = serde_json::to_string(&certificate).unwrap();
    let read: Certificate = serde_json::from_str(&json).unwrap();
    assert_eq!(verify(&text, &read), verify(&text, &certificate));

    let alpha = |c: &Certificate| {
        c.conditions
            .iter()
            .position(|e| e.tag == "alpha_in_omega_or_opposite")
            .unwrap()
    };
    // a box dropped: the rest no longer tiles the set
    let mut dropped = certificate.clone();
    let entry = alpha(&dropped);
    dropped.conditions[entry].boxes.pop();
    assert!(verify(&text, &dropped).unwrap_err().contains("tile"));
    // a box given twice
    let mut doubled = certificate.clone();
    let first = doubled.conditions[entry].boxes[0].clone();
    doubled.conditions[entry].boxes.push(first);
    assert!(verify(&text, &doubled).unwrap_err().contains("tile"));
    // a smaller set than the region
    let mut shrunk = certificate.clone();
    shrunk.conditions[0].set.hi[0] = 1.5;
    let refused = verify(&text, &shrunk).unwrap_err();
    assert!(
        refused.contains("the set is neither a `check` region"),
        "{refused}"
    );
    // a condition left out
    let mut partial = certificate.clone();
    partial.conditions.retain(|e| e.tag != "rank");
    assert!(verify(&text, &partial).unwrap_err().contains("rank"));
    // the proof of a valid system offered for a broken twin on the same region
    let broken = spec(
        "[xi2, 0, 0]",
        "[0, 1, xi1]",
        TAN,
        HALF,
        "[0.5, 0, 0]",
        "[-1..2, -1..1, -1..1]",
    );
    let refused = verify(&broken, &certificate).unwrap_err();
    assert!(refused.contains("`g11` of `a3`"), "{refused}");
}

#[test]
fn a_certificates_enclosures_hold_the_quantity_at_random_points() {
    let text = with_fields(
        "[1 + 0.5 * exp(-1e4 * (xi2 - 4).powi(2)), 0, 0]",
        "[0, 1, xi1 + 0.3 * tanh(100 * (xi1 - 2.2))]",
    );
    let certificate = certified(&text);
    let mut law = declared::parse(&text, "test.polar").unwrap();
    law.bind_check_params();
    let system = Declared::new(law, [3.0, 2.0, 4.0], Gains::PAPER).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    let mut checked = 0;
    for entry in certificate
        .conditions
        .iter()
        .filter(|e| e.coordinates == "xi")
    {
        for b in &entry.boxes {
            for _ in 0..20 {
                let xi: [f64; 3] = core::array::from_fn(|i| rng.random_range(b.lo[i]..=b.hi[i]));
                let Some(value) = state_quantity(&system, &entry.quantity, xi) else {
                    continue;
                };
                assert!(
                    b.enclosure[0] <= value && value <= b.enclosure[1],
                    "{} = {value} outside {:?} at {xi:?}",
                    entry.quantity,
                    b.enclosure
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn every_certified_condition_is_in_the_certificate_with_the_tube_width() {
    let certificate = certified(&with_fields("[1, 0, 0]", "[0, 1, xi1]"));
    for condition in controller_core::conditions::certify::CERTIFIED {
        assert!(certificate
            .conditions
            .iter()
            .any(|e| e.tag == condition.tag()));
    }
    let alpha = certificate
        .conditions
        .iter()
        .find(|e| e.tag == Condition::AlphaInOmegaOrOpposite.tag())
        .unwrap();
    let region = Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)]);
    assert_eq!(alpha.set.tube, Some(1e-9 * 3.5));
    assert!(alpha.set.description.contains("tube"), "{region}");
}

#[test]
fn every_quantity_a_certificate_may_name_evaluates_and_no_other() {
    use controller_core::conditions::certify::{
        angle_quantity, enclose_state, ANGLE_QUANTITIES, STATE_QUANTITIES,
    };
    use controller_core::number::Interval;
    let mut law = declared::parse(&with_fields("[1, 0, 0]", "[0, 1, xi1]"), "test.polar").unwrap();
    law.bind_check_params();
    let system = Declared::new(law, [3.0, 2.0, 4.0], Gains::PAPER).unwrap();
    let xi = [2.0, 3.0, 5.0].map(Interval::point);
    for name in STATE_QUANTITIES {
        assert!(enclose_state(&system, name, xi).is_some(), "{name}");
    }
    for name in ANGLE_QUANTITIES {
        assert!(
            angle_quantity(&system, name, [0.1, 0.2]).is_some(),
            "{name}"
        );
    }
    assert!(enclose_state(&system, "gamma", xi).is_none());
    assert!(angle_quantity(&system, "g11", [0.1, 0.2]).is_none());
}
