//! Bounded profiles **with a cruise** at `vMax` or `vMin` (normalised units, `jMax = 1`).
//!
//! The profile is split at the cruise into two velocity-level halves, each with a closed form:
//! * `(v0, a0) → (vc, 0)`: jerk `σ` to a peak `a1`, optional plateau at `a1 = σ·aMax`, jerk `−σ`
//!   to 0: `Δv = (2a1² − a0²)/(2σ) + a1·t`;
//! * `(vc, 0) → (vf, af)`: jerk `τ` to `b`, optional plateau at `b = τ·aMax`, jerk `−τ` to `af`:
//!   `Δv = (2b² − af²)/(2τ) + b·t`;
//!
//! both signs of each half are tried; the cruise duration `(sf − s_A − s_B)/vc` must be `>= 0`.

use super::{propagate, Kin, Problem, Segment};

fn seg(duration: f64, jerk: f64) -> Segment {
    Segment { duration: duration.max(0.0), jerk }
}

/// Pieces taking `(v, a)` to `(vc, 0)`, for each jerk sign that works.
pub(crate) fn to_cruise(v: f64, a: f64, vc: f64, am: f64) -> Vec<Vec<Segment>> {
    let mut out = Vec::new();
    let dv = vc - v;
    let eps = -1e-12 * (1.0 + am.min(1e12));
    for sigma in [1.0, -1.0] {
        let a1sq = sigma * dv + a * a / 2.0;
        if a1sq < 0.0 {
            continue;
        }
        let a1 = sigma * a1sq.sqrt();
        if a1.abs() <= am {
            let d1 = sigma * (a1 - a);
            if d1 >= eps {
                out.push(vec![seg(d1, sigma), seg(sigma * a1, -sigma)]);
            }
        } else {
            let t = (dv - (2.0 * am * am - a * a) / (2.0 * sigma)) / (sigma * am);
            let d1 = am - sigma * a;
            if t >= eps && d1 >= eps {
                out.push(vec![seg(d1, sigma), seg(t, 0.0), seg(am, -sigma)]);
            }
        }
    }
    out
}

/// Pieces taking `(vc, 0)` to `(vf, af)`, for each jerk sign that works.
pub(crate) fn from_cruise(vc: f64, vf: f64, af: f64, am: f64) -> Vec<Vec<Segment>> {
    let mut out = Vec::new();
    let dv = vf - vc;
    let eps = -1e-12 * (1.0 + am.min(1e12));
    for tau in [1.0, -1.0] {
        let bsq = tau * dv + af * af / 2.0;
        if bsq < 0.0 {
            continue;
        }
        let b = tau * bsq.sqrt();
        if b.abs() <= am {
            let d2 = tau * (b - af);
            if d2 >= eps {
                out.push(vec![seg(tau * b, tau), seg(d2, -tau)]);
            }
        } else {
            let t = (dv - (2.0 * am * am - af * af) / (2.0 * tau)) / (tau * am);
            let d2 = am - tau * af;
            if t >= eps && d2 >= eps {
                out.push(vec![seg(am, tau), seg(t, 0.0), seg(d2, -tau)]);
            }
        }
    }
    out
}

/// Every cruise candidate (unverified).
pub(crate) fn candidates(p: &Problem) -> Vec<(&'static str, Vec<Segment>)> {
    let mut out = Vec::new();
    for (vc, name) in [(p.v_max, "cruise at vMax"), (p.v_min, "cruise at vMin")] {
        if !vc.is_finite() || vc.abs() < 1e-12 {
            continue;
        }
        let heads = to_cruise(p.v0, p.a0, vc, p.a_max);
        let tails = from_cruise(vc, p.vf, p.af, p.a_max);
        for h in &heads {
            let sa = propagate(p.start(), h).s;
            for t in &tails {
                let sb = propagate(Kin::new(0.0, vc, 0.0), t).s;
                let d = (p.sf - sa - sb) / vc;
                if d >= -1e-12 * (1.0 + p.sf / vc.abs()) {
                    let mut s = h.clone();
                    s.push(seg(d, 0.0));
                    s.extend_from_slice(t);
                    out.push((name, s));
                }
            }
        }
    }
    out
}
