//! Partial symmetric generalized eigensolver for large sparse models: block shift-invert Lanczos
//! with full reorthogonalisation (Ericsson & Ruhe, Math. Comp. 35, 1980; Grimes, Lewis & Simon,
//! SIAM J. Matrix Anal. Appl. 15(1), 1994 — the method of MSC Nastran's `EIGRL`).
//!
//! For `K φ = λ M φ` (K, M symmetric, M positive semi-definite) and a shift σ below the wanted
//! eigenvalues with `K − σ M` positive definite, the operator
//!
//! ```text
//! Op = (K − σ M)⁻¹ M,      Op φ = θ φ,      θ = 1 / (λ − σ)
//! ```
//!
//! is self-adjoint in the M inner product and maps the lowest λ to the largest, best separated θ.
//! A block Krylov basis `Q` (p columns per step, `Qᵀ M Q = I`) is built by applying `Op` to the
//! newest block and orthogonalising the result against every earlier column twice (classical
//! Gram-Schmidt, "twice is enough": Giraud et al., Numer. Math. 101, 2005); the Rayleigh-Ritz
//! matrix `H = Qᵀ M Op Q` comes from the projection coefficients. A Ritz pair `(θ, y = Q s)` has
//! the operator residual `‖Op y − θ y‖_M = ‖R s_last‖₂` where `R` couples the newest block to the
//! next one, so convergence is monitored without touching `n`-vectors; the accepted pairs are
//! then checked with the true residual `‖K φ − λ M φ‖ / ‖K φ‖`, which is reported per mode.
//!
//! A block of p starting vectors resolves eigenvalues of multiplicity up to p (a single-vector
//! Krylov space holds one vector of each eigenspace); the default p = 4 covers the pairs and
//! triples of symmetric structures. The factorisation of `K − σ M` is sparse (faer, AMD
//! ordering), so memory is that of the factor plus the `n × m` basis.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

use super::linalg;
use super::sparse::{SparseCholesky, SparseError, SparseMatrix};

/// What to compute.
#[derive(Clone, Debug, PartialEq)]
pub struct LanczosOptions {
    /// Number of lowest eigenvalues wanted (`None`: all below `cutoff`).
    pub n_modes: Option<usize>,
    /// Keep the eigenvalues `λ < cutoff` (rad²/s²); with `n_modes` too: the smaller set.
    pub cutoff: Option<f64>,
    /// Shift σ (rad²/s²): `K − σ M` must be positive definite (0 for a positive definite K; a
    /// negative value for a semi-definite K, e.g. a free-free structure).
    pub shift: f64,
    /// Block size p (≥ 1): the largest multiplicity resolved.
    pub block_size: usize,
    /// Convergence tolerance on the relative operator residual `‖Op y − θ y‖_M / θ`.
    pub tol: f64,
    /// Accepted true relative residual `‖K φ − λ M φ‖ / ‖K φ‖`.
    pub max_residual: f64,
    /// Largest Krylov basis (columns) before giving up (`None`: `max(6 N + 8 p, 80)`, ≤ n).
    pub max_subspace: Option<usize>,
    /// Seed of the starting block.
    pub seed: u64,
}

impl Default for LanczosOptions {
    fn default() -> Self {
        Self {
            n_modes: None,
            cutoff: None,
            shift: 0.0,
            block_size: 4,
            tol: 1e-10,
            max_residual: 1e-8,
            max_subspace: None,
            seed: 0x5eed,
        }
    }
}

/// The lowest eigenpairs found.
#[derive(Clone, Debug)]
pub struct PartialEigen {
    /// Eigenvalues λ = ω² (rad²/s²), ascending.
    pub values: Vec<f64>,
    /// `n × N` eigenvectors, mass-normalised (`Φᵀ M Φ = I`).
    pub vectors: Mat<f64>,
    /// True relative residuals `‖K φ − λ M φ‖ / ‖K φ‖`, one per mode.
    pub residuals: Vec<f64>,
    /// Size of the Krylov basis used.
    pub subspace: usize,
    /// Block solves with the factor of `K − σ M`.
    pub block_solves: usize,
    /// The next converged eigenvalue above the returned ones, if one converged (rad²/s²).
    pub next_above: Option<f64>,
}

/// Lanczos failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LanczosError {
    /// Bad options or shapes.
    #[error("{0}")]
    Invalid(String),
    /// `K − σ M` could not be factorised (not positive definite: σ at or above an eigenvalue, or
    /// K singular with σ = 0).
    #[error("K − σ M (σ = {shift}) cannot be factorised: {source}")]
    Shifted {
        /// The shift.
        shift: f64,
        /// Cause (names the row).
        source: SparseError,
    },
    /// The wanted eigenpairs did not converge within the largest basis.
    #[error(
        "shift-invert Lanczos did not converge: {converged} of {wanted} eigenpairs converged with a basis of {subspace} vectors (worst relative residual {worst_residual:.1e})"
    )]
    NoConvergence {
        /// Converged pairs.
        converged: usize,
        /// Wanted pairs.
        wanted: usize,
        /// Basis size reached.
        subspace: usize,
        /// Worst true residual of the wanted pairs at the end.
        worst_residual: f64,
    },
    /// The small dense eigensolver failed.
    #[error("projected eigenproblem: {0}")]
    Dense(#[from] linalg::LinalgError),
}

/// Deterministic pseudo-random numbers in (−1, 1) (SplitMix64; only a starting block).
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The growing M-orthonormal basis, `M Q`, and the projection coefficients.
struct Basis {
    q: Mat<f64>,
    mq: Mat<f64>,
    /// `h[(i, j)] = q_iᵀ M Op q_j` for the expanded columns j; rows of the newest block hold `R`.
    h: Mat<f64>,
    cols: usize,
}

impl Basis {
    /// Orthogonalise the columns of `w` against the basis (twice), returning the coefficients.
    fn project_out(&self, w: &mut Mat<f64>) -> Mat<f64> {
        let q = self.q.as_ref().subcols(0, self.cols);
        let mq = self.mq.as_ref().subcols(0, self.cols);
        let mut coef = Mat::<f64>::zeros(self.cols, w.ncols());
        for _ in 0..2 {
            let c = mq.transpose() * w.as_ref();
            matmul(w.as_mut(), Accum::Add, q, c.as_ref(), -1.0, Par::Seq);
            coef += &c;
        }
        coef
    }

    /// Append the columns of `w` (already orthogonal to the basis) after M-orthonormalising them
    /// among themselves; a column that vanishes (an invariant subspace was found) is replaced by
    /// a random vector orthogonal to everything. Returns the `p × p` coupling `R` (`w = Q_new R`).
    fn append(&mut self, m: &SparseMatrix, mut w: Mat<f64>, rng: &mut Rng) -> Mat<f64> {
        let p = w.ncols();
        let n = w.nrows();
        let mut r = Mat::<f64>::zeros(p, p);
        let start = self.cols;
        for c in 0..p {
            let norm0 = m_norm(m, w.col(c).as_mat()).max(f64::MIN_POSITIVE);
            let mut random = false;
            loop {
                for _ in 0..2 {
                    for d in start..self.cols {
                        let a = self.mq.col(d).transpose() * w.col(c);
                        if !random {
                            r[(d - start, c)] += a;
                        }
                        for i in 0..n {
                            w[(i, c)] -= a * self.q[(i, d)];
                        }
                    }
                }
                let mw = m.mul_dense(w.col(c).as_mat());
                let norm = (w.col(c).transpose() * mw.col(0)).max(0.0).sqrt();
                if norm > 1e-10 * norm0 {
                    if !random {
                        r[(c, c)] = norm;
                    }
                    for i in 0..n {
                        self.q[(i, self.cols)] = w[(i, c)] / norm;
                        self.mq[(i, self.cols)] = mw[(i, 0)] / norm;
                    }
                    self.cols += 1;
                    break;
                }
                // deflation: continue the basis with a fresh direction
                random = true;
                let mut fresh = Mat::from_fn(n, 1, |_, _| rng.uniform());
                self.project_out(&mut fresh);
                for i in 0..n {
                    w[(i, c)] = fresh[(i, 0)];
                }
            }
        }
        r
    }
}

fn m_norm(m: &SparseMatrix, x: MatRef<'_, f64>) -> f64 {
    let mx = m.mul_dense(x);
    (x.col(0).transpose() * mx.col(0)).max(0.0).sqrt()
}

/// The lowest eigenpairs of `K φ = λ M φ` by block shift-invert Lanczos (see the module notes).
pub fn lowest_modes(
    k: &SparseMatrix,
    m: &SparseMatrix,
    opts: &LanczosOptions,
) -> Result<PartialEigen, LanczosError> {
    let n = k.nrows();
    check_inputs(k, m, opts)?;
    if n == 0 {
        return Ok(PartialEigen {
            values: vec![],
            vectors: Mat::zeros(0, 0),
            residuals: vec![],
            subspace: 0,
            block_solves: 0,
            next_above: None,
        });
    }
    let shifted = k
        .add_scaled(-opts.shift, m)
        .map_err(|e| LanczosError::Invalid(e.to_string()))?;
    let factor = SparseCholesky::new(&shifted).map_err(|source| LanczosError::Shifted {
        shift: opts.shift,
        source,
    })?;
    lowest_modes_factored(k, m, &factor, opts)
}

/// [`lowest_modes`] with the factor of `K − σ M` (σ = `opts.shift`) already computed (e.g. the
/// `K_ii` factor a Craig-Bampton reduction also needs for its constraint modes).
pub fn lowest_modes_factored(
    k: &SparseMatrix,
    m: &SparseMatrix,
    factor: &SparseCholesky,
    opts: &LanczosOptions,
) -> Result<PartialEigen, LanczosError> {
    let n = k.nrows();
    check_inputs(k, m, opts)?;
    if factor.n() != n {
        return Err(LanczosError::Invalid(format!(
            "factor of order {} for a problem of order {n}",
            factor.n()
        )));
    }
    let want = opts.n_modes.unwrap_or(n).min(n);
    let p = opts.block_size.clamp(1, n);
    let cap = opts
        .max_subspace
        .unwrap_or((6 * want.min(n) + 8 * p).max(80))
        .min(n)
        .max(p.min(n));
    let mut rng = Rng(opts.seed);
    let mut basis = Basis {
        q: Mat::zeros(n, cap + p),
        mq: Mat::zeros(n, cap + p),
        h: Mat::zeros(cap + p, cap + p),
        cols: 0,
    };
    let start = Mat::from_fn(n, p, |_, _| rng.uniform());
    basis.append(m, start, &mut rng);
    let mut expanded = 0; // columns whose Op image is in the basis
    let mut solves = 0;
    let mut worst = f64::INFINITY;
    loop {
        let (j0, j1) = (expanded, basis.cols);
        let mut w = basis.mq.as_ref().subcols(j0, j1 - j0).to_owned();
        factor.solve_in_place(w.as_mut());
        solves += 1;
        let coef = basis.project_out(&mut w);
        for c in 0..(j1 - j0) {
            for i in 0..coef.nrows() {
                basis.h[(i, j0 + c)] = coef[(i, c)];
            }
        }
        let last_r = if j1 < n {
            let room = (n - j1).min(j1 - j0);
            basis.append(m, w.as_ref().subcols(0, room).to_owned(), &mut rng)
        } else {
            Mat::zeros(0, j1 - j0) // the basis spans the space: Ritz pairs are exact
        };
        expanded = j1;
        let ritz = ritz_pairs(&basis, expanded, &last_r)?;
        let full = expanded == n;
        let n_ok = ritz
            .iter()
            .take_while(|r| full || r.estimate <= opts.tol)
            .count();
        if let Some(count) = wanted_count(&ritz[..n_ok], opts, want, full) {
            let mut result = accept(k, m, &basis, expanded, &ritz[..count], opts.shift);
            result.next_above = ritz[..n_ok].get(count).map(|r| opts.shift + r.lambda);
            worst = result.residuals.iter().fold(0.0, |a: f64, &r| a.max(r));
            if worst <= opts.max_residual || full {
                return Ok(PartialEigen {
                    subspace: expanded,
                    block_solves: solves,
                    ..result
                });
            }
        }
        if basis.cols == expanded || basis.cols > cap {
            if worst.is_infinite() {
                // no acceptance was attempted: report the true residuals of the current
                // approximations to the wanted pairs rather than a placeholder
                let m_have = ritz.len().min(want);
                let current = accept(k, m, &basis, expanded, &ritz[..m_have], opts.shift);
                worst = current.residuals.iter().fold(0.0, |a: f64, &r| a.max(r));
            }
            return Err(LanczosError::NoConvergence {
                converged: n_ok,
                wanted: want,
                subspace: expanded,
                worst_residual: worst,
            });
        }
    }
}

fn check_inputs(
    k: &SparseMatrix,
    m: &SparseMatrix,
    opts: &LanczosOptions,
) -> Result<(), LanczosError> {
    let n = k.nrows();
    if k.ncols() != n || m.nrows() != n || m.ncols() != n {
        return Err(LanczosError::Invalid(format!(
            "K is {} x {} and M is {} x {}: both must be square and of the same size",
            k.nrows(),
            k.ncols(),
            m.nrows(),
            m.ncols()
        )));
    }
    if opts.n_modes.is_none() && opts.cutoff.is_none() {
        return Err(LanczosError::Invalid(
            "give the number of modes or a cut-off".into(),
        ));
    }
    if !opts.shift.is_finite() || opts.cutoff.is_some_and(|c| !c.is_finite()) {
        return Err(LanczosError::Invalid(
            "shift and cut-off must be finite".into(),
        ));
    }
    if !(opts.tol > 0.0 && opts.max_residual > 0.0) {
        return Err(LanczosError::Invalid("tolerances must be positive".into()));
    }
    Ok(())
}

/// A Ritz pair of the projected problem.
struct Ritz {
    lambda: f64,
    /// Coefficients in the basis (length = expanded columns).
    s: Vec<f64>,
    /// Relative operator residual `‖R s_last‖ / θ`.
    estimate: f64,
}

/// Ritz pairs of the expanded part of the basis, ascending in λ (θ > 0 only).
fn ritz_pairs(
    basis: &Basis,
    expanded: usize,
    last_r: &Mat<f64>,
) -> Result<Vec<Ritz>, LanczosError> {
    // symmetric Rayleigh-Ritz matrix from the projection coefficients (upper triangle)
    let h = Mat::from_fn(expanded, expanded, |i, j| {
        if i <= j {
            basis.h[(i, j)]
        } else {
            basis.h[(j, i)]
        }
    });
    let (theta, s) = linalg::sym_eig(h.as_ref())?;
    let last = last_r.ncols();
    let mut out: Vec<Ritz> = Vec::new();
    for (c, &t) in theta.iter().enumerate() {
        if t <= 0.0 {
            continue;
        }
        let mut res2 = 0.0;
        for a in 0..last_r.nrows() {
            let mut acc = 0.0;
            for b in 0..last {
                acc += last_r[(a, b)] * s[(expanded - last + b, c)];
            }
            res2 += acc * acc;
        }
        out.push(Ritz {
            lambda: 1.0 / t,
            s: (0..expanded).map(|i| s[(i, c)]).collect(),
            estimate: res2.sqrt() / t,
        });
    }
    out.sort_by(|a, b| a.lambda.total_cmp(&b.lambda));
    Ok(out)
}

/// How many of the converged leading pairs are wanted, once that is decided: the first `want`
/// (`n_modes`), or all below the cut-off once a converged pair at or above it shows that none
/// below is left (both: the smaller set); the whole space spanned decides everything.
fn wanted_count(ok: &[Ritz], opts: &LanczosOptions, want: usize, full: bool) -> Option<usize> {
    let cut = opts.cutoff.map(|c| c - opts.shift);
    let n_below = ok
        .iter()
        .take_while(|r| cut.is_none_or(|c| r.lambda < c))
        .count();
    if opts.n_modes.is_some() && n_below >= want {
        Some(want)
    } else if (cut.is_some() && n_below < ok.len()) || full {
        Some(n_below.min(want))
    } else {
        None
    }
}

/// Ritz vectors, eigenvalues and true residuals of the chosen pairs.
fn accept(
    k: &SparseMatrix,
    m: &SparseMatrix,
    basis: &Basis,
    expanded: usize,
    chosen: &[Ritz],
    shift: f64,
) -> PartialEigen {
    let s = Mat::from_fn(expanded, chosen.len(), |i, j| chosen[j].s[i]);
    let phi = basis.q.as_ref().subcols(0, expanded) * &s;
    let kphi = k.mul_dense(phi.as_ref());
    let mphi = m.mul_dense(phi.as_ref());
    let mut values = Vec::with_capacity(chosen.len());
    let mut residuals = Vec::with_capacity(chosen.len());
    for (j, r) in chosen.iter().enumerate() {
        // Rayleigh quotient of the Ritz vector (φᵀ M φ = 1 up to round-off)
        let num = phi.col(j).transpose() * kphi.col(j);
        let den = phi.col(j).transpose() * mphi.col(j);
        let lambda = if den > 0.0 {
            num / den
        } else {
            shift + r.lambda
        };
        let mut rr = 0.0;
        let mut kk = 0.0;
        for i in 0..phi.nrows() {
            let d = kphi[(i, j)] - lambda * mphi[(i, j)];
            rr += d * d;
            kk += kphi[(i, j)] * kphi[(i, j)];
        }
        values.push(lambda);
        residuals.push(if kk > 0.0 {
            (rr / kk).sqrt()
        } else {
            rr.sqrt()
        });
    }
    PartialEigen {
        values,
        vectors: phi,
        residuals,
        subspace: expanded,
        block_solves: 0,
        next_above: None,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::dynamics::lattice::LatticeSpec;

    /// Fixed-fixed chain of `n` masses `m` joined by springs `k` (and to ground at both ends).
    fn chain(n: usize, k: f64, m: f64) -> (SparseMatrix, SparseMatrix) {
        let mut kt = Vec::new();
        for i in 0..n {
            kt.push((i, i, 2.0 * k));
            if i + 1 < n {
                kt.push((i, i + 1, -k));
                kt.push((i + 1, i, -k));
            }
        }
        let mt: Vec<_> = (0..n).map(|i| (i, i, m)).collect();
        (
            SparseMatrix::from_triplets(n, n, &kt).unwrap(),
            SparseMatrix::from_triplets(n, n, &mt).unwrap(),
        )
    }

    /// The lattice clamped at its z = 0 face (those nodes' DOFs removed).
    fn clamped_lattice(nodes: [usize; 3]) -> (SparseMatrix, SparseMatrix) {
        let l = LatticeSpec::tube_frame(nodes).build().unwrap();
        let free: Vec<usize> = (6 * nodes[0] * nodes[1]..l.stiffness.nrows()).collect();
        (
            l.stiffness.submatrix(&free, &free),
            l.mass.submatrix(&free, &free),
        )
    }

    #[test]
    fn spring_mass_chain_matches_the_analytic_spectrum() {
        // Fact: λ_k = 2k/m (1 − cos(kπ/(n+1))) for the fixed-fixed chain. Tolerance 1e-10
        // relative: the round-off of a stiffness with condition number ~ (n+1)²/π² ≈ 2.5e4.
        let (n, k, m) = (500, 1.0e4, 2.0);
        let (kk, mm) = chain(n, k, m);
        let opts = LanczosOptions {
            n_modes: Some(12),
            ..Default::default()
        };
        let r = lowest_modes(&kk, &mm, &opts).unwrap();
        assert_eq!(r.values.len(), 12);
        for (i, &l) in r.values.iter().enumerate() {
            let j = (i + 1) as f64;
            let exact = 2.0 * k / m * (1.0 - (j * std::f64::consts::PI / (n as f64 + 1.0)).cos());
            assert!(
                ((l - exact) / exact).abs() < 1e-10,
                "mode {}: {l} vs {exact}",
                i + 1
            );
            assert!(r.residuals[i] < 1e-8, "residual {}", r.residuals[i]);
        }
        // mass-normalised: φᵀ M φ = I to round-off
        let g = r.vectors.transpose() * mm.mul_dense(r.vectors.as_ref());
        for i in 0..12 {
            for j in 0..12 {
                let e = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (g[(i, j)] - e).abs() < 1e-10,
                    "ΦᵀMΦ[{i},{j}] = {}",
                    g[(i, j)]
                );
            }
        }
        assert!(r.subspace < n, "basis {} should be far below n", r.subspace);
    }

    #[test]
    fn lattice_modes_equal_the_dense_solver_with_repeated_pairs() {
        // Second method: the dense symmetric eigensolver in inverse form (Cholesky of K,
        // eigenvalues of L⁻¹ M L⁻ᵀ) on the same 486-DOF clamped lattice (a square prism: its
        // bending modes are degenerate pairs). Tolerance 1e-9 relative on λ, the issue's figure:
        // the inverse form is accurate to ≈ n ε λ/λ₁ ≈ 1e-12 for these modes. (The M-Cholesky
        // form `sym_generalized_eig` carries n ε λ_max/λ, ≈ 1e-8 here: no reference at 1e-9.)
        let (kk, mm) = clamped_lattice([3, 3, 10]);
        let (ld, _) =
            linalg::sym_generalized_eig_lowest(kk.to_dense().as_ref(), mm.to_dense().as_ref())
                .unwrap();
        let nm = 20;
        let opts = LanczosOptions {
            n_modes: Some(nm),
            ..Default::default()
        };
        let r = lowest_modes(&kk, &mm, &opts).unwrap();
        for i in 0..nm {
            assert!(
                ((r.values[i] - ld[i]) / ld[i]).abs() < 1e-9,
                "mode {}: {} vs dense {}",
                i + 1,
                r.values[i],
                ld[i]
            );
        }
        // the structure's symmetry: the first bending pair is degenerate, and both were found
        let pairs = (0..nm - 1)
            .filter(|&i| ((ld[i + 1] - ld[i]) / ld[i]).abs() < 1e-9)
            .count();
        assert!(
            pairs >= 4,
            "expected degenerate bending pairs, found {pairs}"
        );
        assert!(((r.values[1] - r.values[0]) / r.values[0]).abs() < 1e-9);
    }

    #[test]
    fn cutoff_returns_every_mode_below_it() {
        // Fact (analytic chain spectrum): all λ_k below the cut-off, and no other, are returned.
        let (n, k, m) = (300, 1.0e4, 2.0);
        let (kk, mm) = chain(n, k, m);
        let exact: Vec<f64> = (1..=n)
            .map(|j| {
                2.0 * k / m * (1.0 - (j as f64 * std::f64::consts::PI / (n as f64 + 1.0)).cos())
            })
            .collect();
        let cutoff = 0.5 * (exact[6] + exact[7]);
        let opts = LanczosOptions {
            cutoff: Some(cutoff),
            ..Default::default()
        };
        let r = lowest_modes(&kk, &mm, &opts).unwrap();
        assert_eq!(r.values.len(), 7);
        for i in 0..7 {
            assert!(((r.values[i] - exact[i]) / exact[i]).abs() < 1e-10);
        }
    }

    #[test]
    fn singular_stiffness_without_shift_is_an_error_and_a_shift_finds_the_rigid_mode() {
        // Fact: a free-free chain has K singular (one rigid-body mode, λ = 0): σ = 0 cannot be
        // factorised; σ < 0 gives λ₁ = 0 (to 1e-9 of λ₂) and λ₂ = 2k/m (1 − cos(π/n)).
        let (n, k, m) = (50, 1.0e4, 2.0);
        let mut kt = Vec::new();
        for i in 0..n - 1 {
            kt.extend([(i, i, k), (i + 1, i + 1, k), (i, i + 1, -k), (i + 1, i, -k)]);
        }
        let kk = SparseMatrix::from_triplets(n, n, &kt).unwrap();
        let (_, mm) = chain(n, k, m);
        let opts = LanczosOptions {
            n_modes: Some(3),
            ..Default::default()
        };
        assert!(matches!(
            lowest_modes(&kk, &mm, &opts),
            Err(LanczosError::Shifted { .. })
        ));
        let opts = LanczosOptions {
            shift: -100.0,
            ..opts
        };
        let r = lowest_modes(&kk, &mm, &opts).unwrap();
        let l2 = 2.0 * k / m * (1.0 - (std::f64::consts::PI / n as f64).cos());
        assert!(r.values[0].abs() < 1e-9 * l2, "rigid λ = {}", r.values[0]);
        assert!(((r.values[1] - l2) / l2).abs() < 1e-10);
    }
}
