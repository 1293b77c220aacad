//! `eta3Spline`, `eta4Spline`.

use super::parse;
use super::to_js::{to_js, Samples};
use crate::eta::{EndpointData, EtaOrder, EtaSpline};
use crate::path::Path;
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// Data at one end of an η-spline: position (m) and heading `theta` (rad); `kappa` = curvature
/// κ (1/m), `dkappa` = dκ/ds (1/m²), `ddkappa` = d²κ/ds² (1/m³, η⁴ only), each default 0.
#[derive(Clone, Copy, Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
#[tsify(rename = "EtaEnd")]
struct EndOptions {
    x: f64, y: f64, theta: f64,
    #[serde(default)]
    kappa: f64,
    #[serde(default)]
    dkappa: f64,
    #[serde(default)]
    ddkappa: f64,
}

impl From<EndOptions> for EndpointData {
    fn from(e: EndOptions) -> Self {
        EndpointData::new(e.x, e.y, e.theta, e.kappa, e.dkappa, e.ddkappa)
    }
}

fn default_samples() -> usize {
    200
}

/// Options of {@link eta3Spline} (and {@link eta4Spline}).
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct Eta3Options {
    #[tsify(type = "EtaEnd")]
    start: EndOptions,
    #[tsify(type = "EtaEnd")]
    end: EndOptions,
    /// [η1 … η6] (η⁴: [η1 … η8]), or [η1, η2] for the simplified spline (the others 0).
    /// η1, η2 > 0. A `Float64Array` is accepted too.
    eta: Vec<f64>,
    /// Number of samples, uniform in arc length, 2 … 1e5 (default 200).
    #[serde(default = "default_samples")]
    samples: usize,
}

/// Options of {@link eta4Spline}: as {@link Eta3Options}, with `eta` = [η1 … η8] (or [η1, η2]).
#[tsify::declare]
#[allow(dead_code)] // declares the TypeScript only
type Eta4Options = Eta3Options;

/// The core work of one call (build and sample), without the conversions: for `benchCore`.
pub(super) fn core(order: EtaOrder, options: JsValue) -> Result<impl FnMut() -> Result<(), crate::Error>, JsValue> {
    let o: Eta3Options = parse(options)?;
    let (a, b): (EndpointData, EndpointData) = (o.start.into(), o.end.into());
    Ok(move || {
        let sp = EtaSpline::new(order, a, b, &o.eta)?;
        std::hint::black_box(sp.sample(o.samples)?);
        Ok(())
    })
}

/// Bernstein control points.
#[derive(Serialize, Tsify)]
struct EtaControl {
    x: Samples, y: Samples,
}

/// A sampled η-spline. Arrays hold `samples` points uniform in arc length from start to end.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct EtaSplineResult {
    /// Arc length (m).
    length: f64,
    /// Arc length at each sample (m).
    s: Samples, x: Samples, y: Samples,
    /// Tangent angle, continuous, starting at the start heading (rad).
    theta: Samples,
    /// Curvature κ (1/m).
    kappa: Samples,
    /// dκ/ds (1/m²).
    dkappa: Samples,
    /// d²κ/ds² (1/m³): in {@link Eta4SplineResult} only.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    ddkappa: Option<Samples>,
    /// The curve parameter u ∈ [0, 1] at each sample (its spacing shows the parametric speed).
    u: Samples,
    /// Bernstein control points (degree 7 or 9).
    control: EtaControl,
    /// max |κ| over the samples.
    kappa_max: f64,
    /// max |κ̇| over the samples.
    dkappa_max: f64,
    /// Smallest parametric speed |p′(u)| met; near 0 means a cusp or loop.
    min_speed: f64,
    /// False when |p′(u)| nearly vanishes somewhere (κ is then unbounded there).
    regular: bool,
    /// Human-readable warnings (e.g. not regular).
    warnings: Vec<String>,
}

/// As {@link EtaSplineResult}, with d²κ/ds².
#[derive(Serialize, Tsify)]
struct Eta4SplineResult {
    #[serde(flatten)]
    spline: EtaSplineResult,
    /// d²κ/ds² (1/m³).
    ddkappa: Samples,
}

/// The spline of `options`, sampled, and its d²κ/ds² samples.
fn spline(order: EtaOrder, o: &Eta3Options) -> Result<(EtaSplineResult, Samples), crate::Error> {
    let sp = EtaSpline::new(order, o.start.into(), o.end.into(), &o.eta)?;
    let samples = sp.sample(o.samples)?;
    let max_abs = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let ctrl = sp.bezier().control_points();
    let p = samples.path;
    let result = EtaSplineResult {
        length: sp.length(),
        kappa_max: max_abs(&p.kappa),
        dkappa_max: max_abs(&p.dkappa),
        s: p.s.into(), x: p.x.into(), y: p.y.into(), theta: p.theta.into(), kappa: p.kappa.into(),
        dkappa: p.dkappa.into(),
        ddkappa: None,
        u: samples.u.into(),
        control: EtaControl { x: ctrl.iter().map(|c| c.x).collect(), y: ctrl.iter().map(|c| c.y).collect() },
        min_speed: sp.min_speed(),
        regular: sp.is_regular(),
        warnings: sp.warnings(),
    };
    Ok((result, samples.ddkappa.into()))
}

/// Build an η³-spline (G³, degree 7) between two poses with curvature data and sample it
/// uniformly in arc length.
///
/// ```js
/// const r = eta3Spline({
///   start: { x: 0, y: 0, theta: 0, kappa: 0, dkappa: 0 },
///   end: { x: 10, y: 4, theta: 0.5 },
///   eta: [11, 11, 0, 0, 0, 0],
///   samples: 200,
/// });
/// r.length; r.x[199]; // 10 (the end pose)
/// ```
/// Throws an `Error` with a readable message on bad input (η1 ≤ 0, non-finite values, …).
#[wasm_bindgen(js_name = eta3Spline, unchecked_return_type = "EtaSplineResult")]
pub fn eta3_spline(#[wasm_bindgen(unchecked_param_type = "Eta3Options")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: Eta3Options = parse(options)?;
    to_js(&spline(EtaOrder::Eta3, &o)?.0)
}

impl EtaSplineResult {
    /// The fast path's layout (read by `eta3Spline` in js/fast.js): length; s, x, y, theta,
    /// kappa, dkappa and u, `samples` each; the control-point count and their x and y;
    /// kappaMax, dkappaMax, minSpeed, regular (0/1); the warning count and their label ids.
    /// (`ddkappa` is η⁴'s, which has no fast path.)
    fn write_fast(&self, b: &mut Vec<f64>) -> Result<(), crate::Error> {
        b.push(self.length);
        for v in [&self.s, &self.x, &self.y, &self.theta, &self.kappa, &self.dkappa, &self.u] {
            b.extend_from_slice(&v.0);
        }
        b.push(self.control.x.0.len() as f64);
        b.extend_from_slice(&self.control.x.0);
        b.extend_from_slice(&self.control.y.0);
        b.extend([self.kappa_max, self.dkappa_max, self.min_speed, f64::from(u8::from(self.regular))]);
        b.push(self.warnings.len() as f64);
        for w in &self.warnings {
            b.push(super::fast::label(w)?);
        }
        Ok(())
    }
}

/// `eta3Spline` with numbers (the JS layer's fast path, src/wasm/fast.rs). Input area: each
/// end's x, y, θ, κ, κ̇, κ̈ (0 when not given), the number of η values (0 … 6), six η slots and
/// the sample count (NaN: the default). The result buffer's address, or 0.
#[wasm_bindgen(js_name = eta3SplineFast)]
pub fn eta3_spline_fast() -> usize {
    use super::fast;
    let [x0, y0, t0, k0, dk0, ddk0, x1, y1, t1, k1, dk1, ddk1, n, e0, e1, e2, e3, e4, e5, samples] = fast::input();
    let eta_all = [e0, e1, e2, e3, e4, e5];
    fast::finish(|b| {
        // The η count is required (NaN is not "the default" here).
        let Some(n) = (!n.is_nan()).then(|| fast::count(n, 0, 0, 6)).flatten() else { return Err(crate::Error::invalid("")) };
        let eta = &eta_all[..n];
        let ends = [x0, y0, t0, k0, dk0, ddk0, x1, y1, t1, k1, dk1, ddk1];
        let samples = fast::count(samples, default_samples(), 0, usize::MAX >> 1).filter(|_| fast::finite(&ends) && fast::finite(eta));
        let Some(samples) = samples else { return Err(crate::Error::invalid("")) };
        let end = |x, y, theta, kappa, dkappa, ddkappa| EndOptions { x, y, theta, kappa, dkappa, ddkappa };
        let o = Eta3Options { start: end(x0, y0, t0, k0, dk0, ddk0), end: end(x1, y1, t1, k1, dk1, ddk1), eta: eta.to_vec(), samples };
        spline(EtaOrder::Eta3, &o)?.0.write_fast(b)
    })
}

/// Build an η⁴-spline (G⁴, degree 9) between two poses with curvature data up to d²κ/ds²
/// and sample it uniformly in arc length.
///
/// ```js
/// const r = eta4Spline({ start: { x: 18, y: 3, theta: 2.356, kappa: -0.25 },
///                        end: { x: 0, y: 0, theta: Math.PI }, eta: [30.33, 17.31] });
/// r.ddkappa; // Float64Array
/// ```
#[wasm_bindgen(js_name = eta4Spline, unchecked_return_type = "Eta4SplineResult")]
pub fn eta4_spline(#[wasm_bindgen(unchecked_param_type = "Eta4Options")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: Eta3Options = parse(options)?;
    let (spline, ddkappa) = spline(EtaOrder::Eta4, &o)?;
    to_js(&Eta4SplineResult { spline, ddkappa })
}
