//! The library's lifetime in a host's process: pinning and unloading, with the C ABI's global
//! state (three statics: [`LIVE`], the instance count that guards the unload; the `Once` of
//! [`pin_library`]; the ELF destructor's registration).
//!
//! Pinning: a library whose live view started is never unloaded. The live view's tokio runtime
//! opens a process-wide pipe for its signal driver the first time a runtime starts in this copy
//! of the library, kept in a static that nothing closes: a host that unloads and reloads the
//! library would leak two sockets per cycle (and a reloaded copy opens its own). So before the
//! first live view of the process starts, the library marks itself not unloadable (Linux:
//! `dlopen` of its own file with `RTLD_NODELETE | RTLD_NOLOAD`; Windows: `GetModuleHandleExW`
//! with `GET_MODULE_HANDLE_EX_FLAG_PIN`). Its threads all end in `fmi2FreeInstance` (the runtime
//! is shut down and joined there), so pinning is for the sockets only. A library that never
//! starts a live view unloads as before.
//!
//! Unloading: a host that loads the library once per run of a sweep. The variable tables live
//! in `UnloadCell`s ([`crate::fmi::unload`]), which the library's ELF destructor
//! (`.fini_array`, run by `dlclose` when the object is unmapped, and at `exit`) empties again
//! with `release_all`. The tables are `Arc`s, so freeing them early could not leave a dangling
//! reference; the destructor still frees only when no instance is alive (an instance keeps its
//! own share, and nothing else runs then):
//! - [`LIVE`] counts the instances alive and the `fmi2Instantiate` calls under way; the
//!   destructor frees only when it can swap a 0 for [`CLOSED`], and an `fmi2Instantiate` that
//!   finds `CLOSED` refuses (a host calling into a library it is unloading). With an instance
//!   left alive (at `exit`, or a host that unloads without `fmi2FreeInstance`) the tables are
//!   kept.
//! - The same code linked into an executable (the `rlib`: cablesim, fmu-package, the tests)
//!   is only ever unloaded by `exit`, where the kernel takes the memory back and threads that
//!   outlive `main` may still use the tables: there the destructor frees nothing.

use std::ffi::c_void;
#[cfg(target_os = "linux")]
use std::panic::catch_unwind;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Pins this library in the process (once; module doc). Failure leaves it unloadable as before.
pub(super) fn pin_library() {
    static PINNED: std::sync::Once = std::sync::Once::new();
    PINNED.call_once(|| {
        #[cfg(target_os = "linux")]
        {
            let mut info = std::mem::MaybeUninit::<libc::Dl_info>::zeroed();
            // SAFETY: dladdr writes `info` for an address inside a loaded object (a function
            // of this library); `dli_fname` is then a C string owned by the loader, which
            // dlopen reads.
            unsafe {
                if libc::dladdr(pin_library as *const c_void, info.as_mut_ptr()) != 0 {
                    let info = info.assume_init();
                    if !info.dli_fname.is_null() {
                        // a second reference that is never closed, on an object marked
                        // RTLD_NODELETE: the loader keeps it until the process exits
                        libc::dlopen(
                            info.dli_fname,
                            libc::RTLD_NOW | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
                        );
                    }
                }
            }
        }
        #[cfg(windows)]
        {
            const FROM_ADDRESS: u32 = 0x4;
            const PIN: u32 = 0x1;
            unsafe extern "system" {
                fn GetModuleHandleExW(
                    flags: u32,
                    name: *const u16,
                    module: *mut *mut c_void,
                ) -> i32;
            }
            let mut module = std::ptr::null_mut();
            // SAFETY: with FROM_ADDRESS the name is an address inside the module (a function
            // of this library); the call writes the module handle.
            unsafe {
                GetModuleHandleExW(
                    FROM_ADDRESS | PIN,
                    pin_library as *const c_void as *const u16,
                    &mut module,
                );
            }
        }
    });
}

/// Instances alive plus `fmi2Instantiate` calls under way; [`CLOSED`] once the tables are
/// freed.
static LIVE: AtomicUsize = AtomicUsize::new(0);
/// `LIVE` after the destructor freed the tables (far above any count of instances).
const CLOSED: usize = usize::MAX / 2;

/// An instantiation in progress (and, once [`Self::keep`] is called, the instance it made):
/// holds one count in `LIVE`. `None` when the library is being unloaded.
pub(super) struct LiveGuard;

impl LiveGuard {
    pub(super) fn enter() -> Option<Self> {
        if LIVE.fetch_add(1, Ordering::AcqRel) >= CLOSED {
            LIVE.fetch_sub(1, Ordering::AcqRel);
            return None;
        }
        Some(LiveGuard)
    }

    /// The instantiation succeeded: the count now belongs to the instance, given back by
    /// `fmi2FreeInstance` ([`instance_freed`]).
    pub(super) fn keep(self) {
        std::mem::forget(self);
    }
}

impl Drop for LiveGuard {
    fn drop(&mut self) {
        LIVE.fetch_sub(1, Ordering::AcqRel);
    }
}

/// An instance was freed.
pub(super) fn instance_freed() {
    LIVE.fetch_sub(1, Ordering::AcqRel);
}

/// Whether this code runs from a shared object (the FMU's library) rather than from the
/// executable it was linked into: whether this function lies outside every loadable segment
/// of the executable, read from its program headers (`AT_PHDR`, `AT_PHNUM`; `getauxval` is in
/// libc itself since glibc 2.16, so the packaged library needs nothing newer and no libdl).
#[cfg(target_os = "linux")]
fn in_shared_object() -> bool {
    let own = in_shared_object as *const () as usize;
    // SAFETY: getauxval only reads the auxiliary vector.
    let (phdr, phnum) = unsafe {
        (
            libc::getauxval(libc::AT_PHDR) as usize,
            libc::getauxval(libc::AT_PHNUM) as usize,
        )
    };
    if phdr == 0 || phnum == 0 || !(phdr as *const libc::Elf64_Phdr).is_aligned() {
        return false; // unknown: keep the tables
    }
    // SAFETY: the loader maps the executable's `phnum` program headers at `phdr`.
    let headers = unsafe { std::slice::from_raw_parts(phdr as *const libc::Elf64_Phdr, phnum) };
    // The load bias: where the headers are minus where the file says they are.
    let bias = headers
        .iter()
        .find(|h| h.p_type == libc::PT_PHDR)
        .map_or(0, |h| phdr.wrapping_sub(h.p_vaddr as usize));
    !headers.iter().any(|h| {
        let start = bias.wrapping_add(h.p_vaddr as usize);
        h.p_type == libc::PT_LOAD && (start..start.wrapping_add(h.p_memsz as usize)).contains(&own)
    })
}

/// The library's destructor: frees the tables when no instance is alive.
#[cfg(target_os = "linux")]
extern "C" fn unload() {
    let _ = catch_unwind(|| {
        if !in_shared_object()
            || LIVE
                .compare_exchange(0, CLOSED, Ordering::AcqRel, Ordering::Acquire)
                .is_err()
        {
            return;
        }
        crate::fmi::unload::release_all();
    });
}

/// Registers [`unload`] as an ELF destructor of this object.
#[cfg(target_os = "linux")]
#[used]
#[link_section = ".fini_array"]
static UNLOAD: extern "C" fn() = unload;
