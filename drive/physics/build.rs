//! The equivalence tests (tests/equivalence.rs) link the two FMU crates,
//! USMContact and USMStator, as dev-dependencies to compose their models
//! through the shell's Model trait; both export the same `fmi2*`/`fmi3*`
//! C symbols, which the tests never call. Whether the linker sees them
//! twice depends on how rustc partitions the crates into object files
//! (incremental debug builds happened to keep them apart; with
//! CARGO_INCREMENTAL=0 or optimised they collide), so the tests are linked
//! allowing a symbol defined twice: one definition is taken, unused.
fn main() {
    println!("cargo:rustc-link-arg-tests=-Wl,--allow-multiple-definition");
}
