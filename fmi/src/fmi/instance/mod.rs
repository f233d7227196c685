//! One FMU instance behind the C ABI, in safe Rust: the FMI 2.0 Co-Simulation call-sequence
//! state machine, the checks every call gets (value references, types, causality/variability
//! rules, NaN, ranges, communication points), the FMU-state envelope and the FMI logger.
//!
//! `ffi` converts pointers to slices and strings and calls the methods here; each method
//! returns the [`Status`] that goes back to the host and sends a logger message for every
//! refusal.
//!
//! Here: the call-sequence state machine, the logger, set-up, initialization, stepping and
//! the status calls. `values`: the get and set calls and the input derivatives. `saved`: the
//! FMU state.

use super::model::{Category, Experiment, InstanceContext, Model, ModelError, ModelInfo};
use super::registry::ModelEntry;
use std::ffi::CString;
use std::sync::Arc;

mod calls;
mod saved;
mod values;

pub use calls::Call;

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// fmi2OK.
    Ok = 0,
    /// fmi2Warning.
    Warning = 1,
    /// fmi2Discard.
    Discard = 2,
    /// fmi2Error.
    Error = 3,
    /// fmi2Fatal.
    Fatal = 4,
    /// fmi2Pending.
    Pending = 5,
}

/// The states of the FMI 2.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// The last fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A call returned fmi2Error.
    Error,
    /// A panic was caught: only fmi2FreeInstance is possible.
    Fatal,
}

impl Phase {
    fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepComplete => "StepComplete",
            Phase::StepFailed => "StepFailed",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
        }
    }
    fn code(self) -> u8 {
        self as u8
    }
    fn from_code(c: u8) -> Option<Self> {
        Some(match c {
            0 => Phase::Instantiated,
            1 => Phase::InitializationMode,
            2 => Phase::StepComplete,
            3 => Phase::StepFailed,
            4 => Phase::Terminated,
            5 => Phase::Error,
            _ => return None,
        })
    }
}

use Phase::*;

/// Where the instance's messages go (the host's fmi2CallbackLogger, wrapped by `ffi`).
pub trait HostLogger: Send {
    /// Sends one message.
    fn log(&self, instance_name: &str, status: Status, category: &str, message: &str);
}

/// Tolerance on `currentCommunicationPoint` (s) around the time the last step ended.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// A serialized FMU state held in memory (`fmi2FMUstate` points to one).
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    /// The sealed blob.
    pub bytes: Vec<u8>,
}

/// fmi2StatusKind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// fmi2DoStepStatus.
    DoStep,
    /// fmi2PendingStatus.
    Pending,
    /// fmi2LastSuccessfulTime.
    LastSuccessfulTime,
    /// fmi2Terminated.
    Terminated,
}

impl StatusKind {
    /// From the C enum value.
    pub fn from_i32(k: i32) -> Option<Self> {
        Some(match k {
            0 => Self::DoStep,
            1 => Self::Pending,
            2 => Self::LastSuccessfulTime,
            3 => Self::Terminated,
            _ => return None,
        })
    }
}

/// Parses an FMI resource location (`file:///dir`, `file:/dir`, `file://localhost/dir`,
/// percent-encoded) into a local path.
pub fn resource_path(uri: &str) -> Result<std::path::PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| {
            uri.strip_prefix("file:/")
                .filter(|r| !r.starts_with('/'))
                .map(|r| format!("/{r}"))
        })
        .ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = rest
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location {uri:?} has a bad escape at {i}"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let s = String::from_utf8(out)
        .map_err(|_| format!("resource location {uri:?} is not UTF-8 once decoded"))?;
    Ok(std::path::PathBuf::from(s))
}

/// One FMU instance.
pub struct Instance {
    name: String,
    logger: Option<Box<dyn HostLogger>>,
    logging_on: bool,
    enabled: [bool; Category::ALL.len()],
    phase: Phase,
    model: Box<dyn Model>,
    entry: ModelEntry,
    ctx: InstanceContext,
    /// The model's description (the model's tables hold the same).
    info: Arc<ModelInfo>,
    experiment: Experiment,
    time: f64,
    last_successful_time: f64,
    /// Strings handed out by the last fmi2GetString, valid until the next call.
    strings: Vec<CString>,
    /// A warning was sent during the current call (see [`Instance::begin_call`]).
    warned: bool,
    /// Inputs whose derivatives were ignored with a warning: (value reference, order too
    /// high); each is reported once.
    ignored_derivatives: std::collections::BTreeSet<(u32, bool)>,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("phase", &self.phase)
            .field("time", &self.time)
            .finish()
    }
}

/// Why fmi2Instantiate refused, with the values. The C boundary logs it (logStatusError) and
/// returns NULL.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InstantiateError {
    /// Model Exchange or an unknown type was asked for.
    #[error("fmi2Instantiate: fmuType = {0} ({name}) is not supported; this FMU is Co-Simulation only (fmi2CoSimulation = 1)", name = if *.0 == 0 { "fmi2ModelExchange" } else { "unknown" })]
    FmuType(i32),
    /// The instance name is empty.
    #[error("fmi2Instantiate: instanceName is empty")]
    EmptyName,
    /// No registered model has this GUID.
    #[error("fmi2Instantiate: GUID {guid:?} matches no model of this FMU (known: {known})")]
    UnknownGuid {
        /// The GUID given.
        guid: String,
        /// The models served, as "identifier GUID", comma-separated.
        known: String,
    },
    /// The model refused to instantiate.
    #[error("fmi2Instantiate: {0}")]
    Model(ModelError),
}

impl Instance {
    /// fmi2Instantiate after the pointer checks: picks the model by GUID.
    pub fn new(
        name: &str,
        fmu_type: i32,
        guid: &str,
        resource_location: Option<&str>,
        logger: Option<Box<dyn HostLogger>>,
        logging_on: bool,
    ) -> Result<Self, (InstantiateError, Option<Box<dyn HostLogger>>)> {
        let fail = |e: InstantiateError, logger| Err((e, logger));
        if fmu_type != 1 {
            return fail(InstantiateError::FmuType(fmu_type), logger);
        }
        if name.is_empty() {
            return fail(InstantiateError::EmptyName, logger);
        }
        let Some(entry) = super::registry::find_by_guid(guid) else {
            let known: Vec<String> = super::registry::registry()
                .iter()
                .map(|e| format!("{} {}", (e.info)().model_identifier, (e.info)().guid))
                .collect();
            let known = known.join(", ");
            let guid = guid.to_owned();
            return fail(InstantiateError::UnknownGuid { guid, known }, logger);
        };
        let mut warnings = Vec::new();
        let resource_dir = match resource_location {
            None | Some("") => None,
            Some(uri) => match resource_path(uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    warnings.push(format!("{e}; resources are ignored"));
                    None
                }
            },
        };
        let ctx = InstanceContext {
            instance_name: name.to_owned(),
            resource_dir,
            instantiated_at_ns: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos() as u64)
                .unwrap_or(0),
        };
        let model = match (entry.create)(&ctx) {
            Ok(m) => m,
            Err(e) => return fail(InstantiateError::Model(e), logger),
        };
        let info = (entry.info)();
        let mut inst = Self {
            name: name.to_owned(),
            logger,
            logging_on,
            enabled: [true; Category::ALL.len()],
            phase: Instantiated,
            model,
            entry,
            ctx,
            info,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            strings: Vec::new(),
            warned: false,
            ignored_derivatives: Default::default(),
        };
        for w in warnings {
            inst.emit(Category::Warning, &w);
        }
        let msg = format!(
            "instantiated {} {} as {:?}",
            inst.info.model_identifier, inst.info.guid, inst.name
        );
        inst.emit(Category::Events, &msg);
        Ok(inst)
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The model's description.
    pub fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn enabled(&self, c: Category) -> bool {
        let i = Category::ALL.iter().position(|&k| k == c).unwrap_or(0);
        match c {
            // Problems are always reported unless the host switched their category off.
            Category::Warning | Category::Discard | Category::Error | Category::Fatal => {
                !self.logging_on || self.enabled[i]
            }
            _ => self.logging_on && self.enabled[i],
        }
    }

    /// Starts one C call: no warning sent yet.
    #[inline]
    pub fn begin_call(&mut self) {
        self.warned = false;
    }

    /// The status a C call returns: fmi2OK becomes fmi2Warning when the call sent a warning
    /// (whoever sent it: the glue, the model, the step log); other statuses stand.
    #[inline]
    pub fn end_call(&mut self, s: Status) -> Status {
        if s == Status::Ok && self.warned {
            Status::Warning
        } else {
            s
        }
    }

    /// Sends a message to the host logger (when its category is enabled) and to the model.
    /// A warning marks the current call (its fmi2OK becomes fmi2Warning) even when the host
    /// filtered the category out.
    pub fn emit(&mut self, c: Category, text: &str) {
        if c == Category::Warning {
            self.warned = true;
        }
        if !self.enabled(c) {
            return;
        }
        let status = match c {
            Category::Warning => Status::Warning,
            Category::Discard => Status::Discard,
            Category::Error => Status::Error,
            Category::Fatal => Status::Fatal,
            _ => Status::Ok,
        };
        if let Some(l) = &self.logger {
            l.log(&self.name, status, c.name(), text);
        }
        self.model.on_message(self.time, c, text);
    }

    fn emit_all(&mut self, msgs: Vec<(Category, String)>) {
        for (c, m) in msgs {
            self.emit(c, &m);
        }
    }

    /// Refuses a call: logs it and moves to the Error phase.
    fn refuse(&mut self, func: &str, msg: &str) -> Status {
        self.emit(Category::Error, &format!("{func}: {msg}"));
        if self.phase != Fatal {
            self.phase = Error;
        }
        Status::Error
    }

    /// Marks the instance as poisoned after a caught panic.
    pub fn poison(&mut self, func: &str, what: &str) {
        self.phase = Fatal;
        let msg = format!("{func}: internal error (panic: {what}); the instance is unusable");
        if let Some(l) = &self.logger {
            l.log(&self.name, Status::Fatal, Category::Fatal.name(), &msg);
        }
    }

    fn model_result(&mut self, func: &str, r: Result<(), ModelError>) -> Status {
        match r {
            Ok(()) => Status::Ok,
            Err(e) if e.is_discard() => {
                self.emit(Category::Discard, &format!("{func}: {e}"));
                Status::Discard
            }
            Err(e) => self.refuse(func, &e.to_string()),
        }
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: &str = "fmi2SetDebugLogging";
        if let Err(s) = self.check_phase(Call::SetDebugLogging) {
            return s;
        }
        let mut enabled = [categories.is_empty(); Category::ALL.len()];
        let mut unknown = Vec::new();
        for c in categories {
            match Category::ALL.iter().position(|k| k.name() == *c) {
                Some(i) => enabled[i] = true,
                None if *c == "logAll" => enabled = [true; Category::ALL.len()],
                None => unknown.push(format!("{c:?}")),
            }
        }
        if !unknown.is_empty() {
            // Harmless: the known categories are applied, the unknown ones ignored. Sent
            // under the filter in force when the call came.
            let names: Vec<&str> = Category::ALL.iter().map(|k| k.name()).collect();
            self.emit(
                Category::Warning,
                &format!(
                    "{F}: unknown log category {} ignored (known: {}, logAll)",
                    unknown.join(", "),
                    names.join(", ")
                ),
            );
        }
        self.logging_on = on;
        self.enabled = enabled;
        Status::Ok
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.check_phase(Call::SetupExperiment) {
            return s;
        }
        if !start.is_finite() {
            return self.refuse(F, &format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.refuse(
                    F,
                    &format!("stopTime = {stop} must be finite and not before startTime = {start}"),
                );
            }
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return self.refuse(F, &format!("tolerance = {t} must be finite and positive"));
            }
        }
        self.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> Status {
        const F: &str = "fmi2EnterInitializationMode";
        if let Err(s) = self.check_phase(Call::EnterInitializationMode) {
            return s;
        }
        let mut msgs = Vec::new();
        let exp = self.experiment;
        let r = self.model.enter_initialization(&exp, &mut msgs);
        self.emit_all(msgs);
        if r.is_ok() {
            self.phase = InitializationMode;
            self.time = exp.start_time;
            self.last_successful_time = exp.start_time;
        }
        self.model_result(F, r)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.check_phase(Call::ExitInitializationMode) {
            return s;
        }
        let mut msgs = Vec::new();
        let r = self.model.exit_initialization(&mut msgs);
        self.emit_all(msgs);
        if r.is_ok() {
            self.phase = StepComplete;
            self.emit(
                Category::Events,
                &format!("initialized at t = {} s", self.time),
            );
        }
        self.model_result(F, r)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check_phase(Call::Terminate) {
            return s;
        }
        let mut msgs = Vec::new();
        self.model.terminate(&mut msgs);
        self.emit_all(msgs);
        self.phase = Terminated;
        self.emit(
            Category::Events,
            &format!("terminated at t = {} s", self.time),
        );
        Status::Ok
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check_phase(Call::Reset) {
            return s;
        }
        let mut msgs = Vec::new();
        self.model.reset(&mut msgs);
        self.emit_all(msgs);
        self.ignored_derivatives.clear();
        self.phase = Instantiated;
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.emit(
            Category::Events,
            "reset: every variable is at its start value",
        );
        Status::Ok
    }

    /// fmi2FreeInstance: finishes the model (its Drop closes logs).
    pub fn free(self) {
        drop(self);
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.check_phase(Call::DoStep) {
            return s;
        }
        if !t.is_finite() || (t - self.time).abs() > time_tolerance(self.time) {
            return self.refuse(
                F,
                &format!(
                    "currentCommunicationPoint = {t:.17} but the last step ended at {:.17}",
                    self.time
                ),
            );
        }
        if !(h.is_finite() && h > 0.0) {
            return self.refuse(
                F,
                &format!("communicationStepSize = {h} must be finite and positive"),
            );
        }
        if let Some(stop) = self.experiment.stop_time {
            if t + h > stop + time_tolerance(stop) {
                return self.refuse(
                    F,
                    &format!("step to t = {:.17} goes past stopTime = {stop:.17}", t + h),
                );
            }
        }
        let mut msgs = Vec::new();
        let r = self.model.do_step(t, h, &mut msgs);
        // a step the model flags (the end-effector's wrench not met) returns fmi2Warning
        let warned = r.is_ok() && self.model.step_warned();
        self.emit_all(msgs);
        match r {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                if warned {
                    Status::Warning
                } else {
                    Status::Ok
                }
            }
            Err(m) if m.is_discard() => {
                self.phase = StepFailed;
                self.emit(
                    Category::Discard,
                    &format!("{F}: step from t = {t} with h = {h} discarded: {m}"),
                );
                Status::Discard
            }
            Err(e) => self.refuse(F, &format!("step from t = {t} with h = {h} failed: {e}")),
        }
    }

    /// fmi2CancelStep: steps are synchronous, so there is never one to cancel.
    pub fn cancel_step(&mut self) -> Status {
        const F: &str = "fmi2CancelStep";
        if let Err(s) = self.check_phase(Call::CancelStep) {
            return s;
        }
        self.refuse(
            F,
            "not supported: fmi2DoStep is synchronous (canRunAsynchronuously = false)",
        )
    }

    /// fmi2GetRealStatus.
    pub fn real_status(&mut self, kind: i32) -> Result<f64, Status> {
        const F: &str = "fmi2GetRealStatus";
        self.check_phase(Call::GetRealStatus)?;
        match StatusKind::from_i32(kind) {
            Some(StatusKind::LastSuccessfulTime) => Ok(self.last_successful_time),
            Some(_) => Err(self.not_available(
                F,
                &format!("status kind {kind} has no Real value (fmi2LastSuccessfulTime = 2 has)"),
            )),
            None => Err(self.refuse(F, &format!("{kind} is not an fmi2StatusKind (0..3)"))),
        }
    }

    /// fmi2GetBooleanStatus.
    pub fn boolean_status(&mut self, kind: i32) -> Result<bool, Status> {
        const F: &str = "fmi2GetBooleanStatus";
        self.check_phase(Call::GetBooleanStatus)?;
        match StatusKind::from_i32(kind) {
            Some(StatusKind::Terminated) => Ok(false),
            Some(_) => Err(self.not_available(
                F,
                &format!("status kind {kind} has no Boolean value (fmi2Terminated = 3 has)"),
            )),
            None => Err(self.refuse(F, &format!("{kind} is not an fmi2StatusKind (0..3)"))),
        }
    }

    /// fmi2GetStatus, fmi2GetIntegerStatus and fmi2GetStringStatus: nothing is asynchronous,
    /// so no step is ever pending. FMI 2.0 (4.2.3): "If a status is required which cannot be
    /// retrieved by the slave it returns fmi2Discard".
    pub fn other_status(&mut self, call: Call, kind: i32) -> Status {
        if let Err(s) = self.check_phase(call) {
            return s;
        }
        let func = call.name();
        if StatusKind::from_i32(kind).is_none() {
            return self.refuse(func, &format!("{kind} is not an fmi2StatusKind (0..3)"));
        }
        self.not_available(func, &format!("status kind {kind} is not available: fmi2DoStep is synchronous, no step is pending"))
    }

    /// A fresh model of the same kind (for dry runs).
    fn probe_model(&mut self) -> Result<Box<dyn Model>, Status> {
        match (self.entry.create)(&self.ctx) {
            Ok(m) => Ok(m),
            Err(e) => Err(self.refuse("internal", &e.to_string())),
        }
    }

    /// A status the slave cannot give: fmi2Discard with a message, the instance unchanged.
    fn not_available(&mut self, func: &str, msg: &str) -> Status {
        self.emit(Category::Discard, &format!("{func}: {msg}"));
        Status::Discard
    }

    /// Logs a refused call for a reason found by `ffi` (e.g. a NULL pointer).
    pub fn refuse_call(&mut self, func: &str, msg: &str) -> Status {
        if self.phase == Fatal {
            return Status::Fatal;
        }
        self.refuse(func, msg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations_parse() {
        assert_eq!(
            resource_path("file:///tmp/a%20b/").unwrap(),
            std::path::PathBuf::from("/tmp/a b/")
        );
        assert_eq!(
            resource_path("file:/tmp/x").unwrap(),
            std::path::PathBuf::from("/tmp/x")
        );
        assert_eq!(
            resource_path("file://localhost/tmp/x").unwrap(),
            std::path::PathBuf::from("/tmp/x")
        );
        assert!(resource_path("http://x/y").is_err());
        assert!(resource_path("file:///a%zz").is_err());
    }
}
