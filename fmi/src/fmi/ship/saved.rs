//! ShipMotion's FMU state: its parameters (in table order), the start time, the time, whether
//! it is initialized and, for `landing.strategy` 1, the planner (its first and next sampling
//! instants and its decision). The motion is a pure function of the parameters, rebuilt on
//! restore, and so is what the planner observed: it is sampled again.

use super::ShipMotionFmu;
use crate::fmi::model::ModelError;
use crate::fmi::rows;
use crate::fmi::state::{Reader, StateError, Writer};
use cablerobot_core::transfer::{Decision, PlannerState};
use std::sync::Arc;

impl ShipMotionFmu {
    /// The state's payload.
    pub(super) fn save(&self) -> Vec<u8> {
        let mut w = Writer::new();
        rows::save(Self::params(&self.tables), &self.params, &mut w);
        w.f64(self.start_time);
        w.f64(self.time);
        w.bool(self.initialized);
        let planner = self.transfer.as_ref().and_then(|t| t.planner_state());
        w.bool(planner.is_some());
        if let Some(p) = planner {
            w.bool(p.first.is_some());
            w.u64(p.first.unwrap_or(0) as u64);
            w.u64(p.next as u64);
            let (code, time) = match p.decision {
                Decision::Pending => (0, 0.0),
                Decision::Descend(t) => (1, t),
                Decision::GaveUp(t) => (2, t),
            };
            w.i32(code);
            w.f64(time);
        }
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
        let planner = if r.bool()? {
            let started = r.bool()?;
            let first = r.u64()? as i64;
            let at = r.u64()? as i64;
            let (code, time) = (r.i32()?, r.f64()?);
            let decision = match code {
                0 => Decision::Pending,
                1 => Decision::Descend(time),
                2 => Decision::GaveUp(time),
                c => {
                    return Err(StateError::Invalid(format!(
                        "the landing planner's decision {c} is none of 0, 1, 2"
                    ))
                    .into())
                }
            };
            Some(PlannerState {
                first: started.then_some(first),
                next: at,
                decision,
            })
        } else {
            None
        };
        r.finish()?;
        if next.initialized {
            // The motion is a pure function of the parameters: rebuild it.
            let motion = next.params.motion()?;
            next.transfer = next.params.transfer(&motion)?;
            next.motion = Some(motion);
            match (next.transfer.as_mut(), planner) {
                (Some(t), Some(p)) if t.planner_state().is_some() => t.restore_planner(&p),
                (Some(t), None) if t.planner_state().is_none() => {}
                (None, None) => {}
                _ => {
                    return Err(StateError::Invalid(
                        "the landing planner does not match landing.strategy".into(),
                    )
                    .into())
                }
            }
        }
        *self = next;
        Ok(())
    }
}
