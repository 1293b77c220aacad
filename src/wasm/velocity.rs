//! `planVelocity`: minimum-time velocity planning (jerk-only MTVP, exact bounded optimum, or the
//! thesis' LP teaching mode).

use super::parse;
use super::to_js::{segments, to_js, Samples, VelocitySegment};
use crate::error::{check, Error};
use crate::velocity::jerk_only::{self, JerkPlan};
use crate::velocity::lp::LpReport;
use crate::velocity::{self, case_name, case_sign, Method, Problem, Request};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// Options of {@link planVelocity}. Units: m, s, m/s, m/s², m/s³. The motion goes from
/// (s, v, a) = (0, v0, a0) to (distance, vf, af) with |jerk| ≤ jMax, and optionally |a| ≤ aMax
/// and vMin ≤ v ≤ vMax. Omitting aMax and vMax gives the jerk-only problem (v may go negative).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct PlanVelocityOptions {
    /// Distance to travel, > 0.
    distance: f64,
    /// Initial velocity.
    v0: f64,
    /// Initial acceleration.
    a0: f64,
    /// Final velocity.
    vf: f64,
    /// Final acceleration.
    af: f64,
    /// Jerk bound, > 0.
    j_max: f64,
    /// Acceleration bound, > 0 (optional).
    #[tsify(optional)]
    a_max: Option<f64>,
    /// Velocity bound, > 0 (optional; needs aMax).
    #[tsify(optional)]
    v_max: Option<f64>,
    /// Velocity floor (default −vMax; 0 forbids reversing; needs vMax).
    #[tsify(optional)]
    v_min: Option<f64>,
    /// "exact" (default): the continuous-time optimum. "lp": the thesis' discretised LP.
    #[tsify(optional, type = "\"exact\" | \"lp\"")]
    method: Option<String>,
    /// LP only: fixed sampling time Ts (s); the number of steps is searched (thesis mode).
    #[tsify(optional)]
    ts: Option<f64>,
    /// LP only: fixed number of steps N (2 … 2000, default 100); tf is bisected. Not with ts.
    /// The search has a work budget (6000 steps over all its LPs, about 2 s in a browser): a
    /// large N may stop before the bisection converges (warning) or fail with an error saying so.
    #[tsify(optional)]
    steps: Option<usize>,
    /// About this many samples uniform in time (2 … 1e6, default 500); every switch time is
    /// added twice (left and right limit) so that the jerk plots as a staircase.
    #[tsify(optional)]
    samples: Option<usize>,
    /// Also return the teaching table `jerkOnly` (every jerk-only candidate with its note, the
    /// quartics); default false (it costs more than the plan itself).
    #[serde(default)]
    teaching: bool,
}

/// One extremal examined by the jerk-only MTVP (spec §2.5), in thesis order.
#[derive(Serialize, Tsify)]
struct JerkCandidateRow {
    /// "PJDS" | "NJDS" (single bang) | "PJS" | "NJS" (root of the + / − quartic).
    case: &'static str,
    /// Sign of the first jerk: +1 or −1.
    sign: f64,
    /// The root (or single-bang duration), s.
    tf: f64,
    /// Switch times (s); null when undefined (spurious root).
    #[tsify(type = "number | null")]
    t1: f64,
    #[tsify(type = "number | null")]
    t2: f64,
    /// Denominator D = uM·tf − (af − a0) of the t2 formula (0 at the spurious root, E6).
    d: f64,
    /// Reaches the target with ordered switch times.
    valid: bool,
    /// Normalised end-state residual after exact propagation (null when not simulated).
    residual: f64,
    /// Why it was rejected ("" when valid).
    note: String,
    /// Its pieces (empty when not constructible).
    segments: Vec<VelocitySegment>,
}

/// The two quartics whose positive roots are the PJS / NJS candidates (spec §2.3), in
/// normalised time τ = tf / timeScale: ascending coefficients of 96·Q₊(τ) and 96·Q₋(τ).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct JerkQuartics {
    time_scale: f64,
    plus: Samples, minus: Samples,
}

/// The jerk-only MTVP with its teaching table: the problem without aMax / vMax. For a
/// jerk-only request this is the solution; otherwise it is a lower bound on tf.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct JerkOnlyReport {
    tf: f64,
    /// Signed jerk of the first piece (±jMax).
    u_m: f64, t1: f64, t2: f64,
    case: &'static str,
    candidates: Vec<JerkCandidateRow>,
    /// Index of the global minimum in `candidates` (−1 when none).
    best: i64,
    /// Index of the thesis' first hit (first valid in thesis order); differs from `best` in the
    /// E5 counter-examples.
    first_hit: i64,
    /// Near single-bang data: tf is very sensitive to the inputs (spec N2).
    ill_conditioned: bool,
    quartic: JerkQuartics,
}

impl JerkOnlyReport {
    fn new(jp: &JerkPlan, p: &Problem) -> Self {
        let idx = |i: Option<usize>| i.map_or(-1, |i| i as i64);
        let n = p.normalized();
        JerkOnlyReport {
            tf: jp.tf,
            u_m: jp.u_m,
            t1: jp.t1,
            t2: jp.t2,
            case: case_name(jp.case),
            candidates: jp
                .candidates
                .iter()
                .map(|c| JerkCandidateRow {
                    case: case_name(c.case),
                    sign: case_sign(c.case),
                    tf: c.tf,
                    t1: c.t1,
                    t2: c.t2,
                    d: JerkPlan::denominator(c, p.j_max, p.a0, p.af),
                    valid: c.valid,
                    residual: c.residual,
                    note: c.note.clone(),
                    segments: segments(&c.segments),
                })
                .collect(),
            best: idx(jp.best_index()),
            first_hit: idx(jp.first_hit_index()),
            ill_conditioned: jp.ill_conditioned(),
            quartic: JerkQuartics {
                time_scale: p.time_scale(),
                plus: jerk_only::quartic(&n, 1.0).as_slice().into(),
                minus: jerk_only::quartic(&n, -1.0).as_slice().into(),
            },
        }
    }
}

/// One LP of the teaching mode's search.
#[derive(Serialize, Tsify)]
struct LpCallRow {
    /// Horizon N·Ts tried (s).
    tf: f64,
    steps: usize,
    ts: f64,
    /// Clarabel's status ("Solved", "PrimalInfeasible", …).
    status: String,
    iterations: u32,
    /// Optimal terminal slack ε (normalised; null when not solved). Feasible iff ≈ 0.
    epsilon: f64,
    feasible: bool,
}

/// Prop. 2 (sufficient conditions for existence).
#[derive(Serialize, Tsify)]
struct LpProp2 {
    holds: bool,
    /// Each condition that fails, in words.
    failed: Vec<String>,
    sref: f64,
}

/// The LP teaching mode's report.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct LpReportResult {
    ts: f64,
    steps: usize,
    /// The jerk-only optimum: no discrete solution is shorter.
    lower_bound: f64,
    calls: Vec<LpCallRow>,
    prop2: LpProp2,
    terminal_error: f64,
    /// Largest velocity excursion beyond the bounds between samples (m/s).
    inter_sample_overshoot: f64,
}

impl From<&LpReport> for LpReportResult {
    fn from(r: &LpReport) -> Self {
        LpReportResult {
            ts: r.ts,
            steps: r.steps,
            lower_bound: r.lower_bound,
            calls: r
                .calls
                .iter()
                .map(|c| LpCallRow {
                    tf: c.tf,
                    steps: c.steps,
                    ts: c.ts,
                    status: c.status.to_string(),
                    iterations: c.iterations,
                    epsilon: c.epsilon,
                    feasible: c.feasible,
                })
                .collect(),
            prop2: LpProp2 { holds: r.prop2.holds, failed: r.prop2.failed.clone(), sref: r.prop2.sref },
            terminal_error: r.terminal_error,
            inter_sample_overshoot: r.inter_sample_overshoot,
        }
    }
}

/// Result of {@link planVelocity}.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct VelocityPlanResult {
    /// Minimum time (s).
    tf: f64,
    #[tsify(type = "\"exact\" | \"lp\"")]
    method: &'static str,
    /// The winning profile: jerk-only case ("PJS", …), bounded family ("cruise at vMax", …) or "LP".
    family: &'static str,
    /// Constant-jerk pieces; for "lp" the N sampling steps.
    segments: Vec<VelocitySegment>,
    /// Samples (see `samples`); `t` is non-decreasing, from exactly 0 to exactly `tf`, and the last
    /// sample is the end state: (distance, vf, af) to within 1e-7 of max(1, distance, tf, |v0|, |vf|).
    t: Samples, s: Samples, v: Samples, a: Samples, j: Samples,
    /// Times of the boundaries between pieces inside (0, tf) (exact only; empty for "lp").
    switches: Samples,
    /// MTVP switch times (jerk-only exact requests; null otherwise).
    t1: Option<f64>, t2: Option<f64>,
    /// The jerk-only MTVP and its candidate table (with `teaching: true`, else null).
    jerk_only: Option<JerkOnlyReport>,
    /// The LP report ("lp" only, else null).
    lp: Option<LpReportResult>,
    /// Remarks: the vehicle reverses, ill-conditioned data, Prop. 2 not satisfied, …
    warnings: Vec<String>,
}

fn request(o: &PlanVelocityOptions) -> Result<Request, Error> {
    let method = match o.method.as_deref() {
        None | Some("exact") => Method::Exact,
        Some("lp") => Method::Lp,
        Some(m) => return Err(Error::invalid(format!("method must be \"exact\" or \"lp\" (got \"{m}\")"))),
    };
    if method == Method::Exact && (o.ts.is_some() || o.steps.is_some()) {
        return Err(Error::invalid("ts and steps apply only to method \"lp\""));
    }
    if o.ts.is_some() && o.steps.is_some() {
        return Err(Error::invalid("give either ts (fixed sampling time) or steps (fixed number of steps), not both"));
    }
    Ok(Request {
        distance: o.distance,
        v0: o.v0,
        a0: o.a0,
        vf: o.vf,
        af: o.af,
        j_max: o.j_max,
        a_max: o.a_max,
        v_max: o.v_max,
        v_min: o.v_min,
        method,
        ts: o.ts,
        steps: o.steps,
        teaching: o.teaching,
    })
}

/// The core work of one call (plan and sample), without the conversions: for `benchCore`.
pub(super) fn core(options: JsValue) -> Result<impl FnMut() -> Result<(), Error>, JsValue> {
    let o: PlanVelocityOptions = parse(options)?;
    let req = request(&o)?;
    let samples = check::count("samples", o.samples.unwrap_or(500), 2, 1_000_000)?;
    Ok(move || {
        let plan = velocity::plan(&req)?;
        std::hint::black_box(plan.profile.sample_with_knots(samples));
        Ok(())
    })
}

fn run(o: PlanVelocityOptions) -> Result<JsValue, JsValue> {
    to_js(&result(&o)?)
}

fn result(o: &PlanVelocityOptions) -> Result<VelocityPlanResult, Error> {
    let req = request(o)?;
    let samples = check::count("samples", o.samples.unwrap_or(500), 2, 1_000_000)?;
    let p = Problem::from_request(&req)?;
    let plan = velocity::plan(&req)?;
    // The teaching table (every jerk-only candidate with its note, the quartics) only on request
    // (for a jerk-only exact request the core builds it when `req.teaching` asks).
    let jerk_only = match (o.teaching, &plan.jerk_only) {
        (false, _) => None,
        (true, Some(jp)) => Some(JerkOnlyReport::new(jp, &p)),
        (true, None) => Some(JerkOnlyReport::new(&jerk_only::solve_problem(&p)?, &p)),
    };
    let smp = plan.profile.sample_with_knots(samples);
    let exact = plan.method == Method::Exact;
    let switch_times = plan.switches;
    Ok(VelocityPlanResult {
        tf: plan.tf,
        method: if exact { "exact" } else { "lp" },
        segments: segments(&plan.segments),
        t: smp.t.into(), s: smp.s.into(), v: smp.v.into(), a: smp.a.into(), j: smp.j.into(),
        switches: if exact { plan.profile.switch_times().into() } else { Samples::default() },
        t1: switch_times.map(|t| t.0),
        t2: switch_times.map(|t| t.1),
        jerk_only,
        lp: plan.lp.as_ref().map(LpReportResult::from),
        family: plan.family.as_str(),
        warnings: plan.warnings(),
    })
}

impl VelocityPlanResult {
    /// The fast path's layout (read by `planVelocity` in js/fast.js): tf, method, family, the
    /// segment count and (duration, jerk) each, the sample count n, then t, s, v, a and j (n
    /// each), the switch count and the switch times, t1 and t2 as `[0]` or `[1, v]`. Only for
    /// results without a teaching table, LP report or warning (the fast path does not ask for
    /// the first two; a warning's text carries numbers, so it is not made a label).
    fn write_fast(&self, b: &mut Vec<f64>) -> Result<(), Error> {
        if self.jerk_only.is_some() || self.lp.is_some() || !self.warnings.is_empty() {
            return Err(Error::invalid(""));
        }
        b.extend([self.tf, super::fast::label(self.method)?, super::fast::label(self.family)?]);
        b.push(self.segments.len() as f64);
        for g in &self.segments {
            b.extend([g.duration, g.jerk]);
        }
        b.push(self.t.0.len() as f64);
        for v in [&self.t, &self.s, &self.v, &self.a, &self.j] {
            b.extend_from_slice(&v.0);
        }
        b.push(self.switches.0.len() as f64);
        b.extend_from_slice(&self.switches.0);
        super::fast::push_opt(b, self.t1);
        super::fast::push_opt(b, self.t2);
        Ok(())
    }
}

/// `planVelocity` with numbers (the JS layer's fast path, src/wasm/fast.rs), for the exact
/// method without the teaching table. Input area: distance, v0, a0, vf, af, jMax, aMax, vMax,
/// vMin (NaN: not given) and the sample count (NaN: the default). The result buffer's address,
/// or 0.
#[wasm_bindgen(js_name = planVelocityFast)]
pub fn plan_velocity_fast() -> usize {
    use super::fast;
    let [distance, v0, a0, vf, af, j_max, a_max, v_max, v_min, samples] = fast::input();
    fast::finish(|b| {
        let optional = [a_max, v_max, v_min].iter().all(|v| v.is_nan() || v.is_finite());
        if !fast::finite(&[distance, v0, a0, vf, af, j_max]) || !optional {
            return Err(Error::invalid(""));
        }
        let samples = if samples.is_nan() { None } else { Some(fast::count(samples, 0, 0, usize::MAX >> 1).ok_or_else(|| Error::invalid(""))?) };
        let o = PlanVelocityOptions {
            distance, v0, a0, vf, af, j_max,
            a_max: fast::opt(a_max), v_max: fast::opt(v_max), v_min: fast::opt(v_min),
            method: None, ts: None, steps: None, samples, teaching: false,
        };
        result(&o)?.write_fast(b)
    })
}

/// Plan a minimum-time velocity profile along a path: distance `distance`, from velocity `v0`
/// and acceleration `a0` to `vf`, `af`, with |jerk| ≤ `jMax` and optionally |a| ≤ `aMax`,
/// `vMin` ≤ v ≤ `vMax`.
///
/// `method: "exact"` (default) returns the true continuous-time optimum: the corrected MTVP
/// (every extremal of both jerk signs, the minimum taken) when only the jerk is bounded, and
/// the exact generalised bang-bang optimum otherwise. `method: "lp"` runs the thesis'
/// discretised LP (teaching mode) with `steps` (default 100) or a fixed `ts`; its segments are
/// the sampling steps and `lp.calls` logs every LP solved.
///
/// ```js
/// // Thesis Ch. 1, Example 1 (jerk only): tf = 7, t1 = 1, t2 = 3.
/// const r = planVelocity({ distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 });
/// r.tf; r.t1; r.t2;                 // 7, 1, 3
/// r.segments;                       // [{ duration: 1, jerk: 0.5 }, { duration: 2, jerk: -0.5 }, { duration: 4, jerk: 0.5 }]
/// r.jerkOnly.candidates[r.jerkOnly.firstHit];   // the thesis' answer (can be longer, E5)
/// // With bounds, exact and LP (N = 200):
/// const b = { distance: 2, v0: 0, a0: 0, vf: 0, af: 0, jMax: 0.5, aMax: 0.5, vMax: 0.65 };
/// planVelocity(b).tf;                               // 5.376923 (a 7-piece S-curve)
/// planVelocity({ ...b, method: "lp", steps: 200 }).tf; // ≈ 5.377008, not below the exact optimum
/// // (the LP bounds v only at its samples; the excursion between them is lp.interSampleOvershoot)
/// ```
/// Throws an `Error` (with `kind` "invalid-input" or "infeasible") whose message names the
/// problem, e.g. "jMax must be > 0 (got 0)" or "initial velocity v0 = 2 is above vMax = 1".
#[wasm_bindgen(js_name = planVelocity, unchecked_return_type = "VelocityPlanResult")]
pub fn plan_velocity(#[wasm_bindgen(unchecked_param_type = "PlanVelocityOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    run(parse(options)?)
}
