//! A minimal FMI 2.0 co-simulation importer: unpacks an `.fmu`, reads the parts of
//! modelDescription.xml a master needs, loads `binaries/linux64/<id>.so` with libloading and
//! drives it through the C API exactly as importers do, with a real variadic logger
//! (`c/logger.c`). The packaging tool, the integration tests and the benchmarks use it;
//! [`packed`] finds and loads the FMUs the packager wrote.

// FMU-state pointers are passed through untouched on purpose: checking what the FMU does with
// foreign or stale ones is part of what the tests drive.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

pub mod packed;

use libloading::Library;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = u32;

/// fmi2Status.
pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

extern "C" {
    fn fmi_importer_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    libc_calloc(n, size)
}
unsafe extern "C" fn free_cb(p: *mut c_void) {
    libc_free(p)
}
extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}

/// The 34 FMI 2.0 common and co-simulation functions, resolved at load time as fmpy and
/// OMSimulator do (a missing one fails the load).
#[allow(non_snake_case)]
pub struct Functions {
    pub fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    pub fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub fmi2SetDebugLogging:
        unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> c_int,
    pub fmi2Instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        c_int,
        c_int,
    ) -> Component,
    pub fmi2FreeInstance: unsafe extern "C" fn(Component),
    pub fmi2SetupExperiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    pub fmi2EnterInitializationMode: unsafe extern "C" fn(Component) -> c_int,
    pub fmi2ExitInitializationMode: unsafe extern "C" fn(Component) -> c_int,
    pub fmi2Terminate: unsafe extern "C" fn(Component) -> c_int,
    pub fmi2Reset: unsafe extern "C" fn(Component) -> c_int,
    pub fmi2GetReal: unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> c_int,
    pub fmi2GetInteger: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> c_int,
    pub fmi2GetBoolean: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> c_int,
    pub fmi2GetString:
        unsafe extern "C" fn(Component, *const Vr, usize, *mut *const c_char) -> c_int,
    pub fmi2SetReal: unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> c_int,
    pub fmi2SetInteger: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> c_int,
    pub fmi2SetBoolean: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> c_int,
    pub fmi2SetString:
        unsafe extern "C" fn(Component, *const Vr, usize, *const *const c_char) -> c_int,
    pub fmi2GetFMUstate: unsafe extern "C" fn(Component, *mut FmuState) -> c_int,
    pub fmi2SetFMUstate: unsafe extern "C" fn(Component, FmuState) -> c_int,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(Component, *mut FmuState) -> c_int,
    pub fmi2SerializedFMUstateSize: unsafe extern "C" fn(Component, FmuState, *mut usize) -> c_int,
    pub fmi2SerializeFMUstate: unsafe extern "C" fn(Component, FmuState, *mut u8, usize) -> c_int,
    pub fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(Component, *const u8, usize, *mut FmuState) -> c_int,
    pub fmi2GetDirectionalDerivative: unsafe extern "C" fn(
        Component,
        *const Vr,
        usize,
        *const Vr,
        usize,
        *const f64,
        *mut f64,
    ) -> c_int,
    pub fmi2SetRealInputDerivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> c_int,
    pub fmi2GetRealOutputDerivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> c_int,
    pub fmi2DoStep: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    pub fmi2CancelStep: unsafe extern "C" fn(Component) -> c_int,
    pub fmi2GetStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub fmi2GetRealStatus: unsafe extern "C" fn(Component, c_int, *mut f64) -> c_int,
    pub fmi2GetIntegerStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub fmi2GetBooleanStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub fmi2GetStringStatus: unsafe extern "C" fn(Component, c_int, *mut *const c_char) -> c_int,
}

/// The names of the 34 functions, in the order of [`Functions`].
pub const FUNCTION_NAMES: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[derive(Debug)]
pub struct Error(pub String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

fn err(message: impl Into<String>) -> Error {
    Error(message.into())
}

/// One ScalarVariable as a master sees it.
#[derive(Clone, Debug)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: Vr,
    pub causality: String,
    pub variability: String,
    pub type_name: String,
    pub unit: Option<String>,
    pub start: Option<String>,
}

/// What the importer reads of modelDescription.xml.
#[derive(Clone, Debug, Default)]
pub struct Description {
    pub model_name: String,
    pub guid: String,
    pub model_identifier: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub variables: Vec<ScalarVariable>,
}

impl Description {
    pub fn parse(xml: &str) -> Result<Self, Error> {
        use quick_xml::events::Event;
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut d = Description {
            stop_time: 1.0,
            step_size: 1e-2,
            ..Default::default()
        };
        let mut current: Option<ScalarVariable> = None;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| err(format!("modelDescription.xml: {e}")))?;
            let (start, empty) = match &event {
                Event::Start(e) => (Some(e.clone()), false),
                Event::Empty(e) => (Some(e.clone()), true),
                Event::End(e) if e.name().as_ref() == b"ScalarVariable" => {
                    d.variables.extend(current.take());
                    (None, false)
                }
                Event::Eof => break,
                _ => (None, false),
            };
            let Some(e) = start else { continue };
            let attr = |key: &str| -> Option<String> {
                e.attributes()
                    .flatten()
                    .find(|a| a.key.as_ref() == key.as_bytes())
                    .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
            };
            let number =
                |key: &str, default: f64| attr(key).and_then(|v| v.parse().ok()).unwrap_or(default);
            match e.name().as_ref() {
                b"fmiModelDescription" => {
                    d.model_name = attr("modelName").unwrap_or_default();
                    d.guid = attr("guid").unwrap_or_default();
                }
                b"CoSimulation" => d.model_identifier = attr("modelIdentifier").unwrap_or_default(),
                b"DefaultExperiment" => {
                    d.start_time = number("startTime", 0.0);
                    d.stop_time = number("stopTime", 1.0);
                    d.step_size = number("stepSize", 1e-2);
                }
                b"ScalarVariable" => {
                    let v = ScalarVariable {
                        name: attr("name").unwrap_or_default(),
                        value_reference: attr("valueReference")
                            .and_then(|v| v.parse().ok())
                            .ok_or_else(|| err("ScalarVariable without valueReference"))?,
                        causality: attr("causality").unwrap_or_else(|| "local".into()),
                        variability: attr("variability").unwrap_or_else(|| "continuous".into()),
                        type_name: String::new(),
                        unit: None,
                        start: None,
                    };
                    if empty {
                        d.variables.push(v);
                    } else {
                        current = Some(v);
                    }
                }
                name @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                    if let Some(v) = current.as_mut() {
                        v.type_name = String::from_utf8_lossy(name).into_owned();
                        v.unit = attr("unit");
                        v.start = attr("start");
                    }
                }
                _ => {}
            }
        }
        Ok(d)
    }

    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, Error> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| err(format!("no variable {name}")))
    }

    pub fn vr(&self, name: &str) -> Result<Vr, Error> {
        self.variable(name).map(|v| v.value_reference)
    }
}

/// Unpacks an `.fmu` (a zip) into `into`, refusing entries that would escape it.
pub fn unpack(fmu: &Path, into: &Path) -> Result<(), Error> {
    let file = std::fs::File::open(fmu).map_err(|e| err(format!("{}: {e}", fmu.display())))?;
    let mut archive =
        zip::ZipArchive::new(file).map_err(|e| err(format!("{}: {e}", fmu.display())))?;
    archive
        .extract(into)
        .map_err(|e| err(format!("unpacking {}: {e}", fmu.display())))
}

/// A loaded FMU binary with its description.
pub struct Fmu {
    pub dir: PathBuf,
    pub description: Description,
    pub functions: Functions,
    _library: Library,
}

// The function table holds plain C function pointers; the library stays loaded with it.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

impl Fmu {
    /// Loads an unpacked FMU folder.
    pub fn load(dir: &Path) -> Result<Self, Error> {
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| err(format!("{}: {e}", dir.display())))?;
        let description = Description::parse(&xml)?;
        let binary = dir
            .join("binaries/linux64")
            .join(format!("{}.so", description.model_identifier));
        Self::load_binary(dir, description, &binary)
    }

    /// Loads a binary with a given description (used to test a binary before packing).
    pub fn load_binary(dir: &Path, description: Description, binary: &Path) -> Result<Self, Error> {
        // SAFETY: loading a shared library runs its initialisers; an FMU binary is trusted code.
        let library = unsafe { Library::new(binary) }
            .map_err(|e| err(format!("{}: {e}", binary.display())))?;
        macro_rules! resolve {
            ($($name:ident),*) => {
                Functions {
                    // SAFETY: each symbol is declared with its FMI 2.0 signature.
                    $($name: *unsafe { library.get(concat!(stringify!($name), "\0").as_bytes()) }
                        .map_err(|e| err(format!("{}: missing {}: {e}", binary.display(), stringify!($name))))?,)*
                }
            };
        }
        let functions = resolve!(
            fmi2GetTypesPlatform,
            fmi2GetVersion,
            fmi2SetDebugLogging,
            fmi2Instantiate,
            fmi2FreeInstance,
            fmi2SetupExperiment,
            fmi2EnterInitializationMode,
            fmi2ExitInitializationMode,
            fmi2Terminate,
            fmi2Reset,
            fmi2GetReal,
            fmi2GetInteger,
            fmi2GetBoolean,
            fmi2GetString,
            fmi2SetReal,
            fmi2SetInteger,
            fmi2SetBoolean,
            fmi2SetString,
            fmi2GetFMUstate,
            fmi2SetFMUstate,
            fmi2FreeFMUstate,
            fmi2SerializedFMUstateSize,
            fmi2SerializeFMUstate,
            fmi2DeSerializeFMUstate,
            fmi2GetDirectionalDerivative,
            fmi2SetRealInputDerivatives,
            fmi2GetRealOutputDerivatives,
            fmi2DoStep,
            fmi2CancelStep,
            fmi2GetStatus,
            fmi2GetRealStatus,
            fmi2GetIntegerStatus,
            fmi2GetBooleanStatus,
            fmi2GetStringStatus
        );
        Ok(Fmu {
            dir: dir.to_path_buf(),
            description,
            functions,
            _library: library,
        })
    }

    /// The resources folder as an importer passes it: `file:///abs/path/resources`.
    pub fn resource_uri(&self) -> String {
        let path = std::fs::canonicalize(self.dir.join("resources"))
            .unwrap_or_else(|_| self.dir.join("resources"));
        format!("file://{}", path.display().to_string().replace(' ', "%20"))
    }

    pub fn types_platform(&self) -> String {
        unsafe { CStr::from_ptr((self.functions.fmi2GetTypesPlatform)()) }
            .to_string_lossy()
            .into_owned()
    }

    pub fn version(&self) -> String {
        unsafe { CStr::from_ptr((self.functions.fmi2GetVersion)()) }
            .to_string_lossy()
            .into_owned()
    }

    /// Instantiates with the description's GUID and the real resource location.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Instance<'_>, Error> {
        self.instantiate_with(
            name,
            &self.description.guid,
            &self.resource_uri(),
            logging_on,
        )
    }

    pub fn instantiate_with(
        &self,
        name: &str,
        guid: &str,
        resources: &str,
        logging_on: bool,
    ) -> Result<Instance<'_>, Error> {
        let messages = Arc::new(Mutex::new(Vec::new()));
        let mut env = Box::new(Environment {
            sink,
            user: Arc::as_ptr(&messages) as *mut c_void,
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(fmi_importer_logger),
            allocate_memory: Some(calloc_cb),
            free_memory: Some(free_cb),
            step_finished: None,
            component_environment: &mut *env as *mut Environment as *mut c_void,
        });
        let (name_c, guid_c, res_c) = (cstring(name), cstring(guid), cstring(resources));
        // SAFETY: all pointers are valid for the call; the FMU copies what it keeps.
        let c = unsafe {
            (self.functions.fmi2Instantiate)(
                name_c.as_ptr(),
                1,
                guid_c.as_ptr(),
                res_c.as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        drop(callbacks); // the standard says the FMU copies the struct; prove it
        if c.is_null() {
            let log = messages
                .lock()
                .map(|m| {
                    m.iter()
                        .map(|m: &Message| m.message.clone())
                        .collect::<Vec<_>>()
                        .join("; ")
                })
                .unwrap_or_default();
            return Err(err(format!("fmi2Instantiate returned NULL: {log}")));
        }
        Ok(Instance {
            fmu: self,
            component: c,
            _env: env,
            messages,
        })
    }
}

fn cstring(s: &str) -> CString {
    CString::new(s).unwrap_or_default()
}

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub message: String,
}

#[repr(C)]
struct Environment {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

unsafe extern "C" fn sink(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let messages = &*(user as *const Mutex<Vec<Message>>);
    let text = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    if let Ok(mut m) = messages.lock() {
        m.push(Message {
            instance: text(instance),
            status,
            category: text(category),
            message: text(message),
        });
    }
}

/// A live instance; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub component: Component,
    _env: Box<Environment>,
    messages: Arc<Mutex<Vec<Message>>>,
}

// Instances move between threads as libcosim moves them; the FMU promises no thread affinity.
unsafe impl Send for Instance<'_> {}

fn check(status: c_int, what: &str) -> Result<c_int, Error> {
    if status <= WARNING {
        Ok(status)
    } else {
        Err(err(format!("{what} returned status {status}")))
    }
}

impl<'a> Instance<'a> {
    pub fn f(&self) -> &'a Functions {
        &self.fmu.functions
    }

    /// The messages logged so far.
    pub fn messages(&self) -> Vec<Message> {
        self.messages.lock().map(|m| m.clone()).unwrap_or_default()
    }

    pub fn clear_messages(&self) {
        if let Ok(mut m) = self.messages.lock() {
            m.clear();
        }
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.message.clone())
            .unwrap_or_default()
    }

    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> c_int {
        unsafe {
            (self.f().fmi2SetupExperiment)(
                self.component,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_initialization_mode(&self) -> c_int {
        unsafe { (self.f().fmi2EnterInitializationMode)(self.component) }
    }

    pub fn exit_initialization_mode(&self) -> c_int {
        unsafe { (self.f().fmi2ExitInitializationMode)(self.component) }
    }

    /// SetupExperiment, Enter- and ExitInitializationMode in one, failing on any error.
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        check(self.setup_experiment(start, stop), "fmi2SetupExperiment")?;
        check(
            self.enter_initialization_mode(),
            "fmi2EnterInitializationMode",
        )?;
        check(
            self.exit_initialization_mode(),
            "fmi2ExitInitializationMode",
        )?;
        Ok(())
    }

    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        unsafe { (self.f().fmi2DoStep)(self.component, t, h, 1) }
    }

    pub fn terminate(&self) -> c_int {
        unsafe { (self.f().fmi2Terminate)(self.component) }
    }

    pub fn reset(&self) -> c_int {
        unsafe { (self.f().fmi2Reset)(self.component) }
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> c_int {
        let owned: Vec<CString> = categories.iter().map(|c| cstring(c)).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            (self.f().fmi2SetDebugLogging)(
                self.component,
                c_int::from(on),
                ptrs.len(),
                ptrs.as_ptr(),
            )
        }
    }

    pub fn get_real(&self, vrs: &[Vr]) -> Result<Vec<f64>, (c_int, String)> {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetReal)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        if s <= WARNING {
            Ok(out)
        } else {
            Err((s, self.last_message()))
        }
    }

    pub fn set_real(&self, vrs: &[Vr], values: &[f64]) -> c_int {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.f().fmi2SetReal)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer(&self, vrs: &[Vr]) -> Result<Vec<c_int>, (c_int, String)> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetInteger)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        if s <= WARNING {
            Ok(out)
        } else {
            Err((s, self.last_message()))
        }
    }

    pub fn set_integer(&self, vrs: &[Vr], values: &[c_int]) -> c_int {
        unsafe {
            (self.f().fmi2SetInteger)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }

    pub fn get_boolean(&self, vrs: &[Vr]) -> Result<Vec<bool>, (c_int, String)> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        if s <= WARNING {
            Ok(out.into_iter().map(|b| b != 0).collect())
        } else {
            Err((s, self.last_message()))
        }
    }

    pub fn set_boolean(&self, vrs: &[Vr], values: &[bool]) -> c_int {
        let ints: Vec<c_int> = values.iter().map(|&b| c_int::from(b)).collect();
        unsafe { (self.f().fmi2SetBoolean)(self.component, vrs.as_ptr(), vrs.len(), ints.as_ptr()) }
    }

    pub fn get_string(&self, vrs: &[Vr]) -> Result<Vec<String>, (c_int, String)> {
        let mut out = vec![std::ptr::null(); vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetString)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        if s <= WARNING {
            Ok(out
                .into_iter()
                .map(|p| {
                    if p.is_null() {
                        String::new()
                    } else {
                        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                    }
                })
                .collect())
        } else {
            Err((s, self.last_message()))
        }
    }

    pub fn set_string(&self, vrs: &[Vr], values: &[&str]) -> c_int {
        let owned: Vec<CString> = values.iter().map(|v| cstring(v)).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.f().fmi2SetString)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
    }

    pub fn get_state(&self, state: &mut FmuState) -> c_int {
        unsafe { (self.f().fmi2GetFMUstate)(self.component, state) }
    }

    pub fn set_state(&self, state: FmuState) -> c_int {
        unsafe { (self.f().fmi2SetFMUstate)(self.component, state) }
    }

    pub fn free_state(&self, state: &mut FmuState) -> c_int {
        unsafe { (self.f().fmi2FreeFMUstate)(self.component, state) }
    }

    pub fn serialize_state(&self, state: FmuState) -> Result<Vec<u8>, c_int> {
        let mut size = 0usize;
        let s = unsafe { (self.f().fmi2SerializedFMUstateSize)(self.component, state, &mut size) };
        if s > WARNING {
            return Err(s);
        }
        let mut bytes = vec![0u8; size];
        let s = unsafe {
            (self.f().fmi2SerializeFMUstate)(self.component, state, bytes.as_mut_ptr(), size)
        };
        if s > WARNING {
            Err(s)
        } else {
            Ok(bytes)
        }
    }

    pub fn deserialize_state(&self, bytes: &[u8], state: &mut FmuState) -> c_int {
        unsafe {
            (self.f().fmi2DeSerializeFMUstate)(self.component, bytes.as_ptr(), bytes.len(), state)
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.f().fmi2FreeInstance)(self.component) }
    }
}
