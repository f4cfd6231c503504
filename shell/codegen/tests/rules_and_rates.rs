//! Two declarations of a build.rs (`fmi2_codegen::Build`): the computed
//! variables that are the rates of integrals, read from an array indexed by
//! the generated `integral::` index (`integral_rates`), and the validation
//! rules as data (`requires`, `grows`), generated as `RULES`.
use std::path::PathBuf;

use fmi2_codegen::Build;

/// The shell's test model with a selector `form` (1 = one, 2 = two), a
/// Boolean `fast`, the power `P_loss` and the rate `p_gain`, and three
/// integrals: `E_loss` (of P_loss), `E_gain` (of p_gain), `E_jump` (of no
/// computed variable).
fn ledger_model() -> String {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/dahlquist/modelDescription.xml");
    let xml = std::fs::read_to_string(p).expect("the shell's test model");
    let var = |vr: u32, name: &str, rest: &str| {
        format!("<ScalarVariable name=\"{name}\" valueReference=\"{vr}\" {rest}\n")
    };
    let output = "causality=\"output\" variability=\"continuous\"";
    let vars = [
        var(6, "form", "causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"Formulation: 1 = one: the first; 2 = two: the second\"><Integer min=\"1\" max=\"2\" start=\"1\"/></ScalarVariable>"),
        var(7, "fast", "causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"fast\"><Boolean start=\"false\"/></ScalarVariable>"),
        var(8, "P_loss", &format!("{output} initial=\"calculated\" description=\"P_loss\"><Real/></ScalarVariable>")),
        var(9, "p_gain", &format!("{output} initial=\"calculated\" description=\"p_gain\"><Real/></ScalarVariable>")),
        var(10, "E_loss", &format!("{output} initial=\"exact\" description=\"E_loss\"><Real start=\"0\"/></ScalarVariable>")),
        var(11, "E_gain", &format!("{output} initial=\"exact\" description=\"E_gain\"><Real start=\"0\"/></ScalarVariable>")),
        var(12, "E_jump", &format!("{output} initial=\"exact\" description=\"E_jump\"><Real start=\"0\"/></ScalarVariable>")),
    ]
    .concat();
    let outputs = "<Unknown index=\"9\" dependencies=\"4\"/>\n<Unknown index=\"10\" dependencies=\"4\"/>\n<Unknown index=\"11\" dependencies=\"\"/>\n<Unknown index=\"12\" dependencies=\"\"/>\n<Unknown index=\"13\" dependencies=\"\"/>\n    </Outputs>";
    let initial = "<Unknown index=\"9\" dependencies=\"4\"/>\n<Unknown index=\"10\" dependencies=\"4\"/>\n    </InitialUnknowns>";
    xml.replacen(
        "  </ModelVariables>",
        &format!("{vars}  </ModelVariables>"),
        1,
    )
    .replacen("    </Outputs>", outputs, 1)
    .replacen("    </InitialUnknowns>", initial, 1)
}

fn generate(build: &Build, name: &str) -> Result<String, String> {
    let dir = std::env::temp_dir().join(format!("codegen-rules-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (src, out) = (dir.join("modelDescription.xml"), dir.join("variables.rs"));
    std::fs::write(&src, ledger_model()).expect("write");
    let result = build.generate_file(&src, &out);
    let code = std::fs::read_to_string(&out);
    std::fs::remove_dir_all(&dir).expect("clean up");
    result.map(|()| code.expect("generated"))
}

#[test]
fn the_integrals_have_a_generated_index_in_the_xmls_order() {
    let code = generate(&Build::new("unused"), "index").expect("valid");
    let module = code
        .split("pub mod integral {")
        .nth(1)
        .expect("the index module");
    let module = module.split('}').next().unwrap_or_default();
    assert_eq!(
        module.split_whitespace().collect::<Vec<_>>().join(" "),
        "pub const E_loss: usize = 0; pub const E_gain: usize = 1; pub const E_jump: usize = 2;",
    );
}

#[test]
fn the_rates_of_integrals_are_entries_of_an_array_at_their_integrals_index() {
    let build = Build::new("unused")
        .computed_record("of", "physics::Out", &[])
        .integral_rates("of", "powers");
    let code = generate(&build, "rates").expect("valid");
    assert!(
        code.contains("Computed::y => e.y, Computed::P_loss => e.powers[integral::E_loss], Computed::p_gain => e.powers[integral::E_gain], "),
        "{code}"
    );
    // a field declared by name, or a variable the model computes, stays so
    let build = Build::new("unused")
        .computed_record_with("of", "physics::Out", &[("P_loss", "loss()")], &["p_gain"])
        .integral_rates("of", "powers");
    let code = generate(&build, "rates-declared").expect("valid");
    assert!(
        code.contains(
            "Computed::P_loss => e.loss(), Computed::p_gain => return Err(OwnOf::p_gain), "
        ),
        "{code}"
    );
    // without the declaration the rule-named fields
    let build = Build::new("unused").computed_record("of", "physics::Out", &[]);
    let code = generate(&build, "no-rates").expect("valid");
    assert!(code.contains("Computed::P_loss => e.p_loss, "), "{code}");
    let e = generate(
        &Build::new("unused").integral_rates("of", "powers"),
        "no-record",
    )
    .expect_err("no record");
    assert!(e.contains("no computed record of"), "{e}");
}

#[test]
fn rules_are_generated_with_their_items_and_value_references() {
    let build = Build::new("unused")
        .requires(("form", "two"), ("fast", "1"), "two needs fast")
        .grows(&["E_loss"]);
    let code = generate(&build, "rules").expect("valid");
    assert!(
        code.contains(
            "pub const RULES: [fmi2_shell::Rule; 2] = [fmi2_shell::Rule::Requires { when: fmi2_shell::rules::Item { vr: 6, value: 2, item: \"two\" }, needs: fmi2_shell::rules::Item { vr: 7, value: 1, item: \"\" }, why: \"two needs fast\" }, fmi2_shell::Rule::Grows(10)];"
        ),
        "{code}"
    );
    let plain = generate(&Build::new("unused"), "no-rules").expect("valid");
    assert!(plain.contains("pub const RULES: [fmi2_shell::Rule; 0] = [];"));
}

#[test]
fn a_rule_on_no_variable_no_item_no_parameter_or_no_integral_fails_the_build() {
    for (build, why) in [
        (
            Build::new("u").requires(("form", "three"), ("fast", "1"), ""),
            "form has no item three",
        ),
        (
            Build::new("u").requires(("shape", "one"), ("fast", "1"), ""),
            "no variable shape",
        ),
        (
            Build::new("u").requires(("form", "one"), ("u", "1"), ""),
            "u is no parameter",
        ),
        (
            Build::new("u").requires(("form", "one"), ("fast", "yes"), ""),
            "fast's value yes is no integer",
        ),
        (Build::new("u").grows(&["P_loss"]), "P_loss is no integral"),
    ] {
        let e = generate(&build, "bad-rule").expect_err(why);
        assert!(e.contains(why), "{why}: {e}");
    }
}

#[test]
fn the_states_outside_each_state_map_are_unstepped_rules_of_its_item() {
    let build = Build::new("unused")
        .state_map("form", "one", "ONE", &["x"])
        .state_map("form", "two", "TWO", &["x"])
        .unstepped_in_co_simulation("form");
    let code = generate(&build, "unstepped").expect("valid");
    assert!(
        code.contains("fmi2_shell::Rule::Unstepped { when: fmi2_shell::rules::Item { vr: 6, value: 1, item: \"one\" }, states: &[] }, fmi2_shell::Rule::Unstepped { when: fmi2_shell::rules::Item { vr: 6, value: 2, item: \"two\" }, states: &[] }"),
        "{code}"
    );
    let e = generate(
        &Build::new("u").unstepped_in_co_simulation("form"),
        "no-maps",
    )
    .expect_err("no state maps");
    assert!(e.contains("form has no state maps"), "{e}");
}

/// `unknowns_in_order`: the build fails where the directional rows are not
/// the declared physics' rows in their order, and names both.
#[test]
fn the_directional_rows_must_be_the_declared_ones_in_order() {
    let wrong = Build::new("unused").unknowns_in_order(&["p_gain", "P_loss"]);
    let e = generate(&wrong, "order-wrong").expect_err("not the XML's rows");
    assert!(
        e.contains("not the physics' in order [p_gain, P_loss]"),
        "{e}"
    );
    let rows = e
        .split('[')
        .nth(1)
        .and_then(|r| r.split(']').next())
        .expect("the XML's rows");
    let rows: Vec<&str> = rows.split(", ").collect();
    assert!(
        rows.ends_with(&["P_loss", "p_gain"]),
        "{rows:?}: no integral is a row"
    );
    let right = Build::new("unused").unknowns_in_order(&rows);
    generate(&right, "order-right").expect("the XML's rows in order");
}

/// `integrals_in_order`: the build fails where the integrals are not the
/// declared ones in their order.
#[test]
fn the_integrals_must_be_the_declared_ones_in_order() {
    let wrong = Build::new("unused").integrals_in_order(&["E_gain", "E_loss", "E_jump"]);
    let e = generate(&wrong, "integrals-wrong").expect_err("not the XML's order");
    assert_eq!(
        e,
        "the integrals are [E_loss, E_gain, E_jump], not the physics' in order [E_gain, E_loss, E_jump]"
    );
    let right = Build::new("unused").integrals_in_order(&["E_loss", "E_gain", "E_jump"]);
    generate(&right, "integrals-right").expect("the XML's order");
}
