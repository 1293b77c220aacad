//! Vehicle models shared by the planner families: kinematic equations, and the flatness maps
//! (state and inputs from a flat output and its derivatives, and back).
//!
//! | module | model |
//! |---|---|
//! | [`unicycle`] | unicycle `ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω`; flat output (x, y) |
//! | [`one_trailer`] | unicycle truck pulling or pushing one trailer hitched at its axle; flat output: the trailer axle midpoint |
//!
//! Both are written with the additive process noise of thesis ch. 4 (eq. 4.1 and §4.2.6) in
//! mind: the caller adds η to the returned derivative.

pub mod one_trailer;
pub mod unicycle;
