//! Matrix exponential `e^X` of a real square matrix by scaling and squaring with the [13/13]
//! Padé approximant (Higham, "The scaling and squaring method for the matrix exponential
//! revisited", SIAM J. Matrix Anal. Appl. 26(4), 2005, Algorithm 2.3 with m = 13).
//!
//! # Method
//! With `s = max(0, ⌈log₂(‖X‖₁ / θ₁₃)⌉)`, `θ₁₃ = 5.371920351148152`, the scaled `A = X / 2^s` has
//! `‖A‖₁ ≤ θ₁₃`, for which the backward error of `r₁₃(A) = q₁₃(A)⁻¹ p₁₃(A)` is below the unit
//! roundoff `2⁻⁵³` (Higham 2005, Table 2.3). `p₁₃(A) = U + V`, `q₁₃(A) = −U + V` with
//! `U = A [A₆(b₁₃A₆ + b₁₁A₄ + b₉A₂) + b₇A₆ + b₅A₄ + b₃A₂ + b₁I]` and
//! `V = A₆(b₁₂A₆ + b₁₀A₄ + b₈A₂) + b₆A₆ + b₄A₄ + b₂A₂ + b₀I` (six products and one solve); then
//! `e^X = r₁₃(A)^{2^s}` by `s` squarings.
//!
//! Only the m = 13 branch is used (the cheaper m = 3…9 branches of Algorithm 2.3 only save
//! products for small norms), and the norm estimate is the exact 1-norm. Al-Mohy & Higham (SIAM
//! J. Matrix Anal. Appl. 31(3), 2009) reduce `s` for strongly non-normal matrices, where the
//! plain bound over-scales; over-scaling costs accuracy only through the squarings, and the
//! tests below bound the error on non-normal (nilpotent, Jordan) cases.
//!
//! # Balancing
//! The plain bound scales by the largest norm: a state space holding a 5 kHz mode next to a 2 Hz
//! one at Δt = 10 ms has `‖AΔt‖₁ ≈ ω²Δt ≈ 1e7` (the `−ω²` entry of `[[0, 1], [−ω², −2ζω]]`),
//! `s ≈ 21`, and the slow block, scaled to `2⁻²¹` of itself, loses about `2^s ε ≈ 5e-10` per
//! step. [`expm_balanced`] first applies the diagonal power-of-two similarity of LAPACK `dgebal`
//! (`X_b = D⁻¹ X D`, [`balance`]), which brings that block to `‖·‖ ≈ ωΔt` (`s ≈ 6`), and returns
//! `e^X = D e^{X_b} D⁻¹` (exact: powers of two). Ward, "Numerical computation of the matrix
//! exponential with accuracy estimate", SIAM J. Numer. Anal. 14(4), 1977, recommends the same
//! preprocessing.
//!
//! # When it fails
//! A non-finite entry, or `q₁₃(A)` singular to working precision (impossible for `‖A‖₁ ≤ θ₁₃`:
//! the Padé denominator has no root there), is an [`AnalysisError`]; the result of a matrix whose
//! exponential overflows (`‖X‖` of order 700 in a growing direction) is reported non-finite.

use faer::Mat;
use faer::linalg::solvers::Solve;

use super::linalg_complex::{all_finite, balance};
use super::state_space::AnalysisError;

/// `θ₁₃` of Higham 2005, Table 2.3.
const THETA_13: f64 = 5.371920351148152;

/// Coefficients `b₀ … b₁₃` of the [13/13] Padé approximant of `e^x` (Higham 2005, eq. 2.12).
const B13: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];

/// The 1-norm `max_j Σ_i |x_ij|`.
pub fn norm_1(x: &Mat<f64>) -> f64 {
    (0..x.ncols())
        .map(|j| (0..x.nrows()).map(|i| x[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// `Σ c_k M_k + c_I I` for square matrices of one size.
fn combination(terms: &[(f64, &Mat<f64>)], c_identity: f64, n: usize) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        let diag = if i == j { c_identity } else { 0.0 };
        terms.iter().map(|(c, m)| c * m[(i, j)]).sum::<f64>() + diag
    })
}

/// Number of squarings `s` for `x` (module docs).
pub fn squarings(x: &Mat<f64>) -> u32 {
    let norm = norm_1(x);
    if norm <= THETA_13 {
        0
    } else {
        (norm / THETA_13).log2().ceil().max(0.0) as u32
    }
}

/// `e^X` (module docs). `X` must be square and finite.
pub fn expm(x: &Mat<f64>) -> Result<Mat<f64>, AnalysisError> {
    let n = x.nrows();
    if x.ncols() != n {
        return Err(AnalysisError::Dimension {
            name: "expm argument".into(),
            rows: n,
            cols: x.ncols(),
            expected_rows: n,
            expected_cols: n,
        });
    }
    if !all_finite(x) {
        return Err(AnalysisError::NonFinite("expm argument".into()));
    }
    let s = squarings(x);
    let scale = 0.5_f64.powi(s as i32);
    let a = Mat::from_fn(n, n, |i, j| x[(i, j)] * scale);
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let b = &B13;
    let u_inner = combination(&[(b[13], &a6), (b[11], &a4), (b[9], &a2)], 0.0, n);
    let u_outer = &a6 * &u_inner;
    let u_sum = combination(
        &[(1.0, &u_outer), (b[7], &a6), (b[5], &a4), (b[3], &a2)],
        b[1],
        n,
    );
    let u = &a * &u_sum;
    let v_inner = combination(&[(b[12], &a6), (b[10], &a4), (b[8], &a2)], 0.0, n);
    let v_outer = &a6 * &v_inner;
    let v = combination(
        &[(1.0, &v_outer), (b[6], &a6), (b[4], &a4), (b[2], &a2)],
        b[0],
        n,
    );
    let p = &v + &u;
    let q = &v - &u;
    let mut r = q.partial_piv_lu().solve(&p);
    if !all_finite(&r) {
        return Err(AnalysisError::NonFinite("Padé approximant of expm".into()));
    }
    for _ in 0..s {
        r = &r * &r;
    }
    if !all_finite(&r) {
        return Err(AnalysisError::NonFinite("expm (overflow)".into()));
    }
    Ok(r)
}

/// `e^X` with balancing first (module docs, Balancing); also returns the squarings used.
pub fn expm_balanced(x: &Mat<f64>) -> Result<(Mat<f64>, u32), AnalysisError> {
    if !all_finite(x) {
        return Err(AnalysisError::NonFinite("expm argument".into()));
    }
    let (xb, d) = balance(x);
    let s = squarings(&xb);
    let eb = expm(&xb)?;
    let n = eb.nrows();
    let e = Mat::from_fn(n, n, |i, j| eb[(i, j)] * d[i] / d[j]);
    if !all_finite(&e) {
        return Err(AnalysisError::NonFinite("expm (overflow)".into()));
    }
    Ok((e, s))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn max_rel_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
        let scale = (0..b.nrows())
            .flat_map(|i| (0..b.ncols()).map(move |j| (i, j)))
            .map(|(i, j)| b[(i, j)].abs())
            .fold(0.0, f64::max);
        (0..b.nrows())
            .flat_map(|i| (0..b.ncols()).map(move |j| (i, j)))
            .map(|(i, j)| (a[(i, j)] - b[(i, j)]).abs())
            .fold(0.0, f64::max)
            / scale
    }

    /// A damped oscillator block `[[0, 1], [−ω², −2ζω]]` against the closed form
    /// `e^{At} = e^{−ζωt}[cos ω_d t I + sin ω_d t / ω_d (A + ζω I)]` over norms that need 0 to
    /// 17 squarings unbalanced (tolerances in the body).
    #[test]
    fn oscillator_block_matches_closed_form() {
        for &(omega, zeta, t) in &[
            (1.0, 0.0, 0.3),
            (2.0 * std::f64::consts::PI * 5.0, 0.05, 0.01),
            (2.0 * std::f64::consts::PI * 5.0, 0.05, 1.3),
            (300.0, 0.02, 0.7),
            (1e4, 0.3, 0.5e-2),
        ] {
            let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 0) => 0.0,
                (0, 1) => t,
                (1, 0) => -omega * omega * t,
                _ => -2.0 * zeta * omega * t,
            });
            let wd = omega * (1.0 - zeta * zeta).sqrt();
            let decay = (-zeta * omega * t).exp();
            let (sn, cs) = (wd * t).sin_cos();
            let g = sn / wd;
            let exact = Mat::from_fn(2, 2, |i, j| {
                let aij = [[0.0, 1.0], [-omega * omega, -2.0 * zeta * omega]][i][j];
                let id = if i == j { 1.0 } else { 0.0 };
                decay * (cs * id + g * (aij + zeta * omega * id))
            });
            // Balanced: the norm is ≈ ωt, a few squarings, rounding only (1e-12).
            let (got, _) = expm_balanced(&a).unwrap();
            let err = max_rel_diff(&got, &exact);
            assert!(err < 1e-12, "balanced, ω {omega}, ζ {zeta}, t {t}: {err:e}");
            // Plain: forward error ≲ κ_exp(A) ε with κ_exp(A) ≥ ‖A‖ (Van Loan 1977), grown by
            // the s squarings; bound 20 (s + 1) max(1, ‖A‖₁) ε where s ≤ 8 (the stiff case
            // needs 17 squarings and loses 2^s ε: the reason for balancing).
            if squarings(&a) <= 8 {
                let err = max_rel_diff(&expm(&a).unwrap(), &exact);
                let tol = 20.0 * f64::from(squarings(&a) + 1) * norm_1(&a).max(1.0) * f64::EPSILON;
                assert!(err < tol, "ω {omega}, ζ {zeta}, t {t}: {err:e} > {tol:e}");
            }
        }
    }

    /// A rotation generator `[[0, −θ], [θ, 0]]` gives the rotation by θ, also for θ = 100 rad
    /// (5 squarings; 1e-13 absolute: the entries are of order 1).
    #[test]
    fn rotation_generator_gives_rotation() {
        for theta in [0.1, 1.0, 3.0, 100.0] {
            let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 1) => -theta,
                (1, 0) => theta,
                _ => 0.0,
            });
            let e = expm(&a).unwrap();
            let (s, c) = f64::sin_cos(theta);
            let exact = [[c, -s], [s, c]];
            for i in 0..2 {
                for j in 0..2 {
                    assert!((e[(i, j)] - exact[i][j]).abs() < 1e-13, "θ {theta}");
                }
            }
        }
    }

    /// A nilpotent block (strictly upper triangular shift times h, `N⁴ = 0`) has the finite series
    /// `I + N + N²/2 + N³/6`, and a Jordan block `λI + N` gives `e^λ` times that (the rigid-body
    /// Jordan block of a free vehicle). Non-normal, so the squarings are exercised on the worst
    /// case of the plain 1-norm bound (1e-13 relative).
    #[test]
    fn nilpotent_and_jordan_blocks_match_series() {
        for h in [0.5, 3.0, 40.0] {
            for lambda in [0.0, -0.7] {
                let n = 4;
                let a = Mat::from_fn(n, n, |i, j| {
                    if j == i + 1 {
                        h
                    } else if i == j {
                        lambda
                    } else {
                        0.0
                    }
                });
                let e = expm(&a).unwrap();
                let fact = [1.0, 1.0, 2.0, 6.0];
                let exact = Mat::from_fn(n, n, |i, j| {
                    if j >= i {
                        let k = j - i;
                        f64::exp(lambda) * h.powi(k as i32) / fact[k]
                    } else {
                        0.0
                    }
                });
                let err = max_rel_diff(&e, &exact);
                assert!(err < 1e-13, "h {h}, λ {lambda}: {err:e}");
            }
        }
    }

    /// A diagonalisable `X = S Λ S⁻¹` with a non-orthogonal S of condition ≈ 10:
    /// `e^X = S e^Λ S⁻¹` (eigenvalues 1, −2, 0.5, −7; 1e-12 relative).
    #[test]
    fn diagonalisable_matrix_matches_eigen_form() {
        let s = Mat::from_fn(4, 4, |i, j| {
            if i == j {
                2.0
            } else {
                0.3 * ((i + 2 * j) as f64).sin()
            }
        });
        let s_inv = s.partial_piv_lu().solve(Mat::<f64>::identity(4, 4));
        let lam = [1.0, -2.0, 0.5, -7.0];
        let diag = |f: &dyn Fn(f64) -> f64| {
            Mat::from_fn(4, 4, |i, j| if i == j { f(lam[i]) } else { 0.0 })
        };
        let x = &s * diag(&|l| l) * &s_inv;
        let exact = &s * diag(&f64::exp) * &s_inv;
        let err = max_rel_diff(&expm(&x).unwrap(), &exact);
        assert!(err < 1e-12, "{err:e}");
    }

    /// Non-finite input and non-square input are typed errors, not panics.
    #[test]
    fn bad_arguments_are_errors() {
        let mut x = Mat::<f64>::zeros(2, 2);
        x[(0, 1)] = f64::NAN;
        assert!(matches!(expm(&x), Err(AnalysisError::NonFinite(_))));
        assert!(matches!(
            expm(&Mat::<f64>::zeros(2, 3)),
            Err(AnalysisError::Dimension { .. })
        ));
    }
}
