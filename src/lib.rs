//! # kinolab — optimal motion planning you can touch
//!
//! A pure-Rust planning core. Each method family lives in one module; they share one
//! vocabulary (see [`geometry`] and [`path`]) and one error type ([`Error`]).
//!
//! | module | method |
//! |---|---|
//! | [`collision`] | shared: convex obstacles, oriented body rectangles, signed separating-axis gap, swept checks |
//! | [`agv`] | time-optimal dynamic path inversion of an AGV: rear η³ path, forward path, speed plan, steering δ(t) |
//! | [`dubins`] | Dubins car (six words, prescribed length) and time-optimal Dubins airplane |
//! | [`eta`] | η³-splines (G³) and η⁴-splines (G⁴): closed form, Bernstein evaluation, arc length |
//! | [`parking`] | autonomous parking: multi-optimised η³ maneuvers of 1–3 paths with cusps among convex obstacles |
//! | [`raceline`] | minimum-lap-time race line: forward–backward profile, minimum-curvature QP, full OCP by SCP (point mass, linear and MF bicycle) |
//! | [`trailer`] | truck and trailer: η⁴ trailer paths, flatness-based steering (forward and backward), the thesis' minimum-steering optimisations, open-loop check |
//! | [`tracking`] | trajectory tracking by replanning (convex recursive, iterative output with Hermite corrections) against Samson's controller, unicycle and one-trailer |
//! | [`tiles`] | hierarchical tile planning: lifted H-history search, effective target sets, MPC local planner (TILEPLAN) on clarabel; presets |
//! | [`sampling`] | kinodynamic RRT and T-RRT, generic over a system, seeded |
//! | [`velocity`] | minimum-time velocity planning: jerk-only MTVP (corrected), exact jerk/acc/vel-bounded optimum, thesis LP (teaching) |
//!
//! The WebAssembly bindings live in `src/wasm/` and are compiled only for `wasm32`; nothing
//! else in the crate knows about JavaScript.

#![warn(missing_docs)]

pub mod agv;
pub mod collision;
pub mod dubins;
pub mod error;
pub mod eta;
pub mod geometry;
pub mod numeric;
pub mod parking;
pub mod path;
pub mod profile;
pub mod raceline;
pub mod sampling;
pub mod tiles;
pub mod trailer;
pub mod tracking;
pub mod trajectory;
pub mod vehicle;
pub mod velocity;

pub use error::{Error, ErrorKind, Result};
pub use geometry::Pose;
pub use path::{Path, PathPoint, PathSamples};
pub use profile::{MotionState, ProfileSamples, SpeedProfile};
pub use trajectory::{Trajectory, TrajectoryPoint};

#[cfg(target_arch = "wasm32")]
pub mod wasm;
