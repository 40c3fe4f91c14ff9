//! In-process timing of the core for `scripts/compare-peers`, so that process start-up, file
//! reading and JSON printing do not count (the Python peers are timed the same way, inside one
//! interpreter, on data already in memory).
//!
//! ```text
//! peer_timing frf  <scenario.json> <f_min_hz> <f_max_hz> <points> <repeats> <out.f64>
//! peer_timing rate <record.f64> <sample_rate_hz> <repeats>
//! ```
//!
//! `frf`: the scenario's state space (all its inputs and outputs, the one `uam-comfort export-ss`
//! writes), then `frf_fast` (factorisation + evaluation) on a linear grid, timed `repeats` times;
//! writes `H` as little-endian f64 pairs (re, im) in the order frequency, output, input; prints
//! the timings as JSON. `rate`: a three-axis record stored as little-endian f64, x then y then z
//! (equal lengths), rated with the streaming digital filters (seat surface); prints the metrics
//! per axis and the timings as JSON.
//!
//! Build: `cargo build --profile bench --no-default-features --example peer_timing` (the bench
//! profile keeps the UI dev-dependencies at opt-level 0, see Cargo.toml).

use std::time::Instant;

use serde_json::json;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{frf_fast, linear_grid};
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::build_state_space;
use uam_comfort::iso2631::rating::{RatingOptions, rate_record};
use uam_comfort::iso2631::signal_csv::AccelRecord;
use uam_comfort::model::VehicleSpec;

type BoxError = Box<dyn std::error::Error>;

/// Median, minimum and maximum of the timings, s, and the timings in run order.
fn summary(times_s: &mut [f64]) -> serde_json::Value {
    let in_order = times_s.to_vec();
    times_s.sort_by(f64::total_cmp);
    let n = times_s.len();
    let median = if !n.is_multiple_of(2) {
        times_s[n / 2]
    } else {
        0.5 * (times_s[n / 2 - 1] + times_s[n / 2])
    };
    json!({"median_s": median, "min_s": times_s[0], "max_s": times_s[n - 1], "repeats": n,
           "times_s": in_order})
}

fn arg<T: std::str::FromStr>(args: &[String], i: usize, what: &str) -> Result<T, BoxError>
where
    T::Err: std::fmt::Display,
{
    let s = args
        .get(i)
        .ok_or_else(|| format!("missing argument <{what}>"))?;
    s.parse::<T>()
        .map_err(|e| format!("<{what}> = '{s}': {e}").into())
}

fn frf(args: &[String]) -> Result<(), BoxError> {
    let scenario: String = arg(args, 2, "scenario.json")?;
    let f_min: f64 = arg(args, 3, "f_min_hz")?;
    let f_max: f64 = arg(args, 4, "f_max_hz")?;
    let points: usize = arg(args, 5, "points")?;
    let repeats: usize = arg(args, 6, "repeats")?;
    let out: String = arg(args, 7, "out.f64")?;
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(&scenario)?)?;
    let sys = assemble(&spec)?.system;
    let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input)?;
    let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output)?;
    let ss = build_state_space(&sys, &inputs, &outputs)?;
    let grid = linear_grid(f_min, f_max, points)?;
    let mut times = Vec::with_capacity(repeats.max(1));
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let r = frf_fast(std::hint::black_box(&ss), &grid)?;
        times.push(t.elapsed().as_secs_f64());
        last = Some(r);
    }
    let (h, method) = last.ok_or("no run")?;
    let bytes: Vec<u8> = h
        .values
        .iter()
        .flat_map(|v| [v.re.to_le_bytes(), v.im.to_le_bytes()])
        .flatten()
        .collect();
    std::fs::write(&out, bytes)?;
    println!(
        "{}",
        json!({
            "states": ss.a.nrows(),
            "inputs": ss.b.ncols(),
            "outputs": ss.c.nrows(),
            "points": points,
            "method": format!("{method:?}"),
            "timing": summary(&mut times),
        })
    );
    Ok(())
}

fn rate(args: &[String]) -> Result<(), BoxError> {
    let path: String = arg(args, 2, "record.f64")?;
    let fs: f64 = arg(args, 3, "sample_rate_hz")?;
    let repeats: usize = arg(args, 4, "repeats")?;
    let bytes = std::fs::read(&path)?;
    let values: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect();
    if values.is_empty() || !values.len().is_multiple_of(3) {
        return Err(format!("{path}: {} values, not 3 equal axes", values.len()).into());
    }
    let n = values.len() / 3;
    let record = AccelRecord {
        sample_rate_hz: fs,
        t0_s: 0.0,
        axes: [
            Some(values[..n].to_vec()),
            Some(values[n..2 * n].to_vec()),
            Some(values[2 * n..].to_vec()),
        ],
        resampled: false,
        dt_rel_std: 0.0,
    };
    let options = RatingOptions::default();
    let mut times = Vec::with_capacity(repeats.max(1));
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let r = rate_record(std::hint::black_box(&record), &options)?;
        times.push(t.elapsed().as_secs_f64());
        last = Some(r);
    }
    let rating = last.ok_or("no run")?;
    let axes: Vec<serde_json::Value> = rating
        .axes
        .iter()
        .map(|a| {
            json!({
                "axis": format!("{:?}", a.axis),
                "weighting": format!("{:?}", a.weighting),
                "a_w_m_s2": a.metrics.a_w,
                "vdv_m_s1_75": a.metrics.vdv,
                "mtvv_m_s2": a.metrics.mtvv,
            })
        })
        .collect();
    println!(
        "{}",
        json!({
            "samples_per_axis": n,
            "axes": axes,
            "a_v_m_s2": rating.a_v_m_s2,
            "timing": summary(&mut times),
        })
    );
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let result = match args.get(1).map(String::as_str) {
        Some("frf") => frf(&args),
        Some("rate") => rate(&args),
        _ => Err("usage: peer_timing frf <scenario.json> <f_min_hz> <f_max_hz> <points> <repeats> <out.f64> | rate <record.f64> <sample_rate_hz> <repeats>".into()),
    };
    if let Err(e) = result {
        eprintln!("peer_timing: {e}");
        std::process::exit(2);
    }
}
