//! Checks of command-line option values, like the scenario's field checks but naming the flag:
//! `--freq-min: must be finite and >= 0 Hz, got -5`, `--freq-min/--freq-max: reversed range
//! (80 Hz > 10 Hz)`, `--points: 100000000 frequency points, at most 100000 (1000 x the limit)`.
//! Each returns the value on success, so a call site reads
//! `let (lo, hi) = options::freq_range("--freq-min", "--freq-max", args.freq_min, args.freq_max)?;`.

use crate::UserError;
use uam_comfort::model::budget::{self, MAX_FREQUENCY_POINTS};
use uam_comfort::model::validate::fmt_num;

/// Highest frequency an option may name, Hz (the scenario's `freq_hz` bound; ISO 2631-1
/// weightings are defined to 400 Hz at most).
pub const MAX_FREQ_HZ: f64 = 1e6;
/// Largest magnitude of any other numeric option (a speed, a duration, a mass): far beyond any
/// use, small enough that squares and products stay finite.
pub const MAX_MAGNITUDE: f64 = 1e9;

fn fail<T>(flag: &str, reason: String) -> Result<T, UserError> {
    Err(UserError(format!("{flag}: {reason}")))
}

/// A frequency in Hz: finite, `>= 0` and at most [`MAX_FREQ_HZ`].
pub fn frequency(flag: &str, f_hz: f64) -> Result<f64, UserError> {
    if !(f_hz.is_finite() && f_hz >= 0.0) {
        return fail(
            flag,
            format!("must be finite and >= 0 Hz, got {}", fmt_num(f_hz)),
        );
    }
    if f_hz > MAX_FREQ_HZ {
        return fail(
            flag,
            format!(
                "{} Hz is outside the plausible range (at most {} Hz)",
                fmt_num(f_hz),
                fmt_num(MAX_FREQ_HZ)
            ),
        );
    }
    Ok(f_hz)
}

/// A frequency range `lo < hi`, each checked by [`frequency`]; a reversed or empty range is
/// called so, naming both flags.
pub fn freq_range(
    lo_flag: &str,
    hi_flag: &str,
    lo_hz: f64,
    hi_hz: f64,
) -> Result<(f64, f64), UserError> {
    let lo = frequency(lo_flag, lo_hz)?;
    let hi = frequency(hi_flag, hi_hz)?;
    if lo > hi {
        return fail(
            &format!("{lo_flag}/{hi_flag}"),
            format!(
                "reversed range ({} Hz > {} Hz): swap them",
                fmt_num(lo),
                fmt_num(hi)
            ),
        );
    }
    if lo == hi {
        return fail(
            &format!("{lo_flag}/{hi_flag}"),
            format!("empty range (both {} Hz)", fmt_num(lo)),
        );
    }
    Ok((lo, hi))
}

/// A number of frequency points: between 2 and [`MAX_FREQUENCY_POINTS`].
pub fn points(flag: &str, n: usize) -> Result<usize, UserError> {
    if n < 2 {
        return fail(flag, format!("at least 2 frequency points, got {n}"));
    }
    if n > MAX_FREQUENCY_POINTS {
        let e = budget::check_response_size(flag, 0, 1, 1, n);
        return Err(UserError(e.err().map_or_else(
            || format!("{flag}: at most {MAX_FREQUENCY_POINTS}, got {n}"),
            |e| e.to_string(),
        )));
    }
    Ok(n)
}

/// A strictly positive number, finite and at most [`MAX_MAGNITUDE`].
pub fn positive(flag: &str, v: f64) -> Result<f64, UserError> {
    if !(v.is_finite() && v > 0.0) {
        return fail(flag, format!("must be finite and > 0, got {}", fmt_num(v)));
    }
    if v > MAX_MAGNITUDE {
        return fail(
            flag,
            format!(
                "{} is outside the plausible range (at most {})",
                fmt_num(v),
                fmt_num(MAX_MAGNITUDE)
            ),
        );
    }
    Ok(v)
}

/// The size of one frequency response requested by `flag` (`--points`): entries and work against
/// the model's `states` ([`budget::check_response_size`]).
pub fn response_size(
    flag: &str,
    states: usize,
    inputs: usize,
    outputs: usize,
    points: usize,
) -> Result<(), UserError> {
    budget::check_response_size(flag, states, inputs, outputs, points)
        .map_err(|e| UserError(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn msg<T: std::fmt::Debug>(r: Result<T, UserError>) -> String {
        match r {
            Ok(v) => panic!("accepted {v:?}"),
            Err(e) => e.message().trim_start_matches("error: ").to_owned(),
        }
    }

    /// Each refusal names the flag and the reason; in-range values pass through.
    #[test]
    fn option_errors_name_the_flag() {
        assert_eq!(
            msg(freq_range("--freq-min", "--freq-max", -5.0, 80.0)),
            "--freq-min: must be finite and >= 0 Hz, got -5"
        );
        assert!(
            msg(freq_range("--freq-min", "--freq-max", 0.5, 1e300))
                .starts_with("--freq-max: 1e300 Hz")
        );
        assert!(
            msg(freq_range("--freq-min", "--freq-max", 80.0, 10.0))
                .starts_with("--freq-min/--freq-max: reversed range")
        );
        assert!(msg(frequency("--freq", 1e308)).starts_with("--freq: 1e308 Hz is outside"));
        assert!(
            msg(points("--points", 100_000_000))
                .starts_with("--points: 100000000 frequency points, at most 100000")
        );
        assert!(msg(points("--points", 1)).starts_with("--points: at least 2"));
        assert!(msg(positive("--rotor-hz", 1e300)).starts_with("--rotor-hz: 1e300 is outside"));
        assert!(msg(positive("--rotor-hz", f64::NAN)).starts_with("--rotor-hz: must be finite"));
        assert_eq!(
            freq_range("--freq-min", "--freq-max", 0.5, 80.0).ok(),
            Some((0.5, 80.0))
        );
        assert_eq!(points("--points", 512).ok(), Some(512));
        assert_eq!(positive("--rotor-hz", 10.0).ok(), Some(10.0));
    }
}
