//! What a scenario asks of the cables: the wrench the control law demands, split by where it
//! comes from, against what twelve cables with tensions in [T_min + margin, T_max - margin] can
//! give at that pose (`cablesim reach`; docs/control.md, "The crane top").
//!
//! The law's wrench (module [`crate::control::sliding_mode`]) is
//! w = F + D_gravity + M (x_ddot_d - Lambda e_dot - K sat(s / Phi)). It is split into
//!
//! - **gravity**: D_gravity, -m R_A^T g on the force rows;
//! - **velocity**: F, the bodies' own velocity terms (gyroscopic, Euler-rate);
//! - **feedback**: M (x_ddot_d - Lambda e_dot - K sat(s / Phi)), the switching and boundary-layer
//!   part (x_ddot_d = 0 for a set point).
//!
//! The law computes no term for the rotator's own motion: riding along with A is left to the
//! feedback. What riding along needs is evaluated separately, with the model's full
//! disturbance D (module [`crate::control::model`]):
//!
//! - **follow**: D - D_gravity at the set point, at rest relative to A: the translational and
//!   angular accelerations of A at the lever arm that the bodies must share to stay at x_d.
//!
//! Which wrenches the cables can give: J is square and invertible, so a wrench w is reachable
//! exactly when T = J^-1 w lies within the bounds, and the end-effector's part (its six rows
//! fix the six pulley cables, J being block triangular) exactly when J_c^-1 w_c does. For
//! each sample the module reports that check for
//!
//! - the demand at the simulated state (with the spreader's set point leaned as the law runs
//!   it, module [`crate::control::lean`]);
//! - **hold in A**: D_gravity + D - D_gravity + F = D + F at the set point: the least any law
//!   needs to keep x at x_d;
//! - **hold in N**: the bodies at rest in N where the set point is when A is at its mean pose
//!   (level, at its mean position): only gravity, -m R_A^T g on the force rows and no moment, at
//!   the pose that target takes relative to A;
//!
//! with the least violation (the end-effector's force residual of the feasible allocation, the
//! nearest reachable wrench in its weighted sense) and the reach ratio of holding in A: the
//! largest lambda for which the effector's part of W + lambda (D + F - W) is reachable, W the
//! bodies' weight with A level (below 1: A's motion at this lever arm asks for more than the
//! cables can give). Where holding in A is out of reach of the twelve cables, it also searches
//! the spreader's sideways offset that would bring it back ([`best_spreader_offset`]): the
//! pulley cables pull the end-effector along their B-C segments, so where the spreader sits
//! decides which way they can pull.

use crate::control::allocation::{Allocator, Residuals, WarmStart};
use crate::control::lean;
use crate::control::model::{disturbance, RotatorFrameModel};
use crate::control::{allocation_settings, Controller, SlidingModeController, TargetSample};
use crate::euler::{euler_zyx, rotation_zyx};
use crate::params::Params;
use crate::plant::kinematics::{solve6, Configuration, StructureMatrix, Vector12, Vector6};
use crate::plant::RelativeState;
use crate::rotator::{RotatorFrame, RotatorMotion};
use nalgebra::Vector3;
use serde::Serialize;

/// The law's demanded wrench at one sample, by part (each 12 rows: spreader force, moment,
/// end-effector force, moment; N and N m, in A).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DemandParts {
    /// D_gravity.
    pub gravity: Vector12,
    /// F.
    pub velocity: Vector12,
    /// M (x_ddot_d - Lambda e_dot - K sat(s / Phi)).
    pub feedback: Vector12,
    /// The sum: the law's wrench.
    pub demand: Vector12,
}

/// The law's wrench at `rel` for `target`, by part, and the structure matrix there. The law runs
/// with its initial memory (exact for the paper's sliding-mode law, which has none; for a law
/// with memory, `control.law` = 1, the demand of a law that has integrated nothing yet).
pub fn demand_parts(
    params: &Params,
    controller: &Controller,
    rel: &RelativeState,
    frame: &RotatorFrame,
    target: &TargetSample,
) -> Option<(DemandParts, StructureMatrix)> {
    let model = RotatorFrameModel::new(params, &rel.x, &rel.x_dot, frame).ok()?;
    let memory = controller.law.initial_memory();
    let demand = controller.law.demand(&model, rel, target, &memory).wrench;
    let parts = DemandParts {
        gravity: model.d_gravity,
        velocity: model.f,
        feedback: demand - model.d_gravity - model.f,
        demand,
    };
    Some((parts, model.j))
}

/// The wrench (in A) that holds B and C at `x` at rest relative to A, and its gravity part, with
/// the structure matrix there.
pub fn hold_in_a(
    params: &Params,
    x: &Vector12,
    frame: &RotatorFrame,
) -> Option<(Vector12, Vector12, StructureMatrix)> {
    let zero = Vector12::zeros();
    let model = RotatorFrameModel::new(params, x, &zero, frame).ok()?;
    let d = disturbance(params, &Configuration::from_coordinates(x), x, &zero, frame);
    Some((d + model.f, model.d_gravity, model.j))
}

/// The pose relative to A (at `frame`) of bodies at rest in N at `x_n`: the set point x_d
/// placed with A at its mean `position`, level.
pub fn pose_of_fixed_target(
    x_d: &Vector12,
    position: &Vector3<f64>,
    frame: &RotatorFrame,
) -> Vector12 {
    let r_t = frame.rotation.transpose();
    let mut x = Vector12::zeros();
    for o in [0, 6] {
        let p_n = position + x_d.fixed_rows::<3>(o);
        let att_n = rotation_zyx(&x_d.fixed_rows::<3>(o + 3).into_owned());
        x.fixed_rows_mut::<3>(o)
            .copy_from(&(r_t * (p_n - frame.motion.position)));
        x.fixed_rows_mut::<3>(o + 3)
            .copy_from(&euler_zyx(&(r_t * att_n)));
    }
    x
}

/// The wrench (in A) that holds B and C at rest in N at the pose `x` relative to A: gravity on
/// the force rows, no moment; and the structure matrix there.
pub fn hold_in_n(
    params: &Params,
    x: &Vector12,
    frame: &RotatorFrame,
) -> Option<(Vector12, StructureMatrix)> {
    let model = RotatorFrameModel::new(params, x, &Vector12::zeros(), frame).ok()?;
    Some((model.d_gravity, model.j))
}

/// The pulley cables' tensions J_c^-1 w_c that give the end-effector's part of `w`.
pub fn effector_tensions(j: &StructureMatrix, w: &Vector12) -> Option<Vector6> {
    solve6(&j.lower, &w.fixed_rows::<6>(6).into_owned())
}

/// The least distance of J^-1 w from the bounds [lo, hi] over all twelve cables (N; negative:
/// out of reach), None where J is singular.
pub fn least_margin(j: &StructureMatrix, w: &Vector12, lo: f64, hi: f64) -> Option<f64> {
    let t = j.solve(w).ok()?;
    Some(
        t.iter()
            .fold(f64::INFINITY, |m, &t| m.min(t - lo).min(hi - t)),
    )
}

/// The spreader's sideways offset (x, y in A, m) from its set point that leaves holding the set
/// point in A (both bodies at rest relative to A) the most margin from the tension bounds, and
/// that margin (N): a search over |x|, |y| <= `span` on a grid, refined around the best.
pub fn best_spreader_offset(
    params: &Params,
    x_d: &Vector12,
    frame: &RotatorFrame,
    lo: f64,
    hi: f64,
    span: f64,
) -> (Vector3<f64>, f64) {
    let margin = |d: &Vector3<f64>| {
        let mut x = *x_d;
        x[0] += d.x;
        x[1] += d.y;
        hold_in_a(params, &x, frame)
            .and_then(|(w, _, j)| least_margin(&j, &w, lo, hi))
            .unwrap_or(f64::NEG_INFINITY)
    };
    let mut best = (Vector3::zeros(), margin(&Vector3::zeros()));
    let mut centre = Vector3::zeros();
    let mut step = span / 10.0;
    for _ in 0..3 {
        for i in -10..=10 {
            for k in -10..=10 {
                let d = centre + Vector3::new(f64::from(i) * step, f64::from(k) * step, 0.0);
                let m = margin(&d);
                if m > best.1 {
                    best = (d, m);
                }
            }
        }
        centre = best.0;
        step /= 10.0;
    }
    best
}

/// The largest lambda >= 0 for which J_c^-1 (base + lambda delta)_c lies within [lo, hi]
/// (infinite when no bound limits it; 0 when base itself is out of reach).
pub fn reach_ratio(
    j: &StructureMatrix,
    base: &Vector12,
    delta: &Vector12,
    lo: f64,
    hi: f64,
) -> f64 {
    let (Some(t0), Some(dt)) = (effector_tensions(j, base), effector_tensions(j, delta)) else {
        return f64::NAN;
    };
    let mut lambda = f64::INFINITY;
    for i in 0..6 {
        if t0[i] < lo || t0[i] > hi {
            return 0.0;
        }
        if dt[i] < 0.0 {
            lambda = lambda.min((t0[i] - lo) / -dt[i]);
        } else if dt[i] > 0.0 {
            lambda = lambda.min((hi - t0[i]) / dt[i]);
        }
    }
    lambda
}

/// The bodies' weight in A with A level: (0, 0, -m g) on each body's force rows.
pub fn level_weight(params: &Params) -> Vector12 {
    let mut w = Vector12::zeros();
    w[2] = -params.spreader.mass * params.gravity;
    w[8] = -params.effector.mass * params.gravity;
    w
}

/// Running extremes of one wrench part on the end-effector's force rows and its other rows.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct PartStats {
    /// Largest |w| per row (N or N m), the 12 rows of x.
    pub max_abs: [f64; 12],
    /// RMS per row.
    pub rms: [f64; 12],
    /// Largest norm of the end-effector's force rows (N).
    pub effector_force_max: f64,
    #[serde(skip)]
    sum_sq: [f64; 12],
}

impl PartStats {
    fn record(&mut self, w: &Vector12) {
        for i in 0..12 {
            self.max_abs[i] = self.max_abs[i].max(w[i].abs());
            self.sum_sq[i] += w[i] * w[i];
        }
        self.effector_force_max = self.effector_force_max.max(w.fixed_rows::<3>(6).norm());
    }

    fn finish(&mut self, n: u64) {
        for i in 0..12 {
            self.rms[i] = (self.sum_sq[i] / n.max(1) as f64).sqrt();
        }
    }
}

/// How often a wrench was within the end-effector's reach, and by how much it missed.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct ReachStats {
    /// Share of the samples whose end-effector part J_c^-1 w_c lies within the bounds.
    pub reachable_share: f64,
    /// Least pulley-cable tension of J_c^-1 w_c over the run (N; below the bound: out of reach).
    pub least_tension: f64,
    /// Largest end-effector force residual of the feasible allocation (N): the least violation.
    pub residual_max: f64,
    #[serde(skip)]
    reachable: u64,
}

impl ReachStats {
    fn new() -> Self {
        Self {
            least_tension: f64::INFINITY,
            ..Self::default()
        }
    }

    fn record(&mut self, j: &StructureMatrix, w: &Vector12, lo: f64, hi: f64, alloc: &Allocator) {
        if let Some(t) = effector_tensions(j, w) {
            self.least_tension = self.least_tension.min(t.min());
            if t.iter().all(|&t| t >= lo && t <= hi) {
                self.reachable += 1;
            }
        }
        let mut warm = WarmStart::default();
        if let Ok(t) = alloc.tensions_with(&mut warm, j, w) {
            let r = Residuals::of(j, &t.tensions, w);
            self.residual_max = self.residual_max.max(r.effector_force);
        }
    }

    fn finish(&mut self, n: u64) {
        self.reachable_share = self.reachable as f64 / n.max(1) as f64;
    }
}

/// The figures of one run from `from` on.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ReachSummary {
    /// Samples counted.
    pub samples: u64,
    /// Largest end-effector position error |x_c - x_c,d| of the run (m).
    pub effector_error_max: f64,
    /// The sliding-mode law's gains k of these parameters (the switching term's accelerations,
    /// m/s^2 and rad/s^2).
    pub gains: [f64; 12],
    /// D_gravity of the demand.
    pub gravity: PartStats,
    /// F of the demand.
    pub velocity: PartStats,
    /// The demand's feedback part.
    pub feedback: PartStats,
    /// The demand.
    pub demand: PartStats,
    /// What holding the set point in A needs beyond gravity (D - D_gravity at x_d).
    pub follow: PartStats,
    /// The demand's reach.
    pub demand_reach: ReachStats,
    /// Holding the set point in A: D + F at x_d.
    pub hold_a_reach: ReachStats,
    /// Holding the set point at rest in N.
    pub hold_n_reach: ReachStats,
    /// Least reach ratio of holding in A: below 1 the cables cannot give it.
    pub hold_a_ratio_min: f64,
    /// Share of the samples with a reach ratio below 1.
    pub hold_a_ratio_below_one: f64,
    /// Share of the samples where holding the set point in A is within reach of all twelve
    /// cables.
    pub hold_a_all_share: f64,
    /// The same with the spreader moved sideways by the best offset of
    /// [`best_spreader_offset`] (searched where the set point itself is out of reach).
    pub hold_a_offset_share: f64,
    /// Least margin (N) of holding in A with the spreader at the best offset.
    pub hold_a_offset_margin_min: f64,
    /// Largest best offset (m) where one was needed.
    pub hold_a_offset_max: f64,
    /// Share of the samples where holding the set point in A with the spreader leaned
    /// ([`crate::control::lean`], as the law runs) is within reach of all twelve cables.
    pub hold_a_leaned_share: f64,
    /// Share of the samples where holding the set point at rest in N is within reach of all
    /// twelve cables.
    pub hold_n_all_share: f64,
    /// Largest distance of the end-effector's N-fixed target from its set point in A (m): how
    /// far holding in N moves the load relative to A.
    pub hold_n_excursion_max: f64,
}

/// Accumulates a [`ReachSummary`] from a run's outputs.
#[derive(Debug, Clone)]
pub struct ReachBuilder {
    params: Params,
    controller: Controller,
    allocator: Allocator,
    lo: f64,
    hi: f64,
    from: f64,
    /// A's mean position (the N-fixed target's anchor).
    mean_position: Vector3<f64>,
    s: ReachSummary,
    below_one: u64,
    all: u64,
    offset: u64,
    n_all: u64,
    leaned_all: u64,
}

impl ReachBuilder {
    /// A builder for runs of `params`, counting samples at t >= `from`; the N-fixed target sits
    /// at the set point with A at `mean_position`, level.
    pub fn new(params: &Params, from: f64, mean_position: Vector3<f64>) -> Option<Self> {
        let controller = Controller::new(params).ok()?;
        let allocator = Allocator::new(allocation_settings(params)).ok()?;
        let (lo, hi) = allocator.bounds();
        let mut gains = [0.0; 12];
        let law = SlidingModeController::new(params).ok()?;
        gains.copy_from_slice(law.k.as_slice());
        Some(Self {
            params: *params,
            controller,
            allocator,
            lo,
            hi,
            from,
            mean_position,
            s: ReachSummary {
                samples: 0,
                effector_error_max: 0.0,
                gains,
                gravity: PartStats::default(),
                velocity: PartStats::default(),
                feedback: PartStats::default(),
                demand: PartStats::default(),
                follow: PartStats::default(),
                demand_reach: ReachStats::new(),
                hold_a_reach: ReachStats::new(),
                hold_n_reach: ReachStats::new(),
                hold_a_ratio_min: f64::INFINITY,
                hold_a_ratio_below_one: 0.0,
                hold_n_excursion_max: 0.0,
                hold_a_all_share: 0.0,
                hold_a_offset_share: 0.0,
                hold_a_offset_margin_min: f64::INFINITY,
                hold_a_offset_max: 0.0,
                hold_n_all_share: 0.0,
                hold_a_leaned_share: 0.0,
            },
            below_one: 0,
            all: 0,
            offset: 0,
            n_all: 0,
            leaned_all: 0,
        })
    }

    /// Records one sample: the simulated relative state `rel`, the rotator's motion and the
    /// target there.
    pub fn record(
        &mut self,
        time: f64,
        rel: &RelativeState,
        rotator: &RotatorMotion,
        target: &TargetSample,
    ) {
        if time < self.from {
            return;
        }
        let (p, lo, hi) = (&self.params, self.lo, self.hi);
        let frame = RotatorFrame::new(rotator);
        let s = &mut self.s;
        s.samples += 1;
        let e = (rel.x - target.x).fixed_rows::<3>(6).norm();
        s.effector_error_max = s.effector_error_max.max(e);
        // the law runs with the spreader's set point leaned (module control::lean)
        let leaned = lean::leaned(p, target, &frame);
        if let Some((parts, j)) = demand_parts(p, &self.controller, rel, &frame, &leaned) {
            s.gravity.record(&parts.gravity);
            s.velocity.record(&parts.velocity);
            s.feedback.record(&parts.feedback);
            s.demand.record(&parts.demand);
            s.demand_reach
                .record(&j, &parts.demand, lo, hi, &self.allocator);
        }
        if let Some((need, gravity, j)) = hold_in_a(p, &target.x, &frame) {
            let follow = need - gravity;
            s.follow.record(&follow);
            s.hold_a_reach.record(&j, &need, lo, hi, &self.allocator);
            let m = least_margin(&j, &need, lo, hi).unwrap_or(f64::NEG_INFINITY);
            let (d, m) = if m >= 0.0 {
                self.all += 1;
                (Vector3::zeros(), m)
            } else {
                best_spreader_offset(p, &target.x, &frame, lo, hi, 2.0)
            };
            if m >= 0.0 {
                self.offset += 1;
            }
            s.hold_a_offset_margin_min = s.hold_a_offset_margin_min.min(m);
            s.hold_a_offset_max = s.hold_a_offset_max.max(d.norm());
            let level = level_weight(p);
            let ratio = reach_ratio(&j, &level, &(need - level), lo, hi);
            s.hold_a_ratio_min = s.hold_a_ratio_min.min(ratio);
            if ratio < 1.0 {
                self.below_one += 1;
            }
        }
        if let Some((need, _, j)) = hold_in_a(p, &leaned.x, &frame) {
            if least_margin(&j, &need, lo, hi).is_some_and(|m| m >= 0.0) {
                self.leaned_all += 1;
            }
        }
        let x_n = pose_of_fixed_target(&target.x, &self.mean_position, &frame);
        s.hold_n_excursion_max = s
            .hold_n_excursion_max
            .max((x_n - target.x).fixed_rows::<3>(6).norm());
        if let Some((need, j)) = hold_in_n(p, &x_n, &frame) {
            s.hold_n_reach.record(&j, &need, lo, hi, &self.allocator);
            if least_margin(&j, &need, lo, hi).is_some_and(|m| m >= 0.0) {
                self.n_all += 1;
            }
        }
    }

    /// The summary.
    pub fn finish(mut self) -> ReachSummary {
        let n = self.s.samples;
        let s = &mut self.s;
        for part in [
            &mut s.gravity,
            &mut s.velocity,
            &mut s.feedback,
            &mut s.demand,
            &mut s.follow,
        ] {
            part.finish(n);
        }
        for r in [
            &mut s.demand_reach,
            &mut s.hold_a_reach,
            &mut s.hold_n_reach,
        ] {
            r.finish(n);
        }
        s.hold_a_ratio_below_one = self.below_one as f64 / n.max(1) as f64;
        s.hold_a_all_share = self.all as f64 / n.max(1) as f64;
        s.hold_a_offset_share = self.offset as f64 / n.max(1) as f64;
        s.hold_n_all_share = self.n_all as f64 / n.max(1) as f64;
        s.hold_a_leaned_share = self.leaned_all as f64 / n.max(1) as f64;
        self.s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::paper_set_point;

    /// At rest, level, the set point needs gravity only and is within reach with room to
    /// spare; a held set point and a fixed target in N are the same pose.
    #[test]
    fn at_rest_the_set_point_needs_gravity_only() {
        let p = Params::default();
        let x = paper_set_point();
        let frame = RotatorFrame::new(&RotatorMotion::at_rest());
        let (need, gravity, j) = hold_in_a(&p, &x, &frame).unwrap();
        assert!((need - gravity).norm() < 1e-12);
        assert!((gravity[8] + p.effector.mass * p.gravity).abs() < 1e-9);
        let t = effector_tensions(&j, &need).unwrap();
        assert!(t.min() > 100.0, "{t}");
        let ratio = reach_ratio(&j, &gravity, &Vector12::zeros(), 10.0, 9990.0);
        assert!(ratio.is_infinite());
        let x_n = pose_of_fixed_target(&x, &Vector3::zeros(), &frame);
        assert!((x_n - x).norm() < 1e-12);
    }

    /// A sideways acceleration of A asks the end-effector's cables for a sideways force: the
    /// reach ratio of 1 m/s^2 along x is the fraction of g the geometry gives along x over
    /// 1 m/s^2 (0.060 g at the set point, docs/studies/sea-state-5/), and a tilted A moves the
    /// N-fixed target by the lever arm.
    #[test]
    fn sideways_acceleration_has_a_finite_reach() {
        let p = Params::default();
        let x = paper_set_point();
        let mut m = RotatorMotion::at_rest();
        m.acceleration = Vector3::new(1.0, 0.0, 0.0);
        let frame = RotatorFrame::new(&m);
        let (need, gravity, j) = hold_in_a(&p, &x, &frame).unwrap();
        let follow = need - gravity;
        assert!((follow[6] - p.effector.mass).abs() < 1e-9);
        let ratio = reach_ratio(&j, &gravity, &follow, 0.0, f64::INFINITY);
        assert!(
            (ratio / p.gravity - 0.060).abs() < 0.005,
            "{}",
            ratio / p.gravity
        );
        let mut tilted = RotatorMotion::at_rest();
        tilted.attitude = Vector3::new(0.1, 0.0, 0.0);
        let x_n = pose_of_fixed_target(&x, &Vector3::zeros(), &RotatorFrame::new(&tilted));
        // the effector 10 m below A, A rolled 0.1 rad: about 1 m sideways in A
        assert!(((x_n - x).fixed_rows::<3>(6).norm() - 10.0 * 0.1).abs() < 0.01);
    }
}
