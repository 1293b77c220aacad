//! Collision geometry shared by the planners (parking, trailer): convex obstacle polygons (simple
//! non-convex ones split into triangles), oriented rectangles for vehicle bodies, the signed
//! separating-axis gap between them, and dense swept checks.
//!
//! | file | piece |
//! |---|---|
//! | [`body`] | the oriented rectangle [`Body`] |
//! | [`scene`] | obstacle pieces ([`Convex`]), area [`Bounds`], the [`Scene`] and its gap |
//! | [`swept`] | the smallest gap along a sequence of placements |
//!
//! **Why not parry2d.** parry2d (dimforge) was evaluated: it works in `f32` (the `f64` build is
//! the separate `parry2d-f64` crate), brings nalgebra-era dependencies (simba, glamx, spade,
//! hashbrown, …) into a wasm module the project keeps small, and answers the one query needed
//! here (oriented rectangle against convex polygon, signed gap) with GJK/EPA, which is slower
//! than the six-axis separating-axis test below (≈ 40 flops with early exit), called millions
//! of times per search. The hand-written test stays.

pub mod body;
pub mod scene;
pub mod swept;

pub use body::Body;
pub use scene::{Bounds, Convex, Scene, COORD_LIMIT, MAX_OBSTACLES, MAX_VERTICES};
pub use swept::{min_gap, SweptGap};
