//! Expansion snapshots: the code generated for the paper's systems, as declared in the
//! `systems` crate, parses and is committed, so any change to emission shows in review
//! (`cargo insta review`, or `INSTA_UPDATE=always` to accept).

use proc_macro2::TokenStream;
use quote::ToTokens;

/// The body of the `polar_controller!` invocation in `systems/src/lib.rs` that declares
/// `name`.
fn declaration(name: &str) -> TokenStream {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../systems/src/lib.rs");
    let source = std::fs::read_to_string(path).expect("the systems crate");
    let file = syn::parse_file(&source).expect("systems/src/lib.rs parses");
    file.items
        .into_iter()
        .filter_map(|item| match item {
            syn::Item::Macro(item) if item.mac.path.is_ident("polar_controller") => {
                Some(item.mac.tokens)
            }
            _ => None,
        })
        .find(|tokens| tokens.to_string().contains(&format!("struct {name}")))
        .unwrap_or_else(|| panic!("no declaration of {name}"))
}

fn expand(name: &str) -> syn::File {
    let expanded = controller_codegen::polar_controller(declaration(name));
    syn::parse2(expanded).expect("the expansion parses as Rust items")
}

#[test]
fn system_a_expansion() {
    insta::assert_snapshot!("system_a", prettyplease::unparse(&expand("SystemA")));
}

#[test]
fn system_b_expansion() {
    insta::assert_snapshot!("system_b", prettyplease::unparse(&expand("SystemB")));
}

#[test]
fn system_b_expansion_parses_and_has_no_errors() {
    let file = expand("SystemB");
    let text = file.to_token_stream().to_string();
    assert!(!text.contains("compile_error"), "{text}");
    assert!(
        file.items.len() >= 3,
        "a struct, its methods and the trait impl"
    );
}

#[test]
fn operation_counts_are_documented_and_no_larger_than_sympys() {
    // SymPy 1.14's cse() + count_ops of the same laws: `python3 tests/sympy/op_counts.py`
    for (name, sympy) in [("SystemA", 70), ("SystemB", 87)] {
        let text = expand(name).to_token_stream().to_string();
        let line = text
            .split("what its checks test) in ")
            .nth(1)
            .expect("the count in the docs");
        let total =
            |part: &str| -> usize { part.split_whitespace().next().unwrap().parse().unwrap() };
        let per_call = total(line);
        let once = total(line.split("after ").nth(1).expect("the count of `new`"));
        println!("{name}: {per_call} ops per call + {once} once, SymPy {sympy}");
        assert!(per_call + once <= sympy, "{name}: {line}");
    }
}
