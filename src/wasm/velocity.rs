//! `planVelocity`: minimum-time velocity planning (jerk-only MTVP, exact bounded optimum, or the
//! thesis' LP teaching mode).

use super::{js_error, parse, Obj};
use crate::error::{check, Error};
use crate::velocity::jerk_only::{self, JerkPlan};
use crate::velocity::lp::LpReport;
use crate::velocity::{self, case_name, case_sign, Method, Problem, Segment, VelocityRequest};
use js_sys::Array;
use serde::Deserialize;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** One constant-jerk piece. */
export interface VelocitySegment { duration: number; jerk: number; }
/** One extremal examined by the jerk-only MTVP (spec §2.5), in thesis order. */
export interface JerkCandidateRow {
  /** "PJDS" | "NJDS" (single bang) | "PJS" | "NJS" (root of the + / − quartic). */
  case: string;
  /** Sign of the first jerk: +1 or −1. */
  sign: number;
  /** The root (or single-bang duration), s. */
  tf: number;
  /** Switch times (s); null when undefined (spurious root). */
  t1: number | null; t2: number | null;
  /** Denominator D = uM·tf − (af − a0) of the t2 formula (0 at the spurious root, E6). */
  d: number;
  /** Reaches the target with ordered switch times. */
  valid: boolean;
  /** Normalised end-state residual after exact propagation (Infinity when not simulated). */
  residual: number;
  /** Why it was rejected ("" when valid). */
  note: string;
  /** Its pieces (empty when not constructible). */
  segments: VelocitySegment[];
}
/** The jerk-only MTVP with its teaching table: the problem without aMax / vMax. For a
 *  jerk-only request this is the solution; otherwise it is a lower bound on tf. */
export interface JerkOnlyReport {
  tf: number;
  /** Signed jerk of the first piece (±jMax). */
  uM: number;
  t1: number; t2: number;
  case: string;
  candidates: JerkCandidateRow[];
  /** Index of the global minimum in `candidates`. */
  best: number;
  /** Index of the thesis' first hit (first valid in thesis order); differs from `best` in the
   *  E5 counter-examples. */
  firstHit: number;
  /** Near single-bang data: tf is very sensitive to the inputs (spec N2). */
  illConditioned: boolean;
  /** The two quartics whose positive roots are the PJS / NJS candidates (spec §2.3), in
   *  normalised time τ = tf / timeScale: ascending coefficients of 96·Q₊(τ) and 96·Q₋(τ). */
  quartic: { timeScale: number; plus: Float64Array; minus: Float64Array };
}
/** One LP of the teaching mode's search. */
export interface LpCallRow {
  /** Horizon N·Ts tried (s). */
  tf: number; steps: number; ts: number;
  /** Clarabel's status ("Solved", "PrimalInfeasible", …). */
  status: string;
  iterations: number;
  /** Optimal terminal slack ε (normalised; NaN when not solved). Feasible iff ≈ 0. */
  epsilon: number;
  feasible: boolean;
}
/** The LP teaching mode's report. */
export interface LpReportResult {
  ts: number; steps: number;
  /** The jerk-only optimum: no discrete solution is shorter. */
  lowerBound: number;
  calls: LpCallRow[];
  /** Prop. 2 (sufficient conditions for existence). */
  prop2: { holds: boolean; failed: string[]; sref: number };
  terminalError: number;
  /** Largest velocity excursion beyond the bounds between samples (m/s). */
  interSampleOvershoot: number;
}
/** Result of {@link planVelocity}. */
export interface VelocityPlanResult {
  /** Minimum time (s). */
  tf: number;
  method: "exact" | "lp";
  /** The winning profile: jerk-only case ("PJS", …), bounded family ("cruise at vMax", …) or "LP". */
  family: string;
  /** Constant-jerk pieces; for "lp" the N sampling steps. */
  segments: VelocitySegment[];
  /** Samples (see `samples`); `t` is non-decreasing, from exactly 0 to exactly `tf`, and the last
   *  sample is the end state: (distance, vf, af) to within 1e-7 of max(1, distance, tf, |v0|, |vf|). */
  t: Float64Array; s: Float64Array; v: Float64Array; a: Float64Array; j: Float64Array;
  /** Times of the boundaries between pieces inside (0, tf) (exact only; empty for "lp"). */
  switches: Float64Array;
  /** MTVP switch times (jerk-only exact requests; null otherwise). */
  t1: number | null; t2: number | null;
  /** The jerk-only MTVP and its candidate table (with `teaching: true`, else null). */
  jerkOnly: JerkOnlyReport | null;
  /** The LP report ("lp" only, else null). */
  lp: LpReportResult | null;
  /** Remarks: the vehicle reverses, ill-conditioned data, Prop. 2 not satisfied, … */
  warnings: string[];
}
"#;

/// Options of {@link planVelocity}. Units: m, s, m/s, m/s², m/s³. The motion goes from
/// (s, v, a) = (0, v0, a0) to (distance, vf, af) with |jerk| ≤ jMax, and optionally |a| ≤ aMax
/// and vMin ≤ v ≤ vMax. Omitting aMax and vMax gives the jerk-only problem (v may go negative).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "PlanVelocityOptions")]
struct Options {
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
    #[serde(default)]
    #[tsify(optional)]
    a_max: Option<f64>,
    /// Velocity bound, > 0 (optional; needs aMax).
    #[serde(default)]
    #[tsify(optional)]
    v_max: Option<f64>,
    /// Velocity floor (default −vMax; 0 forbids reversing; needs vMax).
    #[serde(default)]
    #[tsify(optional)]
    v_min: Option<f64>,
    /// "exact" (default): the continuous-time optimum. "lp": the thesis' discretised LP.
    #[serde(default)]
    #[tsify(optional, type = "\"exact\" | \"lp\"")]
    method: Option<String>,
    /// LP only: fixed sampling time Ts (s); the number of steps is searched (thesis mode).
    #[serde(default)]
    #[tsify(optional)]
    ts: Option<f64>,
    /// LP only: fixed number of steps N (2 … 2000, default 100); tf is bisected. Not with ts.
    /// The search has a work budget (6000 steps over all its LPs, about 2 s in a browser): a
    /// large N may stop before the bisection converges (warning) or fail with an error saying so.
    #[serde(default)]
    #[tsify(optional)]
    steps: Option<usize>,
    /// About this many samples uniform in time (2 … 1e6, default 500); every switch time is
    /// added twice (left and right limit) so that the jerk plots as a staircase.
    #[serde(default)]
    #[tsify(optional)]
    samples: Option<usize>,
    /// Also return the teaching table `jerkOnly` (every jerk-only candidate with its note, the
    /// quartics); default false (it costs more than the plan itself).
    #[serde(default)]
    #[tsify(optional)]
    teaching: bool,
}

fn segments(key: &str, segs: &[Segment]) -> (String, JsValue) {
    let arr: Array = segs.iter().map(|g| Obj::new().num("duration", g.duration).num("jerk", g.jerk).build()).collect();
    (key.to_string(), arr.into())
}

fn jerk_report(jp: &JerkPlan, p: &Problem) -> Obj {
    let rows: Array = jp
        .candidates
        .iter()
        .map(|c| {
            let (k, segs) = segments("segments", &c.segments);
            Obj::new()
                .str("case", case_name(c.case))
                .num("sign", case_sign(c.case))
                .num("tf", c.tf)
                .num("t1", c.t1)
                .num("t2", c.t2)
                .num("d", JerkPlan::denominator(c, p.j_max, p.a0, p.af))
                .bool("valid", c.valid)
                .num("residual", c.residual)
                .str("note", &c.note)
                .set(&k, &segs)
                .build()
        })
        .collect();
    let idx = |i: Option<usize>| i.map_or(-1.0, |i| i as f64);
    Obj::new()
        .num("tf", jp.tf)
        .num("uM", jp.u_m)
        .num("t1", jp.t1)
        .num("t2", jp.t2)
        .str("case", case_name(jp.case))
        .set("candidates", &rows.into())
        .num("best", idx(jp.best_index()))
        .num("firstHit", idx(jp.first_hit_index()))
        .bool("illConditioned", jp.ill_conditioned())
        .obj("quartic", {
            let n = p.normalized();
            Obj::new()
                .num("timeScale", p.time_scale())
                .f64s("plus", &jerk_only::quartic(&n, 1.0))
                .f64s("minus", &jerk_only::quartic(&n, -1.0))
        })
}

fn lp_report(r: &LpReport) -> Obj {
    let calls: Array = r
        .calls
        .iter()
        .map(|c| {
            Obj::new()
                .num("tf", c.tf)
                .num("steps", c.steps as f64)
                .num("ts", c.ts)
                .str("status", &c.status)
                .num("iterations", c.iterations as f64)
                .num("epsilon", c.epsilon)
                .bool("feasible", c.feasible)
                .build()
        })
        .collect();
    Obj::new()
        .num("ts", r.ts)
        .num("steps", r.steps as f64)
        .num("lowerBound", r.lower_bound)
        .set("calls", &calls.into())
        .obj("prop2", Obj::new().bool("holds", r.prop2.holds).strs("failed", &r.prop2.failed).num("sref", r.prop2.sref))
        .num("terminalError", r.terminal_error)
        .num("interSampleOvershoot", r.inter_sample_overshoot)
}

fn request(o: &Options) -> Result<VelocityRequest, Error> {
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
    Ok(VelocityRequest {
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
    })
}

/// The core work of one call (plan and sample), without the conversions: for `benchCore`.
pub(super) fn core(options: JsValue) -> Result<impl FnMut() -> Result<(), Error>, JsValue> {
    let o: Options = parse(options)?;
    let req = request(&o)?;
    let samples = check::count("samples", o.samples.unwrap_or(500), 2, 1_000_000)?;
    Ok(move || {
        let plan = velocity::plan(&req)?;
        std::hint::black_box(plan.profile.sample_with_knots(samples));
        Ok(())
    })
}

fn run(o: Options) -> Result<JsValue, Error> {
    let req = request(&o)?;
    let samples = check::count("samples", o.samples.unwrap_or(500), 2, 1_000_000)?;
    let p = Problem::from_request(&req)?;
    let plan = velocity::plan(&req)?;
    // The teaching table (every jerk-only candidate with its note, the quartics) only on request.
    let jp = if o.teaching {
        Some(match &plan.jerk_only {
            Some(jp) => jp.clone(),
            None => jerk_only::solve_problem(&p)?,
        })
    } else {
        None
    };
    let smp = plan.profile.sample_with_knots(samples);
    let mut warnings = Vec::new();
    let vmin = smp.v.iter().cloned().fold(f64::INFINITY, f64::min);
    if p.is_jerk_only() && vmin < -1e-9 * (1.0 + p.v0.abs() + p.vf.abs()) {
        warnings.push(format!("the velocity goes negative (down to {vmin:.4} m/s): the vehicle reverses"));
    }
    if p.is_jerk_only() && plan.jerk_only.as_ref().is_some_and(|j| j.ill_conditioned()) {
        warnings.push("ill-conditioned: the data are close to a single-bang profile, so tf is very sensitive to them (spec N2)".to_string());
    }
    let (is_lp, switches) = match plan.method {
        Method::Lp => (true, Vec::new()),
        Method::Exact => (false, plan.profile.switch_times()),
    };
    let (t1, t2) = match (&plan.jerk_only, plan.method) {
        (Some(j), Method::Exact) => (JsValue::from_f64(j.t1), JsValue::from_f64(j.t2)),
        _ => (JsValue::NULL, JsValue::NULL),
    };
    if let Some(r) = &plan.lp {
        warnings.extend(r.warnings.iter().cloned());
    }
    let (k, segs) = segments("segments", &plan.segments);
    let out = Obj::new()
        .num("tf", plan.tf)
        .str("method", if is_lp { "lp" } else { "exact" })
        .str("family", &plan.family)
        .set(&k, &segs)
        .f64s("t", &smp.t)
        .f64s("s", &smp.s)
        .f64s("v", &smp.v)
        .f64s("a", &smp.a)
        .f64s("j", &smp.j)
        .f64s("switches", &switches)
        .val("t1", &t1)
        .val("t2", &t2)
        .val("jerkOnly", &jp.map_or(JsValue::NULL, |jp| jerk_report(&jp, &p).build()));
    let out = match &plan.lp {
        Some(r) => out.obj("lp", lp_report(r)),
        None => out.set("lp", &JsValue::NULL),
    };
    Ok(out.strs("warnings", &warnings).build())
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
    let o: Options = parse(options)?;
    run(o).map_err(|e| js_error(&e))
}
