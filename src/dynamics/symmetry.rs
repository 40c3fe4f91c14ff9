//! Symmetric / antisymmetric modes of a vehicle with a plane of symmetry `y = 0` (the vehicle's
//! x–z plane).
//!
//! Reflection in `y = 0` maps a point `(x, y, z)` to `(x, −y, z)`, a displacement `u` to
//! `(u_x, −u_y, u_z)` and a rotation vector (a pseudo-vector) `θ` to `(−θ_x, θ_y, −θ_z)`; on the
//! six nodal DOFs `S = diag(1, −1, 1, −1, 1, −1)`. A mode is symmetric when every node's motion is
//! the reflection of its mirror node's, `u(p̄) = S u(p)`, antisymmetric when `u(p̄) = −S u(p)`.
//! Over the nodes that have a mirror node (a node on the plane is its own), each pair's motion
//! splits into `s = (u_a + S u_b)/2` and `d = (u_a − S u_b)/2`, and the symmetric share is
//! `Σ|s|² / (Σ|s|² + Σ|d|²)`. Nodes without a mirror (a single pilot seat off the plane) are left
//! out: their component breaks the symmetry slightly, and the share says how much.
//!
//! A model "has the plane" when at least half of its nodes have a mirror and at least one mirror
//! pair lies off the plane (a seat rig whose nodes all sit at `y = 0` is not labelled). A mode is
//! labelled symmetric when its share is ≥ [`LABEL_SHARE`], antisymmetric when ≤ 1 − that, and not
//! at all in between (a mixed mode of an asymmetric occupant layout).

use super::system::NodeRecovery;

/// Share above which a mode is called symmetric (below `1 − LABEL_SHARE`: antisymmetric).
pub const LABEL_SHARE: f64 = 0.9;

/// The reflection of the six nodal DOFs in `y = 0`.
const S: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];

/// Symmetry of a mode about `y = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symmetry {
    /// `u(p̄) = S u(p)`.
    Symmetric,
    /// `u(p̄) = −S u(p)`.
    Antisymmetric,
}

impl Symmetry {
    /// "symmetric" / "antisymmetric".
    pub fn name(self) -> &'static str {
        match self {
            Symmetry::Symmetric => "symmetric",
            Symmetry::Antisymmetric => "antisymmetric",
        }
    }
}

/// Mirror pairs `(a, b)` (`a ≤ b`, `a == b` on the plane) of the nodes, when the model has the
/// plane `y = 0` (module docs); `None` otherwise.
pub fn mirror_pairs(nodes: &[NodeRecovery]) -> Option<Vec<(usize, usize)>> {
    let size = nodes
        .iter()
        .flat_map(|n| n.position_m)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let tol = 1e-6 * (1.0 + size);
    let mut pairs = Vec::new();
    let mut paired = 0;
    for (a, na) in nodes.iter().enumerate() {
        let [x, y, z] = na.position_m;
        let mirror = nodes.iter().position(|nb| {
            let [xb, yb, zb] = nb.position_m;
            (xb - x).abs() <= tol && (yb + y).abs() <= tol && (zb - z).abs() <= tol
        });
        if let Some(b) = mirror {
            paired += 1;
            if a <= b {
                pairs.push((a, b));
            }
        }
    }
    let off_plane = pairs.iter().any(|(a, b)| a != b);
    (off_plane && 2 * paired >= nodes.len()).then_some(pairs)
}

/// Symmetric share of a mode's node shapes over the mirror pairs (module docs); `None` if the
/// paired nodes do not move.
pub fn symmetric_share(pairs: &[(usize, usize)], node_shapes: &[[f64; 6]]) -> Option<f64> {
    let (mut sym, mut anti) = (0.0, 0.0);
    for &(a, b) in pairs {
        let (Some(ua), Some(ub)) = (node_shapes.get(a), node_shapes.get(b)) else {
            continue;
        };
        let weight = if a == b { 1.0 } else { 2.0 };
        for k in 0..6 {
            let s = 0.5 * (ua[k] + S[k] * ub[k]);
            let d = 0.5 * (ua[k] - S[k] * ub[k]);
            sym += weight * s * s;
            anti += weight * d * d;
        }
    }
    (sym + anti > 0.0).then(|| sym / (sym + anti))
}

/// The label word of a share: symmetric, antisymmetric or none (mixed).
pub fn classify(share: f64) -> Option<Symmetry> {
    if share >= LABEL_SHARE {
        Some(Symmetry::Symmetric)
    } else if share <= 1.0 - LABEL_SHARE {
        Some(Symmetry::Antisymmetric)
    } else {
        None
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reflected_motions_are_symmetric_and_opposite_ones_antisymmetric() {
        // two nodes at y = ±1 and one on the plane
        let pairs = vec![(0, 1), (2, 2)];
        // vertical heave: both up, the plane node up
        let heave = [
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        ];
        assert_eq!(symmetric_share(&pairs, &heave), Some(1.0));
        // roll about x: left up, right down, rotation rx equal at both; the plane node rolls
        let roll = [
            [0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        ];
        assert_eq!(symmetric_share(&pairs, &roll), Some(0.0));
        // lateral translation y of everything is antisymmetric
        let sway = [[0.0, 1.0, 0.0, 0.0, 0.0, 0.0]; 3];
        assert_eq!(symmetric_share(&pairs, &sway), Some(0.0));
        assert_eq!(classify(0.95), Some(Symmetry::Symmetric));
        assert_eq!(classify(0.5), None);
    }
}
