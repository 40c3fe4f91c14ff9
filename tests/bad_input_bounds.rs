//! Bounded resources through the CLI: inputs too big to commit (generated here in a temporary
//! directory) and hostile streams are refused with exit 2, one `error:` line naming what is too
//! big, within a few seconds each; options are checked like scenario fields, naming the flag.

use std::path::{Path, PathBuf};
use std::time::Duration;

mod common;

/// Exit code, stderr and wall time of the CLI under the shared memory cap.
fn run(args: &[&str]) -> (i32, String, Duration) {
    let r = common::cli(args);
    (r.code, r.stderr, r.took)
}

/// The memory cap of the CLI runs is in force: a child started the same way reports it
/// (`ulimit -v`, KiB).
#[test]
fn cli_runs_are_under_the_memory_cap() {
    let r = common::capped("sh", &["-c", "ulimit -v"]);
    assert_eq!(r.stdout.trim(), common::MEMORY_CAP_KIB.to_string(), "{r:?}");
}

/// Each refusal must come within this (a debug binary on a shared CI core; the hangs this guards
/// against ran for minutes).
const BOUND: Duration = Duration::from_secs(10);

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uam-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir.join(name)
}

fn good() -> serde_json::Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/good/mini-vehicle.json");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"))
}

fn write(name: &str, v: &serde_json::Value) -> PathBuf {
    let p = tmp(name);
    std::fs::write(&p, v.to_string()).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    p
}

/// Exit 2, one `error:` line containing `expected`, within [`BOUND`].
fn refused(args: &[&str], expected: &str) {
    let (code, stderr, took) = run(args);
    assert_eq!(code, 2, "{args:?}: stderr {stderr}");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(
        stderr.contains(expected),
        "{args:?}: expected {expected:?} in {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(took < BOUND, "{args:?} took {took:?}");
}

/// `/dev/zero` and `/dev/urandom` are refused at the first NUL (they grew to 2 GB and hung).
#[test]
fn endless_devices_are_refused_at_once() {
    for dev in ["/dev/zero", "/dev/urandom"] {
        if Path::new(dev).exists() {
            refused(&["modes", dev], "binary data: a NUL byte");
        }
    }
}

/// A 2 GiB sparse file is refused from its length, before reading (it took 10 s and 2 GB).
#[test]
fn a_huge_file_is_refused_from_its_size() {
    let p = tmp("sparse.json");
    let f = std::fs::File::create(&p).unwrap_or_else(|e| panic!("{e}"));
    f.set_len(2 << 30).unwrap_or_else(|e| panic!("{e}"));
    let s = p.to_string_lossy();
    refused(&["modes", &s], "a scenario file is at most 64 MiB");
    let _ = std::fs::remove_file(&p);
}

/// A UTF-8 byte-order mark before the JSON is accepted (it was "not valid JSON").
#[test]
fn a_byte_order_mark_is_accepted() {
    let p = tmp("bom.json");
    std::fs::write(&p, format!("\u{feff}{}", good())).unwrap_or_else(|e| panic!("{e}"));
    let (code, stderr, _) = run(&["modes", &p.to_string_lossy()]);
    assert_eq!(code, 0, "{stderr}");
}

/// Model-size budget: 20 000 modes (a faer allocation panic), 500 stations × 200 elements
/// (2.9 TB asked), 5 000 rotors (a 4.8 GB response) are refused naming the field and the excess.
#[test]
fn oversized_models_are_refused_before_allocation() {
    let mut v = good();
    let mode = v["components"][0]["modes"][0].clone();
    v["components"][0]["modes"] = serde_json::Value::Array(
        (0..20_000)
            .map(|k| {
                let mut m = mode.clone();
                m["freq_hz"] = serde_json::json!(1.0 + k as f64);
                m
            })
            .collect(),
    );
    let p = write("modes.json", &v);
    refused(
        &["modes", &p.to_string_lossy()],
        "components[0].modal.modes: 20000 modes, at most 2000 (10 x the limit)",
    );

    let mut v = good();
    let section = v["components"][1]["sections"][0].clone();
    v["components"][1]["stations"] = serde_json::Value::Array(
        (0..500)
            .map(|i| {
                let name = match i {
                    0 => "root".to_owned(),
                    499 => "engine".to_owned(),
                    _ => format!("s{i}"),
                };
                serde_json::json!({"name": name, "position_m": [0.0, 0.5 + 0.01 * i as f64, 0.5]})
            })
            .collect(),
    );
    v["components"][1]["sections"] = serde_json::Value::Array(vec![section; 499]);
    v["components"][1]["elements_per_segment"] = serde_json::json!(200);
    let p = write("stations.json", &v);
    refused(
        &["modes", &p.to_string_lossy()],
        "DOFs in component 'wing' before reduction, at most 3000",
    );

    let mut v = good();
    let rotor = v["operation"]["rotors"][0].clone();
    v["operation"]["rotors"] = serde_json::Value::Array(
        (0..5000)
            .map(|k| {
                let mut r = rotor.clone();
                r["name"] = serde_json::json!(format!("r{k}"));
                r
            })
            .collect(),
    );
    let p = write("rotors.json", &v);
    refused(
        &["seat-response", &p.to_string_lossy()],
        "operation.rotors: 5002 inputs and rotors, at most 1000 (5 x the limit)",
    );
}

/// Two 60 000-character names: the did-you-mean search is bounded (it took 14.5 s).
#[test]
fn huge_names_get_a_fast_answer() {
    let mut v = good();
    let long = "w".repeat(60_000);
    v["components"][1]["name"] = serde_json::json!(long.clone());
    v["connections"][0]["slave"] = serde_json::json!(format!("{}x/root", "w".repeat(59_999)));
    let p = write("names.json", &v);
    refused(
        &["modes", &p.to_string_lossy()],
        "connections[0].slave: no component",
    );
}

/// A megabyte unknown field gives a capped line (it gave a 2 MB line).
#[test]
fn a_megabyte_field_name_gives_a_short_message() {
    let mut v = good();
    v[&"f".repeat(1 << 20)] = serde_json::json!(1);
    let p = write("field.json", &v);
    let (code, stderr, took) = run(&["modes", &p.to_string_lossy()]);
    assert_eq!(code, 2);
    assert!(stderr.len() < 10_000, "{} bytes", stderr.len());
    assert!(stderr.contains("characters elided"), "{stderr}");
    assert!(took < BOUND);
}

/// 19 990 springs between the same two nodes: three warnings and one count line, not 19 989.
#[test]
fn repeated_warnings_are_collapsed() {
    let mut v = good();
    let conns = v["connections"]
        .as_array_mut()
        .unwrap_or_else(|| panic!("connections"));
    for _ in 0..19_990 {
        conns.push(
            serde_json::json!({"kind": "spring", "a": "airframe/tail", "b": "wing/engine",
            "stiffness": [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]}),
        );
    }
    let p = write("springs.json", &v);
    let (code, stderr, took) = run(&["modes", &p.to_string_lossy()]);
    assert_eq!(code, 0, "{stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert!(lines.len() <= 12, "{} warning lines", lines.len());
    assert!(
        lines.iter().any(|l| l.contains("and 19 986 more like it")),
        "{stderr}"
    );
    assert!(took < BOUND * 3, "{took:?}");
}

/// Options are checked like fields and name the flag (they printed negative-frequency rows, NaN
/// or inf, or hung).
#[test]
fn options_are_validated_naming_the_flag() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/good/mini-vehicle.json");
    let p = p.to_string_lossy();
    let frf = |extra: &[&str]| {
        let mut a = vec![
            "frf",
            &*p,
            "--input",
            "wing/engine/fz",
            "--output",
            "pilot/seat_pad/uz",
        ];
        a.extend_from_slice(extra);
        a.into_iter().map(str::to_owned).collect::<Vec<String>>()
    };
    let cases: [(&[&str], &str); 5] = [
        (
            &["--freq-min=-5"],
            "--freq-min: must be finite and >= 0 Hz, got -5",
        ),
        (
            &["--freq-max", "1e300"],
            "--freq-max: 1e300 Hz is outside the plausible range",
        ),
        (
            &["--freq-min", "80", "--freq-max", "10"],
            "--freq-min/--freq-max: reversed range (80 Hz > 10 Hz)",
        ),
        (
            &["--points", "100000000"],
            "--points: 100000000 frequency points, at most 100000",
        ),
        (
            &["--points", "1"],
            "--points: at least 2 frequency points, got 1",
        ),
    ];
    for (extra, expected) in cases {
        let args = frf(extra);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&args, expected);
    }
    refused(
        &["weighting", "Wk", "--freq", "1e308"],
        "--freq: 1e308 Hz is outside the plausible range",
    );
    refused(
        &["weighting", "Wk", "--freq=-1"],
        "--freq: must be finite and >= 0 Hz, got -1",
    );
}
