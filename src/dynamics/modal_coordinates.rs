//! The vehicle in undamped-modal coordinates: the same second-order system after an exact change
//! of coordinates, whose state space determines the frequency response far better than the one
//! in physical coordinates.
//!
//! # Why
//!
//! In physical coordinates the velocity rows of `A` carry `M⁻¹K`. A free vehicle of beam elements
//! has entries up to `ω_max²` there (4.5e11 s⁻² on the generated multicopter) while its
//! low-frequency response is set by `ω² ≈ 10 s⁻²` and the rigid-body null space. One rounding of
//! each entry of that `A` moves the response by 2.9e-7 of an output's largest value below 2 Hz,
//! whatever evaluates it (`docs/performance.md`, "Accuracy of each route").
//!
//! # The coordinates
//!
//! Let `m` be the massive coordinates and `z` the massless ones (damped or not). `S = K_zz⁻¹ K_zm`
//! is their static shape and `K̂ = K_mm − K_zmᵀ S`. `Φ` holds the undamped modes of
//! `K̂ φ = λ M_mm φ`, M-orthonormal, rigid-body modes included (the dense symmetric solver of
//! [`super::linalg::sym_generalized_eig_split`]). The new coordinates `ξ = [η, c]` are
//!
//! ```text
//! x_m = Φ η,    x_z = −S Φ η + c,    x = T ξ
//! ```
//!
//! so `c` is how far the massless coordinates are from their static position. The system becomes
//! `M̃ = Tᵀ M T`, `C̃ = Tᵀ C T`, `K̃ = Tᵀ K T`, loads `Tᵀ f` and node motions `from_coords · T`.
//! That is a congruence with an invertible `T`: the same system, so the same frequency response in
//! exact arithmetic (Géradin & Rixen, *Mechanical Vibrations*, 3rd ed., §2.6, the modal
//! transformation). `M̃` is the identity on `η` to rounding, and exactly zero on `c` (the
//! massless rows of `M` are zero). The partition of [`super::state_space`] therefore sees the same
//! massive, damped massless and static massless counts.
//!
//! `K̃` is formed with its products in double-double (exact products by `fma`, two-sum
//! accumulation), rounded once: the entries that should vanish (`Φᵀ K̂ Φ` off its diagonal, the
//! rigid-body rows) are differences of terms up to `λ_max`, which a double product would leave at
//! `ε λ_max`. `M̃` and `C̃` have no such cancellation and are plain products. Measured against the
//! refined direct solve by `examples/frf_accuracy`, per output below 2 Hz with the Hessenberg
//! path: 2.4e-11, 4.6e-11 and 1.2e-11 on the generated multicopter, lift+cruise and tiltrotor,
//! instead of 7.6e-7, 2.7e-7 and 2.5e-7 in physical coordinates.
//!
//! [`super::frf::FastFrf::for_system`] takes these coordinates where the physical state space has
//! no well-conditioned modal basis and they are closer to the refined direct solve (the
//! generated beam-built vehicles; on the large benchmark vehicle, whose airframe is already a
//! modal component, they are not: 3.9e-9 per output against 2.9e-11).
//!
//! Not applicable (`None`; the caller keeps the physical coordinates): a system on a prescribed
//! base (its couplings would need the same change), no massive coordinate, or an eigensolver that
//! fails. The new system has no [`SecondOrderSystem::mass_by_part`]: it serves responses, not the
//! labelling of modes.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

use super::linalg::sym_generalized_eig_split;
use super::linalg_complex::{all_finite, select};
use super::state_space::{AnalysisError, partition};
use super::system::{CoordLabel, SecondOrderSystem};

/// `a + b` exactly as `(s, e)` (Knuth's two-sum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// A double-double accumulator `hi + lo`.
#[derive(Clone, Copy, Default)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    /// Adds the exact product `a b` (`fma` gives its rounding error).
    fn add_prod(self, a: f64, b: f64) -> Self {
        let p = a * b;
        let p_err = a.mul_add(b, -p);
        let (s, e) = two_sum(self.hi, p);
        let (hi, lo) = two_sum(s, e + self.lo + p_err);
        Self { hi, lo }
    }
}

/// `Tᵀ K T` with both products accumulated in double-double and rounded once, symmetrised.
/// `K T` keeps its low parts for the second product.
fn project_accurately(k: &Mat<f64>, t: &Mat<f64>) -> Mat<f64> {
    let (n, m) = (k.nrows(), t.ncols());
    let (mut y_hi, mut y_lo) = (Mat::<f64>::zeros(n, m), Mat::<f64>::zeros(n, m));
    for j in 0..m {
        let nonzero: Vec<usize> = (0..n).filter(|&l| t[(l, j)] != 0.0).collect();
        for i in 0..n {
            let acc = nonzero
                .iter()
                .fold(Dd::default(), |acc, &l| acc.add_prod(k[(i, l)], t[(l, j)]));
            y_hi[(i, j)] = acc.hi;
            y_lo[(i, j)] = acc.lo;
        }
    }
    let mut z = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        let nonzero: Vec<usize> = (0..n).filter(|&l| t[(l, i)] != 0.0).collect();
        for j in i..m {
            let acc = nonzero.iter().fold(Dd::default(), |acc, &l| {
                acc.add_prod(t[(l, i)], y_hi[(l, j)])
                    .add_prod(t[(l, i)], y_lo[(l, j)])
            });
            z[(i, j)] = acc.hi + acc.lo;
            z[(j, i)] = z[(i, j)];
        }
    }
    z
}

/// `Tᵀ A T` in double, symmetrised.
fn project(a: &Mat<f64>, t: &Mat<f64>) -> Mat<f64> {
    let z = t.transpose() * (a * t);
    Mat::from_fn(z.nrows(), z.ncols(), |i, j| 0.5 * (z[(i, j)] + z[(j, i)]))
}

/// The transformation `T` of the module docs (`n × n`: `η` columns first, then one `c` column per
/// massless coordinate), or `None` where it does not apply.
fn modal_transformation(sys: &SecondOrderSystem) -> Result<Option<Mat<f64>>, AnalysisError> {
    let part = partition(sys)?;
    let m_idx = &part.massive;
    let z_idx: Vec<usize> = part
        .damped_massless
        .iter()
        .chain(part.static_massless.iter())
        .copied()
        .collect();
    let (n, nm) = (sys.mass.nrows(), m_idx.len());
    if sys.base.is_some() || nm == 0 {
        return Ok(None);
    }
    let k_mm = select(&sys.stiffness, m_idx, m_idx);
    let (k_hat, s) = if z_idx.is_empty() {
        (k_mm, Mat::<f64>::zeros(0, nm))
    } else {
        let k_zz = select(&sys.stiffness, &z_idx, &z_idx);
        let Ok(llt) = k_zz.llt(Side::Lower) else {
            return Ok(None);
        };
        let k_zm = select(&sys.stiffness, &z_idx, m_idx);
        let s = llt.solve(&k_zm);
        (&k_mm - k_zm.transpose() * &s, s)
    };
    let k_hat = Mat::from_fn(nm, nm, |i, j| 0.5 * (k_hat[(i, j)] + k_hat[(j, i)]));
    let m_mm = select(&sys.mass, m_idx, m_idx);
    let Ok(eig) = sym_generalized_eig_split(k_hat.as_ref(), m_mm.as_ref()) else {
        return Ok(None);
    };
    let phi = &eig.vectors;
    let shear = &s * phi;
    let mut t = Mat::<f64>::zeros(n, n);
    for k in 0..nm {
        for (i, &c) in m_idx.iter().enumerate() {
            t[(c, k)] = phi[(i, k)];
        }
        for (i, &c) in z_idx.iter().enumerate() {
            t[(c, k)] = -shear[(i, k)];
        }
    }
    for (i, &c) in z_idx.iter().enumerate() {
        t[(c, nm + i)] = 1.0;
    }
    Ok(all_finite(&t).then_some(t))
}

/// `sys` in the undamped-modal coordinates of the module docs, or `None` where they do not apply.
pub fn modal_coordinates(
    sys: &SecondOrderSystem,
) -> Result<Option<SecondOrderSystem>, AnalysisError> {
    let Some(t) = modal_transformation(sys)? else {
        return Ok(None);
    };
    let nm = partition(sys)?.massive.len();
    let coords = (0..t.ncols())
        .map(|k| CoordLabel {
            component: "vehicle".into(),
            description: if k < nm {
                format!("undamped mode {}", k + 1)
            } else {
                format!("massless deviation {}", k - nm + 1)
            },
        })
        .collect();
    let mut nodes = sys.nodes.clone();
    for node in &mut nodes {
        node.from_coords = &node.from_coords * &t;
    }
    let out = SecondOrderSystem {
        mass: project(&sys.mass, &t),
        damping: project(&sys.damping, &t),
        stiffness: project_accurately(&sys.stiffness, &t),
        coords,
        mass_by_part: Vec::new(),
        nodes,
        base: None,
    };
    let finite = all_finite(&out.mass) && all_finite(&out.damping) && all_finite(&out.stiffness);
    Ok(finite.then_some(out))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Fact: `Tᵀ K T` for `K = [[a, −a], [−a, a + 3]]`, `a = 1e16`, `T = [1, 1 + 1e-8]ᵀ` (both
    /// as stored doubles) is 5.000000067845058 (exact rational arithmetic on the stored numbers,
    /// rounded once; Python `fractions`). Plain double products give 5.000000029802322, 7.6e-9
    /// off: the cancellation of terms of size `a`. Double-double must be exact to 1e-15.
    #[test]
    fn the_accurate_projection_keeps_what_cancels() {
        let a = 1e16;
        let k = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => a,
            (1, 1) => a + 3.0,
            _ => -a,
        });
        let t = Mat::from_fn(2, 1, |i, _| if i == 0 { 1.0 } else { 1.000_000_01 });
        let got = project_accurately(&k, &t)[(0, 0)];
        let exact = 5.000_000_067_845_058;
        assert!((got - exact).abs() <= 1e-15 * exact, "{got} vs {exact}");
    }
}
