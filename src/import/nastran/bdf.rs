//! NASTRAN bulk data: `GRID` positions and the `CORD2R`/`CORD2C` coordinate systems they are
//! given in (MSC Nastran Quick Reference Guide, Bulk Data Entries `GRID`, `CORD2R`, `CORD2C`;
//! NASTRAN-95 User's Manual §2.4).
//!
//! Field formats ("Format of Bulk Data Entries"): small field (8-column fields, ten per line:
//! name, eight data fields, continuation), large field (name ending in `*`, four 16-column data
//! fields per line, continuation lines starting with `*`) and free field (comma separated).
//! Continuation lines start with `+` or `*` or have a blank first field. Lines before `CEND` are
//! the executive and case control; `BEGIN BULK` starts and `ENDDATA` ends the bulk data (a file
//! without them is read as bulk data throughout). `$` starts a comment.
//!
//! Kept: `GRID` (ID, CP, X1–X3, CD), `CORD2R`, `CORD2C` (CID, RID, A, B, C), `PARAM,WTMASS`.
//! Every other card is skipped; `CORD1*`, `CORD2S` and `CORD3G` are recorded so that a grid
//! using them is refused by name instead of placed wrongly.

use std::collections::BTreeMap;

use super::super::ImportError;
use super::super::lines::{LineSink, columns, integer, nastran_real};
use crate::model::budget::MAX_IMPORT_GRIDS;

/// A coordinate system's kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoordKind {
    /// Rectangular (`CORD2R`).
    Rectangular,
    /// Cylindrical `(r, θ in degrees, z)` (`CORD2C`).
    Cylindrical,
    /// A kind this reader does not evaluate (`CORD1R`, `CORD2S`, …), by card name.
    Unsupported(&'static str),
}

/// A `CORD2R`/`CORD2C` definition: origin `A`, a point `B` on the z axis, a point `C` in the xz
/// plane, all three in system `rid`.
#[derive(Clone, Debug, PartialEq)]
pub struct CoordCard {
    /// Kind.
    pub kind: CoordKind,
    /// System the points are given in (0: basic).
    pub rid: u64,
    /// A, B, C.
    pub points: [[f64; 3]; 3],
    /// Line of the card.
    pub line: usize,
}

/// A `GRID` card.
#[derive(Clone, Debug, PartialEq)]
pub struct GridCard {
    /// Coordinate system of the position (CP).
    pub cp: u64,
    /// Position in CP.
    pub x: [f64; 3],
    /// Displacement coordinate system (CD).
    pub cd: u64,
    /// Line of the card.
    pub line: usize,
}

/// A resolved coordinate system: origin and unit axes in the basic system.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Frame {
    kind: CoordKind,
    origin: [f64; 3],
    /// Rows: e1, e2, e3.
    axes: [[f64; 3]; 3],
}

/// The bulk data read from a file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BulkData {
    /// File name (for errors).
    pub file: String,
    /// Grids by ID.
    pub grids: BTreeMap<u64, GridCard>,
    /// Coordinate systems by ID.
    pub coords: BTreeMap<u64, CoordCard>,
    /// `PARAM,WTMASS` if given.
    pub wtmass: Option<f64>,
}

/// Reader of bulk data ([`LineSink`]).
#[derive(Debug)]
pub struct BulkReader {
    data: BulkData,
    card: Option<(usize, String, bool, Vec<String>)>,
    state: Section,
}

#[derive(Debug, PartialEq, Eq, Clone, Copy)]
enum Section {
    Unknown,
    CaseControl,
    Bulk,
    Done,
}

impl BulkReader {
    /// A reader for `file`.
    pub fn new(file: &str) -> Self {
        Self {
            data: BulkData {
                file: file.to_owned(),
                ..BulkData::default()
            },
            card: None,
            state: Section::Unknown,
        }
    }

    /// A reader of card images already inside the bulk data (the print file's echo).
    pub fn bulk_only(file: &str) -> Self {
        let mut r = Self::new(file);
        r.state = Section::Bulk;
        r
    }

    /// The bulk data, after the last line.
    pub fn finish(mut self) -> Result<BulkData, ImportError> {
        self.flush()?;
        Ok(self.data)
    }

    fn flush(&mut self) -> Result<(), ImportError> {
        if let Some((line, name, _, fields)) = self.card.take() {
            self.card_done(line, &name, &fields)?;
        }
        Ok(())
    }

    fn err(&self, line: usize, field: impl Into<String>, reason: impl Into<String>) -> ImportError {
        ImportError::new(&self.data.file, line, field, reason)
    }

    fn card_done(&mut self, line: usize, name: &str, f: &[String]) -> Result<(), ImportError> {
        let get = |i: usize| f.get(i).map_or("", |s| s.trim());
        let real = |i: usize, what: &str| -> Result<f64, ImportError> {
            let s = get(i);
            if s.is_empty() {
                return Ok(0.0);
            }
            nastran_real(s).ok_or_else(|| {
                self.err(
                    line,
                    format!("{name} {} field {} ({what})", get(0), i + 2),
                    format!("'{s}' is not a finite real number"),
                )
            })
        };
        let int = |i: usize, what: &str| -> Result<u64, ImportError> {
            let s = get(i);
            if s.is_empty() {
                return Ok(0);
            }
            integer(s).ok_or_else(|| {
                self.err(
                    line,
                    format!("{name} {} field {} ({what})", get(0), i + 2),
                    format!("'{s}' is not a non-negative integer"),
                )
            })
        };
        match name {
            "GRID" => {
                let id = int(0, "ID")?;
                if id == 0 {
                    return Err(self.err(line, "GRID field 2 (ID)", "missing or 0"));
                }
                let g = GridCard {
                    cp: int(1, "CP")?,
                    x: [real(2, "X1")?, real(3, "X2")?, real(4, "X3")?],
                    cd: int(5, "CD")?,
                    line,
                };
                if let Some(old) = self.data.grids.get(&id)
                    && (old.x != g.x || old.cp != g.cp || old.cd != g.cd)
                {
                    return Err(self.err(
                        line,
                        format!("GRID {id}"),
                        format!("given twice, differently (also line {})", old.line),
                    ));
                }
                if self.data.grids.len() >= MAX_IMPORT_GRIDS {
                    return Err(self.err(
                        line,
                        "GRID",
                        format!("more than {MAX_IMPORT_GRIDS} grids"),
                    ));
                }
                self.data.grids.insert(id, g);
            }
            "CORD2R" | "CORD2C" => {
                let cid = int(0, "CID")?;
                let mut points = [[0.0; 3]; 3];
                let labels = ["A1", "A2", "A3", "B1", "B2", "B3", "C1", "C2", "C3"];
                for (k, label) in labels.iter().enumerate() {
                    points[k / 3][k % 3] = real(2 + k, label)?;
                }
                let kind = if name == "CORD2R" {
                    CoordKind::Rectangular
                } else {
                    CoordKind::Cylindrical
                };
                self.data.coords.insert(
                    cid,
                    CoordCard {
                        kind,
                        rid: int(1, "RID")?,
                        points,
                        line,
                    },
                );
            }
            "CORD1R" | "CORD1C" | "CORD1S" | "CORD2S" | "CORD3G" => {
                let kind = CoordKind::Unsupported(match name {
                    "CORD1R" => "CORD1R",
                    "CORD1C" => "CORD1C",
                    "CORD1S" => "CORD1S",
                    "CORD2S" => "CORD2S",
                    _ => "CORD3G",
                });
                // CORD1* define two systems per card (fields 2 and 6).
                for i in [0usize, 4] {
                    if let Some(cid) = integer(get(i)).filter(|&c| c > 0) {
                        self.data.coords.insert(
                            cid,
                            CoordCard {
                                kind,
                                rid: 0,
                                points: [[0.0; 3]; 3],
                                line,
                            },
                        );
                    }
                    if !name.starts_with("CORD1") {
                        break;
                    }
                }
            }
            "PARAM" if get(0).eq_ignore_ascii_case("WTMASS") => {
                self.data.wtmass = Some(real(1, "V1")?);
            }
            _ => {}
        }
        Ok(())
    }

    fn start_or_continue(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let text = text.split('$').next().unwrap_or("");
        if text.trim().is_empty() {
            return Ok(());
        }
        let first = text.chars().next().unwrap_or(' ');
        let head = columns(text, 0, 8).trim();
        let continuation = first == '+'
            || first == '*'
            || (first == ',' && self.card.is_some())
            || (head.is_empty() && self.card.is_some() && !text.contains(','));
        let (name, fields, large) = split_fields(text, continuation, self.card_large());
        if continuation {
            if let Some((_, _, large, f)) = self.card.as_mut() {
                let per_line = if *large { 4 } else { 8 };
                while f.len() % per_line != 0 {
                    f.push(String::new());
                }
                f.extend(fields);
            }
            return Ok(());
        }
        self.flush()?;
        let name = name.to_ascii_uppercase();
        self.card = Some((number, name, large, fields));
        Ok(())
    }

    fn card_large(&self) -> bool {
        self.card.as_ref().is_some_and(|c| c.2)
    }
}

/// Split one line into its card name (empty for a continuation), data fields and whether it is
/// large field.
fn split_fields(text: &str, continuation: bool, open_large: bool) -> (String, Vec<String>, bool) {
    if text.contains(',') {
        let mut tokens = text.split(',').map(|s| s.trim().to_owned());
        let head = tokens.next().unwrap_or_default();
        let mut fields: Vec<String> = tokens.collect();
        // A trailing continuation marker (`+`, `+C1`, `*`) after eight data fields.
        if fields.len() > 8 {
            fields.truncate(8);
        }
        let large = head.ends_with('*');
        let name = head.trim_end_matches('*').to_owned();
        return (
            if continuation { String::new() } else { name },
            fields,
            large,
        );
    }
    let head = columns(text, 0, 8).trim().to_owned();
    let large = if continuation {
        open_large
    } else {
        head.ends_with('*')
    };
    let width = if large { 16 } else { 8 };
    let n = if large { 4 } else { 8 };
    let fields = (0..n)
        .map(|k| {
            columns(text, 8 + k * width, 8 + (k + 1) * width)
                .trim()
                .to_owned()
        })
        .collect();
    (head.trim_end_matches('*').to_owned(), fields, large)
}

impl LineSink for BulkReader {
    fn line(&mut self, number: usize, text: &str) -> Result<(), ImportError> {
        let upper = text.trim_start().to_ascii_uppercase();
        match self.state {
            Section::Done => return Ok(()),
            Section::CaseControl => {
                if upper.starts_with("BEGIN") && upper.contains("BULK") {
                    self.state = Section::Bulk;
                }
                return Ok(());
            }
            Section::Unknown if upper.starts_with("CEND") => {
                self.card = None;
                self.data.grids.clear();
                self.data.coords.clear();
                self.state = Section::CaseControl;
                return Ok(());
            }
            Section::Unknown if upper.starts_with("BEGIN") && upper.contains("BULK") => {
                self.card = None;
                self.state = Section::Bulk;
                return Ok(());
            }
            _ => {}
        }
        if upper.starts_with("ENDDATA") {
            self.flush()?;
            self.state = Section::Done;
            return Ok(());
        }
        if upper.starts_with("INCLUDE") {
            return Err(ImportError::new(
                &self.data.file,
                number,
                "INCLUDE",
                "INCLUDE statements are not followed: give the included file itself",
            ));
        }
        self.start_or_continue(number, text)
    }
}

impl BulkData {
    /// Position of grid `id` in the basic system, m (the file's length unit).
    pub fn basic_position(&self, id: u64) -> Result<[f64; 3], ImportError> {
        let g = self.grid(id)?;
        self.to_basic(g.cp, g.x, g.line, &format!("GRID {id} field 3 (CP)"), 0)
    }

    /// The rotation taking a vector in grid `id`'s displacement system (CD) to the basic system
    /// (rows: basic x, y, z); identity for CD = 0. A cylindrical CD gives the radial, tangential
    /// and axial directions at the grid.
    pub fn basic_from_displacement(&self, id: u64) -> Result<[[f64; 3]; 3], ImportError> {
        let g = self.grid(id)?;
        if g.cd == 0 {
            return Ok([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        }
        let field = format!("GRID {id} field 7 (CD)");
        let frame = self.frame(g.cd, g.line, &field, 0)?;
        let mut e = frame.axes;
        if frame.kind == CoordKind::Cylindrical {
            let p = self.basic_position(id)?;
            let d = sub(p, frame.origin);
            let (x, y) = (dot(d, frame.axes[0]), dot(d, frame.axes[1]));
            let th = y.atan2(x);
            let (s, c) = th.sin_cos();
            let er = add(scale(frame.axes[0], c), scale(frame.axes[1], s));
            let et = add(scale(frame.axes[0], -s), scale(frame.axes[1], c));
            e = [er, et, frame.axes[2]];
        }
        // Columns of the result are the CD axes in basic.
        Ok([
            [e[0][0], e[1][0], e[2][0]],
            [e[0][1], e[1][1], e[2][1]],
            [e[0][2], e[1][2], e[2][2]],
        ])
    }

    fn grid(&self, id: u64) -> Result<&GridCard, ImportError> {
        self.grids.get(&id).ok_or_else(|| {
            ImportError::new(
                &self.file,
                0,
                format!("GRID {id}"),
                format!("no such grid in the bulk data ({} grids)", self.grids.len()),
            )
        })
    }

    fn to_basic(
        &self,
        cid: u64,
        x: [f64; 3],
        line: usize,
        field: &str,
        depth: usize,
    ) -> Result<[f64; 3], ImportError> {
        if cid == 0 {
            return Ok(x);
        }
        let f = self.frame(cid, line, field, depth)?;
        let local = match f.kind {
            CoordKind::Cylindrical => {
                let (s, c) = x[1].to_radians().sin_cos();
                [x[0] * c, x[0] * s, x[2]]
            }
            _ => x,
        };
        let mut p = f.origin;
        for (k, axis) in f.axes.iter().enumerate() {
            p = add(p, scale(*axis, local[k]));
        }
        Ok(p)
    }

    fn frame(
        &self,
        cid: u64,
        line: usize,
        field: &str,
        depth: usize,
    ) -> Result<Frame, ImportError> {
        let err = |reason: String| ImportError::new(&self.file, line, field, reason);
        if depth > 32 {
            return Err(err(format!(
                "coordinate system {cid}: the RID chain does not end (a cycle?)"
            )));
        }
        let c = self
            .coords
            .get(&cid)
            .ok_or_else(|| err(format!("coordinate system {cid} is not defined")))?;
        if let CoordKind::Unsupported(card) = c.kind {
            return Err(err(format!(
                "coordinate system {cid} is a {card} (line {}), which this reader does not evaluate (CORD2R and CORD2C are read)",
                c.line
            )));
        }
        let here = format!("CORD {cid} (RID)");
        let [a, b, cc] = c.points;
        let a = self.to_basic(c.rid, a, c.line, &here, depth + 1)?;
        let b = self.to_basic(c.rid, b, c.line, &here, depth + 1)?;
        let cc = self.to_basic(c.rid, cc, c.line, &here, depth + 1)?;
        let bad = || {
            ImportError::new(
                &self.file,
                c.line,
                format!("CORD2 {cid}"),
                "points A, B, C are coincident or collinear",
            )
        };
        let e3 = unit(sub(b, a)).ok_or_else(bad)?;
        let e2 = unit(cross(e3, sub(cc, a))).ok_or_else(bad)?;
        let e1 = cross(e2, e3);
        Ok(Frame {
            kind: c.kind,
            origin: a,
            axes: [e1, e2, e3],
        })
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(a, a).sqrt();
    (n > 1e-12 && n.is_finite()).then(|| scale(a, 1.0 / n))
}

/// Read bulk data from a string.
pub fn read_bulk_str(file: &str, text: &str) -> Result<BulkData, ImportError> {
    let mut r = BulkReader::new(file);
    super::super::lines::feed_str(&mut r, file, text)?;
    r.finish()
}
