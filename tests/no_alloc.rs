//! A step allocates nothing on the heap: every vector and matrix is fixed-size. This test
//! counts allocations with a wrapping global allocator while the closed loop runs.

use cablerobot::params::{paper_set_point, AllocationMethod, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion, TaylorHold};
use cablerobot::{Simulation, Targets};

#[path = "counting/mod.rs"]
mod counting;

#[global_allocator]
static GLOBAL: counting::Counting = counting::Counting;

#[test]
fn stepping_allocates_nothing() {
    // the exact allocation, the feasible one where no bound binds, and the feasible one with a
    // margin that puts its lower bound above the least static tension (binding at every step)
    let allocations = [
        (AllocationMethod::Exact, 10.0),
        (AllocationMethod::Feasible, 10.0),
        (AllocationMethod::Feasible, 340.0),
    ];
    for (period, (allocation, margin)) in [0.0, 1e-3]
        .into_iter()
        .flat_map(|p| allocations.into_iter().map(move |a| (p, a)))
    {
        let mut params = Params::default();
        params.control.period = period;
        params.control.allocation.method = allocation;
        params.control.allocation.margin = margin;
        let motion = SinusoidalMotion::paper_heave();
        let targets = Targets::set_point(paper_set_point());
        let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
        sim.step(1e-3, &motion, &targets).unwrap();
        let (allocations, (sum, bound)) = counting::allocations_during(|| {
            let mut sum = 0.0;
            let mut bound = 0;
            for _ in 0..2000 {
                // as the FMU does: a second-order hold of the sampled motion
                let hold = TaylorHold {
                    t0: sim.time(),
                    sample: motion.at(sim.time()),
                };
                sim.step(1e-3, &hold, &targets).unwrap();
                sum += sim.outputs().tension[3];
                bound += sim.outputs().allocation_count;
            }
            (sum, bound)
        });
        assert!(sum > 0.0);
        assert_eq!(
            bound > 0,
            margin > 100.0,
            "the bounds bind in the binding case only"
        );
        assert_eq!(
            allocations,
            0,
            "allocations in 2000 steps with control.period = {period}, {allocation:?}, margin {margin}"
        );
    }
}

/// The FMU's per-step path, as a host drives it through the C ABI (fmi2SetReal of the inputs,
/// fmi2DoStep, fmi2GetReal of the outputs; the C functions only wrap these calls around the
/// host's pointers): no heap allocation per call, for communication steps of 10 ms and 1 ms
/// with control sampled at 1 kHz, with the fixed RK4 and BS 3(2).
#[test]
fn the_fmu_step_path_allocates_nothing() {
    use cablerobot::fmi::instance::{Instance, Status};
    use cablerobot::fmi::model::Model;
    use cablerobot::fmi::robot::CableRobot;
    let info = CableRobot::info();
    let table = &info.table;
    let inputs = [
        table.vr("rotator.down"),
        table.vr("rotator.v_down"),
        table.vr("rotator.a_down"),
    ];
    let outputs: Vec<u32> = (1..=12)
        .map(|i| table.vr(&format!("cable[{i}].tension")))
        .chain(["effector.z", "spreader.z", "control.error_norm"].map(|n| table.vr(n)))
        .collect();
    for (method, period, h) in [
        (0, 0.0, 0.01),
        (1, 0.0, 0.01),
        (0, 1e-3, 1e-3),
        (1, 1e-3, 1e-3),
    ] {
        let Ok(mut inst) = Instance::new("no_alloc", 1, &info.guid, None, None, false) else {
            panic!("instantiate");
        };
        assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(
            inst.set_boolean(&[table.vr("log.enabled")], &[false]),
            Status::Ok
        );
        assert_eq!(
            inst.set_integer(&[table.vr("solver.method")], &[method]),
            Status::Ok
        );
        assert_eq!(
            inst.set_real(&[table.vr("control.period")], &[period]),
            Status::Ok
        );
        assert_eq!(inst.enter_initialization(), Status::Ok);
        assert_eq!(inst.exit_initialization(), Status::Ok);
        let motion = SinusoidalMotion::paper_heave();
        let mut y = vec![0.0; outputs.len()];
        let step = |k: usize, inst: &mut Instance, y: &mut [f64]| {
            let t = k as f64 * h;
            let m = motion.at(t);
            let u = [m.position[2], m.velocity[2], m.acceleration[2]];
            assert_eq!(inst.set_real(&inputs, &u), Status::Ok);
            assert_eq!(inst.do_step(t, h), Status::Ok);
            assert_eq!(inst.get_real(&outputs, y), Status::Ok);
        };
        step(0, &mut inst, &mut y);
        let (allocations, sum) = counting::allocations_during(|| {
            let mut sum = 0.0;
            for k in 1..300 {
                step(k, &mut inst, &mut y);
                sum += y[3];
            }
            sum
        });
        assert!(sum > 0.0);
        assert_eq!(
            allocations, 0,
            "allocations in 300 FMU steps, solver.method = {method}, control.period = {period}"
        );
    }
}

#[test]
fn stepping_at_sea_allocates_nothing() {
    // sea state 4 with BS 3(2) and 10 ms calls for 8 s, a vessel in the same waves: the wave
    // synthesis builds its windows of time (under 3 s each) as it goes, in fixed storage
    use cablerobot::params::Method;
    use cablerobot::runner::scenario::Scenario;
    use cablerobot::sea::{SeaState, ShipResponse};
    use cablerobot::vessel::{CraneLoad, Vessel, VesselParams};
    let mut s = Scenario::load("sea-state-4").unwrap();
    s.params.solver.method = Method::Bs32;
    let mut sim = Simulation::new(s.params, 0.0, &s.motion.at(0.0), &s.targets).unwrap();
    let mut vessel = Vessel::in_waves(
        VesselParams::default(),
        &SeaState::sea_state_4(),
        &ShipResponse::supply_vessel(),
        0.0,
    )
    .unwrap();
    let load = CraneLoad::weight(500.0);
    let (allocations, sum) = counting::allocations_during(|| {
        let mut sum = 0.0;
        for k in 0..800 {
            sim.step(0.01, &s.motion, &s.targets).unwrap();
            vessel.step(k as f64 * 0.01, 0.01, &load).unwrap();
            sum += sim.outputs().tension[3] + vessel.crane_motion().position.z;
        }
        sum
    });
    assert!(sum.is_finite() && sum != 0.0);
    assert!((sim.time() - 8.0).abs() < 1e-9, "t = {}", sim.time());
    assert_eq!(allocations, 0, "allocations in 8 s of sea state 4");
}

#[test]
fn the_counting_allocator_sees_an_allocation() {
    // the zero counts above mean something only if a real allocation is counted
    let (n, v) =
        counting::allocations_during(|| std::hint::black_box(Vec::<f64>::with_capacity(8)));
    assert!(n >= 1 && v.capacity() >= 8, "{n} allocations counted");
}

// The C ABI's own value getters and setters, linked from this crate's library (the exports of
// src/ffi/), with the host's arrays as a C host passes them.
mod c_abi {
    use std::ffi::{c_char, c_int, c_void};
    pub type Comp = *mut c_void;
    #[repr(C)]
    pub struct Callbacks {
        pub logger: *const c_void,
        pub allocate: *const c_void,
        pub free: *const c_void,
        pub step_finished: *const c_void,
        pub env: *mut c_void,
    }
    unsafe extern "C" {
        pub fn fmi2Instantiate(
            name: *const c_char,
            kind: c_int,
            guid: *const c_char,
            resources: *const c_char,
            functions: *const Callbacks,
            visible: c_int,
            logging_on: c_int,
        ) -> Comp;
        pub fn fmi2FreeInstance(c: Comp);
        pub fn fmi2SetupExperiment(c: Comp, td: c_int, t: f64, t0: f64, sd: c_int, s: f64)
            -> c_int;
        pub fn fmi2EnterInitializationMode(c: Comp) -> c_int;
        pub fn fmi2ExitInitializationMode(c: Comp) -> c_int;
        pub fn fmi2DoStep(c: Comp, t: f64, h: f64, no_prior: c_int) -> c_int;
        pub fn fmi2GetReal(c: Comp, vr: *const u32, n: usize, v: *mut f64) -> c_int;
        pub fn fmi2GetInteger(c: Comp, vr: *const u32, n: usize, v: *mut c_int) -> c_int;
        pub fn fmi2GetBoolean(c: Comp, vr: *const u32, n: usize, v: *mut c_int) -> c_int;
        pub fn fmi2SetReal(c: Comp, vr: *const u32, n: usize, v: *const f64) -> c_int;
        pub fn fmi2SetInteger(c: Comp, vr: *const u32, n: usize, v: *const c_int) -> c_int;
        pub fn fmi2SetBoolean(c: Comp, vr: *const u32, n: usize, v: *const c_int) -> c_int;
    }
}

#[test]
fn the_c_abis_getters_and_setters_allocate_nothing() {
    use c_abi::*;
    use cablerobot::fmi::model::Model;
    use cablerobot::fmi::robot::CableRobot;
    use std::ffi::c_int;
    use std::ffi::CString;
    let info = CableRobot::info();
    let t = &info.table;
    let vrs = |names: &[&str]| -> Vec<u32> { names.iter().map(|n| t.vr(n)).collect() };
    let params_real = vrs(&["spreader.mass", "control.phi", "cable.tension_min"]);
    let params_int = vrs(&["solver.method", "control.law"]);
    let params_bool = vrs(&["log.enabled", "log.live"]);
    let inputs = vrs(&["rotator.down", "rotator.v_down", "rotator.a_down"]);
    let out_real = vrs(&["effector.z", "cable[4].tension", "control.error_norm"]);
    let out_int = vrs(&["control.law", "solver.method", "control.allocation_count"]);
    let out_bool = vrs(&["cable[1].slack", "control.allocation_active", "log.enabled"]);
    let cb = Callbacks {
        logger: std::ptr::null(),
        allocate: std::ptr::null(),
        free: std::ptr::null(),
        step_finished: std::ptr::null(),
        env: std::ptr::null_mut(),
    };
    let (name, guid) = (
        CString::new("abi").unwrap(),
        CString::new(info.guid.clone()).unwrap(),
    );
    // SAFETY: the arguments follow FMI 2.0's contract: NUL-terminated strings, callbacks
    // without a logger, arrays of the lengths given, the instance freed once at the end.
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        let (mut r, mut i, mut b) = ([0.0f64; 3], [0 as c_int; 3], [0 as c_int; 3]);
        let mut calls = |c: Comp| {
            assert_eq!(fmi2GetReal(c, params_real.as_ptr(), 3, r.as_mut_ptr()), 0);
            assert_eq!(fmi2SetReal(c, params_real.as_ptr(), 3, r.as_ptr()), 0);
            assert_eq!(fmi2GetInteger(c, params_int.as_ptr(), 2, i.as_mut_ptr()), 0);
            assert_eq!(fmi2SetInteger(c, params_int.as_ptr(), 2, i.as_ptr()), 0);
            assert_eq!(
                fmi2GetBoolean(c, params_bool.as_ptr(), 2, b.as_mut_ptr()),
                0
            );
            b[0] = 0; // the step log off
            assert_eq!(fmi2SetBoolean(c, params_bool.as_ptr(), 2, b.as_ptr()), 0);
        };
        calls(c);
        let (n, ()) = counting::allocations_during(|| {
            for _ in 0..200 {
                calls(c);
            }
        });
        assert_eq!(
            n, 0,
            "allocations in 200 rounds of get and set in initialization mode"
        );
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        let (mut y, mut yi, mut yb) = ([0.0f64; 3], [0 as c_int; 3], [7 as c_int; 3]);
        let motion = SinusoidalMotion::paper_heave();
        let mut step = |k: usize| {
            let m = motion.at(k as f64 * 0.01);
            let u = [m.position[2], m.velocity[2], m.acceleration[2]];
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 3, u.as_ptr()), 0);
            assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1), 0);
            assert_eq!(fmi2GetReal(c, out_real.as_ptr(), 3, y.as_mut_ptr()), 0);
            assert_eq!(fmi2GetInteger(c, out_int.as_ptr(), 3, yi.as_mut_ptr()), 0);
            assert_eq!(fmi2GetBoolean(c, out_bool.as_ptr(), 3, yb.as_mut_ptr()), 0);
        };
        step(0);
        let (n, ()) = counting::allocations_during(|| {
            for k in 1..200 {
                step(k);
            }
        });
        assert_eq!(
            n, 0,
            "allocations in 200 steps with the getters of three types"
        );
        // the getters wrote the host's arrays: a Boolean is 0 or 1, the step log is off
        assert!(yb.iter().all(|&x| x == 0 || x == 1) && yb[2] == 0, "{yb:?}");
        assert!(y[0] > 0.0 && yi[0] == 0, "{y:?} {yi:?}");
        fmi2FreeInstance(c);
    }
}
