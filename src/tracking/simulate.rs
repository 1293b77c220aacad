//! The simulation kernel (spec §5): fixed-step RK4 of the plant (and of Samson's observer),
//! inputs evaluated at the RK4 sub-step times (t, t + dt/2, t + dt), noise held within each
//! step, kicks applied and measurements taken at the step start, replanning at t = kT
//! (k ≥ 1; also k = 0 for Method B, and for Method A on request).
//!
//! Every guard of spec §9 is counted in [`Guards`]; a non-finite or diverging state stops the
//! run and is reported there (the samples end at the last finite step).

use super::bounds::{self, BoundInputs, Constants};
use super::convex::Convex;
use super::iterative::Iterative;
use super::model::{Input, Model};
use super::noise::Noise;
use super::reference::{Jet, Reference, SplineReference, MAX_COORD};
use super::samson::{self, Observer};
use super::{
    feedforward, Bounds, Guards, Method, ReferenceSpec, ReplanRecord, Request, Run, Samples, Stats, TrailerSamples,
    MAX_PLAN_POINTS, MAX_ROWS, MAX_SAMPLES, MAX_STEPS,
};
use crate::error::{check, Error, Result};
use crate::geometry::{wrap_angle, DVec2};
use crate::vehicle::one_trailer;

/// Jack-knife warning threshold on |θ0 − θ1| (spec §9: "|Δ| → π/2").
const JACKKNIFE: f64 = 1.4;
/// A state coordinate beyond this counts as divergence.
const DIVERGED: f64 = 1e7;
/// The speed guard ε as a fraction of the reference speed.
const MIN_SPEED_FRACTION: f64 = 0.01;

enum Controller {
    Convex(Convex),
    Iterative(Iterative),
    Samson { gains: [f64; 3], observer: Observer },
    Feedforward,
}

impl Controller {
    fn input(&self, model: &Model, t: f64, r: &Jet, plant: &[f64; 4], obs: &[f64; 3], eps: f64) -> Input {
        match self {
            Controller::Convex(c) => c.input(t, r),
            Controller::Iterative(c) => c.input(t, r),
            Controller::Samson { gains, observer } => {
                let pose = match observer {
                    Observer::Sampled => *obs,
                    Observer::Continuous => [plant[0], plant[1], plant[2]],
                };
                samson::law(&pose, r, *gains, eps)
            }
            Controller::Feedforward => feedforward::input(model, r, eps),
        }
    }
    fn plan_jet(&self, t: f64, r: &Jet) -> Option<Jet> {
        match self {
            Controller::Convex(c) => Some(c.plan_jet(t, r)),
            Controller::Iterative(c) => Some(c.plan_jet(t, r)),
            _ => None,
        }
    }
}

fn validate_noise(noise: &Noise) -> Result<()> {
    let amp = |a: &[f64; 4]| -> Result<()> {
        for (i, v) in a.iter().enumerate() {
            check::named(|| format!("noise.amplitude[{i}]"), |n| check::non_negative(n, *v))?;
            check::named(|| format!("noise.amplitude[{i}]"), |n| check::bounded(n, *v, 1e3))?;
        }
        Ok(())
    };
    match noise {
        Noise::None => Ok(()),
        Noise::Explicit { hold, values } => {
            check::positive("noise.hold", *hold)?;
            if values.len() > MAX_ROWS {
                return Err(Error::invalid(format!(
                    "noise.values has {} rows; at most {MAX_ROWS} are accepted",
                    values.len()
                )));
            }
            for (i, row) in values.iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    check::named(|| format!("noise.values[{i}][{c}]"), |n| check::bounded(n, *v, 1e3))?;
                }
            }
            Ok(())
        }
        Noise::Uniform { amplitude, hold, .. } | Noise::Sine { amplitude, hold, .. } | Noise::Adversarial { amplitude, hold } => {
            check::positive("noise.hold", *hold)?;
            amp(amplitude)
        }
        Noise::Const { amplitude } => amp(amplitude),
    }
}

fn build_reference(spec: &ReferenceSpec) -> Result<Reference> {
    match spec {
        ReferenceSpec::Spline { points, speed } => Ok(Reference::Spline(SplineReference::new(points, *speed)?)),
        ReferenceSpec::Circle { radius, speed, center } => {
            check::positive("reference.radius", *radius)?;
            check::bounded("reference.radius", *radius, MAX_COORD)?;
            check::positive("reference.speed", *speed)?;
            check::bounded("reference.speed", *speed, MAX_COORD)?;
            check::bounded("reference.center[0]", center[0], MAX_COORD)?;
            check::bounded("reference.center[1]", center[1], MAX_COORD)?;
            Ok(Reference::Circle { center: DVec2::new(center[0], center[1]), radius: *radius, speed: *speed })
        }
    }
}

struct Validated {
    steps: usize,
    per: usize,
    /// Points per replanned curve after the [`MAX_PLAN_POINTS`] cap (0: no curves).
    plan_points: usize,
    stride: usize,
    delay_half_steps: usize,
    smoothness: usize,
}

fn validate(req: &Request) -> Result<Validated> {
    check::positive("period", req.period)?;
    check::bounded("period", req.period, 1e4)?;
    check::positive("duration", req.duration)?;
    check::bounded("duration", req.duration, 1e6)?;
    check::positive("dt", req.dt)?;
    if req.dt > req.period {
        return Err(Error::invalid(format!("dt must be <= period (got dt = {}, period = {})", req.dt, req.period)));
    }
    let steps_f = (req.duration / req.dt).round();
    if steps_f > MAX_STEPS as f64 {
        return Err(Error::invalid(format!(
            "duration / dt = {steps_f} steps is more than the limit of {MAX_STEPS}; shorten the duration or enlarge dt"
        )));
    }
    let steps = (steps_f as usize).max(1);
    let per_f = (req.period / req.dt).round();
    if (per_f * req.dt - req.period).abs() > 1e-9 * req.period {
        return Err(Error::invalid(format!(
            "period must be a multiple of dt (got period = {}, dt = {})",
            req.period, req.dt
        )));
    }
    let per = (per_f as usize).max(1);
    for (i, g) in req.gains.iter().enumerate() {
        check::named(|| format!("gains[{i}]"), |n| check::positive(n, *g))?;
        check::named(|| format!("gains[{i}]"), |n| check::bounded(n, *g, 1e4))?;
    }
    for (o, name) in req.initial_offset.iter().zip(["initialOffset.x", "initialOffset.y", "initialOffset.theta"]) {
        check::bounded(name, *o, MAX_COORD)?;
    }
    if req.kicks.len() > 10_000 {
        return Err(Error::invalid(format!("kicks has {} entries; at most 10000 are accepted", req.kicks.len())));
    }
    for (i, k) in req.kicks.iter().enumerate() {
        check::named(|| format!("kicks[{i}].t"), |n| check::bounded(n, k.t, 1e6))?;
        check::named(|| format!("kicks[{i}].dx"), |n| check::bounded(n, k.dx, MAX_COORD))?;
        check::named(|| format!("kicks[{i}].dy"), |n| check::bounded(n, k.dy, MAX_COORD))?;
        check::named(|| format!("kicks[{i}].dtheta"), |n| check::bounded(n, k.dtheta, 1e3))?;
    }
    check::non_negative("delay", req.delay)?;
    if req.delay > 10.0 {
        return Err(Error::invalid(format!("delay must be <= 10 s (got {})", req.delay)));
    }
    let delay_half_steps = 2 * (req.delay / req.dt).round() as usize;
    validate_noise(&req.noise)?;
    let stride = match req.samples {
        Some(s) => {
            check::count("samples", s, 2, MAX_SAMPLES)?;
            steps.div_ceil(s - 1).max(1)
        }
        None => steps.div_ceil(4000).max(1),
    };
    check::count("planPoints", req.plan_points, 2, 256)?;
    let replans = steps / per + 1;
    let plan_points = match req.plan_points.min(MAX_PLAN_POINTS / replans) {
        p if p < 2 => 0,
        p => p,
    };
    let smoothness = match (req.model, req.smoothness) {
        (Model::Unicycle, None) => 1,
        (Model::Unicycle, Some(l)) if l <= 2 => l,
        (Model::Unicycle, Some(l)) => {
            return Err(Error::invalid(format!("smoothness must be 0, 1 or 2 (got {l})")));
        }
        (Model::Trailer { .. }, None | Some(0)) => 0,
        (Model::Trailer { .. }, Some(l)) => {
            return Err(Error::invalid(format!(
                "smoothness must be 0 for the trailer (got {l}): l = 1 needs the third output derivative Ψ3 of the trailer, which is not implemented"
            )));
        }
    };
    if let Model::Trailer { hitch, direction } = req.model {
        check::positive("hitch", hitch)?;
        check::bounded("hitch", hitch, 1e3)?;
        if direction != 1.0 && direction != -1.0 {
            return Err(Error::invalid(format!("direction must be 1 or -1 (got {direction})")));
        }
        match req.method {
            Method::Convex => return Err(Error::invalid("method \"convex\" is for the unicycle only; use \"iterative\" for the trailer")),
            Method::Samson => return Err(Error::invalid("method \"samson\" is for the unicycle only; use \"iterative\" for the trailer")),
            _ => {}
        }
    }
    Ok(Validated { steps, per, plan_points, stride, delay_half_steps, smoothness })
}

fn finite_state(x: &[f64; 4], obs: &[f64; 3]) -> bool {
    x.iter().chain(obs.iter()).all(|v| v.is_finite() && v.abs() < DIVERGED)
}

/// Run one tracking simulation.
pub fn simulate(req: &Request) -> Result<Run> {
    let val = validate(req)?;
    let reference = build_reference(&req.reference)?;
    let model = req.model;
    let speed = reference.speed();
    let eps = MIN_SPEED_FRACTION * speed;
    let dt = req.dt;
    let period = req.period;
    let is_trailer = matches!(model, Model::Trailer { .. });

    // Start on the reference (φ0 of y_d(0)) plus the offset.
    let r0 = reference.jet(0.0);
    let mut x = model.flat_state(&r0);
    x[0] += req.initial_offset[0];
    x[1] += req.initial_offset[1];
    x[2] += req.initial_offset[2];
    if is_trailer {
        x[3] += req.initial_offset[2];
    }
    let mut obs = [x[0], x[1], x[2]];

    let mut ctl = match req.method {
        Method::Convex => Controller::Convex(Convex::new(period, eps)),
        Method::Iterative => Controller::Iterative(Iterative::new(model, val.smoothness, period, eps)),
        Method::Samson => Controller::Samson { gains: req.gains, observer: req.observer },
        Method::Feedforward => Controller::Feedforward,
    };
    let replan_at_zero = match req.method {
        Method::Iterative => true,
        Method::Convex => req.replan_at_zero,
        _ => false,
    };
    let measures = !matches!(req.method, Method::Feedforward);
    let horizon = match req.method {
        Method::Convex => 2.0 * period,
        _ => period,
    };

    let mut kicks: Vec<(usize, [f64; 3])> = req
        .kicks
        .iter()
        .filter(|k| k.t >= 0.0)
        .map(|k| ((k.t / dt).round() as usize, [k.dx, k.dy, k.dtheta]))
        .collect();
    kicks.sort_by_key(|k| k.0);
    let mut next_kick = 0;

    let q = val.delay_half_steps;
    let mut hist: Vec<Input> = if q > 0 { Vec::with_capacity(2 * val.steps + 3) } else { Vec::new() };

    let mut samples = Samples::default();
    let mut trailer = TrailerSamples::default();
    let mut replans = Vec::new();
    let mut stats = Stats {
        speed_range: [f64::INFINITY, f64::NEG_INFINITY],
        omega_range: [f64::INFINITY, f64::NEG_INFINITY],
        ..Stats::default()
    };
    let mut guards = Guards::default();
    let mut sum_e2 = 0.0;
    let mut logged_steps = 0usize;
    let mut r_start = r0;

    for k in 0..=val.steps {
        let t = k as f64 * dt;
        // Kicks at the step start.
        while next_kick < kicks.len() && kicks[next_kick].0 <= k {
            if kicks[next_kick].0 == k {
                let d = kicks[next_kick].1;
                x[0] += d[0];
                x[1] += d[1];
                x[2] += d[2];
                if is_trailer {
                    x[3] += d[2];
                }
            }
            next_kick += 1;
        }
        // Measurement and replanning.
        if measures && k % val.per == 0 && (k > 0 || replan_at_zero) {
            let before = ctl.input(&model, t, &r_start, &x, &obs, eps);
            let mut mismatch = 0.0;
            let mut correction = Vec::new();
            match &mut ctl {
                Controller::Convex(c) => {
                    let r = c.replan(t, &r_start, [x[0], x[1], x[2]]);
                    let j = c.plan_jet(t, &r_start);
                    mismatch = model.state_distance(&model.flat_state(&j), &x);
                    correction = vec![r.heading_error, r.c.length()];
                }
                Controller::Iterative(c) => {
                    c.replan(t, &r_start, &x);
                    let j = c.plan_jet(t, &r_start);
                    mismatch = model.state_distance(&model.flat_state(&j), &x);
                    correction = c.correction_norms();
                }
                Controller::Samson { observer: Observer::Sampled, .. } => obs = [x[0], x[1], x[2]],
                _ => {}
            }
            let after = ctl.input(&model, t, &r_start, &x, &obs, eps);
            let jump = [(after.v - before.v).abs(), (after.omega - before.omega).abs()];
            if jump.iter().all(|j| j.is_finite()) {
                stats.max_input_jump[0] = stats.max_input_jump[0].max(jump[0]);
                stats.max_input_jump[1] = stats.max_input_jump[1].max(jump[1]);
            }
            if (mismatch.is_nan() || mismatch > 1e-6) && !after.low_speed {
                guards.plan_mismatch += 1;
            }
            let curve = match ctl.plan_jet(t, &r_start) {
                Some(_) => (0..val.plan_points)
                    .map(|i| {
                        let ti = t + horizon * i as f64 / (val.plan_points - 1) as f64;
                        let p = ctl.plan_jet(ti, &reference.jet(ti)).map_or(DVec2::ZERO, |j| j[0]);
                        [p.x, p.y]
                    })
                    .collect(),
                None => Vec::new(),
            };
            replans.push(ReplanRecord { t, measured: x, jump, mismatch, curve, correction });
        }

        // The applied input at the step start.
        let u_now = if q == 0 {
            ctl.input(&model, t, &r_start, &x, &obs, eps)
        } else {
            let u = ctl.input(&model, t, &r_start, &x, &obs, eps);
            hist.push(u);
            hist[(2 * k).saturating_sub(q)]
        };
        let pos = model.position(&x);
        let e = (pos - r_start[0]).length();
        let ref_heading = model.reference_heading(&r_start);
        let e_theta = wrap_angle(model.heading(&x) - ref_heading);
        if !(e.is_finite() && u_now.v.is_finite() && u_now.omega.is_finite()) {
            guards.non_finite = true;
            guards.stopped_at = Some(t);
            break;
        }
        stats.max_error = stats.max_error.max(e);
        sum_e2 += e * e;
        logged_steps += 1;
        stats.max_heading_error = stats.max_heading_error.max(e_theta.abs());
        stats.speed_range = [stats.speed_range[0].min(u_now.v), stats.speed_range[1].max(u_now.v)];
        stats.omega_range = [stats.omega_range[0].min(u_now.omega), stats.omega_range[1].max(u_now.omega)];
        let hitch_angle = model.hitch_angle(&x);
        stats.max_hitch_angle = stats.max_hitch_angle.max(hitch_angle);
        if hitch_angle > JACKKNIFE {
            guards.jackknife += 1;
        }
        if let Some(pj) = ctl.plan_jet(t, &r_start) {
            for i in 0..3 {
                let d = (pj[i] - r_start[i]).length();
                if d.is_finite() {
                    stats.plan_deviation[i] = stats.plan_deviation[i].max(d);
                }
            }
        }
        if k % val.stride == 0 || k == val.steps {
            samples.t.push(t);
            samples.x.push(pos.x);
            samples.y.push(pos.y);
            samples.theta.push(model.heading(&x));
            samples.v.push(u_now.v);
            samples.omega.push(u_now.omega);
            samples.ref_x.push(r_start[0].x);
            samples.ref_y.push(r_start[0].y);
            samples.ref_theta.push(ref_heading);
            samples.error.push(e);
            samples.heading_error.push(e_theta);
            if let Model::Trailer { hitch, .. } = model {
                let h = one_trailer::hitch(&x, hitch);
                trailer.theta0.push(x[2]);
                trailer.theta1.push(x[3]);
                trailer.hitch_x.push(h.x);
                trailer.hitch_y.push(h.y);
            }
        }
        if k == val.steps {
            break;
        }

        // One RK4 step.
        let r_mid = reference.jet(t + 0.5 * dt);
        let r_end = reference.jet(t + dt);
        let eta = req.noise.at(t, model.heading(&x));
        let sampled_observer = matches!(ctl, Controller::Samson { observer: Observer::Sampled, .. });
        let mut low = u_now.low_speed;
        let mut clamp = u_now.heading_clamp;
        let mut stage = |ts: f64, m: usize, r: &Jet, xs: &[f64; 4], os: &[f64; 3], record: bool, first: bool| {
            let u = if q == 0 {
                if first {
                    u_now
                } else {
                    ctl.input(&model, ts, r, xs, os, eps)
                }
            } else {
                if record && !first {
                    let u = ctl.input(&model, ts, r, xs, os, eps);
                    hist.push(u);
                }
                hist[m.saturating_sub(q).min(hist.len() - 1)]
            };
            low |= u.low_speed;
            clamp |= u.heading_clamp;
            let dx = model.derivative(xs, &u, &eta);
            let dobs = if sampled_observer {
                crate::vehicle::unicycle::derivative(os, u.v, u.omega)
            } else {
                [0.0; 3]
            };
            (dx, dobs)
        };
        let add = |a: &[f64; 4], b: &[f64; 4], s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]];
        let add3 = |a: &[f64; 3], b: &[f64; 3], s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
        let (k1, o1) = stage(t, 2 * k, &r_start, &x, &obs, true, true);
        let (x2, ob2) = (add(&x, &k1, 0.5 * dt), add3(&obs, &o1, 0.5 * dt));
        let (k2, o2) = stage(t + 0.5 * dt, 2 * k + 1, &r_mid, &x2, &ob2, true, false);
        let (x3, ob3) = (add(&x, &k2, 0.5 * dt), add3(&obs, &o2, 0.5 * dt));
        let (k3, o3) = stage(t + 0.5 * dt, 2 * k + 1, &r_mid, &x3, &ob3, false, false);
        let (x4, ob4) = (add(&x, &k3, dt), add3(&obs, &o3, dt));
        let (k4, o4) = stage(t + dt, 2 * k + 2, &r_end, &x4, &ob4, false, false);
        for i in 0..4 {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        for i in 0..3 {
            obs[i] += dt / 6.0 * (o1[i] + 2.0 * o2[i] + 2.0 * o3[i] + o4[i]);
        }
        if low {
            guards.low_speed += 1;
        }
        if clamp {
            guards.heading_clamp += 1;
        }
        stats.steps = k + 1;
        if !finite_state(&x, &obs) {
            guards.non_finite = true;
            guards.stopped_at = Some(t + dt);
            break;
        }
        r_start = r_end;
    }
    stats.rms_error = (sum_e2 / logged_steps.max(1) as f64).sqrt();
    if !stats.speed_range[0].is_finite() {
        stats.speed_range = [0.0, 0.0];
        stats.omega_range = [0.0, 0.0];
    }
    if is_trailer {
        samples.trailer = Some(trailer);
    }

    // The bound panel.
    let (n, n_theta) = req.noise.bounds();
    let inputs = BoundInputs { n, n_theta, period, v_min: speed, v_max: speed, a_max: reference.accel_bound() };
    let (convex, iterative) = if is_trailer {
        (None, None)
    } else {
        let c = bounds::convex(&inputs, &Constants::compute(2000));
        let it = (val.smoothness == 1).then(|| {
            let mut b = bounds::iterative(&inputs);
            if matches!(req.method, Method::Iterative) {
                b.tracking_a_posteriori = Some(bounds::iterative_tracking(&inputs, stats.speed_range[1].abs()));
            }
            b
        });
        (Some(c), it)
    };
    Ok(Run {
        samples,
        replans,
        stats,
        bounds: Bounds { inputs, convex, iterative },
        guards,
        smoothness: val.smoothness,
    })
}
