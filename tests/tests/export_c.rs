//! The C export (`polar export --lang c`) against the generated Rust: each declaration is
//! exported, compiled with `gcc -std=c99 -Wall -Wextra -Werror -pedantic` beside a small
//! driver, and run on 10⁴ states; every state gives the Rust controller's control to
//! 1e-13 relative (`double`) or its error as the code the header names for it, and the
//! init functions refuse what `new` refuses, with the codes for the same reasons.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use approx::relative_eq;
use controller_core::{ConfigError, ControlError, ControlledSystem, Gains};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use systems::robots::hopping::{HoppingRobot, HoppingRobotParams};
use systems::{SystemA, SystemA32, SystemB, SystemB32};
use workspace_tests::TARGET;

const GCC_FLAGS: [&str; 6] = [
    "-std=c99",
    "-Wall",
    "-Wextra",
    "-Werror",
    "-pedantic",
    "-O2",
];

/// A declaration exported and compiled with a driver: its header, and the program that
/// reads `target k1 k2 m c params…` then one state a line, and prints the init code then
/// `code u1 u2` a line.
struct Compiled {
    header: String,
    driver: PathBuf,
}

/// The declaration `text` exported into a fresh directory named `name` and compiled
/// with its driver for `scalar` (`double` or `float`).
fn compile(name: &str, text: &str, scalar: &str) -> Compiled {
    let export = controller_codegen::export_c(text.parse().unwrap()).expect("a valid declaration");
    let dir = std::env::temp_dir().join(format!("polar-export-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stem = &export.stem;
    std::fs::write(dir.join(format!("{stem}.h")), &export.header).unwrap();
    std::fs::write(dir.join(format!("{stem}.c")), &export.source).unwrap();
    let params = export.header.matches("params[").count() > 0;
    std::fs::write(dir.join("driver.c"), driver(stem, scalar, params)).unwrap();
    let program = dir.join(format!("driver_{scalar}"));
    let output = Command::new("gcc")
        .args(GCC_FLAGS)
        .arg(dir.join("driver.c"))
        .arg(dir.join(format!("{stem}.c")))
        .arg("-lm")
        .arg("-o")
        .arg(&program)
        .output()
        .expect("gcc runs (the C export's tests need it)");
    assert!(
        output.status.success(),
        "gcc rejects the export of {name}:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    Compiled {
        header: export.header,
        driver: program,
    }
}

/// The driver of `stem` in `scalar`: init from the first line, then a control per line.
fn driver(stem: &str, scalar: &str, params: bool) -> String {
    let (suffix, init_params) = match (scalar, params) {
        ("float", p) => ("_f32", if p { ", params" } else { "" }),
        (_, p) => ("", if p { ", params" } else { "" }),
    };
    format!(
        r#"#include <stdio.h>
#include "{stem}.h"

int main(void)
{{
    {scalar} target[3], params[8], xi[3], u[2];
    double t0, t1, t2, k1, k2, c, x0, x1, x2, p;
    int m, code, i, count;
    {stem}{suffix}_t ctl;
    if (scanf("%lf %lf %lf %lf %lf %d %lf %d", &t0, &t1, &t2, &k1, &k2, &m, &c, &count) != 8) {{
        return 2;
    }}
    for (i = 0; i < count; ++i) {{
        if (scanf("%lf", &p) != 1) {{
            return 2;
        }}
        params[i] = ({scalar})p;
    }}
    target[0] = ({scalar})t0;
    target[1] = ({scalar})t1;
    target[2] = ({scalar})t2;
    code = {stem}_init{suffix}(&ctl, target, ({scalar})k1, ({scalar})k2, m, ({scalar})c{init_params});
    printf("%d\n", code);
    (void)params;
    while (code == 0 && scanf("%lf %lf %lf", &x0, &x1, &x2) == 3) {{
        xi[0] = ({scalar})x0;
        xi[1] = ({scalar})x1;
        xi[2] = ({scalar})x2;
        u[0] = u[1] = 0;
        code = {stem}_control{suffix}(&ctl, xi, u);
        printf("%d %.17g %.17g\n", code, (double)u[0], (double)u[1]);
        code = 0;
    }}
    return 0;
}}
"#
    )
}

/// What the driver answered: the init code, then per state its code and (u1, u2).
fn run(compiled: &Compiled, init: &str, states: &[[f64; 3]]) -> (i32, Vec<(i32, [f64; 2])>) {
    // the input through a file: a pipe written whole before reading would fill both ways
    let mut input = format!("{init}\n");
    for xi in states {
        input.push_str(&format!("{:?} {:?} {:?}\n", xi[0], xi[1], xi[2]));
    }
    let path = compiled.driver.with_extension("input");
    std::fs::write(&path, input).unwrap();
    let output = Command::new(&compiled.driver)
        .stdin(std::fs::File::open(&path).unwrap())
        .stderr(Stdio::inherit())
        .output()
        .unwrap();
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    let mut lines = text.lines();
    let init_code = lines.next().unwrap().parse().unwrap();
    let answers = lines
        .map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let number = |s: &str| s.parse::<f64>().unwrap();
            (
                fields[0].parse().unwrap(),
                [number(fields[1]), number(fields[2])],
            )
        })
        .collect();
    (init_code, answers)
}

/// The code the header defines for `what` (`SYSTEM_A_ERROR_<what>`).
fn code(header: &str, what: &str) -> i32 {
    let suffix = format!("_ERROR_{what} ");
    let line = header
        .lines()
        .find(|line| line.starts_with("#define") && line.contains(&suffix))
        .unwrap_or_else(|| panic!("no code for {what}"));
    line.split_whitespace().nth(2).unwrap().parse().unwrap()
}

/// The header's code for a Rust control error.
fn control_code(header: &str, error: &ControlError) -> i32 {
    let what = match error {
        ControlError::NonFiniteState { .. } => "NON_FINITE_STATE",
        ControlError::RhoAlphaZero => "RHO_ALPHA_ZERO",
        ControlError::BetaOutsideOmega { .. } => "BETA_OUTSIDE_OMEGA",
        ControlError::AlphaOutsideDomain { .. } => "ALPHA_OUTSIDE_DOMAIN",
        ControlError::InputGainVanishes { .. } => "INPUT_GAIN_VANISHES",
        ControlError::GammaDbetaVanishes => "GAMMA_DBETA_VANISHES",
        ControlError::NonFiniteControl { .. } => "NON_FINITE_CONTROL",
        other => panic!("the polar law does not answer {other:?}"),
    };
    code(header, what)
}

/// The header's code for a Rust configuration error.
fn config_code(header: &str, error: &ConfigError) -> i32 {
    let what = match error {
        ConfigError::Gain { .. } => "GAIN",
        ConfigError::Exponent { .. } => "EXPONENT",
        ConfigError::NonFiniteTarget { .. } => "NON_FINITE_TARGET",
        ConfigError::NonFiniteParameter { .. } => "NON_FINITE_PARAMETER",
        ConfigError::Beta0OutsideOmega { .. } => "BETA0_OUTSIDE_OMEGA",
        other => panic!("new does not answer {other:?}"),
    };
    code(header, what)
}

/// 10⁴ states: most drawn around `target`, the target itself, the rest where the law is
/// undefined or extreme — NaN and infinite components, the target's (ξ2, ξ3), x2 = 0,
/// ξ1 = 0 and huge components.
fn states(target: [f64; 3], seed: u64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut states: Vec<[f64; 3]> = (0..9_000)
        .map(|_| target.map(|t| t + rng.random_range(-4.0..4.0)))
        .collect();
    // the equilibrium itself, where the law is u = 0
    states.push(target);
    let specials = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        1e200,
        -1e200,
        1e-300,
    ];
    while states.len() < 10_000 {
        let mut xi = target.map(|t| t + rng.random_range(-4.0..4.0));
        match rng.random_range(0..4) {
            0 => xi[rng.random_range(0..3)] = specials[rng.random_range(0..specials.len())],
            1 => (xi[1], xi[2]) = (target[1], target[2]),
            2 => xi[1] = target[1],
            _ => xi[0] = 0.0,
        }
        states.push(xi);
    }
    states
}

/// Every state's C answer is the Rust controller's: the control to `tolerance`
/// relative, or the error's code; returns the codes seen.
fn agree<S: ControlledSystem>(
    system: &S,
    compiled: &Compiled,
    init: &str,
    states: &[[f64; 3]],
    tolerance: f64,
) -> std::collections::BTreeSet<i32> {
    let (init_code, answers) = run(compiled, init, states);
    assert_eq!(init_code, 0);
    assert_eq!(answers.len(), states.len());
    let mut seen = std::collections::BTreeSet::new();
    for (xi, (code, u)) in states.iter().zip(answers) {
        seen.insert(code);
        match system.control(xi) {
            Ok(control) => {
                assert_eq!(code, 0, "at {xi:?} the Rust gives {control:?}");
                for (c, rust) in u.iter().zip([control.u1, control.u2]) {
                    assert!(
                        relative_eq!(*c, rust, max_relative = tolerance, epsilon = 1e-300),
                        "at {xi:?}: C {u:?}, Rust {control:?}"
                    );
                }
            }
            Err(error) => assert_eq!(
                code,
                control_code(&compiled.header, &error),
                "at {xi:?} the Rust answers {error}"
            ),
        }
    }
    seen
}

fn spec(file: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../polar/specs")
            .join(file),
    )
    .unwrap()
}

/// The body of `polar_controller! { … }` declaring `name` in the Rust file `path`.
fn declaration_in(path: &str, name: &str) -> String {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap();
    let start = text.find(&format!("pub struct {name} {{")).unwrap();
    let end = start + text[start..].find("\n}\n").unwrap();
    text[start..end].to_owned()
}

fn init_line(target: [f64; 3], gains: Gains, params: &[f64]) -> String {
    let params: Vec<String> = params.iter().map(|p| format!("{p:?}")).collect();
    format!(
        "{:?} {:?} {:?} {:?} {:?} {} {:?} {} {}",
        target[0],
        target[1],
        target[2],
        gains.k1,
        gains.k2,
        gains.m,
        gains.c,
        params.len(),
        params.join(" ")
    )
}

const GAINS: [Gains; 2] = [
    Gains::PAPER,
    Gains {
        k1: 1.7,
        k2: 0.6,
        m: 5,
        c: 2.5,
    },
];

#[test]
fn system_a_in_c_is_the_generated_rust() {
    let compiled = compile("a", &spec("system_a.polar"), "double");
    for (seed, gains) in GAINS.into_iter().enumerate() {
        let system = SystemA::new(TARGET, gains).unwrap();
        let seen = agree(
            &system,
            &compiled,
            &init_line(TARGET, gains, &[]),
            &states(TARGET, seed as u64),
            1e-13,
        );
        // the law, and the errors System A can give
        for what in ["NON_FINITE_STATE", "RHO_ALPHA_ZERO", "ALPHA_OUTSIDE_DOMAIN"] {
            assert!(
                seen.contains(&code(&compiled.header, what)),
                "no state gave {what}"
            );
        }
        assert!(seen.contains(&0));
        let (_, at_target) = run(&compiled, &init_line(TARGET, gains, &[]), &[TARGET]);
        assert_eq!(at_target, [(0, [0.0, 0.0])], "the law at the equilibrium");
    }
}

#[test]
fn system_b_in_c_is_the_generated_rust() {
    let compiled = compile("b", &spec("system_b.polar"), "double");
    for (seed, gains) in GAINS.into_iter().enumerate() {
        let system = SystemB::new(TARGET, gains).unwrap();
        let seen = agree(
            &system,
            &compiled,
            &init_line(TARGET, gains, &[]),
            &states(TARGET, 10 + seed as u64),
            1e-13,
        );
        for what in [
            "NON_FINITE_STATE",
            "RHO_ALPHA_ZERO",
            "BETA_OUTSIDE_OMEGA",
            "ALPHA_OUTSIDE_DOMAIN",
        ] {
            assert!(
                seen.contains(&code(&compiled.header, what)),
                "no state gave {what}"
            );
        }
    }
}

#[test]
fn a_system_with_parameters_takes_them_in_init() {
    let compiled = compile(
        "hopping",
        &declaration_in("../systems/src/robots/hopping.rs", "HoppingRobot"),
        "double",
    );
    let target = [0.5, 0.0, 0.0];
    for (seed, params) in [[1.0, 1.0, 0.5], [2.5, 0.3, 0.8]].into_iter().enumerate() {
        let [m, inertia, d] = params;
        let system =
            HoppingRobot::new(target, Gains::PAPER, HoppingRobotParams { m, inertia, d }).unwrap();
        let seen = agree(
            &system,
            &compiled,
            &init_line(target, Gains::PAPER, &params),
            &states(target, 20 + seed as u64),
            1e-13,
        );
        assert!(seen.contains(&0));
    }
}

#[test]
fn a_vanishing_partial_of_gamma_is_its_code() {
    // γ = (tan β − tan α)³: ∂γ/∂β = 0 on α = β (the gallery's broken A7, against the
    // interpreted law of the same declaration)
    let text = declaration_in("gallery/src/lib.rs", "BrokenA7");
    let compiled = compile("a7", &text, "double");
    let law = polar::declared::parse(&text, "BrokenA7").unwrap();
    let system = polar::declared::Declared::new(law, TARGET, Gains::PAPER).unwrap();
    // on α = β: (x2, x3) along g*2 = (1, ξ1)
    let mut states = states(TARGET, 30);
    states.extend((1..50).map(|k| {
        let xi1 = 0.1 * f64::from(k);
        [xi1, TARGET[1] + 0.5, TARGET[2] + 0.5 * xi1]
    }));
    let seen = agree(
        &system,
        &compiled,
        &init_line(TARGET, Gains::PAPER, &[]),
        &states,
        1e-11,
    );
    assert!(seen.contains(&code(&compiled.header, "GAMMA_DBETA_VANISHES")));
}

#[test]
fn the_float_twin_is_the_single_precision_rust() {
    for (name, file) in [("a32", "system_a.polar"), ("b32", "system_b.polar")] {
        let compiled = compile(name, &spec(file), "float");
        // states exact in float, so both sides start from the same numbers
        let states: Vec<[f64; 3]> = states(TARGET, 40)
            .into_iter()
            .map(|xi| xi.map(|v| f64::from(v as f32)))
            .collect();
        let init = init_line(TARGET, Gains::PAPER, &[]);
        let seen = if name == "a32" {
            agree(
                &SystemA32::new(TARGET, Gains::PAPER).unwrap(),
                &compiled,
                &init,
                &states,
                1e-6,
            )
        } else {
            agree(
                &SystemB32::new(TARGET, Gains::PAPER).unwrap(),
                &compiled,
                &init,
                &states,
                1e-6,
            )
        };
        assert!(seen.contains(&0) && seen.len() > 2);
    }
}

#[test]
fn init_refuses_what_new_refuses_with_the_same_reason() {
    let compiled = compile("a_init", &spec("system_a.polar"), "double");
    let compiled_b = compile("b_init", &spec("system_b.polar"), "double");
    let bad = |k1, k2, m, c| Gains { k1, k2, m, c };
    let cases = [
        (TARGET, bad(-1.0, 1.0, 3, 0.5)),
        (TARGET, bad(3.0, f64::NAN, 3, 0.5)),
        (TARGET, bad(3.0, 1.0, 3, f64::INFINITY)),
        (TARGET, bad(3.0, 1.0, 2, 0.5)),
        (TARGET, bad(3.0, 1.0, 0, 0.5)),
        ([f64::NAN, 2.0, 4.0], Gains::PAPER),
        ([3.0, 2.0, f64::INFINITY], Gains::PAPER),
        // System B: β0 = atan ξd1² = 0 is the end of Ω = (0, π/2)
        ([0.0, 2.0, 4.0], Gains::PAPER),
    ];
    for (target, gains) in cases {
        let line = init_line(target, gains, &[]);
        let (init_a, _) = run(&compiled, &line, &[]);
        let (init_b, _) = run(&compiled_b, &line, &[]);
        match SystemA::new(target, gains) {
            Ok(_) => assert_eq!(init_a, 0, "{line}"),
            Err(error) => assert_eq!(
                init_a,
                config_code(&compiled.header, &error),
                "{line}: {error}"
            ),
        }
        let error = SystemB::new(target, gains).expect_err("every case is refused by System B");
        assert_eq!(
            init_b,
            config_code(&compiled_b.header, &error),
            "{line}: {error}"
        );
    }
}
