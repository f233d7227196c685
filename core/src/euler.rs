//! zyx Euler angles Psi = (psi, theta, phi) = (roll about x, pitch about y, yaw about z):
//! R = Rz(phi) Ry(theta) Rx(psi) (Eq. 1), and the map P(Psi) from angle rates to the body
//! angular velocity relative to the parent frame, omega = P(Psi) dPsi/dt (Eqs. 2-8).

use nalgebra::{Matrix3, Vector3};

/// Rotation matrix of Eq. (1): R = Rz(phi) Ry(theta) Rx(psi), for Psi = (psi, theta, phi).
pub fn rotation_zyx(psi: &Vector3<f64>) -> Matrix3<f64> {
    rotation_zyx_with_trig(psi).0
}

/// [`rotation_zyx`] together with the roll and pitch trigonometry it used, for P and dP/dt.
pub fn rotation_zyx_with_trig(psi: &Vector3<f64>) -> (Matrix3<f64>, EulerTrig) {
    let t = EulerTrig::from_angles(psi);
    let (s1, c1, s2, c2) = (t.s1, t.c1, t.s2, t.c2);
    let (s3, c3) = psi.z.sin_cos();
    let r = Matrix3::new(
        c2 * c3,
        s1 * s2 * c3 - s3 * c1,
        c1 * s2 * c3 + s3 * s1,
        c2 * s3,
        s1 * s2 * s3 + c3 * c1,
        c1 * s2 * s3 - c3 * s1,
        -s2,
        s1 * c2,
        c1 * c2,
    );
    (r, t)
}

/// The zyx Euler angles (roll, pitch, yaw) of a rotation matrix: the inverse of [`rotation_zyx`]
/// for pitch in (-pi/2, pi/2).
pub fn euler_zyx(r: &Matrix3<f64>) -> Vector3<f64> {
    let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    Vector3::new(roll, pitch, yaw)
}

/// Below this cos(pitch), roll and pitch are read from the angles rather than from R: at
/// gimbal lock R no longer separates roll from yaw.
const GIMBAL_LOCK_COS: f64 = 1e-9;

/// Sines and cosines of roll (1) and pitch (2): everything P, P^-1 and dP/dt depend on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerTrig {
    /// sin(roll).
    pub s1: f64,
    /// cos(roll).
    pub c1: f64,
    /// sin(pitch).
    pub s2: f64,
    /// cos(pitch).
    pub c2: f64,
}

impl EulerTrig {
    /// From the angles Psi = (roll, pitch, yaw).
    pub fn from_angles(psi: &Vector3<f64>) -> Self {
        let (s1, c1) = psi.x.sin_cos();
        let (s2, c2) = psi.y.sin_cos();
        Self { s1, c1, s2, c2 }
    }

    /// Read off a rotation matrix R = Rz Ry Rx, whose bottom row is (-s2, s1 c2, c1 c2), with no
    /// trigonometric function calls; `psi` (the angles of R) serves at gimbal lock.
    pub fn from_rotation(r: &Matrix3<f64>, psi: &Vector3<f64>) -> Self {
        let (r21, r22) = (r[(2, 1)], r[(2, 2)]);
        let c2 = (r21 * r21 + r22 * r22).sqrt();
        if c2.is_nan() || c2 <= GIMBAL_LOCK_COS {
            return Self::from_angles(psi);
        }
        let inv = 1.0 / c2;
        Self {
            s1: r21 * inv,
            c1: r22 * inv,
            s2: -r[(2, 0)],
            c2,
        }
    }

    /// P(Psi) of Eqs. (2)-(4): body angular velocity = P * dPsi/dt.
    pub fn p(&self) -> Matrix3<f64> {
        let Self { s1, c1, s2, c2 } = *self;
        Matrix3::new(1.0, 0.0, -s2, 0.0, c1, s1 * c2, 0.0, -s1, c1 * c2)
    }

    /// P^-1, or None at pitch = +-90 degrees, where the zyx Euler angles lock.
    pub fn p_inverse(&self) -> Option<Matrix3<f64>> {
        let Self { s1, c1, s2, c2 } = *self;
        if c2.abs() < 1e-12 {
            return None;
        }
        let (t2, sec2) = (s2 / c2, 1.0 / c2);
        Some(Matrix3::new(
            1.0,
            s1 * t2,
            c1 * t2,
            0.0,
            c1,
            -s1,
            0.0,
            s1 * sec2,
            c1 * sec2,
        ))
    }

    /// dP/dt along the angle rates dPsi/dt (Eqs. 7-8).
    pub fn p_dot(&self, psi_dot: &Vector3<f64>) -> Matrix3<f64> {
        let Self { s1, c1, s2, c2 } = *self;
        let (d1, d2) = (psi_dot.x, psi_dot.y);
        Matrix3::new(
            0.0,
            0.0,
            -c2 * d2,
            0.0,
            -s1 * d1,
            c1 * c2 * d1 - s1 * s2 * d2,
            0.0,
            -c1 * d1,
            -s1 * c2 * d1 - c1 * s2 * d2,
        )
    }
}

/// The zyx Euler angle rates dPsi/dt = P(Psi)^-1 w of a body with attitude `r` (= R(Psi)) and
/// angular velocity `w` in body axes: [`EulerTrig::p_inverse`] applied without building the
/// matrix, with the sines and cosines of roll and pitch taken from the bottom row of `r`,
/// r[2,.] = (-sin(pitch), sin(roll) cos(pitch), cos(roll) cos(pitch)). NaN at pitch = +-90
/// degrees, where the angles lock.
pub fn euler_rates(r: &Matrix3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
    let (sin_pitch, r21, r22) = (-r[(2, 0)], r[(2, 1)], r[(2, 2)]);
    let cos_pitch_sq = r21 * r21 + r22 * r22;
    let cos_pitch = cos_pitch_sq.sqrt();
    if cos_pitch < 1e-12 {
        return Vector3::repeat(f64::NAN);
    }
    // sin(roll) w_y + cos(roll) w_z, times cos(pitch)
    let yaw_rate = (r21 * w.y + r22 * w.z) / cos_pitch_sq;
    Vector3::new(
        w.x + sin_pitch * yaw_rate,
        (r22 * w.y - r21 * w.z) / cos_pitch,
        yaw_rate,
    )
}

/// The matrix P(Psi) of Eqs. (2)-(4): body angular velocity = P * dPsi/dt.
pub fn euler_rate_matrix(psi: &Vector3<f64>) -> Matrix3<f64> {
    EulerTrig::from_angles(psi).p()
}

/// The inverse of P(Psi): dPsi/dt = P^-1 * omega. None at pitch = +-90 degrees, where the zyx
/// Euler angles lock (cos(theta) = 0).
pub fn euler_rate_matrix_inverse(psi: &Vector3<f64>) -> Option<Matrix3<f64>> {
    EulerTrig::from_angles(psi).p_inverse()
}

/// Time derivative of P(Psi) along dPsi/dt (Eqs. 7-8).
pub fn euler_rate_matrix_dot(psi: &Vector3<f64>, psi_dot: &Vector3<f64>) -> Matrix3<f64> {
    EulerTrig::from_angles(psi).p_dot(psi_dot)
}
