//! modelDescription.xml is the single source of truth for USMDrive's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the stator's one mapping
//! onto its physics that USMStator declares alike (the per-phase family
//! m1 … R_L2 as `Parameters::phase() -> [PhaseParams; 2]`, the waveform
//! selector as the physics' `Waveform`, both re-exported by
//! `usm_drive_physics`) and the formulation selector as
//! the drive's `Formulation`.
fn main() {
    fmi2_codegen::Build::new("modelDescription.xml")
        .family("phase", "usm_drive_physics::PhaseParams")
        .selector("waveform", "usm_drive_physics::Waveform")
        .selector("formulation", "usm_drive_physics::Formulation")
        .run();
}
