//! Method A: recursive convex replanning of the unicycle (thesis §4.1, spec §2.3–§2.4, §5.2).
//!
//! At every measurement instant t0 = iT the current curve γ is replaced by
//! `γ_new(t) = γ(t) + λ(t − t0) D(t)`, `D(t) = c + (R − I)(γ(t) − g)` with `g = γ(t0)`,
//! `c = p0 − g`, `R = R(e_θ)`, `e_θ = wrap(θ0 − arg γ̇(t0))` (additive form of (4.3)); its
//! derivatives follow by the Leibniz rule with `D^(n) = (R − I) γ^(n)`. The input is the
//! flat inverse (4.5)–(4.6) of the current curve, so v, ω, v̇, ω̇ are continuous at every
//! replan (λ's first three derivatives vanish at 0).
//!
//! λ has support 2T, so at most the last two replans are active: the fold over them is exact
//! (invariant 15), and older entries are dropped.

use super::model::Input;
use super::reference::Jet;
use super::transition::lambda_jet;
use crate::geometry::{wrap_angle, DVec2};
use crate::vehicle::unicycle;

/// One replanning step: the constants of D stored at t0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Replan {
    /// The replanning instant t0.
    pub t0: f64,
    /// g = γ(t0), the previous curve's point.
    pub g: DVec2,
    /// c = p0 − g.
    pub c: DVec2,
    /// cos e_θ − 1 (computed as −2 sin²(e_θ/2)).
    pub cos_m1: f64,
    /// sin e_θ.
    pub sin: f64,
    /// e_θ itself.
    pub heading_error: f64,
}

impl Replan {
    /// The replan of curve jet `current` (at t0) onto the measured pose `(x0, y0, θ0)`.
    pub fn new(t0: f64, current: &Jet, measured: [f64; 3]) -> Self {
        let e = wrap_angle(measured[2] - current[1].y.atan2(current[1].x));
        let g = current[0];
        let half = (0.5 * e).sin();
        Replan { t0, g, c: DVec2::new(measured[0], measured[1]) - g, cos_m1: -2.0 * half * half, sin: e.sin(), heading_error: e }
    }

    /// (R − I) v.
    fn rot_m_i(&self, v: DVec2) -> DVec2 {
        DVec2::new(self.cos_m1 * v.x - self.sin * v.y, self.sin * v.x + self.cos_m1 * v.y)
    }
}

/// γ_i at time t: the fold of the replans (ascending t0) over the base jet γ0(t) (spec §2.4).
/// `h` is the transition time (2T).
pub fn fold(base: Jet, replans: &[Replan], t: f64, h: f64) -> Jet {
    let mut j = base;
    for r in replans {
        let tau = t - r.t0;
        if !(0.0..h).contains(&tau) {
            continue;
        }
        let l = lambda_jet(tau, h);
        let d0 = r.c + r.rot_m_i(j[0] - r.g);
        let d1 = r.rot_m_i(j[1]);
        let d2 = r.rot_m_i(j[2]);
        let d3 = r.rot_m_i(j[3]);
        j = [
            j[0] + l[0] * d0,
            j[1] + l[0] * d1 + l[1] * d0,
            j[2] + l[0] * d2 + 2.0 * l[1] * d1 + l[2] * d0,
            j[3] + l[0] * d3 + 3.0 * l[1] * d2 + 3.0 * l[2] * d1 + l[3] * d0,
        ];
    }
    j
}

/// The Method A controller: the list of active replans.
#[derive(Debug, Clone)]
pub struct Convex {
    /// Active replans, ascending (at most 2 unless `keep_all`).
    pub replans: Vec<Replan>,
    /// Transition time h = 2T.
    pub h: f64,
    /// Keep every replan instead of dropping those older than 2T (for invariant 15).
    pub keep_all: bool,
    /// The speed guard ε.
    pub min_speed: f64,
}

impl Convex {
    /// A controller with period T (λ support 2T).
    pub fn new(period: f64, min_speed: f64) -> Self {
        Convex { replans: Vec::new(), h: 2.0 * period, keep_all: false, min_speed }
    }

    /// The current curve γ_i at t, given γ0's jet at t.
    pub fn plan_jet(&self, t: f64, base: &Jet) -> Jet {
        fold(*base, &self.replans, t, self.h)
    }

    /// Measure at t0 and replan; returns the new entry.
    pub fn replan(&mut self, t0: f64, base: &Jet, measured: [f64; 3]) -> Replan {
        let current = self.plan_jet(t0, base);
        let r = Replan::new(t0, &current, measured);
        if !self.keep_all {
            let h = self.h;
            // exact truncation: λ(t − t_j) = 0 for t − t_j ≥ 2T (a small slack for rounding).
            self.replans.retain(|p| t0 - p.t0 < h * (1.0 - 1e-12));
        }
        self.replans.push(r);
        r
    }

    /// The input (4.5)–(4.6) at t.
    pub fn input(&self, t: f64, base: &Jet) -> Input {
        let j = self.plan_jet(t, base);
        let (u, low) = unicycle::inputs_from_output(&j, self.min_speed);
        Input { v: u.v, omega: u.omega, low_speed: low, heading_clamp: false }
    }

    /// `(v, ω, v̇, ω̇)` at t (for the C¹ check of invariant 12).
    pub fn input_jet(&self, t: f64, base: &Jet) -> [f64; 4] {
        let j = self.plan_jet(t, base);
        let (u, _) = unicycle::inputs_from_output(&j, self.min_speed);
        [u.v, u.omega, u.dv, u.domega]
    }
}
