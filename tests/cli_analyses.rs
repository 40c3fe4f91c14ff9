//! The analyses CLI (`seat-response`, `desync`) on the paper preset: JSON agrees with the library,
//! bad input exits 2.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use serde_json::Value;
use std::process::Command;
use uam_comfort::analyses::desync::desync;
use uam_comfort::analyses::flight::{FlightCondition, engine_nodes};
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::model::VehicleSpec;

const PAPER: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/scenarios/paper-uam.json"
);

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn seat_response_json_has_the_grid_and_three_axes() {
    // The grid is the requested linear one (endpoints exact); three axes per quantity.
    let (code, out, err) = run(&["seat-response", PAPER, "--points", "5", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let f = v["frequencies_hz"].as_array().unwrap();
    assert_eq!(f.len(), 5);
    assert_eq!(f[0].as_f64().unwrap(), 0.5);
    assert_eq!(f[4].as_f64().unwrap(), 80.0);
    assert_eq!(v["weighted_m_s2"].as_array().unwrap().len(), 3);
    assert_eq!(v["a_v_m_s2"].as_array().unwrap().len(), 5);
}

#[test]
fn desync_json_matches_the_library() {
    // Same code path: the CLI's synchronised a_v equals the library's to round-trip precision
    // (serde_json prints f64 exactly).
    let (code, out, err) = run(&["desync", PAPER, "--delta-pct", "2", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(PAPER).unwrap()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let lib = desync(
        &sys,
        &engine_nodes(&spec),
        &FlightCondition::cruise(),
        10.0,
        0.02,
    )
    .unwrap();
    let cli = v[0]["synchronised_a_v_m_s2"].as_f64().unwrap();
    assert!(
        (cli - lib.synchronised_a_v_m_s2).abs() <= 1e-12 * cli,
        "CLI {cli:e} vs library {:e}",
        lib.synchronised_a_v_m_s2
    );
    assert_eq!(v[0]["cases"].as_array().unwrap().len(), 8);
}

#[test]
fn bad_input_exits_2() {
    // Unknown condition, out-of-range detuning, missing file: user errors (exit 2).
    for args in [
        vec!["seat-response", PAPER, "--condition", "hover"],
        vec!["desync", PAPER, "--delta-pct", "0"],
        vec!["desync", PAPER, "--delta-pct", "150"],
        vec!["seat-response", "/nonexistent.json"],
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{err}");
    }
}

#[test]
fn report_json_equals_the_library_report_and_bad_operation_exits_2() {
    // The CLI prints the library's report through serde (shortest round-trip floats). Two runs of
    // the same code agree to the last few ulps only (faer's SIMD kernels depend on the buffers'
    // alignment), so numbers are compared to 1e-12 relative; web/e2e.mjs compares the browser's
    // report with this JSON to 1e-9.
    let (code, out, err) = run(&["report", PAPER, "--json"]);
    assert_eq!(code, 0, "{err}");
    let cli: Value = serde_json::from_str(&out).unwrap();
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(PAPER).unwrap()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let modes = uam_comfort::analyses::seat_response::coupled_modes(&sys).unwrap();
    let lib = uam_comfort::analyses::report::report(&spec, &sys, &modes).unwrap();
    let lib = serde_json::to_value(&lib).unwrap();
    assert_json_close(&cli, &lib, 1e-12, "report");
    assert!(
        lib["conditions"][0]["occupants"][0]["a_v_m_s2"]
            .as_f64()
            .unwrap()
            > 0.0
    );

    let dir = std::env::temp_dir().join(format!("uam-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad-speed.json");
    let text = std::fs::read_to_string(PAPER).unwrap().replacen(
        "\"speed_hz\": 10.0",
        "\"speed_hz\": -3.0",
        1,
    );
    std::fs::write(&bad, text).unwrap();
    let (code, _, err) = run(&["report", bad.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("operation.engines[0].speed_hz"), "{err}");
}

/// `a` and `b` have the same structure and strings; numbers agree to `rel` relative.
fn assert_json_close(a: &Value, b: &Value, rel: f64, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= rel * x.abs().max(y.abs()),
                "{path}: {x} vs {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths");
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                assert_json_close(x, y, rel, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{path}: keys"
            );
            for (k, v) in x {
                assert_json_close(v, &y[k], rel, &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}
