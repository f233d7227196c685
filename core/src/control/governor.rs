//! The reference governor (`control.governor`): it shapes the set point the law tracks so that
//! the wrench following it needs stays within the cables' reach and the drives' band, instead
//! of letting the law chase a set point the cables cannot follow until the geometry fails.
//!
//! # What it shapes
//! The governed set point is the given one plus an offset e of the end-effector's six
//! coordinates (x, y, z, roll, pitch, yaw in A). The spreader's set point moves with it by the
//! same translation and yaw, so that it keeps its place above the end-effector (its roll and
//! pitch stay as given). The offset is a state with a rate: e, e_dot, and the governor chooses
//! its acceleration e_ddot at each governor sample (every [`PERIOD`] seconds of simulated time,
//! on multiples of it, so that how a host chops time does not change it), held until the next.
//!
//! # How it chooses
//! At a sample, with the governed pose and rate (the spreader leaned as the law leans it), the
//! end-effector's six pulley cables give it the wrench lower T_c (module
//! [`crate::plant::kinematics`]), and following the governed set point needs
//!
//! ```text
//! w_c(e_ddot) = [M (x_ddot_d + S e_ddot) + F + D]_c,   T_c(e_ddot) = T_0 + G e_ddot,
//! G = lower^-1 M_c
//! ```
//!
//! with D the rotator's full disturbance (its motion at the lever arm, gravity): what any law
//! needs to follow that set point exactly. The wish is to bring the offset back,
//! e_ddot_nom = -omega^2 e - 2 omega e_dot (critically damped, omega = 2 / horizon). Where
//! T_c(e_ddot_nom) lies within the allocation's bounds [lo, hi] ([`BAND_MARGIN`]),
//! e_ddot_nom is taken: with no offset that is the given set point, bit for bit. Otherwise the
//! tensions are clamped into the band, which G (invertible where the end-effector's cables
//! are) maps back to an acceleration that the cables can give, and from there the governor
//! moves back toward e_ddot_nom one group of axes at a time, as far as the band allows (a ratio
//! test along a straight line, so it stays within the band): first the height (z), then the
//! lateral position (x, y), then roll and pitch, and yaw last. So it gives up yaw first, then
//! the attitude, then the lateral position, and the height only where the cables cannot hold
//! it at all. The spreader's cables are the allocation's second priority: the governor checks
//! their line speeds and powers, not their tensions.
//!
//! The height is never given up downward: the governed set point is never closer to the deck
//! than the given one (z down: e_z <= 0 without a deck). With a connected deck
//! (`deck.connected`) the bound is the deck plane's: n . e <= 0 with n the deck's normal in A,
//! so that a lateral lag over a tilted deck does not lower the load toward it. The offset is
//! bounded per axis ([`OFFSET_MAX`]): the governor's authority.
//!
//! With drives (`winch.model` = 1), it keeps the line speeds and powers of all twelve cables
//! within the drives' limits less [`DRIVE_MARGIN`] (the height) and [`LATERAL_DRIVE_MARGIN`]
//! (the other axes), now and `control.governor_horizon` ahead
//! (the given set point's velocity held, the offset's moved at the chosen acceleration). The
//! height follows a one-sided rate limit: the offset's vertical rate is the one that brings the
//! load back down to the given set point over a horizon, within the interval of rates where
//! every cable's speed and power stay within the limits, and never downward past the given
//! set point. Where the given set point comes down faster than the drives can follow (a heavy
//! load paid out faster than the motors can brake it runs away), the load stays higher, and
//! the given one meets it again on its way up. On the other axes, where the limits are still
//! exceeded, the governed velocity is scaled back toward what they allow.
//!
//! # What it reports
//! `control.governor_active`: 1 while the governed set point differs from the given one or a
//! bound shaped it; `control.governor_reason`: the bits of what shaped it at the last sample
//! (1 torque: the drives' holding torque bounds the tensions, 2 line speed, 4 power, 8 reach:
//! the cables' tension limits, 16 geometry, with another bit: the end-effector's cables near singular, their
//! condition number above a tenth of `solver.max_condition`), like `winch[i].limit`.

use super::lean;
use super::model::{disturbance, RotatorFrameModel};
use super::{Robot, TargetSample};
use crate::deck::DeckFrame;
use crate::plant::kinematics::{cable_lengths, Configuration, Vector12, Vector6, CABLES};
use crate::rotator::RotatorFrame;
use nalgebra::Matrix6;

/// `control.governor` and `control.governor_horizon`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GovernorConfig {
    /// `control.governor`: 1 = on, 0 = off (the default: the law tracks the targets as given).
    pub enabled: bool,
    /// `control.governor_horizon` (s): how far ahead the governor checks that the drives' band
    /// stays reachable, and the time constant over which it brings a shaped set point back.
    pub horizon: f64,
}

/// The default `control.governor_horizon` (s): a quarter of the shortest wave period of the
/// study's hard cells (Tp 8.4 s), so that a shaped set point rejoins the targets within a wave.
pub const DEFAULT_HORIZON: f64 = 2.0;

impl Default for GovernorConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            horizon: DEFAULT_HORIZON,
        }
    }
}

/// The governor's sample period (s): 50 Hz, ten times faster than the fastest wave motion
/// that matters (2 rad/s), so that the held acceleration changes little within a sample.
pub const PERIOD: f64 = 0.02;

/// The share of the tension band's width the governor keeps clear on each side, beyond the
/// allocation's own margin (`control.allocation_margin`): none. Where the set point's own
/// tensions lie within the allocation's bounds the feasible allocation meets them, and the
/// law's feedback on top is the allocation's to bound: a margin here would make the governor
/// act on cells the robot follows without it (at 5 %, on the reachable cell of
/// tests/governor.rs, by 19 mm).
pub const BAND_MARGIN: f64 = 0.0;

/// The time over which the offset's vertical rate reaches the one the drives allow (s): five
/// governor samples.
const VERTICAL_SETTLE: f64 = 5.0 * PERIOD;

/// The share of the drives' speed and power limits the governor keeps clear: the law's
/// feedback, the drives' lag and the cables' dynamic loads ride on the feed-forward it checks.
/// On the study's hard cells (docs/studies/governor/, Tp 8.4 s, waves from 90 degrees, Hs
/// 2.5 m, the load held still in N, 10 seeds) a margin of 5 % let the spreader's winches reach
/// their power limit paying out (a load the motors cannot brake runs away) within a second of
/// the governor's first action; 25 % lost 5 seeds of 10, 40 % and 55 % none.
pub const DRIVE_MARGIN: f64 = 0.4;

/// The share of the drives' limits kept clear when the governor scales back the velocity of the
/// axes it may give up (all but the height): 5 %. The vertical rate limit's 40 % there would
/// make it move the load sideways on cells the robot follows without it (by 19 cm on the
/// reachable cell of tests/governor.rs), where the line speeds come from the height.
pub const LATERAL_DRIVE_MARGIN: f64 = 0.0;

/// Below this offset (m, rad) and rate, with nothing shaping, the offset is dropped: the
/// governed set point is the given one again, bit for bit.
const SNAP: f64 = 1e-6;

/// The governor's authority: the largest offset it gives the set point per axis (m for x, y,
/// z; rad for roll, pitch, yaw). Beyond it the governed set point would no longer be the task's
/// (2 m: the hover height of the study's task; 0.3 rad: 17 degrees), and the pose would near
/// the rotator or the geometry's edge (the spreader's cables are 6-10 m long at the crane top).
pub const OFFSET_MAX: [f64; 6] = [2.0, 2.0, 6.0, 0.3, 0.3, 0.3];

/// `control.governor_reason` bits.
pub const REASON_TORQUE: u8 = 1;
/// A line speed.
pub const REASON_SPEED: u8 = 2;
/// A drive's power.
pub const REASON_POWER: u8 = 4;
/// The cables' tension limits (reach).
pub const REASON_REACH: u8 = 8;
/// The end-effector's cables near singular.
pub const REASON_GEOMETRY: u8 = 16;

/// The governor's state: the offset of the governed set point from the given one.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GovernorState {
    /// e: the end-effector's governed coordinates less the given ones (m, rad), in A.
    pub offset: Vector6,
    /// e_dot.
    pub rate: Vector6,
    /// e_ddot, held from the last sample.
    pub accel: Vector6,
    /// The index of the next sample (at `index * PERIOD`).
    pub next_sample: u64,
    /// What shaped the set point at the last sample (`control.governor_reason`).
    pub reason: u8,
    /// A bound shaped it at the last sample.
    pub shaped: bool,
}

/// Words of [`GovernorState::encode`].
pub const STATE_WORDS: usize = 6 * 3 + 3;

impl GovernorState {
    /// `control.governor_active`: the governed set point differs from the given one, or a
    /// bound shaped it.
    pub fn active(&self) -> bool {
        self.shaped || self.offset != Vector6::zeros() || self.rate != Vector6::zeros()
    }

    /// The state as reals, for a saved state.
    pub fn encode(&self) -> [f64; STATE_WORDS] {
        let mut w = [0.0; STATE_WORDS];
        w[..6].copy_from_slice(self.offset.as_slice());
        w[6..12].copy_from_slice(self.rate.as_slice());
        w[12..18].copy_from_slice(self.accel.as_slice());
        w[18] = self.next_sample as f64;
        w[19] = f64::from(self.reason);
        w[20] = f64::from(u8::from(self.shaped));
        w
    }

    /// The state [`Self::encode`] wrote; `Err` names what is impossible.
    pub fn decode(w: &[f64; STATE_WORDS]) -> Result<Self, String> {
        if !w[..18].iter().all(|x| x.is_finite()) {
            return Err("the governor's offset is not finite".into());
        }
        let whole = |x: f64, max: f64| x.fract() == 0.0 && (0.0..=max).contains(&x);
        if !whole(w[18], 2f64.powi(53)) || !whole(w[19], 31.0) || !whole(w[20], 1.0) {
            return Err(format!(
                "the governor's sample index, reason or flag ({}, {}, {}) is out of range",
                w[18], w[19], w[20]
            ));
        }
        Ok(Self {
            offset: Vector6::from_column_slice(&w[..6]),
            rate: Vector6::from_column_slice(&w[6..12]),
            accel: Vector6::from_column_slice(&w[12..18]),
            next_sample: w[18] as u64,
            reason: w[19] as u8,
            shaped: w[20] == 1.0,
        })
    }

    /// Moves the offset over `h` seconds with the held acceleration; with a deck, its height
    /// follows from its lateral part (module doc).
    pub fn advance(&mut self, h: f64, deck: Option<&DeckFrame>) {
        if self.accel == Vector6::zeros() && self.rate == Vector6::zeros() {
            return;
        }
        self.offset += self.rate * h + self.accel * (0.5 * h * h);
        self.rate += self.accel * h;
        never_lower(&mut self.offset, &mut self.rate, deck);
        for (i, &max) in OFFSET_MAX.iter().enumerate() {
            if self.offset[i].abs() > max {
                self.offset[i] = self.offset[i].clamp(-max, max);
                if self.rate[i] * self.offset[i] > 0.0 {
                    self.rate[i] = 0.0;
                }
            }
        }
        if !self.shaped && self.offset.amax() < SNAP && self.rate.amax() < SNAP {
            *self = Self {
                next_sample: self.next_sample,
                ..Self::default()
            };
        }
    }

    /// `target` moved by the offset: the set point the law tracks.
    #[inline]
    pub fn apply(&self, target: &TargetSample) -> TargetSample {
        if self.offset == Vector6::zeros()
            && self.rate == Vector6::zeros()
            && self.accel == Vector6::zeros()
        {
            return *target;
        }
        let mut t = *target;
        shift(&mut t.x, &self.offset);
        shift(&mut t.v, &self.rate);
        shift(&mut t.a, &self.accel);
        t
    }
}

/// Adds the end-effector's offset `e` to a 12-vector of set-point coordinates, and its
/// translation and yaw to the spreader's: how the offset moves the set point of both bodies.
#[inline]
pub fn shift(x: &mut Vector12, e: &Vector6) {
    for i in 0..6 {
        x[6 + i] += e[i];
    }
    for i in [0, 1, 2, 5] {
        x[i] += e[i];
    }
}

/// Never below the given set point: the offset's height is at most the one that keeps the
/// set point's height above the deck plane (n . e = 0, from its lateral part; the deck's tilt
/// rate neglected), or above the given set point without a deck (z down: e_z <= 0).
fn never_lower(offset: &mut Vector6, rate: &mut Vector6, deck: Option<&DeckFrame>) {
    let (level, level_rate) = match deck {
        // a deck tilted beyond 60 degrees is no deck to land on: the given height then
        Some(d) if d.normal().z.abs() >= 0.5 => {
            let n = d.normal();
            (
                -(n.x * offset[0] + n.y * offset[1]) / n.z,
                -(n.x * rate[0] + n.y * rate[1]) / n.z,
            )
        }
        _ => (0.0, 0.0),
    };
    if offset[2] > level {
        offset[2] = level;
        rate[2] = rate[2].min(level_rate);
    }
}

/// The groups of axes the governor restores toward its wish, most important first.
const GROUPS: [&[usize]; 4] = [&[2], &[0, 1], &[3, 4], &[5]];

/// The drives' figures the governor looks ahead against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveBand {
    /// `winch.speed_max` (m/s).
    pub speed_max: f64,
    /// `winch.power_max` (W).
    pub power_max: f64,
}

/// The governor of a robot: its config and the bands it keeps within.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Governor {
    /// The horizon (s).
    pub horizon: f64,
    /// The tension band it keeps the end-effector's cables within (N).
    pub band: (f64, f64),
    /// The upper bound is the drives' holding torque rather than `cable.tension_max`.
    pub torque_bound: bool,
    /// The drives, when modelled.
    pub drives: Option<DriveBand>,
    /// `solver.max_condition`.
    pub max_condition: f64,
}

/// What one sample decided.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// The offset's acceleration to hold.
    pub accel: Vector6,
    /// What shaped it.
    pub reason: u8,
}

impl Governor {
    /// The governor of these bounds: the allocation's `limits` (N) narrowed by
    /// [`BAND_MARGIN`], `torque_bound` when the upper one is the drives' holding torque.
    pub fn new(
        config: &GovernorConfig,
        limits: (f64, f64),
        torque_bound: bool,
        drives: Option<DriveBand>,
        max_condition: f64,
    ) -> Self {
        let m = BAND_MARGIN * (limits.1 - limits.0);
        Self {
            horizon: config.horizon,
            band: (limits.0 + m, limits.1 - m),
            torque_bound,
            drives,
            max_condition,
        }
    }

    /// The sample at the given set point `raw` with the rotator `frame`: the offset's
    /// acceleration until the next sample and why (module doc).
    pub fn decide<P: Robot>(
        &self,
        params: &P,
        state: &GovernorState,
        raw: &TargetSample,
        frame: &RotatorFrame,
    ) -> Decision {
        let omega = 2.0 / self.horizon;
        let (e, e_dot) = (state.offset, state.rate);
        let wish = -e * (omega * omega) - e_dot * (2.0 * omega);
        let mut governed = GovernorState {
            accel: wish,
            ..*state
        }
        .apply(raw);
        governed = lean::leaned(params, &governed, frame);
        let Some(map) = TensionMap::at(params, &governed, frame, &wish) else {
            // no model at that pose (gimbal lock, a zero-length cable): hold the wish, say why
            return Decision {
                accel: wish,
                reason: REASON_GEOMETRY,
            };
        };
        let mut reason = 0;
        let mut wish = wish;
        if let Some(drives) = &self.drives {
            let (u, bits) = self.vertical_rate(params, drives, &map, &governed, state, &wish);
            wish[2] = (u - e_dot[2]) / VERTICAL_SETTLE;
            reason |= bits;
        }
        let (lo, hi) = self.band;
        let t_wish = map.tensions(&wish);
        let mut accel = wish;
        if t_wish.iter().any(|&t| t < lo || t > hi) {
            reason |= if t_wish.iter().any(|&t| t > hi) && self.torque_bound {
                REASON_TORQUE
            } else {
                REASON_REACH
            };
            if t_wish.iter().any(|&t| t < lo) {
                reason |= REASON_REACH;
            }
            let clamped = t_wish.map(|t| t.clamp(lo, hi));
            if let Some(start) = map.accel_of(&clamped) {
                accel = start;
                for group in GROUPS {
                    let mut d = Vector6::zeros();
                    for &i in group {
                        d[i] = wish[i] - accel[i];
                    }
                    let lambda = self.ratio(&map, &accel, &d);
                    accel += d * lambda;
                }
            }
        }
        if let Some(drives) = &self.drives {
            reason |= self.look_ahead(params, drives, &map, &governed, state, &mut accel, raw);
        }
        // the geometry's figure (an SVD) only where something shaped the set point: it says
        // whether the pose the governor holds is near singular
        if reason != 0 && map.condition() > 0.1 * self.max_condition {
            reason |= REASON_GEOMETRY;
        }
        Decision { accel, reason }
    }

    /// The largest lambda in [0, 1] that keeps the pulley cables' tensions T_c(accel +
    /// lambda d) within the band; a cable already outside it may not go further out. The
    /// spreader's cables are the allocation's second priority, which the offset (the
    /// end-effector's) does not govern: they are not checked here.
    fn ratio(&self, map: &TensionMap, accel: &Vector6, d: &Vector6) -> f64 {
        let (lo, hi) = self.band;
        let t0 = map.tensions(accel);
        let dt = map.g * d;
        let mut lambda: f64 = 1.0;
        for i in 0..6 {
            let (t, dti) = (t0[i], dt[i]);
            if dti > 0.0 {
                lambda = lambda.min(if t > hi { 0.0 } else { (hi - t) / dti });
            } else if dti < 0.0 {
                lambda = lambda.min(if t < lo { 0.0 } else { (lo - t) / dti });
            }
        }
        lambda.max(0.0)
    }

    /// The drives' band over the horizon: the line speeds and powers of the governed set
    /// point's velocity now and a horizon ahead, the given set point's own velocity held (its
    /// future is not the governor's to extrapolate: a wave's acceleration held for a horizon
    /// overshoots its speed) and the offset's moved at the chosen acceleration. Where they leave
    /// the band, the governed velocity on the axes it may give up is scaled back toward what
    /// the band allows, over a quarter of the horizon, as far as the tension band allows; then
    /// its height, where that keeps the set point above the given one (while the given one
    /// comes down). The bits of what binds.
    #[allow(clippy::too_many_arguments)]
    fn look_ahead<P: Robot>(
        &self,
        params: &P,
        drives: &DriveBand,
        map: &TensionMap,
        governed: &TargetSample,
        state: &GovernorState,
        accel: &mut Vector6,
        raw: &TargetSample,
    ) -> u8 {
        let h = self.horizon;
        let geometry = params.geometry();
        let config = Configuration::from_coordinates(&governed.x);
        let base = cable_lengths(geometry, &config);
        let excess = |accel: &Vector6| -> (f64, u8) {
            let tension = map.all(accel);
            let mut worst: f64 = 0.0;
            let mut bits = 0;
            for tau in [0.0, h] {
                let mut v = raw.v;
                shift(&mut v, &(state.rate + accel * tau));
                let speeds = line_speeds(geometry, &governed.x, &v, &base);
                for (i, s) in speeds.iter().enumerate() {
                    let over = s.abs() / (drives.speed_max * (1.0 - LATERAL_DRIVE_MARGIN));
                    if over > 1.0 {
                        bits |= REASON_SPEED;
                    }
                    worst = worst.max(over);
                    let p = tension[i].abs() * s.abs()
                        / (drives.power_max * (1.0 - LATERAL_DRIVE_MARGIN));
                    if p > 1.0 {
                        bits |= REASON_POWER;
                    }
                    worst = worst.max(p);
                }
            }
            (worst, bits)
        };
        let (worst, bits) = excess(accel);
        if bits == 0 {
            return 0;
        }
        let shaped = bits;
        let settle = 0.25 * h;
        let scaled = |accel: &Vector6, axes: &[usize]| {
            let mut b = *accel;
            for &i in axes {
                let v = raw.v[6 + i] + state.rate[i];
                b[i] = (v / worst - v) / settle;
            }
            b
        };
        let brake = scaled(accel, &[0, 1, 3, 4, 5]);
        self.brake_toward(map, accel, &brake, worst, bits, &excess);
        shaped
    }

    /// The offset's vertical rate u (m/s, z down) that the drives allow: the one that brings
    /// the set point back down to the given one over a horizon, within the interval of u where
    /// every cable's line speed o_i + s_i u stays within its speed and power limits (o_i the
    /// line speed of the governed velocity without the offset's vertical rate, s_i that of a
    /// unit vertical rate of both bodies), and never below the given set point (u <= 0 at no
    /// offset). Where the given set point comes down faster than the drives follow, the offset
    /// rises, and the given one meets it again on its way up: a one-sided rate limit, with no
    /// spring pulling the load down. With the bits of what binds.
    fn vertical_rate<P: Robot>(
        &self,
        params: &P,
        drives: &DriveBand,
        map: &TensionMap,
        governed: &TargetSample,
        state: &GovernorState,
        wish: &Vector6,
    ) -> (f64, u8) {
        let geometry = params.geometry();
        let x = &governed.x;
        let base = cable_lengths(geometry, &Configuration::from_coordinates(x));
        let mut fixed = governed.v;
        fixed[2] -= state.rate[2];
        fixed[8] -= state.rate[2];
        let o = line_speeds(geometry, x, &fixed, &base);
        let mut unit = Vector12::zeros();
        unit[2] = 1.0;
        unit[8] = 1.0;
        let s = line_speeds(geometry, x, &unit, &base);
        let tension = map.all(wish);
        let margin = 1.0 - DRIVE_MARGIN;
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let (mut lo_bit, mut hi_bit) = (0, 0);
        let mut stuck = 0;
        for i in 0..CABLES {
            let by_speed = drives.speed_max * margin;
            let by_power = drives.power_max * margin / tension[i].abs().max(1.0);
            let (limit, bit) = if by_power < by_speed {
                (by_power, REASON_POWER)
            } else {
                (by_speed, REASON_SPEED)
            };
            if s[i].abs() < 1e-9 {
                if o[i].abs() > limit {
                    stuck |= bit;
                }
                continue;
            }
            let (a, b) = ((-limit - o[i]) / s[i], (limit - o[i]) / s[i]);
            let (a, b) = (a.min(b), a.max(b));
            if a > lo {
                (lo, lo_bit) = (a, bit);
            }
            if b < hi {
                (hi, hi_bit) = (b, bit);
            }
        }
        let want = -state.offset[2] / self.horizon;
        let mut bits = stuck;
        let mut u = want;
        if lo <= hi {
            if u < lo {
                (u, bits) = (lo, bits | lo_bit);
            } else if u > hi {
                (u, bits) = (hi, bits | hi_bit);
            }
        } else {
            bits |= lo_bit | hi_bit;
        }
        // never below the given set point
        if state.offset[2] >= -SNAP && u > 0.0 {
            u = 0.0;
        }
        (u, bits)
    }

    /// Moves `accel` toward `brake` as far as the tension band allows, where that brings the
    /// drives back within their limits or lowers their worst excess by a tenth at least (a
    /// brake that hardly helps only moves the load off the task): the excess and bits after.
    fn brake_toward(
        &self,
        map: &TensionMap,
        accel: &mut Vector6,
        brake: &Vector6,
        worst: f64,
        bits: u8,
        excess: &dyn Fn(&Vector6) -> (f64, u8),
    ) -> (f64, u8) {
        let d = brake - *accel;
        let lambda = self.ratio(map, accel, &d);
        if lambda > 0.0 {
            let candidate = *accel + d * lambda;
            let after = excess(&candidate);
            if after.1 == 0 || after.0 < 0.9 * worst {
                *accel = candidate;
                return after;
            }
        }
        (worst, bits)
    }
}

/// The twelve tensions (cables 1-12, N) that following `target` exactly needs at the rotator
/// `frame`: J^-1 (M x_ddot_d + F + D) at the set point, the spreader leaned as the law leans
/// it. None where the model or J is singular there.
pub fn tensions_needed<P: Robot>(
    params: &P,
    target: &TargetSample,
    frame: &RotatorFrame,
) -> Option<Vector12> {
    let t = lean::leaned(params, target, frame);
    TensionMap::at(params, &t, frame, &Vector6::zeros()).map(|m| m.all(&Vector6::zeros()))
}

/// The twelve tensions as an affine map of the offset's acceleration at one governed pose:
/// the pulley cables' T_c = t0 + g e_ddot (module doc), and the spreader's cables'
/// T_b = upper^-1 (w_b - coupling T_c) = tb0 + gb e_ddot, the spreader's set point moving with
/// the offset's translation and yaw.
struct TensionMap {
    t0: Vector6,
    g: Matrix6<f64>,
    tb0: Vector6,
    gb: Matrix6<f64>,
    lower: Matrix6<f64>,
}

impl TensionMap {
    /// The map at the governed set point `governed` (its acceleration that of `accel`).
    fn at<P: Robot>(
        params: &P,
        governed: &TargetSample,
        frame: &RotatorFrame,
        accel: &Vector6,
    ) -> Option<Self> {
        let (x, v) = (&governed.x, &governed.v);
        let config = Configuration::from_coordinates(x);
        let model = RotatorFrameModel::with_configuration(params, &config, x, v, frame).ok()?;
        let d = disturbance(params, &config, x, v, frame);
        let w = model.m_mul(&governed.a) + model.f + d;
        let j = &model.j;
        let block = |k: usize| {
            let mut m = Matrix6::zeros();
            m.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(nalgebra::Matrix3::identity() * model.mass[k]));
            m.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&model.rot_block[k]);
            m
        };
        let (m_b, m_c) = (block(0), block(1));
        // the spreader moves with the offset's translation and yaw (`shift`)
        let mut m_bs = m_b;
        for c in [3, 4] {
            m_bs.column_mut(c).fill(0.0);
        }
        let lu = j.lower.lu();
        let g = lu.solve(&m_c)?;
        // the tensions at e_ddot = 0: the governed acceleration less the offset's part
        let w_c: Vector6 = w.fixed_rows::<6>(6).into_owned() - m_c * accel;
        let t0 = lu.solve(&w_c)?;
        let up = j.upper.lu();
        let w_b: Vector6 = w.fixed_rows::<6>(0).into_owned() - m_bs * accel;
        let tb0 = up.solve(&(w_b - j.coupling * t0))?;
        let gb = up.solve(&(m_bs - j.coupling * g))?;
        let finite = |m: &[f64]| m.iter().all(|t| t.is_finite());
        (finite(t0.as_slice())
            && finite(g.as_slice())
            && finite(tb0.as_slice())
            && finite(gb.as_slice()))
        .then_some(Self {
            t0,
            g,
            tb0,
            gb,
            lower: j.lower,
        })
    }

    /// The pulley cables' tensions (cables 7-12).
    fn tensions(&self, accel: &Vector6) -> Vector6 {
        self.t0 + self.g * accel
    }

    /// All twelve tensions, cables 1-12.
    fn all(&self, accel: &Vector6) -> Vector12 {
        let mut t = Vector12::zeros();
        t.fixed_rows_mut::<6>(0)
            .copy_from(&(self.tb0 + self.gb * accel));
        t.fixed_rows_mut::<6>(6).copy_from(&self.tensions(accel));
        t
    }

    /// The acceleration whose pulley tensions are `t`.
    fn accel_of(&self, t: &Vector6) -> Option<Vector6> {
        self.g.lu().solve(&(t - self.t0))
    }

    /// The 2-norm condition number of the end-effector's block (infinite when singular).
    fn condition(&self) -> f64 {
        let s = self.lower.singular_values();
        let (max, min) = (s.max(), s.min());
        if min > 0.0 {
            max / min
        } else {
            f64::INFINITY
        }
    }
}

/// The cables' length rates at pose `x` with coordinate rates `v` (m/s): central differences
/// of the lengths along v, `base` the lengths at x.
fn line_speeds(
    geometry: &crate::plant::Geometry,
    x: &Vector12,
    v: &Vector12,
    base: &[f64; CABLES],
) -> [f64; CABLES] {
    let delta = 1e-4;
    let ahead = cable_lengths(geometry, &Configuration::from_coordinates(&(x + v * delta)));
    let mut s = [0.0; CABLES];
    for i in 0..CABLES {
        s[i] = (ahead[i] - base[i]) / delta;
    }
    s
}
