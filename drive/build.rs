//! modelDescription.xml is the single source of truth for USMDrive's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it).
fn main() {
    fmi2_codegen::build("modelDescription.xml");
}
