//! modelDescription.xml is the single source of truth for USMStator's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the stator's one mapping
//! onto its physics that USMDrive shares: the per-phase family m1 … R_L2 as
//! `Parameters::phase() -> [PhaseParams; 2]` and the waveform selector as
//! the physics' `Waveform` (then `StatorParams::drifted` adds k_drift); and
//! the inverter's inputs as the physics' `Drive`; the computed outputs and
//! locals as the fields of the physics' `Outputs` (but P_loss, a sum, the
//! sensor's voltages, gain times w1, and φ_i1, φ_i2, each `Outputs::phi_i`
//! of its kept ratio, an `atan2` taken only when read); and the union state
//! vector's maps onto either formulation's physics state vector (`INST`,
//! `ENV`, `Formulation::state_map`), in the order of
//! `usm_stator_physics::instantaneous` and `::envelope`; the losses'
//! integrals as rules that a restored state must keep (they only grow).
fn main() {
    fmi2_codegen::Build::new("modelDescription.xml")
        .family("phase", "usm_stator_physics::PhaseParams")
        .selector("waveform", "usm_stator_physics::Waveform")
        .record(
            "drive",
            "usm_stator_physics::Drive",
            &["f_s", "V_dc", "phase_shift", "V_ratio2"],
        )
        .computed_record(
            "of_outputs",
            "usm_stator_physics::outputs::Outputs",
            &["P_loss", "u_sensor", "u_sensor_hat", "phi_i1", "phi_i2"],
        )
        .state_map(
            "formulation",
            "instantaneous",
            "INST",
            &[
                "inst_i1",
                "inst_uC1",
                "inst_w1",
                "inst_w1_dot", // phase 1: i, u_C, w, ẇ
                "inst_i2",
                "inst_uC2",
                "inst_w2",
                "inst_w2_dot", // phase 2
                "theta",
            ],
        )
        .state_map(
            "formulation",
            "envelope",
            "ENV",
            &[
                "env_q1_s", "env_q1_c", "env_w1_s", "env_w1_c", // phase 1: Q_s, Q_c, W_s, W_c
                "env_q2_s", "env_q2_c", "env_w2_s", "env_w2_c", // phase 2
                "theta",
            ],
        )
        .grows(&["E_copper", "E_dielectric", "E_damping"])
        // The description's integrals in the order of the physics' ledger
        // (`usm_stator_physics::ledger::Energies`), else the build fails.
        .integrals_in_order(&[
            "E_in",
            "E_copper",
            "E_dielectric",
            "E_damping",
            "E_contact",
            "E_contact_envelope",
            "E_retune",
        ])
        .run();
}
