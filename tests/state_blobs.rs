//! fmi2DeSerializeFMUstate under damaged and foreign blobs, for both models,
//! through the real libcablerobot.so.
//!
//! Each blob is offered to an instance that has a twin, driven identically and never shown a bad
//! blob. A refusal must be fmi2Error with a logger message and no state handed out, and must
//! leave the instance unchanged: every Real, Integer and Boolean value equal to the twin's bit
//! for bit, the model section of a fresh fmi2GetFMUstate equal to the twin's byte for byte, and
//! (after fmi2SetFMUstate from a state taken before, which the refusal's Error phase requires)
//! the next steps equal to the twin's bit for bit.
//!
//! Blobs: every truncation, single-bit flips at every byte (first half of the bits, seeded;
//! in the quick tier's debug build the truncations at even lengths and the flips at odd bytes),
//! appended bytes, empty, random garbage, the other model's state, a state sealed under another
//! GUID, another format version with a valid checksum, and re-sealed blobs (valid envelope and
//! checksum) whose glue or model section is truncated, extended, bit-flipped or has NaN/inf
//! written over its floats: those may be accepted only if the restored instance then steps
//! without a crash and with finite outputs, or refuses the step with a message.

use crate::common;

use cablerobot::fmi::state;
use common::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sha2::{Digest, Sha256};
use std::ffi::{c_char, c_void};

const H: f64 = 1e-3;

/// One ordinary step of either model at time t.
fn step(f: &Fmu, t: f64) -> i32 {
    if f.kind == Kind::Robot {
        let s = f.set_real(&HEAVE_INPUTS, &heave(t));
        assert_eq!(s, OK, "{}", f.last_message());
    }
    f.do_step(t, H)
}

fn started(kind: Kind, name: &str, n: usize) -> Fmu {
    let f = Fmu::new(kind, name);
    f.init_with(Some(100.0), |f| {
        if f.kind == Kind::Robot {
            assert_eq!(f.set_real(&HEAVE_INPUTS, &heave(0.0)), OK);
        }
    });
    for k in 0..n {
        assert_eq!(step(&f, k as f64 * H), OK, "{}", f.last_message());
    }
    f
}

fn get_state(f: &Fmu) -> *mut c_void {
    let mut s: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { (api().fmi2GetFMUstate)(f.c, &mut s) },
        OK,
        "{}",
        f.last_message()
    );
    s
}

fn serialize(f: &Fmu, s: *mut c_void) -> Vec<u8> {
    let mut n = 0usize;
    unsafe {
        assert_eq!((api().fmi2SerializedFMUstateSize)(f.c, s, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            (api().fmi2SerializeFMUstate)(f.c, s, b.as_mut_ptr() as *mut c_char, n),
            OK
        );
        b
    }
}

fn free_state(f: &Fmu, mut s: *mut c_void) {
    assert_eq!(unsafe { (api().fmi2FreeFMUstate)(f.c, &mut s) }, OK);
}

/// The model section of the instance's current state.
fn model_section(f: &Fmu) -> Vec<u8> {
    let s = get_state(f);
    let b = serialize(f, s);
    free_state(f, s);
    state::open(&b, &f.kind.info().guid).unwrap().1.to_vec()
}

fn reseal_with_version(blob: &[u8], version: u32) -> Vec<u8> {
    let mut b = blob[..blob.len() - 8].to_vec();
    b[8..12].copy_from_slice(&version.to_le_bytes());
    let d = Sha256::digest(&b);
    b.extend_from_slice(&d[..8]);
    b
}

/// Runs the checks of the module doc on one model; returns (refused, accepted) counts. With
/// `resealed` false only the blobs that must be refused are offered.
fn blobs_are_refused_and_change_nothing(kind: Kind, resealed: bool) -> (usize, usize) {
    let n0 = 300;
    let f = started(kind, "victim", n0);
    let twin = started(kind, "twin", n0);
    let other_kind = if kind == Kind::Robot {
        Kind::Ship
    } else {
        Kind::Robot
    };
    let other = started(other_kind, "other", 10);
    let guid = kind.info().guid.clone();

    let keep = get_state(&f);
    let blob = serialize(&f, keep);
    assert_eq!(
        blob,
        serialize(&twin, get_state_leak(&twin)),
        "twins start equal"
    );
    let (glue, model) = state::open(&blob, &guid).unwrap();
    let (glue, model) = (glue.to_vec(), model.to_vec());

    let mut r = ChaCha8Rng::seed_from_u64(5);
    let mut bad: Vec<(String, Vec<u8>)> = vec![
        ("empty".into(), vec![]),
        (
            "garbage".into(),
            (0..blob.len()).map(|_| r.random()).collect(),
        ),
        (
            "other model's state".into(),
            serialize(&other, get_state_leak(&other)),
        ),
        (
            "another GUID".into(),
            state::seal("{11111111-2222-3333-4444-555555555555}", &glue, &model),
        ),
        (
            format!("format version {}, valid checksum", state::VERSION + 1),
            reseal_with_version(&blob, state::VERSION + 1),
        ),
        (
            // release 0.2.0's format, the loop's state in four pieces (one release older)
            format!("format version {}, valid checksum", state::VERSION - 1),
            reseal_with_version(&blob, state::VERSION - 1),
        ),
        (
            // the format before the winch drives' state (two releases older)
            format!("format version {}, valid checksum", state::VERSION - 2),
            reseal_with_version(&blob, state::VERSION - 2),
        ),
        (
            "format version 0, valid checksum".into(),
            reseal_with_version(&blob, 0),
        ),
        ("trailing byte".into(), [blob.clone(), vec![0]].concat()),
        (
            "trailing 100 bytes".into(),
            [blob.clone(), vec![7; 100]].concat(),
        ),
        (
            "glue empty, resealed".into(),
            state::seal(&guid, &[], &model),
        ),
        (
            "model empty, resealed".into(),
            state::seal(&guid, &glue, &[]),
        ),
    ];
    // every byte in `make test` (release); every other byte, alternating between the two, in
    // the quick tier (debug assertions on), which keeps it within its minutes
    let stride = if cfg!(debug_assertions) { 2 } else { 1 };
    for n in (0..blob.len()).step_by(stride) {
        bad.push((
            format!("truncated to {n} of {}", blob.len()),
            blob[..n].to_vec(),
        ));
    }
    for i in (stride - 1..blob.len()).step_by(stride) {
        let mut b = blob.clone();
        b[i] ^= 1 << r.random_range(0..8);
        bad.push((format!("bit flip in byte {i}"), b));
    }
    // Re-sealed mutations: only the content checks can catch these.
    let mut maybe: Vec<(String, Vec<u8>)> = Vec::new();
    for n in (0..model.len()).step_by(7) {
        bad.push((
            format!("model truncated to {n}, resealed"),
            state::seal(&guid, &glue, &model[..n]),
        ));
    }
    for n in 0..glue.len() {
        bad.push((
            format!("glue truncated to {n}, resealed"),
            state::seal(&guid, &glue[..n], &model),
        ));
    }
    bad.push((
        "model extended, resealed".into(),
        state::seal(&guid, &glue, &[model.clone(), vec![0; 8]].concat()),
    ));
    for (i, v) in [(8usize, f64::NAN), (16, f64::INFINITY), (24, f64::NAN)] {
        let mut g = glue.clone();
        g[i - 4..i + 4].copy_from_slice(&v.to_le_bytes());
        bad.push((
            format!("glue time at {} = {v}, resealed", i - 4),
            state::seal(&guid, &g, &model),
        ));
    }
    let mut g = glue.clone();
    g[0..4].copy_from_slice(&77u32.to_le_bytes());
    bad.push((
        "glue phase 77, resealed".into(),
        state::seal(&guid, &g, &model),
    ));
    for _ in 0..300 {
        let mut m = model.clone();
        let i = r.random_range(0..m.len().saturating_sub(8).max(1));
        match r.random_range(0..3) {
            0 => m[i..i + 8].copy_from_slice(&f64::NAN.to_le_bytes()),
            1 => m[i..i + 8].copy_from_slice(&f64::INFINITY.to_le_bytes()),
            _ => m[i] ^= 1 << r.random_range(0..8),
        }
        maybe.push((
            format!("model bytes {i}.. overwritten, resealed"),
            state::seal(&guid, &glue, &m),
        ));
    }

    let before = f.snapshot_bits();
    assert_eq!(before, twin.snapshot_bits());
    let (mut refused, mut accepted) = (0, 0);
    let mut offer = |what: &str, b: &[u8], must_refuse: bool| {
        let mut s: *mut c_void = std::ptr::null_mut();
        let n0 = f.count();
        let st = unsafe {
            (api().fmi2DeSerializeFMUstate)(f.c, b.as_ptr() as *const c_char, b.len(), &mut s)
        };
        if st == OK {
            assert!(!must_refuse, "{what}: accepted");
            accepted += 1;
            // whatever it holds, restoring and stepping must not crash or give NaN silently
            let sst = unsafe { (api().fmi2SetFMUstate)(f.c, s) };
            if sst == OK {
                let mut t = 0.0;
                unsafe { (api().fmi2GetRealStatus)(f.c, 2, &mut t) };
                let st2 = step(&f, t);
                if st2 == OK {
                    for (v, x) in f.all_real_vrs().iter().zip(f.get_reals(&f.all_real_vrs())) {
                        let info = kind.info();
                        let var = info.table.get(*v).unwrap();
                        if var.causality == cablerobot::fmi::variables::Causality::Output {
                            assert!(
                                x.is_finite(),
                                "{what}: accepted, stepped OK, {} = {x}",
                                var.name
                            );
                        }
                    }
                } else {
                    assert!(
                        f.count() > n0,
                        "{what}: step status {st2} without a message"
                    );
                }
            } else {
                assert!(f.count() > n0, "{what}: set status {sst} without a message");
            }
            free_state(&f, s);
        } else {
            refused += 1;
            assert_eq!(st, ERROR, "{what}");
            assert!(s.is_null(), "{what}: a state was handed out");
            assert!(f.count() > n0, "{what}: refused without a logger message");
            assert!(
                f.last_message().contains("fmi2DeSerializeFMUstate"),
                "{what}: {}",
                f.last_message()
            );
            assert_eq!(f.snapshot_bits(), before, "{what}: values changed");
            assert_eq!(model_section(&f), model, "{what}: model state changed");
        }
        // back to the common point (the refusal leaves the instance in the Error phase)
        assert_eq!(unsafe { (api().fmi2SetFMUstate)(f.c, keep) }, OK, "{what}");
    };
    for (what, b) in &bad {
        offer(what, b, true);
    }
    if resealed {
        for (what, b) in &maybe {
            offer(what, b, false);
        }
    }
    // The subsequent steps equal the untouched twin's bit for bit.
    for k in n0..n0 + 200 {
        let t = k as f64 * H;
        assert_eq!(step(&f, t), OK, "{}", f.last_message());
        assert_eq!(step(&twin, t), OK);
    }
    assert_eq!(
        f.snapshot_bits(),
        twin.snapshot_bits(),
        "after 200 more steps"
    );
    free_state(&f, keep);
    (refused, accepted)
}

/// A state the caller does not free (the instance's drop happens at the end of the test).
fn get_state_leak(f: &Fmu) -> *mut c_void {
    get_state(f)
}

#[test]
fn robot_refuses_damaged_and_foreign_blobs_and_stays_unchanged() {
    let (refused, _) = blobs_are_refused_and_change_nothing(Kind::Robot, false);
    eprintln!("robot: {refused} blobs refused");
    assert!(refused > 1000);
}

#[test]
fn robot_resealed_states_step_finite_or_refuse() {
    let (refused, accepted) = blobs_are_refused_and_change_nothing(Kind::Robot, true);
    eprintln!("robot: {refused} blobs refused, {accepted} re-sealed mutations accepted");
}

#[test]
fn ship_refuses_damaged_and_foreign_blobs_and_stays_unchanged() {
    let (refused, accepted) = blobs_are_refused_and_change_nothing(Kind::Ship, true);
    eprintln!("ship: {refused} blobs refused, {accepted} re-sealed mutations accepted");
    assert!(refused > 100);
}

#[test]
fn a_refused_blob_leaves_the_error_phase_until_a_good_state_or_reset() {
    // The refusal is fmi2Error, after which FMI 2.0 allows only a restore, reset or free: a
    // DoStep is refused with "illegal call sequence"; fmi2SetFMUstate makes it usable again.
    let f = started(Kind::Robot, "phase", 10);
    let keep = get_state(&f);
    let junk = [0u8; 40];
    let mut s: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { (api().fmi2DeSerializeFMUstate)(f.c, junk.as_ptr() as *const c_char, 40, &mut s) },
        ERROR
    );
    assert_eq!(f.do_step(10.0 * H, H), ERROR);
    assert!(
        f.last_message().contains("illegal call sequence"),
        "{}",
        f.last_message()
    );
    assert_eq!(unsafe { (api().fmi2SetFMUstate)(f.c, keep) }, OK);
    assert_eq!(step(&f, 10.0 * H), OK);
    free_state(&f, keep);
}
