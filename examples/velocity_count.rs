//! Instruction-count driver for the velocity solvers (deterministic, for valgrind/callgrind):
//! `velocity_count <case> <reps>` runs one benchmark case `reps` times.
//! Instructions per solve = (Ir(reps = R) − Ir(reps = 0)) / R.

use std::hint::black_box;

use kinolab::velocity::{bounded, jerk_only};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map(String::as_str).unwrap_or("example1");
    let reps: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let mut acc = 0.0;
    for _ in 0..reps {
        acc += match case {
            "example1" => jerk_only::solve(black_box(3.25), black_box(0.0), 0.0, 2.25, 1.5, 0.5).map(|p| p.tf),
            "e5" => jerk_only::solve(black_box(0.1), black_box(3.0), -1.5, -2.5, -1.0, 0.25).map(|p| p.tf),
            "ex1-cruise" => bounded::solve(black_box(2.0), black_box(0.0), 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65).map(|p| p.tf),
            "ex2-plateau" => bounded::solve(black_box(2.0), black_box(0.0), 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5).map(|p| p.tf),
            "agv" => bounded::solve(black_box(19.117523), black_box(1.0), -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0).map(|p| p.tf),
            _ => panic!("unknown case {case}"),
        }
        .unwrap_or(f64::NAN);
    }
    println!("{case} x{reps}: sum tf = {acc}");
}
