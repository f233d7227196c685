//! The spreader's lean: its set point moved sideways so that the pulley cables can pull the
//! end-effector the way it must be pushed (docs/control.md, "The crane top").
//!
//! A pulley cable pulls the end-effector C along v_hat + w_hat, v_hat up its A-C segment and
//! w_hat up its B-C segment to the spreader B. The A-C segments are all but vertical (A_7..12
//! lie 0.03-0.05 m from C_1..6 horizontally, 10 m above), so a sideways force on C comes from
//! the tilt of the B-C segments, that is from where the spreader sits above C: with the spreader
//! at its set point the end-effector's six cables give it at most 0.060 g along x (Table I). At
//! a crane top the rotator's tilt and its accelerations at the lever arm ask for more (up to
//! 0.16 g in sea state 4, 25 m up).
//!
//! The lean places the spreader where the B-C segments lean along the force f that holds C at
//! its set point: f = m (R_A^T (a_A - g) + alpha_A x x_c + w_A x (w_A x x_c) + 2 w_A x x_dot_c),
//! the cables' force on C (in A; z down, so f_z < 0 holds C up). The cables' force on C is
//! T (v_hat + w_hat) with v_hat vertical, so w_hat must lean by twice the force's ratio
//! f_lateral / |f_z|, and over the B-C height L = z_c - z_b of the set points that is a
//! sideways offset of the spreader of
//!
//! ```text
//! delta = factor * 2 L f_lateral / |f_z|     (per axis x, y; |delta| <= L)
//! ```
//!
//! with `factor` = `control.spreader_lean_x` and `control.spreader_lean_y`. Only the spreader's
//! set point x_b moves; its rates and accelerations, the end-effector's set point and the
//! target inputs are as given (the target.* inputs keep their meaning, and the spreader's
//! reported error is from the set point given). The default leans along x only, the end-
//! effector's short direction: along y its cables reach 0.117-0.221 g already, and a lean there
//! costs the spreader its own cables (module [`crate::runner::reach`] and docs/control.md).
//!
//! Where nothing moves sideways (the rotator level, its acceleration along z only, no rotation:
//! the paper's heave) f_lateral is zero, delta is zero and the set point is returned as it is,
//! bit for bit.

use super::Robot;
use super::TargetSample;
use crate::rotator::RotatorFrame;
use nalgebra::Vector3;

/// Default factors of the lean along x and y (`control.spreader_lean_x`, `_y`).
pub const DEFAULT_FACTOR: [f64; 2] = [1.0, 0.0];

/// The spreader's lean at one instant: the sideways offset (x, y in A, m) of its set point, or
/// `None` where there is none (the factors zero, no sideways force, or C not held up: f_z >= 0,
/// the rotator falling faster than g).
#[inline]
pub fn offset(
    factor: [f64; 2],
    gravity: f64,
    target: &TargetSample,
    frame: &RotatorFrame,
) -> Option<[f64; 2]> {
    if factor == [0.0, 0.0] {
        return None;
    }
    let m = &frame.motion;
    if frame.omega == Vector3::zeros()
        && frame.alpha == Vector3::zeros()
        && m.attitude == Vector3::zeros()
        && m.acceleration.x == 0.0
        && m.acceleration.y == 0.0
    {
        // nothing moves sideways (the paper's heave): skip the sums below, whose lateral
        // parts are all zero
        return None;
    }
    let x = &target.x;
    let height = x[8] - x[2];
    // (NaN refused too)
    if height.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let x_c = Vector3::new(x[6], x[7], x[8]);
    let v_c = Vector3::new(target.v[6], target.v[7], target.v[8]);
    let r_t = frame.rotation.transpose();
    let (w, alpha) = (frame.omega, frame.alpha);
    // the specific force the cables must give C (m/s^2, in A)
    let f = r_t * (frame.motion.acceleration - Vector3::new(0.0, 0.0, gravity))
        + alpha.cross(&x_c)
        + w.cross(&w.cross(&x_c))
        + 2.0 * w.cross(&v_c);
    if f.z.partial_cmp(&0.0) != Some(std::cmp::Ordering::Less) {
        return None;
    }
    let lean =
        |k: usize, lateral: f64| (factor[k] * 2.0 * height * lateral / -f.z).clamp(-height, height);
    let d = [lean(0, f.x), lean(1, f.y)];
    (d[0] != 0.0 || d[1] != 0.0).then_some(d)
}

/// `target` with the spreader's set point leaned by [`offset`] (the same target where there is
/// no lean).
#[inline]
pub fn leaned<P: Robot>(params: &P, target: &TargetSample, frame: &RotatorFrame) -> TargetSample {
    let mut t = *target;
    let factor = params.control().spreader_lean;
    if let Some([dx, dy]) = offset(factor, params.gravity(), target, frame) {
        t.x[0] += dx;
        t.x[1] += dy;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Targets;
    // the tests build the robot's parameters (the layer above) to have a robot to lean
    use crate::params::{paper_set_point, Params};
    use crate::rotator::RotatorMotion;

    fn target() -> TargetSample {
        Targets::set_point(paper_set_point()).at(0.0)
    }

    /// The paper's heave moves nothing sideways: no lean, the target bit for bit.
    #[test]
    fn heave_leans_nothing() {
        let p = Params::default();
        let mut m = RotatorMotion::at_rest();
        m.acceleration = Vector3::new(0.0, 0.0, -2.4674011002723395);
        m.velocity = Vector3::new(0.0, 0.0, 1.2);
        m.position = Vector3::new(0.0, 0.0, 0.3);
        let f = RotatorFrame::new(&m);
        assert_eq!(
            offset(p.control.spreader_lean, p.gravity, &target(), &f),
            None
        );
        assert_eq!(leaned(&p, &target(), &f), target());
    }

    /// A sideways acceleration of A along x leans the spreader along x by 2 L a / g (L = 4 m
    /// between the set points), none along y by default; with the y factor set it leans along y
    /// too; a rotator falling faster than g gets no lean.
    #[test]
    fn sideways_acceleration_leans_the_spreader_along_it() {
        let mut p = Params::default();
        let mut m = RotatorMotion::at_rest();
        m.acceleration = Vector3::new(0.5, 0.5, 0.0);
        let f = RotatorFrame::new(&m);
        let [dx, dy] = offset(p.control.spreader_lean, p.gravity, &target(), &f).unwrap();
        // the cables must give C the force m (a_A - g): 0.5 along x against g upwards
        assert!((dx - 2.0 * 4.0 * 0.5 / p.gravity).abs() < 1e-12, "{dx}");
        assert_eq!(dy, 0.0);
        p.control.spreader_lean = [1.0, 0.5];
        let [_, dy] = offset(p.control.spreader_lean, p.gravity, &target(), &f).unwrap();
        assert!(
            (dy - 0.5 * 2.0 * 4.0 * 0.5 / p.gravity).abs() < 1e-12,
            "{dy}"
        );
        let t = leaned(&p, &target(), &f);
        assert_eq!(t.x[2], 6.0);
        assert_eq!(t.x.fixed_rows::<6>(6), target().x.fixed_rows::<6>(6));
        m.acceleration = Vector3::new(0.5, 0.0, 12.0);
        assert_eq!(
            offset(
                p.control.spreader_lean,
                p.gravity,
                &target(),
                &RotatorFrame::new(&m)
            ),
            None
        );
        p.control.spreader_lean = [0.0, 0.0];
        m.acceleration = Vector3::new(0.5, 0.0, 0.0);
        assert_eq!(
            offset(
                p.control.spreader_lean,
                p.gravity,
                &target(),
                &RotatorFrame::new(&m)
            ),
            None
        );
    }

    /// A pitched rotator tilts the weight along x in A: the lean follows the tilted weight, and
    /// is clamped at L.
    #[test]
    fn a_tilted_rotator_leans_along_the_tilted_weight_within_l() {
        let p = Params::default();
        let mut m = RotatorMotion::at_rest();
        m.attitude = Vector3::new(0.0, 0.05, 0.0);
        let [dx, _] = offset(
            p.control.spreader_lean,
            p.gravity,
            &target(),
            &RotatorFrame::new(&m),
        )
        .unwrap();
        // R^T (0, 0, -g) for pitch theta: (g sin(theta), 0, -g cos(theta))
        assert!((dx - 8.0 * 0.05f64.tan()).abs() < 1e-12, "{dx}");
        m.attitude = Vector3::new(0.0, 0.9, 0.0);
        let [dx, _] = offset(
            p.control.spreader_lean,
            p.gravity,
            &target(),
            &RotatorFrame::new(&m),
        )
        .unwrap();
        assert_eq!(dx, 4.0);
    }
}
