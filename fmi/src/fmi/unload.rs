//! The models' variable tables, built on first use and dropped again when the library is
//! unloaded, in safe code.
//!
//! The tables (parameter and output rows, each model's `ModelInfo`) are formatted Strings, a
//! few hundred per model, and the GUID is a hash of the whole table, so they cannot be `const`
//! data without generating source. A `OnceLock` in the library's statics would keep them for
//! the life of the process; when a host `dlclose`s the library its statics are unmapped with it
//! and the heap they point to is lost: 120 to 150 KB at every load/unload cycle of a sweep. So
//! they live in `UnloadCell`s, which hand out [`Arc`]s, and [`release_all`] empties every
//! cell again: the C ABI's ELF destructor calls it when the library is unloaded with no
//! instance alive.
//!
//! Each model instance holds the `Arc` of its tables, taken when it is created, so the calls on
//! an instance read them through a field: no lock, no reference count per call. A cell emptied
//! while something still holds its `Arc` only lets go of its own share; the tables are freed
//! with the last holder, and a later use builds them again (the same tables: they are a pure
//! function of the code).

use std::sync::{Arc, Mutex, PoisonError};

/// A cell that [`release_all`] empties.
trait Release: Sync {
    /// Drops the cell's share of its value, if built.
    fn release(&self);
}

/// Every [`UnloadCell`] that holds a value, in the order they were filled.
static FILLED: Mutex<Vec<&'static dyn Release>> = Mutex::new(Vec::new());

/// A value built on first use, like a `OnceLock`, that [`release_all`] drops again. Only for
/// statics: `get_or_init` takes `&'static self`.
pub(crate) struct UnloadCell<T> {
    /// The value once built; its lock also serializes the first builds (a second caller waits
    /// for the first).
    value: Mutex<Option<Arc<T>>>,
}

impl<T: Send + Sync + 'static> UnloadCell<T> {
    /// An empty cell.
    pub(crate) const fn new() -> Self {
        Self {
            value: Mutex::new(None),
        }
    }

    /// The value, built by `build` on the first call (and on the first call after
    /// [`release_all`]).
    pub(crate) fn get_or_init(&'static self, build: fn() -> T) -> Arc<T> {
        let mut value = self.value.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(v) = value.as_ref() {
            return Arc::clone(v);
        }
        let v = Arc::new(build());
        *value = Some(Arc::clone(&v));
        FILLED
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push(self);
        v
    }
}

impl<T: Send + Sync + 'static> Release for UnloadCell<T> {
    fn release(&self) {
        let old = self
            .value
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .take();
        // dropped here, outside the cell's lock
        drop(old);
    }
}

/// Empties every `UnloadCell`: the tables are freed now, or with the last instance that
/// still holds them. The library's destructor calls this when it is unloaded with no instance
/// alive; anything else may call it too (the next use builds the tables again).
pub fn release_all() {
    let cells = std::mem::take(&mut *FILLED.lock().unwrap_or_else(PoisonError::into_inner));
    for cell in cells.iter().rev() {
        cell.release();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cell_builds_once_and_again_after_release() {
        static CELL: UnloadCell<String> = UnloadCell::new();
        let a = CELL.get_or_init(|| "table".to_owned());
        let b = CELL.get_or_init(|| unreachable!("built once"));
        assert!(Arc::ptr_eq(&a, &b));
        release_all();
        // the holders keep theirs; the cell lets go of its share and builds a new one
        assert_eq!(Arc::strong_count(&a), 2);
        let c = CELL.get_or_init(|| "table".to_owned());
        assert!(!Arc::ptr_eq(&a, &c));
        assert_eq!(*a, *c);
    }
}
