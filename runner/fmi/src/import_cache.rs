//! An in-process cache of imported FMUs, for a long-lived runner (`grasp-runner
//! serve`): each FMU archive is extracted, its modelDescription.xml parsed and its
//! shared library loaded once per process instead of once per run.
//!
//! Off unless installed: [`install`] puts a cache on the calling thread and returns
//! a guard; while the guard lives, every [`Fmu3Cs::load`](crate::Fmu3Cs::load) of
//! that thread takes its import from the cache. The key is the archive's path, length
//! and modification time (a rebuilt FMU is imported again). An entry holds the import
//! (its extracted directory, through [`crate::fmu_cache`] when that is on) and one
//! extra load of its shared library, so that the library stays loaded between runs
//! (each instance still loads and frees its own handle, and is instantiated and
//! freed as before: a cached import changes no value of a run). Dropping the guard
//! frees every entry (the libraries unloaded, the extracted directories removed).
//! At most [`MAX_IMPORTS`] entries (the oldest are dropped).

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::SystemTime;

use fmi::fmi3::binding::Fmi3Binding;
use grasp_master::Result;

use crate::import::Import;

/// Imports kept at most.
pub const MAX_IMPORTS: usize = 8;

/// (canonical path, length, modification time) of an archive.
type Key = (PathBuf, u64, Option<SystemTime>);

struct Entry {
    key: Key,
    // Field order matters: the extra library handle is closed before the import's
    // directory (with the library) is removed.
    _library: Option<Fmi3Binding>,
    import: Arc<Import>,
    workarounds: Vec<String>,
}

thread_local! {
    static CACHE: RefCell<Option<Vec<Entry>>> = const { RefCell::new(None) };
}

/// The installed cache of this thread; dropping it frees every cached import.
#[must_use = "the cache is removed when the guard is dropped"]
pub struct CacheGuard {
    _not_send: std::marker::PhantomData<*const ()>,
}

impl Drop for CacheGuard {
    fn drop(&mut self) {
        let entries = CACHE.with(|c| c.borrow_mut().take());
        drop(entries);
    }
}

/// Puts an empty import cache on this thread (replacing one installed before).
pub fn install() -> CacheGuard {
    CACHE.with(|c| *c.borrow_mut() = Some(Vec::new()));
    CacheGuard {
        _not_send: std::marker::PhantomData,
    }
}

/// How many imports the cache of this thread holds (0 without a cache).
pub fn len() -> usize {
    CACHE.with(|c| c.borrow().as_ref().map_or(0, Vec::len))
}

fn key(path: &Path) -> Option<Key> {
    let canonical = std::fs::canonicalize(path).ok()?;
    let meta = std::fs::metadata(&canonical).ok()?;
    Some((canonical, meta.len(), meta.modified().ok()))
}

/// The import of `path` (and the schema workarounds it needed): from the cache when
/// one is installed on this thread, else `import` (which the cache also calls on a
/// miss). A failed import is not cached.
pub(crate) fn import_with(
    path: &Path,
    import: impl FnOnce(&Path) -> Result<(Import, Vec<String>)>,
) -> Result<(Arc<Import>, Vec<String>)> {
    let installed = CACHE.with(|c| c.borrow().is_some());
    let key = if installed { key(path) } else { None };
    let Some(key) = key else {
        let (i, w) = import(path)?;
        return Ok((Arc::new(i), w));
    };
    let hit = CACHE.with(|c| {
        c.borrow().as_ref().and_then(|entries| {
            entries
                .iter()
                .find(|e| e.key == key)
                .map(|e| (Arc::clone(&e.import), e.workarounds.clone()))
        })
    });
    if let Some(hit) = hit {
        return Ok(hit);
    }
    let (i, workarounds) = import(path)?;
    let import = Arc::new(i);
    // one more load of the library, held by the entry (a library that does not
    // load fails the instantiation, with its own error, as without the cache)
    let library = import
        .model_description()
        .co_simulation
        .as_ref()
        .and_then(|cs| import.binding(&cs.model_identifier).ok());
    CACHE.with(|c| {
        if let Some(entries) = c.borrow_mut().as_mut() {
            // the same path with another length or time: the old import goes
            entries.retain(|e| e.key.0 != key.0);
            if entries.len() >= MAX_IMPORTS {
                entries.remove(0);
            }
            entries.push(Entry {
                key,
                _library: library,
                import: Arc::clone(&import),
                workarounds: workarounds.clone(),
            });
        }
    });
    Ok((import, workarounds))
}
