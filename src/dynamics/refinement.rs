//! Mixed-precision iterative refinement of `(K − ω²M + jωC) x = f`: the residual in
//! double-double arithmetic, the correction by the same LU factors (Wilkinson's method; Higham,
//! *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §12.1).
//!
//! With the residual `r = f − Z x` accurate to about `ε²`, each step multiplies the error by
//! about `ε cond(Z)`, so a few steps bring `x` to the exact solution of the stored `K`, `M`, `C`
//! (and `ω² = fl(ω·ω)`) rounded once, even where `cond(Z)` is `1e10` (a free vehicle at low
//! frequency: `cond ≈ λ_max/ω²`). It is the reference [`super::frf::frf_direct_refined`] gives
//! the faster methods: no state space, no eigenvectors, and accurate where the plain direct
//! solve is not.
//!
//! Double-double: a value `hi + lo` with `|lo| ≤ ulp(hi)/2`; products by `a·b = p + e`,
//! `e = fma(a, b, −p)` exactly, sums by Knuth's two-sum (Dekker 1971; Shewchuk 1997).

use faer::Mat;
use num_complex::Complex64;

/// `hi + lo`, the unevaluated sum of two doubles.
#[derive(Clone, Copy, Debug, Default)]
struct Dd {
    hi: f64,
    lo: f64,
}

/// `a + b = s + e` exactly (Knuth).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

impl Dd {
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let e = e + self.lo + o.lo;
        let (hi, lo) = two_sum(s, e);
        Dd { hi, lo }
    }
    /// `a · b` exactly as a double-double.
    fn prod(a: f64, b: f64) -> Dd {
        let p = a * b;
        Dd {
            hi: p,
            lo: a.mul_add(b, -p),
        }
    }
    fn scale(self, x: f64) -> Dd {
        let p = Dd::prod(self.hi, x);
        Dd {
            hi: p.hi,
            lo: p.lo + self.lo * x,
        }
        .add(Dd::default())
    }
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

/// `A x` with every product exact and the sums in double-double.
fn matvec(a: &Mat<f64>, x: &[f64]) -> Vec<Dd> {
    (0..a.nrows())
        .map(|i| {
            (0..a.ncols())
                .filter(|&j| a[(i, j)] != 0.0 && x[j] != 0.0)
                .fold(Dd::default(), |acc, j| acc.add(Dd::prod(a[(i, j)], x[j])))
        })
        .collect()
}

/// `f − (K − w2 M + j w C) x`, rounded to double once; `w2` is the `fl(ω·ω)` the LU's matrix used.
pub(crate) fn residual(
    [k, m, c]: [&Mat<f64>; 3],
    w: f64,
    w2: f64,
    x: &[Complex64],
    f: &[Complex64],
) -> Vec<Complex64> {
    let re: Vec<f64> = x.iter().map(|v| v.re).collect();
    let im: Vec<f64> = x.iter().map(|v| v.im).collect();
    let (kr, ki) = (matvec(k, &re), matvec(k, &im));
    let (mr, mi) = (matvec(m, &re), matvec(m, &im));
    let (cr, ci) = (matvec(c, &re), matvec(c, &im));
    (0..x.len())
        .map(|i| {
            // Re: f_re − (K x_re − w2 M x_re − w C x_im); Im: f_im − (K x_im − w2 M x_im + w C x_re).
            let zr = kr[i].add(mr[i].scale(-w2)).add(ci[i].scale(-w));
            let zi = ki[i].add(mi[i].scale(-w2)).add(cr[i].scale(w));
            let rr = Dd {
                hi: f[i].re,
                lo: 0.0,
            }
            .add(zr.neg());
            let ri = Dd {
                hi: f[i].im,
                lo: 0.0,
            }
            .add(zi.neg());
            Complex64::new(rr.hi + rr.lo, ri.hi + ri.lo)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The residual of an exactly representable solution is exactly zero, and the residual of
    /// `1 + 2⁻⁶⁰` (not a double) against `1` is the `2⁻⁶⁰` that double arithmetic loses.
    #[test]
    fn double_double_residuals_keep_what_doubles_lose() {
        let k = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { 3.0 } else { 1.0 });
        let z = Mat::<f64>::zeros(2, 2);
        let x = [Complex64::new(0.5, 0.0), Complex64::new(0.25, 0.0)];
        let f = [Complex64::new(1.75, 0.0), Complex64::new(1.25, 0.0)];
        let r = residual([&k, &z, &z], 0.0, 0.0, &x, &f);
        assert!(r.iter().all(|v| v.norm() == 0.0), "{r:?}");
        // (1 + 2⁻³⁰)(1 − 2⁻³⁰) = 1 − 2⁻⁶⁰, which rounds to 1 in doubles: the residual
        // against f = 1 is the 2⁻⁶⁰ a double product would lose.
        let k1 = Mat::<f64>::from_fn(1, 1, |_, _| 1.0 + 2f64.powi(-30));
        let z1 = Mat::<f64>::zeros(1, 1);
        let x = [Complex64::new(1.0 - 2f64.powi(-30), 0.0)];
        let r = residual([&k1, &z1, &z1], 0.0, 0.0, &x, &[Complex64::new(1.0, 0.0)]);
        assert_eq!(r[0].re, 2f64.powi(-60));
    }
}
