//! Look-alike worlds of the paper's Fig. 3 and Fig. 5 (spec §5.3; the originals are lost, Q10).
//!
//! * `lanes`: 24×24 cells of side 4, horizontal lanes of speed limits 2 (direct, start and
//!   goal), 1.25, 3.5 and 2.5 separated by walls, joined by 3.5 zones at both ends: the fastest
//!   lane is the long way round (T3).
//! * `maze`: 24×24 cells of side 4, a wall splits the map; a one-cell-wide, slow (1.25)
//!   short-cut crosses it one row below the start–goal line (so that a sampling planner finds
//!   its mouth only sometimes, T4), and a long, wide, fast (3.5) detour goes over the top.
//! * `aircraft`: 12×13 cells of 1.5 km (r_min ≈ 2.02 km ≈ 1.35 d), a workspace cost field with a
//!   cheap one-cell L-shaped lane from the top-left; its corner cannot be turned in one cell, so
//!   the H-cost channel differs from the geometric one (T5).

use super::grid::Cell;
use super::model::{Aircraft, Particle, Vehicle};

/// A ready-made world.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    /// Name: "lanes", "maze", "aircraft".
    pub name: &'static str,
    /// Columns.
    pub cols: usize,
    /// Rows.
    pub rows: usize,
    /// Cell side.
    pub cell_size: f64,
    /// Cell values, row-major from the bottom row (0 = obstacle).
    pub cells: Vec<f64>,
    /// Start (x, y, θ, v).
    pub start: [f64; 4],
    /// Goal cell.
    pub goal: Cell,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// MPC step Δt.
    pub dt: f64,
}

fn border(cols: usize, rows: usize, fill: f64) -> Vec<f64> {
    let mut c = vec![fill; cols * rows];
    for r in 0..rows {
        for k in 0..cols {
            if r == 0 || r == rows - 1 || k == 0 || k == cols - 1 {
                c[r * cols + k] = 0.0;
            }
        }
    }
    c
}

/// The "lanes" preset (T3: a slow direct corridor, a fast lane the long way round).
///
/// Rows 1–4 are the direct lane from the start (2.5, 2.5)·d to the goal cell (21, 2): a 2 lane
/// (cols 8–15) between two 3.5 run-up zones (cols 1–7 and 16–22, the full height). Above it,
/// behind walls (rows 5, 10, 18 of cols 8–15), a 1.25 lane (rows 6–9), the 3.5 fast lane
/// (rows 11–17) and a 2.5 lane (rows 19–22). The minimum-time route is the direct lane, braking
/// to 2 (the tile planner: 39.4 s); the fast lane is ≈ 70 units longer. A "go fast" T-RRT (cost
/// 1/v) accelerates in the run-up, and braking to enter the 2 lane is an uphill transition, so its
/// tree grows round through the 3.5 lane: higher speeds, a longer path, a longer travel time.
pub fn lanes() -> Preset {
    let (cols, rows) = (24, 24);
    let mut c = border(cols, rows, 3.5);
    for k in 8..=15 {
        for r in 1..rows - 1 {
            c[r * cols + k] = match r {
                1..=4 => 2.0,
                5 | 10 | 18 => 0.0,
                6..=9 => 1.25,
                11..=17 => 3.5,
                _ => 2.5,
            };
        }
    }
    Preset {
        name: "lanes",
        cols,
        rows,
        cell_size: 4.0,
        cells: c,
        start: [2.5 * 4.0, 2.5 * 4.0, 0.0, 1.25],
        goal: Cell::new(21, 2),
        vehicle: Vehicle::Particle(Particle::default()),
        dt: 0.25,
    }
}

/// The "maze" preset.
pub fn maze() -> Preset {
    let (cols, rows) = (24, 24);
    let mut c = border(cols, rows, 2.0);
    let set = |c: &mut Vec<f64>, k: usize, r: usize, v: f64| c[r * cols + k] = v;
    // The dividing wall (col 11–12) from row 1 to row 18, with the short-cut at row 8.
    for r in 1..=18 {
        set(&mut c, 11, r, 0.0);
        set(&mut c, 12, r, 0.0);
    }
    // The short-cut: a one-cell corridor at row 8 from col 9 to col 14, speed 1.25, one row
    // below the start–goal line (row 9): its mouth is beside the start, not ahead of it.
    for k in 9..=14 {
        set(&mut c, k, 8, 1.25);
        set(&mut c, k, 7, 0.0);
        set(&mut c, k, 9, 0.0);
    }
    // The fast detour: rows 19–22 over the top.
    for k in 1..cols - 1 {
        for r in 19..=22 {
            set(&mut c, k, r, 3.5);
        }
    }
    // Maze-like inner walls on both sides.
    for r in 3..=15 {
        if r != 9 {
            set(&mut c, 5, r, 0.0);
            set(&mut c, 18, r, 0.0);
        }
    }
    for k in 1..=4 {
        set(&mut c, k, 15, 0.0);
    }
    for k in 19..=22 {
        set(&mut c, k, 15, 0.0);
    }
    Preset {
        name: "maze",
        cols,
        rows,
        cell_size: 4.0,
        cells: c,
        start: [7.5 * 4.0, 9.5 * 4.0, 0.0, 1.0],
        goal: Cell::new(16, 9),
        vehicle: Vehicle::Particle(Particle::default()),
        dt: 0.25,
    }
}

/// The "aircraft" preset.
pub fn aircraft() -> Preset {
    let (cols, rows) = (12, 13);
    let d = 2000.0;
    // Cost 6 everywhere but a cheap (cost 1) L-shaped lane one cell wide: south along column 1
    // from the start (1, 11) to row 2, then east along row 2 to the goal (10, 2). The geometric
    // channel turns inside the corner cell (1, 2), a quarter turn that would need r ≤ d/2 =
    // 750 m (r_min = 2023 m from the 20° bank side).
    let mut c = vec![6.0; cols * rows];
    for r in 2..=11 {
        c[r * cols + 1] = 1.0;
    }
    for k in 1..=10 {
        c[2 * cols + k] = 1.0;
    }
    Preset {
        name: "aircraft",
        cols,
        rows,
        cell_size: d,
        cells: c,
        start: [1.5 * d, 11.5 * d, -std::f64::consts::FRAC_PI_2, 85.0],
        goal: Cell::new(10, 2),
        vehicle: Vehicle::Aircraft(Aircraft::default()),
        dt: 2.0,
    }
}

/// Every preset, by name.
pub fn all() -> Vec<Preset> {
    vec![lanes(), maze(), aircraft()]
}
