//! Prints a sampled η³-spline (the spec's G1 case) as CSV: `cargo run --example eta3_print`.
use kinolab::eta::{EndpointData, EtaSpline};

fn main() -> Result<(), kinolab::Error> {
    let a = EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.0);
    let b = EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, 0.0);
    let sp = EtaSpline::eta3(a, b, &[6.0, 7.0, 1.0, -2.0, 3.0, -4.0])?;
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let s = sp.sample(n)?;
    println!("s,x,y,theta,kappa,dkappa");
    for i in 0..s.path.len() {
        let p = s.path.point(i);
        println!("{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e}", p.s, p.x, p.y, p.theta, p.kappa, p.dkappa);
    }
    Ok(())
}
