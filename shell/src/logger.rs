//! Logging through the importer's callback, honouring SetDebugLogging:
//! FMI 2.0's fmi2CallbackLogger or FMI 3.0's fmi3LogMessageCallback.
//! Messages are formatted in Rust; FMI 2.0's variadic logger gets them as
//! the argument of a "%s" format, so no '%' in a message reaches it as a
//! conversion (FMI 3.0's callback takes the message as it is).
use std::ffi::{c_char, CStr, CString};

use fmi_sys::fmi2::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2Status_fmi2Discard,
    fmi2Status_fmi2Error, fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};

/// The categories of `<LogCategories>`, in their order there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
    /// Model Exchange: the importer's forward Euler steps exceed the model's
    /// explicit stability limit and the states diverge ([`crate::stability`]).
    ExplicitStability = 5,
    All = 6,
}

/// The number of categories.
const N: usize = 7;

const CATEGORY_NAMES: [&CStr; N] = [
    c"logEvents",
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
    c"logExplicitStability",
    c"logAll",
];

/// The names of the categories, in the order modelDescription.xml must
/// list them in `<LogCategories>`.
pub const CATEGORIES: [&str; N] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logExplicitStability",
    "logAll",
];

/// Whether a model's `<LogCategories>` are the shell's (a compile-time check
/// in the generated code).
pub const fn same_categories(xml: &[&str]) -> bool {
    if xml.len() != CATEGORIES.len() {
        return false;
    }
    let mut i = 0;
    while i < xml.len() {
        let (a, b) = (xml[i].as_bytes(), CATEGORIES[i].as_bytes());
        if a.len() != b.len() {
            return false;
        }
        let mut j = 0;
        while j < a.len() {
            if a[j] != b[j] {
                return false;
            }
            j += 1;
        }
        i += 1;
    }
    true
}

/// The importer's callback of either FMI version.
#[derive(Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi_sys::fmi3::fmi3LogMessageCallback),
}

pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; N],
}

// The environment pointer is the importer's: we only hand it back.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger that calls `callback` (may be None: then nothing is logged).
    /// `logging_on` switches on every category but logAll: a message per
    /// successful call costs several times the call itself (importers such
    /// as libcosim instantiate with loggingOn = true), so it comes only when
    /// the importer names logAll in fmi2SetDebugLogging. Errors are logged
    /// even with `logging_on` false, until the importer switches
    /// logStatusError off with fmi2SetDebugLogging.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut enabled = [logging_on; N];
        enabled[Category::StatusError as usize] = true;
        enabled[Category::StatusFatal as usize] = true;
        enabled[Category::All as usize] = false;
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: to_cstring(instance_name),
            enabled,
        }
    }

    /// The same for FMI 3.0's fmi3LogMessageCallback and instanceEnvironment.
    pub fn new_fmi3(
        callback: fmi_sys::fmi3::fmi3LogMessageCallback,
        environment: fmi_sys::fmi3::fmi3InstanceEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            ..Self::new(None, environment, instance_name, logging_on)
        }
    }

    pub fn disabled() -> Self {
        Logger {
            callback: Callback::Fmi2(None),
            environment: std::ptr::null_mut(),
            instance_name: CString::default(),
            enabled: [false; N],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: `categories` empty means all of them, except
    /// that logAll (a message per call) is switched on only by its name;
    /// switching all off includes it.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), String> {
        if categories.is_empty() {
            // Errors stay on unless switched off by name: an importer that
            // silences debug output still wants to know why a call failed.
            let keep = [
                self.enabled[Category::StatusError as usize],
                self.enabled[Category::StatusFatal as usize],
            ];
            let per_call = self.enabled[Category::All as usize] && logging_on;
            self.enabled = [logging_on; N];
            self.enabled[Category::StatusError as usize] |= keep[0];
            self.enabled[Category::StatusFatal as usize] |= keep[1];
            self.enabled[Category::All as usize] = per_call;
            return Ok(());
        }
        for name in categories {
            let i = CATEGORIES.iter().position(|c| c == name).ok_or_else(|| {
                format!(
                    "unknown log category \"{name}\" (known: {})",
                    CATEGORIES.join(", ")
                )
            })?;
            self.enabled[i] = logging_on;
        }
        Ok(())
    }

    /// Whether messages of category `c` reach the importer (check before
    /// formatting one, so a silent call does not allocate).
    #[inline]
    pub fn enabled(&self, c: Category) -> bool {
        self.enabled[c as usize]
            || (c != Category::StatusError
                && c != Category::StatusFatal
                && self.enabled[Category::All as usize])
    }

    /// An informational message in category `c`.
    pub fn log(&self, c: Category, message: &str) {
        if self.enabled(c) {
            self.emit(fmi2Status_fmi2OK, c, message);
        }
    }

    /// The one line a model logs at fmi2ExitInitializationMode, what it
    /// was initialised with: "initialised: {what}" in the Events category,
    /// formatted only if that is enabled.
    pub fn initialised(&self, what: std::fmt::Arguments<'_>) {
        if self.enabled(Category::Events) {
            self.emit(
                fmi2Status_fmi2OK,
                Category::Events,
                &format!("initialised: {what}"),
            );
        }
    }

    pub fn error(&self, message: &str) {
        if self.enabled(Category::StatusError) {
            self.emit(fmi2Status_fmi2Error, Category::StatusError, message);
        }
    }

    pub fn warning(&self, message: &str) {
        if self.enabled(Category::StatusWarning) {
            self.emit(fmi2Status_fmi2Warning, Category::StatusWarning, message);
        }
    }

    /// A message of category `c` that the importer should read as a
    /// warning (status fmi2Warning in the logger) from a call that itself
    /// succeeds: the call's status stays fmi2OK (fmusim stops on a returned
    /// fmi2Warning, but prints a logged one at its default log level).
    pub fn warn_in(&self, c: Category, message: &str) {
        if self.enabled(c) {
            self.emit(fmi2Status_fmi2Warning, c, message);
        }
    }

    pub fn discard(&self, message: &str) {
        if self.enabled(Category::StatusDiscard) {
            self.emit(fmi2Status_fmi2Discard, Category::StatusDiscard, message);
        }
    }

    fn emit(&self, status: fmi2Status, c: Category, message: &str) {
        let message = to_cstring(message);
        let category = CATEGORY_NAMES[c as usize].as_ptr();
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                let format: *const c_char = c"%s".as_ptr();
                // SAFETY: the importer gave `callback` for this instance; every
                // pointer is a valid NUL-terminated string that outlives the call,
                // and the one variadic argument matches the "%s" format.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status,
                        category,
                        format,
                        message.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                // SAFETY: as above; fmi3Status has fmi2Status's numbers.
                unsafe { callback(self.environment, status, category, message.as_ptr()) }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}

/// A C string of `s`, with any NUL replaced so nothing is lost silently.
fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}
