//! `uam-comfort inspect` and `uam-comfort import nastran|uff` on the NASTRAN-95 and pyuff
//! fixtures: the JSON contract of the issue, and the imported airframe put into the paper
//! scenario in place of its own, validated and reported.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
}

fn fixture(p: &str) -> String {
    format!("{}/tests/fixtures/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> (bool, String, String) {
    let o = bin().args(args).output().unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `inspect --json`: `grids`, `modes` with `frequency_hz` and `generalized_mass`, `mass_kg`,
/// `cg_m`, `inertia_kg_m2` (the weight generator's, tensor convention).
#[test]
fn inspect_json_contract() {
    let (ok, out, err) = run(&[
        "inspect",
        &fixture("nastran/stick.f06"),
        &fixture("nastran/stick.pch"),
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["grids"], 10);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 14);
    assert_eq!(modes[6]["frequency_hz"], 1.852028);
    assert_eq!(modes[6]["generalized_mass"], 1.0);
    assert_eq!(v["roots_without_vectors"], 40);
    assert!((v["mass_kg"].as_f64().unwrap() - 1061.50206).abs() < 1e-5);
    assert_eq!(v["cg_m"][0], 3.850123872);
    assert_eq!(v["inertia_kg_m2"][0][2], -156.3392062);
    let (ok, out, err) = run(&["inspect", &fixture("uff/stick.unv"), "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["grids"], 10);
    assert_eq!(v["modes"].as_array().unwrap().len(), 14);
    assert!((v["mass_kg"].as_f64().unwrap() - 1061.50206).abs() < 0.1);
}

fn temp_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uam-comfort-cli-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, contents).unwrap();
    p
}

/// The paper scenario with its airframe replaced by `entry` (same component name, the paper's
/// attachment node names), reported by the CLI.
fn report_with_airframe(entry: &str, tag: &str) {
    let paper = std::fs::read_to_string(format!(
        "{}/assets/scenarios/paper-uam.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let mut scenario: serde_json::Value = serde_json::from_str(&paper).unwrap();
    let entry: serde_json::Value = serde_json::from_str(entry).unwrap();
    let comps = scenario["components"].as_array_mut().unwrap();
    let slot = comps.iter_mut().find(|c| c["name"] == "airframe").unwrap();
    *slot = entry;
    let path = temp_file(
        &format!("paper-with-{tag}.json"),
        &serde_json::to_string(&scenario).unwrap(),
    );
    let (ok, out, err) = run(&["report", path.to_str().unwrap(), "--json"]);
    assert!(ok, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(r.is_object());
}

const PAPER_NODES: [&str; 6] = [
    "--node",
    "wing_attach_left=11",
    "--node",
    "wing_attach_right=21",
    "--node",
    "pilot_floor=2",
];

/// `import nastran … --json` prints one component entry; pasted into the paper scenario in place
/// of the airframe it validates and gives a report.
#[test]
fn import_nastran_entry_goes_into_the_paper_scenario() {
    let f06 = fixture("nastran/stick.f06");
    let mut args = vec!["import", "nastran", "--f06", &f06];
    let pch = fixture("nastran/stick.pch");
    let bdf = fixture("nastran/stick.dat");
    args.extend(["--pch", &pch, "--bdf", &bdf]);
    args.extend(PAPER_NODES);
    args.extend(["--name", "airframe", "--json"]);
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["name"], "airframe");
    assert_eq!(v["kind"], "modal");
    assert_eq!(v["modes"].as_array().unwrap().len(), 8);
    report_with_airframe(&out, "nastran");
}

/// `import uff … --json`: the same for the universal file (mass from the rigid-body modes).
#[test]
fn import_uff_entry_goes_into_the_paper_scenario() {
    let unv = fixture("uff/stick.unv");
    let mut args = vec!["import", "uff", &unv];
    args.extend(PAPER_NODES);
    args.push("--json");
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    report_with_airframe(&out, "uff");
}

/// Bad input through the CLI: exit code 2, one `error:` line naming file, line and field.
#[test]
fn cli_errors_name_file_line_field() {
    let (ok, _, err) = run(&[
        "import",
        "uff",
        &fixture("uff/stick.unv"),
        "--node",
        "hub=99",
        "--json",
    ]);
    assert!(!ok);
    assert!(
        err.contains("stick.unv: --node hub=99: node 99 is not in the mode shapes"),
        "{err}"
    );
    let (ok, _, err) = run(&["inspect", &fixture("nastran/run.py")]);
    assert!(!ok);
    assert!(err.contains("unknown format"), "{err}");
}

/// `rate-signal` reads a universal file's dataset 58 time record like a CSV: pyuff's 4 s,
/// 1 m/s² sine at 4 Hz on +Z rates as |Wk(4 Hz)|·A/√2 with Wk(4 Hz) = 0.967 (ISO 2631-1
/// Table 3), within 0.1 % (the table's 3 digits: 5e-4; 16 whole periods, so the record's ends
/// add little). Measured: 0.68393 against 0.68377 (2.2e-4).
#[test]
fn rate_signal_reads_a_universal_file() {
    let (ok, out, err) = run(&["rate-signal", &fixture("uff/record58.unv"), "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let a_v = v["a_v"].as_f64().unwrap();
    let iso = 0.967 / std::f64::consts::SQRT_2;
    assert!((a_v - iso).abs() <= 1e-3 * iso, "a_v {a_v} vs {iso}");
}
