//! Parking scenes shipped with the playground and used by the tests.
//!
//! The thesis gives the poses, the car's wheelbase and steering limit and the weights of its two
//! examples, but **no obstacle geometry and no car body** (spec §0.5, §9.7). The obstacles
//! here are placeholders: Example 1 uses the garage of spec §5.3, the others were drawn to
//! look like the thesis' figures (Fig. 2.10) or common parking situations.

use super::car::Car;
use super::maneuver::{Config, GoalMode};
use super::{scenes, Request};
use std::f64::consts::PI;

/// A named scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    /// Stable identifier, e.g. "thesis-garage" (used by the playground and the tests).
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// One sentence on where the scene comes from (which parts are placeholders).
    pub note: &'static str,
    /// The ready-to-plan request.
    pub request: Request,
}

/// An axis-aligned rectangle [x0, x1] × [y0, y1] as a counter-clockwise polygon.
pub fn rect(x0: f64, x1: f64, y0: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

fn request(obstacles: Vec<Vec<[f64; 2]>>, start: Config, goal: Config, mode: GoalMode, weights: [f64; 3]) -> Request {
    Request { car: Car::default(), obstacles, start, goal, goal_mode: mode, weights, ..Request::default() }
}

/// Thesis example 1 (§5.1): front garage parking, q_s = (7, −6, 3π/4, 0), q_g = (0.7, 0, π, 0),
/// λ = (0.5, 0.2, 0.3), last move forward; the garage walls of spec §5.3.
pub fn thesis_garage() -> Preset {
    Preset {
        id: "thesis-garage",
        name: "Thesis example 1: garage (front parking)",
        note: "Thesis poses and weights; the garage walls are placeholders (spec §5.3).",
        request: request(
            vec![rect(-3.2, -2.8, -1.7, 1.7), rect(-3.2, 1.9, 1.3, 1.7), rect(-3.2, 1.9, -1.7, -1.3)],
            Config::new(7.0, -6.0, 3.0 * PI / 4.0, 0.0),
            Config::new(0.7, 0.0, PI, 0.0),
            GoalMode::Forward,
            [0.5, 0.2, 0.3],
        ),
    }
}

/// Thesis example 2 (§5.2): parallel parking, q_s = (−2.5, 2.5, π, 0), q_g = (0, 0, π, 0),
/// λ = (0.3, 0.2, 0.5); two parked cars and a curb as placeholders (slot 7.2 m, the room
/// Fig. 2.10's axes suggest).
pub fn thesis_parallel() -> Preset {
    Preset {
        id: "thesis-parallel",
        name: "Thesis example 2: parallel parking",
        note: "Thesis poses and weights; the parked cars and the curb are placeholders.",
        request: request(
            vec![rect(-8.5, -4.6, -0.9, 0.9), rect(2.6, 6.5, -0.9, 0.9), rect(-10.0, 7.0, -2.0, -1.3)],
            Config::new(-2.5, 2.5, PI, 0.0),
            Config::new(0.0, 0.0, PI, 0.0),
            GoalMode::Any,
            [0.3, 0.2, 0.5],
        ),
    }
}

/// Parallel parking between two parked cars, slot 6.2 m (2.55 m longer than the car).
pub fn parallel_between_cars() -> Preset {
    Preset {
        id: "parallel-two-cars",
        name: "Parallel parking between two cars",
        note: "A 6.2 m slot behind the car, along a curb.",
        request: request(
            vec![rect(-8.3, -4.4, -0.9, 0.9), rect(1.8, 5.7, -0.9, 0.9), rect(-10.0, 8.0, -1.9, -1.25)],
            Config::new(-5.5, 2.4, PI, 0.0),
            Config::new(0.0, 0.0, PI, 0.0),
            GoalMode::Any,
            [0.3, 0.2, 0.5],
        ),
    }
}

/// Reversing into a perpendicular bay between two parked cars (bay 2.7 m wide).
pub fn perpendicular_bay() -> Preset {
    Preset {
        id: "perpendicular-bay",
        name: "Perpendicular bay (reverse in)",
        note: "A 2.7 m bay between two parked cars, backed into; the last move must be backward.",
        request: request(
            vec![rect(-3.55, -1.35, -0.3, 4.2), rect(1.35, 3.55, -0.3, 4.2), rect(-8.0, 8.0, -0.8, -0.3)],
            Config::new(-7.0, 7.0, 0.0, 0.0),
            Config::new(0.0, 0.6, PI / 2.0, 0.0),
            GoalMode::Backward,
            [0.4, 0.2, 0.4],
        ),
    }
}

/// A tight garage (2.3 m wide inside, 0.35 m each side of the car), driven into forward.
pub fn tight_garage() -> Preset {
    Preset {
        id: "tight-garage",
        name: "Tight garage",
        note: "2.3 m wide inside for a 1.6 m car; the last move must be forward.",
        request: request(
            vec![rect(-3.5, -3.1, -1.55, 1.55), rect(-3.5, 1.5, 1.15, 1.55), rect(-3.5, 1.5, -1.55, -1.15)],
            Config::new(7.0, 4.0, -PI / 2.0, 0.0),
            Config::new(0.3, 0.0, PI, 0.0),
            GoalMode::Forward,
            [0.5, 0.2, 0.3],
        ),
    }
}

/// The default sizes of the four scene families (issue #14's car, [`Car::midsize`]): parallel
/// gap 7.5 m (1.7 car lengths) with the start beside it, bay 2.6 m with the start 6 m before
/// it, garage 2.6 m wide (car + 0.8 m) from a 6 m street, three-point turn between kerbs 10 m
/// apart (narrower streets, down to the 8 m, are not yet solved reliably).
pub fn family_defaults() -> [(scenes::Family, f64); 4] {
    [
        (scenes::Family::Parallel { gap: 7.5 }, 0.0),
        (scenes::Family::Perpendicular { bay: 2.6 }, -6.0),
        (scenes::Family::Garage { width: 2.6, street: 6.0 }, -6.0),
        (scenes::Family::ThreePointTurn { street: 10.0 }, 0.0),
    ]
}

/// A scene family as a preset, for the mid-size car ([`Car::midsize`]).
pub fn family(f: scenes::Family, start_offset: f64) -> Option<Preset> {
    family_for(&Car::midsize(), f, start_offset).ok()
}

/// A scene family as a preset, for `car`.
pub fn family_for(car: &Car, f: scenes::Family, start_offset: f64) -> crate::error::Result<Preset> {
    let (name, note) = match f {
        scenes::Family::Parallel { .. } => ("Parallel parking (scene builder)", "Gap between two parked cars along a kerb, start beside the gap."),
        scenes::Family::Perpendicular { .. } => ("Perpendicular bay (scene builder)", "Reverse into a bay between two parked cars from a 6 m aisle."),
        scenes::Family::Garage { .. } => ("Garage from a street (scene builder)", "Nose-in into a garage from a street; the last move is forward."),
        scenes::Family::ThreePointTurn { .. } => ("Three-point turn (scene builder)", "Turn round between two kerbs."),
    };
    let request = scenes::build(car, f, start_offset)?;
    Ok(Preset { id: f.id(), name, note, request })
}

/// All presets, the thesis' examples first, then the hand-drawn scenes and the four scene
/// families at their default sizes.
pub fn all() -> Vec<Preset> {
    let mut v = vec![thesis_garage(), thesis_parallel(), parallel_between_cars(), perpendicular_bay(), tight_garage()];
    v.extend(family_defaults().into_iter().filter_map(|(f, o)| family(f, o)));
    v
}

/// A preset by id.
pub fn by_id(id: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.id == id)
}
