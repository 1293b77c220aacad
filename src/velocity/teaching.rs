//! What the playground shows besides the optimum (spec §6): samples that keep the corners of
//! a piecewise-constant-jerk profile, the index of the global minimum and of the thesis' first
//! hit in the candidate table, the quartic denominator `D`, and the "ill-conditioned" flag.

use super::jerk_only::{bangs, best_index, Cand, JerkCandidate, JerkCase, JerkPlan};
use super::{Problem, Segment, VelocityProfile};
use crate::profile::{MotionState, ProfileSamples, SpeedProfile};

impl VelocityProfile {
    /// `n >= 2` samples uniform in time, merged with every boundary between two pieces. Each
    /// interior boundary appears twice, first with the jerk of the piece before it, then with
    /// the jerk after it, so that `j` plots as a staircase and the corners of `a` are exact.
    /// `t` is non-decreasing, starts at exactly 0 and ends at exactly `tf`; boundaries closer
    /// than `1e-12·tf` to either end are not repeated, and uniform times that close to a
    /// boundary are dropped.
    pub fn sample_with_knots(&self, n: usize) -> ProfileSamples {
        let n = n.max(2);
        let tf = self.duration();
        let eps = 1e-12 * tf.max(f64::MIN_POSITIVE);
        // Interior boundaries (time, jerk before, jerk after), zero-length pieces skipped.
        let mut knots: Vec<(f64, f64)> = Vec::new();
        let mut t = 0.0;
        let segs = self.segments();
        for (i, g) in segs.iter().enumerate() {
            t += g.duration;
            if g.duration > 0.0 && i + 1 < segs.len() && t > eps && t < tf - eps {
                knots.push((t, g.jerk));
            }
        }
        let mut out = ProfileSamples::default();
        let mut k = 0;
        for i in 0..n {
            let ti = if i + 1 == n { tf } else { tf * i as f64 / (n - 1) as f64 };
            while k < knots.len() && knots[k].0 <= ti + eps {
                let (tk, jl) = knots[k];
                let right = self.state_at(tk);
                out.push(MotionState { j: jl, ..right });
                out.push(right);
                k += 1;
            }
            let near = |tk: f64| (tk - ti).abs() <= eps;
            let end = i == 0 || i + 1 == n;
            if !end && ((k > 0 && near(knots[k - 1].0)) || (k < knots.len() && near(knots[k].0))) {
                continue;
            }
            out.push(self.state_at(ti));
        }
        out
    }

    /// Times of the boundaries strictly inside `(0, tf)` (zero-length pieces skipped).
    pub fn switch_times(&self) -> Vec<f64> {
        let tf = self.duration();
        let mut t = 0.0;
        let mut out = Vec::new();
        for g in self.segments() {
            t += g.duration;
            if g.duration > 0.0 && t < tf * (1.0 - 1e-12) {
                out.push(t);
            }
        }
        out
    }
}

/// Sign of the first jerk of a candidate's case (`+1` for PJDS/PJS, `-1` for NJDS/NJS).
pub fn case_sign(c: JerkCase) -> f64 {
    match c {
        JerkCase::Pjds | JerkCase::Pjs => 1.0,
        JerkCase::Njds | JerkCase::Njs => -1.0,
    }
}

/// Thesis name of a case ("PJDS", "NJDS", "PJS", "NJS").
pub fn case_name(c: JerkCase) -> &'static str {
    match c {
        JerkCase::Pjds => "PJDS",
        JerkCase::Njds => "NJDS",
        JerkCase::Pjs => "PJS",
        JerkCase::Njs => "NJS",
    }
}

impl JerkPlan {
    /// Index in [`JerkPlan::candidates`] of the returned optimum (the global minimum).
    pub fn best_index(&self) -> Option<usize> {
        best_index(&self.candidates)
    }

    /// Index of the thesis' answer: the first valid candidate in thesis order (E5).
    pub fn first_hit_index(&self) -> Option<usize> {
        self.candidates.iter().position(|c| c.valid)
    }

    /// The quartic denominator `D = uM·tf − (af − a0)` of a candidate (physical units), with
    /// `uM = sign·jMax`; it vanishes at the spurious root (E6) and for single bangs.
    pub fn denominator(c: &JerkCandidate, j_max: f64, a0: f64, af: f64) -> f64 {
        match c.case {
            JerkCase::Pjds | JerkCase::Njds => 0.0,
            _ => case_sign(c.case) * j_max * c.tf - (af - a0),
        }
    }

    /// True when the data lie near single-bang data (spec N2): a single bang reaches the
    /// target to within `1e-4` (normalised) without being exact, or the optimum is a
    /// two-switch profile with a piece shorter than `1e-3·tf`. The optimal time is then very
    /// sensitive to the inputs (cube-root law), and the tolerance decides the answer.
    pub fn ill_conditioned(&self) -> bool {
        let near_bang = self.candidates.iter().any(|c| matches!(c.case, JerkCase::Pjds | JerkCase::Njds) && near_miss(c.residual, c.valid));
        near_bang || short_piece(self.tf, &self.segments)
    }
}

/// A single bang that misses the target, but by less than `1e-4` (normalised residual).
fn near_miss(residual: f64, valid: bool) -> bool {
    residual < 1e-4 && !valid
}

/// A profile of several pieces with one shorter than `1e-3·tf`.
fn short_piece(tf: f64, segs: &[Segment]) -> bool {
    segs.len() > 1 && segs.iter().any(|g| g.duration < 1e-3 * tf)
}

/// [`JerkPlan::ill_conditioned`] without the candidate table: the single bangs of the
/// jerk-only problem `p` (validated, physical units) and the optimum's canonical pieces.
pub(crate) fn ill_conditioned(p: &Problem, tf: f64, segs: &[Segment]) -> bool {
    let mut near_bang = false;
    bangs(&p.normalized(), &mut |c: &Cand| near_bang |= near_miss(c.residual, c.valid()));
    near_bang || short_piece(tf, segs)
}
