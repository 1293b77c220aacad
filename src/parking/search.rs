//! The sequence search (§4.2, §4.6): for h = 1, 2, 3 and both first directions allowed by the
//! goal mode, initial guesses for the cusps, a penalised Nelder–Mead on scaled variables, and
//! the dense verification of the best candidates.
//!
//! **Scaled variables.** κ̇ / κ̇M, ln(η / R), cusp position relative to the start–goal midpoint
//! in units of R (R = start–goal distance + car length), Θ in radians (unbounded, wrapped by
//! the trigonometry), K / κM. **Objective (exact L1 penalty):**
//! J + μ·[(κ_max − 0.99 κM)⁺/κM + (κ̇_max − 0.99 κ̇M)⁺/κ̇M + c/0.05 m], where c is the max + mean
//! clearance shortfall of the sampled bodies (penetration depth, a smooth measure, spec §4.6:
//! the thesis' overlap area has zero gradient outside collisions). The 1 % bound margins and the
//! clearance margin make the penalty optimum, which sits on the constraint boundary, pass the
//! strict verification.

use super::car::Car;
use super::evaluate::{evaluate, verify, Metrics, Sampling, Verification};
use super::maneuver::{path_data, Config, PathData, Pattern};
use super::nelder_mead::minimize;
use super::scene::Scene;
use crate::geometry::{unit, DVec2};
use std::f64::consts::PI;

/// Everything the objective needs.
pub struct Context<'a> {
    pub car: &'a Car,
    pub scene: &'a Scene,
    pub start: Config,
    pub goal: Config,
    pub weights: [f64; 3],
    pub sampling: Sampling,
    pub center: DVec2,
    pub scale: f64,
    pub mu: f64,
    pub evaluations: usize,
}

/// Evaluation budgets of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effort {
    /// Candidates (ranked by their initial objective) given a short run.
    pub short_runs: usize,
    pub short_evals: usize,
    /// Best short runs polished.
    pub polish_runs: usize,
    pub polish_evals: usize,
    pub warm_evals: usize,
}

impl Default for Effort {
    fn default() -> Self {
        Self { short_runs: 6, short_evals: 600, polish_runs: 2, polish_evals: 5000, warm_evals: 400 }
    }
}

/// A candidate after optimisation.
#[derive(Debug, Clone)]
pub struct Candidate {
    pub pattern: Pattern,
    pub z: Vec<f64>,
    pub f: f64,
    pub metrics: Metrics,
}

impl<'a> Context<'a> {
    pub fn new(car: &'a Car, scene: &'a Scene, start: Config, goal: Config, weights: [f64; 3], sampling: Sampling) -> Self {
        let a = DVec2::new(start.x, start.y);
        let b = DVec2::new(goal.x, goal.y);
        let scale = a.distance(b) + car.length();
        let j_ref = weights[0] * car.max_curvature() + weights[1] * car.max_curvature_rate + weights[2] * scale;
        Self { car, scene, start, goal, weights, sampling, center: 0.5 * (a + b), scale, mu: 100.0 * (1.0 + j_ref), evaluations: 0 }
    }

    pub fn paths(&self, p: &Pattern, z: &[f64]) -> Vec<PathData> {
        path_data(self.car, &self.start, &self.goal, p, z)
    }

    /// The weighted index J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot.
    pub fn cost(&self, kappa_max: f64, dkappa_max: f64, length: f64) -> f64 {
        self.weights[0] * kappa_max + self.weights[1] * dkappa_max + self.weights[2] * length
    }

    pub fn metrics(&mut self, p: &Pattern, z: &[f64]) -> Metrics {
        self.evaluations += 1;
        evaluate(self.car, self.scene, &self.paths(p, z), &self.sampling)
    }

    /// Penalised objective of z.
    pub fn penalised(&mut self, p: &Pattern, z: &[f64]) -> (f64, Metrics) {
        let m = self.metrics(p, z);
        let km = self.car.max_curvature();
        let dkm = self.car.max_curvature_rate;
        let viol = (m.kappa_max - 0.99 * km).max(0.0) / km + (m.dkappa_max - 0.99 * dkm).max(0.0) / dkm + m.collision / 0.05;
        let j = self.cost(m.kappa_max, m.dkappa_max, m.length);
        let f = j + self.mu * viol;
        (if f.is_finite() { f } else { f64::MAX }, m)
    }

    pub fn to_x(&self, p: &Pattern, z: &[f64]) -> Vec<f64> {
        let mut x = z.to_vec();
        let (km, dkm, r) = (self.car.max_curvature(), self.car.max_curvature_rate, self.scale);
        for i in 0..p.h {
            for end in [false, true] {
                x[p.dk(i, end)] = z[p.dk(i, end)] / dkm;
                x[p.eta(i, end)] = (z[p.eta(i, end)].max(1e-9) / r).ln();
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            x[k] = (z[k] - self.center.x) / r;
            x[k + 1] = (z[k + 1] - self.center.y) / r;
            x[p.cusp_kappa(c)] = z[p.cusp_kappa(c)] / km;
        }
        x
    }

    pub fn to_z(&self, p: &Pattern, x: &[f64]) -> Vec<f64> {
        let mut z = x.to_vec();
        let (km, dkm, r) = (self.car.max_curvature(), self.car.max_curvature_rate, self.scale);
        for i in 0..p.h {
            for end in [false, true] {
                z[p.dk(i, end)] = x[p.dk(i, end)] * dkm;
                // η between 10⁻³ R and 20 R keeps the spline representable.
                z[p.eta(i, end)] = r * x[p.eta(i, end)].clamp(-6.9, 3.0).exp();
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            z[k] = self.center.x + r * x[k];
            z[k + 1] = self.center.y + r * x[k + 1];
            z[p.cusp_kappa(c)] = x[p.cusp_kappa(c)] * km;
        }
        z
    }

    fn steps(&self, p: &Pattern, factor: f64) -> Vec<f64> {
        let mut s = vec![0.0; p.dim()];
        for i in 0..p.h {
            for end in [false, true] {
                s[p.dk(i, end)] = 0.05 * factor;
                s[p.eta(i, end)] = 0.3 * factor;
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            s[k] = 0.06 * factor;
            s[k + 1] = 0.06 * factor;
            s[p.cusp_theta(c)] = 0.25 * factor;
            s[p.cusp_kappa(c)] = 0.3 * factor;
        }
        s
    }

    /// Nelder–Mead from z with simplex steps scaled by `factor`.
    pub fn optimise(&mut self, p: &Pattern, z: &[f64], factor: f64, budget: usize) -> Candidate {
        let x0 = self.to_x(p, z);
        let steps = self.steps(p, factor);
        let m = minimize(
            |x| {
                let z = self.to_z(p, x);
                self.penalised(p, &z).0
            },
            &x0,
            &steps,
            budget,
            1e-10,
            1e-6,
        );
        let z = self.to_z(p, &m.x);
        let (f, metrics) = self.penalised(p, &z);
        Candidate { pattern: *p, z, f, metrics }
    }

    /// Initial guesses (§4.6 item 5): cusp poses reached from the start by a short move in the
    /// first direction and poses from which a short move in the last direction reaches the
    /// goal; κ̇ = 0, K = 0, η = the chord of each spline.
    pub fn guesses(&self, p: &Pattern) -> Vec<Vec<f64>> {
        let len = self.car.length();
        let ps = DVec2::new(self.start.x, self.start.y);
        let pg = DVec2::new(self.goal.x, self.goal.y);
        let near_start = |sigma: f64| -> Vec<(DVec2, f64)> {
            let mut v = Vec::new();
            for d in [0.15, 0.3, 0.6, 1.2, 2.0] {
                for phi in [-0.5, -0.25, 0.0, 0.25, 0.5] {
                    v.push((ps + sigma * d * len * unit(self.start.theta + phi), self.start.theta + 2.0 * phi));
                }
            }
            v
        };
        let near_goal = |sigma: f64| -> Vec<(DVec2, f64)> {
            let mut v = Vec::new();
            for d in [0.15, 0.3, 0.6, 1.2, 2.0] {
                for phi in [-0.5, -0.25, 0.0, 0.25, 0.5] {
                    v.push((pg - sigma * d * len * unit(self.goal.theta - phi), self.goal.theta - 2.0 * phi));
                }
            }
            v
        };
        let cusp_sets: Vec<Vec<(DVec2, f64)>> = match p.h {
            1 => vec![vec![]],
            2 => near_start(p.direction(0)).into_iter().chain(near_goal(p.direction(1))).map(|c| vec![c]).collect(),
            _ => {
                let a = near_start(p.direction(0));
                let b = near_goal(p.last());
                let mut v = Vec::new();
                for ca in &a {
                    for cb in &b {
                        let mut cs = vec![*ca];
                        // Further cusps (h > 3) are spread between the two.
                        for k in 1..p.h - 2 {
                            let t = k as f64 / (p.h - 2) as f64;
                            cs.push((ca.0.lerp(cb.0, t), ca.1 + t * (cb.1 - ca.1)));
                        }
                        cs.push(*cb);
                        v.push(cs);
                    }
                }
                v
            }
        };
        cusp_sets
            .into_iter()
            .map(|cusps| {
                let mut z = vec![0.0; p.dim()];
                for (c, (pos, heading)) in cusps.iter().enumerate() {
                    let k = p.cusp_pos(c);
                    z[k] = pos.x;
                    z[k + 1] = pos.y;
                    z[p.cusp_theta(c)] = heading + if p.direction(c) < 0.0 { PI } else { 0.0 };
                }
                let mut pts = vec![ps];
                pts.extend(cusps.iter().map(|c| c.0));
                pts.push(pg);
                for i in 0..p.h {
                    let chord = pts[i].distance(pts[i + 1]).max(0.3 * len);
                    z[p.eta(i, false)] = chord;
                    z[p.eta(i, true)] = chord;
                }
                z
            })
            .collect()
    }

    /// Optimise one pattern from its guesses; returns the polished candidates, best first.
    pub fn search_pattern(&mut self, p: &Pattern, effort: &Effort) -> Vec<Candidate> {
        let guesses = self.guesses(p);
        let mut ranked: Vec<(f64, Vec<f64>)> = guesses
            .into_iter()
            .map(|z| {
                let f = self.penalised(p, &z).0;
                (f, z)
            })
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut short: Vec<Candidate> = ranked
            .iter()
            .take(effort.short_runs)
            .map(|(_, z)| self.optimise(p, z, 1.0, effort.short_evals))
            .collect();
        short.sort_by(|a, b| a.f.total_cmp(&b.f));
        // A pattern whose best short run is still far from feasible (κ 30 % over the bound or
        // 0.3 m of penetration) is not worth polishing: report it as it is.
        let km = self.car.max_curvature();
        if let Some(b) = short.first() {
            if b.metrics.kappa_max > 1.3 * km || b.metrics.min_gap < -0.3 {
                short.truncate(1);
                return short;
            }
        }
        let mut polished: Vec<Candidate> = short
            .iter()
            .take(effort.polish_runs)
            .map(|c| self.optimise(p, &c.z, 0.5, effort.polish_evals))
            .collect();
        polished.sort_by(|a, b| a.f.total_cmp(&b.f));
        polished
    }

    /// Dense verification of a candidate.
    pub fn verify(&self, c: &Candidate, factor: usize, eps: f64) -> Verification {
        verify(self.car, self.scene, &self.paths(&c.pattern, &c.z), &self.sampling, factor, eps)
    }
}
