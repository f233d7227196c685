//! The plant: Newton-Euler rigid-body dynamics of the spreader B and the end-effector C in the
//! inertial NED frame N, written independently of the controller's rotator-frame model.
//!
//! Each body has its position p and velocity v in N, a unit quaternion q (body to N, free of
//! gimbal lock; renormalized after each integrator step, so that the stage states in between
//! stand for the attitude of q / |q|) and its angular velocity w in body axes:
//!
//!   m dv/dt = m g + sum of cable forces,           dp/dt = v,
//!   I dw/dt = tau - w x (I w)  (Euler's equations), dq/dt = q (x) (0, w) / 2.
//!
//! The rotator only enters through the positions of its cable points A_i: its acceleration is
//! never used here, so the disturbance of the paper's model (Eq. 17-22) arises on its own.
//! Cables pull along their straight segments; a pulley cable carries the same tension on both
//! sides of its ideal pulley at C_k.
//!
//! Invariants the tests check: with zero tension a body falls freely (relative acceleration to
//! the rotator = g minus the rotator's); a torque-free body keeps its angular momentum in N.

use crate::euler::{euler_rate_matrix, euler_rates, euler_zyx};
use crate::plant::contact::RigidMotion;
use crate::plant::kinematics::{Configuration, Vector12, CABLES, MIN_CABLE_LENGTH};
use crate::plant::{Body, Geometry};
use crate::rotator::RotatorFrame;
use nalgebra::{Matrix3, Quaternion, SMatrix, SVector, UnitQuaternion, Vector3};

/// Length of the plant's state vector: per body p(3), v(3), q(4: w, i, j, k), w(3).
pub const STATE_LEN: usize = 26;
/// The plant's state vector.
pub type StateVector = SVector<f64, STATE_LEN>;

/// Offsets of the two bodies in the state vector.
const BODY: [usize; 2] = [0, 13];
/// Offsets within a body's part of the state vector: position p, velocity v, attitude q and
/// angular velocity w.
const P: usize = 0;
const V: usize = 3;
const Q: usize = 6;
const W: usize = 10;

/// The velocity entries of the state vector, v (3) then w (3) of the spreader, then of the
/// end-effector: the unknowns of the linearly implicit method (crate::sim's ROS34PW2 stages).
pub const VELOCITIES: [usize; 12] = {
    let mut out = [0; 12];
    let mut k = 0;
    while k < 2 {
        let mut i = 0;
        while i < 3 {
            out[6 * k + i] = BODY[k] + V + i;
            out[6 * k + 3 + i] = BODY[k] + W + i;
            i += 1;
        }
        k += 1;
    }
    out
};

/// One rigid body's state in N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// Position of the body origin in N (m).
    pub position: Vector3<f64>,
    /// Velocity in N (m/s).
    pub velocity: Vector3<f64>,
    /// Attitude: body to N.
    pub attitude: UnitQuaternion<f64>,
    /// Angular velocity in body axes (rad/s).
    pub omega: Vector3<f64>,
}

/// The rotation matrix of q / |q|.
///
/// The integrator's stage states (x + k dt/2) carry quaternions slightly off unit length, so q is
/// not assumed to be a unit quaternion; scaling the quadratic terms by 2 / |q|^2 keeps the matrix
/// orthogonal without the square root that normalizing q would take.
fn rotation_matrix(q: &Quaternion<f64>) -> Matrix3<f64> {
    let (w, i, j, k) = (q.w, q.i, q.j, q.k);
    let s = 2.0 / q.norm_squared();
    let (si, sj, sk) = (s * i, s * j, s * k);
    let (ii, jj, kk) = (si * i, sj * j, sk * k);
    let (ij, ik, jk) = (si * j, si * k, sj * k);
    let (wi, wj, wk) = (si * w, sj * w, sk * w);
    Matrix3::new(
        1.0 - (jj + kk),
        ij - wk,
        ik + wj,
        ij + wk,
        1.0 - (ii + kk),
        jk - wi,
        ik - wj,
        jk + wi,
        1.0 - (ii + jj),
    )
}

/// One body's state as the dynamics read it from the state vector: the quaternion as stored
/// (not renormalized) and its rotation matrix.
struct Pose {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    /// The stored quaternion, body to N.
    quaternion: Quaternion<f64>,
    /// The rotation of the normalized quaternion: body to N.
    rotation: Matrix3<f64>,
    /// Angular velocity in body axes.
    omega: Vector3<f64>,
}

impl Pose {
    fn read(x: &StateVector, o: usize) -> Self {
        let quaternion = Quaternion::new(x[o + Q], x[o + Q + 1], x[o + Q + 2], x[o + Q + 3]);
        Self {
            position: x.fixed_rows::<3>(o + P).into_owned(),
            velocity: x.fixed_rows::<3>(o + V).into_owned(),
            rotation: rotation_matrix(&quaternion),
            quaternion,
            omega: x.fixed_rows::<3>(o + W).into_owned(),
        }
    }

    /// Both bodies: [spreader, effector].
    fn both(x: &StateVector) -> [Self; 2] {
        [Self::read(x, BODY[0]), Self::read(x, BODY[1])]
    }
}

impl BodyState {
    fn read(x: &StateVector, o: usize) -> Self {
        let q = Quaternion::new(x[o + Q], x[o + Q + 1], x[o + Q + 2], x[o + Q + 3]);
        Self {
            position: x.fixed_rows::<3>(o + P).into_owned(),
            velocity: x.fixed_rows::<3>(o + V).into_owned(),
            attitude: UnitQuaternion::new_normalize(q),
            omega: x.fixed_rows::<3>(o + W).into_owned(),
        }
    }

    fn write(&self, x: &mut StateVector, o: usize) {
        x.fixed_rows_mut::<3>(o + P).copy_from(&self.position);
        x.fixed_rows_mut::<3>(o + V).copy_from(&self.velocity);
        let q = self.attitude.quaternion();
        x[o + Q] = q.w;
        x[o + Q + 1] = q.i;
        x[o + Q + 2] = q.j;
        x[o + Q + 3] = q.k;
        x.fixed_rows_mut::<3>(o + W).copy_from(&self.omega);
    }
}

/// The state of both platforms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantState {
    /// The state vector [spreader, effector].
    pub x: StateVector,
}

/// Forces and moments the cables apply, from one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableLoads {
    /// Cable lengths (m).
    pub length: [f64; CABLES],
    /// Cable length rates (m/s): the winch pay-out rate.
    pub length_rate: [f64; CABLES],
    /// Force of the cables on the rotator, in N (N).
    pub rotator_force: Vector3<f64>,
    /// Moment of the cables on the rotator about O_A, in N (N m).
    pub rotator_moment: Vector3<f64>,
}

/// The relative coordinates of the paper: x and x_dot of B and C in A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeState {
    /// x = [x_b, Psi_b, x_c, Psi_c].
    pub x: Vector12,
    /// dx/dt, with Euler angle rates for the angular coordinates.
    pub x_dot: Vector12,
}

impl PlantState {
    /// Places B and C at the relative coordinates `x` (in A), at rest relative to A.
    pub fn at_rest_relative(x: &Vector12, rotator: &RotatorFrame) -> Self {
        Self::from_relative(
            &RelativeState {
                x: *x,
                x_dot: Vector12::zeros(),
            },
            rotator,
        )
    }

    /// The inertial state of B and C at the relative coordinates and rates `rel` (in A).
    pub fn from_relative(rel: &RelativeState, frame: &RotatorFrame) -> Self {
        let rotator = &frame.motion;
        let r_a = frame.rotation;
        let w_a = frame.omega;
        let w_a_n = r_a * w_a;
        let mut s = StateVector::zeros();
        for (k, &o) in BODY.iter().enumerate() {
            let pos = rel.x.fixed_rows::<3>(6 * k).into_owned();
            let psi = rel.x.fixed_rows::<3>(6 * k + 3).into_owned();
            let vel = rel.x_dot.fixed_rows::<3>(6 * k).into_owned();
            let psi_dot = rel.x_dot.fixed_rows::<3>(6 * k + 3).into_owned();
            let r_rel = crate::euler::rotation_zyx(&psi);
            let r_n = r_a * r_rel;
            let arm = r_a * pos;
            let body = BodyState {
                position: rotator.position + arm,
                velocity: rotator.velocity + w_a_n.cross(&arm) + r_a * vel,
                attitude: UnitQuaternion::from_matrix(&r_n),
                omega: r_rel.transpose() * w_a + euler_rate_matrix(&psi) * psi_dot,
            };
            body.write(&mut s, o);
        }
        Self { x: s }
    }

    /// Body `k` (0 spreader, 1 effector).
    pub fn body(&self, k: usize) -> BodyState {
        BodyState::read(&self.x, BODY[k])
    }

    /// The position in N of body `k`'s origin (without reading, and normalizing, its attitude).
    pub fn position(&self, k: usize) -> Vector3<f64> {
        self.x.fixed_rows::<3>(BODY[k] + P).into_owned()
    }

    /// The end-effector's motion in N as the contact reads it: its origin, ^N R_C (of q / |q|,
    /// as the dynamics read a stage's state), its velocity and its angular velocity in N.
    #[inline]
    pub fn effector_motion(&self) -> RigidMotion {
        let c = Pose::read(&self.x, BODY[1]);
        RigidMotion {
            position: c.position,
            rotation: c.rotation,
            velocity: c.velocity,
            omega: c.rotation * c.omega,
        }
    }

    /// Renormalizes both quaternions (after each integrator step).
    pub fn normalize(&mut self) {
        for &o in &BODY {
            self.x.fixed_rows_mut::<4>(o + Q).normalize_mut();
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        // x * 0 is 0 for a finite x and NaN otherwise: one branch-free pass
        self.x.iter().fold(0.0, |z, v| z + v * 0.0) == 0.0
    }

    /// The paper's relative coordinates x, x_dot (in A).
    pub fn relative(&self, frame: &RotatorFrame) -> RelativeState {
        self.relative_with_configuration(frame).0
    }

    /// The relative coordinates together with the relative rotation matrices they came from.
    pub fn relative_with_configuration(
        &self,
        frame: &RotatorFrame,
    ) -> (RelativeState, Configuration) {
        let rotator = &frame.motion;
        let r_at = frame.rotation.transpose();
        let w_a = frame.omega;
        let mut x = Vector12::zeros();
        let mut x_dot = Vector12::zeros();
        let mut rot = [Matrix3::identity(); 2];
        for (k, b) in Pose::both(&self.x).iter().enumerate() {
            let rel = r_at * (b.position - rotator.position);
            let rel_dot = r_at * (b.velocity - rotator.velocity) - w_a.cross(&rel);
            let r_rel = r_at * b.rotation;
            let psi = euler_zyx(&r_rel);
            // angular velocity of the body relative to A, in body axes
            let w_rel = b.omega - r_rel.transpose() * w_a;
            let psi_dot = euler_rates(&r_rel, &w_rel);
            rot[k] = r_rel;
            x.fixed_rows_mut::<3>(6 * k).copy_from(&rel);
            x.fixed_rows_mut::<3>(6 * k + 3).copy_from(&psi);
            x_dot.fixed_rows_mut::<3>(6 * k).copy_from(&rel_dot);
            x_dot.fixed_rows_mut::<3>(6 * k + 3).copy_from(&psi_dot);
        }
        let config = Configuration {
            x_b: x.fixed_rows::<3>(0).into_owned(),
            r_b: rot[0],
            x_c: x.fixed_rows::<3>(6).into_owned(),
            r_c: rot[1],
        };
        (RelativeState { x, x_dot }, config)
    }
}

/// Cables of each kind: 1-6 run straight from the rotator to the spreader, 7-12 over a pulley.
const PER_KIND: usize = CABLES / 2;

/// One 3-vector per cable of a kind, stored axis by axis (a struct of arrays) so that the loops
/// over the cables compile to packed SIMD arithmetic, two cables at a time.
#[derive(Debug, Default, Clone, Copy)]
struct PerCable {
    x: [f64; PER_KIND],
    y: [f64; PER_KIND],
    z: [f64; PER_KIND],
}

impl PerCable {
    fn from_vectors(v: &[Vector3<f64>]) -> Self {
        let mut s = Self::default();
        for (i, v) in v.iter().enumerate() {
            s.set(i, v);
        }
        s
    }

    fn get(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.x[i], self.y[i], self.z[i])
    }

    fn set(&mut self, i: usize, v: &Vector3<f64>) {
        (self.x[i], self.y[i], self.z[i]) = (v.x, v.y, v.z);
    }

    /// The sum over the cables.
    fn sum(&self) -> Vector3<f64> {
        Vector3::new(sum6(&self.x), sum6(&self.y), sum6(&self.z))
    }
}

/// The sum of six numbers, added pairwise so that it vectorizes.
fn sum6(v: &[f64; PER_KIND]) -> f64 {
    (v[0] + v[2] + v[4]) + (v[1] + v[3] + v[5])
}

/// The cable anchor points of Table I in their bodies' axes, by cable kind.
#[derive(Debug, Clone)]
struct Anchors {
    /// Cables 1-6: rotator points A_i.
    direct_a: PerCable,
    /// Cables 1-6: spreader points B_i.
    direct_b: PerCable,
    /// Cables 7-12: rotator points A_i.
    pulley_a: PerCable,
    /// Cables 7-12: spreader points B_i.
    pulley_b: PerCable,
    /// Cables 7-12: end-effector pulleys C_k.
    pulley_c: PerCable,
}

impl Anchors {
    fn new(g: &Geometry) -> Self {
        let (direct, pulley) = (0..PER_KIND, PER_KIND..CABLES);
        Self {
            direct_a: PerCable::from_vectors(&g.rotator[direct.clone()]),
            direct_b: PerCable::from_vectors(&g.spreader[direct]),
            pulley_a: PerCable::from_vectors(&g.rotator[pulley.clone()]),
            pulley_b: PerCable::from_vectors(&g.spreader[pulley]),
            pulley_c: PerCable::from_vectors(&g.effector),
        }
    }
}

/// A rigid body's placement in N as the cable loops need it.
struct Placement<'p> {
    position: &'p Vector3<f64>,
    rotation: &'p Matrix3<f64>,
}

impl Placement<'_> {
    /// The arm in N from the body origin to the body point `local`, and the point itself.
    fn place(&self, local: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let arm = self.rotation * local;
        (arm, self.position + arm)
    }
}

/// The length of a cable segment `d` (m) and 1 / length: 0 for a segment shorter than
/// [`MIN_CABLE_LENGTH`], whose direction is undefined, so that it pulls nowhere and its length
/// rate is 0. Scaling by 1 / length takes one division per segment rather than three.
fn length_and_inverse(d: &Vector3<f64>) -> (f64, f64) {
    let length = d.norm();
    let inv_length = if length < MIN_CABLE_LENGTH {
        0.0
    } else {
        1.0 / length
    };
    (length, inv_length)
}

/// Force and moment on a body.
#[derive(Default, Clone, Copy)]
struct Wrench {
    force: Vector3<f64>,
    moment: Vector3<f64>,
}

/// Cable forces at six attachment points, one slot per cable of a kind, with their moments about
/// the body origin, both in N. A slot may collect the forces of two cables, each at its own arm.
#[derive(Default)]
struct PointForces {
    force: PerCable,
    moment: PerCable,
}

impl PointForces {
    fn set(&mut self, i: usize, arm: &Vector3<f64>, f: &Vector3<f64>) {
        self.force.set(i, f);
        self.moment.set(i, &arm.cross(f));
    }

    /// Adds a second force at the same point.
    fn add(&mut self, i: usize, arm: &Vector3<f64>, f: &Vector3<f64>) {
        self.force.set(i, &(self.force.get(i) + f));
        self.moment.set(i, &(self.moment.get(i) + arm.cross(f)));
    }

    /// The total, as a wrench about the body origin.
    fn total(&self) -> Wrench {
        Wrench {
            force: self.force.sum(),
            moment: self.moment.sum(),
        }
    }
}

/// The inertial plant: the bodies, gravity and the cable anchor points, copied out of the
/// parameters once (a simulation keeps one plant for its whole run).
#[derive(Debug, Clone)]
pub struct Plant {
    bodies: [Body; 2],
    gravity: f64,
    /// The anchor points of the geometry, laid out for the loops over the cables.
    anchors: Anchors,
}

impl Plant {
    /// A plant of the spreader and the end-effector under `gravity` (m/s2, +down in N), hung
    /// at the attachment points of `geometry` ([`crate::params::Params::plant`] makes one).
    pub fn new(spreader: Body, effector: Body, gravity: f64, geometry: &Geometry) -> Self {
        Self {
            bodies: [spreader, effector],
            gravity,
            anchors: Anchors::new(geometry),
        }
    }

    /// Cable wrenches on B and C: force in N and moment about the body origin in N.
    fn cable_wrenches(
        &self,
        bodies: &[Pose; 2],
        rotator: &RotatorFrame,
        tension: &Vector12,
    ) -> [Wrench; 2] {
        let (a, b, c) = placements(rotator, bodies);
        let an = &self.anchors;
        // Each loop runs over one cable kind with no dependence between the cables, so that it
        // vectorizes; the sums over the cables come after. Slot i of on_b collects the pulls of
        // cables i + 1 and i + 7 on the spreader.
        let mut on_b = PointForces::default();
        for i in 0..PER_KIND {
            let (_, a_pt) = a.place(&an.direct_a.get(i));
            let (arm_b, b_pt) = b.place(&an.direct_b.get(i));
            let d = a_pt - b_pt;
            let (_, inv) = length_and_inverse(&d);
            on_b.set(i, &arm_b, &(d * (tension[i] * inv)));
        }
        // a pulley cable pulls C_k toward A_i and toward B_i, and B_i toward C_k
        let mut on_c = PointForces::default();
        for i in 0..PER_KIND {
            let t = tension[PER_KIND + i];
            let (_, a_pt) = a.place(&an.pulley_a.get(i));
            let (arm_b, b_pt) = b.place(&an.pulley_b.get(i));
            let (arm_c, c_pt) = c.place(&an.pulley_c.get(i));
            let (up, down) = (a_pt - c_pt, b_pt - c_pt);
            let (_, inv_up) = length_and_inverse(&up);
            let (_, inv_down) = length_and_inverse(&down);
            let f_down = down * (t * inv_down);
            on_b.add(i, &arm_b, &-f_down);
            on_c.set(i, &arm_c, &(up * (t * inv_up) + f_down));
        }
        [on_b.total(), on_c.total()]
    }

    /// Lengths, length rates and the load on the rotator for the given tensions.
    pub fn cable_loads(
        &self,
        state: &PlantState,
        frame: &RotatorFrame,
        tension: &Vector12,
    ) -> CableLoads {
        let bodies = Pose::both(&state.x);
        let (a, b, c) = placements(frame, &bodies);
        let an = &self.anchors;
        let vel = PointVelocities::new(frame, &bodies);
        let mut length = [0.0; CABLES];
        let mut length_rate = [0.0; CABLES];
        // the pulls of the segments leaving the rotator, at its points A_i; slot i collects
        // cables i + 1 and i + 7
        let mut on_a = PointForces::default();
        for i in 0..PER_KIND {
            let (arm_a, a_pt) = a.place(&an.direct_a.get(i));
            let (arm_b, b_pt) = b.place(&an.direct_b.get(i));
            let d = a_pt - b_pt;
            let (l, inv) = length_and_inverse(&d);
            let rel_vel = vel.a(&arm_a) - vel.b(&arm_b);
            length[i] = l;
            length_rate[i] = d.dot(&rel_vel) * inv;
            on_a.set(i, &arm_a, &(d * (-tension[i] * inv)));
        }
        for i in 0..PER_KIND {
            let (arm_a, a_pt) = a.place(&an.pulley_a.get(i));
            let (arm_b, b_pt) = b.place(&an.pulley_b.get(i));
            let (arm_c, c_pt) = c.place(&an.pulley_c.get(i));
            let (up, down) = (a_pt - c_pt, b_pt - c_pt);
            let (l_up, inv_up) = length_and_inverse(&up);
            let (l_down, inv_down) = length_and_inverse(&down);
            let vel_c = vel.c(&arm_c);
            let up_vel = vel.a(&arm_a) - vel_c;
            let down_vel = vel.b(&arm_b) - vel_c;
            length[PER_KIND + i] = l_up + l_down;
            length_rate[PER_KIND + i] = up.dot(&up_vel) * inv_up + down.dot(&down_vel) * inv_down;
            on_a.add(i, &arm_a, &(up * (-tension[PER_KIND + i] * inv_up)));
        }
        let on_a = on_a.total();
        CableLoads {
            length,
            length_rate,
            rotator_force: on_a.force,
            rotator_moment: on_a.moment,
        }
    }

    /// The time derivative of the state on cables whose tensions follow from their lengths and
    /// length rates, `tension(i, L_i, dL_i/dt)` (elastic cables, `crate::plant::winch`), in one
    /// pass over the geometry: the derivative, the tensions and the length rates.
    pub fn derivative_elastic(
        &self,
        state: &PlantState,
        frame: &RotatorFrame,
        mut tension: impl FnMut(usize, f64, f64) -> f64,
    ) -> (StateVector, Vector12, [f64; CABLES]) {
        let bodies = Pose::both(&state.x);
        let (a, b, c) = placements(frame, &bodies);
        let an = &self.anchors;
        let vel = PointVelocities::new(frame, &bodies);
        let mut t = Vector12::zeros();
        let mut rate = [0.0; CABLES];
        let mut on_b = PointForces::default();
        for i in 0..PER_KIND {
            let (arm_a, a_pt) = a.place(&an.direct_a.get(i));
            let (arm_b, b_pt) = b.place(&an.direct_b.get(i));
            let d = a_pt - b_pt;
            let (l, inv) = length_and_inverse(&d);
            let rel_vel = vel.a(&arm_a) - vel.b(&arm_b);
            rate[i] = d.dot(&rel_vel) * inv;
            t[i] = tension(i, l, rate[i]);
            on_b.set(i, &arm_b, &(d * (t[i] * inv)));
        }
        let mut on_c = PointForces::default();
        for i in 0..PER_KIND {
            let k = PER_KIND + i;
            let (arm_a, a_pt) = a.place(&an.pulley_a.get(i));
            let (arm_b, b_pt) = b.place(&an.pulley_b.get(i));
            let (arm_c, c_pt) = c.place(&an.pulley_c.get(i));
            let (up, down) = (a_pt - c_pt, b_pt - c_pt);
            let (l_up, inv_up) = length_and_inverse(&up);
            let (l_down, inv_down) = length_and_inverse(&down);
            let vel_c = vel.c(&arm_c);
            let up_vel = vel.a(&arm_a) - vel_c;
            let down_vel = vel.b(&arm_b) - vel_c;
            rate[k] = up.dot(&up_vel) * inv_up + down.dot(&down_vel) * inv_down;
            t[k] = tension(k, l_up + l_down, rate[k]);
            let f_down = down * (t[k] * inv_down);
            on_b.add(i, &arm_b, &-f_down);
            on_c.set(i, &arm_c, &(up * (t[k] * inv_up) + f_down));
        }
        let dx = self.accelerations(&bodies, &[on_b.total(), on_c.total()]);
        (dx, t, rate)
    }

    /// The cables' geometric lengths (for cables 7-12 both segments), their rates, and the
    /// gradients of the rates in the bodies' velocities: column i is g_i with dL_i/dt = g_i . nu + (the
    /// rotator's share), nu = (v_B, w_B, v_C, w_C), the linear velocities in N and the angular
    /// ones in body axes (the state's own). By virtual work a tension T_i acts on the bodies as
    /// the generalized force -g_i T_i, which is what [`Self::derivative_elastic`] applies; the
    /// drives' linearly implicit stages ([`crate::sim`]) build the dashpots' Jacobian from g.
    pub fn rate_gradients(
        &self,
        state: &PlantState,
        frame: &RotatorFrame,
    ) -> ([f64; CABLES], [f64; CABLES], SMatrix<f64, 12, CABLES>) {
        let bodies = Pose::both(&state.x);
        let (a, b, c) = placements(frame, &bodies);
        let [spreader, effector] = &bodies;
        let an = &self.anchors;
        let vel = PointVelocities::new(frame, &bodies);
        let mut lengths = [0.0; CABLES];
        let mut rates = [0.0; CABLES];
        let mut g = SMatrix::<f64, 12, CABLES>::zeros();
        // d(u . (w x arm))/dw for w = R w_body: R^T (arm x u)
        let turn =
            |r: &Matrix3<f64>, arm: &Vector3<f64>, u: &Vector3<f64>| r.transpose() * arm.cross(u);
        for i in 0..PER_KIND {
            let (arm_a, a_pt) = a.place(&an.direct_a.get(i));
            let (arm_b, b_pt) = b.place(&an.direct_b.get(i));
            let d = a_pt - b_pt;
            let (l, inv) = length_and_inverse(&d);
            let u = d * inv;
            lengths[i] = l;
            rates[i] = u.dot(&(vel.a(&arm_a) - vel.b(&arm_b)));
            let mut col = g.column_mut(i);
            col.fixed_rows_mut::<3>(0).copy_from(&-u);
            col.fixed_rows_mut::<3>(3)
                .copy_from(&-turn(&spreader.rotation, &arm_b, &u));
        }
        for i in 0..PER_KIND {
            let k = PER_KIND + i;
            let (arm_a, a_pt) = a.place(&an.pulley_a.get(i));
            let (arm_b, b_pt) = b.place(&an.pulley_b.get(i));
            let (arm_c, c_pt) = c.place(&an.pulley_c.get(i));
            let (up, down) = (a_pt - c_pt, b_pt - c_pt);
            let (l_up, inv_up) = length_and_inverse(&up);
            let (l_down, inv_down) = length_and_inverse(&down);
            let (u_up, u_down) = (up * inv_up, down * inv_down);
            let sum = u_up + u_down;
            lengths[k] = l_up + l_down;
            let vel_c = vel.c(&arm_c);
            rates[k] = u_up.dot(&(vel.a(&arm_a) - vel_c)) + u_down.dot(&(vel.b(&arm_b) - vel_c));
            let mut col = g.column_mut(k);
            col.fixed_rows_mut::<3>(0).copy_from(&u_down);
            col.fixed_rows_mut::<3>(3)
                .copy_from(&turn(&spreader.rotation, &arm_b, &u_down));
            col.fixed_rows_mut::<3>(6).copy_from(&-sum);
            col.fixed_rows_mut::<3>(9)
                .copy_from(&-turn(&effector.rotation, &arm_c, &sum));
        }
        (lengths, rates, g)
    }

    /// The inverse of the bodies' mass matrix in the velocities of [`Self::rate_gradients`]
    /// (diagonal: masses, and principal inertias in body axes).
    pub fn inverse_mass(&self) -> SVector<f64, 12> {
        let mut m = SVector::<f64, 12>::zeros();
        for (k, body) in self.bodies.iter().enumerate() {
            m.fixed_rows_mut::<3>(6 * k).fill(1.0 / body.mass);
            m.fixed_rows_mut::<3>(6 * k + 3)
                .copy_from(&body.inertia.map(|i| 1.0 / i));
        }
        m
    }

    /// Adds a force `force` and a moment `moment` (about C's origin, both in N) on the
    /// end-effector, whose motion is `c` ([`PlantState::effector_motion`]), to the state's
    /// derivative `dx`: its acceleration F / m and its angular acceleration I^-1 (R^T M), which
    /// Euler's equations take linearly.
    #[inline]
    pub fn add_effector_wrench(
        &self,
        c: &RigidMotion,
        dx: &mut StateVector,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
    ) {
        let o = BODY[1];
        let body = &self.bodies[1];
        let acc = force / body.mass;
        let alpha = (c.rotation.transpose() * moment).component_div(&body.inertia);
        for i in 0..3 {
            dx[o + V + i] += acc[i];
            dx[o + W + i] += alpha[i];
        }
    }

    /// The time derivative of the state under the applied tensions.
    pub fn derivative(
        &self,
        state: &PlantState,
        rotator: &RotatorFrame,
        tension: &Vector12,
    ) -> StateVector {
        let bodies = Pose::both(&state.x);
        let wrenches = self.cable_wrenches(&bodies, rotator, tension);
        self.accelerations(&bodies, &wrenches)
    }

    /// The state's derivative of the bodies `bodies` under the cables' wrenches `wrenches` and
    /// gravity.
    #[inline(always)]
    fn accelerations(&self, bodies: &[Pose; 2], wrenches: &[Wrench; 2]) -> StateVector {
        let gravity = Vector3::new(0.0, 0.0, self.gravity);
        let mut dx = StateVector::zeros();
        for (k, body) in self.bodies.iter().enumerate() {
            let o = BODY[k];
            let s = &bodies[k];
            let acc = gravity + wrenches[k].force / body.mass;
            let tau = s.rotation.transpose() * wrenches[k].moment;
            let omega_dot = euler_equations(body, &s.omega, &tau);
            let q_dot = s.quaternion * Quaternion::from_imag(s.omega) * 0.5;
            dx.fixed_rows_mut::<3>(o + P).copy_from(&s.velocity);
            dx.fixed_rows_mut::<3>(o + V).copy_from(&acc);
            dx[o + Q] = q_dot.w;
            dx[o + Q + 1] = q_dot.i;
            dx[o + Q + 2] = q_dot.j;
            dx[o + Q + 3] = q_dot.k;
            dx.fixed_rows_mut::<3>(o + W).copy_from(&omega_dot);
        }
        dx
    }
}

/// The placements of the rotator, the spreader and the end-effector.
fn placements<'p>(
    rotator: &'p RotatorFrame,
    bodies: &'p [Pose; 2],
) -> (Placement<'p>, Placement<'p>, Placement<'p>) {
    let place = |position, rotation| Placement { position, rotation };
    (
        place(&rotator.motion.position, &rotator.rotation),
        place(&bodies[0].position, &bodies[0].rotation),
        place(&bodies[1].position, &bodies[1].rotation),
    )
}

/// The velocities of points of the rotator (A), the spreader (B) and the end-effector (C):
/// v + w x arm, with each body's angular velocity in N and the arm from its origin in N.
struct PointVelocities<'p> {
    v_a: &'p Vector3<f64>,
    w_a: Vector3<f64>,
    v_b: &'p Vector3<f64>,
    w_b: Vector3<f64>,
    v_c: &'p Vector3<f64>,
    w_c: Vector3<f64>,
}

impl<'p> PointVelocities<'p> {
    #[inline(always)]
    fn new(frame: &'p RotatorFrame, bodies: &'p [Pose; 2]) -> Self {
        let [spreader, effector] = bodies;
        Self {
            v_a: &frame.motion.velocity,
            w_a: frame.omega_n(),
            v_b: &spreader.velocity,
            w_b: spreader.rotation * spreader.omega,
            v_c: &effector.velocity,
            w_c: effector.rotation * effector.omega,
        }
    }
    #[inline(always)]
    fn a(&self, arm: &Vector3<f64>) -> Vector3<f64> {
        self.v_a + self.w_a.cross(arm)
    }
    #[inline(always)]
    fn b(&self, arm: &Vector3<f64>) -> Vector3<f64> {
        self.v_b + self.w_b.cross(arm)
    }
    #[inline(always)]
    fn c(&self, arm: &Vector3<f64>) -> Vector3<f64> {
        self.v_c + self.w_c.cross(arm)
    }
}

/// Euler's equations for principal inertia: dw/dt = I^-1 (tau - w x I w).
fn euler_equations(body: &Body, omega: &Vector3<f64>, tau: &Vector3<f64>) -> Vector3<f64> {
    let i = &body.inertia;
    let h = i.component_mul(omega);
    (tau - omega.cross(&h)).component_div(i)
}
