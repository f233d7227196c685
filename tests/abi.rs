//! ABI tests: they load the built shared library (libcablerobot.so of the test's profile, see
//! tests/ffi_api) with libloading and drive it through the FMI 2.0 C functions, as a host
//! would.

#![allow(clippy::missing_safety_doc)]

use cablerobot::fmi::model::Model;
use cablerobot::fmi::robot::CableRobot;
use cablerobot::params::paper_set_point;
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion, TaylorHold};
use cablerobot::{Params, Simulation, Targets};
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;

use crate::common;
use common::*;

/// The stop time of every run here (fmi2DoStep past it is refused).
const STOP: f64 = 20.0;

/// Pose only: rotator.down at t, and its rate and acceleration through
/// fmi2SetRealInputDerivatives (orders 1, 2).
fn set_derivatives(f: &Fmu, t: f64) {
    let [down, rate, acc] = heave(t);
    assert_eq!(f.set_real(&["rotator.down"], &[down]), OK);
    let d = vr("rotator.down");
    let v = [d, d];
    let o = [1, 2];
    let x = [rate, acc];
    unsafe {
        assert_eq!(
            (api().fmi2SetRealInputDerivatives)(f.c, v.as_ptr(), 2, o.as_ptr(), x.as_ptr()),
            OK
        )
    };
}

fn output_vrs() -> Vec<u32> {
    let mut v: Vec<u32> = (1..=12)
        .map(|i| vr(&format!("cable[{i}].tension")))
        .collect();
    for n in [
        "spreader.z",
        "effector.z",
        "effector.down",
        "rotator.force.down",
        "control.error_norm",
    ] {
        v.push(vr(n));
    }
    v
}

/// Runs `n` heave steps of `h` from `t0`, returning the outputs after each.
fn run(f: &Fmu, t0: f64, n: usize, h: f64) -> Vec<Vec<f64>> {
    let vrs = output_vrs();
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * h;
            assert_eq!(f.heave_step(t, h), OK, "step at {t}: {}", f.last_message());
            f.get_reals(&vrs)
        })
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(
            CStr::from_ptr((api().fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr((api().fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn full_lifecycle_matches_the_core_bit_for_bit() {
    let f = Fmu::robot("life");
    f.init_heave(Some(STOP));
    let h = 1e-3;
    let n = 1000;
    let rows = run(&f, 0.0, n, h);
    // The same run on the core directly, with the same second-order hold.
    let heave = SinusoidalMotion::paper_heave();
    let mut sim = Simulation::new(
        Params::default(),
        0.0,
        &heave.at(0.0),
        &Targets::set_point(paper_set_point()),
    )
    .unwrap();
    for k in 0..n {
        let t = k as f64 * h;
        let hold = TaylorHold {
            t0: t,
            sample: heave.at(t),
        };
        sim.step(
            h,
            &hold,
            &Targets {
                t0: t,
                sample: Targets::set_point(paper_set_point()).sample,
            },
        )
        .unwrap();
    }
    let o = sim.outputs();
    for (i, (&got, &want)) in rows[n - 1].iter().zip(&o.tension).enumerate().take(12) {
        assert_eq!(got.to_bits(), want.to_bits(), "cable {}", i + 1);
        assert!(want > 0.0);
    }
    assert_eq!(rows[n - 1][14].to_bits(), o.effector_ned[2].to_bits());
    let mut t = f64::NAN;
    unsafe {
        assert_eq!((api().fmi2GetRealStatus)(f.c, 2, &mut t), OK);
        assert!((t - 1.0).abs() < 1e-12, "last successful time {t}");
        let mut term = 7;
        assert_eq!((api().fmi2GetBooleanStatus)(f.c, 3, &mut term), OK);
        assert_eq!(term, 0);
        assert_eq!((api().fmi2Terminate)(f.c), OK);
    }
    // Getters still work after Terminate; DoStep does not.
    assert_eq!(
        f.get_real("cable[1].tension").to_bits(),
        o.tension[0].to_bits()
    );
    assert_eq!(f.do_step(1.0, h), ERROR);
    // Booleans, Integers and Strings.
    unsafe {
        let v = [vr("cable[1].slack"), vr("log.enabled")];
        let mut b = [7; 2];
        assert_eq!(
            (api().fmi2GetBoolean)(f.c, v.as_ptr(), 2, b.as_mut_ptr()),
            OK
        );
        assert_eq!(b, [0, 0]);
        let v = [vr("rotator.derivatives"), vr("log.decimation")];
        let mut i = [7; 2];
        assert_eq!(
            (api().fmi2GetInteger)(f.c, v.as_ptr(), 2, i.as_mut_ptr()),
            OK
        );
        assert_eq!(i, [3, 20]);
        let v = vr("log.path");
        let mut s: *const c_char = std::ptr::null();
        assert_eq!((api().fmi2GetString)(f.c, &v, 1, &mut s), OK);
        assert_eq!(CStr::from_ptr(s).to_str().unwrap(), "");
    }
}

#[test]
fn instantiate_refuses_wrong_guid_model_exchange_and_null_callbacks() {
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let log = Fmu::instantiate(Kind::Robot, "g", 1, &bad, true, false)
        .err()
        .expect("wrong GUID refused");
    assert!(
        log.iter()
            .any(|(s, c, m)| *s == ERROR && c == "logStatusError" && m.contains("GUID")),
        "{log:?}"
    );
    let log = Fmu::instantiate(Kind::Robot, "me", 0, &guid(), true, false)
        .err()
        .expect("ModelExchange refused");
    assert!(
        log.iter().any(|(_, _, m)| m.contains("fmi2ModelExchange")),
        "{log:?}"
    );
    unsafe {
        let name = CString::new("x").unwrap();
        let c = (api().fmi2Instantiate)(
            name.as_ptr(),
            1,
            guid().as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null(), "NULL callbacks refused");
        let cb = Callbacks {
            logger: None,
            allocate: None,
            free: None,
            step_finished: None,
            env: std::ptr::null_mut(),
        };
        let c = (api().fmi2Instantiate)(
            std::ptr::null(),
            1,
            guid().as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null(), "NULL instanceName refused");
        // A NULL logger is fine, and so are file: resource locations.
        let res = CString::new("file:///tmp/some%20dir/resources").unwrap();
        let c = (api().fmi2Instantiate)(name.as_ptr(), 1, guid().as_ptr(), res.as_ptr(), &cb, 0, 1);
        assert!(!c.is_null());
        assert_eq!(
            (api().fmi2DoStep)(c, 0.0, 0.1, 1),
            ERROR,
            "no logger, still refused"
        );
        (api().fmi2FreeInstance)(c);
        (api().fmi2FreeInstance)(std::ptr::null_mut());
        assert_eq!((api().fmi2DoStep)(std::ptr::null_mut(), 0.0, 0.1, 1), ERROR);
    }
}

#[test]
fn calls_in_the_wrong_state_are_refused_with_a_message() {
    let f = Fmu::robot("seq");
    assert_eq!(f.do_step(0.0, 0.01), ERROR);
    let m = f.last_message();
    assert!(
        m.contains("fmi2DoStep") && m.contains("Instantiated"),
        "{m}"
    );
    // After an Error only Reset, FreeInstance, SetFMUstate and getters are allowed.
    unsafe {
        assert_eq!((api().fmi2EnterInitializationMode)(f.c), ERROR);
        assert!(
            f.last_message().contains("state Error"),
            "{}",
            f.last_message()
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        assert_eq!((api().fmi2ExitInitializationMode)(f.c), ERROR);
        assert!(f.last_message().contains("fmi2ExitInitializationMode"));
        assert_eq!((api().fmi2Reset)(f.c), OK);
    }
    f.init_heave(Some(STOP));
    unsafe {
        assert_eq!((api().fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
    }
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_change_nothing() {
    let f = Fmu::robot("bad");
    f.init_heave(Some(STOP));
    assert_eq!(run(&f, 0.0, 10, 1e-3).len(), 10);
    let before = f.get_real("target.effector.z");
    let reset_and_init = |f: &Fmu| unsafe {
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
    };
    // NaN in a batch: nothing of the batch is applied.
    assert_eq!(
        f.set_real(
            &["target.effector.z", "target.spreader.z"],
            &[12.0, f64::NAN]
        ),
        ERROR
    );
    assert!(
        f.last_message().contains("target.spreader.z") && f.last_message().contains("NaN"),
        "{}",
        f.last_message()
    );
    assert_eq!(
        f.get_real("target.effector.z"),
        before,
        "refused batch left values unchanged"
    );
    reset_and_init(&f);
    assert_eq!(f.set_real(&["rotator.down"], &[f64::INFINITY]), ERROR);
    assert!(f.last_message().contains("rotator.down"));
    reset_and_init(&f);
    // a deck input that is not finite, by its name
    assert_eq!(f.set_real(&["deck.v_z"], &[f64::NAN]), ERROR);
    assert!(
        f.last_message().contains("deck.v_z"),
        "{}",
        f.last_message()
    );
    reset_and_init(&f);
    // Unknown value reference.
    let v = 99_999u32;
    let x = 1.0;
    assert_eq!(unsafe { (api().fmi2SetReal)(f.c, &v, 1, &x) }, ERROR);
    assert!(f.last_message().contains("99999"), "{}", f.last_message());
    reset_and_init(&f);
    // A fixed parameter after initialization, an output at any time.
    assert_eq!(f.set_real(&["spreader.mass"], &[120.0]), ERROR);
    assert!(
        f.last_message().contains("spreader.mass") && f.last_message().contains("StepComplete"),
        "{}",
        f.last_message()
    );
    reset_and_init(&f);
    assert_eq!(f.set_real(&["cable[3].tension"], &[1.0]), ERROR);
    assert!(f.last_message().contains("cable[3].tension"));
    reset_and_init(&f);
    // Wrong type.
    assert_eq!(f.set_bool("spreader.mass", true), ERROR);
    assert!(f.last_message().contains("spreader.mass") && f.last_message().contains("Real"));
    reset_and_init(&f);
    // NULL arrays with n > 0 are errors; n = 0 with NULL is fine.
    unsafe {
        assert_eq!(
            (api().fmi2SetReal)(f.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (api().fmi2GetReal)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (api().fmi2SetReal)(f.c, std::ptr::null(), 2, std::ptr::null()),
            ERROR
        );
        assert!(f.last_message().contains("NULL"));
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
        let v = vr("cable[1].tension");
        assert_eq!((api().fmi2GetReal)(f.c, &v, 1, std::ptr::null_mut()), ERROR);
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
        let mut size = 0usize;
        assert_eq!(
            (api().fmi2SerializedFMUstateSize)(f.c, std::ptr::null_mut(), &mut size),
            ERROR
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
    }
    // Communication points and step sizes.
    assert_eq!(f.do_step(0.5, 0.01), ERROR);
    assert!(f.last_message().contains("currentCommunicationPoint"));
    reset_and_init(&f);
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(f.do_step(0.0, h), ERROR, "h = {h}");
        assert!(f.last_message().contains("communicationStepSize"));
        reset_and_init(&f);
    }
    assert_eq!(f.do_step(0.0, 25.0), ERROR);
    assert!(f.last_message().contains("stopTime"));
    reset_and_init(&f);
    // fmpy's float sums: a tiny mismatch in t is accepted.
    assert_eq!(f.do_step(0.0, 0.009999999999999998), OK);
    assert_eq!(f.do_step(0.01 + 1e-15, 0.01), OK);
    // Integer ranges.
    unsafe {
        assert_eq!((api().fmi2Reset)(f.c), OK);
        let v = vr("control.switching");
        let x = 5;
        assert_eq!((api().fmi2SetInteger)(f.c, &v, 1, &x), ERROR);
        assert!(
            f.last_message().contains("control.switching") && f.last_message().contains("maximum")
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
    }
    // A value below a parameter's declared minimum is refused when set, with its name; one the
    // minimum admits but the model does not (a mass must be above 0) is refused at
    // fmi2ExitInitializationMode with its name.
    unsafe {
        assert_eq!(f.set_real(&["spreader.mass"], &[-1.0]), ERROR);
        assert!(
            f.last_message().contains("spreader.mass") && f.last_message().contains("minimum"),
            "{}",
            f.last_message()
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        assert_eq!(f.set_real(&["spreader.mass"], &[0.0]), OK);
        assert_eq!((api().fmi2EnterInitializationMode)(f.c), OK);
        assert_eq!((api().fmi2ExitInitializationMode)(f.c), ERROR);
        assert!(
            f.last_message().contains("spreader.mass = 0"),
            "{}",
            f.last_message()
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        assert_eq!(
            get_real_after_init(&f, "spreader.mass"),
            100.0,
            "reset restores start values"
        );
    }
    // Unsupported functions say so.
    unsafe {
        f.init_heave(Some(STOP));
        assert_eq!(
            (api().fmi2GetDirectionalDerivative)(
                f.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        assert!(
            f.last_message().contains("not supported"),
            "{}",
            f.last_message()
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
        let v = vr("cable[1].tension");
        let o = 1;
        let mut x = 0.0;
        assert_eq!(
            (api().fmi2GetRealOutputDerivatives)(f.c, &v, 1, &o, &mut x),
            ERROR
        );
        assert!(f.last_message().contains("not supported"));
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
        assert_eq!((api().fmi2CancelStep)(f.c), ERROR);
        assert_eq!((api().fmi2Reset)(f.c), OK);
        f.init_heave(Some(STOP));
        let mut st = 0;
        // No step is ever pending: fmi2DoStepStatus is not available, fmi2Discard (FMI 2.0,
        // fmi2GetStatus), logged under logStatusDiscard; the instance goes on.
        assert_eq!((api().fmi2GetStatus)(f.c, 0, &mut st), DISCARD);
        let (status, cat, text) = f.messages().last().cloned().unwrap();
        assert_eq!(
            (status, cat.as_str()),
            (DISCARD, "logStatusDiscard"),
            "{text}"
        );
        assert!(text.contains("no step is pending"), "{text}");
        assert_eq!(f.do_step(0.0, 1e-3), OK, "{}", f.last_message());
        // not an fmi2StatusKind at all: an error
        assert_eq!((api().fmi2GetStatus)(f.c, 9, &mut st), ERROR);
        assert_eq!((api().fmi2Reset)(f.c), OK);
        // An unknown category is ignored with a warning; the known ones apply.
        let cats = [c"logNoSuch".as_ptr(), c"logEvents".as_ptr()];
        assert_eq!(
            (api().fmi2SetDebugLogging)(f.c, 1, 2, cats.as_ptr()),
            WARNING
        );
        let (status, _, text) = f.messages().last().cloned().unwrap();
        assert_eq!(status, WARNING);
        assert!(text.contains("logNoSuch"), "{text}");
        f.init_heave(Some(STOP));
        assert!(
            f.messages().last().unwrap().1 == "logEvents",
            "logEvents was switched on: {:?}",
            f.messages().last()
        );
        assert_eq!((api().fmi2Terminate)(f.c), OK);
        assert_eq!(f.do_step(20.0, 0.1), ERROR);
    }
    // Every refusal came with an error message under logStatusError.
    let msgs = f.messages();
    assert!(msgs
        .iter()
        .filter(|m| m.0 == ERROR)
        .all(|m| m.1 == "logStatusError" && !m.2.is_empty()));
}

/// Enters initialization mode to read a parameter, then resets.
fn get_real_after_init(f: &Fmu, name: &str) -> f64 {
    unsafe {
        assert_eq!((api().fmi2EnterInitializationMode)(f.c), OK);
        let x = f.get_real(name);
        assert_eq!((api().fmi2Reset)(f.c), OK);
        x
    }
}

#[test]
fn debug_logging_filters_categories() {
    let f = Fmu::robot("dbg");
    unsafe {
        let cats = [c"logEvents".as_ptr()];
        assert_eq!((api().fmi2SetDebugLogging)(f.c, 1, 1, cats.as_ptr()), OK);
        f.init_heave(Some(STOP));
        assert!(f.messages().iter().any(|m| m.1 == "logEvents"));
        let n = f.messages().len();
        assert_eq!((api().fmi2SetDebugLogging)(f.c, 0, 0, std::ptr::null()), OK);
        assert_eq!((api().fmi2Terminate)(f.c), OK);
        assert_eq!(f.messages().len(), n, "events are off");
        assert_eq!(f.do_step(0.0, 0.1), ERROR);
        assert_eq!(f.messages().len(), n + 1, "errors are still reported");
    }
}

#[test]
fn reset_and_reinitialization_repeat_the_run() {
    let f = Fmu::robot("reset");
    f.init_heave(Some(STOP));
    let a = run(&f, 0.0, 200, 1e-3);
    unsafe { assert_eq!((api().fmi2Reset)(f.c), OK) };
    f.init_heave(Some(STOP));
    let b = run(&f, 0.0, 200, 1e-3);
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn two_instances_on_two_threads_match_a_serial_run() {
    let serial = {
        let f = Fmu::robot("serial");
        f.init_heave(Some(STOP));
        run(&f, 0.0, 500, 1e-3)
    };
    let handles: Vec<_> = (0..2)
        .map(|k| {
            std::thread::spawn(move || {
                let f = Fmu::robot(&format!("thread{k}"));
                f.init_heave(Some(STOP));
                run(&f, 0.0, 500, 1e-3)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(bits(&h.join().unwrap()), bits(&serial));
    }
}

#[test]
fn state_round_trip_in_process_and_through_bytes() {
    let f = Fmu::robot("state");
    f.init_heave(Some(STOP));
    let h = 1e-3;
    run(&f, 0.0, 200, h);
    let mut s: *mut c_void = std::ptr::null_mut();
    unsafe { assert_eq!((api().fmi2GetFMUstate)(f.c, &mut s), OK) };
    let t0 = 200.0 * h;
    let ahead = run(&f, t0, 100, h);
    unsafe { assert_eq!((api().fmi2SetFMUstate)(f.c, s), OK) };
    assert_eq!(
        bits(&run(&f, t0, 100, h)),
        bits(&ahead),
        "in-process restore continues bit for bit"
    );

    // Through bytes into another instance.
    let mut size = 0usize;
    let blob = unsafe {
        assert_eq!((api().fmi2SerializedFMUstateSize)(f.c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            (api().fmi2SerializeFMUstate)(f.c, s, buf.as_mut_ptr() as *mut c_char, size),
            OK
        );
        assert_eq!(
            (api().fmi2SerializeFMUstate)(f.c, s, buf.as_mut_ptr() as *mut c_char, size - 1),
            ERROR
        );
        assert_eq!((api().fmi2Reset)(f.c), OK);
        buf
    };
    let g = Fmu::robot("other");
    g.init_heave(Some(STOP));
    let mut s2: *mut c_void = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            (api().fmi2DeSerializeFMUstate)(
                g.c,
                blob.as_ptr() as *const c_char,
                blob.len(),
                &mut s2
            ),
            OK
        );
        assert_eq!((api().fmi2SetFMUstate)(g.c, s2), OK);
    }
    assert_eq!(
        bits(&run(&g, t0, 100, h)),
        bits(&ahead),
        "restored from bytes continues bit for bit"
    );

    // Damaged and foreign blobs are refused and change nothing.
    let probe = output_vrs();
    unsafe { assert_eq!((api().fmi2SetFMUstate)(g.c, s2), OK) };
    let now = g.get_reals(&probe);
    let foreign = {
        let info = CableRobot::info();
        let (glue, model) = cablerobot::fmi::state::open(&blob, &info.guid).unwrap();
        cablerobot::fmi::state::seal("{11111111-2222-3333-4444-555555555555}", glue, model)
    };
    let mut damaged: Vec<(String, Vec<u8>)> =
        vec![("foreign GUID".into(), foreign), ("empty".into(), vec![])];
    for n in [1, 8, 12, blob.len() / 2, blob.len() - 1] {
        damaged.push((format!("truncated to {n}"), blob[..n].to_vec()));
    }
    for i in [0, 9, 20, 60, blob.len() / 2, blob.len() - 1] {
        let mut b = blob.clone();
        b[i] ^= 0x04;
        damaged.push((format!("bit flip at {i}"), b));
    }
    let mut extended = blob.clone();
    extended.push(0);
    damaged.push(("trailing byte".into(), extended));
    for (what, b) in &damaged {
        let mut s3: *mut c_void = std::ptr::null_mut();
        let st = unsafe {
            (api().fmi2DeSerializeFMUstate)(g.c, b.as_ptr() as *const c_char, b.len(), &mut s3)
        };
        assert_eq!(st, ERROR, "{what}");
        assert!(s3.is_null(), "{what}");
        assert!(
            g.last_message().contains("serialized FMU state"),
            "{what}: {}",
            g.last_message()
        );
        assert_eq!(
            bits(&[g.get_reals(&probe)]),
            bits(std::slice::from_ref(&now)),
            "{what}: instance unchanged"
        );
        // Back to a usable instance from the good state.
        unsafe { assert_eq!((api().fmi2SetFMUstate)(g.c, s2), OK) };
    }
    assert_eq!(
        bits(&run(&g, t0, 100, h)),
        bits(&ahead),
        "still continues bit for bit"
    );
    unsafe {
        assert_eq!((api().fmi2FreeFMUstate)(f.c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!((api().fmi2FreeFMUstate)(g.c, &mut s2), OK);
        assert_eq!(
            (api().fmi2FreeFMUstate)(g.c, &mut s2),
            OK,
            "freeing NULL is fine"
        );
    }
}

#[test]
fn input_derivatives_drive_the_step_like_rate_inputs() {
    // Heave given as pose + fmi2SetRealInputDerivatives equals pose + rate/acceleration inputs.
    let a = Fmu::robot("rates");
    a.init_heave(Some(STOP));
    let expect = run(&a, 0.0, 300, 1e-3);
    let b = Fmu::robot("derivs");
    b.init_with(Some(STOP), |f| set_derivatives(f, 0.0));
    let vrs = output_vrs();
    let down = vr("rotator.down");
    let mut got = Vec::new();
    for k in 0..300 {
        let t = k as f64 * 1e-3;
        set_derivatives(&b, t);
        assert_eq!(b.do_step(t, 1e-3), OK);
        got.push(b.get_reals(&vrs));
    }
    assert_eq!(bits(&got), bits(&expect));
    // Order 3 is not used: ignored with one warning, the instance goes on unchanged.
    let v = down;
    let o = 3;
    let x = 0.0;
    let n = b.messages().len();
    for call in 0..3 {
        assert_eq!(
            unsafe { (api().fmi2SetRealInputDerivatives)(b.c, &v, 1, &o, &x) },
            if call == 0 { WARNING } else { OK },
            "the call that sent the warning returns fmi2Warning"
        );
    }
    let new: Vec<_> = b.messages()[n..].to_vec();
    assert_eq!(new.len(), 1, "one warning, not one per call: {new:?}");
    assert!(new[0].2.contains("order 3"), "{new:?}");
    // Order 0 and negative orders are not derivatives: refused.
    let o = 0;
    assert_eq!(
        unsafe { (api().fmi2SetRealInputDerivatives)(b.c, &v, 1, &o, &x) },
        ERROR
    );
}

#[test]
fn input_derivatives_of_every_continuous_input_are_accepted() {
    // A master that extrapolates every connected input: derivatives of orders 1..3 of every
    // continuous Real input. The rotator pose inputs use orders 1 and 2, everything else is
    // ignored with one warning per variable (and one per variable for orders above 2),
    // however many calls, and the run equals the one without the unused derivatives.
    use cablerobot::fmi::variables::{self, Causality, Variability};
    let inputs: Vec<(u32, String)> = CableRobot::info()
        .table
        .variables()
        .iter()
        .filter(|v| {
            v.var_type == variables::Kind::Real
                && v.causality == Causality::Input
                && v.variability == Variability::Continuous
        })
        .map(|v| (v.vr, v.name.clone()))
        .collect();
    assert!(
        inputs.len() >= 54,
        "{} continuous Real inputs",
        inputs.len()
    );
    let a = Fmu::robot("plain");
    a.init_heave(Some(STOP));
    let expect = run(&a, 0.0, 100, 1e-3);
    let b = Fmu::robot("extrapolating");
    b.init_heave(Some(STOP));
    let vrs = output_vrs();
    let mut got = Vec::new();
    for k in 0..100 {
        let t = k as f64 * 1e-3;
        assert_eq!(b.set_heave(t), OK);
        let [_, rate, acc] = heave(t);
        let mut v = Vec::new();
        let mut o = Vec::new();
        let mut x = Vec::new();
        for (vr, name) in &inputs {
            for order in 1..=3 {
                v.push(*vr);
                o.push(order);
                // the heave's own derivatives for rotator.down, zeros elsewhere
                x.push(match (name.as_str(), order) {
                    ("rotator.down", 1) => rate,
                    ("rotator.down", 2) => acc,
                    _ => 0.0,
                });
            }
        }
        let s = unsafe {
            (api().fmi2SetRealInputDerivatives)(b.c, v.as_ptr(), v.len(), o.as_ptr(), x.as_ptr())
        };
        assert!(s == OK || s == WARNING, "{s}: {}", b.last_message());
        assert_eq!(s == WARNING, k == 0, "warnings only on the first call");
        assert_eq!(b.do_step(t, 1e-3), OK, "{}", b.last_message());
        got.push(b.get_reals(&vrs));
    }
    // rotator.v_down / a_down set as inputs take precedence (rotator.derivatives = auto)
    assert_eq!(bits(&got), bits(&expect));
    let warnings: Vec<_> = b
        .messages()
        .into_iter()
        .filter(|m| m.0 == WARNING && m.2.contains("fmi2SetRealInputDerivatives"))
        .collect();
    let pose = 6; // rotator.north .. rotator.yaw: orders 1, 2 used, order 3 warned once
    assert_eq!(
        warnings.len(),
        (inputs.len() - pose) + pose,
        "one per unused input, one per pose input for order 3"
    );
    for (_, name) in &inputs {
        assert!(
            warnings.iter().any(|w| w.2.contains(&format!(" {name}"))),
            "{name} named"
        );
    }
}

#[test]
fn pose_only_host_gets_the_dynamics_from_the_history() {
    // Only rotator.down connected: rates and accelerations come from the pose history.
    let a = Fmu::robot("full");
    a.init_heave(Some(STOP));
    let expect = run(&a, 0.0, 3000, 1e-3);
    let b = Fmu::robot("pose-only");
    b.init_with(Some(STOP), |_| ());
    let vrs = output_vrs();
    let mut last = Vec::new();
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let m = SinusoidalMotion::paper_heave().at(t);
        assert_eq!(b.set_real(&["rotator.down"], &[m.position[2]]), OK);
        // The first steps estimate the rates from one or two poses: the allocation may not
        // meet the end-effector's wrench (or, with the exact one, cables go slack), which the
        // step reports as fmi2Warning with its message.
        let s = b.do_step(t, 1e-3);
        let m = b.last_message();
        assert!(
            s == OK
                || (s == WARNING
                    && (m.contains("went slack")
                        || m.contains("saturated")
                        || m.contains("cannot be met"))),
            "t = {t}: {s} {m}"
        );
        last = b.get_reals(&vrs);
    }
    for i in 0..12 {
        let (x, y) = (last[i], expect[2999][i]);
        assert!(
            (x - y).abs() <= 0.01 * y.abs(),
            "cable {}: {x} vs {y}",
            i + 1
        );
    }
}

#[test]
fn geometry_breakdown_is_a_discard_or_error_with_a_message() {
    // Drive the target far outside the workspace: tensions stay within limits and are flagged,
    // and a failing step says why instead of returning NaN.
    let f = Fmu::robot("edge");
    // the paper's exact law, which the plant clips
    assert_eq!(f.set_int("control.allocation", 0), OK);
    f.init_heave(Some(STOP));
    assert_eq!(
        f.set_real(&["target.effector.x", "target.spreader.x"], &[40.0, 40.0]),
        OK
    );
    let mut t = 0.0;
    let mut refusal = None;
    for _ in 0..3000 {
        // the messages read below are this step's own
        f.clear_log();
        let s = f.do_step(t, 1e-3);
        if s == WARNING {
            // a slack or saturation warning, or (losing control, faster than the error-controlled
            // integrator's floor) steps at the floor: the step is done
            let m = f.messages().last().cloned().unwrap();
            assert_eq!(m.0, WARNING);
            assert!(
                m.2.contains("slack") || m.2.contains("saturated") || m.2.contains("at the floor"),
                "{m:?}"
            );
        } else if s != OK {
            refusal = Some((s, f.last_message()));
            break;
        }
        t += 1e-3;
        for i in 1..=12 {
            let x = f.get_real(&format!("cable[{i}].tension"));
            assert!(
                x.is_finite() && (0.0..=10_000.0).contains(&x),
                "cable {i}: {x}"
            );
        }
    }
    // the target 40 m to the side drives the loop into a near-singular pose (after about
    // 0.66 s): the step there is discarded, and its message names the cable, its commanded
    // tension and the condition number against its limit
    let (s, m) = refusal.expect("the step into the near-singular pose is refused");
    eprintln!("refused at t = {t}: {s} {m}");
    assert!(s == DISCARD || s == ERROR, "status {s}: {m}");
    assert!(m.starts_with("fmi2DoStep"), "{m}");
    assert!(
        m.contains("cable[")
            && m.contains("condition number")
            && m.contains("solver.max_condition"),
        "{m}"
    );
    // the counts are readable after the refusal, and the tensions clipped before it
    let v = vr("control.saturated_count");
    let mut saturated = 0;
    unsafe { assert_eq!((api().fmi2GetInteger)(f.c, &v, 1, &mut saturated), OK) };
    let v2 = vr("control.slack_count");
    let mut slack = 0;
    unsafe { assert_eq!((api().fmi2GetInteger)(f.c, &v2, 1, &mut slack), OK) };
    assert!(
        saturated + slack > 0,
        "an unreachable target clips tensions"
    );
}

#[test]
fn model_description_is_up_to_date() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    let fresh = cablerobot::fmi::xml::model_description(&CableRobot::info());
    assert!(
        committed == fresh,
        "modelDescription/modelDescription.xml is stale: regenerate it with `{}`",
        cablerobot::fmi::xml::REGENERATE
    );
    assert!(fresh.contains(&CableRobot::info().guid));
}
