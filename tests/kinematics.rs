//! The fast paths of the kinematics against their textbook forms: the hand-written 6x6
//! elimination against nalgebra's LU, the Euler-angle trigonometry read off a rotation matrix
//! against sin/cos of the angles, and the in-place structure matrix against a fresh one.

use cablerobot::euler::{
    euler_rate_matrix, euler_rate_matrix_dot, euler_rate_matrix_inverse, rotation_zyx, EulerTrig,
};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::plant::kinematics::{
    solve6, structure_matrix, Configuration, StructureMatrix, Vector12, Vector6,
};
use nalgebra::{Matrix3, Matrix6, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn angles(rng: &mut ChaCha8Rng, pitch_max: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-3.1..3.1),
        rng.random_range(-pitch_max..pitch_max),
        rng.random_range(-3.1..3.1),
    )
}

#[test]
fn solve6_agrees_with_lu_and_refuses_singular_systems() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        let a = Matrix6::from_fn(|_, _| rng.random_range(-1.0..1.0));
        let b = Vector6::from_fn(|_, _| rng.random_range(-10.0..10.0));
        let want = a.lu().solve(&b).expect("a random matrix is regular");
        let got = solve6(&a, &b).expect("regular");
        // the residual, relative to the size of the system
        let residual = (a * got - b).norm() / (a.norm() * got.norm() + b.norm());
        worst = worst.max(residual);
        assert!(
            (got - want).norm() <= 1e-8 * (1.0 + want.norm()),
            "{got} vs {want}"
        );
    }
    assert!(worst < 1e-14, "worst relative residual {worst:e}");

    // partial pivoting: a zero leading entry is no obstacle
    let mut a = Matrix6::identity();
    a.swap_rows(0, 3);
    let b = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    assert_eq!(
        solve6(&a, &b),
        Some(Vector6::new(4.0, 2.0, 3.0, 1.0, 5.0, 6.0))
    );

    // singular (two equal rows, a zero column) and non-finite systems give None
    let mut a = Matrix6::from_fn(|r, c| (r * 6 + c) as f64 + 1.0);
    a.set_row(4, &a.row(1).clone_owned());
    assert_eq!(solve6(&a, &b), None);
    let mut a = Matrix6::identity();
    a.set_column(2, &Vector6::zeros());
    assert_eq!(solve6(&a, &b), None);
    let mut a = Matrix6::identity();
    a[(1, 1)] = f64::NAN;
    assert_eq!(solve6(&a, &b), None);
    assert_eq!(
        solve6(&Matrix6::identity(), &Vector6::repeat(f64::INFINITY)),
        None
    );
}

#[test]
fn euler_trigonometry_from_the_rotation_matrix_matches_the_angles() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..2000 {
        let psi = angles(&mut rng, 1.5);
        let psi_dot = angles(&mut rng, 1.0);
        let r = rotation_zyx(&psi);
        let from_r = EulerTrig::from_rotation(&r, &psi);
        let close = |a: &Matrix3<f64>, b: &Matrix3<f64>| (a - b).amax() < 1e-12;
        assert!(close(&from_r.p(), &euler_rate_matrix(&psi)), "P at {psi}");
        assert!(close(
            &from_r.p_dot(&psi_dot),
            &euler_rate_matrix_dot(&psi, &psi_dot)
        ));
        let p_inv = from_r.p_inverse().expect("pitch below 90 degrees");
        let want = euler_rate_matrix_inverse(&psi).expect("pitch below 90 degrees");
        assert!(
            (p_inv - want).amax() < 1e-9 * (1.0 + want.amax()),
            "P^-1 at {psi}"
        );
        assert!((p_inv * from_r.p() - Matrix3::identity()).amax() < 1e-9);
    }
    // at gimbal lock R cannot tell roll from yaw: the angles serve, and P^-1 does not exist
    let locked = Vector3::new(0.3, std::f64::consts::FRAC_PI_2, -0.2);
    let t = EulerTrig::from_rotation(&rotation_zyx(&locked), &locked);
    assert_eq!(t, EulerTrig::from_angles(&locked));
    assert!(t.p_inverse().is_none());
}

#[test]
fn structure_matrix_updated_in_place_equals_a_fresh_one() {
    let params = Params::default();
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let mut j = StructureMatrix::zeros();
    for _ in 0..200 {
        let mut x: Vector12 = paper_set_point();
        for i in 0..12 {
            x[i] += rng.random_range(-0.2..0.2);
        }
        let config = Configuration::from_coordinates(&x);
        j.update(&params.geometry, &config).unwrap();
        let fresh = structure_matrix(&params.geometry, &config).unwrap();
        assert_eq!(j, fresh);
        // a unit tension in a direct cable pulls the spreader along a unit vector
        for c in 0..6 {
            let force = j.upper.fixed_view::<3, 1>(0, c).norm();
            assert!((force - 1.0).abs() < 1e-12, "cable {} pulls {force}", c + 1);
        }
    }
}

/// The cables' length rates are the gradients' products with the bodies' velocities,
/// dL_i/dt = g_i . nu, when the rotator stands still: at the paper's pose after 0.5 s, with
/// random linear and angular velocities of both bodies (the state's own components: linear
/// in N, angular in body axes). The drives' implicit stages take their dashpots' Jacobian from
/// these gradients, where a wrong sign changes no other test's figures. The lengths and rates
/// themselves are those of the plant's cable loads.
#[test]
fn the_cable_rate_gradients_give_the_length_rates() {
    use cablerobot::rotator::{RotatorFrame, RotatorTrajectory, SinusoidalMotion};
    let params = Params::default();
    let motion = SinusoidalMotion::paper_heave();
    let targets = cablerobot::Targets::set_point(paper_set_point());
    let mut sim = cablerobot::Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    for _ in 0..50 {
        sim.step(0.01, &motion, &targets).unwrap();
    }
    let mut still = motion.at(sim.time());
    still.velocity = Vector3::zeros();
    still.attitude_rate = Vector3::zeros();
    still.acceleration = Vector3::zeros();
    still.attitude_acc = Vector3::zeros();
    let frame = RotatorFrame::new(&still);
    let plant = params.plant();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..20 {
        let mut state = *sim.state();
        // (offsets 0 and 13: position, velocity, quaternion, body rates)
        let mut nu = [0.0; 12];
        for (k, o) in [3, 10, 16, 23].into_iter().enumerate() {
            for j in 0..3 {
                let v = rng.random_range(-2.0..2.0);
                state.x[o + j] = v;
                nu[3 * k + j] = v;
            }
        }
        let (lengths, rates, g) = plant.rate_gradients(&state, &frame);
        // the same lengths and rates as the plant's cable loads, a path of their own
        let loads = plant.cable_loads(&state, &frame, &Vector12::zeros());
        for i in 0..12 {
            assert!(
                (lengths[i] - loads.length[i]).abs() <= 1e-12 * lengths[i],
                "cable {}",
                i + 1
            );
            assert!(
                (rates[i] - loads.length_rate[i]).abs() <= 1e-12 * (1.0 + rates[i].abs()),
                "cable {}: rate {} vs {}",
                i + 1,
                rates[i],
                loads.length_rate[i]
            );
        }
        for (i, rate) in rates.iter().enumerate() {
            let dot: f64 = (0..12).map(|j| g[(j, i)] * nu[j]).sum();
            assert!(
                (dot - rate).abs() <= 1e-12 * (1.0 + rate.abs()),
                "cable {}: g . nu = {dot}, length rate {rate}",
                i + 1
            );
        }
    }
}

/// The inertial state built from relative coordinates and rates reads them back: from a
/// rotator that moves, turns and accelerates (random motions), with random relative poses and
/// rates of both bodies, `PlantState::from_relative` then `relative` is the identity (within
/// 1e-12). The initial state of every run is built this way.
#[test]
fn relative_coordinates_round_trip_through_the_inertial_state() {
    use cablerobot::plant::{PlantState, RelativeState};
    use cablerobot::rotator::{RotatorFrame, RotatorMotion};
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let v3 = |rng: &mut ChaCha8Rng, a: f64| {
        Vector3::new(
            rng.random_range(-a..a),
            rng.random_range(-a..a),
            rng.random_range(-a..a),
        )
    };
    for _ in 0..50 {
        let motion = RotatorMotion {
            position: v3(&mut rng, 5.0),
            attitude: v3(&mut rng, 0.3),
            velocity: v3(&mut rng, 2.0),
            attitude_rate: v3(&mut rng, 0.5),
            acceleration: v3(&mut rng, 2.0),
            attitude_acc: v3(&mut rng, 0.5),
        };
        let frame = RotatorFrame::new(&motion);
        let mut rel = RelativeState {
            x: paper_set_point(),
            x_dot: Vector12::zeros(),
        };
        for k in 0..2 {
            let p = v3(&mut rng, 0.5);
            let a = v3(&mut rng, 0.2);
            let v = v3(&mut rng, 1.0);
            let w = v3(&mut rng, 0.5);
            for j in 0..3 {
                rel.x[6 * k + j] += p[j];
                rel.x[6 * k + 3 + j] = a[j];
                rel.x_dot[6 * k + j] = v[j];
                rel.x_dot[6 * k + 3 + j] = w[j];
            }
        }
        let back = PlantState::from_relative(&rel, &frame).relative(&frame);
        let dx = (back.x - rel.x).amax();
        let dv = (back.x_dot - rel.x_dot).amax();
        assert!(
            dx < 1e-12 && dv < 1e-12,
            "round trip off by {dx:.3e} (x), {dv:.3e} (rates)"
        );
    }
}
