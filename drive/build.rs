//! modelDescription.xml is the single source of truth for USMDrive's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the stator's one mapping
//! onto its physics that USMStator declares alike (the per-phase family
//! m1 … R_L2 as `Parameters::phase() -> [PhaseParams; 2]`, the waveform
//! selector as the physics' `Waveform`, both re-exported by
//! `usm_drive_physics`), the formulation selector as the drive's
//! `Formulation`, and the contact's, the rotor's and the inputs' records
//! (USMContact's parameters and the drive's inputs by their names).
const CONTACT: [&str; 6] = ["n", "a", "cN_k", "R_w", "mu", "v_lock"];
/// Every input but k_drift, which drifts the stator's parameters.
const INPUTS: [&str; 6] = ["V_dc", "f_s", "phase_shift", "F_N", "M_L", "V_ratio2"];

fn main() {
    fmi2_codegen::Build::new("modelDescription.xml")
        .family("phase", "usm_drive_physics::PhaseParams")
        .selector("waveform", "usm_drive_physics::Waveform")
        .selector("formulation", "usm_drive_physics::Formulation")
        .record("contact", "usm_drive_physics::ContactParams", &CONTACT)
        .record(
            "rotor",
            "usm_drive_physics::RotorParams",
            &["m_R", "d_Z", "J"],
        )
        .record("physics", "usm_drive_physics::Inputs", &INPUTS)
        .run();
}
