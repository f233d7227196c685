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
//! D collects every term that depends on the rotator's motion, gravity included (erratum 6:
//! printed Eq. 34 has the sign of the acceleration term wrong). The plant (`plant.rs`) is written
//! independently, in the inertial frame with quaternions; the tests show both give the same
//! accelerations.

use crate::kinematics::{
    euler_rate_matrix, euler_rate_matrix_dot, structure_matrix, Configuration, KinematicsError,
    Matrix12, Vector12,
};
use crate::params::{Body, Params};
use crate::rotator::RotatorFrame;
use nalgebra::{Matrix3, Vector3};

/// The terms of Eq. (25) at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotatorFrameModel {
    /// Masses of B and C: the translational blocks m I_3 of M.
    pub mass: [f64; 2],
    /// The rotational blocks R I P of M, for B and C. M is block diagonal.
    pub rot_block: [Matrix3<f64>; 2],
    /// Velocity terms F(x, x_dot) that do not depend on the rotator's motion.
    pub f: Vector12,
    /// Disturbance D(x, x_A): every term from the rotator's motion, gravity included.
    pub d: Vector12,
    /// The gravity part of D, -m R_A^T g on the force rows: the part the controller knows.
    pub d_gravity: Vector12,
    /// Structure matrix J(x).
    pub j: Matrix12,
}

/// One body's blocks: (M rows 6x6 as mass and the 3x3 rotational block, F_O, D force, D_O, gravity force).
struct BodyTerms {
    rot_block: Matrix3<f64>,
    f_o: Vector3<f64>,
    d_x: Vector3<f64>,
    d_o: Vector3<f64>,
    gravity: Vector3<f64>,
}

/// The rotator's motion as the model needs it, all in A coordinates.
struct RotatorInA {
    /// Acceleration of O_A.
    accel: Vector3<f64>,
    /// Angular velocity w_A.
    omega: Vector3<f64>,
    /// Angular acceleration alpha_A.
    alpha: Vector3<f64>,
    /// Gravity.
    gravity: Vector3<f64>,
}

/// One body's terms, for its coordinates `o..o+6` of x and x_dot.
fn body_terms(
    body: &Body,
    x: &Vector12,
    x_dot: &Vector12,
    o: usize,
    r: &Matrix3<f64>,
    a: &RotatorInA,
) -> BodyTerms {
    let pos = x.fixed_rows::<3>(o).into_owned();
    let psi = x.fixed_rows::<3>(o + 3).into_owned();
    let vel = x_dot.fixed_rows::<3>(o).into_owned();
    let psi_dot = x_dot.fixed_rows::<3>(o + 3).into_owned();
    let m = body.mass;
    let inertia = Matrix3::from_diagonal(&body.inertia);
    let p = euler_rate_matrix(&psi);
    let p_dot = euler_rate_matrix_dot(&psi, &psi_dot);
    let omega = p * psi_dot;
    let (w_a, alpha_a) = (a.omega, a.alpha);

    let d_x =
        m * (a.accel + alpha_a.cross(&pos) + w_a.cross(&w_a.cross(&pos)) + 2.0 * w_a.cross(&vel));
    let gravity = -m * a.gravity;

    let r_omega = r * omega;
    let r_i = r * inertia;
    let i_a = r_i * r.transpose();
    let f_o = r_i * p_dot * psi_dot + r_omega.cross(&(r_i * omega));
    let d_o = i_a * alpha_a
        + i_a * w_a.cross(&r_omega)
        + (w_a + r_omega).cross(&(i_a * w_a))
        + w_a.cross(&(r_i * omega));
    BodyTerms {
        rot_block: r_i * p,
        f_o,
        d_x,
        d_o,
        gravity,
    }
}

impl RotatorFrameModel {
    /// Evaluates M, F, D and J at x, x_dot for the given rotator motion.
    pub fn new(
        params: &Params,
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
    pub fn with_configuration(
        params: &Params,
        config: &Configuration,
        x: &Vector12,
        x_dot: &Vector12,
        rotator: &RotatorFrame,
    ) -> Result<Self, KinematicsError> {
        let j = structure_matrix(&params.geometry, config)?;
        let r_a_t = rotator.rotation.transpose();
        let a = RotatorInA {
            accel: r_a_t * rotator.motion.acceleration,
            omega: rotator.omega,
            alpha: rotator.alpha,
            gravity: r_a_t * Vector3::new(0.0, 0.0, params.gravity),
        };
        let mut rot_block = [Matrix3::zeros(); 2];
        let mut f = Vector12::zeros();
        let mut d = Vector12::zeros();
        let mut d_gravity = Vector12::zeros();
        for (k, (body, r)) in [
            (&params.spreader, &config.r_b),
            (&params.effector, &config.r_c),
        ]
        .into_iter()
        .enumerate()
        {
            let o = 6 * k;
            let t = body_terms(body, x, x_dot, o, r, &a);
            rot_block[k] = t.rot_block;
            f.fixed_rows_mut::<3>(o + 3).copy_from(&t.f_o);
            d.fixed_rows_mut::<3>(o).copy_from(&(t.d_x + t.gravity));
            d.fixed_rows_mut::<3>(o + 3).copy_from(&t.d_o);
            d_gravity.fixed_rows_mut::<3>(o).copy_from(&t.gravity);
        }
        Ok(Self {
            mass: [params.spreader.mass, params.effector.mass],
            rot_block,
            f,
            d,
            d_gravity,
            j,
        })
    }

    /// The full inertia matrix M(x).
    pub fn m(&self) -> Matrix12 {
        let mut m = Matrix12::zeros();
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

    /// The accelerations x_ddot = M^-1 (J T - F - D) for tensions T, or None when M is singular
    /// (pitch at +-90 degrees, the Euler angles' gimbal lock).
    pub fn accelerations(&self, tension: &Vector12) -> Option<Vector12> {
        let rhs = self.j * tension - self.f - self.d;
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
