//! Kinematics of the two-stage cable robot (paper Eq. 1-15).
//!
//! Attitudes are zyx Euler angles Psi = (psi, theta, phi) = (roll about x, pitch about y, yaw
//! about z), and R = Rz(phi) Ry(theta) Rx(psi) (Eq. 1). The body angular velocity relative to
//! the parent frame is P(Psi) dPsi/dt (Eqs. 2-4).
//!
//! The cables and the wrench map (the structure matrix J of Eqs. 16-24) are written here in the
//! rotator frame A, for the controller's model. Cables 1-6 run straight from rotator point A_i to
//! spreader point B_i. Cables 7-12 run from A_i down over a pulley at end-effector point C_k
//! (k = i - 6) and back up to B_i; their length is |A_i - C_k| + |B_i - C_k| (Eq. 14).
//!
//! Erratum 7 (docs/errata.md), Eq. 18 vs Eqs. 16/19: a pulley cable pulls the end-effector
//! along v_hat + w_hat and the spreader along -w_hat. Erratum 12 (docs/errata.md): printed
//! Eq. (24) gives J_c the column pattern of J_b, which is a typo: cables 1-6 never touch C, so
//! J is block upper-triangular.

use crate::euler::rotation_zyx;
use crate::plant::Geometry;
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3};
use thiserror::Error;

/// A 12-vector: the paper's generalized coordinates x = [x_b, Psi_b, x_c, Psi_c], or 12 tensions.
pub type Vector12 = SVector<f64, 12>;
/// A 12x12 matrix.
pub type Matrix12 = SMatrix<f64, 12, 12>;
/// A 6-vector.
pub type Vector6 = SVector<f64, 6>;

/// Number of cables.
pub const CABLES: usize = 12;
/// Cables shorter than this (m) are treated as zero length: their direction is undefined.
pub const MIN_CABLE_LENGTH: f64 = 1e-9;

/// Geometric failures.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum KinematicsError {
    /// A cable segment has (numerically) zero length, so its direction is undefined.
    #[error("cable[{cable}] has zero length ({length:.3e} m): its direction is undefined")]
    ZeroLengthCable {
        /// Cable number, 1-based as in the paper.
        cable: usize,
        /// The segment length (m).
        length: f64,
    },
    /// The commanded tensions left the winches' range at a configuration whose structure matrix
    /// is worse conditioned than `solver.max_condition`: the load is near a singular pose, where
    /// the cables cannot hold it, and the commands are meaningless.
    #[error("commanded tension {tension:.4e} N in cable[{cable}] at a near-singular configuration: the structure matrix J has condition number {condition:.4e}, above solver.max_condition = {limit:.4e}")]
    IllConditioned {
        /// The cable with the largest commanded tension magnitude (1-based).
        cable: usize,
        /// Its commanded tension (N).
        tension: f64,
        /// Condition number of J.
        condition: f64,
        /// solver.max_condition.
        limit: f64,
    },
    /// The structure matrix cannot be inverted.
    #[error("the structure matrix J is singular in its {block} block (condition number {condition:.3e})")]
    SingularStructure {
        /// Which block failed: "upper" (cables 1-6 on the spreader) or "lower" (cables 7-12 on the end-effector).
        block: &'static str,
        /// Condition number of the full J (2-norm), `inf` when singular.
        condition: f64,
    },
}

/// Poses of the spreader B and the end-effector C relative to the rotator A, in A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Configuration {
    /// O_B in A (m).
    pub x_b: Vector3<f64>,
    /// ^A R_B.
    pub r_b: Matrix3<f64>,
    /// O_C in A (m).
    pub x_c: Vector3<f64>,
    /// ^A R_C.
    pub r_c: Matrix3<f64>,
}

impl Configuration {
    /// The configuration of the generalized coordinates x = [x_b, Psi_b, x_c, Psi_c].
    pub fn from_coordinates(x: &Vector12) -> Self {
        Self {
            x_b: x.fixed_rows::<3>(0).into_owned(),
            r_b: rotation_zyx(&x.fixed_rows::<3>(3).into_owned()),
            x_c: x.fixed_rows::<3>(6).into_owned(),
            r_c: rotation_zyx(&x.fixed_rows::<3>(9).into_owned()),
        }
    }
}

/// Unit vector and length of `v`, or the zero-length error for `cable`.
#[inline]
fn unit(v: Vector3<f64>, cable: usize) -> Result<(Vector3<f64>, f64), KinematicsError> {
    let length = v.norm();
    if length < MIN_CABLE_LENGTH || !length.is_finite() {
        return Err(KinematicsError::ZeroLengthCable { cable, length });
    }
    Ok((v * (1.0 / length), length))
}

/// Cable lengths l(X) of Eq. (14) (m).
pub fn cable_lengths(geometry: &Geometry, config: &Configuration) -> [f64; CABLES] {
    let mut l = [0.0; CABLES];
    for (i, li) in l.iter_mut().enumerate() {
        let b = config.x_b + config.r_b * geometry.spreader[i];
        *li = if i < 6 {
            (geometry.rotator[i] - b).norm()
        } else {
            let c = config.x_c + config.r_c * geometry.effector[i - 6];
            (geometry.rotator[i] - c).norm() + (b - c).norm()
        };
    }
    l
}

/// The structure matrix J(x) of Eq. (25), corrected as in the module doc, in A. Column i holds
/// the wrench of a unit tension in cable i on the spreader (rows 0-5: force, moment about O_B)
/// and on the end-effector (rows 6-11: force, moment about O_C). Cables 1-6 never touch C, so
/// J = [[upper, coupling], [0, lower]] and is kept as its three non-zero 6x6 blocks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StructureMatrix {
    /// Spreader rows, cables 1-6.
    pub upper: Matrix6<f64>,
    /// Spreader rows, cables 7-12 (the pulley cables' pull on B).
    pub coupling: Matrix6<f64>,
    /// End-effector rows, cables 7-12.
    pub lower: Matrix6<f64>,
}

impl StructureMatrix {
    /// The full 12x12 matrix.
    pub fn matrix(&self) -> Matrix12 {
        let mut j = Matrix12::zeros();
        j.fixed_view_mut::<6, 6>(0, 0).copy_from(&self.upper);
        j.fixed_view_mut::<6, 6>(0, 6).copy_from(&self.coupling);
        j.fixed_view_mut::<6, 6>(6, 6).copy_from(&self.lower);
        j
    }

    /// J T: the wrenches of the tensions T on B and C.
    pub fn wrench(&self, tension: &Vector12) -> Vector12 {
        let direct: Vector6 = tension.fixed_rows::<6>(0).into_owned();
        let pulley: Vector6 = tension.fixed_rows::<6>(6).into_owned();
        let mut w = Vector12::zeros();
        w.fixed_rows_mut::<6>(0)
            .copy_from(&(self.upper * direct + self.coupling * pulley));
        w.fixed_rows_mut::<6>(6).copy_from(&(self.lower * pulley));
        w
    }

    /// 2-norm condition number of J (infinite when singular).
    pub fn condition_number(&self) -> f64 {
        condition_number(&self.matrix())
    }

    /// Solves J T = w for the tensions: the end-effector block (cables 7-12) first, then the
    /// spreader block (cables 1-6).
    #[inline]
    pub fn solve(&self, wrench: &Vector12) -> Result<Vector12, KinematicsError> {
        let singular = |block| KinematicsError::SingularStructure {
            block,
            condition: self.condition_number(),
        };
        let w_c: Vector6 = wrench.fixed_rows::<6>(6).into_owned();
        let t_pulley = solve6(&self.lower, &w_c).ok_or_else(|| singular("lower"))?;
        let w_b: Vector6 = wrench.fixed_rows::<6>(0).into_owned() - self.coupling * t_pulley;
        let t_direct = solve6(&self.upper, &w_b).ok_or_else(|| singular("upper"))?;
        if !(t_pulley.iter().all(|x| x.is_finite())) {
            return Err(singular("lower"));
        }
        if !(t_direct.iter().all(|x| x.is_finite())) {
            return Err(singular("upper"));
        }
        let mut t = Vector12::zeros();
        t.fixed_rows_mut::<6>(0).copy_from(&t_direct);
        t.fixed_rows_mut::<6>(6).copy_from(&t_pulley);
        Ok(t)
    }
}

/// The structure matrix J(x) at a configuration (see [`StructureMatrix`]).
pub fn structure_matrix(
    geometry: &Geometry,
    config: &Configuration,
) -> Result<StructureMatrix, KinematicsError> {
    let mut j = StructureMatrix::zeros();
    j.update(geometry, config)?;
    Ok(j)
}

impl StructureMatrix {
    /// All three blocks zero.
    pub fn zeros() -> Self {
        Self {
            upper: Matrix6::zeros(),
            coupling: Matrix6::zeros(),
            lower: Matrix6::zeros(),
        }
    }

    /// Re-evaluates J in place at a configuration; on error (a zero-length cable) J is left
    /// partly updated.
    #[inline]
    pub fn update(
        &mut self,
        geometry: &Geometry,
        config: &Configuration,
    ) -> Result<(), KinematicsError> {
        // cables 1-6: A_i straight to B_i
        for i in 0..6 {
            let rb = config.r_b * geometry.spreader[i];
            let (q_hat, _) = unit(geometry.rotator[i] - (config.x_b + rb), i + 1)?;
            set_wrench_column(&mut self.upper, i, &q_hat, &rb);
        }
        // cables 7-12: A_i down to the pulley at C_k and up to B_i
        for k in 0..6 {
            let i = k + 6;
            let rb = config.r_b * geometry.spreader[i];
            let rc = config.r_c * geometry.effector[k];
            let c = config.x_c + rc;
            let (v_hat, _) = unit(geometry.rotator[i] - c, i + 1)?;
            let (w_hat, _) = unit((config.x_b + rb) - c, i + 1)?;
            set_wrench_column(&mut self.coupling, k, &-w_hat, &rb);
            set_wrench_column(&mut self.lower, k, &(v_hat + w_hat), &rc);
        }
        Ok(())
    }
}

/// Column `i` of a J block: the wrench (force, moment about the body origin) of a unit pull
/// `force` at the point `arm` from the body origin.
#[inline(always)]
fn set_wrench_column(block: &mut Matrix6<f64>, i: usize, force: &Vector3<f64>, arm: &Vector3<f64>) {
    let moment = arm.cross(force);
    block.as_mut_slice()[6 * i..6 * i + 6]
        .copy_from_slice(&[force.x, force.y, force.z, moment.x, moment.y, moment.z]);
}

/// 2-norm condition number of a 12x12 matrix (infinite when singular).
pub fn condition_number(j: &Matrix12) -> f64 {
    let sv = j.singular_values();
    let max = sv.max();
    let min = sv.min();
    if min <= 0.0 || !min.is_finite() {
        f64::INFINITY
    } else {
        max / min
    }
}

/// Solves A x = b for a 6x6 system by Gaussian elimination with partial pivoting; None when A
/// is singular (a zero pivot) or the solution is not finite. It runs twice per control evaluation, so it works in place on
/// A's columns (nalgebra's storage order), one const-generic elimination step per column so
/// that every loop has a constant trip count and unrolls.
pub fn solve6(a: &Matrix6<f64>, b: &Vector6) -> Option<Vector6> {
    // col[c][r] = A[(r, c)]; below the diagonal, column k ends up holding the multipliers
    let mut col: [[f64; 6]; 6] = (*a).into();
    let mut x: [f64; 6] = (*b).into();
    eliminate::<0>(&mut col, &mut x);
    eliminate::<1>(&mut col, &mut x);
    eliminate::<2>(&mut col, &mut x);
    eliminate::<3>(&mut col, &mut x);
    eliminate::<4>(&mut col, &mut x);
    eliminate::<5>(&mut col, &mut x);
    for r in (0..6).rev() {
        let mut acc = x[r];
        for c in r + 1..6 {
            acc -= col[c][r] * x[c];
        }
        x[r] = acc / col[r][r];
    }
    // a zero or non-finite pivot spreads inf or NaN to the whole solution, so one check here
    // does for all six pivots
    x.iter().all(|v| v.is_finite()).then(|| Vector6::from(x))
}

/// Step K of [`solve6`]: picks the pivot of column K, swaps it into row K and eliminates
/// column K below the diagonal (of A and of the right-hand side x).
#[inline(always)]
// indices with a constant K are the textbook form here, and they unroll
#[allow(clippy::needless_range_loop)]
fn eliminate<const K: usize>(col: &mut [[f64; 6]; 6], x: &mut [f64; 6]) {
    let mut p = K;
    for r in K + 1..6 {
        if col[K][r].abs() > col[K][p].abs() {
            p = r;
        }
    }
    let pivot = col[K][p];
    if p != K {
        for c in col.iter_mut().skip(K) {
            c.swap(K, p);
        }
        x.swap(K, p);
    }
    let inv = 1.0 / pivot;
    for r in K + 1..6 {
        col[K][r] *= inv;
    }
    for c in K + 1..6 {
        let f = col[c][K];
        for r in K + 1..6 {
            col[c][r] -= col[K][r] * f;
        }
    }
    for r in K + 1..6 {
        x[r] -= col[K][r] * x[K];
    }
}
