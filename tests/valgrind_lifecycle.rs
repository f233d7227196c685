//! The ABI lifecycle with bad calls, small enough to run under valgrind memcheck
//! (scripts/valgrind.sh, part of `make test`, runs it against the prebuilt .so named by
//! CABLEROBOT_SO). `cargo test` runs it natively, where it checks the statuses of the calls.

mod common;

use common::*;
use std::ffi::{c_char, c_void, CStr};

#[test]
fn lifecycle_with_bad_calls_for_both_models() {
    for kind in [Kind::Robot, Kind::Ship] {
        // refused instantiations
        let bad = c"{00000000-0000-0000-0000-000000000000}";
        assert!(Fmu::try_new(kind, "bad", bad, true).is_err());
        let f = Fmu::new(kind, "vg");
        unsafe {
            // bad calls before and during initialization
            assert_eq!(f.do_step(0.0, 1e-3), ERROR);
            assert_eq!(f.reset(), OK);
            assert_eq!(
                (api().fmi2SetReal)(f.c, std::ptr::null(), 2, std::ptr::null()),
                ERROR
            );
            assert_eq!(f.reset(), OK);
            let v = 99_999u32;
            let x = f64::NAN;
            assert_eq!((api().fmi2SetReal)(f.c, &v, 1, &x), ERROR);
            assert_eq!(f.reset(), OK);
        }
        f.init_with(Some(1.0), |_| ());
        for k in 0..50 {
            assert_eq!(f.do_step(k as f64 * 1e-3, 1e-3), OK, "{}", f.last_message());
        }
        unsafe {
            for h in [0.0, -1.0, f64::NAN, 1e9] {
                assert_eq!(f.do_step(0.05, h), ERROR);
                let mut s: *mut c_void = std::ptr::null_mut();
                assert_eq!(f.reset(), OK);
                f.init_with(Some(1.0), |_| ());
                // state round trip through bytes, and a truncated blob
                assert_eq!((api().fmi2GetFMUstate)(f.c, &mut s), OK);
                let mut n = 0usize;
                assert_eq!((api().fmi2SerializedFMUstateSize)(f.c, s, &mut n), OK);
                let mut b = vec![0u8; n];
                assert_eq!(
                    (api().fmi2SerializeFMUstate)(f.c, s, b.as_mut_ptr() as *mut c_char, n),
                    OK
                );
                let mut s2: *mut c_void = std::ptr::null_mut();
                assert_eq!(
                    (api().fmi2DeSerializeFMUstate)(
                        f.c,
                        b.as_ptr() as *const c_char,
                        n / 2,
                        &mut s2
                    ),
                    ERROR
                );
                assert_eq!(
                    (api().fmi2DeSerializeFMUstate)(f.c, b.as_ptr() as *const c_char, n, &mut s2),
                    OK
                );
                assert_eq!((api().fmi2SetFMUstate)(f.c, s2), OK);
                assert_eq!((api().fmi2FreeFMUstate)(f.c, &mut s), OK);
                assert_eq!((api().fmi2FreeFMUstate)(f.c, &mut s2), OK);
            }
            // strings, NULL out-pointers, unsupported calls
            let sv = f
                .kind
                .info()
                .table
                .variables()
                .iter()
                .find(|v| v.var_type == cablerobot::fmi::variables::Kind::String)
                .map(|v| v.vr);
            if let Some(v) = sv {
                let mut p: *const c_char = std::ptr::null();
                assert_eq!((api().fmi2GetString)(f.c, &v, 1, &mut p), OK);
                let _ = CStr::from_ptr(p).to_bytes().len();
            }
            let v = f.all_real_vrs()[0];
            assert_eq!((api().fmi2GetReal)(f.c, &v, 1, std::ptr::null_mut()), ERROR);
            assert_eq!(f.reset(), OK);
            f.init_with(Some(1.0), |_| ());
            assert_eq!((api().fmi2CancelStep)(f.c), ERROR);
            assert_eq!((api().fmi2Terminate)(f.c), ERROR);
            assert_eq!(f.reset(), OK);
            f.init_with(Some(1.0), |_| ());
            assert_eq!((api().fmi2Terminate)(f.c), OK);
        }
        assert!(f.faults().is_empty(), "{:?}", f.faults());
        // dropped: fmi2FreeInstance
    }
}
