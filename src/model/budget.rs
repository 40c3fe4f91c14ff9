//! Resource budget: what a scenario (or a command-line request) may ask for, checked from the
//! parsed [`VehicleSpec`] before any matrix is allocated.
//!
//! Every analysis of this crate is dense: an `n`-coordinate model holds `M`, `C`, `K` as `n × n`
//! (8 n² bytes each), its state space `2n × 2n`, and its eigen-solvers cost about `25 (2n)³`
//! floating-point operations (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.5.6: about
//! 25 n³ flops for the real Schur form with eigenvectors). A frequency response holds
//! `inputs × outputs × frequencies` complex numbers (16 bytes each) and costs about
//! `frequencies × states²` operations on the Hessenberg form. The limits below keep each of
//! those to about a gigabyte and a minute on a laptop core, far above every vehicle this tool
//! models (the paper's vehicle has about 200 coordinates), so they only trip on a typo, a
//! generator loop gone wrong or a hostile file.
//!
//! | quantity | limit |
//! |---|---|
//! | scenario file | [`MAX_SCENARIO_BYTES`] (64 MiB) |
//! | elastic modes of one modal component | [`MAX_MODES_PER_COMPONENT`] |
//! | physical DOFs of one component before reduction | [`MAX_COMPONENT_DOFS`] |
//! | coordinates of the assembled model (sum over components, before constraints) | [`MAX_COORDINATES`] |
//! | states of a model that is analysed (2 × its assembled coordinates) | [`MAX_STATES`] ([`check_assembled_size`]) |
//! | nodes, elements, connections, components (each list) | [`MAX_LIST_LEN`] |
//! | inputs (with rotors), outputs | [`MAX_CHANNELS`] each |
//! | frequency points | [`MAX_FREQUENCY_POINTS`] |
//! | `inputs × outputs × frequencies` of one response | [`MAX_RESPONSE_ENTRIES`] |
//! | `frequencies × states²` of one response | [`MAX_RESPONSE_WORK`] |
//! | `nodes × 6 × coordinates` (node recoveries) | [`MAX_RECOVERY_ENTRIES`] |
//! | imported files: bytes, line length, grids, shape values, modes, samples | `MAX_IMPORT_*` |
//! | imported matrix file (OP4, MatrixMarket, DOF map) | [`MAX_MATRIX_FILE_BYTES`] |
//! | rows of an imported component matrix / its stored entries | [`MAX_IMPORTED_DOFS`] / [`MAX_IMPORTED_NONZEROS`] |
//!
//! An excess is a [`ScenarioError`] naming the field, the size and the limit, e.g.
//! `components[0].modal.modes: 20000 modes, at most 2000 (10 x the limit)`.

use super::validate::ScenarioError;
use super::{ComponentSpec, VehicleSpec};
use crate::model::components::{DofSet, ReductionSpec};

/// Largest scenario file read, bytes (64 MiB; a real scenario is 10 kB to a few MB).
pub const MAX_SCENARIO_BYTES: u64 = 64 * 1024 * 1024;
/// Most elastic modes of one modal component.
pub const MAX_MODES_PER_COMPONENT: usize = 2_000;
/// Most physical DOFs of one component before reduction (a beam's FE model: 6 per FE node).
pub const MAX_COMPONENT_DOFS: usize = 3_000;
/// Most coordinates of an assembled model (memory: three dense `n × n` matrices of 72 MB each).
pub const MAX_COORDINATES: usize = 3_000;
/// Most states of a model that is analysed (`2 ×` its coordinates): the state-space eigen- and
/// Hessenberg factorisations cost O(states³), measured 36 s at 1 834 states (docs/performance.md),
/// so about a minute here.
pub const MAX_STATES: usize = 2_100;
/// Most entries in any one list of the scenario (nodes, elements, connections, components,
/// stations, inputs, outputs, rotors, mode-shape entries).
pub const MAX_LIST_LEN: usize = 20_000;
/// Most inputs a model may drive (the scenario's inputs plus its rotors) and most outputs: an
/// eVTOL has a few dozen rotors; 5 000 engines (version 1) asked for a 4.8 GB response.
pub const MAX_CHANNELS: usize = 1_000;
/// Most frequency points of one grid (also `operation.analysis.points`).
pub const MAX_FREQUENCY_POINTS: usize = 100_000;
/// Most complex entries of one frequency response (`inputs × outputs × frequencies`: 160 MB).
pub const MAX_RESPONSE_ENTRIES: usize = 10_000_000;
/// Most `frequencies × states²` of one frequency response: measured 51 s for 2 048 frequencies
/// on 1 834 states (6.9e9, docs/performance.md), so about a minute.
pub const MAX_RESPONSE_WORK: f64 = 1e10;
/// Most entries of all node recoveries together (`nodes × 6 × coordinates`, 8 bytes each:
/// 400 MB); a 20 000-node modal airframe with 2 000 modes would otherwise hold 1.9 GB.
pub const MAX_RECOVERY_ENTRIES: usize = 50_000_000;
/// Largest imported matrix or DOF-map file read, bytes (512 MiB: an OP4 ASCII file holds about
/// 25 bytes per stored entry, so ~20 million entries).
pub const MAX_MATRIX_FILE_BYTES: u64 = 512 * 1024 * 1024;
/// Most rows/columns of an imported (sparse) component matrix, before its Craig-Bampton
/// reduction: the sparse path never allocates `n × n`, but holds `T` (`n × (n_b + n_q)`).
pub const MAX_IMPORTED_DOFS: usize = 500_000;
/// Most stored entries of one imported matrix (16 bytes each with its row index: 320 MB).
pub const MAX_IMPORTED_NONZEROS: usize = 20_000_000;

/// Largest file an importer reads (`.f06`, `.pch`, `.bdf`, `.unv`), bytes (4 GiB: the print file
/// of a 100 000-grid airframe with 200 modes is about 2 GB). Read line by line, never held.
pub const MAX_IMPORT_BYTES: u64 = 4 * 1024 * 1024 * 1024;
/// Longest line an importer accepts, bytes (the formats' records are 80 or 132 columns; free-field
/// bulk data may run longer).
pub const MAX_IMPORT_LINE_BYTES: usize = 64 * 1024;
/// Most grids (nodes) an importer keeps the positions of.
pub const MAX_IMPORT_GRIDS: usize = 2_000_000;
/// Most mode-shape values an importer keeps (`modes × grids × 6`, 8 bytes each: 240 MB).
pub const MAX_IMPORT_SHAPE_VALUES: usize = 30_000_000;
/// Most rows of an eigenvalue table and most modes of a file an importer reads.
pub const MAX_IMPORT_MODES: usize = 100_000;
/// Most samples of one measured function (universal file dataset 58).
pub const MAX_IMPORT_SAMPLES: usize = 50_000_000;

/// The size of a scenario's model, as counted before assembly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelSize {
    /// Coordinates of the assembled model, before constraints remove slave DOFs (an upper bound).
    pub coordinates: usize,
    /// Upper bound of the number of states of an analysis (`2 × coordinates`, at most
    /// [`MAX_STATES`]).
    pub states: usize,
    /// Inputs a study may drive at once (the scenario's inputs plus its rotors).
    pub inputs: usize,
    /// Outputs.
    pub outputs: usize,
}

fn too_big(path: impl Into<String>, what: &str, n: usize, max: usize) -> ScenarioError {
    ScenarioError {
        path: path.into(),
        reason: format!("{n} {what}, at most {max}{}", ratio(n as f64, max as f64)),
    }
}

/// ` (12 x the limit)` when the excess is at least twice the limit.
fn ratio(n: f64, max: f64) -> String {
    let r = n / max;
    if r >= 2.0 && r.is_finite() {
        format!(
            " ({} x the limit)",
            crate::model::validate::fmt_num(r.round())
        )
    } else {
        String::new()
    }
}

fn list(path: String, what: &str, n: usize) -> Result<(), ScenarioError> {
    if n > MAX_LIST_LEN {
        return Err(too_big(path, what, n, MAX_LIST_LEN));
    }
    Ok(())
}

/// One quantity of a request against its limit; `reason` words the refusal.
struct Limit<'a> {
    value: f64,
    max: f64,
    reason: Box<dyn Fn() -> String + 'a>,
}

impl<'a> Limit<'a> {
    /// A count against its limit, refused as "`n` `what`, at most `max`" ([`too_big`]).
    fn count(what: &'a str, n: usize, max: usize) -> Self {
        Self {
            value: n as f64,
            max: max as f64,
            reason: Box::new(move || too_big("", what, n, max).reason),
        }
    }
}

/// The first of `limits` (in order) that its quantity exceeds, as an error at `path`.
fn check_limits(path: &str, limits: &[Limit<'_>]) -> Result<(), ScenarioError> {
    match limits.iter().find(|l| l.value > l.max) {
        Some(l) => Err(ScenarioError {
            path: path.into(),
            reason: (l.reason)(),
        }),
        None => Ok(()),
    }
}

/// Nodes a component will have (a beam's FE nodes; a seat at most 8).
fn component_nodes(spec: &ComponentSpec) -> usize {
    match spec {
        ComponentSpec::Beam(b) => b
            .stations
            .len()
            .saturating_sub(1)
            .saturating_mul(b.elements_per_segment.max(1))
            .saturating_add(1),
        ComponentSpec::Modal(m) => m.nodes.len(),
        ComponentSpec::Lumped(l) => l.nodes.len(),
        ComponentSpec::Seat(_) => 8,
        ComponentSpec::Superelement(s) => s.nodes.len(),
    }
}

/// Physical DOFs of a component before reduction and its coordinates after it.
fn component_size(spec: &ComponentSpec) -> (usize, usize) {
    match spec {
        ComponentSpec::Beam(b) => {
            let segments = b.stations.len().saturating_sub(1);
            let fe_nodes = segments
                .saturating_mul(b.elements_per_segment.max(1))
                .saturating_add(1);
            let dofs = fe_nodes.saturating_mul(6);
            let coords = match &b.reduction {
                ReductionSpec::None => dofs,
                ReductionSpec::CraigBampton {
                    boundary, modes, ..
                } => {
                    let nb = boundary.len().saturating_mul(6).min(dofs);
                    let interior = dofs - nb;
                    nb + modes.map_or(interior, |m| m.min(interior))
                }
            };
            (dofs, coords)
        }
        ComponentSpec::Modal(m) => {
            let n = usize::from(m.free) * 6 + m.modes.len();
            (n, n)
        }
        ComponentSpec::Lumped(l) => {
            let n = l
                .nodes
                .iter()
                .map(|nd| match nd.dofs {
                    DofSet::All => 6,
                    DofSet::Translations => 3,
                    DofSet::Z => 1,
                })
                .sum();
            (n, n)
        }
        // A seat network: at most 8 nodes of 6 DOFs (floor, seat, pad and the occupant's masses).
        ComponentSpec::Seat(_) => (48, 48),
        ComponentSpec::Superelement(s) => (s.stiffness.len(), s.stiffness.len()),
    }
}

/// Checks the lengths of the scenario's lists against [`MAX_LIST_LEN`] and [`MAX_CHANNELS`]:
/// what bounds the time of [`super::validate::validate`] (which compares names pairwise).
pub fn check_list_sizes(spec: &VehicleSpec) -> Result<(), ScenarioError> {
    let engines = spec.operation.as_ref().map_or(0, |o| o.rotors.len());
    for (path, what, n) in [
        ("components", "components", spec.components.len()),
        ("connections", "connections", spec.connections.len()),
        ("bases", "bases", spec.bases.len()),
        ("inputs", "inputs", spec.inputs.len()),
        ("outputs", "outputs", spec.outputs.len()),
        ("operation.rotors", "rotors", engines),
    ] {
        list(path.into(), what, n)?;
    }
    let inputs = spec.inputs.len().saturating_add(engines);
    if inputs > MAX_CHANNELS {
        return Err(too_big(
            if engines > spec.inputs.len() {
                "operation.rotors"
            } else {
                "inputs"
            },
            "inputs and rotors",
            inputs,
            MAX_CHANNELS,
        ));
    }
    if spec.outputs.len() > MAX_CHANNELS {
        return Err(too_big(
            "outputs",
            "outputs",
            spec.outputs.len(),
            MAX_CHANNELS,
        ));
    }
    for (i, c) in spec.components.iter().enumerate() {
        match &c.model {
            ComponentSpec::Beam(b) => {
                let p = format!("components[{i}].beam");
                list(format!("{p}.stations"), "stations", b.stations.len())?;
                list(
                    format!("{p}.point_masses"),
                    "point masses",
                    b.point_masses.len(),
                )?;
            }
            ComponentSpec::Modal(m) => {
                let p = format!("components[{i}].modal");
                list(format!("{p}.nodes"), "nodes", m.nodes.len())?;
                list(format!("{p}.modes"), "modes", m.modes.len())?;
            }
            ComponentSpec::Lumped(l) => {
                let p = format!("components[{i}].lumped");
                list(format!("{p}.nodes"), "nodes", l.nodes.len())?;
                list(format!("{p}.elements"), "elements", l.elements.len())?;
            }
            ComponentSpec::Seat(_) => {}
            ComponentSpec::Superelement(s) => {
                let p = format!("components[{i}].superelement");
                list(format!("{p}.nodes"), "nodes", s.nodes.len())?;
                list(format!("{p}.stiffness"), "matrix rows", s.stiffness.len())?;
                list(format!("{p}.mass"), "matrix rows", s.mass.len())?;
            }
        }
    }
    Ok(())
}

/// Checks the sizes of `spec` against every limit of this module (the list lengths of
/// [`check_list_sizes`] included); returns the counted size. Cheap (no matrix is built): call it
/// before assembly.
pub fn check_model_size(spec: &VehicleSpec) -> Result<ModelSize, ScenarioError> {
    check_list_sizes(spec)?;
    let engines = spec.operation.as_ref().map_or(0, |o| o.rotors.len());
    let mut coordinates = 6usize.saturating_mul(spec.bases.len());
    let mut nodes = spec.bases.len();
    for (i, c) in spec.components.iter().enumerate() {
        if let ComponentSpec::Modal(m) = &c.model {
            let p = format!("components[{i}].modal.modes");
            if m.modes.len() > MAX_MODES_PER_COMPONENT {
                return Err(too_big(p, "modes", m.modes.len(), MAX_MODES_PER_COMPONENT));
            }
            let entries: usize = m.modes.iter().map(|k| k.shape.len()).sum();
            if entries > MAX_LIST_LEN.saturating_mul(10) {
                return Err(too_big(p, "mode-shape entries", entries, MAX_LIST_LEN * 10));
            }
        }
        let (dofs, coords) = component_size(&c.model);
        if dofs > MAX_COMPONENT_DOFS {
            return Err(too_big(
                format!("components[{i}]"),
                &format!("DOFs in component '{}' before reduction", c.name),
                dofs,
                MAX_COMPONENT_DOFS,
            ));
        }
        coordinates = coordinates.saturating_add(coords);
        nodes = nodes.saturating_add(component_nodes(&c.model));
    }
    if coordinates > MAX_COORDINATES {
        return Err(too_big(
            "components",
            "coordinates in the assembled model",
            coordinates,
            MAX_COORDINATES,
        ));
    }
    let entries = nodes.saturating_mul(6).saturating_mul(coordinates);
    if entries > MAX_RECOVERY_ENTRIES {
        return Err(ScenarioError {
            path: "components".into(),
            reason: format!(
                "{nodes} nodes x 6 DOFs x {coordinates} coordinates = {entries} node-recovery entries, at most {MAX_RECOVERY_ENTRIES}{}",
                ratio(entries as f64, MAX_RECOVERY_ENTRIES as f64)
            ),
        });
    }
    let size = ModelSize {
        coordinates,
        states: coordinates.saturating_mul(2).min(MAX_STATES),
        inputs: spec.inputs.len().saturating_add(engines),
        outputs: spec.outputs.len(),
    };
    if let Some(op) = &spec.operation {
        check_response_size(
            "operation.analysis.points",
            size.states,
            size.inputs.max(1),
            size.outputs.max(1),
            op.analysis.points,
        )?;
    }
    Ok(size)
}

/// Checks that an assembled model of `coordinates` coordinates can be analysed: at most
/// [`MAX_STATES`] states (`2 ×` the coordinates). Assembly itself takes up to
/// [`MAX_COORDINATES`]; this is the loader's check before eigen-solutions.
pub fn check_assembled_size(coordinates: usize) -> Result<(), ScenarioError> {
    let states = coordinates.saturating_mul(2);
    if states > MAX_STATES {
        return Err(ScenarioError {
            path: "components".into(),
            reason: format!(
                "the assembled model has {coordinates} coordinates ({states} states), at most {} coordinates ({MAX_STATES} states) can be analysed (eigen-solutions cost O(states³)){}",
                MAX_STATES / 2,
                ratio(states as f64, MAX_STATES as f64)
            ),
        });
    }
    Ok(())
}

/// Checks one frequency response of `states` states, `inputs × outputs` channels on `points`
/// frequencies against [`MAX_FREQUENCY_POINTS`], [`MAX_RESPONSE_ENTRIES`] and
/// [`MAX_RESPONSE_WORK`]; `what` names the field or option that set the points
/// (`operation.analysis.points`, `--points`).
pub fn check_response_size(
    what: &str,
    states: usize,
    inputs: usize,
    outputs: usize,
    points: usize,
) -> Result<(), ScenarioError> {
    let entries = inputs.saturating_mul(outputs).saturating_mul(points);
    let work = points as f64 * (states as f64).powi(2);
    check_limits(
        what,
        &[
            Limit::count("frequency points", points, MAX_FREQUENCY_POINTS),
            Limit {
                value: entries as f64,
                max: MAX_RESPONSE_ENTRIES as f64,
                reason: Box::new(|| {
                    format!(
                        "{inputs} inputs x {outputs} outputs x {points} frequencies = {entries} response values, at most {MAX_RESPONSE_ENTRIES}{}",
                        ratio(entries as f64, MAX_RESPONSE_ENTRIES as f64)
                    )
                }),
            },
            Limit {
                value: work,
                max: MAX_RESPONSE_WORK,
                reason: Box::new(|| {
                    let most = (MAX_RESPONSE_WORK / (states as f64).powi(2).max(1.0)).floor();
                    format!(
                        "{points} frequencies on a {states}-state model is too much work (frequencies x states² = {}, at most {}): at most {} frequencies for this model",
                        crate::model::validate::fmt_num(work),
                        crate::model::validate::fmt_num(MAX_RESPONSE_WORK),
                        crate::model::validate::fmt_num(most)
                    )
                }),
            },
        ],
    )
}

/// Most samples of one transient simulation (the load CSV reader's row limit).
pub const MAX_SIMULATION_SAMPLES: usize = 10_000_000;
/// Most work of one transient simulation, samples × (states² + states × inputs) multiply-adds
/// (about a minute of a release build; an hour at 1 kHz of a 150-state model).
pub const MAX_SIMULATION_WORK: f64 = 1e11;

/// Checks one transient simulation of `states` states and `inputs` inputs over `samples`
/// samples keeping `kept` values per sample against [`MAX_SIMULATION_SAMPLES`],
/// [`MAX_RESPONSE_ENTRIES`] (values kept) and [`MAX_SIMULATION_WORK`]; `what` names the options.
pub fn check_simulation_size(
    what: &str,
    states: usize,
    inputs: usize,
    kept: usize,
    samples: usize,
) -> Result<(), ScenarioError> {
    let entries = kept.saturating_mul(samples);
    let (s, u) = (states as f64, inputs as f64);
    let work = samples as f64 * (s * s + s * u);
    check_limits(
        what,
        &[
            Limit::count("samples", samples, MAX_SIMULATION_SAMPLES),
            Limit {
                value: entries as f64,
                max: MAX_RESPONSE_ENTRIES as f64,
                reason: Box::new(|| {
                    format!(
                        "{samples} samples x {kept} kept signals = {entries} values, at most {MAX_RESPONSE_ENTRIES}{}: ask for fewer --output or a shorter --duration",
                        ratio(entries as f64, MAX_RESPONSE_ENTRIES as f64)
                    )
                }),
            },
            Limit {
                value: work,
                max: MAX_SIMULATION_WORK,
                reason: Box::new(|| {
                    format!(
                        "{samples} samples on a {states}-state model is too much work ({} multiply-adds, at most {})",
                        crate::model::validate::fmt_num(work),
                        crate::model::validate::fmt_num(MAX_SIMULATION_WORK)
                    )
                }),
            },
        ],
    )
}

/// Why a scenario's bytes were refused before parsing.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The reader failed.
    #[error("cannot read: {0}")]
    Io(#[from] std::io::Error),
    /// More than [`MAX_SCENARIO_BYTES`].
    #[error("{}: a scenario file is at most {} MiB", describe_size(*.0), MAX_SCENARIO_BYTES >> 20)]
    TooLarge(Option<u64>),
    /// A NUL byte: binary data, never JSON text.
    #[error("not a scenario (binary data: a NUL byte at byte {offset}, line {line})")]
    Binary {
        /// Byte offset.
        offset: u64,
        /// 1-based line.
        line: u64,
    },
    /// Bytes that are not UTF-8 (JSON text is UTF-8, RFC 8259 §8.1).
    #[error("not valid UTF-8 at byte {offset}, line {line} (JSON text is UTF-8)")]
    NotUtf8 {
        /// Byte offset.
        offset: u64,
        /// 1-based line.
        line: u64,
    },
}

fn describe_size(bytes: Option<u64>) -> String {
    match bytes {
        Some(n) => format!("{n} bytes ({:.1} MiB)", n as f64 / 1048576.0),
        None => format!("more than {MAX_SCENARIO_BYTES} bytes and still not at its end"),
    }
}

/// Reads a scenario's text from `reader`, at most [`MAX_SCENARIO_BYTES`] bytes, in 64 KiB chunks:
/// a NUL byte or bytes that are not UTF-8 are refused as soon as they are read (`/dev/urandom`
/// within the first kilobyte), an endless or oversized stream after the limit (`/dev/zero`: at
/// byte 0), never holding more than the limit. `size_hint` (a regular file's length) refuses an
/// oversized file before reading it. A leading UTF-8 byte-order mark is dropped (RFC 8259 §8.1
/// lets a parser ignore it).
pub fn read_scenario_text(
    mut reader: impl std::io::Read,
    size_hint: Option<u64>,
) -> Result<String, ReadError> {
    if let Some(n) = size_hint
        && n > MAX_SCENARIO_BYTES
    {
        return Err(ReadError::TooLarge(Some(n)));
    }
    let mut buf: Vec<u8> = Vec::new();
    let mut chunk = vec![0u8; 64 * 1024];
    let mut checked = 0usize; // bytes of `buf` known to be complete UTF-8
    let mut lines = 1u64; // 1-based line of byte `checked`
    loop {
        let got = match reader.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(ReadError::Io(e)),
        };
        let new = chunk.get(..got).unwrap_or_default();
        if buf.len() as u64 + got as u64 > MAX_SCENARIO_BYTES {
            return Err(ReadError::TooLarge(None));
        }
        let start = buf.len();
        buf.extend_from_slice(new);
        if let Some(k) = new.iter().position(|&b| b == 0) {
            let offset = start + k;
            let line = lines + count_newlines(buf.get(checked..offset).unwrap_or_default());
            return Err(ReadError::Binary {
                offset: offset as u64,
                line,
            });
        }
        let tail = buf.get(checked..).unwrap_or_default();
        let valid = match std::str::from_utf8(tail) {
            Ok(_) => tail.len(),
            Err(e) if e.error_len().is_none() => e.valid_up_to(), // a sequence cut by the chunk
            Err(e) => {
                let offset = checked + e.valid_up_to();
                let line = lines + count_newlines(tail.get(..e.valid_up_to()).unwrap_or_default());
                return Err(ReadError::NotUtf8 {
                    offset: offset as u64,
                    line,
                });
            }
        };
        lines += count_newlines(tail.get(..valid).unwrap_or_default());
        checked += valid;
    }
    if checked < buf.len() {
        return Err(ReadError::NotUtf8 {
            offset: checked as u64,
            line: lines,
        });
    }
    let mut text = String::from_utf8(buf).map_err(|e| ReadError::NotUtf8 {
        offset: e.utf8_error().valid_up_to() as u64,
        line: lines,
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

fn count_newlines(b: &[u8]) -> u64 {
    b.iter().filter(|&&c| c == b'\n').count() as u64
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// The ratio is stated only for a large excess.
    #[test]
    fn excess_names_the_size_the_limit_and_the_ratio() {
        let e = too_big("components[0].modal.modes", "modes", 20_000, 2_000);
        assert_eq!(
            e.to_string(),
            "components[0].modal.modes: 20000 modes, at most 2000 (10 x the limit)"
        );
        assert_eq!(
            too_big("x", "modes", 2_001, 2_000).to_string(),
            "x: 2001 modes, at most 2000"
        );
    }

    /// Work and entry caps trip independently.
    #[test]
    fn response_size_caps_entries_and_work() {
        assert!(check_response_size("--points", 100, 2, 2, 1000).is_ok());
        let e = check_response_size("--points", 100, 5000, 60, 100).unwrap_err();
        assert!(e.reason.contains("response values"), "{e}");
        let e = check_response_size("--points", 2000, 1, 1, 100_000).unwrap_err();
        assert!(e.reason.contains("too much work"), "{e}");
        let e = check_response_size("--points", 10, 1, 1, 100_000_000).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("--points: 100000000 frequency points")
        );
    }

    /// The reader stops at the first NUL, at the first invalid byte, at the size cap, and drops a
    /// byte-order mark.
    #[test]
    fn reading_is_bounded_and_refuses_binary_early() {
        let zeros = std::io::repeat(0u8);
        assert!(matches!(
            read_scenario_text(zeros, None),
            Err(ReadError::Binary { offset: 0, line: 1 })
        ));
        let spaces = std::io::repeat(b' ');
        assert!(matches!(
            read_scenario_text(spaces, None),
            Err(ReadError::TooLarge(_))
        ));
        assert!(matches!(
            read_scenario_text(&b"{}"[..], Some(3 << 30)),
            Err(ReadError::TooLarge(_))
        ));
        let bad = b"{\n\n \xff}";
        assert!(matches!(
            read_scenario_text(&bad[..], None),
            Err(ReadError::NotUtf8 { offset: 4, line: 3 })
        ));
        let bom = "\u{feff}{\"version\": 1}";
        assert_eq!(
            read_scenario_text(bom.as_bytes(), None).unwrap(),
            "{\"version\": 1}"
        );
        // a multi-byte character cut by the 64 KiB chunk boundary is not an error
        let mut long = " ".repeat(64 * 1024 - 1);
        long.push('é');
        assert_eq!(read_scenario_text(long.as_bytes(), None).unwrap(), long);
    }
}
