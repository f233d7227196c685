//! The tension-feasible allocation (core/src/control/allocation/) at the real geometry: exact where
//! no bound binds, KKT-optimal where bounds bind, the same optimum as an independent interior-point
//! solver, the end-effector's priority, warm start equal to cold start, no heap allocation per
//! call, and parameters refused by name.

use cablerobot::control::allocation::{
    AllocationError, AllocationSettings, AllocationSettingsError, Allocator, Band, WarmStart,
    BAND_MIN_WIDTH,
};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::plant::kinematics::{
    structure_matrix, Configuration, Matrix12, StructureMatrix, Vector12,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[path = "counting/mod.rs"]
mod counting;

#[global_allocator]
static GLOBAL: counting::Counting = counting::Counting;

// ---- the problem at the real geometry ----

fn params() -> Params {
    Params::default()
}

fn j_at(x: &Vector12) -> StructureMatrix {
    structure_matrix(&params().geometry, &Configuration::from_coordinates(x)).unwrap()
}

/// The static wrench the cables must supply: the weights of B and C (NED, z down).
fn static_wrench() -> Vector12 {
    let p = params();
    let mut w = Vector12::zeros();
    w[2] = -p.spreader.mass * p.gravity;
    w[8] = -p.effector.mass * p.gravity;
    w
}

/// A pose near the set point: positions within 0.3 m, angles within 0.1 rad.
fn random_pose(rng: &mut ChaCha8Rng) -> Vector12 {
    let mut x = paper_set_point();
    for i in 0..12 {
        let r = if matches!(i, 0..=2 | 6..=8) { 0.3 } else { 0.1 };
        x[i] += rng.random_range(-r..r);
    }
    x
}

/// The static wrench plus random perturbations of amplitude `spreader` (N, N m on B) and
/// `effector` (N, N m on C).
fn random_wrench(rng: &mut ChaCha8Rng, spreader: f64, effector: f64) -> Vector12 {
    let mut w = static_wrench();
    for i in 0..12 {
        let a = if i < 6 { spreader } else { effector };
        w[i] += rng.random_range(-a..a);
    }
    w
}

fn settings(tension_max: f64) -> AllocationSettings {
    AllocationSettings::new(0.0, tension_max)
}

fn weights(s: &AllocationSettings) -> [f64; 12] {
    let mut d = [0.0; 12];
    for (i, di) in d.iter_mut().enumerate() {
        *di = match i {
            0..=2 => s.weight_spreader_position,
            3..=5 => s.weight_spreader_attitude,
            _ => s.weight_effector,
        };
    }
    d
}

/// H = J^T S^2 J and f = J^T S^2 w of the objective 1/2 x^T H x - f^T x (dense, by hand).
fn normal_equations(
    j: &StructureMatrix,
    w: &Vector12,
    s: &AllocationSettings,
) -> (Matrix12, Vector12) {
    let jm = j.matrix();
    let d = weights(s);
    let mut sj = jm;
    let mut sw = *w;
    for r in 0..12 {
        for c in 0..12 {
            sj[(r, c)] *= d[r];
        }
        sw[r] *= d[r];
    }
    (jm.transpose() * sj, jm.transpose() * sw)
}

/// Whether the end-effector rows can be met exactly within the bounds: the pulley tensions are
/// fixed by them (lower block square), so they must lie in [lo, hi].
fn effector_reachable(j: &StructureMatrix, w: &Vector12, lo: f64, hi: f64) -> bool {
    let wc: cablerobot::plant::kinematics::Vector6 = w.fixed_rows::<6>(6).into_owned();
    let tp = j.lower.lu().solve(&wc).unwrap();
    tp.iter().all(|t| *t >= lo && *t <= hi)
}

/// Independent reference: a primal-dual interior-point method on 1/2 x^T H x - f^T x over the
/// box [lo_i, hi_i], on the normal equations with nalgebra's Cholesky. The slacks x - lo and
/// hi - x are iterated as variables of their own, so that they can shrink far below the
/// rounding of x.
fn interior_point(h: &Matrix12, f: &Vector12, lo: &Vector12, hi: &Vector12) -> Vector12 {
    let mut sl = 0.5 * (hi - lo);
    let mut su = sl;
    let x_of = |sl: &Vector12, su: &Vector12| {
        Vector12::from_fn(|i, _| {
            if sl[i] < su[i] {
                lo[i] + sl[i]
            } else {
                hi[i] - su[i]
            }
        })
    };
    let scale = h.norm() * hi.amax().max(1.0);
    let mut zl = Vector12::repeat(scale * 1e-2);
    let mut zu = Vector12::repeat(scale * 1e-2);
    for _ in 0..300 {
        let x = x_of(&sl, &su);
        let mu = (sl.dot(&zl) + su.dot(&zu)) / 24.0;
        let rd = h * x - f - zl + zu;
        if mu < 1e-10 && rd.norm() < 1e-12 * (f.norm() + scale) {
            return x;
        }
        let sigma = 0.1;
        let mut m = *h;
        let mut rhs = -rd;
        for i in 0..12 {
            m[(i, i)] += zl[i] / sl[i] + zu[i] / su[i];
            rhs[i] += (sigma * mu / sl[i] - zl[i]) - (sigma * mu / su[i] - zu[i]);
        }
        let dx = m.cholesky().expect("positive definite").solve(&rhs);
        let mut dzl = Vector12::zeros();
        let mut dzu = Vector12::zeros();
        for i in 0..12 {
            dzl[i] = (sigma * mu - sl[i] * zl[i] - zl[i] * dx[i]) / sl[i];
            dzu[i] = (sigma * mu - su[i] * zu[i] + zu[i] * dx[i]) / su[i];
        }
        let mut step: f64 = 1.0;
        for i in 0..12 {
            for (v, dv) in [
                (sl[i], dx[i]),
                (su[i], -dx[i]),
                (zl[i], dzl[i]),
                (zu[i], dzu[i]),
            ] {
                if dv < 0.0 {
                    step = step.min(-0.995 * v / dv);
                }
            }
        }
        sl += step * dx;
        su -= step * dx;
        zl += step * dzl;
        zu += step * dzu;
    }
    panic!("the interior-point reference did not converge");
}

/// A generated bounded problem: pose, wrench, and whether the effector rows are reachable.
struct Case {
    j: StructureMatrix,
    w: Vector12,
    reachable: bool,
}

/// `n` problems whose exact solution leaves [lo, hi], half with reachable effector rows.
fn bounded_cases(seed: u64, n: usize, s: &AllocationSettings) -> Vec<Case> {
    let (lo, hi) = s.bounds();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cases = Vec::new();
    let (mut reachable, mut unreachable) = (0, 0);
    while reachable + unreachable < n {
        let x = random_pose(&mut rng);
        let j = j_at(&x);
        let want_reachable = reachable <= unreachable;
        let w = if want_reachable {
            random_wrench(&mut rng, 1500.0, 300.0)
        } else {
            random_wrench(&mut rng, 1500.0, 3000.0)
        };
        let exact = j.solve(&w).unwrap();
        if exact.iter().all(|t| *t >= lo && *t <= hi) {
            continue;
        }
        let r = effector_reachable(&j, &w, lo, hi);
        if r != want_reachable {
            continue;
        }
        if r {
            reachable += 1;
        } else {
            unreachable += 1;
        }
        cases.push(Case { j, w, reachable: r });
    }
    cases
}

/// The settings the bounded tests run with: default limits, a low winch rating (so upper
/// bounds bind too), and a zero attitude weight (rank-deficient objective).
fn test_settings() -> Vec<AllocationSettings> {
    let mut low_max = settings(1500.0);
    low_max.margin = 25.0;
    let mut no_attitude = settings(10_000.0);
    no_attitude.weight_spreader_attitude = 0.0;
    vec![settings(10_000.0), low_max, no_attitude]
}

// ---- (a) exact where no bound binds ----

#[test]
fn set_point_allocation_is_the_exact_solve_bit_for_bit() {
    let j = j_at(&paper_set_point());
    let w = static_wrench();
    let mut alloc = Allocator::new(settings(10_000.0)).unwrap();
    let a = alloc.allocate(&j, &w).unwrap();
    let exact = j.solve(&w).unwrap();
    assert!(!a.active);
    assert_eq!((a.at_lower, a.at_upper, a.iterations), (0, 0, 0));
    for i in 0..12 {
        assert_eq!(a.tensions[i].to_bits(), exact[i].to_bits(), "T{}", i + 1);
    }
    let expected = [
        568.5, 568.5, 333.6, 907.2, 907.2, 333.6, 327.3, 327.3, 354.1, 643.5, 354.1, 643.5,
    ];
    for (i, (t, e)) in a.tensions.iter().zip(expected).enumerate() {
        assert!((t - e).abs() < 0.1, "T{} = {t} expected {e}", i + 1);
    }
    assert!(a.residual.effector_force < 1e-9 && a.residual.spreader_attitude < 1e-9);
    let (low, high) = a.tension_margins(0.0, 10_000.0);
    assert!((low - 327.3).abs() < 0.1 && (high - (10_000.0 - 907.2)).abs() < 0.1);
}

#[test]
fn unbounded_cases_near_the_set_point_are_the_exact_solve_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut alloc = Allocator::new(settings(10_000.0)).unwrap();
    let (lo, hi) = alloc.bounds();
    let mut checked = 0;
    for _ in 0..2000 {
        let j = j_at(&random_pose(&mut rng));
        let w = random_wrench(&mut rng, 300.0, 300.0);
        let exact = j.solve(&w).unwrap();
        let a = alloc.allocate(&j, &w).unwrap();
        let inside = exact.iter().all(|t| *t >= lo && *t <= hi);
        assert_eq!(a.active, !inside);
        if inside {
            checked += 1;
            assert!(exact
                .iter()
                .zip(a.tensions.iter())
                .all(|(e, t)| e.to_bits() == t.to_bits()));
        }
    }
    assert!(checked > 800, "only {checked} unbounded cases");
}

// ---- (b) KKT optimality, checked independently on the dense problem ----

fn assert_kkt(
    j: &StructureMatrix,
    w: &Vector12,
    s: &AllocationSettings,
    a: &cablerobot::control::allocation::AllocationResult,
) {
    let (lo, hi) = s.bounds();
    let (h, f) = normal_equations(j, w, s);
    let x = a.tensions;
    let g = h * x - f;
    let tol = 1e-9 * (h.norm() * x.norm() + f.norm());
    assert!(a.active);
    assert_eq!(a.at_lower & a.at_upper, 0);
    assert!(
        a.at_lower | a.at_upper != 0,
        "bounded optimum with no bound held"
    );
    for i in 0..12 {
        let bit = 1u16 << i;
        assert!(
            x[i] >= lo && x[i] <= hi,
            "T{} = {} outside [{lo}, {hi}]",
            i + 1,
            x[i]
        );
        if a.at_lower & bit != 0 {
            assert_eq!(x[i], lo);
            assert!(
                g[i] >= -tol,
                "cable {} at lower bound: gradient {} < 0",
                i + 1,
                g[i]
            );
        } else if a.at_upper & bit != 0 {
            assert_eq!(x[i], hi);
            assert!(
                g[i] <= tol,
                "cable {} at upper bound: gradient {} > 0",
                i + 1,
                g[i]
            );
        } else {
            assert!(
                g[i].abs() <= tol,
                "free cable {}: gradient {} (tol {tol})",
                i + 1,
                g[i]
            );
        }
    }
    // the reported residuals are those of the tensions
    let r = j.matrix() * x - w;
    let n3 = |k: usize| r.fixed_rows::<3>(k).norm();
    let res = a.residual;
    for (got, want) in [
        (res.spreader_position, n3(0)),
        (res.spreader_attitude, n3(3)),
        (res.effector_force, n3(6)),
        (res.effector_moment, n3(9)),
    ] {
        assert!((got - want).abs() <= 1e-9 * (1.0 + want));
    }
}

#[test]
fn bounded_allocations_satisfy_the_kkt_conditions() {
    let mut n = 0;
    let mut upper = 0;
    for (k, s) in test_settings().iter().enumerate() {
        for case in bounded_cases(10 + k as u64, 400, s) {
            let mut alloc = Allocator::new(*s).unwrap();
            let a = alloc.allocate(&case.j, &case.w).unwrap();
            assert_kkt(&case.j, &case.w, s, &a);
            upper += (a.at_upper != 0) as usize;
            n += 1;
        }
    }
    assert_eq!(n, 1200);
    assert!(upper > 50, "upper bounds bound in only {upper} cases");
}

// ---- (c) an independent solver finds the same optimum ----

#[test]
fn bounded_allocations_agree_with_an_interior_point_solver() {
    // full-rank settings only: with a zero weight the optimum need not be unique
    for (k, s) in test_settings().iter().take(2).enumerate() {
        let (lo, hi) = s.bounds();
        for case in bounded_cases(20 + k as u64, 200, s) {
            let mut alloc = Allocator::new(*s).unwrap();
            let a = alloc.allocate(&case.j, &case.w).unwrap();
            let (h, f) = normal_equations(&case.j, &case.w, s);
            let x = interior_point(&h, &f, &Vector12::repeat(lo), &Vector12::repeat(hi));
            let diff = (x - a.tensions).norm();
            assert!(
                diff <= 1e-6 * a.tensions.norm(),
                "active set {:?} vs interior point {:?}: |diff| = {diff}",
                a.tensions.as_slice(),
                x.as_slice()
            );
        }
    }
}

// ---- (c') per-cable bands: the drives' reachable tensions ----

/// Random per-cable bands inside [lo, hi]: each cable's band is a random sub-interval at least
/// a fifth of the box wide.
fn random_band(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> Band {
    let mut band = Band {
        lo: [lo; 12],
        hi: [hi; 12],
    };
    let width = hi - lo;
    for i in 0..12 {
        let a = lo + rng.random_range(0.0..0.8) * width;
        let b = a + rng.random_range(0.2..1.0) * (hi - a).min(width);
        band.lo[i] = a;
        band.hi[i] = b.min(hi);
    }
    band
}

#[test]
fn a_band_wider_than_the_bounds_changes_nothing_bit_for_bit() {
    for (k, s) in test_settings().iter().enumerate() {
        let alloc = Allocator::new(*s).unwrap();
        let wide = Band {
            lo: [-1e9; 12],
            hi: [1e9; 12],
        };
        for case in bounded_cases(40 + k as u64, 200, s) {
            let (mut w1, mut w2) = (WarmStart::default(), WarmStart::default());
            let a = alloc.tensions_with(&mut w1, &case.j, &case.w).unwrap();
            let b = alloc
                .tensions_within(&mut w2, &case.j, &case.w, &wide)
                .unwrap();
            assert!(a.active && b.active);
            assert_eq!((a.at_lower, a.at_upper), (b.at_lower, b.at_upper));
            for i in 0..12 {
                assert_eq!(
                    a.tensions[i].to_bits(),
                    b.tensions[i].to_bits(),
                    "T{}",
                    i + 1
                );
            }
        }
    }
}

#[test]
fn per_cable_bands_are_kept_and_give_the_interior_point_optimum() {
    let s = &test_settings()[0];
    let (lo, hi) = s.bounds();
    let alloc = Allocator::new(*s).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(50);
    let mut narrowed = 0;
    for case in bounded_cases(51, 200, s) {
        let band = random_band(&mut rng, lo, hi);
        let mut warm = WarmStart::default();
        let t = alloc
            .tensions_within(&mut warm, &case.j, &case.w, &band)
            .unwrap();
        let (blo, bhi) = (Vector12::from(band.lo), Vector12::from(band.hi));
        for i in 0..12 {
            assert!(
                t.tensions[i] >= band.lo[i] && t.tensions[i] <= band.hi[i],
                "T{} = {} outside its band [{}, {}]",
                i + 1,
                t.tensions[i],
                band.lo[i],
                band.hi[i]
            );
        }
        let (h, f) = normal_equations(&case.j, &case.w, s);
        let x = interior_point(&h, &f, &blo, &bhi);
        let diff = (x - t.tensions).norm();
        assert!(
            diff <= 1e-6 * t.tensions.norm(),
            "active set {:?} vs interior point {:?}: |diff| = {diff}",
            t.tensions.as_slice(),
            x.as_slice()
        );
        // the band decided something: the optimum in the box leaves some cable's band
        let mut w = WarmStart::default();
        let boxed = alloc.tensions_with(&mut w, &case.j, &case.w).unwrap();
        narrowed += (0..12)
            .any(|i| boxed.tensions[i] < band.lo[i] || boxed.tensions[i] > band.hi[i])
            as usize;
    }
    assert!(
        narrowed > 150,
        "the bands bound in only {narrowed} of 200 cases"
    );
}

#[test]
fn a_band_outside_the_bounds_leaves_the_least_width_at_the_nearer_bound() {
    let s = &test_settings()[0];
    let (lo, hi) = s.bounds();
    let alloc = Allocator::new(*s).unwrap();
    let j = j_at(&paper_set_point());
    let w = static_wrench();
    let min_width = BAND_MIN_WIDTH * (hi - lo);
    // cable 4 (907 N at rest) may only reach above the box, cable 7 (327 N) only below it
    let mut band = Band {
        lo: [lo; 12],
        hi: [hi; 12],
    };
    (band.lo[3], band.hi[3]) = (hi + 100.0, hi + 200.0);
    (band.lo[6], band.hi[6]) = (lo - 200.0, lo - 100.0);
    let mut warm = WarmStart::default();
    let t = alloc.tensions_within(&mut warm, &j, &w, &band).unwrap();
    assert!(t.active);
    assert!(
        t.tensions[3] >= hi - min_width && t.tensions[3] <= hi,
        "{}",
        t.tensions[3]
    );
    assert!(
        t.tensions[6] >= lo && t.tensions[6] <= lo + min_width,
        "{}",
        t.tensions[6]
    );
}

// ---- (d) the end-effector rows first ----

#[test]
fn the_effector_rows_are_met_first_when_they_can_be() {
    let s = settings(10_000.0);
    let mut strict = s;
    strict.weight_effector = 1e10;
    let (mut reachable, mut unreachable) = (0, 0);
    for case in bounded_cases(30, 300, &s) {
        let a = Allocator::new(s)
            .unwrap()
            .allocate(&case.j, &case.w)
            .unwrap();
        let b = Allocator::new(strict)
            .unwrap()
            .allocate(&case.j, &case.w)
            .unwrap();
        let effector = a.residual.effector_force.hypot(a.residual.effector_moment);
        let spreader = a
            .residual
            .spreader_position
            .hypot(a.residual.spreader_attitude);
        let effector_strict = b.residual.effector_force.hypot(b.residual.effector_moment);
        if case.reachable {
            reachable += 1;
            // the spreader absorbs the error; the effector's share is of order the spreader's
            // weights over the effector's: 1e-4 (position), 1e-2 (attitude) (at most 9e-4 here)
            assert!(spreader > 1.0, "spreader residual {spreader}");
            assert!(
                effector <= 2e-3 * spreader,
                "effector residual {effector} vs spreader {spreader}"
            );
            // and shrinks with the effector's weight: 1e4 times the weight, <= 1e-3 the residual
            assert!(
                effector_strict <= 1e-3 * effector + 1e-9 * spreader,
                "effector residual {effector_strict} at weight 1e10 vs {effector} at 1e6"
            );
        } else {
            unreachable += 1;
            // the pulley cables cannot meet the effector rows: the residual shows it
            assert!(
                effector > 1.0,
                "effector residual {effector} though unreachable"
            );
        }
    }
    assert!(reachable >= 100 && unreachable >= 100);
}

// ---- (e) warm start ----

#[test]
fn warm_start_gives_the_cold_start_answer_bit_for_bit() {
    // a slow wave group: the wrench swings around the static one, bounds bind for a while
    let s = settings(10_000.0);
    let mut warm = Allocator::new(s).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(40);
    let (mut warm_iterations, mut cold_iterations, mut active) = (0, 0, 0);
    for group in 0..20 {
        let x = random_pose(&mut rng);
        let j = j_at(&x);
        let dir = random_wrench(&mut rng, 1.0, 1.0) - static_wrench();
        let amplitude = rng.random_range(1000.0..3000.0);
        for step in 0..200 {
            let phase = step as f64 / 200.0 * std::f64::consts::TAU;
            let w = static_wrench() + dir * (amplitude * phase.sin());
            let a = warm.allocate(&j, &w).unwrap();
            let mut cold = Allocator::new(s).unwrap();
            let b = cold.allocate(&j, &w).unwrap();
            assert_eq!(
                (a.at_lower, a.at_upper, a.active),
                (b.at_lower, b.at_upper, b.active),
                "group {group} step {step}"
            );
            for i in 0..12 {
                assert_eq!(
                    a.tensions[i].to_bits(),
                    b.tensions[i].to_bits(),
                    "group {group} step {step} T{}",
                    i + 1
                );
            }
            assert_eq!(warm.warm_start(), (a.at_lower, a.at_upper));
            active += a.active as usize;
            warm_iterations += a.iterations;
            cold_iterations += b.iterations;
        }
    }
    assert!(active > 500, "only {active} bounded steps");
    assert!(
        warm_iterations < cold_iterations,
        "warm start took {warm_iterations} iterations, cold {cold_iterations}"
    );
    // reset forgets the warm start
    warm.reset();
    assert_eq!(warm.warm_start(), (0, 0));
}

/// A cold start begins from the exact solution clipped into the bounds, holding only the cables
/// the clip moved, so the active set has little to undo: over 200 bounded problems at the real
/// geometry per setting it takes about one iteration per cable the exact solution puts out of
/// bounds (653 for 631, 1204 for 1097, 636 for 631), and the test allows one more per problem.
/// A start that held cables the exact solution puts inside the bounds reaches the same optimum,
/// one release per iteration, but slower (4164 iterations for 631) and nearer the cap.
#[test]
fn a_cold_start_holds_only_the_cables_out_of_bounds() {
    for s in test_settings() {
        let (lo, hi) = s.bounds();
        let (mut total, mut outside) = (0u32, 0u32);
        let cases = bounded_cases(41, 200, &s);
        for c in &cases {
            let exact = c.j.solve(&c.w).unwrap();
            let out = exact.iter().filter(|t| **t < lo || **t > hi).count() as u32;
            let a = Allocator::new(s).unwrap().allocate(&c.j, &c.w).unwrap();
            total += a.iterations;
            outside += out;
        }
        println!(
            "{total} iterations for {outside} cables out of bounds over {} problems",
            cases.len()
        );
        assert!(
            total <= outside + cases.len() as u32,
            "{total} against {outside}"
        );
    }
}

// ---- (f) no heap allocation per call ----

#[test]
fn allocating_tensions_allocates_no_memory() {
    let s = settings(1500.0);
    let cases = bounded_cases(50, 50, &s);
    let mut rng = ChaCha8Rng::seed_from_u64(51);
    let exact: Vec<(StructureMatrix, Vector12)> = (0..50)
        .map(|_| {
            (
                j_at(&random_pose(&mut rng)),
                random_wrench(&mut rng, 50.0, 50.0),
            )
        })
        .collect();
    let mut alloc = Allocator::new(s).unwrap();
    let mut nan = static_wrench();
    nan[3] = f64::NAN;
    let (allocations, (sum, active)) = counting::allocations_during(|| {
        let mut sum = 0.0;
        let mut active = 0;
        for _ in 0..10 {
            for (c, (j, w)) in cases.iter().zip(exact.iter()) {
                let a = alloc.allocate(&c.j, &c.w).unwrap();
                let b = alloc.allocate(j, w).unwrap();
                sum += a.tensions[0] + b.tensions[0];
                active += a.active as usize + b.active as usize;
            }
            // the error path too
            sum += alloc.allocate(&exact[0].0, &nan).is_err() as usize as f64;
        }
        (sum, active)
    });
    assert!(sum > 0.0 && active >= 500);
    assert_eq!(allocations, 0, "heap allocations in 1010 allocations");
}

// ---- errors and the iteration cap ----

#[test]
fn bad_inputs_are_errors_that_name_them() {
    let mut alloc = Allocator::new(settings(10_000.0)).unwrap();
    let j = j_at(&paper_set_point());
    let mut w = static_wrench();
    w[7] = f64::NAN;
    let e = alloc.allocate(&j, &w).unwrap_err();
    assert!(
        matches!(
            e,
            AllocationError::NonFiniteInput {
                what: "wrench",
                index: 7,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("wrench[7]"), "{e}");
    let mut bad = j;
    bad.coupling[(2, 4)] = f64::INFINITY;
    let e = alloc.allocate(&bad, &static_wrench()).unwrap_err();
    assert!(
        matches!(
            e,
            AllocationError::NonFiniteInput {
                what: "structure.coupling",
                index: 26,
                ..
            }
        ),
        "{e:?}"
    );
    let mut singular = j;
    for r in 0..6 {
        singular.lower[(r, 2)] = 0.0;
    }
    let e = alloc.allocate(&singular, &static_wrench()).unwrap_err();
    assert!(
        matches!(e, AllocationError::SingularBlock { block: "lower", .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("lower"));
}

#[test]
fn the_iteration_cap_stops_with_the_best_feasible_tensions() {
    let mut s = settings(10_000.0);
    s.max_iterations = 1;
    let (lo, hi) = s.bounds();
    let mut capped = 0;
    for case in bounded_cases(60, 100, &s) {
        match Allocator::new(s).unwrap().allocate(&case.j, &case.w) {
            Err(AllocationError::IterationCap { iterations, best }) => {
                assert_eq!(iterations, 1);
                assert!(best.iter().all(|t| *t >= lo && *t <= hi));
                capped += 1;
            }
            Ok(a) => assert_eq!(a.iterations, 1),
            Err(e) => panic!("{e}"),
        }
    }
    assert!(capped > 10, "only {capped} of 100 hit a cap of 1");
}

// ---- (g) bad parameters are refused by name ----

#[test]
fn bad_settings_are_refused_by_name() {
    let good = settings(10_000.0);
    assert_eq!(good.validate(), Ok(()));
    type Edit = fn(&mut AllocationSettings);
    let cases: [(Edit, &str); 11] = [
        (|s| s.margin = f64::NAN, "control.allocation_margin"),
        (|s| s.margin = -1.0, "control.allocation_margin"),
        (|s| s.margin = 5000.0, "control.allocation_margin"),
        (
            |s| s.weight_effector = -1.0,
            "control.allocation_weight_effector",
        ),
        (
            |s| s.weight_effector = f64::NAN,
            "control.allocation_weight_effector",
        ),
        (
            |s| s.weight_spreader_position = -1e-3,
            "control.allocation_weight_spreader_position",
        ),
        (
            |s| s.weight_spreader_attitude = f64::INFINITY,
            "control.allocation_weight_spreader_attitude",
        ),
        (
            |s| s.weight_spreader_attitude = -2.0,
            "control.allocation_weight_spreader_attitude",
        ),
        (
            |s| {
                s.weight_effector = 0.0;
                s.weight_spreader_position = 0.0;
                s.weight_spreader_attitude = 0.0;
            },
            "control.allocation_weight_spreader_position",
        ),
        (|s| s.tension_min = f64::NAN, "cable.tension_min"),
        (|s| s.tension_max = f64::NEG_INFINITY, "cable.tension_max"),
    ];
    for (edit, name) in cases {
        let mut s = good;
        edit(&mut s);
        let e = s.validate().unwrap_err();
        assert!(e.to_string().contains(name), "{e} does not name {name}");
        assert_eq!(Allocator::new(s).unwrap_err().to_string(), e.to_string());
    }
    let mut s = good;
    s.margin = 5000.0;
    assert!(matches!(
        s.validate(),
        Err(AllocationSettingsError::NoRoom { .. })
    ));
    s.margin = 4999.0;
    assert_eq!(s.validate(), Ok(()));
    // a single zero weight is allowed
    s.weight_spreader_attitude = 0.0;
    assert_eq!(s.validate(), Ok(()));
}
