//! Line-by-line reading and the numbers of fixed-format files.
//!
//! A reader is a [`LineSink`]: it is fed one line at a time with its number, so the same reader
//! runs over a `&str` ([`feed_str`]) and over a stream ([`feed_reader`]) without holding the file.
//! The drivers enforce [`MAX_IMPORT_BYTES`] and [`MAX_IMPORT_LINE_BYTES`].

use std::io::BufRead;

use super::ImportError;
use crate::model::budget::{MAX_IMPORT_BYTES, MAX_IMPORT_LINE_BYTES};

/// A reader fed one line at a time (`number` from 1, `text` without the line end).
pub trait LineSink {
    /// Take one line.
    fn line(&mut self, number: usize, text: &str) -> Result<(), ImportError>;
}

/// Feed every line of `text` to `sink`.
pub fn feed_str<S: LineSink>(sink: &mut S, file: &str, text: &str) -> Result<(), ImportError> {
    if text.len() as u64 > MAX_IMPORT_BYTES {
        return Err(ImportError::new(
            file,
            0,
            "file size",
            format!("{} bytes, at most {MAX_IMPORT_BYTES}", text.len()),
        ));
    }
    for (i, line) in text.lines().enumerate() {
        check_line(file, i + 1, line.len())?;
        sink.line(i + 1, line)?;
    }
    Ok(())
}

/// Feed every line of a stream to `sink`, one line in memory at a time.
pub fn feed_reader<S: LineSink, R: BufRead>(
    sink: &mut S,
    file: &str,
    mut reader: R,
) -> Result<(), ImportError> {
    let mut buf = Vec::new();
    let mut total: u64 = 0;
    let mut number = 0;
    loop {
        buf.clear();
        let r: &mut R = &mut reader;
        let n = std::io::Read::take(r, MAX_IMPORT_LINE_BYTES as u64 + 2)
            .read_until(b'\n', &mut buf)
            .map_err(|e| ImportError::new(file, number + 1, "file", format!("cannot read: {e}")))?;
        if n == 0 {
            return Ok(());
        }
        number += 1;
        total += n as u64;
        if total > MAX_IMPORT_BYTES {
            return Err(ImportError::new(
                file,
                number,
                "file size",
                format!("more than {MAX_IMPORT_BYTES} bytes"),
            ));
        }
        while matches!(buf.last(), Some(b'\n' | b'\r')) {
            buf.pop();
        }
        check_line(file, number, buf.len())?;
        let text = String::from_utf8_lossy(&buf);
        sink.line(number, &text)?;
    }
}

fn check_line(file: &str, number: usize, len: usize) -> Result<(), ImportError> {
    if len > MAX_IMPORT_LINE_BYTES {
        return Err(ImportError::new(
            file,
            number,
            "line length",
            format!("more than {MAX_IMPORT_LINE_BYTES} bytes: not a text file of this format?"),
        ));
    }
    Ok(())
}

/// A Fortran real as printed: `1.5E+03`, `1.96451200D+03` (double precision `D` exponent),
/// `0.0`, `.25`. `None` if it is not a finite number (NaN and infinities are refused).
pub fn fortran_real(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() || t.len() > 40 {
        return None;
    }
    let v: f64 = if t.contains(['D', 'd']) {
        t.replace(['D', 'd'], "E").parse().ok()?
    } else {
        t.parse().ok()?
    };
    // "nan", "inf" parse in Rust; a file's NaN is an error, never a value.
    if v.is_finite() && !t.contains(['n', 'N', 'i', 'I']) {
        Some(v)
    } else {
        None
    }
}

/// A NASTRAN bulk-data real: as [`fortran_real`] and also with an implicit exponent
/// (`1.5-3` = 1.5E-3, `7.+10`; MSC Nastran Quick Reference Guide, "Format of Bulk Data
/// Entries": "real numbers ... may be written with or without the E").
pub fn nastran_real(s: &str) -> Option<f64> {
    let t = s.trim();
    if let Some(v) = fortran_real(t) {
        return Some(v);
    }
    if !t.contains('.') || t.contains(['e', 'E', 'd', 'D']) {
        return None;
    }
    let sign_at = t
        .char_indices()
        .skip(1)
        .find(|&(_, c)| c == '+' || c == '-')
        .map(|(i, _)| i)?;
    let (mantissa, exponent) = t.split_at(sign_at);
    fortran_real(&format!("{mantissa}E{exponent}"))
}

/// A non-negative integer field.
pub fn integer(s: &str) -> Option<u64> {
    s.trim().parse().ok()
}

/// The characters `from..to` (0-based, end exclusive) of a line, or what there is of them.
pub fn columns(line: &str, from: usize, to: usize) -> &str {
    let end = to.min(line.len());
    if from >= end {
        return "";
    }
    line.get(from..end).unwrap_or("")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The number forms of the formats' manuals: Fortran `D` exponents (NASTRAN-95 weight
    /// generator), E13.6, `0.0`, NASTRAN bulk data implicit exponents; NaN refused.
    #[test]
    fn numbers_in_fortran_and_nastran_forms() {
        assert_eq!(fortran_real("1.96451200D+03"), Some(1964.512));
        assert_eq!(fortran_real(" -7.726579E-03"), Some(-7.726579e-3));
        assert_eq!(fortran_real("0.0"), Some(0.0));
        assert_eq!(fortran_real(".25"), Some(0.25));
        assert_eq!(fortran_real("NaN"), None);
        assert_eq!(fortran_real("inf"), None);
        assert_eq!(nastran_real("1.5-3"), Some(1.5e-3));
        assert_eq!(nastran_real("7.+10"), Some(7e10));
        assert_eq!(nastran_real("-.5+2"), Some(-50.0));
        assert_eq!(nastran_real("12"), Some(12.0));
        assert_eq!(columns("abc", 1, 10), "bc");
        assert_eq!(columns("abc", 5, 10), "");
    }
}
