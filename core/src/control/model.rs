//! The controller's model: the paper's equations of motion in the rotator frame A,
//! M(x) x_ddot + F(x) + D(x, x_A) = J(x) T (Eqs. 17-26).
//!
//! x = [x_b, Psi_b, x_c, Psi_c] are the poses of the spreader B and the end-effector C relative
//! to A, in A. For each body (mass m, body inertia I, ^A R = R, P = P(Psi), omega = P dPsi/dt
//! its angular velocity relative to A in body axes, w_A and alpha_A the rotator's angular
//! velocity and acceleration in A):
//!
//! - force rows (Eq. 17): m x_ddot + m R_A^T (x_ddot_A + R_ddot_A x + 2 R_dot_A x_dot) - m R_A^T g,
//!   where R_A^T R_ddot_A x = alpha_A x x + w_A x (w_A x x) and R_A^T R_dot_A x_dot = w_A x x_dot;
//! - moment rows (Eqs. 21-22): R I P Psi_ddot + F_O + D_O, with
//!   F_O = R I dP dPsi + (R omega) x (R I omega) and
//!   D_O = I_A alpha_A + I_A (w_A x R omega) + (w_A + R omega) x I_A w_A + w_A x R I omega,
//!   I_A = R I R^T.
//!
//! D collects every term that depends on the rotator's motion, gravity included (erratum 6 (docs/errata.md):
//! printed Eq. 34 has the sign of the acceleration term wrong). The controller knows only its
//! gravity part, so [`RotatorFrameModel`] holds M, F, that part and J, and [`disturbance`]
//! evaluates the whole of D where it is wanted (the tests). The plant ([`crate::plant`]) is written
//! independently, in the inertial frame with quaternions; the tests show both give the same
//! accelerations.

use super::Robot;
use crate::euler::EulerTrig;
use crate::plant::kinematics::{Configuration, KinematicsError, StructureMatrix, Vector12};
use crate::plant::Body;
use crate::rotator::RotatorFrame;
use nalgebra::{Matrix3, Vector3};

/// The terms of Eq. (25) the controller knows at one state: M, F, the gravity part of D and J.
/// The rest of D, the rotator's motion, is the disturbance the sliding mode rejects; it is
/// evaluated on its own by [`disturbance`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotatorFrameModel {
    /// Masses of B and C: the translational blocks m I_3 of M.
    pub mass: [f64; 2],
    /// The rotational blocks R I P of M, for B and C. M is block diagonal.
    pub rot_block: [Matrix3<f64>; 2],
    /// Velocity terms F(x, x_dot) that do not depend on the rotator's motion.
    pub f: Vector12,
    /// The gravity part of D, -m R_A^T g on the force rows: the part the controller knows.
    pub d_gravity: Vector12,
    /// Structure matrix J(x).
    pub j: StructureMatrix,
}

/// One body's coordinates in x and x_dot, with the trigonometry of its angles.
struct BodyCoordinates {
    pos: Vector3<f64>,
    vel: Vector3<f64>,
    psi_dot: Vector3<f64>,
    /// ^A R of the body.
    r: Matrix3<f64>,
    trig: EulerTrig,
}

impl BodyCoordinates {
    /// Body `k` (0 spreader, 1 effector) of x, x_dot, with its rotation `r`.
    fn new(x: &Vector12, x_dot: &Vector12, k: usize, r: &Matrix3<f64>) -> Self {
        let o = 6 * k;
        let psi = x.fixed_rows::<3>(o + 3).into_owned();
        Self {
            pos: x.fixed_rows::<3>(o).into_owned(),
            vel: x_dot.fixed_rows::<3>(o).into_owned(),
            psi_dot: x_dot.fixed_rows::<3>(o + 3).into_owned(),
            r: *r,
            trig: EulerTrig::from_rotation(r, &psi),
        }
    }

    /// omega = P dPsi/dt: the angular velocity relative to A, in body axes.
    fn omega(&self) -> Vector3<f64> {
        self.trig.p() * self.psi_dot
    }
}

/// The rotator's motion in A coordinates, and gravity.
fn rotator_in_a<P: Robot>(params: &P, rotator: &RotatorFrame) -> [Vector3<f64>; 4] {
    let r_a_t = rotator.rotation.transpose();
    [
        r_a_t * rotator.motion.acceleration,
        rotator.omega,
        rotator.alpha,
        r_a_t * Vector3::new(0.0, 0.0, params.gravity()),
    ]
}

/// The bodies in the order of x: the spreader's parameters and rotation, the end-effector's.
fn bodies<'a, P: Robot>(
    params: &'a P,
    config: &'a Configuration,
) -> [(&'a Body, &'a Matrix3<f64>); 2] {
    [
        (params.spreader(), &config.r_b),
        (params.effector(), &config.r_c),
    ]
}

impl RotatorFrameModel {
    /// Evaluates M, F, the gravity term and J at x, x_dot for the given rotator motion.
    pub fn new<P: Robot>(
        params: &P,
        x: &Vector12,
        x_dot: &Vector12,
        rotator: &RotatorFrame,
    ) -> Result<Self, KinematicsError> {
        Self::with_configuration(
            params,
            &Configuration::from_coordinates(x),
            x,
            x_dot,
            rotator,
        )
    }

    /// As [`Self::new`], with the relative rotations of x already at hand.
    ///
    /// Moment rows, with omega and the inertia in body axes (R (a x b) = R a x R b):
    /// R I P Psi_ddot + F_O, where F_O = R (I dP dPsi + omega x I omega).
    pub fn with_configuration<P: Robot>(
        params: &P,
        config: &Configuration,
        x: &Vector12,
        x_dot: &Vector12,
        rotator: &RotatorFrame,
    ) -> Result<Self, KinematicsError> {
        let mut model = Self::zeros();
        model.update(params, config, x, x_dot, rotator)?;
        Ok(model)
    }

    /// A model with every term zero, to [`Self::update`].
    pub fn zeros() -> Self {
        Self {
            mass: [0.0; 2],
            rot_block: [Matrix3::zeros(); 2],
            f: Vector12::zeros(),
            d_gravity: Vector12::zeros(),
            j: StructureMatrix::zeros(),
        }
    }

    /// Re-evaluates the model in place at a new state (as [`Self::with_configuration`], without
    /// moving a kilobyte of terms around at every controller evaluation).
    #[inline]
    pub fn update<P: Robot>(
        &mut self,
        params: &P,
        config: &Configuration,
        x: &Vector12,
        x_dot: &Vector12,
        rotator: &RotatorFrame,
    ) -> Result<(), KinematicsError> {
        self.j.update(params.geometry(), config)?;
        self.mass = [params.spreader().mass, params.effector().mass];
        let gravity = rotator_in_a(params, rotator)[3];
        let model = self;
        for (k, (body, r)) in bodies(params, config).into_iter().enumerate() {
            let o = 6 * k;
            let b = BodyCoordinates::new(x, x_dot, k, r);
            let omega = b.omega();
            let i_omega = body.inertia.component_mul(&omega);
            let i_p_dot_psi_dot = body
                .inertia
                .component_mul(&(b.trig.p_dot(&b.psi_dot) * b.psi_dot));
            // R diag(I): R with its columns scaled
            let r_i = Matrix3::from_fn(|row, col| b.r[(row, col)] * body.inertia[col]);
            model.rot_block[k] = r_i * b.trig.p();
            model
                .f
                .fixed_rows_mut::<3>(o + 3)
                .copy_from(&(b.r * (i_p_dot_psi_dot + omega.cross(&i_omega))));
            model
                .d_gravity
                .fixed_rows_mut::<3>(o)
                .copy_from(&(-body.mass * gravity));
        }
        Ok(())
    }

    /// The full inertia matrix M(x).
    pub fn m(&self) -> crate::plant::kinematics::Matrix12 {
        let mut m = crate::plant::kinematics::Matrix12::zeros();
        for k in 0..2 {
            let o = 6 * k;
            m.fixed_view_mut::<3, 3>(o, o)
                .copy_from(&(Matrix3::identity() * self.mass[k]));
            m.fixed_view_mut::<3, 3>(o + 3, o + 3)
                .copy_from(&self.rot_block[k]);
        }
        m
    }

    /// M(x) v, block by block.
    #[inline]
    pub fn m_mul(&self, v: &Vector12) -> Vector12 {
        let mut out = Vector12::zeros();
        for k in 0..2 {
            let o = 6 * k;
            let lin = v.fixed_rows::<3>(o) * self.mass[k];
            let ang = self.rot_block[k] * v.fixed_rows::<3>(o + 3);
            out.fixed_rows_mut::<3>(o).copy_from(&lin);
            out.fixed_rows_mut::<3>(o + 3).copy_from(&ang);
        }
        out
    }

    /// The accelerations x_ddot = M^-1 (J T - F - D) for tensions T and the disturbance D of
    /// [`disturbance`], or None when M is singular (pitch at +-90 degrees, the Euler angles'
    /// gimbal lock).
    pub fn accelerations(&self, tension: &Vector12, d: &Vector12) -> Option<Vector12> {
        let rhs = self.j.wrench(tension) - self.f - d;
        let mut out = Vector12::zeros();
        for k in 0..2 {
            let o = 6 * k;
            let lin = rhs.fixed_rows::<3>(o) / self.mass[k];
            let ang = self.rot_block[k]
                .lu()
                .solve(&rhs.fixed_rows::<3>(o + 3).into_owned())?;
            out.fixed_rows_mut::<3>(o).copy_from(&lin);
            out.fixed_rows_mut::<3>(o + 3).copy_from(&ang);
        }
        Some(out)
    }
}

/// The disturbance D(x, x_A) of Eq. (25): every term from the rotator's motion, gravity
/// included, for the tests and analyses (the controller only knows the gravity part).
///
/// With w_b = R^T w_A and a_b = R^T alpha_A the rotator's rates in body axes, the moment rows
/// of the module doc become D_O = R (I a_b + I (w_b x omega) + (w_b + omega) x I w_b
/// + w_b x I omega).
pub fn disturbance<P: Robot>(
    params: &P,
    config: &Configuration,
    x: &Vector12,
    x_dot: &Vector12,
    rotator: &RotatorFrame,
) -> Vector12 {
    let [accel, w_a, alpha_a, gravity] = rotator_in_a(params, rotator);
    let mut d = Vector12::zeros();
    for (k, (body, r)) in bodies(params, config).into_iter().enumerate() {
        let o = 6 * k;
        let b = BodyCoordinates::new(x, x_dot, k, r);
        let m = body.mass;
        let d_x = m
            * (accel
                + alpha_a.cross(&b.pos)
                + w_a.cross(&w_a.cross(&b.pos))
                + 2.0 * w_a.cross(&b.vel))
            - m * gravity;
        let omega = b.omega();
        let (w_b, a_b) = (b.r.transpose() * w_a, b.r.transpose() * alpha_a);
        let inertia = |v: Vector3<f64>| body.inertia.component_mul(&v);
        let d_o = b.r
            * (inertia(a_b + w_b.cross(&omega))
                + (w_b + omega).cross(&inertia(w_b))
                + w_b.cross(&inertia(omega)));
        d.fixed_rows_mut::<3>(o).copy_from(&d_x);
        d.fixed_rows_mut::<3>(o + 3).copy_from(&d_o);
    }
    d
}
