//! Logging through the importer's logger with the standard categories,
//! honouring fmi2SetDebugLogging.
use crate::harness::*;
use fmi_sys::fmi2::*;
use log::Level;

const CATEGORIES: [&str; 6] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

fn non_errors(logs: &[Entry]) -> Vec<&Entry> {
    logs.iter().filter(|e| e.level != Level::Error).collect()
}

/// Some successful calls of every kind: setters, getters, steps.
fn busy(i: &Inst) {
    i.ok(i.set_real(F_N, 390.0), "set");
    i.initialize(None);
    i.reals(&RECORDED);
    i.steps(0.0, 1e-5, 2);
    i.ok(i.set_real(M_L, 0.0), "set");
}

#[test]
fn unknown_category_is_an_error() {
    let i = Inst::new(CS, "log-unknown");
    let s = i.set_debug_logging(true, &["logNoSuchCategory"]);
    i.expect_error(s, "fmi2SetDebugLogging", &["logNoSuchCategory"]);
    i.ok(i.reset(), "reset");
    // A known and an unknown one.
    let s = i.set_debug_logging(false, &["logAll", "logall"]);
    i.expect_error(s, "fmi2SetDebugLogging", &["logall"]);
    i.ok(i.reset(), "reset");
    // Every standard category is known, on and off.
    for c in CATEGORIES {
        i.ok(i.set_debug_logging(true, &[c]), c);
        i.ok(i.set_debug_logging(false, &[c]), c);
    }
    i.ok(i.set_debug_logging(true, &CATEGORIES), "all");
}

#[test]
fn logging_off_gives_no_messages_but_errors_still_arrive() {
    let i = Inst::with_logging(CS, "log-off", false);
    busy(&i);
    let logs = i.logs();
    assert!(
        non_errors(&logs).is_empty(),
        "loggingOn = false: no messages, got {logs:#?}"
    );
    // An error is still logged.
    i.expect_error(i.set_real(F_N, f64::NAN), "fmi2SetReal", &["F_N"]);
}

#[test]
fn log_all_gives_a_message_per_call() {
    let i = Inst::with_logging(CS, "log-all", false);
    i.ok(i.set_debug_logging(true, &["logAll"]), "logAll on");
    busy(&i);
    let logs = i.logs();
    for f in [
        "fmi2SetReal",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2GetReal",
        "fmi2DoStep",
    ] {
        assert!(
            logs.iter()
                .any(|e| e.level == Level::Info && e.message.contains(f)),
            "logAll on: a message for {f}; got {logs:#?}"
        );
    }
    // Instantiating with loggingOn = true logs events, but no per-call
    // messages: those need logAll by name (libcosim instantiates with
    // loggingOn = true, and a message per call costs more than the call).
    let j = Inst::with_logging(CS, "log-on", true);
    busy(&j);
    let logs = j.logs();
    assert!(
        !logs.iter().any(|e| e.message.contains(": ok")),
        "loggingOn alone: no per-call messages; {logs:#?}"
    );
    assert!(
        logs.iter().any(|e| e.message.contains("instantiated")),
        "{logs:#?}"
    );
    // All categories on (an empty list) still leaves logAll to its name.
    j.ok(j.set_debug_logging(true, &[]), "all on");
    j.clear_logs();
    j.steps(2e-5, 1e-5, 1);
    assert!(!j.logs().iter().any(|e| e.message.contains(": ok")));
    j.ok(j.set_debug_logging(true, &["logAll"]), "logAll on by name");
    j.steps(3e-5, 1e-5, 1);
    assert!(
        j.logs()
            .iter()
            .any(|e| e.message.contains("fmi2DoStep: ok")),
        "logAll by name: per-call messages"
    );

    // logAll off again: nothing more, but errors still arrive.
    i.ok(i.set_debug_logging(false, &["logAll"]), "logAll off");
    i.clear_logs();
    i.reals(&RECORDED);
    i.steps(2e-5, 1e-5, 1);
    let logs = i.logs();
    assert!(
        non_errors(&logs).is_empty(),
        "logAll off: no messages, got {logs:#?}"
    );
    i.expect_error(i.set_real(N, 12.0), "fmi2SetReal", &["n"]);
}

#[test]
fn errors_are_logged_even_with_every_category_switched_off() {
    // fmi2SetDebugLogging(c, fmi2False, 0, NULL): debug logging off for all
    // categories. An fmi2Error must still explain itself (as the Reference
    // FMUs do): otherwise the importer gets a bare status.
    let i = Inst::with_logging(CS, "log-all-off", true);
    i.ok(i.set_debug_logging(false, &[]), "all off");
    i.clear_logs();
    busy(&i);
    let logs = i.logs();
    assert!(
        non_errors(&logs).is_empty(),
        "all off: no debug messages, got {logs:#?}"
    );
    i.expect_error(i.set_real(MU, -1.0), "fmi2SetReal", &["mu"]);
}

#[test]
fn categories_select_what_is_logged() {
    let i = Inst::with_logging(CS, "log-events", false);
    i.ok(i.set_debug_logging(true, &["logEvents"]), "logEvents on");
    busy(&i);
    let logs = i.logs();
    assert!(
        logs.iter().any(|e| e.message.contains("initialised") || e.message.contains("Initialization Mode")),
        "logEvents: initialisation is logged; {logs:#?}"
    );
    assert!(
        !logs.iter().any(|e| e.message.contains("fmi2GetReal")),
        "logEvents only: no per-call messages; {logs:#?}"
    );
    // Discard is logged under logStatusDiscard (level Trace via fmi-sys).
    i.ok(
        i.set_debug_logging(true, &["logStatusDiscard"]),
        "logStatusDiscard on",
    );
    let mut st = OK;
    let s = unsafe { (api().fmi2GetStatus)(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut st) };
    assert_status(s, DISCARD, "fmi2GetStatus");
    let logs = i.logs();
    assert!(
        logs.iter()
            .any(|e| e.level == Level::Trace && e.message.contains("fmi2GetStatus")),
        "a Discard is logged with its function: {logs:#?}"
    );
    // Reset logs under logEvents.
    i.ok(i.reset(), "reset");
    let logs = i.logs();
    assert!(
        logs.iter().any(|e| e.message.contains("reset")),
        "{logs:#?}"
    );
}

#[test]
fn debug_logging_survives_reset_and_is_per_instance() {
    let loud = Inst::with_logging(CS, "log-loud", true);
    let quiet = Inst::with_logging(CS, "log-quiet", false);
    busy(&loud);
    busy(&quiet);
    assert!(!non_errors(&loud.logs()).is_empty());
    assert!(
        non_errors(&quiet.logs()).is_empty(),
        "one instance's setting does not leak into another"
    );
    quiet.ok(quiet.set_debug_logging(true, &["logAll"]), "on");
    quiet.ok(quiet.reset(), "reset");
    quiet.clear_logs();
    busy(&quiet);
    assert!(
        !non_errors(&quiet.logs()).is_empty(),
        "fmi2Reset keeps the importer's logging settings (they are not start values)"
    );
}
