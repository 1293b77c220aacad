//! Feedforward only: the nominal inputs of the reference (Property 4, φ1 of y_d), with no
//! feedback at all. The open-loop baseline whose error drifts by metres (spec §7).

use super::model::{Input, Model};
use super::reference::Jet;

/// The feedforward input at a reference jet.
pub fn input(model: &Model, reference: &Jet, min_speed: f64) -> Input {
    model.flat_input(reference, min_speed)
}
