//! fmi2Instantiate and the library-level functions.
use crate::harness::*;
use fmi_sys::fmi2::fmi2CallbackFunctions;

#[test]
fn value_references_match_model_description() {
    let xml = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml"))
        .expect("modelDescription.xml");
    let mut found = Vec::new();
    for part in xml.split("<ScalarVariable").skip(1) {
        let attr = |a: &str| {
            let key = format!(" {a}=\"");
            let i = part
                .find(&key)
                .unwrap_or_else(|| panic!("{a} missing in {part}"))
                + key.len();
            part[i..i + part[i..].find('"').unwrap()].to_string()
        };
        found.push((attr("name"), attr("valueReference").parse::<u32>().unwrap()));
    }
    let want: Vec<(String, u32)> = (0..N_VARS).map(|vr| (name(vr).to_string(), vr)).collect();
    assert_eq!(
        found, want,
        "the generated value-reference table does not match modelDescription.xml"
    );
    assert!(xml.contains(&format!("guid=\"{GUID}\"")));
}

#[test]
fn version_and_platform() {
    assert_eq!(c_str(unsafe { (api().fmi2GetVersion)() }), "2.0");
    assert_eq!(c_str(unsafe { (api().fmi2GetTypesPlatform)() }), "default");
}

#[test]
fn instantiate_model_exchange_and_co_simulation() {
    for kind in [ME, CS] {
        let inst = Inst::with_logging(kind, "inst-kinds", true);
        // A usable instance: it initialises and its start values read back.
        inst.initialize(None);
        assert_eq!(inst.real(N), 11.0);
        assert_eq!(inst.real(F_N), 400.0);
        assert_eq!(inst.real(TIME), 0.0);
        let logs = inst.logs();
        assert!(
            logs.iter().any(|e| e.message.contains("instantiated")),
            "logEvents on: instantiation is logged; {logs:#?}"
        );
    }
    // Two instances of the same kind at once (canBeInstantiatedOnlyOncePerProcess = false).
    let a = Inst::new(CS, "inst-twice");
    let b = Inst::new(CS, "inst-twice");
    assert_ne!(a.c, b.c);
}

#[test]
fn wrong_guid_returns_null_and_logs() {
    // The right GUID without its braces is a wrong one too.
    let unbraced = GUID
        .trim_start_matches('{')
        .trim_end_matches('}')
        .to_string();
    for guid in [
        "{00000000-0000-0000-0000-000000000000}",
        "",
        unbraced.as_str(),
    ] {
        let name = unique("wrong-guid");
        let c = instantiate_raw(Some(&name), CS, Some(guid), callbacks(), false);
        assert!(c.is_null(), "wrong GUID {guid:?} must give NULL");
        let logs = take_logs(&name);
        assert!(
            logs.iter().any(|e| e.level == log::Level::Error
                && e.message.contains("fmi2Instantiate")
                && e.message.contains("GUID")
                && e.message.contains(guid)),
            "{logs:#?}"
        );
    }
}

#[test]
fn null_guid_returns_null_and_logs() {
    let name = unique("null-guid");
    let c = instantiate_raw(Some(&name), ME, None, callbacks(), false);
    assert!(c.is_null());
    let logs = take_logs(&name);
    assert!(
        logs.iter()
            .any(|e| e.message.contains("fmi2Instantiate") && e.message.contains("GUID")),
        "{logs:#?}"
    );
}

#[test]
fn null_callback_functions_return_null() {
    let name = unique("null-functions");
    let c = instantiate_raw(Some(&name), CS, Some(GUID), std::ptr::null(), false);
    assert!(
        c.is_null(),
        "functions = NULL: no logger to report through, so NULL"
    );
    let c = instantiate_raw(Some(&name), ME, Some("bad"), std::ptr::null(), true);
    assert!(c.is_null());
}

#[test]
fn null_logger_callback_is_survivable() {
    // functions given, but logger NULL: the FMU cannot log, must not crash.
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let c = instantiate_raw(Some("no-logger"), CS, Some("bad guid"), &cb, true);
    assert!(c.is_null());
    let c = instantiate_raw(Some("no-logger"), CS, Some(GUID), &cb, true);
    assert!(!c.is_null(), "a NULL logger is allowed");
    let inst = Inst {
        c,
        name: "no-logger".into(),
        kind: CS,
    };
    // An error with no logger: a status, no crash.
    assert_status(
        inst.set_real(N, f64::NAN),
        ERROR,
        "fmi2SetReal(n = NaN) without logger",
    );
    assert_status(inst.reset(), OK, "fmi2Reset");
}

#[test]
fn null_or_empty_instance_name_returns_null_and_logs() {
    // NULL name: the FMU has no name to log under; it must not crash, and
    // whatever it logs must say what is wrong.
    let before_null = take_logs("?");
    drop(before_null);
    let c = instantiate_raw(None, CS, Some(GUID), callbacks(), false);
    assert!(c.is_null(), "instanceName = NULL must give NULL");
    let c = instantiate_raw(Some(""), ME, Some(GUID), callbacks(), false);
    assert!(c.is_null(), "instanceName = \"\" must give NULL");
    let mut logs = take_logs("?");
    logs.extend(take_logs(""));
    let n = logs
        .iter()
        .filter(|e| e.message.contains("fmi2Instantiate") && e.message.contains("instanceName"))
        .count();
    assert!(
        n >= 2,
        "both refusals are logged naming fmi2Instantiate and instanceName: {logs:#?}"
    );
}

#[test]
fn unknown_fmu_type_returns_null_and_logs() {
    let name = unique("bad-type");
    let c = instantiate_raw(Some(&name), 7, Some(GUID), callbacks(), false);
    assert!(c.is_null());
    let logs = take_logs(&name);
    assert!(
        logs.iter()
            .any(|e| e.message.contains("fmi2Instantiate") && e.message.contains("fmuType")),
        "{logs:#?}"
    );
}

#[test]
fn percent_signs_reach_the_logger_literally() {
    // A GUID full of conversions: the refusal quotes it; it must arrive as written.
    let name = unique("a%sb%n%d");
    let guid = "%s%s%s%n%x%p%";
    let c = instantiate_raw(Some(&name), CS, Some(guid), callbacks(), false);
    assert!(c.is_null());
    let logs = take_logs(&name);
    assert!(
        logs.iter()
            .any(|e| e.message.contains(guid) && e.message.contains("fmi2Instantiate")),
        "the GUID arrives literally under the literal instance name: {logs:#?}"
    );

    // A working instance whose name is full of '%': errors and events log under it.
    let inst = Inst::with_logging(CS, "%s%n%s%%", true);
    assert!(inst.name.starts_with("%s%n%s%%"));
    assert_status(inst.set_real(F_N, -1.0), ERROR, "F_N = -1");
    let logs = inst.logs();
    assert!(logs.iter().any(|e| e.message.contains("F_N")), "{logs:#?}");
    // Category names with '%' are refused with a literal message.
    assert_status(inst.reset(), OK, "fmi2Reset");
    let st = inst.set_debug_logging(true, &["%s%s%n"]);
    assert_eq!(st, ERROR);
    let logs = inst.logs();
    assert!(
        logs.iter()
            .any(|e| e.message.contains("%s%s%n") && e.message.contains("fmi2SetDebugLogging")),
        "{logs:#?}"
    );
}
