//! Call-sequence and value fuzzing of the real libcablerobot.so through libloading, for both models (TwoStageCableRobot and ShipMotion).
//!
//! A seeded ChaCha8 generator draws sequences of FMI calls: the lifecycle calls in any order,
//! getters and setters with random value references (valid, unknown, of the other type),
//! values (NaN, +-inf, huge, denormal, random bit patterns, near the start values), step sizes
//! (zero, negative, tiny, huge) and communication points, NULL and misaligned pointers where the
//! C API takes pointers, FMU states (get, set, free, serialize, deserialize of mutated bytes),
//! debug-logging categories and the unsupported functions.
//!
//! Checked after every call: the process survives (a watchdog aborts a call that takes over
//! 60 s, naming it), the status is one of fmi2OK..fmi2Fatal, no call returns fmi2Fatal (every
//! fatal is a caught panic: a bug), every non-OK status came with at least one logger message
//! while the host left problem messages on, every successful fmi2DoStep leaves all Real values
//! finite, fmi2GetString returns valid C strings, and the logger is always called with "%s".
//!
//! `cargo test --release --test fuzz_abi` runs a fixed set of sequences (seeds 0..FUZZ_SEQUENCES,
//! default 400; 200 in the quick tier's `cargo test`, a debug build). `FUZZ_SECONDS=3600` runs for that long instead; `FUZZ_SEED=n` runs one seed
//! (to reproduce a finding). The summary line gives sequences, calls and statuses.

mod common;

use common::*;
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use cablerobot::fmi::variables;

/// Calls made (for the watchdog and the summary).
static CALLS: AtomicU64 = AtomicU64::new(0);
/// The call in progress, for the watchdog's message.
static CURRENT: Mutex<String> = Mutex::new(String::new());

fn weird_f64(r: &mut ChaCha8Rng, typical: f64) -> f64 {
    match r.random_range(0..20) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => f64::MAX,
        4 => -f64::MAX,
        5 => 1e300 * if r.random::<bool>() { 1.0 } else { -1.0 },
        6 => f64::MIN_POSITIVE,
        7 => 5e-324,
        8 => -0.0,
        9 => 0.0,
        10 => f64::from_bits(r.next_u64()),
        11 => r.random_range(-1e6..1e6),
        12 => r.random_range(-10.0..10.0),
        13 => -typical,
        14 => typical * 10.0,
        _ => typical * (1.0 + r.random_range(-0.05..0.05)) + r.random_range(-0.05..0.05),
    }
}

fn weird_step(r: &mut ChaCha8Rng, allow_long: bool) -> f64 {
    match r.random_range(0..16) {
        0 => 0.0,
        1 => -1e-3,
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => 1e-300,
        5 => 5e-324,
        6 => 1e-12,
        7 => -f64::INFINITY,
        8 => {
            if allow_long {
                r.random_range(1.0..20.0)
            } else {
                1e9
            }
        }
        9 => 1e300,
        10 => 0.1,
        11 => 0.05,
        _ => [1e-3, 2e-3, 0.01, 0.02][r.random_range(0..4)],
    }
}

fn weird_int(r: &mut ChaCha8Rng) -> c_int {
    match r.random_range(0..8) {
        0 => i32::MIN,
        1 => i32::MAX,
        2 => -1,
        3 => 0,
        4 => r.random(),
        _ => r.random_range(0..5),
    }
}

/// A value reference: mostly one of the model's variables of `want`, sometimes any variable,
/// an unknown one or a huge one.
fn pick_vr(
    r: &mut ChaCha8Rng,
    info: &cablerobot::fmi::model::ModelInfo,
    want: variables::Kind,
) -> u32 {
    let vars = info.table.variables();
    match r.random_range(0..20) {
        0 => u32::MAX,
        1 => vars.len() as u32 + r.random_range(0..1000),
        2 | 3 => vars[r.random_range(0..vars.len())].vr,
        _ => {
            let of: Vec<u32> = vars
                .iter()
                .filter(|v| v.var_type == want)
                .map(|v| v.vr)
                .collect();
            if of.is_empty() {
                vars[0].vr
            } else {
                of[r.random_range(0..of.len())]
            }
        }
    }
}

fn typical_of(info: &cablerobot::fmi::model::ModelInfo, vr: u32) -> f64 {
    use cablerobot::fmi::variables::Value;
    match info.table.get(vr).and_then(|v| v.start.clone()) {
        Some(Value::Real(x)) => x,
        Some(Value::Integer(i)) => i as f64,
        _ => 1.0,
    }
}

/// A pointer that is NULL, misaligned, or good, for an array of `n` T in `buf`.
enum Ptr {
    Good,
    Null,
    Misaligned,
}

fn pick_ptr(r: &mut ChaCha8Rng) -> Ptr {
    match r.random_range(0..30) {
        0 => Ptr::Null,
        1 => Ptr::Misaligned,
        _ => Ptr::Good,
    }
}

/// A buffer of `n` elements with room for a misaligned view (one extra element).
fn ptr_of<T>(buf: &mut [T], how: &Ptr) -> *mut T {
    match how {
        Ptr::Good => buf.as_mut_ptr(),
        Ptr::Null => std::ptr::null_mut(),
        Ptr::Misaligned => (buf.as_mut_ptr() as *mut u8).wrapping_add(1) as *mut T,
    }
}

#[derive(Default)]
struct Stats {
    sequences: u64,
    calls: u64,
    status: [u64; 6],
    findings: Vec<String>,
    steps_ok: u64,
}

/// What the test expects of the logger: problem messages are on unless the host switched their
/// category off through fmi2SetDebugLogging.
struct LogMirror {
    on: bool,
    cats: Vec<String>,
}

impl LogMirror {
    fn shows(&self, cat: &str) -> bool {
        !self.on || self.cats.is_empty() || self.cats.iter().any(|c| c == cat || c == "logAll")
    }
}

struct Seq<'a> {
    r: ChaCha8Rng,
    seed: u64,
    stats: &'a mut Stats,
    fmu: Fmu,
    mirror: LogMirror,
    t: f64,
    states: Vec<*mut c_void>,
    blobs: Vec<Vec<u8>>,
    tmp: std::path::PathBuf,
}

impl Seq<'_> {
    /// Runs one call, checks its status and messages.
    fn call(&mut self, what: &str, f: impl FnOnce(Comp) -> c_int) -> c_int {
        *CURRENT.lock().unwrap() = format!("seed {} {:?}: {what}", self.seed, self.fmu.kind);
        let before = self.fmu.count();
        let s = f(self.fmu.c);
        CALLS.fetch_add(1, Ordering::Relaxed);
        self.stats.calls += 1;
        self.stats.status[(s.clamp(0, 5)) as usize] += 1;
        let after = self.fmu.count();
        let last = self.fmu.last_message();
        if !(OK..=FATAL).contains(&s) {
            self.finding(format!("{what}: status {s} outside fmi2Status"));
        }
        if s == FATAL {
            self.finding(format!("{what}: fmi2Fatal (a caught panic): {last}"));
        }
        let cat = match s {
            ERROR => "logStatusError",
            FATAL => "logStatusFatal",
            DISCARD => "logStatusDiscard",
            _ => "logStatusWarning",
        };
        if s != OK && after == before && self.mirror.shows(cat) {
            self.finding(format!("{what}: status {s} without a logger message"));
        }
        s
    }

    fn finding(&mut self, f: String) {
        let f = format!("seed {} ({:?}): {f}", self.seed, self.fmu.kind);
        eprintln!("FINDING {f}");
        self.stats.findings.push(f);
    }

    fn vrs_vals<T: Copy>(
        &mut self,
        ty: variables::Kind,
        mut val: impl FnMut(&mut ChaCha8Rng, u32) -> T,
    ) -> (Vec<u32>, Vec<T>) {
        let info = &self.fmu.kind.info();
        let n = match self.r.random_range(0..10) {
            0 => 0,
            1 => self.r.random_range(10..60),
            _ => self.r.random_range(1..4),
        };
        let vrs: Vec<u32> = (0..n).map(|_| pick_vr(&mut self.r, info, ty)).collect();
        let vals = vrs.iter().map(|&v| val(&mut self.r, v)).collect();
        (vrs, vals)
    }

    fn step_once(&mut self) {
        let h = weird_step(&mut self.r, self.fmu.kind == Kind::Ship);
        let t = match self.r.random_range(0..12) {
            0 => f64::NAN,
            1 => self.t + 1.0,
            2 => -self.t - 1.0,
            3 => self.t + 1e-14,
            _ => self.t,
        };
        let s = self.call(&format!("fmi2DoStep(t={t}, h={h})"), |c| unsafe {
            (api().fmi2DoStep)(c, t, h, 1)
        });
        if s == OK {
            self.t = t + h;
            self.stats.steps_ok += 1;
            let vrs = self.fmu.all_real_vrs();
            let mut x = vec![0.0; vrs.len()];
            let g =
                unsafe { (api().fmi2GetReal)(self.fmu.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
            if g != OK {
                self.finding(format!("fmi2GetReal after an OK step: {g}"));
            }
            // every Real the FMU holds after an OK step is finite: outputs, locals, calculated
            // parameters, and the inputs and parameters the host set (a non-finite value is
            // refused at fmi2SetReal, or by the step that would use it)
            let info = self.fmu.kind.info();
            for (v, x) in vrs.iter().zip(&x) {
                if !x.is_finite() {
                    let var = info.table.get(*v).unwrap();
                    let n = var.name.clone();
                    let c = var.causality;
                    self.finding(format!(
                        "after fmi2DoStep(t={t}, h={h}) OK, {c:?} {n} = {x}"
                    ));
                    break;
                }
            }
        }
    }

    fn op(&mut self) {
        let k = self.r.random_range(0..100);
        let info = &self.fmu.kind.info();
        match k {
            0..=3 => {
                let tol = self.r.random::<bool>() as c_int;
                let start = if self.r.random_range(0..4) == 0 {
                    weird_f64(&mut self.r, 0.0)
                } else {
                    0.0
                };
                let (sd, stop) = match self.r.random_range(0..6) {
                    0 => (0, 0.0),
                    1 => (1, weird_f64(&mut self.r, 10.0)),
                    _ => (1, self.r.random_range(0.5..30.0)),
                };
                let tv = weird_f64(&mut self.r, 1e-6);
                let s = self.call(
                    &format!("fmi2SetupExperiment({tol},{tv},{start},{sd},{stop})"),
                    |c| unsafe { (api().fmi2SetupExperiment)(c, tol, tv, start, sd, stop) },
                );
                if s == OK {
                    self.t = start;
                }
            }
            4..=8 => {
                self.call("fmi2EnterInitializationMode", |c| unsafe {
                    (api().fmi2EnterInitializationMode)(c)
                });
            }
            9..=13 => {
                self.call("fmi2ExitInitializationMode", |c| unsafe {
                    (api().fmi2ExitInitializationMode)(c)
                });
            }
            14..=34 => self.step_once(),
            35..=46 => {
                let (vrs, vals) = self.vrs_vals(variables::Kind::Real, |r, v| {
                    weird_f64(r, typical_of(info, v))
                });
                let (pv, pd) = (pick_ptr(&mut self.r), pick_ptr(&mut self.r));
                let (mut vb, mut db) = (vrs.clone(), vals.clone());
                vb.push(0);
                db.push(0.0);
                let n = vrs.len();
                let (a, b) = (ptr_of(&mut vb, &pv), ptr_of(&mut db, &pd));
                self.call(&format!("fmi2SetReal({vrs:?}, {vals:?})"), |c| unsafe {
                    (api().fmi2SetReal)(c, a, n, b)
                });
            }
            47..=52 => {
                let (vrs, vals) = self.vrs_vals(variables::Kind::Integer, |r, _| weird_int(r));
                let (mut vb, mut db) = (vrs.clone(), vals.clone());
                vb.push(0);
                db.push(0);
                let (pv, pd) = (pick_ptr(&mut self.r), pick_ptr(&mut self.r));
                let n = vrs.len();
                let (a, b) = (ptr_of(&mut vb, &pv), ptr_of(&mut db, &pd));
                self.call(&format!("fmi2SetInteger({vrs:?}, {vals:?})"), |c| unsafe {
                    (api().fmi2SetInteger)(c, a, n, b)
                });
            }
            53..=56 => {
                let (vrs, vals) = self.vrs_vals(variables::Kind::Boolean, |r, _| {
                    match r.random_range(0..4) {
                        0 => weird_int(r),
                        _ => 0,
                    }
                });
                let (mut vb, mut db) = (vrs.clone(), vals.clone());
                vb.push(0);
                db.push(0);
                let (pv, pd) = (pick_ptr(&mut self.r), pick_ptr(&mut self.r));
                let n = vrs.len();
                let (a, b) = (ptr_of(&mut vb, &pv), ptr_of(&mut db, &pd));
                self.call(&format!("fmi2SetBoolean({vrs:?}, {vals:?})"), |c| unsafe {
                    (api().fmi2SetBoolean)(c, a, n, b)
                });
            }
            57..=58 => {
                let tmp = self.tmp.clone();
                let (vrs, vals) =
                    self.vrs_vals(variables::Kind::String, |r, _| r.random_range(0..6u8));
                let owned: Vec<CString> =
                    vals.iter()
                        .map(|&k| match k {
                            0 => CString::new(tmp.join("a.mcap").to_string_lossy().into_owned())
                                .unwrap(),
                            1 => CString::new("/nonexistent-dir/x.mcap").unwrap(),
                            2 => CString::new(vec![0xffu8, 0xfe, b'x']).unwrap(),
                            3 => CString::new(tmp.to_string_lossy().into_owned()).unwrap(),
                            _ => CString::new(tmp.join("b.mcap").to_string_lossy().into_owned())
                                .unwrap(),
                        })
                        .collect();
                let mut ptrs: Vec<*const c_char> = owned
                    .iter()
                    .zip(&vals)
                    .map(|(s, &k)| if k == 5 { std::ptr::null() } else { s.as_ptr() })
                    .collect();
                ptrs.push(std::ptr::null());
                let pd = pick_ptr(&mut self.r);
                let n = vrs.len();
                let b = ptr_of(&mut ptrs, &pd);
                self.call(
                    &format!("fmi2SetString({vrs:?}, kinds {vals:?})"),
                    |c| unsafe { (api().fmi2SetString)(c, vrs.as_ptr(), n, b) },
                );
            }
            59..=66 => {
                let ty = [
                    variables::Kind::Real,
                    variables::Kind::Integer,
                    variables::Kind::Boolean,
                    variables::Kind::String,
                ][self.r.random_range(0..4)];
                let (vrs, _) = self.vrs_vals(ty, |_, _| 0u8);
                let n = vrs.len();
                let (pv, po) = (pick_ptr(&mut self.r), pick_ptr(&mut self.r));
                let mut vb = vrs.clone();
                vb.push(0);
                let a = ptr_of(&mut vb, &pv);
                match ty {
                    variables::Kind::Real => {
                        let mut out = vec![0.0f64; n + 1];
                        let o = ptr_of(&mut out, &po);
                        self.call(&format!("fmi2GetReal({vrs:?})"), |c| unsafe {
                            (api().fmi2GetReal)(c, a, n, o)
                        });
                    }
                    variables::Kind::Integer => {
                        let mut out = vec![0 as c_int; n + 1];
                        let o = ptr_of(&mut out, &po);
                        self.call(&format!("fmi2GetInteger({vrs:?})"), |c| unsafe {
                            (api().fmi2GetInteger)(c, a, n, o)
                        });
                    }
                    variables::Kind::Boolean => {
                        let mut out = vec![7 as c_int; n + 1];
                        let o = ptr_of(&mut out, &po);
                        let s = self.call(&format!("fmi2GetBoolean({vrs:?})"), |c| unsafe {
                            (api().fmi2GetBoolean)(c, a, n, o)
                        });
                        if s == OK && out[..n].iter().any(|&b| b != 0 && b != 1) {
                            self.finding(format!("fmi2GetBoolean({vrs:?}) gave {out:?}"));
                        }
                    }
                    variables::Kind::String => {
                        let mut out = vec![std::ptr::null::<c_char>(); n + 1];
                        let o = ptr_of(&mut out, &po);
                        let s = self.call(&format!("fmi2GetString({vrs:?})"), |c| unsafe {
                            (api().fmi2GetString)(c, a, n, o)
                        });
                        if s == OK {
                            for p in &out[..n] {
                                if p.is_null() {
                                    self.finding(format!("fmi2GetString({vrs:?}) gave NULL"));
                                } else {
                                    // reads the whole string: valgrind checks the memory
                                    let _ = unsafe { CStr::from_ptr(*p) }.to_bytes().len();
                                }
                            }
                        }
                    }
                }
            }
            67..=70 => {
                let mut st: *mut c_void =
                    if self.r.random_range(0..4) == 0 && !self.states.is_empty() {
                        self.states[self.r.random_range(0..self.states.len())]
                    } else {
                        std::ptr::null_mut()
                    };
                let reuse = !st.is_null();
                let null_out = self.r.random_range(0..20) == 0;
                let p: *mut *mut c_void = if null_out {
                    std::ptr::null_mut()
                } else {
                    &mut st
                };
                let s = self.call("fmi2GetFMUstate", |c| unsafe {
                    (api().fmi2GetFMUstate)(c, p)
                });
                if s == OK && !reuse && !st.is_null() {
                    self.states.push(st);
                }
            }
            71..=73 => {
                let st = match self.r.random_range(0..8) {
                    0 => std::ptr::null_mut(),
                    _ if self.states.is_empty() => std::ptr::null_mut(),
                    _ => self.states[self.r.random_range(0..self.states.len())],
                };
                let s = self.call("fmi2SetFMUstate", |c| unsafe {
                    (api().fmi2SetFMUstate)(c, st)
                });
                if s == OK {
                    let mut t = 0.0;
                    if unsafe { (api().fmi2GetRealStatus)(self.fmu.c, 2, &mut t) } == OK {
                        self.t = t;
                    }
                }
            }
            74..=75 => {
                if !self.states.is_empty() {
                    let i = self.r.random_range(0..self.states.len());
                    let mut st = self.states.swap_remove(i);
                    let s = self.call("fmi2FreeFMUstate", |c| unsafe {
                        (api().fmi2FreeFMUstate)(c, &mut st)
                    });
                    if s != OK || !st.is_null() {
                        // keep it for the final cleanup
                        if !st.is_null() {
                            self.states.push(st);
                        }
                    }
                } else {
                    let mut st: *mut c_void = std::ptr::null_mut();
                    self.call("fmi2FreeFMUstate(NULL state)", |c| unsafe {
                        (api().fmi2FreeFMUstate)(c, &mut st)
                    });
                }
            }
            76..=79 => {
                let st = if self.states.is_empty() || self.r.random_range(0..10) == 0 {
                    std::ptr::null_mut()
                } else {
                    self.states[self.r.random_range(0..self.states.len())]
                };
                let mut size = 0usize;
                let s = self.call("fmi2SerializedFMUstateSize", |c| unsafe {
                    (api().fmi2SerializedFMUstateSize)(c, st, &mut size)
                });
                if s == OK {
                    let cap = match self.r.random_range(0..6) {
                        0 => size.saturating_sub(1),
                        1 => 0,
                        _ => size,
                    };
                    let mut buf = vec![0u8; cap + 1];
                    let pb = if self.r.random_range(0..15) == 0 {
                        std::ptr::null_mut()
                    } else {
                        buf.as_mut_ptr() as *mut c_char
                    };
                    let s = self.call(
                        &format!("fmi2SerializeFMUstate(size {cap} of {size})"),
                        |c| unsafe { (api().fmi2SerializeFMUstate)(c, st, pb, cap) },
                    );
                    if s == OK {
                        buf.truncate(size);
                        self.blobs.push(buf);
                    }
                }
            }
            80..=84 => {
                let mut blob = if self.blobs.is_empty() {
                    let n = self.r.random_range(0..200);
                    (0..n).map(|_| self.r.random::<u8>()).collect()
                } else {
                    self.blobs[self.r.random_range(0..self.blobs.len())].clone()
                };
                let how = self.r.random_range(0..6);
                match how {
                    0 if !blob.is_empty() => {
                        let n = self.r.random_range(0..blob.len());
                        blob.truncate(n)
                    }
                    1 if !blob.is_empty() => {
                        for _ in 0..self.r.random_range(1..4) {
                            let i = self.r.random_range(0..blob.len());
                            blob[i] ^= 1 << self.r.random_range(0..8);
                        }
                    }
                    2 => blob.push(self.r.random()),
                    _ => {}
                }
                let mut st: *mut c_void = std::ptr::null_mut();
                let nullb = self.r.random_range(0..15) == 0;
                let pb = if nullb {
                    std::ptr::null()
                } else {
                    blob.as_ptr() as *const c_char
                };
                let s = self.call(
                    &format!(
                        "fmi2DeSerializeFMUstate({} bytes, mutation {how})",
                        blob.len()
                    ),
                    |c| unsafe { (api().fmi2DeSerializeFMUstate)(c, pb, blob.len(), &mut st) },
                );
                if s == OK {
                    self.states.push(st);
                } else if !st.is_null() {
                    self.finding("fmi2DeSerializeFMUstate refused but returned a state".into());
                }
            }
            85..=86 => {
                let v = self.fmu.vr(if self.fmu.kind == Kind::Robot {
                    "rotator.down"
                } else {
                    "sea.hs"
                });
                let (vrs, _) = self.vrs_vals(variables::Kind::Real, |_, _| 0u8);
                let mut vrs = vrs;
                vrs.push(v);
                let orders: Vec<c_int> = vrs
                    .iter()
                    .map(|_| [1, 2, 0, 3, -1][self.r.random_range(0..5)])
                    .collect();
                let vals: Vec<f64> = vrs.iter().map(|_| weird_f64(&mut self.r, 0.1)).collect();
                let po = pick_ptr(&mut self.r);
                let mut ob = orders.clone();
                ob.push(0);
                let o = ptr_of(&mut ob, &po);
                self.call(
                    &format!("fmi2SetRealInputDerivatives({vrs:?}, {orders:?}, {vals:?})"),
                    |c| unsafe {
                        (api().fmi2SetRealInputDerivatives)(
                            c,
                            vrs.as_ptr(),
                            vrs.len(),
                            o,
                            vals.as_ptr(),
                        )
                    },
                );
            }
            87 => {
                let v = self.fmu.all_real_vrs()[0];
                let o = 1;
                let mut x = 0.0;
                self.call("fmi2GetRealOutputDerivatives", |c| unsafe {
                    (api().fmi2GetRealOutputDerivatives)(c, &v, 1, &o, &mut x)
                });
            }
            88 => {
                let v = self.fmu.all_real_vrs()[0];
                let dv = 1.0;
                let mut x = 0.0;
                self.call("fmi2GetDirectionalDerivative", |c| unsafe {
                    (api().fmi2GetDirectionalDerivative)(c, &v, 1, &v, 1, &dv, &mut x)
                });
            }
            89 => {
                self.call("fmi2CancelStep", |c| unsafe { (api().fmi2CancelStep)(c) });
            }
            90 => {
                let kind = self.r.random_range(-1..5);
                let null = self.r.random_range(0..6) == 0;
                match self.r.random_range(0..5) {
                    0 => {
                        let mut x = 0;
                        let p: *mut c_int = if null { std::ptr::null_mut() } else { &mut x };
                        self.call(&format!("fmi2GetStatus({kind})"), |c| unsafe {
                            (api().fmi2GetStatus)(c, kind, p)
                        });
                    }
                    1 => {
                        let mut x = 0.0;
                        let p: *mut f64 = if null { std::ptr::null_mut() } else { &mut x };
                        self.call(&format!("fmi2GetRealStatus({kind})"), |c| unsafe {
                            (api().fmi2GetRealStatus)(c, kind, p)
                        });
                    }
                    2 => {
                        let mut x = 0;
                        let p: *mut c_int = if null { std::ptr::null_mut() } else { &mut x };
                        self.call(&format!("fmi2GetIntegerStatus({kind})"), |c| unsafe {
                            (api().fmi2GetIntegerStatus)(c, kind, p)
                        });
                    }
                    3 => {
                        let mut x = 0;
                        let p: *mut c_int = if null { std::ptr::null_mut() } else { &mut x };
                        self.call(&format!("fmi2GetBooleanStatus({kind})"), |c| unsafe {
                            (api().fmi2GetBooleanStatus)(c, kind, p)
                        });
                    }
                    _ => {
                        let mut x: *const c_char = std::ptr::null();
                        let p: *mut *const c_char =
                            if null { std::ptr::null_mut() } else { &mut x };
                        self.call(&format!("fmi2GetStringStatus({kind})"), |c| unsafe {
                            (api().fmi2GetStringStatus)(c, kind, p)
                        });
                    }
                }
            }
            91 => {
                // problem messages stay on (logStatusError and logStatusWarning are listed)
                // except when the host lists other categories only: the mirror follows
                let choices: [&[&str]; 6] = [
                    &[],
                    &["logAll"],
                    &["logStatusError", "logStatusWarning", "logStatusFatal"],
                    &[
                        "logEvents",
                        "logStatusError",
                        "logStatusWarning",
                        "logStatusFatal",
                    ],
                    &["logNoSuchCategory"],
                    &[
                        "logDebug",
                        "logStatusWarning",
                        "logStatusError",
                        "logStatusFatal",
                    ],
                ];
                let cats = choices[self.r.random_range(0..choices.len())];
                let on = self.r.random::<bool>();
                let cs: Vec<CString> = cats.iter().map(|s| CString::new(*s).unwrap()).collect();
                let ps: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
                let pp = if self.r.random_range(0..10) == 0 && !ps.is_empty() {
                    std::ptr::null()
                } else {
                    ps.as_ptr()
                };
                let s = self.call(
                    &format!("fmi2SetDebugLogging({on}, {cats:?})"),
                    |c| unsafe { (api().fmi2SetDebugLogging)(c, on as c_int, ps.len(), pp) },
                );
                // an unknown category is ignored with a warning, the known ones apply
                if s == OK || s == WARNING {
                    self.mirror = LogMirror {
                        on,
                        cats: cats.iter().map(|s| s.to_string()).collect(),
                    };
                }
            }
            92..=93 => {
                self.call("fmi2Terminate", |c| unsafe { (api().fmi2Terminate)(c) });
            }
            94..=97 => {
                let s = self.call("fmi2Reset", |c| unsafe { (api().fmi2Reset)(c) });
                if s == OK {
                    self.t = 0.0;
                    self.keep_logs_in_tmp();
                }
            }
            _ => {
                // a burst of ordinary steps, to reach deep states
                for _ in 0..self.r.random_range(1..50) {
                    let t = self.t;
                    let h = 1e-3;
                    let s = self.call(&format!("fmi2DoStep(t={t}, h={h}) burst"), |c| unsafe {
                        (api().fmi2DoStep)(c, t, h, 1)
                    });
                    if s != OK {
                        break;
                    }
                    self.t += h;
                    self.stats.steps_ok += 1;
                }
            }
        }
    }

    /// The ordinary start of a run: setup (with a stop time mostly), enter and exit
    /// initialization; the robot with its step log off or in the temporary directory.
    fn init_proper(&mut self) {
        let stop = self.r.random_range(0..5) != 0;
        let stop_time = self.r.random_range(1.0..60.0);
        self.call("fmi2SetupExperiment(ordinary)", |c| unsafe {
            (api().fmi2SetupExperiment)(c, 0, 0.0, 0.0, stop as c_int, stop_time)
        });
        self.keep_logs_in_tmp();
        self.call("fmi2EnterInitializationMode(ordinary)", |c| unsafe {
            (api().fmi2EnterInitializationMode)(c)
        });
        self.call("fmi2ExitInitializationMode(ordinary)", |c| unsafe {
            (api().fmi2ExitInitializationMode)(c)
        });
        self.t = 0.0;
    }

    /// After a refusal the instance is in the Error phase: mostly reset and start again.
    fn recover(&mut self) {
        let s = self.call("fmi2Reset(recover)", |c| unsafe { (api().fmi2Reset)(c) });
        if s == OK {
            self.init_proper();
        }
    }

    /// The robot's step log, when the fuzzer turns it on, goes to the temporary directory.
    fn keep_logs_in_tmp(&mut self) {
        if self.fmu.kind == Kind::Robot {
            let p = CString::new(self.tmp.join("log.mcap").to_string_lossy().into_owned()).unwrap();
            let v = self.fmu.vr("log.path");
            let ptr = p.as_ptr();
            unsafe { (api().fmi2SetString)(self.fmu.c, &v, 1, &ptr) };
            let on = self.r.random_range(0..10) == 0;
            self.fmu.set_bool("log.enabled", on);
        }
    }
}

fn run_sequence(seed: u64, stats: &mut Stats, tmp: &std::path::Path) {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    let kind = if r.random::<bool>() {
        Kind::Robot
    } else {
        Kind::Ship
    };
    stats.sequences += 1;
    // Sometimes a bad instantiation first: wrong GUID, the other model's GUID with a typo,
    // ModelExchange, NULL name, no logger or NULL callbacks. All return NULL or an instance.
    if r.random_range(0..4) == 0 {
        bad_instantiate(&mut r, kind, stats);
    }
    let name = format!("fz{seed}");
    let fmu = Fmu::new(kind, &name);
    fmu.log.lock().unwrap().keep = 64;
    let mut seq = Seq {
        r,
        seed,
        stats,
        fmu,
        mirror: LogMirror {
            on: false,
            cats: vec![],
        },
        t: 0.0,
        states: Vec::new(),
        blobs: Vec::new(),
        tmp: tmp.to_path_buf(),
    };
    seq.keep_logs_in_tmp();
    if seq.r.random_range(0..5) != 0 {
        seq.init_proper();
    }
    let n = seq.r.random_range(5..150);
    for _ in 0..n {
        let before = seq.stats.status[3];
        seq.op();
        if seq.stats.status[3] > before && seq.r.random_range(0..3) != 0 {
            seq.recover();
        }
    }
    for f in seq.fmu.faults() {
        seq.finding(format!("logger called badly: {f}"));
    }
    // free the states through the instance (fmi2FreeFMUstate works in every phase)
    for mut st in std::mem::take(&mut seq.states) {
        let s = unsafe { (api().fmi2FreeFMUstate)(seq.fmu.c, &mut st) };
        if s != OK {
            seq.finding(format!("fmi2FreeFMUstate at the end: {s}"));
        }
    }
    // Free in any phase (drop), sometimes after Terminate.
    if seq.r.random_range(0..3) == 0 {
        unsafe { (api().fmi2Terminate)(seq.fmu.c) };
    }
}

fn bad_instantiate(r: &mut ChaCha8Rng, kind: Kind, stats: &mut Stats) {
    let log: Box<Log> = Box::new(Mutex::new(LogBook::default()));
    let with_logger = r.random_range(0..5) != 0;
    let cb = Callbacks {
        logger: if with_logger { Some(logger) } else { None },
        allocate: None,
        free: None,
        step_finished: None,
        env: &*log as *const Log as *mut c_void,
    };
    let good = kind.guid();
    let mut bad = good.as_bytes().to_vec();
    let i = r.random_range(1..bad.len() - 1);
    bad[i] = if bad[i] == b'0' { b'1' } else { b'0' };
    let bad = CString::new(bad).unwrap();
    let name = c"bad";
    let (n, g, fmu_type, cbp, res): (
        *const c_char,
        *const c_char,
        c_int,
        *const Callbacks,
        *const c_char,
    ) = match r.random_range(0..7) {
        0 => (name.as_ptr(), bad.as_ptr(), 1, &cb, std::ptr::null()),
        1 => (std::ptr::null(), good.as_ptr(), 1, &cb, std::ptr::null()),
        2 => (name.as_ptr(), std::ptr::null(), 1, &cb, std::ptr::null()),
        3 => (name.as_ptr(), good.as_ptr(), 0, &cb, std::ptr::null()),
        4 => (
            name.as_ptr(),
            good.as_ptr(),
            1,
            std::ptr::null(),
            std::ptr::null(),
        ),
        5 => (
            name.as_ptr(),
            good.as_ptr(),
            1,
            &cb,
            c"http://no/such".as_ptr(),
        ),
        _ => (
            name.as_ptr(),
            good.as_ptr(),
            7,
            &cb,
            c"file:///nonexistent%zz".as_ptr(),
        ),
    };
    let c = unsafe {
        (api().fmi2Instantiate)(n, fmu_type, g, res, cbp, 0, r.random::<bool>() as c_int)
    };
    stats.calls += 1;
    if c.is_null() {
        let book = log.lock().unwrap();
        if with_logger && !cbp.is_null() && book.count == 0 {
            stats
                .findings
                .push(format!("fmi2Instantiate refused without a logger message (case fmu_type {fmu_type}, name null {}, guid null {})", n.is_null(), g.is_null()));
        }
    } else {
        unsafe { (api().fmi2FreeInstance)(c) };
    }
    // calls on NULL and on a freed-then-NULL component are refused without a crash
    unsafe {
        assert_eq!(
            (api().fmi2DoStep)(std::ptr::null_mut(), 0.0, 1e-3, 1),
            ERROR
        );
        assert_eq!((api().fmi2Reset)(std::ptr::null_mut()), ERROR);
        (api().fmi2FreeInstance)(std::ptr::null_mut());
    }
    stats.calls += 3;
}

#[test]
fn fuzz_the_fmi_calls_of_both_models() {
    let tmp = std::env::temp_dir().join(format!("cablerobot-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    // Step logs with an empty log.path (after fmi2Reset) land in the working directory.
    std::env::set_current_dir(&tmp).unwrap();
    let _ = api();

    // Watchdog: a single call running for over a minute is a hang.
    std::thread::spawn(|| {
        let mut last = CALLS.load(Ordering::Relaxed);
        let mut since = Instant::now();
        loop {
            std::thread::sleep(Duration::from_secs(1));
            let now = CALLS.load(Ordering::Relaxed);
            if now != last {
                last = now;
                since = Instant::now();
            } else if since.elapsed() > Duration::from_secs(60) {
                eprintln!(
                    "HANG: no call returned for 60 s; in progress: {}",
                    CURRENT.lock().unwrap()
                );
                std::process::abort();
            }
        }
    });

    let env_u64 = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let seconds = env_u64("FUZZ_SECONDS");
    let first = env_u64("FUZZ_SEED_BASE").unwrap_or(0);
    let one = env_u64("FUZZ_SEED");
    // 400 in `make test` (release), 200 in the quick tier (debug assertions on)
    let count = env_u64("FUZZ_SEQUENCES").unwrap_or(if cfg!(debug_assertions) { 200 } else { 400 });
    let t0 = Instant::now();
    let mut stats = Stats::default();
    let mut seed = one.unwrap_or(first);
    loop {
        run_sequence(seed, &mut stats, &tmp);
        seed += 1;
        if one.is_some() {
            break;
        }
        match seconds {
            Some(s) => {
                if t0.elapsed().as_secs() >= s {
                    break;
                }
                if stats.sequences % 2000 == 0 {
                    eprintln!(
                        "fuzz progress: {} sequences, {} calls, {:.0} s, {} findings",
                        stats.sequences,
                        stats.calls,
                        t0.elapsed().as_secs_f64(),
                        stats.findings.len()
                    );
                }
            }
            None => {
                if seed >= first + count {
                    break;
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    let mut distinct: Vec<String> = stats.findings.clone();
    distinct.sort();
    distinct.dedup();
    eprintln!(
        "fuzz summary: {} sequences (seeds {first}..{seed}), {} calls, {} OK steps, {:.1} s; statuses OK {} Warning {} Discard {} Error {} Fatal {}; {} findings",
        stats.sequences,
        stats.calls,
        stats.steps_ok,
        t0.elapsed().as_secs_f64(),
        stats.status[0],
        stats.status[1],
        stats.status[2],
        stats.status[3],
        stats.status[4],
        stats.findings.len()
    );
    assert!(
        stats.status[3] > 0 && stats.status[0] > 0,
        "the fuzzer reached both refusals and successes"
    );
    assert!(stats.steps_ok > 0, "some steps succeeded");
    assert!(
        stats.findings.is_empty(),
        "{} findings, first 20:\n{}",
        stats.findings.len(),
        stats
            .findings
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
