//! Process noise η(t) added to the state derivative (spec §1.5).
//!
//! Every signal is piecewise constant in time: refreshed at multiples of `hold` and held within
//! each RK4 step (sampled at the step start). A signal is a pure function of time (and, for the
//! adversarial kind, of the current heading): two runs given the same noise see the same
//! disturbance, whatever their controller, which is what a comparison of methods needs.
//! Seeded signals hash (seed, interval, component) with SplitMix64, so they need no memory
//! and no state.

use crate::geometry::{unit, DVec2};

/// A noise specification. Component order: (ηx, ηy, ηθ) for the unicycle and
/// (ηx, ηz, ηθ0, ηθ1) for the truck–trailer; unused components are 0.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Noise {
    /// No noise: the nominal system.
    #[default]
    None,
    /// Explicit values: `values[i]` on `[i·hold, (i+1)·hold)`; zero after the last value.
    Explicit {
        /// Hold time (> 0).
        hold: f64,
        /// One row per hold interval.
        values: Vec<[f64; 4]>,
    },
    /// Each component i.i.d. uniform on `[−A_c, A_c]`, refreshed every `hold` seconds.
    Uniform {
        /// Amplitudes A_c ≥ 0.
        amplitude: [f64; 4],
        /// Hold time (> 0).
        hold: f64,
        /// Seed.
        seed: u64,
    },
    /// A constant worst-case bias `+A_c`.
    Const {
        /// Amplitudes A_c.
        amplitude: [f64; 4],
    },
    /// `A_c sin(t_i + φ_c)` at the hold instants t_i (1 rad/s, period 2π s), phases φ_c drawn
    /// from the seed.
    Sine {
        /// Amplitudes A_c ≥ 0.
        amplitude: [f64; 4],
        /// Hold time (> 0).
        hold: f64,
        /// Seed.
        seed: u64,
    },
    /// The adversarial noise of spec §1.5: position noise of norm `hypot(A_0, A_1)` along the
    /// left normal of the heading (the trailer's for the trailer), heading noise `+A_2`
    /// (and `+A_3`), all with a sign that flips every `hold` seconds (use a hold longer than
    /// the run for no flip).
    Adversarial {
        /// Amplitudes A_c ≥ 0.
        amplitude: [f64; 4],
        /// Sign-flip period (> 0).
        hold: f64,
    },
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in [−1, 1) determined by (seed, interval, component).
fn unit_uniform(seed: u64, interval: u64, comp: u64) -> f64 {
    let h = splitmix(splitmix(splitmix(seed) ^ interval) ^ comp.wrapping_mul(0x632B_E59B_D9B4_E019));
    (h >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

fn interval(t: f64, hold: f64) -> u64 {
    // t = k·dt; the tiny offset keeps k·dt = i·hold in interval i despite rounding.
    let x = (t / hold + 1e-9).floor();
    if x <= 0.0 {
        0
    } else if x >= 1.8e19 {
        u64::MAX
    } else {
        x as u64
    }
}

impl Noise {
    /// η at time t for a vehicle whose (position-defining) heading is `heading`.
    pub fn at(&self, t: f64, heading: f64) -> [f64; 4] {
        match self {
            Noise::None => [0.0; 4],
            Noise::Explicit { hold, values } => {
                let i = interval(t, *hold);
                usize::try_from(i).ok().and_then(|i| values.get(i)).copied().unwrap_or([0.0; 4])
            }
            Noise::Uniform { amplitude, hold, seed } => {
                let i = interval(t, *hold);
                let mut out = [0.0; 4];
                for (c, o) in out.iter_mut().enumerate() {
                    *o = amplitude[c] * unit_uniform(*seed, i, c as u64);
                }
                out
            }
            Noise::Const { amplitude } => *amplitude,
            Noise::Sine { amplitude, hold, seed } => {
                let ti = interval(t, *hold) as f64 * hold;
                let mut out = [0.0; 4];
                for (c, o) in out.iter_mut().enumerate() {
                    let phase = std::f64::consts::PI * unit_uniform(*seed, u64::MAX, c as u64);
                    *o = amplitude[c] * (ti + phase).sin();
                }
                out
            }
            Noise::Adversarial { amplitude, hold } => {
                let sign = if interval(t, *hold) % 2 == 0 { 1.0 } else { -1.0 };
                let p: DVec2 = unit(heading).perp() * (sign * amplitude[0].hypot(amplitude[1]));
                [p.x, p.y, sign * amplitude[2], sign * amplitude[3]]
            }
        }
    }

    /// The bounds (N, N_θ) of eq. (4.2): N on ‖(ηx, ηy)‖, N_θ on |ηθ| (the unicycle's third
    /// component; for the trailer the larger of the two heading components).
    pub fn bounds(&self) -> (f64, f64) {
        let from_amp = |a: &[f64; 4]| (a[0].hypot(a[1]), a[2].abs().max(a[3].abs()));
        match self {
            Noise::None => (0.0, 0.0),
            Noise::Explicit { values, .. } => values.iter().fold((0.0f64, 0.0f64), |(n, nt), v| {
                (n.max(v[0].hypot(v[1])), nt.max(v[2].abs()).max(v[3].abs()))
            }),
            Noise::Uniform { amplitude, .. }
            | Noise::Const { amplitude }
            | Noise::Sine { amplitude, .. }
            | Noise::Adversarial { amplitude, .. } => from_amp(amplitude),
        }
    }
}
