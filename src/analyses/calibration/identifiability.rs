//! Identifiability from the singular values of the scaled Jacobian `J_tj = ∂r_t/∂ln p_j`,
//! `r_t = w_t (f_t − f̂_t)/f̂_t` (dimensionless residuals against dimensionless log-parameters).
//! A direction `v` of parameter space with singular value `σ ≈ 0` changes no target to first
//! order: the targets do not determine the combination `Σ v_j ln p_j` (e.g. a uniform beam's
//! bending frequencies fix `EI/m′`, not `EI` and `m′` apart). Singular values below
//! [`UNDETERMINED`]` · σ_max` count as zero (a parameter with no effect gives exactly 0; the
//! central differences leave round-off near 1e-10); below [`POORLY`]` · σ_max` the combination is
//! determined only poorly (a 1 % frequency error moves it by more than 10).

use serde::Serialize;

/// Relative singular value below which a direction is undetermined.
pub const UNDETERMINED: f64 = 1e-6;
/// Relative singular value below which a direction is poorly determined.
pub const POORLY: f64 = 1e-3;
/// A parameter is named in a direction when its component there is at least this.
pub const NAMED_COMPONENT: f64 = 0.1;

/// What the targets determine.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Identifiability {
    /// Singular values of the scaled Jacobian, descending.
    pub singular_values: Vec<f64>,
    /// `σ_max/σ_min` (infinite when a singular value is 0).
    pub condition_number: f64,
    /// Parameters in a direction with `σ < UNDETERMINED σ_max` (or all, if `σ_max = 0`).
    pub undetermined: Vec<String>,
    /// Parameters in a direction with `σ < POORLY σ_max`, not already undetermined.
    pub poorly_determined: Vec<String>,
}

/// Identifiability of the parameters `names` from the Jacobian rows `jac[t][j]`.
pub fn identifiability(jac: &[Vec<f64>], names: &[String]) -> Identifiability {
    let np = names.len();
    let nt = jac.len();
    let a = faer::Mat::from_fn(nt, np, |t, j| jac[t].get(j).copied().unwrap_or(0.0));
    let Ok(svd) = a.thin_svd() else {
        return Identifiability {
            singular_values: Vec::new(),
            condition_number: f64::INFINITY,
            undetermined: names.to_vec(),
            poorly_determined: Vec::new(),
        };
    };
    let s = svd.S().column_vector();
    let v = svd.V();
    let k = s.nrows();
    let sv: Vec<f64> = (0..k).map(|i| s[i]).collect();
    let smax = sv.iter().fold(0.0f64, |m, &x| m.max(x));
    // thin SVD of an nt × np matrix with nt < np would leave np − nt directions out; the
    // targets check refuses that case, but count them as null directions to be safe.
    let mut undetermined: Vec<String> = Vec::new();
    let mut poorly: Vec<String> = Vec::new();
    let name_in = |dir: usize, out: &mut Vec<String>| {
        for j in 0..np {
            if v[(j, dir)].abs() >= NAMED_COMPONENT && !out.contains(&names[j]) {
                out.push(names[j].clone());
            }
        }
    };
    for (i, &x) in sv.iter().enumerate() {
        if smax == 0.0 || x < UNDETERMINED * smax {
            name_in(i, &mut undetermined);
        } else if x < POORLY * smax {
            name_in(i, &mut poorly);
        }
    }
    if k < np {
        undetermined = names.to_vec();
    }
    poorly.retain(|p| !undetermined.contains(p));
    let smin = if k < np {
        0.0
    } else {
        sv.iter().fold(f64::INFINITY, |m, &x| m.min(x))
    };
    Identifiability {
        singular_values: sv,
        condition_number: if smin > 0.0 {
            smax / smin
        } else {
            f64::INFINITY
        },
        undetermined,
        poorly_determined: poorly,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_column_of_zeros_and_a_product_are_named_undetermined() {
        let names: Vec<String> = ["a", "b", "c"].iter().map(|s| (*s).to_owned()).collect();
        // c has no effect; a and b act only through a − b (columns opposite)
        let jac = vec![
            vec![1.0, -1.0, 0.0],
            vec![2.0, -2.0, 0.0],
            vec![0.5, -0.5, 0.0],
        ];
        let id = identifiability(&jac, &names);
        assert_eq!(id.undetermined, names);
        let full = vec![
            vec![1.0, 0.0, 0.0],
            vec![0.0, 2.0, 0.0],
            vec![0.0, 0.0, 3.0],
        ];
        let id = identifiability(&full, &names);
        assert!(id.undetermined.is_empty() && id.poorly_determined.is_empty());
        assert!((id.condition_number - 3.0).abs() < 1e-12);
    }
}
