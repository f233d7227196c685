//! The FMU state of an [`Instance`]: `fmi2GetFMUstate`, `fmi2SetFMUstate` and
//! `fmi2DeSerializeFMUstate`. The glue's part (phase, times, experiment) is sealed with the
//! model's payload (fmi/src/fmi/state.rs); a blob is checked whole before anything changes.

use super::{Call, Instance, Phase, SavedState, Status};
use crate::fmi::model::Experiment;
use crate::fmi::state::{self, Reader, Writer};

impl Instance {
    fn glue_bytes(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.u32(self.phase.code() as u32);
        w.f64(self.time);
        w.f64(self.last_successful_time);
        w.f64(self.experiment.start_time);
        w.bool(self.experiment.stop_time.is_some());
        w.f64(self.experiment.stop_time.unwrap_or(0.0));
        w.bool(self.experiment.tolerance.is_some());
        w.f64(self.experiment.tolerance.unwrap_or(0.0));
        w.into_bytes()
    }

    /// fmi2GetFMUstate: the sealed state.
    pub fn get_state(&mut self) -> Result<SavedState, Status> {
        self.check_phase(Call::GetFmuState)?;
        let bytes = state::seal(
            &self.info.guid,
            &self.glue_bytes(),
            &self.model.save_state(),
        );
        Ok(SavedState { bytes })
    }

    /// Checks a blob fully (envelope and model payload) without touching this instance.
    fn check_blob(&mut self, func: &str, bytes: &[u8]) -> Result<(), Status> {
        let (glue, payload) = match state::open(bytes, &self.info.guid) {
            Ok(x) => x,
            Err(e) => return Err(self.refuse(func, &e.to_string())),
        };
        if let Err(e) = parse_glue(glue) {
            return Err(self.refuse(func, &e));
        }
        let mut probe = self.probe_model()?;
        if let Err(e) = probe.restore_state(payload) {
            return Err(self.refuse(func, &e.to_string()));
        }
        Ok(())
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, s: &SavedState) -> Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(st) = self.check_phase(Call::SetFmuState) {
            return st;
        }
        let (glue, payload) = match state::open(&s.bytes, &self.info.guid) {
            Ok(x) => x,
            Err(e) => return self.refuse(F, &e.to_string()),
        };
        let g = match parse_glue(glue) {
            Ok(g) => g,
            Err(e) => return self.refuse(F, &e),
        };
        if let Err(e) = self.model.restore_state(payload) {
            return self.refuse(F, &e.to_string());
        }
        (
            self.phase,
            self.time,
            self.last_successful_time,
            self.experiment,
        ) = g;
        Status::Ok
    }

    /// fmi2DeSerializeFMUstate: a checked copy of the blob.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<SavedState, Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.check_phase(Call::DeSerializeFmuState)?;
        self.check_blob(F, bytes)?;
        Ok(SavedState {
            bytes: bytes.to_vec(),
        })
    }
}

type Glue = (Phase, f64, f64, Experiment);

fn parse_glue(glue: &[u8]) -> Result<Glue, String> {
    let mut r = Reader::new(glue);
    let e = |e: state::StateError| e.to_string();
    let code = r.u32().map_err(e)?;
    let phase = Phase::from_code(code as u8)
        .filter(|_| code <= u8::MAX as u32)
        .ok_or_else(|| format!("serialized FMU state holds an unknown phase {code}"))?;
    let time = r.f64().map_err(e)?;
    let last = r.f64().map_err(e)?;
    let start = r.f64().map_err(e)?;
    let has_stop = r.bool().map_err(e)?;
    let stop = r.f64().map_err(e)?;
    let has_tol = r.bool().map_err(e)?;
    let tol = r.f64().map_err(e)?;
    r.finish().map_err(e)?;
    if !(time.is_finite() && last.is_finite() && start.is_finite()) {
        return Err("serialized FMU state holds a non-finite time".into());
    }
    Ok((
        phase,
        time,
        last,
        Experiment {
            start_time: start,
            stop_time: has_stop.then_some(stop),
            tolerance: has_tol.then_some(tol),
        },
    ))
}
