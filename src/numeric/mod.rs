//! Small numerical tools shared by the planners: Gauss–Legendre quadrature and arc-length
//! reparametrisation of a parametric curve.
//!
//! The quadrature and arc-length tools are written here rather than taken from a crate because
//! they are a few dozen lines each and sit on the hot path of every redraw (a generic
//! quadrature crate would allocate or box the integrand per call). [`optim`] is the one home of
//! derivative-free minimisation (argmin's Nelder–Mead), used by parking and trailer; [`order`]
//! sorts by an `f64` key with one copy of the sort code.

pub mod arclength;
pub mod optim;
pub mod order;
pub mod quadrature;
