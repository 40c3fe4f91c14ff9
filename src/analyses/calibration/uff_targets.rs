//! Target modes from a universal file: the dataset-55 normal modes of a modal test (or of
//! another program's FE model), with a node map naming which scenario node each file node is.
//!
//! Each dataset 55 of analysis type 2 (normal mode, [`crate::import::uff`]) becomes one
//! [`ModeTarget`]:
//!
//! - **Frequency and its kind.** Record 8 of a normal mode holds the natural frequency `f_n`
//!   and the modal viscous damping ratio `ζ` (SDRC I-DEAS, "Universal File Datasets Summary",
//!   dataset 55, analysis type 2). A modal-test curve fit identifies a pole
//!   `s = −ζω_n + iω_n√(1 − ζ²)` and writes its `f_n = |s|/2π` and `ζ` there. So:
//!   - `ζ > 0`: the record holds a pole; the target is its damped frequency
//!     `f_d = f_n √(1 − ζ²) = Im s/2π`, kind `damped`, compared with the model's pole directly
//!     (`|s|` of a non-proportionally damped model is neither its undamped frequency nor `Im s`,
//!     so comparing `f_n` with the model's `√λ/2π` would assume proportional damping).
//!   - `ζ = 0` (an undamped FE export, or hysteretic damping only): the frequency is undamped,
//!     kind `undamped`. For hysteretic damping `η` the receptance
//!     `1/(k − ω²m + iηk)` has its largest magnitude exactly at `ω_n` (Ewins, *Modal Testing*,
//!     2nd ed., §2.2), so `f_n` is the frequency a test would see.
//! - **Shape.** Record 10 per node, mapped through the node map to `"<component>/<node>"`:
//!   3 values per node give translations only (rotations 0, so they are left out of the MAC,
//!   [`super::pairing::measured_dofs`]), 6 give all. Units: a dataset 164 with a length
//!   factor `L ≠ 1` (file units per metre) divides the translations by `L`; rotations (rad)
//!   are unchanged. The MAC is scale-free, but mixed translations and rotations are not.
//! - **Label:** `UFF mode <record 7 mode number>`.
//!
//! Refused, with the file, line and field ([`ImportError`]): no dataset 55 normal mode; a node of
//! a mode that the map does not name; a mapped file node that no mode holds; a map naming one
//! node twice; a frequency ≤ 0; a damping ratio outside `[0, 1)`. NaN and infinities are refused
//! by the reader itself.

use std::collections::BTreeMap;

use super::targets::{ModeTarget, TargetKind};
use crate::import::ImportError;
use crate::import::uff::{Mode, Uff};

/// One node-map entry: scenario node `"<component>/<node>"` is file node `label`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeMapEntry {
    /// Scenario node, `"<component>/<node>"`.
    pub node: String,
    /// Node label in the universal file.
    pub label: u64,
}

/// Parses `"<component>/<node>=<label>"` (the CLI's `--node` and the app's node-map entry).
pub fn parse_node_map_entry(text: &str) -> Result<NodeMapEntry, String> {
    let Some((node, label)) = text.rsplit_once('=') else {
        return Err(format!(
            "'{text}': expected <component>/<node>=<file node label>, e.g. pilot/seat=12"
        ));
    };
    let node = node.trim();
    if !node.contains('/') {
        return Err(format!(
            "'{node}': a scenario node is named '<component>/<node>', e.g. pilot/seat"
        ));
    }
    let label = label.trim().parse::<u64>().map_err(|_| {
        format!(
            "'{}': a file node label is a non-negative integer",
            label.trim()
        )
    })?;
    Ok(NodeMapEntry {
        node: node.to_owned(),
        label,
    })
}

fn err(uff: &Uff, line: usize, field: impl Into<String>, reason: impl Into<String>) -> ImportError {
    ImportError::new(&uff.file, line, field, reason)
}

/// The file node → scenario node map, refusing a file node or scenario node given twice.
fn label_map<'a>(
    uff: &Uff,
    map: &'a [NodeMapEntry],
) -> Result<BTreeMap<u64, &'a str>, ImportError> {
    let mut by_label: BTreeMap<u64, &str> = BTreeMap::new();
    for (i, e) in map.iter().enumerate() {
        if let Some(prev) = by_label.insert(e.label, &e.node) {
            return Err(err(
                uff,
                0,
                format!("node map entry {} ({}={})", i + 1, e.node, e.label),
                format!("file node {} is already mapped to {prev}", e.label),
            ));
        }
        if map[..i].iter().any(|p| p.node == e.node) {
            return Err(err(
                uff,
                0,
                format!("node map entry {} ({}={})", i + 1, e.node, e.label),
                format!("scenario node {} is mapped twice", e.node),
            ));
        }
    }
    Ok(by_label)
}

/// The frequency and kind of a mode (module docs).
fn frequency(uff: &Uff, m: &Mode) -> Result<(f64, TargetKind), ImportError> {
    let field = |what: &str| format!("dataset 55 mode {} record 8 ({what})", m.mode);
    if m.freq_hz <= 0.0 {
        return Err(err(
            uff,
            m.line,
            field("frequency"),
            format!(
                "{} Hz: a target frequency must be > 0 (a rigid-body mode is not a target)",
                m.freq_hz
            ),
        ));
    }
    let zeta = m.damping_viscous;
    if !(0.0..1.0).contains(&zeta) {
        return Err(err(
            uff,
            m.line,
            field("viscous damping ratio"),
            format!("{zeta}: expected 0 <= zeta < 1 (an oscillatory pole)"),
        ));
    }
    Ok(if zeta > 0.0 {
        (m.freq_hz * (1.0 - zeta * zeta).sqrt(), TargetKind::Damped)
    } else {
        (m.freq_hz, TargetKind::Undamped)
    })
}

/// The target modes of a universal file's dataset-55 normal modes (module docs), in file order.
pub fn targets_from_uff(uff: &Uff, map: &[NodeMapEntry]) -> Result<Vec<ModeTarget>, ImportError> {
    if uff.modes.is_empty() {
        let skipped: Vec<String> = uff
            .skipped
            .iter()
            .map(|(k, n)| format!("{n} x dataset {k}"))
            .collect();
        return Err(err(
            uff,
            0,
            "dataset 55",
            format!(
                "no normal mode (dataset 55, analysis type 2) in the file{}",
                if skipped.is_empty() {
                    String::new()
                } else {
                    format!(" (skipped: {})", skipped.join(", "))
                }
            ),
        ));
    }
    let by_label = label_map(uff, map)?;
    let length_factor = uff.units.as_ref().map_or(1.0, |u| u.factors[0]);
    if !(length_factor.is_finite() && length_factor > 0.0) {
        let line = uff.units.as_ref().map_or(0, |u| u.line);
        return Err(err(
            uff,
            line,
            "dataset 164 record 2 (length factor)",
            format!("{length_factor}: must be > 0"),
        ));
    }
    let mut used = vec![false; map.len()];
    let mut out = Vec::with_capacity(uff.modes.len());
    for m in &uff.modes {
        let (frequency_hz, kind) = frequency(uff, m)?;
        let mut shape = BTreeMap::new();
        for (label, (v, line)) in &m.shape {
            let Some(node) = by_label.get(label) else {
                return Err(err(
                    uff,
                    *line,
                    format!("dataset 55 mode {} node {label}", m.mode),
                    format!(
                        "file node {label} is not mapped to a scenario node (map it: \
                         <component>/<node>={label})"
                    ),
                ));
            };
            if let Some(k) = map.iter().position(|e| e.label == *label) {
                used[k] = true;
            }
            let mut u = *v;
            for x in &mut u[..3] {
                *x /= length_factor;
            }
            shape.insert((*node).to_owned(), u);
        }
        out.push(ModeTarget {
            frequency_hz,
            kind,
            label: Some(format!("UFF mode {}", m.mode)),
            shape: Some(shape),
            weight: None,
            symmetry: None,
            component: None,
        });
    }
    if let Some(k) = used.iter().position(|u| !u) {
        let e = &map[k];
        return Err(err(
            uff,
            0,
            format!("node map entry {} ({}={})", k + 1, e.node, e.label),
            format!("file node {} is in no dataset 55 mode of the file", e.label),
        ));
    }
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::import::uff::read_uff_str;

    fn unv(freq: &str, zeta: &str, nodes: &[(u64, [f64; 3])]) -> String {
        let mut s = String::from(
            "    -1\n    55\nmode\nNONE\nNONE\nNONE\nNONE\n         1         2         3         \
             8         2         3\n         2         4         1         1\n",
        );
        s.push_str(&format!("{freq:>13}  1.00000E+00{zeta:>13}  0.00000E+00\n"));
        for (n, v) in nodes {
            s.push_str(&format!("{n:>10}\n"));
            s.push_str(&format!("{:13.5E}{:13.5E}{:13.5E}\n", v[0], v[1], v[2]));
        }
        s.push_str("    -1\n");
        s
    }

    fn map(entries: &[(&str, u64)]) -> Vec<NodeMapEntry> {
        entries
            .iter()
            .map(|(n, l)| NodeMapEntry {
                node: (*n).to_owned(),
                label: *l,
            })
            .collect()
    }

    /// ζ = 0 gives an undamped target with the file's frequency; ζ = 0.6 a damped one at
    /// f_n √(1 − ζ²) = 0.8 f_n exactly; the shape keeps translations (rotations 0).
    #[test]
    fn frequency_kind_follows_the_damping_ratio() {
        let nodes = [(7, [0.0, 0.0, 1.0]), (9, [0.0, 0.5, -0.25])];
        let m = map(&[("pilot/seat", 7), ("pilot/head", 9)]);
        let u = read_uff_str("a.unv", &unv("2.50000E+00", "0.00000E+00", &nodes)).unwrap();
        let t = targets_from_uff(&u, &m).unwrap();
        assert_eq!((t[0].frequency_hz, t[0].kind), (2.5, TargetKind::Undamped));
        let shape = t[0].shape.as_ref().unwrap();
        assert_eq!(shape["pilot/head"], [0.0, 0.5, -0.25, 0.0, 0.0, 0.0]);
        let d = read_uff_str("b.unv", &unv("1.00000E+01", "6.00000E-01", &nodes)).unwrap();
        let t = targets_from_uff(&d, &m).unwrap();
        assert_eq!(t[0].kind, TargetKind::Damped);
        assert!((t[0].frequency_hz - 8.0).abs() < 1e-14);
    }

    /// An unmapped node names its line; a mapped node no mode holds, a map naming a node twice,
    /// a file without dataset 55 and a damping ratio ≥ 1 are refused with the field.
    #[test]
    fn bad_files_and_maps_are_refused_with_line_and_field() {
        let nodes = [(7, [0.0, 0.0, 1.0]), (9, [0.0, 0.5, -0.25])];
        let text = unv("2.50000E+00", "0.00000E+00", &nodes);
        let u = read_uff_str("a.unv", &text).unwrap();
        let e = targets_from_uff(&u, &map(&[("pilot/seat", 7)])).unwrap_err();
        assert_eq!(e.line, 14, "{e}");
        assert!(
            e.field.contains("node 9") && e.reason.contains("not mapped"),
            "{e}"
        );
        let e = targets_from_uff(
            &u,
            &map(&[("pilot/seat", 7), ("pilot/head", 9), ("pilot/pelvis", 3)]),
        )
        .unwrap_err();
        assert!(e.reason.contains("no dataset 55 mode"), "{e}");
        let e = targets_from_uff(&u, &map(&[("pilot/seat", 7), ("pilot/seat", 9)])).unwrap_err();
        assert!(e.reason.contains("mapped twice"), "{e}");
        let e = targets_from_uff(&u, &map(&[("pilot/seat", 7), ("pilot/head", 7)])).unwrap_err();
        assert!(e.reason.contains("already mapped"), "{e}");
        let none = read_uff_str("c.unv", "    -1\n  2412\n    -1\n").unwrap();
        let e = targets_from_uff(&none, &[]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("c.unv: dataset 55: no normal mode"),
            "{e}"
        );
        let d = read_uff_str("d.unv", &unv("2.50000E+00", "1.00000E+00", &nodes)).unwrap();
        let e = targets_from_uff(&d, &map(&[("pilot/seat", 7), ("pilot/head", 9)])).unwrap_err();
        // Record 8 (frequency and damping ratio) is line 10 of this file.
        assert!(
            e.to_string()
                .starts_with("d.unv:10: dataset 55 mode 1 record 8 (viscous damping ratio)"),
            "{e}"
        );
        assert!(parse_node_map_entry("pilot/seat=x").is_err());
        assert!(parse_node_map_entry("seat=3").is_err());
        assert_eq!(parse_node_map_entry(" pilot/seat = 3").unwrap().label, 3);
    }
}
