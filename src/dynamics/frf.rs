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
    AnalysisError, Input, InputKind, Output, Quantity, Signal, StateSpace, build_state_space,
    load_vector, output_row, validate,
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
    frf_direct_refined(sys, inputs, outputs, freqs_hz, 0)
}

/// [`frf_direct`] with `steps` steps of mixed-precision iterative refinement
/// ([`super::refinement`]): the exact solution of the stored matrices, rounded once, where the
/// plain solve loses `ε cond(K − ω²M + jωC)` (a free vehicle at low frequency). The reference of
/// the accuracy tests; O(n²) per step and input beyond the plain solve.
pub fn frf_direct_refined(
    sys: &SecondOrderSystem,
    inputs: &[Input],
    outputs: &[Output],
    freqs_hz: &[f64],
    steps: usize,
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
        let mut x = lu.solve(&rhs);
        for _ in 0..steps {
            x += lu.solve(&refinement_residual(sys, w, &x, &rhs));
        }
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

/// `F − (K − ω²M + jωC) X` column by column in double-double ([`super::refinement::residual`]).
fn refinement_residual(
    sys: &SecondOrderSystem,
    w: f64,
    x: &Mat<Complex64>,
    rhs: &Mat<Complex64>,
) -> Mat<Complex64> {
    let n = x.nrows();
    let mut r = Mat::<Complex64>::zeros(n, x.ncols());
    for k in 0..x.ncols() {
        let xk: Vec<Complex64> = (0..n).map(|i| x[(i, k)]).collect();
        let fk: Vec<Complex64> = (0..n).map(|i| rhs[(i, k)]).collect();
        let matrices = [&sys.stiffness, &sys.mass, &sys.damping];
        for (i, v) in super::refinement::residual(matrices, w, w * w, &xk, &fk)
            .into_iter()
            .enumerate()
        {
            r[(i, k)] = v;
        }
    }
    r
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

/// Default bound on the 1-norm condition number of the modal basis for [`ModalFrf`]: the
/// evaluation by residues loses about `ε κ` relative accuracy, so 1e6 keeps it near 1e-10.
pub const DEFAULT_MAX_EIGENVECTOR_CONDITION: f64 = 1e6;

/// Singular values of `A_bᵏ` below this fraction of the largest count as zero (the
/// generalised null space): round-off leaves them near `n ε`; an elastic pole `λ` gives
/// `(|λ| / ‖A_b‖)ᵏ`, 6e-4 for the paper's 2 Hz mode at `k = 2`.
const NULL_SPACE_TOL: f64 = 1e-10;
/// Largest index of the zero eigenvalue searched (a rigid-body motion gives Jordan blocks of 2).
const MAX_NILPOTENT_INDEX: usize = 4;
/// Largest relative coupling `‖Â₁₂‖, ‖Â₂₁‖ / ‖Â‖` left between the two blocks after the split.
const MAX_SPLIT_COUPLING: f64 = 1e-9;

/// State-space FRF by residues, exact for a free vehicle whose `A` is defective.
///
/// **Split (Fitting decomposition).** With `k` the index of the eigenvalue 0 (the smallest `k`
/// with `dim ker Aᵏ = dim ker Aᵏ⁺¹`), `ℝⁿ = ker Aᵏ ⊕ range Aᵏ` and both are invariant under `A`
/// (Fitting's lemma; Horn & Johnson, *Matrix Analysis*, §3.2). Orthonormal bases `N` of
/// `ker Aᵏ` (right singular vectors of `Aᵏ` for its zero singular values) and `R` of
/// `range Aᵏ` (left singular vectors for the others) give `T = [N R]` and
/// `T⁻¹ A T = diag(A_N, A_R)`, `A_N` nilpotent (`A_Nᵏ = 0`), `A_R` invertible.
///
/// **Rigid-body block, closed form.** `(sI − A_N)⁻¹ = Σ_{j<k} A_Nʲ / sʲ⁺¹` exactly (the Neumann
/// series of a nilpotent matrix terminates), so its share of `H` is
/// `Σ_{j<k} (C_N A_Nʲ B_N) / sʲ⁺¹` with `C_N = C N`, `B_N` the first rows of `T⁻¹ B`: for a free
/// vehicle `G₀/s + G₁/s²` (the rigid-body velocity and displacement).
///
/// **Elastic block, residues.** `A_R = V Λ V⁻¹` and
/// `H_R(s) = Σ_k (C_R v_k)(w_kᵀ B_R)/(s − λ_k)`, conjugate pairs combined into the real form
/// `(a s + b)/(s² − 2 Re λ s + |λ|²)`: O(n · n_out · n_in) per frequency instead of the O(n²) of
/// [`HessenbergFrf`].
///
/// **Honesty.** The reported [`ModalFrf::condition`] is `cond₁(T) · cond₁(V)`; above the caller's
/// bound, or when the split leaves a coupling above 1e-11, construction fails with
/// [`AnalysisError::IllConditionedEigenvectors`] and [`frf_fast`] (and the analyses) take the
/// balanced Hessenberg path, which needs no eigenvectors.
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
    /// `rigid_terms[j · n_out n_in + o · n_in + i] = (C_N A_Nʲ B_N)_{oi}`, `j < nilpotent_index`.
    rigid_terms: Vec<f64>,
    d: Mat<f64>,
    /// 1-norm condition number estimate of the modal basis: `cond₁(T) · cond₁(V)` (`T` the
    /// rigid/elastic split, `V` the elastic eigenvectors; `T = I` without zero eigenvalues).
    pub condition: f64,
    /// Dimension of the generalised null space of `A` (12 for a free vehicle: six rigid-body
    /// motions, each a Jordan block of 2).
    pub rigid_states: usize,
    /// Index `k` of the zero eigenvalue (`A_Nᵏ = 0`; 0 without rigid-body states).
    pub nilpotent_index: usize,
    scale: f64,
    inputs: Vec<Signal>,
    outputs: Vec<Signal>,
}

impl ModalFrf {
    /// The elastic poles, rad/s: every real pole and the upper pole `Re λ + j Im λ` (Im > 0) of
    /// each oscillatory pair, recovered from the pair's `(−2 Re λ, |λ|²)`. The rigid-body block's
    /// zero eigenvalues are not among them.
    pub fn poles(&self) -> Vec<Complex64> {
        let pairs = self.pairs.iter().map(|&(two_neg_re, abs2)| {
            let re = -0.5 * two_neg_re;
            Complex64::new(re, (abs2 - re * re).max(0.0).sqrt())
        });
        self.poles.iter().copied().chain(pairs).collect()
    }
}

fn norm1(m: &Mat<Complex64>) -> f64 {
    (0..m.ncols())
        .map(|j| (0..m.nrows()).map(|i| m[(i, j)].norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn norm1_real(m: &Mat<f64>) -> f64 {
    (0..m.ncols())
        .map(|j| (0..m.nrows()).map(|i| m[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The rigid/elastic split of `A` (struct docs of [`ModalFrf`]).
struct Split {
    /// Dimension of `ker Aᵏ`.
    dim: usize,
    /// Index of the zero eigenvalue.
    index: usize,
    /// `T = [N R]` and its inverse.
    t: Mat<f64>,
    t_inv: Mat<f64>,
    /// `T⁻¹ A T` (block diagonal up to round-off).
    a_hat: Mat<f64>,
    condition: f64,
}

/// `dim ker Aᵏ` and the SVD of `Aᵏ` for the smallest `k` at which the kernel stops growing.
fn generalised_null_space(
    a: &Mat<f64>,
) -> Result<(usize, usize, faer::linalg::solvers::Svd<f64>), AnalysisError> {
    let mut power = a.clone();
    let mut prev: Option<(usize, faer::linalg::solvers::Svd<f64>)> = None;
    for k in 1..=MAX_NILPOTENT_INDEX + 1 {
        let svd = power.svd().map_err(|_| AnalysisError::NoConvergence)?;
        let s = svd.S().column_vector();
        let s_max = s.iter().fold(0.0_f64, |m, &x| m.max(x));
        let dim = s.iter().filter(|&&x| x <= NULL_SPACE_TOL * s_max).count();
        if let Some((d_prev, svd_prev)) = prev.take()
            && dim == d_prev
        {
            return Ok((d_prev, k - 1, svd_prev));
        }
        if dim == 0 {
            return Ok((0, 0, svd));
        }
        prev = Some((dim, svd));
        power = &power * a;
    }
    Err(AnalysisError::IllConditionedEigenvectors {
        condition: f64::INFINITY,
        limit: DEFAULT_MAX_EIGENVECTOR_CONDITION,
    })
}

/// Fitting decomposition of the (balanced) `A`; `None` without zero eigenvalues.
fn split_rigid_elastic(a: &Mat<f64>) -> Result<Option<Split>, AnalysisError> {
    let n = a.nrows();
    let (dim, index, svd) = generalised_null_space(a)?;
    if dim == 0 {
        return Ok(None);
    }
    // faer orders singular values non-increasingly: the last `dim` are the zero ones.
    let (u, v) = (svd.U(), svd.V());
    let t = Mat::<f64>::from_fn(n, n, |i, j| {
        if j < dim {
            v[(i, n - dim + j)]
        } else {
            u[(i, j - dim)]
        }
    });
    let t_inv = t.partial_piv_lu().solve(Mat::<f64>::identity(n, n));
    let condition = norm1_real(&t) * norm1_real(&t_inv);
    let a_hat = &t_inv * (a * &t);
    let scale = max_abs(&a_hat);
    let coupling = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter(|&(i, j)| (i < dim) != (j < dim))
        .fold(0.0_f64, |m, (i, j)| m.max(a_hat[(i, j)].abs()));
    if !condition.is_finite() || coupling.is_nan() || coupling > MAX_SPLIT_COUPLING * scale {
        return Err(AnalysisError::IllConditionedEigenvectors {
            condition: if condition.is_finite() {
                condition.max(coupling / (f64::EPSILON * scale))
            } else {
                condition
            },
            limit: DEFAULT_MAX_EIGENVECTOR_CONDITION,
        });
    }
    Ok(Some(Split {
        dim,
        index,
        t,
        t_inv,
        a_hat,
        condition,
    }))
}

/// `(C_N A_Nʲ B_N)` for `j < k`, flattened `j`-major, then output, then input.
fn nilpotent_terms(a_n: &Mat<f64>, c_n: &Mat<f64>, b_n: &Mat<f64>, k: usize) -> Vec<f64> {
    let (ny, nu) = (c_n.nrows(), b_n.ncols());
    let mut out = Vec::with_capacity(k * ny * nu);
    let mut ab = b_n.clone();
    for _ in 0..k {
        let g = c_n * &ab;
        for o in 0..ny {
            for i in 0..nu {
                out.push(g[(o, i)]);
            }
        }
        ab = a_n * &ab;
    }
    out
}

/// The state space in the split basis: the elastic block `A_R`, `T⁻¹ B` and `C T` of its rows
/// and columns, and the rigid-body terms.
struct SplitModel {
    a_el: Mat<f64>,
    b_el: Mat<f64>,
    c_el: Mat<f64>,
    rigid_terms: Vec<f64>,
    rigid_states: usize,
    index: usize,
    condition: f64,
}

fn split_model(a: Mat<f64>, b: Mat<f64>, c: Mat<f64>) -> Result<SplitModel, AnalysisError> {
    let n = a.nrows();
    let Some(sp) = split_rigid_elastic(&a)? else {
        return Ok(SplitModel {
            a_el: a,
            b_el: b,
            c_el: c,
            rigid_terms: Vec::new(),
            rigid_states: 0,
            index: 0,
            condition: 1.0,
        });
    };
    let (d, ne) = (sp.dim, n - sp.dim);
    let b_t = &sp.t_inv * &b;
    let c_t = &c * &sp.t;
    let a_n = sp.a_hat.submatrix(0, 0, d, d).to_owned();
    let b_n = b_t.submatrix(0, 0, d, b.ncols()).to_owned();
    let c_n = c_t.submatrix(0, 0, c.nrows(), d).to_owned();
    Ok(SplitModel {
        a_el: sp.a_hat.submatrix(d, d, ne, ne).to_owned(),
        b_el: b_t.submatrix(d, 0, ne, b.ncols()).to_owned(),
        c_el: c_t.submatrix(0, d, c.nrows(), ne).to_owned(),
        rigid_terms: nilpotent_terms(&a_n, &c_n, &b_n, sp.index),
        rigid_states: d,
        index: sp.index,
        condition: sp.condition,
    })
}

impl ModalFrf {
    /// Rigid/elastic split and eigendecomposition of the elastic block of `A`; errors with
    /// [`AnalysisError::IllConditionedEigenvectors`] when the modal basis' condition exceeds
    /// `max_condition`, [`AnalysisError::NoConvergence`] if a solver fails.
    pub fn new(ss: &StateSpace, max_condition: f64) -> Result<Self, AnalysisError> {
        let n = ss.a.nrows();
        let nu = ss.b.ncols();
        let ny = ss.c.nrows();
        // Work on the balanced A_b = D⁻¹ A D (exact, powers of two): the same poles, and for any
        // basis W of the balanced problem C W = (C D) W_b, W⁻¹ B = W_b⁻¹ (D⁻¹ B). Unbalanced,
        // faer's QR needed more than 13 min for the 917 states of `benchmark_chain(500)`;
        // balanced 0.8 s.
        let (a_bal, dscale) = balance(&ss.a);
        let b_bal = Mat::<f64>::from_fn(n, nu, |i, j| ss.b[(i, j)] / dscale[i]);
        let c_bal = Mat::<f64>::from_fn(ny, n, |i, j| ss.c[(i, j)] * dscale[j]);
        let sm = split_model(a_bal, b_bal, c_bal)?;
        let ne = sm.a_el.nrows();
        let (poles, b_hat, c_hat, cond_v) = if ne == 0 {
            (Vec::new(), Mat::zeros(0, nu), Mat::zeros(ny, 0), 1.0)
        } else {
            let eig = sm.a_el.eigen().map_err(|_| AnalysisError::NoConvergence)?;
            let v = eig.U().to_owned();
            let poles: Vec<Complex64> = eig.S().column_vector().iter().copied().collect();
            let v_inv = v.partial_piv_lu().solve(Mat::<Complex64>::identity(ne, ne));
            let cond_v = norm1(&v) * norm1(&v_inv);
            let bc = Mat::<Complex64>::from_fn(ne, nu, |i, j| Complex64::new(sm.b_el[(i, j)], 0.0));
            let cc = Mat::<Complex64>::from_fn(ny, ne, |i, j| Complex64::new(sm.c_el[(i, j)], 0.0));
            (poles, &v_inv * &bc, &cc * &v, cond_v)
        };
        let condition = sm.condition * cond_v;
        if !condition.is_finite() || condition > max_condition {
            return Err(AnalysisError::IllConditionedEigenvectors {
                condition,
                limit: max_condition,
            });
        }
        let scale = poles.iter().fold(0.0_f64, |m, p| m.max(p.norm()));
        let mut out = Self {
            poles: Vec::new(),
            residues: Vec::new(),
            pairs: Vec::new(),
            pair_coeffs: Vec::new(),
            rigid_terms: sm.rigid_terms,
            d: ss.d.clone(),
            condition,
            rigid_states: sm.rigid_states,
            nilpotent_index: sm.index,
            scale,
            inputs: ss.inputs.clone(),
            outputs: ss.outputs.clone(),
        };
        out.set_residues(&poles, &b_hat, &c_hat);
        Ok(out)
    }

    /// Real poles with their residues, conjugate pairs in the real form (struct docs).
    fn set_residues(
        &mut self,
        poles: &[Complex64],
        b_hat: &Mat<Complex64>,
        c_hat: &Mat<Complex64>,
    ) {
        let (ny, nu) = (c_hat.nrows(), b_hat.ncols());
        let tol_im = 1e-12 * self.scale;
        let n_up = poles.iter().filter(|p| p.im > tol_im).count();
        let n_down = poles.iter().filter(|p| p.im < -tol_im).count();
        let use_pairs = n_up == n_down;
        for (k, &lam) in poles.iter().enumerate() {
            let res = (0..ny)
                .flat_map(|o| (0..nu).map(move |i| (o, i)))
                .map(|(o, i)| c_hat[(o, k)] * b_hat[(k, i)]);
            if use_pairs && lam.im > tol_im {
                self.pairs.push((-2.0 * lam.re, lam.norm_sqr()));
                self.pair_coeffs
                    .extend(res.map(|r| (2.0 * r.re, -2.0 * (r * lam.conj()).re)));
            } else if use_pairs && lam.im < -tol_im {
                // Accounted for by its partner.
            } else {
                self.poles.push(lam);
                self.residues.extend(res);
            }
        }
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
            if self.rigid_states > 0 && s.norm() <= tol {
                // On the rigid-body poles at s = 0.
                return Err(AnalysisError::SingularAtFrequency { freq_hz: f });
            }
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
            self.add_rigid(s, &mut acc);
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

    /// Adds the rigid-body block's `Σ_{j<k} G_j / sʲ⁺¹` to `acc` (`n_out × n_in`, row-major).
    fn add_rigid(&self, s: Complex64, acc: &mut [Complex64]) {
        let m = acc.len();
        if m == 0 || self.rigid_terms.is_empty() {
            return;
        }
        let inv_s = Complex64::new(1.0, 0.0) / s;
        let mut p = inv_s;
        for g in self.rigid_terms.chunks_exact(m) {
            for (a, &gj) in acc.iter_mut().zip(g) {
                *a += p * gj;
            }
            p *= inv_s;
        }
    }
}

/// Which fast method [`frf_fast`] used, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FastMethod {
    /// [`ModalFrf`]: residues, rigid-body block in closed form.
    Modal {
        /// `cond₁` of the modal basis ([`ModalFrf::condition`]).
        condition: f64,
        /// States in the rigid-body (nilpotent) block.
        rigid_states: usize,
    },
    /// [`HessenbergFrf`], because the modal basis was too ill-conditioned (`condition`, infinite
    /// if the split or the eigensolver failed); `modal_coordinates`: evaluated on the state
    /// space in undamped-modal coordinates ([`FastFrf::for_system`]).
    Hessenberg {
        condition: f64,
        modal_coordinates: bool,
    },
}

impl std::fmt::Display for FastMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Modal {
                condition,
                rigid_states,
            } => write!(
                f,
                "modal residues ({rigid_states} rigid-body states in closed form, modal basis condition {condition:.1e})"
            ),
            Self::Hessenberg {
                condition,
                modal_coordinates,
            } => {
                let coordinates = if *modal_coordinates {
                    " in undamped-modal coordinates"
                } else {
                    ""
                };
                if condition.is_finite() {
                    write!(
                        f,
                        "balanced Hessenberg{coordinates} (the modal basis condition {condition:.1e} exceeds {DEFAULT_MAX_EIGENVECTOR_CONDITION:.0e})"
                    )
                } else {
                    write!(
                        f,
                        "balanced Hessenberg{coordinates} (no well-conditioned modal basis: the rigid/elastic split or the eigensolver failed)"
                    )
                }
            }
        }
    }
}

/// A factorised state space: [`ModalFrf`] when its basis is well conditioned
/// ([`DEFAULT_MAX_EIGENVECTOR_CONDITION`]), else [`HessenbergFrf`] (the reference).
#[derive(Clone, Debug)]
pub enum FastFrf {
    Modal(ModalFrf),
    /// The factorisation, the modal basis condition that ruled out the modal path, and whether
    /// the state space is in undamped-modal coordinates.
    Hessenberg(HessenbergFrf, f64, bool),
}

/// Where [`FastFrf::for_system`] compares its two realisations with the refined direct solve, Hz:
/// below, inside and above the band of the body's vertical response (ISO 2631-1 Wk peaks at
/// 4–8 Hz); a free vehicle's loss is largest at the lowest frequency.
pub const REALISATION_CHECK_HZ: [f64; 3] = [0.5, 5.0, 50.0];

/// The largest `max_{k,i} |H − H_ref| / max_{k,i} |H_ref|` over the outputs (normwise per output).
fn per_output_error(h: &Frf, reference: &Frf) -> f64 {
    let (nk, ni) = (reference.frequencies_hz.len(), reference.inputs.len());
    (0..reference.outputs.len())
        .map(|o| {
            let pairs = || (0..nk).flat_map(move |k| (0..ni).map(move |i| (k, i)));
            let scale = pairs().fold(0.0_f64, |m, (k, i)| m.max(reference.get(k, o, i).norm()));
            let err = pairs().fold(0.0_f64, |m, (k, i)| {
                m.max((h.get(k, o, i) - reference.get(k, o, i)).norm())
            });
            if scale > 0.0 { err / scale } else { err }
        })
        .fold(0.0, f64::max)
}

/// The modal basis condition that sends [`FastFrf`] to the Hessenberg path, or the error.
fn fallback_condition(modal: &Result<ModalFrf, AnalysisError>) -> Option<f64> {
    match modal {
        Err(AnalysisError::IllConditionedEigenvectors { condition, .. }) => Some(*condition),
        Err(AnalysisError::NoConvergence) => Some(f64::INFINITY),
        _ => None,
    }
}

impl FastFrf {
    /// Tries the modal path, falls back to Hessenberg on an ill-conditioned basis or a failed
    /// eigensolver.
    pub fn new(ss: &StateSpace) -> Result<Self, AnalysisError> {
        let modal = ModalFrf::new(ss, DEFAULT_MAX_EIGENVECTOR_CONDITION);
        match fallback_condition(&modal) {
            Some(condition) => Ok(Self::Hessenberg(HessenbergFrf::new(ss)?, condition, false)),
            None => modal.map(Self::Modal),
        }
    }

    /// The response of `sys` from `inputs` to `outputs`, the realisation chosen for accuracy.
    /// The modal path on the physical state space where it applies (the rigid-body block in
    /// closed form). Else the Hessenberg path on whichever of the physical state space and the
    /// one in undamped-modal coordinates ([`super::modal_coordinates`]) is closer to the refined
    /// direct solve at [`REALISATION_CHECK_HZ`]. Measured: on the generated multicopter the
    /// modal coordinates give 2.4e-11 per output below 2 Hz where the physical ones lose
    /// 7.6e-7; on the large benchmark vehicle the physical ones are better (2.9e-11 against
    /// 3.9e-9).
    pub fn for_system(
        sys: &SecondOrderSystem,
        inputs: &[Input],
        outputs: &[Output],
    ) -> Result<Self, AnalysisError> {
        let ss = build_state_space(sys, inputs, outputs)?;
        let modal = ModalFrf::new(&ss, DEFAULT_MAX_EIGENVECTOR_CONDITION);
        let Some(condition) = fallback_condition(&modal) else {
            return modal.map(Self::Modal);
        };
        let physical = HessenbergFrf::new(&ss)?;
        let Some(in_modes) = super::modal_coordinates::modal_coordinates(sys)? else {
            return Ok(Self::Hessenberg(physical, condition, false));
        };
        let modes = HessenbergFrf::new(&build_state_space(&in_modes, inputs, outputs)?)?;
        let check = frf_direct_refined(sys, inputs, outputs, &REALISATION_CHECK_HZ, 2)?;
        let error = |h: &HessenbergFrf| -> Result<f64, AnalysisError> {
            Ok(per_output_error(
                &h.evaluate(&REALISATION_CHECK_HZ)?,
                &check,
            ))
        };
        if error(&modes)? < error(&physical)? {
            Ok(Self::Hessenberg(modes, condition, true))
        } else {
            Ok(Self::Hessenberg(physical, condition, false))
        }
    }

    /// The method and why.
    pub fn method(&self) -> FastMethod {
        match self {
            Self::Modal(m) => FastMethod::Modal {
                condition: m.condition,
                rigid_states: m.rigid_states,
            },
            Self::Hessenberg(_, condition, modal_coordinates) => FastMethod::Hessenberg {
                condition: *condition,
                modal_coordinates: *modal_coordinates,
            },
        }
    }

    /// The elastic poles ([`ModalFrf::poles`]) on the modal path; `None` on the Hessenberg
    /// path, which computes no eigenvalues.
    pub fn poles(&self) -> Option<Vec<Complex64>> {
        match self {
            Self::Modal(m) => Some(m.poles()),
            Self::Hessenberg(..) => None,
        }
    }

    /// `H(j 2π f)` on the grid.
    pub fn evaluate(&self, freqs_hz: &[f64]) -> Result<Frf, AnalysisError> {
        match self {
            Self::Modal(m) => m.evaluate(freqs_hz),
            Self::Hessenberg(h, ..) => h.evaluate(freqs_hz),
        }
    }
}

/// [`FastFrf`] factorised and evaluated on `freqs_hz`, with the method it used.
pub fn frf_fast(ss: &StateSpace, freqs_hz: &[f64]) -> Result<(Frf, FastMethod), AnalysisError> {
    let f = FastFrf::new(ss)?;
    Ok((f.evaluate(freqs_hz)?, f.method()))
}
