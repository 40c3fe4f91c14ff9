//! The calibrated presets against the paper's Table 5 (the independent reference: a published
//! table, not our output). Tolerance 2 %, the figure `docs/calibration.md` quotes. Each Table 5
//! mode must be matched by a mode of the same kind (component shares, symmetry) at the frequency
//! kind the docs state (undamped `√λ/2π` or damped `Im s/2π`); the mode a hypothesis cannot meet
//! must stay unmet (so the docs' "not reproduced" cannot silently go stale).

#![allow(clippy::unwrap_used)]

use serde_json::Value;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::modes::{Mode, ModeKind, ModeOptions, modal_analysis};
use uam_comfort::model::VehicleSpec;
use uam_comfort::presets::calibrated::{self, Occupant};

const TOLERANCE: f64 = 0.02;

fn committed(file: &str) -> (Value, Vec<Mode>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios")
        .join(file);
    let text = std::fs::read_to_string(path).unwrap();
    let spec: VehicleSpec = serde_json::from_str(&text).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let modes = modal_analysis(&sys, &ModeOptions::default()).unwrap().modes;
    (
        serde_json::from_str(&text).unwrap(),
        modes
            .into_iter()
            .filter(|m| m.kind == ModeKind::Elastic)
            .collect(),
    )
}

fn share(m: &Mode, component: &str) -> f64 {
    let prefix = format!("{component}/");
    m.energy_fraction
        .iter()
        .filter(|(p, _)| p == component || p.starts_with(&prefix))
        .map(|(_, s)| s)
        .sum()
}

fn wings(m: &Mode) -> f64 {
    share(m, "wing_left") + share(m, "wing_right")
}

#[derive(Clone, Copy)]
enum Kind {
    /// Seat / pilot: the occupant holds ≥ 50 % of the kinetic energy.
    Pilot,
    /// Airframe vertical bending: symmetric, airframe ≥ 25 %.
    AirframeBending,
    /// Airframe bending + wing bending: symmetric, airframe ≥ 25 %, wings ≥ 20 %.
    AirframeAndWing,
}

fn is_kind(m: &Mode, k: Kind) -> bool {
    let sym = m.symmetric_share.is_some_and(|s| s >= 0.9);
    match k {
        Kind::Pilot => share(m, "pilot") >= 0.5,
        Kind::AirframeBending => sym && share(m, "airframe") >= 0.25,
        Kind::AirframeAndWing => sym && share(m, "airframe") >= 0.25 && wings(m) >= 0.2,
    }
}

/// The modes of kind `k` within the tolerance of `f_hz` (undamped or damped frequency).
fn matches(modes: &[Mode], f_hz: f64, damped: bool, k: Kind) -> Vec<f64> {
    modes
        .iter()
        .filter(|m| is_kind(m, k))
        .filter_map(|m| {
            if damped {
                m.damped_frequency_hz
            } else {
                Some(m.frequency_hz)
            }
        })
        .filter(|f| (f / f_hz - 1.0).abs() <= TOLERANCE)
        .collect()
}

fn check(modes: &[Mode], met: &[(f64, bool, Kind)], unmet: f64) {
    for &(f, damped, k) in met {
        let got = matches(modes, f, damped, k);
        assert!(
            !got.is_empty(),
            "Table 5 {f} Hz (damped {damped}) not matched"
        );
    }
    for damped in [false, true] {
        let got = matches(modes, unmet, damped, Kind::Pilot);
        assert!(
            got.is_empty(),
            "{unmet} Hz now matched ({got:?}): update docs/calibration.md"
        );
    }
}

#[test]
fn defensible_preset_meets_five_table5_modes_within_2_percent() {
    let (_, modes) = committed(calibrated::FILE);
    check(
        &modes,
        &[
            (2.37, false, Kind::Pilot),
            (4.33, false, Kind::AirframeBending),
            (9.07, true, Kind::Pilot),
            (9.58, true, Kind::Pilot),
            (14.70, false, Kind::AirframeAndWing),
        ],
        7.87,
    );
}

#[test]
fn head_link_hypothesis_meets_the_7_87_hz_pilot_mode_within_2_percent() {
    let (_, modes) = committed(calibrated::HEAD_LINK_FILE);
    check(
        &modes,
        &[
            (2.37, false, Kind::Pilot),
            (4.33, false, Kind::AirframeBending),
            (7.87, false, Kind::Pilot),
            (9.58, true, Kind::Pilot),
            (14.70, false, Kind::AirframeAndWing),
        ],
        9.07,
    );
}

/// Not hand-edited: each committed file differs from its documented starting vehicle only at the
/// fitted paths (and the title).
#[test]
fn calibrated_presets_differ_from_their_start_only_in_the_fitted_parameters() {
    for (occupant, file) in [
        (Occupant::Published, calibrated::FILE),
        (Occupant::HeadLink, calibrated::HEAD_LINK_FILE),
    ] {
        let (mut file_value, _) = committed(file);
        let mut start = calibrated::starting_vehicle(occupant).unwrap();
        let fitted: Vec<String> = calibrated::targets(occupant)
            .parameters
            .iter()
            .flat_map(|p| std::iter::once(p.path.clone()).chain(p.tied.clone()))
            .collect();
        let mut moved = 0;
        for p in &fitted {
            let a = uam_comfort::analyses::calibration::path::get(&file_value, p).unwrap();
            let b = uam_comfort::analyses::calibration::path::get(&start, p).unwrap();
            if (a / b - 1.0).abs() > 1e-6 {
                moved += 1;
            }
            uam_comfort::analyses::calibration::path::set(&mut start, p, a).unwrap();
        }
        assert_eq!(moved, fitted.len(), "{file}: every fitted parameter moved");
        file_value["title"] = start["title"].clone();
        assert!(
            close(&file_value, &start),
            "{file} differs from its start elsewhere"
        );
    }
}

/// The committed files are what `generate_presets` writes now (1e-9 relative, the tolerance of
/// the other presets' check in `paper_presets.rs`). The fit converges quadratically at the end:
/// its last two accepted steps move the parameters by 1.3e-7 and 3.8e-11 (published occupant),
/// so a file written one step early (as the committed one was until this check existed) is
/// 1.3e-7 off, and a round-off difference that adds or removes the last step moves it by less
/// than 1e-10, well inside the tolerance.
#[test]
fn calibrated_presets_equal_the_generator() {
    for occupant in [Occupant::Published, Occupant::HeadLink] {
        let c = calibrated::calibrated(occupant).unwrap();
        let (file_value, _) = committed(c.file);
        let generated: Value =
            serde_json::from_str(&uam_comfort::presets::to_json(&c.spec).unwrap()).unwrap();
        assert!(
            close(&file_value, &generated),
            "{} differs from the generator: run `cargo run --example generate_presets \
             --no-default-features -- assets/scenarios/`",
            c.file
        );
    }
}

fn close(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            (x - y).abs() <= 1e-9 * x.abs().max(y.abs()) + 1e-12
        }
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| close(p, q))
        }
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| close(v, w)))
        }
        _ => a == b,
    }
}
