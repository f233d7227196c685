//! The robot's FMU state: its parameters, inputs, pose history, simulation and outputs
//! (`codec`), in a fixed order; a blob is read whole into a fresh instance before it replaces
//! this one.

use super::codec::{read_outputs, write_outputs};
use super::table::RobotSlot;
use super::CableRobot;
use crate::fmi::model::ModelError;
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{Causality, Value};
use cablerobot_core::control::governor::GovernorState;
use cablerobot_core::control::setdown::{SetDownState, SETDOWN_WORDS};
use cablerobot_core::control::Command;
use cablerobot_core::deck::DeckMotion;
use cablerobot_core::plant::contact::{ContactMonitor, MONITOR_WORDS};
use cablerobot_core::plant::winch::DERIVED_WORDS;
use cablerobot_core::rotator::estimator::HISTORY_CAPACITY;
use cablerobot_core::sim::{LoopState, SimulationSnapshot, Targets};
use std::sync::Arc;

/// The longest closed-loop state record a blob may announce (words): far above any law's.
const LOOP_STATE_MAX_WORDS: usize = 4096;

impl CableRobot {
    /// The FMU state's payload: parameters, inputs, the simulation and its outputs.
    pub(super) fn save(&self) -> Vec<u8> {
        let mut w = Writer::new();
        self.write_params(&mut w);
        w.f64s(&self.rotator_in);
        w.bools(&self.rotator_set);
        w.f64s(&self.input_der);
        w.bools(&self.input_der_set);
        w.u32(self.history.points().len() as u32);
        for (t, p) in self.history.points() {
            w.f64(*t);
            w.f64s(p);
        }
        w.f64s(&self.targets_in);
        w.f64s(&self.deck_in);
        w.f64(self.start_time);
        match &self.sim {
            Some(sim) => {
                w.bool(true);
                let s = sim.snapshot();
                w.f64(s.time);
                w.f64(s.time_lo);
                // the closed loop's state, one record
                // (cablerobot_core::sim::LoopState::write_words: the plant, the law's memory, the
                // drives, the controller)
                let mut words = Vec::with_capacity(LoopState::words(s.state.memory.id()));
                s.state.write_words(&mut words);
                w.u32(words.len() as u32);
                w.f64s(&words);
                w.u64(s.next_sample);
                match s.held {
                    Some(h) => {
                        w.bool(true);
                        w.f64s(&h.encode());
                    }
                    None => w.bool(false),
                }
                w.f64(s.step_hint);
                // what the drives' start derived from the inputs then
                match &s.drive_derived {
                    Some(d) => {
                        w.bool(true);
                        w.f64s(d);
                    }
                    None => w.bool(false),
                }
                w.f64s(&s.governor.encode());
                // the contact monitor, and the deck sample the contact's outputs read
                w.f64s(&s.contact.words());
                match &s.deck {
                    Some(d) => {
                        w.bool(true);
                        w.f64(d.t0);
                        w.f64s(&d.pose);
                        w.f64s(&d.rate);
                        w.f64s(&d.acc);
                    }
                    None => w.bool(false),
                }
                // the set-down's mode, its start and the contacts lost
                w.f64s(&s.setdown.words());
            }
            None => w.bool(false),
        }
        match (&self.sim, &self.outputs) {
            (Some(_), Some(o)) => {
                w.bool(true);
                write_outputs(&mut w, o);
            }
            _ => w.bool(false),
        }
        w.u32(self.report.substeps);
        w.u32(self.report.slack_count);
        w.u32(self.report.saturated_count);
        w.bools(&self.report.slack);
        w.bools(&self.report.saturated);
        w.f64s(&[
            self.report.effector_residual.0,
            self.report.effector_residual.1,
        ]);
        w.bool(self.bind_at_first_step);
        w.into_bytes()
    }

    /// Replaces this instance by the one [`Self::save`] wrote, checked whole first.
    pub(super) fn restore(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        // every real of the robot's state is finite when saved (inputs and parameters are
        // checked when set, the simulation's state after each step)
        let mut r = Reader::finite_only(payload);
        let mut next = Self::fresh(&self.ctx, Arc::clone(&self.tables));
        next.read_params(&mut r)?;
        next.rotator_in = r.f64s()?;
        next.rotator_set = r.bools()?;
        next.input_der = r.f64s()?;
        next.input_der_set = r.bools()?;
        let n = r.u32()?;
        if n as usize > HISTORY_CAPACITY {
            return Err(ModelError::from(StateError::Invalid(format!(
                "pose history of {n} points (at most {HISTORY_CAPACITY})"
            ))));
        }
        for _ in 0..n {
            let t = r.f64()?;
            let p = r.f64s()?;
            next.history.push(t, p);
        }
        next.targets_in = r.f64s()?;
        next.deck_in = r.f64s()?;
        next.start_time = r.f64()?;
        let snap = if r.bool()? {
            let time = r.f64()?;
            let time_lo = r.f64()?;
            let invalid = |e: String| ModelError::from(StateError::Invalid(e));
            let law = next.params.control.law;
            // the record's length is read before its parts are checked: a state of another law
            // is refused by its memory's word count (LoopState::read_words)
            let words = r.u32()? as usize;
            if words > LOOP_STATE_MAX_WORDS {
                return Err(invalid(format!(
                    "closed-loop state of {words} words (at most {LOOP_STATE_MAX_WORDS})"
                )));
            }
            let words = (0..words)
                .map(|_| r.f64())
                .collect::<Result<Vec<f64>, _>>()?;
            let (state, rest) = LoopState::read_words(&words, law).map_err(invalid)?;
            if !rest.is_empty() {
                return Err(invalid(format!(
                    "closed-loop state of {} words; control law {} ({}) keeps {}",
                    words.len(),
                    law.code(),
                    law.name(),
                    LoopState::words(law)
                )));
            }
            let next_sample = r.u64()?;
            let held = if r.bool()? {
                Some(Command::decode(&r.f64s()?).map_err(invalid)?)
            } else {
                None
            };
            let step_hint = r.f64()?;
            let drive_derived = if r.bool()? {
                Some(r.f64s::<DERIVED_WORDS>()?)
            } else {
                None
            };
            let governor = GovernorState::decode(&r.f64s()?).map_err(invalid)?;
            let contact =
                ContactMonitor::from_words(&r.f64s::<MONITOR_WORDS>()?).map_err(invalid)?;
            let deck = if r.bool()? {
                Some(DeckMotion {
                    t0: r.f64()?,
                    pose: r.f64s()?,
                    rate: r.f64s()?,
                    acc: r.f64s()?,
                })
            } else {
                None
            };
            let setdown = SetDownState::from_words(&r.f64s::<SETDOWN_WORDS>()?).map_err(invalid)?;
            Some(SimulationSnapshot {
                time,
                time_lo,
                state,
                next_sample,
                held,
                step_hint,
                drive_derived,
                governor,
                contact,
                deck,
                setdown,
            })
        } else {
            None
        };
        let outputs = if r.bool()? {
            Some(read_outputs(&mut r)?)
        } else {
            None
        };
        next.report.substeps = r.u32()?;
        next.report.slack_count = r.u32()?;
        next.report.saturated_count = r.u32()?;
        next.report.slack = r.bools()?;
        next.report.saturated = r.bools()?;
        let [ef, em] = r.f64s()?;
        next.report.effector_residual = (ef, em);
        next.bind_at_first_step = r.bool()?;
        r.finish()?;
        if let Some(snap) = snap {
            let mut out = outputs.ok_or_else(|| {
                ModelError::from(StateError::Invalid("simulation without outputs".into()))
            })?;
            out.slack_count = next.report.slack_count;
            out.saturated_count = next.report.saturated_count;
            let mut sim = next.build_sim()?;
            // the set point behind the outputs is the one the law tracked (governed, if the
            // governor runs)
            sim.restore_tracking(
                &snap,
                &out.rotator,
                &Targets {
                    t0: snap.time,
                    sample: out.target,
                },
            )
            .map_err(|e| ModelError::refused(format!("serialized FMU state refused: {e}")))?;
            // the cables', winches' and contact's outputs are those of the restored state
            out.drive = sim.outputs().drive;
            let o = sim.outputs();
            (out.governor_active, out.governor_reason) = (o.governor_active, o.governor_reason);
            (out.governor_offset, out.governor_offset_rate) =
                (o.governor_offset, o.governor_offset_rate);
            out.contact = sim.outputs().contact;
            next.sim = Some(sim);
            next.outputs = Some(out);
        }
        // Keep the open step log (and its warnings) and the live view of this instance.
        next.logger = self.logger.take();
        next.live = self.live.take();
        next.live_address_warned = self.live_address_warned;
        next.settings.live_port_bound = self.settings.live_port_bound;
        next.pending_warnings = std::mem::take(&mut self.pending_warnings);
        // `next` replaces `self`; the old value's Drop has no logger left to finish.
        *self = next;
        Ok(())
    }

    /// Writes the parameter values in table order.
    fn write_params(&self, w: &mut Writer) {
        for slot in &self.tables.slots {
            let v = match *slot {
                RobotSlot::Param(i) => self.tables.param(i).get(&self.params),
                // a setting the model reports (log.live_port_bound) is no parameter
                RobotSlot::Setting(row)
                    if row.causality == cablerobot_core::table::Causality::Parameter =>
                {
                    row.get(&self.settings)
                }
                RobotSlot::Setting(_)
                | RobotSlot::Rotator(_)
                | RobotSlot::Target(_)
                | RobotSlot::Deck(_)
                | RobotSlot::Out(_) => continue,
            };
            w.value(&v);
        }
    }

    /// Reads the parameter values written by [`Self::write_params`].
    fn read_params(&mut self, r: &mut Reader<'_>) -> Result<(), ModelError> {
        let tables = Arc::clone(&self.tables);
        for v in tables.info.table.variables() {
            if v.causality != Causality::Parameter {
                continue;
            }
            let value = r.value(v.var_type)?;
            // an enumeration's code outside its range names nothing (the glue's setters refuse
            // it; a forged blob must not slip it past them)
            if let Value::Integer(i) = value {
                let x = f64::from(i);
                if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                    return Err(ModelError::from(StateError::Invalid(format!(
                        "{} = {i} is outside its range [{}, {}]",
                        v.name,
                        v.min.unwrap_or(f64::NEG_INFINITY),
                        v.max.unwrap_or(f64::INFINITY)
                    ))));
                }
            }
            self.write_value(v.vr, value)?;
        }
        Ok(())
    }
}
