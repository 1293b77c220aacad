//! Second-order pieces of the MF car's SQP (spec §5.4): the per-interval block of the
//! Lagrangian Hessian by central differences, and a positive-semidefinite approximation of it
//! (each eigenvalue replaced by its absolute value) so that the subproblem stays a convex QP for
//! clarabel. (Clipping the negative eigenvalues to zero, as the spec's prototype did, leaves
//! directions without curvature in which the step runs to a corner of the trust region and
//! zig-zags: on the ellipse at ds 4 it needed about twice the iterations to reach 18.2609 s.)
//!
//! Interval i contributes `ℓ_i(z_i) = Δt_i − y_iᵀ Φ_i + μ_iᵀ α(x_i, u_i)` (z_i = (x_i, u_i) in
//! scaled variables, `y_i` the duals of its dynamics rows, μ_i the net duals of its slip rows,
//! both from clarabel's last accepted subproblem, KKT `Px + q + Aᵀz = 0`); the block is `∇²ℓ_i`.

// Fixed-size symmetric matrices read best with explicit indices.
#![allow(clippy::needless_range_loop)]

/// Largest block (5 states + 2 inputs).
pub const MAX: usize = 7;

/// A symmetric block (only the leading `n × n` part is used).
pub type Block = [[f64; MAX]; MAX];

/// The Hessian of `f` at the origin of its `n` (scaled) arguments by central differences with
/// step `e`: `(f(+e_j+e_k) − f(+e_j−e_k) − f(−e_j+e_k) + f(−e_j−e_k))/(4e²)` off the diagonal,
/// `(f(+e_j) − 2f(0) + f(−e_j))/e²` on it. `None` if a value is not finite.
pub fn central(n: usize, e: f64, f: &mut dyn FnMut(&[f64; MAX]) -> f64) -> Option<Block> {
    let mut h = [[0.0; MAX]; MAX];
    let mut z = [0.0; MAX];
    let f0 = f(&z);
    if !f0.is_finite() {
        return None;
    }
    for j in 0..n {
        z[j] = e;
        let fp = f(&z);
        z[j] = -e;
        let fm = f(&z);
        z[j] = 0.0;
        h[j][j] = (fp - 2.0 * f0 + fm) / (e * e);
        for k in j + 1..n {
            let mut v = 0.0;
            for (sj, sk, w) in [(e, e, 1.0), (e, -e, -1.0), (-e, e, -1.0), (-e, -e, 1.0)] {
                z[j] = sj;
                z[k] = sk;
                v += w * f(&z);
            }
            z[j] = 0.0;
            z[k] = 0.0;
            h[j][k] = v / (4.0 * e * e);
            h[k][j] = h[j][k];
        }
    }
    if h.iter().flatten().all(|v| v.is_finite()) {
        Some(h)
    } else {
        None
    }
}

/// The "absolute value" of the symmetric leading `n × n` block of `a`: the same eigenvectors,
/// each eigenvalue λ replaced by |λ| (cyclic Jacobi rotations). Positive semidefinite, and
/// equal to `a` where `a` already is.
pub fn abs_psd(a: &Block, n: usize) -> Block {
    let mut m = *a;
    let mut v = [[0.0; MAX]; MAX];
    for i in 0..n {
        v[i][i] = 1.0;
    }
    let scale = (0..n).map(|i| m[i][i].abs()).fold(0.0, f64::max).max(1e-300);
    for _sweep in 0..50 {
        let off: f64 = (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).map(|(i, j)| m[i][j] * m[i][j]).sum();
        if off.sqrt() <= 1e-15 * scale {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if m[p][q].abs() <= 1e-300 {
                    continue;
                }
                let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (mkp, mkq) = (m[k][p], m[k][q]);
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for k in 0..n {
                    let (mpk, mqk) = (m[p][k], m[q][k]);
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k][p], v[k][q]);
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let mut out = [[0.0; MAX]; MAX];
    for k in 0..n {
        let lam = m[k][k].abs();
        if lam == 0.0 {
            continue;
        }
        for i in 0..n {
            for j in 0..n {
                out[i][j] += lam * v[i][k] * v[j][k];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn central_differences_of_a_quadratic_are_exact() {
        // f = ½ zᵀ Q z + z0 z1 z2 (the cubic term has zero Hessian at 0)
        let q = [[2.0, 0.5, 0.0], [0.5, -1.0, 0.3], [0.0, 0.3, 4.0]];
        let h = central(3, 1e-3, &mut |z| {
            let mut s = z[0] * z[1] * z[2];
            for i in 0..3 {
                for j in 0..3 {
                    s += 0.5 * q[i][j] * z[i] * z[j];
                }
            }
            s
        })
        .unwrap();
        for i in 0..3 {
            for j in 0..3 {
                assert!((h[i][j] - q[i][j]).abs() < 1e-6, "{i} {j}: {}", h[i][j]);
            }
        }
    }

    #[test]
    fn absolute_value_flips_the_negative_eigenvalue() {
        // eigenvalues 3 and −1 of [[1, 2], [2, 1]], eigenvectors (1, 1)/√2 and (1, −1)/√2:
        // |A| = 1.5 [[1, 1], [1, 1]] + 0.5 [[1, −1], [−1, 1]] = [[2, 1], [1, 2]].
        let mut a = [[0.0; MAX]; MAX];
        a[0] = [1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        a[1] = [2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        a[2][2] = 5.0;
        let c = abs_psd(&a, 3);
        for (i, j, want) in [(0, 0, 2.0), (0, 1, 1.0), (1, 1, 2.0), (2, 2, 5.0), (0, 2, 0.0)] {
            assert!((c[i][j] - want).abs() < 1e-12, "{i} {j}: {}", c[i][j]);
        }
    }
}
