//! Dense linear algebra behind one small interface, so the solver can be cross-checked and
//! swapped (faer 0.24 today).
//!
//! The symmetric generalized eigenproblem `K φ = ω² M φ` (M symmetric positive definite) is solved
//! by Cholesky `M = L Lᵀ` and the symmetric eigendecomposition of `A = L⁻¹ K L⁻ᵀ = U Λ Uᵀ`; then
//! `Φ = L⁻ᵀ U` is mass-normalised (`Φᵀ M Φ = I`, `Φᵀ K Φ = Λ`). faer's general QZ path is avoided on
//! purpose (slow near n = 75–100). The problem is first split into its decoupled blocks
//! ([`sym_generalized_eig_split`]): the symmetric eigensolver's round-off in an eigenvalue is of
//! order `n ε λ_max` of the matrix it is given, so uncoupled families solved together would all
//! carry the round-off of the stiffest one.
//!
//! A mass matrix with exactly zero rows (massless nodes) is handled by
//! [`undamped_frequencies_hz`] through exact static condensation of those coordinates:
//! `K̂ = K_mm − K_m0 K_00⁻¹ K_0m`.

use faer::linalg::solvers::Solve;
use faer::{Mat, MatRef, Side};

/// Failures of the dense solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinalgError {
    /// Cholesky failed: the matrix named is not symmetric positive definite.
    #[error("{0} is not positive definite")]
    NotPositiveDefinite(&'static str),
    /// The symmetric eigensolver did not converge.
    #[error("symmetric eigensolver did not converge")]
    NoConvergence,
    /// Matrix shapes do not match.
    #[error("dimension mismatch: {0}")]
    Dimension(String),
    /// A value is NaN or infinite.
    #[error("{0} contains a NaN or infinite entry")]
    NotFinite(&'static str),
}

impl LinalgError {
    /// True for a failure of the program rather than of the input: a solver that did not
    /// converge or inconsistent dimensions. A matrix that is not positive definite or not finite
    /// comes from the model's numbers.
    pub fn is_internal(&self) -> bool {
        matches!(self, LinalgError::NoConvergence | LinalgError::Dimension(_))
    }
}

fn check_finite(a: MatRef<'_, f64>, what: &'static str) -> Result<(), LinalgError> {
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if !a[(i, j)].is_finite() {
                return Err(LinalgError::NotFinite(what));
            }
        }
    }
    Ok(())
}

/// `(A + Aᵀ)/2` (entry by entry `0.5 (a_ij + a_ji)`, so exactly symmetric).
pub fn symmetrize(a: MatRef<'_, f64>) -> Mat<f64> {
    let mut s = a.to_owned();
    symmetrize_in_place(&mut s);
    s
}

/// `A ← (A + Aᵀ)/2` for a square `A` (through one column-major buffer: plain slice arithmetic,
/// fast even in a debug build).
pub fn symmetrize_in_place(a: &mut Mat<f64>) {
    let n = a.nrows().min(a.ncols());
    let mut v: Vec<f64> = Vec::with_capacity(n * n);
    for j in 0..n {
        v.extend_from_slice(a.col_as_slice(j).get(..n).unwrap_or_default());
    }
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (v[i + j * n] + v[j + i * n]);
            v[i + j * n] = s;
            v[j + i * n] = s;
        }
    }
    for (j, col) in v.chunks_exact(n.max(1)).enumerate().take(n) {
        if let Some(dst) = a.col_as_slice_mut(j).get_mut(..n) {
            dst.copy_from_slice(col);
        }
    }
}

/// `aᵀ M b` for an `n × n` `M` (`n` = the shorter of `a`, `b` and `M`'s size; columns `j` with
/// `b_j = 0` skipped), through `M`'s contiguous columns: plain slice arithmetic, fast even in a
/// debug build (the mode labels and the assembly checks call it per mode and part).
pub fn bilinear(m: &Mat<f64>, a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()).min(m.nrows()).min(m.ncols());
    let a = &a[..n];
    let mut s = 0.0;
    for (j, &bj) in b[..n].iter().enumerate() {
        if bj == 0.0 {
            continue;
        }
        let col = &m.col_as_slice(j)[..n];
        let t: f64 = col.iter().zip(a).map(|(mij, ai)| mij * ai).sum();
        s += t * bj;
    }
    s
}

/// `y += A v` through `A`'s contiguous columns (entries `v_j = 0` skipped; entries of `v`
/// beyond `A`'s columns, and rows of `A` beyond `y`, ignored).
pub fn mat_vec_add(a: &Mat<f64>, v: &[f64], y: &mut [f64]) {
    for (j, &vj) in v.iter().enumerate().take(a.ncols()) {
        if vj == 0.0 {
            continue;
        }
        for (yi, aij) in y.iter_mut().zip(a.col_as_slice(j)) {
            *yi += aij * vj;
        }
    }
}

/// Solve `A X = B` for symmetric positive definite `A` (Cholesky). `what` names `A` in the error.
pub fn solve_spd(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    what: &'static str,
) -> Result<Mat<f64>, LinalgError> {
    if a.nrows() != a.ncols() || a.nrows() != b.nrows() {
        return Err(LinalgError::Dimension(format!(
            "{what}: {}x{} against rhs with {} rows",
            a.nrows(),
            a.ncols(),
            b.nrows()
        )));
    }
    check_finite(a, what)?;
    if a.nrows() == 0 {
        return Ok(Mat::zeros(0, b.ncols()));
    }
    let llt = a
        .llt(Side::Lower)
        .map_err(|_| LinalgError::NotPositiveDefinite(what))?;
    Ok(llt.solve(b))
}

/// Symmetric generalized eigenproblem `K φ = λ M φ`, `M` SPD: eigenvalues ascending and
/// mass-normalised eigenvectors (`Φᵀ M Φ = I`). Solved block by block
/// ([`sym_generalized_eig_split`]).
pub fn sym_generalized_eig(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    let split = sym_generalized_eig_split(k, m)?;
    Ok((split.values, split.vectors))
}

/// Result of [`sym_generalized_eig_split`].
#[derive(Clone, Debug)]
pub struct SplitEigen {
    /// Eigenvalues `λ`, ascending.
    pub values: Vec<f64>,
    /// Mass-normalised eigenvectors, one column per eigenvalue (`Φᵀ M Φ = I`).
    pub vectors: Mat<f64>,
    /// For each eigenvalue, the largest `|λ|` of the decoupled block it was computed in: the
    /// scale of its round-off, `|δλ| ≲ c n ε · block_scale` (backward-stable symmetric solver).
    pub block_scale: Vec<f64>,
    /// Number of decoupled blocks that were solved separately.
    pub blocks: usize,
}

/// Coordinates grouped into the connected components of the graph with an edge `i–j` wherever
/// `K_ij ≠ 0` or `M_ij ≠ 0` (exact zeros): uncoupled subproblems, each sorted ascending.
pub fn decoupled_blocks(k: MatRef<'_, f64>, m: MatRef<'_, f64>) -> Vec<Vec<usize>> {
    let n = m.nrows();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for j in 0..n {
        for i in (j + 1)..n {
            if k[(i, j)] != 0.0 || k[(j, i)] != 0.0 || m[(i, j)] != 0.0 || m[(j, i)] != 0.0 {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    let mut blocks: Vec<Vec<usize>> = Vec::new();
    let mut block_of_root = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if block_of_root[r] == usize::MAX {
            block_of_root[r] = blocks.len();
            blocks.push(Vec::new());
        }
        blocks[block_of_root[r]].push(i);
    }
    blocks
}

/// [`sym_generalized_eig`] of one block: Cholesky `M = L Lᵀ`, symmetric eigensolver on
/// `L⁻¹ K L⁻ᵀ = U Λ Uᵀ`, `Φ = L⁻ᵀ U`.
fn sym_generalized_eig_block(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    let n = m.nrows();
    let ms = symmetrize(m);
    let llt = ms
        .llt(Side::Lower)
        .map_err(|_| LinalgError::NotPositiveDefinite("mass matrix"))?;
    let l = llt.L().to_owned();
    // A = L⁻¹ K L⁻ᵀ: first X = L⁻¹ K, then A = L⁻¹ Xᵀ (K symmetric).
    let mut x = symmetrize(k);
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(a.as_mut());
    let a = symmetrize(a.as_ref());
    check_finite(a.as_ref(), "L⁻¹ K L⁻ᵀ")?;
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| LinalgError::NoConvergence)?;
    let s = evd.S();
    let values: Vec<f64> = (0..n).map(|i| s[i]).collect();
    // Φ = L⁻ᵀ U.
    let mut phi = evd.U().to_owned();
    l.transpose().solve_upper_triangular_in_place(phi.as_mut());
    Ok((values, phi))
}

/// The order `n` of the pencil `(K, M)`: both square `n × n` and finite, or the error naming
/// what is wrong.
fn check_pencil(k: MatRef<'_, f64>, m: MatRef<'_, f64>) -> Result<usize, LinalgError> {
    let n = m.nrows();
    if m.ncols() != n || k.nrows() != n || k.ncols() != n {
        return Err(LinalgError::Dimension(format!(
            "K {}x{}, M {}x{}",
            k.nrows(),
            k.ncols(),
            m.nrows(),
            m.ncols()
        )));
    }
    check_finite(k, "stiffness matrix")?;
    check_finite(m, "mass matrix")?;
    Ok(n)
}

/// Symmetric generalized eigenproblem `K φ = λ M φ` (`M` SPD) solved on each decoupled block
/// ([`decoupled_blocks`]) separately, then merged in ascending order.
///
/// Why: a backward-stable symmetric eigensolver returns each eigenvalue with an absolute error
/// of order `n ε ‖L⁻¹ K L⁻ᵀ‖ = n ε λ_max`, so a small eigenvalue loses relative accuracy
/// `n ε λ_max / λ`. Solved together, uncoupled families share the largest `λ_max` of all (a
/// beam's stiff axial family spoils its soft chord family); solved apart, each eigenvalue only
/// carries the round-off of its own block, and the block count costs nothing when the matrices
/// are fully coupled. `block_scale` reports the scale that applies to each eigenvalue.
pub fn sym_generalized_eig_split(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<SplitEigen, LinalgError> {
    let n = check_pencil(k, m)?;
    let blocks = decoupled_blocks(k, m);
    // (λ, block scale, block index, column in block)
    let mut entries: Vec<(f64, f64, usize, usize)> = Vec::with_capacity(n);
    let mut solved = Vec::with_capacity(blocks.len());
    for (b, idx) in blocks.iter().enumerate() {
        let (lam, phi) = sym_generalized_eig_block(
            submatrix(k, idx, idx).as_ref(),
            submatrix(m, idx, idx).as_ref(),
        )?;
        let scale = lam.iter().fold(0.0f64, |a, l| a.max(l.abs()));
        entries.extend(lam.iter().enumerate().map(|(c, &l)| (l, scale, b, c)));
        solved.push(phi);
    }
    entries.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut vectors = Mat::<f64>::zeros(n, n);
    for (col, &(_, _, b, c)) in entries.iter().enumerate() {
        for (r, &i) in blocks[b].iter().enumerate() {
            vectors[(i, col)] = solved[b][(r, c)];
        }
    }
    Ok(SplitEigen {
        values: entries.iter().map(|e| e.0).collect(),
        vectors,
        block_scale: entries.iter().map(|e| e.1).collect(),
        blocks: blocks.len(),
    })
}

/// Symmetric generalized eigenproblem `K φ = λ M φ` with `K` SPD, solved in inverse form: with
/// `K = L Lᵀ`, the eigenpairs `(θ, u)` of `L⁻¹ M L⁻ᵀ` give `λ = 1/θ`, `φ = L⁻ᵀ u / √θ`
/// (`Φᵀ M Φ = I`). Eigenvalues ascending; pairs with `θ ≤ n ε θ_max` (massless directions,
/// λ = ∞, at round-off) are dropped.
///
/// Why: the round-off of a backward-stable symmetric eigensolver is `n ε θ_max = n ε / λ_min` in
/// θ, i.e. a relative error of about `n ε λ / λ_min` in λ: the LOWEST modes are accurate to
/// round-off whatever `λ_max` is (the dense form of shift-invert with σ = 0), whereas
/// [`sym_generalized_eig`] carries `n ε λ_max / λ`. Use it where the low modes of a stiff model
/// are wanted to many digits (a reference for the partial eigensolvers).
pub fn sym_generalized_eig_lowest(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    let n = check_pencil(k, m)?;
    let llt = symmetrize(k)
        .llt(Side::Lower)
        .map_err(|_| LinalgError::NotPositiveDefinite("stiffness matrix"))?;
    let l = llt.L().to_owned();
    // B = L⁻¹ M L⁻ᵀ: X = L⁻¹ M, then B = L⁻¹ Xᵀ (M symmetric).
    let mut x = symmetrize(m);
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut b = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(b.as_mut());
    let (theta, u) = sym_eig(symmetrize(b.as_ref()).as_ref())?;
    let mut phi = u;
    l.transpose().solve_upper_triangular_in_place(phi.as_mut());
    // θ at round-off level of θ_max is a massless direction (λ = ∞), not a mode
    let floor = n as f64 * f64::EPSILON * theta.last().copied().unwrap_or(0.0).abs();
    let kept: Vec<usize> = (0..n).rev().filter(|&c| theta[c] > floor).collect();
    let values = kept.iter().map(|&c| 1.0 / theta[c]).collect();
    let vectors = Mat::from_fn(n, kept.len(), |i, j| {
        phi[(i, kept[j])] / theta[kept[j]].sqrt()
    });
    Ok((values, vectors))
}

/// Symmetric eigendecomposition of a symmetric matrix: ascending eigenvalues and orthonormal
/// eigenvectors.
pub fn sym_eig(a: MatRef<'_, f64>) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    check_finite(a, "matrix")?;
    let n = a.nrows();
    if n == 0 {
        return Ok((Vec::new(), Mat::zeros(0, 0)));
    }
    let evd = symmetrize(a)
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| LinalgError::NoConvergence)?;
    let s = evd.S();
    Ok(((0..n).map(|i| s[i]).collect(), evd.U().to_owned()))
}

/// Indices of coordinates whose mass row and column are exactly zero (massless coordinates).
pub fn massless_coords(m: MatRef<'_, f64>) -> Vec<usize> {
    (0..m.nrows())
        .filter(|&i| (0..m.ncols()).all(|j| m[(i, j)] == 0.0 && m[(j, i)] == 0.0))
        .collect()
}

/// Pick rows and columns `idx` of `a`.
pub fn submatrix(a: MatRef<'_, f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// Undamped natural frequencies (Hz, ascending) of `M ẍ + K x = 0`. Massless coordinates are
/// condensed exactly first (`K̂ = K_mm − K_m0 K_00⁻¹ K_0m`); negative round-off eigenvalues give 0.
pub fn undamped_frequencies_hz(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<Vec<f64>, LinalgError> {
    let (kk, mm) = condense_massless(k, m)?;
    let (lam, _) = sym_generalized_eig(kk.as_ref(), mm.as_ref())?;
    Ok(lam
        .iter()
        .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect())
}

/// Exact static condensation of the massless coordinates: returns `(K̂, M_mm)`.
pub fn condense_massless(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Mat<f64>, Mat<f64>), LinalgError> {
    let zero = massless_coords(m);
    let n = m.nrows();
    let keep: Vec<usize> = (0..n).filter(|i| !zero.contains(i)).collect();
    let mm = submatrix(m, &keep, &keep);
    if zero.is_empty() {
        return Ok((k.to_owned(), mm));
    }
    let k00 = submatrix(k, &zero, &zero);
    let k0m = submatrix(k, &zero, &keep);
    let kmm = submatrix(k, &keep, &keep);
    let x = solve_spd(
        k00.as_ref(),
        k0m.as_ref(),
        "stiffness of the massless coordinates",
    )?;
    let kh = &kmm - k0m.transpose() * &x;
    Ok((symmetrize(kh.as_ref()), mm))
}

/// Skew matrix `[d]×` with `[d]× v = d × v`, row-major, for callers holding plain arrays
/// (nalgebra's `Vector3::cross_matrix`).
pub fn skew(d: [f64; 3]) -> [[f64; 3]; 3] {
    crate::model::geometry::mat3_rows(&nalgebra::Vector3::from(d).cross_matrix())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn generalized_eig_of_a_2dof_chain_matches_the_characteristic_polynomial() {
        // 2-DOF chain m = (2, 1), k = (2, 1): det(K − λM) = 2λ² − 5λ + 2 → λ = 0.5, 2 exactly.
        let k = Mat::from_fn(2, 2, |i, j| [[3.0, -1.0], [-1.0, 1.0]][i][j]);
        let m = Mat::from_fn(2, 2, |i, j| [[2.0, 0.0], [0.0, 1.0]][i][j]);
        let (lam, phi) = sym_generalized_eig(k.as_ref(), m.as_ref()).unwrap();
        // closed-form roots; 1e-12 is round-off for a 2×2.
        assert!((lam[0] - 0.5).abs() < 1e-12 && (lam[1] - 2.0).abs() < 1e-12);
        let g = phi.transpose() * &m * &phi;
        assert!((g[(0, 0)] - 1.0).abs() < 1e-12 && g[(0, 1)].abs() < 1e-12);
    }

    #[test]
    fn massless_coordinate_is_condensed_exactly() {
        // mass m on two springs k1, k2 in series through a massless node: k = k1 k2/(k1 + k2).
        let (k1, k2, m) = (3.0, 6.0, 2.0);
        let k = Mat::from_fn(2, 2, |i, j| [[k1 + k2, -k2], [-k2, k2]][i][j]);
        let mm = Mat::from_fn(2, 2, |i, j| [[0.0, 0.0], [0.0, m]][i][j]);
        let f = undamped_frequencies_hz(k.as_ref(), mm.as_ref()).unwrap();
        let exact = ((k1 * k2 / (k1 + k2)) / m).sqrt() / (2.0 * std::f64::consts::PI);
        assert_eq!(f.len(), 1);
        assert!((f[0] - exact).abs() < 1e-12 * exact);
    }

    #[test]
    fn non_spd_mass_is_a_typed_error() {
        let k = Mat::<f64>::identity(2, 2);
        let m = Mat::from_fn(2, 2, |i, j| [[1.0, 0.0], [0.0, -1.0]][i][j]);
        assert_eq!(
            sym_generalized_eig(k.as_ref(), m.as_ref()).unwrap_err(),
            LinalgError::NotPositiveDefinite("mass matrix")
        );
    }
}
