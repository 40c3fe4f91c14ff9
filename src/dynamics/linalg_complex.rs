//! Small dense helpers for the analysis side (state space, modes, frequency response): index
//! selection, real Householder Hessenberg reduction and the complex shifted-Hessenberg solve that
//! makes "factor once, evaluate many frequencies" O(n²) per frequency.
//!
//! Kept apart from `linalg.rs` (real symmetric helpers of the assembly side) so that both halves
//! merge cleanly; everything here is plain Rust over `faer::Mat`, so it can be cross-checked
//! against faer's own routines and swapped.
//!
//! Hessenberg reduction: for k = 0..n−2 a Householder reflector `P_k = I − β v vᵀ` zeroes
//! `A[k+2.., k]`; `A ← P_k A P_k`, `Q ← Q P_k`. Then `A₀ = Q H Qᵀ` with `H` upper Hessenberg and `Q`
//! orthogonal. It exists for every real matrix (defective or not), which is why the state-space FRF
//! of a free vehicle (Jordan blocks at λ = 0) uses it.
//!
//! Balancing (LAPACK `dgebal` with `job = 'S'`, the Parlett-Reinsch iteration): a diagonal
//! similarity `A_b = D⁻¹ A D` with `D` powers of two, chosen so that each row and column of the
//! off-diagonal part have comparable 1-norms. Powers of two make it exact in floating point; the
//! eigenvalues and `C (sI − A)⁻¹ B = (C D)(sI − A_b)⁻¹(D⁻¹ B)` are unchanged, but the backward
//! error of the Hessenberg reduction, `ε ‖A‖`, shrinks with `‖A_b‖`. A state space mixing
//! positions (m), velocities and first-order massless states spans many decades (the paper's UAM:
//! `‖A‖₂` 2.8e5 before, 5e2 after), and without balancing the low-frequency FRF loses 1e-9.
//!
//! Shifted solve: `(s I − H) Y = R` by Gaussian elimination with partial pivoting restricted to
//! the two candidate rows k, k+1 (only one sub-diagonal), `n²/2` complex multiply-adds to factor,
//! `n²/2` per right-hand side to substitute.

use faer::Mat;
use num_complex::Complex64;

/// `m[rows, cols]` as a new matrix.
pub fn select(m: &Mat<f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
}

/// Largest absolute entry (0 for an empty matrix).
pub fn max_abs(m: &Mat<f64>) -> f64 {
    let mut out = 0.0_f64;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            out = out.max(m[(i, j)].abs());
        }
    }
    out
}

/// Whether every entry is finite.
pub fn all_finite(m: &Mat<f64>) -> bool {
    (0..m.ncols()).all(|j| (0..m.nrows()).all(|i| m[(i, j)].is_finite()))
}

/// Real Hessenberg form `A = Q H Qᵀ`.
#[derive(Clone, Debug)]
pub struct Hessenberg {
    /// Upper Hessenberg (entries below the first sub-diagonal are exactly zero).
    pub h: Mat<f64>,
    /// Orthogonal.
    pub q: Mat<f64>,
}

/// Householder reduction to upper Hessenberg form (unblocked, O(10/3 n³) with Q accumulated).
pub fn hessenberg(a: &Mat<f64>) -> Hessenberg {
    let n = a.nrows();
    let mut h = a.clone();
    let mut q = Mat::<f64>::identity(n, n);
    let mut v = vec![0.0_f64; n];
    for k in 0..n.saturating_sub(2) {
        // x = h[k+1.., k]
        let mut norm2 = 0.0;
        for i in (k + 1)..n {
            norm2 += h[(i, k)] * h[(i, k)];
        }
        let norm = norm2.sqrt();
        if norm == 0.0 {
            continue;
        }
        let x0 = h[(k + 1, k)];
        let alpha = if x0 >= 0.0 { -norm } else { norm };
        // v = x − α e₁, β = 2 / vᵀv
        for i in (k + 1)..n {
            v[i] = h[(i, k)];
        }
        v[k + 1] -= alpha;
        let mut vtv = 0.0;
        for vi in v.iter().take(n).skip(k + 1) {
            vtv += vi * vi;
        }
        if vtv == 0.0 {
            continue;
        }
        let beta = 2.0 / vtv;
        // Left: h[k+1.., k..] −= β v (vᵀ h[k+1.., k..])
        for j in k..n {
            let mut s = 0.0;
            for i in (k + 1)..n {
                s += v[i] * h[(i, j)];
            }
            s *= beta;
            for i in (k + 1)..n {
                h[(i, j)] -= s * v[i];
            }
        }
        // Right: h[.., k+1..] −= β (h[.., k+1..] v) vᵀ ; same for q.
        for mat in [&mut h, &mut q] {
            for i in 0..n {
                let mut s = 0.0;
                for j in (k + 1)..n {
                    s += mat[(i, j)] * v[j];
                }
                s *= beta;
                for j in (k + 1)..n {
                    mat[(i, j)] -= s * v[j];
                }
            }
        }
        // Exact zeros below the sub-diagonal.
        h[(k + 1, k)] = alpha;
        for i in (k + 2)..n {
            h[(i, k)] = 0.0;
        }
    }
    Hessenberg { h, q }
}

/// The diagonal `d` of the balancing similarity `A_b = D⁻¹ A D` (`A_b[i][j] = a[i][j] d_j / d_i`),
/// every `d_i` a power of two; at most `max_sweeps` sweeps (LAPACK's rule: a scaling is applied
/// only when it reduces `‖row‖₁ + ‖column‖₁` of that index by 5 % or more, so it terminates).
/// A zero row or column is left alone. Returns the balanced matrix and `d`.
pub fn balance(a: &Mat<f64>) -> (Mat<f64>, Vec<f64>) {
    const RADIX: f64 = 2.0;
    const MAX_SWEEPS: usize = 100;
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0_f64; n];
    for _ in 0..MAX_SWEEPS {
        let mut converged = true;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += b[(j, i)].abs();
                    r += b[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 || !(c.is_finite() && r.is_finite()) {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g && f < 1e150 {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            g = r * RADIX;
            while c >= g && f > 1e-150 {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * s {
                converged = false;
                d[i] *= f;
                for j in 0..n {
                    b[(i, j)] /= f;
                    b[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    (b, d)
}

/// Scratch for [`shifted_hessenberg_solve`]: the real and imaginary parts of `s I − H` and of the
/// right-hand sides, stored apart (split storage vectorises the row updates and, across the
/// right-hand sides, the substitution).
#[derive(Clone, Debug, Default)]
pub struct ShiftedWork {
    re: Vec<f64>,
    im: Vec<f64>,
    y_re: Vec<f64>,
    y_im: Vec<f64>,
    acc_re: Vec<f64>,
    acc_im: Vec<f64>,
}

impl ShiftedWork {
    /// Scratch for an `n × n` matrix (right-hand-side buffers grow on first use).
    pub fn new(n: usize) -> Self {
        Self {
            re: vec![0.0; n * n],
            im: vec![0.0; n * n],
            ..Self::default()
        }
    }
}

/// Solves `(s I − H) Y = R` for an upper Hessenberg `H` (row-major `h_rows`, `n × n`) and
/// `k` right-hand sides `rhs` (row-major `n × k`, overwritten by `Y`). Returns `false` when a
/// pivot is not above `tol` (singular at this `s`) or the result is not finite.
pub fn shifted_hessenberg_solve(
    h_rows: &[f64],
    n: usize,
    s: Complex64,
    rhs: &mut [Complex64],
    k: usize,
    work: &mut ShiftedWork,
    tol: f64,
) -> bool {
    if work.re.len() < n * n {
        work.re.resize(n * n, 0.0);
        work.im.resize(n * n, 0.0);
    }
    if work.y_re.len() < n * k {
        work.y_re.resize(n * k, 0.0);
        work.y_im.resize(n * k, 0.0);
    }
    if work.acc_re.len() < k {
        work.acc_re.resize(k, 0.0);
        work.acc_im.resize(k, 0.0);
    }
    let ShiftedWork {
        re: wr,
        im: wi,
        y_re: yr,
        y_im: yi,
        acc_re,
        acc_im,
    } = work;
    // T = s I − H (row-major); only the Hessenberg band j ≥ i − 1 is ever read.
    for i in 0..n {
        let lo = i.saturating_sub(1);
        for j in lo..n {
            wr[i * n + j] = -h_rows[i * n + j];
            wi[i * n + j] = 0.0;
        }
        wr[i * n + i] += s.re;
        wi[i * n + i] += s.im;
    }
    for (idx, z) in rhs.iter().take(n * k).enumerate() {
        yr[idx] = z.re;
        yi[idx] = z.im;
    }
    for c in 0..n {
        let (ar, ai) = (wr[c * n + c], wi[c * n + c]);
        if c + 1 < n {
            let (br, bi) = (wr[(c + 1) * n + c], wi[(c + 1) * n + c]);
            if br * br + bi * bi > ar * ar + ai * ai {
                for j in c..n {
                    wr.swap(c * n + j, (c + 1) * n + j);
                    wi.swap(c * n + j, (c + 1) * n + j);
                }
                for j in 0..k {
                    yr.swap(c * k + j, (c + 1) * k + j);
                    yi.swap(c * k + j, (c + 1) * k + j);
                }
            }
            let p = Complex64::new(wr[c * n + c], wi[c * n + c]);
            if p.norm().is_nan() || p.norm() <= tol {
                return false;
            }
            let l = Complex64::new(wr[(c + 1) * n + c], wi[(c + 1) * n + c]) / p;
            if l != Complex64::new(0.0, 0.0) {
                let (lr, li) = (l.re, l.im);
                let (ur, lrow_r) = wr.split_at_mut((c + 1) * n);
                let (ui, lrow_i) = wi.split_at_mut((c + 1) * n);
                let (cr, ci) = (&ur[c * n + c + 1..c * n + n], &ui[c * n + c + 1..c * n + n]);
                let (tr, ti) = (&mut lrow_r[c + 1..n], &mut lrow_i[c + 1..n]);
                for (((tr, ti), &cr), &ci) in tr.iter_mut().zip(ti.iter_mut()).zip(cr).zip(ci) {
                    *tr -= lr * cr - li * ci;
                    *ti -= lr * ci + li * cr;
                }
                let (top_r, next_r) = yr.split_at_mut((c + 1) * k);
                let (top_i, next_i) = yi.split_at_mut((c + 1) * k);
                let (pr, pi) = (&top_r[c * k..c * k + k], &top_i[c * k..c * k + k]);
                for (((nr, ni), &tr), &ti) in next_r[..k]
                    .iter_mut()
                    .zip(next_i[..k].iter_mut())
                    .zip(pr)
                    .zip(pi)
                {
                    *nr -= lr * tr - li * ti;
                    *ni -= lr * ti + li * tr;
                }
            }
        } else {
            let p = Complex64::new(ar, ai);
            if p.norm().is_nan() || p.norm() <= tol {
                return false;
            }
        }
    }
    // Back substitution, row by row; the k right-hand sides are the inner (contiguous) loop, so
    // each accumulator sees the same operations in the same order as a one-at-a-time solve.
    let (acc_r, acc_i) = (&mut acc_re[..k], &mut acc_im[..k]);
    for i in (0..n).rev() {
        let inv = Complex64::new(1.0, 0.0) / Complex64::new(wr[i * n + i], wi[i * n + i]);
        acc_r.copy_from_slice(&yr[i * k..i * k + k]);
        acc_i.copy_from_slice(&yi[i * k..i * k + k]);
        for c in (i + 1)..n {
            let (ur, ui) = (wr[i * n + c], wi[i * n + c]);
            let (y_r, y_i) = (&yr[c * k..c * k + k], &yi[c * k..c * k + k]);
            for (((ar, ai), &y_r), &y_i) in acc_r.iter_mut().zip(acc_i.iter_mut()).zip(y_r).zip(y_i)
            {
                *ar -= ur * y_r - ui * y_i;
                *ai -= ur * y_i + ui * y_r;
            }
        }
        for j in 0..k {
            let z = Complex64::new(acc_r[j], acc_i[j]) * inv;
            yr[i * k + j] = z.re;
            yi[i * k + j] = z.im;
        }
    }
    for (idx, z) in rhs.iter_mut().take(n * k).enumerate() {
        *z = Complex64::new(yr[idx], yi[idx]);
    }
    rhs.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_matrix(n: usize) -> Mat<f64> {
        // Deterministic, non-symmetric, dense.
        Mat::from_fn(n, n, |i, j| {
            let x = ((i * 7 + j * 13 + 3) % 17) as f64 / 17.0 - 0.4;
            if i == j { x + 2.0 } else { x }
        })
    }

    #[test]
    fn hessenberg_reconstructs_and_is_orthogonal() {
        // A = Q H Qᵀ, QᵀQ = I to rounding (1e-12 absolute on O(1) entries: ~n·ε growth).
        let a = test_matrix(9);
        let hs = hessenberg(&a);
        let rec = &hs.q * &hs.h * hs.q.transpose();
        let qtq = hs.q.transpose() * &hs.q;
        for i in 0..9 {
            for j in 0..9 {
                assert!((rec[(i, j)] - a[(i, j)]).abs() < 1e-12);
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((qtq[(i, j)] - id).abs() < 1e-12);
                if i > j + 1 {
                    assert_eq!(hs.h[(i, j)], 0.0);
                }
            }
        }
    }

    #[test]
    fn balancing_is_an_exact_diagonal_similarity_that_shrinks_the_norm() {
        // A = S M S⁻¹ with S = diag(10^k) spreads a well-scaled M over 12 decades. Facts checked:
        // (1) the result is exactly D⁻¹ A D (powers of two: no rounding, compared bit for bit);
        // (2) every d_i is a power of two; (3) the off-diagonal 1-norm drops to within 10× of ‖M‖ (it
        // starts above 1e9·‖M‖); (4) the eigenvalues are those of A (trace and the
        // determinant by LU: det(D⁻¹ S M S⁻¹ D) = det(M); 1e-10 relative, LU round-off of a
        // 7×7 with entries over 4 decades after balancing).
        let n = 7;
        let m = test_matrix(n);
        let a = Mat::from_fn(n, n, |i, j| {
            m[(i, j)] * 10f64.powi(2 * i as i32 - 2 * j as i32)
        });
        let (b, d) = balance(&a);
        for i in 0..n {
            assert_eq!(
                d[i],
                2f64.powi(d[i].log2().round() as i32),
                "d[{i}] = {}",
                d[i]
            );
            for j in 0..n {
                assert_eq!(b[(i, j)], a[(i, j)] * d[j] / d[i], "({i}, {j})");
            }
        }
        let off = |x: &Mat<f64>| {
            (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .filter(|(i, j)| i != j)
                .map(|(i, j)| x[(i, j)].abs())
                .sum::<f64>()
        };
        assert!(off(&a) > 1e9 * off(&m), "{} vs {}", off(&a), off(&m));
        eprintln!(
            "off-diagonal 1-norm: M {}, A {}, balanced {}",
            off(&m),
            off(&a),
            off(&b)
        );
        assert!(off(&b) < 10.0 * off(&m), "{} vs {}", off(&b), off(&m));
        let tr = |x: &Mat<f64>| (0..n).map(|i| x[(i, i)]).sum::<f64>();
        assert_eq!(tr(&b), tr(&a));
        let det = |x: &Mat<f64>| x.as_ref().determinant();
        assert!((det(&b) - det(&m)).abs() < 1e-10 * det(&m).abs());
    }

    #[test]
    fn shifted_solve_matches_dense_lu() {
        // (sI − H) y = r against faer's complex partial-pivot LU (1e-12 relative: both backward stable).
        use faer::prelude::*;
        let n = 8;
        let hs = hessenberg(&test_matrix(n));
        let s = Complex64::new(0.3, 1.7);
        let mut rows = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                rows[i * n + j] = hs.h[(i, j)];
            }
        }
        let r: Vec<Complex64> = (0..n).map(|i| Complex64::new(i as f64, 1.0)).collect();
        let mut y = r.clone();
        let mut work = ShiftedWork::new(n);
        assert!(shifted_hessenberg_solve(
            &rows, n, s, &mut y, 1, &mut work, 1e-300
        ));
        let t = Mat::<Complex64>::from_fn(n, n, |i, j| {
            let d = if i == j { s } else { Complex64::new(0.0, 0.0) };
            d - Complex64::new(hs.h[(i, j)], 0.0)
        });
        let rhs = Mat::<Complex64>::from_fn(n, 1, |i, _| r[i]);
        let y_ref = t.partial_piv_lu().solve(&rhs);
        for i in 0..n {
            assert!((y[i] - y_ref[(i, 0)]).norm() < 1e-12 * (1.0 + y_ref[(i, 0)].norm()));
        }
    }
}
