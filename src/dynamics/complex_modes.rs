//! Damped (complex) mode shapes of a [`SecondOrderSystem`] with non-proportional damping.
//!
//! A damped pole `λ` of `M ẍ + C ẋ + K x = 0` has a right eigenvector `ψ` of the quadratic pencil
//! `Q(λ) ψ = (λ² M + λ C + K) ψ = 0`; with non-proportional `C` (seat dampers on a lightly damped
//! airframe) `ψ` is complex: the parts move with different phases. Given the pole (from
//! [`super::modes::modal_analysis`]) and the undamped shape `φ` as a start vector, inverse iteration
//! on the pencil, `ψ ← Q(σ)⁻¹ Q′(σ) ψ` with `Q′(σ) = 2σ M + C` and `σ` the pole, converges to the
//! eigenvector of the eigenvalue nearest `σ` (two steps are ample when `σ` is the computed pole;
//! the residual is returned so callers can check). `ψ` is scaled so that its largest coordinate is
//! real and positive (the phase reference).
//!
//! Massless coordinates need no special care: `Q(σ)` is regular for `σ` off the spectrum.

use super::system::SecondOrderSystem;
use num_complex::Complex64;

/// A damped mode shape.
#[derive(Clone, Debug, PartialEq)]
pub struct ComplexMode {
    /// The pole used, 1/s.
    pub eigenvalue: Complex64,
    /// Shape in the system's coordinates (largest entry real, positive, unit).
    pub shape: Vec<Complex64>,
    /// `from_coords · shape` for each entry of `sys.nodes`.
    pub node_shapes: Vec<[Complex64; 6]>,
    /// `‖Q(λ) ψ‖ / (‖Q(λ)‖_F ‖ψ‖)`: 0 for an exact eigenvector.
    pub relative_residual: f64,
}

/// Why a complex mode could not be computed.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ComplexModeError {
    /// The start vector's length differs from the system's size.
    #[error("start vector has {got} entries, the system has {expected} coordinates")]
    Dimension { got: usize, expected: usize },
    /// `Q(σ)` is exactly singular or the iteration produced non-finite numbers.
    #[error("inverse iteration failed at pole {0}: singular or non-finite pencil")]
    Singular(Complex64),
}

/// Pole `λ = ω_n(−ζ + j√(1−ζ²))` from the pole natural frequency `|λ|/2π = ω_n/2π` (Hz) and the
/// damping ratio `ζ` (clamped to [0, 1]).
pub fn pole_from(frequency_hz: f64, damping_ratio: f64) -> Complex64 {
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    let z = damping_ratio.clamp(0.0, 1.0);
    Complex64::new(-z * w, w * (1.0 - z * z).sqrt())
}

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting (`a` row-major n×n).
fn solve(mut a: Vec<Complex64>, mut b: Vec<Complex64>, n: usize) -> Option<Vec<Complex64>> {
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i * n + k].norm().total_cmp(&a[j * n + k].norm()))?;
        if a[p * n + k].norm() == 0.0 {
            return None;
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            b.swap(k, p);
        }
        let piv = a[k * n + k];
        for i in k + 1..n {
            let f = a[i * n + k] / piv;
            if f == Complex64::new(0.0, 0.0) {
                continue;
            }
            for c in k..n {
                let akc = a[k * n + c];
                a[i * n + c] -= f * akc;
            }
            let bk = b[k];
            b[i] -= f * bk;
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for c in k + 1..n {
            s -= a[k * n + c] * b[c];
        }
        b[k] = s / a[k * n + k];
    }
    b.iter().all(|v| v.is_finite()).then_some(b)
}

/// The damped mode shape at `pole`, starting from `start` (e.g. the undamped shape).
#[allow(clippy::needless_range_loop)]
pub fn complex_mode(
    sys: &SecondOrderSystem,
    pole: Complex64,
    start: &[f64],
) -> Result<ComplexMode, ComplexModeError> {
    let n = sys.mass.nrows();
    if start.len() != n {
        return Err(ComplexModeError::Dimension {
            got: start.len(),
            expected: n,
        });
    }
    let q_at = |s: Complex64| -> Vec<Complex64> {
        let mut q = vec![Complex64::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in 0..n {
                q[i * n + j] =
                    s * s * sys.mass[(i, j)] + s * sys.damping[(i, j)] + sys.stiffness[(i, j)];
            }
        }
        q
    };
    // σ a hair off the pole keeps Q(σ) regular when the pole is exact to round-off.
    let sigma = pole * (1.0 + 1e-9);
    let q = q_at(sigma);
    let mut psi: Vec<Complex64> = start.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    for _ in 0..3 {
        let mut rhs = vec![Complex64::new(0.0, 0.0); n];
        for (i, r) in rhs.iter_mut().enumerate() {
            for j in 0..n {
                *r += (2.0 * sigma * sys.mass[(i, j)] + sys.damping[(i, j)]) * psi[j];
            }
        }
        // A start vector with no M/C content (all massless and undamped) still needs a push.
        if rhs.iter().all(|v| v.norm() == 0.0) {
            rhs = psi.clone();
        }
        psi = solve(q.clone(), rhs, n).ok_or(ComplexModeError::Singular(pole))?;
        let big = psi
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .ok_or(ComplexModeError::Singular(pole))?;
        if big.norm() == 0.0 {
            return Err(ComplexModeError::Singular(pole));
        }
        // Normalise: largest entry real, positive, unit.
        let f = big.conj() / big.norm() / big.norm();
        for v in &mut psi {
            *v *= f;
        }
    }
    let q = q_at(pole);
    let qn = q.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
    let pn = psi.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
    let mut rn = 0.0;
    for i in 0..n {
        let r: Complex64 = (0..n).map(|j| q[i * n + j] * psi[j]).sum();
        rn += r.norm_sqr();
    }
    let relative_residual = rn.sqrt() / (qn * pn).max(f64::MIN_POSITIVE);
    let node_shapes = sys
        .nodes
        .iter()
        .map(|nd| {
            let mut u = [Complex64::new(0.0, 0.0); 6];
            for (k, uk) in u.iter_mut().enumerate() {
                *uk = (0..n).map(|i| nd.from_coords[(k, i)] * psi[i]).sum();
            }
            u
        })
        .collect();
    Ok(ComplexMode {
        eigenvalue: pole,
        shape: psi,
        node_shapes,
        relative_residual,
    })
}

/// Operating deflection shape: the steady harmonic response `x` of
/// `(K − ω²M + jωC) x = Σ_k R_kᵀ l_k` to complex nodal loads `l_k = [Fx, Fy, Fz, Mx, My, Mz]`
/// (N, N m; amplitude and phase) at nodes `k` of `sys.nodes`, at `freq_hz` (> 0 for a free
/// vehicle: at 0 Hz its stiffness is singular), recovered at every node (m, rad).
#[allow(clippy::needless_range_loop)]
pub fn operating_shape(
    sys: &SecondOrderSystem,
    loads: &[(usize, [Complex64; 6])],
    freq_hz: f64,
) -> Result<Vec<[Complex64; 6]>, ComplexModeError> {
    let n = sys.mass.nrows();
    let w = 2.0 * std::f64::consts::PI * freq_hz;
    let mut a = vec![Complex64::new(0.0, 0.0); n * n];
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = Complex64::new(
                sys.stiffness[(i, j)] - w * w * sys.mass[(i, j)],
                w * sys.damping[(i, j)],
            );
        }
    }
    let mut f = vec![Complex64::new(0.0, 0.0); n];
    for &(k, l) in loads {
        let Some(nd) = sys.nodes.get(k) else {
            return Err(ComplexModeError::Dimension {
                got: k,
                expected: sys.nodes.len(),
            });
        };
        for i in 0..n {
            for (c, lc) in l.iter().enumerate() {
                f[i] += nd.from_coords[(c, i)] * lc;
            }
        }
    }
    let x = solve(a, f, n).ok_or(ComplexModeError::Singular(Complex64::new(0.0, w)))?;
    Ok(sys
        .nodes
        .iter()
        .map(|nd| {
            let mut u = [Complex64::new(0.0, 0.0); 6];
            for (c, uc) in u.iter_mut().enumerate() {
                *uc = (0..n).map(|i| nd.from_coords[(c, i)] * x[i]).sum();
            }
            u
        })
        .collect())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::dynamics::modes::{ModeOptions, modal_analysis};
    use crate::model::VehicleSpec;

    fn paper() -> SecondOrderSystem {
        let json = include_str!("../../assets/scenarios/paper-uam.json");
        let spec: VehicleSpec = serde_json::from_str(json).unwrap();
        crate::dynamics::assembly::assemble(&spec).unwrap().system
    }

    /// For every damped elastic mode of the paper vehicle, the shape satisfies the quadratic
    /// eigenproblem `(λ²M + λC + K)ψ = 0` at the state-space pole (an independent eigensolver:
    /// the modal analysis' Hessenberg/QR of A) to a relative residual below 1e-8.
    #[test]
    fn paper_damped_shapes_solve_the_quadratic_eigenproblem() {
        let sys = paper();
        let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
        let mut checked = 0;
        for m in ma.modes.iter().filter(|m| !m.rigid_body) {
            let Some(pole) = m.pole else {
                continue;
            };
            let cm = complex_mode(&sys, pole, &m.shape).unwrap();
            assert!(
                cm.relative_residual < 1e-8,
                "mode {} ({:.3} Hz): residual {:e}",
                m.index,
                m.frequency_hz,
                cm.relative_residual
            );
            assert_eq!(cm.node_shapes.len(), sys.nodes.len());
            checked += 1;
        }
        assert!(checked >= 15, "{checked} modes checked");
    }

    /// Pole pairing on the paper vehicle, by a second eigenvector computation: for every paired
    /// elastic mode, the quadratic eigenvector at its pole (inverse iteration on
    /// `λ²M + λC + K`, started from a vector of ones, not from the mode) has its largest
    /// mass-metric share `|φ_kᵀ M ψ|²` in that mode. The heavily damped seat mode (9.265 Hz) gets
    /// the pole an independent analysis of the exported A gave (|λ|/2π 10.855 Hz, ζ 0.547; 1e-3
    /// for the printed digits), not the viscera pole (12.39 Hz, ζ 0.677) it had before.
    #[test]
    fn paper_poles_are_paired_with_the_mode_their_eigenvector_holds() {
        let sys = paper();
        let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
        let n = sys.mass.nrows();
        let ones = vec![1.0; n];
        for m in ma.modes.iter().filter(|m| !m.rigid_body) {
            let Some(pole) = m.pole else { continue };
            let psi = complex_mode(&sys, pole, &ones).unwrap().shape;
            let share = |phi: &[f64]| -> f64 {
                let mut c = Complex64::new(0.0, 0.0);
                for (i, p) in phi.iter().enumerate() {
                    for (j, q) in psi.iter().enumerate() {
                        c += p * sys.mass[(i, j)] * q;
                    }
                }
                c.norm_sqr()
            };
            let best = ma
                .modes
                .iter()
                .max_by(|a, b| share(&a.shape).total_cmp(&share(&b.shape)))
                .unwrap();
            assert_eq!(
                best.index, m.index,
                "{} ({:.3} Hz)",
                m.label, m.frequency_hz
            );
        }
        let seat = ma
            .modes
            .iter()
            .find(|m| (m.frequency_hz - 9.265).abs() < 1e-3)
            .unwrap();
        assert_eq!(seat.label, "pilot (seat), symmetric");
        let (f, z) = (
            seat.pole_natural_frequency_hz.unwrap(),
            seat.damping_ratio.unwrap(),
        );
        assert!(
            (f - 10.855).abs() < 1e-3 && (z - 0.547).abs() < 1e-3,
            "{f} Hz, ζ {z}"
        );
    }

    /// Proportional damping `C = αM + βK` leaves the modes real: the damped shape is the
    /// undamped one up to scale (every entry in phase), checked on a 3-DOF chain.
    #[test]
    fn proportional_damping_gives_real_shapes() {
        use faer::Mat;
        let m = Mat::from_fn(3, 3, |i, j| if i == j { [2.0, 1.0, 1.5][i] } else { 0.0 });
        let k = Mat::from_fn(3, 3, |i, j| match (i, j) {
            (0, 0) => 3000.0,
            (1, 1) | (2, 2) => 2000.0,
            (0, 1) | (1, 0) | (1, 2) | (2, 1) => -1000.0,
            _ => 0.0,
        });
        let c = Mat::from_fn(3, 3, |i, j| 0.5 * m[(i, j)] + 2e-3 * k[(i, j)]);
        let sys = SecondOrderSystem {
            mass: m.clone(),
            damping: c,
            stiffness: k,
            coords: Vec::new(),
            mass_by_part: vec![("all".to_owned(), crate::dynamics::PartMass::full(m))],
            nodes: Vec::new(),
            base: None,
        };
        let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
        for md in &ma.modes {
            let cm = complex_mode(&sys, md.pole.unwrap(), &md.shape).unwrap();
            assert!(cm.relative_residual < 1e-10);
            let imax = (0..3)
                .max_by(|&i, &j| md.shape[i].abs().total_cmp(&md.shape[j].abs()))
                .unwrap();
            let ratio = cm.shape[imax] / md.shape[imax];
            for (psi, phi) in cm.shape.iter().zip(&md.shape) {
                assert!(psi.im.abs() < 1e-9, "{psi}");
                assert!((psi - ratio * phi).norm() < 1e-8, "{psi} vs {phi}");
            }
        }
    }

    /// The operating shape at 10 Hz under a unit fz at an engine equals the state-space
    /// frequency response (`frf_direct`, displacement outputs) at every translational DOF of the
    /// pilot's head and the right wing tip, to 1e-9 relative.
    #[test]
    fn operating_shape_matches_the_frequency_response() {
        use crate::dynamics::frf::frf_direct;
        use crate::dynamics::state_space::{Axis, Input, Output, Quantity};
        let sys = paper();
        let k = sys
            .nodes
            .iter()
            .position(|n| n.component == "wing_left" && n.node == "engine_outer")
            .unwrap();
        let mut load = [Complex64::new(0.0, 0.0); 6];
        load[2] = Complex64::new(1.0, 0.0);
        let ods = operating_shape(&sys, &[(k, load)], 10.0).unwrap();
        let input = Input::nodal("wing_left", "engine_outer", Axis::Z);
        for (comp, node) in [("pilot", "head"), ("wing_right", "engine_outer")] {
            let j = sys
                .nodes
                .iter()
                .position(|n| n.component == comp && n.node == node)
                .unwrap();
            for (c, axis) in [Axis::X, Axis::Y, Axis::Z].into_iter().enumerate() {
                let out = Output::new(comp, node, axis, Quantity::Displacement);
                let h = frf_direct(&sys, std::slice::from_ref(&input), &[out], &[10.0]).unwrap();
                let want = h.get(0, 0, 0);
                let got = ods[j][c];
                assert!(
                    (got - want).norm() <= 1e-9 * want.norm().max(1e-12),
                    "{comp}/{node} {axis:?}: {got} vs {want}"
                );
            }
        }
    }
}
