//! Workspace-level tests of the toolkit: the paper's closed forms against generated code,
//! reproduction of its experiments, and compile-fail cases of the macro. The tests are in
//! `tests/`; this library is empty.
