//! Generated code `include!`d, as `tvdyn generate`'s output is in a user's crate (a `build.rs`, or a file
//! checked in), compiles under the user's lints: `#![deny(warnings)]` here, where rustc's lints apply to
//! every line (a derive's macro spans hide them, so `robots/`' `#![deny(warnings)]` does not show it). The
//! KUKA iiwa 14 stands for the arms whose bundles fill their result in place; its values are the
//! evaluator's.
#![deny(warnings)]

mod generated {
    include!(concat!(env!("OUT_DIR"), "/included_code.rs"));
}

#[test]
fn included_code_compiles_without_warnings_and_evaluates_as_derived() {
    tvdyn_tests::evaluation::compare(
        &generated::Iiwa14,
        "tests/fixtures/reference/iiwa14.urdf",
        0x1ce,
        4,
    );
}
