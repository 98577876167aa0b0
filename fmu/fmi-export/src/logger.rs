//! Logging through the importer's `fmi2CallbackLogger` (FMI 2.0 section 2.1.5).
//!
//! The message is formatted in Rust and handed to the printf-style, variadic callback as the
//! argument of a `"%s"` format, so that a `%` in a message is never read as a directive.
//! Messages of status Error and Fatal always reach the importer (they explain a failed call);
//! the others only when debug logging is on and their category is enabled. Tracing of every
//! FMI call (category logAll) happens only when fmi2SetDebugLogging asks for logAll by name:
//! importers pass loggingOn = 1 by default and would otherwise drown in call traces.

use std::ffi::{c_char, c_int, c_void, CString};
use std::sync::{Arc, Mutex};

/// FMI 2.0 status codes (fmi2Status).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The log categories the FMU declares in modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
    Events,
    All,
}

impl Category {
    pub const ALL: [Category; 6] = [
        Category::StatusWarning,
        Category::StatusDiscard,
        Category::StatusError,
        Category::StatusFatal,
        Category::Events,
        Category::All,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::StatusWarning => "logStatusWarning",
            Category::StatusDiscard => "logStatusDiscard",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
            Category::Events => "logEvents",
            Category::All => "logAll",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::StatusWarning => "Calls that return fmi2Warning, with the reason",
            Category::StatusDiscard => "Calls that return fmi2Discard, with the reason",
            Category::StatusError => "Calls that return fmi2Error, with the reason",
            Category::StatusFatal => "Calls that return fmi2Fatal, with the reason",
            Category::Events => "Model events: mode changes, limits reached, solver fallbacks",
            Category::All => "Every message, including each FMI call",
        }
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The category a message of this status is filed under.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
            Status::Ok | Status::Pending => Category::All,
        }
    }
}

/// The importer's logger: `void logger(fmi2ComponentEnvironment, fmi2String instanceName,
/// fmi2Status, fmi2String category, fmi2String message, ...)`.
pub type LoggerCallback =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// One captured message (for plain-Rust use of a model without an importer).
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub status: Status,
    pub category: &'static str,
    pub message: String,
}

#[derive(Clone)]
enum Sink {
    None,
    Importer {
        callback: LoggerCallback,
        environment: *mut c_void,
    },
    Capture(Arc<Mutex<Vec<Record>>>),
}

/// Where an instance's messages go, and which of them are wanted.
#[derive(Clone)]
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    debug_logging: bool,
    enabled: u8,
}

// SAFETY: the environment pointer belongs to the importer, is never dereferenced here and is
// only handed back to the importer's own callback, as the FMI standard requires; importers
// move instances between threads (libcosim does) and expect exactly this.
unsafe impl Send for Logger {}

impl Logger {
    fn with_sink(sink: Sink, instance_name: &str, debug_logging: bool) -> Self {
        let name = CString::new(instance_name.replace('\0', " ")).unwrap_or_default();
        let mut logger = Logger {
            sink,
            instance_name: name,
            debug_logging,
            enabled: 0,
        };
        logger.enable_all();
        logger
    }

    /// A logger that drops every message.
    pub fn silent() -> Self {
        Self::with_sink(Sink::None, "", false)
    }

    /// A logger that keeps every message (debug logging on) in the returned list.
    pub fn capture(instance_name: &str) -> (Self, Arc<Mutex<Vec<Record>>>) {
        let records = Arc::new(Mutex::new(Vec::new()));
        (
            Self::with_sink(Sink::Capture(records.clone()), instance_name, true),
            records,
        )
    }

    /// A logger that calls the importer's callback (or nothing when it is NULL).
    pub(crate) fn importer(
        callback: Option<LoggerCallback>,
        environment: *mut c_void,
        instance_name: &str,
        debug_logging: bool,
    ) -> Self {
        let sink = match callback {
            Some(callback) => Sink::Importer {
                callback,
                environment,
            },
            None => Sink::None,
        };
        Self::with_sink(sink, instance_name, debug_logging)
    }

    /// Every category but the call trace.
    fn enable_all(&mut self) {
        self.enabled = Category::ALL
            .iter()
            .filter(|&&c| c != Category::All)
            .fold(0, |m, c| m | c.bit());
    }

    /// fmi2SetDebugLogging: switches debug logging and selects categories (none = all).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Category]) {
        self.debug_logging = on;
        if categories.is_empty() {
            self.enable_all();
        } else {
            self.enabled = categories.iter().fold(0, |m, c| m | c.bit());
        }
    }

    pub fn enabled(&self, status: Status, category: Category) -> bool {
        if matches!(status, Status::Error | Status::Fatal) {
            return true;
        }
        self.debug_logging
            && (self.enabled & category.bit() != 0 || self.enabled & Category::All.bit() != 0)
    }

    /// Sends one message if its status and category are wanted.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(status, category) {
            return;
        }
        match &self.sink {
            Sink::None => {}
            Sink::Capture(records) => {
                if let Ok(mut records) = records.lock() {
                    records.push(Record {
                        status,
                        category: category.name(),
                        message: message.to_string(),
                    });
                }
            }
            Sink::Importer {
                callback,
                environment,
            } => {
                let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
                let category = CString::new(category.name()).unwrap_or_default();
                // SAFETY: all strings are valid NUL-terminated C strings that outlive the call;
                // the message travels as the argument of "%s", never as the format itself.
                unsafe {
                    callback(
                        *environment,
                        self.instance_name.as_ptr(),
                        status as c_int,
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
        }
    }

    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, Category::StatusWarning, message);
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, Category::StatusError, message);
    }

    pub fn event(&self, message: &str) {
        self.log(Status::Ok, Category::Events, message);
    }

    /// Debug tracing of FMI calls (category logAll); cheap when logging is off.
    pub fn trace(&self, message: impl FnOnce() -> String) {
        if self.enabled(Status::Ok, Category::All) {
            self.log(Status::Ok, Category::All, &message());
        }
    }
}
