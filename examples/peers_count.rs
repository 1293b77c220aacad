//! Instruction-count driver for the peer comparison (deterministic, for valgrind/callgrind):
//! `peers_count <set> <who> <n>` solves the first `n` inputs of a set of
//! `benches/common/peer_inputs.rs` (`jerk-only`, `bounded`, `rest-to-rest`, `dubins`) with
//! `who` = `kinolab` or `peer` (rsruckig, dubins_paths), or `kinolab@<text>` / `peer@<text>`
//! for the inputs whose kinolab family name contains `<text>`. Instructions per call =
//! (Ir(n = N) − Ir(n = 0)) / N (the inputs are generated in both runs). `peers_count <set> time
//! <rounds>` times both alternately instead (wall-clock, fastest round); `peers_count <set>
//! by-family <rounds>` does so per family of kinolab's optimum.

use std::hint::black_box;

#[path = "../benches/common/peer_inputs.rs"]
mod peer_inputs;

/// Times `ours` and `peer` alternately, `rounds` times each: the fastest round of each (s; the
/// minimum is what a shared, loaded machine distorts least) and the sum of their results.
fn race(rounds: usize, mut ours: impl FnMut() -> f64, mut peer: impl FnMut() -> f64) -> ([f64; 2], f64) {
    use std::time::Instant;
    let mut best = [f64::MAX; 2];
    let mut acc = 0.0;
    for _ in 0..rounds {
        let t = Instant::now();
        acc += ours();
        best[0] = best[0].min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        acc += peer();
        best[1] = best[1].min(t.elapsed().as_secs_f64());
    }
    (best, acc)
}

/// The velocity set called `set` with `n` inputs.
fn velocity_set(set: &str, n: usize) -> Vec<kinolab::velocity::Request> {
    match set {
        "jerk-only" => peer_inputs::jerk_only(n),
        "bounded" => peer_inputs::bounded(n),
        _ => peer_inputs::rest_to_rest(n),
    }
}

/// kinolab's and rsruckig's minimum times of `set`, each summed ([`race`]).
fn race_velocity(rounds: usize, set: &[kinolab::velocity::Request]) -> ([f64; 2], f64) {
    let mut peer = peer_inputs::Ruckig1::new();
    race(
        rounds,
        || set.iter().map(|r| kinolab::velocity::optimum(black_box(r)).map_or(0.0, |o| o.tf)).sum::<f64>(),
        || set.iter().map(|r| peer.duration(black_box(r)).unwrap_or(0.0)).sum::<f64>(),
    )
}

/// `peers_count <set> time <rounds>`: kinolab and the peer timed alternately on the whole set
/// ([`race`]); prints the fastest round of each per call and their ratio.
fn time(set: &str, rounds: usize) {
    let (best, acc, n) = if set == "dubins" {
        let inputs = peer_inputs::dubins(peer_inputs::N_BENCH);
        let (best, acc) = race(
            rounds,
            || inputs.iter().map(|&(a, b, r)| kinolab::dubins::shortest(black_box(a), b, r).map_or(0.0, |d| d.length())).sum::<f64>(),
            || inputs.iter().map(|&(a, b, r)| peer_inputs::dubins_paths_length(black_box(a), b, r).unwrap_or(0.0)).sum::<f64>(),
        );
        (best, acc, inputs.len())
    } else {
        let inputs = velocity_set(set, peer_inputs::N_BENCH);
        let (best, acc) = race_velocity(rounds, &inputs);
        (best, acc, inputs.len())
    };
    let per = |s: f64| s / n as f64 * 1e9;
    println!("{set}: kinolab {:.0} ns/call, peer {:.0} ns/call, ratio {:.3} (fastest of {rounds} rounds of {n}; checksum {acc:.3e})", per(best[0]), per(best[1]), best[0] / best[1]);
}

/// `peers_count <set> by-family <rounds>`: the inputs grouped by the family kinolab picks,
/// each group timed like [`time`]: which families cost more than the peer's time on the same
/// inputs.
fn by_family(set: &str, rounds: usize) {
    let mut groups: Vec<(&str, Vec<kinolab::velocity::Request>)> = Vec::new();
    for r in velocity_set(set, peer_inputs::N_BENCH) {
        let f = kinolab::velocity::optimum(&r).map_or("error", |o| o.family.as_str());
        match groups.iter_mut().find(|(g, _)| *g == f) {
            Some(e) => e.1.push(r),
            None => groups.push((f, vec![r])),
        }
    }
    let mut sum = 0.0;
    for (name, group) in &groups {
        let (best, acc) = race_velocity(rounds, group);
        sum += acc;
        let per = |s: f64| s / group.len() as f64 * 1e9;
        println!("{set} / {name} ({}): kinolab {:.0} ns, peer {:.0} ns, ratio {:.3}", group.len(), per(best[0]), per(best[1]), best[0] / best[1]);
    }
    println!("(checksum {sum:.3e})");
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let set = args.get(1).map(String::as_str).unwrap_or("jerk-only");
    let who = args.get(2).map(String::as_str).unwrap_or("kinolab");
    let n: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1000);
    if who == "time" {
        time(set, n);
        return;
    }
    if who == "by-family" {
        by_family(set, n);
        return;
    }
    let total = 2000;
    let mut acc = 0.0;
    if set == "dubins" {
        let inputs = peer_inputs::dubins(total);
        for &(a, b, r) in inputs.iter().take(n) {
            acc += match who {
                "kinolab" => kinolab::dubins::shortest(black_box(a), b, r).map_or(0.0, |d| d.length()),
                _ => peer_inputs::dubins_paths_length(black_box(a), b, r).unwrap_or(0.0),
            };
        }
    } else {
        let mut inputs = velocity_set(set, total);
        // `who` = `kinolab@<text>` or `peer@<text>`: only the inputs whose kinolab family name
        // contains `<text>` (the filter runs for every `n`, so it cancels in Ir(N) − Ir(0)).
        let who = match who.split_once('@') {
            Some((w, family)) => {
                inputs.retain(|r| kinolab::velocity::optimum(r).is_ok_and(|o| o.family.as_str().contains(family)));
                w
            }
            None => who,
        };
        if who == "families" {
            // The winning families' histogram (what the hot path's ordering is tuned for).
            let mut h: Vec<(&str, usize)> = Vec::new();
            for r in inputs.iter().take(n) {
                let f = kinolab::velocity::optimum(r).map_or("error", |o| o.family.as_str());
                match h.iter_mut().find(|(g, _)| *g == f) {
                    Some(e) => e.1 += 1,
                    None => h.push((f, 1)),
                }
            }
            println!("{set}: {h:?}");
            return;
        }
        let mut peer = peer_inputs::Ruckig1::new();
        if who == "compare" {
            // The largest absolute and relative differences of the minimum times.
            let all = velocity_set(set, n);
            let (mut abs, mut rel) = (0.0_f64, 0.0_f64);
            for r in &all {
                let (Ok(o), Some(t)) = (kinolab::velocity::optimum(r), peer.duration(r)) else {
                    println!("failure on {r:?}");
                    continue;
                };
                abs = abs.max((o.tf - t).abs());
                rel = rel.max((o.tf - t).abs() / t);
            }
            println!("{set}: {} inputs, max |T_kinolab - T_ruckig| = {abs:.2e} s (relative {rel:.2e})", all.len());
            return;
        }
        for r in inputs.iter().take(n) {
            acc += match who {
                "kinolab" => kinolab::velocity::optimum(black_box(r)).map_or(0.0, |o| o.tf),
                _ => peer.duration(black_box(r)).unwrap_or(0.0),
            };
        }
    }
    println!("{set} {who} x{n}: sum = {acc}");
}
