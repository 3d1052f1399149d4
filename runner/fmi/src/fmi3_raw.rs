//! [`RawCs`]: an FMI 3.0 Co-Simulation instance over the `fmi` crate's raw
//! bindings, with the FMU-state functions the crate's own `InstanceCS` lacks.
//!
//! The `fmi` crate 0.8.0 keeps its instance pointer private and has no
//! `fmi3GetFMUState`/`fmi3SerializeFMUState` (they are compiled out), so the
//! runner instantiates through the same bindings itself ([`Import::binding`],
//! one `dlopen` of the FMU's library) and implements the crate's `GetSet`,
//! `Common` and `CoSimulation` traits the way the crate does; [`crate::fmu3`]
//! uses it in place of `InstanceCS`. Messages go to the `log` crate exactly as
//! the `fmi` crate's callback sends them (target = category, module path `fmu`).
//!
//! Every status is mapped without a panic (an unknown status is `Fatal`), and a
//! missing state symbol is an error instead of the bindings' `expect`.

use std::ffi::{CStr, CString};

use fmi::EventFlags;
use fmi::fmi3::{CoSimulation, Common, Fmi3Error, Fmi3Res, GetSet, VariableDependency, binding};

use crate::import::Import;

/// A raw status as the `fmi` crate's result (an unknown value is `Fatal`).
fn res(s: binding::fmi3Status) -> Result<Fmi3Res, Fmi3Error> {
    match s {
        binding::fmi3Status_fmi3OK => Ok(Fmi3Res::OK),
        binding::fmi3Status_fmi3Warning => Ok(Fmi3Res::Warning),
        binding::fmi3Status_fmi3Discard => Err(Fmi3Error::Discard),
        binding::fmi3Status_fmi3Error => Err(Fmi3Error::Error),
        _ => Err(Fmi3Error::Fatal),
    }
}

/// The log callback: the FMU's message to the `log` crate, as the `fmi` crate's.
unsafe extern "C" fn callback_log(
    _env: binding::fmi3InstanceEnvironment,
    status: binding::fmi3Status,
    category: binding::fmi3String,
    message: binding::fmi3String,
) {
    let _ = std::panic::catch_unwind(|| {
        let text = |p: binding::fmi3String| {
            if p.is_null() {
                "INVALID"
            } else {
                // SAFETY: the FMU passes NUL-terminated strings valid for the call.
                unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("INVALID")
            }
        };
        let level = match status {
            binding::fmi3Status_fmi3OK => log::Level::Info,
            binding::fmi3Status_fmi3Warning | binding::fmi3Status_fmi3Discard => log::Level::Warn,
            _ => log::Level::Error,
        };
        log::logger().log(
            &log::Record::builder()
                .args(format_args!("{}", text(message)))
                .level(level)
                .module_path(Some("fmu"))
                .target(text(category))
                .build(),
        );
    });
}

/// One FMI 3.0 Co-Simulation instance (freed with `fmi3FreeInstance` on drop,
/// before its library is unloaded).
pub struct RawCs {
    binding: binding::Fmi3Binding,
    ptr: binding::fmi3Instance,
    version: String,
}

impl RawCs {
    /// `fmi3InstantiateCoSimulation` of the import's CoSimulation model, no
    /// intermediate variables.
    pub fn instantiate(
        import: &Import,
        instance_name: &str,
        logging_on: bool,
        event_mode_used: bool,
    ) -> Result<Self, fmi::Error> {
        let md = import.model_description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or(fmi::Error::UnsupportedFmuType("CoSimulation".to_owned()))?;
        let binding = import.binding(&cs.model_identifier)?;
        let cstr = |s: &str| CString::new(s).map_err(|_| fmi::Error::Instantiation);
        let name = cstr(instance_name)?;
        let token = cstr(&md.instantiation_token)?;
        // the same resource path as the `fmi` crate passes
        let resources = import.resource_path()?;
        let resources = cstr(&resources)?;
        if binding.fmi3InstantiateCoSimulation.is_err() || binding.fmi3FreeInstance.is_err() {
            return Err(fmi::Error::Instantiation);
        }
        // SAFETY: the strings outlive the call; the FMU copies what it keeps.
        let ptr = unsafe {
            binding.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                logging_on,
                event_mode_used,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(callback_log),
                None,
            )
        };
        if ptr.is_null() {
            return Err(fmi::Error::Instantiation);
        }
        let version = match &binding.fmi3GetVersion {
            // SAFETY: a static NUL-terminated string of the library.
            Ok(f) => unsafe {
                let p = f();
                if p.is_null() {
                    String::new()
                } else {
                    CStr::from_ptr(p).to_string_lossy().into_owned()
                }
            },
            Err(_) => String::new(),
        };
        Ok(Self {
            binding,
            ptr,
            version,
        })
    }

    /// Whether the library exports every FMU-state function.
    fn has_state_functions(&self) -> bool {
        let b = &self.binding;
        b.fmi3GetFMUState.is_ok()
            && b.fmi3SetFMUState.is_ok()
            && b.fmi3FreeFMUState.is_ok()
            && b.fmi3SerializedFMUStateSize.is_ok()
            && b.fmi3SerializeFMUState.is_ok()
            && b.fmi3DeserializeFMUState.is_ok()
    }

    /// `fmi3GetFMUState` + `fmi3SerializedFMUStateSize` + `fmi3SerializeFMUState`
    /// (+ `fmi3FreeFMUState`): the instance's state as bytes. The error names the
    /// call that failed.
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, (&'static str, Fmi3Error)> {
        if !self.has_state_functions() {
            return Err(("fmi3GetFMUState (not exported)", Fmi3Error::Error));
        }
        let mut state: binding::fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a live instance; `state` is an out pointer.
        res(unsafe { self.binding.fmi3GetFMUState(self.ptr, &mut state) })
            .map_err(|e| ("fmi3GetFMUState", e))?;
        let out = (|| {
            let mut size = 0usize;
            // SAFETY: a state of this instance.
            res(unsafe {
                self.binding
                    .fmi3SerializedFMUStateSize(self.ptr, state, &mut size)
            })
            .map_err(|e| ("fmi3SerializedFMUStateSize", e))?;
            if size > 1 << 30 {
                return Err(("fmi3SerializedFMUStateSize (over 1 GiB)", Fmi3Error::Error));
            }
            let mut bytes = vec![0u8; size];
            // SAFETY: `bytes` holds `size` bytes.
            res(unsafe {
                self.binding
                    .fmi3SerializeFMUState(self.ptr, state, bytes.as_mut_ptr(), size)
            })
            .map_err(|e| ("fmi3SerializeFMUState", e))?;
            Ok(bytes)
        })();
        // SAFETY: the state was allocated by this instance.
        let _ = unsafe { self.binding.fmi3FreeFMUState(self.ptr, &mut state) };
        out
    }

    /// `fmi3DeserializeFMUState` + `fmi3SetFMUState` (+ `fmi3FreeFMUState`).
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), (&'static str, Fmi3Error)> {
        if !self.has_state_functions() {
            return Err(("fmi3DeserializeFMUState (not exported)", Fmi3Error::Error));
        }
        let mut state: binding::fmi3FMUState = std::ptr::null_mut();
        // SAFETY: `bytes` is valid for its length; `state` is an out pointer.
        res(unsafe {
            self.binding
                .fmi3DeserializeFMUState(self.ptr, bytes.as_ptr(), bytes.len(), &mut state)
        })
        .map_err(|e| ("fmi3DeserializeFMUState", e))?;
        // SAFETY: a state of this instance.
        let set = res(unsafe { self.binding.fmi3SetFMUState(self.ptr, state) })
            .map(|_| ())
            .map_err(|e| ("fmi3SetFMUState", e));
        // SAFETY: as above.
        let _ = unsafe { self.binding.fmi3FreeFMUState(self.ptr, &mut state) };
        set
    }
}

impl RawCs {
    /// `fmi3GetBinary` of one scalar Binary variable, its value appended to `out`
    /// (the `fmi` crate's `get_binary` needs the size in advance; the FMU's
    /// pointer is valid until its next call, so the bytes are copied at once).
    pub fn get_binary_into(
        &mut self,
        vr: binding::fmi3ValueReference,
        out: &mut Vec<u8>,
    ) -> Result<Fmi3Res, Fmi3Error> {
        let mut size: usize = 0;
        let mut ptr: *const u8 = std::ptr::null();
        // SAFETY: one value reference, one size and one pointer slot.
        let r = res(unsafe {
            self.binding.fmi3GetBinary(
                self.ptr,
                &vr,
                1,
                &mut size,
                (&mut ptr as *mut *const u8).cast(),
                1,
            )
        })?;
        if size > 0 {
            if ptr.is_null() {
                return Err(Fmi3Error::Error);
            }
            // SAFETY: the FMU's value is `size` bytes at `ptr`, valid until its next call.
            out.extend_from_slice(unsafe { std::slice::from_raw_parts(ptr, size) });
        }
        Ok(r)
    }

    /// `fmi3SetBinary` of one scalar Binary variable.
    pub fn set_binary_one(
        &mut self,
        vr: binding::fmi3ValueReference,
        value: &[u8],
    ) -> Result<Fmi3Res, Fmi3Error> {
        let size = value.len();
        let ptr: *const u8 = value.as_ptr();
        // SAFETY: one value reference, one size and one pointer, valid for the call.
        res(unsafe {
            self.binding.fmi3SetBinary(
                self.ptr,
                &vr,
                1,
                &size,
                (&ptr as *const *const u8).cast(),
                1,
            )
        })
    }
}

impl Drop for RawCs {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { self.binding.fmi3FreeInstance(self.ptr) };
    }
}

macro_rules! getter_setter {
    ($ty:ty, $get:ident, $set:ident, $fget:ident, $fset:ident) => {
        fn $get(
            &mut self,
            vrs: &[binding::fmi3ValueReference],
            values: &mut [$ty],
        ) -> Result<Fmi3Res, Fmi3Error> {
            // SAFETY: both slices are valid for their lengths.
            res(unsafe {
                self.binding.$fget(
                    self.ptr,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_mut_ptr(),
                    values.len(),
                )
            })
        }

        fn $set(
            &mut self,
            vrs: &[binding::fmi3ValueReference],
            values: &[$ty],
        ) -> Result<Fmi3Res, Fmi3Error> {
            // SAFETY: both slices are valid for their lengths.
            res(unsafe {
                self.binding.$fset(
                    self.ptr,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_ptr(),
                    values.len(),
                )
            })
        }
    };
}

impl GetSet for RawCs {
    getter_setter!(
        bool,
        get_boolean,
        set_boolean,
        fmi3GetBoolean,
        fmi3SetBoolean
    );
    getter_setter!(
        f32,
        get_float32,
        set_float32,
        fmi3GetFloat32,
        fmi3SetFloat32
    );
    getter_setter!(
        f64,
        get_float64,
        set_float64,
        fmi3GetFloat64,
        fmi3SetFloat64
    );
    getter_setter!(i8, get_int8, set_int8, fmi3GetInt8, fmi3SetInt8);
    getter_setter!(i16, get_int16, set_int16, fmi3GetInt16, fmi3SetInt16);
    getter_setter!(i32, get_int32, set_int32, fmi3GetInt32, fmi3SetInt32);
    getter_setter!(i64, get_int64, set_int64, fmi3GetInt64, fmi3SetInt64);
    getter_setter!(u8, get_uint8, set_uint8, fmi3GetUInt8, fmi3SetUInt8);
    getter_setter!(u16, get_uint16, set_uint16, fmi3GetUInt16, fmi3SetUInt16);
    getter_setter!(u32, get_uint32, set_uint32, fmi3GetUInt32, fmi3SetUInt32);
    getter_setter!(u64, get_uint64, set_uint64, fmi3GetUInt64, fmi3SetUInt64);

    fn get_string(
        &mut self,
        vrs: &[binding::fmi3ValueReference],
        values: &mut [CString],
    ) -> Result<(), Fmi3Error> {
        let mut ptrs: Vec<binding::fmi3String> = vec![std::ptr::null(); values.len()];
        // SAFETY: both slices are valid for their lengths.
        res(unsafe {
            self.binding.fmi3GetString(
                self.ptr,
                vrs.as_ptr(),
                vrs.len(),
                ptrs.as_mut_ptr(),
                ptrs.len(),
            )
        })?;
        for (v, p) in values.iter_mut().zip(&ptrs) {
            if p.is_null() {
                return Err(Fmi3Error::Error);
            }
            // SAFETY: the FMU's strings are valid until its next call.
            let s = unsafe { CStr::from_ptr(*p) };
            *v = CString::new(s.to_bytes()).map_err(|_| Fmi3Error::Error)?;
        }
        Ok(())
    }

    fn set_string(
        &mut self,
        vrs: &[binding::fmi3ValueReference],
        values: &[CString],
    ) -> Result<(), Fmi3Error> {
        let ptrs: Vec<binding::fmi3String> = values.iter().map(|v| v.as_ptr()).collect();
        // SAFETY: both slices are valid for their lengths, the strings outlive the call.
        res(unsafe {
            self.binding
                .fmi3SetString(self.ptr, vrs.as_ptr(), vrs.len(), ptrs.as_ptr(), ptrs.len())
        })
        .map(|_| ())
    }

    fn get_clock(
        &mut self,
        vrs: &[binding::fmi3ValueReference],
        values: &mut [binding::fmi3Clock],
    ) -> Result<Fmi3Res, Fmi3Error> {
        if values.len() < vrs.len() {
            return Err(Fmi3Error::Error);
        }
        // SAFETY: `values` holds one entry per value reference.
        res(unsafe {
            self.binding
                .fmi3GetClock(self.ptr, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    fn set_clock(
        &mut self,
        vrs: &[binding::fmi3ValueReference],
        values: &[binding::fmi3Clock],
    ) -> Result<Fmi3Res, Fmi3Error> {
        if values.len() < vrs.len() {
            return Err(Fmi3Error::Error);
        }
        // SAFETY: `values` holds one entry per value reference.
        res(unsafe {
            self.binding
                .fmi3SetClock(self.ptr, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }
}

impl Common for RawCs {
    fn get_version(&self) -> &str {
        &self.version
    }

    fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<Fmi3Res, Fmi3Error> {
        let cats = categories
            .iter()
            .map(|c| CString::new(*c).map_err(|_| Fmi3Error::Error))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<binding::fmi3String> = cats.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: the strings outlive the call.
        res(unsafe {
            self.binding
                .fmi3SetDebugLogging(self.ptr, logging_on, ptrs.len(), ptrs.as_ptr())
        })
    }

    fn enter_configuration_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3EnterConfigurationMode(self.ptr) })
    }

    fn exit_configuration_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3ExitConfigurationMode(self.ptr) })
    }

    fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe {
            self.binding.fmi3EnterInitializationMode(
                self.ptr,
                tolerance.is_some(),
                tolerance.unwrap_or_default(),
                start_time,
                stop_time.is_some(),
                stop_time.unwrap_or_default(),
            )
        })
    }

    fn exit_initialization_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3ExitInitializationMode(self.ptr) })
    }

    fn enter_event_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3EnterEventMode(self.ptr) })
    }

    fn terminate(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3Terminate(self.ptr) })
    }

    fn reset(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3Reset(self.ptr) })
    }

    fn update_discrete_states(&mut self, flags: &mut EventFlags) -> Result<Fmi3Res, Fmi3Error> {
        let mut defined = flags.next_event_time.is_some();
        let mut next = flags.next_event_time.unwrap_or_default();
        // SAFETY: every pointer is to a live local or field.
        let r = res(unsafe {
            self.binding.fmi3UpdateDiscreteStates(
                self.ptr,
                &mut flags.discrete_states_need_update,
                &mut flags.terminate_simulation,
                &mut flags.nominals_of_continuous_states_changed,
                &mut flags.values_of_continuous_states_changed,
                &mut defined,
                &mut next,
            )
        });
        flags.next_event_time = defined.then_some(next);
        r
    }

    fn get_number_of_variable_dependencies(
        &mut self,
        _vr: binding::fmi3ValueReference,
    ) -> Result<usize, Fmi3Error> {
        Err(Fmi3Error::Error)
    }

    fn get_variable_dependencies(
        &mut self,
        _dependent: binding::fmi3ValueReference,
    ) -> Result<Vec<VariableDependency>, Fmi3Error> {
        Err(Fmi3Error::Error)
    }
}

impl CoSimulation for RawCs {
    fn enter_step_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: a live instance.
        res(unsafe { self.binding.fmi3EnterStepMode(self.ptr) })
    }

    fn get_output_derivatives(
        &mut self,
        vrs: &[binding::fmi3ValueReference],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<Fmi3Res, Fmi3Error> {
        if orders.len() != vrs.len() {
            return Err(Fmi3Error::Error);
        }
        // SAFETY: the slices are valid for their lengths.
        res(unsafe {
            self.binding.fmi3GetOutputDerivatives(
                self.ptr,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_mut_ptr(),
                values.len(),
            )
        })
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        no_set_fmu_state_prior_to_current_point: bool,
        event_handling_needed: &mut bool,
        terminate_simulation: &mut bool,
        early_return: &mut bool,
        last_successful_time: &mut f64,
    ) -> Result<Fmi3Res, Fmi3Error> {
        // SAFETY: every pointer is to a live caller variable.
        res(unsafe {
            self.binding.fmi3DoStep(
                self.ptr,
                t,
                h,
                no_set_fmu_state_prior_to_current_point,
                event_handling_needed,
                terminate_simulation,
                early_return,
                last_successful_time,
            )
        })
    }
}
