//! Runs the parking search on every preset and prints the indices (`cargo run --release --example parking_presets`).
use kinolab::parking::{self, presets};
use std::time::Instant;

fn main() {
    let only = std::env::args().nth(1);
    for p in presets::all() {
        if only.as_deref().is_some_and(|o| o != p.id) {
            continue;
        }
        let t = Instant::now();
        let r = parking::plan(&p.request);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        match r {
            Ok(m) => {
                println!(
                    "{:20} {:8} κmax {:.4} κ̇max {:.4} s {:.3} J {:.4} clear {:.3} evals {} {:.0} ms",
                    p.id,
                    m.pattern.label(),
                    m.kappa_max,
                    m.dkappa_max,
                    m.total_length,
                    m.cost,
                    m.clearance,
                    m.evaluations,
                    ms
                );
                for a in &m.attempts {
                    println!("    {} feasible={} cost={:.4} {}", a.sequence, a.feasible, a.cost, a.reason);
                }
                println!("    z = {:?}", m.z);
            }
            Err(e) => println!("{:20} ERROR {} ({:.0} ms)", p.id, e, ms),
        }
    }
}
