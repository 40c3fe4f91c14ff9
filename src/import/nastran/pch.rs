//! NASTRAN punch file (`.pch`) of normal-modes eigenvectors (`DISP(PUNCH)` in a modes run).
//!
//! Layout (MSC Nastran Reference Manual, "Punch output"; NASTRAN-95 User's Manual §2.3 case
//! control `DISPLACEMENT`): 80-column card images, columns 73–80 a sequence number. Per mode a
//! block of `$` comment cards — `$TITLE =`, `$SUBTITLE=`, `$LABEL =`, `$EIGENVECTOR`,
//! `$REAL OUTPUT`, `$SUBCASE ID = 1`, `$EIGENVALUE = λ MODE = n` — then per grid two cards,
//! `(I10,7X,A1,3E18.6,I8)` with grid, type `G`, T1 T2 T3 and a `-CONT-` card with R1 R2 R3.
//! NASTRAN-95 writes an extra first line `$  <TITLE>` (a banner without sequence number) and λ as
//! `E15.7` without scale factor (`0.1167100E+05`); MSC/NX write `1.1671004E+04`. Rigid-body
//! modes may have a negative λ. Scalar points (type `S`) have one value and no `-CONT-` card:
//! they are skipped. The punch holds λ only: no frequency, generalised mass or coordinates.
//! Complex output (`$REAL-IMAGINARY OUTPUT`, `$MAGNITUDE-PHASE OUTPUT`) is refused.

use std::collections::{BTreeMap, BTreeSet};

use super::GridVector;
use crate::import::ImportError;
use crate::import::lines::{LineSink, columns, fortran_real, integer};
use crate::model::budget::{MAX_IMPORT_MODES, MAX_IMPORT_SHAPE_VALUES};

/// One punched eigenvector.
#[derive(Clone, Debug, PartialEq)]
pub struct PunchMode {
    /// Mode number.
    pub mode: u32,
    /// Eigenvalue λ = ω², 1/s².
    pub eigenvalue: f64,
    /// Line of `$EIGENVALUE`.
    pub line: usize,
    /// Values per kept grid, with the line of the grid's first card.
    pub grids: BTreeMap<u64, (GridVector, usize)>,
    /// Number of grids punched (kept or not).
    pub rows: usize,
}

/// What a punch file holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Punch {
    /// File name.
    pub file: String,
    /// Modes in file order.
    pub modes: Vec<PunchMode>,
    /// Every grid punched.
    pub grids: BTreeSet<u64>,
}

/// Reader of a punch file ([`LineSink`]).
#[derive(Debug)]
pub struct PunchReader {
    out: Punch,
    /// A grid card waiting for its `-CONT-` card: grid, T1–T3, line.
    open: Option<(u64, [f64; 3], usize)>,
    keep: Option<BTreeSet<u64>>,
    values: usize,
    eigenvector_block: bool,
}

const NAMES: [&str; 6] = ["T1", "T2", "T3", "R1", "R2", "R3"];

impl PunchReader {
    /// A reader for `file`.
    pub fn new(file: &str) -> Self {
        Self {
            out: Punch {
                file: file.to_owned(),
                ..Punch::default()
            },
            open: None,
            keep: None,
            values: 0,
            eigenvector_block: false,
        }
    }

    /// Keep values only at these grids (the others are counted).
    pub fn keep_grids(mut self, grids: BTreeSet<u64>) -> Self {
        self.keep = Some(grids);
        self
    }

    fn err(&self, line: usize, field: impl Into<String>, reason: impl Into<String>) -> ImportError {
        ImportError::new(&self.out.file, line, field, reason)
    }

    /// The punch file's content, after the last line; a grid card without its `-CONT-` card or
    /// a mode with fewer grids than the first is a truncated file.
    pub fn finish(self) -> Result<Punch, ImportError> {
        if let Some((grid, _, line)) = self.open {
            let mode = self.out.modes.last().map_or(0, |m| m.mode);
            return Err(self.err(
                line,
                format!("mode {mode} grid {grid} R1 R2 R3"),
                "truncated: the file ends before this grid's -CONT- card",
            ));
        }
        if let Some(first) = self.out.modes.first() {
            for m in &self.out.modes {
                if m.rows != first.rows {
                    return Err(self.err(
                        m.line,
                        format!("$EIGENVALUE MODE = {}", m.mode),
                        format!(
                            "truncated or inconsistent: {} grids punched, mode {} has {}",
                            m.rows, first.mode, first.rows
                        ),
                    ));
                }
            }
        }
        Ok(self.out)
    }

    fn comment(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let upper = text.to_ascii_uppercase();
        if upper.starts_with("$EIGENVECTOR") {
            self.eigenvector_block = true;
        } else if upper.starts_with("$REAL-IMAG") || upper.starts_with("$MAGNITUDE-PHASE") {
            return Err(self.err(number, "output", "complex eigenvectors are not read"));
        } else if upper.starts_with("$DISPLACEMENTS") || upper.starts_with("$VELOCITY") {
            self.eigenvector_block = false;
        } else if upper.starts_with("$EIGENVALUE") {
            self.close_check(number)?;
            let body = columns(text, 0, 72);
            let lam_s = body
                .split('=')
                .nth(1)
                .and_then(|s| s.split_whitespace().next())
                .unwrap_or("");
            let eigenvalue = fortran_real(lam_s).ok_or_else(|| {
                self.err(
                    number,
                    "$EIGENVALUE",
                    format!("'{lam_s}' is not a finite number"),
                )
            })?;
            let mode = body
                .split("MODE =")
                .nth(1)
                .and_then(|s| s.split_whitespace().next())
                .and_then(integer)
                .and_then(|m| u32::try_from(m).ok())
                .ok_or_else(|| self.err(number, "$EIGENVALUE MODE", "no mode number"))?;
            if self.out.modes.len() >= MAX_IMPORT_MODES {
                return Err(self.err(number, "$EIGENVALUE", "too many modes"));
            }
            if let Some(old) = self.out.modes.iter().find(|m| m.mode == mode) {
                return Err(self.err(
                    number,
                    "$EIGENVALUE MODE",
                    format!("mode {mode} punched twice (also line {})", old.line),
                ));
            }
            self.eigenvector_block = true;
            self.out.modes.push(PunchMode {
                mode,
                eigenvalue,
                line: number,
                grids: BTreeMap::new(),
                rows: 0,
            });
        }
        Ok(())
    }

    fn close_check(&self, number: usize) -> Result<(), ImportError> {
        if let Some((grid, _, line)) = self.open {
            return Err(self.err(
                line,
                format!("grid {grid} R1 R2 R3"),
                format!("no -CONT- card (line {number} starts something else)"),
            ));
        }
        Ok(())
    }

    fn values3(
        &self,
        number: usize,
        text: &str,
        grid: u64,
        first: usize,
    ) -> Result<[f64; 3], ImportError> {
        let mode = self.out.modes.last().map_or(0, |m| m.mode);
        let body = columns(text, 18, 72);
        let t: Vec<&str> = body.split_whitespace().collect();
        if t.len() != 3 {
            return Err(self.err(
                number,
                format!(
                    "mode {mode} grid {grid} {}-{}",
                    NAMES[first],
                    NAMES[first + 2]
                ),
                format!("expected 3 values in columns 19-72, got {}", t.len()),
            ));
        }
        let mut v = [0.0; 3];
        for k in 0..3 {
            v[k] = fortran_real(t[k]).ok_or_else(|| {
                self.err(
                    number,
                    format!("mode {mode} grid {grid} {}", NAMES[first + k]),
                    format!("'{}' is not a finite number", t[k]),
                )
            })?;
        }
        Ok(v)
    }

    fn data(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        if text.starts_with("-CONT-") {
            let Some((grid, t, line)) = self.open.take() else {
                return Err(self.err(number, "-CONT-", "a -CONT- card without its grid card"));
            };
            let r = self.values3(number, text, grid, 3)?;
            let keep = self.keep.as_ref().is_none_or(|k| k.contains(&grid));
            if keep && self.values + 6 > MAX_IMPORT_SHAPE_VALUES {
                return Err(self.err(
                    number,
                    "eigenvector",
                    format!(
                        "more than {MAX_IMPORT_SHAPE_VALUES} shape values: name the grids to keep"
                    ),
                ));
            }
            let file = self.out.file.clone();
            let Some(m) = self.out.modes.last_mut() else {
                return Ok(());
            };
            m.rows += 1;
            if keep {
                let u = [t[0], t[1], t[2], r[0], r[1], r[2]];
                if let Some((_, old)) = m.grids.insert(grid, (u, line)) {
                    return Err(ImportError::new(
                        &file,
                        line,
                        format!("mode {} grid {grid}", m.mode),
                        format!("punched twice (also line {old})"),
                    ));
                }
                self.values += 6;
            }
            return Ok(());
        }
        self.close_check(number)?;
        let grid_s = columns(text, 0, 10);
        let Some(grid) = integer(grid_s) else {
            return Err(self.err(
                number,
                "grid (columns 1-10)",
                format!("'{}' is not a grid number", grid_s.trim()),
            ));
        };
        if self.out.modes.is_empty() {
            return Err(self.err(number, "grid card", "data before any $EIGENVALUE card"));
        }
        match columns(text, 10, 18).trim() {
            "G" => {
                let t = self.values3(number, text, grid, 0)?;
                self.out.grids.insert(grid);
                self.open = Some((grid, t, number));
            }
            "S" => {}
            other => {
                return Err(self.err(
                    number,
                    format!("grid {grid} type (column 18)"),
                    format!("'{other}' is neither G nor S"),
                ));
            }
        }
        Ok(())
    }
}

impl LineSink for PunchReader {
    fn line(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        if text.trim().is_empty() {
            return Ok(());
        }
        if text.starts_with('$') {
            return self.comment(number, text);
        }
        if !self.eigenvector_block {
            return Ok(());
        }
        self.data(number, text)
    }
}

/// Read a punch file from a string.
pub fn read_pch_str(file: &str, text: &str) -> Result<Punch, ImportError> {
    let mut r = PunchReader::new(file);
    crate::import::lines::feed_str(&mut r, file, text)?;
    r.finish()
}
