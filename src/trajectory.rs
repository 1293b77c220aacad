//! A trajectory: where a vehicle is, which way it heads and how fast it goes, sampled in time.
//!
//! Every planner that produces motion in time returns one: a path driven with a speed profile
//! (parking, the AGV, the Dubins airplane), an executed closed-loop run (tiles, tracking) or an
//! optimal lap (the race line). The family's own result keeps what only it has (steering
//! angles, altitudes, inputs, errors) beside its `Trajectory`, so that one animation loop on
//! the page ([`Trajectory::state_at`], and its JS twin `sampleAt` in `www/lib/anim.js`) and
//! one set of checks serve every family.
//!
//! The pose is the family's reference point (the rear-axle midpoint of a car, the robot's
//! centre, the airplane's ground track; each family documents its own) and `v` is that point's
//! signed speed: negative while reversing, when `theta` (the body heading) points against the
//! direction of travel.

use crate::error::{Error, Result};
use crate::geometry::{wrap_angle, Pose};
use crate::path::{Path, PathPoint};
use crate::profile::{MotionState, SpeedProfile};
use std::f64::consts::PI;

/// The state of a trajectory at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrajectoryPoint {
    /// Time (s).
    pub t: f64,
    /// x of the reference point (m), world frame.
    pub x: f64,
    /// y of the reference point (m), world frame.
    pub y: f64,
    /// Body heading (rad), continuous along the trajectory (not wrapped).
    pub theta: f64,
    /// Signed speed of the reference point (m/s): negative while reversing.
    pub v: f64,
}

impl TrajectoryPoint {
    /// The pose `(x, y, θ)`.
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// Samples of a trajectory, one vector per quantity (structure of arrays, as the page wants
/// them). Times are non-decreasing; all vectors have the same length.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory {
    /// Times (s), non-decreasing.
    pub t: Vec<f64>,
    /// x of the reference point (m).
    pub x: Vec<f64>,
    /// y of the reference point (m).
    pub y: Vec<f64>,
    /// Body headings (rad), continuous.
    pub theta: Vec<f64>,
    /// Signed speeds of the reference point (m/s).
    pub v: Vec<f64>,
}

impl Trajectory {
    /// Empty samples with room for `n` points in every vector.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            t: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            theta: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
        }
    }

    /// Append one state (to every vector).
    pub fn push(&mut self, p: TrajectoryPoint) {
        self.t.push(p.t);
        self.x.push(p.x);
        self.y.push(p.y);
        self.theta.push(p.theta);
        self.v.push(p.v);
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Sample `i`, or `None` past the end.
    pub fn point(&self, i: usize) -> Option<TrajectoryPoint> {
        Some(TrajectoryPoint {
            t: *self.t.get(i)?,
            x: *self.x.get(i)?,
            y: *self.y.get(i)?,
            theta: *self.theta.get(i)?,
            v: *self.v.get(i)?,
        })
    }

    /// The last sample, or `None` when empty.
    pub fn last(&self) -> Option<TrajectoryPoint> {
        self.point(self.len().checked_sub(1)?)
    }

    /// Time from the first sample to the last (s); 0 when empty.
    pub fn duration(&self) -> f64 {
        match (self.t.first(), self.t.last()) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        }
    }

    /// The state at time `t`, clamped to the sampled interval, interpolated linearly between
    /// the two samples around it (the heading too: it is continuous). `None` when empty.
    pub fn state_at(&self, t: f64) -> Option<TrajectoryPoint> {
        let n = self.len();
        let first = self.point(0)?;
        if n == 1 || t.is_nan() || t <= first.t {
            return Some(first);
        }
        // The first sample later than t (partition_point: t is non-decreasing).
        let hi = self.t.partition_point(|&ti| ti <= t);
        if hi >= n {
            return self.last();
        }
        let (a, b) = (self.point(hi - 1)?, self.point(hi)?);
        let span = b.t - a.t;
        let w = if span > 0.0 { (t - a.t) / span } else { 1.0 };
        let mix = |p: f64, q: f64| p + (q - p) * w;
        Some(TrajectoryPoint { t, x: mix(a.x, b.x), y: mix(a.y, b.y), theta: mix(a.theta, b.theta), v: mix(a.v, b.v) })
    }

    /// Check what every trajectory a planner returns must satisfy: vectors of one length, every
    /// number finite, times non-decreasing, headings continuous (no step above `max_turn` rad
    /// between neighbours). A failure is a [`numerical`](crate::ErrorKind::Numerical) error
    /// naming `what` (a bug or a numerical breakdown, never user input).
    pub fn check(&self, what: &str, max_turn: f64) -> Result<()> {
        let n = self.len();
        if [self.x.len(), self.y.len(), self.theta.len(), self.v.len()].iter().any(|&m| m != n) {
            return Err(Error::numerical(format!("{what}: the trajectory's sample vectors differ in length")));
        }
        for (name, v) in [("t", &self.t), ("x", &self.x), ("y", &self.y), ("theta", &self.theta), ("v", &self.v)] {
            if let Some(i) = v.iter().position(|q| !q.is_finite()) {
                return Err(Error::numerical(format!("{what}: trajectory {name}[{i}] is not finite ({})", v[i])));
            }
        }
        for i in 1..n {
            if self.t[i] < self.t[i - 1] {
                return Err(Error::numerical(format!("{what}: trajectory times decrease at sample {i}")));
            }
            let turn = (self.theta[i] - self.theta[i - 1]).abs();
            if turn > max_turn {
                return Err(Error::numerical(format!(
                    "{what}: the heading jumps by {turn:.3} rad at sample {i} (more than {max_turn:.3})"
                )));
            }
        }
        Ok(())
    }

    /// Drive `path` with `profile` (whose `s` is the arc length along `path`) in `direction`
    /// (`+1` forward; `-1` backward: the body heads against the path tangent and `v < 0`), with
    /// `n ≥ 2` samples uniform in the profile's time. On an empty trajectory the time starts at
    /// 0 and the heading within π of `start_heading`; otherwise the piece continues the last
    /// sample: its time runs on from there, its first sample (the joint, e.g. a cusp) is left
    /// out, and the heading (the path heading, or that + π) is moved by whole turns to within π
    /// of the previous one. `each` sees every sample's path point and motion state (for what
    /// the family keeps beside the trajectory: steering, distance travelled).
    pub fn drive(
        &mut self,
        path: &dyn Path,
        profile: &dyn SpeedProfile,
        direction: f64,
        n: usize,
        start_heading: f64,
        mut each: impl FnMut(&PathPoint, &MotionState),
    ) {
        let n = n.max(2);
        let tf = profile.duration();
        let flip = if direction < 0.0 { PI } else { 0.0 };
        let sign = if direction < 0.0 { -1.0 } else { 1.0 };
        let (t0, first) = self.t.last().map_or((0.0, 0), |&t| (t, 1));
        let mut prev = self.theta.last().copied().unwrap_or(start_heading);
        for k in first..n {
            let t = if k + 1 == n { tf } else { tf * k as f64 / (n - 1) as f64 };
            let st = profile.state_at(t);
            let p = path.point_at(st.s);
            let theta = prev + wrap_angle(p.theta + flip - prev);
            prev = theta;
            self.push(TrajectoryPoint { t: t0 + t, x: p.x, y: p.y, theta, v: sign * st.v });
            each(&p, &st);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line() -> Trajectory {
        let mut tr = Trajectory::default();
        for i in 0..5 {
            let t = i as f64 * 0.5;
            tr.push(TrajectoryPoint { t, x: 2.0 * t, y: -t, theta: 0.1 * t, v: 2.0 });
        }
        tr
    }

    #[test]
    fn state_at_interpolates_and_clamps() {
        let tr = line();
        let p = tr.state_at(0.8).unwrap();
        assert!((p.x - 1.6).abs() < 1e-15 && (p.y + 0.8).abs() < 1e-15 && (p.theta - 0.08).abs() < 1e-15);
        assert_eq!(tr.state_at(-3.0).unwrap().t, 0.0);
        assert_eq!(tr.state_at(9.0).unwrap().t, 2.0);
        assert_eq!(tr.state_at(1.0).unwrap().x, 2.0); // on a sample
        assert_eq!(tr.state_at(f64::NAN).unwrap().t, 0.0);
        assert!(Trajectory::default().state_at(0.0).is_none());
        assert_eq!(tr.duration(), 2.0);
        assert_eq!(tr.last().unwrap().x, 4.0);
    }

    /// A unit circle arc, counter-clockwise from (1, 0), and a constant-speed profile over it.
    struct Arc(f64);
    impl Path for Arc {
        fn length(&self) -> f64 {
            self.0
        }
        fn point_at(&self, s: f64) -> PathPoint {
            let s = s.clamp(0.0, self.0);
            PathPoint { s, x: s.cos(), y: s.sin(), theta: s + PI / 2.0, kappa: 1.0, dkappa: 0.0 }
        }
    }
    struct Cruise(f64, f64);
    impl SpeedProfile for Cruise {
        fn duration(&self) -> f64 {
            self.0 / self.1
        }
        fn state_at(&self, t: f64) -> MotionState {
            let t = t.clamp(0.0, self.duration());
            MotionState { t, s: self.1 * t, v: self.1, a: 0.0, j: 0.0 }
        }
    }

    #[test]
    fn drive_follows_the_path_both_ways_with_a_continuous_heading() {
        let mut tr = Trajectory::default();
        let mut seen = 0;
        // Three turns forward, then back over one turn (a path starting where the first ends,
        // with its tangent along the body: the body flips by π there, which `drive` allows),
        // started from a heading hint 2π off.
        tr.drive(&Arc(6.0 * PI), &Cruise(6.0 * PI, 2.0), 1.0, 301, PI / 2.0 + 2.0 * PI, |_, _| seen += 1);
        let t1 = tr.duration();
        tr.drive(&Arc(2.0 * PI), &Cruise(2.0 * PI, 0.5), -1.0, 101, 0.0, |_, _| seen += 1);
        assert_eq!((tr.len(), seen), (401, 401));
        tr.check("arc", PI).unwrap();
        let mut forward = tr.clone();
        for v in [&mut forward.t, &mut forward.x, &mut forward.y, &mut forward.theta, &mut forward.v] {
            v.truncate(301);
        }
        forward.check("forward arc", 2.0 * 6.0 * PI / 300.0 + 1e-9).unwrap();
        assert!((tr.theta[0] - (PI / 2.0 + 2.0 * PI)).abs() < 1e-12, "starts within π of the hint");
        assert!((tr.theta[300] - tr.theta[0] - 6.0 * PI).abs() < 1e-9, "three whole turns, unwrapped");
        // Backward: the body heads against the tangent (+π), continuing the last heading.
        assert!((tr.theta[301] - (tr.theta[300] + PI + 2.0 * PI / 100.0)).abs() < 1e-9 || (tr.theta[301] - (tr.theta[300] - PI + 2.0 * PI / 100.0)).abs() < 1e-9);
        assert!(tr.v[..301].iter().all(|&v| v == 2.0) && tr.v[301..].iter().all(|&v| v == -0.5));
        assert!((tr.duration() - (3.0 * PI + 4.0 * PI)).abs() < 1e-12);
        let mid = tr.state_at(t1 / 2.0).unwrap();
        assert!((mid.x - (3.0 * PI).cos()).abs() < 1e-3 && (mid.y - (3.0 * PI).sin()).abs() < 1e-3);
    }

    #[test]
    fn check_catches_what_it_must() {
        let tr = line();
        tr.check("line", 0.1).unwrap();
        let mut bad = tr.clone();
        bad.t[3] = 0.1;
        assert!(bad.check("line", 0.1).unwrap_err().message().contains("decrease"));
        let mut bad = tr.clone();
        bad.v[2] = f64::NAN;
        assert!(bad.check("line", 0.1).unwrap_err().message().contains("v[2]"));
        let mut bad = tr.clone();
        bad.theta[4] += 1.0;
        assert!(bad.check("line", 0.5).unwrap_err().message().contains("jumps"));
        let mut bad = tr;
        bad.x.pop();
        assert!(bad.check("line", 0.1).is_err());
    }
}
