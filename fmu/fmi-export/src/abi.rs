//! The C ABI of FMI 2.0 (fmi2Functions.h, fmi2FunctionTypes.h, fmi2TypesPlatform.h).
//!
//! Each function here turns the importer's pointers into Rust values, checks them, runs the
//! state-machine guard and calls [`Instance`] inside `catch_unwind`, so that no panic ever
//! crosses the C boundary. [`crate::export_fmu!`] gives them their exported names.

use super::instance::{Instance, StateHandle};
use super::logger::{LoggerCallback, Status};
use super::state::Function;
use super::uri::file_uri_to_path;
use super::variables::{Scalar, VariableType};
use super::{Context, FmuModel, Logger, ModelDescription};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;

/// fmi2CallbackFunctions, copied at instantiation.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerCallback>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// fmi2Type value of co-simulation.
const FMI2_COSIMULATION: c_int = 1;
/// fmi2StatusKind values.
const DO_STEP_STATUS: c_int = 0;
const PENDING_STATUS: c_int = 1;
const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

/// An instance as the importer holds it: the instance and the buffers whose pointers
/// fmi2GetString hands out (valid until the next call, as the standard says).
pub struct Slave<M: FmuModel> {
    instance: Instance<M>,
    strings: Vec<CString>,
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Runs one entry point against an instance: null check, state guard, panic catching.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same model and not freed.
unsafe fn call<M: FmuModel>(
    c: Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Slave<M>) -> Status,
) -> c_int {
    if c.is_null() {
        return Status::Error as c_int;
    }
    let slave = c as *mut Slave<M>;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let slave = &mut *slave;
        match slave.instance.allow(function, name) {
            Ok(()) => body(slave),
            Err(status) => status,
        }
    }));
    match result {
        Ok(status) => status as c_int,
        Err(payload) => {
            let instance = &mut (*slave).instance;
            instance.fail(
                name,
                &format!("internal error (caught panic: {})", panic_text(&*payload)),
            );
            Status::Error as c_int
        }
    }
}

/// A slice from an importer's array; a null array is legal only with length 0.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn c_text(ptr: *const c_char) -> Option<String> {
    (!ptr.is_null()).then(|| CStr::from_ptr(ptr).to_string_lossy().into_owned())
}

fn null_array<M: FmuModel>(slave: &Slave<M>, function: &str, what: &str) -> Status {
    slave.instance.logger.error(&format!(
        "{function}: {what} is NULL but its length is not 0"
    ));
    Status::Error
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Pointer arguments as the FMI 2.0 standard defines them for fmi2Instantiate.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: FmuModel>(
    description: &'static ModelDescription,
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let (callback, environment) = match functions.as_ref() {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        let name = c_text(instance_name);
        let logger = Logger::importer(
            callback,
            environment,
            name.as_deref().unwrap_or("?"),
            logging_on != 0,
        );
        let fail = |message: String| {
            logger.error(&format!("fmi2Instantiate: {message}; no instance was made"));
            std::ptr::null_mut()
        };
        let Some(name) = name else {
            return fail("instanceName is NULL".into());
        };
        if fmu_type != FMI2_COSIMULATION {
            return fail(format!(
                "fmuType {fmu_type} was requested, but {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                description.info.name
            ));
        }
        match c_text(guid) {
            Some(g) if g == description.guid => {}
            Some(g) => {
                return fail(format!(
                "GUID {g} does not match this binary's {} (modelDescription.xml and binary differ)",
                description.guid
            ))
            }
            None => return fail("fmuGUID is NULL".into()),
        }
        let resource_dir = match c_text(resource_location).map(|uri| file_uri_to_path(&uri)) {
            Some(Ok(path)) => Some(path),
            Some(Err(reason)) => {
                logger.warning(&format!(
                    "fmi2Instantiate: fmuResourceLocation ignored: {reason}"
                ));
                None
            }
            None => None,
        };
        let context = Context {
            instance_name: name,
            resource_dir,
            ..Context::default()
        };
        match Instance::<M>::new(description, logger.clone(), context) {
            Ok(instance) => Box::into_raw(Box::new(Slave {
                instance,
                strings: Vec::new(),
            })) as Component,
            Err(error) => fail(error.to_string()),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: Component) {
    if c.is_null() {
        return;
    }
    let slave = c as *mut Slave<M>;
    if !Function::FreeInstance.allows((*slave).instance.state()) {
        (*slave)
            .instance
            .logger
            .error("fmi2FreeInstance: the instance is in a state that forbids freeing it");
        return;
    }
    // Dropping frees the instance and every FMU state it still owns.
    let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(slave))));
}

/// # Safety
/// FMI 2.0 argument rules for fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: Component,
    logging_on: c_int,
    n: usize,
    categories: *const *const c_char,
) -> c_int {
    call::<M>(c, Function::SetDebugLogging, "fmi2SetDebugLogging", |s| {
        let Some(list) = slice(categories, n) else {
            return null_array(s, "fmi2SetDebugLogging", "categories[]");
        };
        let mut names = Vec::with_capacity(n);
        for &p in list {
            match c_text(p) {
                Some(name) => names.push(name),
                None => return null_array(s, "fmi2SetDebugLogging", "a category name"),
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        s.instance.set_debug_logging(logging_on != 0, &refs)
    })
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn setup_experiment<M: FmuModel>(
    c: Component,
    tolerance_defined: c_int,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: c_int,
    stop_time: f64,
) -> c_int {
    call::<M>(c, Function::SetupExperiment, "fmi2SetupExperiment", |s| {
        s.instance.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: Component) -> c_int {
    call::<M>(
        c,
        Function::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |s| s.instance.enter_initialization_mode(),
    )
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: Component) -> c_int {
    call::<M>(
        c,
        Function::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |s| s.instance.exit_initialization_mode(),
    )
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn terminate<M: FmuModel>(c: Component) -> c_int {
    call::<M>(c, Function::Terminate, "fmi2Terminate", |s| {
        s.instance.terminate()
    })
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn reset<M: FmuModel>(c: Component) -> c_int {
    call::<M>(c, Function::Reset, "fmi2Reset", |s| s.instance.reset())
}

/// fmi2GetReal/Integer/Boolean/String.
///
/// # Safety
/// `vr` and `value` are null or arrays of `n` elements.
pub unsafe fn get_values<M: FmuModel, T>(
    c: Component,
    name: &'static str,
    ty: VariableType,
    vr: *const ValueReference,
    n: usize,
    value: *mut T,
    convert: impl Fn(&Scalar) -> T,
) -> c_int {
    call::<M>(c, Function::GetValues, name, |s| {
        let Some(vrs) = slice(vr, n) else {
            return null_array(s, name, "vr[]");
        };
        let Some(out) = slice_mut(value, n) else {
            return null_array(s, name, "value[]");
        };
        s.instance.get(name, ty, vrs, out, convert)
    })
}

/// fmi2GetString: the returned pointers stay valid until the next call on the instance.
///
/// # Safety
/// `vr` and `value` are null or arrays of `n` elements.
pub unsafe fn get_strings<M: FmuModel>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut *const c_char,
) -> c_int {
    const NAME: &str = "fmi2GetString";
    call::<M>(c, Function::GetValues, NAME, |s| {
        let Some(vrs) = slice(vr, n) else {
            return null_array(s, NAME, "vr[]");
        };
        let Some(out) = slice_mut(value, n) else {
            return null_array(s, NAME, "value[]");
        };
        let mut texts = vec![String::new(); n];
        let status = s
            .instance
            .get(NAME, VariableType::String, vrs, &mut texts, |x| match x {
                Scalar::String(t) => t.clone(),
                _ => String::new(),
            });
        if status <= Status::Warning {
            s.strings = texts
                .into_iter()
                .map(|t| CString::new(t.replace('\0', " ")).unwrap_or_default())
                .collect();
            for (slot, text) in out.iter_mut().zip(&s.strings) {
                *slot = text.as_ptr();
            }
        }
        status
    })
}

/// fmi2SetReal/Integer/Boolean.
///
/// # Safety
/// `vr` and `value` are null or arrays of `n` elements.
pub unsafe fn set_values<M: FmuModel, T: Copy>(
    c: Component,
    name: &'static str,
    ty: VariableType,
    vr: *const ValueReference,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Scalar,
) -> c_int {
    call::<M>(c, Function::SetValues, name, |s| {
        let Some(vrs) = slice(vr, n) else {
            return null_array(s, name, "vr[]");
        };
        let Some(input) = slice(value, n) else {
            return null_array(s, name, "value[]");
        };
        let scalars = input.iter().map(|&x| convert(x)).collect();
        s.instance.set(name, ty, vrs, scalars)
    })
}

/// # Safety
/// `vr` and `value` are null or arrays of `n` elements; each string is NUL-terminated.
pub unsafe fn set_strings<M: FmuModel>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const *const c_char,
) -> c_int {
    const NAME: &str = "fmi2SetString";
    call::<M>(c, Function::SetValues, NAME, |s| {
        let Some(vrs) = slice(vr, n) else {
            return null_array(s, NAME, "vr[]");
        };
        let Some(input) = slice(value, n) else {
            return null_array(s, NAME, "value[]");
        };
        let mut scalars = Vec::with_capacity(n);
        for &p in input {
            match c_text(p) {
                Some(t) => scalars.push(Scalar::String(t)),
                None => return null_array(s, NAME, "a string value"),
            }
        }
        s.instance.set(NAME, VariableType::String, vrs, scalars)
    })
}

/// # Safety
/// `state` is null or points to a null or live FMU state of this instance.
pub unsafe fn get_fmu_state<M: FmuModel>(c: Component, state: *mut FmuState) -> c_int {
    call::<M>(c, Function::FmuState, "fmi2GetFMUstate", |s| {
        let Some(slot) = state.as_mut() else {
            return null_array(s, "fmi2GetFMUstate", "FMUstate*");
        };
        let mut handle = *slot as StateHandle<M>;
        let status = s.instance.get_state(&mut handle);
        *slot = handle as FmuState;
        status
    })
}

/// # Safety
/// `state` is checked against the instance's live FMU states before use.
pub unsafe fn set_fmu_state<M: FmuModel>(c: Component, state: FmuState) -> c_int {
    call::<M>(c, Function::FmuState, "fmi2SetFMUstate", |s| {
        s.instance.set_state(state as StateHandle<M>)
    })
}

/// # Safety
/// `state` is null or points to an FMU state pointer.
pub unsafe fn free_fmu_state<M: FmuModel>(c: Component, state: *mut FmuState) -> c_int {
    call::<M>(c, Function::FmuState, "fmi2FreeFMUstate", |s| {
        let Some(slot) = state.as_mut() else {
            return null_array(s, "fmi2FreeFMUstate", "FMUstate*");
        };
        let mut handle = *slot as StateHandle<M>;
        let status = s.instance.free_state(&mut handle);
        *slot = handle as FmuState;
        status
    })
}

/// # Safety
/// `size` is null or writable.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> c_int {
    const NAME: &str = "fmi2SerializedFMUstateSize";
    call::<M>(c, Function::FmuState, NAME, |s| {
        let Some(out) = size.as_mut() else {
            return null_array(s, NAME, "size*");
        };
        match s.instance.serialize_state(state as StateHandle<M>) {
            Ok(bytes) => {
                *out = bytes.len();
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// `bytes` is null or an array of `size` bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: Component,
    state: FmuState,
    bytes: *mut u8,
    size: usize,
) -> c_int {
    const NAME: &str = "fmi2SerializeFMUstate";
    call::<M>(c, Function::FmuState, NAME, |s| {
        let Some(out) = slice_mut(bytes, size) else {
            return null_array(s, NAME, "serializedState[]");
        };
        match s.instance.serialize_state(state as StateHandle<M>) {
            Ok(data) if data.len() <= out.len() => {
                out[..data.len()].copy_from_slice(&data);
                Status::Ok
            }
            Ok(data) => {
                s.instance.logger.error(&format!(
                    "{NAME}: the buffer has {size} bytes but the state needs {}",
                    data.len()
                ));
                Status::Error
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// `bytes` is null or an array of `size` bytes; `state` null or an FMU state pointer.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: Component,
    bytes: *const u8,
    size: usize,
    state: *mut FmuState,
) -> c_int {
    const NAME: &str = "fmi2DeSerializeFMUstate";
    call::<M>(c, Function::FmuState, NAME, |s| {
        let Some(data) = slice(bytes, size) else {
            return null_array(s, NAME, "serializedState[]");
        };
        let Some(slot) = state.as_mut() else {
            return null_array(s, NAME, "FMUstate*");
        };
        let mut handle = *slot as StateHandle<M>;
        let status = s.instance.deserialize_state(data, &mut handle);
        *slot = handle as FmuState;
        status
    })
}

/// Entry points of capabilities the FMU declares it does not have: a clear error.
///
/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn unsupported<M: FmuModel>(
    c: Component,
    function: Function,
    name: &'static str,
    why: &'static str,
) -> c_int {
    call::<M>(c, function, name, |s| {
        s.instance.logger.error(&format!("{name}: {why}"));
        Status::Error
    })
}

/// # Safety
/// `c` is null or a live instance of this model.
pub unsafe fn do_step<M: FmuModel>(c: Component, current: f64, step: f64) -> c_int {
    call::<M>(c, Function::DoStep, "fmi2DoStep", |s| {
        s.instance.do_step(current, step)
    })
}

/// fmi2Get*Status: what this synchronous slave can tell; the rest is fmi2Discard.
///
/// # Safety
/// `value` is null or writable.
pub unsafe fn get_status<M: FmuModel, T>(
    c: Component,
    name: &'static str,
    kind: c_int,
    value: *mut T,
    answer: impl Fn(&Instance<M>, c_int) -> Option<T>,
) -> c_int {
    call::<M>(c, Function::GetStatus, name, |s| {
        let Some(out) = value.as_mut() else {
            return null_array(s, name, "value*");
        };
        match answer(&s.instance, kind) {
            Some(v) => {
                *out = v;
                Status::Ok
            }
            None => {
                s.instance.logger.log(
                    Status::Discard,
                    super::Category::StatusDiscard,
                    &format!(
                        "{name}: status kind {kind} is not available from this synchronous slave"
                    ),
                );
                Status::Discard
            }
        }
    })
}

/// fmi2GetStatus(fmi2DoStepStatus): a step never stays pending here.
pub fn do_step_status<M: FmuModel>(_: &Instance<M>, kind: c_int) -> Option<c_int> {
    (kind == DO_STEP_STATUS || kind == PENDING_STATUS).then_some(Status::Ok as c_int)
}

pub fn real_status<M: FmuModel>(instance: &Instance<M>, kind: c_int) -> Option<f64> {
    (kind == LAST_SUCCESSFUL_TIME).then(|| instance.last_successful_time())
}

pub fn boolean_status<M: FmuModel>(instance: &Instance<M>, kind: c_int) -> Option<c_int> {
    (kind == TERMINATED).then(|| c_int::from(instance.terminate_requested()))
}

pub fn no_status<M: FmuModel, T>(_: &Instance<M>, _: c_int) -> Option<T> {
    None
}

/// The CancelStep guard alone decides: no step is ever in progress in this layer.
pub const NOT_ASYNC: &str = "the FMU steps synchronously, so there is never a step to cancel";

/// Emits the 34 FMI 2.0 common and co-simulation functions for `$model` under their exact
/// names. Use it once in the cdylib crate of the FMU.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_entry_points {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use std::ffi::{c_char, c_int};
            use $crate::abi::{self, Component, FmuState, ValueReference, CallbackFunctions};
            use $crate::{Function, Scalar, VariableType, FmuModel, ModelDescription};

            type M = $model;

            fn description() -> &'static ModelDescription {
                static DESCRIPTION: std::sync::OnceLock<ModelDescription> = std::sync::OnceLock::new();
                DESCRIPTION.get_or_init(|| {
                    ModelDescription::new(<M as FmuModel>::info())
                        .expect("the model's variable table is inconsistent")
                })
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char { abi::get_types_platform() }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char { abi::get_version() }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: Component, on: c_int, n: usize, categories: *const *const c_char) -> c_int {
                abi::set_debug_logging::<M>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(name: *const c_char, fmu_type: c_int, guid: *const c_char, resources: *const c_char, functions: *const CallbackFunctions, visible: c_int, logging_on: c_int) -> Component {
                let Ok(description) = std::panic::catch_unwind(description) else { return std::ptr::null_mut() };
                abi::instantiate::<M>(description, name, fmu_type, guid, resources, functions, visible, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) { abi::free_instance::<M>(c) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(c: Component, tol_defined: c_int, tol: f64, start: f64, stop_defined: c_int, stop: f64) -> c_int {
                abi::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> c_int { abi::enter_initialization_mode::<M>(c) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> c_int { abi::exit_initialization_mode::<M>(c) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Component) -> c_int { abi::terminate::<M>(c) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Component) -> c_int { abi::reset::<M>(c) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(c: Component, vr: *const ValueReference, n: usize, value: *mut f64) -> c_int {
                abi::get_values::<M, f64>(c, "fmi2GetReal", VariableType::Real, vr, n, value, |s| match s { Scalar::Real(x) => *x, _ => 0.0 })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(c: Component, vr: *const ValueReference, n: usize, value: *mut c_int) -> c_int {
                abi::get_values::<M, c_int>(c, "fmi2GetInteger", VariableType::Integer, vr, n, value, |s| match s { Scalar::Integer(x) => *x, _ => 0 })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(c: Component, vr: *const ValueReference, n: usize, value: *mut c_int) -> c_int {
                abi::get_values::<M, c_int>(c, "fmi2GetBoolean", VariableType::Boolean, vr, n, value, |s| match s { Scalar::Boolean(x) => c_int::from(*x), _ => 0 })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(c: Component, vr: *const ValueReference, n: usize, value: *mut *const c_char) -> c_int {
                abi::get_strings::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(c: Component, vr: *const ValueReference, n: usize, value: *const f64) -> c_int {
                abi::set_values::<M, f64>(c, "fmi2SetReal", VariableType::Real, vr, n, value, Scalar::Real)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(c: Component, vr: *const ValueReference, n: usize, value: *const c_int) -> c_int {
                abi::set_values::<M, c_int>(c, "fmi2SetInteger", VariableType::Integer, vr, n, value, Scalar::Integer)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(c: Component, vr: *const ValueReference, n: usize, value: *const c_int) -> c_int {
                abi::set_values::<M, c_int>(c, "fmi2SetBoolean", VariableType::Boolean, vr, n, value, |x| Scalar::Boolean(x != 0))
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(c: Component, vr: *const ValueReference, n: usize, value: *const *const c_char) -> c_int {
                abi::set_strings::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> c_int { abi::get_fmu_state::<M>(c, state) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> c_int { abi::set_fmu_state::<M>(c, state) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> c_int { abi::free_fmu_state::<M>(c, state) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: Component, state: FmuState, size: *mut usize) -> c_int {
                abi::serialized_fmu_state_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: Component, state: FmuState, bytes: *mut u8, size: usize) -> c_int {
                abi::serialize_fmu_state::<M>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: Component, bytes: *const u8, size: usize, state: *mut FmuState) -> c_int {
                abi::deserialize_fmu_state::<M>(c, bytes, size, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: Component, _unknowns: *const ValueReference, _n_unknowns: usize, _knowns: *const ValueReference, _n_knowns: usize, _dv_known: *const f64, _dv_unknown: *mut f64) -> c_int {
                abi::unsupported::<M>(c, Function::GetDirectionalDerivative, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false: this FMU provides no directional derivatives")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(c: Component, _vr: *const ValueReference, _n: usize, _order: *const c_int, _value: *const f64) -> c_int {
                abi::unsupported::<M>(c, Function::SetRealInputDerivatives, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false: input derivatives are not used")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(c: Component, _vr: *const ValueReference, _n: usize, _order: *const c_int, _value: *mut f64) -> c_int {
                abi::unsupported::<M>(c, Function::GetRealOutputDerivatives, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0: no output derivatives are provided")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: Component, current: f64, step: f64, _no_prior: c_int) -> c_int { abi::do_step::<M>(c, current, step) }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> c_int {
                abi::unsupported::<M>(c, Function::CancelStep, "fmi2CancelStep", abi::NOT_ASYNC)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, value: *mut c_int) -> c_int {
                abi::get_status::<M, c_int>(c, "fmi2GetStatus", kind, value, abi::do_step_status)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> c_int {
                abi::get_status::<M, f64>(c, "fmi2GetRealStatus", kind, value, abi::real_status)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Component, kind: c_int, value: *mut c_int) -> c_int {
                abi::get_status::<M, c_int>(c, "fmi2GetIntegerStatus", kind, value, abi::no_status)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, kind: c_int, value: *mut c_int) -> c_int {
                abi::get_status::<M, c_int>(c, "fmi2GetBooleanStatus", kind, value, abi::boolean_status)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: Component, kind: c_int, value: *mut *const c_char) -> c_int {
                abi::get_status::<M, *const c_char>(c, "fmi2GetStringStatus", kind, value, abi::no_status)
            }
        }
    };
}
