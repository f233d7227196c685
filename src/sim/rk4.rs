//! The fixed-step classical RK4 of `solver.method` = 0: a call of length h in n equal steps.

use super::drive::Actuators;
use super::{
    set_frame, two_sum, Simulation, StepEnd, StepError, StepReport, BLANK_FRAME, MAX_SUBSTEPS,
};
use crate::control::{Command, ControllerState, LawMemory, TargetSample, Targets};
use crate::params::RK4_DEFAULT_STEP;
use crate::plant::{PlantState, StateVector};
use crate::rotator::{RotatorFrame, RotatorTrajectory};

impl Simulation {
    /// [`Self::step`] with the fixed-step RK4, the actuators' state `A` integrated with the
    /// plant's.
    pub(super) fn step_rk4<R: RotatorTrajectory, A: Actuators>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        let dt_max = if self.params.solver.step > 0.0 {
            self.params.solver.step
        } else {
            RK4_DEFAULT_STEP
        };
        let n = ((h / dt_max) - 1e-9).ceil().max(1.0);
        if n > MAX_SUBSTEPS {
            return Err(StepError::TooLong {
                h,
                substeps: n,
                dt: dt_max,
            });
        }
        let n = n as u32;
        let dt = h / n as f64;
        let t_start = self.time;
        let period = self.params.control.period;
        let mut state = self.state;
        let mut held = self.held;
        let mut memory = self.memory;
        let mut act = A::of(self);
        let law = &self.controller.law;
        let mut next_sample = self.next_sample;
        let mut ctl = self.ctl;
        let mut report = StepReport::default();
        let time_at = |k: u32| t_start + (self.time_lo + dt * k as f64);
        // the frames (rotator and targets) at a step's start, middle and end, written in
        // place; `e` and `b` swap roles from one step to the next, the end of one being the
        // start of the next
        let set_frame =
            |f: &mut (RotatorFrame, TargetSample), t: f64| set_frame(f, rotator, targets, t);
        let mut frames = [BLANK_FRAME; 3];
        set_frame(&mut frames[0], time_at(0))?;
        let (mut b, mut e) = (0, 2);
        for k in 0..n {
            let t = time_at(k);
            let t_next = time_at(k + 1);
            set_frame(&mut frames[1], t + 0.5 * dt)?;
            set_frame(&mut frames[e], t_next)?;
            let [start, mid, end] = [&frames[b], &frames[1], &frames[e]];
            if period > 0.0 && t >= next_sample as f64 * period - 1e-9 * period {
                // the first sample of a call is taken where the outputs were computed
                let band = act.band(self);
                let (cmd, rate) = self.sample_command(
                    &state,
                    &memory,
                    start,
                    k == 0,
                    t,
                    band.as_ref(),
                    &mut ctl,
                )?;
                // the memory moves once per sample, after the sample's command
                law.sample(&mut memory, &rate, period);
                held = Some(cmd);
                next_sample = ((t / period + 1e-9).floor() as u64).saturating_add(1);
            }
            // the held command is clipped once for the four stages
            let sampled = if period > 0.0 {
                held.as_ref().map(|c| (self.clip(&c.tension), c.allocation))
            } else {
                None
            };
            // RK4 over the plant's state and the law's memory, with the rotator and the targets
            // evaluated once per distinct stage time; a stage gives both derivatives
            let stage = |s: &PlantState,
                         m: &LawMemory,
                         d: &A,
                         (frame, target): &(RotatorFrame, TargetSample),
                         ts: f64,
                         known: Option<(&Command, &LawMemory)>,
                         report: &mut StepReport,
                         ctl: &mut ControllerState|
             -> Result<(StateVector, LawMemory, A), StepError> {
                let fresh;
                let (c, a, rate) = match &sampled {
                    // the memory is held between samples
                    Some((c, a)) => (c, a, m.zero()),
                    None => {
                        let band = d.band(self);
                        fresh =
                            self.stage_tension(known, s, m, frame, target, ts, band.as_ref(), ctl)?;
                        (&fresh.0, &fresh.1, fresh.2)
                    }
                };
                report.record(c);
                report.record_allocation(a);
                let (dx, dd) = d.derivative(self, s, frame, c);
                Ok((dx, rate, dd))
            };
            // continuous control: the first stage of a call is the state, time and inputs the
            // outputs were computed at, unless the host changed the inputs in between
            let known = (k == 0
                && period == 0.0
                && self.outputs.rotator == start.0.motion
                && self.outputs.target == start.1)
                .then_some((&self.last, &self.last_rate));
            let trial = |rate: &LawMemory, a: f64| {
                let mut m = memory;
                m.add_scaled(a, rate);
                m
            };
            let act_at = |rate: &A, a: f64| {
                let mut d = act;
                d.add_scaled(a, rate);
                d
            };
            let (k1, r1, d1) = stage(
                &state,
                &memory,
                &act,
                start,
                t,
                known,
                &mut report,
                &mut ctl,
            )?;
            let s2 = PlantState {
                x: state.x + k1 * (0.5 * dt),
            };
            let m2 = trial(&r1, 0.5 * dt);
            let a2 = act_at(&d1, 0.5 * dt);
            let (k2, r2, d2) = stage(
                &s2,
                &m2,
                &a2,
                mid,
                t + 0.5 * dt,
                None,
                &mut report,
                &mut ctl,
            )?;
            let s3 = PlantState {
                x: state.x + k2 * (0.5 * dt),
            };
            let m3 = trial(&r2, 0.5 * dt);
            let a3 = act_at(&d2, 0.5 * dt);
            let (k3, r3, d3) = stage(
                &s3,
                &m3,
                &a3,
                mid,
                t + 0.5 * dt,
                None,
                &mut report,
                &mut ctl,
            )?;
            let s4 = PlantState {
                x: state.x + k3 * dt,
            };
            let m4 = trial(&r3, dt);
            let a4 = act_at(&d3, dt);
            let (k4, r4, d4) = stage(&s4, &m4, &a4, end, t_next, None, &mut report, &mut ctl)?;
            state.x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
            state.normalize();
            for (r, w) in [(&r1, 1.0), (&r2, 2.0), (&r3, 2.0), (&r4, 1.0)] {
                memory.add_scaled(w * dt / 6.0, r);
            }
            for (r, w) in [(&d1, 1.0), (&d2, 2.0), (&d3, 2.0), (&d4, 1.0)] {
                act.add_scaled(w * dt / 6.0, r);
            }
            if !state.is_finite() {
                return Err(StepError::NonFiniteState {
                    time: t_next,
                    what: "platform state",
                });
            }
            if !memory.is_finite() {
                return Err(StepError::NonFiniteState {
                    time: t_next,
                    what: "control law memory",
                });
            }
            if !act.is_finite() {
                return Err(StepError::NonFiniteState {
                    time: t_next,
                    what: "winch drives",
                });
            }
            report.substeps += 1;
            (b, e) = (e, b);
        }
        let start = &frames[b];
        let (t_end, t_end_lo) = two_sum(t_start, self.time_lo + h);
        // the last stage's inputs serve the outputs when n dt rounds to h
        let mut exact_end;
        let frame = if time_at(n) == t_end {
            start
        } else {
            exact_end = BLANK_FRAME;
            set_frame(&mut exact_end, t_end)?;
            &exact_end
        };
        let ctl_out = ctl;
        let band = act.band(self);
        let (cmd, rate, relative) = self.output_basis(
            &state,
            &memory,
            t_end,
            &held,
            &frame.0,
            &frame.1,
            band.as_ref(),
            &mut ctl,
        )?;
        // nothing fails from here on
        let end = StepEnd {
            state,
            actuators: act,
            time: (t_end, t_end_lo),
            next_sample,
            held,
            memory,
            rate,
            ctl,
            ctl_out,
            cmd: &cmd,
            relative: &relative,
            frame,
        };
        self.commit(end, &report);
        Ok(report)
    }
}
