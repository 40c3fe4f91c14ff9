//! Model updating: calibrate a scenario's parameters to measured or published modes.
//!
//! Given target modes `f̂_t` (undamped, damped or peak frequencies, optionally with a measured
//! shape) and free parameters `p_j ∈ [min_j, max_j]` addressed by the validator's field paths
//! ([`path`]), minimise
//!
//! `F(x) = ½ Σ_t r_t²`, `r_t = w_t (f_t(x) − f̂_t)/f̂_t`, `x_j = ln p_j`,
//!
//! by a bounded Levenberg-Marquardt iteration (Madsen, Nielsen & Tingleff, *Methods for
//! Non-Linear Least Squares Problems*, 2nd ed., 2004, §3.2; bounds by projection onto the box):
//! `(JᵀJ + μ I) δ = −Jᵀr`, `x ← Π(x + δ)`, with the gain ratio `ρ` of actual to predicted
//! reduction deciding acceptance and `μ ← μ max(1/3, 1 − (2ρ − 1)³)` or `μ ← μν, ν ← 2ν`. Log
//! parameters keep them positive and make the Jacobian scale-free. `J` comes from the analytic
//! eigenvalue and pole derivatives of [`sensitivity`]. Targets are paired with modes by MAC and
//! frequency and tracked across iterations ([`pairing`]); at the end the singular values of the
//! scaled Jacobian say which parameters the targets determine ([`identifiability`]). A fit whose
//! Jacobian has a null direction is reported `undetermined`, never `converged`.
//!
//! Stopping: `‖Π(x − ∇F) − x‖∞ ≤ 1e-12` (projected gradient), `‖δ‖∞ ≤ 1e-12 (1 + ‖x‖∞)`,
//! `F ≤ 1e-26` (every target within ~1e-13), or the iteration limit.

pub mod evaluate;
pub mod identifiability;
pub mod pairing;
pub mod path;
pub mod sensitivity;
pub mod targets;
pub mod uff_targets;

use serde::Serialize;
use serde_json::Value;

use evaluate::{Evaluator, ModelPoint};
use identifiability::Identifiability;
use pairing::{ResolvedShape, model_frequency_hz, pair_initial, pair_tracked, tracking_shape};
use sensitivity::{LOG_STEP, frequency_derivative, matrix_derivatives};
use targets::{TargetKind, Targets};

/// Errors of the calibration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    /// A field of the targets or of the scenario is wrong.
    #[error("{}{reason}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
    Field {
        /// Field path.
        path: String,
        /// Why.
        reason: String,
    },
    /// The model failed at some parameter values (assembly, validation, eigensolution).
    #[error("calibration: {0}")]
    Model(String),
}

/// Settings.
#[derive(Clone, Debug, PartialEq)]
pub struct CalibrationOptions {
    /// Iteration limit.
    pub max_iterations: usize,
}

impl Default for CalibrationOptions {
    fn default() -> Self {
        Self {
            max_iterations: 100,
        }
    }
}

/// How the iteration ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// A stopping test held and the targets determine every parameter.
    Converged,
    /// A stopping test held but some parameter combination is undetermined (see
    /// [`Identifiability::undetermined`]).
    Undetermined,
    /// The iteration limit was reached.
    MaxIterations,
}

/// One parameter's result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParameterResult {
    /// Field path.
    pub path: String,
    /// Tied paths (scaled by `final/initial` too).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub tied: Vec<String>,
    /// Value before.
    pub initial: f64,
    /// Value after.
    #[serde(rename = "final")]
    pub final_value: f64,
    /// At `min` or `max` at the end.
    pub at_bound: bool,
}

/// One target with its paired model mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeResult {
    /// Target frequency, Hz.
    pub target_hz: f64,
    /// Which frequency.
    pub kind: TargetKind,
    /// The target's label.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// The paired mode's frequency of that kind after calibration, Hz.
    pub model_hz: f64,
    /// Before calibration, Hz.
    pub initial_model_hz: f64,
    /// `(model − target)/target`.
    pub relative_error: f64,
    /// Index of the paired mode among all modes (rigid-body first).
    pub mode_index: usize,
    /// The paired mode's undamped frequency, Hz.
    pub undamped_hz: f64,
    /// Its damping ratio.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Its label.
    pub model_label: String,
    /// MAC with the target's shape, when one was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mac: Option<f64>,
    /// Lowest MAC between the mode and the one it was paired with at the previous accepted
    /// iterate (1: it never changed character).
    pub tracking_mac: f64,
}

/// The calibration's result.
#[derive(Clone, Debug, Serialize)]
pub struct CalibrationResult {
    /// How it ended.
    pub status: Status,
    /// The parameters.
    pub parameters: Vec<ParameterResult>,
    /// The targets and their modes.
    pub modes: Vec<ModeResult>,
    /// Accepted steps.
    pub iterations: usize,
    /// `√(Σ r_t²)` after.
    pub residual: f64,
    /// Before.
    pub initial_residual: f64,
    /// Largest `|model − target|/target` after.
    pub max_relative_error: f64,
    /// What the targets determine.
    pub identifiability: Identifiability,
    /// The updated scenario.
    pub scenario: Value,
}

/// A point with its pairing and residuals.
struct Iterate {
    point: ModelPoint,
    pairs: Vec<usize>,
    freqs: Vec<f64>,
    r: Vec<f64>,
    /// The paired modes' shapes at every node (the tracking reference).
    shapes: Vec<Vec<f64>>,
    tracking_mac: Vec<f64>,
}

impl Iterate {
    fn cost(&self) -> f64 {
        0.5 * self.r.iter().map(|x| x * x).sum::<f64>()
    }
}

/// Calibrates `scenario` (its JSON value) to `targets` (checked here first): [`Calibration`]
/// run to the end.
pub fn calibrate(
    scenario: &Value,
    targets: &Targets,
    opts: &CalibrationOptions,
) -> Result<CalibrationResult, CalibrationError> {
    let mut c = Calibration::new(scenario, targets, opts)?;
    while c.step()? {}
    Ok(c.finish())
}

/// A calibration in progress. [`Calibration::step`] takes one Levenberg-Marquardt iteration (a
/// trial step and, when it is accepted, the new Jacobian), so that a caller without threads
/// (the app in the browser) can run one step per frame and show progress; [`calibrate`] runs it
/// to the end.
pub struct Calibration {
    targets: Targets,
    ev: Evaluator,
    spec: crate::model::VehicleSpec,
    lo: Vec<f64>,
    hi: Vec<f64>,
    it: Iterate,
    jac: Vec<Vec<f64>>,
    mu: f64,
    nu: f64,
    /// Accepted steps.
    iterations: usize,
    /// Iterations taken (accepted or not), bounded by `max_iterations`.
    trials: usize,
    max_iterations: usize,
    stopped: bool,
    min_tracking: Vec<f64>,
    initial_freqs: Vec<f64>,
    initial_residual: f64,
}

impl Calibration {
    /// Checks the targets, evaluates the starting point, pairs the targets with modes and
    /// computes the first Jacobian.
    pub fn new(
        scenario: &Value,
        targets: &Targets,
        opts: &CalibrationOptions,
    ) -> Result<Self, CalibrationError> {
        targets::check(targets, scenario)?;
        let needs_poles = targets.modes.iter().any(|m| m.kind != TargetKind::Undamped);
        let mut ev = Evaluator::new(scenario, &targets.parameters, needs_poles)?;
        let x0 = ev.x0();
        let (lo, hi) = ev.bounds();
        let (point, spec) = ev.point(&x0)?;
        let shapes = resolve_shapes(targets, &point)?;
        let init_pairs = pair_initial(&targets.modes, &shapes, &point.modes);
        let pairs = complete(&init_pairs, targets)?;
        let it = iterate_from(point, pairs, targets)?;
        let initial_freqs = it.freqs.clone();
        let initial_residual = it.cost().sqrt() * std::f64::consts::SQRT_2;
        let jac = jacobian(&mut ev, &it, targets, &spec)?;
        let mu = 1e-3 * max_diag(&jac);
        Ok(Self {
            targets: targets.clone(),
            ev,
            spec,
            lo,
            hi,
            it,
            jac,
            mu,
            nu: 2.0,
            iterations: 0,
            trials: 0,
            max_iterations: opts.max_iterations,
            stopped: false,
            min_tracking: vec![1.0; targets.modes.len()],
            initial_freqs,
            initial_residual,
        })
    }

    /// One iteration; `Ok(true)` while the iteration goes on.
    pub fn step(&mut self) -> Result<bool, CalibrationError> {
        if self.stopped || self.trials >= self.max_iterations {
            return Ok(false);
        }
        self.trials += 1;
        let g = gradient(&self.jac, &self.it.r);
        let x = &self.it.point.x;
        if projected_gradient_norm(x, &g, &self.lo, &self.hi) <= 1e-12 || self.it.cost() <= 1e-26 {
            self.stopped = true;
            return Ok(false);
        }
        let Some((x_new, predicted)) =
            projected_step(&self.jac, &g, self.mu, x, &self.lo, &self.hi)?
        else {
            self.stopped = true;
            return Ok(false);
        };
        let trial = self
            .ev
            .point(&x_new)
            .and_then(|(p, _)| tracked(p, &self.it.shapes, &self.targets));
        match trial {
            Ok(t) if predicted > 0.0 && t.cost() < self.it.cost() => {
                let rho = (self.it.cost() - t.cost()) / predicted;
                self.mu *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                self.nu = 2.0;
                for (m, v) in self.min_tracking.iter_mut().zip(&t.tracking_mac) {
                    *m = m.min(*v);
                }
                self.it = t;
                self.iterations += 1;
                self.jac = jacobian(&mut self.ev, &self.it, &self.targets, &self.spec)?;
            }
            // A failed model (e.g. a bound reached an invalid value) is a rejected step.
            _ => {
                self.mu *= self.nu;
                self.nu *= 2.0;
            }
        }
        if !self.mu.is_finite() {
            self.stopped = true;
            return Ok(false);
        }
        Ok(self.trials < self.max_iterations)
    }

    /// Accepted steps so far and the residual `‖r‖` of the current iterate.
    pub fn progress(&self) -> (usize, f64) {
        (
            self.iterations,
            self.it.cost().sqrt() * std::f64::consts::SQRT_2,
        )
    }

    /// The result at the current iterate (identifiability from its Jacobian).
    pub fn finish(self) -> CalibrationResult {
        let names: Vec<String> = self
            .targets
            .parameters
            .iter()
            .map(|p| p.path.clone())
            .collect();
        let ident = identifiability::identifiability(&self.jac, &names);
        let status = if !self.stopped {
            Status::MaxIterations
        } else if ident.undetermined.is_empty() {
            Status::Converged
        } else {
            Status::Undetermined
        };
        result(
            &self.ev,
            &self.it,
            &self.targets,
            &self.initial_freqs,
            self.initial_residual,
            self.iterations,
            ident,
            status,
            &self.min_tracking,
        )
    }
}

/// Every target needs a mode.
fn complete(pairs: &[Option<usize>], targets: &Targets) -> Result<Vec<usize>, CalibrationError> {
    pairs
        .iter()
        .enumerate()
        .map(|(t, p)| {
            p.ok_or_else(|| CalibrationError::Field {
                path: format!("modes[{t}]"),
                reason: format!(
                    "no model mode left to pair with the {} Hz target (more targets than elastic \
                     modes, or no oscillatory pole for a {:?} target)",
                    targets.modes[t].frequency_hz, targets.modes[t].kind
                ),
            })
        })
        .collect()
}

/// Resolves target shapes' nodes to indices of `sys.nodes`.
fn resolve_shapes(
    targets: &Targets,
    point: &ModelPoint,
) -> Result<Vec<Option<ResolvedShape>>, CalibrationError> {
    let nodes = &point.system.nodes;
    targets
        .modes
        .iter()
        .enumerate()
        .map(|(t, m)| {
            let Some(shape) = &m.shape else {
                return Ok(None);
            };
            shape
                .iter()
                .map(|(name, v)| {
                    nodes
                        .iter()
                        .position(|nd| format!("{}/{}", nd.component, nd.node) == *name)
                        .map(|k| (k, *v))
                        .ok_or_else(|| CalibrationError::Field {
                            path: format!("modes[{t}].shape.{name}"),
                            reason: "no such node '<component>/<node>' in the scenario".to_owned(),
                        })
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Some)
        })
        .collect()
}

/// The residuals of a point with given pairs.
fn iterate_from(
    point: ModelPoint,
    pairs: Vec<usize>,
    targets: &Targets,
) -> Result<Iterate, CalibrationError> {
    let mut freqs = Vec::with_capacity(pairs.len());
    let mut r = Vec::with_capacity(pairs.len());
    for (t, &m) in pairs.iter().enumerate() {
        let target = &targets.modes[t];
        let mode = &point.modes[m];
        let f = model_frequency_hz(mode, target.kind).ok_or_else(|| {
            CalibrationError::Model(format!(
                "the mode paired with target modes[{t}] ({:.4} Hz, {}) has no {:?} frequency \
                 (overdamped)",
                mode.frequency_hz, mode.label, target.kind
            ))
        })?;
        freqs.push(f);
        r.push(target.weight.unwrap_or(1.0) * (f - target.frequency_hz) / target.frequency_hz);
    }
    let shapes = pairs
        .iter()
        .map(|&m| tracking_shape(&point.modes[m]))
        .collect();
    Ok(Iterate {
        point,
        tracking_mac: vec![1.0; pairs.len()],
        pairs,
        freqs,
        r,
        shapes,
    })
}

/// The point with its targets tracked from `reference`.
fn tracked(
    point: ModelPoint,
    reference: &[Vec<f64>],
    targets: &Targets,
) -> Result<Iterate, CalibrationError> {
    let (pairs, macs) = pair_tracked(reference, &point.modes);
    let pairs = complete(&pairs, targets)?;
    let mut it = iterate_from(point, pairs, targets)?;
    it.tracking_mac = macs;
    Ok(it)
}

/// `J_tj = ∂r_t/∂ln p_j` ([`sensitivity`]).
fn jacobian(
    ev: &mut Evaluator,
    it: &Iterate,
    targets: &Targets,
    spec: &crate::model::VehicleSpec,
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    let nt = targets.modes.len();
    let np = targets.parameters.len();
    let n = it.point.system.mass.nrows();
    let mut jac = vec![vec![0.0; np]; nt];
    for j in 0..np {
        let mut xp = it.point.x.clone();
        let mut xm = it.point.x.clone();
        xp[j] += LOG_STEP;
        xm[j] -= LOG_STEP;
        let column: Vec<f64> = if ev.in_reduced_beam(j, spec) {
            let (p, _) = ev.point(&xp)?;
            let (m, _) = ev.point(&xm)?;
            let fp = tracked(p, &it.shapes, targets)?.freqs;
            let fm = tracked(m, &it.shapes, targets)?.freqs;
            fp.iter()
                .zip(&fm)
                .map(|(a, b)| (a - b) / (2.0 * LOG_STEP))
                .collect()
        } else {
            let (_, _, sp) = ev.system_at(&xp)?;
            let (_, _, sm) = ev.system_at(&xm)?;
            let d = matrix_derivatives(&sp, &sm, LOG_STEP, n)?;
            (0..nt)
                .map(|t| {
                    let mode = &it.point.modes[it.pairs[t]];
                    frequency_derivative(&it.point.system, mode, targets.modes[t].kind, &d)
                })
                .collect::<Result<Vec<_>, _>>()?
        };
        for (t, df) in column.into_iter().enumerate() {
            let target = &targets.modes[t];
            jac[t][j] = target.weight.unwrap_or(1.0) * df / target.frequency_hz;
        }
    }
    Ok(jac)
}

/// The model frequencies `f_t` of the targets at `x` and their derivatives `∂f_t/∂ln p_j` (the
/// Jacobian before scaling), pairing by frequency (or shape) at `x`: for tests and tools.
pub fn frequencies_and_sensitivities(
    scenario: &Value,
    targets: &Targets,
) -> Result<(Vec<f64>, Vec<Vec<f64>>), CalibrationError> {
    targets::check(targets, scenario)?;
    let needs_poles = targets.modes.iter().any(|m| m.kind != TargetKind::Undamped);
    let mut ev = Evaluator::new(scenario, &targets.parameters, needs_poles)?;
    let x0 = ev.x0();
    let (point, spec) = ev.point(&x0)?;
    let shapes = resolve_shapes(targets, &point)?;
    let pairs = complete(
        &pair_initial(&targets.modes, &shapes, &point.modes),
        targets,
    )?;
    let it = iterate_from(point, pairs, targets)?;
    let jac = jacobian(&mut ev, &it, targets, &spec)?;
    let unscaled = jac
        .iter()
        .enumerate()
        .map(|(t, row)| {
            let m = &targets.modes[t];
            row.iter()
                .map(|v| v * m.frequency_hz / m.weight.unwrap_or(1.0))
                .collect()
        })
        .collect();
    Ok((it.freqs, unscaled))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `Jᵀ r`.
fn gradient(jac: &[Vec<f64>], r: &[f64]) -> Vec<f64> {
    let np = jac.first().map_or(0, Vec::len);
    (0..np)
        .map(|j| jac.iter().zip(r).map(|(row, rt)| row[j] * rt).sum())
        .collect()
}

/// `δᵀ JᵀJ δ`.
fn quad_jtj(jac: &[Vec<f64>], d: &[f64]) -> f64 {
    jac.iter().map(|row| dot(row, d).powi(2)).sum()
}

/// Largest diagonal entry of `JᵀJ` (the scale of the initial damping `μ₀ = 1e-3 max diag`).
fn max_diag(jac: &[Vec<f64>]) -> f64 {
    let np = jac.first().map_or(0, Vec::len);
    let m = (0..np)
        .map(|j| jac.iter().map(|row| row[j] * row[j]).sum::<f64>())
        .fold(0.0f64, f64::max);
    if m > 0.0 { m } else { 1.0 }
}

/// `‖Π(x − g) − x‖∞`: zero at a stationary point of the bounded problem.
fn projected_gradient_norm(x: &[f64], g: &[f64], lo: &[f64], hi: &[f64]) -> f64 {
    (0..x.len())
        .map(|j| ((x[j] - g[j]).clamp(lo[j], hi[j]) - x[j]).abs())
        .fold(0.0f64, f64::max)
}

/// The LM step projected onto the box and its predicted reduction `−(gᵀs + ½ sᵀJᵀJ s)`, or
/// `None` when the projected step is below `1e-12 (1 + ‖x‖∞)` (converged in `x`).
fn projected_step(
    jac: &[Vec<f64>],
    g: &[f64],
    mu: f64,
    x: &[f64],
    lo: &[f64],
    hi: &[f64],
) -> Result<Option<(Vec<f64>, f64)>, CalibrationError> {
    let delta = lm_step(jac, g, mu)?;
    let x_new: Vec<f64> = (0..delta.len())
        .map(|j| (x[j] + delta[j]).clamp(lo[j], hi[j]))
        .collect();
    let step: Vec<f64> = x_new.iter().zip(x).map(|(a, b)| a - b).collect();
    let xmax = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if step.iter().fold(0.0f64, |m, v| m.max(v.abs())) <= 1e-12 * (1.0 + xmax) {
        return Ok(None);
    }
    let predicted = -(dot(g, &step) + 0.5 * quad_jtj(jac, &step));
    Ok(Some((x_new, predicted)))
}

/// Solves `(JᵀJ + μ I) δ = −g` by Cholesky (symmetric positive definite for `μ > 0`).
fn lm_step(jac: &[Vec<f64>], g: &[f64], mu: f64) -> Result<Vec<f64>, CalibrationError> {
    let np = g.len();
    let a = faer::Mat::from_fn(np, np, |i, j| {
        jac.iter().map(|row| row[i] * row[j]).sum::<f64>() + if i == j { mu } else { 0.0 }
    });
    let b = faer::Mat::from_fn(np, 1, |i, _| -g[i]);
    let llt = a
        .llt(faer::Side::Lower)
        .map_err(|_| CalibrationError::Model("the damped normal equations are singular".into()))?;
    let x = faer::linalg::solvers::Solve::solve(&llt, &b);
    Ok((0..np).map(|i| x[(i, 0)]).collect())
}

#[allow(clippy::too_many_arguments)]
fn result(
    ev: &Evaluator,
    it: &Iterate,
    targets: &Targets,
    initial_freqs: &[f64],
    initial_residual: f64,
    iterations: usize,
    identifiability: Identifiability,
    status: Status,
    min_tracking: &[f64],
) -> CalibrationResult {
    let (lo, hi) = ev.bounds();
    let p0 = ev.initial_values();
    let parameters = ev
        .params()
        .iter()
        .enumerate()
        .map(|(j, p)| ParameterResult {
            path: p.path.clone(),
            tied: p.tied.clone(),
            initial: p0[j],
            final_value: path::get(&it.point.value, &p.path).unwrap_or(f64::NAN),
            at_bound: it.point.x[j] <= lo[j] + 1e-12 || it.point.x[j] >= hi[j] - 1e-12,
        })
        .collect();
    let modes: Vec<ModeResult> = targets
        .modes
        .iter()
        .enumerate()
        .map(|(t, target)| {
            let mode = &it.point.modes[it.pairs[t]];
            let mac = target.shape.as_ref().and_then(|_| {
                resolve_shapes(targets, &it.point)
                    .ok()
                    .and_then(|s| s[t].as_ref().map(|s| pairing::target_mac(s, mode)))
            });
            ModeResult {
                target_hz: target.frequency_hz,
                kind: target.kind,
                label: target.label.clone(),
                model_hz: it.freqs[t],
                initial_model_hz: initial_freqs[t],
                relative_error: (it.freqs[t] - target.frequency_hz) / target.frequency_hz,
                mode_index: mode.index,
                undamped_hz: mode.frequency_hz,
                damping_ratio: mode.damping_ratio,
                model_label: mode.label.clone(),
                mac,
                tracking_mac: min_tracking[t],
            }
        })
        .collect();
    let max_relative_error = modes
        .iter()
        .fold(0.0f64, |m, r| m.max(r.relative_error.abs()));
    CalibrationResult {
        status,
        parameters,
        modes,
        iterations,
        residual: it.cost().sqrt() * std::f64::consts::SQRT_2,
        initial_residual,
        max_relative_error,
        identifiability,
        scenario: it.point.value.clone(),
    }
}
