//! Warm re-plan after a 0.2 m drag of the start, per preset and for the three-point
//! turn between kerbs 8 m apart (`cargo run --release --example parking_warm`).
use kinolab::parking::scenes::{build, Family};
use kinolab::parking::{self, presets, Car};
use std::time::Instant;
fn main() {
    let turn = build(&Car::midsize(), Family::ThreePointTurn { street: 8.0 }, 0.0).unwrap(); // as the page and the browser benchmark build it
    let cases = presets::all().into_iter().map(|p| (p.id.to_string(), p.request)).chain([("three-point-turn-8m".to_string(), turn)]);
    for (id, request) in cases {
        let m = parking::plan(&request).unwrap();
        let mut r = request.clone();
        r.start.x += 0.2;
        r.warm_start = Some(m.warm_start());
        let t = Instant::now();
        let w = parking::plan(&r).unwrap();
        println!("{:20} warm={} {:.1} ms evals {} J {:.4} (cold {:.4}) {:?}", id, w.warm_started, t.elapsed().as_secs_f64() * 1e3, w.evaluations, w.cost, m.cost,
            w.attempts.iter().map(|a| format!("{} {}", a.sequence, a.reason)).collect::<Vec<_>>());
    }
}
