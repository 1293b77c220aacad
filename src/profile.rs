//! A speed profile: motion along a path's arc length as a function of time.
//!
//! The velocity planners produce profiles; a path plus a profile is a trajectory, which the
//! page animates with one loop.

/// The state of a 1-D motion at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionState {
    /// Time (s).
    pub t: f64,
    /// Distance travelled along the path (m).
    pub s: f64,
    /// Velocity (m/s).
    pub v: f64,
    /// Acceleration (m/s²).
    pub a: f64,
    /// Jerk (m/s³).
    pub j: f64,
}

/// Samples of a profile, one vector per quantity.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ProfileSamples {
    /// Times (s), increasing.
    pub t: Vec<f64>,
    /// Distances along the path (m).
    pub s: Vec<f64>,
    /// Velocities (m/s).
    pub v: Vec<f64>,
    /// Accelerations (m/s²).
    pub a: Vec<f64>,
    /// Jerks (m/s³).
    pub j: Vec<f64>,
}

impl ProfileSamples {
    /// Append one state (to every vector).
    pub fn push(&mut self, m: MotionState) {
        self.t.push(m.t);
        self.s.push(m.s);
        self.v.push(m.v);
        self.a.push(m.a);
        self.j.push(m.j);
    }
}

/// Anything with a duration and a state at every time.
pub trait SpeedProfile {
    /// Total duration (s).
    fn duration(&self) -> f64;
    /// The state at time `t`, clamped to `[0, duration]`.
    fn state_at(&self, t: f64) -> MotionState;
    /// `n >= 2` samples uniform in time.
    fn sample_uniform(&self, n: usize) -> ProfileSamples {
        let n = n.max(2);
        let tf = self.duration();
        let mut out = ProfileSamples::default();
        for i in 0..n {
            let t = if i + 1 == n { tf } else { tf * i as f64 / (n - 1) as f64 };
            out.push(self.state_at(t));
        }
        out
    }
}
