//! The error-controlled embedded pairs' loop ([`super::solver`]): steps chosen from each
//! step's error estimate, ending on the call's end and on control samples, kinks resolved below
//! the floor.

use super::drive::Actuators;
use super::implicit::StageSolve;
use super::solver::{
    step_factor, step_factor_pi, Tableau, INITIAL_STEP, KINK_SPACING, KINK_STEP, MAX_STAGES,
    MIN_STEP,
};
use super::{
    check_finite, set_frame, two_sum, Clip, LoopRate, LoopState, Simulation, StepEnd, StepError,
    StepReport, BLANK_FRAME, MAX_SUBSTEPS,
};
use crate::control::{
    AllocationReport, Command, ControllerState, LawMemory, TargetSample, Targets,
};
use crate::plant::contact::StickPoints;
use crate::plant::kinematics::{Configuration, Vector12, CABLES};
use crate::plant::RelativeState;
use crate::rotator::{RotatorFrame, RotatorTrajectory};

impl Simulation {
    /// [`Self::step`] with an error-controlled embedded pair, its stages explicit or linearly
    /// implicit (`L`, module [`super::implicit`]).
    #[allow(clippy::needless_range_loop)] // stage indices pick tableau rows and columns
    pub(super) fn step_adaptive<R: RotatorTrajectory, A: Actuators, L: StageSolve<A>>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
        tab: &Tableau,
    ) -> Result<StepReport, StepError> {
        let tol = self.params.solver.tolerance;
        let h_max = if self.params.solver.step > 0.0 {
            self.params.solver.step
        } else {
            f64::INFINITY
        };
        let h_floor = MIN_STEP.min(h_max);
        let kink_floor = KINK_STEP.min(h_floor);
        // elapsed time from which a kink may again be resolved below the floor
        let mut kinks_from = 0.0;
        // the worst case: every step at the floor
        let worst = ((h / h_floor) - 1e-9).ceil().max(1.0);
        if worst > MAX_SUBSTEPS {
            return Err(StepError::TooLong {
                h,
                substeps: worst,
                dt: h_floor,
            });
        }
        let t_start = self.time;
        let t_lo = self.time_lo;
        // elapsed time s within the call -> simulation time; s = h gives the call's end exactly
        let time_at = |s: f64| t_start + (t_lo + s);
        let frame_into =
            |slot: &mut (RotatorFrame, TargetSample), t: f64| set_frame(slot, rotator, targets, t);
        let period = self.params.control.period;
        let last = tab.stages - 1;
        let mut y0 = LoopState::<A>::load(&self.state);
        let mut held = self.held;
        let law = &self.controller.law;
        let mut next_sample = self.next_sample;
        // the controller's state: advanced by the evaluations of accepted steps only (a
        // rejected step's are discarded with it); `ctl_end` is the state the last accepted
        // step's final stage (the outputs' basis under continuous control) started from
        let mut ctl = self.ctl;
        let mut ctl_end = ctl;
        // the monitor is copied, moved and stored back only with contact on
        let mut contact = self.params.contact.enabled().then_some(self.contact);
        let mut report = StepReport::default();
        let mut dt = if self.step_hint > 0.0 {
            self.step_hint
        } else {
            INITIAL_STEP
        };
        // frames[cur]: the current step's start; frames[1 - cur]: its end, which becomes the
        // next start when the step is accepted; frames[2]: a middle stage
        let mut frames = [BLANK_FRAME; 3];
        let mut cur = 0;
        frame_into(&mut frames[cur], time_at(0.0))?;
        let mut lin = L::begin(self, &y0.plant, &y0.actuators, &frames[cur].0);
        // the first stage at the start of the next step, when known: the loop's rates
        let mut first: Option<LoopRate<A>> = None;
        let mut first_pattern: Option<u64> = None;
        if period == 0.0
            && self.outputs.rotator == frames[cur].0.motion
            && self.outputs.target == frames[cur].1
        {
            // the outputs were computed at this state, time and inputs
            let c = self.clip(&Vector12::from(self.outputs.tension_cmd));
            let (d, rate) = y0.actuators.derivative(
                self,
                &y0.plant,
                &frames[cur].0,
                time_at(0.0),
                &c,
                contact.as_ref().map_or(&StickPoints::NONE, |c| &c.stick),
            );
            report.evaluations += 1;
            first = Some(LoopRate {
                plant: d,
                memory: self.last_rate,
                actuators: rate,
            });
        }
        // the command and relative coordinates at the end of a step (continuous control): the
        // outputs' basis; bases[cur_basis] is the last accepted step's, the other a trial's
        let mut bases: [Option<EndBasis>; 2] = [None, None];
        let mut cur_basis = 0;
        let mut s = 0.0;
        let mut steps = 0.0;
        // the PI step controller's memory (drives only): the last accepted step's error
        // estimate, and whether a step was rejected since
        let mut prev_norm = 1.0;
        let mut rejected_last = false;
        // the loop's rates at the stages
        let mut k = [LoopRate::<A>::zero(&y0.memory); MAX_STAGES];
        while s < h {
            let t = time_at(s);
            if period > 0.0 && t >= next_sample as f64 * period - 1e-9 * period {
                let (cmd, rate) = self.sample_command(&y0, &frames[cur], s == 0.0, t, &mut ctl)?;
                // the memory moves once per sample, after the sample's command
                law.sample(&mut y0.memory, &rate, period);
                held = Some(cmd);
                next_sample = ((t / period + 1e-9).floor() as u64).saturating_add(1);
                first = None;
            }
            let sampled = if period > 0.0 {
                held.map(|c| (self.clip(&c.tension), c.allocation))
            } else {
                None
            };
            // the step ends at the call's end or at the next control sample, whichever is first
            let mut bound = h;
            if period > 0.0 {
                let e = next_sample as f64 * period - t_start - t_lo;
                if e > s && e < h - 1e-9 * period {
                    bound = e;
                }
            }
            let remaining = bound - s;
            let planned = dt.min(h_max);
            let (try_dt, s_new) = if planned >= remaining * (1.0 - 1e-12) {
                (remaining, bound)
            } else if planned > 0.5 * remaining {
                // two equal steps rather than a long one and a sliver
                (0.5 * remaining, s + 0.5 * remaining)
            } else {
                (planned, s + planned)
            };
            let try_dt = try_dt.max(0.0);
            lin.prepare(try_dt);
            let t_new = time_at(s_new);
            // a stage: the loop's rates and the bounds that hold at the loop's state `y`, the
            // contact's friction tied to the stick points of the step's start
            let stick = contact.as_ref().map(|c| c.stick);
            let stick_of = stick.as_ref().unwrap_or(&StickPoints::NONE);
            let eval = |y: &LoopState<A>,
                        frame: &(RotatorFrame, TargetSample),
                        ts: f64,
                        trial: &mut StepReport,
                        keep: Option<&mut Option<EndBasis>>,
                        ctl: &mut ControllerState|
             -> Result<(LoopRate<A>, u64), StepError> {
                match sampled {
                    Some((c, a)) => {
                        trial.record(&c);
                        trial.record_allocation(&a);
                        trial.evaluations += 1;
                        if let Some(out) = keep {
                            *out = None;
                        }
                        // the memory is held between samples
                        let (d, rate) = y
                            .actuators
                            .derivative(self, &y.plant, &frame.0, ts, &c, stick_of);
                        let rates = LoopRate {
                            plant: d,
                            memory: y.memory.zero(),
                            actuators: rate,
                        };
                        Ok((rates, c.pattern(&a)))
                    }
                    None => {
                        let relative = y.plant.relative_with_configuration(&frame.0);
                        let (cmd, rate) = self.evaluate(y, &relative, frame, ts, ctl)?;
                        let c = self.clip(&cmd.tension);
                        trial.record(&c);
                        trial.record_allocation(&cmd.allocation);
                        trial.evaluations += 1;
                        let (d, act_rate) = y
                            .actuators
                            .derivative(self, &y.plant, &frame.0, ts, &c, stick_of);
                        let pattern = c.pattern(&cmd.allocation);
                        if let Some(out) = keep {
                            *out = Some((cmd, rate, relative));
                        }
                        let rates = LoopRate {
                            plant: d,
                            memory: rate,
                            actuators: act_rate,
                        };
                        Ok((rates, pattern))
                    }
                }
            };
            let mut trial = StepReport::default();
            let mut trial_ctl = ctl;
            // the bounds that hold at each evaluation: a kink lies inside the step when they
            // differ (the first stage's are those the last step ended with, when known)
            let mut patterns = (u64::MAX, 0u64);
            let mut seen = |p: u64| patterns = (patterns.0 & p, patterns.1 | p);
            k[0] = match first {
                Some(d) => {
                    if let Some(p) = first_pattern {
                        seen(p);
                    }
                    d
                }
                None => {
                    let (d, p) = eval(&y0, &frames[cur], t, &mut trial, None, &mut trial_ctl)?;
                    seen(p);
                    d
                }
            };
            lin.stage(0, &mut k[0], &[]);
            let mut trial_ctl_end = trial_ctl;
            // the remaining stages; the frame at the step's end is evaluated once
            let nxt = 1 - cur;
            let mut end_ready = false;
            let mut y_new = y0;
            let mut end_pattern = None;
            let mut failed: Option<StepError> = None;
            for i in 1..tab.stages {
                let mut y = y0.stage_input(&k[..i], &tab.a[i][..i], try_dt);
                let ts;
                if tab.c[i] == 1.0 {
                    if !end_ready {
                        frame_into(&mut frames[nxt], t_new)?;
                        end_ready = true;
                    }
                    ts = t_new;
                } else {
                    ts = time_at(s + tab.c[i] * try_dt);
                    // a middle stage's frame is used once
                    frame_into(&mut frames[2], ts)?;
                    let f = &frames[2];
                    let (d, p) = match eval(&y, f, ts, &mut trial, None, &mut trial_ctl) {
                        Ok(v) => v,
                        Err(e @ StepError::Geometry { .. }) => {
                            failed = Some(e);
                            break;
                        }
                        Err(e) => return Err(e),
                    };
                    k[i] = d;
                    let (done, rest) = k.split_at_mut(i);
                    lin.stage(i, &mut rest[0], done);
                    seen(p);
                    continue;
                }
                if L::FSAL && i == last {
                    // the new state, renormalized before its derivative (the next first stage)
                    y.plant.normalize();
                    y_new = y;
                    trial_ctl_end = trial_ctl;
                }
                let keep = (L::FSAL && i == last).then_some(&mut bases[1 - cur_basis]);
                match eval(&y, &frames[nxt], ts, &mut trial, keep, &mut trial_ctl) {
                    Ok((d, p)) => {
                        k[i] = d;
                        let (done, rest) = k.split_at_mut(i);
                        lin.stage(i, &mut rest[0], done);
                        seen(p);
                        if L::FSAL && i == last {
                            end_pattern = Some(p);
                        }
                    }
                    Err(e @ StepError::Geometry { .. }) => {
                        failed = Some(e);
                        break;
                    }
                    Err(e) => return Err(e),
                }
            }
            if !L::FSAL && failed.is_none() {
                // the new state from the solution's weights (the last stage's input is not it)
                y_new = y0.solution(&k[..tab.stages], lin.weights(), lin.tally_weights(), try_dt);
                trial_ctl_end = trial_ctl;
            }
            steps += 1.0;
            if steps > MAX_SUBSTEPS {
                return Err(StepError::TooLong {
                    h,
                    substeps: steps,
                    dt: try_dt,
                });
            }
            // the error estimate, in tolerances (infinite when a stage failed)
            let norm = if failed.is_some() {
                f64::INFINITY
            } else {
                let radius = self.params.winch.drum_radius;
                LoopRate::error_amax(&k[..tab.stages], &tab.e[..tab.stages], try_dt, radius)
                    * try_dt
                    / tol
            };
            // below the floor only to resolve a kink (solver::KINK_STEP)
            let kink = patterns.0 != patterns.1 && s >= kinks_from;
            let floor = if kink { kink_floor } else { h_floor };
            let at_floor = try_dt <= floor * (1.0 + 1e-12);
            if norm <= 1.0 || (at_floor && norm.is_finite()) {
                y_new.check_finite(t_new)?;
                if norm > 1.0 {
                    report.floor_steps += 1;
                }
                report.merge(&trial);
                report.substeps += 1;
                if try_dt < h_floor * (1.0 - 1e-12) && s_new < bound {
                    // a kink resolved below the floor
                    kinks_from = s_new + KINK_SPACING;
                }
                let grown = try_dt
                    * if A::PI_STEP_CONTROL {
                        step_factor_pi(tab, norm, prev_norm, rejected_last)
                    } else {
                        step_factor(tab, norm, true)
                    };
                prev_norm = norm;
                rejected_last = false;
                // a step cut short to end on a boundary does not shrink the next one
                dt = if try_dt < planned && grown >= try_dt {
                    grown.max(planned)
                } else {
                    grown
                }
                .max(h_floor);
                y0 = y_new;
                if let Some(c) = contact.as_mut() {
                    self.monitor_step(c, &y0.plant, &frames[nxt].0, t_new, try_dt);
                }
                ctl = trial_ctl;
                ctl_end = trial_ctl_end;
                // the last stage's rates serve the next step unless a stick point moved
                first = (L::FSAL && contact.map(|c| c.stick) == stick).then_some(k[last]);
                first_pattern = end_pattern;
                debug_assert!(end_ready, "the last stage is at the step's end");
                cur_basis = 1 - cur_basis;
                cur = nxt;
                s = s_new;
            } else {
                if at_floor {
                    // a stage failed even at the floor
                    return Err(failed.unwrap_or(StepError::NonFiniteState {
                        time: t_new,
                        what: "error estimate",
                    }));
                }
                report.rejected += 1;
                // a rejected step's evaluations count, though its report is dropped
                report.evaluations += trial.evaluations;
                rejected_last = true;
                dt = (try_dt * step_factor(tab, norm, false)).max(floor);
            }
        }
        let (t_end, t_end_lo) = two_sum(t_start, self.time_lo + h);
        debug_assert_eq!(time_at(h), t_end);
        let start = &frames[cur];
        // the controller's part of the end state: the warm start the outputs' evaluation
        // started from
        let (cmd, rate, relative) = match bases[cur_basis].take() {
            Some((cmd, rate, relative)) if period == 0.0 => {
                y0.controller = ctl_end;
                check_finite(&relative.0, &cmd, t_end)?;
                (cmd, rate, relative)
            }
            _ => {
                y0.controller = ctl;
                self.output_basis(&y0, t_end, &held, start, &mut ctl)?
            }
        };
        // nothing fails from here on
        self.step_hint = dt;
        let end = StepEnd {
            state: y0,
            time: (t_end, t_end_lo),
            next_sample,
            held,
            rate,
            ctl,
            cmd: &cmd,
            relative: &relative,
            frame: start,
            contact,
        };
        self.commit(end, &report);
        Ok(report)
    }
}

impl Clip {
    /// Which bounds hold at this evaluation, as bits: the clipped cables (low, high) and the
    /// bounds the feasible allocation held. Two evaluations with different patterns lie on
    /// either side of a kink of the closed loop.
    fn pattern(&self, a: &AllocationReport) -> u64 {
        let mut bits = 0u64;
        for i in 0..CABLES {
            bits |= u64::from(self.slack[i]) << i;
            bits |= u64::from(self.saturated[i]) << (CABLES + i);
        }
        if a.active {
            bits |= u64::from(a.at_lower) << (2 * CABLES);
            bits |= u64::from(a.at_upper) << (3 * CABLES);
        }
        bits
    }
}

/// The command, the law memory's rate and the relative coordinates (with their rotations) at a
/// step's end: the outputs' basis.
type EndBasis = (Command, LawMemory, (RelativeState, Configuration));
