//! The clarabel calls of the race line's convex problems (the minimum-curvature QP and the SCP
//! subproblems): quiet, an iteration cap, and the status read as a result.
//!
//! The SCP solves a sequence of subproblems with the **same sparsity pattern** (only values and
//! bounds change between iterations), so [`Cache`] keeps one clarabel solver per pattern and
//! refills it with `update_data`: the symbolic analysis (ordering, elimination tree) and the
//! workspace are made once instead of once per iteration. Presolve is off and structural zeros
//! are kept so that clarabel accepts the updates; if an update is refused (a different pattern)
//! a new solver is set up.

use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSettingsBuilder, DefaultSolution, DefaultSolver, IPSolver, SupportedConeT};

/// Interior-point tolerances of the SCP subproblems (gap and feasibility). Looser than
/// clarabel's 1e−8: a subproblem is only a model of the step, judged afterwards by the merit's
/// ratio test, and the convergence test reads the nonlinear defect, not the subproblem's.
pub const SUBPROBLEM_TOL: f64 = 1e-7;

fn settings(tol: f64) -> Result<DefaultSettings<f64>> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(100)
        .tol_gap_abs(tol)
        .tol_gap_rel(tol)
        .tol_feas(tol)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .build()
        .map_err(|e| Error::numerical(format!("clarabel settings: {e:?}")))
}

/// Interior-point tolerance of the minimum-curvature QP: the offsets to about 1e−6 m.
pub const QP_TOL: f64 = 1e-7;

/// Solve `min ½ xᵀPx + qᵀx  s.t.  Ax + s = b, s ∈ cones` (P upper triangular) once, at
/// [`QP_TOL`]. Returns the solution whatever its status (the caller decides
/// what a failure means); `what` names the problem in a setup error.
pub fn solve(
    p: &CscMatrix<f64>,
    q: &[f64],
    a: &CscMatrix<f64>,
    b: &[f64],
    cones: &[SupportedConeT<f64>],
    what: &str,
) -> Result<DefaultSolution<f64>> {
    let mut solver = DefaultSolver::new(p, q, a, b, cones, settings(QP_TOL)?)
        .map_err(|e| Error::numerical(format!("{what} setup failed: {e:?}")))?;
    solver.solve();
    Ok(solver.solution)
}

/// Solvers kept for re-use, keyed by a caller's pattern key (e.g. "with defect slacks").
#[derive(Default)]
pub struct Cache {
    solvers: Vec<(u64, DefaultSolver<f64>)>,
    /// Solvers set up (the rest of the solves re-used one).
    pub setups: usize,
    /// Interior-point iterations of the last solve.
    pub last_iterations: u32,
}

impl Cache {
    /// Solve like [`solve`] (at [`SUBPROBLEM_TOL`]), re-using the solver stored under `key` when
    /// the new data has its pattern.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        key: u64,
        p: &CscMatrix<f64>,
        q: Vec<f64>,
        a: &CscMatrix<f64>,
        b: Vec<f64>,
        cones: &[SupportedConeT<f64>],
        what: &str,
    ) -> Result<&DefaultSolution<f64>> {
        let slot = self.solvers.iter().position(|(k, _)| *k == key);
        let reused = match slot {
            Some(i) => self.solvers[i].1.update_data(p, &q, a, &b).is_ok(),
            None => false,
        };
        let i = if reused {
            slot.unwrap_or(0)
        } else {
            let solver = DefaultSolver::new(p, &q, a, &b, cones, settings(SUBPROBLEM_TOL)?)
                .map_err(|e| Error::numerical(format!("{what} setup failed: {e:?}")))?;
            self.setups += 1;
            match slot {
                Some(i) => {
                    self.solvers[i].1 = solver;
                    i
                }
                None => {
                    self.solvers.push((key, solver));
                    self.solvers.len() - 1
                }
            }
        };
        let solver = &mut self.solvers[i].1;
        solver.solve();
        self.last_iterations = solver.solution.iterations;
        Ok(&solver.solution)
    }
}

/// Whether clarabel's status is an acceptable solution (Solved or AlmostSolved, spec I21).
pub fn solved(sol: &DefaultSolution<f64>) -> bool {
    matches!(sol.status, clarabel::solver::SolverStatus::Solved | clarabel::solver::SolverStatus::AlmostSolved)
}
