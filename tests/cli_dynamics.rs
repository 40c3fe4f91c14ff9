//! The dynamics CLI on the shipped seat-rig scenario, checked against independent computations.
#![allow(clippy::needless_range_loop)] // Gaussian elimination reads best with indices.
#![allow(clippy::unwrap_used)]

use num_complex::Complex64;
use serde_json::Value;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::frf_direct;
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::model::VehicleSpec;

mod common;
use common::{json, run};

const SEAT_RIG: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/scenarios/seat-rig.json"
);

fn seat_rig() -> (VehicleSpec, uam_comfort::dynamics::assembly::Assembly) {
    let text = std::fs::read_to_string(SEAT_RIG).unwrap_or_else(|e| panic!("{e}"));
    let spec: VehicleSpec = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let assembly = assemble(&spec).unwrap_or_else(|e| panic!("{e}"));
    (spec, assembly)
}

/// `export-ss`: H(jω) = C (jωI − A)⁻¹ B + D evaluated here from the exported JSON by a plain
/// complex Gaussian elimination equals the direct solve of (K − ω²M + jωC) X = F in the library,
/// for every input/output pair of the scenario; 1e-9 relative (both are exact up to round-off on a
/// 23-state model).
#[test]
fn exported_state_space_matches_the_direct_solve() {
    let (code, stdout, stderr) = run(&["export-ss", SEAT_RIG, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let ss = json(&stdout);
    let mat = |key: &str| -> Vec<Vec<f64>> {
        ss[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key} missing"))
            .iter()
            .map(|r| {
                r.as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(Value::as_f64)
                    .collect()
            })
            .collect()
    };
    let (a, b, c, d) = (mat("a"), mat("b"), mat("c"), mat("d"));
    let n = a.len();
    let (spec, assembly) = seat_rig();
    let sys = &assembly.system;
    let inputs =
        resolve_all(sys, "inputs", &spec.inputs, resolve_input).unwrap_or_else(|e| panic!("{e}"));
    let outputs = resolve_all(sys, "outputs", &spec.outputs, resolve_output)
        .unwrap_or_else(|e| panic!("{e}"));
    let freqs = [0.7, 2.0, 5.3, 11.0, 47.5];
    let direct = frf_direct(sys, &inputs, &outputs, &freqs).unwrap_or_else(|e| panic!("{e}"));
    let mut worst = 0.0_f64;
    let mut scale = 0.0_f64;
    for (k, &f) in freqs.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        for (i, _) in inputs.iter().enumerate() {
            // Solve (jωI − A) x = B[:, i] by Gaussian elimination with partial pivoting.
            let mut m: Vec<Vec<Complex64>> = (0..n)
                .map(|r| {
                    let mut row: Vec<Complex64> = (0..n)
                        .map(|s| Complex64::new(-a[r][s], if r == s { w } else { 0.0 }))
                        .collect();
                    row.push(Complex64::new(b[r][i], 0.0));
                    row
                })
                .collect();
            for col in 0..n {
                let p = (col..n)
                    .max_by(|&x, &y| m[x][col].norm().total_cmp(&m[y][col].norm()))
                    .unwrap_or(col);
                m.swap(col, p);
                for r in col + 1..n {
                    let factor = m[r][col] / m[col][col];
                    for s in col..=n {
                        let v = m[col][s];
                        m[r][s] -= factor * v;
                    }
                }
            }
            let mut x = vec![Complex64::new(0.0, 0.0); n];
            for r in (0..n).rev() {
                let mut acc = m[r][n];
                for s in r + 1..n {
                    acc -= m[r][s] * x[s];
                }
                x[r] = acc / m[r][r];
            }
            for (o, _) in outputs.iter().enumerate() {
                let h: Complex64 = (0..n).map(|s| x[s] * c[o][s]).sum::<Complex64>() + d[o][i];
                let r = direct.get(k, o, i);
                worst = worst.max((h - r).norm());
                scale = scale.max(r.norm());
            }
        }
    }
    assert!(
        worst <= 1e-9 * scale,
        "max |ΔH| = {worst:e}, max |H| = {scale:e}"
    );
}

/// `frf`: the seat-pad transmissibility of the rig tends to 1 at low frequency (the whole rig moves
/// with the shaker well below its first mode): 0.05 Hz gives |T| within 1 % of 1.
#[test]
fn frf_json_has_the_schema_and_the_quasi_static_limit() {
    let (code, stdout, stderr) = run(&[
        "frf",
        SEAT_RIG,
        "--input",
        "shaker/uz",
        "--output",
        "pilot/seat_pad/uz,pilot/head/uz",
        "--freq-min",
        "0.05",
        "--freq-max",
        "40",
        "--points",
        "64",
        "--log",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let v = json(&stdout);
    let f = v["frequencies_hz"].as_array().map_or(0, Vec::len);
    assert_eq!(f, 64);
    let r = &v["responses"][0];
    // The seat rig's base integrators form the closed-form block: the modal path (docs/dynamics.md).
    assert!(
        v["method"]
            .as_str()
            .is_some_and(|m| m.starts_with("modal residues")),
        "{}",
        v["method"]
    );
    assert_eq!(r["output"], "pilot/seat_pad/az");
    assert_eq!(r["input"], "shaker/uz/accel");
    let (re, im) = (
        r["re"][0].as_f64().unwrap_or(f64::NAN),
        r["im"][0].as_f64().unwrap_or(f64::NAN),
    );
    let t = (re * re + im * im).sqrt();
    assert!((t - 1.0).abs() < 0.01, "|T(0.05 Hz)| = {t}");
}

/// `modes`: the rig's lowest mode is the series-cushion seat mode the assembly tests derive by
/// hand (2.075 Hz, `tests/dynamics_assembly.rs`), labelled by the pilot component; JSON schema.
#[test]
fn modes_json_lists_the_seat_mode_first() {
    let (code, stdout, stderr) = run(&["modes", SEAT_RIG, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let v = json(&stdout);
    let m0 = &v["modes"][0];
    let f0 = m0["frequency_hz"].as_f64().unwrap_or(f64::NAN);
    assert!((f0 - 2.075).abs() < 5e-4, "first mode {f0} Hz");
    assert!(m0["label"].as_str().is_some_and(|l| l.starts_with("pilot")));
    assert!(
        m0["damping_ratio"]
            .as_f64()
            .is_some_and(|z| z > 0.0 && z < 1.0)
    );
    let shares: f64 = m0["energy_fraction"]
        .as_object()
        .map_or(0.0, |o| o.values().filter_map(Value::as_f64).sum());
    assert!((shares - 1.0).abs() < 1e-6, "energy shares sum to {shares}");
    assert_eq!(v["rigid_body_modes"], 0);
}

/// `frf --input` accepts every name the tool prints for an input: the scenario's (`shaker/uz`)
/// and the state-space signal's that `export-ss` and `frf` print (`shaker/uz/accel`); both give
/// the same response to the last bit (same model, same solve).
#[test]
fn frf_input_accepts_the_exported_signal_name() {
    let (code, stdout, stderr) = run(&["export-ss", SEAT_RIG, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let exported = json(&stdout)["inputs"][0]["name"]
        .as_str()
        .unwrap_or_default()
        .to_owned();
    assert_eq!(exported, "shaker/uz/accel");
    let frf = |input: &str| {
        let (code, stdout, stderr) = run(&[
            "frf",
            SEAT_RIG,
            "--input",
            input,
            "--output",
            "pilot/head/uz",
            "--points",
            "8",
            "--json",
        ]);
        assert_eq!(code, 0, "--input {input}: {stderr}");
        json(&stdout)["responses"][0]["re"].clone()
    };
    assert_eq!(frf(&exported), frf("shaker/uz"));
}

/// The text output of `modes` ends with a newline, so that whatever follows (a warning on a
/// terminal that merges stdout and stderr, a shell prompt) starts on its own line.
#[test]
fn modes_text_ends_with_a_newline() {
    let (code, stdout, stderr) = run(&["modes", SEAT_RIG]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.ends_with('\n') && !stdout.ends_with("\n\n"),
        "{stdout:?}"
    );
    assert!(
        stdout
            .lines()
            .next()
            .is_some_and(|l| l.contains("damped_hz"))
    );
}

/// Bad input: exit code 2 with the reason on stderr, never a panic (101).
#[test]
fn bad_scenarios_exit_with_code_2() {
    let dir = std::env::temp_dir().join(format!("uam-cli-dyn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"version\": 1, \"components\": [").unwrap_or_else(|e| panic!("{e}"));
    let (code, _, stderr) = run(&["modes", broken.to_str().unwrap_or_default()]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("broken.json"), "{stderr}");
    let (code, _, stderr) = run(&[
        "frf",
        SEAT_RIG,
        "--input",
        "nowhere/uz",
        "--output",
        "pilot/head/uz",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--input"), "{stderr}");
    let (code, _, stderr) = run(&[
        "frf",
        SEAT_RIG,
        "--input",
        "shaker/uz",
        "--output",
        "pilot/nose/uz",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("pilot/nose"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

const RIG_FRF: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/uff/seat_rig_frf.unv"
);

fn measured(scenario: &str, output: &str, function: &str) -> Value {
    let (code, stdout, stderr) = run(&[
        "frf",
        scenario,
        "--input",
        "shaker/uz",
        "--output",
        output,
        "--measured",
        RIG_FRF,
        "--function",
        function,
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    json(&stdout)
}

/// `frf --measured`: the seat rig's transmissibilities that numpy solved from the published
/// seat, cushion and occupant parameters alone (`fixtures/uff/gen.py`, written by pyuff with 12
/// digits) against the model's at the file's frequencies: FRAC 1 to 1e-12, every magnitude to
/// 1e-9 (measured 6.6e-11 and 3.3e-12: the file's digits), the same peak bin (2.05 Hz for the
/// pad, the damped series-cushion seat mode). The 0 Hz point is left out and counted. The same
/// file against the rig with a parallel cushion (seat mode 2.54 Hz undamped) must not match:
/// FRAC 0.82, model peak at 2.40 Hz (asserted < 0.9 and 2.40).
#[test]
fn frf_measured_compares_a_transmissibility_with_the_model() {
    let v = measured(SEAT_RIG, "pilot/seat_pad/uz", "1");
    let c = &v["comparison"];
    let num = |x: &Value| x.as_f64().unwrap_or(f64::NAN);
    assert_eq!(
        (c["points"].as_u64(), c["excluded_points"].as_u64()),
        (Some(400), Some(1))
    );
    assert!((num(&c["frac"]) - 1.0).abs() < 1e-12, "{c}");
    assert!(num(&c["max_magnitude_rel_diff"]) < 1e-9, "{c}");
    assert!((num(&c["peak_measured_hz"]) - 2.05).abs() < 1e-9, "{c}");
    assert_eq!(c["peak_model_hz"], c["peak_measured_hz"]);
    assert_eq!(v["measured"]["type"], "FRF");
    assert_eq!(v["measured"]["response"]["node"], 2);
    assert_eq!(v["frequencies_hz"].as_array().map(Vec::len), Some(400));
    assert_eq!(v["responses"][0]["output"], "pilot/seat_pad/az");
    let seat = measured(SEAT_RIG, "pilot/seat/uz", "2");
    assert_eq!(seat["measured"]["type"], "transmissibility");
    assert!((num(&seat["comparison"]["frac"]) - 1.0).abs() < 1e-12);
    assert!(num(&seat["comparison"]["max_magnitude_rel_diff"]) < 1e-9);

    let dir = std::env::temp_dir().join(format!("uam-frf-measured-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let parallel = dir.join("seat-rig-parallel.json");
    let text = std::fs::read_to_string(SEAT_RIG)
        .unwrap()
        .replace("\"series\"", "\"parallel\"");
    std::fs::write(&parallel, text).unwrap();
    let p = measured(parallel.to_str().unwrap(), "pilot/seat_pad/uz", "1");
    let pc = &p["comparison"];
    assert!(num(&pc["frac"]) < 0.9, "{pc}");
    assert!((num(&pc["peak_model_hz"]) - 2.40).abs() < 1e-9, "{pc}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `frf --measured` refusals: a displacement output against an acceleration numerator names
/// record 9 and its line; two functions and no `--function` lists both; a grid option with
/// `--measured` is a usage error (the grid is the file's).
#[test]
fn frf_measured_refuses_mismatched_units_and_ambiguous_files() {
    let base = [
        "frf",
        SEAT_RIG,
        "--input",
        "shaker/uz",
        "--measured",
        RIG_FRF,
    ];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        run(&a)
    };
    let (code, _, e) = with(&["--output", "pilot/seat_pad/uz:disp", "--function", "1"]);
    assert_eq!(code, 2);
    assert!(
        e.contains("seat_rig_frf.unv:11: dataset 58 record 9") && e.contains("displacement (8)"),
        "{e}"
    );
    let (code, _, e) = with(&["--output", "pilot/seat_pad/uz"]);
    assert_eq!(code, 2);
    assert!(
        e.contains("--function") && e.contains("1: FRF") && e.contains("2: transmissibility"),
        "{e}"
    );
    let (code, _, e) = with(&[
        "--output",
        "pilot/seat_pad/uz",
        "--function",
        "1",
        "--points",
        "8",
    ]);
    assert_ne!(code, 0);
    assert!(e.contains("cannot be used with"), "{e}");
}
