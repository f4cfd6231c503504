//! modelDescription.xml is the single source of truth for USMDrive's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the stator's one mapping
//! onto its physics that USMStator declares alike (the per-phase family
//! m1 … R_L2 as `Parameters::phase() -> [PhaseParams; 2]`, the waveform
//! selector as the physics' `Waveform`, both re-exported by
//! `usm_drive_physics`), the formulation selector as the drive's
//! `Formulation`, the contact's, the rotor's and the inputs' records
//! (USMContact's parameters and the drive's inputs by their names), and the
//! union state vector's maps onto either formulation's 13 physics states
//! (`INSTANTANEOUS`, `ENVELOPE`), in `usm_drive_physics::state`'s order.
const CONTACT: [&str; 6] = ["n", "a", "cN_k", "R_w", "mu", "v_lock"];
/// Every input but k_drift, which drifts the stator's parameters.
const INPUTS: [&str; 6] = ["V_dc", "f_s", "phase_shift", "F_N", "M_L", "V_ratio2"];
/// The physics' state order: the stator's 8 (per phase i_L, u_C, w, ẇ or
/// Q_s, Q_c, W_s, W_c), then θ and the rotor's w_R, ẇ_R, ω_R, φ_R.
const INSTANTANEOUS: [&str; 13] = [
    "inst_i1",
    "inst_uC1",
    "inst_w1",
    "inst_w1_dot",
    "inst_i2",
    "inst_uC2",
    "inst_w2",
    "inst_w2_dot",
    "theta",
    "w_R",
    "w_R_dot",
    "omega_R",
    "phi_R",
];
const ENVELOPE: [&str; 13] = [
    "env_q1_s", "env_q1_c", "env_w1_s", "env_w1_c", "env_q2_s", "env_q2_c", "env_w2_s", "env_w2_c",
    "theta", "w_R", "w_R_dot", "omega_R", "phi_R",
];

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
        .state_map(
            "formulation",
            "instantaneous",
            "INSTANTANEOUS",
            &INSTANTANEOUS,
        )
        .state_map("formulation", "envelope", "ENVELOPE", &ENVELOPE)
        .run();
}
