//! NASTRAN print file (`.f06`) of a normal-modes run (MSC Nastran SOL 103, NASTRAN-95 rigid
//! format 3): the REAL EIGENVALUES table, the grid-point weight generator and the printed real
//! eigenvectors, plus the GRID cards of the sorted bulk data echo.
//!
//! Layout (MSC Nastran Reference Manual, "Output Description"; NASTRAN-95 User's Manual §4,
//! "Output"): column 1 of every line is printer carriage control (`1` new page, `0` double space,
//! blank), so the text proper starts in column 2. Tables continue across pages (a page header
//! between rows). What is read:
//!
//! - **R E A L   E I G E N V A L U E S**: rows `MODE NO., EXTRACTION ORDER, EIGENVALUE, RADIAN
//!   FREQUENCY, CYCLIC FREQUENCY, GENERALIZED MASS, GENERALIZED STIFFNESS`. Givens/Householder
//!   print every root but compute vectors only for the requested ones: rows without a vector have
//!   generalised mass and stiffness `0.0`. A negative eigenvalue (a rigid-body mode with round-off)
//!   prints a positive cyclic frequency `√|λ|/2π`. The extraction order is not a mode number.
//! - **O U T P U T   F R O M   G R I D   P O I N T   W E I G H T   G E N E R A T O R**
//!   (`PARAM,GRDPNT`): the reference point, the 6×6 rigid-body mass matrix `MO` about it in the
//!   basic system (Fortran `D` exponents in NASTRAN-95), the transformation `S`, the mass and CG
//!   per direction (each row leaves out its own axis) and the inertia about the CG `I(S)`, whose
//!   off-diagonal terms are printed as `+Σ m Δx Δy` (the negative of the tensor's products), while
//!   `MO` has `−Σ m x y` in its rotational block.
//! - **R E A L   E I G E N V E C T O R   N O . n**: rows `POINT ID., TYPE, T1 … R3` (exact zeros
//!   print as `0.0`); scalar points (`S`) are skipped. The header before it carries the
//!   eigenvalue (`EIGENVALUE = 0.116710E+05 (CYCLIC FREQUENCY = 1.719389E+01 HZ)` in
//!   NASTRAN-95, `EIGENVALUE = …` and `CYCLES = …` in MSC Nastran).
//! - **S O R T E D   B U L K   D A T A   E C H O**: card images after the `n-` count, read by
//!   [`super::bdf`] for the grid positions when no bulk data file is given.

use std::collections::{BTreeMap, BTreeSet};

use super::GridVector;
use super::bdf::{BulkData, BulkReader};
use crate::import::ImportError;
use crate::import::lines::{LineSink, fortran_real, integer};
use crate::model::budget::{MAX_IMPORT_MODES, MAX_IMPORT_SHAPE_VALUES};

/// One row of the REAL EIGENVALUES table.
#[derive(Clone, Debug, PartialEq)]
pub struct EigenRow {
    /// Mode number.
    pub mode: u32,
    /// Eigenvalue λ = ω², 1/s² (may be slightly negative for a rigid-body mode).
    pub eigenvalue: f64,
    /// Cyclic frequency as printed, Hz (`√|λ|/2π`).
    pub freq_hz: f64,
    /// Generalised mass; `0.0` for a root without a vector.
    pub generalized_mass: f64,
    /// Generalised stiffness.
    pub generalized_stiffness: f64,
    /// Line.
    pub line: usize,
}

/// The grid-point weight generator's output.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightGenerator {
    /// Reference grid (0: the basic origin).
    pub reference_grid: u64,
    /// `MO`: rigid-body mass matrix about the reference point, basic system.
    pub mo: [[f64; 6]; 6],
    /// `S`: transformation to the principal mass axes (identity unless masses are directional).
    pub s: [[f64; 3]; 3],
    /// Mass per direction X, Y, Z.
    pub mass: [f64; 3],
    /// CG `[x, y, z]` per direction row (the row's own axis printed as 0).
    pub cg_rows: [[f64; 3]; 3],
    /// `I(S)` as printed (off-diagonals `+Σ m Δx Δy`).
    pub inertia_printed: [[f64; 3]; 3],
    /// Line of the heading.
    pub line: usize,
}

/// A printed real eigenvector.
#[derive(Clone, Debug, PartialEq)]
pub struct PrintedVector {
    /// Mode number.
    pub mode: u32,
    /// Eigenvalue of the header, if printed.
    pub eigenvalue: Option<f64>,
    /// Line of the header.
    pub line: usize,
    /// Values per grid (only the grids kept, see [`F06Reader::keep_grids`]).
    pub grids: BTreeMap<u64, (GridVector, usize)>,
    /// Number of grid rows read (kept or not).
    pub rows: usize,
}

/// What a print file holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct F06 {
    /// File name.
    pub file: String,
    /// REAL EIGENVALUES rows, in file order.
    pub eigenvalues: Vec<EigenRow>,
    /// Weight generator output (the first one printed).
    pub weight: Option<WeightGenerator>,
    /// Printed eigenvectors by mode number.
    pub vectors: BTreeMap<u32, PrintedVector>,
    /// The sorted bulk data echo (GRID and CORD2 cards), if printed.
    pub echo: Option<BulkData>,
    /// Grid IDs seen in eigenvector rows.
    pub vector_grids: BTreeSet<u64>,
}

#[derive(Debug, PartialEq, Clone, Copy)]
enum State {
    None,
    EigenTable,
    Weight(WeightPart, usize),
    VectorHeader,
    Vector(u32),
    Echo,
}

#[derive(Debug, PartialEq, Clone, Copy)]
enum WeightPart {
    Mo,
    S,
    Cg,
    Inertia,
    Rest,
}

/// Reader of a print file ([`LineSink`]).
#[derive(Debug)]
pub struct F06Reader {
    out: F06,
    state: State,
    pending_eigenvalue: Option<f64>,
    weight: Option<WeightGenerator>,
    echo: Option<BulkReader>,
    keep: Option<BTreeSet<u64>>,
    values: usize,
}

impl F06Reader {
    /// A reader for `file` keeping the eigenvector values of every grid.
    pub fn new(file: &str) -> Self {
        Self {
            out: F06 {
                file: file.to_owned(),
                ..F06::default()
            },
            state: State::None,
            pending_eigenvalue: None,
            weight: None,
            echo: None,
            keep: None,
            values: 0,
        }
    }

    /// Keep eigenvector values only at these grids (the others are counted, not stored).
    pub fn keep_grids(mut self, grids: BTreeSet<u64>) -> Self {
        self.keep = Some(grids);
        self
    }

    /// The print file's content, after the last line.
    pub fn finish(mut self) -> Result<F06, ImportError> {
        self.end_weight()?;
        if let Some(echo) = self.echo.take() {
            self.out.echo = Some(echo.finish()?);
        }
        Ok(self.out)
    }

    fn err(&self, line: usize, field: impl Into<String>, reason: impl Into<String>) -> ImportError {
        ImportError::new(&self.out.file, line, field, reason)
    }

    fn end_weight(&mut self) -> Result<(), ImportError> {
        if let Some(w) = self.weight.take() {
            if let State::Weight(part, _) = self.state
                && matches!(part, WeightPart::Mo | WeightPart::S | WeightPart::Cg)
            {
                return Err(self.err(
                    w.line,
                    "GRID POINT WEIGHT GENERATOR",
                    "the output ends before the inertia matrix I(S)",
                ));
            }
            if self.out.weight.is_none() {
                self.out.weight = Some(w);
            }
        }
        Ok(())
    }

    fn heading(&mut self, number: usize, spaced: &str) -> Result<bool, ImportError> {
        if spaced.contains("R E A L   E I G E N V A L U E S") {
            self.end_weight()?;
            self.state = State::EigenTable;
        } else if spaced.contains("W E I G H T   G E N E R A T O R") {
            self.end_weight()?;
            self.weight = Some(WeightGenerator {
                reference_grid: 0,
                mo: [[0.0; 6]; 6],
                s: [[0.0; 3]; 3],
                mass: [0.0; 3],
                cg_rows: [[0.0; 3]; 3],
                inertia_printed: [[0.0; 3]; 3],
                line: number,
            });
            self.state = State::Weight(WeightPart::Mo, 0);
        } else if spaced.contains("R E A L   E I G E N V E C T O R   N O") {
            self.end_weight()?;
            let n = spaced
                .rsplit('.')
                .next()
                .and_then(integer)
                .and_then(|n| u32::try_from(n).ok())
                .ok_or_else(|| self.err(number, "EIGENVECTOR NO.", "no mode number"))?;
            if !self.out.vectors.contains_key(&n) {
                if self.out.vectors.len() >= MAX_IMPORT_MODES {
                    return Err(self.err(number, "EIGENVECTOR", "too many vectors"));
                }
                self.out.vectors.insert(
                    n,
                    PrintedVector {
                        mode: n,
                        eigenvalue: self.pending_eigenvalue,
                        line: number,
                        grids: BTreeMap::new(),
                        rows: 0,
                    },
                );
            }
            self.state = State::Vector(n);
        } else if spaced.contains("S O R T E D   B U L K") {
            self.end_weight()?;
            self.echo = Some(BulkReader::bulk_only(&self.out.file));
            self.state = State::Echo;
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    fn eigen_row(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let t: Vec<&str> = text.split_whitespace().collect();
        if t.len() != 7 || integer(t[0]).is_none() || integer(t[1]).is_none() {
            return Ok(());
        }
        let names = [
            "MODE NO.",
            "EXTRACTION ORDER",
            "EIGENVALUE",
            "RADIAN FREQUENCY",
            "CYCLIC FREQUENCY",
            "GENERALIZED MASS",
            "GENERALIZED STIFFNESS",
        ];
        let mut v = [0.0; 7];
        for k in 2..7 {
            v[k] = fortran_real(t[k]).ok_or_else(|| {
                self.err(
                    number,
                    format!("REAL EIGENVALUES column {}", names[k]),
                    format!("'{}' is not a finite number", t[k]),
                )
            })?;
        }
        let mode = integer(t[0])
            .and_then(|m| u32::try_from(m).ok())
            .ok_or_else(|| self.err(number, "REAL EIGENVALUES column MODE NO.", "too large"))?;
        if self.out.eigenvalues.len() >= MAX_IMPORT_MODES {
            return Err(self.err(number, "REAL EIGENVALUES", "too many rows"));
        }
        if let Some(old) = self.out.eigenvalues.iter().find(|r| r.mode == mode) {
            return Err(self.err(
                number,
                "REAL EIGENVALUES column MODE NO.",
                format!("mode {mode} listed twice (also line {})", old.line),
            ));
        }
        self.out.eigenvalues.push(EigenRow {
            mode,
            eigenvalue: v[2],
            freq_hz: v[4],
            generalized_mass: v[5],
            generalized_stiffness: v[6],
            line: number,
        });
        Ok(())
    }

    fn vector_row(&mut self, n: u32, number: usize, text: &str) -> Result<(), ImportError> {
        let t: Vec<&str> = text.split_whitespace().collect();
        let Some(grid) = t.first().and_then(|s| integer(s)) else {
            return Ok(());
        };
        if t.get(1) == Some(&"S") {
            return Ok(());
        }
        if t.get(1) != Some(&"G") {
            return Ok(());
        }
        if t.len() != 8 {
            return Err(self.err(
                number,
                format!("EIGENVECTOR {n} grid {grid}"),
                format!("expected T1 T2 T3 R1 R2 R3, got {} values", t.len() - 2),
            ));
        }
        let mut u = [0.0; 6];
        for k in 0..6 {
            u[k] = fortran_real(t[2 + k]).ok_or_else(|| {
                self.err(
                    number,
                    format!(
                        "EIGENVECTOR {n} grid {grid} {}",
                        ["T1", "T2", "T3", "R1", "R2", "R3"][k]
                    ),
                    format!("'{}' is not a finite number", t[2 + k]),
                )
            })?;
        }
        self.out.vector_grids.insert(grid);
        let keep = self.keep.as_ref().is_none_or(|k| k.contains(&grid));
        let file = self.out.file.clone();
        let budget_hit = keep && self.values + 6 > MAX_IMPORT_SHAPE_VALUES;
        let Some(v) = self.out.vectors.get_mut(&n) else {
            return Ok(());
        };
        v.rows += 1;
        if keep {
            if budget_hit {
                return Err(ImportError::new(
                    &file,
                    number,
                    format!("EIGENVECTOR {n}"),
                    format!(
                        "more than {MAX_IMPORT_SHAPE_VALUES} shape values: name the grids to keep"
                    ),
                ));
            }
            if let Some((_, old)) = v.grids.insert(grid, (u, number)) {
                return Err(ImportError::new(
                    &file,
                    number,
                    format!("EIGENVECTOR {n} grid {grid}"),
                    format!("printed twice (also line {old})"),
                ));
            }
            self.values += 6;
        }
        Ok(())
    }

    fn weight_row(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let State::Weight(part, row) = self.state else {
            return Ok(());
        };
        let trimmed = text.trim();
        if trimmed.contains("REFERENCE POINT") {
            let g = trimmed.rsplit('=').next().and_then(integer);
            if let (Some(g), Some(w)) = (g, self.weight.as_mut()) {
                w.reference_grid = g;
            }
            return Ok(());
        }
        let next = |p| State::Weight(p, 0);
        if trimmed.starts_with("S -") || trimmed.contains("TRANSFORMATION MATRIX FOR SCALAR") {
            self.state = next(WeightPart::S);
            return Ok(());
        }
        if trimmed.contains("MASS AXIS SYSTEM") {
            self.state = next(WeightPart::Cg);
            return Ok(());
        }
        if trimmed.starts_with("I(S)") {
            self.state = next(WeightPart::Inertia);
            return Ok(());
        }
        if trimmed.starts_with("I(Q)") || trimmed.starts_with("Q -") {
            self.state = next(WeightPart::Rest);
            return Ok(());
        }
        let numbers = |s: &str| -> Option<Vec<f64>> {
            let inner = s.trim_matches(|c: char| c == '*' || c.is_whitespace());
            if inner.is_empty() {
                return None;
            }
            inner.split_whitespace().map(fortran_real).collect()
        };
        let field = |what: &str| format!("GRID POINT WEIGHT GENERATOR {what}");
        match part {
            WeightPart::Mo | WeightPart::S | WeightPart::Inertia => {
                if !trimmed.starts_with('*') || trimmed.starts_with("***") {
                    return Ok(());
                }
                let width = if part == WeightPart::Mo { 6 } else { 3 };
                let name = match part {
                    WeightPart::Mo => "MO",
                    WeightPart::S => "S",
                    _ => "I(S)",
                };
                let v = numbers(trimmed)
                    .filter(|v| v.len() == width)
                    .ok_or_else(|| {
                        self.err(
                            number,
                            field(&format!("{name} row {}", row + 1)),
                            format!("expected {width} finite numbers between '*'"),
                        )
                    })?;
                let Some(w) = self.weight.as_mut() else {
                    return Ok(());
                };
                if row >= width {
                    return Ok(());
                }
                for (j, x) in v.iter().enumerate() {
                    match part {
                        WeightPart::Mo => w.mo[row][j] = *x,
                        WeightPart::S => w.s[row][j] = *x,
                        _ => w.inertia_printed[row][j] = *x,
                    }
                }
                self.state = State::Weight(part, row + 1);
            }
            WeightPart::Cg => {
                let t: Vec<&str> = trimmed.split_whitespace().collect();
                let axis = match t.first() {
                    Some(&"X") => 0,
                    Some(&"Y") => 1,
                    Some(&"Z") => 2,
                    _ => return Ok(()),
                };
                let v: Option<Vec<f64>> = t.iter().skip(1).map(|s| fortran_real(s)).collect();
                let v = v.filter(|v| v.len() == 4).ok_or_else(|| {
                    self.err(
                        number,
                        field(&format!("MASS/C.G. row {}", t[0])),
                        "expected MASS X-C.G. Y-C.G. Z-C.G. as finite numbers",
                    )
                })?;
                if let Some(w) = self.weight.as_mut() {
                    w.mass[axis] = v[0];
                    w.cg_rows[axis] = [v[1], v[2], v[3]];
                }
            }
            WeightPart::Rest => {}
        }
        Ok(())
    }
}

/// The eigenvalue of a vector header line, NASTRAN-95 or MSC form.
fn header_eigenvalue(text: &str) -> Option<f64> {
    let rest = text.split("EIGENVALUE =").nth(1)?;
    fortran_real(rest.split_whitespace().next()?)
}

impl LineSink for F06Reader {
    fn line(&mut self, number: usize, raw: &str) -> Result<(), ImportError> {
        // Column 1 is carriage control.
        let text = raw.get(1..).unwrap_or("");
        if raw.starts_with('1') {
            // A page header follows; tables continue after it.
            return Ok(());
        }
        if self.heading(number, text)? {
            return Ok(());
        }
        if text.contains("EIGENVALUE =") && !matches!(self.state, State::Echo) {
            self.end_weight()?;
            self.pending_eigenvalue = header_eigenvalue(text);
            self.state = State::VectorHeader;
            return Ok(());
        }
        match self.state {
            State::EigenTable => self.eigen_row(number, text),
            State::Weight(..) => self.weight_row(number, text),
            State::Vector(n) => self.vector_row(n, number, text),
            State::Echo => {
                let card = echo_card(text);
                if text.trim() == "ENDDATA" {
                    self.state = State::None;
                }
                match (card, self.echo.as_mut()) {
                    (Some(c), Some(echo)) => echo.line(number, c),
                    _ => Ok(()),
                }
            }
            State::None | State::VectorHeader => Ok(()),
        }
    }
}

/// The card image of an echo line `      32-        GRID    1 …` (the text 8 columns after the
/// count's `-`).
fn echo_card(text: &str) -> Option<&str> {
    let dash = text.find('-')?;
    let count = text.get(..dash)?.trim();
    if count.is_empty() || !count.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    Some(text.get(dash + 1 + 8..).unwrap_or(""))
}

/// Read a print file from a string.
pub fn read_f06_str(file: &str, text: &str) -> Result<F06, ImportError> {
    let mut r = F06Reader::new(file);
    crate::import::lines::feed_str(&mut r, file, text)?;
    r.finish()
}
