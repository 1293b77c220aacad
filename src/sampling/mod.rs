//! Sampling-based kinodynamic planners: RRT (LaValle & Kuffner) and T-RRT (Jaillet, Cortés &
//! Siméon), as the tile-planner paper ran them (spec seed002 §5.1): each extension draws **one
//! random admissible input** and integrates the vehicle model for a fixed time δ from the
//! nearest node. Generic over a [`System`] (state space, inputs, integration, validity), seeded
//! and deterministic on every platform ([`rng::Rng`]), with budgets on nodes and iterations.
//!
//! The grid/particle system of the tile planner lives in `tiles::rrt_system`; another planner
//! family implements [`System`] for its own vehicle and world.

pub mod rng;
pub mod rrt;

pub use rng::Rng;
pub use rrt::{run, Config, Node, Outcome, Status, TRrt, Variant};

/// One integration of a constant input from a state.
#[derive(Debug, Clone, PartialEq)]
pub struct Extension<S> {
    /// The state reached.
    pub end: S,
    /// The time integrated (δ, or less when the goal was entered earlier).
    pub duration: f64,
    /// Whether the goal region was entered (integration stops there).
    pub goal: bool,
}

/// What a sampling planner needs to know about the problem.
pub trait System {
    /// A state.
    type State: Clone;
    /// A control input, held constant over one extension.
    type Input: Clone;
    /// A uniformly random state of the state space.
    fn sample_state(&self, rng: &mut Rng) -> Self::State;
    /// A random state of the goal region (used with the goal bias).
    fn sample_goal(&self, rng: &mut Rng) -> Self::State;
    /// The metric of the nearest-neighbour query; must be ≥ the Euclidean distance of
    /// [`System::position`]s (the spatial index relies on it).
    fn distance(&self, a: &Self::State, b: &Self::State) -> f64;
    /// The planar position of a state.
    fn position(&self, s: &Self::State) -> (f64, f64);
    /// The workspace bounds `[x_min, x_max, y_min, y_max]` (for the spatial index).
    fn bounds(&self) -> [f64; 4];
    /// A random admissible input at `from`.
    fn sample_input(&self, rng: &mut Rng, from: &Self::State) -> Self::Input;
    /// Integrates `input` from `from` for `delta`; `None` when the motion is not valid
    /// (collision, speed limit), stopping early when the goal is entered.
    fn propagate(&self, from: &Self::State, input: &Self::Input, delta: f64) -> Option<Extension<Self::State>>;
    /// The state-space cost map of T-RRT (> 0).
    fn cost(&self, s: &Self::State) -> f64;
}
