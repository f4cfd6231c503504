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
