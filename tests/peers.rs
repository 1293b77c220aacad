//! kinolab and its peers agree number for number on the benchmark's inputs
//! (`benches/common/peer_inputs.rs`): the exact velocity planner and rsruckig give the same
//! minimum times, `dubins::shortest` and dubins_paths the same lengths. A seeded sample of the
//! first inputs of every set by default; all 20,000 with `KINOLAB_LONG=1`.

use kinolab::dubins::shortest;
use kinolab::velocity::{self, optimum, Kin, Request};

#[path = "../benches/common/peer_inputs.rs"]
mod peer_inputs;
use peer_inputs::{dubins_paths_length, Ruckig1, N_BENCH, TOL_LENGTH, TOL_TIME};

fn sample_size() -> usize {
    if std::env::var_os("KINOLAB_LONG").is_some() {
        N_BENCH
    } else {
        2_000
    }
}

fn check_velocity_set(name: &str, set: &[Request]) {
    let mut peer = Ruckig1::new();
    let mut worst = (0.0, 0);
    for (i, r) in set.iter().enumerate() {
        let o = optimum(r).unwrap_or_else(|e| panic!("{name} #{i}: kinolab failed: {e} for {r:?}"));
        let t = peer.duration(r).unwrap_or_else(|| panic!("{name} #{i}: rsruckig failed for {r:?}"));
        let rel = (o.tf - t).abs() / t;
        assert!(rel <= TOL_TIME, "{name} #{i}: kinolab tf = {} ({}), rsruckig {t} (rel. {rel:.2e}) for {r:?}", o.tf, o.family);
        if rel > worst.0 {
            worst = (rel, i);
        }
        // The hot path and the public planner agree exactly.
        if i % 10 == 0 {
            let p = velocity::plan(r).unwrap();
            assert_eq!(p.tf, o.tf, "{name} #{i}");
            assert_eq!(p.segments, o.segments(), "{name} #{i}");
            assert_eq!(p.family, o.family, "{name} #{i}");
            let e = velocity::propagate(Kin::new(0.0, r.v0, r.a0), o.segments());
            assert!((e.s - r.distance).abs() <= 1e-8 * (1.0 + r.distance), "{name} #{i}: s {}", e.s);
        }
    }
    eprintln!("{name}: {} inputs, largest relative difference {:.2e} (#{})", set.len(), worst.0, worst.1);
}

#[test]
fn velocity_minimum_times_equal_rsruckig() {
    for (name, set) in peer_inputs::velocity_sets(sample_size()) {
        check_velocity_set(name, &set);
    }
}

#[test]
fn dubins_lengths_equal_dubins_paths() {
    let set = peer_inputs::dubins(sample_size() * 5);
    let mut worst = 0.0_f64;
    for (i, &(a, b, r)) in set.iter().enumerate() {
        let k = shortest(a, b, r).unwrap().length();
        let d = dubins_paths_length(a, b, r).unwrap();
        let rel = (k - d).abs() / d.max(r);
        assert!(rel <= TOL_LENGTH, "#{i}: kinolab {k}, dubins_paths {d} for {a:?} {b:?} r = {r}");
        worst = worst.max(rel);
    }
    eprintln!("dubins: {} inputs, largest relative difference {worst:.2e}", set.len());
}
