//! The generated UAM vehicle presets beyond the paper (`uam_comfort::presets::vehicle_presets`:
//! multicopter, lift+cruise, tilt-rotor; `docs/vehicles.md`): each loads through the one
//! validator, the committed JSON is what the generator writes now (a regression pin), each is a
//! free vehicle with exactly six rigid-body modes and the mass of its parts, and the report rates
//! every occupant in every flight condition. `--nocapture` prints sizes, modes and ratings.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use uam_comfort::analyses::report::report;
use uam_comfort::analyses::seat_response::coupled_modes;
use uam_comfort::dynamics::assembly::{assemble, rigid_body_coordinates, zero_frequency_modes};
use uam_comfort::dynamics::fe::mass_properties;
use uam_comfort::model::components::OccupantSpec;
use uam_comfort::model::validate::load_scenario;
use uam_comfort::model::{ComponentSpec, VehicleSpec};
use uam_comfort::presets;

fn committed(file: &str) -> String {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios");
    std::fs::read_to_string(dir.join(file))
        .unwrap_or_else(|e| panic!("{file}: {e} (run the generate_presets example)"))
}

/// Sum of the parts, from the scenario's numbers alone, kg: beams `Σ m′ |x_{i+1} − x_i|` plus
/// their point masses, lumped node masses, seats (seat mass + the occupant's Table 3 masses),
/// rotors' `mass_kg`. Written here, independently of `presets::parts::mass_breakdown`.
fn sum_of_parts_kg(spec: &VehicleSpec) -> f64 {
    let mut m = 0.0;
    for c in &spec.components {
        m += match &c.model {
            ComponentSpec::Beam(b) => {
                let mut s = 0.0;
                for (i, sec) in b.sections.iter().enumerate() {
                    let (a, e) = (b.stations[i].position_m, b.stations[i + 1].position_m);
                    let l = ((e[0] - a[0]).powi(2) + (e[1] - a[1]).powi(2) + (e[2] - a[2]).powi(2))
                        .sqrt();
                    s += sec.mass_per_length_kg_m * l;
                }
                s + b.point_masses.iter().map(|p| p.mass_kg).sum::<f64>()
            }
            ComponentSpec::Lumped(l) => l.nodes.iter().map(|n| n.mass_kg).sum(),
            ComponentSpec::Seat(s) => {
                assert_eq!(s.occupant, OccupantSpec::WanSchimmels, "{}", c.name);
                s.seat_mass_kg + 36.0 + 5.5 + 15.0 + 4.17
            }
            ComponentSpec::Modal(md) => md.mass_kg,
            ComponentSpec::Superelement(_) => panic!("{}: no preset has a superelement", c.name),
        };
    }
    m + spec
        .operation
        .as_ref()
        .unwrap()
        .rotors
        .iter()
        .map(|r| r.mass_kg)
        .sum::<f64>()
}

#[test]
fn each_preset_loads_through_the_validator() {
    // Fact: the committed files pass `load_scenario` (parse + every validation rule) as they are.
    for (file, _) in presets::vehicle_presets().unwrap() {
        let (spec, warnings) =
            load_scenario(&committed(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(warnings.is_empty(), "{file}: {warnings:?}");
        assert_eq!(spec.migrated_from, None, "{file}");
    }
}

#[test]
fn regression_pin_committed_json_equals_the_generator() {
    // Regression pin (not validation): the committed JSON is byte for byte what the generator
    // writes now. The presets contain no eigensolver output, so no tolerance is needed;
    // regenerate with `cargo run --example generate_presets --no-default-features --
    // assets/scenarios/ --no-sensitivity` after a deliberate change.
    for (file, spec) in presets::vehicle_presets().unwrap() {
        assert!(
            committed(file) == presets::to_json(&spec).unwrap(),
            "{file} differs from the generator: regenerate it"
        );
    }
}

#[test]
fn each_preset_is_free_with_six_rigid_modes_and_the_mass_of_its_parts() {
    // Facts: (a) a free vehicle without a mechanism has exactly six zero-frequency modes. The
    // rigid-body eigenvalues come out at round-off, about ε‖K‖/‖M‖ (f well below 1e-4 Hz here),
    // while the lowest elastic mode (the seat, ~2 Hz) is three orders above the 1e-3 Hz
    // threshold, so the count does not depend on the threshold within that gap. (b) The assembled
    // rigid-body mass Φ_rᵀ M Φ_r (rigid motion recovered from every node) equals the sum of the
    // parts computed from the scenario's numbers, rotor masses included (1e-9 relative).
    for (file, spec) in presets::vehicle_presets().unwrap() {
        let a = assemble(&spec).unwrap();
        let s = &a.system;
        assert_eq!(zero_frequency_modes(s, 1e-3).unwrap(), 6, "{file}");
        let modes = presets::coupled_modes(s).unwrap();
        assert!(modes[6].freq_hz > 1.0, "{file}: {}", modes[6].freq_hz);
        let p = [0.0; 3];
        let phi = rigid_body_coordinates(s, p).unwrap();
        let rm = phi.transpose() * &s.mass * &phi;
        let (m, cg, _) = mass_properties(&rm, p);
        let want = sum_of_parts_kg(&spec);
        eprintln!(
            "{file}: {} DOFs, mass {m:.3} kg (parts {want:.3}), cg {cg:.3?} m, modes 7.. {:.2?} Hz",
            s.mass.nrows(),
            modes
                .iter()
                .skip(6)
                .take(8)
                .map(|m| m.freq_hz)
                .collect::<Vec<_>>()
        );
        assert!((m - want).abs() < 1e-9 * want, "{file}: {m} vs {want}");
        // the translational block is m·I: the same mass along x, y and z
        for k in 0..3 {
            assert!((rm[(k, k)] - want).abs() < 1e-9 * want, "{file} axis {k}");
        }
        // and the generator's own bookkeeping agrees
        let book = presets::parts::total_mass_kg(&spec);
        assert!(
            (book - want).abs() < 1e-9 * want,
            "{file}: {book} vs {want}"
        );
        // small enough for CI
        assert!(s.mass.nrows() <= 400, "{file}: {} DOFs", s.mass.nrows());
    }
}

#[test]
fn report_rates_every_occupant_in_every_flight() {
    // Facts: `report` gives a finite a_v for each seat component in every flight condition; a
    // rotor that does not turn contributes no response line (lift+cruise: the lift rotors in
    // cruise, the pusher in hover); every turning rotor does.
    for (file, spec) in presets::vehicle_presets().unwrap() {
        let a = assemble(&spec).unwrap();
        let modes = coupled_modes(&a.system).unwrap();
        let r = report(&spec, &a.system, &modes).unwrap();
        let seats: Vec<&str> = spec
            .components
            .iter()
            .filter(|c| matches!(c.model, ComponentSpec::Seat(_)))
            .map(|c| c.name.as_str())
            .collect();
        assert!(seats.len() >= 2 && seats[0] == "pilot", "{file}: {seats:?}");
        let op = spec.operation.as_ref().unwrap();
        assert_eq!(r.conditions.len(), op.flights.len(), "{file}");
        for c in &r.conditions {
            let names: Vec<&str> = c.occupants.iter().map(|o| o.occupant.as_str()).collect();
            assert_eq!(names, seats, "{file} {}", c.flight.name);
            for o in &c.occupants {
                eprintln!(
                    "{file} {:10} {:22} a_v {:.4} m/s² ({})",
                    c.flight.name, o.occupant, o.a_v_m_s2, o.iso_label
                );
                assert!(
                    o.a_v_m_s2.is_finite() && o.a_v_m_s2 > 0.0,
                    "{file} {} {}: {}",
                    c.flight.name,
                    o.occupant,
                    o.a_v_m_s2
                );
                for line in &o.lines {
                    for src in &line.sources {
                        let rotor = src.rsplit_once(' ').map_or(src.as_str(), |x| x.0);
                        let state = c.rotors.iter().find(|s| s.rotor == rotor).unwrap();
                        assert!(
                            state.turning,
                            "{file} {}: stopped {rotor} in a line",
                            c.flight.name
                        );
                    }
                }
            }
            // every turning rotor is a source of some line of the pilot
            let pilot = &c.occupants[0];
            for s in c.rotors.iter().filter(|s| s.turning) {
                assert!(
                    pilot.lines.iter().any(|l| l
                        .sources
                        .iter()
                        .any(|x| x.starts_with(&format!("{} ", s.rotor)))),
                    "{file} {}: no line from {}",
                    c.flight.name,
                    s.rotor
                );
            }
        }
    }
    // lift+cruise: which rotors turn where
    let spec = presets::lift_cruise::vehicle().unwrap();
    let op = spec.operation.as_ref().unwrap();
    for (flight, lift, pusher) in [
        ("hover", true, false),
        ("transition", true, true),
        ("cruise", false, true),
    ] {
        let f = op.flight_index(flight).unwrap();
        for s in op.rotor_states(f) {
            let r = &op.rotors[s.rotor];
            let want = if r.group == "lift" { lift } else { pusher };
            assert_eq!(s.turning, want, "{flight} {}", r.name);
        }
    }
}
