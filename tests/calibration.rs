//! Calibration to modes (`analyses::calibration`): recovery of known parameter changes, analytic
//! sensitivities against finite differences of the eigenvalues, identifiability, bad targets.

#![allow(clippy::unwrap_used)]

mod common;

use serde_json::{Value, json};
use uam_comfort::analyses::calibration::targets::{
    ModeTarget, ParameterSpec, TargetKind, Targets, parse,
};
use uam_comfort::analyses::calibration::{
    CalibrationOptions, Status, calibrate, frequencies_and_sensitivities, path,
};
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::modes::{ModeKind, ModeOptions, modal_analysis};
use uam_comfort::model::VehicleSpec;

fn seat_rig() -> Value {
    let text = include_str!("../assets/scenarios/seat-rig.json");
    serde_json::from_str(text).unwrap()
}

/// A clamped 3-D beam, two segments, not reduced, undamped (2 m, steel-like numbers).
fn beam() -> Value {
    let section = |ei: f64| {
        json!({"ea_n": 1e9, "ei_flap_n_m2": ei, "ei_chord_n_m2": 4.0 * ei, "gj_n_m2": 0.8 * ei,
               "mass_per_length_kg_m": 20.0, "polar_inertia_per_length_kg_m": 0.5})
    };
    json!({"version": 2, "title": "clamped beam",
        "components": [{"name": "spar", "kind": "beam",
            "stations": [{"name": "root", "position_m": [0.0, 0.0, 0.0]},
                         {"name": "mid", "position_m": [0.0, 1.0, 0.0]},
                         {"name": "tip", "position_m": [0.0, 2.0, 0.0]}],
            "sections": [section(2e5), section(1e5)],
            "elements_per_segment": 3,
            "flap_direction": [0.0, 0.0, 1.0],
            "clamps": ["root"]}]})
}

/// Elastic modes (undamped frequency, damped frequency) of a scenario value.
fn modes_of(v: &Value) -> Vec<(f64, Option<f64>)> {
    modes_with_peaks(v)
        .into_iter()
        .map(|m| (m.0, m.1))
        .collect()
}

/// Elastic modes (undamped, damped, peak `√((Im s)² − (Re s)²)/2π` frequency).
fn modes_with_peaks(v: &Value) -> Vec<(f64, Option<f64>, Option<f64>)> {
    let spec: VehicleSpec = serde_json::from_value(v.clone()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let opts = ModeOptions {
        expected_rigid_body_modes: Some(0),
        ..ModeOptions::default()
    };
    modal_analysis(&sys, &opts)
        .unwrap()
        .modes
        .into_iter()
        .filter(|m| m.kind == ModeKind::Elastic)
        .map(|m| {
            let peak = m.pole.map(|p| {
                (p.im * p.im - p.re * p.re).max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
            });
            (m.frequency_hz, m.damped_frequency_hz, peak)
        })
        .collect()
}

fn with(v: &Value, changes: &[(&str, f64)]) -> Value {
    let mut out = v.clone();
    for (p, factor) in changes {
        let x = path::get(&out, p).unwrap();
        path::set(&mut out, p, x * factor).unwrap();
    }
    out
}

fn free(paths: &[&str]) -> Vec<ParameterSpec> {
    paths
        .iter()
        .map(|p| ParameterSpec {
            path: (*p).to_owned(),
            min: 1e-3,
            max: 1e9,
            tied: vec![],
        })
        .collect()
}

/// The frequency of `mode` (undamped, damped) that a target of `kind` names: the damped one for
/// a damped target, the undamped one otherwise.
fn frequency_of(mode: (f64, Option<f64>), kind: TargetKind) -> f64 {
    if kind == TargetKind::Damped {
        mode.1.unwrap()
    } else {
        mode.0
    }
}

/// Targets at the frequencies of `modes` picked by `kinds` (mode index, kind), with `params`
/// free ([`free`]).
fn targets_of(
    modes: &[(f64, Option<f64>)],
    kinds: &[(usize, TargetKind)],
    params: &[&str],
) -> Targets {
    Targets {
        modes: kinds
            .iter()
            .map(|&(k, kind)| target(frequency_of(modes[k], kind), kind))
            .collect(),
        parameters: free(params),
    }
}

fn target(f: f64, kind: TargetKind) -> ModeTarget {
    ModeTarget {
        frequency_hz: f,
        kind,
        label: None,
        shape: None,
        weight: None,
        symmetry: None,
        component: None,
    }
}

/// Perturb, compute the targets from the perturbed model, calibrate the original back: the
/// parameters come back to 1e-6 (the targets are exact, so only the iteration's stopping test
/// limits the error; it stops at a residual near 1e-13).
fn recovers(base: &Value, changes: &[(&str, f64)], kinds: &[(usize, TargetKind)]) {
    let truth = with(base, changes);
    let modes = modes_of(&truth);
    let params: Vec<&str> = changes.iter().map(|c| c.0).collect();
    let targets = targets_of(&modes, kinds, &params);
    let res = calibrate(base, &targets, &CalibrationOptions::default()).unwrap();
    assert_eq!(res.status, Status::Converged, "{:?}", res.identifiability);
    for (p, (name, _)) in res.parameters.iter().zip(changes) {
        let want = path::get(&truth, name).unwrap();
        let err = (p.final_value - want).abs() / want;
        assert!(
            err < 1e-6,
            "{name}: {} vs {want} (rel {err:e})",
            p.final_value
        );
    }
    assert!(res.max_relative_error < 1e-9, "{}", res.max_relative_error);
}

#[test]
fn seat_rig_recovers_known_stiffness_and_mass_changes() {
    recovers(
        &seat_rig(),
        &[
            ("components[0].seat.seat_stiffness_n_m", 1.3),
            ("components[0].seat.cushion_stiffness_n_m", 0.8),
            ("components[0].seat.seat_mass_kg", 1.2),
        ],
        &[
            (0, TargetKind::Undamped),
            (1, TargetKind::Undamped),
            (2, TargetKind::Undamped),
        ],
    );
}

#[test]
fn seat_rig_recovers_stiffness_and_damping_from_damped_frequencies() {
    recovers(
        &seat_rig(),
        &[
            ("components[0].seat.seat_stiffness_n_m", 0.9),
            ("components[0].seat.seat_damping_n_s_m", 1.5),
        ],
        &[
            (0, TargetKind::Damped),
            (1, TargetKind::Damped),
            (2, TargetKind::Damped),
        ],
    );
}

#[test]
fn beam_recovers_known_section_stiffness_changes() {
    recovers(
        &beam(),
        &[
            ("components[0].beam.sections[0].ei_flap_n_m2", 1.25),
            ("components[0].beam.sections[1].ei_flap_n_m2", 0.85),
            ("components[0].beam.sections[1].gj_n_m2", 1.1),
        ],
        &[
            (0, TargetKind::Undamped),
            (1, TargetKind::Undamped),
            (2, TargetKind::Undamped),
            (3, TargetKind::Undamped),
            (4, TargetKind::Undamped),
        ],
    );
}

/// Analytic `∂f/∂ln p` (eigenvalue / pole derivative from the matrices' differences) against a
/// central difference of the eigen-solutions themselves at `ln p ± 1e-5` (truncation ~1e-10
/// relative, round-off ~1e-11): agree to 1e-6 of the largest derivative.
fn sensitivities_match_differences(base: &Value, params: &[&str], kinds: &[(usize, TargetKind)]) {
    let modes = modes_of(base);
    // exact: the seat rig's damped frequencies lie 0.3 % apart (9.085, 9.113 Hz)
    let targets = targets_of(&modes, kinds, params);
    let (_, jac) = frequencies_and_sensitivities(base, &targets).unwrap();
    let h: f64 = 1e-5;
    for (j, p) in params.iter().enumerate() {
        let fp = modes_of(&with(base, &[(p, h.exp())]));
        let fm = modes_of(&with(base, &[(p, (-h).exp())]));
        let scale = jac
            .iter()
            .map(|r| r[j].abs())
            .fold(0.0f64, f64::max)
            .max(1e-12);
        for (t, &(k, kind)) in kinds.iter().enumerate() {
            let pick = |m: &[(f64, Option<f64>)]| frequency_of(m[k], kind);
            let fd = (pick(&fp) - pick(&fm)) / (2.0 * h);
            let err = (jac[t][j] - fd).abs() / scale;
            assert!(
                err < 1e-6,
                "{p} mode {k} {kind:?}: analytic {} vs FD {fd} ({err:e})",
                jac[t][j]
            );
        }
    }
}

#[test]
fn undamped_sensitivities_match_finite_differences_of_the_eigenvalues() {
    sensitivities_match_differences(
        &seat_rig(),
        &[
            "components[0].seat.seat_stiffness_n_m",
            "components[0].seat.seat_mass_kg",
            "components[0].seat.cushion_stiffness_n_m",
        ],
        &[
            (0, TargetKind::Undamped),
            (1, TargetKind::Undamped),
            (2, TargetKind::Undamped),
        ],
    );
    sensitivities_match_differences(
        &beam(),
        &[
            "components[0].beam.sections[0].ei_flap_n_m2",
            "components[0].beam.sections[1].mass_per_length_kg_m",
        ],
        &[
            (0, TargetKind::Undamped),
            (2, TargetKind::Undamped),
            (4, TargetKind::Undamped),
        ],
    );
}

#[test]
fn pole_sensitivities_match_finite_differences_of_the_poles() {
    sensitivities_match_differences(
        &seat_rig(),
        &[
            "components[0].seat.seat_damping_n_s_m",
            "components[0].seat.cushion_stiffness_n_m",
            "components[0].seat.seat_mass_kg",
        ],
        &[
            (0, TargetKind::Damped),
            (1, TargetKind::Damped),
            (2, TargetKind::Damped),
        ],
    );
}

/// A uniform beam's flap frequencies depend on EI/m′ only (Euler-Bernoulli, no rotary inertia):
/// two flap targets cannot determine EI and m′ apart. The fit must say so, not "converged".
#[test]
fn a_parameter_the_targets_cannot_determine_is_reported() {
    let mut b = beam();
    let s0 = b["components"][0]["sections"][0].clone();
    b["components"][0]["sections"][1] = s0;
    let modes = modes_of(&b);
    // flap modes 1 and 2: 14.0 and 87.7 Hz (chord 1 at 28 Hz, torsion 1 at 70.7 Hz between)
    let targets = Targets {
        modes: vec![
            target(1.05 * modes[0].0, TargetKind::Undamped),
            target(1.05 * modes[3].0, TargetKind::Undamped),
        ],
        parameters: vec![
            ParameterSpec {
                path: "components[0].beam.sections[0].ei_flap_n_m2".into(),
                min: 1e3,
                max: 1e8,
                tied: vec!["components[0].beam.sections[1].ei_flap_n_m2".into()],
            },
            ParameterSpec {
                path: "components[0].beam.sections[0].mass_per_length_kg_m".into(),
                min: 1.0,
                max: 1e3,
                tied: vec!["components[0].beam.sections[1].mass_per_length_kg_m".into()],
            },
        ],
    };
    let res = calibrate(&b, &targets, &CalibrationOptions::default()).unwrap();
    assert_eq!(res.status, Status::Undetermined);
    assert_eq!(
        res.identifiability.undetermined.len(),
        2,
        "{:?}",
        res.identifiability
    );
    // the ratio is still fitted: both targets met
    assert!(res.max_relative_error < 1e-8, "{}", res.max_relative_error);
    // damping has no effect on an undamped frequency: exactly undetermined
    let rig = seat_rig();
    let m = modes_of(&rig);
    let targets = Targets {
        modes: vec![
            target(m[0].0, TargetKind::Undamped),
            target(m[1].0, TargetKind::Undamped),
        ],
        parameters: free(&[
            "components[0].seat.seat_stiffness_n_m",
            "components[0].seat.seat_damping_n_s_m",
        ]),
    };
    let res = calibrate(&rig, &targets, &CalibrationOptions::default()).unwrap();
    assert_eq!(res.status, Status::Undetermined);
    assert_eq!(
        res.identifiability.undetermined,
        vec!["components[0].seat.seat_damping_n_s_m".to_owned()]
    );
}

fn refused(text: &str) -> String {
    let rig = seat_rig();
    match parse(text) {
        Err(e) => e.to_string(),
        Ok(t) => calibrate(&rig, &t, &CalibrationOptions::default())
            .unwrap_err()
            .to_string(),
    }
}

#[test]
fn bad_targets_are_refused_with_the_field_path() {
    let p = r#"{"path": "components[0].seat.seat_stiffness_n_m", "min": 1e4, "max": 1e5}"#;
    let e = refused(&format!(
        r#"{{"modes": [{{"frequency_hz": NaN}}], "parameters": [{p}]}}"#
    ));
    assert!(e.contains("line 1"), "{e}");
    let e = refused(&format!(
        r#"{{"modes": [{{"frequency_hz": -2}}], "parameters": [{p}]}}"#
    ));
    assert!(
        e.starts_with("modes[0].frequency_hz: must be finite and > 0"),
        "{e}"
    );
    // NaN through the library API (a JSON file cannot hold it)
    let t = Targets {
        modes: vec![target(f64::NAN, TargetKind::Undamped)],
        parameters: free(&["components[0].seat.seat_stiffness_n_m"]),
    };
    let e = calibrate(&seat_rig(), &t, &CalibrationOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("modes[0].frequency_hz: must be finite"),
        "{e}"
    );
    let e = refused(
        r#"{"modes": [{"frequency_hz": 2}], "parameters": [{"path": "components[0].seat.seat_stifness_n_m", "min": 1, "max": 2}]}"#,
    );
    assert!(
        e.starts_with("parameters[0].path: 'components[0].seat.seat_stifness_n_m'"),
        "{e}"
    );
    assert!(e.contains("did you mean 'seat_stiffness_n_m'"), "{e}");
    let e = refused(
        r#"{"modes": [{"frequency_hz": 2}], "parameters": [{"path": "components[0].seat.seat_stiffness_n_m", "min": 3e4, "max": 2e4}]}"#,
    );
    assert!(
        e.starts_with("parameters[0].max: must be finite and ≥ min"),
        "{e}"
    );
    let e = refused(&format!(
        r#"{{"modes": [{{"frequency_hz": 2}}], "parameters": [{p}, {{"path": "components[0].seat.seat_mass_kg", "min": 1, "max": 100}}]}}"#
    ));
    assert!(
        e.starts_with("parameters: 2 free parameters but only 1 target modes"),
        "{e}"
    );
    let e = refused(&format!(
        r#"{{"modes": [{{"frequency_hz": 2, "kind": "modal"}}], "parameters": [{p}]}}"#
    ));
    assert!(e.starts_with("modes[0].kind: unknown variant"), "{e}");
    let e = refused(&format!(
        r#"{{"modes": [{{"frequency_hz": 2, "shape": {{"pilot/nose": [0,0,1,0,0,0]}}}}], "parameters": [{p}]}}"#
    ));
    assert!(
        e.starts_with("modes[0].shape.pilot/nose: no such node"),
        "{e}"
    );
}

/// The CLI contract: `calibrate SCENARIO --targets T.json [--json]` and its JSON keys; the seat
/// stiffness that puts the first mode of the rig at a frequency computed from a 10 % stiffer
/// seat comes back as 1.1 × 22 600 N/m (to 1e-6).
#[test]
fn cli_calibrates_the_seat_rig_and_refuses_bad_targets_with_exit_2() {
    let truth = with(
        &seat_rig(),
        &[("components[0].seat.seat_stiffness_n_m", 1.1)],
    );
    let f0 = modes_of(&truth)[0].0;
    let dir = std::env::temp_dir().join(format!("uam-calibrate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let t = dir.join("t.json");
    std::fs::write(
        &t,
        format!(r#"{{"modes": [{{"frequency_hz": {f0}, "label": "seat"}}],
            "parameters": [{{"path": "components[0].seat.seat_stiffness_n_m", "min": 1e4, "max": 1e5}}]}}"#),
    )
    .unwrap();
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/seat-rig.json"
    );
    let (code, out, err) = common::run(&[
        "calibrate",
        scenario,
        "--targets",
        t.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let fin = v["parameters"][0]["final"].as_f64().unwrap();
    assert!((fin / 24_860.0 - 1.0).abs() < 1e-6, "{fin}");
    assert_eq!(v["parameters"][0]["initial"].as_f64().unwrap(), 22_600.0);
    assert!((v["modes"][0]["model_hz"].as_f64().unwrap() / f0 - 1.0).abs() < 1e-9);
    assert!((v["modes"][0]["target_hz"].as_f64().unwrap() / f0 - 1.0).abs() < 1e-15);
    assert!(v["iterations"].as_u64().unwrap() >= 1);
    assert!(v["residual"].as_f64().unwrap() < 1e-9);
    assert_eq!(v["status"], "converged");
    assert_eq!(
        v["identifiability"]["singular_values"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
    assert!(
        (v["scenario"]["components"][0]["seat_stiffness_n_m"]
            .as_f64()
            .unwrap()
            - fin)
            .abs()
            < 1e-9
    );
    std::fs::write(
        &t,
        r#"{"modes": [{"frequency_hz": 2}], "parameters": [{"path": "components[0].seat.cushion", "min": 1, "max": 2}]}"#,
    )
    .unwrap();
    let (code, _, err) = common::run(&["calibrate", scenario, "--targets", t.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        err.contains("t.json: parameters[0].path: 'components[0].seat.cushion'"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The peak-frequency derivative (from the pole derivative) against a central difference of the
/// peak frequencies computed from the poles, 1e-6 of the largest derivative. The seat rig's
/// lowest mode (ζ 0.19) has a resonance peak; the heavily damped ones do not all have one.
#[test]
fn peak_sensitivities_match_finite_differences() {
    let base = seat_rig();
    let params = [
        "components[0].seat.seat_stiffness_n_m",
        "components[0].seat.seat_damping_n_s_m",
    ];
    let peaks = modes_with_peaks(&base);
    let f0 = peaks[0].2.unwrap();
    let targets = Targets {
        modes: vec![
            target(f0, TargetKind::Peak),
            target(peaks[0].0, TargetKind::Undamped),
        ],
        parameters: free(&params),
    };
    let (freqs, jac) = frequencies_and_sensitivities(&base, &targets).unwrap();
    assert!((freqs[0] / f0 - 1.0).abs() < 1e-12);
    let h: f64 = 1e-5;
    for (j, p) in params.iter().enumerate() {
        let fp = modes_with_peaks(&with(&base, &[(p, h.exp())]))[0]
            .2
            .unwrap();
        let fm = modes_with_peaks(&with(&base, &[(p, (-h).exp())]))[0]
            .2
            .unwrap();
        let fd = (fp - fm) / (2.0 * h);
        let scale = jac.iter().map(|r| r[j].abs()).fold(0.0f64, f64::max);
        assert!(
            (jac[0][j] - fd).abs() < 1e-6 * scale,
            "{p}: {} vs {fd}",
            jac[0][j]
        );
    }
}

/// The step API (`Calibration::step`, one iteration per call, for a caller without threads):
/// Levenberg-Marquardt accepts only steps that lower the cost, so the residual reported after
/// every step never rises and the accepted count never falls; stepped to the end on the seat rig
/// (seat stiffness ×1.3 from one undamped mode) it recovers the change to 1e-6 like `calibrate`.
#[test]
fn stepping_the_calibration_lowers_the_residual_monotonically() {
    use uam_comfort::analyses::calibration::Calibration;
    let base = seat_rig();
    let p = "components[0].seat.seat_stiffness_n_m";
    let truth = with(&base, &[(p, 1.3)]);
    let targets = Targets {
        modes: vec![target(modes_of(&truth)[0].0, TargetKind::Undamped)],
        parameters: free(&[p]),
    };
    let mut c = Calibration::new(&base, &targets, &CalibrationOptions::default()).unwrap();
    let (mut n_prev, mut r_prev) = c.progress();
    assert_eq!(n_prev, 0);
    let mut steps = 0;
    while c.step().unwrap() {
        let (n, r) = c.progress();
        assert!(
            r <= r_prev && n >= n_prev,
            "step {steps}: {r_prev} -> {r}, {n_prev} -> {n}"
        );
        (n_prev, r_prev) = (n, r);
        steps += 1;
        assert!(steps <= 100, "did not stop");
    }
    let res = c.finish();
    assert_eq!(res.status, Status::Converged);
    let want = path::get(&truth, p).unwrap();
    let err = (res.parameters[0].final_value - want).abs() / want;
    assert!(err < 1e-6, "{} vs {want}", res.parameters[0].final_value);
}
