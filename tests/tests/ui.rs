//! Compile-fail cases of `polar_controller!`: one mistake per file, each message reviewed.
#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*.rs");
}
