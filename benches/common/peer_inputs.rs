//! The seeded random inputs on which kinolab and its peers (rsruckig, dubins_paths) are compared:
//! shared by `benches/peers.rs` (timing, 20,000 inputs per set), `tests/peers.rs` (identical
//! minimum times and lengths on a sample of the same inputs) and the wasm benchmark
//! `tests/wasm_peers/` (both; Node and Chromium). Plain Rust, so it compiles for wasm32 too.
#![allow(dead_code)]

use kinolab::geometry::Pose;
use kinolab::velocity::Request;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use rsruckig::prelude::*;

/// Inputs per set in the benchmark.
pub const N_BENCH: usize = 20_000;

/// Relative tolerance on the minimum time. Both are exact up to rounding (closed forms and
/// polished polynomial roots); the largest difference seen on all 3 × 20,000 inputs is 9e-15.
pub const TOL_TIME: f64 = 1e-11;
/// Relative tolerance on the Dubins length (both closed forms; only rounding differs), relative
/// to `max(length, radius)`.
pub const TOL_LENGTH: f64 = 1e-9;

/// Jerk-only problems: `jMax ∈ [0.2, 3]`, `distance ∈ [0.05, 10]`, `v0, vf ∈ [−3, 3]`,
/// `a0, af ∈ [−2, 2]` (the velocity may go negative).
pub fn jerk_only(n: usize) -> Vec<Request> {
    let mut rng = SmallRng::seed_from_u64(0x6a65726b);
    (0..n)
        .map(|_| {
            let jm = rng.gen_range(0.2..3.0);
            let sf = rng.gen_range(0.05..10.0);
            let v0 = rng.gen_range(-3.0..3.0);
            let vf = rng.gen_range(-3.0..3.0);
            let a0 = rng.gen_range(-2.0..2.0);
            let af = rng.gen_range(-2.0..2.0);
            Request::jerk_only(sf, v0, a0, vf, af, jm)
        })
        .collect()
}

/// Bounded problems `|j| ≤ jMax`, `|a| ≤ aMax`, `−vMax ≤ v ≤ vMax` whose boundary states are
/// inside the bounds and need no braking (the velocity reached when the acceleration is cut at
/// full jerk is inside `(vMin, vMax)` at both ends): the inputs on which ruckig's and kinolab's
/// problems coincide (ruckig would otherwise prepend a brake pre-trajectory, kinolab reject).
pub fn bounded(n: usize) -> Vec<Request> {
    let mut rng = SmallRng::seed_from_u64(0x626f756e64);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let jm = rng.gen_range(0.3..3.0);
        let am = rng.gen_range(0.3..2.0);
        let vm = rng.gen_range(0.5..3.0);
        let sf = rng.gen_range(0.05..8.0);
        let v0 = rng.gen_range(-vm..vm);
        let vf = rng.gen_range(-vm..vm);
        let a0: f64 = rng.gen_range(-am..am);
        let af: f64 = rng.gen_range(-am..am);
        let peak0 = v0 + a0 * a0.abs() / (2.0 * jm);
        let pre = vf - af * af.abs() / (2.0 * jm);
        if peak0.abs() < vm && pre.abs() < vm {
            out.push(Request::bounded(sf, v0, a0, vf, af, jm, am, vm, -vm));
        }
    }
    out
}

/// Rest-to-rest problems with all three bounds.
pub fn rest_to_rest(n: usize) -> Vec<Request> {
    let mut rng = SmallRng::seed_from_u64(0x72657374);
    (0..n)
        .map(|_| {
            let jm = rng.gen_range(0.3..3.0);
            let am = rng.gen_range(0.3..2.0);
            let vm = rng.gen_range(0.5..3.0);
            let sf = rng.gen_range(0.05..10.0);
            Request::bounded(sf, 0.0, 0.0, 0.0, 0.0, jm, am, vm, -vm)
        })
        .collect()
}

/// The velocity sets by name.
pub fn velocity_sets(n: usize) -> [(&'static str, Vec<Request>); 3] {
    [("jerk-only", jerk_only(n)), ("bounded", bounded(n)), ("rest-to-rest", rest_to_rest(n))]
}

/// Dubins queries: poses in a 20 m × 20 m square, any headings, radius in `[0.5, 3]`.
pub fn dubins(n: usize) -> Vec<(Pose, Pose, f64)> {
    let mut rng = SmallRng::seed_from_u64(0x647562696e73);
    let tau = std::f64::consts::TAU;
    (0..n)
        .map(|_| {
            let a = Pose::new(rng.gen_range(-10.0..10.0), rng.gen_range(-10.0..10.0), rng.gen_range(-tau..tau));
            let b = Pose::new(rng.gen_range(-10.0..10.0), rng.gen_range(-10.0..10.0), rng.gen_range(-tau..tau));
            (a, b, rng.gen_range(0.5..3.0))
        })
        .collect()
}

/// rsruckig on kinolab's problem. kinolab's `(distance, v0, a0, vf, af, jMax, aMax, vMax, vMin)`
/// is ruckig's single-DoF position interface with `current = (0, v0, a0)`,
/// `target = (distance, vf, af)`, `max_jerk = jMax`, `max_acceleration = aMax` (and
/// `min_acceleration = −aMax`, ruckig's default), `max_velocity = vMax`, `min_velocity = vMin`;
/// the jerk-only problem has infinite velocity and acceleration limits. The instance, input
/// and trajectory are reused across calls (ruckig's intended use, no allocation per call).
pub struct Ruckig1 {
    otg: Ruckig<1, ThrowErrorHandler>,
    input: InputParameter<1>,
    traj: Trajectory<1>,
}

impl Default for Ruckig1 {
    fn default() -> Self {
        Self::new()
    }
}

impl Ruckig1 {
    pub fn new() -> Self {
        let mut input = InputParameter::new(None);
        input.min_velocity = Some(DataArrayOrVec::Stack([0.0]));
        Self { otg: Ruckig::new(None, 0.001), input, traj: Trajectory::new(None) }
    }

    /// The minimum time of `r` according to ruckig, `None` if it fails.
    pub fn duration(&mut self, r: &Request) -> Option<f64> {
        let i = &mut self.input;
        i.current_position[0] = 0.0;
        i.current_velocity[0] = r.v0;
        i.current_acceleration[0] = r.a0;
        i.target_position[0] = r.distance;
        i.target_velocity[0] = r.vf;
        i.target_acceleration[0] = r.af;
        i.max_jerk[0] = r.j_max;
        i.max_acceleration[0] = r.a_max.unwrap_or(f64::INFINITY);
        i.max_velocity[0] = r.v_max.unwrap_or(f64::INFINITY);
        if let Some(m) = i.min_velocity.as_mut() {
            m[0] = r.v_min.or(r.v_max.map(|v| -v)).unwrap_or(f64::NEG_INFINITY);
        }
        match self.otg.calculate(&self.input, &mut self.traj) {
            Ok(RuckigResult::Working) | Ok(RuckigResult::Finished) => Some(self.traj.get_duration()),
            _ => None,
        }
    }
}

/// dubins_paths' shortest path length.
pub fn dubins_paths_length(a: Pose, b: Pose, r: f64) -> Option<f64> {
    use dubins_paths::{DubinsPath, PosRot};
    DubinsPath::shortest_from(PosRot::from_floats(a.x, a.y, a.theta), PosRot::from_floats(b.x, b.y, b.theta), r)
        .ok()
        .map(|p| p.length())
}
