//! Vehicle models in the spatial (Frenet) form of spec §2.3, with arc length `s` along the
//! centre line as the independent variable.
//!
//! * **Point mass** (spec §5.3 "pm"): state `(n, ξ, v)`, input `(at, an)` (tangential and normal
//!   acceleration), friction circle `at² + an² ≤ aMax²`:
//!   `Sf = (1 − nκ)/(v cos ξ)`, `n′ = Sf v sin ξ`, `ξ′ = Sf an/v − κ`, `v′ = Sf at`.
//! * **Bicycle** (spec §1.2, exactly Appendix A's simplified model): state `(n, ξ, vx, vy, r)`,
//!   input `(ax, δ)`:
//!   `Sf = (1 − nκ)/(vx cos ξ − vy sin ξ)`, `n′ = Sf (vx sin ξ + vy cos ξ)`, `ξ′ = Sf r − κ`,
//!   `vx′ = Sf ax`, `vy′ = Sf ((Fyr + Fyf cos δ)/m − r vx)`, `r′ = Sf (lf Fyf cos δ − lr Fyr)/Jz`,
//!   slip angles `αf = atan((vy + lf r)/vx) − δ`, `αr = atan((vy − lr r)/vx)` (§1.1, the code's
//!   sign; eq. 2.1 has the opposite sign, FIX), lateral acceleration `ay = (Fyr + Fyf cos δ)/m`.
//!   - linear tyres `Fy = −C α` (§1.4), limited by the g-g circle `ax² + ay² ≤ aMax²`;
//!   - Magic Formula tyres with load transfer and the friction ellipse (§1.5), limited by the
//!     slip bounds `|α| ≤ 0.175` and `D ≥ 0` (which is an exact bound on `ax`, see
//!     [`MagicFormula::ax_range`]).
//!
//! States are stored in `[f64; 5]` for both models (the point mass uses the first three).

// Row-by-row matrix assembly and fixed-size state vectors read best with explicit indices.
#![allow(clippy::needless_range_loop)]

/// Standard gravity (m/s², Modelica `g_n`).
pub const G: f64 = 9.80665;
/// Slots of the state vector.
pub const N: usize = 0;
/// Heading error ξ = ψ − ψt.
pub const XI: usize = 1;
/// Speed (point mass) or longitudinal body velocity vx (bicycle).
pub const V: usize = 2;
/// Lateral body velocity vy (bicycle).
pub const VY: usize = 3;
/// Yaw rate r (bicycle).
pub const R: usize = 4;

/// A state in the Frenet frame.
pub type State = [f64; 5];
/// An input: `(at, an)` for the point mass, `(ax, δ)` for the bicycle.
pub type Input = [f64; 2];

/// Chassis parameters of the bicycle (Table 4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chassis {
    /// Mass m (kg).
    pub m: f64,
    /// Yaw inertia Jz (kg m²).
    pub jz: f64,
    /// CG to front axle lf (m).
    pub lf: f64,
    /// CG to rear axle lr (m).
    pub lr: f64,
}

impl Default for Chassis {
    /// m 1550 kg, Jz 2800 kg m², lf 1.33 m, lr 1.43 m.
    fn default() -> Self {
        Self { m: 1550.0, jz: 2800.0, lf: 1.33, lr: 1.43 }
    }
}

impl Chassis {
    /// Wheelbase L = lf + lr.
    pub fn wheelbase(&self) -> f64 {
        self.lf + self.lr
    }
}

/// Linear tyres `Fy = −C α` (Table 4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTyres {
    /// Front cornering stiffness (N/rad).
    pub cf: f64,
    /// Rear cornering stiffness (N/rad).
    pub cr: f64,
}

impl Default for LinearTyres {
    /// Cf 100 000, Cr 150 000 N/rad.
    fn default() -> Self {
        Self { cf: 100_000.0, cr: 150_000.0 }
    }
}

/// Magic Formula tyres with load transfer and a circular friction "ellipse" (§1.5, App. A).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagicFormula {
    /// CG height h (m).
    pub h: f64,
    /// Front share λ of the total longitudinal force.
    pub lambda: f64,
    /// Friction coefficients μf, μr.
    pub mu_f: f64,
    /// Rear friction coefficient.
    pub mu_r: f64,
    /// Slip stiffness B·C·D at α = 0 (N/rad), front.
    pub bcd_f: f64,
    /// Rear slip stiffness (N/rad).
    pub bcd_r: f64,
    /// Shape factor C, front.
    pub c_f: f64,
    /// Shape factor C, rear.
    pub c_r: f64,
    /// Curvature factor E, front.
    pub e_f: f64,
    /// Curvature factor E, rear.
    pub e_r: f64,
    /// Slip-angle bound |α| ≤ alpha_max (rad).
    pub alpha_max: f64,
    /// Smallest friction-ellipse radicand `1 − (Fx/Fxmax)²` allowed (spec §4.4: 1e−3).
    pub radicand_min: f64,
}

impl Default for MagicFormula {
    /// Table 4.4 and Appendix A.
    fn default() -> Self {
        Self {
            h: 0.3,
            lambda: 0.5,
            mu_f: 1.0,
            mu_r: 1.3,
            bcd_f: 80_000.0,
            bcd_r: 100_000.0,
            c_f: 1.3,
            c_r: 1.3,
            e_f: -2.0,
            e_r: -2.5,
            alpha_max: 0.175,
            radicand_min: 1e-3,
        }
    }
}

/// The per-axle tyre data for a given longitudinal acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleLoads {
    /// Normal loads (N).
    pub fz: [f64; 2],
    /// Peak lateral forces D (N), after the friction ellipse.
    pub d: [f64; 2],
    /// Stiffness factors B = BCD/(C·D) (1/rad).
    pub b: [f64; 2],
    /// `(Fx/Fxmax)²` per axle.
    pub usage: [f64; 2],
}

impl MagicFormula {
    /// Loads, peaks and stiffness factors at longitudinal acceleration `ax` (§1.5). The
    /// radicand is floored at `radicand_min` so that evaluation never takes a square root of a
    /// negative number (the thesis' lesson); the optimiser keeps `ax` inside
    /// [`ax_range`](Self::ax_range), where the floor is not active.
    pub fn loads(&self, c: &Chassis, ax: f64) -> AxleLoads {
        let l = c.wheelbase();
        let fx = c.m * ax;
        let fz = [(c.m * G * c.lr - fx * self.h) / l, (c.m * G * c.lf + fx * self.h) / l];
        let share = [self.lambda, 1.0 - self.lambda];
        let mu = [self.mu_f, self.mu_r];
        let bcd = [self.bcd_f, self.bcd_r];
        let cc = [self.c_f, self.c_r];
        let mut out = AxleLoads { fz, d: [0.0; 2], b: [0.0; 2], usage: [0.0; 2] };
        for k in 0..2 {
            let fmax = (mu[k] * fz[k]).max(1e-3);
            let r = share[k] * fx / fmax;
            out.usage[k] = r * r;
            let d = fmax * (1.0 - r * r).max(self.radicand_min).sqrt();
            out.d[k] = d;
            out.b[k] = bcd[k] / (cc[k] * d);
        }
        out
    }

    /// The exact range of `ax` in which both axles keep `1 − (Fx/Fxmax)² ≥ radicand_min`
    /// (spec §1.5: [−9.579, 8.347] m/s² for a zero floor). `Fx/Fxmax = share·ax·L/(μ (g l ∓ ax h))`
    /// is monotone in `ax`, so each axle gives one bound on each side.
    pub fn ax_range(&self, c: &Chassis) -> (f64, f64) {
        let k = (1.0 - self.radicand_min).max(0.0).sqrt();
        let l = c.wheelbase();
        let mut lo = f64::NEG_INFINITY;
        let mut hi = f64::INFINITY;
        // front: Fz = m (g lr − ax h)/L; rear: Fz = m (g lf + ax h)/L.
        for (share, mu, lever, sign) in [(self.lambda, self.mu_f, c.lr, -1.0), (1.0 - self.lambda, self.mu_r, c.lf, 1.0)] {
            // share·|ax|·L ≤ k μ (g lever + sign·ax h)
            if share <= 0.0 {
                continue;
            }
            // ax > 0: share ax L ≤ k μ (g lever + sign ax h) → ax (share L − sign k μ h) ≤ k μ g lever
            let den = share * l - sign * k * mu * self.h;
            if den > 0.0 {
                hi = hi.min(k * mu * G * lever / den);
            }
            // ax < 0: share |ax| L ≤ k μ (g lever − sign |ax| h) → |ax| (share L + sign k μ h) ≤ k μ g lever
            let den = share * l + sign * k * mu * self.h;
            if den > 0.0 {
                lo = lo.max(-k * mu * G * lever / den);
            }
        }
        (lo, hi)
    }

    /// The Magic Formula `MF(α) = D sin(C atan(Bα − E(Bα − atan Bα)))` (the lateral force is
    /// `Fy = −MF(α)`, §1.1 sign convention).
    pub fn force(d: f64, b: f64, c: f64, e: f64, alpha: f64) -> f64 {
        let x = b * alpha;
        d * (c * (x - e * (x - x.atan())).atan()).sin()
    }
}

/// The tyre model of the bicycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tyres {
    /// Linear tyres with the g-g circle.
    Linear(LinearTyres),
    /// Magic Formula tyres with load transfer, friction ellipse and slip bounds.
    MagicFormula(MagicFormula),
}

/// A vehicle model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Vehicle {
    /// Point mass with a friction circle of radius aMax.
    PointMass,
    /// Single-track model of Appendix A.
    Bicycle {
        /// Mass, inertia, axle positions.
        chassis: Chassis,
        /// Tyres.
        tyres: Tyres,
    },
}

impl Vehicle {
    /// The thesis' linear-tyre bicycle.
    pub fn linear_bicycle() -> Self {
        Vehicle::Bicycle { chassis: Chassis::default(), tyres: Tyres::Linear(LinearTyres::default()) }
    }
    /// The thesis' Magic Formula bicycle.
    pub fn mf_bicycle() -> Self {
        Vehicle::Bicycle { chassis: Chassis::default(), tyres: Tyres::MagicFormula(MagicFormula::default()) }
    }

    /// Number of states (3 or 5).
    pub fn nx(&self) -> usize {
        match self {
            Vehicle::PointMass => 3,
            Vehicle::Bicycle { .. } => 5,
        }
    }

    /// Slip angles (αf, αr) of the bicycle (zero for the point mass).
    pub fn slip(&self, x: &State, u: &Input) -> [f64; 2] {
        match self {
            Vehicle::PointMass => [0.0; 2],
            Vehicle::Bicycle { chassis: c, .. } => {
                let vx = x[V];
                [((x[VY] + c.lf * x[R]) / vx).atan() - u[1], ((x[VY] - c.lr * x[R]) / vx).atan()]
            }
        }
    }

    /// Lateral tyre forces (Fyf, Fyr) (N); zero for the point mass.
    pub fn forces(&self, x: &State, u: &Input) -> [f64; 2] {
        match self {
            Vehicle::PointMass => [0.0; 2],
            Vehicle::Bicycle { chassis: c, tyres } => {
                let a = self.slip(x, u);
                match tyres {
                    Tyres::Linear(t) => [-t.cf * a[0], -t.cr * a[1]],
                    Tyres::MagicFormula(mf) => {
                        let l = mf.loads(c, u[0]);
                        [
                            -MagicFormula::force(l.d[0], l.b[0], mf.c_f, mf.e_f, a[0]),
                            -MagicFormula::force(l.d[1], l.b[1], mf.c_r, mf.e_r, a[1]),
                        ]
                    }
                }
            }
        }
    }

    /// Lateral acceleration: `an` (point mass) or `(Fyr + Fyf cos δ)/m` (bicycle).
    pub fn ay(&self, x: &State, u: &Input) -> f64 {
        match self {
            Vehicle::PointMass => u[1],
            Vehicle::Bicycle { chassis: c, .. } => {
                let f = self.forces(x, u);
                (f[1] + f[0] * u[1].cos()) / c.m
            }
        }
    }

    /// `(dx/ds, Sf = dt/ds)` at curvature `kappa` (spec §2.3). Returns a non-finite or
    /// non-positive `Sf` when the state is outside the model's domain (moving backwards).
    pub fn deriv(&self, x: &State, u: &Input, kappa: f64) -> (State, f64) {
        let (s, c) = x[XI].sin_cos();
        let gap = 1.0 - x[N] * kappa;
        match self {
            Vehicle::PointMass => {
                let v = x[V];
                let sf = gap / (v * c);
                ([sf * v * s, sf * u[1] / v - kappa, sf * u[0], 0.0, 0.0], sf)
            }
            Vehicle::Bicycle { chassis: ch, .. } => {
                let (vx, vy, r) = (x[V], x[VY], x[R]);
                let sf = gap / (vx * c - vy * s);
                let f = self.forces(x, u);
                let cd = u[1].cos();
                (
                    [
                        sf * (vx * s + vy * c),
                        sf * r - kappa,
                        sf * u[0],
                        sf * ((f[1] + f[0] * cd) / ch.m - r * vx),
                        sf * (ch.lf * f[0] * cd - ch.lr * f[1]) / ch.jz,
                    ],
                    sf,
                )
            }
        }
    }

    /// The magnitude of the fastest eigenvalue of the (vy, r) subsystem at speed `vx`, with the
    /// tyres' slip stiffness at α = 0 (spec §4.5, I10): `|λ|` of the 2×2 linearisation.
    pub fn lateral_eigenvalue(&self, vx: f64) -> f64 {
        let Vehicle::Bicycle { chassis: c, tyres } = self else { return 0.0 };
        let (cf, cr) = match tyres {
            Tyres::Linear(t) => (t.cf, t.cr),
            Tyres::MagicFormula(mf) => (mf.bcd_f, mf.bcd_r),
        };
        let a11 = -(cf + cr) / (c.m * vx);
        let a12 = -(cf * c.lf - cr * c.lr) / (c.m * vx) - vx;
        let a21 = -(cf * c.lf - cr * c.lr) / (c.jz * vx);
        let a22 = -(cf * c.lf * c.lf + cr * c.lr * c.lr) / (c.jz * vx);
        let tr = 0.5 * (a11 + a22);
        let det = a11 * a22 - a12 * a21;
        let disc = tr * tr - det;
        if disc < 0.0 {
            det.sqrt()
        } else {
            tr.abs() + disc.sqrt()
        }
    }

    /// Understeer gradient `Kus = (m/L)(lr/Cf − lf/Cr)` (rad per m/s², §1.3), with the slip
    /// stiffness at α = 0 for MF tyres; 0 for the point mass.
    pub fn understeer_gradient(&self) -> f64 {
        let Vehicle::Bicycle { chassis: c, tyres } = self else { return 0.0 };
        let (cf, cr) = match tyres {
            Tyres::Linear(t) => (t.cf, t.cr),
            Tyres::MagicFormula(mf) => (mf.bcd_f, mf.bcd_r),
        };
        c.m / c.wheelbase() * (c.lr / cf - c.lf / cr)
    }

    /// Wheelbase used for the steady-state steering of the point mass's plots (the bicycle's).
    pub fn wheelbase(&self) -> f64 {
        match self {
            Vehicle::PointMass => Chassis::default().wheelbase(),
            Vehicle::Bicycle { chassis, .. } => chassis.wheelbase(),
        }
    }
}

/// One interval of the discretisation: RK4 over `[s, s + h]` in `m` equal substeps with the
/// input held constant, κ sampled at the substeps' ends and midpoints (`kappa` has `2m + 1`
/// entries, spacing `h/(2m)`). Returns the state at `s + h` and the time increment
/// `Δt = ∫ Sf ds` by the same RK4 quadrature (spec §4.4).
pub fn rk4(vehicle: &Vehicle, x: &State, u: &Input, h: f64, kappa: &[f64]) -> (State, f64) {
    let m = (kappa.len() - 1) / 2;
    let hs = h / m as f64;
    let mut x = *x;
    let mut t = 0.0;
    let add = |x: &State, k: &State, a: f64| {
        let mut y = *x;
        for i in 0..5 {
            y[i] += a * k[i];
        }
        y
    };
    for j in 0..m {
        let (k1, t1) = vehicle.deriv(&x, u, kappa[2 * j]);
        let (k2, t2) = vehicle.deriv(&add(&x, &k1, 0.5 * hs), u, kappa[2 * j + 1]);
        let (k3, t3) = vehicle.deriv(&add(&x, &k2, 0.5 * hs), u, kappa[2 * j + 1]);
        let (k4, t4) = vehicle.deriv(&add(&x, &k3, hs), u, kappa[2 * j + 2]);
        for i in 0..5 {
            x[i] += hs / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += hs / 6.0 * (t1 + 2.0 * t2 + 2.0 * t3 + t4);
        if !(t1 > 0.0 && t2 > 0.0 && t3 > 0.0 && t4 > 0.0) {
            t = f64::NAN;
        }
    }
    (x, t)
}
