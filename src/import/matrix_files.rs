//! Readers for the matrices of a Craig-Bampton component exported from an FE code: NASTRAN OP4
//! (ASCII, from `OUTPUT4 … FORMATTED`), MatrixMarket, and a DOF map that names each row.
//!
//! **OP4 ASCII** (MSC Nastran DMAP Programmer's Guide, OUTPUT4): per matrix a header
//! `NCOL NROW NF NTYPE NAME FMT` (`4I8, A8, format such as 1P,3E23.16`; `NROW < 0` marks the
//! BIGMAT variant; `NTYPE` 1 real single, 2 real double — complex types are refused), then for
//! each stored column a record `ICOL IROW NW` (3I8) followed by
//! - dense (`IROW > 0`): the values of rows `IROW, IROW+1, …`;
//! - sparse (`IROW = 0`): strings, each introduced by `IS = IROW + 65536 (L + 1)` (one
//!   integer; `L` the string's length in words) or, for BIGMAT, by two integers `L IROW`, and
//!   followed by its values of consecutive rows. `L` is not relied on (pyNastran 1.4.1 writes the
//!   column's word count there): a string's values run up to the next integer record.
//!
//! Columns may come in any order (pyNastran writes sparse columns out of order), each once. A
//! record with `ICOL > NCOL` closes the matrix. Values are read by the field width of the
//! header's format (`E23.16`: 23 characters, so `-1.25E+03-1.25E+03` touching fields are split
//! right) and may have a `D` exponent. Symmetric (`NF = 6`) matrices are stored in full.
//!
//! **MatrixMarket** (Boisvert, Pozo & Remington, *The Matrix Market Exchange Formats*, NIST
//! 1996): `%%MatrixMarket matrix coordinate|array real|integer general|symmetric`, comments `%`,
//! the size line, then `i j value` (1-based) or column-major values; `symmetric` stores the lower
//! triangle, mirrored here. `pattern`, `complex` and `skew-symmetric`/`hermitian` are refused.
//!
//! **DOF map** (this tool's own form, CSV): one line `grid,component` per matrix row in row
//! order, component 1–6 (NASTRAN's T1 T2 T3 R1 R2 R3); blank lines and lines starting `#` are
//! skipped, and a first line `grid,component` is a header.
//!
//! Every error names the file, the line and the field. Sizes are bounded by
//! [`crate::model::budget`] before anything is allocated for them.

use std::collections::BTreeMap;

use crate::dynamics::sparse::SparseMatrix;
use crate::model::budget::{MAX_IMPORTED_DOFS, MAX_IMPORTED_NONZEROS, MAX_MATRIX_FILE_BYTES};

/// A read failure: file, 1-based line (0: the file as a whole), field and reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {field}: {reason}")]
pub struct MatrixFileError {
    /// File name as given.
    pub file: String,
    /// Line (1-based; 0 = the whole file).
    pub line: usize,
    /// Field (e.g. "NROW", "value 3", "component").
    pub field: String,
    /// Why.
    pub reason: String,
}

/// One matrix read from a file.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedMatrix {
    /// Name (OP4 `NAME`; the file stem for MatrixMarket).
    pub name: String,
    /// The values.
    pub matrix: SparseMatrix,
    /// Declared symmetric (OP4 form 6, MatrixMarket `symmetric`).
    pub declared_symmetric: bool,
}

/// One row of a DOF map: NASTRAN grid id and component 1–6.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct GridDof {
    /// Grid id.
    pub grid: u64,
    /// Component 1–6 (T1 T2 T3 R1 R2 R3).
    pub component: u8,
}

/// Relative tolerance of the symmetry check: `|a_ij − a_ji| ≤ tol · max|a|`. An FE code's
/// symmetric matrix differs from its transpose by assembly round-off, ~1e-16 of its largest
/// entry (OP4 double precision prints 16 digits, MatrixMarket from scipy 17); 1e-9 leaves seven
/// orders of margin and still catches a matrix that is not symmetric in any physical sense.
pub const SYMMETRY_TOL: f64 = 1e-9;

struct Ctx<'a> {
    file: &'a str,
}
impl Ctx<'_> {
    fn err(
        &self,
        line: usize,
        field: impl Into<String>,
        reason: impl Into<String>,
    ) -> MatrixFileError {
        MatrixFileError {
            file: self.file.to_string(),
            line,
            field: field.into(),
            reason: reason.into(),
        }
    }
}

fn check_size(ctx: &Ctx<'_>, text: &str) -> Result<(), MatrixFileError> {
    if text.len() as u64 > MAX_MATRIX_FILE_BYTES {
        return Err(ctx.err(
            0,
            "file",
            format!("{} bytes, at most {MAX_MATRIX_FILE_BYTES}", text.len()),
        ));
    }
    Ok(())
}

fn check_dims(
    ctx: &Ctx<'_>,
    line: usize,
    nrows: usize,
    ncols: usize,
) -> Result<(), MatrixFileError> {
    for (what, n) in [("rows", nrows), ("columns", ncols)] {
        if n > MAX_IMPORTED_DOFS {
            return Err(ctx.err(
                line,
                what,
                format!("{n} {what}, at most {MAX_IMPORTED_DOFS}"),
            ));
        }
    }
    Ok(())
}

fn parse_float(ctx: &Ctx<'_>, line: usize, field: &str, s: &str) -> Result<f64, MatrixFileError> {
    let t = s.trim().replace(['D', 'd'], "E");
    let v: f64 = t.parse().map_err(|_| {
        ctx.err(
            line,
            field,
            format!(
                "'{}' is not a number",
                crate::model::message::sanitize(s.trim())
            ),
        )
    })?;
    if !v.is_finite() {
        return Err(ctx.err(line, field, format!("{v} is not finite")));
    }
    Ok(v)
}

fn parse_int(ctx: &Ctx<'_>, line: usize, field: &str, s: &str) -> Result<i64, MatrixFileError> {
    s.trim().parse().map_err(|_| {
        ctx.err(
            line,
            field,
            format!(
                "'{}' is not an integer",
                crate::model::message::sanitize(s.trim())
            ),
        )
    })
}

// ---------------------------------------------------------------- OP4 ASCII

/// Read every real matrix of an OP4 ASCII file.
pub fn read_op4(file: &str, text: &str) -> Result<Vec<NamedMatrix>, MatrixFileError> {
    let ctx = Ctx { file };
    check_size(&ctx, text)?;
    let lines: Vec<&str> = text.lines().collect();
    let mut pos = 0;
    let mut out = Vec::new();
    while pos < lines.len() {
        if lines[pos].trim().is_empty() {
            pos += 1;
            continue;
        }
        let (m, next) = read_op4_matrix(&ctx, &lines, pos)?;
        out.push(m);
        pos = next;
    }
    if out.is_empty() {
        return Err(ctx.err(0, "header", "no matrix in the file"));
    }
    Ok(out)
}

/// Header fields of one OP4 matrix.
struct Op4Header {
    ncol: usize,
    nrow: usize,
    form: i64,
    bigmat: bool,
    words_per_value: usize,
    name: String,
    width: usize,
    per_line: usize,
}

fn op4_header(ctx: &Ctx<'_>, line_no: usize, line: &str) -> Result<Op4Header, MatrixFileError> {
    let field = |a: usize, b: usize| line.get(a..b.min(line.len())).unwrap_or("");
    let ncol = parse_int(ctx, line_no, "NCOL", field(0, 8))?;
    let nrow = parse_int(ctx, line_no, "NROW", field(8, 16))?;
    let form = parse_int(ctx, line_no, "NF (form)", field(16, 24))?;
    let ntype = parse_int(ctx, line_no, "NTYPE", field(24, 32))?;
    let name = field(32, 40).trim().to_string();
    let fmt = line.get(40..).unwrap_or("").trim();
    let words_per_value = match ntype {
        1 => 1,
        2 => 2,
        3 | 4 => {
            return Err(ctx.err(
                line_no,
                "NTYPE",
                format!("{ntype} is complex; only real matrices (1, 2) are read"),
            ));
        }
        _ => return Err(ctx.err(line_no, "NTYPE", format!("{ntype} is not 1-4"))),
    };
    if ncol <= 0 {
        return Err(ctx.err(line_no, "NCOL", format!("{ncol} must be positive")));
    }
    if nrow == 0 {
        return Err(ctx.err(line_no, "NROW", "0 rows"));
    }
    let (per_line, width) = op4_format(ctx, line_no, fmt)?;
    let bigmat = nrow < 0;
    let (ncol, nrow) = (ncol as usize, nrow.unsigned_abs() as usize);
    check_dims(ctx, line_no, nrow, ncol)?;
    Ok(Op4Header {
        ncol,
        nrow,
        form,
        bigmat,
        words_per_value,
        name: crate::model::message::sanitize(&name),
        width,
        per_line,
    })
}

/// `1P,3E23.16` → (3, 23).
fn op4_format(ctx: &Ctx<'_>, line_no: usize, fmt: &str) -> Result<(usize, usize), MatrixFileError> {
    let spec = fmt
        .rsplit(',')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_uppercase();
    let bad = || {
        ctx.err(
            line_no,
            "format",
            format!(
                "'{}' is not a Fortran nEw.d format",
                crate::model::message::sanitize(fmt)
            ),
        )
    };
    let (n, rest) = spec.split_once(['E', 'D']).ok_or_else(bad)?;
    let w = rest.split('.').next().ok_or_else(bad)?;
    let n: usize = n.parse().map_err(|_| bad())?;
    let w: usize = w.parse().map_err(|_| bad())?;
    if n == 0 || w == 0 || w > 64 {
        return Err(bad());
    }
    Ok((n, w))
}

/// Is the line a record of integers only (a column header or a string header)?
fn integer_record(line: &str) -> Option<Vec<i64>> {
    let parts: Vec<&str> = line.split_whitespace().collect();
    if parts.is_empty() || parts.len() > 3 {
        return None;
    }
    parts.iter().map(|p| p.parse::<i64>().ok()).collect()
}

fn read_op4_matrix(
    ctx: &Ctx<'_>,
    lines: &[&str],
    start: usize,
) -> Result<(NamedMatrix, usize), MatrixFileError> {
    let h = op4_header(ctx, start + 1, lines[start])?;
    let mut entries: Vec<(usize, usize, f64)> = Vec::new();
    let mut pos = start + 1;
    let mut seen = vec![false; h.ncol];
    loop {
        let line_no = pos + 1;
        let Some(line) = lines.get(pos) else {
            return Err(ctx.err(
                line_no,
                "ICOL IROW NW",
                format!("file ends inside matrix '{}' (no closing record)", h.name),
            ));
        };
        let rec = integer_record(line)
            .filter(|r| r.len() == 3)
            .ok_or_else(|| {
                ctx.err(
                    line_no,
                    "ICOL IROW NW",
                    "expected a column record of three integers",
                )
            })?;
        let (icol, irow, nw) = (rec[0], rec[1], rec[2]);
        pos += 1;
        if icol > h.ncol as i64 {
            // closing record: one dummy value line follows
            if lines.get(pos).is_some_and(|l| integer_record(l).is_none()) {
                pos += 1;
            }
            break;
        }
        // Columns may come in any order (pyNastran 1.4.1 writes sparse ones out of order), but
        // each at most once.
        if icol < 1 || seen[icol as usize - 1] {
            return Err(ctx.err(
                line_no,
                "ICOL",
                format!("{icol}: columns must be 1..{} and each given once", h.ncol),
            ));
        }
        if irow < 0 || nw < 0 {
            return Err(ctx.err(line_no, "IROW/NW", "negative"));
        }
        let col = icol as usize - 1;
        seen[col] = true;
        if irow > 0 {
            let (vals, next) = op4_values(ctx, lines, pos, &h)?;
            let nv = vals.len();
            if nv as i64 != nw && (nv * h.words_per_value) as i64 != nw {
                return Err(ctx.err(
                    line_no,
                    "NW",
                    format!("{nw} words declared, {nv} values follow"),
                ));
            }
            push_run(ctx, line_no, &h, &mut entries, irow as usize, col, &vals)?;
            pos = next;
        } else {
            pos = op4_sparse_column(ctx, lines, pos, &h, col, &mut entries)?;
        }
    }
    let matrix = SparseMatrix::from_triplets(h.nrow, h.ncol, &entries)
        .map_err(|e| ctx.err(start + 1, "matrix", e.to_string()))?;
    Ok((
        NamedMatrix {
            name: h.name,
            matrix,
            declared_symmetric: h.form == 6,
        },
        pos,
    ))
}

/// The strings of one sparse column; returns the next line index.
fn op4_sparse_column(
    ctx: &Ctx<'_>,
    lines: &[&str],
    mut pos: usize,
    h: &Op4Header,
    col: usize,
    entries: &mut Vec<(usize, usize, f64)>,
) -> Result<usize, MatrixFileError> {
    while let Some(rec) = lines.get(pos).and_then(|l| integer_record(l)) {
        let line_no = pos + 1;
        // The string length (L in IS, or the BIGMAT L) is not trusted: pyNastran 1.4.1 writes
        // the column's word count there; the values run to the next integer record.
        let irow = match (rec.as_slice(), h.bigmat) {
            ([is], false) => is - 65536 * (is / 65536),
            ([_, irow], true) => *irow,
            ([_, _, _], _) => break, // next column record
            _ => {
                return Err(ctx.err(
                    line_no,
                    "IS",
                    format!(
                        "a {} string header has {} integer(s)",
                        if h.bigmat { "BIGMAT" } else { "sparse" },
                        if h.bigmat { 2 } else { 1 }
                    ),
                ));
            }
        };
        if irow < 1 {
            return Err(ctx.err(
                line_no,
                "IROW",
                format!("{irow} (from the string header) must be ≥ 1"),
            ));
        }
        let (vals, next) = op4_values(ctx, lines, pos + 1, h)?;
        push_run(ctx, line_no, h, entries, irow as usize, col, &vals)?;
        pos = next;
    }
    Ok(pos)
}

/// Value lines from `pos` up to the next integer record.
fn op4_values(
    ctx: &Ctx<'_>,
    lines: &[&str],
    mut pos: usize,
    h: &Op4Header,
) -> Result<(Vec<f64>, usize), MatrixFileError> {
    let mut vals = Vec::new();
    while let Some(line) = lines.get(pos) {
        if integer_record(line).is_some() || line.trim().is_empty() {
            break;
        }
        let chars: Vec<char> = line.trim_end().chars().collect();
        for (k, chunk) in chars.chunks(h.width).enumerate().take(h.per_line) {
            let s: String = chunk.iter().collect();
            if s.trim().is_empty() {
                continue;
            }
            vals.push(parse_float(ctx, pos + 1, &format!("value {}", k + 1), &s)?);
        }
        if chars.len() > h.width * h.per_line {
            return Err(ctx.err(
                pos + 1,
                "values",
                format!(
                    "line longer than {} fields of {} characters",
                    h.per_line, h.width
                ),
            ));
        }
        pos += 1;
    }
    Ok((vals, pos))
}

fn push_run(
    ctx: &Ctx<'_>,
    line_no: usize,
    h: &Op4Header,
    entries: &mut Vec<(usize, usize, f64)>,
    irow: usize,
    col: usize,
    vals: &[f64],
) -> Result<(), MatrixFileError> {
    if irow + vals.len() > h.nrow + 1 {
        return Err(ctx.err(
            line_no,
            "IROW",
            format!(
                "rows {irow}..{} exceed NROW = {}",
                irow + vals.len() - 1,
                h.nrow
            ),
        ));
    }
    if entries.len() + vals.len() > MAX_IMPORTED_NONZEROS {
        return Err(ctx.err(
            line_no,
            "values",
            format!("more than {MAX_IMPORTED_NONZEROS} stored entries"),
        ));
    }
    for (r, &v) in vals.iter().enumerate() {
        if v != 0.0 {
            entries.push((irow - 1 + r, col, v));
        }
    }
    Ok(())
}

// ---------------------------------------------------------------- MatrixMarket

/// Read a MatrixMarket file (`coordinate` or `array`, real or integer, general or symmetric).
pub fn read_matrix_market(file: &str, text: &str) -> Result<NamedMatrix, MatrixFileError> {
    let ctx = Ctx { file };
    check_size(&ctx, text)?;
    let mut lines = text.lines().enumerate();
    let (_, banner) = lines
        .next()
        .ok_or_else(|| ctx.err(1, "banner", "empty file"))?;
    let words: Vec<String> = banner
        .split_whitespace()
        .map(str::to_ascii_lowercase)
        .collect();
    if words.len() != 5 || words[0] != "%%matrixmarket" || words[1] != "matrix" {
        return Err(ctx.err(
            1,
            "banner",
            "expected '%%MatrixMarket matrix <format> <field> <symmetry>'",
        ));
    }
    let coordinate = match words[2].as_str() {
        "coordinate" => true,
        "array" => false,
        f => {
            return Err(ctx.err(
                1,
                "format",
                format!(
                    "'{}' is not coordinate or array",
                    crate::model::message::sanitize(f)
                ),
            ));
        }
    };
    if !matches!(words[3].as_str(), "real" | "integer" | "double") {
        return Err(ctx.err(
            1,
            "field",
            format!(
                "'{}': only real or integer values are read",
                crate::model::message::sanitize(&words[3])
            ),
        ));
    }
    let symmetric = match words[4].as_str() {
        "general" => false,
        "symmetric" => true,
        s => {
            return Err(ctx.err(
                1,
                "symmetry",
                format!(
                    "'{}': only general or symmetric are read",
                    crate::model::message::sanitize(s)
                ),
            ));
        }
    };
    let mut data = lines.filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('%'));
    let (size_no, size_line) = data
        .next()
        .ok_or_else(|| ctx.err(0, "size line", "missing"))?;
    let size: Vec<&str> = size_line.split_whitespace().collect();
    let want = if coordinate { 3 } else { 2 };
    if size.len() != want {
        return Err(ctx.err(
            size_no + 1,
            "size line",
            format!("expected {want} integers"),
        ));
    }
    let dim = |k: usize, f: &str| -> Result<usize, MatrixFileError> {
        let v = parse_int(&ctx, size_no + 1, f, size[k])?;
        usize::try_from(v).map_err(|_| ctx.err(size_no + 1, f, format!("{v} is negative")))
    };
    let (nrows, ncols) = (dim(0, "rows")?, dim(1, "columns")?);
    check_dims(&ctx, size_no + 1, nrows, ncols)?;
    if symmetric && nrows != ncols {
        return Err(ctx.err(
            size_no + 1,
            "size line",
            "a symmetric matrix must be square",
        ));
    }
    let entries = if coordinate {
        let nnz = dim(2, "entries")?;
        if nnz > MAX_IMPORTED_NONZEROS {
            return Err(ctx.err(
                size_no + 1,
                "entries",
                format!("{nnz}, at most {MAX_IMPORTED_NONZEROS}"),
            ));
        }
        mm_coordinate(&ctx, &mut data, nrows, ncols, nnz, symmetric)?
    } else {
        mm_array(&ctx, &mut data, nrows, ncols, symmetric)?
    };
    let matrix = SparseMatrix::from_triplets(nrows, ncols, &entries)
        .map_err(|e| ctx.err(0, "matrix", e.to_string()))?;
    let name = std::path::Path::new(file)
        .file_stem()
        .map(|s| crate::model::message::sanitize(&s.to_string_lossy()))
        .unwrap_or_default();
    Ok(NamedMatrix {
        name,
        matrix,
        declared_symmetric: symmetric,
    })
}

fn mm_coordinate<'a>(
    ctx: &Ctx<'_>,
    data: &mut impl Iterator<Item = (usize, &'a str)>,
    nrows: usize,
    ncols: usize,
    nnz: usize,
    symmetric: bool,
) -> Result<Vec<(usize, usize, f64)>, MatrixFileError> {
    let mut entries = Vec::with_capacity(nnz.min(1 << 20) * if symmetric { 2 } else { 1 });
    for k in 0..nnz {
        let (no, line) = data
            .next()
            .ok_or_else(|| ctx.err(0, "entries", format!("{nnz} declared, {k} found")))?;
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 3 {
            return Err(ctx.err(no + 1, "entry", "expected 'row column value'"));
        }
        let i = parse_int(ctx, no + 1, "row", f[0])?;
        let j = parse_int(ctx, no + 1, "column", f[1])?;
        if i < 1 || i as usize > nrows || j < 1 || j as usize > ncols {
            return Err(ctx.err(
                no + 1,
                "row/column",
                format!("({i}, {j}) outside 1..{nrows} x 1..{ncols}"),
            ));
        }
        let v = parse_float(ctx, no + 1, "value", f[2])?;
        let (i, j) = (i as usize - 1, j as usize - 1);
        if symmetric && i < j {
            return Err(ctx.err(no + 1, "row/column", format!("({}, {}) above the diagonal in a symmetric file (the lower triangle is stored)", i + 1, j + 1)));
        }
        entries.push((i, j, v));
        if symmetric && i != j {
            entries.push((j, i, v));
        }
    }
    if let Some((no, _)) = data.next() {
        return Err(ctx.err(no + 1, "entries", format!("more than the {nnz} declared")));
    }
    Ok(entries)
}

fn mm_array<'a>(
    ctx: &Ctx<'_>,
    data: &mut impl Iterator<Item = (usize, &'a str)>,
    nrows: usize,
    ncols: usize,
    symmetric: bool,
) -> Result<Vec<(usize, usize, f64)>, MatrixFileError> {
    if nrows.saturating_mul(ncols) > MAX_IMPORTED_NONZEROS {
        return Err(ctx.err(
            0,
            "size line",
            format!("a dense {nrows} x {ncols} array exceeds {MAX_IMPORTED_NONZEROS} entries"),
        ));
    }
    let mut entries = Vec::new();
    for j in 0..ncols {
        for i in (if symmetric { j } else { 0 })..nrows {
            let (no, line) = data.next().ok_or_else(|| {
                ctx.err(
                    0,
                    "values",
                    format!("file ends before entry ({}, {})", i + 1, j + 1),
                )
            })?;
            let v = parse_float(ctx, no + 1, "value", line)?;
            if v != 0.0 {
                entries.push((i, j, v));
                if symmetric && i != j {
                    entries.push((j, i, v));
                }
            }
        }
    }
    Ok(entries)
}

// ---------------------------------------------------------------- DOF map

/// Read a DOF map (see the module notes).
pub fn read_dof_map(file: &str, text: &str) -> Result<Vec<GridDof>, MatrixFileError> {
    let ctx = Ctx { file };
    check_size(&ctx, text)?;
    let mut out = Vec::new();
    let mut seen: BTreeMap<GridDof, usize> = BTreeMap::new();
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if out.is_empty() && line.replace(' ', "").eq_ignore_ascii_case("grid,component") {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 2 {
            return Err(ctx.err(line_no, "line", "expected 'grid,component'"));
        }
        let grid = parse_int(&ctx, line_no, "grid", f[0])?;
        let comp = parse_int(&ctx, line_no, "component", f[1])?;
        if grid < 1 {
            return Err(ctx.err(line_no, "grid", format!("{grid} must be a positive id")));
        }
        if !(1..=6).contains(&comp) {
            return Err(ctx.err(
                line_no,
                "component",
                format!("{comp} must be 1-6 (T1 T2 T3 R1 R2 R3)"),
            ));
        }
        let d = GridDof {
            grid: grid as u64,
            component: comp as u8,
        };
        if let Some(first) = seen.insert(d, line_no) {
            return Err(ctx.err(
                line_no,
                "grid,component",
                format!("grid {grid} component {comp} already given on line {first}"),
            ));
        }
        if out.len() >= MAX_IMPORTED_DOFS {
            return Err(ctx.err(
                line_no,
                "line",
                format!("more than {MAX_IMPORTED_DOFS} DOFs"),
            ));
        }
        out.push(d);
    }
    if out.is_empty() {
        return Err(ctx.err(0, "file", "no DOF lines"));
    }
    Ok(out)
}

/// Read grid positions: CSV lines `grid,x_m,y_m,z_m` (a first line starting `grid` is a header;
/// `#` comments and blank lines skipped).
pub fn read_grid_positions(
    file: &str,
    text: &str,
) -> Result<BTreeMap<u64, [f64; 3]>, MatrixFileError> {
    let ctx = Ctx { file };
    check_size(&ctx, text)?;
    let mut out = BTreeMap::new();
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        let line = raw.trim();
        if line.is_empty()
            || line.starts_with('#')
            || (out.is_empty() && line.to_ascii_lowercase().starts_with("grid"))
        {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 4 {
            return Err(ctx.err(line_no, "line", "expected 'grid,x_m,y_m,z_m'"));
        }
        let grid = parse_int(&ctx, line_no, "grid", f[0])?;
        if grid < 1 {
            return Err(ctx.err(line_no, "grid", format!("{grid} must be a positive id")));
        }
        let mut x = [0.0; 3];
        for (a, name) in ["x_m", "y_m", "z_m"].iter().enumerate() {
            x[a] = parse_float(&ctx, line_no, name, f[a + 1])?;
        }
        if out.insert(grid as u64, x).is_some() {
            return Err(ctx.err(line_no, "grid", format!("grid {grid} given twice")));
        }
        if out.len() > MAX_IMPORTED_DOFS {
            return Err(ctx.err(
                line_no,
                "line",
                format!("more than {MAX_IMPORTED_DOFS} grids"),
            ));
        }
    }
    Ok(out)
}

/// Check a stiffness or mass matrix read from `file` against the DOF map: square, of the map's
/// size, symmetric to [`SYMMETRY_TOL`] (the worst entry is named, 1-based, with its grid and
/// component).
pub fn check_matrix(
    file: &str,
    what: &str,
    m: &SparseMatrix,
    dofs: &[GridDof],
    dof_file: &str,
) -> Result<(), MatrixFileError> {
    let ctx = Ctx { file };
    if m.nrows() != m.ncols() {
        return Err(ctx.err(
            1,
            what,
            format!("{} x {} is not square", m.nrows(), m.ncols()),
        ));
    }
    if m.nrows() != dofs.len() {
        return Err(ctx.err(
            1,
            what,
            format!(
                "{} rows, but the DOF map {} has {} lines",
                m.nrows(),
                dof_file,
                dofs.len()
            ),
        ));
    }
    if let Some((i, j, rel)) = m.asymmetry()
        && rel > SYMMETRY_TOL
    {
        let name = |r: usize| {
            dofs.get(r).map_or(String::new(), |d| {
                format!(" (grid {} component {})", d.grid, d.component)
            })
        };
        return Err(ctx.err(0, format!("{what}[{},{}]", i + 1, j + 1), format!(
            "not symmetric: |a_ij - a_ji| = {rel:.2e} of max|a| (tolerance {SYMMETRY_TOL:.0e}); row {}{} column {}{}",
            i + 1,
            name(i),
            j + 1,
            name(j)
        )));
    }
    Ok(())
}

/// The matrices of one file: a MatrixMarket file (it starts with its banner) or an OP4 ASCII
/// file (possibly several matrices).
pub fn read_matrix_file(file: &str, text: &str) -> Result<Vec<NamedMatrix>, MatrixFileError> {
    if text.trim_start().starts_with("%%MatrixMarket") {
        return Ok(vec![read_matrix_market(file, text)?]);
    }
    read_op4(file, text)
}

/// The matrix of `all` (read from `file`) that is the stiffness (`letter` `'K'`) or the mass
/// (`'M'`): the only one, else the only one whose name starts with the letter.
pub fn pick_matrix(
    file: &str,
    mut all: Vec<NamedMatrix>,
    letter: char,
) -> Result<NamedMatrix, MatrixFileError> {
    if all.len() == 1 {
        return Ok(all.remove(0));
    }
    let names: Vec<String> = all.iter().map(|m| m.name.clone()).collect();
    let mut hits: Vec<NamedMatrix> = all
        .into_iter()
        .filter(|m| m.name.to_ascii_uppercase().starts_with(letter))
        .collect();
    if hits.len() == 1 {
        return Ok(hits.remove(0));
    }
    Err(MatrixFileError {
        file: file.to_owned(),
        line: 0,
        field: "matrix name".to_owned(),
        reason: format!(
            "holds {} matrices ({}); exactly one name must start with {letter}",
            names.len(),
            names.join(", ")
        ),
    })
}

/// Whether a matrix is a stiffness (`'K'`) or a mass (`'M'`) by its name: an OP4 matrix name
/// or a MatrixMarket file stem, split at non-alphanumerics, with a word starting `k` or
/// `stiff` (K) or `m` (M), e.g. `KAA`, `beam_k`, `stiffness`, `MAA`, `wing_mass`. `None` when
/// neither or both.
pub fn matrix_role(name: &str) -> Option<char> {
    let words: Vec<String> = name
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(str::to_ascii_lowercase)
        .collect();
    let k = words
        .iter()
        .any(|w| w.starts_with('k') || w.starts_with("stiff"));
    let m = words.iter().any(|w| w.starts_with('m'));
    match (k, m) {
        (true, false) => Some('K'),
        (false, true) => Some('M'),
        _ => None,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn op4_dense_and_sparse_columns_read_as_written_by_pynastran() {
        // Fact: the records pyNastran 1.4.1 writes (dense: `ICOL IROW NW` + values; sparse:
        // `ICOL 0 NW`, `IS = IROW + 65536 (L+1)`, values) for a 5×5 tridiagonal 1250·[2 −1]
        // and diag(0.5 … 2.5).
        let text = "       5       5       6       2KAA     1P,3E23.16
       1       1       2
 2.5000000000000000E+03-1.2500000000000000E+03
       2       1       3
-1.2500000000000000E+03 2.5000000000000000E+03-1.2500000000000000E+03
       5       4       2
-1.2500000000000000E+03 2.5000000000000000E+03
       6       1       1
 1.0000000000000000E+00
       5       5       6       2MAA     1P,3E23.16
       1       0       3
  196609
 5.0000000000000000E-01
       4       0       3
  196612
 2.0000000000000000E+00
       6       1       1
 1.0000000000000000E+00
";
        let m = read_op4("t.op4", text).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].name, "KAA");
        assert!(m[0].declared_symmetric);
        let k = &m[0].matrix;
        assert_eq!(k.get(0, 0), 2500.0);
        assert_eq!(k.get(1, 0), -1250.0);
        assert_eq!(k.get(2, 1), -1250.0);
        assert_eq!(k.get(4, 4), 2500.0);
        assert_eq!(k.get(3, 4), -1250.0);
        assert_eq!(m[1].matrix.get(0, 0), 0.5);
        assert_eq!(m[1].matrix.get(3, 3), 2.0);
        assert_eq!(m[1].matrix.nnz(), 2);
    }

    #[test]
    fn op4_errors_name_line_and_field() {
        let text = "       2       2       6       2KAA     1P,3E23.16
       1       1       2
 2.5000000000000000E+03-1.2500000000000000E+03
       2       1       2
-1.2500000000000000E+03 2.50000000000X0000E+03
       3       1       1
 1.0000000000000000E+00
";
        let e = read_op4("k.op4", text).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (5, "value 2"), "{e}");
        let truncated = "       2       2       6       2KAA     1P,3E23.16
       1       1       2
 2.5000000000000000E+03-1.2500000000000000E+03
";
        let e = read_op4("k.op4", truncated).unwrap_err();
        assert!(e.reason.contains("ends inside"), "{e}");
        let nan = "       1       1       6       2KAA     1P,3E23.16
       1       1       1
                    NaN
       2       1       1
 1.0000000000000000E+00
";
        let e = read_op4("k.op4", nan).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
    }

    #[test]
    fn matrix_market_symmetric_is_mirrored_and_errors_are_located() {
        // Fact (NIST MatrixMarket spec): `symmetric` stores the lower triangle only.
        let text = "%%MatrixMarket matrix coordinate real symmetric\n% c\n3 3 4\n1 1 2.0\n2 1 -1.0\n2 2 2.0\n3 3 1e3\n";
        let m = read_matrix_market("dir/kaa.mtx", text).unwrap();
        assert_eq!(m.name, "kaa");
        assert_eq!(m.matrix.get(0, 1), -1.0);
        assert_eq!(m.matrix.get(1, 0), -1.0);
        assert_eq!(m.matrix.get(2, 2), 1000.0);
        let bad = "%%MatrixMarket matrix coordinate real symmetric\n3 3 1\n1 4 2.0\n";
        let e = read_matrix_market("k.mtx", bad).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (3, "row/column"));
        let upper = "%%MatrixMarket matrix coordinate real symmetric\n3 3 1\n1 2 2.0\n";
        assert!(read_matrix_market("k.mtx", upper).is_err());
        let pattern = "%%MatrixMarket matrix coordinate pattern general\n3 3 1\n1 2\n";
        assert_eq!(
            read_matrix_market("k.mtx", pattern).unwrap_err().field,
            "field"
        );
    }

    #[test]
    fn dof_map_and_matrix_checks() {
        let text = "grid,component\n# comment\n101,1\n101,2\n\n102,6\n";
        let d = read_dof_map("map.csv", text).unwrap();
        assert_eq!(d.len(), 3);
        assert_eq!(
            d[2],
            GridDof {
                grid: 102,
                component: 6
            }
        );
        let e = read_dof_map("map.csv", "101,7\n").unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (1, "component"));
        let e = read_dof_map("map.csv", "101,1\n101,1\n").unwrap_err();
        assert_eq!(e.line, 2);
        let k = SparseMatrix::from_triplets(
            3,
            3,
            &[(0, 0, 1.0), (1, 1, 1.0), (2, 2, 1.0), (0, 2, 0.5)],
        )
        .unwrap();
        let e = check_matrix("k.mtx", "K", &k, &d, "map.csv").unwrap_err();
        assert!(
            e.reason.contains("not symmetric") && e.field == "K[1,3]",
            "{e}"
        );
        let e = check_matrix("k.mtx", "K", &k, &d[..2], "map.csv").unwrap_err();
        assert!(e.reason.contains("DOF map"), "{e}");
    }
}
