//! The mappings a build.rs declares (`fmi2_codegen::Build`): an indexed
//! family of parameters onto one struct per index, a selector onto an enum.
use std::path::PathBuf;

use fmi2_codegen::Build;

/// The shell's test model with `extra` ScalarVariables after its last.
fn dahlquist_with(extra: &[(&str, &str)]) -> String {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/dahlquist/modelDescription.xml");
    let xml = std::fs::read_to_string(p).expect("the shell's test model");
    let vars: String = extra
        .iter()
        .enumerate()
        .map(|(k, (name, start))| {
            format!(
                "<ScalarVariable name=\"{name}\" valueReference=\"{}\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"{name}\"><Real start=\"{start}\"/></ScalarVariable>\n",
                6 + k
            )
        })
        .collect();
    xml.replacen(
        "  </ModelVariables>",
        &format!("{vars}  </ModelVariables>"),
        1,
    )
}

fn generate(build: &Build, xml: &str, name: &str) -> Result<String, String> {
    let dir = std::env::temp_dir().join(format!("codegen-mapped-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (src, out) = (dir.join("modelDescription.xml"), dir.join("variables.rs"));
    std::fs::write(&src, xml).expect("write");
    let result = build.generate_file(&src, &out);
    let code = std::fs::read_to_string(&out);
    std::fs::remove_dir_all(&dir).expect("clean up");
    result.map(|()| code.expect("generated"))
}

#[test]
fn an_indexed_family_is_one_struct_literal_per_index_in_the_xml_order() {
    let xml = dahlquist_with(&[("C_p1", "1"), ("m1", "2"), ("C_p2", "3"), ("m2", "4")]);
    let build = Build::new("unused").family("phase", "physics::Phase");
    let code = generate(&build, &xml, "family").expect("valid");
    assert!(
        code.contains(
            "pub fn phase(&self) -> [physics::Phase; 2] { [physics::Phase { c_p: self.c_p1, m: self.m1, }, physics::Phase { c_p: self.c_p2, m: self.m2, }] }"
        ),
        "{code}"
    );
    // without the declaration nothing is added
    let plain = generate(&Build::new("unused"), &xml, "plain").expect("valid");
    assert!(!plain.contains("fn phase"));
}

#[test]
fn a_family_with_a_gap_is_refused_naming_the_missing_parameter() {
    let xml = dahlquist_with(&[("m1", "1"), ("k1", "2"), ("m2", "3")]);
    let build = Build::new("unused").family("phase", "physics::Phase");
    let e = generate(&build, &xml, "gap").expect_err("k2 is missing");
    assert!(e.contains("k1 but no k2"), "{e}");
    let e = generate(&build, &dahlquist_with(&[]), "none").expect_err("no family");
    assert!(e.contains("no indexed family"), "{e}");
}

#[test]
fn a_selector_maps_onto_the_variants_of_its_items() {
    let xml = dahlquist_with(&[]);
    let e = generate(&Build::new("unused").selector("lambda", "E"), &xml, "sel")
        .expect_err("lambda is a Real");
    assert!(e.contains("lambda is no selector"), "{e}");
}

#[test]
fn a_record_is_one_struct_literal_of_the_named_variables_in_lower_case() {
    let xml = dahlquist_with(&[("cN_k", "1"), ("R_w", "2")]);
    let build = Build::new("unused")
        .record("contact", "physics::Contact", &["R_w", "cN_k"])
        .record("drive", "physics::Drive", &["u"]);
    let code = generate(&build, &xml, "record").expect("valid");
    assert!(
        code.contains(
            "pub fn contact(&self) -> physics::Contact { physics::Contact { r_w: self.r_w, cn_k: self.cn_k, } }"
        ),
        "{code}"
    );
    // inputs give a method of Inputs
    let inputs = code.split("impl Inputs {").skip(1).collect::<String>();
    assert!(
        inputs.contains("pub fn drive(&self) -> physics::Drive { physics::Drive { u: self.u, } }"),
        "{code}"
    );
}

#[test]
fn a_record_of_records_takes_a_field_from_another_record_of_the_struct() {
    let xml = dahlquist_with(&[("cN_k", "1"), ("R_w", "2")]);
    let build = Build::new("unused")
        .record("contact", "physics::Contact", &["R_w", "cN_k"])
        .record("all", "physics::All", &["contact=contact()", "lambda"]);
    let code = generate(&build, &xml, "records").expect("valid");
    assert!(
        code.contains(
            "pub fn all(&self) -> physics::All { physics::All { contact: self.contact(), lambda: self.lambda, } }"
        ),
        "{code}"
    );
}

#[test]
fn a_record_of_no_variable_a_non_real_or_mixed_kinds_is_refused_by_name() {
    let xml = dahlquist_with(&[("R_w", "2")]);
    for (names, why) in [
        (&["R_x"][..], "no variable R_x"),
        (&["x"][..], "x is neither a parameter nor an input"),
        (&["R_w", "u"][..], "u is not of Parameters"),
        (&[][..], "no variables"),
        (&["wave=sinusoidal()"][..], "no variables"),
        (
            &["R_w", "wave=sinusoidal"][..],
            "wave=sinusoidal is no field=record()",
        ),
        (
            &["R_w", "=sinusoidal()"][..],
            "=sinusoidal() is no field=record()",
        ),
    ] {
        let build = Build::new("unused").record("r", "T", names);
        let e = generate(&build, &xml, "bad-record").expect_err(why);
        assert!(e.contains(why), "{why}: {e}");
    }
}

/// The shell's test model with a selector `form` (1 = one, 2 = two).
fn dahlquist_with_selector() -> String {
    let selector = "<ScalarVariable name=\"form\" valueReference=\"6\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"Formulation: 1 = one: the first; 2 = two: the second\"><Integer min=\"1\" max=\"2\" start=\"1\"/></ScalarVariable>\n";
    dahlquist_with(&[]).replacen(
        "  </ModelVariables>",
        &format!("{selector}  </ModelVariables>"),
        1,
    )
}

#[test]
fn a_state_map_per_item_gives_its_constant_and_the_selectors_dispatch() {
    let build = Build::new("unused")
        .state_map("form", "one", "ONE", &["x"])
        .state_map("form", "two", "TWO", &["x"]);
    let code = generate(&build, &dahlquist_with_selector(), "state-map").expect("valid");
    assert!(
        code.contains("pub const ONE: fmi2_shell::StateMap<1> = fmi2_shell::StateMap([state::x]);"),
        "{code}"
    );
    assert!(
        code.contains("pub fn state_map(self) -> &'static fmi2_shell::StateMap<1> { match self { Form::One => &ONE, Form::Two => &TWO, } }"),
        "{code}"
    );
    // without the declaration nothing is added
    let plain =
        generate(&Build::new("unused"), &dahlquist_with_selector(), "no-map").expect("valid");
    assert!(!plain.contains("StateMap"));
}

#[test]
fn a_state_map_of_a_non_state_a_repeat_a_missing_item_or_unequal_lengths_is_refused() {
    let xml = dahlquist_with_selector();
    let one = |states: &'static [&'static str]| {
        Build::new("unused").state_map("form", "one", "ONE", states)
    };
    for (build, why) in [
        (
            one(&["y"]).state_map("form", "two", "TWO", &["x"]),
            "y is no continuous state",
        ),
        (
            one(&["x", "x"]).state_map("form", "two", "TWO", &["x"]),
            "x is named twice",
        ),
        (one(&["x"]), "0 for the item two"),
        (
            one(&["x"]).state_map("form", "two", "TWO", &[]),
            "TWO has 0 states, the others 1",
        ),
        (
            one(&["x"])
                .state_map("form", "two", "TWO", &["x"])
                .state_map("form", "three", "T", &["x"]),
            "form has no item three",
        ),
        (
            one(&["x"])
                .state_map("form", "two", "TWO", &["x"])
                .state_map("form", "one", "O", &["x"]),
            "2 for the item one",
        ),
        (
            Build::new("unused").state_map("lambda", "one", "ONE", &["x"]),
            "lambda: it is no selector",
        ),
    ] {
        let e = generate(&build, &xml, "bad-map").expect_err(why);
        assert!(e.contains(why), "{why}: {e}");
    }
}

#[test]
fn a_computed_record_reads_each_computed_variable_as_its_field_but_the_named() {
    let xml = dahlquist_with(&[]);
    let build = Build::new("unused").computed_record("of", "physics::Out", &[]);
    let code = generate(&build, &xml, "computed").expect("valid");
    assert!(
        code.contains("pub fn of(self, e: &physics::Out) -> Result<f64, OwnOf> { Ok(match self { Computed::y => e.y, }) }")
            && code.contains("pub enum OwnOf { }"),
        "{code}"
    );
    let build = Build::new("unused").computed_record("of", "physics::Out", &["y"]);
    let code = generate(&build, &xml, "computed-own").expect("valid");
    assert!(
        code.contains("Ok(match self { Computed::y => return Err(OwnOf::y), })")
            && code.contains("pub enum OwnOf { y, }"),
        "{code}"
    );
    let build = Build::new("unused").computed_record("of", "physics::Out", &["x"]);
    let e = generate(&build, &xml, "computed-bad").expect_err("x is a state");
    assert!(e.contains("x is no computed variable"), "{e}");
}

#[test]
fn a_computed_record_with_declared_fields_reads_those_fields() {
    let xml = dahlquist_with(&[]);
    let build =
        Build::new("unused").computed_record_with("of", "physics::Out", &[("y", "out_y")], &[]);
    let code = generate(&build, &xml, "computed-with").expect("valid");
    assert!(
        code.contains("Ok(match self { Computed::y => e.out_y, })"),
        "{code}"
    );
    for (fields, except, why) in [
        (&[("x", "x")][..], &[][..], "x is no computed variable"),
        (
            &[("y", "out_y")][..],
            &["y"][..],
            "y is both a field and computed by the model",
        ),
    ] {
        let build = Build::new("unused").computed_record_with("of", "physics::Out", fields, except);
        let e = generate(&build, &xml, "computed-with-bad").expect_err(why);
        assert!(e.contains(why), "{why}: {e}");
    }
}
