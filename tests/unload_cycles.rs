//! Load, use and unload the shared library N times, as a host does that loads the FMU once per
//! run of a sweep. Each cycle `dlopen`s the built .so, runs a short lifecycle of each of the
//! three models (instantiate, setup, initialization, a few steps, the robot with its step log
//! on, terminate, free) and `dlclose`s it again; the library must then be gone from the
//! process's mappings, so that the next cycle starts from a fresh copy.
//!
//! `cargo test` runs 2 cycles natively; scripts/valgrind.sh (`make test`) runs the same test
//! under valgrind memcheck with UNLOAD_CYCLES = 1 and 10 against the prebuilt .so
//! (CABLEROBOT_SO) and fails when the lost or still reachable bytes grow with the number of
//! cycles.

use cablerobot::fmi::model::Model;
use cablerobot::fmi::robot::CableRobot;
use cablerobot::fmi::ship::ShipMotionFmu;
use cablerobot::fmi::vessel::VesselFmu;
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::PathBuf;

type Comp = *mut c_void;
type LoggerFn = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

#[repr(C)]
struct Callbacks {
    logger: Option<LoggerFn>,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    env: *mut c_void,
}

const OK: c_int = 0;
const WARNING: c_int = 1;

/// Counts the messages of status above warning (env: a `*mut usize`).
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _cat: *const c_char,
    _fmt: *const c_char,
    _msg: *const c_char,
) {
    if !env.is_null() && status > WARNING {
        unsafe { *(env as *mut usize) += 1 };
    }
}

/// CABLEROBOT_SO, else the cdylib cargo built with this test binary, beside it in
/// `<target>/<profile>/deps` (tests/ffi_api, `built_lib`).
fn lib_path() -> PathBuf {
    match std::env::var_os("CABLEROBOT_SO") {
        Some(p) => PathBuf::from(p),
        None => {
            let exe = std::env::current_exe().unwrap();
            let lib = exe.parent().unwrap().join("libcablerobot.so");
            assert!(lib.is_file(), "{} is missing", lib.display());
            lib
        }
    }
}

/// One model's lifecycle: its GUID and the Boolean and String settings made before
/// initialization.
struct Case {
    guid: CString,
    bools: Vec<(u32, bool)>,
    strings: Vec<(u32, CString)>,
}

/// Whether a file of this path is mapped into the process.
fn mapped(path: &std::path::Path) -> bool {
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
    let p = path.to_string_lossy();
    maps.lines().any(|l| l.ends_with(p.as_ref()))
}

/// One cycle: load, the three lifecycles, unload.
fn cycle(path: &std::path::Path, cases: &[Case]) {
    let lib = unsafe { libloading::Library::new(path) }.expect("dlopen libcablerobot.so");
    assert!(mapped(path), "{} not mapped after dlopen", path.display());
    unsafe {
        let instantiate = *lib
            .get::<unsafe extern "C" fn(
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const Callbacks,
                c_int,
                c_int,
            ) -> Comp>(b"fmi2Instantiate\0")
            .unwrap();
        let setup = *lib
            .get::<unsafe extern "C" fn(Comp, c_int, f64, f64, c_int, f64) -> c_int>(
                b"fmi2SetupExperiment\0",
            )
            .unwrap();
        let set_bool = *lib
            .get::<unsafe extern "C" fn(Comp, *const u32, usize, *const c_int) -> c_int>(
                b"fmi2SetBoolean\0",
            )
            .unwrap();
        let set_string = *lib
            .get::<unsafe extern "C" fn(Comp, *const u32, usize, *const *const c_char) -> c_int>(
                b"fmi2SetString\0",
            )
            .unwrap();
        let enter = *lib
            .get::<unsafe extern "C" fn(Comp) -> c_int>(b"fmi2EnterInitializationMode\0")
            .unwrap();
        let exit = *lib
            .get::<unsafe extern "C" fn(Comp) -> c_int>(b"fmi2ExitInitializationMode\0")
            .unwrap();
        let do_step = *lib
            .get::<unsafe extern "C" fn(Comp, f64, f64, c_int) -> c_int>(b"fmi2DoStep\0")
            .unwrap();
        let terminate = *lib
            .get::<unsafe extern "C" fn(Comp) -> c_int>(b"fmi2Terminate\0")
            .unwrap();
        let free = *lib
            .get::<unsafe extern "C" fn(Comp)>(b"fmi2FreeInstance\0")
            .unwrap();
        for case in cases {
            let mut errors = 0usize;
            let cb = Callbacks {
                logger: Some(logger),
                allocate: None,
                free: None,
                step_finished: None,
                env: &mut errors as *mut usize as *mut c_void,
            };
            let c = instantiate(
                c"unload".as_ptr(),
                1,
                case.guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            );
            assert!(!c.is_null(), "fmi2Instantiate refused {:?}", case.guid);
            assert_eq!(setup(c, 0, 0.0, 0.0, 1, 1.0), OK);
            for (vr, b) in &case.bools {
                assert_eq!(set_bool(c, vr, 1, &(*b as c_int)), OK);
            }
            for (vr, s) in &case.strings {
                assert_eq!(set_string(c, vr, 1, &s.as_ptr()), OK);
            }
            assert_eq!(enter(c), OK);
            assert_eq!(exit(c), OK);
            for k in 0..5 {
                let s = do_step(c, k as f64 * 1e-3, 1e-3, 1);
                assert!(s <= WARNING, "fmi2DoStep {s} for {:?}", case.guid);
            }
            assert_eq!(terminate(c), OK);
            free(c);
            assert_eq!(errors, 0, "error messages for {:?}", case.guid);
        }
    }
    drop(lib);
    assert!(
        !mapped(path),
        "{} still mapped after dlclose: the library is pinned, so unloading is not tested",
        path.display()
    );
}

#[test]
fn load_use_unload_cycles() {
    let n: usize = std::env::var("UNLOAD_CYCLES")
        .map(|s| s.parse().expect("UNLOAD_CYCLES"))
        .unwrap_or(2);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/tmp/unload");
    std::fs::create_dir_all(&dir).unwrap();
    let log = dir.join("robot.mcap");
    let robot = CableRobot::info();
    let cases = [
        Case {
            guid: CString::new(robot.guid.clone()).unwrap(),
            bools: vec![(robot.table.vr("log.enabled"), true)],
            strings: vec![(
                robot.table.vr("log.path"),
                CString::new(log.to_str().unwrap()).unwrap(),
            )],
        },
        Case {
            guid: CString::new(ShipMotionFmu::info().guid.clone()).unwrap(),
            bools: vec![],
            strings: vec![],
        },
        Case {
            guid: CString::new(VesselFmu::info().guid.clone()).unwrap(),
            bools: vec![],
            strings: vec![],
        },
    ];
    let path = lib_path();
    for _ in 0..n {
        let _ = std::fs::remove_file(&log);
        cycle(&path, &cases);
        let size = std::fs::metadata(&log).map(|m| m.len()).unwrap_or(0);
        assert!(size > 0, "no step log at {}", log.display());
    }
}
