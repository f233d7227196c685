//! The C ABI: every `extern "C"` function of FMI 2.0 Co-Simulation, and all of the
//! workspace's `unsafe` code (the FMI glue, `cablerobot_fmi`, and the core forbid it).
//!
//! Each function has the same shape: check the pointers (a NULL array with n > 0, a NULL
//! out-pointer or a misaligned pointer is an `fmi2Error` with a logger message, never a
//! dereference), turn them into slices and strings, call the safe [`Instance`] method inside
//! `catch_unwind` (a panic becomes `fmi2Fatal` and poisons the instance) and return its status.
//! The value getters and setters of Real, Integer and Boolean are one macro each
//! ([`getter!`], [`setter!`]): the glue reads and writes the host's arrays in place, so that
//! no call allocates.
//!
//! # Safety: the contract every export relies on
//! - An `fmi2Component` (`c`) is NULL or a `Box<Instance>` handed out as a raw pointer by
//!   [`fmi2Instantiate`] and not yet taken back by [`fmi2FreeInstance`], called by one thread
//!   at a time (as FMI requires). A NULL or misaligned one is refused; a dangling one cannot be
//!   detected.
//! - An `fmi2FMUstate` is NULL or a `Box<SavedState>` of this library's
//!   (`fmi2GetFMUstate`, `fmi2DeSerializeFMUstate`) not yet freed.
//! - An array argument with a length `n` points to `n` valid elements, or is NULL only when n
//!   is 0; strings are NUL-terminated. The functions check what can be checked (NULL,
//!   alignment, lengths that overflow) and refuse it by name.
//!
//! # Global state
//! Instances share nothing mutable, so many can run on different threads at once. The
//! library's own global state is in [`lifetime`] (the instance count that guards the unload
//! and the pinning's `Once`), the variable tables behind `crate::fmi::unload`'s cells (set once
//! per table, emptied by the unload) with their registry, and the live view's pin hook
//! (`crate::log::live`'s `PIN_HOOK`, set here; `crate::fmi::unload`'s `FILLED`, the cells to
//! empty).

#![allow(non_snake_case)]

mod lifetime;

use lifetime::{instance_freed, pin_library, LiveGuard};

use crate::fmi::instance::{Call, HostLogger, Instance, SavedState, Status};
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

/// `fmi2GetTypesPlatform` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// The module's contract.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> Str {
    c"default".as_ptr()
}

/// `fmi2GetVersion` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// The module's contract.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> Str {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// The module's contract; `instance_name`, `guid`, `resource_location`, `functions` are NULL or
/// valid for the lengths given (an array of `n` elements, a NUL-terminated string, one of this
/// library's states), and a NULL array with n > 0 is refused.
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

/// `fmi2FreeInstance` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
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

/// `fmi2SetDebugLogging` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `categories` is NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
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

/// `fmi2SetupExperiment` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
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

/// `fmi2EnterInitializationMode` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> c_int {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization()
    })
}

/// `fmi2ExitInitializationMode` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> c_int {
    with_instance(c, "fmi2ExitInitializationMode", |i| i.exit_initialization())
}

/// `fmi2Terminate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> c_int {
    with_instance(c, "fmi2Terminate", |i| i.terminate())
}

/// `fmi2Reset` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> c_int {
    with_instance(c, "fmi2Reset", |i| i.reset())
}

/// One export of fmi2Get{Real,Integer,Boolean}: the arrays checked, then the instance's getter
/// writes the host's `value` array in place (no buffer of its own, no allocation per call).
macro_rules! getter {
    ($fname:ident, $cty:ty, $method:ident) => {
        #[doc = concat!("`", stringify!($fname), "`: the values of `n` variables.")]
        ///
        /// # Safety
        /// `c` is NULL or an instance of [`fmi2Instantiate`] not yet freed, used by one thread at
        /// a time. `vr` and `value` point to `n` elements each (readable and writable); with
        /// n > 0 a NULL or misaligned array is refused with `fmi2Error`.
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
                inst.$method(vrs, out)
            })
        }
    };
}

/// One export of fmi2Set{Real,Integer,Boolean}: the arrays checked, then the instance's setter
/// reads the host's `value` array as it is (no copy, no allocation per call).
macro_rules! setter {
    ($fname:ident, $cty:ty, $method:ident) => {
        #[doc = concat!("`", stringify!($fname), "`: sets `n` variables.")]
        ///
        /// # Safety
        /// `c` is NULL or an instance of [`fmi2Instantiate`] not yet freed, used by one thread at
        /// a time. `vr` and `value` point to `n` readable elements each; with n > 0 a NULL or
        /// misaligned array is refused with `fmi2Error`.
        #[no_mangle]
        pub unsafe extern "C" fn $fname(
            c: Component,
            vr: *const VR,
            n: usize,
            value: *const $cty,
        ) -> c_int {
            const F: &str = stringify!($fname);
            with_instance(c, F, |inst| {
                // SAFETY: `n` elements at each pointer (FMI contract).
                let Some(vrs) = (unsafe { slice(vr, n) }) else {
                    return null_arg(inst, F, "vr");
                };
                // SAFETY: as above.
                let Some(vals) = (unsafe { slice(value, n) }) else {
                    return null_arg(inst, F, "value");
                };
                inst.$method(vrs, vals)
            })
        }
    };
}

getter!(fmi2GetReal, Real, get_real);
getter!(fmi2GetInteger, Integer, get_integer);
getter!(fmi2GetBoolean, Boolean, get_boolean);
setter!(fmi2SetReal, Real, set_real);
setter!(fmi2SetInteger, Integer, set_integer);
setter!(fmi2SetBoolean, Boolean, set_boolean);

/// `fmi2GetString` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `vr`, `value` are NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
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

/// `fmi2SetString` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `vr`, `value` are NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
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

/// Puts `s` behind the host's fmi2FMUstate slot `*state`: into the state already there (a
/// non-NULL one of ours, which the host passes to be reused), or into a new box.
///
/// # Safety
/// `state` is a valid, aligned out-pointer; `*state` is NULL or one of this library's states.
unsafe fn store(state: *mut FmuState, s: SavedState) {
    // SAFETY: the caller's contract.
    unsafe {
        match saved(*state) {
            Some(old) => *old = s,
            None => *state = Box::into_raw(Box::new(s)) as FmuState,
        }
    }
}

/// The SavedState behind an fmi2FMUstate, checked for NULL and alignment.
unsafe fn saved<'a>(s: FmuState) -> Option<&'a mut SavedState> {
    if s.is_null() || !(s as *const SavedState).is_aligned() {
        return None;
    }
    // SAFETY: `s` came from fmi2GetFMUstate / fmi2DeSerializeFMUstate and is not freed.
    Some(unsafe { &mut *(s as *mut SavedState) })
}

/// `fmi2GetFMUstate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `state` is NULL or valid for the lengths given (an array of `n` elements,
/// a NUL-terminated string, one of this library's states), and a NULL array with n > 0 is
/// refused.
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
        // SAFETY: `state` is a valid out-pointer (checked above); a non-NULL *state is one
        // of ours.
        unsafe { store(state, s) };
        Status::Ok
    })
}

/// `fmi2SetFMUstate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `state` is NULL or valid for the lengths given (an array of `n` elements,
/// a NUL-terminated string, one of this library's states), and a NULL array with n > 0 is
/// refused.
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

/// `fmi2FreeFMUstate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `state` is NULL or valid for the lengths given (an array of `n` elements,
/// a NUL-terminated string, one of this library's states), and a NULL array with n > 0 is
/// refused.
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

/// `fmi2SerializedFMUstateSize` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `state`, `size` are NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> c_int {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_phase(Call::SerializedFmuStateSize) {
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

/// `fmi2SerializeFMUstate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `state`, `bytes` are NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> c_int {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_phase(Call::SerializeFmuState) {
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

/// `fmi2DeSerializeFMUstate` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `bytes`, `state` are NULL or valid for the lengths given (an array of `n`
/// elements, a NUL-terminated string, one of this library's states), and a NULL array with n >
/// 0 is refused.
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
        // SAFETY: `state` is a valid out-pointer (checked above); a non-NULL *state is one
        // of ours.
        unsafe { store(state, s) };
        Status::Ok
    })
}

/// `fmi2GetDirectionalDerivative` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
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

/// `fmi2SetRealInputDerivatives` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `vr`, `order`, `value` are NULL or valid for the lengths given (an array
/// of `n` elements, a NUL-terminated string, one of this library's states), and a NULL array
/// with n > 0 is refused.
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

/// `fmi2GetRealOutputDerivatives` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `vr`, `order`, `value` are NULL or valid for the lengths given (an array
/// of `n` elements, a NUL-terminated string, one of this library's states), and a NULL array
/// with n > 0 is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    vr: *const VR,
    n: usize,
    order: *const Integer,
    value: *mut Real,
) -> c_int {
    const F: &str = "fmi2GetRealOutputDerivatives";
    with_instance(c, F, |inst| {
        // SAFETY: `n` elements at each pointer (FMI contract).
        let (Some(vrs), Some(_), Some(_)) = (
            unsafe { slice(vr, n) },
            unsafe { slice(order, n) },
            unsafe { slice_mut(value, n) },
        ) else {
            return null_arg(inst, F, "vr, order or value");
        };
        inst.get_output_derivatives(vrs)
    })
}

/// `fmi2DoStep` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    t: Real,
    h: Real,
    _no_set_prior: Boolean,
) -> c_int {
    with_instance(c, "fmi2DoStep", |i| i.do_step(t, h))
}

/// `fmi2CancelStep` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> c_int {
    with_instance(c, "fmi2CancelStep", |i| i.cancel_step())
}

/// `fmi2GetStatus` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, _value: *mut c_int) -> c_int {
    with_instance(c, "fmi2GetStatus", |i| {
        i.other_status(Call::GetStatus, kind)
    })
}

/// `fmi2GetIntegerStatus` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    kind: c_int,
    _value: *mut Integer,
) -> c_int {
    with_instance(c, "fmi2GetIntegerStatus", |i| {
        i.other_status(Call::GetIntegerStatus, kind)
    })
}

/// `fmi2GetStringStatus` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: Component, kind: c_int, _value: *mut Str) -> c_int {
    with_instance(c, "fmi2GetStringStatus", |i| {
        i.other_status(Call::GetStringStatus, kind)
    })
}

/// `fmi2GetRealStatus` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `value` is NULL or valid for the lengths given (an array of `n` elements,
/// a NUL-terminated string, one of this library's states), and a NULL array with n > 0 is
/// refused.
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

/// `fmi2GetBooleanStatus` (FMI 2.0 Co-Simulation).
///
/// # Safety
/// `c` follows the module's contract (NULL, or an instance of this library not yet freed, one
/// thread at a time); `value` is NULL or valid for the lengths given (an array of `n` elements,
/// a NUL-terminated string, one of this library's states), and a NULL array with n > 0 is
/// refused.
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
