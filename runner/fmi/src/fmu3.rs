//! [`Fmu3Cs`]: one FMI 3.0 Co-Simulation instance imported with the `fmi` crate,
//! addressed by variable *name*.
//!
//! Names are resolved once, at load time, to value references from the model
//! description (parsed by `fmi-schema`, a second and independent parse of the XML
//! next to fmpy's). The resolved [`Var`] handle carries the value reference, the FMI
//! type and the flattened array size, so the per-tick get/set calls only check a type
//! tag and a length.
//!
//! `fmi-schema` 0.8.0 has no `<Enumeration>` variable type: it skips those
//! elements. They are recovered by a small scan of the same `modelDescription.xml`
//! ([`scan_enumerations`]) and accessed as Int64, as the standard says.
//!
//! The `fmi` crate 0.8.0 has no FMU-state and no interval API: the instance is a
//! [`crate::fmi3_raw::RawCs`] over the crate's bindings, which adds the FMU-state
//! calls ([`Fmu3Cs::serialize_state`], [`Fmu3Cs::restore_state`]); a periodic
//! clock's interval is read from the parameter that defines it.

use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi::EventFlags;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::{
    AbstractVariableTrait, ArrayableVariableTrait, Causality, Dimension, Variability, Variable,
};
use fmi::fmi3::{CoSimulation, Common, Fmi3Error, Fmi3Res, GetSet};
use fmi::traits::FmiImport;

use crate::fmi3_raw::RawCs;
use grasp_master::{FmiStatus, Result, RunnerError};

/// The FMUs' log messages, kept so that an error carries the FMU's reason.
///
/// The `fmi` crate passes every `fmi3LogMessageCallback` message to the `log`
/// crate (target = category, module path `fmu`), without the instance. An FMU
/// calls back on the thread that made the call, so a thread-local buffer of the
/// last messages of Warning level or worse, drained when a call fails, holds the
/// failing call's reason even with several runs on parallel threads.
pub mod fmu_log {
    use std::cell::RefCell;
    use std::collections::VecDeque;

    /// Messages kept per thread (the oldest are dropped).
    const KEPT: usize = 16;

    thread_local! {
        static MESSAGES: RefCell<VecDeque<(log::Level, String)>> =
            const { RefCell::new(VecDeque::new()) };
    }

    struct Capture;

    impl log::Log for Capture {
        fn enabled(&self, m: &log::Metadata<'_>) -> bool {
            m.level() <= log::Level::Warn
        }
        fn log(&self, r: &log::Record<'_>) {
            if r.module_path() != Some("fmu") || r.level() > log::Level::Warn {
                return;
            }
            let text = r.args().to_string();
            MESSAGES.with(|m| {
                if let Ok(mut m) = m.try_borrow_mut() {
                    if m.len() == KEPT {
                        m.pop_front();
                    }
                    m.push_back((r.level(), text));
                }
            });
        }
        fn flush(&self) {}
    }

    static CAPTURE: Capture = Capture;

    /// Installs the capture as the process's logger (once; if another logger is
    /// already installed, errors carry no reason).
    pub fn install() {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| {
            if log::set_logger(&CAPTURE).is_ok() {
                log::set_max_level(log::LevelFilter::Warn);
            }
        });
    }

    /// The messages logged on this thread since the last call, errors first
    /// (warnings only if there was no error), joined with `; `; clears them.
    pub fn take_reason() -> String {
        MESSAGES.with(|m| {
            let Ok(mut m) = m.try_borrow_mut() else {
                return String::new();
            };
            let all: Vec<(log::Level, String)> = m.drain(..).collect();
            let errors: Vec<&str> = all
                .iter()
                .filter(|(l, _)| *l == log::Level::Error)
                .map(|(_, s)| s.as_str())
                .collect();
            if errors.is_empty() {
                all.iter()
                    .map(|(_, s)| s.as_str())
                    .collect::<Vec<_>>()
                    .join("; ")
            } else {
                errors.join("; ")
            }
        })
    }

    /// Forgets this thread's messages (after a call that succeeded).
    pub fn clear() {
        MESSAGES.with(|m| {
            if let Ok(mut m) = m.try_borrow_mut() {
                m.clear();
            }
        });
    }
}

/// FMI 3 variable types (Enumeration is accessed as Int64).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Clock,
    Enumeration,
}

impl VarType {
    fn name(self) -> &'static str {
        match self {
            VarType::Float32 => "Float32",
            VarType::Float64 => "Float64",
            VarType::Int8 => "Int8",
            VarType::UInt8 => "UInt8",
            VarType::Int16 => "Int16",
            VarType::UInt16 => "UInt16",
            VarType::Int32 => "Int32",
            VarType::UInt32 => "UInt32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary => "Binary",
            VarType::Clock => "Clock",
            VarType::Enumeration => "Enumeration",
        }
    }

    /// Whether [`Fmu3Cs::get_as_f64`] can read it (numbers and booleans).
    pub fn is_numeric(self) -> bool {
        !matches!(self, VarType::String | VarType::Binary | VarType::Clock)
    }
}

impl std::fmt::Display for VarType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Causality, reduced to what a master needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarCausality {
    Parameter,
    CalculatedParameter,
    StructuralParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// One row of the variable table.
#[derive(Debug, Clone)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: VarCausality,
    /// `true` for `variability="fixed"`/`"constant"`/`"tunable"` parameters.
    pub is_parameter_like: bool,
    /// Flattened number of elements (1 for scalars).
    pub size: usize,
    /// Declared with `<Dimension>` (so recorded as `name[i]` even if size 1).
    pub is_array: bool,
    /// Value references of the clocks this variable is clocked by.
    pub clocks: Vec<u32>,
}

/// A resolved variable handle: cheap to copy, used on the per-tick path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Var {
    pub vr: u32,
    pub ty: VarType,
    pub size: usize,
    index: usize,
}

/// What `fmi3DoStep` reported.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepResult {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// Options for [`Fmu3Cs::load`].
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// `loggingOn` of `fmi3InstantiateCoSimulation` (messages go to the `log` crate).
    pub logging_on: bool,
    /// `eventModeUsed`; `None` = the FMU's `hasEventMode`.
    pub event_mode_used: Option<bool>,
}

/// One FMI 3.0 Co-Simulation instance with a name → value-reference table.
pub struct Fmu3Cs {
    // Field order matters: the instance is freed (fmi3FreeInstance) before the
    // import's temporary directory (with the shared library) is removed.
    inst: RawCs,
    vars: Vec<VarInfo>,
    by_name: HashMap<String, usize>,
    label: String,
    model_identifier: String,
    event_mode_used: bool,
    can_get_and_set_fmu_state: bool,
    schema_workarounds: Vec<String>,
    import: Fmi3Import,
}

impl std::fmt::Debug for Fmu3Cs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu3Cs")
            .field("label", &self.label)
            .field("model_identifier", &self.model_identifier)
            .field("variables", &self.vars.len())
            .finish()
    }
}

fn causality_of(c: Causality) -> VarCausality {
    match c {
        Causality::Parameter => VarCausality::Parameter,
        Causality::CalculatedParameter => VarCausality::CalculatedParameter,
        Causality::StructuralParameter => VarCausality::StructuralParameter,
        Causality::Input => VarCausality::Input,
        Causality::Output => VarCausality::Output,
        Causality::Independent => VarCausality::Independent,
        Causality::Local | Causality::Dependent => VarCausality::Local,
    }
}

fn is_param_variability(v: Variability) -> bool {
    matches!(
        v,
        Variability::Constant | Variability::Fixed | Variability::Tunable
    )
}

/// Flattened size of a `<Dimension>` list; `Variable` dimensions are resolved by
/// `resolve` (a UInt64 structural parameter read from the instance).
fn flat_size(dims: &[Dimension], resolve: &mut dyn FnMut(u32) -> Result<usize>) -> Result<usize> {
    let mut n = 1usize;
    for d in dims {
        n *= match d {
            Dimension::Fixed(s) => *s as usize,
            Dimension::Variable(vr) => resolve(*vr)?,
        };
    }
    Ok(n)
}

/// The master's name of a failing FMI 3.0 status.
pub fn fmi_status(e: Fmi3Error) -> FmiStatus {
    match e {
        Fmi3Error::Discard => FmiStatus::Discard,
        Fmi3Error::Error => FmiStatus::Error,
        Fmi3Error::Fatal => FmiStatus::Fatal,
    }
}

impl Fmu3Cs {
    /// Load `path` (a `.fmu`), instantiate it for Co-Simulation as `instance_name`
    /// and build the variable table.
    pub fn load(path: &Path, instance_name: &str, opts: &LoadOptions) -> Result<Self> {
        fmu_log::install();
        let load_err = |source: fmi::Error| RunnerError::Load {
            path: path.to_path_buf(),
            source: Box::new(source),
        };
        let (import, schema_workarounds) = import_tolerant(path)?;
        let md = import.model_description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| RunnerError::Protocol {
                fmu: instance_name.to_owned(),
                what: format!("{} has no CoSimulation interface", path.display()),
            })?;
        let model_identifier = cs.model_identifier.clone();
        let has_event_mode = cs.has_event_mode.unwrap_or(false);
        let can_get_and_set_fmu_state = cs.can_get_and_set_fmu_state.unwrap_or(false);
        let event_mode_used = opts.event_mode_used.unwrap_or(has_event_mode);
        let xml_path: PathBuf = import.archive_path().join("modelDescription.xml");

        let mut inst = RawCs::instantiate(&import, instance_name, opts.logging_on, event_mode_used)
            .map_err(load_err)?;

        let label = instance_name.to_owned();
        let mut resolve = |vr: u32| -> Result<usize> {
            let mut v = [0u64];
            inst.get_uint64(&[vr], &mut v)
                .map_err(|status| RunnerError::Status {
                    fmu: label.clone(),
                    call: "fmi3GetUInt64",
                    detail: format!(" (dimension, vr {vr})"),
                    status: fmi_status(status),
                    reason: fmu_log::take_reason(),
                })?;
            Ok(v[0] as usize)
        };

        let mut vars = Vec::new();
        for v in &md.model_variables.variables {
            macro_rules! row {
                ($x:expr, $ty:expr, arr) => {{
                    let dims = ArrayableVariableTrait::dimensions($x);
                    (
                        $x as &dyn AbstractVariableTrait,
                        $ty,
                        flat_size(dims, &mut resolve)?,
                        !dims.is_empty(),
                    )
                }};
            }
            let (a, ty, size, is_array) = match v {
                Variable::Float32(x) => row!(x, VarType::Float32, arr),
                Variable::Float64(x) => row!(x, VarType::Float64, arr),
                Variable::Int8(x) => row!(x, VarType::Int8, arr),
                Variable::UInt8(x) => row!(x, VarType::UInt8, arr),
                Variable::Int16(x) => row!(x, VarType::Int16, arr),
                Variable::UInt16(x) => row!(x, VarType::UInt16, arr),
                Variable::Int32(x) => row!(x, VarType::Int32, arr),
                Variable::UInt32(x) => row!(x, VarType::UInt32, arr),
                Variable::Int64(x) => row!(x, VarType::Int64, arr),
                Variable::UInt64(x) => row!(x, VarType::UInt64, arr),
                Variable::Boolean(x) => row!(x, VarType::Boolean, arr),
                Variable::String(x) => row!(x, VarType::String, arr),
                Variable::Binary(x) => row!(x, VarType::Binary, arr),
                Variable::Clock(x) => (x as &dyn AbstractVariableTrait, VarType::Clock, 1, false),
            };
            vars.push(VarInfo {
                name: a.name().to_owned(),
                vr: a.value_reference(),
                ty,
                causality: causality_of(a.causality()),
                is_parameter_like: is_param_variability(a.variability()),
                size,
                is_array,
                clocks: a.clocks().map(<[u32]>::to_vec).unwrap_or_default(),
            });
        }
        // Enumerations: invisible to fmi-schema 0.8.0, recovered from the XML.
        if let Ok(xml) = std::fs::read_to_string(&xml_path) {
            for e in scan_enumerations(&xml) {
                if !vars.iter().any(|v| v.name == e.name) {
                    vars.push(e);
                }
            }
        }
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(Self {
            inst,
            vars,
            by_name,
            label: instance_name.to_owned(),
            model_identifier,
            event_mode_used,
            can_get_and_set_fmu_state,
            schema_workarounds,
            import,
        })
    }

    /// The instance name (used in error messages).
    pub fn label(&self) -> &str {
        &self.label
    }

    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    pub fn event_mode_used(&self) -> bool {
        self.event_mode_used
    }

    /// `canGetAndSetFMUState` ([`Self::serialize_state`], [`Self::restore_state`]).
    pub fn can_get_and_set_fmu_state(&self) -> bool {
        self.can_get_and_set_fmu_state
    }

    /// Attributes removed from modelDescription.xml so that fmi-schema 0.8.0
    /// (strict about unknown attributes) could parse it, e.g.
    /// `Float64/@unit (12 elements)`. Empty when the XML parsed as shipped.
    pub fn schema_workarounds(&self) -> &[String] {
        &self.schema_workarounds
    }

    /// The parsed model description (fmi-schema types).
    pub fn model_description(&self) -> &fmi::fmi3::schema::Fmi3ModelDescription {
        self.import.model_description()
    }

    /// The variable table, in XML order.
    pub fn variables(&self) -> &[VarInfo] {
        &self.vars
    }

    /// Resolve a variable by name.
    pub fn var(&self, name: &str) -> Result<Var> {
        let index = *self
            .by_name
            .get(name)
            .ok_or_else(|| RunnerError::UnknownVariable {
                fmu: self.label.clone(),
                name: name.to_owned(),
            })?;
        let v = &self.vars[index];
        Ok(Var {
            vr: v.vr,
            ty: v.ty,
            size: v.size,
            index,
        })
    }

    /// Whether a variable of that name exists.
    pub fn has(&self, name: &str) -> bool {
        self.by_name.contains_key(name)
    }

    pub fn info(&self, var: Var) -> &VarInfo {
        &self.vars[var.index]
    }

    /// Resolve a variable by name and check its type (Enumeration passes for Int64).
    pub fn var_typed(&self, name: &str, ty: VarType) -> Result<Var> {
        let v = self.var(name)?;
        self.check(v, ty, v.size)?;
        Ok(v)
    }

    /// The raw `fmi` crate instance, for calls this wrapper does not cover.
    pub fn instance_mut(&mut self) -> &mut RawCs {
        &mut self.inst
    }

    fn check(&self, v: Var, ty: VarType, len: usize) -> Result<()> {
        let ok = v.ty == ty || (ty == VarType::Int64 && v.ty == VarType::Enumeration);
        if !ok {
            return Err(RunnerError::TypeMismatch {
                fmu: self.label.clone(),
                name: self.vars[v.index].name.clone(),
                actual: v.ty.to_string(),
                expected: ty.name(),
            });
        }
        if len != v.size {
            return Err(RunnerError::SizeMismatch {
                fmu: self.label.clone(),
                name: self.vars[v.index].name.clone(),
                expected: v.size,
                got: len,
            });
        }
        Ok(())
    }

    fn status(&self, call: &'static str, v: Option<Var>, status: Fmi3Error) -> RunnerError {
        let detail = match v {
            Some(v) => format!(" ({}, vr {})", self.vars[v.index].name, v.vr),
            None => String::new(),
        };
        RunnerError::Status {
            fmu: self.label.clone(),
            call,
            detail,
            status: fmi_status(status),
            reason: fmu_log::take_reason(),
        }
    }

    /// The result of one FMI call. A call that succeeded forgets the messages
    /// logged so far on this thread (warnings of calls that went on), so that a
    /// failing call's reason is what was logged since the last successful call: its
    /// own messages, not the run's.
    fn st(&self, call: &'static str, v: Option<Var>, r: Result<Fmi3Res, Fmi3Error>) -> Result<()> {
        match r {
            Ok(_) => {
                fmu_log::clear();
                Ok(())
            }
            Err(e) => Err(self.status(call, v, e)),
        }
    }
}

/// Output variables read together each tick (the recorders): a run of consecutive
/// Float64 variables is one `fmi3GetFloat64` call with all their value references,
/// any other variable its own call; the values keep the variables' order.
#[derive(Debug, Clone, Default)]
pub struct OutputReader {
    groups: Vec<OutputGroup>,
}

#[derive(Debug, Clone)]
enum OutputGroup {
    Float64 {
        vrs: Vec<u32>,
        len: usize,
        first: Var,
    },
    Other(Var),
}

impl OutputReader {
    pub fn new(vars: &[Var]) -> Self {
        let mut groups: Vec<OutputGroup> = Vec::new();
        for &v in vars {
            match (v.ty, groups.last_mut()) {
                (VarType::Float64, Some(OutputGroup::Float64 { vrs, len, .. })) => {
                    vrs.push(v.vr);
                    *len += v.size;
                }
                (VarType::Float64, _) => groups.push(OutputGroup::Float64 {
                    vrs: vec![v.vr],
                    len: v.size,
                    first: v,
                }),
                _ => groups.push(OutputGroup::Other(v)),
            }
        }
        Self { groups }
    }

    /// Appends the values of every variable, in order, to `out`.
    pub fn read(&self, fmu: &mut Fmu3Cs, out: &mut Vec<f64>) -> Result<()> {
        for g in &self.groups {
            match g {
                OutputGroup::Float64 { vrs, len, first } => {
                    let start = out.len();
                    out.resize(start + len, 0.0);
                    let r = fmu.inst.get_float64(vrs, &mut out[start..]);
                    fmu.st("fmi3GetFloat64", Some(*first), r)?;
                }
                OutputGroup::Other(v) => fmu.get_as_f64(*v, out)?,
            }
        }
        Ok(())
    }
}

macro_rules! typed_access {
    ($get:ident, $set:ident, $rt:ty, $vt:expr, $fget:ident, $fset:ident, $cget:literal, $cset:literal) => {
        impl Fmu3Cs {
            #[doc = concat!("`", $cget, "` of one (array) variable into `out` (length = its size).")]
            pub fn $get(&mut self, v: Var, out: &mut [$rt]) -> Result<()> {
                self.check(v, $vt, out.len())?;
                let r = self.inst.$fget(&[v.vr], out);
                self.st($cget, Some(v), r)
            }
            #[doc = concat!("`", $cset, "` of one (array) variable (length = its size).")]
            pub fn $set(&mut self, v: Var, values: &[$rt]) -> Result<()> {
                self.check(v, $vt, values.len())?;
                let r = self.inst.$fset(&[v.vr], values);
                self.st($cset, Some(v), r)
            }
        }
    };
}

typed_access!(
    get_f64,
    set_f64,
    f64,
    VarType::Float64,
    get_float64,
    set_float64,
    "fmi3GetFloat64",
    "fmi3SetFloat64"
);
typed_access!(
    get_f32,
    set_f32,
    f32,
    VarType::Float32,
    get_float32,
    set_float32,
    "fmi3GetFloat32",
    "fmi3SetFloat32"
);
typed_access!(
    get_bool,
    set_bool,
    bool,
    VarType::Boolean,
    get_boolean,
    set_boolean,
    "fmi3GetBoolean",
    "fmi3SetBoolean"
);
typed_access!(
    get_i8,
    set_i8,
    i8,
    VarType::Int8,
    get_int8,
    set_int8,
    "fmi3GetInt8",
    "fmi3SetInt8"
);
typed_access!(
    get_u8,
    set_u8,
    u8,
    VarType::UInt8,
    get_uint8,
    set_uint8,
    "fmi3GetUInt8",
    "fmi3SetUInt8"
);
typed_access!(
    get_i16,
    set_i16,
    i16,
    VarType::Int16,
    get_int16,
    set_int16,
    "fmi3GetInt16",
    "fmi3SetInt16"
);
typed_access!(
    get_u16,
    set_u16,
    u16,
    VarType::UInt16,
    get_uint16,
    set_uint16,
    "fmi3GetUInt16",
    "fmi3SetUInt16"
);
typed_access!(
    get_i32,
    set_i32,
    i32,
    VarType::Int32,
    get_int32,
    set_int32,
    "fmi3GetInt32",
    "fmi3SetInt32"
);
typed_access!(
    get_u32,
    set_u32,
    u32,
    VarType::UInt32,
    get_uint32,
    set_uint32,
    "fmi3GetUInt32",
    "fmi3SetUInt32"
);
typed_access!(
    get_i64,
    set_i64,
    i64,
    VarType::Int64,
    get_int64,
    set_int64,
    "fmi3GetInt64",
    "fmi3SetInt64"
);
typed_access!(
    get_u64,
    set_u64,
    u64,
    VarType::UInt64,
    get_uint64,
    set_uint64,
    "fmi3GetUInt64",
    "fmi3SetUInt64"
);

impl Fmu3Cs {
    /// `fmi3SetString` of a scalar String variable.
    pub fn set_string(&mut self, v: Var, value: &str) -> Result<()> {
        self.check(v, VarType::String, 1)?;
        let c = CString::new(value)
            .map_err(|_| RunnerError::Config(format!("string with a NUL byte: {value:?}")))?;
        let r = self.inst.set_string(&[v.vr], &[c]);
        self.st("fmi3SetString", Some(v), r.map(|()| Fmi3Res::OK))
    }

    /// `fmi3GetString` of a scalar String variable.
    pub fn get_string(&mut self, v: Var) -> Result<String> {
        self.check(v, VarType::String, 1)?;
        let mut out = [CString::default()];
        let r = self.inst.get_string(&[v.vr], &mut out);
        self.st("fmi3GetString", Some(v), r.map(|()| Fmi3Res::OK))?;
        let [s] = out;
        Ok(s.to_string_lossy().into_owned())
    }

    /// Read any numeric or Boolean variable and append its elements as f64 to `out`
    /// (Boolean → 0/1). Used by the recorders.
    pub fn get_as_f64(&mut self, v: Var, out: &mut Vec<f64>) -> Result<()> {
        // small variables (flags, statuses: every tick) through a stack buffer
        const SMALL: usize = 16;
        macro_rules! via {
            ($get:ident, $t:ty, $to_f64:expr) => {{
                let mut small = [<$t>::default(); SMALL];
                let mut big = Vec::new();
                let buf = if v.size <= SMALL {
                    &mut small[..v.size]
                } else {
                    big.resize(v.size, <$t>::default());
                    &mut big[..]
                };
                self.$get(v, buf)?;
                out.extend(buf.iter().map($to_f64));
            }};
            ($get:ident, $t:ty) => {
                via!($get, $t, |x: &$t| *x as f64)
            };
        }
        match v.ty {
            VarType::Float64 => {
                let start = out.len();
                out.resize(start + v.size, 0.0);
                self.get_f64(v, &mut out[start..])?;
            }
            VarType::Float32 => via!(get_f32, f32),
            VarType::Int8 => via!(get_i8, i8),
            VarType::UInt8 => via!(get_u8, u8),
            VarType::Int16 => via!(get_i16, i16),
            VarType::UInt16 => via!(get_u16, u16),
            VarType::Int32 => via!(get_i32, i32),
            VarType::UInt32 => via!(get_u32, u32),
            VarType::Int64 | VarType::Enumeration => via!(get_i64, i64),
            VarType::UInt64 => via!(get_u64, u64),
            VarType::Boolean => via!(get_bool, bool, |b: &bool| f64::from(u8::from(*b))),
            VarType::String | VarType::Binary | VarType::Clock => {
                return Err(RunnerError::TypeMismatch {
                    fmu: self.label.clone(),
                    name: self.vars[v.index].name.clone(),
                    actual: v.ty.to_string(),
                    expected: "a numeric or Boolean type",
                });
            }
        }
        Ok(())
    }

    /// A user's setting `name = text` (`--set`, `--plant-set`, config file):
    /// only parameters and the inputs no master drives (not clocked, not in
    /// `driven`) may be set; anything else is refused naming it.
    pub fn set_override(&mut self, name: &str, text: &str, driven: &[&str]) -> Result<()> {
        let v = self.var(name)?;
        let info = &self.vars[v.index];
        let why = match info.causality {
            VarCausality::Parameter | VarCausality::StructuralParameter => None,
            VarCausality::Input if info.clocks.is_empty() && !driven.contains(&name) => None,
            VarCausality::Input => Some("an input the master sets every tick"),
            VarCausality::CalculatedParameter => Some("a calculated parameter"),
            VarCausality::Output => Some("an output"),
            VarCausality::Local => Some("a local variable"),
            VarCausality::Independent => Some("the independent variable"),
        };
        if let Some(why) = why {
            return Err(RunnerError::Config(format!(
                "{}: `{name}` is not a parameter ({why}); see the FMU's documentation for its parameters",
                self.label
            )));
        }
        self.set_from_str(name, text)
    }

    /// Set a variable from text, parsed by its type: numbers (arrays as
    /// comma/space-separated lists; a single value is broadcast to the whole
    /// array), `true`/`false`/`1`/`0`, strings verbatim. For CLI and config files.
    pub fn set_from_str(&mut self, name: &str, text: &str) -> Result<()> {
        let v = self.var(name)?;
        let bad = |what: &str| {
            RunnerError::Config(format!("{}: `{name}` = `{text}`: {what}", self.label))
        };
        let items: Vec<&str> = text
            .trim()
            .trim_start_matches('[')
            .trim_end_matches(']')
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .collect();
        fn broadcast<T: Clone>(mut xs: Vec<T>, n: usize) -> Option<Vec<T>> {
            if xs.len() == 1 && n > 1 {
                let x = xs.pop()?;
                Some(vec![x; n])
            } else if xs.len() == n {
                Some(xs)
            } else {
                None
            }
        }
        macro_rules! num {
            ($t:ty, $set:ident) => {{
                let xs: Vec<$t> = items
                    .iter()
                    .map(|s| parse_num::<$t>(s))
                    .collect::<Option<_>>()
                    .ok_or_else(|| bad(concat!("not a list of ", stringify!($t))))?;
                let xs = broadcast(xs, v.size)
                    .ok_or_else(|| bad(&format!("expected {} value(s)", v.size)))?;
                self.$set(v, &xs)
            }};
        }
        match v.ty {
            VarType::Float64 => num!(f64, set_f64),
            VarType::Float32 => num!(f32, set_f32),
            VarType::Int8 => num!(i8, set_i8),
            VarType::UInt8 => num!(u8, set_u8),
            VarType::Int16 => num!(i16, set_i16),
            VarType::UInt16 => num!(u16, set_u16),
            VarType::Int32 => num!(i32, set_i32),
            VarType::UInt32 => num!(u32, set_u32),
            VarType::Int64 | VarType::Enumeration => num!(i64, set_i64),
            VarType::UInt64 => num!(u64, set_u64),
            VarType::Boolean => {
                let xs: Vec<bool> = items
                    .iter()
                    .map(|s| parse_bool(s))
                    .collect::<Option<_>>()
                    .ok_or_else(|| bad("not a list of booleans"))?;
                let xs = broadcast(xs, v.size)
                    .ok_or_else(|| bad(&format!("expected {} value(s)", v.size)))?;
                self.set_bool(v, &xs)
            }
            VarType::String => self.set_string(v, text.trim().trim_matches('"')),
            VarType::Binary | VarType::Clock => Err(bad("cannot be set from text")),
        }
    }

    // ---- clocks ------------------------------------------------------------

    /// `fmi3SetClock` with every clock in `clocks` active (Event Mode only).
    pub fn activate_clocks(&mut self, clocks: &[Var]) -> Result<()> {
        let mut vrs = [0u32; 8];
        let n = clocks.len();
        if n > vrs.len() {
            return Err(RunnerError::Protocol {
                fmu: self.label.clone(),
                what: format!(
                    "at most {} clocks per fmi3SetClock call, got {n}",
                    vrs.len()
                ),
            });
        }
        for (slot, c) in vrs.iter_mut().zip(clocks) {
            self.check(*c, VarType::Clock, 1)?;
            *slot = c.vr;
        }
        let on = [true; 8];
        let r = self.inst.set_clock(&vrs[..n], &on[..n]);
        self.st("fmi3SetClock", clocks.first().copied(), r)
    }

    /// `fmi3GetClock` of one clock.
    pub fn get_clock(&mut self, clock: Var) -> Result<bool> {
        self.check(clock, VarType::Clock, 1)?;
        let mut v = [false];
        let r = self.inst.get_clock(&[clock.vr], &mut v);
        self.st("fmi3GetClock", Some(clock), r)?;
        Ok(v[0])
    }

    // ---- modes -------------------------------------------------------------

    pub fn enter_initialization_mode(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        let r = Common::enter_initialization_mode(&mut self.inst, None, start_time, stop_time);
        self.st("fmi3EnterInitializationMode", None, r)
    }

    /// `fmi3ExitInitializationMode`: a CS FMU with `eventModeUsed` is then in
    /// Event Mode, otherwise in Step Mode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let r = Common::exit_initialization_mode(&mut self.inst);
        self.st("fmi3ExitInitializationMode", None, r)
    }

    pub fn enter_event_mode(&mut self) -> Result<()> {
        let r = Common::enter_event_mode(&mut self.inst);
        self.st("fmi3EnterEventMode", None, r)
    }

    /// One `fmi3UpdateDiscreteStates`.
    pub fn update_discrete_states(&mut self) -> Result<EventFlags> {
        let mut flags = EventFlags::default();
        let r = Common::update_discrete_states(&mut self.inst, &mut flags);
        self.st("fmi3UpdateDiscreteStates", None, r)?;
        Ok(flags)
    }

    /// `fmi3UpdateDiscreteStates` until `discreteStatesNeedUpdate` is false (at
    /// most `max_iterations` calls). Returns the last flags (the caller checks
    /// `terminate_simulation`).
    pub fn update_discrete_states_until_settled(
        &mut self,
        max_iterations: usize,
    ) -> Result<EventFlags> {
        for _ in 0..max_iterations {
            let flags = self.update_discrete_states()?;
            if !flags.discrete_states_need_update || flags.terminate_simulation {
                return Ok(flags);
            }
        }
        Err(RunnerError::Protocol {
            fmu: self.label.clone(),
            what: format!(
                "event iteration did not settle in {max_iterations} fmi3UpdateDiscreteStates calls"
            ),
        })
    }

    /// The spec's call sequence at a clock tick (FMI 3.0 standard, section 4.2, "Co-Simulation with clocks"):
    /// `fmi3EnterEventMode` (skipped when `in_event_mode`, i.e. at t0 right after
    /// `fmi3ExitInitializationMode`), `fmi3SetClock` for `clocks`, then `io` (set the
    /// clocked inputs, get the clocked outputs while the clocks are active), then
    /// `fmi3UpdateDiscreteStates` until `discreteStatesNeedUpdate` is false, then
    /// `fmi3EnterStepMode`. Returns the last event flags.
    pub fn clock_tick<F>(
        &mut self,
        in_event_mode: bool,
        clocks: &[Var],
        io: F,
    ) -> Result<EventFlags>
    where
        F: FnOnce(&mut Self) -> Result<()>,
    {
        if !in_event_mode {
            self.enter_event_mode()?;
        }
        if !clocks.is_empty() {
            self.activate_clocks(clocks)?;
        }
        io(self)?;
        let flags = self.update_discrete_states_until_settled(Self::MAX_EVENT_ITERATIONS)?;
        self.enter_step_mode()?;
        Ok(flags)
    }

    /// Bound on `fmi3UpdateDiscreteStates` calls per event.
    pub const MAX_EVENT_ITERATIONS: usize = 100;

    pub fn enter_step_mode(&mut self) -> Result<()> {
        let r = CoSimulation::enter_step_mode(&mut self.inst);
        self.st("fmi3EnterStepMode", None, r)
    }

    /// `fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepResult> {
        let mut s = StepResult::default();
        let r = CoSimulation::do_step(
            &mut self.inst,
            t,
            h,
            true,
            &mut s.event_handling_needed,
            &mut s.terminate_simulation,
            &mut s.early_return,
            &mut s.last_successful_time,
        );
        self.st("fmi3DoStep", None, r)?;
        Ok(s)
    }

    pub fn terminate(&mut self) -> Result<()> {
        let r = Common::terminate(&mut self.inst);
        self.st("fmi3Terminate", None, r)
    }

    pub fn reset(&mut self) -> Result<()> {
        let r = Common::reset(&mut self.inst);
        self.st("fmi3Reset", None, r)
    }

    /// The instance's FMU state, serialised (`fmi3GetFMUState`,
    /// `fmi3SerializeFMUState`); an FMU without `canGetAndSetFMUState` and
    /// `canSerializeFMUState` is refused by name.
    pub fn serialize_state(&mut self) -> Result<Vec<u8>> {
        self.require_state_support()?;
        let r = self.inst.serialize_state();
        match r {
            Ok(b) => {
                fmu_log::clear();
                Ok(b)
            }
            Err((call, e)) => Err(self.status(call, None, e)),
        }
    }

    /// Restore a serialised FMU state (`fmi3DeserializeFMUState`,
    /// `fmi3SetFMUState`). Bytes the FMU refuses (damaged, another FMU, another
    /// version) are an error carrying the FMU's reason.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.require_state_support()?;
        let r = self.inst.restore_state(bytes);
        match r {
            Ok(()) => {
                fmu_log::clear();
                Ok(())
            }
            Err((call, e)) => Err(self.status(call, None, e)),
        }
    }

    fn require_state_support(&self) -> Result<()> {
        let cs = self.import.model_description().co_simulation.as_ref();
        let ok = cs.is_some_and(|c| {
            c.can_get_and_set_fmu_state.unwrap_or(false)
                && c.can_serialize_fmu_state.unwrap_or(false)
        });
        if ok {
            Ok(())
        } else {
            Err(RunnerError::Protocol {
                fmu: self.label.clone(),
                what: format!(
                    "{} does not declare canGetAndSetFMUState and canSerializeFMUState",
                    self.model_identifier
                ),
            })
        }
    }
}

/// `fmi::import::from_path` (through [`crate::fmu_cache`] when it is on), and if
/// fmi-schema 0.8.0 rejects an attribute it does
/// not model (its `FmiFloat64` has no `unit`, `displayUnit`, `quantity`,
/// `nominal`, `unbounded`, `relativeQuantity`, all valid FMI 3.0), the same FMU
/// re-zipped in memory with those attributes removed from the XML, one rejected
/// attribute at a time. Everything else is parsed as shipped; the removed
/// attributes are returned (and reported by [`Fmu3Cs::schema_workarounds`]).
fn import_tolerant(path: &Path) -> Result<(Fmi3Import, Vec<String>)> {
    use fmi::schema::traits::FmiModelDescription;
    let load_err = |source: fmi::Error| RunnerError::Load {
        path: path.to_path_buf(),
        source: Box::new(source),
    };
    let first = match crate::fmu_cache::dir_from_env() {
        Some(root) => match crate::fmu_cache::import(path, &root) {
            Ok(i) => Ok(i),
            Err(crate::fmu_cache::Error::Import(e)) => Err(e),
            Err(crate::fmu_cache::Error::Cache(why)) => {
                log::warn!(
                    "FMU cache {} ({}): {why}; importing without it",
                    root.display(),
                    crate::fmu_cache::ENV
                );
                fmi::import::from_path::<Fmi3Import>(path)
            }
        },
        None => fmi::import::from_path::<Fmi3Import>(path),
    };
    match first {
        Ok(i) => return Ok((i, Vec::new())),
        Err(e) if unknown_field(&format!("{e:?}")).is_some() => {}
        Err(e) => return Err(load_err(e)),
    }
    let bytes = std::fs::read(path)?;
    let zip_err = |e: zip::result::ZipError| RunnerError::Protocol {
        fmu: path.display().to_string(),
        what: format!("re-zipping the FMU: {e}"),
    };
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(&bytes)).map_err(zip_err)?;
    let mut xml = String::new();
    {
        use std::io::Read;
        archive
            .by_name("modelDescription.xml")
            .map_err(zip_err)?
            .read_to_string(&mut xml)?;
    }
    let mut removed = Vec::new();
    for _ in 0..32 {
        let err = match fmi::fmi3::schema::Fmi3ModelDescription::deserialize(&xml) {
            Ok(_) => break,
            Err(e) => e,
        };
        let dbg = format!("{err:?}");
        let Some((name, field)) = unknown_field(&dbg) else {
            return Err(load_err(fmi::Error::Schema(err)));
        };
        let tags = [
            name.clone(),
            name.trim_start_matches("Fmi3").to_owned(),
            name.trim_start_matches("Fmi").to_owned(),
            format!("fmi{}", name.trim_start_matches("Fmi3")),
        ];
        let mut n = 0;
        for tag in &tags {
            let (stripped, k) = strip_attribute(&xml, tag, &field);
            if k > 0 {
                xml = stripped;
                n = k;
                removed.push(format!("{tag}/@{field} ({k} element(s))"));
                break;
            }
        }
        if n == 0 {
            return Err(load_err(fmi::Error::Schema(err)));
        }
    }
    // re-zip in memory: every entry as is, the XML replaced
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for i in 0..archive.len() {
        let f = archive.by_index_raw(i).map_err(zip_err)?;
        if f.name() == "modelDescription.xml" {
            continue;
        }
        out.raw_copy_file(f).map_err(zip_err)?;
    }
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    out.start_file("modelDescription.xml", opts)
        .map_err(zip_err)?;
    {
        use std::io::Write;
        out.write_all(xml.as_bytes())?;
    }
    let cursor = out.finish().map_err(zip_err)?;
    let cursor = std::io::Cursor::new(cursor.into_inner());
    let import = fmi::import::new::<_, Fmi3Import>(cursor).map_err(load_err)?;
    Ok((import, removed))
}

/// `(struct name, field)` of a hard-xml `UnknownField { name: "..", field: ".." }`
/// in an error's Debug text.
fn unknown_field(dbg: &str) -> Option<(String, String)> {
    let i = dbg.find("UnknownField")?;
    let rest = &dbg[i..];
    let q = |key: &str| -> Option<String> {
        let j = rest.find(key)? + key.len();
        let r = &rest[j..];
        let a = r.find('"')? + 1;
        let b = a + r[a..].find('"')?;
        Some(r[a..b].to_owned())
    };
    Some((q("name:")?, q("field:")?))
}

/// Remove attribute `attr` from every start tag `<tag ...>`; returns the new
/// text and how many tags changed.
pub fn strip_attribute(xml: &str, tag: &str, attr: &str) -> (String, usize) {
    let open = format!("<{tag}");
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    let mut count = 0;
    while let Some(i) = rest.find(&open) {
        let after = &rest[i + open.len()..];
        if !after.starts_with(|c: char| c.is_whitespace() || c == '/' || c == '>') {
            out.push_str(&rest[..i + open.len()]);
            rest = after;
            continue;
        }
        out.push_str(&rest[..i + open.len()]);
        let end = after.find('>').unwrap_or(after.len());
        let (head, tail) = after.split_at(end);
        let (new_head, changed) = remove_attr(head, attr);
        if changed {
            count += 1;
        }
        out.push_str(&new_head);
        rest = tail;
    }
    out.push_str(rest);
    (out, count)
}

fn remove_attr(head: &str, attr: &str) -> (String, bool) {
    let mut search = 0;
    while let Some(j) = head[search..].find(attr) {
        let start = search + j;
        let before_ok = head[..start].ends_with(|c: char| c.is_whitespace());
        let after = &head[start + attr.len()..];
        let after_t = after.trim_start();
        if before_ok && after_t.starts_with('=') {
            let v = after_t[1..].trim_start();
            if let Some(q) = v.chars().next().filter(|c| *c == '"' || *c == '\'')
                && let Some(close) = v[1..].find(q)
            {
                let consumed = head.len() - v.len() + 1 + close + 1;
                let ws_start = head[..start].trim_end().len();
                let mut s = String::with_capacity(head.len());
                s.push_str(&head[..ws_start]);
                s.push_str(&head[consumed..]);
                return (s, true);
            }
        }
        search = start + attr.len();
    }
    (head.to_owned(), false)
}

fn parse_num<T: std::str::FromStr>(s: &str) -> Option<T> {
    s.parse().ok()
}

fn parse_bool(s: &str) -> Option<bool> {
    match s.to_ascii_lowercase().as_str() {
        "true" | "1" | "yes" | "on" => Some(true),
        "false" | "0" | "no" | "off" => Some(false),
        _ => None,
    }
}

/// Parse `true/false/1/0/yes/no/on/off`.
pub fn parse_bool_text(s: &str) -> Option<bool> {
    parse_bool(s.trim())
}

/// The `<Enumeration>` variables of a modelDescription.xml (a minimal scan:
/// name, valueReference, causality, variability, `<Dimension start=..>`).
pub fn scan_enumerations(xml: &str) -> Vec<VarInfo> {
    let mut out = Vec::new();
    let Some(mv_start) = xml.find("<ModelVariables") else {
        return out;
    };
    let body = &xml[mv_start..];
    let body = &body[..body.find("</ModelVariables>").unwrap_or(body.len())];
    let mut rest = body;
    while let Some(i) = rest.find("<Enumeration") {
        rest = &rest[i + "<Enumeration".len()..];
        if !rest.starts_with(|c: char| c.is_whitespace()) {
            continue;
        }
        let tag_end = rest.find('>').unwrap_or(rest.len());
        let tag = &rest[..tag_end];
        let self_closing = tag.ends_with('/');
        let (name, vr) = match (
            attr(tag, "name"),
            attr(tag, "valueReference").and_then(|s| s.parse().ok()),
        ) {
            (Some(n), Some(vr)) => (n, vr),
            _ => continue,
        };
        let causality = match attr(tag, "causality").as_deref() {
            Some("parameter") => VarCausality::Parameter,
            Some("calculatedParameter") => VarCausality::CalculatedParameter,
            Some("structuralParameter") => VarCausality::StructuralParameter,
            Some("input") => VarCausality::Input,
            Some("output") => VarCausality::Output,
            Some("independent") => VarCausality::Independent,
            _ => VarCausality::Local,
        };
        let variability = attr(tag, "variability");
        let is_parameter_like = matches!(
            variability.as_deref(),
            Some("constant" | "fixed" | "tunable")
        );
        let clocks = attr(tag, "clocks")
            .map(|s| {
                s.split_whitespace()
                    .filter_map(|x| x.parse().ok())
                    .collect()
            })
            .unwrap_or_default();
        let mut size = 1usize;
        let mut is_array = false;
        if !self_closing {
            let inner_end = rest.find("</Enumeration>").unwrap_or(rest.len());
            let mut inner = &rest[tag_end.min(inner_end)..inner_end];
            while let Some(j) = inner.find("<Dimension") {
                inner = &inner[j + "<Dimension".len()..];
                let dend = inner.find('>').unwrap_or(inner.len());
                if let Some(s) = attr(&inner[..dend], "start").and_then(|s| s.parse::<usize>().ok())
                {
                    size *= s;
                    is_array = true;
                }
            }
        }
        out.push(VarInfo {
            name,
            vr,
            ty: VarType::Enumeration,
            causality,
            is_parameter_like,
            size,
            is_array,
            clocks,
        });
    }
    out
}

fn attr(tag: &str, key: &str) -> Option<String> {
    let mut rest = tag;
    while let Some(i) = rest.find(key) {
        let before_ok = i == 0 || rest[..i].ends_with(|c: char| c.is_whitespace());
        let after = &rest[i + key.len()..];
        let after_trim = after.trim_start();
        if before_ok && after_trim.starts_with('=') {
            let v = after_trim[1..].trim_start();
            let q = v.chars().next()?;
            if q == '"' || q == '\'' {
                let v = &v[1..];
                let end = v.find(q)?;
                return Some(xml_unescape(&v[..end]));
            }
        }
        rest = after;
    }
    None
}

/// An attribute value's text: quick-xml's unescape (the five predefined entities and
/// character references); a value with a malformed reference is kept as written.
fn xml_unescape(s: &str) -> String {
    quick_xml::escape::unescape(s).map_or_else(|_| s.to_owned(), |c| c.into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_values_are_unescaped_once() {
        let tag = r##"<Float64 name="a&lt;/script&gt;&lt;!--&quot;q&quot; &apos;s&apos; &amp;amp; &#x41;&#1;" valueReference="7""##;
        assert_eq!(
            attr(tag, "name").as_deref(),
            Some("a</script><!--\"q\" 's' &amp; A\u{1}")
        );
        assert_eq!(attr(tag, "valueReference").as_deref(), Some("7"));
        // a malformed reference is kept as written
        assert_eq!(xml_unescape("a &bogus; b"), "a &bogus; b");
    }

    #[test]
    fn strips_one_attribute_from_one_tag_only() {
        let xml = r#"<a><Float64 name="x" unit="m" start="1"/><Float64Type unit="s"/><Float64
 unit='N' name="y"></Float64><Int32 unit="m"/></a>"#;
        let (s, n) = strip_attribute(xml, "Float64", "unit");
        assert_eq!(n, 2);
        assert_eq!(
            s,
            r#"<a><Float64 name="x" start="1"/><Float64Type unit="s"/><Float64 name="y"></Float64><Int32 unit="m"/></a>"#
        );
        let dbg = r#"Schema(XmlParse(UnknownField { name: "FmiFloat64", field: "unit" }))"#;
        assert_eq!(
            unknown_field(dbg),
            Some(("FmiFloat64".into(), "unit".into()))
        );
        assert_eq!(unknown_field("Io(..)"), None);
    }

    #[test]
    fn scans_enumerations_the_schema_crate_skips() {
        let xml = r#"<fmiModelDescription><ModelVariables>
            <Float64 name="x" valueReference="1"/>
            <Enumeration name="law" valueReference="4001" causality="parameter" variability="fixed" declaredType="Law" start="2"/>
            <Enumeration name="modes" valueReference="7" causality="output">
              <Dimension start="3"/>
            </Enumeration>
            <EnumerationX name="no" valueReference="9"/>
        </ModelVariables></fmiModelDescription>"#;
        let e = scan_enumerations(xml);
        assert_eq!(e.len(), 2);
        assert_eq!(e[0].name, "law");
        assert_eq!(e[0].vr, 4001);
        assert_eq!(e[0].causality, VarCausality::Parameter);
        assert!(e[0].is_parameter_like);
        assert_eq!((e[0].size, e[0].is_array), (1, false));
        assert_eq!(e[1].name, "modes");
        assert_eq!((e[1].size, e[1].is_array), (3, true));
        assert_eq!(e[1].causality, VarCausality::Output);
    }
}
