//! dependenciesKind of `<ModelStructure>`: parsed, checked and emitted.
use std::path::PathBuf;

fn dahlquist() -> String {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/dahlquist/modelDescription.xml");
    std::fs::read_to_string(p).expect("the shell's test model")
}

fn generate(xml: &str, name: &str) -> Result<String, String> {
    let dir = std::env::temp_dir().join(format!("codegen-kinds-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (src, out) = (dir.join("modelDescription.xml"), dir.join("variables.rs"));
    std::fs::write(&src, xml).expect("write");
    fmi2_codegen::generate_file(&src, &out)?;
    Ok(std::fs::read_to_string(out).expect("generated"))
}

#[test]
fn the_kinds_are_emitted_one_per_dependency() {
    let code = generate(&dahlquist(), "good").expect("valid");
    assert!(code.contains(
        "dependencies: Some(&[2, 3]), kinds: Some(&[fmi2_shell::DependencyKind::Constant, fmi2_shell::DependencyKind::Fixed])"
    ), "{code}");
    assert!(code.contains("dependencies: Some(&[1, 2, 3]), kinds: None"));
}

#[test]
fn wrong_kinds_are_refused_with_the_unknown_named() {
    let xml = dahlquist();
    for (from, to, words) in [
        ("dependenciesKind=\"constant fixed\"", "dependenciesKind=\"constant\"", "1 entries for 2"),
        ("dependenciesKind=\"constant fixed\"", "dependenciesKind=\"constant linear\"", "\"linear\""),
        (
            "<Unknown index=\"6\" dependencies=\"4\" dependenciesKind=\"constant\"/>\n    </InitialUnknowns>",
            "<Unknown index=\"6\" dependencies=\"4\" dependenciesKind=\"fixed\"/>\n    </InitialUnknowns>",
            "InitialUnknowns: index 6",
        ),
    ] {
        assert!(xml.contains(from), "{from}");
        let e = generate(&xml.replacen(from, to, 1), "bad").expect_err(to);
        assert!(e.contains("dependenciesKind") && e.contains(words), "{e}");
    }
}
