//! Exports System A and B from polar/specs as C (as `polar export --lang c` does) and
//! compiles them with the harness's C side into a static library.

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let specs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../polar/specs");
    let mut build = cc::Build::new();
    for file in ["system_a.polar", "system_b.polar"] {
        let path = specs.join(file);
        println!("cargo:rerun-if-changed={}", path.display());
        let text = std::fs::read_to_string(&path).expect("the declaration is readable");
        let tokens: proc_macro2::TokenStream = text.parse().expect("the declaration lexes");
        let export = controller_codegen::export_c(tokens).expect("the declaration is valid");
        let source = out.join(format!("{}.c", export.stem));
        std::fs::write(out.join(format!("{}.h", export.stem)), &export.header).unwrap();
        std::fs::write(&source, &export.source).unwrap();
        build.file(source);
    }
    println!("cargo:rerun-if-changed=c/harness.c");
    build
        .file("c/harness.c")
        .include(&out)
        .flag("-std=c99")
        .warnings_into_errors(true)
        .compile("exported");
}
