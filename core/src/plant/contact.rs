//! Contact of the load with the receiving deck (`contact.model` = 1; docs/model.md, "Contact
//! with the deck").
//!
//! **The load** is a box fixed to the end-effector C: half sizes `contact.box.half_x|y|z` and
//! the offset of its centre from C's origin `contact.box.offset_x|y|z`, in C. Its bottom is
//! its +z face (C's z axis points down, as A's and N's do, when C is level), and the four
//! corners of that face are the points that meet the deck, numbered in C as
//! 1 (+x, +y), 2 (-x, +y), 3 (-x, -y), 4 (+x, -y).
//!
//! **The deck** is the plane through the landing point of the receiving deck's frame D with
//! D's z axis (its downward normal n) as normal ([`crate::deck`]); it moves with the deck's
//! pose and rates in A and with the rotator, and is put into N by [`DeckPlane::from_motion`].
//!
//! **The normal force** of a corner at the depth d = n . (P - O) below the deck plane (P the
//! corner, O the landing point, all in N) and the depth rate d' = n . (v_P - v_deck(P)) is
//! Hunt and Crossley's (1975) law,
//!
//!   F_n = max(0, k d^e (1 + c d')) for d > 0, and 0 otherwise,
//!
//! with `contact.stiffness` k (N/m^e, per corner), `contact.exponent` e and `contact.damping`
//! c (s/m): no force at first touch (d = 0), a damping that grows with the depth, and never a
//! pull (the clamp at 0 holds only when c d' < -1, a corner leaving faster than 1 / c).
//!
//! **The tangential force** is Coulomb friction of `contact.friction` mu, regularised below the
//! stick speed v_s (`contact.stick_speed`):
//!
//!   F_t = -mu F_n v_t / max(|v_t|, v_s),
//!
//! v_t the corner's velocity relative to the deck point under it, in the deck's plane. Below
//! v_s the friction is a viscous drag mu F_n / v_s that holds any tangential load below
//! mu F_n; at and above it, it is the Coulomb force mu F_n against the slip. A corner **sticks**
//! while |v_t| < v_s (its friction below the Coulomb limit) and **slides** otherwise; a box
//! sticks while all its corners in contact stick. The drag creeps: a box held by friction at
//! a fraction f < 1 of the Coulomb limit moves at f v_s.
//!
//! **The monitor** ([`ContactMonitor`]) reads the contact at the end of each accepted solver
//! step, never inside the stages, and keeps `contact.state`, `contact.impact_speed`,
//! `contact.rehits` and `contact.slip` with the hysteresis times [`SEAT_TIME`] and
//! [`CLEAR_TIME`].

use crate::deck::DeckMotion;
use crate::euler::{euler_rate_matrix, rotation_zyx};
use crate::rotator::RotatorFrame;
use nalgebra::{Matrix3, Vector3};

/// Corners of the box's bottom that meet the deck.
pub const CORNERS: usize = 4;

/// The default `contact.stick_speed` (m/s): below it the friction is a drag, not a slide.
pub const DEFAULT_STICK_SPEED: f64 = 0.01;

/// Time all four corners must stay in contact before the box counts as seated (s).
pub const SEAT_TIME: f64 = 0.5;

/// Time no corner may touch before the box counts as clear again, and time fewer than four
/// corners may touch before a seated box counts as only touching (s): bounces and chatter
/// shorter than this do not change the state.
pub const CLEAR_TIME: f64 = 0.2;

/// `contact.model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactModel {
    /// No contact: the load passes through the deck (default; the results of before, bit for
    /// bit).
    #[default]
    None,
    /// The load's box meets the receiving deck (`deck.*`).
    Deck,
}

/// The contact's figures (`contact.*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactConfig {
    /// `contact.model`.
    pub model: ContactModel,
    /// `contact.box.half_x|half_y|half_z`: the box's half sizes along C's axes (m); 0 = not
    /// given.
    pub half: [f64; 3],
    /// `contact.box.offset_x|offset_y|offset_z`: the box's centre from C's origin, in C (m).
    pub offset: [f64; 3],
    /// `contact.stiffness`: k of the normal law, per corner (N/m^e); 0 = not given.
    pub stiffness: f64,
    /// `contact.exponent`: e of the normal law (1 linear, 1.5 Hertz); 0 = not given.
    pub exponent: f64,
    /// `contact.damping`: c of the normal law (s/m); 0 = not given.
    pub damping: f64,
    /// `contact.friction`: the Coulomb coefficient mu (0: frictionless).
    pub friction: f64,
    /// `contact.stick_speed`: the regularisation speed v_s (m/s).
    pub stick_speed: f64,
}

impl Default for ContactConfig {
    fn default() -> Self {
        Self {
            model: ContactModel::None,
            half: [0.0; 3],
            offset: [0.0; 3],
            stiffness: 0.0,
            exponent: 0.0,
            damping: 0.0,
            friction: 0.0,
            stick_speed: DEFAULT_STICK_SPEED,
        }
    }
}

/// A figure of `contact.model` = 1 that is missing or out of its range: its name, its value
/// and the range it needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFigureError {
    /// The parameter.
    pub name: &'static str,
    /// Its value.
    pub value: f64,
    /// The range it needs.
    pub range: &'static str,
}

impl ContactConfig {
    /// Whether the contact is on.
    #[inline(always)]
    pub fn enabled(&self) -> bool {
        self.model == ContactModel::Deck
    }

    /// The figures `contact.model` = 1 needs, each with the range it must lie in; the first
    /// that does not is the error. With the model off nothing is needed.
    pub fn check(&self) -> Result<(), ContactFigureError> {
        if !self.enabled() {
            return Ok(());
        }
        let positive = |v: f64| v.is_finite() && v > 0.0;
        const POSITIVE: &str = "(0, inf): finite and positive; 0 = not given";
        let figures = [
            (
                "contact.box.half_x",
                self.half[0],
                POSITIVE,
                positive as fn(f64) -> bool,
            ),
            ("contact.box.half_y", self.half[1], POSITIVE, positive),
            ("contact.box.half_z", self.half[2], POSITIVE, positive),
            ("contact.stiffness", self.stiffness, POSITIVE, positive),
            (
                "contact.exponent",
                self.exponent,
                "[1, 3]: 1 linear, 1.5 Hertz; 0 = not given",
                |v| (1.0..=3.0).contains(&v),
            ),
            ("contact.damping", self.damping, POSITIVE, positive),
            (
                "contact.stick_speed",
                self.stick_speed,
                "(0, inf): finite and positive",
                positive,
            ),
        ];
        match figures.iter().find(|(_, v, _, ok)| !ok(*v)) {
            Some(&(name, value, range, _)) => Err(ContactFigureError { name, value, range }),
            None => Ok(()),
        }
    }

    /// The four bottom corners in C (module doc's numbering).
    pub fn corners(&self) -> [Vector3<f64>; CORNERS] {
        let [hx, hy, hz] = self.half;
        let c = self.centre();
        [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
            .map(|(sx, sy)| c + Vector3::new(sx * hx, sy * hy, hz))
    }

    /// The box's centre in C.
    pub fn centre(&self) -> Vector3<f64> {
        Vector3::from(self.offset)
    }

    /// The centre of the box's bottom face in C.
    pub fn bottom_centre(&self) -> Vector3<f64> {
        self.centre() + Vector3::new(0.0, 0.0, self.half[2])
    }

    /// The normal force of a corner at depth `depth` below the deck plane, deepening at
    /// `rate` (module doc): never negative, 0 above the deck.
    #[inline]
    pub fn normal_force(&self, depth: f64, rate: f64) -> f64 {
        if depth <= 0.0 {
            return 0.0;
        }
        let spring = if self.exponent == 1.0 {
            self.stiffness * depth
        } else {
            self.stiffness * depth.powf(self.exponent)
        };
        (spring * (1.0 + self.damping * rate)).max(0.0)
    }

    /// The friction on a corner pressed with `normal` (N) and slipping at `slip` (in the deck's
    /// plane): against the slip, mu F_n |v_t| / max(|v_t|, v_s) long.
    #[inline]
    pub fn friction_force(&self, normal: f64, slip: &Vector3<f64>) -> Vector3<f64> {
        let speed = slip.norm();
        let scale = self.friction * normal / speed.max(self.stick_speed);
        -slip * scale
    }
}

/// The receiving deck's plane at one instant, in N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckPlane {
    /// The landing point O in N (m).
    pub origin: Vector3<f64>,
    /// ^N R_D: the deck frame's axes in N; its z column is the deck's downward normal.
    pub rotation: Matrix3<f64>,
    /// The landing point's velocity in N (m/s).
    pub velocity: Vector3<f64>,
    /// The deck's angular velocity in N (rad/s).
    pub omega: Vector3<f64>,
}

impl DeckPlane {
    /// A deck at rest in N.
    pub fn still(origin: Vector3<f64>, rotation: Matrix3<f64>) -> Self {
        Self {
            origin,
            rotation,
            velocity: Vector3::zeros(),
            omega: Vector3::zeros(),
        }
    }

    /// The deck of the sample `deck` (in A) at time `t`, with the rotator's frame `frame` at
    /// `t`: its pose in A extrapolated with its rates ([`DeckMotion::pose_at`]), carried into N
    /// by the rotator's pose, its velocity and angular velocity the sum of the rotator's and
    /// the deck's own relative to A (its Euler angle rates through P(Psi), Eq. 2).
    pub fn from_motion(deck: &DeckMotion, frame: &RotatorFrame, t: f64) -> Self {
        let pose = deck.pose_at(t);
        let rate = deck.rate_at(t);
        let psi = Vector3::new(pose[3], pose[4], pose[5]);
        let psi_dot = Vector3::new(rate[3], rate[4], rate[5]);
        let r_ad = rotation_zyx(&psi);
        let r_na = &frame.rotation;
        let arm = r_na * Vector3::new(pose[0], pose[1], pose[2]);
        let w_a = frame.omega_n();
        let v_rel = Vector3::new(rate[0], rate[1], rate[2]);
        let w_rel = r_na * (r_ad * (euler_rate_matrix(&psi) * psi_dot));
        Self {
            origin: frame.motion.position + arm,
            rotation: r_na * r_ad,
            velocity: frame.motion.velocity + w_a.cross(&arm) + r_na * v_rel,
            omega: w_a + w_rel,
        }
    }

    /// The deck's downward unit normal n in N.
    #[inline]
    pub fn normal(&self) -> Vector3<f64> {
        self.rotation.column(2).into_owned()
    }

    /// The velocity in N of the deck's point at `p` (in N).
    #[inline]
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.velocity + self.omega.cross(&(p - self.origin))
    }

    /// The point `p` (in N) in the deck frame's coordinates: x, y along the deck, z the depth
    /// below it.
    #[inline]
    pub fn coordinates(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation.transpose() * (p - self.origin)
    }
}

/// The end-effector's motion in N, as the contact reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidMotion {
    /// C's origin in N (m).
    pub position: Vector3<f64>,
    /// ^N R_C.
    pub rotation: Matrix3<f64>,
    /// C's origin's velocity in N (m/s).
    pub velocity: Vector3<f64>,
    /// C's angular velocity in N (rad/s).
    pub omega: Vector3<f64>,
}

/// One corner's contact at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CornerContact {
    /// Depth below the deck plane along its normal (m; negative: the gap above it).
    pub depth: f64,
    /// Its rate (m/s; positive: closing).
    pub depth_rate: f64,
    /// The normal force (N, never negative).
    pub normal: f64,
    /// The corner's velocity relative to the deck point under it, in the deck's plane (in N).
    pub slip: Vector3<f64>,
}

impl CornerContact {
    /// Whether the corner is at or below the deck plane.
    #[inline]
    pub fn touching(&self) -> bool {
        self.depth > 0.0
    }
}

/// The contact of the box with the deck at one instant: per corner, and the wrench on C.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactEval {
    /// The four corners (module doc's numbering).
    pub corners: [CornerContact; CORNERS],
    /// The deck's force on C, in N (N).
    pub force: Vector3<f64>,
    /// Its moment about C's origin, in N (N m).
    pub moment: Vector3<f64>,
}

impl ContactEval {
    /// Whether any corner touches the deck: the per-evaluation contact state.
    #[inline]
    pub fn touching(&self) -> bool {
        self.corners.iter().any(CornerContact::touching)
    }

    /// How many corners touch.
    pub fn corners_touching(&self) -> usize {
        self.corners.iter().filter(|c| c.touching()).count()
    }

    /// Whether every corner in contact sticks (slips slower than `stick_speed`).
    pub fn sticks(&self, stick_speed: f64) -> bool {
        self.corners
            .iter()
            .filter(|c| c.touching())
            .all(|c| c.slip.norm() < stick_speed)
    }
}

impl ContactConfig {
    /// The contact of the box fixed to C (moving as `c`) with the deck `deck`.
    #[inline]
    pub fn evaluate(&self, c: &RigidMotion, deck: &DeckPlane) -> ContactEval {
        let n = deck.normal();
        let mut out = ContactEval::default();
        for (corner, local) in out.corners.iter_mut().zip(self.corners()) {
            let arm = c.rotation * local;
            let p = c.position + arm;
            let depth = n.dot(&(p - deck.origin));
            let rel = c.velocity + c.omega.cross(&arm) - deck.point_velocity(&p);
            let depth_rate = n.dot(&rel);
            corner.depth = depth;
            corner.depth_rate = depth_rate;
            corner.slip = rel - n * depth_rate;
            if depth <= 0.0 {
                continue;
            }
            let normal = self.normal_force(depth, depth_rate);
            corner.normal = normal;
            if normal > 0.0 {
                // the deck pushes up (against n) and drags against the slip
                let f = self.friction_force(normal, &corner.slip) - n * normal;
                out.force += f;
                out.moment += arm.cross(&f);
            }
        }
        out
    }
}

/// `contact.state`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactState {
    /// No corner has touched for [`CLEAR_TIME`] (or none ever has).
    #[default]
    Clear,
    /// A corner touches, or touched less than [`CLEAR_TIME`] ago.
    Touching,
    /// All four corners have touched for [`SEAT_TIME`], and not fewer than four for
    /// [`CLEAR_TIME`] since.
    Seated,
}

impl ContactState {
    /// The output's code: 0 clear, 1 touching, 2 seated.
    pub fn code(self) -> i32 {
        match self {
            ContactState::Clear => 0,
            ContactState::Touching => 1,
            ContactState::Seated => 2,
        }
    }
}

/// Words of a [`ContactMonitor`] in the FMU state.
pub const MONITOR_WORDS: usize = 12;

/// The discrete contact monitor, updated at the end of each accepted solver step
/// ([`Self::update`]):
///
/// - clear -> touching as soon as a corner touches; the first time, `impact_speed` is the
///   largest closing speed of the corners that touch then (the relative normal speed at first
///   contact; 0 when none is closing, as for a box that starts on the deck); a later time after the box was seated counts a re-hit (`rehits`);
/// - touching -> seated once all four corners have touched for [`SEAT_TIME`] without a break;
/// - touching or seated -> clear once no corner has touched for [`CLEAR_TIME`];
/// - seated -> touching once fewer than four corners have touched for [`CLEAR_TIME`];
/// - while seated, `slip` adds up the path of the box's bottom centre over the deck (its travel
///   in the deck's plane, relative to the deck).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactMonitor {
    /// `contact.state`.
    pub state: ContactState,
    /// `contact.impact_speed`: the closing speed at the first contact (m/s; 0 before it).
    pub impact_speed: f64,
    /// Whether the first contact has happened.
    pub impacted: bool,
    /// `contact.rehits`: clear -> touching transitions after the box was first seated.
    pub rehits: u32,
    /// `contact.slip`: the bottom centre's travel over the deck while seated (m).
    pub slip: f64,
    /// Whether the box has been seated.
    pub was_seated: bool,
    /// How long all four corners have touched without a break (s).
    all_touching: f64,
    /// How long no corner has touched (s).
    none_touching: f64,
    /// How long fewer than four corners have touched (s).
    not_all_touching: f64,
    /// The bottom centre's deck coordinates (x, y) at the last step while seated.
    last_point: Option<[f64; 2]>,
}

impl ContactMonitor {
    /// Moves the monitor over an accepted step of `dt` seconds that ended with the contact
    /// `eval` and the box's bottom centre at `point` (x, y in the deck frame).
    pub fn update(&mut self, eval: &ContactEval, point: [f64; 2], dt: f64) {
        let n = eval.corners_touching();
        let timer = |t: &mut f64, on: bool| *t = if on { *t + dt } else { 0.0 };
        timer(&mut self.all_touching, n == CORNERS);
        timer(&mut self.none_touching, n == 0);
        timer(&mut self.not_all_touching, n < CORNERS);
        match self.state {
            ContactState::Clear => {
                if n > 0 {
                    self.state = ContactState::Touching;
                    if !self.impacted {
                        self.impacted = true;
                        self.impact_speed = eval
                            .corners
                            .iter()
                            .filter(|c| c.touching())
                            .map(|c| c.depth_rate)
                            .fold(0.0, f64::max);
                    } else if self.was_seated {
                        self.rehits += 1;
                    }
                }
            }
            ContactState::Touching => {
                if self.none_touching >= CLEAR_TIME {
                    self.state = ContactState::Clear;
                } else if self.all_touching >= SEAT_TIME {
                    self.state = ContactState::Seated;
                    self.was_seated = true;
                    self.last_point = Some(point);
                }
            }
            ContactState::Seated => {
                if let Some([x, y]) = self.last_point {
                    self.slip += (point[0] - x).hypot(point[1] - y);
                }
                self.last_point = Some(point);
                if self.none_touching >= CLEAR_TIME {
                    self.state = ContactState::Clear;
                    self.last_point = None;
                } else if self.not_all_touching >= CLEAR_TIME {
                    self.state = ContactState::Touching;
                    self.last_point = None;
                }
            }
        }
    }

    /// The monitor's words in the FMU state.
    pub fn words(&self) -> [f64; MONITOR_WORDS] {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let [lx, ly] = self.last_point.unwrap_or([0.0; 2]);
        [
            f64::from(self.state.code()),
            self.impact_speed,
            flag(self.impacted),
            f64::from(self.rehits),
            self.slip,
            flag(self.was_seated),
            self.all_touching,
            self.none_touching,
            self.not_all_touching,
            flag(self.last_point.is_some()),
            lx,
            ly,
        ]
    }

    /// The monitor [`Self::words`] wrote; `Err` names what is impossible.
    pub fn from_words(w: &[f64; MONITOR_WORDS]) -> Result<Self, String> {
        let flag = |v: f64, what: &str| match v {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(format!("contact monitor: {what} = {v}, not 0 or 1")),
        };
        let state = match w[0] {
            0.0 => ContactState::Clear,
            1.0 => ContactState::Touching,
            2.0 => ContactState::Seated,
            v => return Err(format!("contact monitor: state {v}, not 0, 1 or 2")),
        };
        let rehits = w[3];
        if !(rehits >= 0.0 && rehits <= f64::from(u32::MAX) && rehits.fract() == 0.0) {
            return Err(format!("contact monitor: {rehits} re-hits"));
        }
        let timers = [w[1], w[4], w[6], w[7], w[8]];
        if timers.iter().any(|t| !(t.is_finite() && *t >= 0.0)) {
            return Err(format!(
                "contact monitor: a speed, slip or time that is negative: {timers:?}"
            ));
        }
        Ok(Self {
            state,
            impact_speed: w[1],
            impacted: flag(w[2], "impacted")?,
            rehits: rehits as u32,
            slip: w[4],
            was_seated: flag(w[5], "was seated")?,
            all_touching: w[6],
            none_touching: w[7],
            not_all_touching: w[8],
            last_point: flag(w[9], "has a seating point")?.then_some([w[10], w[11]]),
        })
    }
}

/// The rebound speed of Hunt and Crossley's law for a mass that meets a still plane at
/// `speed` with the damping `damping` (c, s/m), with no other force during the contact: the
/// first integral of m v dv/dd = -k d^e (1 + c v) from d = 0 back to d = 0,
///
///   c v_in - ln(1 + c v_in) = -c v_out - ln(1 - c v_out),
///
/// solved for v_out by bisection. It holds for any stiffness and exponent (they cancel), and
/// gives the coefficient of restitution v_out / v_in the law implies.
pub fn hunt_crossley_rebound_speed(speed: f64, damping: f64) -> f64 {
    let a = damping * speed;
    let target = a - a.ln_1p();
    // -b - ln(1 - b) rises from 0 at b = 0 to infinity at b = 1
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if -mid - (-mid).ln_1p() < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) / damping
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> ContactConfig {
        ContactConfig {
            model: ContactModel::Deck,
            half: [1.0, 2.0, 0.5],
            offset: [0.1, 0.0, 0.3],
            stiffness: 1e6,
            exponent: 1.5,
            damping: 0.5,
            friction: 0.4,
            stick_speed: 0.01,
        }
    }

    #[test]
    fn the_normal_force_never_pulls_and_vanishes_above_the_deck() {
        let c = config();
        assert_eq!(c.normal_force(-0.01, 5.0), 0.0);
        assert_eq!(c.normal_force(0.0, 5.0), 0.0);
        let f = c.normal_force(0.01, 0.0);
        assert!((f - 1e6 * 0.01f64.powf(1.5)).abs() < 1e-9);
        // leaving faster than 1 / c: clamped at 0, not a pull
        assert_eq!(c.normal_force(0.01, -3.0), 0.0);
        assert!(c.normal_force(0.01, 1.0) > f);
    }

    #[test]
    fn friction_is_a_drag_below_the_stick_speed_and_coulomb_above() {
        let c = config();
        let slow = c.friction_force(1000.0, &Vector3::new(0.005, 0.0, 0.0));
        assert!((slow.x + 0.4 * 1000.0 * 0.5).abs() < 1e-9);
        let fast = c.friction_force(1000.0, &Vector3::new(0.0, -3.0, 0.0));
        assert!((fast.y - 400.0).abs() < 1e-9);
        assert_eq!(
            c.friction_force(1000.0, &Vector3::zeros()),
            Vector3::zeros()
        );
    }

    #[test]
    fn the_corners_are_the_bottom_face_of_the_box() {
        let c = config();
        let k = c.corners();
        assert_eq!(k[0], Vector3::new(1.1, 2.0, 0.8));
        assert_eq!(k[2], Vector3::new(-0.9, -2.0, 0.8));
        assert_eq!(c.bottom_centre(), Vector3::new(0.1, 0.0, 0.8));
    }

    #[test]
    fn a_deck_sample_moves_with_the_rotator_and_its_own_rates() {
        use crate::rotator::RotatorMotion;
        let mut r = RotatorMotion::at_rest();
        r.position = Vector3::new(1.0, 2.0, 3.0);
        r.attitude_rate = Vector3::new(0.0, 0.0, 0.2);
        let frame = RotatorFrame::new(&r);
        let deck = DeckMotion {
            t0: 0.0,
            pose: [5.0, 0.0, 10.0, 0.0, 0.0, 0.0],
            rate: [0.0, 0.0, -0.5, 0.1, 0.0, 0.0],
            acc: [0.0; 6],
        };
        let p = DeckPlane::from_motion(&deck, &frame, 0.0);
        assert!((p.origin - Vector3::new(6.0, 2.0, 13.0)).norm() < 1e-12);
        // the rotator's yaw rate swings the landing point sideways, the deck heaves up
        assert!((p.velocity - Vector3::new(0.0, 1.0, -0.5)).norm() < 1e-12);
        assert!((p.omega - Vector3::new(0.1, 0.0, 0.2)).norm() < 1e-12);
        // a finite difference of the extrapolated pose agrees (the rotator still, here)
        let still = RotatorFrame::new(&RotatorMotion::at_rest());
        let (a, b) = (
            DeckPlane::from_motion(&deck, &still, 0.0),
            DeckPlane::from_motion(&deck, &still, 1e-6),
        );
        let fd = (b.origin - a.origin) / 1e-6;
        assert!((fd - a.velocity).norm() < 1e-6);
    }

    #[test]
    fn the_monitor_seats_after_its_time_and_ignores_short_bounces() {
        let c = config();
        let deck = DeckPlane::still(Vector3::new(0.0, 0.0, 10.0), Matrix3::identity());
        let at = |z: f64, vz: f64| {
            let m = RigidMotion {
                position: Vector3::new(0.0, 0.0, z - 0.8),
                rotation: Matrix3::identity(),
                velocity: Vector3::new(0.0, 0.0, vz),
                omega: Vector3::zeros(),
            };
            c.evaluate(&m, &deck)
        };
        let mut m = ContactMonitor::default();
        let dt = 0.01;
        m.update(&at(9.99, 1.0), [0.0; 2], dt);
        assert_eq!(m.state, ContactState::Clear);
        m.update(&at(10.001, 1.5), [0.0; 2], dt);
        assert_eq!(m.state, ContactState::Touching);
        assert_eq!(m.impact_speed, 1.5);
        // a bounce of 0.1 s keeps it touching
        for _ in 0..10 {
            m.update(&at(9.95, 0.0), [0.0; 2], dt);
        }
        assert_eq!(m.state, ContactState::Touching);
        for _ in 0..49 {
            m.update(&at(10.001, 0.0), [0.0; 2], dt);
        }
        assert_eq!(m.state, ContactState::Touching);
        m.update(&at(10.001, 0.0), [0.0; 2], dt);
        m.update(&at(10.001, 0.0), [0.0; 2], dt);
        assert_eq!(m.state, ContactState::Seated);
        // seated, it slides 3 cm then 4 cm across
        m.update(&at(10.001, 0.0), [0.03, 0.0], dt);
        m.update(&at(10.001, 0.0), [0.03, 0.04], dt);
        assert!((m.slip - 0.07).abs() < 1e-15);
        // lifted off for longer than the clear time, then down again: a re-hit
        for _ in 0..21 {
            m.update(&at(9.9, 0.0), [0.0; 2], dt);
        }
        assert_eq!(m.state, ContactState::Clear);
        m.update(&at(10.001, 0.3), [0.0; 2], dt);
        assert_eq!(
            (m.state, m.rehits, m.impact_speed),
            (ContactState::Touching, 1, 1.5)
        );
        // the words round-trip
        let back = ContactMonitor::from_words(&m.words()).unwrap();
        assert_eq!(back, m);
        let mut bad = m.words();
        bad[0] = 3.0;
        assert!(ContactMonitor::from_words(&bad)
            .unwrap_err()
            .contains("state 3"));
    }

    #[test]
    fn the_rebound_of_an_undamped_law_is_the_impact_and_damping_lowers_it() {
        let v = hunt_crossley_rebound_speed(3.0, 1e-9);
        assert!((v - 3.0).abs() < 1e-6);
        let e = hunt_crossley_rebound_speed(3.0, 0.2) / 3.0;
        assert!(e > 0.6 && e < 0.8, "{e}");
        // for small c v, e = 1 - (2/3) c v to first order (Hunt and Crossley)
        let e = hunt_crossley_rebound_speed(0.01, 1.0) / 0.01;
        assert!((e - (1.0 - 2.0 / 3.0 * 0.01)).abs() < 1e-4, "{e}");
    }

    #[test]
    fn figures_are_refused_by_name_only_when_the_model_is_on() {
        let mut c = ContactConfig::default();
        assert!(c.check().is_ok());
        c.model = ContactModel::Deck;
        let e = c.check().unwrap_err();
        assert_eq!((e.name, e.value), ("contact.box.half_x", 0.0));
        let mut c = config();
        c.exponent = 0.5;
        let e = c.check().unwrap_err();
        assert_eq!(e.name, "contact.exponent");
        assert!(e.range.starts_with("[1, 3]"));
    }
}
