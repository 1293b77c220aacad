//! The minimum-curvature line (spec §5.2 step 1), a convex QP solved with clarabel.
//!
//! Nodes `s_i = i·h` on the centre line, line points `P_i = c_i + n_i N_i` (N_i the left unit
//! normal). Minimise the discrete `Σ κ²`, `Σ_{i=1}^{N−1} ‖P_{i+1} − 2P_i + P_{i−1}‖²` (the 1/h⁴
//! factor is dropped; it does not move the optimum), subject to `|n_i| ≤ w` and the thesis'
//! start on the centre line, aligned: `n_0 = n_1 = 0`. The end is free.
//!
//! `P_{i+1} − 2P_i + P_{i−1} = r_i + M_i n` is affine in n, so the objective is
//! `nᵀ(Σ M_iᵀM_i) n + 2 Σ r_iᵀM_i n` (+ const) with a **pentadiagonal** Hessian (M_i touches
//! n_{i−1}, n_i, n_{i+1}), assembled band by band: N + 1 variables, 2 equalities, 2(N + 1)
//! bounds. (An earlier lifted form with `e_i = r_i + M_i n` as extra variables had a KKT system
//! about 2.3 times larger and took as many interior-point iterations — 13 against 14 on the
//! flower at ds 2 — so it was about 3 times slower.)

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
    // The bands of P (upper triangle: offsets 0, 1, 2) and q.
    let mut band = vec![[0.0f64; 3]; n];
    let mut q = vec![0.0; n];
    for i in 1..n - 1 {
        let idx = [i - 1, i, i + 1];
        let coef = [1.0, -2.0, 1.0];
        for c in 0..2 {
            let mut m = [0.0; 3];
            let mut r = 0.0;
            for a in 0..3 {
                let pt = &nodes[idx[a]];
                m[a] = coef[a] * normal(pt)[c];
                r += coef[a] * if c == 0 { pt.x } else { pt.y };
            }
            for a in 0..3 {
                q[idx[a]] += 2.0 * m[a] * r;
                for b2 in a..3 {
                    band[idx[a]][b2 - a] += 2.0 * m[a] * m[b2];
                }
            }
        }
    }
    let (mut pr, mut pc, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for (i, row) in band.iter().enumerate() {
        for (d, v) in row.iter().enumerate().take(n - i) {
            pr.push(i);
            pc.push(i + d);
            pv.push(*v);
        }
    }
    let p = CscMatrix::new_from_triplets(n, n, pr, pc, pv);
    let (mut ar, mut ac, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    for col in [0usize, 1] {
        ar.push(row);
        ac.push(col);
        av.push(1.0);
        b.push(0.0);
        row += 1;
    }
    let n_zero = row;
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
    let cones = [ZeroConeT(n_zero), NonnegativeConeT(row - n_zero)];
    let sol = super::conic::solve(&p, &q, &a, &b, &cones, "the minimum-curvature QP")?;
    if !super::conic::solved(&sol) {
        return Err(Error::numerical(format!("the minimum-curvature QP was not solved ({:?})", sol.status)));
    }
    let mut nvec: Vec<f64> = sol.x[..n].iter().map(|v| v.clamp(-half_width, half_width)).collect();
    nvec[0] = 0.0;
    nvec[1] = 0.0;
    Ok((nvec, sol.iterations))
}
