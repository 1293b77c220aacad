//! The bound panel (spec §2.7, §3.5, §9): the a-priori guarantees of the replanning methods
//! for the unicycle, from the noise bounds (N, N_θ), the period T and the reference's V_m,
//! V_M, A_M.
//!
//! Method A uses the **corrected** bound set of spec §2.7(c), derived by the spec's authors:
//! the printed Corollary 1 (4.8)–(4.9) is dimensionally inconsistent and violated in
//! simulation (erratum 18), so it is never used here except for its condition χ < 1, which is
//! shown for reference. The constants of §2.7(c) are sups over the phase τ ∈ [0, T) of sums
//! of λ-terms at qT + τ; [`Constants::compute`] evaluates them numerically (table:
//! M0 = 1.5, ℓ1 = 0.58075, m1 = 35/32, μ1 = 1.17837, m2 = 945/256, μ2 = 3.75480,
//! K = 3.22524).
//!
//! Method B (unicycle, l = 1) uses the sharper bound of §3.5 with the a-priori speed bound v̄,
//! and Theorem 4's generic bound.

use super::hermite::HermiteBasis;
use super::transition::lambda_jet;

/// The phase-sup constants of spec §2.7(c) (dimensionless; T = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constants {
    /// sup Σ λ(qT+τ).
    pub m0: f64,
    /// sup Σ λ(qT+τ)(qT+τ)/T.
    pub l1: f64,
    /// T sup Σ |λ′(qT+τ)|.
    pub m1: f64,
    /// sup Σ |λ′(qT+τ)|(qT+τ).
    pub mu1: f64,
    /// T² sup Σ |λ″(qT+τ)|.
    pub m2: f64,
    /// T sup Σ |λ″(qT+τ)|(qT+τ).
    pub mu2: f64,
    /// K = μ1 + M0 + m1/2.
    pub k: f64,
}

impl Constants {
    /// Evaluate the sups on a grid of `grid` phases (λ of (4.4), support 2T).
    pub fn compute(grid: usize) -> Self {
        let grid = grid.max(2);
        let mut c = Constants { m0: 0.0, l1: 0.0, m1: 0.0, mu1: 0.0, m2: 0.0, mu2: 0.0, k: 0.0 };
        for i in 0..grid {
            let tau = i as f64 / grid as f64;
            let mut s = [0.0; 6];
            for q in 0..2 {
                let x = q as f64 + tau;
                let l = lambda_jet(x, 2.0);
                s[0] += l[0];
                s[1] += l[0] * x;
                s[2] += l[1].abs();
                s[3] += l[1].abs() * x;
                s[4] += l[2].abs();
                s[5] += l[2].abs() * x;
            }
            c.m0 = c.m0.max(s[0]);
            c.l1 = c.l1.max(s[1]);
            c.m1 = c.m1.max(s[2]);
            c.mu1 = c.mu1.max(s[3]);
            c.m2 = c.m2.max(s[4]);
            c.mu2 = c.mu2.max(s[5]);
        }
        c.k = c.mu1 + c.m0 + 0.5 * c.m1;
        c
    }
}

/// What the bounds are computed from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundInputs {
    /// N: bound on ‖(ηx, ηy)‖.
    pub n: f64,
    /// N_θ: bound on |ηθ|.
    pub n_theta: f64,
    /// T.
    pub period: f64,
    /// V_m: smallest reference speed.
    pub v_min: f64,
    /// V_M: largest reference speed.
    pub v_max: f64,
    /// A_M: bound on ‖γ̈0‖.
    pub a_max: f64,
}

/// Method A's bounds (spec §2.7(c)). Bounds that need `V2 < V_m` are `None` otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvexBounds {
    /// χ = (83/32) T N_θ, the printed Corollary 1's condition (shown for reference only).
    pub chi: f64,
    /// K N_θ T, the corrected condition.
    pub k_nt: f64,
    /// K N_θ T < 1: the corrected bounds apply.
    pub valid: bool,
    /// V1 ≥ sup ‖γ_i − γ0‖.
    pub v1: f64,
    /// V2 ≥ sup ‖γ̇_i − γ̇0‖.
    pub v2: f64,
    /// V3 ≥ sup ‖γ̈_i − γ̈0‖.
    pub v3: f64,
    /// Ep = S N_θ T²/2 + N T, the position error at a replanning instant.
    pub ep: f64,
    /// V1 + Ep ≥ tracking error.
    pub tracking: f64,
    /// N_θ T + asin(V2/V_m) ≥ heading error (when V2 < V_m).
    pub heading: Option<f64>,
    /// Input bounds v ∈ [V_m − V2, V_M + V2].
    pub speed_range: [f64; 2],
    /// |ω| ≤ (A_M + V3)/(V_m − V2) (when V2 < V_m).
    pub omega: Option<f64>,
    /// V2 ≥ V_m: the planned speed may reach 0 (red badge of §9).
    pub speed_may_vanish: bool,
}

/// Method B's bounds (unicycle, l = 1; spec §3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterativeBounds {
    /// The a-priori speed bound v̄ (when 0.9375 N_θ T < 1).
    pub speed_a_priori: Option<f64>,
    /// The sharper tracking bound with the a-priori v̄.
    pub tracking_a_priori: Option<f64>,
    /// The sharper tracking bound with the observed sup of v (filled in after the run).
    pub tracking_a_posteriori: Option<f64>,
    /// Theorem 4's generic bound (L_ψ0 + C(T) L_ψ)(e^{L_f T} − 1) N / L_f, loose.
    pub generic: Option<f64>,
}

/// Method A's bounds.
pub fn convex(b: &BoundInputs, c: &Constants) -> ConvexBounds {
    let (n, nt, t) = (b.n, b.n_theta, b.period);
    let k_nt = c.k * nt * t;
    let valid = k_nt < 1.0;
    let v2 = if valid { (k_nt * b.v_max + c.m1 * n) / (1.0 - k_nt) } else { f64::INFINITY };
    let s = b.v_max + v2;
    let ep = s * nt * t * t / 2.0 + n * t;
    let v1 = c.m0 * ep + c.l1 * nt * t * t * s;
    let m0nt = c.m0 * nt * t;
    let v3 = if valid && m0nt < 1.0 {
        (s * nt * (c.m2 / 2.0 + c.mu2 + 2.0 * c.m1) + c.m2 * n / t + c.m0 * nt * t * b.a_max) / (1.0 - m0nt)
    } else {
        f64::INFINITY
    };
    let ok = valid && v2 < b.v_min;
    ConvexBounds {
        chi: 83.0 / 32.0 * t * nt,
        k_nt,
        valid,
        v1,
        v2,
        v3,
        ep,
        tracking: v1 + ep,
        heading: ok.then(|| nt * t + (v2 / b.v_min).asin()),
        speed_range: [b.v_min - v2, b.v_max + v2],
        omega: ok.then(|| (b.a_max + v3) / (b.v_min - v2)),
        speed_may_vanish: !ok,
    }
}

/// The sharper Method B tracking bound of §3.5 for a speed bound `vbar` (n = 2).
pub fn iterative_tracking(b: &BoundInputs, vbar: f64) -> f64 {
    let (n, nt, t) = (b.n, b.n_theta, b.period);
    let basis = HermiteBasis::new(2, t);
    let p = vbar * nt * t * t / 2.0 + n * t;
    let grid = 400;
    (1..=grid)
        .map(|i| {
            let tau = t * i as f64 / grid as f64;
            vbar * nt * tau * tau / 2.0
                + n * tau
                + basis.eval(0, 0, tau) * p
                + basis.eval(1, 0, tau) * b.v_max * nt * t
                + basis.eval(2, 0, tau) * b.a_max * nt * t
        })
        .fold(0.0, f64::max)
}

/// Theorem 4's generic bound of spec §3.5 for the unicycle (n = 2):
/// `(L_ψ0 + C(T) L_ψ)(e^{L_f T} − 1) N_full / L_f` with L_ψ0 = 1, `C(T) = sup ‖(A_{T,0}, A_{T,1},
/// A_{T,2})‖₂`, `L_ψ = max(1, √(V_M² + A_M²))`, `N_full = √(N² + N_θ²)` (the full state-noise
/// bound, erratum 25) and the Lipschitz constant `L_f = sup |v|` given as `lf`. With the observed
/// sup |v| = 2.59 of the constant-bias run at the thesis's parameters this is the spec's 9.5
/// (9.4); the panel's a-priori form uses the a-priori v̄ (5.37 there: 78.8).
pub fn iterative_generic(b: &BoundInputs, lf: f64) -> f64 {
    let t = b.period;
    let basis = HermiteBasis::new(2, t);
    let c_t = (0..=200)
        .map(|i| {
            let tau = t * i as f64 / 200.0;
            (0..=2).map(|k| basis.eval(k, 0, tau).powi(2)).sum::<f64>().sqrt()
        })
        .fold(0.0, f64::max);
    let l_psi = 1f64.max(b.v_max.hypot(b.a_max));
    let n_full = b.n.hypot(b.n_theta);
    let lf = lf.max(1e-12);
    (1.0 + c_t * l_psi) * ((lf * t).exp_m1()) * n_full / lf
}

/// Method B's a-priori bounds (the a-posteriori one needs the run's speed).
pub fn iterative(b: &BoundInputs) -> IterativeBounds {
    let (n, nt, t) = (b.n, b.n_theta, b.period);
    let den = 1.0 - 0.9375 * nt * t;
    let vbar = (den > 0.0)
        .then(|| (b.v_max + 1.875 * n + b.v_max * nt * t + 0.0678 * b.a_max * nt * t * t) / den);
    let generic = vbar.map(|lf| iterative_generic(b, lf));
    IterativeBounds {
        speed_a_priori: vbar,
        tracking_a_priori: vbar.map(|v| iterative_tracking(b, v)),
        tracking_a_posteriori: None,
        generic,
    }
}
