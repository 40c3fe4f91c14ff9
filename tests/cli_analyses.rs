//! The analyses CLI (`seat-response`, `desync`) on the paper preset: JSON agrees with the library,
//! bad input exits 2.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use serde_json::Value;
use uam_comfort::analyses::Study;
use uam_comfort::analyses::desync::desync;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::model::VehicleSpec;

mod common;
use common::run;

const PAPER: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/scenarios/paper-uam.json"
);
const PASSENGERS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/scenarios/paper-uam-passengers.json"
);

fn read(path: &str) -> VehicleSpec {
    uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path).unwrap()).unwrap()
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
    let spec = read(PAPER);
    let sys = assemble(&spec).unwrap().system;
    let lib = desync(&Study::new(&spec, &sys, None).unwrap(), 0, 0.02).unwrap();
    let lib = &lib[0];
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
    let spec = read(PAPER);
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
    assert!(err.contains("operation.rotors[0].speed_hz"), "{err}");
}

#[test]
fn every_study_takes_occupant_and_names_the_occupant_of_each_result() {
    // Default: every occupant, each result labelled; --occupant NAME: that one only; an unknown
    // name is a user error that lists the seats.
    let (code, out, err) = run(&["seat-response", PASSENGERS, "--points", "3", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let names: Vec<&str> = v["occupants"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["occupant"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["pilot", "copilot", "pax_left", "pax_right"]);
    assert_eq!(v["occupant"], "pilot");
    for study in [
        "seat-response",
        "desync",
        "seat-vs-floor",
        "speed-sweep",
        "phases",
    ] {
        let (code, out, err) = run(&[study, PASSENGERS, "--occupant", "pax_left"]);
        assert_eq!(code, 0, "{study}: {err}");
        assert!(out.contains("occupant pax_left"), "{study}: {out}");
        assert!(!out.contains("occupant pilot"), "{study}");
        let (code, _, err) = run(&[study, PASSENGERS, "--occupant", "pax_lft"]);
        assert_eq!(code, 2, "{study}");
        assert!(err.contains("did you mean 'pax_left'"), "{study}: {err}");
    }
    let (code, out, err) = run(&["desync", PASSENGERS, "--delta-pct", "2", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 4, "one entry per occupant");
    assert_eq!(v[3]["occupant"], "pax_right");
}

#[test]
fn doubled_thrust_doubles_every_study() {
    // The check: every study reads the scenario's loads, not the paper's constants.
    let dir = std::env::temp_dir().join(format!("uam-double-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let doubled = dir.join("doubled.json");
    let text = std::fs::read_to_string(PAPER).unwrap().replace(
        "\"force_n\": [\n            160.0",
        "\"force_n\": [\n            320.0",
    );
    assert!(text.contains("320.0"));
    std::fs::write(&doubled, text).unwrap();
    let d = doubled.to_str().unwrap();
    let value = |args: &[&str], pick: &dyn Fn(&Value) -> f64| -> f64 {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        pick(&serde_json::from_str(&out).unwrap())
    };
    let report = |v: &Value| {
        v["conditions"][0]["occupants"][0]["a_v_m_s2"]
            .as_f64()
            .unwrap()
    };
    let sr = |v: &Value| v["a_v_m_s2"][0].as_f64().unwrap();
    let ds = |v: &Value| v[0]["synchronised_a_v_m_s2"].as_f64().unwrap();
    let sf = |v: &Value| v[0]["seat_accel_z_m_s2"][0].as_f64().unwrap();
    let sw = |v: &Value| v[0]["total_a_v_m_s2"][0].as_f64().unwrap();
    let ph = |v: &Value| v[0]["worst"]["a_v_m_s2"].as_f64().unwrap();
    let sm = |v: &Value| v["locations"][0]["a_v_m_s2"].as_f64().unwrap();
    for (args, pick) in [
        (vec!["report"], &report as &dyn Fn(&Value) -> f64),
        (
            vec![
                "seat-response",
                "--freq-min",
                "10",
                "--freq-max",
                "12",
                "--points",
                "2",
            ],
            &sr,
        ),
        (vec!["desync", "--delta-pct", "2"], &ds),
        (
            vec![
                "seat-vs-floor",
                "--freq-min",
                "10",
                "--freq-max",
                "12",
                "--points",
                "2",
            ],
            &sf,
        ),
        (
            vec![
                "speed-sweep",
                "--speed-min",
                "10",
                "--speed-max",
                "12",
                "--points",
                "2",
            ],
            &sw,
        ),
        (vec!["phases", "--steps", "4"], &ph),
        (vec!["seat-map", "--at", "-1,0.33,0.35"], &sm),
    ] {
        let with = |file: &str| {
            let mut a = vec![args[0], file];
            a.extend(&args[1..]);
            a.push("--json");
            value(&a, pick)
        };
        let (one, two) = (with(PAPER), with(d));
        assert!(
            (two - 2.0 * one).abs() <= 1e-9 * two,
            "{}: {one} then {two}",
            args[0]
        );
    }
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
