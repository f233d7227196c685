//! A counting global allocator for the no-heap-allocation tests (no_alloc, allocation).
//!
//! A test binary installs it with
//! `#[global_allocator] static GLOBAL: counting::Counting = counting::Counting;` and measures a
//! piece of code with [`allocations_during`]. Both the switch and the count are per thread:
//! libtest runs tests side by side and its own threads print and allocate, so a process-wide
//! count would mix in what other threads do (a flaky count on a loaded machine).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting the allocations and reallocations of threads that ask.
pub struct Counting;

thread_local! {
    /// Whether this thread counts.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// This thread's allocations and reallocations while it counted.
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the allocator may run while this thread's locals are being torn down
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Stops counting when dropped, also when the measured code panics.
struct Counted;

impl Drop for Counted {
    fn drop(&mut self) {
        COUNTING.with(|c| c.set(false));
    }
}

/// The heap allocations (and reallocations) this thread makes while `f` runs, and `f`'s result.
pub fn allocations_during<R>(f: impl FnOnce() -> R) -> (usize, R) {
    let before = COUNT.with(Cell::get);
    COUNTING.with(|c| c.set(true));
    let guard = Counted;
    let r = f();
    drop(guard);
    (COUNT.with(Cell::get) - before, r)
}
