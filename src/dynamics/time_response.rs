//! Time response of a [`StateSpace`] to a sampled input: exact first-order-hold (FOH)
//! discretisation, streamed sample by sample with bounded memory.
//!
//! # First-order hold (exact for a piecewise-linear input)
//! Between samples `t_k` and `t_{k+1} = t_k + Δt` the input is taken linear,
//! `u(t_k + τ) = u_k + (τ/Δt)(u_{k+1} − u_k)`: a smooth input is reproduced to `O(Δt²)`, where a
//! zero-order hold (a staircase) is only `O(Δt)` and delays the signal by `Δt/2`. The augmented
//! system `[ż; u̇; δ̇] = [[A, B, 0], [0, 0, I/Δt], [0, 0, 0]] [z; u; δ]` with `δ = u_{k+1} − u_k`
//! constant over the step is linear and autonomous, so
//!
//! `exp([[A, B, 0], [0, 0, I/Δt], [0, 0, 0]] Δt) = [[Φ, Γ_a, Γ_b], [0, I, I], [0, 0, I]]`,
//!
//! `z_{k+1} = Φ z_k + Γ_a u_k + Γ_b (u_{k+1} − u_k) = Φ z_k + (Γ_a − Γ_b) u_k + Γ_b u_{k+1}`,
//! `y_k = C z_k + D u_k`
//!
//! with `Φ = e^{AΔt}`, `Γ_a = ∫₀^Δt e^{Aσ} dσ B`, `Γ_b = (1/Δt) ∫₀^Δt e^{Aσ}(Δt − σ) dσ B`
//! (Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., §6.3.2, the
//! "triangle hold equivalent"). One matrix exponential ([`super::expm`]) gives all three blocks;
//! no inverse of `A` is needed (the exponential is balanced first, [`super::expm::expm_balanced`]), so singular `A` (rigid-body modes of a free vehicle, the base
//! integrators of a shaker rig, massless states) is handled like any other. The samples `y_k` are
//! exact for the piecewise-linear input, for any `Δt`.
//!
//! # Stiff models and modes above Nyquist
//! The map is exact for every `Δt`: a mode of any frequency is propagated by its exact `e^{λΔt}`
//! (|·| < 1 for a damped mode), so nothing blows up however far the model's modes lie above the
//! sample rate. What a sampled signal cannot do is *show* a mode above `fs/2`: its free
//! oscillation at `f_d` appears in the samples at the alias `|f_d − round(f_d/fs)·fs|`, and a FOH
//! input (whose spectrum falls as `sinc²(fΔt)`) barely excites it, so its forced part is its
//! quasi-static response to the linear segments (exact, attenuated, aliased). Those modes are
//! listed in [`Discretised::above_nyquist`]; raise the sample rate to resolve them.
//!
//! # Memory
//! [`Simulator`] holds the state, the previous input and the matrices (`Φ`, `Γ`, `C`, `D`,
//! row-major): `O(n_z² + n_z n_u)` whatever the length of the record. The caller decides what to
//! keep of the outputs.

use faer::Mat;

use super::expm::expm_balanced;
use super::state_space::{AnalysisError, StateSpace};

/// A mode whose natural frequency lies above the Nyquist frequency `fs/2`.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeAboveNyquist {
    /// Pole natural frequency `|λ|/2π`, Hz.
    pub natural_freq_hz: f64,
    /// Damped frequency `|Im λ|/2π`, Hz (0 for a real pole).
    pub damped_freq_hz: f64,
    /// `−Re λ/|λ|`.
    pub damping_ratio: f64,
    /// Frequency at which its free oscillation appears in the samples, Hz.
    pub aliased_freq_hz: f64,
}

/// Row-major dense matrix for the streaming mat-vec products.
#[derive(Clone, Debug)]
struct RowMajor {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl RowMajor {
    fn from_block(m: &Mat<f64>, r0: usize, c0: usize, rows: usize, cols: usize) -> Self {
        let mut data = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                data.push(m[(r0 + i, c0 + j)]);
            }
        }
        Self { rows, cols, data }
    }
    /// `out += self · x`.
    fn mul_add(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate().take(self.rows) {
            let row = &self.data[i * self.cols..(i + 1) * self.cols];
            *o += row.iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
        }
    }
}

/// The exact FOH discretisation of a state space at a sample rate (module docs).
#[derive(Clone, Debug)]
pub struct Discretised {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// `Φ = e^{AΔt}`.
    phi: RowMajor,
    /// `Γ_a − Γ_b` (coefficient of `u_k`).
    gamma_k: RowMajor,
    /// `Γ_b` (coefficient of `u_{k+1}`).
    gamma_k1: RowMajor,
    c: RowMajor,
    d: RowMajor,
    /// Modes above `fs/2` (module docs), ascending.
    pub above_nyquist: Vec<ModeAboveNyquist>,
    /// Squarings the (balanced) matrix exponential took, a measure of stiffness.
    pub squarings: u32,
    n_states: usize,
    n_inputs: usize,
    n_outputs: usize,
}

impl Discretised {
    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.n_states
    }
    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.n_inputs
    }
    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.n_outputs
    }
    /// `Φ[i, j]` (for tests and exports).
    pub fn phi(&self, i: usize, j: usize) -> f64 {
        self.phi.data[i * self.phi.cols + j]
    }
}

/// The augmented matrix `[[AΔt, BΔt, 0], [0, 0, I], [0, 0, 0]]` (module docs).
fn augmented(ss: &StateSpace, dt_s: f64) -> Mat<f64> {
    let (nz, nu) = (ss.a.nrows(), ss.b.ncols());
    Mat::from_fn(nz + 2 * nu, nz + 2 * nu, |i, j| {
        if i < nz && j < nz {
            ss.a[(i, j)] * dt_s
        } else if i < nz && j < nz + nu {
            ss.b[(i, j - nz)] * dt_s
        } else if i >= nz && i < nz + nu && j == i + nu {
            1.0
        } else {
            0.0
        }
    })
}

/// Modes of `A` above `fs/2` (module docs).
fn modes_above_nyquist(
    ss: &StateSpace,
    fs_hz: f64,
) -> Result<Vec<ModeAboveNyquist>, AnalysisError> {
    if ss.a.nrows() == 0 {
        return Ok(Vec::new());
    }
    let eig =
        ss.a.eigenvalues()
            .map_err(|_| AnalysisError::NoConvergence)?;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut out: Vec<ModeAboveNyquist> = eig
        .iter()
        .filter(|l| l.im >= 0.0)
        .filter_map(|l| {
            let mag = (l.re * l.re + l.im * l.im).sqrt();
            let f_n = mag / two_pi;
            (f_n > 0.5 * fs_hz).then(|| {
                let f_d = l.im.abs() / two_pi;
                ModeAboveNyquist {
                    natural_freq_hz: f_n,
                    damped_freq_hz: f_d,
                    damping_ratio: -l.re / mag,
                    aliased_freq_hz: (f_d - (f_d / fs_hz).round() * fs_hz).abs(),
                }
            })
        })
        .collect();
    out.sort_by(|a, b| a.natural_freq_hz.total_cmp(&b.natural_freq_hz));
    Ok(out)
}

/// Discretises `ss` exactly for a first-order-hold input sampled at `sample_rate_hz`.
pub fn discretise_foh(ss: &StateSpace, sample_rate_hz: f64) -> Result<Discretised, AnalysisError> {
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(AnalysisError::InvalidArgument(format!(
            "sample rate must be finite and > 0 Hz, got {sample_rate_hz}"
        )));
    }
    let dt = 1.0 / sample_rate_hz;
    let (nz, nu, ny) = (ss.a.nrows(), ss.b.ncols(), ss.c.nrows());
    let m = augmented(ss, dt);
    let (e, squarings) = expm_balanced(&m)?;
    let phi = RowMajor::from_block(&e, 0, 0, nz, nz);
    let gamma_a = RowMajor::from_block(&e, 0, nz, nz, nu);
    let gamma_b = RowMajor::from_block(&e, 0, nz + nu, nz, nu);
    let gamma_k = RowMajor {
        rows: nz,
        cols: nu,
        data: gamma_a
            .data
            .iter()
            .zip(&gamma_b.data)
            .map(|(a, b)| a - b)
            .collect(),
    };
    Ok(Discretised {
        sample_rate_hz,
        phi,
        gamma_k,
        gamma_k1: gamma_b,
        c: RowMajor::from_block(&ss.c, 0, 0, ny, nz),
        d: RowMajor::from_block(&ss.d, 0, 0, ny, nu),
        above_nyquist: modes_above_nyquist(ss, sample_rate_hz)?,
        squarings,
        n_states: nz,
        n_inputs: nu,
        n_outputs: ny,
    })
}

/// Where a [`Simulator`] is, without the system it runs ([`Simulator::suspend`]).
#[derive(Clone, Debug, Default)]
pub struct SimulatorState {
    z: Vec<f64>,
    z_next: Vec<f64>,
    u_prev: Option<Vec<f64>>,
}

/// Streams a [`Discretised`] system: push `u_k`, get `y_k` (module docs).
#[derive(Clone, Debug)]
pub struct Simulator<'a> {
    sys: &'a Discretised,
    z: Vec<f64>,
    z_next: Vec<f64>,
    u_prev: Option<Vec<f64>>,
}

impl<'a> Simulator<'a> {
    /// Starts at rest (`z = 0`).
    pub fn new(sys: &'a Discretised) -> Self {
        Self {
            sys,
            z: vec![0.0; sys.n_states],
            z_next: vec![0.0; sys.n_states],
            u_prev: None,
        }
    }

    /// The current state `z_k`.
    pub fn state(&self) -> &[f64] {
        &self.z
    }

    /// Lets go of the system, keeping where the run is (to continue later, e.g. in the next
    /// frame of a browser that has no threads: [`Simulator::resume`]).
    pub fn suspend(self) -> SimulatorState {
        SimulatorState {
            z: self.z,
            z_next: self.z_next,
            u_prev: self.u_prev,
        }
    }

    /// Continues a suspended run on the same system (`state` from [`Simulator::suspend`] of a
    /// simulator of `sys`; a state of another size starts at rest).
    pub fn resume(sys: &'a Discretised, state: SimulatorState) -> Self {
        if state.z.len() != sys.n_states {
            return Self::new(sys);
        }
        Self {
            sys,
            z: state.z,
            z_next: state.z_next,
            u_prev: state.u_prev,
        }
    }

    /// Takes the next input sample `u_k` (length `n_inputs`) and writes `y_k` (length
    /// `n_outputs`). The first call gives `y_0 = C z_0 + D u_0`; each later call first advances
    /// the state over one step with the hold between the previous and this input.
    pub fn push(&mut self, u: &[f64], y: &mut [f64]) -> Result<(), AnalysisError> {
        let s = self.sys;
        if u.len() != s.n_inputs || y.len() != s.n_outputs {
            return Err(AnalysisError::InvalidArgument(format!(
                "input/output lengths {}/{}, expected {}/{}",
                u.len(),
                y.len(),
                s.n_inputs,
                s.n_outputs
            )));
        }
        if let Some(prev) = &mut self.u_prev {
            self.z_next.iter_mut().for_each(|v| *v = 0.0);
            s.phi.mul_add(&self.z, &mut self.z_next);
            s.gamma_k.mul_add(prev, &mut self.z_next);
            s.gamma_k1.mul_add(u, &mut self.z_next);
            std::mem::swap(&mut self.z, &mut self.z_next);
            prev.copy_from_slice(u);
        } else {
            self.u_prev = Some(u.to_vec());
        }
        y.iter_mut().for_each(|v| *v = 0.0);
        s.c.mul_add(&self.z, y);
        s.d.mul_add(u, y);
        Ok(())
    }
}

/// Time of sample `k`: `t_k = t₀ + k/fs` (one formula for the simulation, its printout and
/// its rating).
pub fn sample_time_s(t0_s: f64, sample_rate_hz: f64, k: usize) -> f64 {
    t0_s + k as f64 / sample_rate_hz
}

/// Runs `sys` from rest over `n_samples` samples `t_k` ([`sample_time_s`]): `input(t_k, u)` fills
/// `u_k` (zeroed before the call), `sink(k, t_k, y_k)` receives each output sample. Memory is
/// that of one [`Simulator`], whatever `n_samples`.
pub fn simulate(
    sys: &Discretised,
    t0_s: f64,
    n_samples: usize,
    mut input: impl FnMut(f64, &mut [f64]),
    mut sink: impl FnMut(usize, f64, &[f64]),
) -> Result<(), AnalysisError> {
    let mut sim = Simulator::new(sys);
    let mut u = vec![0.0; sys.n_inputs];
    let mut y = vec![0.0; sys.n_outputs];
    for k in 0..n_samples {
        let t = sample_time_s(t0_s, sys.sample_rate_hz, k);
        u.iter_mut().for_each(|v| *v = 0.0);
        input(t, &mut u);
        sim.push(&u, &mut y)?;
        sink(k, t, &y);
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::dynamics::state_space::{Partition, Signal, StateLayout};
    use std::f64::consts::PI;

    /// SDOF `m ẍ + c ẋ + k x = F`, outputs x and ẍ (acceleration with D = 1/m).
    pub(crate) fn sdof(m: f64, c: f64, k: f64) -> StateSpace {
        let sig = |n: &str| Signal {
            name: n.into(),
            unit: String::new(),
        };
        StateSpace {
            a: Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-k / m, -c / m]][i][j]),
            b: Mat::from_fn(2, 1, |i, _| [0.0, 1.0 / m][i]),
            c: Mat::from_fn(2, 2, |i, j| [[1.0, 0.0], [-k / m, -c / m]][i][j]),
            d: Mat::from_fn(2, 1, |i, _| [0.0, 1.0 / m][i]),
            inputs: vec![sig("f")],
            outputs: vec![sig("x"), sig("a")],
            states: vec!["x".into(), "v".into()],
            layout: StateLayout {
                n_massive: 1,
                n_damped_massless: 0,
                n_base: 0,
            },
            partition: Partition {
                massive: vec![0],
                damped_massless: vec![],
                static_massless: vec![],
            },
        }
    }

    fn run(ss: &StateSpace, fs: f64, n: usize, u: impl Fn(f64) -> f64) -> Vec<[f64; 2]> {
        let d = discretise_foh(ss, fs).unwrap();
        let mut sim = Simulator::new(&d);
        let mut y = [0.0; 2];
        (0..n)
            .map(|k| {
                sim.push(&[u(k as f64 / fs)], &mut y).unwrap();
                y
            })
            .collect()
    }

    /// A ramp `F = r t` is piecewise linear, so FOH is exact for it at any Δt: the closed-form
    /// ramp response of an undamped SDOF, `x = (r/k)(t − sin(ω t)/ω)`, at Δt = 0.1 s with ω = 7
    /// rad/s (0.7 rad per step, far from a fine step; 1e-12 relative to the peak: rounding only).
    #[test]
    fn ramp_is_exact_at_a_coarse_step() {
        let (m, k, r): (f64, f64, f64) = (2.0, 98.0, 3.0);
        let w = (k / m).sqrt();
        let fs = 10.0;
        let y = run(&sdof(m, 0.0, k), fs, 200, |t| r * t);
        let peak = y.iter().map(|v| v[0].abs()).fold(0.0, f64::max);
        for (i, v) in y.iter().enumerate() {
            let t = i as f64 / fs;
            let exact = r / k * (t - (w * t).sin() / w);
            assert!(
                (v[0] - exact).abs() < 1e-12 * peak,
                "{i}: {} vs {exact}",
                v[0]
            );
        }
    }

    /// A sine force from rest on a damped SDOF against the closed-form transient plus steady
    /// state (Thomson & Dahleh, *Theory of Vibration*, §3.1 and §4.1): FOH error is O(Δt²), so at
    /// 64 samples per forcing period and 20 per damped period the displacement matches to 2e-3 of
    /// its peak and halving Δt divides the error by ~4 (second order, checked as > 3.5).
    #[test]
    fn sine_from_rest_is_second_order_accurate() {
        let (m, c, k): (f64, f64, f64) = (1.0, 0.4, 400.0);
        let f = 2.0;
        let w = 2.0 * PI * f;
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        // Steady state x_p = X sin(wt − φ); the homogeneous part cancels x_p(0), ẋ_p(0).
        let den = Complex::new(k - m * w * w, c * w);
        let h = Complex::new(1.0, 0.0) / den;
        let (xa, ph) = (h.norm(), h.arg());
        let xp = |t: f64| xa * (w * t + ph).sin();
        let vp0 = xa * w * ph.cos();
        let xp0 = xa * ph.sin();
        let exact = |t: f64| {
            let (a1, a2) = (-xp0, (-vp0 - zeta * wn * xp0) / wd);
            xp(t) + (-zeta * wn * t).exp() * (a1 * (wd * t).cos() + a2 * (wd * t).sin())
        };
        let err_at = |fs: f64| {
            let n = (3.0 * fs) as usize;
            run(&sdof(m, c, k), fs, n, |t| (w * t).sin())
                .iter()
                .enumerate()
                .map(|(i, v)| (v[0] - exact(i as f64 / fs)).abs())
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err_at(128.0), err_at(256.0));
        assert!(e1 < 2e-3 * xa, "{e1:e} vs peak {xa:e}");
        assert!(e1 / e2 > 3.5, "order: {e1:e} / {e2:e}");
    }

    use num_complex::Complex64 as Complex;

    /// A stiff model (a 5 kHz mode sampled at 100 Hz, `‖AΔt‖` ≈ 1e4) stays bounded and is listed
    /// above Nyquist with its alias; the 2 Hz mode driven by the same input is unaffected (the
    /// blocks are uncoupled, so its output must match its own discretisation to 1e-10 of the peak).
    #[test]
    fn stiff_mode_does_not_blow_up_and_is_reported() {
        let (slow, fast) = (2.0 * PI * 2.0, 2.0 * PI * 5000.0);
        let mut ss = sdof(1.0, 0.02 * slow, slow * slow);
        let a = Mat::from_fn(4, 4, |i, j| match (i, j) {
            (0, 1) | (2, 3) => 1.0,
            (1, 0) => -slow * slow,
            (1, 1) => -0.02 * slow,
            (3, 2) => -fast * fast,
            (3, 3) => -0.01 * fast,
            _ => 0.0,
        });
        ss.a = a;
        ss.b = Mat::from_fn(4, 1, |i, _| if i % 2 == 1 { 1.0 } else { 0.0 });
        ss.c = Mat::from_fn(2, 4, |i, j| if j == 2 * i { 1.0 } else { 0.0 });
        ss.d = Mat::zeros(2, 1);
        let fs = 100.0;
        let d = discretise_foh(&ss, fs).unwrap();
        assert_eq!(d.above_nyquist.len(), 1);
        assert!((d.above_nyquist[0].natural_freq_hz - 5000.0).abs() < 1e-6);
        assert!(d.above_nyquist[0].aliased_freq_hz <= 50.0);
        let slow_only = discretise_foh(&sdof(1.0, 0.02 * slow, slow * slow), fs).unwrap();
        let mut sim = Simulator::new(&d);
        let mut sim_slow = Simulator::new(&slow_only);
        let (mut y, mut ys) = ([0.0; 2], [0.0; 2]);
        let (mut err, mut peak) = (0.0_f64, 0.0_f64);
        for k in 0..2000 {
            let u = (2.0 * PI * 3.0 * k as f64 / fs).sin();
            sim.push(&[u], &mut y).unwrap();
            sim_slow.push(&[u], &mut ys).unwrap();
            assert!(y.iter().all(|v| v.is_finite() && v.abs() < 1.0));
            err = err.max((y[0] - ys[0]).abs());
            peak = peak.max(ys[0].abs());
        }
        // The block structure survives balancing, the Padé solve and the squarings exactly; only
        // the number of squarings differs, so the difference is rounding over 2000 steps.
        assert!(err <= 1e-10 * peak, "{err:e} vs peak {peak:e}");
        assert!(d.squarings <= 8, "balanced squarings {}", d.squarings);
    }
}
