//! The two vehicles of the paper (spec §2.2, §2.3) on one state layout ξ = (x, y, θ, v) with
//! inputs u = (a, ω): the particle ("car with a friction ellipse") and the aircraft
//! navigational model in horizontal flight at constant cruise speed (a ≡ 0, v ≡ v_cr,
//! ω = g tan φ / v_cr with the asymmetric bank limits).

use std::f64::consts::PI;

/// Particle model parameters (§2.2, Q1: f_lat pairs with vω, f_lon with a).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    /// Lateral semi-axis f_lat = f_2^max of the friction ellipse (default 1).
    pub f_lat: f64,
    /// Longitudinal semi-axis f_lon = f_1^max (default 0.25).
    pub f_lon: f64,
    /// Minimum speed v_min in every cell (default 0.25; the model needs v > 0).
    pub v_min: f64,
    /// Friction reserve ε of the tightening (Q2; default 0.1).
    pub eps: f64,
}

impl Default for Particle {
    fn default() -> Self {
        Self { f_lat: 1.0, f_lon: 0.25, v_min: 0.25, eps: 0.1 }
    }
}

/// Aircraft navigational model parameters (§2.3, simulation values of the paper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aircraft {
    /// Cruise speed v_cr (m/s, default 85).
    pub v_cr: f64,
    /// Bank limits φ_min < 0 < φ_max (rad, default −45°, +20°).
    pub phi_min: f64,
    /// Upper bank limit (rad).
    pub phi_max: f64,
    /// Gravity g (m/s², default 9.81).
    pub g: f64,
}

impl Default for Aircraft {
    fn default() -> Self {
        Self { v_cr: 85.0, phi_min: -45.0 * PI / 180.0, phi_max: 20.0 * PI / 180.0, g: 9.81 }
    }
}

impl Aircraft {
    /// Turn-rate box [g tan φ_min / v_cr, g tan φ_max / v_cr] (rad/s).
    pub fn omega_range(&self) -> (f64, f64) {
        (self.g * self.phi_min.tan() / self.v_cr, self.g * self.phi_max.tan() / self.v_cr)
    }
    /// Bank angle of a turn rate: φ = atan(ω v_cr / g).
    pub fn bank(&self, omega: f64) -> f64 {
        (omega * self.v_cr / self.g).atan()
    }
}

/// The vehicle model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Vehicle {
    /// Unicycle with a friction ellipse on (a, vω).
    Particle(Particle),
    /// Constant-speed aircraft (Dubins-like with asymmetric turn rates).
    Aircraft(Aircraft),
}

impl Default for Vehicle {
    fn default() -> Self {
        Vehicle::Particle(Particle::default())
    }
}

/// State (x, y, θ, v).
pub type State = [f64; 4];
/// Input (a, ω).
pub type Input = [f64; 2];

/// ξ̇ = f(ξ, u): ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, v̇ = a (11).
pub fn f(x: &State, u: &Input) -> State {
    [x[3] * x[2].cos(), x[3] * x[2].sin(), u[1], u[0]]
}

/// One RK4 step of length h.
pub fn rk4(x: &State, u: &Input, h: f64) -> State {
    let add = |a: &State, b: &State, s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]];
    let k1 = f(x, u);
    let k2 = f(&add(x, &k1, h / 2.0), u);
    let k3 = f(&add(x, &k2, h / 2.0), u);
    let k4 = f(&add(x, &k3, h), u);
    let mut out = *x;
    for i in 0..4 {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// The friction-ellipse value (vω/f_lat)² + (a/f_lon)² (≤ 1 is admissible, (14)).
pub fn ellipse(p: &Particle, v: f64, u: &Input) -> f64 {
    (v * u[1] / p.f_lat).powi(2) + (u[0] / p.f_lon).powi(2)
}

/// Scales ω (and a if needed) so that the ellipse holds at every speed in [v0, v0 + a·h]:
/// the input actually applied to the nonlinear model satisfies (14) exactly (invariant 20).
pub fn clip_input(p: &Particle, v0: f64, u: &Input, h: f64) -> Input {
    let a = u[0].clamp(-p.f_lon, p.f_lon);
    let vmax = v0.max(v0 + a * h).max(0.0);
    let room = (1.0 - (a / p.f_lon).powi(2)).max(0.0).sqrt() * p.f_lat;
    let w_lim = if vmax > 0.0 { room / vmax } else { f64::INFINITY };
    [a, u[1].clamp(-w_lim, w_lim)]
}

/// Discrete-time linearisation about (ξ̂, û) with step Δt, exact because A² = 0 (spec §3.3):
/// A_d = I + AΔt, B_d = (IΔt + AΔt²/2) B1, c_d = (IΔt + AΔt²/2) B2 = Δt B2 (A B2 = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    /// A_d (row-major).
    pub ad: [[f64; 4]; 4],
    /// B_d (row-major, columns a, ω).
    pub bd: [[f64; 2]; 4],
    /// c_d.
    pub cd: [f64; 4],
}

/// The exact discretisation of the linearisation of (11) about (ξ̂, û).
pub fn linearize(x: &State, u: &Input, dt: f64) -> Linear {
    let (c, s, v, th) = (x[2].cos(), x[2].sin(), x[3], x[2]);
    let mut ad = [[0.0; 4]; 4];
    for (i, row) in ad.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    ad[0][2] = -v * s * dt;
    ad[0][3] = c * dt;
    ad[1][2] = v * c * dt;
    ad[1][3] = s * dt;
    let h2 = dt * dt / 2.0;
    let bd = [[c * h2, -v * s * h2], [s * h2, v * c * h2], [0.0, dt], [dt, 0.0]];
    let _ = u;
    // B2 = f(ξ̂, û) − A ξ̂ − B1 û = (v s θ̂, −v c θ̂, 0, 0).
    let cd = [dt * v * s * th, -dt * v * c * th, 0.0, 0.0];
    Linear { ad, bd, cd }
}
