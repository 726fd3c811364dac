//! Canonical construction: input ⇒ expected, and structural sharing.

use controller_symbolic::{Arena, ExprId, Func, Func2};

/// An arena with variables `x`, `y`, `z`.
fn setup() -> (Arena, ExprId, ExprId, ExprId) {
    let mut arena = Arena::new();
    let x = arena.var("x");
    let y = arena.var("y");
    let z = arena.var("z");
    (arena, x, y, z)
}

#[test]
fn like_terms_are_collected() {
    let (mut a, x, y, _) = setup();
    let two_x = a.scale(2.0, x);
    let three_x = a.scale(3.0, x);
    let sum = a.sum([two_x, y, three_x]);
    assert_eq!(a.print(sum), "5 * x + y");
}

#[test]
fn terms_cancel_to_zero() {
    let (mut a, x, y, _) = setup();
    let sum = a.add(x, y);
    let difference = a.sub(sum, x);
    assert_eq!(difference, y);
    let nothing = a.sub(sum, sum);
    assert_eq!(a.as_constant(nothing), Some(0.0));
}

#[test]
fn constants_fold() {
    let (mut a, x, _, _) = setup();
    let two = a.constant(2.0);
    let three = a.constant(3.0);
    let sum = a.sum([two, x, three]);
    assert_eq!(a.print(sum), "5 + x");
    let product = a.product([two, x, three]);
    assert_eq!(a.print(product), "6 * x");
    let power = a.pow(two, 10);
    assert_eq!(a.as_constant(power), Some(1024.0));
}

#[test]
fn like_factors_are_collected() {
    let (mut a, x, y, _) = setup();
    let x2 = a.pow(x, 2);
    let product = a.product([x, y, x2]);
    assert_eq!(a.print(product), "x^3 * y");
}

#[test]
fn a_factor_and_its_inverse_cancel() {
    let (mut a, x, y, _) = setup();
    let xy = a.mul(x, y);
    let quotient = a.div(xy, x);
    assert_eq!(quotient, y);
    let one = a.div(xy, xy);
    assert_eq!(a.as_constant(one), Some(1.0));
}

#[test]
fn neutral_and_absorbing_elements() {
    let (mut a, x, _, _) = setup();
    let zero = a.constant(0.0);
    let one = a.constant(1.0);
    assert_eq!(a.add(x, zero), x);
    assert_eq!(a.mul(x, one), x);
    assert_eq!(a.mul(x, zero), zero);
    assert_eq!(a.pow(x, 1), x);
    assert_eq!(a.pow(x, 0), one);
}

#[test]
fn double_negation_is_identity() {
    let (mut a, x, y, _) = setup();
    let sum = a.add(x, y);
    let once = a.neg(sum);
    let twice = a.neg(once);
    assert_eq!(twice, sum);
}

#[test]
fn a_constant_distributes_over_a_sum() {
    let (mut a, x, y, _) = setup();
    let sum = a.add(x, y);
    let scaled = a.scale(2.0, sum);
    let two_x = a.scale(2.0, x);
    let two_y = a.scale(2.0, y);
    assert_eq!(scaled, a.add(two_x, two_y));
}

#[test]
fn nested_sums_and_products_flatten() {
    let (mut a, x, y, z) = setup();
    let left = a.add(x, y);
    let left = a.add(left, z);
    let right = a.add(y, z);
    let right = a.add(x, right);
    assert_eq!(left, right);
    let left = a.mul(x, y);
    let left = a.mul(left, z);
    let right = a.mul(z, y);
    let right = a.mul(right, x);
    assert_eq!(left, right);
}

#[test]
fn powers_of_powers_and_of_products() {
    let (mut a, x, y, _) = setup();
    let x3 = a.pow(x, 3);
    assert_eq!(a.pow(x3, -2), a.pow(x, -6));
    let xy = a.mul(x, y);
    let squared = a.pow(xy, 2);
    let x2 = a.pow(x, 2);
    let y2 = a.pow(y, 2);
    assert_eq!(squared, a.mul(x2, y2));
}

#[test]
fn inverse_functions_cancel() {
    let (mut a, x, _, _) = setup();
    for (outer, inner) in [
        (Func::Tan, Func::Atan),
        (Func::Sin, Func::Asin),
        (Func::Cos, Func::Acos),
        (Func::Exp, Func::Ln),
        (Func::Ln, Func::Exp),
    ] {
        let inside = a.call(inner, x);
        assert_eq!(
            a.call(outer, inside),
            x,
            "{}({}(x))",
            outer.name(),
            inner.name()
        );
    }
}

#[test]
fn roots_and_absolute_values_of_powers() {
    let (mut a, x, _, _) = setup();
    let sqrt_x = a.call(Func::Sqrt, x);
    assert_eq!(a.pow(sqrt_x, 2), x);
    let x2 = a.pow(x, 2);
    let root = a.call(Func::Sqrt, x2);
    assert_eq!(root, a.call(Func::Abs, x));
    let abs_x = a.call(Func::Abs, x);
    assert_eq!(a.pow(abs_x, 4), a.pow(x, 4));
    assert_eq!(a.call(Func::Abs, abs_x), abs_x);
}

#[test]
fn even_functions_drop_a_negation() {
    let (mut a, x, _, _) = setup();
    let minus_x = a.neg(x);
    for f in [Func::Cos, Func::Sec, Func::Cosh, Func::Abs] {
        assert_eq!(a.call(f, minus_x), a.call(f, x), "{}", f.name());
    }
}

#[test]
fn functions_of_constants_fold() {
    let (mut a, _, _, _) = setup();
    let zero = a.constant(0.0);
    let one = a.constant(1.0);
    let cos0 = a.call(Func::Cos, zero);
    assert_eq!(a.as_constant(cos0), Some(1.0));
    let atan2 = a.call2(Func2::Atan2, one, one);
    assert_eq!(a.as_constant(atan2), Some(std::f64::consts::FRAC_PI_4));
    // ln 0 is not finite: it stays symbolic rather than becoming a non-finite constant
    let ln0 = a.call(Func::Ln, zero);
    assert_eq!(a.as_constant(ln0), None);
}

#[test]
fn integer_and_half_powf_become_powers() {
    let (mut a, x, _, _) = setup();
    let two = a.constant(2.0);
    let half = a.constant(0.5);
    assert_eq!(a.call2(Func2::Powf, x, two), a.pow(x, 2));
    assert_eq!(a.call2(Func2::Powf, x, half), a.call(Func::Sqrt, x));
}

#[test]
fn hypot_is_the_root_of_the_sum_of_squares() {
    let (mut a, x, y, _) = setup();
    let hypot = a.hypot(x, y);
    assert_eq!(a.print(hypot), "sqrt(x^2 + y^2)");
}

#[test]
fn building_the_same_expression_twice_yields_the_same_node() {
    let (mut a, x, y, _) = setup();
    let build = |a: &mut Arena| {
        let sin = a.call(Func::Sin, x);
        let product = a.mul(sin, y);
        let atan2 = a.call2(Func2::Atan2, y, x);
        let quotient = a.div(product, atan2);
        a.add(quotient, x)
    };
    let first = build(&mut a);
    let nodes = a.len();
    let second = build(&mut a);
    assert_eq!(first, second);
    assert_eq!(a.len(), nodes, "the second build allocated nodes");
}

#[test]
fn operand_order_does_not_matter() {
    let (mut a, x, y, z) = setup();
    let forward = a.sum([x, y, z]);
    let backward = a.sum([z, y, x]);
    assert_eq!(forward, backward);
    let forward = a.product([x, y, z]);
    let backward = a.product([z, x, y]);
    assert_eq!(forward, backward);
}

#[test]
fn overflowing_constants_fold_to_infinity_without_panicking() {
    let (mut a, x, _, _) = setup();
    let big = a.constant(1e308);
    let sum = a.add(big, big);
    assert_eq!(a.as_constant(sum), Some(f64::INFINITY));
    let huge = a.constant(1e300);
    let product = a.product([huge, huge, x]);
    assert_eq!(a.eval(product, &a.env(&[("x", 1.0)])), f64::INFINITY);
}

#[test]
fn exponents_beyond_i32_stay_exact() {
    let (mut a, x, _, _) = setup();
    let large = a.pow(x, i32::MAX);
    let squared = a.pow(large, 2);
    let env = a.env(&[("x", -1.0)]);
    assert_eq!(a.eval(squared, &env), 1.0);
    let x3 = a.pow(x, 3);
    let product = a.product([large, large, x3]);
    assert_eq!(a.eval(product, &env), -1.0);
}

#[test]
fn substitution_rebuilds_canonically() {
    let (mut a, x, y, z) = setup();
    // (x + y)² − y² with x := z − y becomes z² − y²
    let sum = a.add(x, y);
    let square = a.pow(sum, 2);
    let y2 = a.pow(y, 2);
    let expr = a.sub(square, y2);
    let z_minus_y = a.sub(z, y);
    let substituted = a.substitute(expr, a.as_var(x).unwrap(), z_minus_y);
    let z2 = a.pow(z, 2);
    assert_eq!(substituted, a.sub(z2, y2));
}

#[test]
fn simultaneous_substitution_swaps_variables() {
    let (mut a, x, y, _) = setup();
    let quotient = a.div(x, y);
    let (sx, sy) = (a.as_var(x).unwrap(), a.as_var(y).unwrap());
    let swapped = a.substitute_all(quotient, &[(sx, y), (sy, x)]);
    assert_eq!(swapped, a.div(y, x));
}

#[test]
fn a_select_with_equal_branches_or_a_constant_condition_is_its_branch() {
    let (mut a, x, y, z) = setup();
    assert_eq!(a.select(x, y, z, z), z);
    let one = a.constant(1.0);
    let two = a.constant(2.0);
    assert_eq!(a.select(one, two, x, y), x);
    assert_eq!(a.select(two, one, x, y), y);
}

#[test]
fn a_select_differentiates_branchwise() {
    let (mut a, x, y, _) = setup();
    let x2 = a.pow(x, 2);
    let x3 = a.pow(x, 3);
    let piecewise = a.select(x, y, x2, x3);
    let derivative = a.diff(piecewise, a.as_var(x).unwrap());
    let two_x = a.scale(2.0, x);
    let three_x2 = a.scale(3.0, x2);
    assert_eq!(derivative, a.select(x, y, two_x, three_x2));
}

#[test]
fn a_product_that_simplifies_a_base_is_collected_again() {
    let (mut a, x, y, _) = setup();
    // √x · √x = x, so √x · √x · x⁻¹ is 1, and √(2y)² · x is the plain 2xy
    let sqrt_x = a.call(Func::Sqrt, x);
    let inverse = a.pow(x, -1);
    let one = a.product([sqrt_x, sqrt_x, inverse]);
    assert_eq!(a.as_constant(one), Some(1.0));
    let two_y = a.scale(2.0, y);
    let root = a.call(Func::Sqrt, two_y);
    let product = a.product([root, root, x]);
    let xy = a.mul(x, y);
    assert_eq!(product, a.scale(2.0, xy));
}

#[test]
fn factoring_takes_a_shared_factor_out_and_collects_what_is_left() {
    let mut arena = Arena::new();
    let (q, x) = (arena.var("q"), arena.var("x"));
    // t = −2 − q/2 is flattened into the sum t + t·(8 + 2q) + 4q·t = t·(9 + 6q)
    let minus_two = arena.constant(-2.0);
    let half_q = arena.scale(-0.5, q);
    let t = arena.add(minus_two, half_q);
    let eight = arena.constant(8.0);
    let two_q = arena.scale(2.0, q);
    let inner = arena.add(eight, two_q);
    let second = arena.mul(t, inner);
    let four_q = arena.scale(4.0, q);
    let third = arena.mul(four_q, t);
    let sum = arena.sum([t, second, third]);
    let nine = arena.constant(9.0);
    let six_q = arena.scale(6.0, q);
    let nine_six_q = arena.add(nine, six_q);
    let expected = arena.mul(t, nine_six_q);
    assert_eq!(
        arena.factor_sums(&[sum]),
        vec![expected],
        "{}",
        arena.print(sum)
    );
    // x·t + x has x shared: x·(1 + t); a sum with nothing shared stays
    let xt = arena.mul(x, t);
    let shared = arena.add(xt, x);
    let one = arena.constant(1.0);
    let one_t = arena.add(one, t);
    let expected = arena.mul(x, one_t);
    let plain = arena.add(x, q);
    assert_eq!(arena.factor_sums(&[shared, plain]), vec![expected, plain]);
}
