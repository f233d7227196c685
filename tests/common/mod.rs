//! The one test harness of the ABI tests (abi, fmu_log, fuzz_abi, state_blobs, reliability,
//! memory_cycles, state_across_processes, valgrind_lifecycle): the FMI 2.0 C functions of the
//! built library (tests/ffi_api), one `Fmu` wrapper per instance, one logger recording every
//! message per instance, and the library's own paper heave as the rotator input.
//!
//! The logger never panics (it is called from inside the FMU, across the C ABI): anything odd
//! about a call (a NULL category or text, a format other than "%s") is recorded as a fault and
//! checked by the tests afterwards.

#![allow(dead_code, clippy::missing_safety_doc)]

use cablerobot::fmi::model::{Model, ModelInfo};
use cablerobot::fmi::robot::CableRobot;
use cablerobot::fmi::ship::ShipMotionFmu;
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

#[path = "../ffi_api/mod.rs"]
mod ffi_api;

pub use ffi_api::*;

/// Says that a test returns without checking anything, and why, on the test process's own
/// stderr: `eprintln!` inside a test is captured by the harness and shown only on failure.
pub fn skipped(why: std::fmt::Arguments) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "skipped: {why}");
}

/// One logged message: (status, category, text).
pub type Msg = (c_int, String, String);

/// What the logger of one instance saw.
#[derive(Default)]
pub struct LogBook {
    pub msgs: Vec<Msg>,
    /// Calls with a NULL category/format/message or a format other than "%s".
    pub faults: Vec<String>,
    /// Total number of messages (kept when `msgs` is trimmed).
    pub count: usize,
    /// Keep at most this many messages (0 = all).
    pub keep: usize,
}

pub type Log = Mutex<LogBook>;

unsafe fn opt_text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The test's fmi2CallbackLogger. It is variadic in C; the FMU always calls it with "%s" and one
/// string, which this six-argument function receives (x86-64 SysV passes them alike).
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    cat: *const c_char,
    fmt: *const c_char,
    msg: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let log = unsafe { &*(env as *const Log) };
    let Ok(mut book) = log.lock() else { return };
    let (cat, fmt, msg) = unsafe { (opt_text(cat), opt_text(fmt), opt_text(msg)) };
    if fmt.as_deref() != Some("%s") {
        book.faults.push(format!("format {fmt:?}"));
    }
    if cat.is_none() || msg.is_none() {
        book.faults
            .push(format!("NULL category or message: {cat:?} {msg:?}"));
    }
    book.count += 1;
    let keep = book.keep;
    if keep > 0 && book.msgs.len() >= keep {
        let n = book.msgs.len() - keep / 2;
        book.msgs.drain(..n);
    }
    book.msgs
        .push((status, cat.unwrap_or_default(), msg.unwrap_or_default()));
}

/// The two models served by the library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Robot,
    Ship,
}

impl Kind {
    pub fn info(self) -> std::sync::Arc<ModelInfo> {
        match self {
            Kind::Robot => CableRobot::info(),
            Kind::Ship => ShipMotionFmu::info(),
        }
    }
    pub fn guid(self) -> CString {
        CString::new(self.info().guid.clone()).unwrap()
    }
    pub fn vr(self, name: &str) -> u32 {
        self.info().table.vr(name)
    }
}

/// One instance with its own log.
pub struct Fmu {
    pub c: Comp,
    pub kind: Kind,
    pub log: Box<Log>,
    _cb: Box<Callbacks>,
    freed: bool,
}

unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(kind: Kind, name: &str) -> Self {
        Self::try_new(kind, name, &kind.guid(), true).expect("instantiate")
    }

    /// The robot, instantiated with `loggingOn` false.
    pub fn robot(name: &str) -> Self {
        Self::new(Kind::Robot, name)
    }

    /// Instantiates a co-simulation instance; with `with_logger` false the callbacks carry no
    /// logger.
    pub fn try_new(
        kind: Kind,
        name: &str,
        guid: &CStr,
        with_logger: bool,
    ) -> Result<Self, Vec<Msg>> {
        Self::instantiate(kind, name, 1, guid, with_logger, false)
    }

    /// fmi2Instantiate with every choice: `fmu_type` (1 co-simulation, 0 model exchange), the
    /// GUID, a logger or none, `loggingOn`. Err holds the messages of a refusal.
    pub fn instantiate(
        kind: Kind,
        name: &str,
        fmu_type: c_int,
        guid: &CStr,
        with_logger: bool,
        logging_on: bool,
    ) -> Result<Self, Vec<Msg>> {
        let log: Box<Log> = Box::new(Mutex::new(LogBook::default()));
        let cb = Box::new(Callbacks {
            logger: if with_logger { Some(logger) } else { None },
            allocate: None,
            free: None,
            step_finished: None,
            env: &*log as *const Log as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let c = unsafe {
            (api().fmi2Instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                logging_on as c_int,
            )
        };
        if c.is_null() {
            return Err(log.lock().unwrap().msgs.clone());
        }
        Ok(Self {
            c,
            kind,
            log,
            _cb: cb,
            freed: false,
        })
    }

    /// fmi2FreeInstance now (Drop does it otherwise); once.
    pub fn free(&mut self) {
        if !self.freed {
            self.freed = true;
            unsafe { (api().fmi2FreeInstance)(self.c) };
        }
    }

    pub fn count(&self) -> usize {
        self.log.lock().unwrap().count
    }

    pub fn messages(&self) -> Vec<Msg> {
        self.log.lock().unwrap().msgs.clone()
    }

    pub fn faults(&self) -> Vec<String> {
        self.log.lock().unwrap().faults.clone()
    }

    /// Forgets the messages logged so far (the count stays): a message read after the next
    /// call is that call's, not an earlier one's.
    pub fn clear_log(&self) {
        self.log.lock().unwrap().msgs.clear();
    }

    pub fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .msgs
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.kind.vr(name)
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> c_int {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { (api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_int(&self, name: &str, x: i32) -> c_int {
        let v = self.vr(name);
        unsafe { (api().fmi2SetInteger)(self.c, &v, 1, &x) }
    }

    pub fn set_bool(&self, name: &str, b: bool) -> c_int {
        let v = self.vr(name);
        let x = b as c_int;
        unsafe { (api().fmi2SetBoolean)(self.c, &v, 1, &x) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        self.get_reals(&[self.vr(name)])[0]
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut x = vec![f64::NAN; vrs.len()];
        let s = unsafe { (api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
        assert_eq!(s, OK, "{}", self.last_message());
        x
    }

    pub fn get_int(&self, name: &str) -> i32 {
        let v = self.vr(name);
        let mut x = 0;
        let s = unsafe { (api().fmi2GetInteger)(self.c, &v, 1, &mut x) };
        assert_eq!(s, OK, "{}", self.last_message());
        x
    }

    pub fn get_bools(&self, vrs: &[u32]) -> Vec<c_int> {
        let mut x = vec![7; vrs.len()];
        let s = unsafe { (api().fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
        assert_eq!(s, OK, "{}", self.last_message());
        x
    }

    /// Setup (start 0, stop `stop`), log off for the robot, initialization; `inputs` runs in
    /// initialization mode.
    pub fn init_with(&self, stop: Option<f64>, inputs: impl Fn(&Fmu)) {
        unsafe {
            let (d, s) = (stop.is_some() as c_int, stop.unwrap_or(0.0));
            assert_eq!((api().fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, d, s), OK);
            if self.kind == Kind::Robot {
                assert_eq!(self.set_bool("log.enabled", false), OK);
            }
            assert_eq!((api().fmi2EnterInitializationMode)(self.c), OK);
            inputs(self);
            assert_eq!(
                (api().fmi2ExitInitializationMode)(self.c),
                OK,
                "{}",
                self.last_message()
            );
        }
    }

    pub fn init(&self) {
        self.init_with(None, |_| ())
    }

    pub fn set_string(&self, name: &str, s: &str) -> c_int {
        let v = self.vr(name);
        let s = CString::new(s).unwrap();
        let p = s.as_ptr();
        unsafe { (api().fmi2SetString)(self.c, &v, 1, &p) }
    }

    pub fn get_string(&self, name: &str) -> String {
        let v = self.vr(name);
        let mut p: *const c_char = std::ptr::null();
        let s = unsafe { (api().fmi2GetString)(self.c, &v, 1, &mut p) };
        assert_eq!(s, OK, "{}", self.last_message());
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }

    /// The twelve cable tensions (robot).
    pub fn tensions(&self) -> Vec<f64> {
        let vrs: Vec<u32> = (1..=12)
            .map(|i| self.vr(&format!("cable[{i}].tension")))
            .collect();
        self.get_reals(&vrs)
    }

    /// Sets the paper heave at t as the rotator pose, rate and acceleration inputs.
    pub fn set_heave(&self, t: f64) -> c_int {
        self.set_real(&HEAVE_INPUTS, &heave(t))
    }

    /// Sets the paper heave at `t` and steps by h.
    pub fn heave_step(&self, t: f64, h: f64) -> c_int {
        let s = self.set_heave(t);
        assert_eq!(s, OK, "{}", self.last_message());
        self.do_step(t, h)
    }

    /// `init_with(stop, ..)` with the heave at t = 0 as the rotator inputs (the platforms start
    /// at rest relative to the rotator).
    pub fn init_heave(&self, stop: Option<f64>) {
        self.init_with(stop, |f| {
            assert_eq!(f.set_heave(0.0), OK, "{}", f.last_message())
        });
    }

    pub fn terminate(&self) -> c_int {
        unsafe { (api().fmi2Terminate)(self.c) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        unsafe { (api().fmi2DoStep)(self.c, t, h, 1) }
    }

    pub fn reset(&self) -> c_int {
        unsafe { (api().fmi2Reset)(self.c) }
    }

    /// Every Real variable of the model, by value reference (outputs, inputs, parameters).
    pub fn all_real_vrs(&self) -> Vec<u32> {
        use cablerobot::fmi::variables;
        self.kind
            .info()
            .table
            .variables()
            .iter()
            .filter(|v| v.var_type == variables::Kind::Real)
            .map(|v| v.vr)
            .collect()
    }

    pub fn all_vrs_of(&self, t: cablerobot::fmi::variables::Kind) -> Vec<u32> {
        self.kind
            .info()
            .table
            .variables()
            .iter()
            .filter(|v| v.var_type == t)
            .map(|v| v.vr)
            .collect()
    }

    /// fmi2GetFMUstate then fmi2SerializeFMUstate: the blob.
    pub fn serialized_state(&self) -> Vec<u8> {
        let mut s: *mut c_void = std::ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            assert_eq!((api().fmi2GetFMUstate)(self.c, &mut s), OK);
            assert_eq!((api().fmi2SerializedFMUstateSize)(self.c, s, &mut size), OK);
            let mut buf = vec![0u8; size];
            assert_eq!(
                (api().fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut c_char, size),
                OK
            );
            assert_eq!((api().fmi2FreeFMUstate)(self.c, &mut s), OK);
            buf
        }
    }

    /// fmi2DeSerializeFMUstate then fmi2SetFMUstate; the status of the first that fails (no
    /// state is handed out on a refusal).
    pub fn restore_serialized(&self, blob: &[u8]) -> c_int {
        let mut s: *mut c_void = std::ptr::null_mut();
        unsafe {
            let st = (api().fmi2DeSerializeFMUstate)(
                self.c,
                blob.as_ptr() as *const c_char,
                blob.len(),
                &mut s,
            );
            if st != OK {
                assert!(s.is_null(), "no state handed out on a refusal");
                return st;
            }
            let st = (api().fmi2SetFMUstate)(self.c, s);
            assert_eq!((api().fmi2FreeFMUstate)(self.c, &mut s), OK);
            st
        }
    }

    /// Every Real, Integer and Boolean value as bits, for bit-for-bit comparison of twins.
    pub fn snapshot_bits(&self) -> Vec<u64> {
        use cablerobot::fmi::variables;
        let mut out: Vec<u64> = self
            .get_reals(&self.all_real_vrs())
            .iter()
            .map(|x| x.to_bits())
            .collect();
        for v in self.all_vrs_of(variables::Kind::Integer) {
            let mut x = 0;
            let s = unsafe { (api().fmi2GetInteger)(self.c, &v, 1, &mut x) };
            assert_eq!(s, OK, "{}", self.last_message());
            out.push(x as u64);
        }
        for x in self.get_bools(&self.all_vrs_of(variables::Kind::Boolean)) {
            out.push(x as u64);
        }
        out
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        self.free();
    }
}

/// The paper's heave of the rotator (`SinusoidalMotion::paper_heave`) at t: down, its rate and
/// its acceleration, the values of `rotator.down`, `rotator.v_down`, `rotator.a_down`.
pub fn heave(t: f64) -> [f64; 3] {
    let m = SinusoidalMotion::paper_heave().at(t);
    [m.position[2], m.velocity[2], m.acceleration[2]]
}

/// The rotator inputs the heave drives.
pub const HEAVE_INPUTS: [&str; 3] = ["rotator.down", "rotator.v_down", "rotator.a_down"];

/// Resident set size of this process in bytes, from /proc/self/statm.
pub fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY-free: the page size on x86-64 Linux.
    pages * 4096
}

/// The name the test harness gives test `name` of the module `module` (the caller's
/// `module_path!()`): the path without the crate's name, as a child process's `--exact` filter
/// needs it, whether the file is a test binary of its own or a module of tests/suite.rs.
pub fn test_path(module: &str, name: &str) -> String {
    match module.split_once("::") {
        Some((_, path)) => format!("{path}::{name}"),
        None => name.to_string(),
    }
}
