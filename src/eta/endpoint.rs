//! The data an η-spline interpolates at one end, and the endpoint derivative vectors that the
//! η parameters fix (spec §2.1).

use crate::error::{check, Result};
use crate::geometry::{unit, DVec2};
use serde::{Deserialize, Serialize};

/// Position, tangent angle and curvature data at one end of an η-spline.
/// `dkappa` = dκ/ds and `ddkappa` = d²κ/ds² (only η⁴-splines use `ddkappa`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndpointData {
    /// x coordinate of the end point (m).
    pub x: f64,
    /// y coordinate of the end point (m).
    pub y: f64,
    /// Tangent angle θ (rad), counter-clockwise from +x.
    pub theta: f64,
    /// Signed curvature κ (1/m), positive turning left.
    pub kappa: f64,
    /// Curvature derivative dκ/ds (1/m²).
    pub dkappa: f64,
    /// Second curvature derivative d²κ/ds² (1/m³); read only by η⁴-splines.
    pub ddkappa: f64,
}

impl EndpointData {
    /// A pose with zero curvature data.
    pub const fn pose(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta, kappa: 0.0, dkappa: 0.0, ddkappa: 0.0 }
    }
    /// End data from every field: position (m), θ (rad), κ (1/m), κ̇ (1/m²), κ̈ (1/m³).
    pub const fn new(x: f64, y: f64, theta: f64, kappa: f64, dkappa: f64, ddkappa: f64) -> Self {
        Self { x, y, theta, kappa, dkappa, ddkappa }
    }
    /// The position `(x, y)` as a vector (m).
    pub fn position(&self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }

    /// Every field must be finite; `which` is "start" or "end".
    pub(crate) fn validate(&self, which: &str) -> Result<()> {
        for (name, v) in [
            ("x", self.x),
            ("y", self.y),
            ("theta", self.theta),
            ("kappa", self.kappa),
            ("dkappa", self.dkappa),
            ("ddkappa", self.ddkappa),
        ] {
            check::named(|| format!("{which}.{name}"), |n| check::finite(n, v))?;
        }
        Ok(())
    }

    /// The derivative vectors p, p′, …, p⁽ᵐ⁾ at this end for the tangential parameters
    /// `(v, w, z, t)` = (η₁, η₃, η₅, η₇) at the start or (η₂, η₄, η₆, η₈) at the end:
    ///
    /// ```text
    /// p′ = v τ
    /// p″ = w τ + v² κ n
    /// p‴ = z τ + (v³ κ̇ + 3 v w κ) n
    /// p⁗ = t τ + (v⁴ κ̈ + 6 v² w κ̇ + 4 v z κ + 3 w² κ + 3 v⁴ κ³) n
    /// ```
    pub(crate) fn derivative_vectors(&self, m: usize, [v, w, z, t]: [f64; 4]) -> [DVec2; 5] {
        let tau = unit(self.theta);
        let n = tau.perp();
        let (k, dk, ddk) = (self.kappa, self.dkappa, self.ddkappa);
        let v2 = v * v;
        let mut d = [DVec2::ZERO; 5];
        d[0] = self.position();
        d[1] = v * tau;
        d[2] = w * tau + (v2 * k) * n;
        d[3] = z * tau + (v2 * v * dk + 3.0 * v * w * k) * n;
        if m >= 4 {
            let v4 = v2 * v2;
            d[4] = t * tau + (v4 * ddk + 6.0 * v2 * w * dk + 4.0 * v * z * k + 3.0 * w * w * k + 3.0 * v4 * k * k * k) * n;
        }
        d
    }
}
