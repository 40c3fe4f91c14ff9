//! Reader of measured acceleration records in CSV, line by line from any `BufRead`.
//!
//! Accepted headers (case-insensitive, quotes and surrounding spaces ignored; delimiter `,`, `;`
//! or tab, detected from the header line):
//!
//! - plain: `t,ax,ay,az` — time in s, accelerations in m/s², any non-empty subset of the axes in
//!   any order;
//! - phyphox export: `"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z
//!   (m/s^2)"` (also "Linear Acceleration …"); an `"Absolute acceleration (m/s^2)"` column is
//!   recognised and ignored.
//!
//! With [`CsvOptions::in_g`] the values are in g and are multiplied by 9.80665 m/s².
//! Blank lines and lines starting with `#` are skipped.
//!
//! Checks, each a [`CsvError`] naming the line (1-based, physical) and, where it applies, the
//! column (1-based): unknown or duplicate column, no time column, no acceleration column, wrong
//! number of fields, unparseable number, NaN/inf, time not strictly increasing, fewer than
//! [`MIN_ROWS`] rows, a gap (an interval > 1.5 × the median interval), irregular sampling, and a
//! record shorter than the 1 s running-RMS window.
//!
//! Sampling rule: with `dt_i` the intervals, `r = std(dt)/mean(dt)`. If `r ≤ 1e-9` the record is
//! uniform as given; if `r ≤ max_jitter_rel` (default 1 %) it is resampled by linear interpolation
//! onto `t0 + k·mean(dt)`; otherwise it is refused with the measured `r`. Gaps are checked first,
//! so a single dropped sample is reported as a gap, not as jitter.

use super::comfort::STANDARD_GRAVITY_M_S2;
use super::evaluation::Axis;
use super::metrics::RUNNING_RMS_TAU_S;
use std::io::BufRead;

/// Fewest data rows accepted.
pub const MIN_ROWS: usize = 3;
/// Longest accepted line, bytes. A line is read at most this far, so a file without newlines (a
/// binary dropped by mistake) costs this much memory, not its size.
pub const MAX_LINE_BYTES: usize = 64 * 1024;
/// Most data rows accepted (about 5.5 h at 500 Hz). The reader keeps only the parsed samples
/// (8 bytes per value plus 16 per row for time and line number), never the text, so memory is
/// bounded by `MAX_ROWS × (16 + 8 × axes)` bytes (plus `Vec` growth slack) whatever the file.
pub const MAX_ROWS: usize = 10_000_000;
/// Largest acceleration magnitude accepted, m/s² (about 10 000 g, ten times a crash pulse): a
/// larger value is a unit or a parsing mistake, and 1e308 m/s² would square to infinity.
pub const MAX_ACCEL_M_S2: f64 = 1e5;
/// Lowest sampling rate accepted, Hz: the ISO 2631-1 weightings span 0.5-80 Hz, so a record
/// sampled below 1 Hz carries no band at all (a time column in milliseconds gives 0.1 Hz for a
/// 100 Hz record).
pub const MIN_SAMPLE_RATE_HZ: f64 = 1.0;

/// Options of the reader.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CsvOptions {
    /// Accelerations are in g (× 9.80665 m/s²).
    pub in_g: bool,
    /// Largest accepted relative standard deviation of the sampling interval (resampled below).
    pub max_jitter_rel: f64,
    /// An interval larger than this × the median interval is a gap.
    pub gap_factor: f64,
}

impl Default for CsvOptions {
    fn default() -> Self {
        CsvOptions {
            in_g: false,
            max_jitter_rel: 0.01,
            gap_factor: 1.5,
        }
    }
}

/// A uniformly sampled acceleration record (m/s²).
#[derive(Clone, Debug, PartialEq)]
pub struct AccelRecord {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Time of the first sample, s.
    pub t0_s: f64,
    /// Samples per axis (x, y, z); `None` for an axis not in the file. All present axes have the
    /// same length.
    pub axes: [Option<Vec<f64>>; 3],
    /// Whether the record was resampled onto a uniform grid.
    pub resampled: bool,
    /// Measured relative standard deviation of the sampling interval.
    pub dt_rel_std: f64,
}

impl AccelRecord {
    /// The samples of `axis`, if present.
    pub fn axis(&self, axis: Axis) -> Option<&[f64]> {
        self.axes[axis.index()].as_deref()
    }

    /// Number of samples per axis.
    pub fn len(&self) -> usize {
        self.axes.iter().flatten().map(Vec::len).next().unwrap_or(0)
    }

    /// Whether the record has no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Duration `N / fs`, s.
    pub fn duration_s(&self) -> f64 {
        self.len() as f64 / self.sample_rate_hz
    }
}

/// Errors of the reader; every one names where it was found.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum CsvError {
    /// Reading failed.
    #[error("line {line}: read error: {message}")]
    Io {
        /// Line being read.
        line: usize,
        /// The I/O error.
        message: String,
    },
    /// No header line.
    #[error("empty file: expected a header such as 't,ax,ay,az'")]
    Empty,
    /// A header field that is not a known column.
    #[error(
        "line {line}, column {column}: unknown column '{name}' (expected t, ax, ay, az or the phyphox names)"
    )]
    UnknownColumn {
        /// Header line.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// The header text.
        name: String,
    },
    /// A column given twice.
    #[error("line {line}, column {column}: duplicate column '{name}'")]
    DuplicateColumn {
        /// Header line.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// The header text.
        name: String,
    },
    /// No time column.
    #[error("line {line}: missing time column ('t' or 'Time (s)')")]
    MissingTime {
        /// Header line.
        line: usize,
    },
    /// No acceleration column.
    #[error("line {line}: missing acceleration columns (at least one of ax, ay, az)")]
    NoAccelerationColumn {
        /// Header line.
        line: usize,
    },
    /// A row with the wrong number of fields.
    #[error("line {line}: expected {expected} fields, found {found}")]
    FieldCount {
        /// Line.
        line: usize,
        /// Fields in the header.
        expected: usize,
        /// Fields in this row.
        found: usize,
    },
    /// A field that is not a number.
    #[error("line {line}, column {column} ({name}): cannot parse '{text}' as a number")]
    BadNumber {
        /// Line.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// Column name.
        name: String,
        /// The field.
        text: String,
    },
    /// NaN or infinite.
    #[error("line {line}, column {column} ({name}): value '{text}' is not finite")]
    NonFinite {
        /// Line.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// Column name.
        name: String,
        /// The field.
        text: String,
    },
    /// Time not strictly increasing.
    #[error(
        "line {line}, column {column}: time {t_s} s is not after the previous {previous_t_s} s"
    )]
    NonMonotonicTime {
        /// Line.
        line: usize,
        /// Time column, 1-based.
        column: usize,
        /// This row's time.
        t_s: f64,
        /// Previous row's time.
        previous_t_s: f64,
    },
    /// A line longer than [`MAX_LINE_BYTES`].
    #[error("line {line}: longer than {max} bytes (not a CSV text file?)")]
    LineTooLong {
        /// Line.
        line: usize,
        /// Limit.
        max: usize,
    },
    /// More rows than [`MAX_ROWS`].
    #[error("line {line}: more than {max} data rows (split the record)")]
    TooManyRows {
        /// Line.
        line: usize,
        /// Limit.
        max: usize,
    },
    /// Too few data rows.
    #[error("only {rows} data rows, need at least {min}")]
    TooFewRows {
        /// Rows read.
        rows: usize,
        /// Minimum.
        min: usize,
    },
    /// An interval much larger than the median.
    #[error(
        "line {line}, column {column}: gap of {dt_s} s before this row (median interval {median_dt_s} s, limit {factor} x)"
    )]
    Gap {
        /// Line of the row after the gap.
        line: usize,
        /// Time column, 1-based.
        column: usize,
        /// The interval.
        dt_s: f64,
        /// Median interval.
        median_dt_s: f64,
        /// Gap factor.
        factor: f64,
    },
    /// Sampling too irregular to resample safely.
    #[error(
        "column {column}: sampling interval varies by {rel_std_percent:.3} % (std/mean), more than the {limit_percent} % accepted for resampling"
    )]
    Jitter {
        /// Time column, 1-based.
        column: usize,
        /// Measured std(dt)/mean(dt), in %.
        rel_std_percent: f64,
        /// Limit, in %.
        limit_percent: f64,
    },
    /// An acceleration beyond [`MAX_ACCEL_M_S2`].
    #[error(
        "line {line}, column {column} ({name}): {value:e} m/s² is outside the plausible range (magnitude at most 1e5 m/s², about 10 000 g): a unit mistake?"
    )]
    Implausible {
        /// Line.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// Column name.
        name: String,
        /// The value in m/s².
        value: f64,
    },
    /// Sampled below [`MIN_SAMPLE_RATE_HZ`].
    #[error(
        "column {column}: sampling rate {rate_hz:.4} Hz (interval {dt_s} s) is below the {min_hz} Hz minimum{hint}"
    )]
    SampleRateTooLow {
        /// Time column, 1-based.
        column: usize,
        /// Mean rate.
        rate_hz: f64,
        /// Mean interval.
        dt_s: f64,
        /// Minimum.
        min_hz: f64,
        /// A hint (the time column looks like milliseconds).
        hint: String,
    },
    /// Shorter than the running-RMS window.
    #[error("record lasts {duration_s} s, shorter than the {min_s} s running-RMS window")]
    TooShort {
        /// Duration N/fs.
        duration_s: f64,
        /// Minimum.
        min_s: f64,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Col {
    Time,
    Accel(Axis),
    Ignored,
}

fn classify(name: &str) -> Option<Col> {
    let n = name.trim().trim_matches('"').trim().to_ascii_lowercase();
    let col = match n.as_str() {
        "t" | "time" | "t (s)" | "time (s)" | "t_s" | "time_s" => Col::Time,
        "ax" | "acceleration x (m/s^2)" | "linear acceleration x (m/s^2)" => Col::Accel(Axis::X),
        "ay" | "acceleration y (m/s^2)" | "linear acceleration y (m/s^2)" => Col::Accel(Axis::Y),
        "az" | "acceleration z (m/s^2)" | "linear acceleration z (m/s^2)" => Col::Accel(Axis::Z),
        "absolute acceleration (m/s^2)" | "absolute linear acceleration (m/s^2)" => Col::Ignored,
        _ => return None,
    };
    Some(col)
}

fn delimiter(header: &str) -> char {
    if header.contains('\t') {
        '\t'
    } else if header.contains(';') && !header.contains(',') {
        ';'
    } else {
        ','
    }
}

/// Reads a record from `text` (see [`read_accel_csv`]).
pub fn read_accel_csv_str(text: &str, options: &CsvOptions) -> Result<AccelRecord, CsvError> {
    read_accel_csv(text.as_bytes(), options)
}

/// Lines of a CSV text, each at most [`MAX_LINE_BYTES`], numbered from 1.
struct Lines<R> {
    reader: R,
    buf: String,
    line_no: usize,
}

impl<R: BufRead> Lines<R> {
    /// Reads the next line into `self.buf`; false at the end of the text.
    fn next_line(&mut self) -> Result<bool, CsvError> {
        self.buf.clear();
        self.line_no += 1;
        let limit = (MAX_LINE_BYTES + 1) as u64;
        match BufRead::read_line(
            &mut std::io::Read::take(&mut self.reader, limit),
            &mut self.buf,
        ) {
            Ok(0) => Ok(false),
            Ok(n) if n > MAX_LINE_BYTES => Err(CsvError::LineTooLong {
                line: self.line_no,
                max: MAX_LINE_BYTES,
            }),
            Ok(_) => Ok(true),
            Err(e) => Err(CsvError::Io {
                line: self.line_no,
                message: e.to_string(),
            }),
        }
    }

    /// The next line that is neither blank nor a comment (`#`), trimmed, with its number;
    /// `None` at the end.
    fn next_content(&mut self) -> Result<Option<(usize, &str)>, CsvError> {
        loop {
            if !self.next_line()? {
                return Ok(None);
            }
            let s = self.buf.trim();
            if !(s.is_empty() || s.starts_with('#')) {
                return Ok(Some((self.line_no, self.buf.trim())));
            }
        }
    }
}

/// The header: delimiter, column names and kinds, and where time and the axes are.
struct Header {
    delim: char,
    names: Vec<String>,
    cols: Vec<Col>,
    time_col: usize,
}

/// Reads the header (the first line that is neither blank nor a comment; a byte-order mark is
/// dropped) and classifies its columns: one time column, at least one acceleration, no
/// duplicates, no unknown names.
fn read_header<R: BufRead>(lines: &mut Lines<R>) -> Result<Header, CsvError> {
    let (line, text) = lines.next_content()?.ok_or(CsvError::Empty)?;
    let header = text.trim_start_matches('\u{feff}').trim_end().to_string();
    let delim = delimiter(&header);
    let names: Vec<String> = header
        .split(delim)
        .map(|s| s.trim().trim_matches('"').trim().to_string())
        .collect();
    let mut cols = Vec::with_capacity(names.len());
    let mut time_col = None;
    let mut axis_col: [Option<usize>; 3] = [None; 3];
    for (i, name) in names.iter().enumerate() {
        let col = classify(name).ok_or_else(|| CsvError::UnknownColumn {
            line,
            column: i + 1,
            name: name.clone(),
        })?;
        let slot = match col {
            Col::Time => Some(&mut time_col),
            Col::Accel(a) => Some(&mut axis_col[a.index()]),
            Col::Ignored => None,
        };
        if let Some(slot) = slot {
            if slot.is_some() {
                return Err(CsvError::DuplicateColumn {
                    line,
                    column: i + 1,
                    name: name.clone(),
                });
            }
            *slot = Some(i);
        }
        cols.push(col);
    }
    let time_col = time_col.ok_or(CsvError::MissingTime { line })?;
    if axis_col.iter().all(Option::is_none) {
        return Err(CsvError::NoAccelerationColumn { line });
    }
    Ok(Header {
        delim,
        names,
        cols,
        time_col,
    })
}

/// The samples as read: times (s), the line of each, accelerations per axis (m/s²).
struct Rows {
    times: Vec<f64>,
    lines: Vec<usize>,
    data: [Vec<f64>; 3],
}

/// One field's number: finite, or an error naming line, column and text.
fn parse_field(text: &str, line: usize, column: usize, name: &str) -> Result<f64, CsvError> {
    let text = text.trim().trim_matches('"').trim();
    let value: f64 = text.parse().map_err(|_| CsvError::BadNumber {
        line,
        column: column + 1,
        name: name.to_owned(),
        text: text.to_string(),
    })?;
    if !value.is_finite() {
        return Err(CsvError::NonFinite {
            line,
            column: column + 1,
            name: name.to_owned(),
            text: text.to_string(),
        });
    }
    Ok(value)
}

/// Reads the data rows: the header's field count, numbers, at most [`MAX_ROWS`] strictly
/// increasing times, accelerations (× `scale` to m/s²) within [`MAX_ACCEL_M_S2`].
fn read_rows<R: BufRead>(
    lines: &mut Lines<R>,
    header: &Header,
    scale: f64,
) -> Result<Rows, CsvError> {
    let mut rows = Rows {
        times: Vec::new(),
        lines: Vec::new(),
        data: [Vec::new(), Vec::new(), Vec::new()],
    };
    while let Some((line, s)) = lines.next_content()? {
        let fields: Vec<&str> = s.split(header.delim).collect();
        if fields.len() != header.cols.len() {
            return Err(CsvError::FieldCount {
                line,
                expected: header.cols.len(),
                found: fields.len(),
            });
        }
        for (i, (field, col)) in fields.iter().zip(&header.cols).enumerate() {
            if *col == Col::Ignored {
                continue;
            }
            let value = parse_field(field, line, i, &header.names[i])?;
            match col {
                Col::Time => {
                    if rows.times.len() >= MAX_ROWS {
                        return Err(CsvError::TooManyRows {
                            line,
                            max: MAX_ROWS,
                        });
                    }
                    if let Some(&prev) = rows.times.last()
                        && value <= prev
                    {
                        return Err(CsvError::NonMonotonicTime {
                            line,
                            column: header.time_col + 1,
                            t_s: value,
                            previous_t_s: prev,
                        });
                    }
                    rows.times.push(value);
                    rows.lines.push(line);
                }
                Col::Accel(a) => {
                    let v = value * scale;
                    if v.abs() > MAX_ACCEL_M_S2 {
                        return Err(CsvError::Implausible {
                            line,
                            column: i + 1,
                            name: header.names[i].clone(),
                            value: v,
                        });
                    }
                    rows.data[a.index()].push(v);
                }
                Col::Ignored => {}
            }
        }
    }
    if rows.times.len() < MIN_ROWS {
        return Err(CsvError::TooFewRows {
            rows: rows.times.len(),
            min: MIN_ROWS,
        });
    }
    Ok(rows)
}

/// The sampling of `times`: no interval above `gap_factor` × the median, relative standard
/// deviation of the intervals at most `max_jitter_rel`, a rate of at least
/// [`MIN_SAMPLE_RATE_HZ`] (a time column that looks like milliseconds is named). Returns the
/// mean interval (s) and the relative jitter.
fn check_sampling(
    rows: &Rows,
    time_col: usize,
    options: &CsvOptions,
) -> Result<(f64, f64), CsvError> {
    let times = &rows.times;
    let n = times.len();
    // Intervals: gaps first, then jitter.
    let dts: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let mut sorted = dts.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    drop(sorted);
    if let Some(i) = dts.iter().position(|&dt| dt > options.gap_factor * median) {
        return Err(CsvError::Gap {
            line: rows.lines[i + 1],
            column: time_col + 1,
            dt_s: dts[i],
            median_dt_s: median,
            factor: options.gap_factor,
        });
    }
    let mean_dt = (times[n - 1] - times[0]) / (n - 1) as f64;
    let var = dts.iter().map(|dt| (dt - mean_dt).powi(2)).sum::<f64>() / dts.len() as f64;
    let rel_std = var.sqrt() / mean_dt;
    if rel_std > options.max_jitter_rel {
        return Err(CsvError::Jitter {
            column: time_col + 1,
            rel_std_percent: 100.0 * rel_std,
            limit_percent: 100.0 * options.max_jitter_rel,
        });
    }
    let sample_rate_hz = 1.0 / mean_dt;
    if sample_rate_hz.is_nan() || sample_rate_hz < MIN_SAMPLE_RATE_HZ {
        let as_ms = 1000.0 / mean_dt;
        return Err(CsvError::SampleRateTooLow {
            column: time_col + 1,
            rate_hz: sample_rate_hz,
            dt_s: mean_dt,
            min_hz: MIN_SAMPLE_RATE_HZ,
            hint: if mean_dt >= 1.0 && (1.0..=100_000.0).contains(&as_ms) {
                format!(
                    ": the time column looks like milliseconds (in ms this is a {as_ms:.0} Hz record): give the time in seconds"
                )
            } else {
                String::new()
            },
        });
    }
    Ok((mean_dt, rel_std))
}

/// Reads a record line by line from `reader`, checks it and returns it uniformly sampled.
pub fn read_accel_csv<R: BufRead>(
    reader: R,
    options: &CsvOptions,
) -> Result<AccelRecord, CsvError> {
    let mut lines = Lines {
        reader,
        buf: String::new(),
        line_no: 0,
    };
    let header = read_header(&mut lines)?;
    let scale = if options.in_g {
        STANDARD_GRAVITY_M_S2
    } else {
        1.0
    };
    let rows = read_rows(&mut lines, &header, scale)?;
    checked_record(rows, header.time_col, options)
}

/// Checks parsed samples and returns them uniformly sampled (the part of [`read_accel_csv`] after
/// parsing, so that a simulated record is rated exactly like the same samples read from a file):
/// `lines[i]` is the file line of sample `i`, `time_column` the 1-based time column (both only
/// name places in errors).
pub fn uniform_record(
    times: Vec<f64>,
    lines: &[usize],
    data: [Vec<f64>; 3],
    time_column: usize,
    options: &CsvOptions,
) -> Result<AccelRecord, CsvError> {
    if times.len() < MIN_ROWS {
        return Err(CsvError::TooFewRows {
            rows: times.len(),
            min: MIN_ROWS,
        });
    }
    let lines = (0..times.len())
        .map(|i| lines.get(i).copied().unwrap_or(i + 2))
        .collect();
    let rows = Rows { times, lines, data };
    checked_record(rows, time_column.saturating_sub(1), options)
}

/// [`check_sampling`] and the uniformly sampled record of `rows` (0-based `time_col`).
fn checked_record(
    rows: Rows,
    time_col: usize,
    options: &CsvOptions,
) -> Result<AccelRecord, CsvError> {
    let (mean_dt, rel_std) = check_sampling(&rows, time_col, options)?;
    let sample_rate_hz = 1.0 / mean_dt;
    let (t0, n) = (rows.times[0], rows.times.len());
    let resampled = rel_std > 1e-9;
    let times = rows.times;
    let axes_out = rows.data.map(|series| {
        if series.is_empty() {
            None
        } else if resampled {
            Some(resample_linear(&times, &series, t0, mean_dt, n))
        } else {
            Some(series)
        }
    });
    let record = AccelRecord {
        sample_rate_hz,
        t0_s: t0,
        axes: axes_out,
        resampled,
        dt_rel_std: rel_std,
    };
    let window = (RUNNING_RMS_TAU_S * sample_rate_hz).round() as usize;
    if record.len() < window.max(1) {
        return Err(CsvError::TooShort {
            duration_s: record.duration_s(),
            min_s: RUNNING_RMS_TAU_S,
        });
    }
    Ok(record)
}

/// A record that reads but whose values look wrong for the declared unit.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CsvWarning {
    /// Declared m/s² but an axis averages about 1 and none about 9.81: probably g.
    #[error(
        "axis {axis} averages {mean:.3} and no axis averages about 9.81: the values look like g, not m/s² (pass --in-g if the file is in g)"
    )]
    LooksLikeG {
        /// Axis name.
        axis: &'static str,
        /// Mean of the axis as read.
        mean: f64,
    },
    /// Declared g but an axis averages about 9.81 g: probably m/s².
    #[error("axis {axis} averages {mean_g:.2} g: the values look like m/s², not g (drop --in-g)")]
    LooksLikeMS2 {
        /// Axis name.
        axis: &'static str,
        /// Mean of the axis in g.
        mean_g: f64,
    },
}

/// Unit plausibility of a record read with `options`. A record that contains gravity has one axis
/// averaging ±1 g; read as m/s² that is ±9.81. The test: some axis with `|mean|` within 15 % of 1
/// (of 9.81 g when `in_g`) and no axis within 15 % of 9.81 m/s² (of 1 g), and that axis's
/// standard deviation below half its mean (a steady gravity component, not a coincidence of a
/// strong vibration). Records with gravity removed carry no such signature and get no warning.
pub fn unit_warnings(record: &AccelRecord, options: &CsvOptions) -> Vec<CsvWarning> {
    let names = ["x", "y", "z"];
    let stats: Vec<(&'static str, f64, f64)> = record
        .axes
        .iter()
        .zip(names)
        .filter_map(|(a, n)| {
            let a = a.as_ref()?;
            let len = a.len().max(1) as f64;
            let mean = a.iter().sum::<f64>() / len;
            let var = a.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / len;
            Some((n, mean, var.sqrt()))
        })
        .collect();
    let near = |v: f64, target: f64| (v.abs() - target).abs() <= 0.15 * target;
    let g = STANDARD_GRAVITY_M_S2;
    // In m/s² as stored: declared m/s² looks like g when an axis sits near 1;
    // declared g (already multiplied by g) looks like m/s² when an axis sits near 9.81 g.
    let (suspect, proper) = if options.in_g { (g * g, g) } else { (1.0, g) };
    if stats.iter().any(|(_, m, _)| near(*m, proper)) {
        return Vec::new();
    }
    stats
        .iter()
        .filter(|(_, m, sd)| near(*m, suspect) && *sd < 0.5 * m.abs())
        .map(|(axis, mean, _)| {
            if options.in_g {
                CsvWarning::LooksLikeMS2 {
                    axis,
                    mean_g: mean / g,
                }
            } else {
                CsvWarning::LooksLikeG { axis, mean: *mean }
            }
        })
        .collect()
}

/// Linear interpolation of `(times, values)` onto `t0 + k dt`, `k = 0..n`.
fn resample_linear(times: &[f64], values: &[f64], t0: f64, dt: f64, n: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(n);
    let mut j = 0usize;
    let last = times.len() - 1;
    for k in 0..n {
        let t = (t0 + k as f64 * dt).min(times[last]);
        while j + 1 < last && times[j + 1] < t {
            j += 1;
        }
        let (ta, tb) = (times[j], times[j + 1]);
        let u = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
        out.push(values[j] + u * (values[j + 1] - values[j]));
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn uniform_csv(header: &str, fs: f64, n: usize, row: impl Fn(f64) -> String) -> String {
        let mut s = format!("{header}\n");
        for i in 0..n {
            let t = i as f64 / fs;
            s.push_str(&format!("{t},{}\n", row(t)));
        }
        s
    }

    fn read(text: &str) -> Result<AccelRecord, CsvError> {
        read_accel_csv_str(text, &CsvOptions::default())
    }

    /// A plain `t,ax,az` file (subset of axes, any order) reads exactly, without resampling.
    #[test]
    fn reads_plain_subset() {
        let text = uniform_csv("t,az,ax", 100.0, 200, |t| format!("{},{}", t, -t));
        let r = read(&text).unwrap();
        assert!((r.sample_rate_hz - 100.0).abs() < 1e-9);
        assert!(!r.resampled);
        assert_eq!(r.len(), 200);
        assert!(r.axis(Axis::Y).is_none());
        assert!((r.axis(Axis::Z).unwrap()[10] - 0.1).abs() < 1e-12);
        assert!((r.axis(Axis::X).unwrap()[10] + 0.1).abs() < 1e-12);
    }

    /// The phyphox header (quoted, with the absolute column) reads; `in_g` scales by 9.80665.
    #[test]
    fn reads_phyphox_and_g() {
        let header = "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z (m/s^2)\",\"Absolute acceleration (m/s^2)\"";
        let text = uniform_csv(header, 50.0, 100, |_| "0.1,0.2,1.0,1.02".to_string());
        let r = read(&text).unwrap();
        assert!((r.axis(Axis::Z).unwrap()[0] - 1.0).abs() < 1e-12);
        let opts = CsvOptions {
            in_g: true,
            ..Default::default()
        };
        let r = read_accel_csv_str(&text, &opts).unwrap();
        assert!((r.axis(Axis::Z).unwrap()[0] - 9.80665).abs() < 1e-12);
    }

    /// Small jitter (< 1 %) is resampled onto the mean grid by linear interpolation: a linear
    /// signal stays exactly linear (1e-9).
    #[test]
    fn small_jitter_is_resampled() {
        let mut s = String::from("t,az\n");
        for i in 0..300 {
            let jitter = if i % 2 == 0 { 0.0 } else { 0.00003 }; // 0.3 % of 10 ms
            let t = i as f64 * 0.01 + jitter;
            s.push_str(&format!("{t},{}\n", 2.0 * t));
        }
        let r = read(&s).unwrap();
        assert!(r.resampled);
        assert!(r.dt_rel_std > 1e-3 && r.dt_rel_std < 1e-2);
        let dt = 1.0 / r.sample_rate_hz;
        for (k, v) in r.axis(Axis::Z).unwrap().iter().enumerate() {
            let t = r.t0_s + k as f64 * dt;
            assert!((v - 2.0 * t).abs() < 1e-9, "{k}: {v} vs {}", 2.0 * t);
        }
    }

    /// Each malformed case gives its own error, naming line and column.
    #[test]
    fn malformed_cases() {
        let ok = uniform_csv("t,ax", 100.0, 200, |t| format!("{t}"));
        let replace_line = |n: usize, new: &str| -> String {
            ok.lines()
                .enumerate()
                .map(|(i, l)| {
                    if i + 1 == n {
                        new.to_string()
                    } else {
                        l.to_string()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
        };
        assert_eq!(read(""), Err(CsvError::Empty));
        assert!(matches!(
            read("t,ax,foo\n0,1,2\n"),
            Err(CsvError::UnknownColumn {
                line: 1,
                column: 3,
                ..
            })
        ));
        assert!(matches!(
            read("t,ax,ax\n"),
            Err(CsvError::DuplicateColumn {
                line: 1,
                column: 3,
                ..
            })
        ));
        assert_eq!(read("ax,ay\n1,2\n"), Err(CsvError::MissingTime { line: 1 }));
        assert_eq!(
            read("t\n0\n"),
            Err(CsvError::NoAccelerationColumn { line: 1 })
        );
        assert!(matches!(
            read(&replace_line(5, "0.03,1,2")),
            Err(CsvError::FieldCount {
                line: 5,
                expected: 2,
                found: 3
            })
        ));
        assert!(matches!(
            read(&replace_line(7, "0.05,abc")),
            Err(CsvError::BadNumber {
                line: 7,
                column: 2,
                ..
            })
        ));
        assert!(matches!(
            read(&replace_line(8, "0.06,NaN")),
            Err(CsvError::NonFinite {
                line: 8,
                column: 2,
                ..
            })
        ));
        assert!(matches!(
            read(&replace_line(9, "0.07,inf")),
            Err(CsvError::NonFinite {
                line: 9,
                column: 2,
                ..
            })
        ));
        assert!(matches!(
            read(&replace_line(10, "0.01,1")),
            Err(CsvError::NonMonotonicTime {
                line: 10,
                column: 1,
                ..
            })
        ));
        assert_eq!(
            read("t,ax\n0,1\n0.01,1\n"),
            Err(CsvError::TooFewRows { rows: 2, min: 3 })
        );
        // Line 50 holds t = 0.48; moving it to 0.474 leaves intervals of 4 and 16 ms: the second
        // is a gap (> 1.5 × 10 ms).
        assert!(matches!(
            read(&replace_line(50, "0.474,1")),
            Err(CsvError::Gap {
                line: 51,
                column: 1,
                ..
            })
        ));
        assert!(matches!(
            read(&uniform_csv("t,ax", 100.0, 50, |t| format!("{t}"))),
            Err(CsvError::TooShort { .. })
        ));
    }

    /// Jitter above 1 % (but no gap) is refused with the measured value.
    #[test]
    fn large_jitter_is_refused() {
        let mut s = String::from("t,ax\n");
        for i in 0..300 {
            let jitter = if i % 2 == 0 { 0.0 } else { 0.0015 }; // 15 % of 10 ms
            s.push_str(&format!("{},0\n", i as f64 * 0.01 + jitter));
        }
        match read(&s) {
            Err(CsvError::Jitter {
                rel_std_percent,
                column: 1,
                ..
            }) => assert!(rel_std_percent > 1.0),
            other => panic!("expected a jitter error, got {other:?}"),
        }
    }

    proptest::proptest! {
        /// Never panics: arbitrary text (and arbitrary rows under a valid header) gives Ok or a
        /// typed error.
        #[test]
        fn never_panics(text in "\\PC{0,200}", rows in proptest::collection::vec("[-0-9.,eNaif ]{0,20}", 0..40)) {
            let _ = read(&text);
            let mut s = String::from("t,ax,az\n");
            for r in rows {
                s.push_str(&r);
                s.push('\n');
            }
            let _ = read(&s);
        }
    }

    /// Semicolon and tab delimiters are detected from the header.
    #[test]
    fn detects_delimiters() {
        for d in [";", "\t"] {
            let text = uniform_csv("t,ax", 100.0, 150, |t| format!("{t}")).replace(',', d);
            assert_eq!(read(&text).unwrap().len(), 150);
        }
    }
}
