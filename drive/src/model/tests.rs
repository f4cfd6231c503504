//! The model's own unit tests (the C ABI's are in drive/tests/).
use super::*;
use fmi2_shell::Model;

#[test]
fn the_integrals_are_the_ledgers_energies_in_its_order() {
    let names: Vec<&str> = vars::INTEGRALS.iter().map(|v| v.info().name).collect();
    assert_eq!(names, ledger::NAMES);
}

#[test]
fn the_defaults_are_the_physics_defaults() {
    let m = UsmDrive::from_start_values();
    assert_eq!(m.drive_params(), DriveParams::default());
}

#[test]
fn the_forward_euler_limits_at_the_start_values() {
    let mut m = UsmDrive::from_start_values();
    m.initial_states().unwrap();
    let env = m.explicit_step_limit().unwrap();
    m.params.formulation = vars::Formulation::Instantaneous;
    m.invalidate();
    let inst = m.explicit_step_limit().unwrap();
    println!("USMDrive forward Euler limit: envelope {env:e} s, instantaneous {inst:e} s");
    // at rest the self-locking creep of the still stator: dM_R/domega_R
    // about mu F_N R_w^2 / v_lock = 929 N m s over J = 1e-4, -2/lambda =
    // 2.15e-7 s in both (the instantaneous' stator modes are faster still)
    assert!((2.15e-7..2.16e-7).contains(&env), "{env:e}");
    assert!((5.05e-8..5.07e-8).contains(&inst), "{inst:e}");
    let creep = 2.0 * m.params.j * m.params.v_lock / (m.params.mu * 400.0 * m.params.r_w.powi(2));
    assert!((env / creep - 1.0).abs() < 1e-2, "{env:e} vs {creep:e}");
}
