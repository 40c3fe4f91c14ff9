//! Craig-Bampton reduction of a large sparse component (an imported FE model): the equations of
//! [`super::craig_bampton`] (Craig & Bampton, AIAA J. 6(7), 1968), evaluated without any dense
//! `n × n` matrix:
//!
//! - one sparse Cholesky factorisation `K_ii = L Lᵀ` (AMD ordering);
//! - constraint modes `Ψ = −K_ii⁻¹ K_ib` by `n_b` forward/back substitutions with that factor;
//! - fixed-interface modes `K_ii φ = λ M_ii φ` by block shift-invert Lanczos
//!   ([`super::lanczos`]) with the same factor (σ = 0), each with its residual;
//! - `T = [I 0; Ψ Φ]` (`n × (n_b + n_q)`, stored like the dense reduction's) and
//!   `K_r = Tᵀ K T`, `M_r = Tᵀ M T` from sparse-times-dense products.
//!
//! The result is a [`CbReduction`], the type the dense path returns, so assembly treats both
//! alike. A singular `K_ii` (the boundary leaves a mechanism or rigid-body motion free) is
//! detected twice: a non-positive Cholesky pivot, and — because round-off usually leaves a tiny
//! positive pivot instead — a lowest fixed-interface eigenvalue below `1e-12` of
//! `max|K_ii| / max|M_ii|`; either is reported with the interior DOF that moves most.

use faer::Mat;

use super::craig_bampton::{CbReduction, ModeSelection, ReductionReport};
use super::lanczos::{LanczosError, LanczosOptions, lowest_modes_factored};
use super::linalg;
use super::sparse::{SparseCholesky, SparseError, SparseMatrix};

/// Below this fraction of `max|K_ii| / max|M_ii|` a fixed-interface eigenvalue is a mechanism
/// (numerically zero): round-off in a singular `K_ii` leaves pivots of about `n ε max|K_ii|`.
pub const SINGULAR_EIGENVALUE_RATIO: f64 = 1e-12;

/// Sparse Craig-Bampton failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SparseCbError {
    /// Bad shapes or boundary lists.
    #[error("component '{component}': {reason}")]
    Invalid {
        /// Component.
        component: String,
        /// Why.
        reason: String,
    },
    /// `K_ii` is singular (not positive definite).
    #[error(
        "component '{component}': interior stiffness K_ii is singular ({detail}) at or near DOF {dof} (0-based row of K): the boundary does not restrain all rigid-body motion or a mechanism"
    )]
    SingularInterior {
        /// Component.
        component: String,
        /// Row of the full matrix (0-based) at which it showed.
        dof: usize,
        /// How it was detected.
        detail: String,
    },
    /// The partial eigensolver failed.
    #[error("component '{component}': fixed-interface modes: {source}")]
    Modes {
        /// Component.
        component: String,
        /// Cause.
        source: LanczosError,
    },
}

/// A sparse reduction: the [`CbReduction`] and what the eigensolver reports.
#[derive(Clone, Debug)]
pub struct SparseCb {
    /// The reduction, same form as the dense one.
    pub reduction: CbReduction,
    /// Eigenvalues λ = ω² of the kept fixed-interface modes, rad²/s².
    pub fixed_interface_lambda: Vec<f64>,
    /// True relative residual `‖K_ii φ − λ M_ii φ‖ / ‖K_ii φ‖` of each kept mode.
    pub mode_residuals: Vec<f64>,
    /// Krylov basis size used.
    pub lanczos_subspace: usize,
}

/// Reduce the sparse `(M, K)` with boundary DOFs `boundary` (0-based rows, in the order of
/// `x_b`), keeping the fixed-interface modes `selection` asks for.
pub fn sparse_craig_bampton(
    component: &str,
    m: &SparseMatrix,
    k: &SparseMatrix,
    boundary: &[usize],
    selection: &ModeSelection,
) -> Result<SparseCb, SparseCbError> {
    let n = k.nrows();
    let interior = partition(component, m, k, boundary)?;
    let kii = k.submatrix(&interior, &interior);
    let mii = m.submatrix(&interior, &interior);
    let factor = SparseCholesky::new(&kii).map_err(|e| match e {
        SparseError::NotPositiveDefinite { index } => SparseCbError::SingularInterior {
            component: component.to_string(),
            dof: interior.get(index).copied().unwrap_or(index),
            detail: "non-positive Cholesky pivot".into(),
        },
        other => SparseCbError::Invalid {
            component: component.to_string(),
            reason: other.to_string(),
        },
    })?;
    let psi = constraint_modes(k, &interior, boundary, &factor);
    let modes = fixed_interface_modes(component, &kii, &mii, &factor, &interior, selection)?;
    let (nb, nq) = (boundary.len(), modes.values.len());
    let mut t = Mat::<f64>::zeros(n, nb + nq);
    for (j, &b) in boundary.iter().enumerate() {
        t[(b, j)] = 1.0;
        for (r, &i) in interior.iter().enumerate() {
            t[(i, j)] = psi[(r, j)];
        }
    }
    for q in 0..nq {
        for (r, &i) in interior.iter().enumerate() {
            t[(i, nb + q)] = modes.vectors[(r, q)];
        }
    }
    let kt = k.mul_dense(t.as_ref());
    let mt = m.mul_dense(t.as_ref());
    let stiffness = linalg::symmetrize((t.transpose() * &kt).as_ref());
    let mass = linalg::symmetrize((t.transpose() * &mt).as_ref());
    let hz = |l: f64| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
    let freqs: Vec<f64> = modes.values.iter().map(|&l| hz(l)).collect();
    let report = ReductionReport {
        boundary_dofs: nb,
        kept_modes: nq,
        cutoff_hz: selection.cutoff_hz,
        highest_kept_hz: freqs.last().copied(),
        first_dropped_hz: modes.next_above.map(hz),
    };
    Ok(SparseCb {
        reduction: CbReduction {
            t,
            mass,
            stiffness,
            boundary: boundary.to_vec(),
            fixed_interface_hz: freqs,
            report,
        },
        fixed_interface_lambda: modes.values,
        mode_residuals: modes.residuals,
        lanczos_subspace: modes.subspace,
    })
}

/// Check shapes and the boundary list; the interior DOFs in ascending order.
fn partition(
    component: &str,
    m: &SparseMatrix,
    k: &SparseMatrix,
    boundary: &[usize],
) -> Result<Vec<usize>, SparseCbError> {
    let n = k.nrows();
    let inv = |reason: String| SparseCbError::Invalid {
        component: component.to_string(),
        reason,
    };
    if k.ncols() != n || m.nrows() != n || m.ncols() != n {
        return Err(inv(format!(
            "K is {}x{} and M is {}x{}: both must be square and of one size",
            k.nrows(),
            k.ncols(),
            m.nrows(),
            m.ncols()
        )));
    }
    let mut is_b = vec![false; n];
    for &b in boundary {
        match is_b.get_mut(b) {
            None => return Err(inv(format!("boundary DOF {b} out of range (n = {n})"))),
            Some(true) => return Err(inv(format!("boundary DOF {b} listed twice"))),
            Some(f) => *f = true,
        }
    }
    Ok((0..n).filter(|&i| !is_b[i]).collect())
}

/// `Ψ = −K_ii⁻¹ K_ib` (`n_i × n_b`, dense: `n_b` is small).
fn constraint_modes(
    k: &SparseMatrix,
    interior: &[usize],
    boundary: &[usize],
    factor: &SparseCholesky,
) -> Mat<f64> {
    let mut psi = -k.submatrix(interior, boundary).to_dense();
    factor.solve_in_place(psi.as_mut());
    psi
}

/// The kept fixed-interface modes (at least the first is computed, to detect a singular `K_ii`).
fn fixed_interface_modes(
    component: &str,
    kii: &SparseMatrix,
    mii: &SparseMatrix,
    factor: &SparseCholesky,
    interior: &[usize],
    selection: &ModeSelection,
) -> Result<super::lanczos::PartialEigen, SparseCbError> {
    let ni = kii.nrows();
    let modes_err = |source| SparseCbError::Modes {
        component: component.to_string(),
        source,
    };
    if let Some(c) = selection.cutoff_hz
        && !(c.is_finite() && c >= 0.0)
    {
        return Err(SparseCbError::Invalid {
            component: component.to_string(),
            reason: format!("cutoff_hz must be finite and ≥ 0, got {c}"),
        });
    }
    let guyan = selection.max_modes.is_none() && selection.cutoff_hz.is_none();
    let want = selection.max_modes.unwrap_or(ni).min(ni);
    let opts = LanczosOptions {
        // one more than kept: the first dropped frequency and the singularity check
        n_modes: match (guyan, selection.max_modes) {
            (true, _) => Some(1),
            (false, Some(_)) => Some((want + 1).min(ni)),
            (false, None) => None, // all below the cut-off
        },
        cutoff: selection
            .cutoff_hz
            .map(|f| (2.0 * std::f64::consts::PI * f).powi(2)),
        ..Default::default()
    };
    if ni == 0 {
        return lowest_modes_factored(kii, mii, factor, &opts).map_err(modes_err);
    }
    let mut modes = lowest_modes_factored(kii, mii, factor, &opts).map_err(modes_err)?;
    check_not_singular(component, kii, mii, &modes, interior)?;
    let keep = if guyan {
        0
    } else {
        want.min(modes.values.len())
    };
    if modes.values.len() > keep {
        modes.next_above = Some(modes.values[keep]);
        modes.values.truncate(keep);
        modes.residuals.truncate(keep);
        modes.vectors = modes.vectors.as_ref().subcols(0, keep).to_owned();
    }
    Ok(modes)
}

/// A numerically zero lowest fixed-interface eigenvalue is a singular `K_ii`.
fn check_not_singular(
    component: &str,
    kii: &SparseMatrix,
    mii: &SparseMatrix,
    modes: &super::lanczos::PartialEigen,
    interior: &[usize],
) -> Result<(), SparseCbError> {
    let Some(&l1) = modes.values.first() else {
        return Ok(());
    };
    let scale = kii.max_abs() / mii.max_abs().max(f64::MIN_POSITIVE);
    if l1 > SINGULAR_EIGENVALUE_RATIO * scale {
        return Ok(());
    }
    let v = modes.vectors.col(0);
    let r = (0..v.nrows())
        .max_by(|&a, &b| v[a].abs().total_cmp(&v[b].abs()))
        .unwrap_or(0);
    Err(SparseCbError::SingularInterior {
        component: component.to_string(),
        dof: interior.get(r).copied().unwrap_or(r),
        detail: format!(
            "lowest fixed-interface eigenvalue {l1:.3e} rad²/s² is below {SINGULAR_EIGENVALUE_RATIO:.0e} of max|K_ii|/max|M_ii| = {scale:.3e}; this DOF moves most in that mode"
        ),
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::dynamics::craig_bampton::craig_bampton;
    use crate::dynamics::lattice::LatticeSpec;

    fn boundary_grids(spec: &LatticeSpec, grids: &[[usize; 3]]) -> Vec<usize> {
        grids
            .iter()
            .flat_map(|g| {
                let node = spec.node(g[0], g[1], g[2]);
                (0..6).map(move |c| 6 * node + c)
            })
            .collect()
    }

    #[test]
    fn sparse_reduction_equals_the_dense_one_on_a_576_dof_lattice() {
        // Second method: the dense Craig-Bampton (dense Cholesky, full eigendecomposition) of the
        // same free-free 3×4×8 lattice with two corner boundary grids. Tolerance 1e-9 (the
        // issue's figure): eigenvalues of the reduced model, and K_r, M_r entry by entry
        // (relative to their largest entry) after aligning each mode's sign.
        let spec = LatticeSpec::tube_frame([3, 4, 8]);
        let l = spec.build().unwrap();
        let bd = boundary_grids(&spec, &[[0, 0, 0], [2, 3, 7]]);
        let sel = ModeSelection {
            max_modes: Some(15),
            cutoff_hz: None,
        };
        let s = sparse_craig_bampton("lattice", &l.mass, &l.stiffness, &bd, &sel).unwrap();
        let (md, kd) = (l.mass.to_dense(), l.stiffness.to_dense());
        let d = craig_bampton("lattice", md.as_ref(), kd.as_ref(), &bd, &sel).unwrap();
        let r = &s.reduction;
        assert_eq!(r.report.kept_modes, 15);
        // Third method for the fixed-interface modes: K_ii, M_ii assembled explicitly here and
        // solved densely in inverse form (accurate to ≈ n ε λ/λ₁ ≈ 1e-12 for these modes), 1e-9.
        // The dense reduction solves the same problem in M-Cholesky form, whose round-off is
        // n ε λ_max/λ (λ_max/λ₁ ≈ 1e9 on this lattice: ≈ 4e-6 on mode 0); it is held to that.
        let n = md.nrows();
        let interior: Vec<usize> = (0..n).filter(|i| !bd.contains(i)).collect();
        let (kii, mii) = (
            linalg::submatrix(kd.as_ref(), &interior, &interior),
            linalg::submatrix(md.as_ref(), &interior, &interior),
        );
        let (lref, _) = linalg::sym_generalized_eig_lowest(kii.as_ref(), mii.as_ref()).unwrap();
        let (lm, _) = linalg::sym_generalized_eig(kii.as_ref(), mii.as_ref()).unwrap();
        let lam_max = lm.last().copied().unwrap();
        let hz = |l: f64| l.sqrt() / (2.0 * std::f64::consts::PI);
        // distinct fixed-interface frequencies, so each mode is defined up to its sign
        for q in 0..15 {
            let (e, b) = (hz(lref[q]), r.fixed_interface_hz[q]);
            assert!(
                ((e - b) / e).abs() < 1e-9,
                "fixed-interface mode {q}: reference {e} vs sparse {b}"
            );
            let dense_bound = n as f64 * f64::EPSILON * lam_max / lref[q];
            let a = d.fixed_interface_hz[q];
            assert!(
                ((a - e) / e).abs() < dense_bound,
                "dense mode {q}: {a} vs {e} (bound {dense_bound:.1e})"
            );
            if q > 0 {
                assert!(lref[q] / lref[q - 1] > 1.0 + 1e-6);
            }
            assert!(s.mode_residuals[q] < 1e-8);
        }
        let sf = r.report.first_dropped_hz.unwrap();
        assert!(((hz(lref[15]) - sf) / sf).abs() < 1e-9);
        let nr = r.mass.nrows();
        let sign: Vec<f64> = (0..nr)
            .map(|c| {
                let dot: f64 = (0..r.t.nrows()).map(|i| r.t[(i, c)] * d.t[(i, c)]).sum();
                dot.signum()
            })
            .collect();
        for (a, b, what) in [(&r.stiffness, &d.stiffness, "K"), (&r.mass, &d.mass, "M")] {
            let scale = (0..nr)
                .flat_map(|i| (0..nr).map(move |j| (i, j)))
                .fold(0.0f64, |acc, (i, j)| acc.max(b[(i, j)].abs()));
            for i in 0..nr {
                for j in 0..nr {
                    let e = (sign[i] * sign[j] * a[(i, j)] - b[(i, j)]).abs() / scale;
                    assert!(e < 1e-9, "{what}_r[{i},{j}]: rel. diff. {e:.2e}");
                }
            }
        }
        let (ls, _) = linalg::sym_generalized_eig(r.stiffness.as_ref(), r.mass.as_ref()).unwrap();
        let (ld, _) = linalg::sym_generalized_eig(d.stiffness.as_ref(), d.mass.as_ref()).unwrap();
        // six rigid-body modes (λ ≈ 0 to round-off), then the elastic ones to 1e-9
        for i in 6..nr {
            assert!(((ls[i] - ld[i]) / ld[i]).abs() < 1e-9, "reduced mode {i}");
        }
    }

    #[test]
    fn a_boundary_that_leaves_a_mechanism_is_a_singular_interior_naming_a_dof() {
        // Fact: two masses on a spring, boundary at neither: K_ii (= K) has the rigid mode; one
        // spring to ground through DOF 0 only restrains translation of the chain, so removing it
        // (boundary = the ground-side node of a free-free 3-DOF chain restrains all) is regular.
        let k = SparseMatrix::from_triplets(
            3,
            3,
            &[
                (0, 0, 1.0),
                (0, 1, -1.0),
                (1, 0, -1.0),
                (1, 1, 1.0),
                (2, 2, 1.0),
            ],
        )
        .unwrap();
        let m =
            SparseMatrix::from_triplets(3, 3, &[(0, 0, 1.0), (1, 1, 1.0), (2, 2, 1.0)]).unwrap();
        let sel = ModeSelection {
            max_modes: Some(1),
            cutoff_hz: None,
        };
        // boundary DOF 2 (uncoupled): DOFs 0–1 are free-floating
        let e = sparse_craig_bampton("c", &m, &k, &[2], &sel).unwrap_err();
        match e {
            SparseCbError::SingularInterior { dof, .. } => assert!(dof == 0 || dof == 1),
            other => panic!("expected SingularInterior, got {other}"),
        }
        // boundary DOF 0: the interior is regular
        assert!(sparse_craig_bampton("c", &m, &k, &[0], &sel).is_ok());
    }
}
