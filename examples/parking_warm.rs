//! Warm re-plan after a 0.2 m drag of the start, per preset (`cargo run --release --example parking_warm`).
use kinolab::parking::{self, presets};
use std::time::Instant;
fn main() {
    for p in presets::all() {
        let m = parking::plan(&p.request).unwrap();
        let mut r = p.request.clone();
        r.start.x += 0.2;
        r.warm_start = Some(m.warm_start());
        let t = Instant::now();
        let w = parking::plan(&r).unwrap();
        println!("{:20} warm={} {:.1} ms evals {} J {:.4} (cold {:.4}) {:?}", p.id, w.warm_started, t.elapsed().as_secs_f64() * 1e3, w.evaluations, w.cost, m.cost,
            w.attempts.iter().map(|a| format!("{} {}", a.sequence, a.reason)).collect::<Vec<_>>());
    }
}
