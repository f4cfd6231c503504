//! modelDescription.xml is the single source of truth for USMStator's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the stator's one mapping
//! onto its physics that USMDrive shares: the per-phase family m1 … R_L2 as
//! `Parameters::phase() -> [PhaseParams; 2]` and the waveform selector as
//! the physics' `Waveform` (then `StatorParams::drifted` adds k_drift); and
//! the inverter's inputs as the physics' `Drive`.
fn main() {
    fmi2_codegen::Build::new("modelDescription.xml")
        .family("phase", "usm_stator_physics::PhaseParams")
        .selector("waveform", "usm_stator_physics::Waveform")
        .record(
            "drive",
            "usm_stator_physics::Drive",
            &["f_s", "V_dc", "phase_shift", "V_ratio2"],
        )
        .run();
}
