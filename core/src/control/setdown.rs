//! Set-down: the controller hands the load's weight to the receiving deck on touchdown
//! (`contact.model` = 1; docs/control.md, "Set-down"). Both laws, and with `contact.model` = 0
//! nothing here runs.
//!
//! **When.** The simulation reads the contact monitor ([`crate::plant::contact::ContactMonitor`])
//! at the end of each call of its integrator (each communication step; with the reference
//! governor each of its 50 Hz pieces), never inside a step:
//! - tracking → set down when `contact.state` is touching or seated (the first corner in
//!   contact);
//! - set down → tracking when `contact.state` is clear again ([`crate::plant::contact::CLEAR_TIME`]
//!   without a corner touching: a bounce or the deck falling away) after the box was first
//!   seated; a bounce before that keeps it set down, the ramp bringing it back, while the
//!   task's set point aims the box at the deck (`crate::sim::contact::BOUNCE_AIM`). The rule is **follow
//!   down**: the law takes the set point back vertically at once, with its full weight support,
//!   and so follows the deck down to the task's set point on it; the next touch sets down again.
//!   Each such loss counts ([`SetDownState::losses`]).
//!
//! The outputs at the end of a call that changes the mode are evaluated anew in the new mode
//! (what a restore of that state evaluates), so a snapshot round-trips exactly.
//!
//! **What.** Set down since t_0, at a stage's time t, with the ramp's weight
//! r = smoothstep(min(1, (t - t_0) / `control.setdown_ramp`)) (3 r^2 - 2 r^3: no jump in the
//! tensions' rate at either end):
//! - the law stops tracking vertically: its end-effector z row sees no error (the set point's
//!   z, its rate and acceleration are the state's own, 0), so neither law's switching acts on it
//!   and super-twisting's integrator does not move on it;
//! - the demanded vertical force on C (row 8 of the wrench, +down in A) goes from the law's
//!   F_law to the hold-down force H over the ramp: (1 - r) F_law + r H, where
//!   H = T_h sum_i J_{8,i} is the pull of C's six pulley cables on it when each carries the
//!   hold-down tension T_h = lo + `control.setdown_margin`, lo the lowest tension the
//!   allocation keeps (`cable.tension_min` + `control.allocation_margin` with the feasible
//!   allocation, `cable.tension_min` with the exact one). The deck carries the rest of the
//!   weight;
//! - each of C's six pulley cables is kept at least at lo + r `control.setdown_margin` / 2 (a
//!   floor under the feasible allocation's per-cable bounds, with or without drives): the
//!   hold-down's own level less half its margin, so that the lateral and attitude rows have
//!   half the margin either side of T_h to share out. Without it the allocation put single
//!   cables at lo while the six summed to H, and a cable held at lo by a drive through an
//!   elastic wire went slack whenever its tension error (a few hundred newtons at sea) exceeded
//!   lo. The exact allocation has no bounds to raise;
//! - the law keeps the lateral placement and the attitude (C's other five rows) and the whole
//!   spreader (B's six rows): the spreader stays under control throughout;
//! - super-twisting's integrator is frozen on C's six rows (its rate there is 0) while set
//!   down: friction holds the box against the lateral error, and an integrator that kept
//!   integrating that error would wind up and throw the box when it lets go.
//!
//! The mode and its start time are part of the snapshot and of the FMU state.

use crate::control::allocation::Band;
use crate::plant::kinematics::{StructureMatrix, CABLES};

/// The default `control.setdown_ramp` (s).
pub const DEFAULT_RAMP: f64 = 2.0;

/// The default `control.setdown_margin` (N).
pub const DEFAULT_MARGIN: f64 = 100.0;

/// Words of [`SetDownState::words`].
pub const SETDOWN_WORDS: usize = 3;

/// `control.setdown_*`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetDownConfig {
    /// `control.setdown_ramp`: the time over which the tensions go down to the hold-down level
    /// (s).
    pub ramp: f64,
    /// `control.setdown_margin`: the hold-down tension above the allocation's lowest (N).
    pub margin: f64,
}

impl Default for SetDownConfig {
    fn default() -> Self {
        Self {
            ramp: DEFAULT_RAMP,
            margin: DEFAULT_MARGIN,
        }
    }
}

/// The set-down mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SetDownMode {
    /// The law tracks the set point (0).
    #[default]
    Tracking,
    /// Set down: the weight handed to the deck (1).
    SetDown,
}

/// The set-down's state: its mode, when it began, and the contacts lost while set down.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SetDownState {
    /// The mode.
    pub mode: SetDownMode,
    /// When the mode last became [`SetDownMode::SetDown`] (s; 0 before).
    pub since: f64,
    /// Contacts lost while set down (each a follow-down).
    pub losses: u32,
}

impl SetDownState {
    /// Whether the load is set down.
    #[inline(always)]
    pub fn engaged(&self) -> bool {
        self.mode == SetDownMode::SetDown
    }

    /// The ramp's weight r at time `t` with the ramp time `ramp` (module doc): 0 at the set-down,
    /// 1 from `ramp` after it on.
    #[inline]
    pub fn weight(&self, t: f64, ramp: f64) -> f64 {
        let s = ((t - self.since) / ramp).clamp(0.0, 1.0);
        s * s * (3.0 - 2.0 * s)
    }

    /// The next state at time `t` when the contact monitor reads `in_contact` (touching or
    /// seated); true when the mode changed.
    pub fn update(&mut self, in_contact: bool, t: f64) -> bool {
        match (self.mode, in_contact) {
            (SetDownMode::Tracking, true) => {
                self.mode = SetDownMode::SetDown;
                self.since = t;
                true
            }
            (SetDownMode::SetDown, false) => {
                self.mode = SetDownMode::Tracking;
                self.losses += 1;
                true
            }
            _ => false,
        }
    }

    /// The state as reals, for a saved state: the mode (0, 1), its start, the losses.
    pub fn words(&self) -> [f64; SETDOWN_WORDS] {
        [
            f64::from(u8::from(self.engaged())),
            self.since,
            f64::from(self.losses),
        ]
    }

    /// The state [`Self::words`] wrote; `Err` names what is impossible.
    pub fn from_words(w: &[f64; SETDOWN_WORDS]) -> Result<Self, String> {
        let mode = match w[0] {
            0.0 => SetDownMode::Tracking,
            1.0 => SetDownMode::SetDown,
            m => return Err(format!("set-down mode {m} is neither 0 nor 1")),
        };
        if !w[1].is_finite() {
            return Err(format!("set-down start {} is not finite", w[1]));
        }
        if !(w[2].fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&w[2])) {
            return Err(format!("set-down losses {} is not a count", w[2]));
        }
        Ok(Self {
            mode,
            since: w[1],
            losses: w[2] as u32,
        })
    }
}

/// What a set-down asks of one evaluation: the ramp's weight, the hold-down tension and the
/// pulley cables' floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetDown {
    /// The ramp's weight r (module doc), 0 to 1.
    pub weight: f64,
    /// The hold-down tension T_h (N).
    pub tension: f64,
    /// The least tension of each of C's six pulley cables (N): lo + r `control.setdown_margin`
    /// / 2 (module doc).
    pub floor: f64,
}

impl SetDown {
    /// The hold-down force H on C along A's z (N, +down: negative, the cables pull up) at the
    /// structure matrix `j`: C's six pulley cables at T_h.
    #[inline]
    pub fn hold_force(&self, j: &StructureMatrix) -> f64 {
        self.tension * j.lower.row(2).sum()
    }

    /// The demanded vertical force on C, row 8 of `wrench`, blended from the law's to H.
    #[inline]
    pub fn blend(&self, j: &StructureMatrix, vertical: f64) -> f64 {
        (1.0 - self.weight) * vertical + self.weight * self.hold_force(j)
    }

    /// `band` (the drives' per-cable bounds, or none) with the pulley cables' (7-12) lower
    /// bounds raised to [`Self::floor`].
    pub fn floored(&self, band: Option<&Band>) -> Band {
        let mut b = band.copied().unwrap_or(Band {
            lo: [f64::NEG_INFINITY; CABLES],
            hi: [f64::INFINITY; CABLES],
        });
        for lo in &mut b.lo[CABLES / 2..] {
            *lo = lo.max(self.floor);
        }
        b
    }
}
