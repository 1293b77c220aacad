//! η³-splines (G³, degree 7) and η⁴-splines (G⁴, degree 9).
//!
//! Spec: `shared/spec/ch2_eta_splines_parking_trailer.md` §1–§3. Both splines come from one
//! construction (§2.1): the η parameters fix the endpoint derivative vectors
//! ([`endpoint`]), the curve is their two-point Hermite interpolant, built in Bernstein form
//! ([`bernstein`]) and evaluated from its two endpoint Taylor expansions (`taylor.rs`, exact
//! at the ends for any η scale), and arc length comes from the shared table in
//! [`crate::numeric::arclength`].
//!
//! ```
//! use kinolab::eta::{EndpointData, EtaSpline};
//! use kinolab::Path;
//! let a = EndpointData::pose(0.0, 0.0, 0.0);
//! let b = EndpointData::pose(10.0, 0.0, 0.0);
//! let spline = EtaSpline::eta3(a, b, &[10.0, 10.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
//! assert!((spline.length() - 10.0).abs() < 1e-9);
//! let samples = spline.sample(5).unwrap();
//! assert!((samples.path.x[2] - 5.0).abs() < 1e-9);
//! ```

pub mod bernstein;
pub mod endpoint;
pub mod presets;
pub mod spline;
pub(crate) mod taylor;

pub use endpoint::EndpointData;
pub use spline::{curvature, EtaOrder, EtaSamples, EtaSpline, SplinePoint, MAX_SAMPLES};
