//! Coupled modes of a [`SecondOrderSystem`]: undamped frequencies and mass-normalised shapes,
//! rigid-body modes, damped poles paired with the modes by eigenvector, shapes at every physical
//! node, automatic labels from kinetic energy shares, and the mode-count quality figure.
//!
//! # Undamped problem
//!
//! Massless coordinates (set `0`: every coordinate with a zero row of `M`, damped or not) carry
//! no inertia, so for the undamped problem their equations `K_00 φ_0 + K_0m φ_m = 0` hold at every
//! frequency: static condensation `K̂ = K_mm − K_m0 K_00⁻¹ K_0m` is exact, and the massless entries
//! of each shape are recovered as `φ_0 = −K_00⁻¹ K_0m φ_m`. Then `K̂ φ = λ M_mm φ` is solved by
//! [`sym_generalized_eig_split`]: each decoupled block separately, by Cholesky `M = L Lᵀ` and the
//! symmetric eigensolver on `L⁻¹ K̂ L⁻ᵀ` (`φ = L⁻ᵀ y`, hence `φᵀ M φ = 1`). No QZ. A
//! backward-stable solver gives each eigenvalue an absolute error of order `n ε λ_max` of its
//! block (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.1.2), so a soft family solved
//! apart from an unrelated stiff one keeps its relative accuracy.
//!
//! # Rigid-body modes, mechanisms and elastic modes
//!
//! Only an eigenvalue within the round-off of zero, `|λ| ≤` [`ZERO_FLOOR`] `· λ_max(block)`, is a
//! zero mode: anything above it is resolved and reported as an elastic mode at its frequency,
//! however soft relative to the stiffest mode (a 4.8 Hz wing mode beside a 10⁵ Hz axial mode).
//! The model says how many rigid-body modes it has: the rigid motions of all nodes
//! ([`super::assembly::rigid_body_coordinates`]) that the coordinates reproduce and that strain
//! nothing (`rᵀ K r ≤ ZERO_FLOOR · λ_max · rᵀ M r`); a model on a prescribed base, clamped or
//! tied to ground has none, a free one six (fewer if its nodes cannot carry every rigid motion,
//! e.g. a vertical-only chain). A mode whose eigenvalue lies between the floor and
//! `rigid_tolerance · λ_max` and whose kinetic energy lies mostly in that rigid-body subspace is
//! a rigid-body mode computed less accurately and joins the zero modes. The zero-mode subspace
//! `Z` is then rotated by the singular vectors of `Zᵀ M R` (`R` the M-orthonormal rigid
//! motions): the directions with singular value `σ² ≥ 1/2` are [`ModeKind::RigidBody`], the rest
//! [`ModeKind::Mechanism`] (a part that moves without straining anything, or an elastic mode too
//! soft to be told from zero at this stiffness spread: below `√(ZERO_FLOOR λ_max)/2π`). Both are
//! reported at 0 Hz and neither is relabelled as the other. If there are more zero modes than the
//! rigid-body count (the caller's `expected_rigid_body_modes`, else the model's), a
//! [`ModeWarning::Mechanism`] lists every part with its share of the kinetic energy of the
//! zero-mode subspace, `trace(Φ₀ᵀ M_p Φ₀)`.
//!
//! **Labels.** `energy_fraction[p] = φᵀ M_p φ / φᵀ M φ` for each entry of `mass_by_part`. Shares
//! are summed per component (part name up to the first `/`); the label lists the components with a
//! share ≥ `label_threshold` (default 25 %) in descending order, joined by " + " (e.g.
//! "airframe + wing_left"), each with its dominant sub-part in brackets when that holds at least
//! half of the component's share ("pilot (pelvis)"); if none reaches the threshold, the largest
//! component; rigid-body modes are labelled "rigid body", mechanisms "mechanism: " and the label.
//! For a model with a plane of symmetry `y = 0`, an elastic mode's label ends in ", symmetric" or
//! ", antisymmetric" when its symmetric share is decisive ([`super::symmetry`]).
//!
//! # Damped poles and their pairing with the modes
//!
//! Eigenvalues `λ` and eigenvectors `z` of the structural block of `A` (the state space without
//! the base integrators, which are decoupled). An oscillatory pair `λ, λ̄` (Im λ > 0) is reported
//! once; real poles (overdamped motion, the relaxation of damped massless nodes, rigid-body zeros)
//! have `oscillatory = false`. For a pole, the pole natural frequency is `|λ|/2π`, the damped
//! frequency `Im λ/2π` and the damping ratio `ζ = −Re λ/|λ|` (Meirovitch, *Fundamentals of
//! Vibrations*, §4.7: `λ = −ζω_n ± jω_n√(1−ζ²)`).
//!
//! A pole is paired with the undamped mode that holds most of its displacement, in the mass
//! metric: with `ψ` the displacement part (`x_m`) of `z` and `Φ` the M-orthonormal undamped modes,
//! `ψ = Φ c`, `c = Φᵀ M ψ`, and the share of mode `k` is `|c_k|² / Σ_j |c_j|²` (its part of the
//! kinetic-energy norm `ψᴴ M ψ`; 1 for a real mode of a proportionally damped system). Pairs are
//! made greedily, largest share first, each pole and each elastic mode used once. An
//! oscillatory pole completes a mode; a mode paired with two real poles `σ₁, σ₂ < 0` is
//! overdamped: no damped frequency, `ω_n = √(σ₁σ₂)`, `ζ = −(σ₁ + σ₂)/(2ω_n) ≥ 1` (the two roots of
//! `s² + 2ζω_n s + ω_n²`). The share of the pairing is reported (`pole_share`), so a weak pairing
//! (strongly coupled, non-proportionally damped modes) is visible.

use super::linalg::bilinear;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use num_complex::Complex64;

use super::assembly::rigid_body_coordinates;
use super::linalg::{sym_eig, sym_generalized_eig_split};
use super::linalg_complex::{all_finite, select};
use super::state_space::{AnalysisError, coord_name, partition, state_model};
use super::system::SecondOrderSystem;

/// Relative round-off floor of a zero eigenvalue: `|λ| ≤ ZERO_FLOOR · λ_max(block)` cannot be
/// told from 0. A backward-stable symmetric eigensolver errs by about `p(n) ε λ_max` with `p(n)`
/// a low-degree polynomial; 1e-12 is 4500 ε, measured rigid-body eigenvalues of the assembled
/// models stay below 1e-14 `λ_max` (see the tests).
pub const ZERO_FLOOR: f64 = 1e-12;

/// Settings of the modal analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeOptions {
    /// Relative eigenvalue below which a mode lying in the model's rigid-body subspace is a
    /// rigid-body mode (computed less accurately than [`ZERO_FLOOR`]); a mode outside that
    /// subspace is only a zero mode below [`ZERO_FLOOR`].
    pub rigid_tolerance: f64,
    /// Minimum kinetic-energy share of a part to appear in a label.
    pub label_threshold: f64,
    /// Number of rigid-body modes the caller expects (6 free, 0 grounded); `None` = the number
    /// the model's rigid motions give (see the module docs).
    pub expected_rigid_body_modes: Option<usize>,
}

impl Default for ModeOptions {
    fn default() -> Self {
        Self {
            rigid_tolerance: 1e-9,
            label_threshold: 0.25,
            expected_rigid_body_modes: None,
        }
    }
}

/// What a mode is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeKind {
    /// A vibration mode: `λ` above the zero floor.
    Elastic,
    /// A zero mode in the model's rigid-body subspace.
    RigidBody,
    /// A zero mode the rigid-body motions do not explain: a mechanism, or an elastic mode too
    /// soft to be resolved at this stiffness spread.
    Mechanism,
}

/// One undamped coupled mode and its damped pole(s).
#[derive(Clone, Debug)]
pub struct Mode {
    /// 0-based, in ascending frequency.
    pub index: usize,
    /// Undamped natural frequency `√λ/2π`, Hz (0 for a zero mode).
    pub frequency_hz: f64,
    /// `ω²` as the eigensolver returned it, (rad/s)² (may be tiny negative for a zero mode).
    pub eigenvalue_rad2_s2: f64,
    /// Zero-frequency mode: `kind` is [`ModeKind::RigidBody`] or [`ModeKind::Mechanism`].
    pub rigid_body: bool,
    pub kind: ModeKind,
    /// Mass-normalised shape in the system's coordinates (massless entries recovered).
    pub shape: Vec<f64>,
    /// `from_coords · shape` for each entry of `sys.nodes`: `[ux, uy, uz, rx, ry, rz]`.
    pub node_shapes: Vec<[f64; 6]>,
    /// Share of kinetic energy per entry of `mass_by_part`, in that order.
    pub energy_fraction: Vec<(String, f64)>,
    pub label: String,
    /// Symmetric share about the plane `y = 0` when the model has it
    /// ([`super::symmetry`]); the label says "symmetric" / "antisymmetric" when it is decisive.
    pub symmetric_share: Option<f64>,
    /// Damping ratio of the paired pole(s): `−Re λ/|λ|`, or `−(σ₁+σ₂)/(2√(σ₁σ₂)) ≥ 1` when
    /// overdamped. `None` when no pole was paired: zero modes, or an elastic mode left with a
    /// single real pole (strong non-proportional damping: real poles of two modes re-paired).
    pub damping_ratio: Option<f64>,
    /// Damped frequency `Im λ/2π` of the paired oscillatory pole, Hz; `None` if overdamped.
    pub damped_frequency_hz: Option<f64>,
    /// Pole natural frequency `|λ|/2π` (or `√(σ₁σ₂)/2π` when overdamped), Hz.
    pub pole_natural_frequency_hz: Option<f64>,
    /// The paired oscillatory pole (Im > 0), 1/s.
    pub pole: Option<Complex64>,
    /// The two real poles `σ₁ ≤ σ₂ < 0` of an overdamped mode, 1/s.
    pub overdamped_poles: Option<[f64; 2]>,
    /// Share of this mode in the paired pole's displacement (the smaller of two when
    /// overdamped): 1 for an uncoupled mode, low when damping couples modes strongly.
    pub pole_share: Option<f64>,
}

impl Mode {
    /// Whether the paired poles are two real ones (ζ ≥ 1).
    pub fn overdamped(&self) -> bool {
        self.overdamped_poles.is_some()
    }
}

/// One pole of the state space (an oscillatory pair is reported once).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pole {
    /// The eigenvalue (Im ≥ 0), 1/s.
    pub eigenvalue: Complex64,
    /// `|λ| / 2π`, Hz (the pole natural frequency).
    pub frequency_hz: f64,
    /// `−Re λ / |λ|` (1 for a negative real pole, 0 for λ = 0).
    pub damping_ratio: f64,
    /// Complex pair (true) or real pole (false).
    pub oscillatory: bool,
}

/// Non-fatal findings.
#[derive(Clone, Debug, PartialEq)]
pub enum ModeWarning {
    /// More zero modes than rigid-body modes: a mechanism (unconnected or under-constrained
    /// part), or modes softer than the round-off floor `floor_hz`.
    Mechanism {
        zero_modes: usize,
        expected: usize,
        /// Every part with its share of the zero-mode kinetic energy, descending.
        parts: Vec<(String, f64)>,
        /// `√(ZERO_FLOOR λ_max)/2π`: an elastic mode below it cannot be told from zero, Hz.
        floor_hz: f64,
    },
}

/// Result of [`modal_analysis`].
#[derive(Clone, Debug)]
pub struct ModalAnalysis {
    pub modes: Vec<Mode>,
    pub poles: Vec<Pole>,
    /// Number of [`ModeKind::RigidBody`] modes.
    pub rigid_body_count: usize,
    /// Number of zero-frequency modes (rigid-body and mechanism).
    pub zero_mode_count: usize,
    pub warnings: Vec<ModeWarning>,
}

/// `φᵀ M φ`.
fn quad(m: &Mat<f64>, v: &[f64]) -> f64 {
    bilinear(m, v, v)
}

/// Label from energy shares (see the module docs): shares are first summed per component (the
/// part name up to its first `/`, so "wing_left" and "wing_left/engine_outer" count together);
/// components with a share ≥ `threshold` are listed in descending order (else the largest alone);
/// a listed component with sub-parts gets its dominant sub-part in brackets when that holds at
/// least half of the component's share, e.g. "pilot (pelvis)".
pub fn label_from_shares(shares: &[(String, f64)], threshold: f64) -> String {
    let component_of = |name: &str| name.split('/').next().unwrap_or(name).to_owned();
    let mut components: Vec<(String, f64)> = Vec::new();
    for (name, share) in shares {
        let c = component_of(name);
        match components.iter_mut().find(|(n, _)| *n == c) {
            Some(entry) => entry.1 += share,
            None => components.push((c, *share)),
        }
    }
    // Shares equal to 1e-3 (a symmetric pair of wings: 50/50 up to round-off) are ordered by name,
    // so that the label does not depend on the last bits of the eigenvector (native vs WASM).
    let key = |s: f64| (s * 1e3).round();
    components.sort_by(|a, b| key(b.1).total_cmp(&key(a.1)).then_with(|| a.0.cmp(&b.0)));
    let mut picked: Vec<&(String, f64)> =
        components.iter().filter(|(_, s)| *s >= threshold).collect();
    if picked.is_empty() {
        picked.extend(components.first());
    }
    picked
        .iter()
        .map(|(c, total)| {
            let prefix = format!("{c}/");
            let dominant = shares
                .iter()
                .filter(|(n, _)| n.starts_with(&prefix))
                .max_by(|a, b| key(a.1).total_cmp(&key(b.1)).then_with(|| b.0.cmp(&a.0)));
            match dominant {
                Some((n, s)) if *s >= 0.5 * total => format!("{c} ({})", &n[prefix.len()..]),
                _ => c.clone(),
            }
        })
        .collect::<Vec<_>>()
        .join(" + ")
}

/// The undamped eigenpairs before classification: `λ`, full shapes (massless entries
/// recovered), the round-off scale of each `λ` and the massive coordinates.
struct Eigenpairs {
    lambdas: Vec<f64>,
    block_scale: Vec<f64>,
    shapes: Vec<Vec<f64>>,
}

/// `K̂ φ = λ M_mm φ` after exact condensation of the massless coordinates.
fn undamped_eigenpairs(sys: &SecondOrderSystem) -> Result<Eigenpairs, AnalysisError> {
    let part = partition(sys)?;
    let n = sys.mass.nrows();
    let m_idx = &part.massive;
    let z_idx: Vec<usize> = part
        .damped_massless
        .iter()
        .chain(part.static_massless.iter())
        .copied()
        .collect();
    let nm = m_idx.len();
    let k_mm = select(&sys.stiffness, m_idx, m_idx);
    let (k_hat, s_mat) = if z_idx.is_empty() {
        (k_mm, Mat::<f64>::zeros(0, nm))
    } else {
        let k00 = select(&sys.stiffness, &z_idx, &z_idx);
        let mech = || AnalysisError::MasslessMechanism {
            coords: z_idx.iter().map(|&i| coord_name(sys, i)).collect(),
        };
        let llt = k00.llt(Side::Lower).map_err(|_| mech())?;
        let k0m = select(&sys.stiffness, &z_idx, m_idx);
        let s = llt.solve(&k0m);
        if !all_finite(&s) {
            return Err(mech());
        }
        (&k_mm - k0m.transpose() * &s, s)
    };
    let m_mm = select(&sys.mass, m_idx, m_idx);
    let k_hat = Mat::from_fn(nm, nm, |i, j| 0.5 * (k_hat[(i, j)] + k_hat[(j, i)]));
    let split = sym_generalized_eig_split(k_hat.as_ref(), m_mm.as_ref()).map_err(|e| match e {
        super::linalg::LinalgError::NotPositiveDefinite(_) => {
            AnalysisError::MassNotPositiveDefinite
        }
        super::linalg::LinalgError::NoConvergence => AnalysisError::NoConvergence,
        other => AnalysisError::NonFinite(other.to_string()),
    })?;
    let phi_m = &split.vectors;
    let shapes = (0..nm)
        .map(|k| {
            let mut shape = vec![0.0; n];
            for (i, &c) in m_idx.iter().enumerate() {
                shape[c] = phi_m[(i, k)];
            }
            for (i, &c) in z_idx.iter().enumerate() {
                let mut v = 0.0;
                for j in 0..nm {
                    v -= s_mat[(i, j)] * phi_m[(j, k)];
                }
                shape[c] = v;
            }
            shape
        })
        .collect();
    Ok(Eigenpairs {
        lambdas: split.values,
        block_scale: split.block_scale,
        shapes,
    })
}

/// The model's rigid-body motions in the system's coordinates, M-orthonormal: the rigid motions
/// of all nodes that the coordinates reproduce exactly (least-squares residual ≤ 1e-6 of the
/// motion) and that strain nothing (`rᵀ K r ≤ ZERO_FLOOR · λ_max · rᵀ M r`). Empty on a base
/// and for a system without nodes (then [`ModeOptions::expected_rigid_body_modes`], if given,
/// says how many zero modes are rigid-body modes).
pub fn rigid_body_subspace(
    sys: &SecondOrderSystem,
    lambda_max: f64,
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    let n = sys.mass.nrows();
    if sys.base.is_some() || sys.nodes.is_empty() || n == 0 {
        return Ok(Vec::new());
    }
    let count = sys.nodes.len() as f64;
    let centre = sys.nodes.iter().fold([0.0; 3], |mut c, nd| {
        for (ci, p) in c.iter_mut().zip(nd.position_m) {
            *ci += p / count;
        }
        c
    });
    let phi =
        rigid_body_coordinates(sys, centre).map_err(|e| AnalysisError::NonFinite(e.to_string()))?;
    let mut valid: Vec<Vec<f64>> = Vec::new();
    for c in 0..phi.ncols() {
        let r: Vec<f64> = (0..n).map(|i| phi[(i, c)]).collect();
        // the node motions it gives against the rigid motion asked for
        let (mut err, mut want) = (0.0f64, 0.0f64);
        for nd in &sys.nodes {
            let g = super::fe::rigid_transform(nd.position_m, centre);
            for (k, gk) in g.iter().enumerate() {
                if !nd.active[k] {
                    continue;
                }
                let got: f64 = (0..n).map(|j| nd.from_coords[(k, j)] * r[j]).sum();
                err = err.max((got - gk[c]).abs());
                want = want.max(gk[c].abs());
            }
        }
        let mm = quad(&sys.mass, &r);
        if want == 0.0 || err > 1e-6 * want || mm <= 0.0 {
            continue;
        }
        if quad(&sys.stiffness, &r) > ZERO_FLOOR * lambda_max * mm {
            continue;
        }
        valid.push(r);
    }
    // M-orthonormal basis of their span (eigenvectors of the Gram matrix above 1e-9 of its norm).
    let nv = valid.len();
    let gram = Mat::from_fn(nv, nv, |i, j| bilinear(&sys.mass, &valid[i], &valid[j]));
    let (g_lam, g_vec) = sym_eig(gram.as_ref()).map_err(|_| AnalysisError::NoConvergence)?;
    let g_max = g_lam.iter().fold(0.0f64, |a, &b| a.max(b));
    Ok((0..nv)
        .filter(|&a| g_lam[a] > 1e-9 * g_max)
        .map(|a| {
            let s = g_lam[a].sqrt();
            (0..n)
                .map(|i| (0..nv).map(|b| valid[b][i] * g_vec[(b, a)]).sum::<f64>() / s)
                .collect()
        })
        .collect())
}

/// Undamped modes (ascending), the number of zero-frequency modes (rigid-body and mechanism)
/// and warnings.
pub fn undamped_modes(
    sys: &SecondOrderSystem,
    opts: &ModeOptions,
) -> Result<(Vec<Mode>, usize, Vec<ModeWarning>), AnalysisError> {
    let (modes, _, warnings) = classified_modes(sys, opts)?;
    let zero = modes.iter().filter(|m| m.rigid_body).count();
    Ok((modes, zero, warnings))
}

/// Zero-mode classification (module docs): the modes with their kind, the rigid-body count,
/// warnings.
fn classified_modes(
    sys: &SecondOrderSystem,
    opts: &ModeOptions,
) -> Result<(Vec<Mode>, usize, Vec<ModeWarning>), AnalysisError> {
    let ep = undamped_eigenpairs(sys)?;
    let nm = ep.lambdas.len();
    let lam_max = ep.lambdas.iter().fold(0.0_f64, |m, l| m.max(l.abs()));
    let at_floor = |k: usize| ep.lambdas[k] <= ZERO_FLOOR * ep.block_scale[k];
    let near_zero =
        |k: usize| at_floor(k) || ep.lambdas[k] <= opts.rigid_tolerance * ep.block_scale[k];
    let candidates: Vec<usize> = (0..nm).filter(|&k| near_zero(k)).collect();
    let rigid = if candidates.is_empty() {
        Vec::new()
    } else {
        rigid_body_subspace(sys, lam_max)?
    };
    let rigid_share = |shape: &[f64]| -> f64 {
        rigid
            .iter()
            .map(|r| bilinear(&sys.mass, r, shape).powi(2))
            .sum::<f64>()
    };
    let zero: Vec<usize> = candidates
        .iter()
        .copied()
        .filter(|&k| at_floor(k) || rigid_share(&ep.shapes[k]) >= 0.5)
        .collect();
    // Rotate the zero subspace: W = Zᵀ M R, W Wᵀ = U Σ² Uᵀ, descending σ².
    let n0 = zero.len();
    let w = Mat::from_fn(n0, rigid.len(), |a, b| {
        bilinear(&sys.mass, &ep.shapes[zero[a]], &rigid[b])
    });
    let (s2, u) =
        sym_eig((&w * w.transpose()).as_ref()).map_err(|_| AnalysisError::NoConvergence)?;
    let n = sys.mass.nrows();
    let mut zero_modes: Vec<(f64, Vec<f64>, ModeKind)> = (0..n0)
        .rev()
        .map(|a| {
            let mut shape = vec![0.0; n];
            let mut lam = 0.0;
            for (b, &k) in zero.iter().enumerate() {
                let c = u[(b, a)];
                lam += c * c * ep.lambdas[k];
                for (x, y) in shape.iter_mut().zip(&ep.shapes[k]) {
                    *x += c * y;
                }
            }
            let kind = if s2[a] >= 0.5 {
                ModeKind::RigidBody
            } else {
                ModeKind::Mechanism
            };
            (lam, shape, kind)
        })
        .collect();
    // A model without node geometry cannot say which zero modes are rigid motions: then the
    // caller's expected count is taken as given (the zero modes are equivalent directions).
    if rigid.is_empty()
        && let Some(e) = opts.expected_rigid_body_modes
    {
        for z in zero_modes.iter_mut().take(e) {
            z.2 = ModeKind::RigidBody;
        }
    }
    zero_modes.sort_by_key(|z| z.2 != ModeKind::RigidBody);
    let mut ordered: Vec<(f64, Vec<f64>, ModeKind)> = zero_modes;
    ordered.extend(
        (0..nm)
            .filter(|k| !zero.contains(k))
            .map(|k| (ep.lambdas[k], ep.shapes[k].clone(), ModeKind::Elastic)),
    );
    let mirror = super::symmetry::mirror_pairs(&sys.nodes);
    let modes: Vec<Mode> = ordered
        .into_iter()
        .enumerate()
        .map(|(index, (lam, shape, kind))| {
            let mut m = build_mode(sys, opts, index, lam, shape, kind);
            label_symmetry(&mut m, mirror.as_deref());
            m
        })
        .collect();
    let rigid_count = modes
        .iter()
        .filter(|m| m.kind == ModeKind::RigidBody)
        .count();
    let expected = opts.expected_rigid_body_modes.unwrap_or(rigid.len());
    let mut warnings = Vec::new();
    if n0 > expected {
        let mut parts: Vec<(String, f64)> = sys
            .mass_by_part
            .iter()
            .map(|(name, mp)| {
                let s: f64 = modes
                    .iter()
                    .filter(|m| m.rigid_body)
                    .map(|m| mp.quad(&m.shape))
                    .sum();
                (name.clone(), s)
            })
            .collect();
        parts.sort_by(|a, b| b.1.total_cmp(&a.1));
        warnings.push(ModeWarning::Mechanism {
            zero_modes: n0,
            expected,
            parts,
            floor_hz: (ZERO_FLOOR * lam_max).sqrt() / (2.0 * std::f64::consts::PI),
        });
    }
    Ok((modes, rigid_count, warnings))
}

/// One undamped mode: node shapes, energy shares, label.
fn build_mode(
    sys: &SecondOrderSystem,
    opts: &ModeOptions,
    index: usize,
    lam: f64,
    shape: Vec<f64>,
    kind: ModeKind,
) -> Mode {
    let frequency_hz = match kind {
        ModeKind::Elastic => lam.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
        ModeKind::RigidBody | ModeKind::Mechanism => 0.0,
    };
    let node_shapes = sys.nodes.iter().map(|nd| nd.displacement(&shape)).collect();
    let total = quad(&sys.mass, &shape);
    let energy_fraction: Vec<(String, f64)> = sys
        .mass_by_part
        .iter()
        .map(|(name, mp)| {
            let e = if total > 0.0 {
                mp.quad(&shape) / total
            } else {
                0.0
            };
            (name.clone(), e)
        })
        .collect();
    let label = match kind {
        ModeKind::RigidBody => "rigid body".to_string(),
        ModeKind::Mechanism => format!(
            "mechanism: {}",
            label_from_shares(&energy_fraction, opts.label_threshold)
        ),
        ModeKind::Elastic => label_from_shares(&energy_fraction, opts.label_threshold),
    };
    Mode {
        index,
        frequency_hz,
        eigenvalue_rad2_s2: lam,
        rigid_body: kind != ModeKind::Elastic,
        kind,
        shape,
        node_shapes,
        energy_fraction,
        label,
        symmetric_share: None,
        damping_ratio: None,
        damped_frequency_hz: None,
        pole_natural_frequency_hz: None,
        pole: None,
        overdamped_poles: None,
        pole_share: None,
    }
}

/// Adds the symmetry about `y = 0` to an elastic mode of a model with that plane (label
/// "<parts>, symmetric" / ", antisymmetric"; mixed modes unlabelled, see [`super::symmetry`]).
fn label_symmetry(mode: &mut Mode, mirror: Option<&[(usize, usize)]>) {
    let Some(pairs) = mirror else { return };
    if mode.kind != ModeKind::Elastic {
        return;
    }
    mode.symmetric_share = super::symmetry::symmetric_share(pairs, &mode.node_shapes);
    if let Some(s) = mode.symmetric_share.and_then(super::symmetry::classify) {
        mode.label = format!("{}, {}", mode.label, s.name());
    }
}

/// Poles (one per oscillatory pair, Im > 0, and every real pole) with the displacement part
/// `x_m` of their eigenvectors, from the structural block of `A`.
fn poles_with_vectors(
    sys: &SecondOrderSystem,
) -> Result<(Vec<Pole>, Vec<Vec<Complex64>>), AnalysisError> {
    let model = state_model(sys, &[])?;
    let ns = model.layout.n_structural();
    let nm = model.layout.n_massive;
    if ns == 0 {
        return Ok((Vec::new(), Vec::new()));
    }
    let a = Mat::from_fn(ns, ns, |i, j| model.a[(i, j)]);
    let eig = a.eigen().map_err(|_| AnalysisError::NoConvergence)?;
    let s = eig.S();
    let u = eig.U();
    let scale = (0..ns).fold(0.0_f64, |m, i| m.max(s[i].norm()));
    let tol = 1e-12 * scale;
    let mut out: Vec<(Pole, Vec<Complex64>)> = Vec::new();
    for i in 0..ns {
        let l = s[i];
        if l.im < -tol {
            continue;
        }
        let oscillatory = l.im > tol;
        let (lam, r) = if oscillatory {
            (Complex64::new(l.re, l.im), l.norm())
        } else {
            (Complex64::new(l.re, 0.0), l.re.abs())
        };
        let psi: Vec<Complex64> = (0..nm)
            .map(|r| {
                let v = u[(r, i)];
                Complex64::new(v.re, v.im)
            })
            .collect();
        out.push((
            Pole {
                eigenvalue: lam,
                frequency_hz: r / (2.0 * std::f64::consts::PI),
                damping_ratio: if r > 0.0 { -lam.re / r } else { 0.0 },
                oscillatory,
            },
            psi,
        ));
    }
    out.sort_by(|a, b| a.0.frequency_hz.total_cmp(&b.0.frequency_hz));
    Ok(out.into_iter().unzip())
}

/// Poles of the structural state space (eigenvalues of `A` without the base integrators).
pub fn damped_poles(sys: &SecondOrderSystem) -> Result<Vec<Pole>, AnalysisError> {
    Ok(poles_with_vectors(sys)?.0)
}

/// `share[k][j]`: share of undamped mode `k` in the displacement of pole `j`,
/// `|φ_kᵀ M ψ_j|² / Σ_i |φ_iᵀ M ψ_j|²` (module docs).
fn pole_shares(
    sys: &SecondOrderSystem,
    modes: &[Mode],
    massive: &[usize],
    vectors: &[Vec<Complex64>],
) -> Vec<Vec<f64>> {
    let m_mm = select(&sys.mass, massive, massive);
    let nm = massive.len();
    let np = vectors.len();
    let psi = Mat::from_fn(nm, 2 * np, |i, j| {
        if j < np {
            vectors[j][i].re
        } else {
            vectors[j - np][i].im
        }
    });
    let phi = Mat::from_fn(nm, modes.len(), |i, k| modes[k].shape[massive[i]]);
    let c = phi.transpose() * (&m_mm * &psi);
    let mut share = vec![vec![0.0; np]; modes.len()];
    for j in 0..np {
        let total: f64 = (0..modes.len())
            .map(|k| c[(k, j)].powi(2) + c[(k, np + j)].powi(2))
            .sum();
        for (k, row) in share.iter_mut().enumerate() {
            let e = c[(k, j)].powi(2) + c[(k, np + j)].powi(2);
            row[j] = if total > 0.0 { e / total } else { 0.0 };
        }
    }
    share
}

/// Pairs poles with elastic modes by eigenvector share (module docs) and fills their damping.
fn pair_poles(modes: &mut [Mode], poles: &[Pole], share: &[Vec<f64>]) {
    let mut entries: Vec<(f64, usize, usize)> = Vec::new();
    for (k, row) in share.iter().enumerate() {
        if modes[k].kind != ModeKind::Elastic {
            continue;
        }
        for (j, &s) in row.iter().enumerate() {
            entries.push((s, k, j));
        }
    }
    // Largest share first; ties (exactly equal shares) by mode, then pole, for determinism.
    entries.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut pole_used = vec![false; poles.len()];
    let mut done = vec![false; modes.len()];
    let mut real: Vec<Vec<(usize, f64)>> = vec![Vec::new(); modes.len()];
    for (s, k, j) in entries {
        if done[k] || pole_used[j] {
            continue;
        }
        let p = &poles[j];
        if p.oscillatory {
            pole_used[j] = true;
            done[k] = true;
            let lam = p.eigenvalue;
            let m = &mut modes[k];
            m.pole = Some(lam);
            m.damping_ratio = Some(p.damping_ratio);
            m.pole_natural_frequency_hz = Some(p.frequency_hz);
            m.damped_frequency_hz = Some(lam.im / (2.0 * std::f64::consts::PI));
            m.pole_share = Some(s);
        } else if p.eigenvalue.re < 0.0 {
            pole_used[j] = true;
            real[k].push((j, s));
            if let [(j1, s1), (j2, s2)] = real[k][..] {
                done[k] = true;
                let (a, b) = (poles[j1].eigenvalue.re, poles[j2].eigenvalue.re);
                let wn = (a * b).sqrt();
                let m = &mut modes[k];
                m.overdamped_poles = Some([a.min(b), a.max(b)]);
                m.damping_ratio = Some(-(a + b) / (2.0 * wn));
                m.pole_natural_frequency_hz = Some(wn / (2.0 * std::f64::consts::PI));
                m.pole_share = Some(s1.min(s2));
            }
        }
    }
}

/// Undamped modes, damped poles, and the pairing between them (module docs).
pub fn modal_analysis(
    sys: &SecondOrderSystem,
    opts: &ModeOptions,
) -> Result<ModalAnalysis, AnalysisError> {
    let (mut modes, rigid_body_count, warnings) = classified_modes(sys, opts)?;
    let (poles, vectors) = poles_with_vectors(sys)?;
    let massive = partition(sys)?.massive;
    let share = pole_shares(sys, &modes, &massive, &vectors);
    pair_poles(&mut modes, &poles, &share);
    let zero_mode_count = modes.iter().filter(|m| m.rigid_body).count();
    Ok(ModalAnalysis {
        modes,
        poles,
        rigid_body_count,
        zero_mode_count,
        warnings,
    })
}

/// Error of one coupled frequency of a reduced model against a reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyError {
    /// Index among the elastic (non-rigid) modes, 0-based.
    pub elastic_index: usize,
    pub reduced_hz: f64,
    pub reference_hz: f64,
    /// `(reduced − reference) / reference` (≥ 0 for a Rayleigh-Ritz reduction).
    pub relative_error: f64,
}

/// Mode-count quality figure: relative error of the first `count` elastic coupled frequencies of
/// `reduced` (fewer kept modes) against `reference` (more kept modes). Returns as many entries as
/// both have, up to `count`.
pub fn frequency_convergence(
    reduced: &[Mode],
    reference: &[Mode],
    count: usize,
) -> Vec<FrequencyError> {
    let r: Vec<f64> = reduced
        .iter()
        .filter(|m| !m.rigid_body)
        .map(|m| m.frequency_hz)
        .collect();
    let f: Vec<f64> = reference
        .iter()
        .filter(|m| !m.rigid_body)
        .map(|m| m.frequency_hz)
        .collect();
    r.iter()
        .zip(f.iter())
        .take(count)
        .enumerate()
        .map(|(i, (&a, &b))| FrequencyError {
            elastic_index: i,
            reduced_hz: a,
            reference_hz: b,
            relative_error: if b > 0.0 { (a - b) / b } else { f64::NAN },
        })
        .collect()
}

/// Largest |relative error| of [`frequency_convergence`] (0 for an empty list).
pub fn max_relative_frequency_error(errors: &[FrequencyError]) -> f64 {
    errors
        .iter()
        .fold(0.0_f64, |m, e| m.max(e.relative_error.abs()))
}
