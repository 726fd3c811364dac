//! Emission: shared nodes bound once, math through the chosen path, counts that match the
//! code, and code that means what the DAG means.

use controller_symbolic::{emit, parse_expr, Arena, Emitted, ExprId, Func, MathPath, Scope};
use proc_macro2::{TokenStream, TokenTree};
use quote::quote;

/// `sin(x + y) · cos(x + y) + (x + y)² + 1 / (x + y)`: the sum `x + y` is used four times.
fn repeated_sum(arena: &mut Arena) -> (ExprId, ExprId) {
    let x = arena.var("x");
    let y = arena.var("y");
    let sum = arena.add(x, y);
    let sin = arena.call(Func::Sin, sum);
    let cos = arena.call(Func::Cos, sum);
    let product = arena.mul(sin, cos);
    let square = arena.pow(sum, 2);
    let inverse = arena.pow(sum, -1);
    (arena.sum([product, square, inverse]), sum)
}

fn code(emitted: &Emitted) -> String {
    emitted.block().to_string()
}

#[test]
fn a_repeated_subterm_is_bound_exactly_once() {
    let mut arena = Arena::new();
    let (root, _) = repeated_sum(&mut arena);
    let emitted = emit(&arena, &[root], &MathPath::default());
    let text = code(&emitted);
    assert_eq!(text.matches("x + y").count(), 1, "{text}");
    assert_eq!(emitted.bindings.len(), 1, "{text}");
    assert!(
        emitted.bindings[0]
            .to_string()
            .starts_with("let t0 : f64 = x + y"),
        "{text}"
    );
}

#[test]
fn the_listing_shows_the_same_binding() {
    let mut arena = Arena::new();
    let (root, _) = repeated_sum(&mut arena);
    let listing = arena.print_listing(&[("f", root)]);
    assert_eq!(
        listing,
        "t0 = x + y\nf = sin(t0) * cos(t0) + t0^2 + 1 / t0\n"
    );
}

#[test]
fn several_roots_share_their_bindings() {
    let mut arena = Arena::new();
    let (first, sum) = repeated_sum(&mut arena);
    let sin = arena.call(Func::Sin, sum);
    let second = arena.scale(3.0, sin);
    let emitted = emit(&arena, &[first, second], &MathPath::default());
    let text = code(&emitted);
    assert_eq!(text.matches("x + y").count(), 1, "{text}");
    assert_eq!(text.matches("sin").count(), 1, "{text}");
    assert_eq!(emitted.outputs.len(), 2);
}

#[test]
fn a_root_used_by_another_root_is_bound() {
    let mut arena = Arena::new();
    let x = arena.var("x");
    let inner = arena.call(Func::Exp, x);
    let outer = arena.call(Func::Sin, inner);
    let emitted = emit(&arena, &[inner, outer], &MathPath::default());
    assert_eq!(emitted.bindings.len(), 1);
    assert_eq!(emitted.outputs[0].to_string(), "t0");
}

#[test]
fn math_calls_go_through_the_chosen_path() {
    let mut arena = Arena::new();
    let (root, _) = repeated_sum(&mut arena);
    let emitted = emit(&arena, &[root], &MathPath(quote!(::my_libm)));
    let text = code(&emitted);
    assert!(text.contains(":: my_libm :: sin ("), "{text}");
    assert!(text.contains(":: my_libm :: cos ("), "{text}");
    assert!(!text.contains(". sin"), "{text}");
}

#[test]
fn emitted_code_parses_as_a_block() {
    let mut arena = Arena::new();
    let (root, _) = repeated_sum(&mut arena);
    let emitted = emit(&arena, &[root, root], &MathPath::default());
    let block: syn::Block = syn::parse2(emitted.block()).expect("emitted code parses");
    // `x + y` and the root (returned twice) are bound; then the tuple of outputs
    assert_eq!(block.stmts.len(), 3);
}

/// Operators and calls counted directly in a token stream.
fn count_tokens(tokens: TokenStream, path_head: &str, counts: &mut [usize; 4]) {
    for tree in tokens {
        match tree {
            TokenTree::Group(group) => count_tokens(group.stream(), path_head, counts),
            TokenTree::Punct(p) if p.as_char() == '+' || p.as_char() == '-' => counts[0] += 1,
            TokenTree::Punct(p) if p.as_char() == '*' => counts[1] += 1,
            TokenTree::Punct(p) if p.as_char() == '/' => counts[2] += 1,
            TokenTree::Ident(i) if i == path_head => counts[3] += 1,
            _ => {}
        }
    }
}

#[test]
fn the_operation_count_is_that_of_the_emitted_tokens() {
    let mut arena = Arena::new();
    let (first, sum) = repeated_sum(&mut arena);
    let x = arena.var("x");
    let x5 = arena.pow(x, 5);
    let minus = arena.neg(x5);
    let tan = arena.call(Func::Cot, sum);
    let second = arena.div(minus, tan);
    let emitted = emit(&arena, &[first, second], &MathPath(quote!(m)));
    let mut counts = [0; 4];
    count_tokens(emitted.block(), "m", &mut counts);
    let c = emitted.count;
    assert_eq!(
        [c.add + c.neg, c.mul, c.div, c.calls],
        counts,
        "{}",
        code(&emitted)
    );
}

/// Parses emitted code back (math through `f64::…`) and evaluates it with the engine.
fn evaluate_emitted(emitted: &Emitted, names: &[&str], point: &[f64]) -> Vec<f64> {
    let mut arena = Arena::new();
    let mut scope = Scope::variables(&mut arena, names);
    for binding in &emitted.bindings {
        let syn::Stmt::Local(local) = syn::parse2(binding.clone()).expect("a let statement") else {
            panic!("not a let: {binding}");
        };
        let syn::Pat::Type(typed) = &local.pat else {
            panic!("untyped let: {binding}")
        };
        let syn::Pat::Ident(name) = &*typed.pat else {
            panic!("let of a pattern: {binding}")
        };
        let init = &local.init.as_ref().expect("an initialiser").expr;
        let value = parse_expr(&mut arena, &scope, init).expect("emitted code parses back");
        scope.bind(name.ident.to_string(), value);
    }
    let env: Vec<f64> = names.iter().map(|_| 0.0).collect();
    let mut env = env;
    for (name, &value) in names.iter().zip(point) {
        env[arena.find_symbol(name).unwrap().index()] = value;
    }
    emitted
        .outputs
        .iter()
        .map(|output| {
            let expr: syn::Expr = syn::parse2(output.clone()).expect("an output expression");
            let id = parse_expr(&mut arena, &scope, &expr).expect("output parses back");
            arena.eval(id, &env)
        })
        .collect()
}

#[test]
fn emitted_code_computes_what_the_dag_computes() {
    let mut arena = Arena::new();
    let (first, sum) = repeated_sum(&mut arena);
    let x = arena.var("x");
    let y = arena.var("y");
    let x4 = arena.pow(x, -4);
    let atan = arena.call(Func::Atan, y);
    let minus = arena.neg(atan);
    let cot = arena.call(Func::Cot, sum);
    let quotient = arena.div(minus, cot);
    let difference = arena.sub(x4, quotient);
    let nested = arena.sub(difference, first);
    let roots = [first, nested, difference];
    let emitted = emit(&arena, &roots, &MathPath(quote!(f64)));
    for point in [[0.3, 0.4], [1.5, -0.2], [-0.7, 2.0]] {
        let direct: Vec<f64> = roots.iter().map(|&r| arena.eval(r, &point)).collect();
        let via_code = evaluate_emitted(&emitted, &["x", "y"], &point);
        for (a, b) in direct.iter().zip(&via_code) {
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(1.0),
                "{a} vs {b}: {}",
                code(&emitted)
            );
        }
    }
}
