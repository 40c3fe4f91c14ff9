//! Calibration targets from a universal file (dataset 55) through the CLI: the test modes of a
//! perturbed seat rig, computed by an independent numpy model and written by pyuff
//! (`tests/fixtures/calibration/gen.py`), calibrate `seat-rig.json` back to the perturbed values;
//! bad files and node maps are refused with the file, line and field.

#![allow(clippy::unwrap_used)]

use serde_json::Value;
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> String {
    format!(
        "{}/tests/fixtures/calibration/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn rig() -> String {
    format!(
        "{}/assets/scenarios/seat-rig.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn run_cli(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// File nodes 1..5 of the generator: seat, pelvis, viscera, chest, head.
const NODE_MAP: [&str; 5] = [
    "pilot/seat=1",
    "pilot/pelvis=2",
    "pilot/viscera=3",
    "pilot/chest=4",
    "pilot/head=5",
];

fn calibrate(file: &str, free: &[&str]) -> Value {
    let mut args = vec![
        "calibrate".to_owned(),
        rig(),
        "--targets".into(),
        fixture(file),
    ];
    for n in NODE_MAP {
        args.push("--node".into());
        args.push(n.into());
    }
    for f in free {
        args.push("--free".into());
        args.push(format!("{f}=1:1e6"));
    }
    args.push("--json".into());
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, out, err) = run_cli(&a);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

/// Recovery to the accuracy the file allows. pyuff writes `%13.5E`: each frequency (and ζ) is
/// rounded to 6 significant digits, a relative error ≤ 5e-6 (×(1 + ζ²/(1 − ζ²)) for a damped
/// frequency `f_n √(1 − ζ²)` formed from two rounded numbers). To first order the fitted
/// log-parameters then move by at most `‖δr‖/σ_min` (σ_min the smallest singular value of the
/// scaled Jacobian, which the run reports), with `‖δr‖ ≤ √(Σ_t e_t²)`: that bound is the
/// tolerance, and the recovered values must lie inside it.
fn check_recovery(v: &Value, truth: &Value, group: &str) {
    assert_eq!(v["status"], "converged", "{}", v["identifiability"]);
    let sigma_min = v["identifiability"]["singular_values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    let e2: f64 = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let zeta = m["damping_ratio"].as_f64().unwrap_or(0.0);
            let e = if m["kind"] == "damped" {
                5e-6 * (1.0 + zeta * zeta / (1.0 - zeta * zeta))
            } else {
                5e-6
            };
            e * e
        })
        .sum();
    let tol = e2.sqrt() / sigma_min;
    for p in v["parameters"].as_array().unwrap() {
        let path = p["path"].as_str().unwrap();
        let want = truth[group][path].as_f64().unwrap();
        let got = p["final"].as_f64().unwrap();
        let err = (got / want).ln().abs();
        eprintln!("{group} {path}: {got} vs {want}: |ln ratio| {err:.2e} (bound {tol:.2e})");
        assert!(err <= tol, "{path}: {got} vs {want}: {err:e} > {tol:e}");
        assert!(err < 1e-3, "{path}: {err:e}");
    }
}

/// Undamped test modes (ζ = 0 in record 8) of the rig with seat stiffness ×1.3, cushion
/// stiffness ×0.8 and seat mass ×1.2: the three come back within the rounding bound; every
/// target pairs by MAC with its mode (MAC > 0.9999: the independent model has the same shapes)
/// and the five frequencies match to the file's 6 digits.
#[test]
fn undamped_test_modes_from_pyuff_recover_stiffness_and_mass() {
    let truth: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("seat-rig-gvt.json")).unwrap())
            .unwrap();
    let v = calibrate(
        "seat-rig-gvt.unv",
        &[
            "components[0].seat.seat_stiffness_n_m",
            "components[0].seat.cushion_stiffness_n_m",
            "components[0].seat.seat_mass_kg",
        ],
    );
    check_recovery(&v, &truth, "undamped");
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 5);
    for (k, m) in modes.iter().enumerate() {
        assert_eq!(m["kind"], "undamped");
        assert_eq!(m["label"], format!("UFF mode {}", k + 1));
        assert!(m["mac"].as_f64().unwrap() > 0.9999, "{m}");
        assert!(m["relative_error"].as_f64().unwrap().abs() < 6e-6, "{m}");
    }
}

/// Damped test modes (ζ > 0 in record 8: poles of the damped rig with seat stiffness ×0.9 and
/// seat damping ×1.5) become damped targets `f_n √(1 − ζ²)`, and the two come back within the
/// rounding bound. The file's shapes are real parts of complex modes, so their MAC with the
/// model's real modes is below 1; the pairing still finds each mode.
#[test]
fn damped_test_modes_from_pyuff_recover_stiffness_and_damping() {
    let truth: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("seat-rig-gvt.json")).unwrap())
            .unwrap();
    let v = calibrate(
        "seat-rig-gvt-damped.unv",
        &[
            "components[0].seat.seat_stiffness_n_m",
            "components[0].seat.seat_damping_n_s_m",
        ],
    );
    check_recovery(&v, &truth, "damped");
    for m in v["modes"].as_array().unwrap() {
        assert_eq!(m["kind"], "damped");
        assert!(m["relative_error"].as_f64().unwrap().abs() < 2e-5, "{m}");
    }
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uam-calibrate-uff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn refused(targets: &Path, extra: &[&str]) -> String {
    let rig = rig();
    let mut args = vec![
        "calibrate",
        rig.as_str(),
        "--targets",
        targets.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let (code, _, err) = run_cli(&args);
    assert_eq!(code, 2, "{err}");
    err
}

/// No dataset 55, an unmapped node, a NaN, a mapped node no mode holds, and a universal file
/// without parameters: exit 2 with the file, line and field.
#[test]
fn bad_universal_files_and_node_maps_are_refused_with_line_and_field() {
    let free = "components[0].seat.seat_stiffness_n_m=1e3:1e6";
    let gvt = fixture("seat-rig-gvt.unv");
    let record58 = format!(
        "{}/tests/fixtures/uff/record58.unv",
        env!("CARGO_MANIFEST_DIR")
    );
    let e = refused(Path::new(&record58), &["--free", free]);
    assert!(
        e.contains("record58.unv: dataset 55: no normal mode"),
        "{e}"
    );
    // Node 5 (head) not mapped: named at its first record 10 (line 39 of the file).
    let mut args: Vec<&str> = Vec::new();
    for n in &NODE_MAP[..4] {
        args.extend(["--node", n]);
    }
    args.extend(["--free", free]);
    let e = refused(Path::new(&gvt), &args);
    assert!(
        e.contains("seat-rig-gvt.unv:39: dataset 55 mode 1 node 5: file node 5 is not mapped"),
        "{e}"
    );
    let mut all: Vec<&str> = Vec::new();
    for n in &NODE_MAP {
        all.extend(["--node", n]);
    }
    let e = refused(Path::new(&gvt), &all);
    assert!(e.contains("holds no parameters"), "{e}");
    let mut extra = all.clone();
    extra.extend(["--node", "pilot/seat_pad=9", "--free", free]);
    let e = refused(Path::new(&gvt), &extra);
    assert!(e.contains("file node 9 is in no dataset 55 mode"), "{e}");
    let text = std::fs::read_to_string(&gvt).unwrap();
    let nan = text.replacen(
        "  0.00000e+00  0.00000e+00 ",
        "  0.00000e+00          NaN ",
        1,
    );
    assert_ne!(nan, text);
    let p = temp("nan.unv", &nan);
    let mut extra = all.clone();
    extra.extend(["--free", free]);
    let e = refused(&p, &extra);
    assert!(
        e.contains("nan.unv:31: dataset 55 mode 1 node 1 value 2: 'NaN'"),
        "{e}"
    );
    let e = refused(&p, &["--node", "seat=1", "--free", free]);
    assert!(e.contains("--node: 'seat'"), "{e}");
    let json = temp("t.json", "{}");
    let e = refused(&json, &["--node", "pilot/seat=1"]);
    assert!(e.contains("go with a universal file"), "{e}");
}
