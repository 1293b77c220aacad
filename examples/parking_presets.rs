//! Runs the parking search on every preset and prints the indices (`cargo run --release --example parking_presets`).
use kinolab::parking::{self, presets};
use std::time::Instant;

fn main() {
    let only = std::env::args().nth(1);
    for p in presets::all() {
        if only.as_deref().is_some_and(|o| o != p.id) {
            continue;
        }
        if std::env::var("SEEDS").is_ok() {
            let r = &p.request;
            let scene = parking::Scene::new(&r.obstacles, r.bounds).unwrap();
            for h in 1..=3 {
                for first in [1i8, -1] {
                    let pat = parking::Pattern::new(h, first);
                    let t = Instant::now();
                    let mut s = parking::seed::SeedSearch::new(&r.car, &scene, r.start, r.goal, r.effort.seed);
                    let seeds = s.search(&pat);
                    println!(
                        "  seed {:8} {} seeds, {} expansions, {:.1} ms, best {:?}",
                        pat.label(),
                        seeds.len(),
                        s.expansions,
                        t.elapsed().as_secs_f64() * 1e3,
                        seeds.first().map(|x| (x.cost, x.lengths.clone()))
                    );
                }
            }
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
                    m.clearance.unwrap_or(f64::NAN),
                    m.evaluations,
                    ms
                );
                for a in &m.attempts {
                    println!("    {} feasible={} cost={:.4} {}", a.sequence, a.feasible, a.cost.unwrap_or(f64::NAN), a.reason);
                }
                println!("    z = {:?}", m.z);
            }
            Err(e) => println!("{:20} ERROR {} ({:.0} ms)", p.id, e, ms),
        }
    }
}
