//! ShipMotion's FMU state: its parameters (in table order), the start time, the time and
//! whether it is initialized. The motion is a pure function of the parameters, rebuilt on
//! restore.

use super::ShipMotion;
use crate::fmi::model::ModelError;
use crate::fmi::rows;
use crate::fmi::state::{Reader, Writer};
use std::sync::Arc;

impl ShipMotion {
    /// The state's payload.
    pub(super) fn save(&self) -> Vec<u8> {
        let mut w = Writer::new();
        rows::save(Self::params(&self.tables), &self.params, &mut w);
        w.f64(self.start_time);
        w.f64(self.time);
        w.bool(self.initialized);
        w.into_bytes()
    }

    /// Restores what [`Self::save`] wrote; the instance is unchanged when `payload` is refused.
    pub(super) fn restore(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        // every real in the payload is finite (the glue refuses non-finite parameters)
        let mut r = Reader::finite_only(payload);
        let mut next = Self::fresh(Arc::clone(&self.tables));
        rows::restore(Self::params(&self.tables), &mut next.params, &mut r)?;
        next.start_time = r.f64()?;
        next.time = r.f64()?;
        next.initialized = r.bool()?;
        r.finish()?;
        if next.initialized {
            // The motion is a pure function of the parameters: rebuild it.
            let motion = next.params.motion()?;
            next.transfer = next.params.transfer(&motion)?;
            next.motion = Some(motion);
        }
        *self = next;
        Ok(())
    }
}
