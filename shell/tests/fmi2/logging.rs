//! Logging: what reaches the importer's callback, by category and by
//! fmi2SetDebugLogging, each message naming the function. (The capture
//! sees the status of a message, not its category: logStatusWarning,
//! logStatusDiscard and logStatusError are told apart by it; logEvents and
//! logAll are both fmi2OK, told apart by their text.)
use log::Level;

use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;

const U: u32 = Var::u as u32;
const LAMBDA: u32 = Var::lambda as u32;

fn levels(i: &Inst) -> Vec<(Level, String)> {
    i.logs().into_iter().map(|e| (e.level, e.message)).collect()
}

#[test]
fn errors_are_logged_with_the_function_name_even_with_logging_off() {
    let i = Inst::with_logging(api(), CS, "log-off", false);
    i.ok(i.setup(None), "setup");
    assert!(
        i.logs().is_empty(),
        "nothing for a success with logging off"
    );
    assert_eq!(i.set_real(99, 1.0), ERROR);
    let logs = levels(&i);
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert_eq!(logs[0].0, Level::Error);
    assert!(logs[0].1.starts_with("fmi2SetReal: "), "{logs:?}");
}

#[test]
fn events_come_with_logging_on_and_every_call_only_with_log_all() {
    let i = Inst::with_logging(api(), CS, "log-on", true);
    i.initialize(None);
    let events = levels(&i);
    assert!(
        events
            .iter()
            .any(|(l, m)| *l == Level::Info && m.contains("Initialization Mode")),
        "{events:?}"
    );
    assert!(
        !events.iter().any(|(_, m)| m.ends_with(": ok")),
        "no per-call messages: {events:?}"
    );
    i.ok(i.set_debug_logging(true, &["logAll"]), "logAll on");
    i.ok(i.do_step(0.0, 0.1), "step");
    let logs = levels(&i);
    assert!(
        logs.contains(&(Level::Info, "fmi2DoStep: ok".into())),
        "{logs:?}"
    );
    i.ok(i.set_debug_logging(false, &[]), "all off");
    i.ok(i.do_step(0.1, 0.1), "step");
    assert!(i.logs().is_empty());
}

#[test]
fn a_category_switched_off_by_name_is_silent_and_others_stay() {
    let i = Inst::with_logging(api(), CS, "log-cat", true);
    i.ok(
        i.set_debug_logging(false, &["logStatusDiscard"]),
        "discard off",
    );
    i.ok(i.set_real(LAMBDA, 100.0), "lambda");
    i.initialize(None);
    i.clear_logs();
    assert_eq!(i.do_step(0.0, 10.0), DISCARD);
    assert!(i.logs().is_empty(), "logStatusDiscard is off");
    i.ok(
        i.set_debug_logging(true, &["logStatusDiscard"]),
        "discard on",
    );
    assert_eq!(i.do_step(0.0, 10.0), ERROR, "stepFailed: no more steps");
    // The refusal is an error (always on); switch errors off by name too.
    let logs = levels(&i);
    assert!(
        logs.iter()
            .any(|(l, m)| *l == Level::Error && m.starts_with("fmi2DoStep: ")),
        "{logs:?}"
    );
    i.ok(
        i.set_debug_logging(false, &["logStatusError"]),
        "errors off",
    );
    assert_eq!(i.set_real(99, 0.0), ERROR);
    assert!(i.logs().is_empty(), "logStatusError is off");
}

#[test]
fn a_discard_is_logged_under_its_status_with_logging_on() {
    let i = Inst::with_logging(api(), CS, "log-discard", true);
    i.ok(i.set_real(LAMBDA, 100.0), "lambda");
    i.initialize(None);
    i.clear_logs();
    assert_eq!(i.do_step(0.0, 10.0), DISCARD);
    let logs = levels(&i);
    assert!(
        logs.iter().any(|(l, m)| *l == Level::Trace
            && m.starts_with("fmi2DoStep: ")
            && m.contains("x would be")),
        "{logs:?}"
    );
}

#[test]
fn unknown_categories_are_refused_by_name() {
    let i = Inst::new(api(), CS, "log-unknown");
    i.expect_error(
        i.set_debug_logging(true, &["logEverything"]),
        &["fmi2SetDebugLogging", "logEverything", "logAll"],
    );
}

#[test]
fn a_percent_sign_in_a_message_is_not_a_format() {
    let name = unique("100%s%n");
    let c = instantiate(api(), Some(&name), CS, Some(guid()), true);
    assert!(!c.is_null());
    let status = unsafe { (api().fmi2SetReal)(c, &99, 1, &0.0) };
    assert_eq!(status, ERROR);
    let logs = take_logs(&name);
    assert!(logs.iter().any(|e| e.message.contains("99")), "{logs:?}");
    unsafe { (api().fmi2FreeInstance)(c) };
    let _ = U;
}
