//! Obstacle scenes for the trailer planner: convex (or simple, split into convex pieces)
//! obstacle polygons, the truck and trailer body rectangles swept along the trailer path, and
//! their signed clearance (the shared separating-axis test of [`crate::collision`]).
//!
//! The bodies follow the flat-output inversion: the trailer rectangle is placed at the trailer
//! axle (x1, y1) with heading θ1, the truck rectangle at the hitch (x0, y0) = (x1, y1) +
//! d1 (cos θ1, sin θ1) with heading θ0 = θ1 + φ. The optimiser penalises the penetration
//! (negative signed gap) below a safety margin; [`TrailerScene::verify`] checks a result on a
//! dense arc-length grid and names the first obstacle hit.

use super::inversion::TrailerSamples;
use super::model::Truck;
use crate::error::{check, Error, Result};
use crate::geometry::DVec2;
use crate::collision::{Body, Scene};

/// Largest accepted body dimension (m).
const MAX_SIZE: f64 = 100.0;

/// The body rectangles (m). The trailer box spans `trailer_rear` behind its axle to
/// `trailer_front` ahead of it; the truck box spans `truck_rear` behind its rear axle (the
/// hitch) to `truck_front` ahead of its front axle (wheelbase d0). Both are `width` wide.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyDims {
    /// Width of both body rectangles (m), > 0.
    pub width: f64,
    /// Trailer box length behind the trailer axle (m), ≥ 0.
    pub trailer_rear: f64,
    /// Trailer box length ahead of the trailer axle (m), ≥ 0.
    pub trailer_front: f64,
    /// Truck box length behind the truck's rear axle, the hitch (m), ≥ 0.
    pub truck_rear: f64,
    /// Truck box length ahead of the truck's front axle (m), ≥ 0.
    pub truck_front: f64,
}

impl BodyDims {
    /// The bodies the trailer page draws: 2.2 m wide; trailer from 1.4 m behind its axle to
    /// max(0.6, d1 − 1.2) m ahead of it (a drawbar covers the rest to the hitch); truck from
    /// 0.9 m behind the hitch to 1.1 m ahead of its front axle. (The thesis gives no bodies.)
    pub fn default_for(truck: &Truck) -> Self {
        Self { width: 2.2, trailer_rear: 1.4, trailer_front: (truck.d1 - 1.2).max(0.6), truck_rear: 0.9, truck_front: 1.1 }
    }

    /// Width > 0, lengths ≥ 0, all ≤ 100 m, and a trailer of positive length; errors name the field.
    pub fn validate(&self) -> Result<()> {
        check::bounded("body.width", check::positive("body.width", self.width)?, MAX_SIZE)?;
        for (name, v) in [
            ("body.trailerRear", self.trailer_rear),
            ("body.trailerFront", self.trailer_front),
            ("body.truckRear", self.truck_rear),
            ("body.truckFront", self.truck_front),
        ] {
            check::bounded(name, check::non_negative(name, v)?, MAX_SIZE)?;
        }
        if self.trailer_rear + self.trailer_front <= 0.0 {
            return Err(Error::invalid("the trailer body has no length: body.trailerRear + body.trailerFront must be > 0"));
        }
        Ok(())
    }
}

/// Which body touches an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyPart {
    /// The truck body rectangle.
    Truck,
    /// The trailer body rectangle.
    Trailer,
}

impl BodyPart {
    /// "truck" or "trailer", for messages.
    pub fn name(self) -> &'static str {
        match self {
            BodyPart::Truck => "truck",
            BodyPart::Trailer => "trailer",
        }
    }
}

/// The result of the dense collision check of a trailer path.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    /// Smallest signed gap between a body and an obstacle along the path (m); negative:
    /// minus the deepest penetration. +∞ without obstacles.
    pub clearance: f64,
    /// Whether a body overlaps an obstacle somewhere on the checked grid (`first_hit` is set).
    pub collides: bool,
    /// Where the clearance is smallest: trailer arc length (m), obstacle (0-based), body.
    pub s_at_min: f64,
    /// Index (0-based) of the obstacle nearest a body at `s_at_min`; `None` without obstacles.
    pub obstacle_at_min: Option<usize>,
    /// The body nearest an obstacle at `s_at_min`.
    pub body_at_min: BodyPart,
    /// The first collision along the path: (s, obstacle index 0-based, body).
    pub first_hit: Option<(f64, usize, BodyPart)>,
    /// Samples of the checked grid.
    pub samples: usize,
}

impl Clearance {
    /// "the trailer hits obstacle 1 at s = 12.30 m" (obstacles numbered from 1).
    pub fn message(&self) -> Option<String> {
        self.first_hit.map(|(s, k, b)| {
            format!(
                "the {} hits obstacle {} at s = {:.2} m along the trailer path (deepest overlap {:.2} m); move the obstacle or the poses, or optimise again",
                b.name(),
                k + 1,
                s,
                -self.clearance
            )
        })
    }
}

/// Obstacles plus body dimensions and the optimiser's safety margin.
#[derive(Debug, Clone, PartialEq)]
pub struct TrailerScene {
    /// The obstacles, split into convex pieces.
    pub scene: Scene,
    /// The body rectangles.
    pub dims: BodyDims,
    /// The optimiser aims for at least this clearance (m), so that the dense check, finer
    /// than the optimiser's grid, still finds the path clear.
    pub margin: f64,
    truck_radius: f64,
    trailer_radius: f64,
    d0: f64,
    d1: f64,
}

/// Default safety margin of the optimiser (m).
pub const DEFAULT_MARGIN: f64 = 0.1;
/// Spacing of the dense verification grid along the trailer path (m), and its least size.
pub const VERIFY_SPACING: f64 = 0.02;
/// Least number of samples of the dense verification grid.
pub const VERIFY_MIN_SAMPLES: usize = 4001;

impl TrailerScene {
    /// Validates the polygons (≥ 3 finite vertices, not degenerate, simple; non-convex ones are
    /// split into convex pieces) and the body dimensions. Obstacles are numbered from 1 in
    /// messages.
    pub fn new(obstacles: &[Vec<[f64; 2]>], dims: BodyDims, truck: &Truck, margin: f64) -> Result<Self> {
        truck.validate()?;
        dims.validate()?;
        check::bounded("margin", check::non_negative("margin", margin)?, 10.0)?;
        let scene = Scene::new(obstacles, None)?;
        let half_diag = |len: f64| 0.5 * len.hypot(dims.width);
        Ok(Self {
            scene,
            dims,
            margin,
            truck_radius: half_diag(dims.truck_rear + truck.d0 + dims.truck_front),
            trailer_radius: half_diag(dims.trailer_rear + dims.trailer_front),
            d0: truck.d0,
            d1: truck.d1,
        })
    }

    /// True when the scene has no obstacles.
    pub fn is_empty(&self) -> bool {
        self.scene.pieces.is_empty()
    }

    /// The two body rectangles for a trailer axle `p1`, trailer heading θ1 and truck heading θ0.
    pub fn bodies(&self, p1: DVec2, theta1: f64, theta0: f64) -> (Body, Body) {
        let f1 = DVec2::new(theta1.cos(), theta1.sin());
        let f0 = DVec2::new(theta0.cos(), theta0.sin());
        let p0 = p1 + self.d1 * f1;
        let w = 0.5 * self.dims.width;
        let trailer = Body::rect(p1, f1, -self.dims.trailer_rear, self.dims.trailer_front, w);
        let truck = Body::rect(p0, f0, -self.dims.truck_rear, self.d0 + self.dims.truck_front, w);
        (truck, trailer)
    }

    /// Smallest signed gap of both bodies to the obstacles, capped at `cutoff` (pieces farther
    /// than that are skipped), with the obstacle and the body where it occurs.
    pub fn gap(&self, p1: DVec2, theta1: f64, theta0: f64, cutoff: f64) -> (f64, Option<usize>, BodyPart) {
        let (truck, trailer) = self.bodies(p1, theta1, theta0);
        let (gt, kt) = self.scene.gap(&truck, self.truck_radius, cutoff);
        let (gr, kr) = self.scene.gap(&trailer, self.trailer_radius, cutoff);
        if gr <= gt {
            (gr, kr, BodyPart::Trailer)
        } else {
            (gt, kt, BodyPart::Truck)
        }
    }

    /// The number of samples of the dense check for a path of length `length`: at most
    /// [`crate::eta::MAX_SAMPLES`] (so the spacing exceeds 2 cm only on paths over 2 km).
    pub fn verify_samples(length: f64) -> usize {
        ((length / VERIFY_SPACING).ceil() as usize + 1).clamp(VERIFY_MIN_SAMPLES, crate::eta::MAX_SAMPLES)
    }

    /// The collision check of an inverted trailer path at its samples.
    pub fn verify(&self, sm: &TrailerSamples) -> Clearance {
        let mut out = Clearance {
            clearance: f64::INFINITY,
            collides: false,
            s_at_min: 0.0,
            obstacle_at_min: None,
            body_at_min: BodyPart::Trailer,
            first_hit: None,
            samples: sm.s.len(),
        };
        for i in 0..sm.s.len() {
            let (g, k, b) = self.gap(DVec2::new(sm.x[i], sm.y[i]), sm.theta1[i], sm.theta0[i], f64::INFINITY);
            if g < out.clearance {
                out.clearance = g;
                out.s_at_min = sm.s[i];
                out.obstacle_at_min = k;
                out.body_at_min = b;
            }
            if g < 0.0 && out.first_hit.is_none() {
                if let Some(k) = k {
                    out.first_hit = Some((sm.s[i], k, b));
                }
            }
        }
        out.collides = out.first_hit.is_some();
        out
    }

    /// Per-sample collision flags (truck, trailer) for drawing.
    pub fn flags(&self, sm: &TrailerSamples) -> (Vec<bool>, Vec<bool>) {
        (0..sm.s.len())
            .map(|i| {
                let (truck, trailer) = self.bodies(DVec2::new(sm.x[i], sm.y[i]), sm.theta1[i], sm.theta0[i]);
                (
                    self.scene.gap(&truck, self.truck_radius, 0.0).0 < 0.0,
                    self.scene.gap(&trailer, self.trailer_radius, 0.0).0 < 0.0,
                )
            })
            .unzip()
    }
}
