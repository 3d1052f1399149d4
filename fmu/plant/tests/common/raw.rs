//! A thin driver over the FMU's C ABI (the rlib's exported `fmi3*` functions, the
//! same code as the cdylib) for what the `fmi` crate's importer lacks: FMU state
//! get/set/serialize and interval queries.
#![allow(dead_code, clippy::missing_safety_doc)]

use std::ffi::{CStr, CString, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use HandObjectPlant as fmu;
use fmi_layer::abi::*;

pub type Log = Mutex<Vec<(fmi3Status, String)>>;

unsafe extern "C" fn log_cb(
    env: *mut c_void,
    status: fmi3Status,
    _cat: fmi3String,
    msg: fmi3String,
) {
    // SAFETY: env is the Box<Log> given at instantiation; msg is NUL-terminated.
    unsafe {
        let log = &*(env as *const Log);
        let m = CStr::from_ptr(msg).to_string_lossy().into_owned();
        log.lock().expect("log").push((status, m));
    }
}

/// One instance, freed on drop.
pub struct Raw {
    pub inst: fmi3Instance,
    pub log: Box<Log>,
}

impl Raw {
    pub fn new(event_mode: bool) -> Raw {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let tok = CString::new(fmu::instantiation_token()).expect("token");
        // SAFETY: valid strings, callback and environment (the boxed log outlives the instance).
        let inst = unsafe {
            fmu::fmi3InstantiateCoSimulation(
                c"raw".as_ptr(),
                tok.as_ptr(),
                null(),
                false,
                true,
                event_mode,
                false,
                null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(log_cb),
                None,
            )
        };
        assert!(
            !inst.is_null(),
            "instantiate: {:?}",
            log.lock().expect("log")
        );
        Raw { inst, log }
    }

    pub fn messages(&self) -> Vec<(fmi3Status, String)> {
        self.log.lock().expect("log").clone()
    }

    pub fn set_f64(&self, vr: u32, v: &[f64]) -> fmi3Status {
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetFloat64(self.inst, &vr, 1, v.as_ptr(), v.len()) }
    }
    pub fn get_f64(&self, vr: u32, n: usize) -> (fmi3Status, Vec<f64>) {
        let mut v = vec![0.0; n];
        // SAFETY: live instance, valid buffers.
        let s = unsafe { fmu::fmi3GetFloat64(self.inst, &vr, 1, v.as_mut_ptr(), n) };
        (s, v)
    }
    pub fn f64s(&self, vr: u32, n: usize) -> Vec<f64> {
        let (s, v) = self.get_f64(vr, n);
        assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
        v
    }
    pub fn set_bool(&self, vr: u32, v: &[bool]) -> fmi3Status {
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetBoolean(self.inst, &vr, 1, v.as_ptr(), v.len()) }
    }
    pub fn bools(&self, vr: u32, n: usize) -> Vec<bool> {
        let mut v = vec![false; n];
        // SAFETY: live instance, valid buffers.
        let s = unsafe { fmu::fmi3GetBoolean(self.inst, &vr, 1, v.as_mut_ptr(), n) };
        assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
        v
    }
    pub fn set_i32(&self, vr: u32, v: i32) -> fmi3Status {
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetInt32(self.inst, &vr, 1, &v, 1) }
    }
    pub fn set_i64(&self, vr: u32, v: i64) -> fmi3Status {
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetInt64(self.inst, &vr, 1, &v, 1) }
    }
    pub fn i32(&self, vr: u32) -> i32 {
        let mut v = 0;
        // SAFETY: live instance, valid buffers.
        let s = unsafe { fmu::fmi3GetInt32(self.inst, &vr, 1, &mut v, 1) };
        assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
        v
    }
    pub fn u64(&self, vr: u32) -> u64 {
        let mut v = 0;
        // SAFETY: live instance, valid buffers.
        let s = unsafe { fmu::fmi3GetUInt64(self.inst, &vr, 1, &mut v, 1) };
        assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
        v
    }
    pub fn set_string(&self, vr: u32, v: &str) -> fmi3Status {
        let c = CString::new(v).expect("string");
        let p = c.as_ptr();
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetString(self.inst, &vr, 1, &p, 1) }
    }
    pub fn set_clock(&self, vr: u32, on: bool) -> fmi3Status {
        // SAFETY: live instance, valid buffers.
        unsafe { fmu::fmi3SetClock(self.inst, &vr, 1, &on) }
    }
    pub fn interval(&self, vr: u32) -> (fmi3Status, f64) {
        let mut x = 0.0;
        let mut q: fmi3IntervalQualifier = 0;
        // SAFETY: live instance, valid buffers.
        let s = unsafe { fmu::fmi3GetIntervalDecimal(self.inst, &vr, 1, &mut x, &mut q) };
        (s, x)
    }
    pub fn enter_init(&self, t0: f64, t1: f64) -> fmi3Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi3EnterInitializationMode(self.inst, false, 0.0, t0, true, t1) }
    }
    pub fn exit_init(&self) -> fmi3Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi3ExitInitializationMode(self.inst) }
    }
    pub fn enter_event(&self) -> fmi3Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi3EnterEventMode(self.inst) }
    }
    pub fn enter_step(&self) -> fmi3Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi3EnterStepMode(self.inst) }
    }
    pub fn update(&self) -> fmi3Status {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
        // SAFETY: live instance, valid out-pointers.
        unsafe {
            fmu::fmi3UpdateDiscreteStates(self.inst, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
        }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: live instance, valid out-pointers.
        unsafe {
            fmu::fmi3DoStep(
                self.inst, t, h, true, &mut ev, &mut term, &mut early, &mut last,
            )
        }
    }
    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = null_mut();
        // SAFETY: live instance, valid out-pointer.
        assert_eq!(unsafe { fmu::fmi3GetFMUState(self.inst, &mut s) }, fmi3OK);
        s
    }
    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        // SAFETY: live instance, a state of it.
        unsafe { fmu::fmi3SetFMUState(self.inst, s) }
    }
    pub fn free_state(&self, mut s: fmi3FMUState) {
        // SAFETY: live instance, a state of it.
        assert_eq!(unsafe { fmu::fmi3FreeFMUState(self.inst, &mut s) }, fmi3OK);
    }
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: live instance, a state of it, buffers of the reported size.
        unsafe {
            assert_eq!(
                fmu::fmi3SerializedFMUStateSize(self.inst, s, &mut n),
                fmi3OK
            );
            let mut b = vec![0u8; n];
            assert_eq!(
                fmu::fmi3SerializeFMUState(self.inst, s, b.as_mut_ptr(), n),
                fmi3OK
            );
            b
        }
    }
    pub fn deserialize(&self, b: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut s: fmi3FMUState = null_mut();
        // SAFETY: live instance, valid buffers.
        let st = unsafe { fmu::fmi3DeserializeFMUState(self.inst, b.as_ptr(), b.len(), &mut s) };
        (st, s)
    }
}

impl Drop for Raw {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { fmu::fmi3FreeInstance(self.inst) }
    }
}
