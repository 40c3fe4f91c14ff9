//! Frequency sensitivities `∂f/∂ln p` of the paired modes.
//!
//! **Matrices.** `∂K/∂ln p`, `∂M/∂ln p`, `∂C/∂ln p` are the central differences of the matrices
//! assembled at `ln p ± h`. For a parameter the matrices are linear in (a stiffness, a mass, a
//! damper, a modal `ω²`) the central difference of a linear function is exact up to round-off,
//! whatever `h`; for the others (a modal frequency enters `K` as `ω²`, a shape entry enters
//! quadratically through the connection) the error is `O(h²)`: `h = 1e-4` leaves about 1e-8
//! relative. Parameters inside a Craig-Bampton-reduced beam are the exception: the reduction basis
//! is recomputed at each value and its fixed-interface modes carry arbitrary signs, so the
//! matrices at `p ± h` are in different coordinates; for them the paired *frequencies* at
//! `ln p ± h` are differenced instead (pairs tracked by MAC, error `O(h²)`).
//!
//! **Undamped target** (Fox & Kapoor 1968; Nelson 1976): with `φ` mass-normalised,
//! `∂λ/∂p = φᵀ (∂K/∂p − λ ∂M/∂p) φ`, and `f = √λ/2π` gives `∂f/∂p = (∂λ/∂p)/(8π² f)`. The
//! massless entries of `φ` (recovered by static condensation) make the full pencil's equation
//! `(K − λM) φ = 0` hold, so the formula applies to the uncondensed matrices.
//!
//! **Damped target.** The pole `s` and right eigenvector `ψ` of the quadratic pencil
//! `Q(s) = s²M + sC + K` (symmetric matrices, so `ψᵀ` is the left eigenvector, unconjugated):
//! differentiating `Q(s) ψ = 0` and multiplying by `ψᵀ`,
//! `∂s/∂p = −ψᵀ (s² ∂M/∂p + s ∂C/∂p + ∂K/∂p) ψ / ψᵀ (2sM + C) ψ` (Tisseur & Meerbergen, *The
//! Quadratic Eigenvalue Problem*, SIAM Rev. 43, 2001, §3). `ψ` from
//! [`crate::dynamics::complex_modes::complex_mode`]. Then `f_d = Im s/2π` and the peak
//! `f_p = √((Im s)² − (Re s)²)/2π`, `∂f_p = (Im s ∂Im s − Re s ∂Re s)/(4π² f_p)`.

use faer::Mat;
use num_complex::Complex64;

use super::CalibrationError;
use super::targets::TargetKind;
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::complex_modes::complex_mode;
use crate::dynamics::modes::Mode;

/// Log-parameter step of the central differences.
pub const LOG_STEP: f64 = 1e-4;

/// `∂K`, `∂M`, `∂C` with respect to one `ln p`.
pub struct MatrixDerivatives {
    /// `∂K/∂ln p`.
    pub stiffness: Mat<f64>,
    /// `∂M/∂ln p`.
    pub mass: Mat<f64>,
    /// `∂C/∂ln p`.
    pub damping: Mat<f64>,
}

/// Central differences of the matrices of `plus` (at `ln p + h`) and `minus` (at `ln p − h`).
pub fn matrix_derivatives(
    plus: &SecondOrderSystem,
    minus: &SecondOrderSystem,
    h: f64,
    n: usize,
) -> Result<MatrixDerivatives, CalibrationError> {
    for s in [plus, minus] {
        if s.mass.nrows() != n {
            return Err(CalibrationError::Model(format!(
                "a parameter step changes the model's size ({} → {} coordinates); free a \
                 parameter that does not change the reduction",
                n,
                s.mass.nrows()
            )));
        }
    }
    let d =
        |a: &Mat<f64>, b: &Mat<f64>| Mat::from_fn(n, n, |i, j| (a[(i, j)] - b[(i, j)]) / (2.0 * h));
    Ok(MatrixDerivatives {
        stiffness: d(&plus.stiffness, &minus.stiffness),
        mass: d(&plus.mass, &minus.mass),
        damping: d(&plus.damping, &minus.damping),
    })
}

/// `aᵀ M b` for real `a`, `b`.
fn bilinear(m: &Mat<f64>, a: &[f64], b: &[f64]) -> f64 {
    let mut s = 0.0;
    for (j, &bj) in b.iter().enumerate() {
        if bj == 0.0 {
            continue;
        }
        s += bj
            * a.iter()
                .enumerate()
                .map(|(i, &ai)| ai * m[(i, j)])
                .sum::<f64>();
    }
    s
}

/// `ψᵀ M ψ` (unconjugated) for complex `ψ`.
fn cbilinear(m: &Mat<f64>, psi: &[Complex64]) -> Complex64 {
    let mut s = Complex64::new(0.0, 0.0);
    for (j, &pj) in psi.iter().enumerate() {
        let mut t = Complex64::new(0.0, 0.0);
        for (i, &pi) in psi.iter().enumerate() {
            t += pi * m[(i, j)];
        }
        s += t * pj;
    }
    s
}

/// `∂λ/∂ln p = φᵀ(∂K − λ ∂M)φ` of a mass-normalised undamped mode, (rad/s)².
pub fn eigenvalue_derivative(mode: &Mode, d: &MatrixDerivatives) -> f64 {
    let phi = &mode.shape;
    let lam = mode.eigenvalue_rad2_s2;
    bilinear(&d.stiffness, phi, phi) - lam * bilinear(&d.mass, phi, phi)
}

/// `∂s/∂ln p` of the mode's paired pole (module docs), 1/s.
pub fn pole_derivative(
    sys: &SecondOrderSystem,
    mode: &Mode,
    d: &MatrixDerivatives,
) -> Result<Complex64, CalibrationError> {
    let s = mode.pole.ok_or_else(|| no_pole(mode))?;
    let psi = complex_mode(sys, s, &mode.shape)
        .map_err(|e| CalibrationError::Model(e.to_string()))?
        .shape;
    let num = s * s * cbilinear(&d.mass, &psi)
        + s * cbilinear(&d.damping, &psi)
        + cbilinear(&d.stiffness, &psi);
    let den = 2.0 * s * cbilinear(&sys.mass, &psi) + cbilinear(&sys.damping, &psi);
    if den.norm() == 0.0 {
        return Err(CalibrationError::Model(format!(
            "the pole at {:.4} Hz is defective (ψᵀ(2sM + C)ψ = 0): no derivative",
            s.norm() / (2.0 * std::f64::consts::PI)
        )));
    }
    Ok(-num / den)
}

fn no_pole(mode: &Mode) -> CalibrationError {
    CalibrationError::Model(format!(
        "the mode at {:.4} Hz ({}) has no oscillatory pole (overdamped): it cannot be matched as \
         a damped or peak frequency",
        mode.frequency_hz, mode.label
    ))
}

/// `∂f/∂ln p` of the frequency of `kind` of `mode`, Hz.
pub fn frequency_derivative(
    sys: &SecondOrderSystem,
    mode: &Mode,
    kind: TargetKind,
    d: &MatrixDerivatives,
) -> Result<f64, CalibrationError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    match kind {
        TargetKind::Undamped => {
            let f = mode.frequency_hz;
            Ok(eigenvalue_derivative(mode, d) / (2.0 * two_pi * two_pi * f))
        }
        TargetKind::Damped => Ok(pole_derivative(sys, mode, d)?.im / two_pi),
        TargetKind::Peak => {
            let s = mode.pole.ok_or_else(|| no_pole(mode))?;
            let ds = pole_derivative(sys, mode, d)?;
            let fp2 = s.im * s.im - s.re * s.re;
            if fp2 <= 0.0 {
                return Err(no_pole(mode));
            }
            Ok((s.im * ds.im - s.re * ds.re) / (two_pi * fp2.sqrt()))
        }
    }
}
