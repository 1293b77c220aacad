//! kinolab against its peers in wasm, side by side in one run (issue #9), shared by the Node
//! suite (`wasm_peers_node.rs`) and the headless-Chromium suite (`wasm_peers_browser.rs`): the
//! exact velocity planner against rsruckig on the three velocity sets and `dubins::shortest`
//! against dubins_paths, on the seeded inputs of the native benchmark
//! (`benches/common/peer_inputs.rs`, 20,000 per set), both compiled into the same wasm module.
//!
//! Every set is a test: first every minimum time (length) of kinolab is checked against the
//! peer's (asserted, within `TOL_TIME` / `TOL_LENGTH`: that part can fail), then the planners are
//! timed alternately (never asserted). Each prints one table row (`| runtime | set | ...`) with
//! `console_log!`; `scripts/bench-wasm-peers.sh` runs both suites in release and prints the
//! table. Opt-in: the default test command runs only `wasm_node` and `wasm_browser`.

use std::hint::black_box;
use std::ops::Range;

use js_sys::{Function, Reflect};
use kinolab::dubins::shortest;
use kinolab::velocity::{self, optimum, Request};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::{console_log, wasm_bindgen_test};

#[path = "../../benches/common/peer_inputs.rs"]
mod peer_inputs;
use peer_inputs::{dubins_paths_length, Ruckig1, N_BENCH, TOL_LENGTH, TOL_TIME};

/// Timed rounds over the whole set (after one untimed warm-up round).
const ROUNDS: usize = 20;
/// Inputs per batch. Within a round every planner solves a batch before the next batch starts,
/// so that a change of machine load hits all of them alike; a batch takes 0.5–3 ms, well above
/// the resolution of `performance.now()` (5–100 µs in browsers).
const BATCH: usize = 2_000;

/// `performance.now()` in ms (Node and browsers; `std::time::Instant` panics on
/// wasm32-unknown-unknown).
fn now() -> f64 {
    let perf = Reflect::get(&js_sys::global(), &JsValue::from_str("performance")).expect("a global `performance`");
    let f: Function = Reflect::get(&perf, &JsValue::from_str("now")).expect("performance.now").dyn_into().expect("performance.now is a function");
    f.call0(&perf).expect("performance.now() returns").as_f64().expect("performance.now() is a number")
}

/// A planner under test: solves the inputs in the range and returns the sum of their results
/// (so that the work cannot be optimised away).
type Runner<'a> = &'a mut dyn FnMut(Range<usize>) -> f64;

/// The timings of `K` runners on `n` inputs (the last runner is the peer).
struct Timing<const K: usize> {
    /// Microseconds per call: every batch's fastest round, summed over the batches (a batch the
    /// OS preempted in some rounds counts with a round in which it was not).
    us_per_call: [f64; K],
    /// The median over all rounds and batches of the paired ratio (time of runner k) / (time of
    /// the peer on the same batch in the same round): the headline ratio, insensitive to load
    /// that lasts longer than a batch and to the preempted batches (on a busy machine every
    /// batch may be preempted in some rounds, which inflates `us_per_call`).
    paired: [f64; K],
    /// `us_per_call[k] / us_per_call[K − 1]`: a second estimate of `paired`.
    ratio: [f64; K],
}

/// Times the runners alternately: in every round each batch of [`BATCH`] inputs is solved by
/// every runner in turn, the order rotating from batch to batch (no runner is always first
/// after another's cache footprint); round 0 is a warm-up and is not counted.
fn alternate<const K: usize>(n: usize, runners: &mut [Runner<'_>; K]) -> Timing<K> {
    let batches: Vec<Range<usize>> = (0..n).step_by(BATCH).map(|s| s..(s + BATCH).min(n)).collect();
    let mut best = vec![[f64::INFINITY; K]; batches.len()];
    let mut pairs = vec![Vec::with_capacity(ROUNDS * batches.len()); K];
    let mut checksum = 0.0;
    for round in 0..=ROUNDS {
        for (b, range) in batches.iter().enumerate() {
            let mut ms = [0.0; K];
            for i in 0..K {
                let k = (b + round + i) % K;
                let t0 = now();
                checksum += runners[k](range.clone());
                ms[k] = now() - t0;
            }
            if round > 0 {
                for k in 0..K {
                    best[b][k] = best[b][k].min(ms[k]);
                    pairs[k].push(ms[k] / ms[K - 1]);
                }
            }
        }
    }
    black_box(checksum);
    let us_per_call: [f64; K] = std::array::from_fn(|k| best.iter().map(|b| b[k]).sum::<f64>() * 1e3 / n as f64);
    Timing {
        us_per_call,
        paired: std::array::from_fn(|k| median(std::mem::take(&mut pairs[k]))),
        ratio: std::array::from_fn(|k| us_per_call[k] / us_per_call[K - 1]),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// One velocity set: every minimum time of `velocity::plan` equals rsruckig's (and the hot
/// path `optimum`'s, bit for bit); then `plan`, `optimum` and rsruckig timed alternately.
fn velocity_set(name: &str, set: &[Request]) {
    let mut peer = Ruckig1::new();
    let mut worst = 0.0_f64;
    for (i, r) in set.iter().enumerate() {
        let p = velocity::plan(r).unwrap_or_else(|e| panic!("{name} #{i}: kinolab failed: {e} for {r:?}"));
        let t = peer.duration(r).unwrap_or_else(|| panic!("{name} #{i}: rsruckig failed for {r:?}"));
        let rel = (p.tf - t).abs() / t;
        assert!(rel <= TOL_TIME, "{name} #{i}: kinolab tf = {} ({}), rsruckig {t} (rel. {rel:.2e}) for {r:?}", p.tf, p.family);
        let o = optimum(r).unwrap_or_else(|e| panic!("{name} #{i}: optimum failed: {e}"));
        assert_eq!(o.tf, p.tf, "{name} #{i}: optimum and plan differ for {r:?}");
        worst = worst.max(rel);
    }
    let mut sum_plan = |rg: Range<usize>| set[rg].iter().map(|r| velocity::plan(black_box(r)).map_or(0.0, |p| p.tf)).sum::<f64>();
    let mut sum_optimum = |rg: Range<usize>| set[rg].iter().map(|r| optimum(black_box(r)).map_or(0.0, |o| o.tf)).sum::<f64>();
    let mut sum_peer = |rg: Range<usize>| set[rg].iter().map(|r| peer.duration(black_box(r)).unwrap_or(0.0)).sum::<f64>();
    let t = alternate(set.len(), &mut [&mut sum_plan, &mut sum_optimum, &mut sum_peer]);
    row(name, set.len(), &t, ("rsruckig", 2), worst, TOL_TIME);
}

/// Prints one table row: runtime, set, inputs, kinolab µs/call (`velocity::plan` / the hot
/// path `optimum`; `dubins::shortest` / -), the peer and its µs/call, the ratios kinolab / peer
/// (same order: the paired medians, then the ratios of the µs/call), and the largest relative
/// difference of the results (all within `tol`, asserted before). `peer` = (its name, its
/// index in `t`).
fn row<const K: usize>(set: &str, n: usize, t: &Timing<K>, peer: (&str, usize), worst: f64, tol: f64) {
    let two = |v: &[f64], digits: usize| match v {
        [a, b] => format!("{a:.digits$} / {b:.digits$}"),
        [a] => format!("{a:.digits$} / -"),
        _ => String::new(),
    };
    let (name, p) = peer;
    console_log!(
        "| {} | {set} | {n} | {} | {name} {:.3} | {} | {} | {worst:.1e} (≤ {tol:.0e}, all agree) |",
        crate::RUNTIME,
        two(&t.us_per_call[..p], 3),
        t.us_per_call[p],
        two(&t.paired[..p], 2),
        two(&t.ratio[..p], 2),
    );
}

#[wasm_bindgen_test]
fn velocity_jerk_only() {
    velocity_set("jerk-only", &peer_inputs::jerk_only(N_BENCH));
}

#[wasm_bindgen_test]
fn velocity_bounded() {
    velocity_set("bounded", &peer_inputs::bounded(N_BENCH));
}

#[wasm_bindgen_test]
fn velocity_rest_to_rest() {
    velocity_set("rest-to-rest", &peer_inputs::rest_to_rest(N_BENCH));
}

/// Every length of `dubins::shortest` equals dubins_paths'; then both timed alternately.
#[wasm_bindgen_test]
fn dubins() {
    let set = peer_inputs::dubins(N_BENCH);
    let mut worst = 0.0_f64;
    for (i, &(a, b, r)) in set.iter().enumerate() {
        let k = shortest(a, b, r).unwrap_or_else(|e| panic!("#{i}: kinolab failed: {e}")).length();
        let d = dubins_paths_length(a, b, r).unwrap_or_else(|| panic!("#{i}: dubins_paths failed"));
        let rel = (k - d).abs() / d.max(r);
        assert!(rel <= TOL_LENGTH, "#{i}: kinolab {k}, dubins_paths {d} for {a:?} {b:?} r = {r}");
        worst = worst.max(rel);
    }
    let mut sum_kinolab = |rg: Range<usize>| set[rg].iter().map(|&(a, b, r)| shortest(black_box(a), b, r).map_or(0.0, |p| p.length())).sum::<f64>();
    let mut sum_peer = |rg: Range<usize>| set[rg].iter().map(|&(a, b, r)| dubins_paths_length(black_box(a), b, r).unwrap_or(0.0)).sum::<f64>();
    let t = alternate(set.len(), &mut [&mut sum_kinolab, &mut sum_peer]);
    row("dubins", set.len(), &t, ("dubins_paths", 1), worst, TOL_LENGTH);
}
