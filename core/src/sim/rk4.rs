//! The fixed-step classical RK4 of `solver.method` = 0: a call of length h in n equal steps.

use super::drive::Actuators;
use super::{
    set_frame, two_sum, Clip, LoopRate, LoopState, Simulation, StepEnd, StepError, StepReport,
    BLANK_FRAME, MAX_SUBSTEPS,
};
use crate::control::{
    AllocationReport, Command, ControllerState, LawMemory, TargetSample, Targets,
};
use crate::params::RK4_DEFAULT_STEP;
use crate::plant::contact::StickPoints;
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
        let mut y = LoopState::<A>::load(&self.state);
        let mut held = self.held;
        let law = &self.controller.law;
        let mut next_sample = self.next_sample;
        let mut ctl = self.ctl;
        // the monitor is copied, moved and stored back only with contact on
        let mut contact = self.params.contact.enabled().then_some(self.contact);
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
                let (cmd, rate) = self.sample_command(&y, start, k == 0, t, &mut ctl)?;
                // the memory moves once per sample, after the sample's command
                law.sample(&mut y.memory, &rate, period);
                held = Some(cmd);
                next_sample = ((t / period + 1e-9).floor() as u64).saturating_add(1);
            }
            // the held command is clipped once for the four stages
            let sampled = if period > 0.0 {
                held.as_ref().map(|c| (self.clip(&c.tension), c.allocation))
            } else {
                None
            };
            // RK4 over the loop's state, with the rotator and the targets evaluated once per
            // distinct stage time; a stage gives every part's rate, the contact's friction tied
            // to the stick points of the step's start
            let stick = contact.as_ref().map_or(&StickPoints::NONE, |c| &c.stick);
            let sampled = sampled.as_ref();
            // continuous control: the first stage of a call is the state, time and inputs the
            // outputs were computed at, unless the host changed the inputs in between
            let known = (k == 0
                && period == 0.0
                && self.outputs.rotator == start.0.motion
                && self.outputs.target == start.1)
                .then_some((&self.last, &self.last_rate));
            let k1 = self.rk4_stage(&y, start, t, known, sampled, stick, &mut report, &mut ctl)?;
            let y2 = y.offset(&k1, 0.5 * dt);
            let k2 = self.rk4_stage(
                &y2,
                mid,
                t + 0.5 * dt,
                None,
                sampled,
                stick,
                &mut report,
                &mut ctl,
            )?;
            let y3 = y.offset(&k2, 0.5 * dt);
            let k3 = self.rk4_stage(
                &y3,
                mid,
                t + 0.5 * dt,
                None,
                sampled,
                stick,
                &mut report,
                &mut ctl,
            )?;
            let y4 = y.offset(&k3, dt);
            let k4 = self.rk4_stage(
                &y4,
                end,
                t_next,
                None,
                sampled,
                stick,
                &mut report,
                &mut ctl,
            )?;
            y.advance_rk4([&k1, &k2, &k3, &k4], dt);
            y.check_finite(t_next)?;
            if let Some(c) = contact.as_mut() {
                self.monitor_step(c, &y.plant, &frames[e].0, t_next, dt);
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
        // the controller's state the outputs' evaluation starts from is the state's
        y.controller = ctl;
        let (cmd, rate, relative) = self.output_basis(&y, t_end, &held, frame, &mut ctl)?;
        // nothing fails from here on
        let end = StepEnd {
            state: y,
            time: (t_end, t_end_lo),
            next_sample,
            held,
            rate,
            ctl,
            cmd: &cmd,
            relative: &relative,
            frame,
            contact,
        };
        self.commit(end, &report);
        Ok(report)
    }

    /// One stage of RK4 at the loop's state `s`, time `ts` and inputs `frame`: every part's
    /// rate, with the command held from a sample (`sampled`) or evaluated there (from `known`
    /// when it is the outputs' own), the contact's friction tied to the stick points of the
    /// step's start. A method, not a closure, so that it is inlined into the step (the rates
    /// are then made in place rather than copied out of a call).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn rk4_stage<A: Actuators>(
        &self,
        s: &LoopState<A>,
        frame: &(RotatorFrame, TargetSample),
        ts: f64,
        known: Option<(&Command, &LawMemory)>,
        sampled: Option<&(Clip, AllocationReport)>,
        stick: &StickPoints,
        report: &mut StepReport,
        ctl: &mut ControllerState,
    ) -> Result<LoopRate<A>, StepError> {
        let fresh;
        let (c, a, rate) = match sampled {
            // the memory is held between samples
            Some((c, a)) => (c, a, s.memory.zero()),
            None => {
                fresh = self.stage_tension(known, s, frame, ts, ctl)?;
                (&fresh.0, &fresh.1, fresh.2)
            }
        };
        report.record(c);
        report.record_allocation(a);
        report.evaluations += 1;
        let (dx, dd) = s
            .actuators
            .derivative(self, &s.plant, &frame.0, ts, c, stick);
        Ok(LoopRate {
            plant: dx,
            memory: rate,
            actuators: dd,
        })
    }
}
