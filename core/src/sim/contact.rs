//! The load's contact with the receiving deck in the closed loop (`contact.model` = 1, module
//! [`crate::plant::contact`]): its wrench in the plant's rates at every stage, the monitor at
//! the end of each accepted step, and its outputs.
//!
//! The contact acts only with `contact.model` = 1 and a deck sample set
//! ([`Simulation::set_deck`]); otherwise nothing here runs and the results are those of the
//! robot without it, bit for bit.
//!
//! For the controller (a set-down mode), two views:
//! - [`Simulation::contact`]: the monitor at the current time (`contact.state`, the impact
//!   speed, the re-hits, the slip), moved once per accepted step;
//! - [`Simulation::contact_at`]: the contact in any loop state at any stage time (each corner's
//!   depth, normal force and slip, the wrench on C; [`ContactEval::touching`] whether any corner
//!   touches), what a law evaluated at a stage sees.
//!
//! With the contact on, the set point enters the law aimed by the box ([`Simulation::command`]
//! calls [`Simulation::aim_box`]): the end-effector's set point is the point of the box's
//! bottom below C's origin, not C's origin, so C's origin is aimed at x_c - R(Psi_c) b, with
//! b = (0, 0, `contact.box.offset_z` + `contact.box.half_z`) in C (the bottom's depth below C's
//! origin along C's z; the box's lateral offset is the load's own and is not aimed away) and R
//! at the set point's attitude, with the rate and acceleration of that offset. A task's set point on the deck then brings the
//! box's bottom onto the deck, not C's origin into it. The outputs' `control.error` stays the
//! error from the set point given (as with the spreader's lean).
//!
//! The set-down mode ([`crate::control::setdown`]) is moved here at the end of each call.

use super::{Ideal, Simulation, StepReport};
use crate::control::setdown::{SetDown, SetDownState};
use crate::control::{TargetSample, Targets, TensionAllocation};
use crate::euler::{euler_rate_matrix, euler_rate_matrix_dot, rotation_zyx};
use crate::params::ParamError;
use crate::plant::contact::{
    ContactEval, ContactMonitor, ContactState, DeckPlane, StickPoints, CORNERS,
};
use crate::plant::kinematics::{structure_matrix, Configuration};
use crate::plant::winch::Drives;
use crate::plant::{PlantState, RelativeState, StateVector};
use crate::rotator::{RotatorFrame, RotatorTrajectory};
use crate::sim::LoopState;
use nalgebra::Vector3;

/// The height above the deck plane (m) up to which the task's set point counts as aiming the
/// box at the deck, for a bounce before the first seating (module doc): the last 0.1 m of a
/// lowering, a few times the tracking error at the touch.
pub const BOUNCE_AIM: f64 = 0.1;

/// The contact's outputs (`contact.*`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactOutputs {
    /// `contact.corner[i].force`: each bottom corner's normal force (N).
    pub corner_force: [f64; CORNERS],
    /// `contact.force.north|east|down`: the load's force on the deck, in N (N): the opposite
    /// of the deck's force on C, the sum over the corners.
    pub force: Vector3<f64>,
    /// The monitor (`contact.state`, `contact.impact_speed`, `contact.rehits`,
    /// `contact.slip`).
    pub monitor: ContactMonitor,
}

impl Simulation {
    /// The deck's plane in N at time `t` with the rotator's frame `frame`, when the contact is
    /// on and a deck is connected.
    #[inline(always)]
    fn contact_deck(&self, frame: &RotatorFrame, t: f64) -> Option<DeckPlane> {
        if !self.params.contact.enabled() {
            return None;
        }
        self.deck
            .as_ref()
            .map(|d| DeckPlane::from_motion(d, frame, t))
    }

    /// The contact of the box with the deck in the plant's state `y` at time `t` with the
    /// rotator's frame `frame` (a stage's): None when `contact.model` = 0 or no deck is
    /// connected. What a law evaluated at that stage sees of the contact
    /// ([`ContactEval::touching`]); the friction is that of the stick points at the current
    /// time.
    #[inline]
    pub fn contact_at(&self, y: &PlantState, frame: &RotatorFrame, t: f64) -> Option<ContactEval> {
        let deck = self.contact_deck(frame, t)?;
        Some(
            self.params
                .contact
                .evaluate(&y.effector_motion(), &deck, &self.contact.stick),
        )
    }

    /// Adds the contact's force and moment on C to the plant's derivative `dx` at `y` (a
    /// stage's state, at time `t` with the rotator's frame `frame`), the corners tied to the
    /// stick points `stick` of the step's start; nothing without contact.
    #[inline(always)]
    pub(super) fn add_contact(
        &self,
        dx: &mut StateVector,
        y: &PlantState,
        frame: &RotatorFrame,
        t: f64,
        stick: &StickPoints,
    ) {
        let Some(deck) = self.contact_deck(frame, t) else {
            return;
        };
        let c = y.effector_motion();
        let e = self.params.contact.evaluate(&c, &deck, stick);
        if e.touching() {
            self.plant.add_effector_wrench(&c, dx, &e.force, &e.moment);
        }
    }

    /// The contact monitor at the current time ([`ContactMonitor`]: `contact.state`, the
    /// impact speed, the re-hits, the slip after seating).
    pub fn contact(&self) -> &ContactMonitor {
        &self.contact
    }

    /// Moves `monitor` over an accepted step of `dt` that ended in the plant's state `y` at
    /// time `t` with the rotator's frame `frame` (nothing without contact).
    #[inline]
    pub(super) fn monitor_step(
        &self,
        monitor: &mut ContactMonitor,
        y: &PlantState,
        frame: &RotatorFrame,
        t: f64,
        dt: f64,
    ) {
        let Some(deck) = self.contact_deck(frame, t) else {
            return;
        };
        let cfg = &self.params.contact;
        let e = cfg.evaluate(&y.effector_motion(), &deck, &monitor.stick);
        monitor.update(&e, cfg, dt);
    }

    /// The contact's outputs at the current state and time with the rotator's frame `frame`.
    pub(super) fn contact_outputs(&self, frame: &RotatorFrame) -> ContactOutputs {
        let mut out = ContactOutputs {
            monitor: self.contact,
            ..ContactOutputs::default()
        };
        if let Some(e) = self.contact_at(&self.state.plant, frame, self.time) {
            for (f, c) in out.corner_force.iter_mut().zip(&e.corners) {
                *f = c.normal;
            }
            out.force = -e.force;
        }
        out
    }
}

impl Simulation {
    /// The set point aimed by the box (module doc): C's origin moved so that the box's bottom
    /// centre is where the set point puts C's origin.
    #[inline]
    pub(super) fn aim_box(&self, target: &mut TargetSample) {
        let b = Vector3::new(0.0, 0.0, self.params.contact.bottom_centre().z);
        let psi = Vector3::new(target.x[9], target.x[10], target.x[11]);
        let psi_dot = Vector3::new(target.v[9], target.v[10], target.v[11]);
        let psi_ddot = Vector3::new(target.a[9], target.a[10], target.a[11]);
        let r = rotation_zyx(&psi);
        // body rates w = P psi_dot, w_dot = P psi_ddot + P_dot psi_dot; d(R b)/dt = R (w x b)
        let w = euler_rate_matrix(&psi) * psi_dot;
        let w_dot =
            euler_rate_matrix(&psi) * psi_ddot + euler_rate_matrix_dot(&psi, &psi_dot) * psi_dot;
        let p = r * b;
        let v = r * w.cross(&b);
        let a = r * (w_dot.cross(&b) + w.cross(&w.cross(&b)));
        for i in 0..3 {
            target.x[6 + i] -= p[i];
            target.v[6 + i] -= v[i];
            target.a[6 + i] -= a[i];
        }
    }

    /// With the load set down, the set point that stops the vertical tracking (C's z, its rate
    /// and acceleration the state's own, 0) and the set-down of an evaluation at time `t`; None
    /// while the law tracks.
    #[inline]
    pub(super) fn set_down_at(
        &self,
        target: &mut TargetSample,
        rel: &RelativeState,
        t: f64,
    ) -> Option<SetDown> {
        if !self.setdown.engaged() {
            return None;
        }
        target.x[8] = rel.x[8];
        target.v[8] = rel.x_dot[8];
        target.a[8] = 0.0;
        let weight = self.setdown.weight(t, self.params.control.setdown.ramp);
        let margin = self.params.control.setdown.margin;
        let tension = self.hold_tension();
        Some(SetDown {
            weight,
            tension,
            floor: tension - margin + 0.5 * weight * margin,
        })
    }

    /// The hold-down tension T_h (N): the lowest tension the allocation keeps plus
    /// `control.setdown_margin` ([`crate::control::setdown`]).
    pub fn hold_tension(&self) -> f64 {
        let lo = match self.controller.allocation {
            TensionAllocation::Feasible(a) => a.bounds().0,
            TensionAllocation::Exact => self.limits.0,
        };
        lo + self.params.control.setdown.margin
    }

    /// Refuses a hold-down force at the initial state that carries the whole load
    /// (`control.setdown_margin` too high).
    pub(super) fn check_hold_down(&self) -> Result<(), ParamError> {
        let p = &self.params;
        let config = Configuration::from_coordinates(&p.initial);
        let Ok(j) = structure_matrix(&p.geometry, &config) else {
            // the geometry's own check refuses it
            return Ok(());
        };
        let up = -j.lower.row(2).sum();
        let tension = self.hold_tension();
        let weight = p.effector.mass * p.gravity;
        if up > 0.0 && tension * up >= weight {
            return Err(ParamError::HoldDownTooHigh {
                value: p.control.setdown.margin,
                max: p.control.setdown.margin + (weight / up - tension),
                tension,
                hold: tension * up,
                weight,
            });
        }
        Ok(())
    }

    /// The set-down's state ([`crate::control::setdown`]).
    pub fn setdown(&self) -> &SetDownState {
        &self.setdown
    }

    /// Whether the task's set point (`targets` at the current time, before the box's aim and
    /// the governor) puts the box's bottom at most [`BOUNCE_AIM`] above the deck plane.
    fn aims_at_deck(&self, targets: &Targets) -> bool {
        let Some(deck) = self.deck.as_ref() else {
            return false;
        };
        let x = targets.at(self.time).x;
        deck.frame_at(self.time)
            .height_of(&Vector3::new(x[6], x[7], x[8]))
            <= BOUNCE_AIM
    }

    /// Moves the set-down's mode at the end of a call from the contact monitor; when it
    /// changes, the outputs at the end are evaluated anew in the new mode (with the call's
    /// report `report`), as a restore of this state evaluates them. Should that evaluation
    /// fail, the mode is left as it was (the next call fails where the geometry does).
    pub(super) fn update_setdown<R: RotatorTrajectory>(
        &mut self,
        rotator: &R,
        targets: &Targets,
        report: &StepReport,
    ) {
        let mut next_state = self.setdown;
        // a bounce before the box was first seated keeps it set down while the task's set point
        // aims it at the deck: the ramp hands the weight to the deck and brings it back (the
        // law taking the set point back would drive it into the deck again, and a descent that
        // meets the deck at speed would chatter on it); a touch while the set point is above
        // the deck (the deck heaving into a hovering box) lets go when it clears
        let in_contact = self.contact.state != ContactState::Clear
            || (self.setdown.engaged() && !self.contact.was_seated && self.aims_at_deck(targets));
        if !next_state.update(in_contact, self.time) {
            return;
        }
        let mut next = self.clone();
        next.setdown = next_state;
        let frame = RotatorFrame::new(&rotator.at(next.time));
        let target = targets.at(next.time);
        let mut ctl = next.state.controller;
        let at = (frame, target);
        let basis = if next.drive_set.is_some() {
            let y = LoopState::<Drives>::load(&next.state);
            next.output_basis(&y, next.time, &next.held, &at, &mut ctl)
        } else {
            let y = LoopState::<Ideal>::load(&next.state);
            next.output_basis(&y, next.time, &next.held, &at, &mut ctl)
        };
        let Ok((cmd, rate, relative)) = basis else {
            return;
        };
        next.write_outputs(&cmd, &relative.0, &frame, &target, Some(report));
        next.configuration = relative.1;
        next.ctl = ctl;
        next.last = cmd;
        next.last_rate = rate;
        *self = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{paper_set_point, Params};
    use crate::rotator::RotatorMotion;

    /// The aimed set point's rate and acceleration are the time derivatives of its position
    /// (central differences of a set point turning with a constant angular acceleration in all
    /// three Euler angles), so the law's feed-forward of the box's offset is that of the point
    /// it aims.
    #[test]
    fn the_aimed_set_points_rates_are_the_derivatives_of_its_position() {
        let mut p = Params::default();
        p.contact.half = [0.4, 0.6, 0.3];
        p.contact.offset = [0.05, -0.02, 0.2];
        let x0 = paper_set_point();
        let sim =
            Simulation::new(p, 0.0, &RotatorMotion::at_rest(), &Targets::set_point(x0)).unwrap();
        let (rate, accel) = (Vector3::new(0.4, -0.3, 0.5), Vector3::new(-0.6, 0.8, 0.7));
        let at = |t: f64| {
            let mut s = TargetSample {
                x: x0,
                v: Default::default(),
                a: Default::default(),
            };
            for i in 0..3 {
                s.x[9 + i] = 0.1 + rate[i] * t + 0.5 * accel[i] * t * t;
                s.v[9 + i] = rate[i] + accel[i] * t;
                s.a[9 + i] = accel[i];
            }
            sim.aim_box(&mut s);
            s
        };
        let (t, h) = (0.7, 1e-4);
        let (before, now, after) = (at(t - h), at(t), at(t + h));
        for i in 6..9 {
            let v = (after.x[i] - before.x[i]) / (2.0 * h);
            let a = (after.x[i] - 2.0 * now.x[i] + before.x[i]) / (h * h);
            assert!(
                (now.v[i] - v).abs() < 1e-6,
                "rate {i}: {} against {v}",
                now.v[i]
            );
            assert!(
                (now.a[i] - a).abs() < 1e-4,
                "acceleration {i}: {} against {a}",
                now.a[i]
            );
        }
        // the box's offset moves the set point: the test sees the aim
        assert!((now.x[8] - x0[8]).abs() > 0.1);
    }
}
