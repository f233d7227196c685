//! The robot's rotator and target inputs: the rotator's motion at a communication point (its
//! rates and accelerations per `rotator.derivatives`, from the inputs, the input derivatives
//! or the pose history), the first step's binding, and the targets.

use super::CableRobot;
use crate::fmi::model::{Category, MessageSink, ModelError};
use cablerobot_core::control::TargetSample;
use cablerobot_core::deck::DeckMotion;
use cablerobot_core::plant::kinematics::Vector12;
use cablerobot_core::rotator::estimator::{
    estimate_auto, estimate_window, DerivativeSource, History,
};
use cablerobot_core::rotator::RotatorMotion;
use cablerobot_core::sim::Targets;
use nalgebra::Vector3;

impl CableRobot {
    /// The rotator's motion at communication point `t` from the inputs, per `rotator.derivatives`,
    /// and the pose history including this point.
    pub(super) fn rotator_at(&self, t: f64) -> (RotatorMotion, History) {
        let mut history = self.history;
        Self::advance(&mut history, &self.rotator_in, self.settings.window, t);
        (self.rotator_motion(&history), history)
    }

    /// Adds the pose inputs at `t` to `history` and drops the points older than the window; the
    /// automatic window (< 0) keeps all the history holds, to see how the inputs change.
    pub(super) fn advance(history: &mut History, rotator_in: &[f64], window: f64, t: f64) {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&rotator_in[..6]);
        history.push(t, pose);
        if window >= 0.0 {
            history.keep_since(t - window * (1.0 + 1e-9));
        }
    }

    /// The rotator's motion at the newest point of `history`: the pose inputs, their rates and
    /// accelerations per `rotator.derivatives`.
    pub(super) fn rotator_motion(&self, history: &History) -> RotatorMotion {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&self.rotator_in[..6]);
        let mode = DerivativeSource::from_i32(self.settings.derivatives);
        let source = |j: usize| match mode {
            DerivativeSource::Auto => {
                if self.rotator_set[6 + j] || self.rotator_set[12 + j] {
                    DerivativeSource::Inputs
                } else if self.input_der_set[j] {
                    DerivativeSource::InputDerivatives
                } else {
                    DerivativeSource::History
                }
            }
            m => m,
        };
        // the estimate from the history only when an axis takes it
        let (est_v, est_a) = if (0..6).any(|j| source(j) == DerivativeSource::History) {
            if self.settings.window < 0.0 {
                estimate_auto(history)
            } else {
                estimate_window(history.points(), self.settings.window)
            }
        } else {
            ([0.0; 6], [0.0; 6])
        };
        let mut rate = [0.0; 6];
        let mut acc = [0.0; 6];
        for j in 0..6 {
            (rate[j], acc[j]) = match source(j) {
                DerivativeSource::Inputs => (self.rotator_in[6 + j], self.rotator_in[12 + j]),
                DerivativeSource::InputDerivatives => (self.input_der[j], self.input_der[6 + j]),
                DerivativeSource::History | DerivativeSource::Auto => (est_v[j], est_a[j]),
            };
        }
        let v3 = |a: &[f64; 6], o: usize| Vector3::new(a[o], a[o + 1], a[o + 2]);
        RotatorMotion {
            position: v3(&pose, 0),
            attitude: v3(&pose, 3),
            velocity: v3(&rate, 0),
            attitude_rate: v3(&rate, 3),
            acceleration: v3(&acc, 0),
            attitude_acc: v3(&acc, 3),
        }
    }

    /// Starts the simulation again at `t` on the rotator motion given for this first step, B
    /// and C at their `initial.*` poses in A, at rest relative to it or moving with the targets'
    /// rates given for the step ([`CableRobot::build_sim`]), and says so.
    pub(super) fn bind_to_first_step(
        &mut self,
        t: f64,
        log: &mut dyn MessageSink,
    ) -> Result<(), ModelError> {
        self.history = History::default();
        self.start_time = t;
        let sim = self.build_sim()?;
        let moving = self.starts_moving();
        let (rot, history) = self.rotator_at(t);
        self.history = history;
        self.outputs = Some(*sim.outputs());
        self.sim = Some(sim);
        let p = &rot.position;
        let a = &rot.attitude;
        log.message(
            Category::Events,
            &format!(
                "no rotator input was set in initialization mode: the initial state binds to the \
                 rotator motion of the first step at t = {t} s (rotator.north|east|down = \
                 {:.6}|{:.6}|{:.6} m, roll|pitch|yaw = {:.6}|{:.6}|{:.6} rad), B and C at their \
                 initial.* poses, {}",
                p.x,
                p.y,
                p.z,
                a.x,
                a.y,
                a.z,
                if moving {
                    "moving with the targets' rates relative to A"
                } else {
                    "at rest relative to A"
                }
            ),
        );
        Ok(())
    }

    pub(super) fn targets_at(&self, t: f64) -> Targets {
        let v = |o: usize| Vector12::from_column_slice(&self.targets_in[o..o + 12]);
        Targets {
            t0: t,
            sample: TargetSample {
                x: v(0),
                v: v(12),
                a: v(24),
            },
        }
    }

    /// Whether B and C start moving with the targets' rates (`target.*.v_*`): any of them given
    /// for the start is not zero (a rate that is not finite counts, and is refused by name).
    pub(super) fn starts_moving(&self) -> bool {
        self.targets_in[12..24].iter().any(|v| *v != 0.0)
    }

    /// The deck at communication point `t` from the inputs `deck.*`, when `deck.connected`.
    pub(super) fn deck_at(&self, t: f64) -> Option<DeckMotion> {
        self.params
            .deck
            .connected
            .then(|| DeckMotion::from_inputs(t, &self.deck_in))
    }
}
