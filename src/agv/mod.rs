//! Time-optimal dynamic path inversion (TOPI) of an AGV (thesis Ch. 3; spec
//! `ch1_ch3_velocity_and_inversion.md` §4).
//!
//! Given the extended states `A` (t = 0) and `B` (t = tf) — pose, front-wheel speed and
//! acceleration, steering angle and rate — the wheelbase and the bounds `0 ≤ v ≤ vMax`,
//! `|v̇| ≤ aMax`, `|v̈| ≤ jMax`:
//!
//! 1. the steering data become curvature data, `κ = tan δ / l`, `κ′ = δ̇ / (l v cos³ δ)`
//!    ([`model`]);
//! 2. the rear-axle path Γ is the G³ η³-spline through them ([`crate::eta`]);
//! 3. the front wheel's path Γf = Γ + l τ and its length sf ([`forward`]);
//! 4. the minimum-time speed profile of the front wheel along Γf ([`crate::velocity::plan_exact`],
//!    exact solver, `vMin = 0`);
//! 5. the steering at every time, `δ(t) = atan(l κ(u(t)))` and `δ̇(t) = l v cos³ δ κ′`, with
//!    `u(t)` from `S_f(u) = s(t)`, plus the rear speed `v cos δ` and the pose `(p(u), arg p′(u))`;
//! 6. the result is verified ([`Plan::verify`]: end poses and speeds, 0 ≤ v ≤ vMax)
//!    before it is returned; a failure is a `numerical` error, never a wrong trajectory. The
//!    speed plan reaches sf only to the solver's tolerance (1e-10 relative), which on a path of
//!    10⁸ m swinging fast at its end was a visible heading error; s(t) is therefore mapped onto
//!    [0, sf] exactly (a factor 1 ± 1e-8 at most), so the last sample is the end state.
//!
//! The thesis example (§4.5) is [`Request::thesis_example`]: sf = 19.1175 m,
//! tf = 10.650285 s (continuous optimum; the thesis' 10.64 s is below this bound, erratum E11),
//! δ ∈ [−0.2053, 0.2053] rad.
//!
//! ```
//! use kinolab::agv::{self, Request};
//! let inv = agv::plan(&Request::thesis_example()).unwrap();
//! assert!((inv.forward_length() - 19.117523).abs() < 1e-5);
//! assert!((inv.tf() - 10.650285).abs() < 1e-5);
//! let mid = inv.state_at(5.0);
//! assert!(mid.delta.abs() < 0.21);
//! ```

// `!(x <= limit)` is deliberate in the checks: it is also true when x is NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod forward;
pub mod model;

use crate::error::check::{self, show};
use crate::error::{Error, Result};
use crate::eta::{EndpointData, EtaSamples, EtaSpline};
use crate::geometry::{unit, wrap_angle, DVec2, Pose};
use crate::profile::SpeedProfile;
use crate::trajectory::{Trajectory, TrajectoryPoint};
use crate::velocity::{self, Kin, INPUT_LIMIT};
use forward::ForwardPath;
use std::f64::consts::FRAC_PI_2;

/// The extended state of the AGV at one end: pose of the rear-axle midpoint, front-wheel speed
/// `v` (m/s) and acceleration `a` (m/s²), steering angle `delta` (rad) and its rate (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AgvState {
    /// Rear-axle midpoint x (m).
    pub x: f64,
    /// Rear-axle midpoint y (m).
    pub y: f64,
    /// Heading θ (rad), counter-clockwise from +x.
    pub theta: f64,
    /// Front-wheel speed v (m/s), in [0, vMax].
    pub v: f64,
    /// Front-wheel acceleration v̇ (m/s²).
    pub a: f64,
    /// Steering angle δ (rad), positive to the left (κ = tan δ / l); |δ| < π/2.
    pub delta: f64,
    /// Steering rate δ̇ (rad/s).
    pub delta_rate: f64,
}

impl AgvState {
    /// An end state from pose (m, rad), v (m/s), a (m/s²), δ (rad) and δ̇ (rad/s).
    pub const fn new(x: f64, y: f64, theta: f64, v: f64, a: f64, delta: f64, delta_rate: f64) -> Self {
        Self { x, y, theta, v, a, delta, delta_rate }
    }
    /// The rear-axle pose `(x, y, θ)`.
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// A path-inversion request.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The state at t = 0.
    pub start: AgvState,
    /// The state at t = tf.
    pub end: AgvState,
    /// Distance l from the rear axle to the steered, driven front wheel (m), > 0.
    pub wheelbase: f64,
    /// Bounds on the front-wheel motion: `0 ≤ v ≤ v_max`, `|a| ≤ a_max`, `|j| ≤ j_max`.
    pub v_max: f64,
    /// aMax (m/s²), > 0.
    pub a_max: f64,
    /// jMax (m/s³), > 0.
    pub j_max: f64,
    /// η of the rear η³-spline: `[η1, η2]` (the simplified spline, η3 … η6 = 0) or `[η1 … η6]`.
    pub eta: Vec<f64>,
    /// dκ/ds of Γ at the start and at the end, used only at an end where `v = 0`: there
    /// κ′ = δ̇/(l v cos³δ) is 0/0, so it is a free design parameter of the path (spec §4.1, §4.4
    /// step 1; default 0). Where `v > 0` it is fixed by δ̇ and this value is ignored.
    pub rest_dkappa: [f64; 2],
}

impl Request {
    /// The example of thesis §3.2.3 (spec §4.5): l = 1.1 m, vM = 3, aM = 1, jM = 0.5,
    /// A = (0, 0, 0; v 1, a −1; δ 0, δ̇ 0), B = (16, 8, 0; v 3, a 0; δ 0, δ̇ 0), η = (d, d) with
    /// d = ‖(16, 8)‖.
    pub fn thesis_example() -> Self {
        let d = 320f64.sqrt();
        Self {
            start: AgvState::new(0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0),
            end: AgvState::new(16.0, 8.0, 0.0, 3.0, 0.0, 0.0, 0.0),
            wheelbase: 1.1,
            v_max: 3.0,
            a_max: 1.0,
            j_max: 0.5,
            eta: vec![d, d],
            rest_dkappa: [0.0, 0.0],
        }
    }

    /// The heuristic η = (d, d) with d the distance between the two positions (at least 1e-3 m).
    pub fn chord_eta(start: &AgvState, end: &AgvState) -> Vec<f64> {
        let d = (end.x - start.x).hypot(end.y - start.y).max(1e-3);
        vec![d, d]
    }
}

/// Which end, for messages.
fn validate_state(which: &str, s: &AgvState, v_max: f64, a_max: f64) -> Result<()> {
    for (name, v) in [
        ("x", s.x),
        ("y", s.y),
        ("theta", s.theta),
        ("v", s.v),
        ("a", s.a),
        ("delta", s.delta),
        ("deltaRate", s.delta_rate),
    ] {
        check::named(|| format!("{which}.{name}"), |n| check::bounded(n, v, INPUT_LIMIT))?;
    }
    if s.delta.abs() >= FRAC_PI_2 {
        return Err(Error::invalid(format!(
            "{which}.delta must lie strictly between -π/2 and π/2 (got {}): at ±π/2 the front wheel is across the body and the curvature is infinite",
            show(s.delta)
        )));
    }
    if s.v < 0.0 || s.v > v_max {
        return Err(Error::invalid(format!("{which}.v must be in [0, vMax] = [0, {}] (got {}): the AGV does not reverse", show(v_max), show(s.v))));
    }
    if s.a.abs() > a_max {
        return Err(Error::invalid(format!("|{which}.a| must be <= aMax = {} (got {})", show(a_max), show(s.a))));
    }
    if s.v == 0.0 && s.delta_rate != 0.0 {
        return Err(Error::invalid(format!(
            "{which}: a steering rate (deltaRate = {}) at standstill (v = 0) cannot be followed: κ′ = δ̇/(l v cos³δ) would be infinite; set deltaRate to 0 or give a speed > 0",
            show(s.delta_rate)
        )));
    }
    Ok(())
}

/// The curvature data of the rear path at one end (§4.4 step 1); `rest_dkappa` is dκ/ds where
/// `v = 0` (free there).
fn endpoint(s: &AgvState, l: f64, rest_dkappa: f64) -> EndpointData {
    let dkappa = if s.v == 0.0 { rest_dkappa } else { model::dcurvature_of_steering_rate(s.delta, s.delta_rate, s.v, l) };
    EndpointData::new(s.x, s.y, s.theta, model::curvature_of_steering(s.delta, l), dkappa, 0.0)
}

/// Solves the path inversion; see the module documentation.
pub fn plan(req: &Request) -> Result<Plan> {
    let l = check::positive("wheelbase", req.wheelbase)?;
    check::bounded("wheelbase", l, INPUT_LIMIT)?;
    for (name, v) in [("vMax", req.v_max), ("aMax", req.a_max), ("jMax", req.j_max)] {
        check::positive(name, v)?;
        check::bounded(name, v, INPUT_LIMIT)?;
    }
    validate_state("start", &req.start, req.v_max, req.a_max)?;
    validate_state("end", &req.end, req.v_max, req.a_max)?;
    if req.eta.len() != 2 && req.eta.len() != 6 {
        return Err(Error::invalid(format!("eta takes 2 values [η1, η2] or 6 values [η1 … η6] (got {})", req.eta.len())));
    }

    check::bounded("restDkappa[0]", req.rest_dkappa[0], INPUT_LIMIT)?;
    check::bounded("restDkappa[1]", req.rest_dkappa[1], INPUT_LIMIT)?;
    let rear = EtaSpline::eta3(endpoint(&req.start, l, req.rest_dkappa[0]), endpoint(&req.end, l, req.rest_dkappa[1]), &req.eta)?;
    if !rear.is_regular() {
        return Err(Error::invalid(
            "the rear path is not regular: its parametric speed nearly vanishes (a cusp or loop), so the steering would jump; change η or the end poses",
        ));
    }
    let forward = ForwardPath::new(&rear, l);
    let sf = forward.length();
    if !sf.is_finite() || !forward.converged() {
        return Err(Error::numerical("the length of the forward path could not be computed accurately"));
    }

    if !(sf <= INPUT_LIMIT) {
        return Err(Error::invalid(format!(
            "the forward path is too long (sf = {} m, the limit is {INPUT_LIMIT:e} m): the steering data (delta, deltaRate) or eta make the rear path loop; reduce them",
            show(sf)
        )));
    }

    let vreq = velocity::Request::bounded(sf, req.start.v, req.start.a, req.end.v, req.end.a, req.j_max, req.a_max, req.v_max, 0.0);
    let plan = velocity::plan_exact(&vreq).map_err(|e| speed_error(&e, sf))?;
    // The plan ends at s(tf) = sf to the velocity solver's tolerance; the samples map s(t) onto
    // [0, sf] exactly (a factor 1 ± 1e-9), so that the last sample is the end pose at u = 1.
    let s_end = plan.profile.state_at(plan.tf).s;
    if !(s_end > 0.0 && (s_end - sf).abs() <= END_TOL * sf) {
        return Err(Error::numerical(format!(
            "the speed profile ends at s = {} m, not at the forward length sf = {} m",
            show(s_end),
            show(sf)
        )));
    }
    let inv = Plan { request: req.clone(), rear, forward, plan, s_scale: sf / s_end };
    inv.verify()?;
    Ok(inv)
}

/// Relative tolerance of the end of the speed profile (its distance) against sf.
const END_TOL: f64 = 1e-8;
/// Tolerances of [`Plan::verify`]: the end poses (position relative to the size of the
/// problem, heading in rad) and speeds (relative to vMax).
pub const POSITION_TOL: f64 = 1e-9;
/// Tolerance on the end headings (rad).
pub const HEADING_TOL: f64 = 1e-8;
/// Tolerance on the end speeds, relative to vMax.
pub const SPEED_TOL: f64 = 1e-6;

/// An error of the speed planner, in the words of this problem: its `distance` is the forward
/// length sf, its `v0`, `a0`, `vf`, `af` are `start.v`, `start.a`, `end.v`, `end.a`. At most
/// 300 characters.
fn speed_error(e: &Error, sf: f64) -> Error {
    let mut words = String::new();
    let msg = e.message();
    let mut rest = msg;
    while let Some(c) = rest.chars().next() {
        let word_len = rest.find(|ch: char| !(ch.is_alphanumeric() || ch == '_')).unwrap_or(rest.len());
        if word_len == 0 {
            words.push(c);
            rest = &rest[c.len_utf8()..];
            continue;
        }
        let word = &rest[..word_len];
        words.push_str(match word {
            "distance" => "the forward length sf",
            "v0" => "start.v",
            "a0" => "start.a",
            "vf" => "end.v",
            "af" => "end.a",
            w => w,
        });
        rest = &rest[word_len..];
    }
    let len = if (1e-3..1e6).contains(&sf) { format!("{sf:.4}") } else { show(sf) };
    let head = format!("no speed profile along the forward path (length sf = {len} m): ");
    let room = 299usize.saturating_sub(head.chars().count());
    let mut body: String = words.chars().take(room).collect();
    if words.chars().count() > room {
        body.pop();
        body.push('…');
    }
    Error::new(e.kind(), head + &body)
}

/// Everything at one instant of the inverted trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AgvSample {
    /// Time (s).
    pub t: f64,
    /// Distance travelled by the front wheel, along Γf (m).
    pub s: f64,
    /// Front-wheel speed, acceleration and jerk.
    pub v: f64,
    /// Front-wheel acceleration (m/s²).
    pub a: f64,
    /// Front-wheel jerk (m/s³).
    pub j: f64,
    /// The curve parameter of Γ and Γf.
    pub u: f64,
    /// Rear-axle pose (heading continuous from the start heading).
    pub x: f64,
    /// Rear-axle y (m).
    pub y: f64,
    /// Rear-axle heading (rad).
    pub theta: f64,
    /// Curvature of Γ and its rear-arc-length derivative.
    pub kappa: f64,
    /// dκ/ds along Γ (1/m²).
    pub dkappa: f64,
    /// Steering angle and rate.
    pub delta: f64,
    /// Steering rate δ̇ (rad/s).
    pub delta_rate: f64,
    /// Rear-axle speed `v cos δ`.
    pub v_rear: f64,
}

/// Time samples of the inverted trajectory: the rear axle's [`Trajectory`] (its `v` is the
/// rear-axle speed `v cos δ`) and, per sample, the front wheel's motion and the steering.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AgvSamples {
    /// The rear-axle midpoint in time, from 0 to tf: pose (heading continuous) and speed
    /// `v cos δ` (m/s).
    pub trajectory: Trajectory,
    /// Front-wheel distances along Γf (m).
    pub s: Vec<f64>,
    /// Front-wheel speeds (m/s).
    pub v: Vec<f64>,
    /// Front-wheel accelerations (m/s²).
    pub a: Vec<f64>,
    /// Front-wheel jerks (m/s³).
    pub j: Vec<f64>,
    /// Curve parameters u ∈ [0, 1] of Γ and Γf.
    pub u: Vec<f64>,
    /// Curvatures κ of Γ (1/m).
    pub kappa: Vec<f64>,
    /// Steering angles δ (rad).
    pub delta: Vec<f64>,
    /// Steering rates δ̇ (rad/s).
    pub delta_rate: Vec<f64>,
}

impl AgvSamples {
    fn push(&mut self, p: &AgvSample) {
        self.trajectory.push(TrajectoryPoint { t: p.t, x: p.x, y: p.y, theta: p.theta, v: p.v_rear });
        self.s.push(p.s);
        self.v.push(p.v);
        self.a.push(p.a);
        self.j.push(p.j);
        self.u.push(p.u);
        self.kappa.push(p.kappa);
        self.delta.push(p.delta);
        self.delta_rate.push(p.delta_rate);
    }
}

/// Samples of Γf uniform in its own arc length.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ForwardSamples {
    /// Arc lengths along Γf (m).
    pub s: Vec<f64>,
    /// Front-wheel x (m).
    pub x: Vec<f64>,
    /// Front-wheel y (m).
    pub y: Vec<f64>,
    /// Heading of Γf (continuous): rear heading + δ.
    pub theta: Vec<f64>,
    /// Curve parameters u ∈ [0, 1] (shared with Γ).
    pub u: Vec<f64>,
}

/// An extreme value of the steering angle and when it happens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringExtreme {
    /// The extreme steering angle δ (rad).
    pub delta: f64,
    /// Curve parameter and time of the extreme.
    pub u: f64,
    /// Time of the extreme (s).
    pub t: f64,
}

/// Result of an open-loop simulation of (3.1) with the computed inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenLoop {
    /// Simulated rear-axle poses at `steps + 1` uniform times from 0 to tf.
    pub poses: Vec<Pose>,
    /// Distance between the simulated and the requested final position (m).
    pub final_position_error: f64,
    /// Heading error at the end (rad, wrapped).
    pub final_heading_error: f64,
    /// Largest distance between the simulated pose and the planned pose at the same time (m).
    pub max_deviation: f64,
}

/// Largest accepted number of samples in one call.
pub const MAX_SAMPLES: usize = 100_000;

/// The result of [`plan`]: rear path, forward path, speed plan; sample it with
/// [`Plan::state_at`] and [`Plan::sample`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    request: Request,
    rear: EtaSpline,
    forward: ForwardPath,
    plan: velocity::Plan,
    /// sf / s(tf): maps the plan's distance onto [0, sf] (1 to the solver's tolerance).
    s_scale: f64,
}

impl Plan {
    /// The checks every returned inversion passes: the trajectory starts and ends at the
    /// requested poses (position to [`POSITION_TOL`] times the size of the problem, heading to
    /// [`HEADING_TOL`] rad) and speeds (to [`SPEED_TOL`]·vMax), with 0 ≤ v ≤ vMax on the
    /// speed plan's pieces. A failure is a `numerical` error.
    pub fn verify(&self) -> Result<()> {
        let r = &self.request;
        let scale = [r.start.x, r.start.y, r.end.x, r.end.y, self.forward_length(), 1.0]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let v_tol = SPEED_TOL * r.v_max.max(1e-300);
        for (which, t, want) in [("start", 0.0, &r.start), ("end", self.tf(), &r.end)] {
            let p = self.state_at(t);
            let perr = (p.x - want.x).hypot(p.y - want.y);
            let herr = wrap_angle(p.theta - want.theta).abs();
            let verr = (p.v - want.v).abs();
            if !(perr <= POSITION_TOL * scale) {
                return Err(Error::numerical(format!("the trajectory misses the {which} position by {} m", show(perr))));
            }
            if !(herr <= HEADING_TOL) {
                return Err(Error::numerical(format!(
                    "the trajectory misses the {which} heading by {} rad (the steering data are too extreme for this path)",
                    show(herr)
                )));
            }
            if !(verr <= v_tol) {
                return Err(Error::numerical(format!("the speed profile misses the {which} speed by {} m/s", show(verr))));
            }
        }
        let mut k: Kin = self.plan.profile.start();
        for g in self.plan.profile.segments() {
            let end = k.step(g.duration, g.jerk);
            // v is extreme at the piece's ends or where a + j τ = 0.
            let tau = if g.jerk != 0.0 { -k.a / g.jerk } else { -1.0 };
            let mid = if tau > 0.0 && tau < g.duration { k.step(tau, g.jerk).v } else { end.v };
            for v in [end.v, mid] {
                if !(v >= -v_tol && v <= r.v_max + v_tol) {
                    return Err(Error::numerical(format!("the speed profile leaves [0, vMax] (v = {} m/s)", show(v))));
                }
            }
            k = end;
        }
        Ok(())
    }

    /// The request as given.
    pub fn request(&self) -> &Request {
        &self.request
    }
    /// The rear-axle path Γ.
    pub fn rear(&self) -> &EtaSpline {
        &self.rear
    }
    /// The front-wheel path Γf.
    pub fn forward(&self) -> &ForwardPath {
        &self.forward
    }
    /// The front-wheel speed plan along Γf.
    pub fn plan(&self) -> &velocity::Plan {
        &self.plan
    }
    /// Minimum time (s).
    pub fn tf(&self) -> f64 {
        self.plan.tf
    }
    /// Length sf of Γf (m).
    pub fn forward_length(&self) -> f64 {
        self.forward.length()
    }
    /// Length of Γ (m).
    pub fn rear_length(&self) -> f64 {
        use crate::path::Path;
        self.rear.length()
    }
    /// The wheelbase l (m) of the request.
    pub fn wheelbase(&self) -> f64 {
        self.request.wheelbase
    }

    /// The state at time `t` (clamped to [0, tf]).
    pub fn state_at(&self, t: f64) -> AgvSample {
        let mut hint = 0;
        self.state_hint(t, &mut hint)
    }

    fn state_hint(&self, t: f64, hint: &mut usize) -> AgvSample {
        let l = self.request.wheelbase;
        let m = self.plan.state_at(t);
        let sf = self.forward_length();
        let s = if m.t >= self.tf() { sf } else { (m.s * self.s_scale).clamp(0.0, sf) };
        let (u, k) = self.forward.u_at(s, *hint);
        *hint = k;
        let p = self.rear.at_u(u);
        let delta = model::steering_of_curvature(p.kappa, l);
        AgvSample {
            t: m.t,
            s,
            v: m.v,
            a: m.a,
            j: m.j,
            u,
            x: p.x,
            y: p.y,
            theta: p.theta,
            kappa: p.kappa,
            dkappa: p.dkappa,
            delta,
            delta_rate: model::steering_rate(delta, p.dkappa, m.v, l),
            v_rear: m.v * delta.cos(),
        }
    }

    /// `n` samples (2 ≤ n ≤ 10⁵) uniform in time from 0 to tf; the heading is made continuous.
    pub fn sample(&self, n: usize) -> Result<AgvSamples> {
        check::count("samples", n, 2, MAX_SAMPLES)?;
        let tf = self.tf();
        let mut out = AgvSamples::default();
        let mut hint = 0;
        let mut prev = self.request.start.theta;
        for i in 0..n {
            let t = if i + 1 == n { tf } else { tf * i as f64 / (n - 1) as f64 };
            let mut p = self.state_hint(t, &mut hint);
            p.theta = prev + wrap_angle(p.theta - prev);
            prev = p.theta;
            out.push(&p);
        }
        out.trajectory.check("the AGV's rear axle", std::f64::consts::PI)?;
        Ok(out)
    }

    /// `n` samples of Γ uniform in its arc length (see [`EtaSpline::sample`]).
    pub fn rear_samples(&self, n: usize) -> Result<EtaSamples> {
        check::count("pathSamples", n, 2, MAX_SAMPLES)?;
        self.rear.sample(n)
    }

    /// `n` samples of Γf uniform in its arc length.
    pub fn forward_samples(&self, n: usize) -> Result<ForwardSamples> {
        check::count("pathSamples", n, 2, MAX_SAMPLES)?;
        let sf = self.forward_length();
        let mut out = ForwardSamples::default();
        let mut hint = 0;
        let mut prev = self.request.start.theta;
        for i in 0..n {
            let s = if i + 1 == n { sf } else { sf * i as f64 / (n - 1) as f64 };
            let (u, k) = self.forward.u_at(s, hint);
            hint = k;
            let (p, th) = self.forward.point(&self.rear, u);
            let th = prev + wrap_angle(th - prev);
            prev = th;
            out.s.push(s);
            out.x.push(p.x);
            out.y.push(p.y);
            out.theta.push(th);
            out.u.push(u);
        }
        Ok(out)
    }

    /// The front-wheel position at time `t`.
    pub fn front_position(&self, t: f64) -> DVec2 {
        let p = self.state_at(t);
        DVec2::new(p.x, p.y) + self.request.wheelbase * unit(p.theta)
    }

    /// The smallest and the largest steering angle along the path, `(min, max)`. δ depends on
    /// the path only (δ = atan(l κ(u))), so they are found on κ(u): a grid of 512 panels, then
    /// golden-section refinement; the time comes from inverting s(t).
    pub fn steering_extremes(&self) -> (SteeringExtreme, SteeringExtreme) {
        let kappa = |u: f64| self.rear.at_u(u).kappa;
        let n = 512;
        let (mut imin, mut imax) = (0, 0);
        let (mut kmin, mut kmax) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..=n {
            let k = kappa(i as f64 / n as f64);
            if k < kmin {
                kmin = k;
                imin = i;
            }
            if k > kmax {
                kmax = k;
                imax = i;
            }
        }
        let refine = |i: usize, sign: f64| {
            let lo = (i.saturating_sub(1)) as f64 / n as f64;
            let hi = ((i + 1).min(n)) as f64 / n as f64;
            golden_max(|u| sign * kappa(u), lo, hi)
        };
        let umin = refine(imin, -1.0);
        let umax = refine(imax, 1.0);
        let make = |u: f64| SteeringExtreme {
            delta: model::steering_of_curvature(kappa(u), self.request.wheelbase),
            u,
            t: self.time_of_distance(self.forward.s_at(u)),
        };
        (make(umin), make(umax))
    }

    /// The first time at which the front wheel has covered `s` (bisection on s(t), which is
    /// non-decreasing because v ≥ 0).
    pub fn time_of_distance(&self, s: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, self.tf());
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.plan.state_at(mid).s * self.s_scale < s {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-13 * (1.0 + self.tf()) {
                break;
            }
        }
        0.5 * (lo + hi)
    }

    /// Remarks for a person: where the AGV comes to a stop (v = 0), and a steering angle close
    /// to ±π/2 (see [`remarks`], which takes what a caller has already computed).
    pub fn warnings(&self) -> Vec<String> {
        remarks(&self.stops(), self.steering_extremes())
    }

    /// Times strictly inside (0, tf) at which the planned speed touches 0 (the AGV stops; the
    /// steering stays defined since it is a function of arc length, and δ̇ = 0 there). The
    /// thesis example stops at t = 2 s (spec §4.4, "Subtlety").
    pub fn stops(&self) -> Vec<f64> {
        let prof = &self.plan.profile;
        let tf = self.tf();
        let tol = 1e-9 * self.request.v_max;
        let mut out: Vec<f64> = Vec::new();
        let mut k: Kin = prof.start();
        let mut t0 = 0.0;
        let push = |t: f64, out: &mut Vec<f64>| {
            if t > 1e-9 * tf && t < tf * (1.0 - 1e-9) && out.last().map_or(true, |&l| t - l > 1e-6 * tf) {
                out.push(t);
            }
        };
        for g in prof.segments() {
            let d = g.duration;
            // Interior stationary point of v on the piece: a + j τ = 0.
            if g.jerk != 0.0 {
                let tau = -k.a / g.jerk;
                if tau > 0.0 && tau < d && k.step(tau, g.jerk).v.abs() <= tol {
                    push(t0 + tau, &mut out);
                }
            }
            let end = k.step(d, g.jerk);
            if end.v.abs() <= tol {
                push(t0 + d, &mut out);
            }
            k = end;
            t0 += d;
        }
        out
    }

    /// Integrates the model (3.1) open loop with the computed v(t) and δ(t) (`steps` RK4 steps)
    /// and compares with the plan.
    pub fn open_loop(&self, steps: usize) -> Result<OpenLoop> {
        check::count("steps", steps, 1, 10_000_000)?;
        let l = self.request.wheelbase;
        let hint = std::cell::Cell::new(0usize);
        let inputs = |t: f64| {
            let mut h = hint.get();
            let p = self.state_hint(t, &mut h);
            hint.set(h);
            (p.v, p.delta)
        };
        let tf = self.tf();
        let poses = model::integrate(self.request.start.pose(), l, tf, steps, inputs);
        let mut max_dev: f64 = 0.0;
        let mut h = 0;
        for (i, q) in poses.iter().enumerate() {
            let p = self.state_hint(tf * i as f64 / steps as f64, &mut h);
            max_dev = max_dev.max((q.x - p.x).hypot(q.y - p.y));
        }
        let last = poses.last().copied().unwrap_or_default();
        let end = &self.request.end;
        Ok(OpenLoop {
            final_position_error: (last.x - end.x).hypot(last.y - end.y),
            final_heading_error: wrap_angle(last.theta - end.theta).abs(),
            max_deviation: max_dev,
            poses,
        })
    }
}

/// Maximiser of a unimodal `f` on [lo, hi] by golden-section search (to 1e-12 in u).
fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = hi - g * (hi - lo);
    let mut d = lo + g * (hi - lo);
    let (mut fc, mut fd) = (f(c), f(d));
    while hi - lo > 1e-12 {
        if fc > fd {
            hi = d;
            d = c;
            fd = fc;
            c = hi - g * (hi - lo);
            fc = f(c);
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + g * (hi - lo);
            fd = f(d);
        }
    }
    0.5 * (lo + hi)
}

/// The remarks of a plan from its [`Plan::stops`] and [`Plan::steering_extremes`]: where the AGV
/// comes to a stop (v = 0), and a steering angle above 1.2 rad (close to ±π/2: the path is very
/// tight for the wheelbase).
pub fn remarks(stops: &[f64], (dmin, dmax): (SteeringExtreme, SteeringExtreme)) -> Vec<String> {
    let mut out = Vec::new();
    if !stops.is_empty() {
        let ts: Vec<String> = stops.iter().map(|t| format!("{t:.3} s")).collect();
        out.push(format!(
            "the AGV comes to a stop at t = {} (v = 0): the steering stays defined there, since it depends on the distance travelled, and δ̇ = 0",
            ts.join(", ")
        ));
    }
    let big = dmin.delta.abs().max(dmax.delta.abs());
    if big > 1.2 {
        out.push(format!("the steering angle reaches {big:.3} rad, close to ±π/2: the path is very tight for this wheelbase"));
    }
    out
}
