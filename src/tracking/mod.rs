//! # Trajectory tracking by replanning (thesis ch. 4)
//!
//! A unicycle or a truck–trailer tracks a closed constant-speed reference under bounded
//! additive process noise, with the state measured exactly but only every T seconds
//! (spec `ch4_replanning_tracking.md`). Four controllers:
//!
//! | [`Method`] | file | idea |
//! |---|---|---|
//! | `Convex` (A) | [`convex`] | at each kT blend a rotated, translated copy of the current curve through the measured pose into it with the C³ transition λ of (4.4) ([`transition`]); the input is the flat inverse, C¹ |
//! | `Iterative` (B) | [`iterative`] | at each kT add a Hermite blend ([`hermite`]) of the output-jet error Ψ to y_d over one period; input C^{l−1} |
//! | `Samson` | [`samson`] | Morin–Samson feedback fed by the sampled open-loop observer (or the true state) |
//! | `Feedforward` | [`feedforward`] | the reference's nominal inputs, no feedback |
//!
//! The plant ([`model`]: the shared [`crate::vehicle`] models) is integrated by RK4 with the
//! inputs evaluated at the sub-steps ([`simulate`]), the noise ([`noise`]) held within each
//! step, kicks applied at the step start. The a-priori guarantees are in [`bounds`] (the
//! corrected set of spec §2.7(c), never the printed Corollary 1).
//!
//! ```
//! use kinolab::tracking::{simulate, Method, Request};
//! let run = simulate(&Request { method: Method::Convex, duration: 5.0, ..Request::default() }).unwrap();
//! assert!(run.stats.max_error < 1e-8); // no noise, started on the reference
//! ```

pub mod bounds;
pub mod convex;
pub mod feedforward;
pub mod hermite;
pub mod iterative;
pub mod model;
pub mod noise;
pub mod reference;
pub mod samson;
mod simulate;
pub mod transition;

pub use model::{Input, Model};
pub use noise::Noise;
pub use reference::{Jet, Reference};
pub use samson::Observer;
pub use simulate::simulate;

/// The default control points of spec §6.4 (M = 13): the curve starts at (0.0017, −5.225)
/// heading +x, lap length 34.439 m.
pub const DEFAULT_POINTS: [[f64; 2]; 13] = [
    [-4.0, -2.0],
    [-3.0, -5.0],
    [0.0, -5.5],
    [3.0, -5.0],
    [4.2, -2.0],
    [2.0, 0.5],
    [2.5, 3.5],
    [4.0, 6.5],
    [1.0, 8.0],
    [-1.5, 6.0],
    [-4.0, 7.0],
    [-4.5, 3.5],
    [-2.0, 1.0],
];

/// Largest number of integration steps of one run (duration / dt): 500 s at the default 5 ms.
/// With a measurement at every step (period = dt), the costliest case, a run stays near a
/// second natively and in the browser.
pub const MAX_STEPS: usize = 100_000;
/// Largest number of replanned-curve points of one run, over all replans: beyond
/// `MAX_PLAN_POINTS / plan_points` replans each curve gets fewer points, and none (an empty
/// `curve`) beyond `MAX_PLAN_POINTS / 2`. The curves are for drawing; they cost a reference
/// evaluation per point, which would otherwise dominate runs with a short period.
pub const MAX_PLAN_POINTS: usize = 65_536;
/// Largest number of output samples.
pub const MAX_SAMPLES: usize = 20_001;
/// Largest number of explicit noise rows or kicks.
pub const MAX_ROWS: usize = 1_000_000;

/// The controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Method A: recursive convex replanning (unicycle only).
    #[default]
    Convex,
    /// Method B: iterative output replanning with Hermite corrections.
    Iterative,
    /// Samson's controller (unicycle only), with the chosen [`Observer`].
    Samson,
    /// The reference's feedforward only.
    Feedforward,
}

/// The reference to track.
#[derive(Debug, Clone, PartialEq)]
pub enum ReferenceSpec {
    /// The closed quintic B-spline through `points` (≥ 6), at constant `speed` > 0.
    Spline {
        /// Control points.
        points: Vec<[f64; 2]>,
        /// Speed V > 0 (the trailer's direction is [`Model::Trailer::direction`]).
        speed: f64,
    },
    /// A circle, counter-clockwise from the point at angle 0.
    Circle {
        /// Radius > 0.
        radius: f64,
        /// Speed > 0.
        speed: f64,
        /// Centre.
        center: [f64; 2],
    },
}

impl Default for ReferenceSpec {
    fn default() -> Self {
        ReferenceSpec::Spline { points: DEFAULT_POINTS.to_vec(), speed: 1.0 }
    }
}

/// An instantaneous displacement of the plant (the "rod push" of the experiment).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kick {
    /// When (rounded to the step grid).
    pub t: f64,
    /// Δx.
    pub dx: f64,
    /// Δy.
    pub dy: f64,
    /// Δθ (both headings for the trailer).
    pub dtheta: f64,
}

/// A tracking run. Defaults: the unicycle on the §6.4 spline at 1 m/s, Method A, T = 1 s,
/// 40 s, dt = 5 ms, no noise, gains (2, 2, 2), sampled observer.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The plant.
    pub model: Model,
    /// The reference.
    pub reference: ReferenceSpec,
    /// The controller.
    pub method: Method,
    /// Measurement / replanning period T > 0 (a multiple of dt).
    pub period: f64,
    /// Simulated time > 0.
    pub duration: f64,
    /// RK4 step (default 0.005).
    pub dt: f64,
    /// Method B's smoothness l (None: 1 for the unicycle, 0 for the trailer).
    pub smoothness: Option<usize>,
    /// Samson's gains (k1, k2, k3) > 0.
    pub gains: [f64; 3],
    /// Samson's observer.
    pub observer: Observer,
    /// Process noise.
    pub noise: Noise,
    /// Start offset (Δx, Δy, Δθ) from the reference's start pose.
    pub initial_offset: [f64; 3],
    /// Kicks.
    pub kicks: Vec<Kick>,
    /// Input delay ≥ 0 s (rounded to a multiple of dt).
    pub delay: f64,
    /// Number of output samples (None: every step up to 4001, else decimated to ~4001).
    pub samples: Option<usize>,
    /// Method A: replan at t = 0 too (an extension: allows an off-reference start).
    pub replan_at_zero: bool,
    /// Points drawn per replanned curve (the next 2T for A, T for B), 2 … 256; thinned so that
    /// a run has at most [`MAX_PLAN_POINTS`] in all.
    pub plan_points: usize,
}

impl Default for Request {
    fn default() -> Self {
        Request {
            model: Model::Unicycle,
            reference: ReferenceSpec::default(),
            method: Method::Convex,
            period: 1.0,
            duration: 40.0,
            dt: 0.005,
            smoothness: None,
            gains: [2.0, 2.0, 2.0],
            observer: Observer::Sampled,
            noise: Noise::None,
            initial_offset: [0.0; 3],
            kicks: Vec::new(),
            delay: 0.0,
            samples: None,
            replan_at_zero: false,
            plan_points: 16,
        }
    }
}

/// One measurement instant.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplanRecord {
    /// t = kT.
    pub t: f64,
    /// The measured state (x, y, θ, 0) or (x, z, θ0, θ1).
    pub measured: [f64; 4],
    /// |u(kT⁺) − u(kT⁻)| for (v, ω), both evaluated at kT.
    pub jump: [f64; 2],
    /// How far the new plan's start state is from the measurement (invariants 9 and 17).
    pub mismatch: f64,
    /// The new plan drawn from kT over its active horizon (x, y pairs; the same number of
    /// points for every replan of a run, possibly none: see [`MAX_PLAN_POINTS`]).
    pub curve: Vec<[f64; 2]>,
    /// Method A: e_θ and ‖c‖ of this replan; Method B: ‖Ψ_k‖, k = 0..n.
    pub correction: Vec<f64>,
}

/// Trailer-only samples.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TrailerSamples {
    /// Truck heading θ0.
    pub theta0: Vec<f64>,
    /// Trailer heading θ1.
    pub theta1: Vec<f64>,
    /// Hitch (truck axle) x.
    pub hitch_x: Vec<f64>,
    /// Hitch y.
    pub hitch_y: Vec<f64>,
}

/// Time samples of a run (decimated as requested; statistics use every step).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Samples {
    /// Time.
    pub t: Vec<f64>,
    /// Output position x (robot, or trailer axle).
    pub x: Vec<f64>,
    /// Output position y.
    pub y: Vec<f64>,
    /// Heading θ (unicycle) or θ1 (trailer), unwrapped.
    pub theta: Vec<f64>,
    /// Applied speed v.
    pub v: Vec<f64>,
    /// Applied angular speed ω.
    pub omega: Vec<f64>,
    /// γ0 / y_d x.
    pub ref_x: Vec<f64>,
    /// γ0 / y_d y.
    pub ref_y: Vec<f64>,
    /// arg(σ ẏ_d).
    pub ref_theta: Vec<f64>,
    /// ‖(x, y) − y_d‖.
    pub error: Vec<f64>,
    /// wrap(θ − arg(σ ẏ_d)).
    pub heading_error: Vec<f64>,
    /// Trailer extras.
    pub trailer: Option<TrailerSamples>,
}

/// Summary of a run (over every step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stats {
    /// max ‖e‖.
    pub max_error: f64,
    /// rms ‖e‖.
    pub rms_error: f64,
    /// max |e_θ|.
    pub max_heading_error: f64,
    /// Largest |u(kT⁺) − u(kT⁻)| for (v, ω).
    pub max_input_jump: [f64; 2],
    /// Applied v range.
    pub speed_range: [f64; 2],
    /// Applied ω range.
    pub omega_range: [f64; 2],
    /// Method A: sup ‖γ_i − γ0‖, ‖γ̇_i − γ̇0‖, ‖γ̈_i − γ̈0‖; B: the same for y_p − y_d.
    pub plan_deviation: [f64; 3],
    /// Largest |θ0 − θ1| (trailer).
    pub max_hitch_angle: f64,
    /// Integration steps done.
    pub steps: usize,
}

/// The guards of spec §9: how often each fired (in integration steps).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Guards {
    /// ‖γ̇_i‖ or ‖ẏ_p‖ (or the reference speed) below ε: the speed was clamped in ω.
    pub low_speed: usize,
    /// Samson's |θ̃| beyond 1.4 rad: clamped.
    pub heading_clamp: usize,
    /// Trailer |θ0 − θ1| beyond 1.4 rad: jack-knife.
    pub jackknife: usize,
    /// Replans whose plan did not start at the measured state (> 1e-6).
    pub plan_mismatch: usize,
    /// A non-finite or diverging (> 1e7) number appeared and the run was stopped.
    pub non_finite: bool,
    /// When the run was stopped (None: ran to the end).
    pub stopped_at: Option<f64>,
}

/// The bound panel (unicycle only; `None` fields do not apply).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The inputs (N, N_θ, T, V_m, V_M, A_M).
    pub inputs: bounds::BoundInputs,
    /// Method A's corrected bounds.
    pub convex: Option<bounds::ConvexBounds>,
    /// Method B's bounds.
    pub iterative: Option<bounds::IterativeBounds>,
}

/// The result of [`simulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Samples.
    pub samples: Samples,
    /// Measurement instants.
    pub replans: Vec<ReplanRecord>,
    /// Summary.
    pub stats: Stats,
    /// The bound panel.
    pub bounds: Bounds,
    /// Guard counts.
    pub guards: Guards,
    /// The smoothness l used (Method B).
    pub smoothness: usize,
}
