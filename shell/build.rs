//! The variable table of the shell's test model, Dahlquist's equation
//! (tests/dahlquist/modelDescription.xml), generated through fmi2_codegen as
//! a model crate's build.rs generates its own: the shell's integration tests
//! include `$OUT_DIR/variables.rs`. The library itself does not use it.
fn main() {
    fmi2_codegen::build("tests/dahlquist/modelDescription.xml");
}
