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
//! **The tangential force** is Coulomb friction of `contact.friction` mu with a stick point per
//! corner, an elastoplastic law: a corner in contact is tied to a point of the deck, its stick
//! point s (in the deck's plane), by a tangential spring and damper,
//!
//!   F_t = -kappa (k_n u + c F_s v_t), clamped to |F_t| <= mu F_n,
//!
//! u the corner's offset from s in the deck's plane, v_t its velocity relative to the deck point
//! under it, F_s = k d^e the normal law's spring and k_n = e F_s / d its tangent stiffness at the
//! depth d. kappa = 2 (1 - nu) / (2 - nu) is Mindlin's ratio of the tangential to the normal
//! stiffness of an elastic contact (Mindlin 1949; Johnson, *Contact Mechanics*, 1985, Sec. 7.2),
//! taken at nu = 0.3 ([`TANGENTIAL_RATIO`]): the tangential law is the normal law's spring and
//! damping turned sideways, so it needs no figure of its own. At the end of each accepted
//! solver step the stick point of a corner whose spring pulls harder than mu F_n is dragged
//! after it to the spring's length at mu F_n (the corner **slides**); otherwise it stays where it
//! is (the corner **sticks**). A box held at any fraction f < 1 of its friction moves only the
//! spring's stretch, f mu F_n / (kappa k_n), and then stands still: no creep. A corner gets its
//! stick point where it stands at the end of its first step in contact, and loses it when it
//! leaves the deck. In that first step, with no stick point yet, its friction is the
//! regularised Coulomb law F_t = -mu F_n v_t / max(|v_t|, v_s), v_s the stick speed
//! (`contact.stick_speed`).
//!
//! A box **sticks** while no corner in contact slides; a test may read that from the stick
//! points, or as every corner slipping slower than `contact.stick_speed`
//! ([`ContactEval::sticks`]).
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

/// The default `contact.stick_speed` (m/s): the regularisation of a corner's friction before it
/// has a stick point, and the slip speed below which a test counts a corner as sticking.
pub const DEFAULT_STICK_SPEED: f64 = 0.01;

/// Poisson's ratio at which [`TANGENTIAL_RATIO`] is taken: steel's, 0.3 (no figure for timber
/// dunnage could be cited).
pub const POISSON: f64 = 0.3;

/// Mindlin's ratio 2 (1 - nu) / (2 - nu) of an elastic contact's tangential to normal stiffness,
/// at nu = [`POISSON`] (module doc): the tangential spring and damping are the normal law's times
/// this.
pub const TANGENTIAL_RATIO: f64 = 2.0 * (1.0 - POISSON) / (2.0 - POISSON);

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
        self.pressed(self.spring(depth), rate)
    }

    /// The normal force of a corner whose spring is `spring` (F_s = k d^e, d > 0), deepening
    /// at `rate`: the spring and its damping, never a pull.
    #[inline(always)]
    fn pressed(&self, spring: f64, rate: f64) -> f64 {
        (spring * (1.0 + self.damping * rate)).max(0.0)
    }

    /// The normal law's spring F_s = k d^e at the depth `depth` > 0.
    #[inline(always)]
    fn spring(&self, depth: f64) -> f64 {
        if self.exponent == 1.0 {
            self.stiffness * depth
        } else {
            self.stiffness * depth.powf(self.exponent)
        }
    }

    /// The tangential spring's stiffness kappa k_n = kappa e F_s / d at the depth `depth` > 0
    /// (N/m; module doc).
    #[inline]
    pub fn tangential_stiffness(&self, depth: f64) -> f64 {
        TANGENTIAL_RATIO * self.exponent * self.spring(depth) / depth
    }

    /// The friction on a corner tied to its stick point (module doc): at the depth `depth` > 0,
    /// where the normal law's spring is `spring` (k d^e), pressed with `normal` (N), `offset`
    /// from its stick point and slipping at `slip` (both in the deck's plane, in N): the spring
    /// and damper, clamped to mu F_n.
    #[inline]
    pub fn stick_force(
        &self,
        spring: f64,
        depth: f64,
        normal: f64,
        offset: &Vector3<f64>,
        slip: &Vector3<f64>,
    ) -> Vector3<f64> {
        let k = TANGENTIAL_RATIO * self.exponent * spring / depth;
        let c = TANGENTIAL_RATIO * self.damping * spring;
        let f = -(offset * k + slip * c);
        let limit = self.friction * normal;
        let size = f.norm();
        if size > limit {
            // sliding: the Coulomb force along the spring and damper's pull
            f * (limit / size)
        } else {
            f
        }
    }

    /// The friction on a corner with no stick point yet, pressed with `normal` (N) and slipping
    /// at `slip` (in the deck's plane): against the slip, mu F_n |v_t| / max(|v_t|, v_s) long.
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
    /// Where it is in the deck frame's coordinates (x, y along the deck; m).
    pub at: [f64; 2],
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
    /// The contact of the box fixed to C (moving as `c`) with the deck `deck`, its corners tied
    /// to the stick points `stick` (module doc).
    #[inline]
    pub fn evaluate(&self, c: &RigidMotion, deck: &DeckPlane, stick: &StickPoints) -> ContactEval {
        let n = deck.normal();
        let mut out = ContactEval::default();
        for ((corner, local), tie) in out.corners.iter_mut().zip(self.corners()).zip(&stick.0) {
            let arm = c.rotation * local;
            let p = c.position + arm;
            let q = deck.coordinates(&p);
            let depth = q.z;
            let rel = c.velocity + c.omega.cross(&arm) - deck.point_velocity(&p);
            let depth_rate = n.dot(&rel);
            corner.depth = depth;
            corner.depth_rate = depth_rate;
            corner.slip = rel - n * depth_rate;
            corner.at = [q.x, q.y];
            if depth <= 0.0 {
                continue;
            }
            // the spring once: the normal force and the stick point's friction both read it
            let spring = self.spring(depth);
            let normal = self.pressed(spring, depth_rate);
            corner.normal = normal;
            if normal > 0.0 {
                let friction = match tie {
                    Some([sx, sy]) => {
                        let offset = deck.rotation * Vector3::new(q.x - sx, q.y - sy, 0.0);
                        self.stick_force(spring, depth, normal, &offset, &corner.slip)
                    }
                    None => self.friction_force(normal, &corner.slip),
                };
                // the deck pushes up (against n) and drags against the slip
                let f = friction - n * normal;
                out.force += f;
                out.moment += arm.cross(&f);
            }
        }
        out
    }
}

/// Each bottom corner's stick point (x, y in the deck frame's coordinates), None while it has
/// none (module doc): the friction law's state, moved at the end of each accepted step
/// ([`ContactMonitor::update`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StickPoints(pub [Option<[f64; 2]>; CORNERS]);

impl StickPoints {
    /// No corner tied: every friction the regularised law's.
    pub const NONE: Self = Self([None; CORNERS]);

    /// The stick points after an accepted step that ended in `eval`, under the figures `cfg`
    /// (module doc): a corner off the deck loses its point, one new on it gets one where it is,
    /// and one whose spring pulls harder than mu F_n drags it to the spring's length at mu F_n.
    /// Returns the mean travel of the points kept (m; 0 when none is).
    pub fn slide(&mut self, eval: &ContactEval, cfg: &ContactConfig) -> f64 {
        let (mut travel, mut kept) = (0.0, 0u32);
        for (tie, corner) in self.0.iter_mut().zip(&eval.corners) {
            if !corner.touching() {
                *tie = None;
                continue;
            }
            let [x, y] = corner.at;
            let Some([sx, sy]) = *tie else {
                *tie = Some([x, y]);
                continue;
            };
            let (ux, uy) = (x - sx, y - sy);
            let stretch = ux.hypot(uy);
            let reach = cfg.friction * corner.normal / cfg.tangential_stiffness(corner.depth);
            kept += 1;
            if stretch > reach {
                let keep = reach / stretch;
                let next = [x - ux * keep, y - uy * keep];
                travel += (next[0] - sx).hypot(next[1] - sy);
                *tie = Some(next);
            }
        }
        if kept == 0 {
            0.0
        } else {
            travel / f64::from(kept)
        }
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
pub const MONITOR_WORDS: usize = 9 + 3 * CORNERS;

/// The discrete contact monitor, updated at the end of each accepted solver step
/// ([`Self::update`]):
///
/// - clear -> touching as soon as a corner touches; the first time, `impact_speed` is the
///   largest closing speed of the corners that touch then (the relative normal speed at first
///   contact; 0 when none is closing, as for a box that starts on the deck); a later time after the box was seated counts a re-hit (`rehits`);
/// - touching -> seated once all four corners have touched for [`SEAT_TIME`] without a break;
/// - touching or seated -> clear once no corner has touched for [`CLEAR_TIME`];
/// - seated -> touching once fewer than four corners have touched for [`CLEAR_TIME`];
/// - at every step the corners' stick points move ([`StickPoints::slide`]); while seated,
///   `slip` adds up their mean travel over the deck: how far the box has slid, not the
///   friction springs' stretch, which springs back.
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
    /// `contact.slip`: the stick points' mean travel over the deck while seated (m).
    pub slip: f64,
    /// Whether the box has been seated.
    pub was_seated: bool,
    /// How long all four corners have touched without a break (s).
    all_touching: f64,
    /// How long no corner has touched (s).
    none_touching: f64,
    /// How long fewer than four corners have touched (s).
    not_all_touching: f64,
    /// The friction's stick points.
    pub stick: StickPoints,
}

impl ContactMonitor {
    /// Moves the monitor over an accepted step of `dt` seconds that ended with the contact
    /// `eval`, under the figures `cfg`.
    pub fn update(&mut self, eval: &ContactEval, cfg: &ContactConfig, dt: f64) {
        let travel = self.stick.slide(eval, cfg);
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
                }
            }
            ContactState::Seated => {
                self.slip += travel;
                if self.none_touching >= CLEAR_TIME {
                    self.state = ContactState::Clear;
                } else if self.not_all_touching >= CLEAR_TIME {
                    self.state = ContactState::Touching;
                }
            }
        }
    }

    /// The monitor's words in the FMU state.
    pub fn words(&self) -> [f64; MONITOR_WORDS] {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let mut w = [0.0; MONITOR_WORDS];
        let head = [
            f64::from(self.state.code()),
            self.impact_speed,
            flag(self.impacted),
            f64::from(self.rehits),
            self.slip,
            flag(self.was_seated),
            self.all_touching,
            self.none_touching,
            self.not_all_touching,
        ];
        w[..9].copy_from_slice(&head);
        for (slot, tie) in w[9..].chunks_exact_mut(3).zip(&self.stick.0) {
            if let Some([x, y]) = tie {
                slot.copy_from_slice(&[1.0, *x, *y]);
            }
        }
        w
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
            stick: {
                let mut stick = StickPoints::NONE;
                for (tie, slot) in stick.0.iter_mut().zip(w[9..].chunks_exact(3)) {
                    if !(slot[1].is_finite() && slot[2].is_finite()) {
                        return Err(format!("contact monitor: a stick point at {slot:?}"));
                    }
                    *tie = flag(slot[0], "has a stick point")?.then_some([slot[1], slot[2]]);
                }
                stick
            },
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
        let at_xy = |z: f64, vz: f64, x: f64, y: f64| {
            let m = RigidMotion {
                position: Vector3::new(x, y, z - 0.8),
                rotation: Matrix3::identity(),
                velocity: Vector3::new(0.0, 0.0, vz),
                omega: Vector3::zeros(),
            };
            c.evaluate(&m, &deck, &StickPoints::NONE)
        };
        let at = |z: f64, vz: f64| at_xy(z, vz, 0.0, 0.0);
        let mut m = ContactMonitor::default();
        let dt = 0.01;
        m.update(&at(9.99, 1.0), &c, dt);
        assert_eq!(m.state, ContactState::Clear);
        m.update(&at(10.001, 1.5), &c, dt);
        assert_eq!(m.state, ContactState::Touching);
        assert_eq!(m.impact_speed, 1.5);
        assert!(m.stick.0.iter().all(Option::is_some));
        // a bounce of 0.1 s keeps it touching, and frees the stick points
        for _ in 0..10 {
            m.update(&at(9.95, 0.0), &c, dt);
        }
        assert_eq!(m.state, ContactState::Touching);
        assert_eq!(m.stick, StickPoints::NONE);
        for _ in 0..49 {
            m.update(&at(10.001, 0.0), &c, dt);
        }
        assert_eq!(m.state, ContactState::Touching);
        m.update(&at(10.001, 0.0), &c, dt);
        m.update(&at(10.001, 0.0), &c, dt);
        assert_eq!(m.state, ContactState::Seated);
        // seated, it slides 3 cm then 4 cm across: the stick points follow, less the spring's
        // stretch at mu F_n
        let e = at(10.001, 0.0);
        let reach = c.friction * e.corners[0].normal / c.tangential_stiffness(0.001);
        assert!(reach > 0.0 && reach < 1e-3, "{reach}");
        m.update(&at_xy(10.001, 0.0, 0.03, 0.0), &c, dt);
        assert!((m.slip - (0.03 - reach)).abs() < 1e-12, "{}", m.slip);
        m.update(&at_xy(10.001, 0.0, 0.03, 0.04), &c, dt);
        let second = reach.hypot(0.04) - reach;
        assert!(
            (m.slip - (0.03 - reach + second)).abs() < 1e-12,
            "{}",
            m.slip
        );
        // within the spring's stretch it sticks: no travel
        let before = m.slip;
        m.update(&at_xy(10.001, 0.0, 0.03, 0.04 - 0.5 * reach), &c, dt);
        assert_eq!(m.slip, before);
        // the words round-trip, stick points included
        let back = ContactMonitor::from_words(&m.words()).unwrap();
        assert_eq!(back, m);
        // lifted off for longer than the clear time, then down again: a re-hit
        for _ in 0..21 {
            m.update(&at(9.9, 0.0), &c, dt);
        }
        assert_eq!(m.state, ContactState::Clear);
        m.update(&at(10.001, 0.3), &c, dt);
        assert_eq!(
            (m.state, m.rehits, m.impact_speed),
            (ContactState::Touching, 1, 1.5)
        );
        let back = ContactMonitor::from_words(&m.words()).unwrap();
        assert_eq!(back, m);
        let mut bad = m.words();
        bad[0] = 3.0;
        assert!(ContactMonitor::from_words(&bad)
            .unwrap_err()
            .contains("state 3"));
        let mut bad = m.words();
        bad[9] = 0.5;
        assert!(ContactMonitor::from_words(&bad)
            .unwrap_err()
            .contains("stick point"));
        // a stick point with one coordinate not finite is damaged too, either coordinate
        for (k, v) in [(10, f64::NAN), (11, f64::INFINITY), (13, f64::NAN)] {
            let mut bad = m.words();
            bad[k] = v;
            let e = ContactMonitor::from_words(&bad).unwrap_err();
            assert!(e.contains("stick point"), "word {k} = {v}: {e}");
        }
    }

    #[test]
    fn a_tied_corner_is_held_by_its_spring_up_to_coulomb_and_slides_beyond() {
        let c = config();
        let depth = 0.004;
        let normal = c.normal_force(depth, 0.0);
        let k = c.tangential_stiffness(depth);
        // Mindlin's ratio at nu = 0.3, times the normal law's tangent stiffness e k d^(e - 1)
        assert!((TANGENTIAL_RATIO - 1.4 / 1.7).abs() < 1e-15);
        assert!((k - TANGENTIAL_RATIO * 1.5 * 1e6 * depth.sqrt()).abs() < 1e-6 * k);
        let still = Vector3::zeros();
        let small = Vector3::new(0.2 * c.friction * normal / k, 0.0, 0.0);
        let spring = normal; // at rest the normal force is the spring alone
        let f = c.stick_force(spring, depth, normal, &small, &still);
        assert!(
            (f.x + 0.2 * c.friction * normal).abs() < 1e-9 * normal,
            "{f}"
        );
        let far = Vector3::new(0.0, -3.0 * c.friction * normal / k, 0.0);
        let f = c.stick_force(spring, depth, normal, &far, &still);
        assert!((f.norm() - c.friction * normal).abs() < 1e-9 * normal);
        assert!(f.y > 0.0);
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
