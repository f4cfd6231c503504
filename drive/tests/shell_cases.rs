//! The shell's checks with USMDrive's data, as a loop over cases for every
//! variable of its generated table (../../tests/common/shell_cases.rs, the
//! cases USMContact and USMStator pass): instantiation, NULL components and
//! arrays, unknown references, types, hostile values for every parameter
//! and input, garbage, truncated and edited FMU states.

#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;
#[path = "../../tests/common/shell_cases.rs"]
mod shell_cases;

use fmi_api::{linked_api, Api};

#[test]
fn the_shell_refuses_hostile_calls_for_every_variable() {
    use usm_drive::fmi;
    let api: Api = fmi2_shell::fmi2_functions!(linked_api);
    let n = shell_cases::Cases::new(&api, &usm_drive::model::vars::DESCRIPTION).run_all();
    eprintln!("{n} cases");
}
