//! Speed bounds on the edges of a tile and curvature bounds of its cells (spec §3.5, (15)).
//!
//! Edge k lies between cells c_k and c_{k+1} of the tile `(c_0 = j0, c_1 = j1, …, c_L)`, and the
//! cell crossed from edge k to edge k+1 is c_{k+1}. The recursion runs backwards from the final
//! edge F = L − 1 (erratum Q12 of the spec: direction as reconstructed there):
//!
//! * v̄_F = min(v^max_{c_F}, v^max_{c_{F+1}}), v_F = v_min;
//! * across parallel edges (path length ≥ d, v² can change by 2εf_lon d):
//!   v̄_k = min(v^max_{c_k}, v^max_{c_{k+1}}, √(v̄_{k+1}² + 2εf_lon d)),
//!   v_k = max(v_min, √max(0, v_{k+1}² − 2εf_lon d));
//! * across adjacent edges (no speed change guaranteed): v̄_k = min(v^max_{c_k}, v^max_{c_{k+1}}, v̄_{k+1}),
//!   v_k = max(v_min, v_{k+1});
//! * [DESIGN] a cell crossed between adjacent edges (a quarter turn) also caps v̄ on both its
//!   edges at the turn speed v_turn = √(f_lat √(1 − ε²) · d/2), the speed whose radius (15) is
//!   d/2: a corner can then be taken from anywhere on its entry edge instead of only from a
//!   thin, pre-aligned sliver of states (with v̄ = 2.5, d = 4 the radius would be 6.25 > d), which
//!   the linearised MPC rarely hits. This only shrinks the speed intervals (still inner sets);
//! * an empty interval v_k > v̄_k makes the tile infeasible (A = ∞, without any MPC);
//! * curvature of cell c_{k+1}, k = 1 … F−1: κ_k = f_lat √(1 − ε²) / max(v̄_k, v̄_{k+1})² (15).

/// Speed and curvature bounds of one tile, indexed by edge k = 0 … F (entries of edge 0 are
/// meaningful only when the tile has an entry edge).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedBounds {
    /// Upper speed bound v̄_k on edge k.
    pub upper: Vec<f64>,
    /// Lower speed bound v_k on edge k.
    pub lower: Vec<f64>,
    /// Curvature bound κ_k of cell c_{k+1}, for k = 1 … F−1 (index k; entries 0 and F unused, 0).
    pub kappa: Vec<f64>,
}

/// The first edge whose speed interval is empty, or the bounds.
///
/// `vmax[i]` is the speed limit of cell c_i (i = 0 … L; `vmax[0]` is ignored for a start tile),
/// `parallel[k]` (k = 1 … F−1) says whether cell c_{k+1} is crossed between parallel edges.
pub fn speed_bounds(
    vmax: &[f64],
    parallel: &[bool],
    v_min: f64,
    f_lat: f64,
    f_lon: f64,
    eps: f64,
    d: f64,
) -> std::result::Result<SpeedBounds, usize> {
    let l = vmax.len().saturating_sub(1);
    let f = l.saturating_sub(1);
    let mut upper = vec![0.0; f + 1];
    let mut lower = vec![v_min; f + 1];
    let gain = 2.0 * eps * f_lon * d;
    upper[f] = vmax[f].min(vmax[l]);
    lower[f] = v_min;
    if lower[f] > upper[f] {
        return Err(f);
    }
    let v_turn = turn_speed(f_lat, eps, d);
    for k in (1..f).rev() {
        let cells = vmax[k].min(vmax[k + 1]);
        if !parallel.get(k).copied().unwrap_or(false) {
            upper[k + 1] = upper[k + 1].min(v_turn);
            if lower[k + 1] > upper[k + 1] {
                return Err(k + 1);
            }
        }
        if parallel.get(k).copied().unwrap_or(false) {
            upper[k] = cells.min((upper[k + 1] * upper[k + 1] + gain).sqrt());
            lower[k] = v_min.max((lower[k + 1] * lower[k + 1] - gain).max(0.0).sqrt());
        } else {
            upper[k] = cells.min(upper[k + 1]);
            lower[k] = v_min.max(lower[k + 1]);
        }
        if lower[k] > upper[k] {
            return Err(k);
        }
    }
    if f >= 1 {
        // Edge 0 (the entry edge; the start point for a start tile): the speed in cell c_1.
        upper[0] = vmax[0].min(vmax[1]);
    }
    let mut kappa = vec![0.0; f + 1];
    let lat = f_lat * (1.0 - eps * eps).max(0.0).sqrt();
    for k in 1..f {
        let v = upper[k].max(upper[k + 1]);
        kappa[k] = lat / (v * v);
    }
    Ok(SpeedBounds { upper, lower, kappa })
}

/// The turn speed √(f_lat √(1 − ε²) · d/2): radius d/2 under (15).
pub fn turn_speed(f_lat: f64, eps: f64, d: f64) -> f64 {
    (f_lat * (1.0 - eps * eps).max(0.0).sqrt() * d / 2.0).sqrt()
}

/// Curvature bound (15) for a speed bound v̄: f_lat √(1 − ε²) / v̄².
pub fn curvature_bound(v_bar: f64, f_lat: f64, eps: f64) -> f64 {
    f_lat * (1.0 - eps * eps).max(0.0).sqrt() / (v_bar * v_bar)
}

/// The aircraft's symmetric curvature bound g·tan(min(|φ_min|, |φ_max|)) / v_cr² (§2.3).
pub fn aircraft_curvature(g: f64, phi_min: f64, phi_max: f64, v_cr: f64) -> f64 {
    g * phi_min.abs().min(phi_max.abs()).tan() / (v_cr * v_cr)
}
