//! Universal files (UFF/UNV, ASCII): the datasets of a modal test or an FE model's modes.
//!
//! Layout (SDRC I-DEAS / Siemens "Universal File Datasets Summary"): each dataset is enclosed by
//! lines holding `-1` in columns 1–6; the line after the opening `-1` holds the dataset number
//! (`I6`; a `b` after it marks a binary dataset, not read). Read here:
//!
//! - **164** (units): record 1 `I10, 20A1, I10` (code, description, temperature mode), record 2
//!   `3D25.17` the factors length, force, temperature "for converting universal file units to
//!   SI" (SI values = file values / factor), record 3 the temperature offset.
//! - **15** (nodes, single precision): `4I10, 1P3E13.5` — label, definition system, displacement
//!   system, colour, x, y, z.
//! - **2411** (nodes, double precision): record 1 `4I10` (label, export system, displacement
//!   system, colour), record 2 `1P3D25.16` (x, y, z).
//! - **55** (data at nodes), analysis type 2 (normal mode): records 1–5 text; record 6 `6I10`
//!   (model type, analysis type, data characteristic, specific data type, data type, values per
//!   node NDV: 3 translations or 6); record 7 `4I10` (integer count, real count, load case, mode
//!   number); record 8 `4E13.5` (frequency Hz, modal mass, viscous and hysteretic damping ratio);
//!   then per node record 9 `I10` (node) and record 10 `6E13.5` (NDV values). Other analysis
//!   types (complex modes, frequency response) are skipped and counted.
//! - **58** (function at a nodal DOF): records 1–5 text; record 6 `2(I5,I10),2(1X,10A1,I10,I4)`
//!   (function type: 1 time response, 4 FRF, 5 transmissibility, 6 coherence…; response and
//!   reference entity, node and direction); record 7 `3I10,3E13.5` (ordinate data type 2/4
//!   real single/double, 5/6 complex single/double; number of points; abscissa spacing 1 even,
//!   0 uneven; minimum; increment; z value); records 8–11 axis descriptions; record 12 the data, `6E13.5` per line
//!   (single precision) or `4E20.12` (double), `(x, y)` pairs when uneven.
//!
//! Not read: coordinate systems (2420: a node in a system other than 0 is refused when used),
//! elements (2412), traces, binary datasets.

use std::collections::BTreeMap;

use super::ImportError;
use super::lines::{LineSink, columns, fortran_real};
use crate::model::budget::{
    MAX_IMPORT_GRIDS, MAX_IMPORT_MODES, MAX_IMPORT_SAMPLES, MAX_IMPORT_SHAPE_VALUES,
};

/// Dataset 164.
#[derive(Clone, Debug, PartialEq)]
pub struct Units {
    /// Units code (1: SI).
    pub code: i64,
    /// Description.
    pub description: String,
    /// Length, force, temperature factors (file units per SI unit).
    pub factors: [f64; 3],
    /// Line.
    pub line: usize,
}

/// A node of dataset 15 or 2411.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Position in its definition system.
    pub position: [f64; 3],
    /// Definition coordinate system.
    pub def_cs: i64,
    /// Displacement coordinate system.
    pub disp_cs: i64,
    /// Line.
    pub line: usize,
}

/// A normal mode of dataset 55.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// Mode number (record 7).
    pub mode: u32,
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Modal mass of the shape as written.
    pub modal_mass: f64,
    /// Viscous damping ratio.
    pub damping_viscous: f64,
    /// Hysteretic damping ratio.
    pub damping_hysteretic: f64,
    /// Values per node: 3 (translations) or 6.
    pub values_per_node: usize,
    /// Line of record 8 (frequency, modal mass, damping; record 7's until record 8 is read).
    pub line: usize,
    /// Values at the nodes (rotations 0 when NDV = 3), with the line of record 10.
    pub shape: BTreeMap<u64, ([f64; 6], usize)>,
}

/// A function of dataset 58.
#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    /// Record 1 (description).
    pub id1: String,
    /// Function type (record 6 field 1: 1 time response, 4 FRF, 5 transmissibility, 6 coherence,
    /// …).
    pub func_type: i64,
    /// Response node and direction (1..3 = +X..+Z, 4..6 rotations, negative: minus).
    pub response: (i64, i64),
    /// Reference node and direction.
    pub reference: (i64, i64),
    /// Ordinate data type (2, 4 real; 5, 6 complex).
    pub ordinate_type: i64,
    /// Specific data type of the abscissa (record 8 field 1: 17 = time, 18 = frequency; 0
    /// unknown).
    pub abscissa_spec: i64,
    /// Specific data type of the ordinate (record 9 field 1: 8 displacement, 11 velocity,
    /// 12 acceleration, 13 excitation force; 0 unknown).
    pub ordinate_spec: i64,
    /// Specific data type of the ordinate's denominator (record 10 field 1, for a ratio such as
    /// an FRF; 0 unknown or none).
    pub denominator_spec: i64,
    /// Abscissa minimum and increment (even spacing).
    pub abscissa: (f64, f64),
    /// Abscissa values when uneven.
    pub x: Option<Vec<f64>>,
    /// Ordinates: real values, or `[re, im]` interleaved when complex.
    pub y: Vec<f64>,
    /// Line of record 1 (record `r` is on line `line + r - 1`).
    pub line: usize,
}

impl Function {
    /// The line of record `r` (from 1).
    pub fn record_line(&self, r: usize) -> usize {
        self.line + r - 1
    }

    /// Whether the ordinate is complex.
    pub fn is_complex(&self) -> bool {
        matches!(self.ordinate_type, 5 | 6)
    }
}

/// What a universal file holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Uff {
    /// File name.
    pub file: String,
    /// Dataset 164.
    pub units: Option<Units>,
    /// Nodes (15, 2411).
    pub nodes: BTreeMap<u64, Node>,
    /// Normal modes (55, analysis type 2), file order.
    pub modes: Vec<Mode>,
    /// Functions (58).
    pub functions: Vec<Function>,
    /// Datasets skipped: number → count.
    pub skipped: BTreeMap<String, usize>,
}

#[derive(Debug)]
enum Dataset {
    Units(Vec<(usize, String)>),
    Nodes15,
    Nodes2411(Option<(u64, i64, i64, usize)>),
    Modal(ModalState),
    Function(FunctionState),
    Skip,
}

#[derive(Debug, Default)]
struct ModalState {
    record: usize,
    analysis: i64,
    data_type: i64,
    ndv: usize,
    node: Option<(u64, usize)>,
    mode: Option<Mode>,
}

#[derive(Debug, Default)]
struct FunctionState {
    record: usize,
    f: Option<Function>,
    n: usize,
    even: bool,
    values: Vec<f64>,
    last_short: Option<usize>,
}

/// Reader of a universal file ([`LineSink`]).
#[derive(Debug)]
pub struct UffReader {
    out: Uff,
    /// `None` outside a dataset; `Some(None)` after `-1` before the number.
    current: Option<Option<(String, usize, Dataset)>>,
    values: usize,
}

fn ints(s: &str) -> Option<Vec<i64>> {
    s.split_whitespace().map(|t| t.parse().ok()).collect()
}

fn reals(s: &str) -> Option<Vec<f64>> {
    s.split_whitespace().map(fortran_real).collect()
}

impl UffReader {
    /// A reader for `file`.
    pub fn new(file: &str) -> Self {
        Self {
            out: Uff {
                file: file.to_owned(),
                ..Uff::default()
            },
            current: None,
            values: 0,
        }
    }

    fn err(&self, line: usize, field: impl Into<String>, reason: impl Into<String>) -> ImportError {
        ImportError::new(&self.out.file, line, field, reason)
    }

    /// The file's content after the last line; a dataset without its closing `-1` is an error.
    pub fn finish(self) -> Result<Uff, ImportError> {
        if let Some(Some((number, line, _))) = &self.current {
            return Err(self.err(
                *line,
                format!("dataset {number}"),
                "truncated: the file ends before the dataset's closing -1",
            ));
        }
        Ok(self.out)
    }

    fn open(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let id = columns(text, 0, 6).trim().to_owned();
        if text.get(6..7) == Some("b") || text.trim_end().ends_with('b') && id.len() < 6 {
            return Err(self.err(
                number,
                format!("dataset {id}"),
                "binary datasets are not read",
            ));
        }
        let ds = match id.as_str() {
            "164" => Dataset::Units(Vec::new()),
            "15" => Dataset::Nodes15,
            "2411" => Dataset::Nodes2411(None),
            "55" => Dataset::Modal(ModalState::default()),
            "58" => Dataset::Function(FunctionState::default()),
            "" => return Err(self.err(number, "dataset number", "missing after -1")),
            _ => Dataset::Skip,
        };
        self.current = Some(Some((id, number, ds)));
        Ok(())
    }

    fn close(
        &mut self,
        number: usize,
        id: String,
        start: usize,
        ds: Dataset,
    ) -> Result<(), ImportError> {
        match ds {
            Dataset::Units(lines) => self.units(start, &lines)?,
            Dataset::Modal(m) => {
                if m.node.is_some() {
                    return Err(self.err(
                        number,
                        "dataset 55 record 10",
                        "node without its values",
                    ));
                }
                if let Some(mode) = m.mode {
                    if mode.shape.is_empty() {
                        return Err(self.err(start, "dataset 55", "a mode with no node values"));
                    }
                    if self.out.modes.len() >= MAX_IMPORT_MODES {
                        return Err(self.err(start, "dataset 55", "too many modes"));
                    }
                    self.out.modes.push(mode);
                } else if m.record < 8 {
                    if m.analysis == 2 || m.record < 6 {
                        return Err(self.err(number, "dataset 55", "truncated before record 8"));
                    }
                    *self
                        .out
                        .skipped
                        .entry(format!("55 (analysis type {})", m.analysis))
                        .or_default() += 1;
                }
            }
            Dataset::Function(f) => self.function_done(number, start, f)?,
            Dataset::Skip => *self.out.skipped.entry(id).or_default() += 1,
            Dataset::Nodes15 => {}
            Dataset::Nodes2411(pending) => {
                if let Some((node, ..)) = pending {
                    return Err(self.err(
                        number,
                        format!("dataset 2411 node {node} record 2"),
                        "missing (x, y, z)",
                    ));
                }
            }
        }
        Ok(())
    }

    fn units(&mut self, start: usize, lines: &[(usize, String)]) -> Result<(), ImportError> {
        let [(l1, r1), (l2, r2), ..] = lines else {
            return Err(self.err(start, "dataset 164", "needs records 1 and 2"));
        };
        let code = columns(r1, 0, 10).trim().parse().map_err(|_| {
            self.err(
                *l1,
                "dataset 164 record 1 field 1 (units code)",
                "not an integer",
            )
        })?;
        let f = reals(r2).filter(|v| v.len() == 3).ok_or_else(|| {
            self.err(
                *l2,
                "dataset 164 record 2 (length, force, temperature factors)",
                "expected 3 finite numbers",
            )
        })?;
        self.out.units = Some(Units {
            code,
            description: columns(r1, 10, 30).trim().to_owned(),
            factors: [f[0], f[1], f[2]],
            line: *l1,
        });
        Ok(())
    }

    fn add_node(
        &mut self,
        number: usize,
        id: u64,
        node: Node,
        ds: &str,
    ) -> Result<(), ImportError> {
        if self.out.nodes.len() >= MAX_IMPORT_GRIDS {
            return Err(self.err(number, ds, format!("more than {MAX_IMPORT_GRIDS} nodes")));
        }
        if let Some(old) = self.out.nodes.get(&id)
            && old.position != node.position
        {
            return Err(self.err(
                number,
                format!("{ds} node {id}"),
                format!("given twice, differently (also line {})", old.line),
            ));
        }
        self.out.nodes.insert(id, node);
        Ok(())
    }

    fn nodes15(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let t: Vec<&str> = text.split_whitespace().collect();
        if t.len() != 7 {
            return Err(self.err(
                number,
                "dataset 15 record",
                format!(
                    "expected 7 fields (label, 3 systems/colour, x, y, z), got {}",
                    t.len()
                ),
            ));
        }
        let i = ints(&t[..4].join(" "))
            .ok_or_else(|| self.err(number, "dataset 15 fields 1-4", "not integers"))?;
        let x = reals(&t[4..].join(" ")).ok_or_else(|| {
            self.err(
                number,
                "dataset 15 fields 5-7 (x, y, z)",
                "not finite numbers",
            )
        })?;
        let id = u64::try_from(i[0])
            .map_err(|_| self.err(number, "dataset 15 field 1 (label)", "negative"))?;
        self.add_node(
            number,
            id,
            Node {
                position: [x[0], x[1], x[2]],
                def_cs: i[1],
                disp_cs: i[2],
                line: number,
            },
            "dataset 15",
        )
    }

    fn nodes2411(
        &mut self,
        number: usize,
        text: &str,
        pending: &mut Option<(u64, i64, i64, usize)>,
    ) -> Result<(), ImportError> {
        match pending.take() {
            None => {
                let i = ints(text).filter(|v| v.len() == 4).ok_or_else(|| {
                    self.err(
                        number,
                        "dataset 2411 record 1",
                        "expected 4 integers (label, export system, displacement system, colour)",
                    )
                })?;
                let id = u64::try_from(i[0]).map_err(|_| {
                    self.err(number, "dataset 2411 record 1 field 1", "negative label")
                })?;
                *pending = Some((id, i[1], i[2], number));
            }
            Some((id, def_cs, disp_cs, line)) => {
                let x = reals(text).filter(|v| v.len() == 3).ok_or_else(|| {
                    self.err(
                        number,
                        format!("dataset 2411 node {id} record 2"),
                        "expected 3 finite coordinates",
                    )
                })?;
                self.add_node(
                    line,
                    id,
                    Node {
                        position: [x[0], x[1], x[2]],
                        def_cs,
                        disp_cs,
                        line,
                    },
                    "dataset 2411",
                )?;
            }
        }
        Ok(())
    }
}

impl UffReader {
    fn modal(&mut self, number: usize, text: &str, m: &mut ModalState) -> Result<(), ImportError> {
        m.record += 1;
        let rec = m.record;
        if rec <= 5 {
            return Ok(());
        }
        let field = |r: usize, what: &str| format!("dataset 55 record {r} ({what})");
        if rec == 6 {
            let v = ints(text).filter(|v| v.len() == 6).ok_or_else(|| {
                self.err(number, field(6, "model type, analysis type, data characteristic, specific data type, data type, values per node"), "expected 6 integers")
            })?;
            m.analysis = v[1];
            m.data_type = v[4];
            m.ndv = usize::try_from(v[5]).unwrap_or(0);
            if m.analysis == 2 {
                if m.data_type != 2 && m.data_type != 4 {
                    return Err(self.err(
                        number,
                        field(6, "data type"),
                        format!(
                            "{}: complex normal-mode data is not read (2 = real)",
                            m.data_type
                        ),
                    ));
                }
                if m.ndv != 3 && m.ndv != 6 {
                    return Err(self.err(
                        number,
                        field(6, "values per node"),
                        format!("{}: expected 3 or 6", v[5]),
                    ));
                }
            }
            return Ok(());
        }
        if m.analysis != 2 {
            return Ok(());
        }
        if rec == 7 {
            let v = ints(text).filter(|v| v.len() >= 4).ok_or_else(|| {
                self.err(
                    number,
                    field(7, "integer count, real count, load case, mode number"),
                    "expected 4 integers",
                )
            })?;
            let mode = u32::try_from(v[3])
                .map_err(|_| self.err(number, field(7, "mode number"), "out of range"))?;
            m.mode = Some(Mode {
                mode,
                freq_hz: 0.0,
                modal_mass: 0.0,
                damping_viscous: 0.0,
                damping_hysteretic: 0.0,
                values_per_node: m.ndv,
                line: number,
                shape: BTreeMap::new(),
            });
            return Ok(());
        }
        if rec == 8 {
            let v = reals(text).filter(|v| v.len() == 4).ok_or_else(|| {
                self.err(
                    number,
                    field(8, "frequency, modal mass, viscous and hysteretic damping"),
                    "expected 4 finite numbers",
                )
            })?;
            if let Some(mode) = m.mode.as_mut() {
                mode.freq_hz = v[0];
                mode.modal_mass = v[1];
                mode.damping_viscous = v[2];
                mode.damping_hysteretic = v[3];
                mode.line = number;
            }
            return Ok(());
        }
        match m.node.take() {
            None => {
                let n = text.trim().parse::<u64>().map_err(|_| {
                    self.err(
                        number,
                        field(9, "node"),
                        format!("'{}' is not a node label", text.trim()),
                    )
                })?;
                m.node = Some((n, number));
            }
            Some((node, _)) => {
                let mode_n = m.mode.as_ref().map_or(0, |x| x.mode);
                let t: Vec<&str> = text.split_whitespace().collect();
                if t.len() != m.ndv {
                    return Err(self.err(
                        number,
                        format!("dataset 55 mode {mode_n} node {node} record 10"),
                        format!("expected {} values, got {}", m.ndv, t.len()),
                    ));
                }
                let mut u = [0.0; 6];
                for (k, s) in t.iter().enumerate() {
                    u[k] = fortran_real(s).ok_or_else(|| {
                        self.err(
                            number,
                            format!("dataset 55 mode {mode_n} node {node} value {}", k + 1),
                            format!("'{s}' is not a finite number"),
                        )
                    })?;
                }
                if self.values + 6 > MAX_IMPORT_SHAPE_VALUES {
                    return Err(self.err(
                        number,
                        "dataset 55",
                        format!("more than {MAX_IMPORT_SHAPE_VALUES} shape values"),
                    ));
                }
                self.values += 6;
                if let Some(mode) = m.mode.as_mut()
                    && let Some((_, old)) = mode.shape.insert(node, (u, number))
                {
                    return Err(self.err(
                        number,
                        format!("dataset 55 mode {mode_n} node {node}"),
                        format!("given twice (also line {old})"),
                    ));
                }
            }
        }
        Ok(())
    }

    fn function(
        &mut self,
        number: usize,
        text: &str,
        s: &mut FunctionState,
    ) -> Result<(), ImportError> {
        s.record += 1;
        let rec = s.record;
        let field = |r: usize, what: &str| format!("dataset 58 record {r} ({what})");
        match rec {
            1 => {
                s.f = Some(Function {
                    id1: text.trim().to_owned(),
                    func_type: 0,
                    response: (0, 0),
                    reference: (0, 0),
                    ordinate_type: 0,
                    abscissa_spec: 0,
                    ordinate_spec: 0,
                    denominator_spec: 0,
                    abscissa: (0.0, 0.0),
                    x: None,
                    y: Vec::new(),
                    line: number,
                });
            }
            2..=5 => {}
            6 => {
                let int = |from: usize, to: usize, what: &str| -> Result<i64, ImportError> {
                    let c = columns(text, from, to).trim();
                    c.parse().map_err(|_| {
                        self.err(
                            number,
                            field(6, what),
                            format!("'{c}' is not an integer (columns {}-{to})", from + 1),
                        )
                    })
                };
                let ft = int(0, 5, "function type")?;
                let rn = int(41, 51, "response node")?;
                let rd = int(51, 55, "response direction")?;
                let fn_ = int(66, 76, "reference node").unwrap_or(0);
                let fd = int(76, 80, "reference direction").unwrap_or(0);
                if let Some(f) = s.f.as_mut() {
                    f.func_type = ft;
                    f.response = (rn, rd);
                    f.reference = (fn_, fd);
                }
            }
            7 => {
                let t: Vec<&str> = text.split_whitespace().collect();
                let bad = || {
                    self.err(
                        number,
                        field(
                            7,
                            "ordinate data type, points, spacing, minimum, increment, z",
                        ),
                        "expected 3 integers and 3 finite numbers",
                    )
                };
                if t.len() != 6 {
                    return Err(bad());
                }
                let i = ints(&t[..3].join(" ")).ok_or_else(bad)?;
                let r = reals(&t[3..].join(" ")).ok_or_else(bad)?;
                if !matches!(i[0], 2 | 4 | 5 | 6) {
                    return Err(self.err(
                        number,
                        field(7, "ordinate data type"),
                        format!("{}: expected 2, 4 (real) or 5, 6 (complex)", i[0]),
                    ));
                }
                let n = usize::try_from(i[1]).unwrap_or(usize::MAX);
                if n == 0 || n > MAX_IMPORT_SAMPLES {
                    return Err(self.err(
                        number,
                        field(7, "number of points"),
                        format!("{}: between 1 and {MAX_IMPORT_SAMPLES}", i[1]),
                    ));
                }
                s.n = n;
                s.even = i[2] == 1;
                if s.even && (r[1].is_nan() || r[1] <= 0.0) {
                    return Err(self.err(
                        number,
                        field(7, "abscissa increment"),
                        "must be > 0 for even spacing",
                    ));
                }
                if let Some(f) = s.f.as_mut() {
                    f.ordinate_type = i[0];
                    f.abscissa = (r[0], r[1]);
                }
            }
            8..=10 => {
                let spec = columns(text, 0, 10).trim().parse().unwrap_or(0);
                if let Some(f) = s.f.as_mut() {
                    match rec {
                        8 => f.abscissa_spec = spec,
                        9 => f.ordinate_spec = spec,
                        _ => f.denominator_spec = spec,
                    }
                }
            }
            11 => {}
            _ => {
                let (ot, even) = (s.f.as_ref().map_or(0, |f| f.ordinate_type), s.even);
                let per_line = match (ot, even) {
                    (6, false) => 3,
                    (4 | 6, _) => 4,
                    _ => 6,
                };
                if let Some(short) = s.last_short {
                    return Err(self.err(
                        short,
                        "dataset 58 record 12 (data)",
                        format!(
                            "a short line ({per_line} values expected on each line but the last)"
                        ),
                    ));
                }
                let v = reals(text).ok_or_else(|| {
                    self.err(number, "dataset 58 record 12 (data)", "not finite numbers")
                })?;
                if v.len() > per_line {
                    return Err(self.err(
                        number,
                        "dataset 58 record 12 (data)",
                        format!("{} values on a line, the format has {per_line}", v.len()),
                    ));
                }
                if v.len() < per_line {
                    s.last_short = Some(number);
                }
                if s.values.len() + v.len() > MAX_IMPORT_SAMPLES.saturating_mul(3) {
                    return Err(self.err(number, "dataset 58", "too many values"));
                }
                s.values.extend(v);
            }
        }
        Ok(())
    }

    fn function_done(
        &mut self,
        number: usize,
        start: usize,
        mut s: FunctionState,
    ) -> Result<(), ImportError> {
        let Some(mut f) = s.f.take() else {
            return Err(self.err(start, "dataset 58", "empty"));
        };
        if s.record < 12 {
            return Err(self.err(
                number,
                "dataset 58",
                format!(
                    "truncated: {} records, the data starts at record 12",
                    s.record
                ),
            ));
        }
        let per_point = if f.is_complex() { 2 } else { 1 } + usize::from(!s.even);
        let want = s.n * per_point;
        if s.values.len() != want {
            return Err(self.err(
                number,
                "dataset 58 record 12 (data)",
                format!(
                    "record 7 says {} points ({want} values), the data has {} values",
                    s.n,
                    s.values.len()
                ),
            ));
        }
        if s.even {
            f.y = std::mem::take(&mut s.values);
        } else {
            let mut x = Vec::with_capacity(s.n);
            let mut y = Vec::with_capacity(s.n * (per_point - 1));
            for chunk in s.values.chunks(per_point) {
                x.push(chunk[0]);
                y.extend_from_slice(&chunk[1..]);
            }
            f.x = Some(x);
            f.y = y;
        }
        self.out.functions.push(f);
        Ok(())
    }
}

impl LineSink for UffReader {
    fn line(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let delimiter = columns(text, 0, 6).trim() == "-1" && text.trim() == "-1";
        match self.current.take() {
            None => {
                if delimiter {
                    self.current = Some(None);
                } else if !text.trim().is_empty() {
                    return Err(self.err(
                        number,
                        "dataset",
                        "text outside a dataset (each starts and ends with a line '    -1')",
                    ));
                }
            }
            Some(None) => self.open(number, text)?,
            Some(Some((id, start, mut ds))) => {
                if delimiter {
                    return self.close(number, id, start, ds);
                }
                match &mut ds {
                    Dataset::Units(lines) => lines.push((number, text.to_owned())),
                    Dataset::Nodes15 => self.nodes15(number, text)?,
                    Dataset::Nodes2411(p) => self.nodes2411(number, text, p)?,
                    Dataset::Modal(m) => self.modal(number, text, m)?,
                    Dataset::Function(f) => self.function(number, text, f)?,
                    Dataset::Skip => {}
                }
                self.current = Some(Some((id, start, ds)));
            }
        }
        Ok(())
    }
}

/// Read a universal file from a string.
pub fn read_uff_str(file: &str, text: &str) -> Result<Uff, ImportError> {
    let mut r = UffReader::new(file);
    super::lines::feed_str(&mut r, file, text)?;
    r.finish()
}

/// The measured acceleration record of a universal file for the ISO 2631-1 rating: its dataset
/// 58 time responses (function type 1, real, evenly spaced), one per direction +X/+Y/+Z (−X…
/// negated) at one response node, as `t, ax, ay, az` would be in a CSV. Units must be SI
/// (dataset 164, if any); an ordinate typed other than acceleration (specific data type 12) or
/// unknown (0) is refused.
pub fn accel_record(uff: &Uff) -> Result<crate::iso2631::signal_csv::AccelRecord, ImportError> {
    let e =
        |line: usize, field: &str, reason: String| ImportError::new(&uff.file, line, field, reason);
    si_units(uff)?;
    let records: Vec<&Function> = uff.functions.iter().filter(|f| f.func_type == 1).collect();
    let Some(first) = records.first() else {
        return Err(e(
            0,
            "dataset 58",
            "no time response (function type 1) in the file".to_owned(),
        ));
    };
    let mut axes: [Option<Vec<f64>>; 3] = [None, None, None];
    for f in &records {
        let field = "dataset 58";
        if f.is_complex() || f.x.is_some() {
            return Err(e(
                f.line,
                field,
                "a time response must be real and evenly spaced".to_owned(),
            ));
        }
        if !matches!(f.ordinate_spec, 0 | 12) {
            return Err(e(
                f.record_line(9),
                "dataset 58 record 9 (ordinate specific data type)",
                format!("{}: not an acceleration (12)", f.ordinate_spec),
            ));
        }
        if f.response.0 != first.response.0 {
            return Err(e(
                f.record_line(6),
                "dataset 58 record 6 (response node)",
                format!(
                    "node {}, the first record is at node {}: one measurement point per file",
                    f.response.0, first.response.0
                ),
            ));
        }
        if f.abscissa != first.abscissa || f.y.len() != first.y.len() {
            return Err(e(
                f.record_line(7),
                "dataset 58 record 7",
                "the records' sampling differs".to_owned(),
            ));
        }
        let dir = f.response.1;
        let k = usize::try_from(dir.unsigned_abs()).unwrap_or(0);
        if !(1..=3).contains(&k) {
            return Err(e(
                f.record_line(6),
                "dataset 58 record 6 (response direction)",
                format!("{dir}: expected ±1, ±2, ±3 (X, Y, Z translation)"),
            ));
        }
        if axes[k - 1].is_some() {
            return Err(e(
                f.record_line(6),
                "dataset 58 record 6 (response direction)",
                format!("direction {dir} given twice"),
            ));
        }
        let sign = if dir < 0 { -1.0 } else { 1.0 };
        axes[k - 1] = Some(f.y.iter().map(|v| sign * v).collect());
    }
    let (t0, dt) = first.abscissa;
    Ok(crate::iso2631::signal_csv::AccelRecord {
        sample_rate_hz: 1.0 / dt,
        t0_s: t0,
        axes,
        resampled: false,
        dt_rel_std: 0.0,
    })
}

/// Refuses a file whose dataset 164 is not SI (length and force factors 1).
fn si_units(uff: &Uff) -> Result<(), ImportError> {
    match &uff.units {
        Some(u) if u.factors[0] != 1.0 || u.factors[1] != 1.0 => Err(ImportError::new(
            &uff.file,
            u.line,
            "dataset 164 (units)",
            format!("'{}': only SI files are read", u.description),
        )),
        _ => Ok(()),
    }
}

/// A measured frequency response of dataset 58: an FRF (function type 4) or a transmissibility
/// (type 5), `H(f) = response / reference` at the file's frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyFunction {
    /// File name.
    pub file: String,
    /// Line of record 1 (record `r` is on line `line + r - 1`).
    pub line: usize,
    /// Record 1 (description).
    pub label: String,
    /// Function type: 4 FRF, 5 transmissibility.
    pub function_type: i64,
    /// Response node and direction (1..3 = +X..+Z, 4..6 rotations, negative: minus).
    pub response: (i64, i64),
    /// Reference node and direction.
    pub reference: (i64, i64),
    /// Specific data type of the numerator (record 9: 8 displacement, 11 velocity,
    /// 12 acceleration; 0 unknown).
    pub numerator_spec: i64,
    /// Specific data type of the denominator (record 10: 12 acceleration, 13 excitation force;
    /// 0 unknown).
    pub denominator_spec: i64,
    /// Frequencies, Hz, increasing.
    pub frequencies_hz: Vec<f64>,
    /// `H` at each frequency.
    pub values: Vec<num_complex::Complex64>,
}

impl FrequencyFunction {
    /// The line of record `r` (from 1) of its dataset.
    pub fn record_line(&self, r: usize) -> usize {
        self.line + r - 1
    }

    /// "FRF" or "transmissibility".
    pub fn kind(&self) -> &'static str {
        if self.function_type == 5 {
            "transmissibility"
        } else {
            "FRF"
        }
    }
}

/// The file's measured FRFs and transmissibilities (dataset 58, function types 4 and 5), file
/// order. Each must be complex (ordinate data type 5 or 6: the phase is part of the response),
/// a function of frequency (record 8 specific data type 18, or 0 unknown), in SI units
/// (dataset 164), at non-negative increasing frequencies. Other functions (time responses,
/// coherence, …) are left out.
pub fn frequency_functions(uff: &Uff) -> Result<Vec<FrequencyFunction>, ImportError> {
    si_units(uff)?;
    let mut out = Vec::new();
    for f in uff
        .functions
        .iter()
        .filter(|f| matches!(f.func_type, 4 | 5))
    {
        out.push(frequency_function(&uff.file, f)?);
    }
    Ok(out)
}

fn frequency_function(file: &str, f: &Function) -> Result<FrequencyFunction, ImportError> {
    let e = |record: usize, what: &str, reason: String| {
        ImportError::new(
            file,
            f.record_line(record),
            format!("dataset 58 record {record} ({what})"),
            reason,
        )
    };
    if !f.is_complex() {
        return Err(e(
            7,
            "ordinate data type",
            format!(
                "{}: an FRF or transmissibility must be complex (5 or 6): its phase is part of the response",
                f.ordinate_type
            ),
        ));
    }
    if !matches!(f.abscissa_spec, 0 | 18) {
        return Err(e(
            8,
            "abscissa specific data type",
            format!("{}: not a frequency (18)", f.abscissa_spec),
        ));
    }
    let n = f.y.len() / 2;
    let frequencies_hz: Vec<f64> = match &f.x {
        Some(x) => x.clone(),
        None => (0..n)
            .map(|k| f.abscissa.0 + k as f64 * f.abscissa.1)
            .collect(),
    };
    if let Some(k) = (0..frequencies_hz.len())
        .find(|&k| frequencies_hz[k] < 0.0 || (k > 0 && frequencies_hz[k] <= frequencies_hz[k - 1]))
    {
        return Err(e(
            12,
            "data",
            format!(
                "frequency {} Hz (point {}): frequencies must be >= 0 and increasing",
                frequencies_hz[k],
                k + 1
            ),
        ));
    }
    let values =
        f.y.chunks_exact(2)
            .map(|c| num_complex::Complex64::new(c[0], c[1]))
            .collect();
    Ok(FrequencyFunction {
        file: file.to_owned(),
        line: f.line,
        label: f.id1.clone(),
        function_type: f.func_type,
        response: f.response,
        reference: f.reference,
        numerator_spec: f.ordinate_spec,
        denominator_spec: f.denominator_spec,
        frequencies_hz,
        values,
    })
}
