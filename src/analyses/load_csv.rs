//! Reader of load time histories in CSV: a `t` column (s) and one column per scenario input
//! (a nodal force in N or moment in N m, or a prescribed base acceleration in m/s² — a measured
//! floor acceleration), named as `frf --input` accepts them (the scenario's name `shaker/uz` or
//! the state-space signal name `shaker/uz/accel`). Inputs without a column are zero.
//!
//! Same conventions as the acceleration reader ([`crate::iso2631::signal_csv`]): delimiter `,`,
//! `;` or tab detected from the header, blank and `#` lines skipped, at most
//! [`MAX_LINE_BYTES`] per line and [`MAX_ROWS`] rows; every refusal names the line (1-based) and
//! column: unknown or duplicate column, no `t` column, wrong field count, unparseable or
//! non-finite number, time not strictly increasing, fewer than 2 rows. The samples need not be
//! uniform: [`LoadRecord::sample`] interpolates linearly, which is the first-order hold the
//! simulation assumes between its own samples.

use std::io::BufRead;

use crate::iso2631::signal_csv::{MAX_LINE_BYTES, MAX_ROWS};

/// Largest magnitude accepted in a load column (N, N m or m/s²).
pub const MAX_LOAD_VALUE: f64 = 1e12;

/// A load record: times and one column per input it names.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadRecord {
    /// Times, s, strictly increasing.
    pub t_s: Vec<f64>,
    /// `(input index, samples)` per data column, in file order.
    pub columns: Vec<(usize, Vec<f64>)>,
}

/// A refusal of the reader, naming the line and column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadCsvError {
    /// Reading failed.
    #[error("line {line}: read error: {message}")]
    Io { line: usize, message: String },
    /// No header.
    #[error("empty file: expected a header such as 't,<input>,<input>'")]
    Empty,
    /// A line longer than [`MAX_LINE_BYTES`].
    #[error("line {line}: longer than {max} bytes")]
    LineTooLong { line: usize, max: usize },
    /// A column that names no input.
    #[error(
        "line {line}, column {column}: '{name}' names no input of the scenario (inputs: {known})"
    )]
    UnknownColumn {
        line: usize,
        column: usize,
        name: String,
        known: String,
    },
    /// A column given twice (or two names of one input).
    #[error("line {line}, column {column}: input '{name}' given twice")]
    DuplicateColumn {
        line: usize,
        column: usize,
        name: String,
    },
    /// No `t` (or `f`) column.
    #[error("line {line}: no time column 't' (or frequency column 'f' in a PSD table)")]
    MissingTime { line: usize },
    /// Wrong number of fields.
    #[error("line {line}: {found} fields, expected {expected}")]
    FieldCount {
        line: usize,
        expected: usize,
        found: usize,
    },
    /// Not a number, NaN, infinite or implausibly large.
    #[error("line {line}, column {column} ('{name}'): {reason}: '{text}'")]
    BadValue {
        line: usize,
        column: usize,
        name: String,
        text: String,
        reason: String,
    },
    /// Time not strictly increasing.
    #[error(
        "line {line}, column {column}: {t_s} not after the previous {previous_t_s} (the first column must increase strictly)"
    )]
    NonMonotonicTime {
        line: usize,
        column: usize,
        t_s: f64,
        previous_t_s: f64,
    },
    /// Too many rows.
    #[error("line {line}: more than {max} rows")]
    TooManyRows { line: usize, max: usize },
    /// Fewer than two rows.
    #[error("{rows} data rows, at least 2 are needed")]
    TooFewRows { rows: usize },
}

fn delimiter(header: &str) -> char {
    [',', ';', '\t']
        .into_iter()
        .max_by_key(|d| header.matches(*d).count())
        .unwrap_or(',')
}

/// The first, strictly increasing column of a table: time (load records) or frequency (PSDs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// `t` (or `t_s`), s.
    Time,
    /// `f` (or `freq_hz`), Hz.
    Frequency,
}

impl Key {
    fn matches(self, header: &str) -> bool {
        let names: &[&str] = match self {
            Key::Time => &["t", "t_s"],
            Key::Frequency => &["f", "freq_hz"],
        };
        names.iter().any(|n| header.eq_ignore_ascii_case(n))
    }
}

/// Reads a load record; `names[i]` lists the accepted names of input `i`.
pub fn read_load_csv<R: BufRead>(
    reader: R,
    names: &[Vec<String>],
) -> Result<LoadRecord, LoadCsvError> {
    read_table(reader, names, Key::Time)
}

/// Reads a load PSD table: `f` (Hz, strictly increasing) and one column per input, one-sided
/// PSD in (N)²/Hz, (N m)²/Hz or (m/s²)²/Hz; negative values are refused. Returned as a
/// [`LoadRecord`] whose `t_s` holds the frequencies.
pub fn read_psd_csv<R: BufRead>(
    reader: R,
    names: &[Vec<String>],
) -> Result<LoadRecord, LoadCsvError> {
    read_table(reader, names, Key::Frequency)
}

fn read_table<R: BufRead>(
    mut reader: R,
    names: &[Vec<String>],
    key: Key,
) -> Result<LoadRecord, LoadCsvError> {
    let mut buf = String::new();
    let mut line = 0usize;
    let mut next = |buf: &mut String, line: &mut usize| -> Result<bool, LoadCsvError> {
        buf.clear();
        *line += 1;
        let limit = (MAX_LINE_BYTES + 1) as u64;
        match BufRead::read_line(&mut std::io::Read::take(&mut reader, limit), buf) {
            Ok(0) => Ok(false),
            Ok(n) if n > MAX_LINE_BYTES => Err(LoadCsvError::LineTooLong {
                line: *line,
                max: MAX_LINE_BYTES,
            }),
            Ok(_) => Ok(true),
            Err(e) => Err(LoadCsvError::Io {
                line: *line,
                message: e.to_string(),
            }),
        }
    };
    let header_line = loop {
        if !next(&mut buf, &mut line)? {
            return Err(LoadCsvError::Empty);
        }
        let s = buf.trim();
        if !(s.is_empty() || s.starts_with('#')) {
            break line;
        }
    };
    let header = buf.trim_start_matches('\u{feff}').trim_end().to_string();
    let delim = delimiter(&header);
    let heads: Vec<String> = header
        .split(delim)
        .map(|s| s.trim().trim_matches('"').trim().to_string())
        .collect();
    let (time_col, col_input) = classify_header(&heads, names, header_line, key)?;
    let mut t_s: Vec<f64> = Vec::new();
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); heads.len()];
    while next(&mut buf, &mut line)? {
        let s = buf.trim();
        if s.is_empty() || s.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = s.split(delim).collect();
        if fields.len() != heads.len() {
            return Err(LoadCsvError::FieldCount {
                line,
                expected: heads.len(),
                found: fields.len(),
            });
        }
        if t_s.len() >= MAX_ROWS {
            return Err(LoadCsvError::TooManyRows {
                line,
                max: MAX_ROWS,
            });
        }
        for (c, field) in fields.iter().enumerate() {
            let v = parse_value(field, line, c, &heads[c])?;
            if c == time_col {
                if let Some(&prev) = t_s.last()
                    && v <= prev
                {
                    return Err(LoadCsvError::NonMonotonicTime {
                        line,
                        column: c + 1,
                        t_s: v,
                        previous_t_s: prev,
                    });
                }
                t_s.push(v);
            } else {
                if key == Key::Frequency && v < 0.0 {
                    return Err(LoadCsvError::BadValue {
                        line,
                        column: c + 1,
                        name: heads[c].clone(),
                        text: field.trim().chars().take(40).collect(),
                        reason: "a PSD cannot be negative".into(),
                    });
                }
                data[c].push(v);
            }
        }
    }
    if t_s.len() < 2 {
        return Err(LoadCsvError::TooFewRows { rows: t_s.len() });
    }
    let columns = col_input
        .iter()
        .zip(data)
        .filter_map(|(k, d)| k.map(|k| (k, d)))
        .collect();
    Ok(LoadRecord { t_s, columns })
}

/// The time column and, per column, the input it names.
fn classify_header(
    heads: &[String],
    names: &[Vec<String>],
    line: usize,
    key: Key,
) -> Result<(usize, Vec<Option<usize>>), LoadCsvError> {
    let mut time_col = None;
    let mut col_input = Vec::with_capacity(heads.len());
    let mut seen = vec![false; names.len()];
    for (c, h) in heads.iter().enumerate() {
        if key.matches(h) {
            if time_col.is_some() {
                return Err(LoadCsvError::DuplicateColumn {
                    line,
                    column: c + 1,
                    name: h.clone(),
                });
            }
            time_col = Some(c);
            col_input.push(None);
            continue;
        }
        let Some(k) = names.iter().position(|n| n.iter().any(|x| x == h)) else {
            return Err(LoadCsvError::UnknownColumn {
                line,
                column: c + 1,
                name: h.clone(),
                known: names
                    .iter()
                    .map(|n| n.join(" = "))
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        };
        if seen[k] {
            return Err(LoadCsvError::DuplicateColumn {
                line,
                column: c + 1,
                name: h.clone(),
            });
        }
        seen[k] = true;
        col_input.push(Some(k));
    }
    let time_col = time_col.ok_or(LoadCsvError::MissingTime { line })?;
    Ok((time_col, col_input))
}

fn parse_value(field: &str, line: usize, c: usize, name: &str) -> Result<f64, LoadCsvError> {
    let text = field.trim().trim_matches('"').trim();
    let bad = |reason: &str| LoadCsvError::BadValue {
        line,
        column: c + 1,
        name: name.to_string(),
        text: text.chars().take(40).collect(),
        reason: reason.to_string(),
    };
    let v: f64 = text.parse().map_err(|_| bad("not a number"))?;
    if !v.is_finite() {
        return Err(bad("not finite"));
    }
    if v.abs() > MAX_LOAD_VALUE {
        return Err(bad("implausibly large (more than 1e12)"));
    }
    Ok(v)
}

/// Linear interpolation of a record with a forward-moving cursor.
#[derive(Clone, Debug)]
pub struct RecordCursor<'a> {
    record: &'a LoadRecord,
    i: usize,
}

impl<'a> RecordCursor<'a> {
    /// Starts at the first sample.
    pub fn new(record: &'a LoadRecord) -> Self {
        Self { record, i: 0 }
    }

    /// Starts at segment `i` (a [`RecordCursor::position`] of an earlier cursor on the same
    /// record, to continue where it was).
    pub fn starting_at(record: &'a LoadRecord, i: usize) -> Self {
        Self {
            record,
            i: i.min(record.t_s.len().saturating_sub(2)),
        }
    }

    /// The segment the cursor is in.
    pub fn position(&self) -> usize {
        self.i
    }

    /// Writes every column's value at `t_s` (held outside the record) into `u` at its input
    /// index; inputs without a column are left as they are (the caller zeroes them).
    pub fn sample(&mut self, t_s: f64, u: &mut [f64]) {
        let t = &self.record.t_s;
        while self.i + 2 < t.len() && t[self.i + 1] <= t_s {
            self.i += 1;
        }
        while self.i > 0 && t[self.i] > t_s {
            self.i -= 1;
        }
        let (t0, t1) = (t[self.i], t[self.i + 1]);
        let w = ((t_s - t0) / (t1 - t0)).clamp(0.0, 1.0);
        for (k, d) in &self.record.columns {
            if let Some(slot) = u.get_mut(*k) {
                *slot = d[self.i] + w * (d[self.i + 1] - d[self.i]);
            }
        }
    }
}

/// A measured floor acceleration read from a file: the `rate-signal` formats, a CSV `t,ax,ay,az`
/// (m/s², [`crate::iso2631::signal_csv`]) or a universal file's dataset-58 time responses at one
/// node ([`crate::import::uff::accel_record`]), told apart by the name's extension
/// (`.unv`/`.uff`). Errors name the file and the line.
pub fn read_accel_file(
    name: &str,
    text: &str,
) -> Result<crate::iso2631::signal_csv::AccelRecord, String> {
    use crate::import::inspect::Format;
    if Format::of_name(name) == Some(Format::Uff) {
        let uff = crate::import::uff::read_uff_str(name, text).map_err(|e| e.to_string())?;
        return crate::import::uff::accel_record(&uff).map_err(|e| e.to_string());
    }
    crate::iso2631::signal_csv::read_accel_csv_str(
        text,
        &crate::iso2631::signal_csv::CsvOptions::default(),
    )
    .map_err(|e| format!("{name}: {e}"))
}

/// A uniformly sampled acceleration record as a load record: axis `a` (x, y, z) of `accel`, if
/// present, becomes the column of input `inputs[a]` (`None`: the axis is not used), at times
/// `t0 + k/fs`. The samples are the record's own; the simulation's first-order hold then
/// interpolates them linearly, as it does any load record.
pub fn accel_as_load_record(
    accel: &crate::iso2631::signal_csv::AccelRecord,
    inputs: [Option<usize>; 3],
) -> LoadRecord {
    let n = accel.len();
    let t_s = (0..n)
        .map(|k| accel.t0_s + k as f64 / accel.sample_rate_hz)
        .collect();
    let columns = accel
        .axes
        .iter()
        .zip(inputs)
        .filter_map(|(a, i)| Some((i?, a.clone()?)))
        .collect();
    LoadRecord { t_s, columns }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn names() -> Vec<Vec<String>> {
        vec![
            vec!["shaker/uz".into(), "shaker/uz/accel".into()],
            vec!["seat/pad/fz".into()],
        ]
    }

    /// Reads either name form, interpolates linearly between rows, holds outside.
    #[test]
    fn reads_and_interpolates() {
        let r = read_load_csv(
            "t,shaker/uz/accel\n0,0\n0.5,1\n1.5,-1\n".as_bytes(),
            &names(),
        )
        .unwrap();
        assert_eq!(r.columns.len(), 1);
        let mut c = RecordCursor::new(&r);
        let mut u = [9.0, 0.0];
        for (t, v) in [
            (0.25, 0.5),
            (1.0, 0.0),
            (1.5, -1.0),
            (2.0, -1.0),
            (0.0, 0.0),
        ] {
            c.sample(t, &mut u);
            assert!((u[0] - v).abs() < 1e-15, "{t}: {}", u[0]);
        }
    }

    /// Every refusal names the line and column.
    #[test]
    fn refusals_name_line_and_column() {
        let cases = [
            (
                "t,bogus\n0,1\n1,2\n",
                "line 1, column 2: 'bogus' names no input",
            ),
            (
                "t,shaker/uz\n0,1\n0,2\n",
                "line 3, column 1: 0 not after the previous 0",
            ),
            (
                "t,shaker/uz\n0,1\n1,NaN\n",
                "line 3, column 2 ('shaker/uz'): not finite",
            ),
            ("t,shaker/uz\n0,1\n1\n", "line 3: 1 fields, expected 2"),
            ("x,shaker/uz\n", "line 1, column 1: 'x' names no input"),
            ("shaker/uz\n1\n2\n", "line 1: no time column"),
            (
                "t,shaker/uz,shaker/uz/accel\n",
                "line 1, column 3: input 'shaker/uz/accel' given twice",
            ),
            ("t,shaker/uz\n0,1\n", "1 data rows"),
        ];
        for (text, expected) in cases {
            let e = read_load_csv(text.as_bytes(), &names())
                .unwrap_err()
                .to_string();
            assert!(e.starts_with(expected), "{text:?}: {e}");
        }
    }
}
