//! Every parse error: its message, and its span at the offending token.

use controller_symbolic::{parse_expr, Arena, Scope};

/// One reported error: message, line (from 1) and column (from 0) of its first token.
type Reported = (String, usize, usize);

/// The errors parsing `source` reports, with the variables `names` in scope.
fn errors_in_scope(source: &str, names: &[&str]) -> Vec<Reported> {
    let mut arena = Arena::new();
    let scope = Scope::variables(&mut arena, names);
    let expr: syn::Expr =
        syn::parse_str(source).unwrap_or_else(|error| panic!("`{source}`: {error}"));
    let Err(error) = parse_expr(&mut arena, &scope, &expr) else {
        panic!("`{source}` parsed without error");
    };
    let located = |error: syn::Error| {
        let start = error.span().start();
        (error.to_string(), start.line, start.column)
    };
    error.into_iter().map(located).collect()
}

/// The errors parsing `source` reports, with `x`, `y` and `z` in scope.
fn errors(source: &str) -> Vec<Reported> {
    errors_in_scope(source, &["x", "y", "z"])
}

/// The one error parsing `source` reports, with `x`, `y` and `z` in scope.
fn error(source: &str) -> Reported {
    match errors(source).as_slice() {
        [one] => one.clone(),
        many => panic!("`{source}`: expected one error, found {many:?}"),
    }
}

/// `(message, 1, column)`, for an error on the first line.
fn at(message: &str, column: usize) -> Reported {
    (message.to_owned(), 1, column)
}

#[test]
fn unknown_symbol_lists_the_scope() {
    let found = errors_in_scope("alpha + foo * beta", &["beta", "alpha"]);
    assert_eq!(
        found,
        [at(
            "unknown symbol `foo`; expected one of `alpha`, `beta`",
            8
        )]
    );
}

#[test]
fn unknown_symbol_with_one_name_in_scope() {
    let found = errors_in_scope("x + foo", &["x"]);
    assert_eq!(found, [at("unknown symbol `foo`; expected `x`", 4)]);
}

#[test]
fn unknown_symbol_in_an_empty_scope() {
    assert_eq!(
        errors_in_scope("1.0 + foo", &[]),
        [at("unknown symbol `foo`", 6)]
    );
}

#[test]
fn unknown_symbol_on_a_later_line() {
    let found = error("x +\n    2.0 * foo");
    assert_eq!(
        found,
        (
            "unknown symbol `foo`; expected one of `x`, `y`, `z`".to_owned(),
            2,
            10
        )
    );
}

#[test]
fn non_number_literals() {
    let cases = [
        ("x + \"s\"", "a string literal"),
        ("x + 'c'", "a character literal"),
        ("x + true", "a boolean literal"),
        ("x + b'c'", "a byte literal"),
        ("x + b\"s\"", "a byte string literal"),
    ];
    for (source, kind) in cases {
        assert_eq!(
            error(source),
            at(&format!("expected a number, found {kind}"), 4),
            "`{source}`"
        );
    }
}

#[test]
fn unsupported_literal_suffix() {
    let message = "unsupported literal suffix `u8`; expected `f64`, `f32` or none";
    assert_eq!(error("x * 2u8"), at(message, 4));
}

#[test]
fn number_out_of_range() {
    assert_eq!(
        error("x * 1e400"),
        at("number literal out of range for `f64`", 4)
    );
}

#[test]
fn unsupported_function_lists_the_supported_ones() {
    let message =
        "unsupported function `foo`; supported: `sin`, `cos`, `tan`, `cot`, `sec`, `csc`, \
                   `asin`, `acos`, `atan`, `sinh`, `cosh`, `tanh`, `asinh`, `acosh`, `atanh`, \
                   `exp`, `ln`, `log2`, `log10`, `sqrt`, `cbrt`, `abs`, `signum`, `atan2`, `powf`, \
                   `powi`, `hypot`, `recip`, `mul_add`, `exp2`";
    assert_eq!(error("x + foo(y)"), at(message, 4));
}

#[test]
fn unsupported_method_is_spanned_at_the_method_name() {
    let (message, line, column) = error("x * y.sin().foo()");
    assert!(
        message.starts_with("unsupported function `foo`; supported: `sin`"),
        "{message}"
    );
    assert_eq!((line, column), (1, 12));
}

#[test]
fn unsupported_function_path() {
    let (message, line, column) = error("x + std::foo::sin(y)");
    assert!(
        message.starts_with("unsupported function `std::foo::sin`; supported:"),
        "{message}"
    );
    assert_eq!((line, column), (1, 4));
}

#[test]
fn wrong_arity_in_free_form() {
    assert_eq!(
        error("1.0 + atan2(y)"),
        at("`atan2` takes 2 arguments, found 1", 6)
    );
    assert_eq!(
        error("x + f64::sin(y, z)"),
        at("`sin` takes 1 argument, found 2", 4)
    );
}

#[test]
fn wrong_arity_in_method_form_counts_the_receiver() {
    assert_eq!(
        error("x + y.atan2()"),
        at("`atan2` takes 2 arguments, found 1", 6)
    );
    assert_eq!(
        error("x + y.sin(z)"),
        at("`sin` takes 1 argument, found 2", 6)
    );
    assert_eq!(
        error("x.mul_add(y)"),
        at("`mul_add` takes 3 arguments, found 2", 2)
    );
}

#[test]
fn powi_needs_an_integer_literal_exponent() {
    let message = "`powi` takes an integer literal exponent";
    assert_eq!(error("x + y.powi(z)"), at(message, 11));
    assert_eq!(error("x + y.powi(2.0)"), at(message, 11));
    assert_eq!(error("x + powi(y, 1 + 1)"), at(message, 12));
}

#[test]
fn powi_exponent_out_of_range() {
    assert_eq!(
        error("x * y.powi(-3000000000)"),
        at("`powi` exponent out of range for `i32`", 11)
    );
}

#[test]
fn unsupported_binary_operators() {
    let cases = [
        ("x + y % 2.0", "%", 6),
        ("x == y", "==", 2),
        ("x < y", "<", 2),
        ("x && y", "&&", 2),
        ("x || y", "||", 2),
        ("x & y", "&", 2),
        ("x | y", "|", 2),
        ("x << 2", "<<", 2),
        ("x += 1.0", "+=", 2),
    ];
    for (source, operator, column) in cases {
        assert_eq!(
            error(source),
            at(&format!("unsupported operator `{operator}`"), column),
            "`{source}`"
        );
    }
}

#[test]
fn unsupported_unary_operators() {
    assert_eq!(error("x + !y"), at("unsupported operator `!`", 4));
    assert_eq!(error("x + *y"), at("unsupported operator `*`", 4));
}

#[test]
fn caret_is_not_a_power() {
    let message = "`^` is bitwise xor in Rust; write `x.powi(n)` for a power";
    assert_eq!(error("2.0 * x ^ 2"), at(message, 8));
}

#[test]
fn division_by_zero() {
    assert_eq!(error("x / 0.0 + y"), at("division by zero", 4));
    assert_eq!(error("y + x / (1 - 1)"), at("division by zero", 8));
    assert_eq!(error("x + 0.0.recip()"), at("division by zero", 4));
    assert_eq!(error("x + (0).powi(-2)"), at("division by zero", 4));
}

#[test]
fn unsupported_expressions() {
    let message =
        "unsupported expression; expected numbers, symbols, arithmetic and function calls";
    for source in [
        "x + if y { 1 } else { 2 }",
        "x + v[0]",
        "x + { y }",
        "x + y.0",
        "x + <f64>::PI",
    ] {
        assert_eq!(error(source), at(message, 4), "`{source}`");
    }
}

#[test]
fn unsupported_cast() {
    assert_eq!(
        error("y + x as i32"),
        at("unsupported cast to `i32`; expected `f64`", 9)
    );
}

#[test]
fn unknown_constant_is_spanned_at_its_name() {
    let found = error("x + std::f64::consts::FOO");
    assert_eq!(
        found,
        at("unknown constant `FOO` in `std::f64::consts`", 22)
    );
}

#[test]
fn unsupported_path() {
    let message = "unsupported path `a::b`; expected a symbol or a constant of `std::f64::consts`";
    assert_eq!(error("x + a::b"), at(message, 4));
}

#[test]
fn generic_arguments_on_a_method() {
    assert_eq!(
        error("x.sin::<f64>()"),
        at("unexpected generic arguments", 5)
    );
}

#[test]
fn every_mistake_is_reported() {
    let found = errors("foo * x % 2.0 + y.powi(z)");
    let expected = [
        at("unknown symbol `foo`; expected one of `x`, `y`, `z`", 0),
        at("unsupported operator `%`", 8),
        at("`powi` takes an integer literal exponent", 23),
    ];
    assert_eq!(found, expected);
}

#[test]
fn arguments_of_a_rejected_call_are_still_checked() {
    let found = errors("atan2(foo)");
    let expected = [
        at("`atan2` takes 2 arguments, found 1", 0),
        at("unknown symbol `foo`; expected one of `x`, `y`, `z`", 6),
    ];
    assert_eq!(found, expected);
}

#[test]
fn a_mistake_does_not_cascade() {
    let found = errors("1.0 / foo + (x / bar).recip()");
    let names: Vec<&str> = found.iter().map(|(message, _, _)| &message[..20]).collect();
    assert_eq!(names, ["unknown symbol `foo`", "unknown symbol `bar`"]);
}
