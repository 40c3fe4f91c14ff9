//! Frequency response `H(jω)` for any set of inputs and outputs on any frequency grid.
//!
//! # Methods
//!
//! **Direct solve (the reference).** Per frequency, `(K − ω²M + jωC) X = F` by complex LU with
//! partial pivoting, in the system's own coordinates: it needs no partition, works with a singular
//! `M` (massless nodes), and has no properness restriction. A base-acceleration input `a_b`
//! enters as `F = −(M_b + C_b/(jω) + K_b/(jω)²) a_b` (`v_b = a_b/jω`, `x_b = a_b/(jω)²`), so it is
//! singular at ω = 0. Outputs: displacement `r X`, velocity `jω r X`, acceleration `−ω² r X`,
//! with `r = from_coords[axis, :]` (absolute coordinates, so the absolute acceleration is exact).
//!
//! **State space, Hessenberg (fast, "factor once, evaluate many").** After an exact balancing
//! similarity `D⁻¹ A D` (powers of two; [`super::linalg_complex::balance`]), `A = Q H Qᵀ` once
//! (O(n³), [`super::linalg_complex::hessenberg`]), `B̃ = Qᵀ B`, `C̃ = C Q`; then per frequency
//! `H(jω) = C̃ (jωI − H)⁻¹ B̃ + D` with an O(n²) Hessenberg elimination shared by all inputs and an
//! O(n²) substitution per input. Orthogonal similarity only, no eigenvectors, so it is exact and
//! stable even when `A` is defective (a free vehicle: Jordan blocks at λ = 0).
//!
//! **Singular frequencies.** A pivot below `n ε max(‖·‖)` (exactly on an undamped pole, at 0 Hz
//! for a free vehicle or a base input) returns [`AnalysisError::SingularAtFrequency`]; never a
//! panic, never a silent infinity.

use faer::Mat;
use faer::linalg::solvers::Solve;
use num_complex::Complex64;

use super::linalg_complex::{ShiftedWork, balance, hessenberg, max_abs, shifted_hessenberg_solve};
use super::state_space::{
    AnalysisError, Input, InputKind, Output, Quantity, Signal, StateSpace, load_vector, output_row,
    validate,
};
use super::system::SecondOrderSystem;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// `n` equally spaced frequencies from `f_min_hz` to `f_max_hz` inclusive.
pub fn linear_grid(f_min_hz: f64, f_max_hz: f64, n: usize) -> Result<Vec<f64>, AnalysisError> {
    if n == 0 || !(f_min_hz.is_finite() && f_max_hz.is_finite()) || f_max_hz < f_min_hz {
        return Err(AnalysisError::InvalidArgument(format!(
            "linear grid {f_min_hz}..{f_max_hz} Hz with {n} points"
        )));
    }
    if n == 1 {
        return Ok(vec![f_min_hz]);
    }
    let step = (f_max_hz - f_min_hz) / (n - 1) as f64;
    Ok((0..n)
        .map(|i| {
            if i == n - 1 {
                f_max_hz
            } else {
                f_min_hz + step * i as f64
            }
        })
        .collect())
}

/// `n` logarithmically spaced frequencies from `f_min_hz` (> 0) to `f_max_hz` inclusive.
pub fn log_grid(f_min_hz: f64, f_max_hz: f64, n: usize) -> Result<Vec<f64>, AnalysisError> {
    if f_min_hz.is_nan() || f_min_hz <= 0.0 {
        return Err(AnalysisError::InvalidArgument(format!(
            "log grid needs f_min > 0, got {f_min_hz} Hz"
        )));
    }
    let e = linear_grid(f_min_hz.ln(), f_max_hz.ln(), n)?;
    let mut out: Vec<f64> = e.into_iter().map(f64::exp).collect();
    if let Some(first) = out.first_mut() {
        *first = f_min_hz;
    }
    if let Some(last) = out.last_mut() {
        *last = f_max_hz;
    }
    Ok(out)
}

/// Frequency response on a grid.
#[derive(Clone, Debug)]
pub struct Frf {
    pub frequencies_hz: Vec<f64>,
    pub inputs: Vec<Signal>,
    pub outputs: Vec<Signal>,
    /// `values[(k · n_out + o) · n_in + i]` = H of output `o` to input `i` at frequency `k`.
    pub values: Vec<Complex64>,
}

impl Frf {
    fn zeros(freqs: &[f64], inputs: Vec<Signal>, outputs: Vec<Signal>) -> Self {
        let len = freqs.len() * inputs.len() * outputs.len();
        Self {
            frequencies_hz: freqs.to_vec(),
            inputs,
            outputs,
            values: vec![Complex64::new(0.0, 0.0); len],
        }
    }
    /// H of output `o` to input `i` at frequency index `k`.
    pub fn get(&self, k: usize, o: usize, i: usize) -> Complex64 {
        self.values[(k * self.outputs.len() + o) * self.inputs.len() + i]
    }
    /// H of output `o` to input `i` over the whole grid.
    pub fn response(&self, o: usize, i: usize) -> Vec<Complex64> {
        (0..self.frequencies_hz.len())
            .map(|k| self.get(k, o, i))
            .collect()
    }
    /// `max |H − other| / max |other|` over the grid and all pairs (the verification measure).
    pub fn max_relative_difference(&self, other: &Frf) -> f64 {
        let num = self
            .values
            .iter()
            .zip(other.values.iter())
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).norm()));
        let den = other.values.iter().fold(0.0_f64, |m, b| m.max(b.norm()));
        if self.values.len() != other.values.len() {
            f64::INFINITY
        } else if den > 0.0 {
            num / den
        } else {
            num
        }
    }
}

/// Direct solve of `(K − ω²M + jωC) X = F` per frequency (the reference method).
pub fn frf_direct(
    sys: &SecondOrderSystem,
    inputs: &[Input],
    outputs: &[Output],
    freqs_hz: &[f64],
) -> Result<Frf, AnalysisError> {
    validate(sys)?;
    let n = sys.mass.nrows();
    let nu = inputs.len();
    let ny = outputs.len();
    let mut loads = Mat::<f64>::zeros(n, nu);
    let mut base_cols: Vec<Option<usize>> = vec![None; nu];
    for (k, inp) in inputs.iter().enumerate() {
        match &inp.kind {
            InputKind::Loads(l) => {
                let f = load_vector(sys, l)?;
                for i in 0..n {
                    loads[(i, k)] = f[i];
                }
            }
            InputKind::BaseAcceleration(j) => {
                if sys.base.as_ref().is_none_or(|b| *j >= b.names.len()) {
                    return Err(AnalysisError::UnknownBase { index: *j });
                }
                base_cols[k] = Some(*j);
            }
        }
    }
    let rows: Vec<Vec<f64>> = outputs
        .iter()
        .map(|o| output_row(sys, o))
        .collect::<Result<_, _>>()?;
    let (m_max, c_max, k_max) = (
        max_abs(&sys.mass),
        max_abs(&sys.damping),
        max_abs(&sys.stiffness),
    );
    let mut frf = Frf::zeros(
        freqs_hz,
        inputs.iter().map(|i| i.signal.clone()).collect(),
        outputs.iter().map(|o| o.signal.clone()).collect(),
    );
    for (kf, &f) in freqs_hz.iter().enumerate() {
        let w = TWO_PI * f;
        let jw = Complex64::new(0.0, w);
        let z = Mat::<Complex64>::from_fn(n, n, |i, j| {
            Complex64::new(
                sys.stiffness[(i, j)] - w * w * sys.mass[(i, j)],
                w * sys.damping[(i, j)],
            )
        });
        let mut rhs = Mat::<Complex64>::zeros(n, nu);
        for k in 0..nu {
            if let Some(j) = base_cols[k] {
                let b = sys
                    .base
                    .as_ref()
                    .ok_or(AnalysisError::UnknownBase { index: j })?;
                if w == 0.0 {
                    return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
                }
                for i in 0..n {
                    rhs[(i, k)] = -(Complex64::new(b.mass_coupling[(i, j)], 0.0)
                        + b.damping_coupling[(i, j)] / jw
                        + b.stiffness_coupling[(i, j)] / (jw * jw));
                }
            } else {
                for i in 0..n {
                    rhs[(i, k)] = Complex64::new(loads[(i, k)], 0.0);
                }
            }
        }
        let lu = z.partial_piv_lu();
        let u = lu.U();
        // Pivot threshold: n ε times the size of the entries of K − ω²M + jωC.
        let zscale = k_max + w * w * m_max + w.abs() * c_max;
        let tol = (n as f64) * f64::EPSILON * zscale;
        if (0..n).any(|i| u[(i, i)].norm().is_nan() || u[(i, i)].norm() <= tol) {
            return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
        }
        let x = lu.solve(&rhs);
        for (o, (out, r)) in outputs.iter().zip(rows.iter()).enumerate() {
            let factor = match out.quantity {
                Quantity::Displacement => Complex64::new(1.0, 0.0),
                Quantity::Velocity => jw,
                Quantity::Acceleration => Complex64::new(-w * w, 0.0),
            };
            for k in 0..nu {
                let mut acc = Complex64::new(0.0, 0.0);
                for (i, &ri) in r.iter().enumerate() {
                    if ri != 0.0 {
                        acc += x[(i, k)] * ri;
                    }
                }
                let v = acc * factor;
                if !(v.re.is_finite() && v.im.is_finite()) {
                    return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
                }
                frf.values[(kf * ny + o) * nu + k] = v;
            }
        }
    }
    Ok(frf)
}

/// State-space FRF by Hessenberg reduction: factor once, O(n²) per frequency.
#[derive(Clone, Debug)]
pub struct HessenbergFrf {
    n: usize,
    /// `H`, row-major `n × n`.
    h_rows: Vec<f64>,
    /// `B̃ = Qᵀ B`, row-major `n × n_in`.
    bt_rows: Vec<f64>,
    /// `C̃ = C Q`, row-major `n_out × n`.
    ct_rows: Vec<f64>,
    d: Mat<f64>,
    h_scale: f64,
    inputs: Vec<Signal>,
    outputs: Vec<Signal>,
}

impl HessenbergFrf {
    /// Reduces `A` to Hessenberg form and transforms `B`, `C`.
    pub fn new(ss: &StateSpace) -> Result<Self, AnalysisError> {
        let n = ss.a.nrows();
        // Exact diagonal similarity first (module docs of linalg_complex): A_b = D⁻¹ A D,
        // B_b = D⁻¹ B, C_b = C D.
        let (a_bal, d) = balance(&ss.a);
        let b_bal = Mat::from_fn(n, ss.b.ncols(), |i, j| ss.b[(i, j)] / d[i]);
        let c_bal = Mat::from_fn(ss.c.nrows(), n, |i, j| ss.c[(i, j)] * d[j]);
        let hs = hessenberg(&a_bal);
        let bt = hs.q.transpose() * &b_bal;
        let ct = &c_bal * &hs.q;
        let nu = ss.b.ncols();
        let ny = ss.c.nrows();
        let mut h_rows = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                h_rows[i * n + j] = hs.h[(i, j)];
            }
        }
        let mut bt_rows = vec![0.0; n * nu];
        for i in 0..n {
            for k in 0..nu {
                bt_rows[i * nu + k] = bt[(i, k)];
            }
        }
        let mut ct_rows = vec![0.0; ny * n];
        for o in 0..ny {
            for i in 0..n {
                ct_rows[o * n + i] = ct[(o, i)];
            }
        }
        let h_scale = max_abs(&hs.h);
        if !h_scale.is_finite() {
            return Err(AnalysisError::NonFinite("A".to_string()));
        }
        Ok(Self {
            n,
            h_rows,
            bt_rows,
            ct_rows,
            d: ss.d.clone(),
            h_scale,
            inputs: ss.inputs.clone(),
            outputs: ss.outputs.clone(),
        })
    }

    /// `H(j 2π f)` on the grid.
    pub fn evaluate(&self, freqs_hz: &[f64]) -> Result<Frf, AnalysisError> {
        let n = self.n;
        let nu = self.inputs.len();
        let ny = self.outputs.len();
        let mut frf = Frf::zeros(freqs_hz, self.inputs.clone(), self.outputs.clone());
        let mut work = ShiftedWork::new(n);
        let mut y = vec![Complex64::new(0.0, 0.0); n * nu];
        for (kf, &f) in freqs_hz.iter().enumerate() {
            let s = Complex64::new(0.0, TWO_PI * f);
            for (yi, &bi) in y.iter_mut().zip(self.bt_rows.iter()) {
                *yi = Complex64::new(bi, 0.0);
            }
            let tol = (n.max(1) as f64) * f64::EPSILON * self.h_scale.max(s.norm());
            if !shifted_hessenberg_solve(&self.h_rows, n, s, &mut y, nu, &mut work, tol) {
                return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
            }
            for o in 0..ny {
                let crow = &self.ct_rows[o * n..o * n + n];
                for k in 0..nu {
                    let mut acc = Complex64::new(self.d[(o, k)], 0.0);
                    for (i, &ci) in crow.iter().enumerate() {
                        acc += y[i * nu + k] * ci;
                    }
                    frf.values[(kf * ny + o) * nu + k] = acc;
                }
            }
        }
        Ok(frf)
    }
}

/// State-space FRF by the Hessenberg method (convenience wrapper).
pub fn frf_state_space(ss: &StateSpace, freqs_hz: &[f64]) -> Result<Frf, AnalysisError> {
    HessenbergFrf::new(ss)?.evaluate(freqs_hz)
}

/// Default bound on the 1-norm condition number of the eigenvector matrix for [`ModalFrf`].
pub const DEFAULT_MAX_EIGENVECTOR_CONDITION: f64 = 1e6;

/// State-space FRF by diagonalisation `A = V Λ V⁻¹`: `H(s) = D + Σ_k (C v_k)(w_kᵀ B)/(s − λ_k)`,
/// O(n · n_out · n_in) per frequency. Refused (typed error) when `V` is ill-conditioned, e.g. a
/// free vehicle whose rigid-body modes make `A` defective; [`frf_fast`] then falls back to
/// [`HessenbergFrf`].
#[derive(Clone, Debug)]
pub struct ModalFrf {
    /// Real poles (and any pole whose conjugate partner was not found).
    poles: Vec<Complex64>,
    /// `residues[(k · n_out + o) · n_in + i] = (C v_k)_o (w_kᵀ B)_i` for `poles[k]`.
    residues: Vec<Complex64>,
    /// Oscillatory pairs `(−2 Re λ, |λ|²)`, one entry per pair (Im λ > 0).
    pairs: Vec<(f64, f64)>,
    /// Per pair and (o, i): `(a, b)` of `(a s + b) / (s² − 2 Re λ s + |λ|²)`, `a = 2 Re R`,
    /// `b = −2 Re(R λ̄)` (the pair `R/(s−λ) + R̄/(s−λ̄)` of a real system).
    pair_coeffs: Vec<(f64, f64)>,
    d: Mat<f64>,
    /// 1-norm condition number estimate of the eigenvectors `V_b` of the balanced `A`
    /// (`‖V_b‖₁ ‖V_b⁻¹‖₁`).
    pub condition: f64,
    scale: f64,
    inputs: Vec<Signal>,
    outputs: Vec<Signal>,
}

fn norm1(m: &Mat<Complex64>) -> f64 {
    (0..m.ncols())
        .map(|j| (0..m.nrows()).map(|i| m[(i, j)].norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

impl ModalFrf {
    /// Eigendecomposition of `A`; errors with [`AnalysisError::IllConditionedEigenvectors`] when
    /// `cond₁(V) > max_condition`, [`AnalysisError::NoConvergence`] if the solver fails.
    pub fn new(ss: &StateSpace, max_condition: f64) -> Result<Self, AnalysisError> {
        let n = ss.a.nrows();
        let nu = ss.b.ncols();
        let ny = ss.c.nrows();
        // Eigen-decompose the balanced A_b = D⁻¹ A D (exact, powers of two): the same poles, and
        // V = D V_b, so C V = (C D) V_b and V⁻¹ B = V_b⁻¹ (D⁻¹ B). Unbalanced, faer's QR needed
        // more than 13 min for the 917 states of `benchmark_chain(500)`; balanced 0.8 s.
        let (a_bal, dscale) = balance(&ss.a);
        let eig = a_bal.eigen().map_err(|_| AnalysisError::NoConvergence)?;
        let v = eig.U().to_owned();
        let poles: Vec<Complex64> = eig.S().column_vector().iter().copied().collect();
        let lu = v.partial_piv_lu();
        let v_inv = lu.solve(Mat::<Complex64>::identity(n, n));
        let condition = norm1(&v) * norm1(&v_inv);
        if !condition.is_finite() || condition > max_condition {
            return Err(AnalysisError::IllConditionedEigenvectors {
                condition,
                limit: max_condition,
            });
        }
        let bc =
            Mat::<Complex64>::from_fn(n, nu, |i, j| Complex64::new(ss.b[(i, j)] / dscale[i], 0.0));
        let cc =
            Mat::<Complex64>::from_fn(ny, n, |i, j| Complex64::new(ss.c[(i, j)] * dscale[j], 0.0));
        let b_hat = &v_inv * &bc;
        let c_hat = &cc * &v;
        let scale = poles.iter().fold(0.0_f64, |m, p| m.max(p.norm()));
        let tol_im = 1e-12 * scale;
        let n_up = poles.iter().filter(|p| p.im > tol_im).count();
        let n_down = poles.iter().filter(|p| p.im < -tol_im).count();
        let use_pairs = n_up == n_down;
        let mut real_poles = Vec::new();
        let mut residues = Vec::new();
        let mut pairs = Vec::new();
        let mut pair_coeffs = Vec::new();
        for (k, &lam) in poles.iter().enumerate() {
            let res = (0..ny)
                .flat_map(|o| (0..nu).map(move |i| (o, i)))
                .map(|(o, i)| c_hat[(o, k)] * b_hat[(k, i)]);
            if use_pairs && lam.im > tol_im {
                pairs.push((-2.0 * lam.re, lam.norm_sqr()));
                pair_coeffs.extend(res.map(|r| (2.0 * r.re, -2.0 * (r * lam.conj()).re)));
            } else if use_pairs && lam.im < -tol_im {
                // Accounted for by its partner.
            } else {
                real_poles.push(lam);
                residues.extend(res);
            }
        }
        Ok(Self {
            poles: real_poles,
            residues,
            pairs,
            pair_coeffs,
            d: ss.d.clone(),
            condition,
            scale,
            inputs: ss.inputs.clone(),
            outputs: ss.outputs.clone(),
        })
    }

    /// `H(j 2π f)` on the grid.
    pub fn evaluate(&self, freqs_hz: &[f64]) -> Result<Frf, AnalysisError> {
        let n = self.poles.len() + 2 * self.pairs.len();
        let nu = self.inputs.len();
        let ny = self.outputs.len();
        let mut frf = Frf::zeros(freqs_hz, self.inputs.clone(), self.outputs.clone());
        let mut inv = vec![Complex64::new(0.0, 0.0); self.poles.len()];
        let m = ny * nu;
        let mut acc = vec![Complex64::new(0.0, 0.0); m];
        for (kf, &f) in freqs_hz.iter().enumerate() {
            let s = Complex64::new(0.0, TWO_PI * f);
            let tol = (n.max(1) as f64) * f64::EPSILON * self.scale.max(s.norm());
            for (x, p) in inv.iter_mut().zip(self.poles.iter()) {
                let dlt = s - p;
                if dlt.norm() <= tol {
                    return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
                }
                *x = Complex64::new(1.0, 0.0) / dlt;
            }
            for o in 0..ny {
                for i in 0..nu {
                    acc[o * nu + i] = Complex64::new(self.d[(o, i)], 0.0);
                }
            }
            for (k, x) in inv.iter().enumerate() {
                let r = &self.residues[k * m..k * m + m];
                for (a, rr) in acc.iter_mut().zip(r.iter()) {
                    *a += rr * x;
                }
            }
            let w = s.im;
            for (p, &(two_neg_re, abs2)) in self.pairs.iter().enumerate() {
                // s² − 2 Re λ s + |λ|² at s = jω.
                let den = Complex64::new(abs2 - w * w, two_neg_re * w);
                if den.norm() <= tol * self.scale.max(s.norm()) {
                    return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
                }
                let q = Complex64::new(1.0, 0.0) / den;
                let coeffs = &self.pair_coeffs[p * m..p * m + m];
                for (acc_i, &(a, b)) in acc.iter_mut().zip(coeffs.iter()) {
                    *acc_i += Complex64::new(b, a * w) * q;
                }
            }
            frf.values[kf * m..kf * m + m].copy_from_slice(&acc);
        }
        Ok(frf)
    }
}

/// Which fast method [`frf_fast`] used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FastMethod {
    Modal,
    Hessenberg,
}

/// Modal diagonalisation when the eigenvector matrix is well conditioned
/// ([`DEFAULT_MAX_EIGENVECTOR_CONDITION`]), else the Hessenberg method.
pub fn frf_fast(ss: &StateSpace, freqs_hz: &[f64]) -> Result<(Frf, FastMethod), AnalysisError> {
    match ModalFrf::new(ss, DEFAULT_MAX_EIGENVECTOR_CONDITION) {
        Ok(m) => Ok((m.evaluate(freqs_hz)?, FastMethod::Modal)),
        Err(AnalysisError::IllConditionedEigenvectors { .. } | AnalysisError::NoConvergence) => {
            Ok((
                HessenbergFrf::new(ss)?.evaluate(freqs_hz)?,
                FastMethod::Hessenberg,
            ))
        }
        Err(e) => Err(e),
    }
}
