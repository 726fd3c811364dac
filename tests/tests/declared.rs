//! A system declared at run time (`polar simulate --spec`): the law read from
//! polar/specs/*.polar, derived and interpreted, against the code `polar_controller!`
//! generates for the same declaration, and the errors a file's mistakes get.

use approx::{assert_abs_diff_eq, assert_relative_eq, relative_eq};
use controller_core::{ControlError, ControlledSystem, Gains, PolarSystem};
use polar::declared::{self, Declared};
use polar::ReadError;
use systems::{SystemA, SystemB};

use workspace_tests::{random_states, TARGET};

fn spec(file: &str) -> Declared {
    let path = format!("{}/../polar/specs/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("the spec file");
    let law = declared::parse(&text, file).expect("the spec parses");
    Declared::new(law, TARGET, Gains::PAPER).expect("a valid controller")
}

/// At 1000 random states where the generated law is defined (in Ω and Ω′, near the
/// singular line too), both give the same control; the worst relative difference.
fn agree<S: PolarSystem>(generated: &S, declared: &Declared, xi1_range: (f64, f64)) -> f64 {
    let (mut compared, mut worst) = (0, 0.0f64);
    for xi in random_states(0xdec1, xi1_range) {
        if compared == 1000 {
            break;
        }
        let Ok(expected) = generated.control(&xi) else {
            // the same state is infeasible for both, for the same reason
            let (a, b) = (generated.control(&xi), declared.control(&xi));
            assert_eq!(
                std::mem::discriminant(&a.unwrap_err()),
                std::mem::discriminant(&b.expect_err("infeasible for both")),
                "at {xi:?}"
            );
            continue;
        };
        let got = declared.control(&xi).expect("feasible for both");
        // and from the error x itself, as `control_from_error`
        let x = [xi[0] - TARGET[0], xi[1] - TARGET[1], xi[2] - TARGET[2]];
        let expected_x = generated.control_from_error(&x).expect("feasible");
        let got_x = declared.control_from_error(&x).expect("feasible for both");
        for (a, b) in [
            (expected.u1, got.u1),
            (expected.u2, got.u2),
            (expected_x.u1, got_x.u1),
            (expected_x.u2, got_x.u2),
        ] {
            assert!(
                relative_eq!(a, b, epsilon = 1e-12, max_relative = 1e-12),
                "at {xi:?}: {a} vs {b}"
            );
            worst = worst.max((a - b).abs() / a.abs().max(1.0));
        }
        compared += 1;
    }
    worst
}

#[test]
fn the_declared_law_of_system_a_is_the_generated_one() {
    let worst = agree(
        &SystemA::new(TARGET, Gains::PAPER).unwrap(),
        &spec("system_a.polar"),
        (-3.0, 6.0),
    );
    println!("System A: worst relative difference {worst:.2e} over 1000 states");
}

#[test]
fn the_declared_law_of_system_b_is_the_generated_one() {
    let worst = agree(
        &SystemB::new(TARGET, Gains::PAPER).unwrap(),
        &spec("system_b.polar"),
        (0.3, 6.0),
    );
    println!("System B: worst relative difference {worst:.2e} over 1000 states");
}

#[test]
fn the_declared_system_answers_the_assumption_checks_as_the_generated_one() {
    let (generated, declared) = (
        SystemA::new(TARGET, Gains::PAPER).unwrap(),
        spec("system_a.polar"),
    );
    let xi = [1.5, 3.0, 5.5];
    assert_eq!(generated.g2(&xi), declared.g2(&xi));
    assert_abs_diff_eq!(
        generated.derived(&xi).h1,
        declared.derived(&xi).h1,
        epsilon = 1e-15
    );
    let (alpha, beta) = (0.3, -0.4);
    assert_abs_diff_eq!(
        generated.design(alpha, beta).gamma_dbeta,
        declared.design(alpha, beta).gamma_dbeta,
        epsilon = 1e-12
    );
    assert!(matches!(
        declared.control(&[f64::NAN, 0.0, 0.0]),
        Err(ControlError::NonFiniteState { index: 0, .. })
    ));
    assert!(matches!(
        declared.control(&[1.0, TARGET[1], TARGET[2]]),
        Err(ControlError::RhoAlphaZero)
    ));
}

#[test]
fn a_mistake_in_a_file_is_reported_at_its_line_and_column() {
    let text = "struct Bad {\n    state: [xi1, xi2, xi3],\n    g1: [1, 0, 0],\n    g2: [0, 1, foo],\n    \
                gamma: |alpha, beta| tan(beta) - tan(alpha),\n    omega: (-PI / 2, PI / 3 * 5),\n}\n";
    let Err(errors) = declared::parse(text, "bad.polar") else {
        panic!("accepted");
    };
    let ReadError::Declaration(diagnostics) = &errors else {
        panic!("not a declaration error: {errors}");
    };
    // both mistakes, each where it is: `foo` on line 4, the bound beyond π on line 6
    let first = &diagnostics[0];
    assert_eq!((first.line, first.column), (4, 16), "{errors}");
    assert!(
        first.message.starts_with("in `g2`: unknown symbol `foo`"),
        "{errors}"
    );
    assert!(diagnostics.iter().any(|d| d.line == 6), "{errors}");
    // one line per mistake, each `origin:line:column: message`
    let text = errors.to_string();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), diagnostics.len(), "{text}");
    assert!(
        lines[1].starts_with("bad.polar:6:22: the bounds of `omega`"),
        "{text}"
    );
    let Err(unclosed) = declared::parse("struct A { state: [xi1", "open.polar") else {
        panic!("accepted");
    };
    assert!(
        unclosed.to_string().starts_with("open.polar:1:"),
        "{unclosed}"
    );
}

#[test]
fn text_nested_too_deep_is_an_error_at_its_token_not_a_crash() {
    let deep = [
        format!(
            "struct A {{ state: [xi1, xi2, xi3], g1: [{}1{}, 0, 0] }}",
            "(".repeat(3000),
            ")".repeat(3000)
        ),
        format!(
            "struct A {{ state: [xi1, xi2, xi3], g1: [{}xi1, 0, 0] }}",
            "-".repeat(20000)
        ),
        format!(
            "struct A {{ state: [xi1, xi2, xi3], g1: [{}xi1{}, 0, 0] }}",
            "sin(".repeat(3000),
            ")".repeat(3000)
        ),
    ];
    for text in &deep {
        let Err(error) = declared::parse(text, "deep.polar") else {
            panic!("accepted");
        };
        let message = error.to_string();
        assert!(message.starts_with("deep.polar:1:"), "{message}");
        assert!(
            message.contains("nested deeper than 2500 levels"),
            "{message}"
        );
    }
}

#[test]
fn nesting_two_thousand_deep_is_read_and_its_law_evaluated() {
    // on a test thread's 2 MB stack: the reading runs on a stack of its own
    let deep = |open: &str, close: &str| {
        format!(
            "struct Deep {{ state: [xi1, xi2, xi3], g1: [1, 0, 0], \
             g2: [0, 1, xi1 + 0.001 * {}xi1{}], gamma: |a, b| tan(b) - tan(a), \
             omega: (-PI / 2, PI / 2) }}",
            open.repeat(2000),
            close.repeat(2000)
        )
    };
    let build = |text: &str| {
        let law = declared::parse(text, "deep.polar").expect("2000 levels are read");
        Declared::new(law, [3.0, 2.0, 4.0], Gains::PAPER).unwrap()
    };
    let xi = [1.0, 4.0, 6.0];
    // 2000 brackets, or an even number of minus signs, are the law of the flat text
    let flat = build(&deep("", "")).control(&xi).unwrap();
    for text in [deep("(", ")"), deep("-", "")] {
        let control = build(&text).control(&xi).unwrap();
        assert_relative_eq!(control.u1, flat.u1, max_relative = 1e-14);
        assert_relative_eq!(control.u2, flat.u2, max_relative = 1e-14);
    }
    // sin applied 2000 times, evaluated in g23 as iterated here
    let system = build(&deep("sin(", ")"));
    let iterated = (0..2000).fold(xi[0], |s, _| s.sin());
    assert_relative_eq!(
        system.g2(&xi)[2],
        xi[0] + 0.001 * iterated,
        max_relative = 1e-15
    );
    assert!(system.control(&xi).is_ok());
}
