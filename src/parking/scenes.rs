//! Scene builders for four everyday parking families (issue #14): parallel parking between two
//! parked cars, reversing into a perpendicular bay, nose-in into a garage from a street, and a
//! three-point turn between two kerbs. Each takes the car and the family's sizes and returns a
//! [`Request`] (obstacles as axis-aligned rectangles, start, goal, goal mode, weights).
//!
//! Conventions: the parked cars have the request car's size; kerbs and walls are 0.3–0.5 m thick
//! and long enough that the search never drives round them; `start_offset` moves the start pose
//! along the street (m, + is the street's +x direction).

use super::car::Car;
use super::maneuver::{Config, GoalMode};
use super::presets::rect;
use super::Request;
use crate::error::{check, Error, Result};
use std::f64::consts::PI;

/// Which family, with its sizes (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Family {
    /// Parallel parking: the kerb-side gap between the two parked cars (bumper to bumper). The
    /// car starts in the lane beside the gap, side gap 0.8 m to the parked cars, heading +x,
    /// its rear axle `start_offset` ahead of the goal's.
    Parallel {
        /// Gap between the parked cars, bumper to bumper (m).
        gap: f64,
    },
    /// Reversing into a perpendicular bay of width `bay` between two parked cars, from an aisle
    /// 6 m wide; the car starts in the aisle heading +x, rear axle at x = `start_offset`. Last
    /// move backward.
    Perpendicular {
        /// Bay width between the two parked cars (m).
        bay: f64,
    },
    /// Nose-in into a garage `width` wide inside (depth: car length + 1 m) from a street
    /// `street` wide; the car starts in the street's middle heading +x at x = `start_offset`.
    /// Last move forward.
    Garage {
        /// Inside width of the garage (m).
        width: f64,
        /// Width of the street in front of it (m).
        street: f64,
    },
    /// A three-point turn between two kerbs `street` apart: from the right-hand half heading +x
    /// to the left-hand half heading −x, the body ending 2.5 m + `start_offset` further along.
    ThreePointTurn {
        /// Distance between the two kerbs (m).
        street: f64,
    },
}

impl Family {
    /// The preset id of the family ("parallel", "perpendicular", "garage", "three-point-turn").
    pub fn id(&self) -> &'static str {
        match self {
            Family::Parallel { .. } => "parallel",
            Family::Perpendicular { .. } => "perpendicular",
            Family::Garage { .. } => "garage",
            Family::ThreePointTurn { .. } => "three-point-turn",
        }
    }
}

fn size(name: &str, v: f64, lo: f64, hi: f64) -> Result<f64> {
    check::finite(name, v)?;
    if !(lo..=hi).contains(&v) {
        return Err(Error::invalid(format!("{name} must be between {lo:.2} and {hi:.2} m for this car (got {})", crate::error::check::show(v))));
    }
    Ok(v)
}

/// Build the request of a family for `car` (validated) with the start moved by `start_offset`.
/// Errors name the size that does not fit the car ("gap must be between …").
pub fn build(car: &Car, family: Family, start_offset: f64) -> Result<Request> {
    car.validate()?;
    check::bounded("startOffset", start_offset, 50.0)?;
    let (len, w) = (car.length(), car.width);
    let (rear, front) = (car.rear_overhang, car.wheelbase + car.front_overhang);
    let base = Request { car: *car, ..Request::default() };
    let r = match family {
        Family::Parallel { gap } => {
            let g = size("gap", gap, len + 0.1, 4.0 * len)?;
            // Gap x ∈ [0, g]; parked cars behind and ahead; kerb below; the far side of the
            // street 7 m from the parked cars.
            let y_kerb = -0.5 * w - 0.3;
            let obstacles = vec![
                rect(-len - 1.0, 0.0, -0.5 * w, 0.5 * w),
                rect(g, g + len + 1.0, -0.5 * w, 0.5 * w),
                rect(-len - 25.0, g + len + 25.0, y_kerb - 0.5, y_kerb),
                rect(-len - 25.0, g + len + 25.0, 0.5 * w + 7.0, 0.5 * w + 7.5),
            ];
            // The goal body centred in the gap, heading +x.
            let gx = 0.5 * g - 0.5 * (front - rear);
            Request {
                obstacles,
                start: Config::new(gx + start_offset, w + 0.8, 0.0, 0.0),
                goal: Config::new(gx, 0.0, 0.0, 0.0),
                goal_mode: GoalMode::Any,
                weights: [0.3, 0.2, 0.5],
                ..base
            }
        }
        Family::Perpendicular { bay } => {
            let b = size("bay", bay, w + 0.1, 3.0 * w + 1.0)?;
            // Bays y ∈ [0, len + 0.5], a wall behind them, the aisle above, then the opposite row.
            let depth = len + 0.5;
            let aisle = 6.0;
            let obstacles = vec![
                rect(-0.5 * b - w - 0.4, -0.5 * b, 0.3, 0.3 + len),
                rect(0.5 * b, 0.5 * b + w + 0.4, 0.3, 0.3 + len),
                rect(-30.0, 30.0, -0.5, 0.0),
                rect(-30.0, 30.0, depth + aisle, depth + aisle + 0.5),
            ];
            // Backed in: the car faces the aisle, its rear 0.4 m from the wall.
            Request {
                obstacles,
                start: Config::new(start_offset, depth + 0.5 * aisle, 0.0, 0.0),
                goal: Config::new(0.0, 0.4 + rear, 0.5 * PI, 0.0),
                goal_mode: GoalMode::Backward,
                weights: [0.4, 0.2, 0.4],
                ..base
            }
        }
        Family::Garage { width, street } => {
            let gw = size("width", width, w + 0.1, 3.0 * w + 1.0)?;
            let sw = size("street", street, len.max(3.0), 30.0)?;
            // Garage interior x ∈ ±gw/2, y ∈ [−depth, 0]; the facade along y = 0 beside the
            // door; the far side of the street at y = sw.
            let depth = len + 1.0;
            let t = 0.2;
            let obstacles = vec![
                rect(-0.5 * gw - t, -0.5 * gw, -depth - t, 0.0),
                rect(0.5 * gw, 0.5 * gw + t, -depth - t, 0.0),
                rect(-0.5 * gw - t, 0.5 * gw + t, -depth - t, -depth),
                rect(-30.0, -0.5 * gw - t, -1.0, 0.0),
                rect(0.5 * gw + t, 30.0, -1.0, 0.0),
                rect(-30.0, 30.0, sw, sw + 0.5),
            ];
            // Nose in, heading −y, the front bumper 0.3 m from the back wall.
            Request {
                obstacles,
                start: Config::new(start_offset, 0.5 * sw, 0.0, 0.0),
                goal: Config::new(0.0, -depth + 0.3 + front, -0.5 * PI, 0.0),
                goal_mode: GoalMode::Forward,
                weights: [0.5, 0.2, 0.3],
                ..base
            }
        }
        Family::ThreePointTurn { street } => {
            let sw = size("street", street, w + 0.5, 30.0)?;
            let obstacles = vec![rect(-40.0, 40.0, -0.5, 0.0), rect(-40.0, 40.0, sw, sw + 0.5)];
            // The body centred in its half of the street; it ends 2.5 m (+ `start_offset`)
            // further along than it started, as a three-point turn naturally does.
            let cx = 0.5 * (front - rear);
            Request {
                obstacles,
                start: Config::new(-cx, 0.25 * sw, 0.0, 0.0),
                goal: Config::new(cx + 2.5 + start_offset, 0.75 * sw, PI, 0.0),
                goal_mode: GoalMode::Any,
                weights: [0.3, 0.2, 0.5],
                ..base
            }
        }
    };
    Ok(r)
}
