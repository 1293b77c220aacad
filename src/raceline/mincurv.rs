//! The minimum-curvature line (spec §5.2 step 1), a convex QP solved with clarabel.
//!
//! Nodes `s_i = i·h` on the centre line, line points `P_i = c_i + n_i N_i` (N_i the left unit
//! normal). Minimise the discrete `Σ κ²`, `Σ_{i=1}^{N−1} ‖P_{i+1} − 2P_i + P_{i−1}‖²` (the 1/h⁴
//! factor is dropped; it does not move the optimum), subject to `|n_i| ≤ w` and the thesis'
//! start on the centre line, aligned: `n_0 = n_1 = 0`. The end is free.
//!
//! `P_{i+1} − 2P_i + P_{i−1} = r_i + M_i n` is affine in n. Written directly, the Hessian
//! `2 Σ M_iᵀM_i` (a squared second difference) has eigenvalues down to `(2π/N)⁴`, which makes
//! the interior-point iterations slow; the QP is therefore lifted: variables `(n, e)` with
//! `e_i = r_i + M_i n` as equalities and the well-conditioned objective `Σ ‖e_i‖²`.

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
    // Variables: n_0..n_{N}, then e_i (2 per interior node i = 1..N−1).
    let ne = 2 * (n - 2);
    let nvar = n + ne;
    let ecol = |i: usize, c: usize| n + 2 * (i - 1) + c;
    let p = CscMatrix::new_from_triplets(nvar, nvar, (n..nvar).collect(), (n..nvar).collect(), vec![2.0; ne]);
    let q = vec![0.0; nvar];
    let (mut ar, mut ac, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    // Zero cone: e_i − M_i n = r_i, and n_0 = n_1 = 0.
    for i in 1..n - 1 {
        let idx = [i - 1, i, i + 1];
        let coef = [1.0, -2.0, 1.0];
        for c in 0..2 {
            ar.push(row);
            ac.push(ecol(i, c));
            av.push(1.0);
            let mut r = 0.0;
            for a in 0..3 {
                let pt = &nodes[idx[a]];
                let nn = normal(pt);
                ar.push(row);
                ac.push(idx[a]);
                av.push(-coef[a] * nn[c]);
                r += coef[a] * if c == 0 { pt.x } else { pt.y };
            }
            b.push(r);
            row += 1;
        }
    }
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
    let a = CscMatrix::new_from_triplets(row, nvar, ar, ac, av);
    let cones = [ZeroConeT(n_zero), NonnegativeConeT(row - n_zero)];
    let sol = super::conic::solve(&p, &q, &a, &b, &cones, "the minimum-curvature QP")?;
    if !super::conic::solved(&sol) {
        return Err(Error::numerical(format!("the minimum-curvature QP was not solved ({:?})", sol.status)));
    }
    // Clip the solver's tolerance-level excursions so the line is exactly inside the track.
    let mut nvec: Vec<f64> = sol.x[..n].iter().map(|v| v.clamp(-half_width, half_width)).collect();
    nvec[0] = 0.0;
    nvec[1] = 0.0;
    Ok((nvec, sol.iterations))
}
