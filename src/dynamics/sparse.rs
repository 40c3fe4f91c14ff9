//! Sparse matrices for large imported components: compressed sparse column (CSC) storage with the
//! full pattern of a symmetric matrix kept (both triangles), products with dense blocks,
//! partitioning into boundary/interior blocks, and a sparse Cholesky factorisation (faer's
//! supernodal/simplicial `L Lᵀ` with an AMD fill-reducing ordering).
//!
//! Nothing here allocates an `n × n` dense matrix except [`SparseMatrix::to_dense`], which exists
//! for tests and small cross-checks.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::LltError;
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat, MatMut, MatRef, Side};

/// Sparse matrix failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SparseError {
    /// An entry lies outside the matrix.
    #[error("entry ({row}, {col}) outside a {nrows} x {ncols} matrix")]
    OutOfRange {
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// Rows.
        nrows: usize,
        /// Columns.
        ncols: usize,
    },
    /// An entry is NaN or infinite.
    #[error("entry ({row}, {col}) is {value} (not finite)")]
    NotFinite {
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// The value.
        value: f64,
    },
    /// Cholesky met a non-positive pivot: the matrix is not positive definite. `index` is the
    /// row (0-based, original numbering) whose pivot failed.
    #[error("matrix is not positive definite (pivot at row {index} is not positive)")]
    NotPositiveDefinite {
        /// Row (0-based, original numbering).
        index: usize,
    },
    /// Out of memory or another non-numerical failure of the factorisation.
    #[error("sparse factorisation failed: {0}")]
    Factorisation(String),
}

/// A real sparse matrix in CSC form: column `j` holds rows `row_idx[col_ptr[j]..col_ptr[j+1]]`
/// (sorted, unique) with values `val[..]`.
#[derive(Clone, Debug, PartialEq)]
pub struct SparseMatrix {
    nrows: usize,
    ncols: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    val: Vec<f64>,
}

impl SparseMatrix {
    /// Build from `(row, col, value)` triplets; duplicates are summed, explicit zeros kept.
    pub fn from_triplets(
        nrows: usize,
        ncols: usize,
        entries: &[(usize, usize, f64)],
    ) -> Result<Self, SparseError> {
        for &(row, col, value) in entries {
            if row >= nrows || col >= ncols {
                return Err(SparseError::OutOfRange {
                    row,
                    col,
                    nrows,
                    ncols,
                });
            }
            if !value.is_finite() {
                return Err(SparseError::NotFinite { row, col, value });
            }
        }
        let mut count = vec![0usize; ncols + 1];
        for &(_, c, _) in entries {
            count[c + 1] += 1;
        }
        for j in 0..ncols {
            count[j + 1] += count[j];
        }
        let mut next = count.clone();
        let mut rows = vec![0usize; entries.len()];
        let mut vals = vec![0.0; entries.len()];
        for &(r, c, v) in entries {
            rows[next[c]] = r;
            vals[next[c]] = v;
            next[c] += 1;
        }
        let mut col_ptr = Vec::with_capacity(ncols + 1);
        let mut row_idx = Vec::with_capacity(entries.len());
        let mut val = Vec::with_capacity(entries.len());
        col_ptr.push(0);
        for j in 0..ncols {
            let mut col: Vec<(usize, f64)> = (count[j]..count[j + 1])
                .map(|p| (rows[p], vals[p]))
                .collect();
            col.sort_by_key(|&(r, _)| r);
            for (r, v) in col {
                if row_idx.len() > col_ptr[j] && row_idx.last() == Some(&r) {
                    if let Some(last) = val.last_mut() {
                        *last += v;
                    }
                } else {
                    row_idx.push(r);
                    val.push(v);
                }
            }
            col_ptr.push(row_idx.len());
        }
        Ok(Self {
            nrows,
            ncols,
            col_ptr,
            row_idx,
            val,
        })
    }

    /// From a dense matrix (entries with `|a_ij| > 0` kept).
    pub fn from_dense(a: MatRef<'_, f64>) -> Result<Self, SparseError> {
        let mut t = Vec::new();
        for j in 0..a.ncols() {
            for i in 0..a.nrows() {
                if a[(i, j)] != 0.0 {
                    t.push((i, j, a[(i, j)]));
                }
            }
        }
        Self::from_triplets(a.nrows(), a.ncols(), &t)
    }

    /// Rows.
    pub fn nrows(&self) -> usize {
        self.nrows
    }
    /// Columns.
    pub fn ncols(&self) -> usize {
        self.ncols
    }
    /// Stored entries.
    pub fn nnz(&self) -> usize {
        self.val.len()
    }

    /// The stored entries of column `j` as `(row, value)`.
    pub fn col(&self, j: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let range = self.col_ptr.get(j).copied().unwrap_or(0)
            ..self.col_ptr.get(j + 1).copied().unwrap_or(0);
        self.row_idx[range.clone()]
            .iter()
            .copied()
            .zip(self.val[range].iter().copied())
    }

    /// All stored entries `(row, col, value)`.
    pub fn triplets(&self) -> Vec<(usize, usize, f64)> {
        (0..self.ncols)
            .flat_map(|j| self.col(j).map(move |(i, v)| (i, j, v)))
            .collect()
    }

    /// Entry `(i, j)` (0 where not stored).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.col(j).find(|&(r, _)| r == i).map_or(0.0, |(_, v)| v)
    }

    /// Largest `|a_ij|`.
    pub fn max_abs(&self) -> f64 {
        self.val.iter().fold(0.0, |a, v| a.max(v.abs()))
    }

    /// The worst asymmetry: the entry `(i, j)` maximising `|a_ij − a_ji|` and that value divided
    /// by `max |a|` (`None` for a symmetric or empty matrix, or a non-square one).
    pub fn asymmetry(&self) -> Option<(usize, usize, f64)> {
        if self.nrows != self.ncols {
            return None;
        }
        let scale = self.max_abs();
        if scale == 0.0 {
            return None;
        }
        let mut worst: Option<(usize, usize, f64)> = None;
        for j in 0..self.ncols {
            for (i, v) in self.col(j) {
                let d = (v - self.get(j, i)).abs() / scale;
                if d > 0.0 && worst.is_none_or(|w| d > w.2) {
                    worst = Some((i, j, d));
                }
            }
        }
        worst
    }

    /// `y = A x` for a dense block `x` (`ncols × k`).
    pub fn mul_dense(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        let mut y = Mat::<f64>::zeros(self.nrows, x.ncols());
        for c in 0..x.ncols() {
            for j in 0..self.ncols {
                let xj = x[(j, c)];
                if xj == 0.0 {
                    continue;
                }
                for (i, v) in self.col(j) {
                    y[(i, c)] += v * xj;
                }
            }
        }
        y
    }

    /// `y = A x` for one vector.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for (j, &xj) in x.iter().enumerate().take(self.ncols) {
            if xj == 0.0 {
                continue;
            }
            for (i, v) in self.col(j) {
                if let Some(yi) = y.get_mut(i) {
                    *yi += v * xj;
                }
            }
        }
    }

    /// The block `A[rows, cols]` (index lists in the order wanted; each index once).
    pub fn submatrix(&self, rows: &[usize], cols: &[usize]) -> SparseMatrix {
        let mut pos = vec![usize::MAX; self.nrows];
        for (r, &i) in rows.iter().enumerate() {
            if let Some(p) = pos.get_mut(i) {
                *p = r;
            }
        }
        let mut t = Vec::new();
        for (c, &j) in cols.iter().enumerate() {
            for (i, v) in self.col(j) {
                let r = pos[i];
                if r != usize::MAX {
                    t.push((r, c, v));
                }
            }
        }
        // indices are in range by construction
        Self::from_triplets(rows.len(), cols.len(), &t).unwrap_or_else(|_| Self {
            nrows: rows.len(),
            ncols: cols.len(),
            col_ptr: vec![0; cols.len() + 1],
            row_idx: Vec::new(),
            val: Vec::new(),
        })
    }

    /// `A + s B` (same shape).
    pub fn add_scaled(&self, s: f64, b: &SparseMatrix) -> Result<SparseMatrix, SparseError> {
        let mut t = self.triplets();
        t.extend(b.triplets().into_iter().map(|(i, j, v)| (i, j, s * v)));
        Self::from_triplets(self.nrows, self.ncols, &t)
    }

    /// Dense copy (tests and small matrices only).
    pub fn to_dense(&self) -> Mat<f64> {
        let mut a = Mat::<f64>::zeros(self.nrows, self.ncols);
        for j in 0..self.ncols {
            for (i, v) in self.col(j) {
                a[(i, j)] += v;
            }
        }
        a
    }

    fn to_faer(&self) -> Result<SparseColMat<usize, f64>, SparseError> {
        let t: Vec<Triplet<usize, usize, f64>> = self
            .triplets()
            .into_iter()
            .map(|(row, col, val)| Triplet { row, col, val })
            .collect();
        SparseColMat::try_new_from_triplets(self.nrows, self.ncols, &t)
            .map_err(|e| SparseError::Factorisation(format!("{e:?}")))
    }
}

/// Sparse Cholesky factor `P A Pᵀ = L Lᵀ` of a symmetric positive definite matrix (lower triangle
/// read), AMD ordering.
#[derive(Debug)]
pub struct SparseCholesky {
    llt: Llt<usize, f64>,
    n: usize,
}

impl SparseCholesky {
    /// Factorise `a` (square, symmetric; only its lower triangle is read). A non-positive pivot is
    /// [`SparseError::NotPositiveDefinite`] with the row in `a`'s own numbering.
    pub fn new(a: &SparseMatrix) -> Result<Self, SparseError> {
        if a.nrows != a.ncols {
            return Err(SparseError::Factorisation(format!(
                "matrix is {} x {}, not square",
                a.nrows, a.ncols
            )));
        }
        let fa = a.to_faer()?;
        match fa.sp_cholesky(Side::Lower) {
            Ok(llt) => Ok(Self { llt, n: a.nrows }),
            Err(LltError::Numeric(
                faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index },
            )) => Err(SparseError::NotPositiveDefinite {
                index: original_index(&fa, index),
            }),
            Err(LltError::Generic(e)) => Err(SparseError::Factorisation(format!("{e:?}"))),
        }
    }

    /// Order of the matrix.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Overwrite the `n × k` block `rhs` with `A⁻¹ rhs`.
    pub fn solve_in_place(&self, rhs: MatMut<'_, f64>) {
        self.llt.solve_in_place_with_conj(Conj::No, rhs);
    }
}

/// The pivot `index` of the permuted factorisation in the matrix's own numbering (the same AMD
/// ordering `sp_cholesky` computes, recomputed only on failure).
/// The row, in `a`'s own numbering, of the pivot faer reports as failed. faer numbers that pivot
/// in the fill-reducing ordering, and differently per kernel: the simplicial kernel reports
/// `k + 1` for column `k` (one past it), the supernodal one `k`. Both are mapped back through
/// the permutation here.
fn original_index(a: &SparseColMat<usize, f64>, index: usize) -> usize {
    use faer::sparse::linalg::cholesky::{SymbolicCholeskyRaw, factorize_symbolic_cholesky};
    let Ok(symbolic) = factorize_symbolic_cholesky(
        a.symbolic(),
        Side::Lower,
        Default::default(),
        Default::default(),
    ) else {
        return index;
    };
    let permuted = match symbolic.raw() {
        SymbolicCholeskyRaw::Simplicial(_) => index.saturating_sub(1),
        SymbolicCholeskyRaw::Supernodal(_) => index,
    };
    symbolic
        .perm()
        .and_then(|p| p.arrays().0.get(permuted).copied())
        .unwrap_or(permuted)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn triplets_sum_duplicates_and_products_match_dense() {
        // Fact: COO → CSC sums duplicate entries; A x equals the dense product (exact in this
        // small integer case).
        let a = SparseMatrix::from_triplets(
            3,
            3,
            &[
                (0, 0, 2.0),
                (2, 0, 1.0),
                (0, 0, 1.0),
                (1, 1, 4.0),
                (0, 2, 1.0),
                (2, 2, 5.0),
            ],
        )
        .unwrap();
        assert_eq!(a.nnz(), 5);
        assert_eq!(a.get(0, 0), 3.0);
        let x = Mat::from_fn(3, 2, |i, j| (i + 2 * j) as f64 + 1.0);
        let y = a.mul_dense(x.as_ref());
        let yd = a.to_dense() * &x;
        for i in 0..3 {
            for j in 0..2 {
                assert_eq!(y[(i, j)], yd[(i, j)]);
            }
        }
        assert!(a.asymmetry().is_none());
        let b = SparseMatrix::from_triplets(2, 2, &[(0, 1, 1.0), (1, 0, 0.5)]).unwrap();
        let (_, _, d) = b.asymmetry().unwrap();
        assert!((d - 0.5).abs() < 1e-15);
    }

    #[test]
    fn cholesky_solves_and_names_the_failing_row() {
        // Fact: a tridiagonal SPD matrix is solved to round-off; making diagonal entry 3 negative
        // (decoupled from the rest) is reported at row 3 whatever the fill-reducing ordering.
        let n = 6;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, 2.0));
            if i + 1 < n {
                t.push((i + 1, i, -1.0));
                t.push((i, i + 1, -1.0));
            }
        }
        let a = SparseMatrix::from_triplets(n, n, &t).unwrap();
        let f = SparseCholesky::new(&a).unwrap();
        let mut x = Mat::from_fn(n, 1, |i, _| i as f64);
        let b = x.clone();
        f.solve_in_place(x.as_mut());
        let r = a.mul_dense(x.as_ref());
        for i in 0..n {
            assert!((r[(i, 0)] - b[(i, 0)]).abs() < 1e-13);
        }
        let bad = SparseMatrix::from_triplets(
            n,
            n,
            &[
                (0, 0, 1.0),
                (1, 1, 1.0),
                (2, 2, 1.0),
                (3, 3, -1.0),
                (4, 4, 1.0),
                (5, 5, 1.0),
            ],
        )
        .unwrap();
        assert_eq!(
            SparseCholesky::new(&bad).unwrap_err(),
            SparseError::NotPositiveDefinite { index: 3 }
        );
    }
}
