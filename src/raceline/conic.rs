//! One clarabel call for the race line's convex problems (the minimum-curvature QP and the SCP
//! subproblems): default settings, quiet, an iteration cap, and the status read as a result.

use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolution, DefaultSolver, IPSolver, SupportedConeT};

/// Solve `min ½ xᵀPx + qᵀx  s.t.  Ax + s = b, s ∈ cones` (P upper triangular). Returns the
/// solution whatever its status (the caller decides what a failure means); `what` names the
/// problem in a setup error.
pub fn solve(
    p: &CscMatrix<f64>,
    q: &[f64],
    a: &CscMatrix<f64>,
    b: &[f64],
    cones: &[SupportedConeT<f64>],
    what: &str,
) -> Result<DefaultSolution<f64>> {
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(100)
        .build()
        .map_err(|e| Error::numerical(format!("clarabel settings: {e:?}")))?;
    let mut solver = DefaultSolver::new(p, q, a, b, cones, settings)
        .map_err(|e| Error::numerical(format!("{what} setup failed: {e:?}")))?;
    solver.solve();
    Ok(solver.solution)
}

/// Whether clarabel's status is an acceptable solution (Solved or AlmostSolved, spec I21).
pub fn solved(sol: &DefaultSolution<f64>) -> bool {
    matches!(sol.status, clarabel::solver::SolverStatus::Solved | clarabel::solver::SolverStatus::AlmostSolved)
}
