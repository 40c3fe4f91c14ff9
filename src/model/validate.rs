//! One entry point for checking a scenario before anything is built from it.
//!
//! [`parse_scenario`] reads the JSON text: syntax, the schema `version` (checked first, so a file
//! from another version is refused with that reason instead of a confusing field error), then the
//! typed structure with the path of the offending field and, for an unknown field or variant, the
//! closest known name by edit distance ("did you mean …?"). [`validate`] checks the parsed
//! [`VehicleSpec`] without building matrices: every number finite and in range (no negative mass,
//! stiffness or damping), names non-empty and unique, every node reference (connections, clamps,
//! point masses, reduction boundaries, carriers, elements, inputs, outputs, engines) resolved
//! against the nodes the component will have, mode shapes only at the modal component's nodes,
//! every component connected to the first one (the vehicle) through connections and bases, and the
//! `operation` section. The first error is returned as a [`ScenarioError`]
//! `"<path>: <reason>"`, e.g. `components[2].beam.sections[0].ei_flap_n_m2: must be finite and > 0,
//! got -1e6`; findings that do not stop the analysis are [`Warning`]s.
//!
//! Checks that need the assembled matrices (mechanisms, mode coverage of the analysis range,
//! conditioning) are in [`crate::dynamics::diagnostics`].

use std::collections::{BTreeMap, BTreeSet};

use super::components::{
    BeamSpec, DampingSpec, ElementSpec, LumpedSpec, ModalSpec, OccupantSpec, ReductionSpec,
    SeatSpec, SuperelementSpec,
};
use super::operation::OperationSpec;
use super::{ComponentSpec, ConnectionSpec, SCENARIO_VERSION, VehicleSpec};

/// Most finite elements per beam segment accepted (a typo such as 4000000 would otherwise try to
/// allocate a dense matrix of terabytes).
pub const MAX_ELEMENTS_PER_SEGMENT: usize = 200;
/// Most stations per beam.
pub const MAX_STATIONS: usize = 500;

/// A scenario that cannot be used: where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{reason}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct ScenarioError {
    /// Where, e.g. `components[2].beam.sections[0].ei_flap_n_m2` (empty: the whole file).
    pub path: String,
    /// Why, with the offending value.
    pub reason: String,
}

/// A finding that does not stop the analysis but that the user should see.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{message}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct Warning {
    /// Where.
    pub path: String,
    /// What.
    pub message: String,
}

fn err<T>(path: impl Into<String>, reason: impl Into<String>) -> Result<T, ScenarioError> {
    Err(ScenarioError {
        path: path.into(),
        reason: reason.into(),
    })
}

/// Levenshtein distance (insertions, deletions, substitutions), on chars.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// Longest name (in bytes) compared by edit distance for a suggestion; longer names are only
/// matched by prefix. Keeps a suggestion O(n) in the name's length: two 60 000-character names
/// would otherwise cost 3.6e9 steps (14.5 s measured).
pub const MAX_SUGGESTION_LEN: usize = 64;
/// Most candidates compared for one suggestion (a 20 000-node component).
pub const MAX_SUGGESTION_CANDIDATES: usize = 10_000;

/// The candidate closest to `word`, if it is close enough to be a plausible typo (distance at most
/// a third of the longer name, and at least 1 allowed; or one is a prefix of the other). Names
/// longer than [`MAX_SUGGESTION_LEN`] are matched by prefix only, candidates whose length differs
/// by more than the allowed distance are skipped (the distance is at least the difference), and at
/// most [`MAX_SUGGESTION_CANDIDATES`] are compared: bounded time for any input.
pub fn closest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    candidates
        .iter()
        .take(MAX_SUGGESTION_CANDIDATES)
        .filter_map(|c| {
            let limit = (word.len().max(c.len()) / 3).max(1);
            let prefix = word.len() >= 3 && (c.starts_with(word) || word.starts_with(*c));
            // one is a prefix of the other: the distance is the length difference
            let d = if prefix {
                word.chars().count().abs_diff(c.chars().count())
            } else if word.len() > MAX_SUGGESTION_LEN
                || c.len() > MAX_SUGGESTION_LEN
                || word.len().abs_diff(c.len()) > limit
            {
                usize::MAX
            } else {
                edit_distance(word, c)
            };
            (d <= limit || prefix).then_some((d, *c))
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Adds "did you mean …?" to serde's "unknown field `x`, expected one of `a`, `b`" (and unknown
/// variant) messages.
fn with_suggestion(message: &str) -> String {
    for key in ["unknown field `", "unknown variant `"] {
        let Some(start) = message.find(key) else {
            continue;
        };
        let rest = &message[start + key.len()..];
        let Some(end) = rest.find('`') else {
            continue;
        };
        let word = &rest[..end];
        let after = &rest[end + 1..];
        let Some(exp) = after.find("expected") else {
            continue;
        };
        let expected: Vec<&str> = after[exp..]
            .split('`')
            .skip(1)
            .step_by(2)
            .take_while(|s| !s.is_empty())
            .collect();
        if let Some(best) = closest(word, &expected) {
            return format!("{message} (did you mean `{best}`?)");
        }
    }
    message.to_owned()
}

/// Parses a scenario file's text: JSON syntax, then the schema version, then the typed structure.
/// Errors name the field path (and line/column for syntax errors) and suggest the closest known
/// name for a misspelt field.
pub fn parse_scenario(text: &str) -> Result<VehicleSpec, ScenarioError> {
    // A UTF-8 byte-order mark may precede JSON text (RFC 8259 §8.1: parsers may ignore it).
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| ScenarioError {
        path: String::new(),
        reason: format!("not valid JSON: {e}"),
    })?;
    let Some(object) = value.as_object() else {
        return err(
            "",
            "a scenario is a JSON object with `version` and `components`",
        );
    };
    let version = match object.get("version") {
        None => {
            return err(
                "version",
                format!("missing (this build reads version {SCENARIO_VERSION})"),
            );
        }
        Some(v) => match v.as_u64() {
            Some(n) if n == u64::from(SCENARIO_VERSION) || n == 1 => n,
            Some(n) => {
                return err(
                    "version",
                    format!(
                        "unsupported scenario version {n}: this build reads versions 1 and {SCENARIO_VERSION}{}",
                        if n > u64::from(SCENARIO_VERSION) {
                            " (the file was written by a newer uam-comfort)"
                        } else {
                            ""
                        }
                    ),
                );
            }
            None => {
                return err(
                    "version",
                    format!("must be the integer {SCENARIO_VERSION}, got {v}"),
                );
            }
        },
    };
    let typed = |path: String, e: String| ScenarioError {
        path: if path == "." { String::new() } else { path },
        reason: with_suggestion(&e),
    };
    if version == 1 {
        let mut value = value;
        super::migrate::migrate_v1(&mut value).map_err(|e| typed(e.path, e.reason))?;
        let mut spec: VehicleSpec = serde_path_to_error::deserialize(value)
            .map_err(|e| typed(e.path().to_string(), e.into_inner().to_string()))?;
        spec.migrated_from = Some(1);
        return Ok(spec);
    }
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, VehicleSpec>(&mut de)
        .map_err(|e| typed(e.path().to_string(), e.into_inner().to_string()))
}

/// Parses and validates: [`parse_scenario`], the list lengths
/// ([`super::budget::check_list_sizes`]), [`validate`], the size budget
/// ([`super::budget::check_model_size`]), then the physical plausibility
/// ([`super::plausibility::check_plausibility`]).
pub fn load_scenario(text: &str) -> Result<(VehicleSpec, Vec<Warning>), ScenarioError> {
    let spec = parse_scenario(text)?;
    super::budget::check_list_sizes(&spec)?;
    let warnings = validate(&spec)?;
    super::budget::check_model_size(&spec)?;
    super::plausibility::check_plausibility(&spec)?;
    Ok((spec, warnings))
}

/// Largest magnitude accepted for a field, from its unit suffix (the naming convention of the
/// scenario types): far beyond any vehicle (a 10 000 t mass, a 10 km position, 1e15 N/m), so only a
/// typo or a unit mix-up trips it, while products such as `k · x` or `m ω²` stay far from f64
/// overflow. `None`: no bound beyond finiteness.
pub fn plausible_max(path: &str) -> Option<(f64, &'static str)> {
    let field = path.rsplit('.').next().unwrap_or(path);
    let field = field.split('[').next().unwrap_or(field);
    let table: [(&[&str], f64, &'static str); 6] = [
        (
            &["position_m", "cg_m", "offset_m", "reference_point_m"],
            1e4,
            "m",
        ),
        (
            &["mass_per_length_kg_m", "polar_inertia_per_length_kg_m"],
            1e6,
            "per metre",
        ),
        (&["mass_kg", "seat_mass_kg", "modal_mass_kg"], 1e7, "kg"),
        (
            &[
                "ea_n",
                "ei_flap_n_m2",
                "ei_chord_n_m2",
                "gj_n_m2",
                "stiffness",
                "stiffness_n_m",
                "stiffness_n_m_rad",
                "seat_stiffness_n_m",
                "cushion_stiffness_n_m",
            ],
            1e15,
            "(N/m, N m/rad, N or N m²)",
        ),
        (
            &[
                "damping",
                "damping_n_s_m",
                "damping_n_m_s_rad",
                "seat_damping_n_s_m",
                "cushion_damping_n_s_m",
            ],
            1e12,
            "(N s/m or N m s/rad)",
        ),
        (&["freq_hz", "cutoff_hz"], 1e6, "Hz"),
    ];
    table
        .iter()
        .find(|(names, _, _)| names.contains(&field))
        .map(|(_, max, unit)| (*max, *unit))
}

/// A number as a user would write it: `-1e6`, `1e-9`, `13.5`.
pub fn fmt_num(v: f64) -> String {
    if v != 0.0 && v.is_finite() && (v.abs() >= 1e5 || v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn plausible(v: f64, path: &str) -> Result<(), ScenarioError> {
    if let Some((max, unit)) = plausible_max(path)
        && v.abs() > max
    {
        return err(
            path,
            format!(
                "{v:e} is outside the plausible range (magnitude at most {max:e} {unit}): a typo or a unit mix-up?"
            ),
        );
    }
    Ok(())
}
/// What a numeric field accepts: the one set of value rules of the validator, the assembler's
/// seat check and the app's editors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// Finite.
    Finite,
    /// Finite and > 0.
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite, within the closed range.
    Within(f64, f64),
}

impl Rule {
    /// Ok, or why `v` is refused (the value formatted by [`fmt_num`]).
    pub fn check(self, v: f64) -> Result<(), String> {
        let ok = v.is_finite()
            && match self {
                Rule::Finite => true,
                Rule::Positive => v > 0.0,
                Rule::NonNegative => v >= 0.0,
                Rule::Within(lo, hi) => (lo..=hi).contains(&v),
            };
        if ok {
            return Ok(());
        }
        let v = fmt_num(v);
        Err(match self {
            Rule::Finite => format!("must be finite, got {v}"),
            Rule::Positive => format!("must be finite and > 0, got {v}"),
            Rule::NonNegative => format!("must be finite and >= 0, got {v}"),
            Rule::Within(lo, hi) => format!("must be between {lo} and {hi}, got {v}"),
        })
    }

    /// [`Rule::check`], then the plausible magnitude of the unit `path` ends in.
    fn at(self, v: f64, path: &str) -> Result<(), ScenarioError> {
        self.check(v).or_else(|reason| err(path, reason))?;
        plausible(v, path)
    }
}

fn finite(v: f64, path: &str) -> Result<(), ScenarioError> {
    Rule::Finite.at(v, path)
}
fn positive(v: f64, path: &str) -> Result<(), ScenarioError> {
    Rule::Positive.at(v, path)
}
fn nonneg(v: f64, path: &str) -> Result<(), ScenarioError> {
    Rule::NonNegative.at(v, path)
}
fn finite_vec(v: &[f64], path: &str) -> Result<(), ScenarioError> {
    for (k, x) in v.iter().enumerate() {
        finite(*x, &format!("{path}[{k}]"))?;
    }
    Ok(())
}
fn inertia(m: &[[f64; 3]; 3], path: &str, must_be_positive: bool) -> Result<(), ScenarioError> {
    for (i, row) in m.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            finite(*x, &format!("{path}[{i}][{j}]"))?;
            if x.abs() > 1e10 {
                return err(
                    format!("{path}[{i}][{j}]"),
                    format!("{x:e} is outside the plausible range (magnitude at most 1e10 kg m²)"),
                );
            }
        }
    }
    for (i, row) in m.iter().enumerate() {
        let d = row[i];
        if must_be_positive && d <= 0.0 || d < 0.0 {
            return err(
                format!("{path}[{i}][{i}]"),
                format!(
                    "a moment of inertia must be {}, got {d}",
                    if must_be_positive { "> 0" } else { ">= 0" },
                ),
            );
        }
    }
    Ok(())
}
fn unique_name(names: &[&str], i: usize, path: &str) -> Result<(), ScenarioError> {
    let n = names[i];
    if n.is_empty() || n.contains('/') || n.contains(':') {
        return err(
            path,
            format!("must be non-empty without '/' or ':', got '{n}'"),
        );
    }
    if let Some(j) = names[..i].iter().position(|o| *o == n) {
        return err(path, format!("duplicate name '{n}' (also at index {j})"));
    }
    Ok(())
}
fn node_in(
    nodes: &BTreeSet<String>,
    name: &str,
    path: &str,
    what: &str,
) -> Result<(), ScenarioError> {
    if nodes.contains(name) {
        return Ok(());
    }
    let cands: Vec<&str> = nodes.iter().map(String::as_str).collect();
    let hint = closest(name, &cands)
        .map(|c| format!(" (did you mean '{c}'?)"))
        .unwrap_or_default();
    err(path, format!("no {what} '{name}'{hint}"))
}

/// Node names of a seat component (see [`crate::dynamics::occupant`]; a test keeps them in sync).
pub fn seat_node_names(spec: &SeatSpec) -> Vec<&'static str> {
    let mut v = vec!["floor", "seat", "seat_pad"];
    match spec.occupant {
        OccupantSpec::WanSchimmels | OccupantSpec::BoileauRakheja | OccupantSpec::FourMass(_) => {
            v.extend(["pelvis", "viscera", "chest", "head"]);
        }
        OccupantSpec::Rigid { .. } => v.push("body"),
    }
    v
}

/// Names of the nodes a component will have after it is built (beam interior nodes
/// `"<station>.<k>"` included).
pub fn component_node_names(spec: &ComponentSpec) -> BTreeSet<String> {
    match spec {
        ComponentSpec::Beam(b) => {
            let mut v = BTreeSet::new();
            let ne = b.elements_per_segment.min(MAX_ELEMENTS_PER_SEGMENT);
            for (i, s) in b.stations.iter().enumerate() {
                v.insert(s.name.clone());
                if i + 1 < b.stations.len() {
                    for k in 1..ne {
                        v.insert(format!("{}.{k}", s.name));
                    }
                }
            }
            v
        }
        ComponentSpec::Modal(m) => m.nodes.iter().map(|n| n.name.clone()).collect(),
        ComponentSpec::Lumped(l) => l.nodes.iter().map(|n| n.name.clone()).collect(),
        ComponentSpec::Seat(s) => seat_node_names(s).into_iter().map(str::to_owned).collect(),
        ComponentSpec::Superelement(s) => s.nodes.iter().map(|n| n.name.clone()).collect(),
    }
}

fn kind(spec: &ComponentSpec) -> &'static str {
    match spec {
        ComponentSpec::Beam(_) => "beam",
        ComponentSpec::Modal(_) => "modal",
        ComponentSpec::Lumped(_) => "lumped",
        ComponentSpec::Seat(_) => "seat",
        ComponentSpec::Superelement(_) => "superelement",
    }
}

fn damping(d: &DampingSpec, p: &str, w: &mut Vec<Warning>) -> Result<(), ScenarioError> {
    match d {
        DampingSpec::None => {}
        DampingSpec::Rayleigh {
            alpha_per_s,
            beta_s,
        } => {
            nonneg(*alpha_per_s, &format!("{p}.damping.alpha_per_s"))?;
            nonneg(*beta_s, &format!("{p}.damping.beta_s"))?;
        }
        DampingSpec::Modal { ratio } => {
            nonneg(*ratio, &format!("{p}.damping.ratio"))?;
            if *ratio >= 1.0 {
                w.push(Warning {
                    path: format!("{p}.damping.ratio"),
                    message: format!(
                        "{ratio} is critical or overdamped (structures are typically 0.005-0.05)"
                    ),
                });
            }
        }
    }
    Ok(())
}

fn beam(b: &BeamSpec, p: &str, w: &mut Vec<Warning>) -> Result<(), ScenarioError> {
    if b.stations.len() < 2 {
        return err(
            format!("{p}.stations"),
            format!(
                "a beam needs at least two stations, got {}",
                b.stations.len()
            ),
        );
    }
    if b.stations.len() > MAX_STATIONS {
        return err(
            format!("{p}.stations"),
            format!("at most {MAX_STATIONS} stations, got {}", b.stations.len()),
        );
    }
    let names: Vec<&str> = b.stations.iter().map(|s| s.name.as_str()).collect();
    for (i, s) in b.stations.iter().enumerate() {
        unique_name(&names, i, &format!("{p}.stations[{i}].name"))?;
        finite_vec(&s.position_m, &format!("{p}.stations[{i}].position_m"))?;
        if i > 0 && s.position_m == b.stations[i - 1].position_m {
            return err(
                format!("{p}.stations[{i}].position_m"),
                "coincides with the previous station (zero-length segment)",
            );
        }
    }
    if b.sections.len() + 1 != b.stations.len() {
        return err(
            format!("{p}.sections"),
            format!(
                "{} sections for {} stations: need one per segment ({})",
                b.sections.len(),
                b.stations.len(),
                b.stations.len() - 1
            ),
        );
    }
    for (i, s) in b.sections.iter().enumerate() {
        let q = format!("{p}.sections[{i}]");
        positive(s.ea_n, &format!("{q}.ea_n"))?;
        positive(s.ei_flap_n_m2, &format!("{q}.ei_flap_n_m2"))?;
        positive(s.ei_chord_n_m2, &format!("{q}.ei_chord_n_m2"))?;
        positive(s.gj_n_m2, &format!("{q}.gj_n_m2"))?;
        positive(s.mass_per_length_kg_m, &format!("{q}.mass_per_length_kg_m"))?;
        positive(
            s.polar_inertia_per_length_kg_m,
            &format!("{q}.polar_inertia_per_length_kg_m"),
        )?;
    }
    if !(1..=MAX_ELEMENTS_PER_SEGMENT).contains(&b.elements_per_segment) {
        return err(
            format!("{p}.elements_per_segment"),
            format!(
                "must be between 1 and {MAX_ELEMENTS_PER_SEGMENT}, got {}",
                b.elements_per_segment
            ),
        );
    }
    finite_vec(&b.flap_direction, &format!("{p}.flap_direction"))?;
    if b.flap_direction.iter().all(|x| *x == 0.0) {
        return err(format!("{p}.flap_direction"), "must be a non-zero vector");
    }
    let nodes = component_node_names(&ComponentSpec::Beam(b.clone()));
    for (i, pm) in b.point_masses.iter().enumerate() {
        let q = format!("{p}.point_masses[{i}]");
        node_in(&nodes, &pm.node, &format!("{q}.node"), "beam node")?;
        nonneg(pm.mass_kg, &format!("{q}.mass_kg"))?;
        inertia(&pm.inertia_kg_m2, &format!("{q}.inertia_kg_m2"), false)?;
        finite_vec(&pm.offset_m, &format!("{q}.offset_m"))?;
    }
    for (i, c) in b.clamps.iter().enumerate() {
        node_in(&nodes, c, &format!("{p}.clamps[{i}]"), "beam node")?;
    }
    damping(&b.damping, p, w)?;
    if let ReductionSpec::CraigBampton {
        boundary,
        modes,
        cutoff_hz,
    } = &b.reduction
    {
        for (i, n) in boundary.iter().enumerate() {
            node_in(
                &nodes,
                n,
                &format!("{p}.reduction.boundary[{i}]"),
                "beam node",
            )?;
            if boundary[..i].contains(n) {
                return err(
                    format!("{p}.reduction.boundary[{i}]"),
                    format!("node '{n}' listed twice"),
                );
            }
        }
        if let Some(f) = cutoff_hz {
            positive(*f, &format!("{p}.reduction.cutoff_hz"))?;
        }
        let interior_dofs = 6 * nodes.len().saturating_sub(boundary.len());
        if let Some(m) = modes
            && *m > interior_dofs
        {
            return err(
                format!("{p}.reduction.modes"),
                format!("{m} modes asked, the interior has only {interior_dofs} DOFs"),
            );
        }
    }
    Ok(())
}

fn modal(m: &ModalSpec, p: &str, w: &mut Vec<Warning>) -> Result<(), ScenarioError> {
    if m.free {
        positive(m.mass_kg, &format!("{p}.mass_kg"))?;
    } else {
        nonneg(m.mass_kg, &format!("{p}.mass_kg"))?;
    }
    finite_vec(&m.cg_m, &format!("{p}.cg_m"))?;
    inertia(&m.inertia_kg_m2, &format!("{p}.inertia_kg_m2"), m.free)?;
    let i = &m.inertia_kg_m2;
    for a in 0..3 {
        for b in 0..a {
            if (i[a][b] - i[b][a]).abs() > 1e-9 * (i[a][a].abs() + i[b][b].abs()) {
                return err(
                    format!("{p}.inertia_kg_m2[{a}][{b}]"),
                    format!(
                        "must equal [{b}][{a}] (symmetric tensor): {} vs {}",
                        i[a][b], i[b][a]
                    ),
                );
            }
        }
    }
    if let Some(r) = &m.reference_point_m {
        finite_vec(r, &format!("{p}.reference_point_m"))?;
    }
    let names: Vec<&str> = m.nodes.iter().map(|n| n.name.as_str()).collect();
    for (k, n) in m.nodes.iter().enumerate() {
        unique_name(&names, k, &format!("{p}.nodes[{k}].name"))?;
        finite_vec(&n.position_m, &format!("{p}.nodes[{k}].position_m"))?;
    }
    let nodes: BTreeSet<String> = names.iter().map(|s| (*s).to_owned()).collect();
    for (k, mode) in m.modes.iter().enumerate() {
        let q = format!("{p}.modes[{k}]");
        positive(mode.freq_hz, &format!("{q}.freq_hz"))?;
        positive(mode.modal_mass_kg, &format!("{q}.modal_mass_kg"))?;
        if mode.modal_mass_kg < 1e-9 {
            return err(
                format!("{q}.modal_mass_kg"),
                format!(
                    "{:e} is implausibly small (at least 1e-9 kg; 1 for mass-normalised shapes)",
                    mode.modal_mass_kg
                ),
            );
        }
        nonneg(mode.damping_ratio, &format!("{q}.damping_ratio"))?;
        for (node, v) in &mode.shape {
            node_in(
                &nodes,
                node,
                &format!("{q}.shape.{node}"),
                "node of this modal component (the mode shapes must match its node list)",
            )?;
            finite_vec(v, &format!("{q}.shape.{node}"))?;
        }
        if mode.shape.values().flatten().all(|x| *x == 0.0) {
            w.push(Warning {
                path: format!("{q}.shape"),
                message: format!(
                    "the {} Hz mode is zero at every node: nothing can excite or observe it",
                    mode.freq_hz
                ),
            });
        }
    }
    Ok(())
}

/// Relative asymmetry `|a_ij − a_ji| ≤ SYMMETRY_TOL max|a|` accepted in a superelement's
/// matrices (a reduction's round-off is ~1e-16 of the largest entry; the assembler uses
/// `(A + Aᵀ)/2`).
pub const SYMMETRY_TOL: f64 = 1e-9;

/// A superelement: nodes unique and finite, `K` and `M` square of one size `n ≥ 6 n_b`, every
/// entry finite and plausible, both symmetric to [`SYMMETRY_TOL`], the damping.
fn superelement(s: &SuperelementSpec, p: &str, w: &mut Vec<Warning>) -> Result<(), ScenarioError> {
    if s.nodes.is_empty() {
        return err(
            format!("{p}.nodes"),
            "a superelement needs at least one boundary node",
        );
    }
    let names: Vec<&str> = s.nodes.iter().map(|n| n.name.as_str()).collect();
    for (k, n) in s.nodes.iter().enumerate() {
        unique_name(&names, k, &format!("{p}.nodes[{k}].name"))?;
        finite_vec(&n.position_m, &format!("{p}.nodes[{k}].position_m"))?;
    }
    let n = s.stiffness.len();
    let nb = 6 * s.nodes.len();
    if n < nb {
        return err(
            format!("{p}.stiffness"),
            format!(
                "{n} rows, but {} boundary nodes need at least {nb} (six coordinates each, then the generalized coordinates)",
                s.nodes.len()
            ),
        );
    }
    for (field, a) in [("stiffness", &s.stiffness), ("mass", &s.mass)] {
        square_symmetric(a, n, &format!("{p}.{field}"))?;
    }
    damping(&s.damping, p, w)
}

/// `a` is `n × n`, finite, plausible and symmetric to [`SYMMETRY_TOL`]; errors name the entry.
fn square_symmetric(a: &[Vec<f64>], n: usize, p: &str) -> Result<(), ScenarioError> {
    if a.len() != n {
        return err(
            p,
            format!(
                "{} rows, the stiffness has {n} (one size for both)",
                a.len()
            ),
        );
    }
    let mut max = 0.0f64;
    for (i, row) in a.iter().enumerate() {
        if row.len() != n {
            return err(
                format!("{p}[{i}]"),
                format!(
                    "{} values, a row of this {n} × {n} matrix needs {n}",
                    row.len()
                ),
            );
        }
        for (j, &x) in row.iter().enumerate() {
            finite(x, &format!("{p}[{i}][{j}]"))?;
            max = max.max(x.abs());
        }
    }
    for (i, row) in a.iter().enumerate().take(n) {
        for (j, &x) in row.iter().enumerate().take(i) {
            let y = a[j][i];
            if (x - y).abs() > SYMMETRY_TOL * max {
                return err(
                    format!("{p}[{i}][{j}]"),
                    format!(
                        "{} but [{j}][{i}] is {}: the matrix must be symmetric (to {SYMMETRY_TOL:e} of its largest entry)",
                        fmt_num(x),
                        fmt_num(y)
                    ),
                );
            }
        }
    }
    Ok(())
}

fn lumped(l: &LumpedSpec, p: &str) -> Result<(), ScenarioError> {
    let names: Vec<&str> = l.nodes.iter().map(|n| n.name.as_str()).collect();
    let nodes: BTreeSet<String> = names.iter().map(|s| (*s).to_owned()).collect();
    for (k, n) in l.nodes.iter().enumerate() {
        let q = format!("{p}.nodes[{k}]");
        unique_name(&names, k, &format!("{q}.name"))?;
        finite_vec(&n.position_m, &format!("{q}.position_m"))?;
        nonneg(n.mass_kg, &format!("{q}.mass_kg"))?;
        inertia(&n.inertia_kg_m2, &format!("{q}.inertia_kg_m2"), false)?;
        if let Some(c) = &n.carrier {
            node_in(&nodes, c, &format!("{q}.carrier"), "node")?;
            if *c == n.name {
                return err(format!("{q}.carrier"), "a node cannot carry itself");
            }
        }
    }
    let axis = |a: &Option<[f64; 3]>, q: &str| -> Result<(), ScenarioError> {
        if let Some(a) = a {
            finite_vec(a, &format!("{q}.axis"))?;
            if a.iter().all(|x| *x == 0.0) {
                return err(format!("{q}.axis"), "must be a non-zero vector");
            }
        }
        Ok(())
    };
    for (k, e) in l.elements.iter().enumerate() {
        let q = format!("{p}.elements[{k}]");
        match e {
            ElementSpec::Translational {
                a,
                b,
                axis: ax,
                stiffness_n_m,
                damping_n_s_m,
            } => {
                node_in(&nodes, a, &format!("{q}.a"), "node")?;
                if let Some(b) = b {
                    node_in(&nodes, b, &format!("{q}.b"), "node")?;
                }
                axis(ax, &q)?;
                nonneg(*stiffness_n_m, &format!("{q}.stiffness_n_m"))?;
                nonneg(*damping_n_s_m, &format!("{q}.damping_n_s_m"))?;
            }
            ElementSpec::Rotational {
                a,
                b,
                axis: ax,
                stiffness_n_m_rad,
                damping_n_m_s_rad,
            } => {
                node_in(&nodes, a, &format!("{q}.a"), "node")?;
                if let Some(b) = b {
                    node_in(&nodes, b, &format!("{q}.b"), "node")?;
                }
                axis(ax, &q)?;
                nonneg(*stiffness_n_m_rad, &format!("{q}.stiffness_n_m_rad"))?;
                nonneg(*damping_n_m_s_rad, &format!("{q}.damping_n_m_s_rad"))?;
            }
            ElementSpec::Rigid { master, slave } => {
                node_in(&nodes, master, &format!("{q}.master"), "node")?;
                node_in(&nodes, slave, &format!("{q}.slave"), "node")?;
                if master == slave {
                    return err(&q, "master and slave are the same node");
                }
            }
        }
    }
    Ok(())
}

/// The rule of a seat field, `field` relative to the seat (`seat_mass_kg`,
/// `occupant.k1_n_m`, `occupant.links_c_n_s_m[2]`), read from its unit: every stiffness (N/m)
/// positive (a zero spring leaves a mechanism), every damping (N s/m) ≥ 0, occupant masses > 0, the
/// seat's mass ≥ 0 (a massless seat node is allowed), positions finite.
pub fn seat_rule(field: &str) -> Rule {
    let name = field.split('[').next().unwrap_or(field);
    if name == "floor_position_m" {
        Rule::Finite
    } else if name.ends_with("_n_m") {
        Rule::Positive
    } else if name.ends_with("_n_s_m") || name == "seat_mass_kg" {
        Rule::NonNegative
    } else {
        // occupant.mass_kg, occupant.masses_kg[i]
        Rule::Positive
    }
}

/// Every numeric field of a seat with its path relative to the seat and its value.
fn seat_fields(s: &SeatSpec) -> Vec<(String, f64)> {
    let mut v: Vec<(String, f64)> = (0..3)
        .map(|k| (format!("floor_position_m[{k}]"), s.floor_position_m[k]))
        .collect();
    v.extend([
        ("seat_mass_kg".to_owned(), s.seat_mass_kg),
        ("seat_stiffness_n_m".to_owned(), s.seat_stiffness_n_m),
        ("seat_damping_n_s_m".to_owned(), s.seat_damping_n_s_m),
        ("cushion_stiffness_n_m".to_owned(), s.cushion_stiffness_n_m),
        ("cushion_damping_n_s_m".to_owned(), s.cushion_damping_n_s_m),
    ]);
    match &s.occupant {
        OccupantSpec::Rigid { mass_kg } => v.push(("occupant.mass_kg".to_owned(), *mass_kg)),
        OccupantSpec::FourMass(fm) => v.extend(
            fm.fields()
                .into_iter()
                .map(|(f, x)| (format!("occupant.{f}"), x)),
        ),
        _ => {}
    }
    v
}

/// Checks a seat's fields by [`seat_rule`]; `p` is the seat's path (e.g. `components[3].seat`).
pub fn validate_seat(s: &SeatSpec, p: &str) -> Result<(), ScenarioError> {
    for (field, v) in seat_fields(s) {
        seat_rule(&field).at(v, &format!("{p}.{field}"))?;
    }
    Ok(())
}

/// Splits `"<component>/<node>"` and checks that it exists; returns the component index.
fn node_ref(
    reference: &str,
    path: &str,
    comp_names: &[&str],
    nodes: &[BTreeSet<String>],
) -> Result<usize, ScenarioError> {
    let Some((c, n)) = reference.split_once('/') else {
        return err(
            path,
            format!("'{reference}' is not a node reference '<component>/<node>'"),
        );
    };
    let Some(ci) = comp_names.iter().position(|x| *x == c) else {
        let hint = closest(c, comp_names)
            .map(|x| format!(" (did you mean '{x}'?)"))
            .unwrap_or_default();
        return err(path, format!("no component '{c}' in '{reference}'{hint}"));
    };
    node_in(&nodes[ci], n, path, &format!("node in component '{c}'"))?;
    Ok(ci)
}

/// The operation section: its own rules ([`OperationSpec::validate`]), then every rotor's hub
/// node against the components, and the lines against the analysis range (a warning).
fn operation(
    spec: &VehicleSpec,
    op: &OperationSpec,
    comp_names: &[&str],
    nodes: &[BTreeSet<String>],
    w: &mut Vec<Warning>,
) -> Result<(), ScenarioError> {
    op.validate().map_err(|e| ScenarioError {
        path: e.path,
        reason: e.reason,
    })?;
    for (i, r) in op.rotors.iter().enumerate() {
        let ci = node_ref(
            &r.node,
            &format!("operation.rotors[{i}].node"),
            comp_names,
            nodes,
        )?;
        if matches!(spec.components[ci].model, ComponentSpec::Seat(_)) {
            return err(
                format!("operation.rotors[{i}].node"),
                format!("'{}' is a node of a seat, not of the structure", r.node),
            );
        }
    }
    let (lo, hi) = (op.analysis.freq_min_hz, op.analysis.freq_max_hz);
    for f in 0..op.flights.len() {
        for line in op.lines(f) {
            if line.freq_hz < lo || line.freq_hz > hi {
                w.push(Warning {
                    path: format!("operation.rotors[{}]", line.rotor),
                    message: format!(
                        "{} in '{}' at {} Hz lies outside the analysis range {}-{} Hz (it is rated, but no plot shows it)",
                        op.line_label(&line),
                        op.flights[f].name,
                        fmt_num(line.freq_hz),
                        fmt_num(lo),
                        fmt_num(hi)
                    ),
                });
            }
        }
    }
    Ok(())
}

const LOADS: [&str; 6] = ["fx", "fy", "fz", "mx", "my", "mz"];
const DOFS: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];

/// Names a scenario's references resolve against.
struct Names<'a> {
    /// Component names, in file order.
    components: Vec<&'a str>,
    /// Base names, in file order.
    bases: Vec<&'a str>,
    /// Node names per component.
    nodes: Vec<BTreeSet<String>>,
}

/// Checks a parsed scenario (see the module docs). Returns the warnings, or the first error.
pub fn validate(spec: &VehicleSpec) -> Result<Vec<Warning>, ScenarioError> {
    let mut w = Vec::new();
    if spec.version != SCENARIO_VERSION {
        return err(
            "version",
            format!(
                "unsupported scenario version {}: this build reads version {SCENARIO_VERSION} only",
                spec.version
            ),
        );
    }
    if spec.components.is_empty() {
        return err("components", "a scenario needs at least one component");
    }
    let names = Names {
        components: spec.components.iter().map(|c| c.name.as_str()).collect(),
        bases: spec.bases.iter().map(|b| b.name.as_str()).collect(),
        nodes: spec
            .components
            .iter()
            .map(|c| component_node_names(&c.model))
            .collect(),
    };
    components(spec, &names, &mut w)?;
    for (i, b) in spec.bases.iter().enumerate() {
        unique_name(&names.bases, i, &format!("bases[{i}].name"))?;
        finite_vec(&b.position_m, &format!("bases[{i}].position_m"))?;
    }
    let adjacency = connections(spec, &names, &mut w)?;
    connected(spec, &names, &adjacency, &mut w)?;
    for (i, name) in spec.inputs.iter().enumerate() {
        input(name, &format!("inputs[{i}]"), &names)?;
    }
    for (i, name) in spec.outputs.iter().enumerate() {
        output(name, &format!("outputs[{i}]"), &names)?;
    }
    if let Some(from) = spec.migrated_from {
        w.push(Warning {
            path: "version".into(),
            message: format!(
                "a version-{from} file, read and migrated to version {SCENARIO_VERSION} (operation.engines became operation.rotors, named after their nodes); saving writes version {SCENARIO_VERSION}"
            ),
        });
    }
    if let Some(op) = &spec.operation {
        operation(spec, op, &names.components, &names.nodes, &mut w)?;
    }
    Ok(w)
}

/// Each component: a unique name that is not a base's, and its own fields.
fn components(
    spec: &VehicleSpec,
    names: &Names<'_>,
    w: &mut Vec<Warning>,
) -> Result<(), ScenarioError> {
    for (i, c) in spec.components.iter().enumerate() {
        unique_name(&names.components, i, &format!("components[{i}].name"))?;
        if names.bases.contains(&c.name.as_str()) {
            return err(
                format!("components[{i}].name"),
                format!("'{}' is also the name of a base", c.name),
            );
        }
        let p = format!("components[{i}].{}", kind(&c.model));
        match &c.model {
            ComponentSpec::Beam(b) => beam(b, &p, w)?,
            ComponentSpec::Modal(m) => modal(m, &p, w)?,
            ComponentSpec::Lumped(l) => lumped(l, &p)?,
            ComponentSpec::Seat(s) => validate_seat(s, &p)?,
            ComponentSpec::Superelement(s) => superelement(s, &p, w)?,
        }
    }
    Ok(())
}

/// The connections, each checked by [`connection`]; a pair of nodes connected twice is a
/// warning. Returns the adjacency of the graph with one vertex per component, then one per base.
fn connections(
    spec: &VehicleSpec,
    names: &Names<'_>,
    w: &mut Vec<Warning>,
) -> Result<Vec<Vec<usize>>, ScenarioError> {
    let nc = spec.components.len();
    let mut adjacency: Vec<Vec<usize>> = vec![Vec::new(); nc + spec.bases.len()];
    let mut slaves: BTreeMap<String, usize> = BTreeMap::new();
    let mut pairs: BTreeMap<(String, String), usize> = BTreeMap::new();
    for (i, conn) in spec.connections.iter().enumerate() {
        let p = format!("connections[{i}]");
        let (ia, ib, key) = connection(conn, i, &p, names, &mut slaves, w)?;
        let (x, y) = if key.0 <= key.1 {
            (key.0.clone(), key.1.clone())
        } else {
            (key.1.clone(), key.0.clone())
        };
        if let Some(j) = pairs.insert((x, y), i) {
            w.push(Warning {
                path: p.clone(),
                message: format!(
                    "connects the same two nodes as connections[{j}] ('{}' and '{}')",
                    key.0, key.1
                ),
            });
        }
        adjacency[ia].push(ib);
        adjacency[ib].push(ia);
    }
    Ok(adjacency)
}

/// One connection `conn` (number `i`, path `p`): its references, values and the rule that a
/// node follows at most one master. Returns the graph vertices it joins and its two node names.
fn connection(
    conn: &ConnectionSpec,
    i: usize,
    p: &str,
    names: &Names<'_>,
    slaves: &mut BTreeMap<String, usize>,
    w: &mut Vec<Warning>,
) -> Result<(usize, usize, (String, String)), ScenarioError> {
    let node = |r: &str, at: String| node_ref(r, &at, &names.components, &names.nodes);
    match conn {
        ConnectionSpec::Rigid { master, slave } => {
            let a = node(master, format!("{p}.master"))?;
            let b = node(slave, format!("{p}.slave"))?;
            if a == b {
                return err(
                    p,
                    format!("connects component '{}' to itself", names.components[a]),
                );
            }
            if let Some(j) = slaves.insert(slave.clone(), i) {
                return err(
                    format!("{p}.slave"),
                    format!(
                        "node '{slave}' is already the slave of connections[{j}] (a node can follow only one master)"
                    ),
                );
            }
            Ok((a, b, (master.clone(), slave.clone())))
        }
        ConnectionSpec::Spring {
            a,
            b,
            stiffness,
            damping,
        } => {
            let ia = node(a, format!("{p}.a"))?;
            let ib = node(b, format!("{p}.b"))?;
            for (k, v) in stiffness.iter().enumerate() {
                nonneg(*v, &format!("{p}.stiffness[{k}]"))?;
            }
            for (k, v) in damping.iter().enumerate() {
                nonneg(*v, &format!("{p}.damping[{k}]"))?;
            }
            if a == b {
                return err(p, format!("connects node '{a}' to itself"));
            }
            if stiffness.iter().all(|k| *k == 0.0) {
                w.push(Warning {
                    path: format!("{p}.stiffness"),
                    message: "all zero: this spring does not hold anything together".into(),
                });
            }
            Ok((ia, ib, (a.clone(), b.clone())))
        }
        ConnectionSpec::Base { base, node: n } => {
            let Some(bi) = names.bases.iter().position(|b| b == base) else {
                let hint = closest(base, &names.bases)
                    .map(|x| format!(" (did you mean '{x}'?)"))
                    .unwrap_or_default();
                return err(
                    format!("{p}.base"),
                    format!("no base '{base}' in `bases`{hint}"),
                );
            };
            let ic = node(n, format!("{p}.node"))?;
            if let Some(j) = slaves.insert(n.clone(), i) {
                return err(
                    format!("{p}.node"),
                    format!("node '{n}' is already the slave of connections[{j}]"),
                );
            }
            Ok((names.components.len() + bi, ic, (base.clone(), n.clone())))
        }
    }
}

/// Every component must be reachable from the first one (the vehicle); an unconnected base is
/// a warning.
fn connected(
    spec: &VehicleSpec,
    names: &Names<'_>,
    adjacency: &[Vec<usize>],
    w: &mut Vec<Warning>,
) -> Result<(), ScenarioError> {
    let nc = spec.components.len();
    let mut seen = vec![false; adjacency.len()];
    let mut stack = vec![0usize];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for &u in &adjacency[v] {
            if !seen[u] {
                seen[u] = true;
                stack.push(u);
            }
        }
    }
    if let Some(ci) = (0..nc).find(|c| !seen[*c]) {
        return err(
            format!("components[{ci}]"),
            format!(
                "component '{}' is not connected to '{}' (the vehicle) by any chain of connections or bases",
                names.components[ci], names.components[0]
            ),
        );
    }
    for (bi, b) in spec.bases.iter().enumerate() {
        if !seen[nc + bi] {
            w.push(Warning {
                path: format!("bases[{bi}]"),
                message: format!("base '{}' is connected to nothing", b.name),
            });
        }
    }
    Ok(())
}

/// An input name at path `p`: `<base>/<dof>` or `<component>/<node>/<load>`.
fn input(name: &str, p: &str, names: &Names<'_>) -> Result<(), ScenarioError> {
    let parts: Vec<&str> = name.split('/').collect();
    match parts[..] {
        [base, dof] => {
            if !names.bases.contains(&base) {
                return err(
                    p,
                    format!("no base '{base}' in '{name}' (a 2-part input is '<base>/<dof>')"),
                );
            }
            if !DOFS.contains(&dof) {
                return err(
                    p,
                    format!("'{dof}' in '{name}' is not one of {}", DOFS.join(", ")),
                );
            }
        }
        [c, n, load] => {
            node_ref(&format!("{c}/{n}"), p, &names.components, &names.nodes)?;
            if !LOADS.contains(&load) {
                return err(
                    p,
                    format!("'{load}' in '{name}' is not one of {}", LOADS.join(", ")),
                );
            }
        }
        _ => {
            return err(
                p,
                format!(
                    "'{name}' is neither '<base>/<dof>' nor '<component>/<node>/<fx|fy|fz|mx|my|mz>'"
                ),
            );
        }
    }
    Ok(())
}

/// An output name at path `p`: `<component>/<node>/<dof>`, optionally `:vel` or `:disp`.
fn output(name: &str, p: &str, names: &Names<'_>) -> Result<(), ScenarioError> {
    let path = match name.split_once(':') {
        None => name,
        Some((q, "vel" | "disp")) => q,
        Some((_, s)) => {
            return err(
                p,
                format!("suffix ':{s}' in '{name}' must be ':vel' or ':disp'"),
            );
        }
    };
    let parts: Vec<&str> = path.split('/').collect();
    let [c, n, dof] = parts[..] else {
        return err(
            p,
            format!("'{name}' is not '<component>/<node>/<ux|uy|uz|rx|ry|rz>'"),
        );
    };
    node_ref(&format!("{c}/{n}"), p, &names.components, &names.nodes)?;
    if !DOFS.contains(&dof) {
        return err(
            p,
            format!("'{dof}' in '{name}' is not one of {}", DOFS.join(", ")),
        );
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Levenshtein against hand-counted edits.
    #[test]
    fn edit_distance_counts_edits() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("sped_hz", "speed_hz"), 1);
        assert_eq!(
            closest("sped_hz", &["node", "speed_hz", "blades"]),
            Some("speed_hz")
        );
        assert_eq!(closest("zzzzzz", &["node", "speed_hz"]), None);
    }

    /// Suggestions for huge names return at once (the quadratic distance took 14.5 s for two
    /// 60 000-character names) and still find a prefix match.
    #[test]
    fn suggestions_for_huge_names_are_bounded() {
        let a = "a".repeat(60_000);
        let b = format!("{}b", "a".repeat(59_999));
        let t = std::time::Instant::now();
        assert_eq!(closest(&a, &[b.as_str()]), None);
        assert_eq!(closest(&a[..100], &[a.as_str()]), Some(a.as_str()));
        assert!(t.elapsed().as_secs_f64() < 0.5, "{:?}", t.elapsed());
    }

    /// The plausibility table applies by field name, indices stripped.
    #[test]
    fn plausible_bounds_follow_the_unit_suffix() {
        assert_eq!(
            plausible_max("components[1].beam.sections[0].ei_flap_n_m2").map(|x| x.0),
            Some(1e15)
        );
        assert_eq!(
            plausible_max("connections[2].stiffness[3]").map(|x| x.0),
            Some(1e15)
        );
        assert_eq!(
            plausible_max("components[0].modal.nodes[1].position_m[0]").map(|x| x.0),
            Some(1e4)
        );
        assert_eq!(
            plausible_max("components[1].beam.sections[0].mass_per_length_kg_m").map(|x| x.0),
            Some(1e6)
        );
        assert_eq!(
            plausible_max("components[0].modal.modes[0].damping_ratio"),
            None
        );
        assert!(plausible(2e15, "connections[2].stiffness[3]").is_err());
        assert_eq!(fmt_num(-1e6), "-1e6");
        assert_eq!(fmt_num(13.5), "13.5");
        assert_eq!(fmt_num(1e-9), "1e-9");
        assert!(plausible(1e15, "connections[2].stiffness[3]").is_ok());
    }

    /// The seat rules read from the units give what the physics asks (spelled out per field, so
    /// a unit suffix that changes meaning fails here).
    #[test]
    fn seat_rules_by_field() {
        let want = [
            ("floor_position_m[1]", Rule::Finite),
            ("seat_mass_kg", Rule::NonNegative),
            ("seat_stiffness_n_m", Rule::Positive),
            ("seat_damping_n_s_m", Rule::NonNegative),
            ("cushion_stiffness_n_m", Rule::Positive),
            ("cushion_damping_n_s_m", Rule::NonNegative),
            ("occupant.mass_kg", Rule::Positive),
            ("occupant.masses_kg[3]", Rule::Positive),
            ("occupant.k1_n_m", Rule::Positive),
            ("occupant.c1_n_s_m", Rule::NonNegative),
            ("occupant.links_k_n_m[0]", Rule::Positive),
            ("occupant.links_c_n_s_m[3]", Rule::NonNegative),
        ];
        for (field, rule) in want {
            assert_eq!(seat_rule(field), rule, "{field}");
        }
        assert!(Rule::Positive.check(0.0).is_err() && Rule::NonNegative.check(0.0).is_ok());
        assert!(
            Rule::Within(1.0, 2.0).check(2.5).is_err() && Rule::Finite.check(f64::NAN).is_err()
        );
    }

    /// The seat's node list here equals the one the dynamics builds.
    #[test]
    fn seat_node_names_match_the_seat_network() {
        for occupant in [
            OccupantSpec::WanSchimmels,
            OccupantSpec::BoileauRakheja,
            OccupantSpec::Rigid { mass_kg: 70.0 },
        ] {
            let mut s = SeatSpec::paper_default([0.0; 3]);
            s.occupant = occupant;
            let net = crate::dynamics::occupant::seat_network(&s);
            let mut built: Vec<String> = net.nodes.iter().map(|n| n.name.clone()).collect();
            built.sort();
            let mut here: Vec<String> = seat_node_names(&s)
                .iter()
                .map(|x| (*x).to_owned())
                .collect();
            here.sort();
            assert_eq!(built, here);
        }
    }
}
