//! The paper's rotator-frame model (Eqs. 17-26, `model.rs`) against the independent inertial
//! Newton-Euler plant with quaternions (`plant.rs`).
//!
//! For random states, random rotator motions (translation and rotation, with rates and
//! accelerations) and random tensions, the model's x_ddot = M^-1 (J T - F - D) is mapped to
//! inertial accelerations with the exact kinematic identities of Eqs. (5)-(9):
//!   a_B = x_ddot_A + R_A (x_ddot_b + alpha_A x x_b + w_A x (w_A x x_b) + 2 w_A x x_dot_b),
//!   alpha_BN = R_A (alpha_A + R_AB (dP dPsi + P ddPsi) + w_A x R_AB P dPsi),
//! and compared with the plant's dv/dt and R_B dw/dt. Agreement to 1e-9 relative tests both the
//! plant and the paper's derivation (with the errata of docs/errata.md applied).

use cablerobot::control::model::{disturbance, RotatorFrameModel};
use cablerobot::euler::{euler_rate_matrix, euler_rate_matrix_dot, rotation_zyx};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::plant::kinematics::{Configuration, Vector12};
use cablerobot::plant::{PlantState, RelativeState};
use cablerobot::rotator::{RotatorFrame, RotatorMotion};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn v3(rng: &mut ChaCha8Rng, scale: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
    )
}

fn random_case(rng: &mut ChaCha8Rng) -> (RelativeState, RotatorMotion, Vector12) {
    let mut x = paper_set_point();
    let mut x_dot = Vector12::zeros();
    for k in 0..2 {
        let o = 6 * k;
        let shifted = x.fixed_rows::<3>(o) + v3(rng, 0.5);
        x.fixed_rows_mut::<3>(o).copy_from(&shifted);
        x.fixed_rows_mut::<3>(o + 3).copy_from(&v3(rng, 0.4));
        x_dot.fixed_rows_mut::<3>(o).copy_from(&v3(rng, 1.0));
        x_dot.fixed_rows_mut::<3>(o + 3).copy_from(&v3(rng, 0.5));
    }
    let rotator = RotatorMotion {
        position: v3(rng, 5.0),
        attitude: v3(rng, 0.3),
        velocity: v3(rng, 2.0),
        attitude_rate: v3(rng, 0.3),
        acceleration: v3(rng, 3.0),
        attitude_acc: v3(rng, 0.3),
    };
    let tension = Vector12::from_fn(|_, _| rng.random_range(0.0..1500.0));
    (RelativeState { x, x_dot }, rotator, tension)
}

#[test]
fn rotator_frame_model_and_inertial_plant_give_the_same_accelerations() {
    let params = Params::default();
    let plant = params.plant();
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let mut worst = 0.0f64;
    for case in 0..500 {
        let (rel, rotator, tension) = random_case(&mut rng);
        let frame = RotatorFrame::new(&rotator);
        let model = RotatorFrameModel::new(&params, &rel.x, &rel.x_dot, &frame).unwrap();
        let config = Configuration::from_coordinates(&rel.x);
        let d = disturbance(&params, &config, &rel.x, &rel.x_dot, &frame);
        let x_ddot = model.accelerations(&tension, &d).unwrap();

        let state = PlantState::from_relative(&rel, &frame);
        // the plant's state reproduces the relative coordinates it was built from
        let back = state.relative(&frame);
        assert!((back.x - rel.x).norm() < 1e-12 && (back.x_dot - rel.x_dot).norm() < 1e-12);
        let dx = plant.derivative(&state, &frame, &tension);

        let r_a = rotator.rotation();
        let w_a = rotator.omega();
        let alpha_a = rotator.alpha();
        for (k, o_plant) in [(0usize, 0usize), (1, 13)] {
            let o = 6 * k;
            let pos = rel.x.fixed_rows::<3>(o).into_owned();
            let psi = rel.x.fixed_rows::<3>(o + 3).into_owned();
            let vel = rel.x_dot.fixed_rows::<3>(o).into_owned();
            let psi_dot = rel.x_dot.fixed_rows::<3>(o + 3).into_owned();
            let acc = x_ddot.fixed_rows::<3>(o).into_owned();
            let psi_ddot = x_ddot.fixed_rows::<3>(o + 3).into_owned();
            let a_model = rotator.acceleration
                + r_a
                    * (acc
                        + alpha_a.cross(&pos)
                        + w_a.cross(&w_a.cross(&pos))
                        + 2.0 * w_a.cross(&vel));
            let r_rel = rotation_zyx(&psi);
            let p = euler_rate_matrix(&psi);
            let alpha_rel = euler_rate_matrix_dot(&psi, &psi_dot) * psi_dot + p * psi_ddot;
            let alpha_model =
                r_a * (alpha_a + r_rel * alpha_rel + w_a.cross(&(r_rel * (p * psi_dot))));

            let a_plant: Vector3<f64> = dx.fixed_rows::<3>(o_plant + 3).into_owned();
            let r_b = state.body(k).attitude.to_rotation_matrix().into_inner();
            let alpha_plant = r_b * dx.fixed_rows::<3>(o_plant + 10).into_owned();

            let ea = (a_model - a_plant).norm() / a_plant.norm().max(1.0);
            let ew = (alpha_model - alpha_plant).norm() / alpha_plant.norm().max(1.0);
            worst = worst.max(ea).max(ew);
            assert!(
                ea < 1e-9,
                "case {case}, body {k}: linear {a_model} vs {a_plant}"
            );
            assert!(
                ew < 1e-9,
                "case {case}, body {k}: angular {alpha_model} vs {alpha_plant}"
            );
        }
    }
    println!("worst relative disagreement over 500 cases: {worst:.2e}");
}
