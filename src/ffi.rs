//! The C ABI: every `extern "C"` function of FMI 2.0 Co-Simulation, and all of the
//! workspace's `unsafe` code (the FMI glue, `cablerobot_fmi`, and the core forbid it).
//!
//! Each function has the same shape: check the pointers (a NULL array with n > 0, a NULL
//! out-pointer or a misaligned pointer is an `fmi2Error` with a logger message, never a
//! dereference), turn them into slices and strings, call the safe [`Instance`] method inside
//! `catch_unwind` (a panic becomes `fmi2Fatal` and poisons the instance) and return its status.
//! An `fmi2Component` is a `Box<Instance>` handed out as a raw pointer by `fmi2Instantiate` and
//! taken back by `fmi2FreeInstance`; an `fmi2FMUstate` is a `Box<SavedState>`.
//!
//! No global mutable state: many instances can run on different threads at once (each
//! instance is used by one thread at a time, as FMI requires).

#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::fmi::instance::{HostLogger, Instance, SavedState, Status};
use crate::fmi::model::Category;
use std::any::Any;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

type Component = *mut c_void;
type FmuState = *mut c_void;
type Real = f64;
type Integer = c_int;
type Boolean = c_int;
type VR = u32;
type Str = *const c_char;

/// fmi2CallbackLogger: variadic, called here as `logger(env, name, status, category, "%s", msg)`.
type LoggerFn = unsafe extern "C" fn(*mut c_void, Str, c_int, Str, Str, ...);

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<LoggerFn>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    component_environment: *mut c_void,
}

struct CLogger {
    f: LoggerFn,
    env: *mut c_void,
}

// SAFETY: the host owns the logger and its environment and calls this instance from one thread
// at a time; the pointer is only passed back to the host's own function.
unsafe impl Send for CLogger {}

fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl HostLogger for CLogger {
    fn log(&self, instance_name: &str, status: Status, category: &str, message: &str) {
        let name = c_text(instance_name);
        let cat = c_text(category);
        let msg = c_text(message);
        // SAFETY: all strings are NUL-terminated and live across the call; "%s" consumes
        // exactly the one vararg given.
        unsafe {
            (self.f)(
                self.env,
                name.as_ptr(),
                status as c_int,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        }
    }
}

fn panic_text(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `c`, catching panics.
fn with_instance(c: Component, func: &str, f: impl FnOnce(&mut Instance) -> Status) -> c_int {
    if c.is_null() || !(c as *const Instance).is_aligned() {
        return Status::Error as c_int;
    }
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from fmi2Instantiate (Box<Instance>) and is not freed; FMI forbids
        // concurrent calls on one instance.
        let inst = unsafe { &mut *(c as *mut Instance) };
        inst.begin_call();
        let s = f(inst);
        inst.end_call(s)
    }));
    match r {
        Ok(s) => s as c_int,
        Err(p) => {
            let what = panic_text(p.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panicking borrow has ended.
                let inst = unsafe { &mut *(c as *mut Instance) };
                inst.poison(func, &what);
            }));
            Status::Fatal as c_int
        }
    }
}

/// A slice from a C array; `None` when `p` is NULL (or misaligned) with n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || !p.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: the host promises `n` readable elements at `p` (FMI contract).
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array; `None` when `p` is NULL (or misaligned) with n > 0.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || !p.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: the host promises `n` writable elements at `p`.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A UTF-8 string from a C string; `None` for NULL or invalid UTF-8.
unsafe fn text<'a>(p: Str) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the host passes NUL-terminated strings.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

fn null_arg(inst: &mut Instance, func: &str, what: &str) -> Status {
    inst.refuse_call(func, &format!("{what} is NULL"))
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> Str {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> Str {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Str,
    fmu_type: c_int,
    guid: Str,
    resource_location: Str,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL and aligned; the host passes a valid struct.
        let cb = unsafe { &*functions };
        let logger: Option<Box<dyn HostLogger>> = cb.logger.map(|f| {
            Box::new(CLogger {
                f,
                env: cb.component_environment,
            }) as Box<dyn HostLogger>
        });
        // SAFETY: NUL-terminated strings from the host, or NULL.
        let name = unsafe { text(instance_name) };
        let Some(name) = name else {
            if let Some(l) = &logger {
                l.log(
                    "?",
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: instanceName is NULL or not UTF-8",
                );
            }
            return std::ptr::null_mut();
        };
        // SAFETY: as above.
        let Some(guid) = (unsafe { text(guid) }) else {
            if let Some(l) = &logger {
                l.log(
                    name,
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: fmuGUID is NULL or not UTF-8",
                );
            }
            return std::ptr::null_mut();
        };
        // SAFETY: as above.
        let resources = unsafe { text(resource_location) };
        crate::log::live::set_pin_hook(pin_library);
        let Some(live) = LiveGuard::enter() else {
            if let Some(l) = &logger {
                l.log(
                    name,
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: the library is being unloaded",
                );
            }
            return std::ptr::null_mut();
        };
        match Instance::new(name, fmu_type, guid, resources, logger, logging_on != 0) {
            Ok(inst) => {
                live.keep();
                Box::into_raw(Box::new(inst)) as Component
            }
            Err((e, logger)) => {
                if let Some(l) = &logger {
                    l.log(name, Status::Error, Category::Error.name(), &e.to_string());
                }
                std::ptr::null_mut()
            }
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if c.is_null() || !(c as *const Instance).is_aligned() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from fmi2Instantiate and is freed exactly once (FMI contract).
        let inst = unsafe { Box::from_raw(c as *mut Instance) };
        inst.free();
    }));
    instance_freed();
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const Str,
) -> c_int {
    const F: &str = "fmi2SetDebugLogging";
    with_instance(c, F, |inst| {
        // SAFETY: `n` pointers at `categories` (FMI contract).
        let Some(ptrs) = (unsafe { slice(categories, n) }) else {
            return null_arg(inst, F, "categories");
        };
        let mut names = Vec::with_capacity(n);
        for (i, &p) in ptrs.iter().enumerate() {
            // SAFETY: each is a NUL-terminated string or NULL.
            match unsafe { text(p) } {
                Some(s) => names.push(s),
                None => {
                    return inst.refuse_call(F, &format!("categories[{i}] is NULL or not UTF-8"))
                }
            }
        }
        inst.set_debug_logging(logging_on != 0, &names)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: Component,
    tolerance_defined: Boolean,
    tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> c_int {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: Component) -> c_int {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization()
    })
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: Component) -> c_int {
    with_instance(c, "fmi2ExitInitializationMode", |i| i.exit_initialization())
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: Component) -> c_int {
    with_instance(c, "fmi2Terminate", |i| i.terminate())
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: Component) -> c_int {
    with_instance(c, "fmi2Reset", |i| i.reset())
}

macro_rules! getter {
    ($fname:ident, $cty:ty, $method:ident, $rty:ty, $conv:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fname(
            c: Component,
            vr: *const VR,
            n: usize,
            value: *mut $cty,
        ) -> c_int {
            const F: &str = stringify!($fname);
            with_instance(c, F, |inst| {
                // SAFETY: `n` elements at each pointer (FMI contract).
                let Some(vrs) = (unsafe { slice(vr, n) }) else {
                    return null_arg(inst, F, "vr");
                };
                // SAFETY: as above.
                let Some(out) = (unsafe { slice_mut(value, n) }) else {
                    return null_arg(inst, F, "value");
                };
                let mut tmp: Vec<$rty> = vec![Default::default(); n];
                let s = inst.$method(vrs, &mut tmp);
                if s == Status::Ok {
                    for (o, x) in out.iter_mut().zip(tmp) {
                        *o = $conv(x);
                    }
                }
                s
            })
        }
    };
}

getter!(fmi2GetInteger, Integer, get_integer, i32, |x| x);
getter!(fmi2GetBoolean, Boolean, get_boolean, bool, |x: bool| x
    as c_int);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *mut Real,
) -> c_int {
    const F: &str = "fmi2GetReal";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let Some(vrs) = (unsafe { slice(vr, n) }) else {
            return null_arg(inst, F, "vr");
        };
        // SAFETY: as above.
        let Some(out) = (unsafe { slice_mut(value, n) }) else {
            return null_arg(inst, F, "value");
        };
        inst.get_real(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *mut Str,
) -> c_int {
    const F: &str = "fmi2GetString";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let Some(vrs) = (unsafe { slice(vr, n) }) else {
            return null_arg(inst, F, "vr");
        };
        // SAFETY: as above.
        let Some(out) = (unsafe { slice_mut(value, n) }) else {
            return null_arg(inst, F, "value");
        };
        match inst.get_string(vrs) {
            Ok(strings) => {
                for (o, s) in out.iter_mut().zip(strings) {
                    *o = s.as_ptr();
                }
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *const Real,
) -> c_int {
    const F: &str = "fmi2SetReal";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_arg(inst, F, "vr or value");
        };
        inst.set_real(vrs, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *const Integer,
) -> c_int {
    const F: &str = "fmi2SetInteger";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_arg(inst, F, "vr or value");
        };
        inst.set_integer(vrs, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *const Boolean,
) -> c_int {
    const F: &str = "fmi2SetBoolean";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_arg(inst, F, "vr or value");
        };
        let b: Vec<bool> = vals.iter().map(|&x| x != 0).collect();
        inst.set_boolean(vrs, &b)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    vr: *const VR,
    n: usize,
    value: *const Str,
) -> c_int {
    const F: &str = "fmi2SetString";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_arg(inst, F, "vr or value");
        };
        // SAFETY: each is a NUL-terminated string or NULL.
        let texts: Vec<Option<&str>> = vals.iter().map(|&p| unsafe { text(p) }).collect();
        inst.set_string(vrs, &texts)
    })
}

/// The SavedState behind an fmi2FMUstate, checked for NULL and alignment.
unsafe fn saved<'a>(s: FmuState) -> Option<&'a mut SavedState> {
    if s.is_null() || !(s as *const SavedState).is_aligned() {
        return None;
    }
    // SAFETY: `s` came from fmi2GetFMUstate / fmi2DeSerializeFMUstate and is not freed.
    Some(unsafe { &mut *(s as *mut SavedState) })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> c_int {
    const F: &str = "fmi2GetFMUstate";
    with_instance(c, F, |inst| {
        if state.is_null() || !state.is_aligned() {
            return null_arg(inst, F, "FMUstate");
        }
        let s = match inst.get_state() {
            Ok(s) => s,
            Err(st) => return st,
        };
        // SAFETY: `state` is a valid out-pointer; a non-NULL *state is one of ours.
        unsafe {
            match saved(*state) {
                Some(old) => *old = s,
                None => *state = Box::into_raw(Box::new(s)) as FmuState,
            }
        }
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> c_int {
    const F: &str = "fmi2SetFMUstate";
    with_instance(c, F, |inst| {
        // SAFETY: see `saved`.
        match unsafe { saved(state) } {
            Some(s) => {
                let s = s.clone();
                inst.set_state(&s)
            }
            None => null_arg(inst, F, "FMUstate"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> c_int {
    const F: &str = "fmi2FreeFMUstate";
    with_instance(c, F, |inst| {
        if state.is_null() || !state.is_aligned() {
            return null_arg(inst, F, "FMUstate pointer");
        }
        // SAFETY: valid out-pointer; *state is NULL or one of ours, freed once.
        unsafe {
            if saved(*state).is_some() {
                drop(Box::from_raw(*state as *mut SavedState));
            }
            *state = std::ptr::null_mut();
        }
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> c_int {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state_call(F) {
            return s;
        }
        // SAFETY: see `saved`.
        let Some(s) = (unsafe { saved(state) }) else {
            return null_arg(inst, F, "FMUstate");
        };
        if size.is_null() || !size.is_aligned() {
            return null_arg(inst, F, "size");
        }
        // SAFETY: valid out-pointer.
        unsafe { *size = s.bytes.len() };
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> c_int {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state_call(F) {
            return s;
        }
        // SAFETY: see `saved`.
        let Some(s) = (unsafe { saved(state) }) else {
            return null_arg(inst, F, "FMUstate");
        };
        if size < s.bytes.len() {
            let msg = format!(
                "buffer of {size} bytes is too small for the state ({} bytes)",
                s.bytes.len()
            );
            return inst.refuse_call(F, &msg);
        }
        // SAFETY: `size` writable bytes at `bytes` (FMI contract).
        let Some(out) = (unsafe { slice_mut(bytes as *mut u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        out[..s.bytes.len()].copy_from_slice(&s.bytes);
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> c_int {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance(c, F, |inst| {
        if state.is_null() || !state.is_aligned() {
            return null_arg(inst, F, "FMUstate");
        }
        // SAFETY: `size` readable bytes at `bytes`.
        let Some(b) = (unsafe { slice(bytes as *const u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        let s = match inst.deserialize_state(b) {
            Ok(s) => s,
            Err(st) => return st,
        };
        // SAFETY: valid out-pointer; a non-NULL *state is one of ours.
        unsafe {
            match saved(*state) {
                Some(old) => *old = s,
                None => *state = Box::into_raw(Box::new(s)) as FmuState,
            }
        }
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknown: *const VR,
    _n_unknown: usize,
    _known: *const VR,
    _n_known: usize,
    _dv_known: *const Real,
    _dv_unknown: *mut Real,
) -> c_int {
    with_instance(c, "fmi2GetDirectionalDerivative", |i| {
        i.get_directional_derivative()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    vr: *const VR,
    n: usize,
    order: *const Integer,
    value: *const Real,
) -> c_int {
    const F: &str = "fmi2SetRealInputDerivatives";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(orders), Some(vals)) = (
            unsafe { slice(vr, n) },
            unsafe { slice(order, n) },
            unsafe { slice(value, n) },
        ) else {
            return null_arg(inst, F, "vr, order or value");
        };
        inst.set_input_derivatives(vrs, orders, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    vr: *const VR,
    n: usize,
    _order: *const Integer,
    _value: *mut Real,
) -> c_int {
    const F: &str = "fmi2GetRealOutputDerivatives";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at `vr`.
        let vrs = unsafe { slice(vr, n) }.unwrap_or(&[]);
        inst.get_output_derivatives(vrs)
    })
}

#[no_mangle]
pub extern "C" fn fmi2DoStep(c: Component, t: Real, h: Real, _no_set_prior: Boolean) -> c_int {
    with_instance(c, "fmi2DoStep", |i| i.do_step(t, h))
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: Component) -> c_int {
    with_instance(c, "fmi2CancelStep", |i| i.cancel_step())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, _value: *mut c_int) -> c_int {
    with_instance(c, "fmi2GetStatus", |i| {
        i.other_status("fmi2GetStatus", kind)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    kind: c_int,
    _value: *mut Integer,
) -> c_int {
    with_instance(c, "fmi2GetIntegerStatus", |i| {
        i.other_status("fmi2GetIntegerStatus", kind)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: Component, kind: c_int, _value: *mut Str) -> c_int {
    with_instance(c, "fmi2GetStringStatus", |i| {
        i.other_status("fmi2GetStringStatus", kind)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut Real) -> c_int {
    const F: &str = "fmi2GetRealStatus";
    with_instance(c, F, |inst| {
        if value.is_null() || !value.is_aligned() {
            return null_arg(inst, F, "value");
        }
        match inst.real_status(kind) {
            Ok(x) => {
                // SAFETY: valid out-pointer.
                unsafe { *value = x };
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> c_int {
    const F: &str = "fmi2GetBooleanStatus";
    with_instance(c, F, |inst| {
        if value.is_null() || !value.is_aligned() {
            return null_arg(inst, F, "value");
        }
        match inst.boolean_status(kind) {
            Ok(x) => {
                // SAFETY: valid out-pointer.
                unsafe { *value = x as c_int };
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Pinning: a library whose live view started is never unloaded.
//
// The live view's tokio runtime opens a process-wide pipe for its signal driver the first
// time a runtime starts in this copy of the library, kept in a static that nothing closes: a
// host that unloads and reloads the library would leak two sockets per cycle (and a reloaded
// copy opens its own). So before the first live view of the process starts, the library
// marks itself not unloadable (Linux: `dlopen` of its own file with `RTLD_NODELETE |
// RTLD_NOLOAD`; Windows: `GetModuleHandleExW` with `GET_MODULE_HANDLE_EX_FLAG_PIN`). Its
// threads all end in `fmi2FreeInstance` (the runtime is shut down and joined there), so
// pinning is for the sockets only. A library that never starts a live view unloads as before.
// ---------------------------------------------------------------------------------------------

/// Pins this library in the process (once; see above). Failure leaves it unloadable as before.
fn pin_library() {
    static PINNED: std::sync::Once = std::sync::Once::new();
    PINNED.call_once(|| {
        #[cfg(target_os = "linux")]
        {
            let mut info = std::mem::MaybeUninit::<libc::Dl_info>::zeroed();
            // SAFETY: dladdr writes `info` for an address inside a loaded object (a function
            // of this library); `dli_fname` is then a C string owned by the loader, which
            // dlopen reads.
            unsafe {
                if libc::dladdr(pin_library as *const c_void, info.as_mut_ptr()) != 0 {
                    let info = info.assume_init();
                    if !info.dli_fname.is_null() {
                        // a second reference that is never closed, on an object marked
                        // RTLD_NODELETE: the loader keeps it until the process exits
                        libc::dlopen(
                            info.dli_fname,
                            libc::RTLD_NOW | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
                        );
                    }
                }
            }
        }
        #[cfg(windows)]
        {
            const FROM_ADDRESS: u32 = 0x4;
            const PIN: u32 = 0x1;
            unsafe extern "system" {
                fn GetModuleHandleExW(
                    flags: u32,
                    name: *const u16,
                    module: *mut *mut c_void,
                ) -> i32;
            }
            let mut module = std::ptr::null_mut();
            // SAFETY: with FROM_ADDRESS the name is an address inside the module (a function
            // of this library); the call writes the module handle.
            unsafe {
                GetModuleHandleExW(
                    FROM_ADDRESS | PIN,
                    pin_library as *const c_void as *const u16,
                    &mut module,
                );
            }
        }
    });
}

// Unloading: a host that loads the library once per run of a sweep.
//
// The variable tables live in `UnloadCell`s ([`crate::fmi::unload`]), which the library's ELF
// destructor (`.fini_array`, run by `dlclose` when the object is unmapped, and at `exit`)
// empties again with `release_all`. The tables are `Arc`s, so freeing them early could not
// leave a dangling reference; the destructor still frees only when no instance is alive (an
// instance keeps its own share, and nothing else runs then):
// - `LIVE` counts the instances alive and the `fmi2Instantiate` calls under way; the
//   destructor frees only when it can swap a 0 for `CLOSED`, and an `fmi2Instantiate` that
//   finds `CLOSED` refuses (a host calling into a library it is unloading). With an instance
//   left alive (at `exit`, or a host that unloads without `fmi2FreeInstance`) the tables are
//   kept.
// - The same code linked into an executable (the `rlib`: cablesim, fmu-package, the tests)
//   is only ever unloaded by `exit`, where the kernel takes the memory back and threads that
//   outlive `main` may still use the tables: there the destructor frees nothing.
// ---------------------------------------------------------------------------------------------

use std::sync::atomic::{AtomicUsize, Ordering};

/// Instances alive plus `fmi2Instantiate` calls under way; [`CLOSED`] once the tables are
/// freed.
static LIVE: AtomicUsize = AtomicUsize::new(0);
/// `LIVE` after the destructor freed the tables (far above any count of instances).
const CLOSED: usize = usize::MAX / 2;

/// An instantiation in progress (and, once [`Self::keep`] is called, the instance it made):
/// holds one count in `LIVE`. `None` when the library is being unloaded.
struct LiveGuard;

impl LiveGuard {
    fn enter() -> Option<Self> {
        if LIVE.fetch_add(1, Ordering::AcqRel) >= CLOSED {
            LIVE.fetch_sub(1, Ordering::AcqRel);
            return None;
        }
        Some(LiveGuard)
    }

    /// The instantiation succeeded: the count now belongs to the instance, given back by
    /// `fmi2FreeInstance` ([`instance_freed`]).
    fn keep(self) {
        std::mem::forget(self);
    }
}

impl Drop for LiveGuard {
    fn drop(&mut self) {
        LIVE.fetch_sub(1, Ordering::AcqRel);
    }
}

/// An instance was freed.
fn instance_freed() {
    LIVE.fetch_sub(1, Ordering::AcqRel);
}

/// Whether this code runs from a shared object (the FMU's library) rather than from the
/// executable it was linked into: whether this function lies outside every loadable segment
/// of the executable, read from its program headers (`AT_PHDR`, `AT_PHNUM`; `getauxval` is in
/// libc itself since glibc 2.16, so the packaged library needs nothing newer and no libdl).
#[cfg(target_os = "linux")]
fn in_shared_object() -> bool {
    let own = in_shared_object as *const () as usize;
    // SAFETY: getauxval only reads the auxiliary vector.
    let (phdr, phnum) = unsafe {
        (
            libc::getauxval(libc::AT_PHDR) as usize,
            libc::getauxval(libc::AT_PHNUM) as usize,
        )
    };
    if phdr == 0 || phnum == 0 || !(phdr as *const libc::Elf64_Phdr).is_aligned() {
        return false; // unknown: keep the tables
    }
    // SAFETY: the loader maps the executable's `phnum` program headers at `phdr`.
    let headers = unsafe { std::slice::from_raw_parts(phdr as *const libc::Elf64_Phdr, phnum) };
    // The load bias: where the headers are minus where the file says they are.
    let bias = headers
        .iter()
        .find(|h| h.p_type == libc::PT_PHDR)
        .map_or(0, |h| phdr.wrapping_sub(h.p_vaddr as usize));
    !headers.iter().any(|h| {
        let start = bias.wrapping_add(h.p_vaddr as usize);
        h.p_type == libc::PT_LOAD && (start..start.wrapping_add(h.p_memsz as usize)).contains(&own)
    })
}

/// The library's destructor: frees the tables when no instance is alive.
#[cfg(target_os = "linux")]
extern "C" fn unload() {
    let _ = catch_unwind(|| {
        if !in_shared_object()
            || LIVE
                .compare_exchange(0, CLOSED, Ordering::AcqRel, Ordering::Acquire)
                .is_err()
        {
            return;
        }
        crate::fmi::unload::release_all();
    });
}

/// Registers [`unload`] as an ELF destructor of this object.
#[cfg(target_os = "linux")]
#[used]
#[link_section = ".fini_array"]
static UNLOAD: extern "C" fn() = unload;
