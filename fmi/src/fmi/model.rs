//! The safe interface between the FMI glue (the FMI-generic [`super::instance`]) and a model.
//!
//! A model is a Rust type implementing [`Model`]. The glue owns everything FMI-generic: the
//! call-sequence state machine, pointer checks, value-reference lookup in the model's
//! [`VariableTable`], the causality/variability rules of `fmi2Set*`, NaN and range refusal,
//! communication-point bookkeeping, the FMU-state envelope (version, GUID, checksum) and the
//! FMI logger. The model only sees typed, already-checked calls.
//!
//! One shared library serves every model in [`super::registry`]: `fmi2Instantiate` picks the
//! model whose GUID it is given.

use super::variables::{Kind, Value, VariableTable};
use std::sync::Arc;

/// Why a model refused a call, with the values involved. The glue turns it into a status and
/// a logger message only at the C boundary: `fmi2Discard` when [`ModelError::is_discard`],
/// `fmi2Error` otherwise.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// No variable has this value reference.
    #[error("unknown value reference {0}")]
    UnknownReference(u32),
    /// The variable is of another type than the call's.
    #[error("{name} is a {}, not a {}", .actual.name(), .wanted.name())]
    WrongType {
        /// The variable.
        name: String,
        /// The call's type.
        wanted: Kind,
        /// The variable's type.
        actual: Kind,
    },
    /// The variable is not writable (an output or a calculated parameter).
    #[error("{0} cannot be set")]
    NotSettable(String),
    /// `fmi2SetRealInputDerivatives` on a variable that takes none.
    #[error("the model does not use input derivatives of {0}")]
    NoInputDerivatives(String),
    /// `fmi2SetRealInputDerivatives` of an order other than 1 or 2.
    #[error(
        "the model does not use derivatives of order {order} of {name} (it uses orders 1 and 2)"
    )]
    DerivativeOrder {
        /// The variable.
        name: String,
        /// The order given.
        order: u32,
    },
    /// A model refused the call or its step failed, in its own words. `discard` says whether
    /// the model is intact and the host may go on (`fmi2Discard`: a geometry breakdown, a
    /// capsized vessel) or the call is an `fmi2Error`. Each model decides this for its own
    /// errors (see [`ModelError::refused`] and [`ModelError::discarded`]); the glue only reads it.
    #[error("{message}")]
    Model {
        /// What the model says, naming the value involved.
        message: String,
        /// Whether the step is discarded rather than refused.
        discard: bool,
    },
    /// An integer parameter picks no known option.
    #[error("parameters refused: invalid {name} = {value}: {options}")]
    Option {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: i32,
        /// The valid values.
        options: &'static str,
    },
    /// `fmi2DoStep` before initialization ended.
    #[error("fmi2DoStep before initialization")]
    NotInitialized,
    /// A prescribed motion is not finite at this time (s).
    #[error("the ship motion at t = {0} s is not finite")]
    NonFiniteMotion(f64),
    /// A serialized FMU state could not be read.
    #[error("{0}")]
    State(#[from] super::state::StateError),
}

impl ModelError {
    /// A refusal (`fmi2Error`) with the model's message.
    pub fn refused(message: impl std::fmt::Display) -> Self {
        ModelError::Model {
            message: message.to_string(),
            discard: false,
        }
    }

    /// A discarded step (`fmi2Discard`): the model is intact and the host may go on.
    pub fn discarded(message: impl std::fmt::Display) -> Self {
        ModelError::Model {
            message: message.to_string(),
            discard: true,
        }
    }

    /// Whether the model is intact and the host may go on (`fmi2Discard`): read outputs,
    /// restore a saved state, reset or terminate. Otherwise the call is an `fmi2Error`.
    pub fn is_discard(&self) -> bool {
        matches!(self, ModelError::Model { discard: true, .. })
    }
}

/// Message categories of the FMI logger (the standard ones plus `logDebug`). All are listed in
/// `LogCategories` of the modelDescription and filtered by `fmi2SetDebugLogging`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Category {
    /// Lifecycle events: instantiation, initialization, termination, reset.
    Events,
    /// Warnings (`logStatusWarning`).
    Warning,
    /// Discarded steps (`logStatusDiscard`).
    Discard,
    /// Refused calls (`logStatusError`).
    Error,
    /// Fatal errors (`logStatusFatal`).
    Fatal,
    /// Verbose diagnostics (`logDebug`).
    Debug,
}

impl Category {
    /// Every category, in XML order.
    pub const ALL: [Category; 6] = [
        Category::Events,
        Category::Warning,
        Category::Discard,
        Category::Error,
        Category::Fatal,
        Category::Debug,
    ];

    /// The category name as listed in the XML.
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::Debug => "logDebug",
        }
    }

    /// Its description in the XML.
    pub fn description(self) -> &'static str {
        match self {
            Category::Events => {
                "Lifecycle events: instantiation, initialization, reset, termination"
            }
            Category::Warning => {
                "Warnings: the call succeeded with a problem (e.g. the step log failed)"
            }
            Category::Discard => {
                "Discarded steps: the step did not reach its end, the host may retry"
            }
            Category::Error => "Refused calls and failed steps, with the offending value",
            Category::Fatal => "Fatal errors: the instance is unusable",
            Category::Debug => "Verbose diagnostics",
        }
    }
}

/// Where a model sends messages for the FMI logger (the glue filters and forwards them).
pub trait MessageSink {
    /// Sends `text` under `category`.
    fn message(&mut self, category: Category, text: &str);
}

/// Collects messages into a vector (useful for unit tests of a model).
impl MessageSink for Vec<(Category, String)> {
    fn message(&mut self, category: Category, text: &str) {
        self.push((category, text.to_owned()));
    }
}

/// What a model is told at instantiation.
#[derive(Debug, Clone, PartialEq)]
pub struct InstanceContext {
    /// The host's `instanceName`.
    pub instance_name: String,
    /// The resource directory as a local path, when the host gave one.
    pub resource_dir: Option<std::path::PathBuf>,
    /// Wall-clock Unix time (ns) at instantiation.
    pub instantiated_at_ns: u64,
}

/// The experiment given by `fmi2SetupExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s), when defined.
    pub stop_time: Option<f64>,
    /// Relative tolerance, when defined (unused by fixed-step models).
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// A model behind the FMI glue.
///
/// Value references passed to the getters and setters are always in the model's table and of
/// the right type; values are finite and within the declared `min`/`max`; setters are called
/// only when the FMI rules allow it. A refused call must leave the model unchanged.
pub trait Model: Send {
    /// The description: names, GUID, variable table. Built once and shared by all instances
    /// (dropped when the library is unloaded: [`crate::fmi::unload`]).
    fn info() -> Arc<ModelInfo>
    where
        Self: Sized;

    /// A new instance with every variable at its start value.
    fn instantiate(ctx: &InstanceContext) -> Result<Self, ModelError>
    where
        Self: Sized;

    /// The same description as [`Model::info`], through the trait object: the one the
    /// instance holds.
    fn model_info(&self) -> &ModelInfo;

    /// Reads variable `vr`: the one dispatch of a model's getters.
    fn get_value(&mut self, vr: u32) -> Result<Value, ModelError>;

    /// Writes variable `vr`: the one dispatch of a model's setters.
    fn set_value(&mut self, vr: u32, value: Value) -> Result<(), ModelError>;

    /// Reads a Real variable.
    fn get_real(&mut self, vr: u32) -> Result<f64, ModelError> {
        match self.get_value(vr)? {
            Value::Real(x) => Ok(x),
            other => Err(self.wrong_type(vr, Kind::Real, &other)),
        }
    }
    /// Reads the Real variables `vrs` into `out` (the glue checked that each is a Real): one
    /// by one here; a model may read them in one pass.
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), ModelError> {
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.get_real(vr)?;
        }
        Ok(())
    }
    /// Reads an Integer variable.
    fn get_integer(&mut self, vr: u32) -> Result<i32, ModelError> {
        match self.get_value(vr)? {
            Value::Integer(i) => Ok(i),
            other => Err(self.wrong_type(vr, Kind::Integer, &other)),
        }
    }
    /// Reads a Boolean variable.
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ModelError> {
        match self.get_value(vr)? {
            Value::Boolean(b) => Ok(b),
            other => Err(self.wrong_type(vr, Kind::Boolean, &other)),
        }
    }
    /// Reads a String variable.
    fn get_string(&mut self, vr: u32) -> Result<String, ModelError> {
        match self.get_value(vr)? {
            Value::String(s) => Ok(s),
            other => Err(self.wrong_type(vr, Kind::String, &other)),
        }
    }

    /// Writes a Real variable.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.set_value(vr, Value::Real(value))
    }
    /// Writes an Integer variable.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        self.set_value(vr, Value::Integer(value))
    }
    /// Writes a Boolean variable.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        self.set_value(vr, Value::Boolean(value))
    }
    /// Writes a String variable.
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError> {
        self.set_value(vr, Value::String(value.to_owned()))
    }

    /// The error of a `wanted`-typed call on variable `vr`, whose value `got` is of another type.
    fn wrong_type(&self, vr: u32, wanted: Kind, got: &Value) -> ModelError {
        ModelError::WrongType {
            name: self.model_info().table.name(vr),
            wanted,
            actual: got.var_type(),
        }
    }

    /// `fmi2SetRealInputDerivatives`: the `order`-th (1 or 2) time derivative of a Real input
    /// at the current communication point. The default refuses.
    fn set_input_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        let _ = (order, value);
        Err(ModelError::NoInputDerivatives(
            self.model_info().table.name(vr),
        ))
    }

    /// `fmi2EnterInitializationMode`, after `fmi2SetupExperiment`.
    fn enter_initialization(
        &mut self,
        experiment: &Experiment,
        log: &mut dyn MessageSink,
    ) -> Result<(), ModelError>;

    /// `fmi2ExitInitializationMode`: parameters are fixed from now on.
    fn exit_initialization(&mut self, log: &mut dyn MessageSink) -> Result<(), ModelError>;

    /// `fmi2DoStep` from `t` to `t + h` (already checked: `t` is where the last step ended,
    /// `h > 0`, within the stop time). On `Err` the model must be unchanged.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn MessageSink) -> Result<(), ModelError>;

    /// True when the last successful `do_step` completed with a problem the host must see in
    /// its status (`fmi2Warning`), not only in the log.
    fn step_warned(&self) -> bool {
        false
    }

    /// `fmi2Terminate`: finish files and logs. Getters still work afterwards.
    fn terminate(&mut self, log: &mut dyn MessageSink);

    /// `fmi2Reset`: back to the freshly instantiated model, every variable at its start value.
    fn reset(&mut self, log: &mut dyn MessageSink);

    /// Everything that evolves or was set (parameters, inputs, state), as a pointer-free byte
    /// payload. The glue wraps it with version, GUID and checksum.
    fn save_state(&self) -> Vec<u8>;

    /// Restores a payload written by [`Model::save_state`] of the same model. On `Err` the model
    /// must be unchanged.
    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError>;

    /// Called for every message the glue sends to the FMI logger (after filtering), so that a
    /// model can copy it into its own log. `time` is the simulation time (s).
    fn on_message(&mut self, time: f64, category: Category, text: &str) {
        let _ = (time, category, text);
    }
}

/// Static, shared description of a model.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (the .so and .fmu base name).
    pub model_identifier: &'static str,
    /// `description` of the FMU.
    pub description: &'static str,
    /// The variable table: the single source of value references, XML and docs.
    pub table: VariableTable,
    /// The GUID, a hash of the table (see [`VariableTable::guid`]).
    pub guid: String,
    /// DefaultExperiment: start, stop, step (s).
    pub default_experiment: (f64, f64, f64),
    /// DefaultExperiment `tolerance` (relative), [`DEFAULT_TOLERANCE`] unless a model sets
    /// its own.
    pub default_tolerance: f64,
    /// `canInterpolateInputs` (and input derivatives of order 1 and 2).
    pub can_interpolate_inputs: bool,
    /// The model's own sections of `documentation/index.html` (HTML, between the heading and
    /// the variable tables).
    pub documentation: &'static str,
    /// The OSP variable groups, when the model has any.
    pub osp: Option<super::osp::Osp>,
}

/// The relative tolerance a host is offered in DefaultExperiment (fixed-step models ignore
/// the tolerance of fmi2SetupExperiment).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

impl ModelInfo {
    /// A description whose GUID is computed from its table.
    pub fn new(
        model_identifier: &'static str,
        description: &'static str,
        table: VariableTable,
        default_experiment: (f64, f64, f64),
        can_interpolate_inputs: bool,
    ) -> Self {
        let guid = table.guid(model_identifier);
        Self {
            model_identifier,
            description,
            table,
            guid,
            default_experiment,
            default_tolerance: DEFAULT_TOLERANCE,
            can_interpolate_inputs,
            documentation: "",
            osp: None,
        }
    }

    /// The OSP model description (`<modelName>_OspModelDescription.xml`), when the model has
    /// OSP variable groups.
    pub fn osp_description(&self) -> Option<String> {
        self.osp
            .as_ref()
            .map(|o| super::osp::osp_model_description(&self.table, o))
    }

    /// With these OSP variable groups.
    pub fn with_osp(mut self, osp: super::osp::Osp) -> Self {
        self.osp = Some(osp);
        self
    }

    /// With these sections of `documentation/index.html` (HTML).
    pub fn with_documentation(mut self, html: &'static str) -> Self {
        self.documentation = html;
        self
    }
}
