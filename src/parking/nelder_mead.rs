//! A deterministic Nelder–Mead simplex minimiser with restarts.
//!
//! Written here instead of taken from a crate: the one well-kept Rust implementation (argmin)
//! is not in this workspace's offline crate cache, and it would bring its executor framework,
//! error and timing dependencies (the latter needing extra wasm features) for ~80 lines of
//! arithmetic. The parking search also needs what a generic executor makes awkward: a hard
//! evaluation budget per call (so a warm re-plan during a drag stays within a frame budget),
//! restarts from the best vertex, and bit-for-bit determinism (no random numbers at all).
//!
//! Parameters are the dimension-adaptive ones of Gao & Han (2012), which keep the simplex
//! from collapsing in the 12- and 20-dimensional parking problems better than the classic
//! (1, 2, ½, ½).

/// Result of [`minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Minimum {
    pub x: Vec<f64>,
    pub f: f64,
    pub evaluations: usize,
}

/// Minimise `f` from `x0`, with initial simplex edge `step[i]` along coordinate i, using at
/// most `max_evals` evaluations. When the simplex has shrunk (spread of f below `ftol`
/// and of the vertices below `xtol`), it is rebuilt around the best point with half the
/// previous steps, until the budget is spent or a restart brings no improvement.
pub fn minimize(mut f: impl FnMut(&[f64]) -> f64, x0: &[f64], step: &[f64], max_evals: usize, ftol: f64, xtol: f64) -> Minimum {
    let n = x0.len();
    let nf = n as f64;
    let (alpha, beta, gamma, delta) = if n >= 2 {
        (1.0, 1.0 + 2.0 / nf, 0.75 - 0.5 / nf, 1.0 - 1.0 / nf)
    } else {
        (1.0, 2.0, 0.5, 0.5)
    };
    let mut evals = 0usize;
    let mut eval = |x: &[f64], evals: &mut usize| {
        *evals += 1;
        let v = f(x);
        if v.is_nan() {
            f64::INFINITY
        } else {
            v
        }
    };
    let mut best_x = x0.to_vec();
    let mut best_f = eval(x0, &mut evals);
    let mut scale = 1.0;
    let mut restarts_without_gain = 0;
    while evals < max_evals && restarts_without_gain < 2 {
        // Build the simplex around the best point.
        let mut pts: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        let mut vals: Vec<f64> = Vec::with_capacity(n + 1);
        pts.push(best_x.clone());
        vals.push(best_f);
        for i in 0..n {
            if evals >= max_evals {
                break;
            }
            let mut p = best_x.clone();
            p[i] += scale * step[i];
            vals.push(eval(&p, &mut evals));
            pts.push(p);
        }
        if pts.len() < n + 1 {
            break;
        }
        let start_best = best_f;
        let mut order: Vec<usize> = (0..=n).collect();
        loop {
            order.sort_by(|&a, &b| vals[a].total_cmp(&vals[b]));
            let (ib, iw, isw) = (order[0], order[n], order[n - 1]);
            let spread_f = vals[iw] - vals[ib];
            let spread_x = pts
                .iter()
                .map(|p| p.iter().zip(&pts[ib]).zip(step).map(|((a, b), s)| ((a - b) / s).abs()).fold(0.0, f64::max))
                .fold(0.0, f64::max);
            if evals >= max_evals || (spread_f.abs() <= ftol * (1.0 + vals[ib].abs()) && spread_x <= xtol) {
                break;
            }
            // Centroid of all but the worst.
            let mut c = vec![0.0; n];
            for &k in &order[..n] {
                for (ci, pi) in c.iter_mut().zip(&pts[k]) {
                    *ci += pi / nf;
                }
            }
            let along = |t: f64| -> Vec<f64> { c.iter().zip(&pts[iw]).map(|(ci, wi)| ci + t * (ci - wi)).collect() };
            let xr = along(alpha);
            let fr = eval(&xr, &mut evals);
            if fr < vals[ib] {
                let xe = along(alpha * beta);
                let fe = eval(&xe, &mut evals);
                if fe < fr {
                    pts[iw] = xe;
                    vals[iw] = fe;
                } else {
                    pts[iw] = xr;
                    vals[iw] = fr;
                }
            } else if fr < vals[isw] {
                pts[iw] = xr;
                vals[iw] = fr;
            } else {
                let (xc, fc) = if fr < vals[iw] {
                    let xc = along(alpha * gamma);
                    let fc = eval(&xc, &mut evals);
                    (xc, fc)
                } else {
                    let xc = along(-gamma);
                    let fc = eval(&xc, &mut evals);
                    (xc, fc)
                };
                if fc < vals[iw].min(fr) {
                    pts[iw] = xc;
                    vals[iw] = fc;
                } else {
                    // Shrink towards the best vertex.
                    let xb = pts[ib].clone();
                    for k in 0..=n {
                        if k == ib || evals >= max_evals {
                            continue;
                        }
                        for (pi, bi) in pts[k].iter_mut().zip(&xb) {
                            *pi = bi + delta * (*pi - bi);
                        }
                        vals[k] = eval(&pts[k].clone(), &mut evals);
                    }
                }
            }
        }
        let ib = (0..=n).min_by(|&a, &b| vals[a].total_cmp(&vals[b])).unwrap_or(0);
        if vals[ib] < best_f {
            best_f = vals[ib];
            best_x = pts[ib].clone();
        }
        if best_f < start_best - ftol * (1.0 + best_f.abs()) {
            restarts_without_gain = 0;
        } else {
            restarts_without_gain += 1;
        }
        scale *= 0.5;
    }
    Minimum { x: best_x, f: best_f, evaluations: evals }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rosenbrock_4d() {
        let f = |x: &[f64]| (0..3).map(|i| 100.0 * (x[i + 1] - x[i] * x[i]).powi(2) + (1.0 - x[i]).powi(2)).sum::<f64>();
        let m = minimize(f, &[-1.2, 1.0, -1.2, 1.0], &[0.5; 4], 20_000, 1e-14, 1e-10);
        assert!(m.f < 1e-8, "{m:?}");
        for xi in &m.x {
            assert!((xi - 1.0).abs() < 1e-3);
        }
        // Deterministic: the same run gives the same bits.
        let m2 = minimize(f, &[-1.2, 1.0, -1.2, 1.0], &[0.5; 4], 20_000, 1e-14, 1e-10);
        assert_eq!(m, m2);
    }
}
