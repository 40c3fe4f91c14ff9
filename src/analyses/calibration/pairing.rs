//! Pairing targets with model modes, and tracking the pairs across iterations.
//!
//! MAC (Allemang & Brown 1982; Ewins, *Modal Testing*, 2nd ed., §8.4):
//! `MAC(a, b) = |aᵀb|² / ((aᵀa)(bᵀb))` on the vectors of nodal DOFs `[ux..rz]` of the listed nodes.
//!
//! First pairing, among the modes a target admits (its optional `symmetry` and `component`):
//! targets with a shape take the unused mode of largest MAC (largest MAC first); the others the
//! unused mode nearest in relative frequency (of the target's kind), nearest first. Later iterations track: each target takes the unused mode whose shape at every node has
//! the largest MAC with the mode it was paired with at the last accepted point, so a target
//! follows its mode through a crossing instead of jumping to whatever is nearest in frequency.

use super::targets::{COMPONENT_SHARE, ModeTarget, SymmetryKind, TargetKind};
use crate::dynamics::modes::Mode;

/// `|aᵀb|² / (aᵀa bᵀb)` (0 if either is zero).
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    if aa > 0.0 && bb > 0.0 {
        ab * ab / (aa * bb)
    } else {
        0.0
    }
}

/// The model frequency a target of `kind` is compared with: undamped `f`, damped `Im s/2π`, or
/// peak `√((Im s)² − (Re s)²)/2π`; `None` when the mode has no oscillatory pole (overdamped) or
/// its peak does not exist (ζ ≥ 1/√2).
pub fn model_frequency_hz(mode: &Mode, kind: TargetKind) -> Option<f64> {
    let two_pi = 2.0 * std::f64::consts::PI;
    match kind {
        TargetKind::Undamped => Some(mode.frequency_hz),
        TargetKind::Damped => mode.pole.map(|s| s.im / two_pi),
        TargetKind::Peak => mode
            .pole
            .map(|s| s.im * s.im - s.re * s.re)
            .filter(|d| *d > 0.0)
            .map(|d| d.sqrt() / two_pi),
    }
}

/// Whether `mode` may be paired with `target` (its `symmetry` and `component` restrictions).
pub fn admissible(target: &ModeTarget, mode: &Mode) -> bool {
    let symmetry_ok = match target.symmetry {
        None => true,
        Some(want) => mode.symmetric_share.is_some_and(|s| match want {
            SymmetryKind::Symmetric => s >= crate::dynamics::symmetry::LABEL_SHARE,
            SymmetryKind::Antisymmetric => s <= 1.0 - crate::dynamics::symmetry::LABEL_SHARE,
        }),
    };
    let component_ok = target.component.as_ref().is_none_or(|c| {
        let prefix = format!("{c}/");
        let share: f64 = mode
            .energy_fraction
            .iter()
            .filter(|(p, _)| p == c || p.starts_with(&prefix))
            .map(|(_, s)| s)
            .sum();
        share >= COMPONENT_SHARE
    });
    symmetry_ok && component_ok
}

/// The DOFs `[ux..rz]` a measured shape gives: those not zero at every one of its nodes. A
/// direction that is exactly 0 at every node was not measured (a test with tri-axial
/// accelerometers gives no rotations; a universal file with 3 values per node has none), so
/// it is left out of the MAC instead of counting the model's motion there against the target.
pub fn measured_dofs(target: &[(usize, [f64; 6])]) -> [bool; 6] {
    let mut dofs = [false; 6];
    for (_, v) in target {
        for (d, x) in v.iter().enumerate() {
            dofs[d] |= *x != 0.0;
        }
    }
    dofs
}

/// The target's measured shape and the mode's shape at the same nodes and measured DOFs
/// ([`measured_dofs`]); nodes the model does not have are skipped.
fn shape_vectors(target: &[(usize, [f64; 6])], mode: &Mode) -> (Vec<f64>, Vec<f64>) {
    let dofs = measured_dofs(target);
    let mut a = Vec::new();
    let mut b = Vec::new();
    for (k, v) in target {
        if let Some(m) = mode.node_shapes.get(*k) {
            for d in (0..6).filter(|&d| dofs[d]) {
                a.push(v[d]);
                b.push(m[d]);
            }
        }
    }
    (a, b)
}

/// A target's shape resolved to node indices.
pub type ResolvedShape = Vec<(usize, [f64; 6])>;

/// First pairing (module docs): `pairs[t]` is the index into `modes` of target `t`'s mode.
pub fn pair_initial(
    targets: &[ModeTarget],
    shapes: &[Option<ResolvedShape>],
    modes: &[Mode],
) -> Vec<Option<usize>> {
    let mut pairs: Vec<Option<usize>> = vec![None; targets.len()];
    let mut used = vec![false; modes.len()];
    let mut by_mac: Vec<(f64, usize, usize)> = Vec::new();
    let mut by_freq: Vec<(f64, usize, usize)> = Vec::new();
    for (t, target) in targets.iter().enumerate() {
        for (m, mode) in modes.iter().enumerate() {
            if !admissible(target, mode) {
                continue;
            }
            if let Some(Some(s)) = shapes.get(t) {
                let (a, b) = shape_vectors(s, mode);
                by_mac.push((-mac(&a, &b), t, m));
            } else if let Some(f) = model_frequency_hz(mode, target.kind) {
                by_freq.push(((f - target.frequency_hz).abs() / target.frequency_hz, t, m));
            }
        }
    }
    for list in [&mut by_mac, &mut by_freq] {
        list.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        for &(_, t, m) in list.iter() {
            if pairs[t].is_none() && !used[m] {
                pairs[t] = Some(m);
                used[m] = true;
            }
        }
    }
    pairs
}

/// The whole-model shape of a mode, for tracking: every node's six DOFs.
pub fn tracking_shape(mode: &Mode) -> Vec<f64> {
    mode.node_shapes.iter().flatten().copied().collect()
}

/// Tracked pairing: target `t` takes the unused mode of largest MAC with `reference[t]`; returns
/// the pairs and each pair's MAC with its reference.
pub fn pair_tracked(reference: &[Vec<f64>], modes: &[Mode]) -> (Vec<Option<usize>>, Vec<f64>) {
    let shapes: Vec<Vec<f64>> = modes.iter().map(tracking_shape).collect();
    let mut list: Vec<(f64, usize, usize)> = Vec::new();
    for (t, r) in reference.iter().enumerate() {
        for (m, s) in shapes.iter().enumerate() {
            list.push((mac(r, s), t, m));
        }
    }
    list.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut pairs = vec![None; reference.len()];
    let mut macs = vec![0.0; reference.len()];
    let mut used = vec![false; modes.len()];
    for (v, t, m) in list {
        if pairs[t].is_none() && !used[m] {
            pairs[t] = Some(m);
            macs[t] = v;
            used[m] = true;
        }
    }
    (pairs, macs)
}

/// MAC of a target's measured shape with a mode.
pub fn target_mac(shape: &ResolvedShape, mode: &Mode) -> f64 {
    let (a, b) = shape_vectors(shape, mode);
    mac(&a, &b)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn mac_is_one_for_parallel_and_zero_for_orthogonal_vectors() {
        assert!((mac(&[1.0, 2.0, 3.0], &[-2.0, -4.0, -6.0]) - 1.0).abs() < 1e-15);
        assert_eq!(mac(&[1.0, 0.0], &[0.0, 3.0]), 0.0);
        // 45°: cos² = 1/2
        assert!((mac(&[1.0, 0.0], &[1.0, 1.0]) - 0.5).abs() < 1e-15);
    }
}
