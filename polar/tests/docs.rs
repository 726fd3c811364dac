//! The documents' command blocks run: every `console` block of the README and docs/*.md
//! is a transcript — `$ polar …` lines, their output with `...` (lines) and `[..]` (within
//! a line) elided, `? N` for an exit code other than 0 — run from the workspace's root,
//! as a reader runs them, against this build's `polar`, its output compared.

#[test]
fn the_documents_command_blocks_run_as_shown() {
    // the only test of this binary: its working directory is its own to set
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::env::set_current_dir(&root).expect("the workspace root");
    trycmd::TestCases::new()
        .register_bin(
            "polar",
            std::path::PathBuf::from(env!("CARGO_BIN_EXE_polar")),
        )
        .case("README.md")
        .case("docs/*.md");
}
