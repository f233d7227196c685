//! A serialized FMU state restores in another process and continues bit for bit.
//!
//! The test re-runs its own binary as a child (`child_serializes_and_continues`). The child
//! steps the robot through the paper's heave, serializes its state to a file, then steps on and
//! writes every value after each further step. The parent, a separate process with its own
//! copy of the library, deserializes the file into a fresh instance, takes the same steps and
//! must see the same bits.

use crate::common;

use common::*;
use std::ffi::{c_char, c_void};
use std::path::PathBuf;
use std::process::Command;

const H: f64 = 1e-3;
const BEFORE: usize = 700;
const AFTER: usize = 300;
const CHILD_ENV: &str = "CABLEROBOT_STATE_CHILD_DIR";

fn step(f: &Fmu, k: usize) {
    let t = k as f64 * H;
    let s = f.set_real(&HEAVE_INPUTS, &heave(t));
    assert_eq!(s, OK, "{}", f.last_message());
    assert_eq!(f.do_step(t, H), OK, "{}", f.last_message());
}

fn started(name: &str) -> Fmu {
    let f = Fmu::new(Kind::Robot, name);
    f.init_with(Some(100.0), |f| {
        let s = f.set_real(&HEAVE_INPUTS, &heave(0.0));
        assert_eq!(s, OK);
    });
    f
}

fn bytes_of(bits: &[u64]) -> Vec<u8> {
    bits.iter().flat_map(|b| b.to_le_bytes()).collect()
}

#[test]
#[ignore = "a child process: run by a_state_serialized_in_one_process_continues_in_another, skipped by make test-rust"]
fn child_serializes_and_continues() {
    let Some(dir) = std::env::var_os(CHILD_ENV).map(PathBuf::from) else {
        panic!("a child process, not a test: a_state_serialized_in_one_process_continues_in_another runs it with {CHILD_ENV} set (`make test-rust` skips it)");
    };
    let f = started("child");
    for k in 0..BEFORE {
        step(&f, k);
    }
    let mut s: *mut c_void = std::ptr::null_mut();
    let mut blob;
    unsafe {
        assert_eq!((api().fmi2GetFMUstate)(f.c, &mut s), OK);
        let mut n = 0usize;
        assert_eq!((api().fmi2SerializedFMUstateSize)(f.c, s, &mut n), OK);
        blob = vec![0u8; n];
        assert_eq!(
            (api().fmi2SerializeFMUstate)(f.c, s, blob.as_mut_ptr() as *mut c_char, n),
            OK
        );
        assert_eq!((api().fmi2FreeFMUstate)(f.c, &mut s), OK);
    }
    std::fs::write(dir.join("state.bin"), &blob).unwrap();
    let mut trace = Vec::new();
    for k in BEFORE..BEFORE + AFTER {
        step(&f, k);
        trace.extend(bytes_of(&f.snapshot_bits()));
    }
    std::fs::write(dir.join("trace.bin"), trace).unwrap();
}

#[test]
fn a_state_serialized_in_one_process_continues_in_another() {
    let dir = std::env::temp_dir().join(format!("cablerobot-state-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(std::env::current_exe().unwrap())
        .args([
            "--ignored",
            "--exact",
            &common::test_path(module_path!(), "child_serializes_and_continues"),
            "--test-threads=1",
        ])
        .env(CHILD_ENV, &dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let blob = std::fs::read(dir.join("state.bin")).unwrap();
    let expected = std::fs::read(dir.join("trace.bin")).unwrap();

    // a fresh instance in this process: initialized, then given the child's state
    let g = started("parent");
    let mut s: *mut c_void = std::ptr::null_mut();
    unsafe {
        let st = (api().fmi2DeSerializeFMUstate)(
            g.c,
            blob.as_ptr() as *const c_char,
            blob.len(),
            &mut s,
        );
        assert_eq!(st, OK, "{}", g.last_message());
        assert_eq!((api().fmi2SetFMUstate)(g.c, s), OK, "{}", g.last_message());
        assert_eq!((api().fmi2FreeFMUstate)(g.c, &mut s), OK);
    }
    // the first step at t = 0.7 s is accepted only because the state carried the time along
    let mut trace = Vec::new();
    for k in BEFORE..BEFORE + AFTER {
        step(&g, k);
        trace.extend(bytes_of(&g.snapshot_bits()));
    }
    assert_eq!(trace.len(), expected.len());
    assert!(
        trace == expected,
        "the restored instance diverged from the child's continuation"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
