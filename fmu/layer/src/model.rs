//! The model's side of the layer: what an FMU model implements ([`FmuModel`]),
//! what the layer hands it ([`InstantiateContext`], [`Context`]) and what it
//! returns ([`StepResult`], [`DiscreteStatesUpdate`]). Version-neutral: the
//! FMI 3.0 and FMI 2.0 front ends call the same model through the core.

use crate::core::table::{FmuDescription, ModelInfo};
use crate::core::validate::TableError;
use crate::core::values::Values;
use crate::error::ModelError;
use crate::logger::Logger;

/// What `fmi3InstantiateCoSimulation` hands the model (spec 4.2.1).
#[derive(Debug)]
pub struct InstantiateContext<'a> {
    pub instance_name: &'a str,
    /// The `resources/` folder of the unpacked FMU, if the importer gave one.
    pub resource_path: Option<&'a std::path::Path>,
    pub values: &'a Values,
}

/// What the model sees during a call: the variables, the time and the logger.
#[derive(Debug)]
pub struct Context<'a> {
    /// All variables of the instance (read inputs, write outputs).
    pub values: &'a mut Values,
    /// The instance's current time.
    pub time: f64,
    pub(crate) logger: &'a Logger,
}

impl Context<'_> {
    /// Whether a clock is active now.
    pub fn clock_active(&self, vr: u32) -> Result<bool, ModelError> {
        self.values.clock_active(vr)
    }
    /// Activates an output clock (the importer will see it with `fmi3GetClock`).
    pub fn activate_output_clock(&mut self, vr: u32) -> Result<(), ModelError> {
        self.values.activate_output_clock(vr)
    }
    /// A debug message of category `logEvents`.
    pub fn log_event(&self, message: &str) {
        self.logger.event(message);
    }
    /// A debug message of a model category (declared in the description).
    pub fn log(&self, category: &str, message: &str) {
        self.logger.log(crate::abi::fmi3OK, category, message);
    }
    /// A warning.
    pub fn warn(&self, message: &str) {
        self.logger.warning(message);
    }
}

/// Result of [`FmuModel::update_discrete_states`] (spec 2.3.5,
/// `fmi3UpdateDiscreteStates`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DiscreteStatesUpdate {
    /// Another super-dense time step is needed.
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    /// The next time event, if known.
    pub next_event_time: Option<f64>,
}

/// Result of [`FmuModel::do_step`] (spec 4.2.4, `fmi3DoStep`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepResult {
    /// The FMU wants Event Mode (set automatically when an output clock ticked).
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    /// The model could not complete the step and left its state as it was at the
    /// step's start: the call returns `fmi3Discard` (`fmi2Discard`) with the last
    /// successful time = the step's start, and the instance stays usable (the
    /// importer may retry with a shorter step, read the outputs, or terminate).
    /// The model logs why (a warning) before it returns this.
    pub discard: bool,
}

/// A model behind the FMI layer. The layer calls it only in states where the
/// spec allows the corresponding FMI call, and always with validated values.
pub trait FmuModel: Sized + 'static {
    /// The variable table and metadata (called once per process).
    fn description() -> FmuDescription;

    /// Creates the model in `fmi3InstantiateCoSimulation` (spec 4.2.1); `values`
    /// holds the start values.
    fn instantiate(cx: &InstantiateContext<'_>) -> Result<Self, ModelError>;

    /// Computes outputs (and calculated parameters) from the current inputs,
    /// parameters and states, for the clocks active now. Called lazily before a
    /// `fmi3Get*`/`fmi3GetClock` after inputs changed. Must not change states.
    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError>;

    /// Commits the discrete (clocked) states at the end of a super-dense time
    /// instant in Event Mode (spec 2.3.5). The layer then deactivates all clocks.
    fn update_discrete_states(
        &mut self,
        _cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        Ok(DiscreteStatesUpdate::default())
    }

    /// Called by `fmi3ExitInitializationMode` after a final `evaluate`.
    fn exit_initialization_mode(&mut self, _cx: &mut Context<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances continuous-time behaviour from `cx.time` by `step_size`
    /// (spec 4.2.4). May activate output clocks.
    fn do_step(&mut self, cx: &mut Context<'_>, step_size: f64) -> Result<StepResult, ModelError>;

    /// The model's internal state as plain data: everything the model's future
    /// behaviour depends on beyond the table's variables (which the layer saves
    /// itself), of constant size, without scratch buffers. The layer copies it for
    /// `fmi3GetFMUState` and serialises it (MessagePack inside the layer's
    /// versioned, checksummed envelope, see [`crate::core::snapshot`]) for
    /// `fmi3SerializeFMUState` (spec 2.2.7).
    type State: serde::Serialize + serde::de::DeserializeOwned + Clone + std::fmt::Debug + 'static;

    /// A copy of the model's state.
    fn get_state(&self) -> Self::State;

    /// Restores a state from [`FmuModel::get_state`] (possibly of another instance
    /// of the same FMU, after a serialise/de-serialise round trip). Validate what
    /// the type does not guarantee; on error the instance goes to the error state.
    fn set_state(&mut self, state: &Self::State) -> Result<(), ModelError>;

    /// Optional HTML page for the FMU's `documentation/index.html`.
    fn documentation_html() -> Option<String> {
        None
    }
}

/// Implemented by [`crate::describe_fmu!`]: gives the layer the validated table of the
/// model type, built once per process (immutable).
pub trait Exported: FmuModel {
    /// The validated table, or why it is invalid (built on first use).
    fn info() -> Result<&'static ModelInfo, &'static TableError>;

    /// Frees the table built by [`Exported::info`] (the library's unload,
    /// [`crate::unload`]); the next `info()` builds it again.
    ///
    /// # Safety
    /// No reference returned by `info()` may be used after this call.
    unsafe fn free_info();
}
