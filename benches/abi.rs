//! Cost per fmi2DoStep through the C ABI (1 ms step, 3 inputs set, 30 outputs read) next to the
//! core's Simulation::step for the same run. Plain harness: `cargo bench --bench abi`.
//! Loads target/release/libcablerobot.so (built by `cargo build --release --lib`).

use cablerobot::fmi::model::Model;
use cablerobot::fmi::robot::CableRobot;
use cablerobot::params::paper_set_point;
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion, TaylorHold};
use cablerobot::{Params, Simulation, Targets};
use std::ffi::{c_char, c_int, c_void};
use std::hint::black_box;
use std::time::Instant;

#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: *const c_void,
    free: *const c_void,
    step_finished: *const c_void,
    env: *mut c_void,
}

type Comp = *mut c_void;

fn main() {
    let st = std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args(["build", "--release", "--lib"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .status()
        .expect("cargo build");
    assert!(st.success());
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/target/release/libcablerobot.so"
    );
    let lib = unsafe { libloading::Library::new(path) }.expect("load .so");
    unsafe {
        let inst: libloading::Symbol<
            unsafe extern "C" fn(
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const Callbacks,
                c_int,
                c_int,
            ) -> Comp,
        > = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<
            unsafe extern "C" fn(Comp, c_int, f64, f64, c_int, f64) -> c_int,
        > = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<unsafe extern "C" fn(Comp) -> c_int> =
            lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<unsafe extern "C" fn(Comp) -> c_int> =
            lib.get(b"fmi2ExitInitializationMode").unwrap();
        let free: libloading::Symbol<unsafe extern "C" fn(Comp)> =
            lib.get(b"fmi2FreeInstance").unwrap();
        let set_real: libloading::Symbol<
            unsafe extern "C" fn(Comp, *const u32, usize, *const f64) -> c_int,
        > = lib.get(b"fmi2SetReal").unwrap();
        let set_bool: libloading::Symbol<
            unsafe extern "C" fn(Comp, *const u32, usize, *const c_int) -> c_int,
        > = lib.get(b"fmi2SetBoolean").unwrap();
        let get_real: libloading::Symbol<
            unsafe extern "C" fn(Comp, *const u32, usize, *mut f64) -> c_int,
        > = lib.get(b"fmi2GetReal").unwrap();
        let do_step: libloading::Symbol<unsafe extern "C" fn(Comp, f64, f64, c_int) -> c_int> =
            lib.get(b"fmi2DoStep").unwrap();

        let table = &CableRobot::info().table;
        let guid = std::ffi::CString::new(CableRobot::info().guid.clone()).unwrap();
        let cb = Callbacks {
            logger: std::ptr::null(),
            allocate: std::ptr::null(),
            free: std::ptr::null(),
            step_finished: std::ptr::null(),
            env: std::ptr::null_mut(),
        };
        let heave = SinusoidalMotion::paper_heave();
        let inputs = [
            table.vr("rotator.down"),
            table.vr("rotator.v_down"),
            table.vr("rotator.a_down"),
        ];
        let mut outs: Vec<u32> = Vec::new();
        for i in 1..=12 {
            outs.push(table.vr(&format!("cable[{i}].tension")));
            outs.push(table.vr(&format!("cable[{i}].length")));
        }
        for n in [
            "spreader.z",
            "effector.z",
            "effector.north",
            "effector.east",
            "effector.down",
            "control.error_norm",
        ] {
            outs.push(table.vr(n));
        }
        assert_eq!(outs.len(), 30);
        let h = 1e-3;
        let n = 10_000;
        let mut abi_best = f64::INFINITY;
        let mut core_best = f64::INFINITY;
        for _round in 0..3 {
            let c = inst(
                c"bench".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            );
            assert!(!c.is_null());
            let off = 0;
            setup(c, 0, 0.0, 0.0, 0, 0.0);
            let vr = table.vr("log.enabled");
            set_bool(c, &vr, 1, &off);
            enter(c);
            exit(c);
            let mut y = vec![0.0; 30];
            let t0 = Instant::now();
            for k in 0..n {
                let t = k as f64 * h;
                let m = heave.at(t);
                let u = [m.position[2], m.velocity[2], m.acceleration[2]];
                set_real(c, inputs.as_ptr(), 3, u.as_ptr());
                assert_eq!(do_step(c, t, h, 1), 0);
                get_real(c, outs.as_ptr(), 30, y.as_mut_ptr());
                black_box(&y);
            }
            abi_best = abi_best.min(t0.elapsed().as_secs_f64() / n as f64);
            free(c);

            let mut sim = Simulation::new(
                Params::default(),
                0.0,
                &heave.at(0.0),
                &Targets::set_point(paper_set_point()),
            )
            .unwrap();
            let targets = Targets::set_point(paper_set_point());
            let t0 = Instant::now();
            for k in 0..n {
                let t = k as f64 * h;
                let hold = TaylorHold {
                    t0: t,
                    sample: heave.at(t),
                };
                sim.step(h, &hold, &Targets { t0: t, ..targets }).unwrap();
                black_box(sim.outputs());
            }
            core_best = core_best.min(t0.elapsed().as_secs_f64() / n as f64);
        }
        println!(
            "fmi2DoStep through the C ABI (1 ms, 3 inputs set, 30 outputs read): {:.2} us/step",
            abi_best * 1e6
        );
        println!(
            "Simulation::step (core, same run):                               {:.2} us/step",
            core_best * 1e6
        );
        println!(
            "ABI overhead: {:+.1} %",
            (abi_best / core_best - 1.0) * 100.0
        );
    }
}
