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
//! (`INSTANTANEOUS`, `ENVELOPE`), in `usm_drive_physics::state`'s order;
//! the outputs as the fields of the physics' `Outputs`, the powers its
//! array by ledger term (the integrals' index, in the ledger's order); and
//! the rules of the parameters and losses the shell checks
//! (`fmi2_shell::rules`).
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

/// Why formulation 1 cannot take the compliant law (USMContact refuses
/// excitation 2 with contact_law 2 alike; its instantaneous contact is the
/// rigid law's).
const COMPLIANT: &str = "the layer's deflection depends on the contact's history over the carrier period, which formulation = 1's modal motion (as USMContact's excitation = 2) does not give; use formulation = 2 or contact_law = 1 (rigid)";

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
        .computed_record_with(
            "of_outputs",
            "usm_drive_physics::Outputs",
            &[("P_friction", "p_friction()")],
            &["E_stored", "u_sensor", "u_sensor_hat"],
        )
        .integral_rates("of_outputs", "powers")
        .requires(
            ("contact_law", "compliant"),
            ("formulation", "envelope"),
            COMPLIANT,
        )
        .grows(&["E_copper", "E_dielectric", "E_damping", "E_axial_damping"])
        .unstepped_in_co_simulation("formulation")
        .run();
}
