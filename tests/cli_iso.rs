//! CLI integration tests of `uam-comfort rate-signal` and `weighting`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::f64::consts::PI;
use std::path::PathBuf;

mod common;
use common::cli;

fn temp_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uam-comfort-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

/// 20 s of a 4 Hz, 0.5 m/s² vertical sine at 200 Hz plus gravity (removed with the mean).
fn sine_csv() -> String {
    let fs = 200.0;
    let mut s = String::from("t,ax,ay,az\n");
    for i in 0..(20.0 * fs) as usize {
        let t = i as f64 / fs;
        let z = 9.81 + 0.5 * (2.0 * PI * 4.0 * t).sin();
        s.push_str(&format!("{t:.6},0,0,{z:.9}\n"));
    }
    s
}

/// A valid file gives the JSON fields of the brief; a_w(z) ≈ |Wk(4 Hz)|·0.5/√2 (1 %: digital
/// filter start-up transient over 20 s and 6-digit CSV rounding).
#[test]
fn rate_signal_json_has_the_fields() {
    let path = temp_file("sine.csv", &sine_csv());
    let out = cli(&["rate-signal", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert!((v["sample_rate_hz"].as_f64().unwrap() - 200.0).abs() < 1e-6);
    assert!((v["duration_s"].as_f64().unwrap() - 20.0).abs() < 1e-6);
    let z = &v["axes"]["z"];
    assert_eq!(z["weighting"], "Wk");
    assert_eq!(z["k"], 1.0);
    let expected = 0.967 * 0.5 / 2f64.sqrt();
    assert!(
        (z["a_w"].as_f64().unwrap() - expected).abs() < 0.01 * expected,
        "{z}"
    );
    for key in ["mtvv", "vdv", "crest_factor"] {
        assert!(z[key].is_number(), "{key}: {z}");
    }
    assert_eq!(v["axes"]["x"]["weighting"], "Wd");
    assert!(v["a_v"].is_number());
    assert_eq!(v["comfort"]["iso"], "a little uncomfortable");
    assert_eq!(v["comfort"]["paper"], "low comfort");
    assert!(v["flags"].is_array());
}

/// Text output by default, and `--location back` selects the seat-back factors.
#[test]
fn rate_signal_text_and_location() {
    let path = temp_file("sine2.csv", &sine_csv());
    let out = cli(&["rate-signal", path.to_str().unwrap(), "--location", "back"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let text = out.stdout;
    assert!(text.contains("location back"), "{text}");
    assert!(text.contains("Wc"), "{text}");
}

/// A malformed file exits with code 2 (not a panic, 101) and names line and column.
#[test]
fn malformed_file_exits_2_with_line_and_column() {
    let mut csv = sine_csv();
    csv = csv.replacen("0.015000,0,0,", "0.015000,0,oops,", 1);
    let path = temp_file("bad.csv", &csv);
    let out = cli(&["rate-signal", path.to_str().unwrap()]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    let err = out.stderr;
    assert!(err.contains("line 5, column 3"), "{err}");
}

/// A missing file and an unknown weighting also exit with 2.
#[test]
fn user_errors_exit_2() {
    let out = cli(&["rate-signal", "/nonexistent/file.csv"]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    let out = cli(&["weighting", "Wx", "--freq", "1"]);
    assert_eq!(out.code, 2, "{}", out.stderr);
}

/// `weighting wk --freq 4 --json` reports |Wk(4 Hz)| = 0.967 (Table 3, ±0.0005).
#[test]
fn weighting_json() {
    let out = cli(&["weighting", "wk", "--freq", "4", "--json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let m = v["points"][0]["magnitude"].as_f64().unwrap();
    assert!((m - 0.967).abs() <= 0.0005);
}

/// A phyphox export read with `--in-g`: the same 4 Hz sine given in g rates 9.80665× higher than
/// read as m/s² (ratio exact to 1e-9: the pipeline is linear and the mean is removed).
#[test]
fn phyphox_export_in_g() {
    let fs = 100.0;
    let mut s = String::from(
        "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z (m/s^2)\",\"Absolute acceleration (m/s^2)\"\n",
    );
    for i in 0..(10.0 * fs) as usize {
        let t = i as f64 / fs;
        let z = 1.0 + 0.02 * (2.0 * PI * 4.0 * t).sin();
        s.push_str(&format!("{t:.6},0,0,{z:.9},{z:.9}\n"));
    }
    let path = temp_file("phyphox.csv", &s);
    let run = |extra: &[&str]| -> f64 {
        let mut args = vec!["rate-signal", path.to_str().unwrap(), "--json"];
        args.extend_from_slice(extra);
        let out = cli(&args);
        assert_eq!(out.code, 0, "{}", out.stderr);
        let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
        v["axes"]["z"]["a_w"].as_f64().unwrap()
    };
    let (in_g, in_m_s2) = (run(&["--in-g"]), run(&[]));
    assert!(
        (in_g / in_m_s2 - 9.80665).abs() < 1e-9,
        "{in_g} / {in_m_s2}"
    );
}
