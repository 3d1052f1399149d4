//! What a load of the FMU's library allocates is freed when it is unloaded.
//!
//! Importers such as fmpy unload the shared library in `fmi3FreeInstance` /
//! `fmi2FreeInstance` and load it again for the next instance. A Rust `static`
//! is never dropped, so a lazily built table in a `LazyLock` (the variable
//! table, the model description's XML, the FMI 2.0 scalar view: about 50–70 KB
//! per FMU) would be leaked at every unload and built again at the next load.
//!
//! Instead the layer keeps them in a [`LoadCell`], built on first use, and the
//! cdylib crate's export macro registers a destructor of the library (an ELF
//! `.fini_array` entry, Mach-O `__mod_term_func`, Windows `DllMain`) that frees
//! them when the dynamic loader unloads the library ([`at_unload`]). The references handed
//! out by [`LoadCell::get_or_init`] are `'static` for the rest of the library's
//! life; the destructor frees only while no instance exists (the count of
//! [`LiveGuard`]s is zero), so a process that exits with instances still alive
//! (other threads may be inside an FMI call) keeps the tables until the end.
//! Binaries that link the model libraries as Rust crates (tests, xtask) never
//! register the destructor: for them the cells live for the whole process.
//!
//! Not everything a load allocates is the layer's: the Rust standard library
//! keeps lazily built statics of its own (the buffer of `std::io::stdout()`,
//! which clarabel's solver touches when it is built: 1 KiB a load), and no public
//! API frees them. So the cdylibs also use [`LoadAllocator`] as their global
//! allocator: the system allocator with every live block on a list, so that the
//! destructor, after freeing the cells, returns every block still allocated to
//! the system. When the destructor runs with no instance alive, the library's
//! code will not run again (it is being unloaded), so nothing can use those
//! blocks. The destructor does nothing when the library is not a dynamically
//! loaded object (its code linked into the main executable, as in the tests of
//! the cdylib crates' rlibs) or at process exit in a program that still has
//! instances.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

/// A value built once per load of the library and freed at its unload.
pub struct LoadCell<T> {
    ptr: AtomicPtr<T>,
    init: Mutex<()>,
}

impl<T> Default for LoadCell<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> LoadCell<T> {
    /// An empty cell (usable in a `static`).
    pub const fn new() -> Self {
        Self {
            ptr: AtomicPtr::new(std::ptr::null_mut()),
            init: Mutex::new(()),
        }
    }

    /// The value, built by `f` on the first call (one thread builds it, the
    /// others wait for it).
    #[inline]
    pub fn get_or_init(&'static self, f: impl FnOnce() -> T) -> &'static T {
        let p = self.ptr.load(Ordering::Acquire);
        if !p.is_null() {
            // SAFETY: a non-null pointer came from Box::into_raw below and is
            // freed only by `free`, whose contract excludes later use.
            return unsafe { &*p };
        }
        self.init_slow(f)
    }

    /// The first call of [`LoadCell::get_or_init`] (and any that races it).
    #[cold]
    #[inline(never)]
    fn init_slow(&'static self, f: impl FnOnce() -> T) -> &'static T {
        let _g = self.init.lock().unwrap_or_else(|e| e.into_inner());
        let p = self.ptr.load(Ordering::Acquire);
        if !p.is_null() {
            // SAFETY: as above.
            return unsafe { &*p };
        }
        let b = Box::into_raw(Box::new(f()));
        self.ptr.store(b, Ordering::Release);
        // SAFETY: just allocated, never freed while references are in use.
        unsafe { &*b }
    }

    /// Whether the value has been built (and not freed).
    pub fn is_built(&self) -> bool {
        !self.ptr.load(Ordering::Acquire).is_null()
    }

    /// Drops the value; the next [`LoadCell::get_or_init`] builds it again.
    ///
    /// # Safety
    /// No reference returned by `get_or_init` may be used after this call.
    pub unsafe fn free(&self) {
        let _g = self.init.lock().unwrap_or_else(|e| e.into_inner());
        let p = self.ptr.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            // SAFETY: p came from Box::into_raw in get_or_init; per the
            // contract nothing refers to it any more.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

/// Instances alive (or being instantiated) in this load of the library.
static LIVE: AtomicUsize = AtomicUsize::new(0);

/// Counts one instance (or instantiation in progress) as alive for as long as
/// it exists: taken at the start of instantiation, [`LiveGuard::keep`] when an
/// instance is returned, [`release_instance`] when it is freed.
#[must_use = "dropping the guard counts the instantiation as ended"]
pub struct LiveGuard(());

impl LiveGuard {
    /// Counts an instantiation as started.
    pub fn new() -> Self {
        LIVE.fetch_add(1, Ordering::AcqRel);
        Self(())
    }

    /// The instantiation returned an instance: it stays counted until
    /// [`release_instance`].
    pub fn keep(self) {
        std::mem::forget(self);
    }
}

impl Default for LiveGuard {
    fn default() -> Self {
        Self::new()
    }
}

impl Drop for LiveGuard {
    fn drop(&mut self) {
        LIVE.fetch_sub(1, Ordering::AcqRel);
    }
}

/// An instance kept by [`LiveGuard::keep`] has been freed.
pub fn release_instance() {
    // saturating: never wraps below zero, whatever the caller does
    let _ = LIVE.fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| n.checked_sub(1));
}

/// Instances alive now in this load of the library.
pub fn live_instances() -> usize {
    LIVE.load(Ordering::Acquire)
}

/// Runs `free` (which frees the load cells) only when no instance is alive;
/// returns whether it ran. Never panics out.
pub fn free_if_idle(free: impl FnOnce()) -> bool {
    if live_instances() != 0 {
        return false;
    }
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(free)).is_ok()
}

/// The library's destructor body: when this code is a dynamically loaded
/// object (not linked into the main executable) and no instance is alive,
/// runs `free` (which frees the load cells), then returns every block still on
/// the [`LoadAllocator`]'s list to the system. Never panics out.
pub fn at_unload(free: impl FnOnce()) {
    if !loaded_dynamically() {
        return;
    }
    if free_if_idle(free) {
        // SAFETY: the library is being unloaded (or the process is exiting)
        // with no instance alive: none of its code runs again.
        unsafe { LoadAllocator::release_all() };
    }
}

/// Whether this code lives in a dynamically loaded object rather than in the
/// main executable (Linux: the object that holds this function is not the one
/// whose program headers the kernel passed as `AT_PHDR`).
#[cfg(target_os = "linux")]
pub fn loaded_dynamically() -> bool {
    #[repr(C)]
    struct DlInfo {
        fname: *const std::ffi::c_char,
        fbase: *mut std::ffi::c_void,
        sname: *const std::ffi::c_char,
        saddr: *mut std::ffi::c_void,
    }
    unsafe extern "C" {
        fn dladdr(addr: *const std::ffi::c_void, info: *mut DlInfo) -> std::ffi::c_int;
        fn getauxval(kind: std::ffi::c_ulong) -> std::ffi::c_ulong;
    }
    const AT_PHDR: std::ffi::c_ulong = 3;
    let base_of = |addr: *const std::ffi::c_void| -> Option<usize> {
        let mut info = DlInfo {
            fname: std::ptr::null(),
            fbase: std::ptr::null_mut(),
            sname: std::ptr::null(),
            saddr: std::ptr::null_mut(),
        };
        // SAFETY: dladdr only reads the address and writes the struct.
        (unsafe { dladdr(addr, &mut info) } != 0).then_some(info.fbase as usize)
    };
    // SAFETY: getauxval has no preconditions.
    let phdr = unsafe { getauxval(AT_PHDR) } as usize;
    let here = loaded_dynamically as fn() -> bool as *const std::ffi::c_void;
    match (base_of(here), base_of(phdr as *const std::ffi::c_void)) {
        (Some(a), Some(b)) => phdr != 0 && a != b,
        _ => false,
    }
}

/// Whether this code lives in a dynamically loaded object rather than in the
/// main executable (Windows: the module that holds this function is not the
/// process's executable module).
#[cfg(windows)]
pub fn loaded_dynamically() -> bool {
    type Hmodule = *mut std::ffi::c_void;
    unsafe extern "system" {
        fn GetModuleHandleExW(flags: u32, name: *const u16, module: *mut Hmodule) -> i32;
        fn GetModuleHandleW(name: *const u16) -> Hmodule;
    }
    // GET_MODULE_HANDLE_EX_FLAG_UNCHANGED_REFCOUNT | ..._FROM_ADDRESS
    const FLAGS: u32 = 0x2 | 0x4;
    let here = loaded_dynamically as fn() -> bool as *const u16;
    let mut module: Hmodule = std::ptr::null_mut();
    // SAFETY: with FROM_ADDRESS the name is an address inside a module, only
    // read by the loader; module is written on success. No reference is taken.
    let found = unsafe { GetModuleHandleExW(FLAGS, here, &mut module) } != 0;
    // SAFETY: a null name asks for the executable's module; no side effects.
    let exe = unsafe { GetModuleHandleW(std::ptr::null()) };
    found && !module.is_null() && module != exe
}

/// Whether this code lives in a dynamically loaded object (other systems:
/// never assumed, so the destructor frees nothing there).
#[cfg(not(any(target_os = "linux", windows)))]
pub fn loaded_dynamically() -> bool {
    false
}

/// The header in front of every block of [`LoadAllocator`]: the list links
/// and the layout of the whole allocation.
#[repr(C)]
struct Node {
    prev: *mut Node,
    next: *mut Node,
    outer_size: usize,
    outer_align: usize,
}

const HEADER: usize = 32;
const _: () = assert!(std::mem::size_of::<Node>() == HEADER);

/// The head of the list of live blocks.
struct List(*mut Node);
// SAFETY: the list is only touched under its mutex.
unsafe impl Send for List {}

static BLOCKS: Mutex<List> = Mutex::new(List(std::ptr::null_mut()));

/// The system allocator, keeping every live block on a list so that
/// [`LoadAllocator::release_all`] can return them at the library's unload.
/// 32 bytes of header a block and one uncontended lock per allocation and
/// free; the per-tick path of the FMUs does not allocate.
#[derive(Debug, Default, Clone, Copy)]
pub struct LoadAllocator;

impl LoadAllocator {
    /// The whole allocation for `layout`, and the offset of the user's block in it.
    fn outer(layout: Layout) -> Option<(Layout, usize)> {
        let offset = HEADER.max(layout.align());
        let size = layout.size().checked_add(offset)?;
        let outer = Layout::from_size_align(size, layout.align().max(16)).ok()?;
        Some((outer, offset))
    }

    fn link(node: *mut Node) {
        let mut head = BLOCKS.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: node is a fresh header; the head (if any) is a live header.
        unsafe {
            (*node).prev = std::ptr::null_mut();
            (*node).next = head.0;
            if !head.0.is_null() {
                (*head.0).prev = node;
            }
        }
        head.0 = node;
    }

    fn unlink(node: *mut Node) {
        let mut head = BLOCKS.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: node and its neighbours are live headers on the list.
        unsafe {
            let (prev, next) = ((*node).prev, (*node).next);
            if prev.is_null() {
                head.0 = next;
            } else {
                (*prev).next = next;
            }
            if !next.is_null() {
                (*next).prev = prev;
            }
        }
    }

    unsafe fn allocate(layout: Layout, zeroed: bool) -> *mut u8 {
        let Some((outer, offset)) = Self::outer(layout) else {
            return std::ptr::null_mut();
        };
        // SAFETY: outer has a non-zero size (offset >= HEADER).
        let base = unsafe {
            if zeroed {
                System.alloc_zeroed(outer)
            } else {
                System.alloc(outer)
            }
        };
        if base.is_null() {
            return base;
        }
        // SAFETY: offset < outer.size(), and offset - HEADER >= 0 is a multiple of 8.
        unsafe {
            let user = base.add(offset);
            let node = user.sub(HEADER).cast::<Node>();
            (*node).outer_size = outer.size();
            (*node).outer_align = outer.align();
            Self::link(node);
            user
        }
    }

    /// Returns every block still allocated to the system; the list is empty after.
    ///
    /// # Safety
    /// No block of this allocator may be used, or freed, after the call.
    pub unsafe fn release_all() {
        let mut head = BLOCKS.lock().unwrap_or_else(|e| e.into_inner());
        let mut node = std::mem::replace(&mut head.0, std::ptr::null_mut());
        while !node.is_null() {
            // SAFETY: every node on the list heads a live allocation made by
            // `allocate` with this outer layout.
            unsafe {
                let next = (*node).next;
                let outer =
                    Layout::from_size_align_unchecked((*node).outer_size, (*node).outer_align);
                let offset = HEADER.max((*node).outer_align);
                let base = node.cast::<u8>().add(HEADER).sub(offset);
                System.dealloc(base, outer);
                node = next;
            }
        }
    }

    /// Blocks live now (walks the list: for tests).
    pub fn live_blocks() -> usize {
        let head = BLOCKS.lock().unwrap_or_else(|e| e.into_inner());
        let (mut n, mut node) = (0, head.0);
        while !node.is_null() {
            n += 1;
            // SAFETY: live headers.
            node = unsafe { (*node).next };
        }
        n
    }
}

// SAFETY: every block comes from System with a larger layout of at least the
// requested alignment; the user's pointer is `offset` bytes into it, a multiple
// of the requested alignment, and dealloc recomputes the same outer layout.
unsafe impl GlobalAlloc for LoadAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded.
        unsafe { Self::allocate(layout, false) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded.
        unsafe { Self::allocate(layout, true) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        let Some((outer, offset)) = Self::outer(layout) else {
            return;
        };
        // SAFETY: ptr came from `allocate` with this layout.
        unsafe {
            Self::unlink(ptr.sub(HEADER).cast::<Node>());
            System.dealloc(ptr.sub(offset), outer);
        }
    }
}

/// Registers `$f` (an `extern "C" fn()`) as a destructor of the shared
/// library: run by the dynamic loader when the library is unloaded (and at
/// process exit). ELF targets use `.fini_array`, Apple targets
/// `__DATA,__mod_term_func`, Windows the DLL's `DllMain` at
/// `DLL_PROCESS_DETACH` with a null `lpReserved` (`FreeLibrary`; at process
/// exit it is not null and nothing is freed, as the process's memory goes
/// anyway); elsewhere nothing is registered (the tables then live until the
/// process ends, as a `static` would). On Windows the loader runs the DLL's
/// TLS callbacks (the Rust standard library's thread-local destructors)
/// before `DllMain`, so those are done when `$f` frees.
#[doc(hidden)]
#[macro_export]
macro_rules! __register_unload {
    ($f:path) => {
        #[used]
        #[cfg_attr(
            any(
                target_os = "linux",
                target_os = "android",
                target_os = "freebsd",
                target_os = "netbsd",
                target_os = "openbsd"
            ),
            unsafe(link_section = ".fini_array")
        )]
        #[cfg_attr(
            target_vendor = "apple",
            unsafe(link_section = "__DATA,__mod_term_func")
        )]
        static __FMI_LAYER_UNLOAD: extern "C" fn() = $f;

        /// The DLL's entry point (called by the C runtime's `DllMainCRTStartup`):
        /// `$f` when `FreeLibrary` unloads the DLL; always succeeds.
        #[cfg(windows)]
        #[unsafe(no_mangle)]
        #[allow(non_snake_case)]
        pub extern "system" fn DllMain(
            _module: *mut ::std::ffi::c_void,
            reason: u32,
            reserved: *mut ::std::ffi::c_void,
        ) -> i32 {
            const DLL_PROCESS_DETACH: u32 = 0;
            if reason == DLL_PROCESS_DETACH && reserved.is_null() {
                // $f never panics out (`at_unload` contains it)
                $f();
            }
            1
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_builds_once_frees_and_rebuilds() {
        static CELL: LoadCell<Vec<u8>> = LoadCell::new();
        let mut built = 0;
        let a = CELL.get_or_init(|| {
            built += 1;
            vec![1, 2, 3]
        });
        assert_eq!(a, &[1, 2, 3]);
        let b = CELL.get_or_init(|| unreachable!("built twice"));
        assert!(std::ptr::eq(a, b));
        assert!(CELL.is_built());
        // SAFETY: a and b are not used after this.
        unsafe { CELL.free() };
        assert!(!CELL.is_built());
        let c = CELL.get_or_init(|| vec![4]);
        assert_eq!(c, &[4]);
        assert_eq!(built, 1);
        // SAFETY: c is not used after this.
        unsafe { CELL.free() };
        // freeing an empty cell is a no-op
        unsafe { CELL.free() };
    }

    #[test]
    fn unload_waits_for_the_last_instance() {
        // (the only test of this module touching LIVE)
        let g = LiveGuard::new();
        assert!(!free_if_idle(|| panic!(
            "freed with an instantiation in progress"
        )));
        g.keep();
        assert!(!free_if_idle(|| panic!("freed with a live instance")));
        release_instance();
        let mut ran = false;
        assert!(free_if_idle(|| ran = true));
        assert!(ran);
        // a release without an instance does not wrap the count
        release_instance();
        assert_eq!(live_instances(), 0);
        // a dropped guard (failed instantiation) is not counted
        drop(LiveGuard::new());
        assert_eq!(live_instances(), 0);
        // a panicking free is contained
        assert!(!free_if_idle(|| panic!("contained")));
    }

    #[test]
    fn a_test_binary_is_not_a_dynamically_loaded_object() {
        // the destructor must never sweep the main executable's heap
        assert!(!loaded_dynamically());
    }

    #[test]
    fn allocator_blocks_keep_alignment_and_contents() {
        let a = LoadAllocator;
        for align in [1usize, 2, 8, 16, 32, 64, 4096] {
            for size in [1usize, 7, 32, 100, 5000] {
                let l = Layout::from_size_align(size, align).expect("layout");
                // SAFETY: non-zero size; freed with the same layout.
                unsafe {
                    let p = a.alloc_zeroed(l);
                    assert!(!p.is_null());
                    assert_eq!(p as usize % align, 0, "align {align}");
                    assert!(std::slice::from_raw_parts(p, size).iter().all(|&b| b == 0));
                    p.write_bytes(0xAB, size);
                    let q = a.realloc(p, l, size * 3);
                    assert!(
                        std::slice::from_raw_parts(q, size)
                            .iter()
                            .all(|&b| b == 0xAB)
                    );
                    a.dealloc(q, Layout::from_size_align(size * 3, align).expect("layout"));
                }
            }
        }
    }
}
