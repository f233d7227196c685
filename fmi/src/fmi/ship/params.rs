//! ShipMotion's parameters: the core's parts ([`SeaConfig`], [`ShipResponse`], [`Receiver`],
//! [`Landing`], each with its own rows) and the model's own (the motion source, the tracked
//! point, the sinusoids, the receiver's switch), and what they make: the motion and the
//! ship-to-ship set point.

use crate::fmi::model::ModelError;
use cablerobot_core::rotator::{Sinusoid, SinusoidalMotion};
use cablerobot_core::sea::{self, SeaConfig, ShipResponse};
use cablerobot_core::table::{Choice, Part};
use cablerobot_core::transfer::{Landing, Receiver, Transfer, TransferError};
use nalgebra::Vector3;

/// `ship.mode`: where the motion comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// 0: irregular waves from the sea state through the RAOs.
    Waves = 0,
    /// 1: the paper's heave 1 m sin(0.5 pi t).
    PaperHeave = 1,
    /// 2: one sinusoid per axis from the `sine.*` parameters.
    Sinusoids = 2,
}

impl Choice for Mode {
    const ALL: &'static [Self] = &[Self::Waves, Self::PaperHeave, Self::Sinusoids];

    fn name(self) -> &'static str {
        match self {
            Self::Waves => "waves",
            Self::PaperHeave => "paper heave",
            Self::Sinusoids => "sinusoids",
        }
    }
}

/// Every parameter of the model, as set through FMI.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ShipParams {
    pub(super) mode: Mode,
    /// `sea.*`.
    pub(super) sea: SeaConfig,
    /// `rao.*`: the crane ship's RAOs, and the receiver's.
    pub(super) response: ShipResponse,
    pub(super) point: [f64; 3],
    /// Per axis (north, east, down, roll, pitch, yaw): amplitude, omega, phase, offset.
    pub(super) sine: [[f64; 4]; 6],
    /// A second ship alongside: the `target.*` outputs follow its deck.
    pub(super) receiver_enabled: bool,
    /// `receiver.*`: where it lies and its deck point.
    pub(super) receiver: Receiver,
    /// `landing.*`: the task.
    pub(super) landing: Landing,
}

impl Default for ShipParams {
    fn default() -> Self {
        let mut sine = [[0.0; 4]; 6];
        let paper = SinusoidalMotion::paper_heave();
        for (axis, s) in paper.axes.iter().enumerate() {
            if let Some(s) = s.first() {
                sine[axis] = [s.amplitude, s.omega, s.phase, paper.offset[axis]];
            }
        }
        Self {
            mode: Mode::Waves,
            sea: SeaConfig::default(),
            response: ShipResponse::supply_vessel(),
            point: [0.0; 3],
            sine,
            receiver_enabled: false,
            receiver: Receiver::default(),
            landing: Landing::default(),
        }
    }
}

/// The parts the core's rows reach.
macro_rules! parts {
    ($($t:ty => $field:ident),*) => {$(
        impl Part<$t> for ShipParams {
            fn part(&self) -> &$t {
                &self.$field
            }
            fn part_mut(&mut self) -> &mut $t {
                &mut self.$field
            }
        }
    )*};
}
parts!(SeaConfig => sea, ShipResponse => response, Receiver => receiver, Landing => landing);

impl ShipParams {
    /// The motion these parameters describe, or the error naming the refused value.
    pub(super) fn motion(&self) -> Result<sea::ShipMotion, ModelError> {
        let refused = |e: sea::SeaError| ModelError::refused(format!("parameters refused: {e}"));
        let motion = match self.mode {
            Mode::Waves => {
                sea::ShipMotion::new(&self.sea.sea_state(), &self.response).map_err(refused)?
            }
            Mode::PaperHeave => sea::ShipMotion::paper_heave(),
            Mode::Sinusoids => {
                let mut m = SinusoidalMotion::default();
                for (axis, [amplitude, omega, phase, offset]) in
                    self.sine.iter().copied().enumerate()
                {
                    m.offset[axis] = offset;
                    if amplitude != 0.0 {
                        m.axes[axis].push(Sinusoid {
                            amplitude,
                            omega,
                            phase,
                        });
                    }
                }
                sea::ShipMotion::sinusoidal(m).map_err(refused)?
            }
        };
        let [x, y, z] = self.point;
        motion.with_point(Vector3::new(x, y, z)).map_err(refused)
    }

    /// The ship-to-ship set point of `receiver.*` and `landing.*` for the crane ship's
    /// `motion` (`None` when `receiver.enabled` is off).
    pub(super) fn transfer(
        &self,
        motion: &sea::ShipMotion,
    ) -> Result<Option<Transfer>, ModelError> {
        if !self.receiver_enabled {
            return Ok(None);
        }
        if self.mode != Mode::Waves {
            return Err(ModelError::refused(format!(
                "parameters refused: receiver.enabled needs ship.mode = 0 (waves): the receiver sails in the same sea, ship.mode = {} ({})",
                self.mode.code(),
                self.mode.name()
            )));
        }
        Transfer::new(
            motion.clone(),
            &self.sea.sea_state(),
            &self.response,
            &self.receiver,
            self.landing,
        )
        .map(Some)
        .map_err(|e: TransferError| ModelError::refused(format!("parameters refused: {e}")))
    }
}
