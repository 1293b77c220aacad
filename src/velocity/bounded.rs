//! Exact time-optimal profiles with `|j| <= jMax`, `|a| <= aMax`, `vMin <= v <= vMax` (spec §3.1).
//!
//! The optimum is generalised bang-bang (jerk in `{−jMax, 0, +jMax}`, zero jerk only on
//! acceleration plateaus `|a| = aMax` and on cruises at `v = vMax` or `vMin`). We enumerate the
//! profile families — without a cruise (`bounded_ramps`: three ramps with optional plateaus,
//! including every jerk-only extremal) and with a cruise (`bounded_cruise`: two velocity-level
//! halves) — solve each in closed form or by a safeguarded 1-D root search, verify every
//! candidate by exact propagation (end state within 1e-8 relative, bounds never exceeded by more
//! than 1e-9 relative, checked at the knots and at interior velocity extrema) and return the
//! fastest.
//!
//! Initial or final states outside the bounds are rejected up front with an error that names
//! the bound. When no profile exists, the error explains why: the initial velocity must
//! overshoot a bound before the acceleration can be cut, the final state cannot be entered
//! from inside the bounds, or the distance is too short to stop and restart without reversing
//! below `vMin`.
//! Where no profile exists the error says why (typically: the distance is too short to stop
//! and restart without reversing below `vMin`).

use super::{residual, Problem, Segment, Request};
use crate::error::{Error, Result};

/// Tolerance on the normalised end-state residual.
pub const TOL_RESIDUAL: f64 = 1e-8;
/// Relative tolerance on the bounds.
pub const TOL_BOUNDS: f64 = 1e-9;

/// The bounded optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundedPlan {
    /// Minimum time (s).
    pub tf: f64,
    /// Canonical constant-jerk pieces (physical units).
    pub segments: Vec<Segment>,
    /// Name of the profile family that won ("cruise at vMax", "three ramps", ...).
    pub family: &'static str,
}

/// Convenience: solve from raw numbers (validated like [`super::plan`]).
#[allow(clippy::too_many_arguments)]
pub fn solve(sf: f64, v0: f64, a0: f64, vf: f64, af: f64, j_max: f64, a_max: f64, v_max: f64, v_min: f64) -> Result<BoundedPlan> {
    let p = Problem::from_request(&Request::bounded(sf, v0, a0, vf, af, j_max, a_max, v_max, v_min))?;
    solve_detailed(&p)
}

/// Canonical pieces of the optimum (physical units).
pub fn solve_problem(p: &Problem) -> Result<Vec<Segment>> {
    Ok(solve_detailed(p)?.segments)
}

/// The optimum with its family name (the hot path [`super::optimum::solve`], packed with
/// allocated pieces).
pub fn solve_detailed(p: &Problem) -> Result<BoundedPlan> {
    let o = super::optimum::solve(p)?;
    Ok(BoundedPlan { tf: o.tf, segments: o.segments().to_vec(), family: o.family.as_str() })
}

/// End state and bounds check in normalised units; returns the duration when valid.
pub(crate) fn verify(n: &Problem, segs: &[Segment]) -> Option<f64> {
    let tf: f64 = segs.iter().map(|g| g.duration).sum();
    if !(tf.is_finite() && tf > 0.0) || segs.iter().any(|g| !(g.duration >= 0.0) || g.jerk.abs() > n.j_max * (1.0 + 1e-12)) {
        return None;
    }
    let k = within(n, segs, TOL_BOUNDS)?;
    if residual(n, k, tf) <= TOL_RESIDUAL {
        Some(tf)
    } else {
        None
    }
}

/// The end state of `segs` if the profile stays within the bounds up to `rel` relative
/// (checked at the knots and at the interior velocity extrema), else `None`.
pub(crate) fn within(n: &Problem, segs: &[Segment], rel: f64) -> Option<super::Kin> {
    let vscale = [n.v_max, n.v_min, n.v0, n.vf].iter().filter(|x| x.is_finite()).fold(0.0_f64, |m, x| m.max(x.abs())).max(1e-300);
    let vtol = rel * vscale;
    let atol = rel * n.a_max.min(1e300);
    let ok_v = |v: f64| v <= n.v_max + vtol && v >= n.v_min - vtol;
    let ok_a = |a: f64| a.abs() <= n.a_max + atol;
    let mut k = n.start();
    for g in segs {
        let next = k.step(g.duration, g.jerk);
        // Interior velocity extremum where a crosses 0 (only where it changes sign: the
        // division is skipped on the pieces that cannot hold one).
        if g.jerk != 0.0 && k.a * next.a < 0.0 {
            let ts = -k.a / g.jerk;
            if ts > 0.0 && ts < g.duration && !ok_v(k.step(ts, g.jerk).v) {
                return None;
            }
        }
        k = next;
        if !ok_v(k.v) || !ok_a(k.a) {
            return None;
        }
    }
    Some(k)
}

/// Necessary conditions, in physical units, each with its own message.
pub fn check_boundary(p: &Problem) -> Result<()> {
    let tol = |x: f64| 1e-12 * (1.0 + x.abs());
    let v_lim = |name: &str, v: f64| -> Result<()> {
        if v > p.v_max + tol(p.v_max) {
            return Err(Error::infeasible(format!("{name} = {v} is above vMax = {}", p.v_max)));
        }
        if v < p.v_min - tol(p.v_min) {
            return Err(Error::infeasible(format!("{name} = {v} is below vMin = {}", p.v_min)));
        }
        Ok(())
    };
    v_lim("initial velocity v0", p.v0)?;
    v_lim("final velocity vf", p.vf)?;
    if p.a0.abs() > p.a_max + tol(p.a_max) {
        return Err(Error::infeasible(format!("initial acceleration a0 = {} exceeds aMax = {} in magnitude", p.a0, p.a_max)));
    }
    if p.af.abs() > p.a_max + tol(p.a_max) {
        return Err(Error::infeasible(format!("final acceleration af = {} exceeds aMax = {} in magnitude", p.af, p.a_max)));
    }
    Ok(())
}

/// Overshoot conditions (Prop. 2 (1.39)-(1.42)): not necessary in general (a short
/// trajectory can end before the overshoot), so they only explain a failure.
fn overshoot(p: &Problem) -> Result<()> {
    let tol = |x: f64| 1e-12 * (1.0 + x.abs());
    let j = p.j_max;
    let peak0 = p.v0 + p.a0 * p.a0.abs() / (2.0 * j);
    if p.a0 > 0.0 && peak0 > p.v_max + tol(p.v_max) {
        return Err(Error::infeasible(format!(
            "the initial state overshoots vMax: with v0 = {} and a0 = {} the velocity reaches at least {peak0} > vMax = {} even when the acceleration is cut at full jerk",
            p.v0, p.a0, p.v_max
        )));
    }
    if p.a0 < 0.0 && peak0 < p.v_min - tol(p.v_min) {
        return Err(Error::infeasible(format!(
            "the initial state undershoots vMin: with v0 = {} and a0 = {} the velocity drops to at most {peak0} < vMin = {} even when the deceleration is cut at full jerk",
            p.v0, p.a0, p.v_min
        )));
    }
    let pre = p.vf - p.af * p.af.abs() / (2.0 * j);
    if p.af > 0.0 && pre < p.v_min - tol(p.v_min) {
        return Err(Error::infeasible(format!(
            "the final state is unreachable within vMin: arriving at vf = {} with af = {} requires a velocity of at most {pre} < vMin = {} just before",
            p.vf, p.af, p.v_min
        )));
    }
    if p.af < 0.0 && pre > p.v_max + tol(p.v_max) {
        return Err(Error::infeasible(format!(
            "the final state is unreachable within vMax: arriving at vf = {} with af = {} requires a velocity of at least {pre} > vMax = {} just before",
            p.vf, p.af, p.v_max
        )));
    }
    Ok(())
}

/// Error when no candidate survived verification.
pub(crate) fn diagnose(p: &Problem) -> Error {
    if let Err(e) = overshoot(p) {
        return e;
    }
    if p.v_min.is_finite() && p.v_min >= 0.0 {
        return Error::infeasible(format!(
            "no profile within the bounds covers exactly distance {}: it is too short to go from (v0 = {}, a0 = {}) to (vf = {}, af = {}) without the velocity dropping below vMin = {} (reversing would need vMin < 0)",
            p.sf, p.v0, p.a0, p.vf, p.af, p.v_min
        ));
    }
    Error::numerical(format!(
        "the bounded planner found no valid profile for distance {} from (v0 = {}, a0 = {}) to (vf = {}, af = {}) with jMax = {}, aMax = {}, vMin = {}, vMax = {} (a numerical failure or a missing profile family; please report these numbers)",
        p.sf, p.v0, p.a0, p.vf, p.af, p.j_max, p.a_max, p.v_min, p.v_max
    ))
}

