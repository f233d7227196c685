//! The companion `ShipMotion` FMU: the 6-DOF motion of a point on a ship, from a sea state
//! ([`cablerobot_core::sea`]) or from prescribed sinusoids (the paper's heave by default).
//!
//! Its outputs carry the names of the robot's rotator inputs (`rotator.north`, ...,
//! `rotator.yaw_acc`), so every connection in a system structure is name to same name. It has
//! no inputs: the motion is a function of time and the parameters, evaluated exactly (pose,
//! Euler rates and accelerations are analytic derivatives of the same sum) at each
//! communication point. `ship.mode` picks the source:
//!
//! - 0: irregular waves from the sea state `sea.*` through the RAOs `rao.*`
//!   (defaults: sea state 4, Hs 1.9 m, Tp 8.8 s, JONSWAP 3.3, waves 40 deg off the starboard
//!   bow, a supply vessel's RAOs);
//! - 1: the paper's heave, `down = 1 m sin(0.5 pi t)`, nothing else;
//! - 2: one sinusoid per axis, `sine.<axis>.offset + sine.<axis>.amplitude
//!   sin(sine.<axis>.omega t + sine.<axis>.phase)` (defaults: the paper's heave).
//!
//! `ship.point.x|y|z` place the tracked point (the rotator) in ship axes relative to the ship's
//! reference point; roll and pitch then move it in all three axes.

//!
//! The parameters are the core's parts with their own rows, the sea state
//! ([`cablerobot_core::sea::SeaConfig`]), the RAOs, the receiver and the landing task
//! ([`cablerobot_core::transfer`]), and the model's own (`params`); the variable table is built
//! from them (`table`); the FMU state holds the parameters and the time (`saved`).
use super::model::{Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo};
use super::rows::{Row, Tables};
use super::variables::Value;
use cablerobot_core::control::TargetSample;
use cablerobot_core::deck::DeckMotion;
use cablerobot_core::rotator::RotatorMotion;
use cablerobot_core::sea::{self, Dof};
use cablerobot_core::transfer::{set_point, Transfer};
use std::sync::Arc;

mod params;
mod saved;
mod table;
#[cfg(test)]
mod tests;

use params::ShipParams;
use table::{tables, ShipSlot};

pub use params::Mode;
pub use table::MODEL_IDENTIFIER;

/// One instance of the ship-motion model.
#[derive(Debug, Clone)]
pub struct ShipMotionFmu {
    /// The variable tables, shared by the instances (taken at instantiation).
    tables: Arc<Tables<ShipSlot>>,
    params: ShipParams,
    /// Start time from `fmi2SetupExperiment`.
    start_time: f64,
    /// Current time (the last communication point reached).
    time: f64,
    /// The motion, built at `fmi2ExitInitializationMode` (or provisionally for getters in
    /// initialization mode, then dropped when a parameter changes).
    motion: Option<sea::ShipMotion>,
    /// True after `fmi2ExitInitializationMode`.
    initialized: bool,
    /// The motion at the last sampled time: a host reads all 18 outputs of one instant, and
    /// each read would otherwise sum every wave component again.
    last_sample: Option<(f64, RotatorMotion)>,
    /// Standard deviations of heave, roll and pitch (spectral integrals, costly): computed once
    /// per motion.
    stats: Option<[f64; 3]>,
    /// The ship-to-ship set point, built with the motion when `receiver.enabled`.
    transfer: Option<Transfer>,
    /// The set point at the last sampled time.
    last_target: Option<(f64, TargetSample)>,
    /// The receiving deck at the last sampled time.
    last_deck: Option<(f64, DeckMotion)>,
}

impl ShipMotionFmu {
    fn fresh(tables: Arc<Tables<ShipSlot>>) -> Self {
        Self {
            tables,
            params: ShipParams::default(),
            start_time: 0.0,
            time: 0.0,
            motion: None,
            initialized: false,
            last_sample: None,
            stats: None,
            transfer: None,
            last_target: None,
            last_deck: None,
        }
    }

    /// The motion, built from the parameters when needed.
    fn motion(&mut self) -> Result<&sea::ShipMotion, ModelError> {
        if self.motion.is_none() {
            self.set_motion(self.params.motion()?);
        }
        Ok(self.motion.as_ref().expect("set above"))
    }

    /// A parameter changed: drop a provisional motion.
    fn invalidate(&mut self) {
        if !self.initialized {
            self.motion = None;
            self.last_sample = None;
            self.stats = None;
            self.transfer = None;
            self.last_target = None;
            self.last_deck = None;
        }
    }

    fn set_motion(&mut self, motion: sea::ShipMotion) {
        self.motion = Some(motion);
        self.last_sample = None;
        self.stats = None;
        self.transfer = None;
        self.last_target = None;
        self.last_deck = None;
    }

    /// The task (`receiver.enabled`), built from the parameters when needed, its planner
    /// advanced to the current time: it has observed the deck up to now, nothing after.
    fn task(&mut self) -> Result<Option<&Transfer>, ModelError> {
        if self.transfer.is_none() && self.params.receiver_enabled {
            let motion = self.motion()?.clone();
            self.transfer = self.params.transfer(&motion)?;
        }
        let t = self.time;
        if let Some(task) = self.transfer.as_mut() {
            task.advance(t);
        }
        Ok(self.transfer.as_ref())
    }

    /// The robot's set point at the current time: the transfer's, or the paper's at rest.
    fn target(&mut self) -> Result<TargetSample, ModelError> {
        let t = self.time;
        if let Some((at, s)) = self.last_target {
            if at == t {
                return Ok(s);
            }
        }
        let s = set_point(self.task()?, t).ok_or(ModelError::NonFiniteMotion(t))?;
        self.last_target = Some((t, s));
        Ok(s)
    }

    /// The receiving deck in A at the current time: the transfer's, zeros without one.
    fn deck(&mut self) -> Result<DeckMotion, ModelError> {
        let t = self.time;
        if let Some((at, d)) = self.last_deck {
            if at == t {
                return Ok(d);
            }
        }
        let d = match self.task()? {
            Some(task) => task.deck(t),
            None => DeckMotion {
                t0: t,
                pose: [0.0; 6],
                rate: [0.0; 6],
                acc: [0.0; 6],
            },
        };
        if !d.is_finite() {
            return Err(ModelError::NonFiniteMotion(t));
        }
        self.last_deck = Some((t, d));
        Ok(d)
    }

    /// Standard deviation of heave, roll or pitch, from the spectrum.
    fn std(&mut self, dof: Dof) -> Result<f64, ModelError> {
        if self.stats.is_none() {
            let m = self.motion()?;
            let s = [Dof::Heave, Dof::Roll, Dof::Pitch].map(|d| m.variance(d).sqrt());
            self.stats = Some(s);
        }
        let s = self.stats.expect("set above");
        Ok(match dof {
            Dof::Heave => s[0],
            Dof::Roll => s[1],
            Dof::Pitch => s[2],
        })
    }

    /// The motion at the current time, checked finite.
    fn sample(&mut self) -> Result<RotatorMotion, ModelError> {
        let t = self.time;
        if let Some((at, m)) = self.last_sample {
            if at == t {
                return Ok(m);
            }
        }
        let m = self.motion()?.at(t);
        if m.is_finite() {
            self.last_sample = Some((t, m));
            Ok(m)
        } else {
            Err(ModelError::NonFiniteMotion(t))
        }
    }

    /// The parameter rows of `tables`, in table order.
    fn params(tables: &Tables<ShipSlot>) -> impl Iterator<Item = &Row<ShipParams>> {
        tables.slots.iter().filter_map(|s| match s {
            ShipSlot::Param(row) => Some(row),
            _ => None,
        })
    }
}

impl Model for ShipMotionFmu {
    fn info() -> Arc<ModelInfo> {
        Arc::clone(&tables().info)
    }

    fn instantiate(_ctx: &InstanceContext) -> Result<Self, ModelError> {
        Ok(Self::fresh(tables()))
    }

    fn model_info(&self) -> &ModelInfo {
        &self.tables.info
    }

    fn get_value(&mut self, vr: u32) -> Result<Value, ModelError> {
        Ok(match self.tables.slot(vr)? {
            ShipSlot::Param(row) => row.get(&self.params),
            &ShipSlot::Motion(k) => {
                let m = self.sample()?;
                let v = m.fields()[k / 3];
                Value::Real(v[k % 3])
            }
            ShipSlot::Elevation => {
                let t = self.time;
                Value::Real(self.motion()?.wave_elevation(t))
            }
            &ShipSlot::Std(dof) => Value::Real(self.std(dof)?),
            &ShipSlot::Target(k) => {
                let s = self.target()?;
                Value::Real([s.x, s.v, s.a][k / 12][k % 12])
            }
            &ShipSlot::Deck(k) => {
                let d = self.deck()?;
                Value::Real(d.input(k))
            }
            ShipSlot::GaveUp => Value::Boolean(self.task()?.is_some_and(|t| t.gave_up().is_some())),
        })
    }

    fn set_value(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        let t = &*self.tables;
        match t.slot(vr)? {
            ShipSlot::Param(row) => t.set_row(vr, row, &mut self.params, value)?,
            ShipSlot::Motion(_)
            | ShipSlot::Elevation
            | ShipSlot::Std(_)
            | ShipSlot::Target(_)
            | ShipSlot::Deck(_)
            | ShipSlot::GaveUp => return Err(t.not_settable(vr)),
        }
        self.invalidate();
        Ok(())
    }

    fn enter_initialization(
        &mut self,
        experiment: &Experiment,
        _log: &mut dyn MessageSink,
    ) -> Result<(), ModelError> {
        self.start_time = experiment.start_time;
        self.time = experiment.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn MessageSink) -> Result<(), ModelError> {
        let motion = self.params.motion()?;
        let first = motion.at(self.start_time);
        if !first.is_finite() {
            return Err(ModelError::NonFiniteMotion(self.start_time));
        }
        let transfer = self.params.transfer(&motion)?;
        self.set_motion(motion);
        self.transfer = transfer;
        self.time = self.start_time;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn MessageSink) -> Result<(), ModelError> {
        if !self.initialized {
            return Err(ModelError::NotInitialized);
        }
        let end = t + h;
        let m = self.motion()?.at(end);
        if !m.is_finite() {
            return Err(ModelError::NonFiniteMotion(end));
        }
        self.time = end;
        if let Some(task) = self.transfer.as_mut() {
            task.advance(end);
        }
        Ok(())
    }

    fn terminate(&mut self, _log: &mut dyn MessageSink) {}

    fn reset(&mut self, _log: &mut dyn MessageSink) {
        *self = Self::fresh(Arc::clone(&self.tables));
    }

    fn save_state(&self) -> Vec<u8> {
        self.save()
    }

    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        self.restore(payload)
    }
}
