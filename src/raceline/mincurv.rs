//! The minimum-curvature line (spec §5.2 step 1), a convex QP solved with clarabel.
//!
//! Nodes `s_i = i·h` on the centre line, line points `P_i = c_i + n_i N_i` (N_i the left unit
//! normal). Minimise the discrete `Σ κ²`, `Σ_{i=1}^{N−1} ‖P_{i+1} − 2P_i + P_{i−1}‖²` (the 1/h⁴
//! factor is dropped; it does not move the optimum), subject to `|n_i| ≤ w − margin` and the
//! thesis' start on the centre line, aligned: `n_0 = n_1 = 0`. The end is free. Since
//! `P_{i+1} − 2P_i + P_{i−1} = r_i + M_i n` is affine in n, the Hessian `2 Σ M_iᵀM_i` is
//! pentadiagonal.

use super::track::TrackPoint;
use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{NonnegativeConeT, ZeroConeT};

/// The minimum-curvature offsets `n_i` at the given centre-line nodes, and clarabel's
/// iteration count.
pub fn solve(nodes: &[TrackPoint], half_width: f64) -> Result<(Vec<f64>, u32)> {
    let n = nodes.len();
    if n < 4 {
        return Err(Error::invalid("the minimum-curvature line needs at least 4 nodes"));
    }
    let normal = |p: &TrackPoint| {
        let (s, c) = p.psi.sin_cos();
        [-s, c]
    };
    // Upper-triangular Hessian entries (j ≤ k) and linear term.
    let mut hess = vec![[0.0f64; 3]; n]; // hess[j][d] = P[j][j + d]
    let mut q = vec![0.0; n];
    for i in 1..n - 1 {
        let idx = [i - 1, i, i + 1];
        let coef = [1.0, -2.0, 1.0];
        let mut cols = [[0.0; 2]; 3];
        let mut r = [0.0; 2];
        for a in 0..3 {
            let p = &nodes[idx[a]];
            let nn = normal(p);
            cols[a] = [coef[a] * nn[0], coef[a] * nn[1]];
            r[0] += coef[a] * p.x;
            r[1] += coef[a] * p.y;
        }
        for a in 0..3 {
            for b in a..3 {
                let v = 2.0 * (cols[a][0] * cols[b][0] + cols[a][1] * cols[b][1]);
                hess[idx[a]][b - a] += v;
            }
            q[idx[a]] += 2.0 * (cols[a][0] * r[0] + cols[a][1] * r[1]);
        }
    }
    let (mut pr, mut pc, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for (j, row) in hess.iter().enumerate() {
        for (d, v) in row.iter().enumerate() {
            if j + d < n && *v != 0.0 {
                pr.push(j);
                pc.push(j + d);
                pv.push(*v);
            }
        }
    }
    let p = CscMatrix::new_from_triplets(n, n, pr, pc, pv);
    let (mut ar, mut ac, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (row, col) in [0usize, 1].iter().enumerate() {
        ar.push(row);
        ac.push(*col);
        av.push(1.0);
        b.push(0.0);
    }
    let mut row = 2;
    for j in 0..n {
        for sgn in [1.0, -1.0] {
            ar.push(row);
            ac.push(j);
            av.push(sgn);
            b.push(half_width);
            row += 1;
        }
    }
    let a = CscMatrix::new_from_triplets(row, n, ar, ac, av);
    let cones = [ZeroConeT(2), NonnegativeConeT(row - 2)];
    let sol = super::conic::solve(&p, &q, &a, &b, &cones, "the minimum-curvature QP")?;
    if !super::conic::solved(&sol) {
        return Err(Error::numerical(format!("the minimum-curvature QP was not solved ({:?})", sol.status)));
    }
    // Clip the solver's tolerance-level excursions so the line is exactly inside the track.
    let mut nvec: Vec<f64> = sol.x.iter().map(|v| v.clamp(-half_width, half_width)).collect();
    nvec[0] = 0.0;
    nvec[1] = 0.0;
    Ok((nvec, sol.iterations))
}
