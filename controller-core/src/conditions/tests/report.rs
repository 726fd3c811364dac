//! How numbers and samples print in messages.

use crate::conditions::report::{At, Num};

#[test]
fn numbers_print_with_six_significant_digits() {
    let printed: Vec<String> = [
        1.0,
        2f64.sqrt(),
        0.0,
        1e-13,
        -2.5,
        123_456.7,
        1.5e7,
        f64::NAN,
    ]
    .iter()
    .map(|&x| Num(x).to_string())
    .collect();
    assert_eq!(
        printed,
        ["1", "1.41421", "0", "1e-13", "-2.5", "123457", "1.5e7", "NaN"]
    );
    assert_eq!(At::Xi([1.0, 2.5, 4.5]).to_string(), "ξ = [1, 2.5, 4.5]");
}
