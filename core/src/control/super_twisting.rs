//! The super-twisting law, a second-order sliding mode: `control.law` = 1.
//!
//! # The algorithm
//! Levant (1993, "Sliding order and sliding accuracy in sliding mode control", Int. J. Control
//! 58(6), 1247-1263) introduced the super-twisting algorithm: for a sliding variable s whose
//! rate is the control plus a disturbance, s_dot = u + delta, the continuous control
//!
//!   u = -k1 |s|^(1/2) sgn(s) + v,   v_dot = -k2 sgn(s)
//!
//! brings s and s_dot to zero together in finite time whenever the disturbance's rate is
//! bounded, |delta_dot| <= L, and the gains are large enough for L. Only the integrator v
//! switches; u itself is continuous, and v converges to -delta: the law learns the disturbance
//! instead of pushing against a bound of it as a first-order law does. Moreno and Osorio
//! (2012, "Strict Lyapunov functions for the super-twisting algorithm", IEEE Trans. Automatic
//! Control 57(4), 1035-1040) later proved the same with a strict Lyapunov function, a quadratic
//! form in (|s|^(1/2) sgn(s), v), which also gives an estimate of the convergence time and
//! covers perturbations of s_dot that vanish with s like |s|^(1/2).
//!
//! # On this robot
//! Row by row on the paper's 12 coordinates, with the paper's own sliding surface:
//!
//! - signal: s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27, `control.lambda`), so
//!   `control.surface_norm` and `/state.surface` mean what they do for the paper's law;
//! - wrench: F + D_gravity + M (x_ddot_d - Lambda (x_dot - x_dot_d) + u), the paper's Eq. 33
//!   with its switching term -K sat(s / Phi) replaced by the u above. Then s_dot = u + delta
//!   with delta = -M^-1 D_unknown, the wave-induced part of the model;
//! - memory: v, one real per row (m/s2 or rad/s2, an acceleration of its coordinate), zero at
//!   the start of a run.
//!
//! # Gains
//! With `control.auto_gains` (the default) the gains come from the same design sea motion as
//! the paper's (`sea.amplitude.*`, `sea.frequency.*`). A wave of angular frequency omega and
//! amplitude A has a rate of at most omega A, so the rate of the paper's disturbance bound
//! D_bar (Eq. 35, [`super::disturbance_bound`]) is at most omega_max D_bar, omega_max the largest
//! design frequency of an axis that moves; through M at the initial state, as the paper's
//! Eq. 31 does for K, L_i = m + sum_j |M^-1_ij| omega_max D_bar_j, with a margin m
//! (`control.super_twisting.margin`, 1 m/s3) for what the bound leaves out. Then
//! k1 = 1.5 L^(1/2) and k2 = 1.1 L, the pair Levant recommends for the same algorithm in his
//! exact differentiator (1998, "Robust exact differentiation via sliding mode technique",
//! Automatica 34(3), 379-384). The convergence conditions of the two papers above are
//! sufficient ones, and this pair is not claimed to meet them; it is checked in simulation
//! instead (tests/control_law.rs): the paper's
//! heave (1 m at 0.5 pi rad/s) gives L = (0.5 pi)^3 + 1 = 4.88 m/s3 on the two z rows,
//! k1 = 3.31 and k2 = 5.36, and the end-effector tracks within 0.14 mm after the reaching
//! phase (the paper's law: 6.3 mm); at sea state 4 (fixtures/sea-state-4.toml) within 0.08 mm
//! over 600 s (the paper's law: 2.5 mm). With `control.auto_gains` false the law takes
//! `control.super_twisting.k1[i]` and `k2[i]`, by default 3.5 and 5.5 on every row: the
//! automatic gains of the paper's heave, rounded up.
//!
//! # The boundary layer
//! Integrated by an explicit solver, sgn(s) would flip at every stage once s is at zero, and
//! |s|^(1/2) has an infinite slope there; both would drive an error-controlled step to its
//! floor. Within |s| < phi (`control.super_twisting.phi`, 1 mm/s) the law takes sgn(s) as
//! s / phi and |s|^(1/2) sgn(s) as phi^(1/2) s / phi: a PI law on s with proportional gain
//! k1 / phi^(1/2) and integral gain k2 / phi (with the paper's gains on the z rows 105 /s and
//! 5360 /s2, damping 0.7), continuous at |s| = phi; outside the layer it is the algorithm
//! above. A disturbance of angular frequency omega then leaves |s| of about
//! omega phi |delta| / k2 (the integral gain's share), 0.7 mm/s for the paper's heave: a
//! tracking error of 0.14 mm. A wider layer is smoother and less accurate (phi = 10 mm/s:
//! 1.4 mm).
//!
//! # Sampled control and wind-up
//! With `control.period` > 0 the memory moves once per sample by forward Euler over the period
//! (the discrete integrator of a digital controller); the integral gain k2 / phi must stay
//! well below 1 / period^2 (2.5e5 /s2 at 2 ms). Nothing bounds v: while the tension bounds bind
//! and the wrench is not met, v winds up at a rate of at most k2, and unwinds at that rate
//! afterwards.

use super::model::RotatorFrameModel;
use super::sliding_mode::reaching_bound;
use super::{ControlLaw, Demand, TargetSample};
use super::Robot;
use crate::plant::kinematics::{KinematicsError, Vector12};
use crate::plant::RelativeState;
use crate::table::{Row, NO_RANGE};

/// The law's rows: `control.super_twisting.*`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingConfig {
    /// k1_i, the gain of the |s|^(1/2) term, used when `control.auto_gains` is false
    /// (m^(1/2)/s^(3/2) or rad^(1/2)/s^(3/2)).
    pub k1: [f64; 12],
    /// k2_i, the integrator's gain, used when `control.auto_gains` is false (m/s3 or rad/s3).
    pub k2: [f64; 12],
    /// The boundary layer phi (m/s or rad/s of s).
    pub phi: f64,
    /// The margin m added to the bound L of the disturbance's rate (m/s3 or rad/s3).
    pub margin: f64,
}

impl Default for SuperTwistingConfig {
    /// Manual gains that cover the paper's heave on every row; phi 1 mm/s; margin 1.
    fn default() -> Self {
        Self {
            k1: [3.5; 12],
            k2: [5.5; 12],
            phi: 1e-3,
            margin: 1.0,
        }
    }
}

/// The super-twisting law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwisting {
    /// Lambda (1/s), the paper's slopes.
    pub lambda: Vector12,
    /// k1.
    pub k1: Vector12,
    /// k2.
    pub k2: Vector12,
    /// The boundary layer phi.
    pub phi: f64,
}

/// The unit of k2_i: a rate of an acceleration of coordinate `i` (x, y, z, roll, pitch, yaw
/// of B, then of C).
fn k2_unit(i: usize) -> &'static str {
    if i % 6 < 3 {
        "m/s3"
    } else {
        "rad/s3"
    }
}

impl ControlLaw for SuperTwisting {
    type Config = SuperTwistingConfig;
    /// v, the integrator of each row (m/s2 or rad/s2, an acceleration of its coordinate).
    type State = Vector12;
    const NAME: &'static str = "super_twisting";
    const DESCRIPTION: &'static str = "super-twisting second-order sliding mode (Levant 1993) on the same signal s: -k1 |s|^(1/2) sgn(s) + v with the integrator v_dot = -k2 sgn(s) as its memory, linear within |s| < control.super_twisting.phi, gains control.super_twisting.k1 and k2 or, with control.auto_gains, from the design sea motion (docs/control.md)";

    fn rows<P: Robot>() -> Vec<Row<P>> {
        let mut rows = Vec::new();
        for i in 0..12 {
            rows.push(Row::<P>::non_negative(crate::config_row_at!(
                    Real,
                    i,
                    format!("control.super_twisting.k1[{}]", i + 1),
                    "",
                    NO_RANGE,
                    format!("Super-twisting gain k1_{} of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)", i + 1),
                    |c, i| c.laws.super_twisting.k1[i]
                )));
        }
        for i in 0..12 {
            rows.push(Row::<P>::non_negative(crate::config_row_at!(
                    Real,
                    i,
                    format!("control.super_twisting.k2[{}]", i + 1),
                    k2_unit(i),
                    NO_RANGE,
                    format!("Super-twisting gain k2_{} of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)", i + 1),
                    |c, i| c.laws.super_twisting.k2[i]
                )));
        }
        let phi: Row<P> = crate::config_row!(
            Real,
            "control.super_twisting.phi",
            "",
            NO_RANGE,
            "Super-twisting boundary layer: within |s| < phi the law is linear in s (a PI law on s), continuous at |s| = phi; in the units of s (m/s, rad/s)",
            |c| c.laws.super_twisting.phi
        );
        rows.push(phi.positive());
        let margin: Row<P> = crate::config_row!(
            Real,
            "control.super_twisting.margin",
            "",
            NO_RANGE,
            "Super-twisting with control.auto_gains: the margin added to the bound L of the disturbance's rate of each row (m/s3 or rad/s3), k1 = 1.5 sqrt(L), k2 = 1.1 L",
            |c| c.laws.super_twisting.margin
        );
        rows.push(margin.non_negative());
        rows
    }

    /// Every range of the law's rows is checked with the other rows' (`Params::validate`).
    fn validate(_: &SuperTwistingConfig) -> Result<(), super::LawConfigError> {
        Ok(())
    }

    fn new<P: Robot>(params: &P) -> Result<Self, KinematicsError> {
        let c = params.control();
        let st = &c.laws.super_twisting;
        let (k1, k2) = if c.laws.sliding_mode.auto_gains {
            let sea = &c.laws.sliding_mode.sea;
            let omega_max = (0..6)
                .filter(|&a| sea.amplitude[a] > 0.0)
                .map(|a| sea.frequency[a])
                .fold(0.0, f64::max);
            let rate_bound = super::disturbance_bound(params) * omega_max;
            let l = reaching_bound(params, Vector12::repeat(st.margin), &rate_bound)?;
            (l.map(|l| 1.5 * l.sqrt()), l * 1.1)
        } else {
            (
                Vector12::from_column_slice(&st.k1),
                Vector12::from_column_slice(&st.k2),
            )
        };
        Ok(Self {
            lambda: Vector12::from_column_slice(&c.laws.sliding_mode.lambda),
            k1,
            k2,
            phi: st.phi,
        })
    }

    /// F + D_gravity + M (x_ddot_d - Lambda (x_dot - x_dot_d) - k1 psi(s) + v), and v's rate
    /// -k2 sat(s / phi), with psi(s) = sqrt(max(|s|, phi)) sat(s / phi).
    #[inline]
    fn demand(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        memory: &Vector12,
    ) -> Demand<Vector12> {
        let error = state.x - target.x;
        let error_rate = state.x_dot - target.v;
        let s = error_rate + self.lambda.component_mul(&error);
        let phi = self.phi;
        let sat = s.map(|s| (s / phi).clamp(-1.0, 1.0));
        let root = s.zip_map(&sat, |s, sat| s.abs().max(phi).sqrt() * sat);
        let u = memory - self.k1.component_mul(&root);
        let accel = target.a - self.lambda.component_mul(&error_rate) + u;
        Demand {
            wrench: model.f + model.d_gravity + model.m_mul(&accel),
            signal: s,
            rate: -self.k2.component_mul(&sat),
        }
    }

    /// The paper's sliding surface s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27).
    #[inline]
    fn signal(&self, error: &Vector12, error_rate: &Vector12, _memory: &Vector12) -> Vector12 {
        error_rate + self.lambda.component_mul(error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    // the tests build the robot's parameters (the layer above) to have a robot to control
    use crate::params::Params;
    use crate::control::{Law, LawId, LawMemory};

    fn law(params: &Params) -> SuperTwisting {
        <SuperTwisting as ControlLaw>::new(params).unwrap()
    }

    #[test]
    fn auto_gains_of_the_paper_heave() {
        let p = Params::default();
        let l = law(&p);
        let bound = (0.5 * std::f64::consts::PI).powi(3) + 1.0;
        for row in [2, 8] {
            assert!((l.k2[row] - 1.1 * bound).abs() < 1e-9, "k2 {}", l.k2[row]);
            assert!((l.k1[row] - 1.5 * bound.sqrt()).abs() < 1e-9);
        }
        // rows the heave does not reach keep the margin
        assert!((l.k2[0] - 1.1).abs() < 1e-9 && (l.k1[0] - 1.5).abs() < 1e-9);
    }

    #[test]
    fn manual_gains_and_the_law_within_and_outside_the_layer() {
        let mut p = Params::default();
        p.control.laws.sliding_mode.auto_gains = false;
        p.control.laws.super_twisting.k1 = [2.0; 12];
        p.control.laws.super_twisting.k2 = [3.0; 12];
        let l = law(&p);
        assert_eq!(l.k1, Vector12::repeat(2.0));
        let phi = l.phi;
        let model = RotatorFrameModel::zeros();
        let target = TargetSample {
            x: Vector12::zeros(),
            v: Vector12::zeros(),
            a: Vector12::zeros(),
        };
        // s = x_dot: half the layer on row 1, far outside on row 2 (negative)
        let mut x_dot = Vector12::zeros();
        x_dot[0] = 0.5 * phi;
        x_dot[1] = -4.0;
        let state = RelativeState {
            x: Vector12::zeros(),
            x_dot,
        };
        let v = Vector12::repeat(0.25);
        let d = l.demand(&model, &state, &target, &v);
        assert_eq!(d.signal, x_dot);
        assert!((d.rate[0] + 3.0 * 0.5).abs() < 1e-12, "linear within the layer");
        assert_eq!(d.rate[1], 3.0, "sgn outside it");
        assert_eq!(d.rate[2], 0.0);
        // with M = 0 the wrench is F + D_gravity = 0 whatever u: the law's accelerations are
        // checked through the memory's rate and the signal only
        assert_eq!(d.wrench, Vector12::zeros());
    }

    #[test]
    fn the_law_list_maps_code_name_and_memory() {
        assert_eq!(LawId::from_code(1), Some(LawId::SuperTwisting));
        assert_eq!(LawId::SuperTwisting.name(), "super_twisting");
        assert_eq!(LawId::from_code(2), None);
        let mut p = Params::default();
        p.control.law = LawId::SuperTwisting;
        let l = Law::new(&p).unwrap();
        assert_eq!(l.id(), LawId::SuperTwisting);
        let m = l.initial_memory();
        assert_eq!(m.encode(), vec![0.0; 12]);
        assert_eq!(LawMemory::decode(LawId::SuperTwisting, &[1.0; 12]).unwrap().encode(), vec![1.0; 12]);
        let e = LawMemory::decode(LawId::SuperTwisting, &[1.0; 3]).unwrap_err();
        assert!(e.contains("super_twisting") && e.contains("3 words"), "{e}");
        assert!(LawMemory::decode(LawId::SlidingMode, &[]).is_ok());
    }

    #[test]
    fn refuses_bad_rows_by_name() {
        let mut p = Params::default();
        p.control.law = LawId::SuperTwisting;
        p.control.laws.super_twisting.phi = 0.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("control.super_twisting.phi = 0"), "{e}");
        p.control.laws.super_twisting.phi = 1e-3;
        p.control.laws.super_twisting.k2[4] = f64::NAN;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("control.super_twisting.k2[5] = NaN"), "{e}");
        // every row's range is checked, whichever law runs: a NaN gain is bad input anyway
        p.control.law = LawId::SlidingMode;
        assert!(p.validate().is_err());
        p.control.laws.super_twisting.k2[4] = 1.0;
        p.validate().unwrap();
    }
}
