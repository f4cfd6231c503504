//! modelDescription.xml is the single source of truth for the FMU's
//! variables: fmi2_codegen parses and checks it and generates the variable
//! table (`src/model/vars.rs` includes it), with the mappings onto the
//! contact's physics: the contact's, the rotor's and the compliant layer's
//! parameters (`Parameters::contact()`, `::rotor()`, `::layer()`), the wave
//! and the modal motion of the inputs (`Inputs::sinusoidal()`, `::modal()`)
//! and the physics' drive of them all (`Inputs::drive()`),
//! and the contact mode and the excitation as the physics' `system::Mode`
//! and `system::Source`;
//! the computed outputs and locals as the fields of the physics'
//! `system::Evaluated` (`Computed::of_evaluated`; the envelope's four, an
//! `Option` there, P_m = M_R ω_R and speed_rpm the model's own); the
//! energies integrated in Co-Simulation only with `integrate_energies`
//! (the record's `state_view_in`), and the rules that the period average
//! and the compliant layer need the carrier (`vars::RULES`, checked by the
//! shell).
fn main() {
    let physics = |ty: &str| format!("usm_contact_physics::{ty}");
    fmi2_codegen::Build::new("modelDescription.xml")
        .record(
            "contact",
            &physics("ContactParams"),
            &["n", "a", "cN_k", "R_w", "mu", "v_lock"],
        )
        .record("rotor", &physics("RotorParams"), &["m_R", "d_Z", "J"])
        .record("layer", &physics("compliant::Layer"), &["cT_k"])
        .record(
            "sinusoidal",
            &physics("Sinusoidal"),
            &["w1_hat", "w2_hat", "phi_m", "f_s"],
        )
        .record(
            "modal",
            &physics("ModalMotion"),
            &["w1", "w2", "w1_dot", "w2_dot"],
        )
        .record(
            "drive",
            &physics("system::Drive"),
            &["wave=sinusoidal()", "modal=modal()", "F_N", "M_L"],
        )
        // `system::System::directional`'s rows (src/model/directional.rs).
        .unknowns_in_order(&[
            "der(w_R)",
            "der(w_R_dot)",
            "der(omega_R)",
            "der(theta)",
            "omega_R",
            "M_R",
            "F_Rz",
            "p_t",
            "F_d1",
            "F_d2",
            "F_d1_sin",
            "F_d1_cos",
            "F_d2_sin",
            "F_d2_cos",
        ])
        // the energies in the order `system::Evaluated::powers` writes their rates
        .integrals_in_order(&["E_n", "E_t", "E_m", "E_load"])
        .selector("contact_mode", &physics("system::Mode"))
        .selector("excitation", &physics("system::Source"))
        .integrated_when("integrate_energies")
        .requires(
            ("contact_mode", "period_averaged"),
            ("excitation", "sinusoidal"),
            "there is no carrier period to average over with modal inputs",
        )
        .requires(
            ("contact_law", "compliant"),
            ("excitation", "sinusoidal"),
            "the layer's deflection depends on the contact's history over the carrier period, which the modal inputs of excitation = 2 do not give; use contact_law = 1 with a stator model",
        )
        .computed_record_with(
            "of_evaluated",
            &physics("system::Evaluated"),
            &[
                ("F_d1", "f_d1"),
                ("F_d2", "f_d2"),
                ("kx_0", "kx0"),
                ("P_fric", "friction_loss"),
            ],
            &[
                "P_m",
                "speed_rpm",
                "F_d1_sin",
                "F_d1_cos",
                "F_d2_sin",
                "F_d2_cos",
            ],
        )
        .run();
}
