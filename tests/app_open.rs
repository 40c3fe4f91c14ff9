//! The native app's way of opening files (egui_kittest on a real wgpu renderer): a native window
//! has no file picker, so "Open…" says to drop the file, and files dropped on the window
//! (`RawInput::dropped_files`, read from their path as the native integration does) are opened:
//! a scenario replaces the model, a refused one keeps the edited model and names the file and
//! the validator's reason, files dropped one after another are each handled, and an
//! accelerometer CSV is rated on the Measured tab.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use uam_comfort::analyses::report::report;
use uam_comfort::analyses::seat_response::coupled_modes;
use uam_comfort::app::UamComfortApp;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::iso2631::Weighting;

mod common;
use common::app::harness;

/// A file dropped from the file manager: only its path (the app reads the bytes from disk).
#[derive(Debug)]
struct DroppedPath(PathBuf);

impl egui::DroppedFile for DroppedPath {
    fn path(&self) -> &Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| format!("{}: {e}", self.0.display()))
    }
}

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn drop_path(h: &mut Harness<'static, UamComfortApp>, path: PathBuf) {
    h.input_mut()
        .dropped_files
        .push(Arc::new(DroppedPath(path)));
    h.run_steps(2);
}

fn pilot_a_v(h: &Harness<'static, UamComfortApp>) -> f64 {
    let r = h.state().report(1.0).report.expect("a report").value();
    r["conditions"][0]["occupants"][0]["a_v_m_s2"]
        .as_f64()
        .expect("a_v")
}

/// "Open…" in a native window: no picker, a status line that says to drop the file (no panic).
#[test]
fn open_button_natively_says_to_drop_the_file() {
    let mut h = harness();
    h.get_by_label("Open…").click();
    h.run_steps(2);
    assert!(
        h.state().status.contains("drag and drop"),
        "{}",
        h.state().status
    );
}

/// A scenario file dropped on the window opens: the origin is its file name and the verdict is
/// what the core computes for that file (a fresh assembly and report, 1e-12 relative: the same
/// code on the same numbers, only the component cache differs).
#[test]
fn a_dropped_scenario_opens_with_the_cores_verdict() {
    let mut h = harness();
    let path = repo("assets/scenarios/paper-uam-cushion-replace.json");
    drop_path(&mut h, path.clone());
    assert_eq!(h.state().session.origin, "paper-uam-cushion-replace.json");
    assert!(
        h.state().status.starts_with("opened"),
        "{}",
        h.state().status
    );
    let spec: uam_comfort::model::VehicleSpec =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let sys = assemble(&spec).expect("assembles").system;
    let want = report(&spec, &sys, &coupled_modes(&sys).expect("modes")).expect("report");
    let want = want.conditions[0].occupants[0].a_v_m_s2;
    let got = pilot_a_v(&h);
    assert!((got - want).abs() <= 1e-12 * want, "{got} vs {want}");
}

/// Files of the bad-input corpus dropped one after another, after an edit: each is refused with
/// its own name and the first line of its `.expected` message (the validator's, independent of
/// the app), and the edited scenario stays exactly as it was (no lost work).
#[test]
fn refused_files_dropped_in_a_row_each_say_why_and_keep_the_edit() {
    let mut h = harness();
    h.get_by_label("parallel").click();
    h.run_steps(3);
    let edited = h.state().session.spec.clone();
    let origin = h.state().session.origin.clone();
    for f in [
        "airframe-negative-inertia",
        "binary-garbage",
        "control-characters-in-name",
    ] {
        let expected = std::fs::read_to_string(repo(&format!("tests/fixtures/bad/{f}.expected")))
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_owned();
        drop_path(&mut h, repo(&format!("tests/fixtures/bad/{f}.json")));
        let status = h.state().status.clone();
        assert!(status.contains(&format!("{f}.json")), "{f}: {status}");
        assert!(status.contains("your work is kept"), "{f}: {status}");
        assert!(status.contains(&expected), "{f}: {status} lacks {expected}");
        assert_eq!(h.state().session.spec, edited, "{f}: the edit is kept");
        assert_eq!(h.state().session.origin, origin, "{f}");
    }
}

/// An accelerometer CSV dropped on the window: the Measured tab opens and rates it; a 4 Hz,
/// 0.5 m/s² vertical sine gives a_v = |Wk(4 Hz)| · A/√2 with |Wk(4 Hz)| = 0.967 (ISO 2631-1
/// Table 3) to 1 % (20 s of filter start-up and the table's three printed digits).
#[test]
fn a_dropped_csv_is_rated_on_the_measured_tab() {
    let mut h = harness();
    let fs_hz = 200.0;
    let mut csv = String::from("t,ax,ay,az\n");
    for i in 0..(20 * 200) {
        let t = f64::from(i) / fs_hz;
        let az = 9.81 + 0.5 * (2.0 * std::f64::consts::PI * 4.0 * t).sin();
        csv.push_str(&format!("{t:.6},0,0,{az:.9}\n"));
    }
    let dir = std::env::temp_dir().join(format!("uam-app-open-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("sine.csv");
    std::fs::write(&path, csv).unwrap();
    drop_path(&mut h, path);
    let a_v = h.state().measured.as_ref().expect("rated").rating.a_v_m_s2;
    assert_eq!(h.state().tab.name(), "measured");
    let iso = 0.967 * 0.5 / std::f64::consts::SQRT_2;
    assert!((a_v - iso).abs() <= 0.01 * iso, "a_v {a_v} vs {iso}");
    // The table value is the formula's to its 3 digits (the app uses the formula).
    assert!((Weighting::Wk.magnitude(4.0) - 0.967).abs() < 6e-4);
    std::fs::remove_dir_all(&dir).ok();
}

/// A universal file of measured functions (pyuff's dataset 58: a 4 Hz, 1 m/s² sine on +Z and
/// a transmissibility, no modes) dropped on the window is a record to rate, not a component to
/// import: the Measured tab opens with the a_v `rate-signal FILE.unv` prints (the same reader
/// and rating: equal to the last digit) and |Wk(4 Hz)|·A/√2 = 0.967/√2 (ISO 2631-1 Table 3,
/// 0.1 %); the import dialog stays closed.
#[test]
fn a_dropped_universal_time_record_is_rated_on_the_measured_tab() {
    let mut h = harness();
    drop_path(&mut h, repo("tests/fixtures/uff/record58.unv"));
    assert!(!h.state().import.open, "not an import");
    assert_eq!(h.state().tab.name(), "measured");
    let a_v = h.state().measured.as_ref().expect("rated").rating.a_v_m_s2;
    let iso = 0.967 / std::f64::consts::SQRT_2;
    assert!((a_v - iso).abs() <= 1e-3 * iso, "a_v {a_v} vs {iso}");
    assert!(
        h.state()
            .status
            .starts_with("rated record58.unv: a_v = 0.684"),
        "{}",
        h.state().status
    );
}

/// A universal file with a time record and an FRF (pyuff's `record58.unv`) dropped on the
/// paper vehicle: the record is rated and the FRF overlaid on the model's. The tab offers the
/// first input/output pair the file's units allow (an acceleration numerator: the pad's x
/// acceleration per the first engine force); the user picks `wing_left/engine_inner/fz` →
/// `pilot/seat_pad/uz` in the combo boxes, and the comparison equals the one `frf --measured`
/// prints for that pair (same core function; this checks the tab's wiring, 1e-12). A file of
/// accelerations over a base acceleration (the seat rig's transmissibilities) has no matching
/// pair on a vehicle loaded by forces: the tab says which record and why.
#[test]
fn a_dropped_frf_is_overlaid_on_the_models() {
    let mut h = harness();
    drop_path(&mut h, repo("tests/fixtures/uff/record58.unv"));
    assert_eq!(h.state().tab.name(), "measured");
    let status = h.state().status.clone();
    assert!(
        status.starts_with("rated record58.unv") && status.contains("1 measured FRF overlaid"),
        "{status}"
    );
    let report = |h: &Harness<'static, UamComfortApp>| {
        h.state().report(1.0).measured_frf.expect("an overlay")
    };
    let first = report(&h);
    assert_eq!(
        (first.input.as_str(), first.output.as_str()),
        ("wing_left/engine_inner/fx", "pilot/seat_pad/ux")
    );
    assert!(first.comparison.is_some(), "{:?}", first.error);
    let combo = egui::accesskit::Role::ComboBox;
    h.get_by_role_and_label(combo, "output").click();
    h.run_steps(2);
    h.get_by_label("pilot/seat_pad/uz").click();
    h.run_steps(2);
    h.get_by_role_and_label(combo, "model input").click();
    h.run_steps(2);
    h.get_by_label("wing_left/engine_inner/fz").click();
    h.run_steps(2);
    let chosen = report(&h);
    assert_eq!(
        (chosen.input.as_str(), chosen.output.as_str()),
        ("wing_left/engine_inner/fz", "pilot/seat_pad/uz")
    );
    let c = chosen.comparison.expect("compared");
    let r = common::cli(&[
        "frf",
        &common::scenario("paper-uam.json"),
        "--input",
        "wing_left/engine_inner/fz",
        "--output",
        "pilot/seat_pad/uz",
        "--measured",
        repo("tests/fixtures/uff/record58.unv").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let cli: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let cli = &cli["comparison"];
    let close = |a: f64, key: &str| {
        let b = cli[key].as_f64().unwrap();
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1e-300),
            "{key}: app {a}, CLI {b}"
        );
    };
    close(c.frac, "frac");
    close(c.max_magnitude_rel_diff, "max_magnitude_rel_diff");
    close(c.peak_model_hz, "peak_model_hz");
    close(c.peak_magnitude_ratio, "peak_magnitude_ratio");
    assert_eq!((c.points, c.excluded_points), (63, 1));

    drop_path(&mut h, repo("tests/fixtures/uff/seat_rig_frf.unv"));
    let rig = report(&h);
    assert_eq!(rig.functions, 2);
    let e = rig.error.expect("no matching pair");
    assert!(e.contains("record 10") && e.contains("a force"), "{e}");
}
