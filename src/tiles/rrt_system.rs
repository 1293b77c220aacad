//! The grid world and the particle (or aircraft) model as a [`sampling::System`], so that the
//! RRT and T-RRT baselines plan on the same map and model as TILEPLAN (spec §5.1).
//!
//! * Inputs: (a, ω) drawn uniformly in the friction ellipse (particle; ω from the lateral
//!   acceleration at the largest speed of the extension, so (14) holds all along it), or ω
//!   uniform in the turn-rate box (aircraft); held for δ.
//! * Validity, checked at sub-steps of at most d/8 travelled (invariant 25): every point in a
//!   free cell, v ≤ that cell's limit, v ≥ v_min.
//! * Goal: the position enters the goal cell (the integration stops there: a partial edge).
//! * T-RRT cost map c(ξ) = 1/v ("travel as fast as possible", Q7), or v_ref − v + 1e-3.

use super::grid::{Cell, Grid};
use super::model::{rk4, Input, State, Vehicle};
use crate::sampling::{Extension, Rng, System};
use std::f64::consts::PI;

/// The T-RRT cost map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CostMap {
    /// c = 1/v (default).
    InverseSpeed,
    /// c = v_max,global − v + 1e-3 (the printed "c = v" with the sign that favours speed).
    NegativeSpeed,
}

/// The grid world for the sampling planners.
pub struct GridSystem<'g> {
    /// The grid.
    pub grid: &'g Grid,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The goal cell.
    pub goal: Cell,
    /// The T-RRT cost map.
    pub cost_map: CostMap,
    v_top: f64,
}

impl<'g> GridSystem<'g> {
    /// The system of a grid, vehicle and goal cell.
    pub fn new(grid: &'g Grid, vehicle: Vehicle, goal: Cell, cost_map: CostMap) -> Self {
        let v_top = match vehicle {
            Vehicle::Particle(_) => grid.max_value(),
            Vehicle::Aircraft(a) => a.v_cr,
        };
        Self { grid, vehicle, goal, cost_map, v_top }
    }

    fn v_range(&self) -> (f64, f64) {
        match self.vehicle {
            Vehicle::Particle(p) => (p.v_min, self.v_top.max(p.v_min)),
            Vehicle::Aircraft(a) => (a.v_cr, a.v_cr),
        }
    }

    /// Number of integration sub-steps of an extension of length δ.
    pub fn sub_steps(&self, delta: f64) -> usize {
        let travel = self.v_top * delta;
        ((travel / (self.grid.cell_size() / 8.0)).ceil() as usize).clamp(20, 2000)
    }

    /// Whether a state is valid: in a free cell, within its speed zone (to `tol`).
    pub fn valid(&self, x: &State, tol: f64) -> bool {
        let Some(c) = self.grid.cell_at(x[0], x[1]) else { return false };
        if !self.grid.is_free(c) {
            return false;
        }
        match self.vehicle {
            Vehicle::Particle(p) => x[3] <= self.grid.value(c) + tol && x[3] >= p.v_min - tol,
            Vehicle::Aircraft(_) => true,
        }
    }

    /// Dense samples of one extension (for drawing and checks): `n` sub-steps.
    pub fn integrate(&self, from: &State, u: &Input, duration: f64, n: usize) -> Vec<State> {
        let h = duration / n.max(1) as f64;
        let mut x = *from;
        let mut out = vec![x];
        for _ in 0..n.max(1) {
            x = rk4(&x, u, h);
            out.push(x);
        }
        out
    }
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

impl System for GridSystem<'_> {
    type State = State;
    type Input = Input;

    fn sample_state(&self, rng: &mut Rng) -> State {
        let d = self.grid.cell_size();
        let (vl, vh) = self.v_range();
        [
            rng.range(0.0, self.grid.cols() as f64 * d),
            rng.range(0.0, self.grid.rows() as f64 * d),
            rng.range(-PI, PI),
            rng.range(vl, vh),
        ]
    }

    fn sample_goal(&self, rng: &mut Rng) -> State {
        let [x0, x1, y0, y1] = self.grid.cell_box(self.goal);
        let (vl, vh) = self.v_range();
        [rng.range(x0, x1), rng.range(y0, y1), rng.range(-PI, PI), rng.range(vl, vh)]
    }

    fn distance(&self, a: &State, b: &State) -> f64 {
        let d = self.grid.cell_size();
        let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
        let dth = wrap(a[2] - b[2]) * d / PI;
        let dv = if self.v_top > 0.0 { (a[3] - b[3]) * d / self.v_top } else { 0.0 };
        (dx * dx + dy * dy + 0.25 * dth * dth + 0.25 * dv * dv).sqrt()
    }

    fn position(&self, s: &State) -> (f64, f64) {
        (s[0], s[1])
    }

    fn bounds(&self) -> [f64; 4] {
        let d = self.grid.cell_size();
        [0.0, self.grid.cols() as f64 * d, 0.0, self.grid.rows() as f64 * d]
    }

    fn sample_input(&self, rng: &mut Rng, from: &State) -> Input {
        match self.vehicle {
            Vehicle::Particle(p) => {
                let r = rng.uniform().sqrt();
                let phi = rng.range(-PI, PI);
                let (a, lat) = (p.f_lon * r * phi.cos(), p.f_lat * r * phi.sin());
                // The largest speed of the extension is unknown here (δ is not): use the
                // largest admissible speed, so that (14) holds at every speed reached.
                let v = self.v_top.max(from[3]).max(1e-9);
                [a, lat / v]
            }
            Vehicle::Aircraft(a) => {
                let (wl, wh) = a.omega_range();
                [0.0, rng.range(wl, wh)]
            }
        }
    }

    fn propagate(&self, from: &State, u: &Input, delta: f64) -> Option<Extension<State>> {
        let n = self.sub_steps(delta);
        let h = delta / n as f64;
        let mut x = *from;
        for i in 0..n {
            let next = rk4(&x, u, h);
            if !self.valid(&next, 0.0) {
                return None;
            }
            if self.grid.cell_at(next[0], next[1]) == Some(self.goal) {
                return Some(Extension { end: next, duration: (i + 1) as f64 * h, goal: true });
            }
            x = next;
        }
        Some(Extension { end: x, duration: delta, goal: false })
    }

    fn cost(&self, s: &State) -> f64 {
        match self.cost_map {
            CostMap::InverseSpeed => 1.0 / s[3].max(1e-6),
            CostMap::NegativeSpeed => self.v_top - s[3] + 1e-3,
        }
    }
}
