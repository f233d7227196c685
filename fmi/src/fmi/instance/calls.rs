//! The call sequence: each FMI function of the instance with the phases it may be called in,
//! one mask per function ([`Call::phases`]), checked in one place ([`Instance::check_phase`]).
//!
//! The masks follow the Co-Simulation state machine of FMI 2.0 (sec. 4.2.4) for the phases this
//! FMU has: its steps are synchronous (`canRunAsynchronuously = false`), so a step is never in
//! progress or cancelled, and a step that returns fmi2Discard leaves the instance in StepFailed.
//! Two entries differ from the standard's table on purpose, both harmless: fmi2CancelStep,
//! which the standard allows only while a step is in progress, is accepted wherever the FMU
//! state functions are and says that no step is pending; and fmi2SetDebugLogging and fmi2Reset
//! are accepted in every phase but Fatal.

use super::Instance;
use super::Phase::{self, *};
use super::Status;

/// An FMI function whose call the instance checks against its phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetDebugLogging.
    SetDebugLogging,
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2GetReal.
    GetReal,
    /// fmi2GetInteger.
    GetInteger,
    /// fmi2GetBoolean.
    GetBoolean,
    /// fmi2GetString.
    GetString,
    /// fmi2SetReal.
    SetReal,
    /// fmi2SetInteger.
    SetInteger,
    /// fmi2SetBoolean.
    SetBoolean,
    /// fmi2SetString.
    SetString,
    /// fmi2GetFMUstate.
    GetFmuState,
    /// fmi2SetFMUstate.
    SetFmuState,
    /// fmi2SerializedFMUstateSize.
    SerializedFmuStateSize,
    /// fmi2SerializeFMUstate.
    SerializeFmuState,
    /// fmi2DeSerializeFMUstate.
    DeSerializeFmuState,
    /// fmi2GetDirectionalDerivative.
    GetDirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetRealInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetRealOutputDerivatives,
    /// fmi2DoStep.
    DoStep,
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2GetStatus.
    GetStatus,
    /// fmi2GetRealStatus.
    GetRealStatus,
    /// fmi2GetIntegerStatus.
    GetIntegerStatus,
    /// fmi2GetBooleanStatus.
    GetBooleanStatus,
    /// fmi2GetStringStatus.
    GetStringStatus,
}

/// Every phase but Fatal.
const LIVE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// Where values can be read: once initialization has started.
const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// Where inputs and parameters can be set (each variable's causality and variability decide
/// further, per phase).
const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
/// Where a step's status can be asked.
const STEPPED: &[Phase] = &[StepComplete, StepFailed, Terminated, Error];

impl Call {
    /// Every call, for the tests and the docs.
    pub const ALL: [Call; 29] = [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeSerializeFmuState,
        Call::GetDirectionalDerivative,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];

    /// The C function's name, for messages.
    pub const fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The phases it may be called in (module doc).
    pub const fn phases(self) -> &'static [Phase] {
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[InitializationMode],
            Call::Terminate => &[StepComplete, StepFailed],
            Call::DoStep => &[StepComplete],
            Call::GetReal
            | Call::GetInteger
            | Call::GetBoolean
            | Call::GetString
            | Call::GetDirectionalDerivative => READABLE,
            Call::SetReal
            | Call::SetInteger
            | Call::SetBoolean
            | Call::SetString
            | Call::SetRealInputDerivatives => SETTABLE,
            Call::GetRealOutputDerivatives
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STEPPED,
            Call::SetDebugLogging
            | Call::Reset
            | Call::GetFmuState
            | Call::SetFmuState
            | Call::SerializedFmuStateSize
            | Call::SerializeFmuState
            | Call::DeSerializeFmuState
            | Call::CancelStep => LIVE,
        }
    }
}

impl Instance {
    /// Refuses `call` in a phase its mask ([`Call::phases`]) does not hold: "illegal call
    /// sequence" with the phase and the allowed ones (fmi2Error), or fmi2Fatal after a fatal
    /// error. The C ABI calls it itself for the state functions that only read a SavedState.
    pub fn check_phase(&mut self, call: Call) -> Result<(), Status> {
        let func = call.name();
        if self.phase == Fatal {
            self.emit(
                crate::fmi::model::Category::Fatal,
                &format!("{func}: the instance is unusable after a fatal error; only fmi2FreeInstance is possible"),
            );
            return Err(Status::Fatal);
        }
        let allowed = call.phases();
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            let names: Vec<&str> = allowed.iter().map(|p| p.name()).collect();
            Err(self.refuse(
                func,
                &format!(
                    "illegal call sequence: called in state {}, allowed in {}",
                    self.phase.name(),
                    names.join(", ")
                ),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::HostLogger;
    use crate::fmi::instance::SavedState;
    use crate::fmi::model::Model;
    use crate::fmi::robot::CableRobot;
    use std::sync::{Arc, Mutex};

    /// The messages an instance sends to its host.
    #[derive(Clone, Default)]
    struct Log(Arc<Mutex<Vec<String>>>);

    impl HostLogger for Log {
        fn log(&self, _: &str, _: Status, _: &str, message: &str) {
            self.0.lock().unwrap().push(message.to_string());
        }
    }

    /// A robot instance in `phase`, reached by real calls where a host can reach it (the
    /// failed step and the error are set on an initialized instance), its step log off.
    fn instance_in(phase: Phase, log: &Log) -> Instance {
        let info = CableRobot::info();
        let logger: Box<dyn HostLogger> = Box::new(log.clone());
        let Ok(mut i) = Instance::new("calls", 1, &info.guid, None, Some(logger), true) else {
            panic!("instantiate");
        };
        let off = info.table.vr("log.enabled");
        assert_eq!(i.set_boolean(&[off], &[false]), Status::Ok);
        if phase != Instantiated {
            assert_eq!(i.enter_initialization(), Status::Ok);
        }
        if !matches!(phase, Instantiated | InitializationMode) {
            assert_eq!(i.exit_initialization(), Status::Ok);
        }
        match phase {
            Terminated => assert_eq!(i.terminate(), Status::Ok),
            StepFailed | Error | Fatal => i.phase = phase,
            _ => {}
        }
        assert_eq!(i.phase, phase);
        log.0.lock().unwrap().clear();
        i
    }

    /// Calls the instance's entry point of `call` with harmless arguments.
    fn invoke(i: &mut Instance, call: Call, saved: &SavedStateFixture) -> Status {
        let t = &CableRobot::info().table;
        let real = [t.vr("rotator.down")];
        let int = [t.vr("solver.method")];
        let boolean = [t.vr("log.enabled")];
        let string = [t.vr("log.path")];
        let status = |r: Result<(), Status>| r.err().unwrap_or(Status::Ok);
        match call {
            Call::SetDebugLogging => i.set_debug_logging(true, &[]),
            Call::SetupExperiment => i.setup_experiment(None, 0.0, None),
            Call::EnterInitializationMode => i.enter_initialization(),
            Call::ExitInitializationMode => i.exit_initialization(),
            Call::Terminate => i.terminate(),
            Call::Reset => i.reset(),
            Call::GetReal => i.get_real(&real, &mut [0.0]),
            Call::GetInteger => i.get_integer(&int, &mut [0]),
            Call::GetBoolean => i.get_boolean(&boolean, &mut [false]),
            Call::GetString => status(i.get_string(&string).map(|_| ())),
            Call::SetReal => i.set_real(&real, &[0.0]),
            Call::SetInteger => i.set_integer(&int, &[0]),
            Call::SetBoolean => i.set_boolean(&boolean, &[false]),
            Call::SetString => i.set_string(&string, &[Some("calls.mcap")]),
            Call::GetFmuState => status(i.get_state().map(|_| ())),
            Call::SetFmuState => i.set_state(&saved.0),
            Call::SerializedFmuStateSize | Call::SerializeFmuState => status(i.check_phase(call)),
            Call::DeSerializeFmuState => status(i.deserialize_state(&saved.0.bytes).map(|_| ())),
            Call::GetDirectionalDerivative => i.get_directional_derivative(),
            Call::SetRealInputDerivatives => i.set_input_derivatives(&real, &[1], &[0.0]),
            Call::GetRealOutputDerivatives => i.get_output_derivatives(&real),
            Call::DoStep => i.do_step(0.0, 1e-3),
            Call::CancelStep => i.cancel_step(),
            Call::GetRealStatus => status(i.real_status(2).map(|_| ())),
            Call::GetBooleanStatus => status(i.boolean_status(3).map(|_| ())),
            Call::GetStatus | Call::GetIntegerStatus | Call::GetStringStatus => {
                i.other_status(call, 0)
            }
        }
    }

    /// A saved state of an instance in initialization mode (valid for set and deserialize).
    struct SavedStateFixture(SavedState);

    #[test]
    fn every_entry_point_refuses_exactly_the_phases_outside_its_mask() {
        let saved = {
            let log = Log::default();
            let mut i = instance_in(InitializationMode, &log);
            SavedStateFixture(i.get_state().expect("a state"))
        };
        let mut checked = 0;
        for call in Call::ALL {
            for &phase in LIVE {
                let log = Log::default();
                let mut i = instance_in(phase, &log);
                let status = invoke(&mut i, call, &saved);
                let messages = log.0.lock().unwrap().clone();
                let refused = messages
                    .iter()
                    .any(|m| m.starts_with(&format!("{}: illegal call sequence", call.name())));
                let allowed = call.phases().contains(&phase);
                assert_eq!(
                    refused,
                    !allowed,
                    "{} in {}: {status:?}, {messages:?}",
                    call.name(),
                    phase.name()
                );
                if refused {
                    assert_eq!(status, Status::Error, "{} in {}", call.name(), phase.name());
                }
                checked += 1;
            }
            // after a fatal error every call is fmi2Fatal, and says why
            let log = Log::default();
            let mut i = instance_in(Fatal, &log);
            assert_eq!(
                invoke(&mut i, call, &saved),
                Status::Fatal,
                "{}",
                call.name()
            );
        }
        assert_eq!(checked, 29 * 6);
    }

    #[test]
    fn the_masks_keep_the_standards_order_of_the_lifecycle() {
        // the FMI 2.0 Co-Simulation state machine's spine: set up and enter in Instantiated
        // only, leave initialization in InitializationMode only, step in StepComplete only,
        // terminate after a step (or a failed one), never read before initialization
        assert_eq!(Call::SetupExperiment.phases(), &[Instantiated]);
        assert_eq!(Call::EnterInitializationMode.phases(), &[Instantiated]);
        assert_eq!(Call::ExitInitializationMode.phases(), &[InitializationMode]);
        assert_eq!(Call::DoStep.phases(), &[StepComplete]);
        assert_eq!(Call::Terminate.phases(), &[StepComplete, StepFailed]);
        for call in [
            Call::GetReal,
            Call::GetInteger,
            Call::GetBoolean,
            Call::GetString,
        ] {
            assert!(!call.phases().contains(&Instantiated), "{}", call.name());
        }
        for call in [
            Call::SetReal,
            Call::SetInteger,
            Call::SetBoolean,
            Call::SetString,
        ] {
            assert!(!call.phases().contains(&Terminated), "{}", call.name());
            assert!(!call.phases().contains(&Error), "{}", call.name());
        }
        // no mask names Fatal, and the list of calls has each once
        for call in Call::ALL {
            assert!(!call.phases().contains(&Fatal));
            assert_eq!(Call::ALL.iter().filter(|c| **c == call).count(), 1);
        }
    }
}
