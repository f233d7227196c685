//! Allocation benchmark: median time per call of the tension allocation
//! (core/src/control/allocation/) against today's exact solve J^-1 w, where no bound binds, and
//! with 1, 2 and 4 cables held at a bound, cold (no warm start) and warm (the same held set as the
//! last call). Run with `cargo bench --bench allocation`.

#![forbid(unsafe_code)]

use cablerobot::control::allocation::{AllocationSettings, Allocator, WarmStart};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::plant::kinematics::{structure_matrix, Configuration, StructureMatrix, Vector12};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Instant;

type Problem = (StructureMatrix, Vector12);

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median over `runs` of the mean time per call (s) of `f` over all problems, `reps` times.
fn time(runs: usize, reps: usize, problems: &[Problem], mut f: impl FnMut(&Problem) -> f64) -> f64 {
    median(
        (0..runs)
            .map(|_| {
                let start = Instant::now();
                let mut sink = 0.0;
                for _ in 0..reps {
                    for p in problems {
                        sink += f(black_box(p));
                    }
                }
                black_box(sink);
                start.elapsed().as_secs_f64() / (reps * problems.len()) as f64
            })
            .collect(),
    )
}

fn random_problem(rng: &mut ChaCha8Rng, spreader: f64, effector: f64) -> Problem {
    let p = Params::default();
    let mut x = paper_set_point();
    for i in 0..12 {
        let r = if matches!(i, 0..=2 | 6..=8) { 0.3 } else { 0.1 };
        x[i] += rng.random_range(-r..r);
    }
    let j = structure_matrix(&p.geometry, &Configuration::from_coordinates(&x)).unwrap();
    let mut w = Vector12::zeros();
    w[2] = -p.spreader.mass * p.gravity;
    w[8] = -p.effector.mass * p.gravity;
    for i in 0..12 {
        let a = if i < 6 { spreader } else { effector };
        w[i] += rng.random_range(-a..a);
    }
    (j, w)
}

fn main() {
    let quick = std::env::var_os("BENCH_QUICK").is_some();
    let (runs, reps) = if quick { (1, 20) } else { (11, 400) };
    let settings = AllocationSettings::new(0.0, Params::default().cable.tension_max);
    let mut alloc = Allocator::new(settings).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);

    // no bound binds: small perturbations around the static wrench
    let exact: Vec<Problem> = std::iter::repeat_with(|| random_problem(&mut rng, 100.0, 100.0))
        .filter(|(j, w)| !alloc.allocate(j, w).unwrap().active)
        .take(64)
        .collect();
    println!(
        "allocation: median of {runs} runs, time per call (64 problems near the set point, {reps} passes)"
    );
    let solve = time(runs, reps, &exact, |(j, w)| j.solve(w).unwrap()[0]);
    let feasible = time(runs, reps, &exact, |(j, w)| {
        alloc.allocate(j, w).unwrap().tensions[0]
    });
    // what the controller calls: the tensions without the residuals (it computes its own, of
    // the clipped tensions it applies, for either allocation)
    let mut warm = WarmStart::default();
    let lean = time(runs, reps, &exact, |(j, w)| {
        alloc.tensions_with(&mut warm, j, w).unwrap().tensions[0]
    });
    println!("  no bound binds: StructureMatrix::solve {:7.3} us, Allocator::allocate {:7.3} us (+{:.3} us), Allocator::tensions_with {:7.3} us (+{:.3} us)",
        solve * 1e6, feasible * 1e6, (feasible - solve) * 1e6, lean * 1e6, (lean - solve) * 1e6);

    // bounds bind: problems sorted by how many cables the optimum holds at a bound
    let mut by_held: [Vec<Problem>; 5] = Default::default();
    let mut cold = Allocator::new(settings).unwrap();
    while by_held[1].len() < 32 || by_held[2].len() < 32 || by_held[4].len() < 32 {
        let (j, w) = random_problem(&mut rng, 1500.0, 1500.0);
        cold.reset();
        let a = cold.allocate(&j, &w).unwrap();
        let n = (a.at_lower | a.at_upper).count_ones() as usize;
        if a.active && matches!(n, 1 | 2 | 4) && by_held[n].len() < 32 {
            by_held[n].push((j, w));
        }
    }
    for n in [1, 2, 4] {
        let problems = &by_held[n];
        let iterations: u32 = problems
            .iter()
            .map(|(j, w)| {
                cold.reset();
                cold.allocate(j, w).unwrap().iterations
            })
            .sum();
        let t_cold = time(runs, reps / 4, problems, |(j, w)| {
            cold.reset();
            cold.allocate(j, w).unwrap().tensions[0]
        });
        // warm: each problem repeated, started from its own held set (a persisting wave group)
        let t_warm = median(
            (0..runs)
                .map(|_| {
                    let mut total = 0.0;
                    let mut sink = 0.0;
                    for (j, w) in problems {
                        cold.allocate(j, w).unwrap();
                        let start = Instant::now();
                        for _ in 0..reps {
                            sink += cold.allocate(black_box(j), black_box(w)).unwrap().tensions[0];
                        }
                        total += start.elapsed().as_secs_f64();
                    }
                    black_box(sink);
                    total / (reps * problems.len()) as f64
                })
                .collect(),
        );
        println!(
            "  {n} cable(s) at a bound: cold {:7.3} us ({:.1} least-squares solves), warm {:7.3} us",
            t_cold * 1e6,
            iterations as f64 / problems.len() as f64,
            t_warm * 1e6
        );
    }
}
