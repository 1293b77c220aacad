//! Instruction-count driver for the peer comparison (deterministic, for valgrind/callgrind):
//! `peers_count <set> <who> <n>` solves the first `n` inputs of a set of
//! `benches/common/peer_inputs.rs` (`jerk-only`, `bounded`, `rest-to-rest`, `dubins`) with
//! `who` = `kinolab` or `peer` (rsruckig, dubins_paths). Instructions per call =
//! (Ir(n = N) − Ir(n = 0)) / N (the inputs are generated in both runs). `peers_count <set> time
//! <rounds>` times both alternately instead (wall-clock, fastest round).

use std::hint::black_box;

#[path = "../benches/common/peer_inputs.rs"]
mod peer_inputs;

/// `peers_count <set> time <rounds>`: kinolab and the peer timed alternately on the whole set,
/// `rounds` times each; prints the fastest round of each per call (the minimum is what a
/// shared, loaded machine distorts least) and their ratio.
fn time(set: &str, rounds: usize) {
    use std::time::Instant;
    let mut best = [f64::MAX; 2];
    let mut acc = 0.0;
    let n;
    if set == "dubins" {
        let inputs = peer_inputs::dubins(peer_inputs::N_BENCH);
        n = inputs.len();
        for _ in 0..rounds {
            let t = Instant::now();
            acc += inputs.iter().map(|&(a, b, r)| kinolab::dubins::shortest(black_box(a), b, r).map_or(0.0, |d| d.length())).sum::<f64>();
            best[0] = best[0].min(t.elapsed().as_secs_f64());
            let t = Instant::now();
            acc += inputs.iter().map(|&(a, b, r)| peer_inputs::dubins_paths_length(black_box(a), b, r).unwrap_or(0.0)).sum::<f64>();
            best[1] = best[1].min(t.elapsed().as_secs_f64());
        }
    } else {
        let inputs = match set {
            "jerk-only" => peer_inputs::jerk_only(peer_inputs::N_BENCH),
            "bounded" => peer_inputs::bounded(peer_inputs::N_BENCH),
            _ => peer_inputs::rest_to_rest(peer_inputs::N_BENCH),
        };
        n = inputs.len();
        let mut peer = peer_inputs::Ruckig1::new();
        for _ in 0..rounds {
            let t = Instant::now();
            acc += inputs.iter().map(|r| kinolab::velocity::optimum(black_box(r)).map_or(0.0, |o| o.tf)).sum::<f64>();
            best[0] = best[0].min(t.elapsed().as_secs_f64());
            let t = Instant::now();
            acc += inputs.iter().map(|r| peer.duration(black_box(r)).unwrap_or(0.0)).sum::<f64>();
            best[1] = best[1].min(t.elapsed().as_secs_f64());
        }
    }
    let per = |s: f64| s / n as f64 * 1e9;
    println!("{set}: kinolab {:.0} ns/call, peer {:.0} ns/call, ratio {:.3} (fastest of {rounds} rounds of {n}; checksum {acc:.3e})", per(best[0]), per(best[1]), best[0] / best[1]);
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
        let inputs = match set {
            "jerk-only" => peer_inputs::jerk_only(total),
            "bounded" => peer_inputs::bounded(total),
            _ => peer_inputs::rest_to_rest(total),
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
            let all = match set {
                "jerk-only" => peer_inputs::jerk_only(n),
                "bounded" => peer_inputs::bounded(n),
                _ => peer_inputs::rest_to_rest(n),
            };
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
