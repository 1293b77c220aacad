//! Method B: iterative output replanning of a flat system (thesis §4.2, spec §3.3–§3.7,
//! §5.3), for the unicycle (r = 1, l ∈ {0, 1, 2}) and the truck–trailer (r = 2, l = 0).
//!
//! On the k-th interval the planned output is `y_p(t) = y_d(t) + π_{Ψ(k),T}(t − kT)` (4.52)
//! with the Hermite blend π of [`super::hermite`] and `Ψ(k) = ψ(x(kT), u^{n}(kT⁻)) − y_d^{n}(kT)`
//! (4.53)/(4.54), n = r + l: the output jet the measured state would produce under the
//! left limits of the applied inputs, minus the desired jet. The input is the flat inverse
//! `u = φ1(y_p^{r+1})` (4.51), so it is C^{l−1} (Proposition 9).
//!
//! The left limits come from the previous plan at local time T; for the trailer they involve
//! `y_p‴(kT⁻) ≠ y_d‴(kT)` and must be taken from the plan (spec §3.3).

use super::hermite::HermiteBasis;
use super::model::{Input, Model};
use super::reference::Jet;
use crate::geometry::DVec2;
use crate::vehicle::{one_trailer, unicycle};

/// The Method B controller.
#[derive(Debug, Clone)]
pub struct Iterative {
    model: Model,
    basis: HermiteBasis,
    period: f64,
    /// The corrections Ψ0 … Ψn of the current interval.
    pub psi: [DVec2; 5],
    /// Start of the current interval.
    pub t_k: f64,
    started: bool,
    min_speed: f64,
}

impl Iterative {
    /// A controller for `model` with smoothness l (n = r + l) and period T.
    pub fn new(model: Model, smoothness: usize, period: f64, min_speed: f64) -> Self {
        let r = match model {
            Model::Unicycle => 1,
            Model::Trailer { .. } => 2,
        };
        Iterative {
            model,
            basis: HermiteBasis::new(r + smoothness, period),
            period,
            psi: [DVec2::ZERO; 5],
            t_k: 0.0,
            started: false,
            min_speed,
        }
    }

    /// n = r + l.
    pub fn order(&self) -> usize {
        self.basis.order()
    }

    fn blend(&self, tau: f64, base: &Jet) -> Jet {
        let mut j = *base;
        for (i, ji) in j.iter_mut().enumerate() {
            for k in 0..=self.basis.order() {
                *ji += self.basis.eval(k, i, tau) * self.psi[k];
            }
        }
        j
    }

    /// y_p's jet at t ∈ [t_k, t_k + T] given y_d's jet at t.
    pub fn plan_jet(&self, t: f64, base: &Jet) -> Jet {
        if !self.started {
            return *base;
        }
        self.blend((t - self.t_k).clamp(0.0, self.period), base)
    }

    /// The output jet Φ0..Φn the measured state gives under the left-limit inputs.
    fn measured_output(&self, measured: &[f64; 4], left: &Jet) -> [DVec2; 5] {
        let mut out = [DVec2::ZERO; 5];
        match self.model {
            Model::Unicycle => {
                let (u, _) = unicycle::inputs_from_output(left, self.min_speed);
                let phi = unicycle::output_from_state(&[measured[0], measured[1], measured[2]], &u);
                out[..4].copy_from_slice(&phi);
            }
            Model::Trailer { hitch, direction } => {
                let (_, u, _) = one_trailer::flat_inverse(left, direction, hitch, self.min_speed);
                let phi = one_trailer::output_from_state(measured, &u, hitch);
                out[..3].copy_from_slice(&phi);
            }
        }
        out
    }

    /// Measure at t (= kT) and replan. `base` is y_d's jet at t.
    pub fn replan(&mut self, t: f64, base: &Jet, measured: &[f64; 4]) {
        // The left limit of the applied plan: the previous plan at local time T, or y_d's
        // feedforward at the very first replan (spec §10 item 5).
        let left = if self.started { self.blend(self.period, base) } else { *base };
        let phi = self.measured_output(measured, &left);
        let n = self.basis.order();
        let mut psi = [DVec2::ZERO; 5];
        for k in 0..=n.min(3) {
            psi[k] = phi[k] - base[k];
        }
        self.psi = psi;
        self.t_k = t;
        self.started = true;
    }

    /// The input u = φ1(y_p) at t.
    pub fn input(&self, t: f64, base: &Jet) -> Input {
        self.model.flat_input(&self.plan_jet(t, base), self.min_speed)
    }

    /// `‖Ψ_k‖` of the current interval.
    pub fn correction_norms(&self) -> Vec<f64> {
        self.psi[..=self.basis.order()].iter().map(|p| p.length()).collect()
    }
}
