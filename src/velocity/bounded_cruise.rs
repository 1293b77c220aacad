//! Bounded profiles **with a cruise** at `vMax` or `vMin` (normalised units, `jMax = 1`).
//!
//! The profile is split at the cruise into two velocity-level halves, each with a closed form:
//! * `(v0, a0) → (vc, 0)`: jerk `σ` to a peak `a1`, optional plateau at `a1 = σ·aMax`, jerk `−σ`
//!   to 0: `Δv = (2a1² − a0²)/(2σ) + a1·t`;
//! * `(vc, 0) → (vf, af)`: jerk `τ` to `b`, optional plateau at `b = τ·aMax`, jerk `−τ` to `af`:
//!   `Δv = (2b² − af²)/(2τ) + b·t`;
//!
//! both signs of each half are tried; the cruise duration `(sf − s_A − s_B)/vc` must be `>= 0`.

use super::optimum::Family;
use super::{propagate, Kin, Problem, Segment};

fn seg(duration: f64, jerk: f64) -> Segment {
    Segment { duration: duration.max(0.0), jerk }
}

/// Up to three pieces on the stack.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Half {
    segs: [Segment; 3],
    n: usize,
}

impl Half {
    fn two(a: Segment, b: Segment) -> Self {
        Self { segs: [a, b, seg(0.0, 0.0)], n: 2 }
    }
    fn three(a: Segment, b: Segment, c: Segment) -> Self {
        Self { segs: [a, b, c], n: 3 }
    }
    pub(crate) fn segments(&self) -> &[Segment] {
        &self.segs[..self.n]
    }
}

/// Pieces taking `(v, a)` to `(vc, 0)`, for each jerk sign that works: `halves[..n]`.
pub(crate) fn to_cruise(v: f64, a: f64, vc: f64, am: f64) -> ([Half; 2], usize) {
    let mut out = [Half::two(seg(0.0, 0.0), seg(0.0, 0.0)); 2];
    let mut n = 0;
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
                out[n] = Half::two(seg(d1, sigma), seg(sigma * a1, -sigma));
                n += 1;
            }
        } else {
            let t = (dv - (2.0 * am * am - a * a) / (2.0 * sigma)) / (sigma * am);
            let d1 = am - sigma * a;
            if t >= eps && d1 >= eps {
                out[n] = Half::three(seg(d1, sigma), seg(t, 0.0), seg(am, -sigma));
                n += 1;
            }
        }
    }
    (out, n)
}

/// Pieces taking `(vc, 0)` to `(vf, af)`, for each jerk sign that works: `halves[..n]`.
pub(crate) fn from_cruise(vc: f64, vf: f64, af: f64, am: f64) -> ([Half; 2], usize) {
    let mut out = [Half::two(seg(0.0, 0.0), seg(0.0, 0.0)); 2];
    let mut n = 0;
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
                out[n] = Half::two(seg(tau * b, tau), seg(d2, -tau));
                n += 1;
            }
        } else {
            let t = (dv - (2.0 * am * am - af * af) / (2.0 * tau)) / (tau * am);
            let d2 = am - tau * af;
            if t >= eps && d2 >= eps {
                out[n] = Half::three(seg(am, tau), seg(t, 0.0), seg(d2, -tau));
                n += 1;
            }
        }
    }
    (out, n)
}

/// Calls `f` on every cruise candidate (unverified), on the stack.
pub(crate) fn visit(p: &Problem, f: &mut dyn FnMut(Family, &[Segment])) {
    for (vc, family) in [(p.v_max, Family::CruiseMax), (p.v_min, Family::CruiseMin)] {
        if !vc.is_finite() || vc.abs() < 1e-12 {
            continue;
        }
        let (heads, nh) = to_cruise(p.v0, p.a0, vc, p.a_max);
        let (tails, nt) = from_cruise(vc, p.vf, p.af, p.a_max);
        for h in &heads[..nh] {
            let sa = propagate(p.start(), h.segments()).s;
            for t in &tails[..nt] {
                let sb = propagate(Kin::new(0.0, vc, 0.0), t.segments()).s;
                let d = (p.sf - sa - sb) / vc;
                if d >= -1e-12 * (1.0 + p.sf / vc.abs()) {
                    let mut s = [seg(0.0, 0.0); 7];
                    let hs = h.segments();
                    let ts = t.segments();
                    s[..hs.len()].copy_from_slice(hs);
                    s[hs.len()] = seg(d, 0.0);
                    s[hs.len() + 1..hs.len() + 1 + ts.len()].copy_from_slice(ts);
                    f(family, &s[..hs.len() + 1 + ts.len()]);
                }
            }
        }
    }
}
