//! The generated instance record (`Record<O>`) of a description: its input
//! derivatives exactly where canInterpolateInputs, the model's own fields
//! flattened after them.
use std::path::PathBuf;

/// The record's code generated from the shell's test model, its
/// canInterpolateInputs as given.
fn record_of(can_interpolate: bool) -> String {
    generated(can_interpolate, &fmi2_codegen::Build::default()).expect("valid")
}

/// The same through `build`, or its refusal.
fn generated(can_interpolate: bool, build: &fmi2_codegen::Build) -> Result<String, String> {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/dahlquist/modelDescription.xml");
    let xml = std::fs::read_to_string(p).expect("the shell's test model");
    let xml = xml.replace(
        "canInterpolateInputs=\"true\"",
        &format!("canInterpolateInputs=\"{can_interpolate}\""),
    );
    // One directory per call: the tests run in parallel threads of one
    // process, and two calls with the same flag would remove each other's.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!(
        "codegen-record-{}-{can_interpolate}-{call}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (src, out) = (dir.join("modelDescription.xml"), dir.join("variables.rs"));
    std::fs::write(&src, xml).expect("write");
    let result = build.generate_file(&src, &out);
    let code = std::fs::read_to_string(&out);
    std::fs::remove_dir_all(&dir).expect("clean up");
    result?;
    let code = code.expect("generated");
    let start = code.find("pub struct Record<O = ()>").expect("a record");
    Ok(code[start..].to_string())
}

#[test]
fn the_input_derivatives_are_held_exactly_where_the_description_interpolates_inputs() {
    let with = record_of(true);
    let without = record_of(false);
    let rates = "pub rates: InputRates,";
    assert!(with.contains(rates), "{with}");
    assert!(!without.contains(rates), "{without}");
    assert!(with.contains("self.rates.reset(k)"));
    assert!(!without.contains("self.rates"));
    assert!(with
        .contains("pub fn inputs_now(&self) -> Inputs { self.inputs.at(&self.rates, self.time) }"));
    assert!(without.contains("pub fn inputs_now(&self) -> Inputs { self.inputs }"));
}

#[test]
fn the_own_fields_are_flattened_after_the_rates_and_before_the_states() {
    let code = record_of(true);
    let at = |s: &str| code.find(s).unwrap_or_else(|| panic!("{s} not in {code}"));
    let order = [
        "pub params: Parameters,",
        "pub inputs: Inputs,",
        "pub rates:",
        "#[serde(flatten)]\n    pub own: O,",
        "pub start_x: [f64; N_STATES],",
        "pub x: [f64; N_STATES],",
        "pub time: f64,",
        "#[serde(default)]\n    pub energy: [f64; N_INTEGRALS],",
    ]
    .map(at);
    assert!(order.windows(2).all(|w| w[0] < w[1]), "{order:?}");
}

#[test]
fn the_integrals_are_integrated_where_the_description_and_the_build_say() {
    let view = "pub fn state_view_in(&self, interface: fmi2_shell::Interface)";
    let cs = record_of(true);
    let at = cs.find(view).expect("state_view_in");
    assert!(cs[at..].contains(
        "self.state_view(interface == fmi2_shell::Interface::CoSimulation, \"in Co-Simulation\")"
    ));
    // the test model's one Boolean parameter is none: refused by name
    let build = fmi2_codegen::Build::default().integrated_when("lambda");
    let e = generated(true, &build).expect_err("lambda is Real");
    assert!(e.contains("lambda is no Boolean parameter"), "{e}");
    let e = generated(
        true,
        &fmi2_codegen::Build::default().integrated_when("nothing"),
    )
    .expect_err("no such parameter");
    assert!(e.contains("nothing is no Boolean parameter"), "{e}");
}
