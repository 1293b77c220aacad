//! Minimum-time velocity planning along a path (thesis Ch. 1, corrected; see the spec
//! `ch1_ch3_velocity_and_inversion.md`).
//!
//! The motion is 1-D: distance `s`, velocity `v`, acceleration `a`, jerk `j`, from
//! `(s, v, a) = (0, v0, a0)` to `(sf, vf, af)`, with `|j| <= jMax` and optionally
//! `|a| <= aMax`, `vMin <= v <= vMax`.
//!
//! | file | piece of math |
//! |---|---|
//! | [`poly`] | real roots of a polynomial (derivative-isolation + safeguarded Newton) |
//! | [`jerk_only`] | jerk bound only: the corrected algebraic MTVP (two quartics + single bangs) |
//! | [`bounded`] | jerk + acceleration + velocity bounds: driver, verification, infeasibility diagnosis |
//! | `bounded_ramps` | profiles without a cruise: three jerk ramps with optional acceleration plateaus |
//! | `bounded_cruise` | profiles with a cruise at `vMax`/`vMin`: two velocity-level halves |
//! | [`optimum`] | the hot path: the family decided first, early exits, nothing allocated |
//! | [`lp`] | the thesis' discretised LP (teaching mode) on Clarabel, with robust searches |
//! | `teaching` | what the playground shows: corner-keeping samples, first hit vs global minimum |
//!
//! Entry point: [`plan`] with a [`Request`]. All internal solving is done in normalised
//! units (length `sf`, time `(sf/jMax)^(1/3)`, so that `sf = 1` and `jMax = 1`), which is exact by
//! scaling invariance and keeps the polynomials well conditioned.

// `!(x > 0.0)` is used on purpose throughout: unlike `x <= 0.0` it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bounded;
mod bounded_cruise;
mod bounded_ramps;
pub mod jerk_only;
pub mod lp;
pub mod optimum;
pub mod poly;
mod teaching;

pub use optimum::{optimum, Family, Optimum};

pub use teaching::{case_name, case_sign};

use crate::error::{check, Error, Result};
use crate::profile::{MotionState, ProfileSamples, SpeedProfile};

/// Largest magnitude accepted for any numeric input (guards the arithmetic against overflow).
pub const INPUT_LIMIT: f64 = 1e9;
/// Smallest accepted value of a strictly positive bound (`jMax`, `aMax`, `distance`, ...).
pub const MIN_POSITIVE: f64 = 1e-9;

/// One constant-jerk piece of a profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Duration (s), `>= 0`.
    pub duration: f64,
    /// Constant jerk on the piece (m/s³).
    pub jerk: f64,
}

/// Kinematic state `(s, v, a)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kin {
    /// Distance travelled along the path (m), from the start of the motion (`s(0) = 0`).
    pub s: f64,
    /// Velocity `ṡ` (m/s), signed: negative means reversing.
    pub v: f64,
    /// Acceleration `s̈` (m/s²), signed.
    pub a: f64,
}

impl Kin {
    /// The state `(s, v, a)` (m, m/s, m/s²).
    pub fn new(s: f64, v: f64, a: f64) -> Self {
        Self { s, v, a }
    }
    /// Exact propagation over `d` seconds of constant jerk `u` (m/s³): `x(d) = e^{A d} x + B_d u`
    /// of the state-space form (1.8) / spec §3.3 (cubic `s`, quadratic `v`, linear `a`).
    pub fn step(self, d: f64, u: f64) -> Kin {
        Kin {
            s: self.s + self.v * d + self.a * d * d / 2.0 + u * d * d * d / 6.0,
            v: self.v + self.a * d + u * d * d / 2.0,
            a: self.a + u * d,
        }
    }
}

/// Exact forward propagation of `start` through `segments`.
pub fn propagate(start: Kin, segments: &[Segment]) -> Kin {
    segments.iter().fold(start, |k, g| k.step(g.duration, g.jerk))
}

/// Drops zero-length pieces and merges consecutive pieces with the same jerk.
pub fn canonical(segments: &[Segment]) -> Vec<Segment> {
    let mut out: Vec<Segment> = Vec::with_capacity(segments.len());
    for g in segments {
        if !(g.duration > 0.0) {
            continue;
        }
        match out.last_mut() {
            Some(last) if last.jerk == g.jerk => last.duration += g.duration,
            _ => out.push(*g),
        }
    }
    out
}

/// A piecewise-constant-jerk speed profile; implements [`SpeedProfile`].
#[derive(Debug, Clone, PartialEq)]
pub struct VelocityProfile {
    start: Kin,
    segments: Vec<Segment>,
    /// Start time and start state of every segment.
    knots: Vec<(f64, Kin)>,
    duration: f64,
}

impl VelocityProfile {
    /// A profile from `(s, v, a) = start` through `segments` (negative or non-finite durations
    /// are treated as 0).
    pub fn new(start: Kin, segments: Vec<Segment>) -> Self {
        let segments: Vec<Segment> = segments
            .into_iter()
            .map(|g| Segment { duration: if g.duration > 0.0 && g.duration.is_finite() { g.duration } else { 0.0 }, jerk: g.jerk })
            .collect();
        let mut knots = Vec::with_capacity(segments.len());
        let mut t = 0.0;
        let mut k = start;
        for g in &segments {
            knots.push((t, k));
            t += g.duration;
            k = k.step(g.duration, g.jerk);
        }
        Self { start, segments, knots, duration: t }
    }
    /// The constant-jerk pieces.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }
    /// The initial state.
    pub fn start(&self) -> Kin {
        self.start
    }
    /// The final state, by exact propagation.
    pub fn end(&self) -> Kin {
        propagate(self.start, &self.segments)
    }
    /// The smallest velocity over the whole profile, exactly: at a knot, or inside a piece
    /// where the acceleration crosses zero (v is quadratic in t on each piece).
    pub fn min_velocity(&self) -> f64 {
        let mut m = self.start.v;
        for (&(_, k), g) in self.knots.iter().zip(&self.segments) {
            m = m.min(k.step(g.duration, g.jerk).v);
            // a(t) = a₀ + j·t vanishes at t = −a₀ / j inside the piece: a minimum of v when j > 0.
            if g.jerk > 0.0 && k.a < 0.0 {
                let t = -k.a / g.jerk;
                if t < g.duration {
                    m = m.min(k.step(t, g.jerk).v);
                }
            }
        }
        m
    }
}

impl SpeedProfile for VelocityProfile {
    fn duration(&self) -> f64 {
        self.duration
    }
    fn state_at(&self, t: f64) -> MotionState {
        let t = if t > 0.0 { t.min(self.duration) } else { 0.0 };
        if self.segments.is_empty() {
            return MotionState { t, s: self.start.s, v: self.start.v, a: self.start.a, j: 0.0 };
        }
        // Last segment whose start time is <= t.
        let idx = self.knots.partition_point(|(t0, _)| *t0 <= t).saturating_sub(1);
        let (t0, k0) = self.knots[idx];
        let g = self.segments[idx];
        // At the end, the whole last piece (not `tf − t0`, which rounds): the final state is
        // exactly the propagated end state the planner verified.
        let dt = if t >= self.duration && idx + 1 == self.segments.len() { g.duration } else { (t - t0).clamp(0.0, g.duration) };
        let k = k0.step(dt, g.jerk);
        MotionState { t, s: k.s, v: k.v, a: k.a, j: g.jerk }
    }
}

/// Which solver [`plan`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The exact continuous-time optimum (closed forms + safeguarded 1-D roots).
    #[default]
    Exact,
    /// The thesis' discretised LP (teaching mode): [`lp`].
    Lp,
}

/// A velocity-planning request. Mirrors the binding-level call
/// `planVelocity({ distance, v0, a0, vf, af, jMax, aMax?, vMax?, vMin?, method?, ts?, steps? })`.
///
/// * `a_max == None && v_max == None`: the jerk-only problem (velocity may go negative).
/// * `a_max` given, `v_max == None`: acceleration and jerk bounded, velocity free.
/// * `v_max` given requires `a_max`. `v_min` defaults to `-v_max` (thesis Ch. 1, `|v| <= vMax`);
///   use `Some(0.0)` for "no reversing" (Ch. 3).
/// * `ts` (LP only): fixed sampling time, search over the number of steps (thesis mode).
///   Otherwise `steps` (LP only, default 100): fixed number of steps, bisection on `tf`.
/// * `teaching` (exact jerk-only only, default `false`): also build the teaching table
///   ([`Plan::jerk_only`]: every candidate with its note), which costs more than the
///   plan itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Request {
    /// Path length `sf` (m), `> 0` (at least [`MIN_POSITIVE`]).
    pub distance: f64,
    /// Initial velocity `v0` (m/s), signed.
    pub v0: f64,
    /// Initial acceleration `a0` (m/s²), signed.
    pub a0: f64,
    /// Final velocity `vf` (m/s), signed.
    pub vf: f64,
    /// Final acceleration `af` (m/s²), signed.
    pub af: f64,
    /// Jerk bound `jM` (m/s³), `> 0`: `|j(t)| <= jMax` (spec §2.1, (1.7)).
    pub j_max: f64,
    /// Acceleration bound `aM` (m/s²), `> 0`: `|a(t)| <= aMax` (spec §3.1); `None` = unbounded.
    pub a_max: Option<f64>,
    /// Upper velocity bound `vM` (m/s), `> 0`: `v(t) <= vMax` (spec §3.1); `None` = unbounded
    /// (then `a_max` may still be given). Requires `a_max`.
    pub v_max: Option<f64>,
    /// Lower velocity bound (m/s), `< vMax`: `v(t) >= vMin`; `None` = `-vMax` (spec §3.1:
    /// `vmin ∈ [−vM, vM)`, `0` = no reversing). Requires `v_max`.
    pub v_min: Option<f64>,
    /// Solver: exact (default) or the LP teaching mode.
    pub method: Method,
    /// LP only: fixed sampling time `Ts` (s), `> 0`; selects the fixed-Ts search.
    pub ts: Option<f64>,
    /// LP only (ignored when `ts` is given): number of steps `N` of the fixed-N search
    /// (default [`lp::DEFAULT_STEPS`], range `2..=`[`lp::MAX_STEPS`]).
    pub steps: Option<usize>,
    /// Exact jerk-only requests: also build the teaching table (every jerk-only candidate with
    /// its note) in [`Plan::jerk_only`]. Default `false`: the table is not built.
    pub teaching: bool,
}

impl Request {
    /// The jerk-only problem, exact method.
    pub fn jerk_only(distance: f64, v0: f64, a0: f64, vf: f64, af: f64, j_max: f64) -> Self {
        Self { distance, v0, a0, vf, af, j_max, a_max: None, v_max: None, v_min: None, method: Method::Exact, ts: None, steps: None, teaching: false }
    }
    /// The fully bounded problem, exact method.
    #[allow(clippy::too_many_arguments)]
    pub fn bounded(distance: f64, v0: f64, a0: f64, vf: f64, af: f64, j_max: f64, a_max: f64, v_max: f64, v_min: f64) -> Self {
        Self { a_max: Some(a_max), v_max: Some(v_max), v_min: Some(v_min), ..Self::jerk_only(distance, v0, a0, vf, af, j_max) }
    }
    /// The same request solved with the LP teaching mode (`ts` or `steps`, see the type doc).
    pub fn with_lp(self, ts: Option<f64>, steps: Option<usize>) -> Self {
        Self { method: Method::Lp, ts, steps, ..self }
    }
    /// The same request with the teaching table asked for (see [`Request::teaching`]).
    pub fn with_teaching(self) -> Self {
        Self { teaching: true, ..self }
    }
}

/// Validated problem data in physical units. `a_max`, `v_max`, `-v_min` may be `+inf`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// Path length `sf` (m, or 1 when normalised), `> 0`.
    pub sf: f64,
    /// Initial velocity `v0` (m/s), signed.
    pub v0: f64,
    /// Initial acceleration `a0` (m/s²), signed.
    pub a0: f64,
    /// Final velocity `vf` (m/s), signed.
    pub vf: f64,
    /// Final acceleration `af` (m/s²), signed.
    pub af: f64,
    /// Jerk bound `jM` (m/s³, or 1 when normalised), `> 0`.
    pub j_max: f64,
    /// Acceleration bound `aM` (m/s²), `> 0`; `+inf` when unbounded.
    pub a_max: f64,
    /// Upper velocity bound `vM` (m/s), `> 0`; `+inf` when unbounded.
    pub v_max: f64,
    /// Lower velocity bound (m/s), `< v_max`; `-inf` when unbounded.
    pub v_min: f64,
}

impl Problem {
    /// Validates a request (finite, in range, consistent). Messages name the offending field.
    pub fn from_request(r: &Request) -> Result<Self> {
        // The common case in one pass, without building a message: everything finite, in range
        // and consistent (NaN fails every comparison). Anything else takes the checks below,
        // which name the offending field.
        let fits = |x: f64| x.abs() <= INPUT_LIMIT;
        let bound = |x: f64| (MIN_POSITIVE..=INPUT_LIMIT).contains(&x);
        let data = bound(r.distance) && fits(r.v0) && fits(r.a0) && fits(r.vf) && fits(r.af) && bound(r.j_max);
        let (sf, v0, a0, vf, af, j_max) = (r.distance, r.v0, r.a0, r.vf, r.af, r.j_max);
        match (r.a_max, r.v_max, r.v_min) {
            (None, None, None) if data => {
                return Ok(Self { sf, v0, a0, vf, af, j_max, a_max: f64::INFINITY, v_max: f64::INFINITY, v_min: f64::NEG_INFINITY })
            }
            (Some(a_max), None, None) if data && bound(a_max) => {
                return Ok(Self { sf, v0, a0, vf, af, j_max, a_max, v_max: f64::INFINITY, v_min: f64::NEG_INFINITY })
            }
            (Some(a_max), Some(v_max), v_min) if data && bound(a_max) && bound(v_max) => {
                let v_min = v_min.unwrap_or(-v_max);
                if fits(v_min) && v_min < v_max {
                    return Ok(Self { sf, v0, a0, vf, af, j_max, a_max, v_max, v_min });
                }
            }
            _ => {}
        }
        let sf = check::positive("distance", r.distance)?;
        check::bounded("distance", sf, INPUT_LIMIT)?;
        let v0 = check::bounded("initial velocity v0", r.v0, INPUT_LIMIT)?;
        let a0 = check::bounded("initial acceleration a0", r.a0, INPUT_LIMIT)?;
        let vf = check::bounded("final velocity vf", r.vf, INPUT_LIMIT)?;
        let af = check::bounded("final acceleration af", r.af, INPUT_LIMIT)?;
        let j_max = positive_in_range("jMax", r.j_max)?;
        if sf < MIN_POSITIVE {
            return Err(Error::invalid(format!("distance must be at least {MIN_POSITIVE:e} (got {})", crate::error::check::show(sf))));
        }
        let a_max = match r.a_max {
            Some(x) => positive_in_range("aMax", x)?,
            None => f64::INFINITY,
        };
        let (v_max, v_min) = match (r.v_max, r.a_max) {
            (Some(_), None) => {
                return Err(Error::invalid("vMax needs aMax: give aMax as well (or omit both for the jerk-only problem)"))
            }
            (Some(vm), Some(_)) => {
                let vm = positive_in_range("vMax", vm)?;
                let vmin = match r.v_min {
                    Some(x) => check::bounded("vMin", x, INPUT_LIMIT)?,
                    None => -vm,
                };
                if vmin >= vm {
                    return Err(Error::invalid(format!("vMin must be < vMax (got vMin = {vmin}, vMax = {vm})")));
                }
                (vm, vmin)
            }
            (None, _) => {
                if let Some(x) = r.v_min {
                    check::bounded("vMin", x, INPUT_LIMIT)?;
                    return Err(Error::invalid("vMin needs vMax: give vMax as well"));
                }
                (f64::INFINITY, f64::NEG_INFINITY)
            }
        };
        Ok(Self { sf, v0, a0, vf, af, j_max, a_max, v_max, v_min })
    }

    /// True when only the jerk is bounded.
    pub fn is_jerk_only(&self) -> bool {
        self.a_max.is_infinite() && self.v_max.is_infinite() && self.v_min.is_infinite()
    }

    /// Time scale `(sf/jMax)^(1/3)` of the normalisation.
    pub fn time_scale(&self) -> f64 {
        poly::cbrt(self.sf / self.j_max)
    }

    /// The same problem in normalised units (`sf = 1`, `jMax = 1`).
    pub fn normalized(&self) -> Problem {
        self.normalized_at(self.time_scale())
    }

    /// [`Problem::normalized`] with the time scale `t` computed once by the caller.
    pub(crate) fn normalized_at(&self, t: f64) -> Problem {
        let l = self.sf;
        let vs = t / l;
        let as_ = t * t / l;
        Problem {
            sf: 1.0,
            v0: self.v0 * vs,
            a0: self.a0 * as_,
            vf: self.vf * vs,
            af: self.af * as_,
            j_max: 1.0,
            a_max: self.a_max * as_,
            v_max: self.v_max * vs,
            v_min: self.v_min * vs,
        }
    }

    /// Converts normalised segments back to physical units.
    pub fn denormalize(&self, segs: &[Segment]) -> Vec<Segment> {
        let t = self.time_scale();
        let js = self.j_max; // jerk scale L/T³ = jMax
        segs.iter().map(|g| Segment { duration: g.duration * t, jerk: g.jerk * js }).collect()
    }

    /// The initial state `x(0) = (0, v0, a0)` (spec §2.1).
    pub fn start(&self) -> Kin {
        Kin::new(0.0, self.v0, self.a0)
    }
    /// The target state `x(tf) = (sf, vf, af)` (spec §2.1).
    pub fn target(&self) -> Kin {
        Kin::new(self.sf, self.vf, self.af)
    }
}

fn positive_in_range(name: &str, x: f64) -> Result<f64> {
    let x = check::positive(name, x)?;
    check::bounded(name, x, INPUT_LIMIT)?;
    if x < MIN_POSITIVE {
        return Err(Error::invalid(format!("{name} must be at least {MIN_POSITIVE:e} (got {})", crate::error::check::show(x))));
    }
    Ok(x)
}

/// Relative end-state residual of a profile of duration `tf` in normalised units
/// (each component divided by the magnitude of the terms that produce it).
pub(crate) fn residual(p: &Problem, end: Kin, tf: f64) -> f64 {
    let j = p.j_max;
    let ss = 1.0 + p.sf.abs() + p.v0.abs() * tf + p.a0.abs() * tf * tf / 2.0 + j * tf * tf * tf / 6.0;
    let vs = 1.0 + p.v0.abs() + p.vf.abs() + p.a0.abs() * tf + j * tf * tf / 2.0;
    let as_ = 1.0 + p.a0.abs() + p.af.abs() + j * tf;
    let r = ((end.s - p.sf).abs() / ss).max((end.v - p.vf).abs() / vs).max((end.a - p.af).abs() / as_);
    if r.is_nan() {
        f64::INFINITY
    } else {
        r
    }
}

/// The result of [`plan`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Total duration (s).
    pub tf: f64,
    /// Constant-jerk pieces (physical units). For the LP these are the `N` sampling steps.
    pub segments: Vec<Segment>,
    /// The profile, for sampling and animation.
    pub profile: VelocityProfile,
    /// The method used.
    pub method: Method,
    /// Which profile won: the jerk-only case ([`Family::Pjs`], ...), the bounded profile family
    /// ([`Family::ThreeRamps`], [`Family::CruiseMax`], ...), or [`Family::Lp`] for the teaching
    /// mode; [`Family::as_str`] names it ("PJS", "cruise at vMax", "LP").
    pub family: Family,
    /// MTVP switch times `(t1, t2)` (s) when the problem is jerk-only and exact (0 for single
    /// bangs): jerk `u` on `[0, t1]`, `−u` on `[t1, t2]`, `u` on `[t2, tf]`.
    pub switches: Option<(f64, f64)>,
    /// Jerk-only and exact: the data lie near single-bang data, so `tf` is very sensitive to
    /// them (spec N2; see [`jerk_only::JerkPlan::ill_conditioned`]). `false` otherwise.
    pub ill_conditioned: bool,
    /// The teaching table (every jerk-only candidate with its note) when the problem is
    /// jerk-only and exact and [`Request::teaching`] asks for it; `None` otherwise.
    pub jerk_only: Option<jerk_only::JerkPlan>,
    /// LP details (log of LP calls, Prop. 2 check) for [`Method::Lp`].
    pub lp: Option<lp::LpReport>,
    /// The problem bounds no velocity (jerk only), so the profile may reverse (see
    /// [`Plan::warnings`]).
    velocity_unbounded: bool,
}

impl Plan {
    /// Remarks for a person: the vehicle reverses (a jerk-only profile may go below v = 0;
    /// found exactly, [`VelocityProfile::min_velocity`]), the data are ill-conditioned, and the
    /// LP search's own remarks. Computed on demand (a plan on the hot path formats nothing).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        let vmin = self.profile.min_velocity();
        let scale = 1.0 + self.profile.start().v.abs() + self.profile.end().v.abs();
        // The LP's velocities are as accurate as its solver (a profile that touches v = 0 may dip
        // by ~1e-7 between its steps); the exact profile's to rounding.
        let tol = if self.method == Method::Lp { 1e-6 } else { 1e-9 };
        if self.velocity_unbounded && vmin < -tol * scale {
            let shown = if vmin > -1e-3 { format!("{vmin:.2e}") } else { format!("{vmin:.4}") };
            out.push(format!("the velocity goes negative (down to {shown} m/s): the vehicle reverses"));
        }
        if self.ill_conditioned {
            out.push("ill-conditioned: the data are close to a single-bang profile, so tf is very sensitive to them (spec N2)".to_string());
        }
        if let Some(lp) = &self.lp {
            out.extend(lp.warnings.iter().cloned());
        }
        out
    }
    /// `n >= 2` samples uniform in time.
    pub fn sample(&self, n: usize) -> ProfileSamples {
        self.profile.sample_uniform(n)
    }
}

impl SpeedProfile for Plan {
    fn duration(&self) -> f64 {
        self.tf
    }
    fn state_at(&self, t: f64) -> MotionState {
        self.profile.state_at(t)
    }
}

/// Plans a minimum-time velocity profile. See [`Request`] for the meaning of the fields.
pub fn plan(req: &Request) -> Result<Plan> {
    match req.method {
        Method::Exact => {
            let mut plan = plan_exact(req)?;
            // The teaching table (jerk-only problems) is built beside the hot path only when asked for.
            if req.teaching && plan.velocity_unbounded {
                plan.jerk_only = Some(jerk_only::solve_problem(&Problem::from_request(req)?)?);
            }
            Ok(plan)
        }
        Method::Lp => {
            let p = Problem::from_request(req)?;
            let opts = lp::LpOptions::from_request(req)?;
            let rep = lp::solve_problem(&p, &opts)?;
            let profile = VelocityProfile::new(p.start(), rep.segments.clone());
            // The duration of the sampled profile (N·Ts summed), so that its samples end at `tf`.
            let velocity_unbounded = p.is_jerk_only();
            Ok(Plan { tf: profile.duration(), segments: rep.segments.clone(), profile, method: Method::Lp, family: Family::Lp, switches: None, ill_conditioned: false, jerk_only: None, lp: Some(rep), velocity_unbounded })
        }
    }
}

/// [`plan`] with the exact method and without the teaching table, whatever
/// [`Request::method`] and [`Request::teaching`] say: what the planners that time their paths
/// (parking, the AGV) call, so that a build of theirs links neither the LP teaching mode with
/// its solver nor the candidate table (in wasm, a module about a fifth smaller).
pub fn plan_exact(req: &Request) -> Result<Plan> {
    let p = Problem::from_request(req)?;
    // The numbers come from the hot path, so that `plan` and `optimum` agree bit for bit.
    let o = optimum::solve(&p)?;
    let segments = o.segments().to_vec();
    let profile = VelocityProfile::new(p.start(), segments.clone());
    let family = o.family;
    let (tf, switches, ill_conditioned) = if p.is_jerk_only() {
        (o.tf, Some((o.t1, o.t2)), teaching::ill_conditioned(&p, o.tf, o.segments()))
    } else {
        (profile.duration(), None, false)
    };
    let velocity_unbounded = p.is_jerk_only();
    Ok(Plan { tf, segments, profile, method: Method::Exact, family, switches, ill_conditioned, jerk_only: None, lp: None, velocity_unbounded })
}

