//! The studies CLI (`seat-vs-floor`, `speed-sweep`, `phases`, `blade-passage`, `seat-map`,
//! `vibratory-loads`) on the paper preset: JSON agrees with the library, bad input exits 2.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::analyses::Study;
use uam_comfort::analyses::seat_vs_floor::seat_vs_floor;
use uam_comfort::dynamics::assembly::assemble;

mod common;
use common::{json_of as json, run};

const PAPER: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/scenarios/paper-uam.json"
);

#[test]
fn seat_vs_floor_json_matches_the_library() {
    // Same numbers as analyses::seat_vs_floor (serde_json round-trips f64 exactly: 1e-12), for
    // the transition through the `--flight` alias; SEAT of the single line = |a_seat|/|a_floor|
    // at the nominal frequency.
    let v = json(&[
        "seat-vs-floor",
        PAPER,
        "--flight",
        "transition",
        "--points",
        "4",
        "--json",
    ]);
    let v = &v[0];
    let spec =
        uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(PAPER).unwrap())
            .unwrap();
    let sys = assemble(&spec).unwrap().system;
    let freqs: Vec<f64> = v["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(freqs.len(), 4);
    let lib = seat_vs_floor(&Study::new(&spec, &sys, None).unwrap(), 1, &freqs)
        .unwrap()
        .remove(0);
    let cli = v["seat_value"].as_f64().unwrap();
    assert!((cli - lib.seat_value).abs() <= 1e-12 * cli);
    assert!(cli > 0.0 && cli.is_finite());
    assert_eq!(v["flight"]["name"], "transition");
    let s: Vec<f64> = v["seat_accel_z_m_s2"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (a, b) in s.iter().zip(&lib.seat_accel_z_m_s2) {
        assert!((a - b).abs() <= 1e-12 * b);
    }
    let (code, text, err) = run(&["seat-vs-floor", PAPER, "--points", "3"]);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("SEAT"), "{text}");
}

#[test]
fn studies_json_has_their_invariants() {
    // speed-sweep: one a_v per speed; phases: RMS over the grid = RSS of single engines (1e-12);
    // blade-passage: total² = 1P² + bp² (1e-12); seat-map: one entry per --at; vibratory-loads:
    // hub 1P = ε × blade 1P (exact).
    let v = json(&["speed-sweep", PAPER, "--points", "7", "--json"]);
    let v = &v[0];
    assert_eq!(v["speeds_hz"].as_array().unwrap().len(), 7);
    assert_eq!(v["total_a_v_m_s2"].as_array().unwrap().len(), 7);
    let v = json(&["phases", PAPER, "--steps", "6", "--json"]);
    let v = &v[0];
    let (rms, rss) = (
        v["rms_a_v_m_s2"].as_f64().unwrap(),
        v["rss_single_a_v_m_s2"].as_f64().unwrap(),
    );
    assert!((rms - rss).abs() <= 1e-12 * rss);
    let v = json(&["blade-passage", PAPER, "--blade-thrust-n", "100", "--json"]);
    let v = &v[0];
    let t = v["total_a_v_m_s2"].as_f64().unwrap();
    let a = v["one_p"]["a_v_m_s2"].as_f64().unwrap();
    let b = v["blade_passage"]["a_v_m_s2"].as_f64().unwrap();
    assert!((t * t - a * a - b * b).abs() <= 1e-12 * t * t);
    assert_eq!(v["blade_passage"]["freq_hz"].as_f64().unwrap(), 30.0);
    let v = json(&[
        "seat-map",
        PAPER,
        "--at",
        "-1,0.33,0.35",
        "--at",
        "-2,-0.45,0.35",
        "--json",
    ]);
    let locs = v["locations"].as_array().unwrap();
    assert_eq!(locs.len(), 2);
    assert_eq!(locs[1]["attached_to"], "airframe/pax_right_floor");
    let v = json(&["vibratory-loads", "--dissimilarity", "0.05", "--json"]);
    let hub = v["loads"]["hub_1p_thrust_n"].as_f64().unwrap();
    let blade = v["loads"]["blade_1p_thrust_n"].as_f64().unwrap();
    assert!((hub - 0.05 * blade.abs()).abs() <= 1e-12 * hub);
}

#[test]
fn bad_input_exits_2() {
    // Unknown condition, non-positive frequencies, malformed point, impossible incidence, a
    // phase grid too large: user errors (exit 2, one line naming the option or reason).
    for args in [
        vec!["seat-vs-floor", PAPER, "--flight", "hover"],
        vec!["seat-vs-floor", PAPER, "--nominal-hz", "0"],
        vec!["speed-sweep", PAPER, "--speed-min", "-1"],
        vec!["phases", PAPER, "--steps", "1"],
        vec!["phases", PAPER, "--steps", "1000"],
        vec!["seat-map", PAPER, "--at", "1,2"],
        vec!["seat-map", PAPER, "--seat", "nobody", "--at", "0,0,0"],
        vec!["vibratory-loads", "--incidence-deg", "120"],
        vec!["blade-passage", PAPER, "--blade-thrust-n", "-5"],
        vec!["seat-vs-floor", "/nonexistent.json"],
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
    }
}
