//! The comfort report (`analyses::report`) against the studies it generalises (the spectra's
//! per-frequency sum, the desynchronisation study: consistency of two evaluations of one
//! factorised response) and against the mean-square algebra of spectral lines.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::analyses::Study;
use uam_comfort::analyses::desync::desync;
use uam_comfort::analyses::report::{Report, evaluate, report};
use uam_comfort::analyses::seat_response::{CoupledMode, coupled_modes, seat_response};
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::model::VehicleSpec;
use uam_comfort::model::operation::{Contact, FlightSpec, HubLoads};

fn load(name: &str) -> (VehicleSpec, SecondOrderSystem, Vec<CoupledMode>) {
    let path = format!("{}/assets/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    let spec =
        uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path).unwrap())
            .unwrap();
    let sys = assemble(&spec).unwrap().system;
    let modes = coupled_modes(&sys).unwrap();
    (spec, sys, modes)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

/// Round-off of two FRF solves (Hessenberg, ~100 states) and a few sums: 1e-10 relative.
const TOL: f64 = 1e-10;

#[test]
fn synchronised_report_equals_the_fig7_seat_response_at_the_engine_speed() {
    let (spec, sys, modes) = load("paper-uam.json");
    let r = report(&spec, &sys, &modes).unwrap();
    let study = Study::new(&spec, &sys, None).unwrap();
    for (c, flight) in [FlightSpec::cruise(), FlightSpec::transition()]
        .iter()
        .enumerate()
    {
        let fig7 = &seat_response(&study, c, &[10.0], &modes).unwrap()[0];
        let o = &r.conditions[c].occupants[0];
        assert_eq!(r.conditions[c].flight.name, flight.name);
        assert!(rel(o.a_v_m_s2, fig7.a_v_m_s2[0]) < TOL, "{c}: {o:?}");
        for i in 0..3 {
            let a_w_line = fig7.weighted_m_s2[i][0] / std::f64::consts::SQRT_2;
            assert!(
                (o.a_w_m_s2[i] - a_w_line).abs() <= TOL * o.a_v_m_s2,
                "{c} axis {i}"
            );
        }
        assert_eq!(o.lines.len(), 1, "four engines at one speed make one line");
        assert_eq!(o.lines[0].sources.len(), 4);
    }
    // The paper's cruise verdict in this model: 0.0348 g, "low comfort" (docs/analyses.md).
    let cruise = &r.conditions[0].occupants[0];
    assert_eq!(cruise.paper_level, "low comfort");
    assert!((cruise.a_v_g - 0.0348).abs() < 5e-5, "{}", cruise.a_v_g);
}

#[test]
fn one_detuned_engine_equals_the_desync_study() {
    let (mut spec, sys, modes) = load("paper-uam.json");
    let ds = desync(&Study::new(&spec, &sys, None).unwrap(), 0, 0.05).unwrap();
    let nominal = spec.operation_or_default();
    for case in &ds[0].cases {
        let mut op = nominal.clone();
        op.flights = vec![FlightSpec::cruise()];
        let e = op.rotors.iter_mut().find(|e| e.name == case.rotor).unwrap();
        e.speed_hz = case.detuned_hz;
        spec.operation = Some(op);
        let o = report(&spec, &sys, &modes).unwrap().conditions[0].occupants[0].clone();
        assert!(
            rel(o.a_v_m_s2, case.a_v_m_s2) < TOL,
            "{}: {} vs {}",
            case.engine,
            o.a_v_m_s2,
            case.a_v_m_s2
        );
        assert_eq!(o.lines.len(), 2);
    }
}

fn a_w_squared(r: &Report) -> [f64; 3] {
    r.conditions[0].occupants[0].a_w_m_s2.map(|a| a * a)
}

#[test]
fn lines_at_distinct_frequencies_add_in_mean_square() {
    // Four engines at four different speeds: a_w² is the sum of the single-engine a_w² (each
    // engine alone = the others at zero thrust), exactly, for each axis.
    let (mut spec, sys, modes) = load("paper-uam.json");
    let mut op = spec.operation_or_default();
    op.flights = vec![FlightSpec::transition()];
    for (i, e) in op.rotors.iter_mut().enumerate() {
        e.speed_hz = 9.0 + 0.7 * i as f64;
        e.phase_deg = 40.0 * i as f64;
    }
    spec.operation = Some(op.clone());
    let total = a_w_squared(&report(&spec, &sys, &modes).unwrap());
    let mut sum = [0.0; 3];
    for keep in 0..op.rotors.len() {
        let mut single = op.clone();
        for (i, e) in single.rotors.iter_mut().enumerate() {
            if i != keep {
                e.loads_1p = HubLoads::default();
            }
        }
        spec.operation = Some(single);
        let part = a_w_squared(&report(&spec, &sys, &modes).unwrap());
        for i in 0..3 {
            sum[i] += part[i];
        }
    }
    for i in 0..3 {
        assert!(
            rel(total[i], sum[i]) < TOL,
            "axis {i}: {} vs {}",
            total[i],
            sum[i]
        );
    }
}

#[test]
fn blade_passage_line_sits_at_nb_times_the_speed_and_adds_in_mean_square() {
    let (mut spec, sys, modes) = load("paper-uam.json");
    let mut op = spec.operation_or_default();
    op.flights = vec![FlightSpec::cruise()];
    spec.operation = Some(op.clone());
    let one_p = a_w_squared(&report(&spec, &sys, &modes).unwrap());
    for e in &mut op.rotors {
        e.loads_nb = HubLoads::thrust(40.0);
    }
    spec.operation = Some(op.clone());
    let both = report(&spec, &sys, &modes).unwrap();
    let lines = &both.conditions[0].occupants[0].lines;
    assert_eq!(lines.len(), 2);
    assert!((lines[1].freq_hz - 30.0).abs() < 1e-12, "3 blades × 10 Hz");
    for e in &mut op.rotors {
        e.loads_1p = HubLoads::default();
    }
    spec.operation = Some(op);
    let bp = a_w_squared(&report(&spec, &sys, &modes).unwrap());
    let both = a_w_squared(&both);
    for i in 0..3 {
        assert!(rel(both[i], one_p[i] + bp[i]) < TOL, "axis {i}");
    }
}

#[test]
fn spectra_agree_with_the_report_at_a_grid_frequency() {
    // The spectrum's a_v(f) is the report's a_v with every engine at f; checked at a grid point,
    // for the seat pad and for the floor as the contact.
    let (mut spec, sys, modes) = load("paper-uam.json");
    for contact in [Contact::SeatPad, Contact::Floor] {
        let mut op = spec.operation_or_default();
        op.analysis.freq_min_hz = 2.0;
        op.analysis.freq_max_hz = 40.0;
        op.analysis.points = 7;
        op.analysis.contact = contact;
        spec.operation = Some(op.clone());
        let ev = evaluate(&spec, &sys, &modes).unwrap();
        let k = 3;
        let f = ev.frequencies_hz[k];
        for e in &mut op.rotors {
            e.speed_hz = f;
        }
        spec.operation = Some(op);
        let r = report(&spec, &sys, &modes).unwrap();
        for c in 0..2 {
            let a_v = ev.spectra[c].occupants[0].a_v_m_s2[k];
            assert!(
                rel(a_v, r.conditions[c].occupants[0].a_v_m_s2) < TOL,
                "{contact:?} {c}"
            );
        }
    }
}

#[test]
fn every_occupant_is_rated() {
    let (spec, sys, modes) = load("paper-uam-passengers.json");
    let r = report(&spec, &sys, &modes).unwrap();
    let names: Vec<&str> = r.conditions[0]
        .occupants
        .iter()
        .map(|o| o.occupant.as_str())
        .collect();
    assert_eq!(names, ["pilot", "copilot", "pax_left", "pax_right"]);
    for o in &r.conditions[0].occupants {
        assert!(o.a_v_m_s2.is_finite() && o.a_v_m_s2 > 0.0, "{o:?}");
    }
}

#[test]
fn a_rotor_at_a_missing_node_is_refused_with_its_place() {
    let (mut spec, sys, modes) = load("paper-uam.json");
    let mut op = spec.operation_or_default();
    op.rotors[2].node = "wing_right/engine_middle".to_owned();
    spec.operation = Some(op);
    let e = report(&spec, &sys, &modes).unwrap_err().to_string();
    assert!(e.contains("operation.rotors[2].node"), "{e}");
    assert!(e.contains("wing_right/engine_middle"), "{e}");
}

#[test]
fn consistency_four_mass_occupant_with_table3_values_gives_the_built_in_report() {
    // Consistency, not validation: the built-in Wan-Schimmels occupant is built from the same
    // Table 3 numbers, so this only shows the editable path reaches the same report (1e-12: two
    // assemblies of one model). The independent check of those numbers is
    // `built_in_and_table3_occupants_equal_the_hand_assembled_wan_schimmels_model` in
    // tests/dynamics_assembly.rs (hand-assembled M, C, K). Physics: a heavier pelvis lowers the
    // seat (pelvis bounce) mode, as ω² ∝ k/m says (2× mass → below 0.9× the frequency).
    use uam_comfort::model::ComponentSpec;
    use uam_comfort::model::components::{FourMassSpec, OccupantSpec};
    let (mut spec, sys, modes) = load("paper-uam.json");
    let reference = report(&spec, &sys, &modes).unwrap();
    let set = |spec: &mut VehicleSpec, occ: OccupantSpec| {
        for c in &mut spec.components {
            if let ComponentSpec::Seat(s) = &mut c.model {
                s.occupant = occ.clone();
            }
        }
    };
    set(&mut spec, OccupantSpec::FourMass(FourMassSpec::table3()));
    let sys2 = assemble(&spec).unwrap().system;
    let modes2 = coupled_modes(&sys2).unwrap();
    let r = report(&spec, &sys2, &modes2).unwrap();
    let (a, b) = (
        r.conditions[0].occupants[0].a_v_m_s2,
        reference.conditions[0].occupants[0].a_v_m_s2,
    );
    assert!(rel(a, b) < 1e-12, "{a} vs {b}");
    assert!(rel(modes2[0].frequency_hz, modes[0].frequency_hz) < 1e-12);
    let mut heavy = FourMassSpec::table3();
    heavy.masses_kg[0] *= 2.0;
    set(&mut spec, OccupantSpec::FourMass(heavy));
    let sys3 = assemble(&spec).unwrap().system;
    let seat_mode = coupled_modes(&sys3).unwrap()[0].frequency_hz;
    assert!(seat_mode < 0.9 * modes[0].frequency_hz, "{seat_mode} Hz");
}

/// The seat-pad and floor curves and a_v(f) of the first occupant in the first flight on `grid`
/// (the spectra's own code, `occupant_spectrum`).
fn curves_on(spec: &VehicleSpec, sys: &SecondOrderSystem, grid: &[f64]) -> Vec<Vec<f64>> {
    use uam_comfort::analyses::report::occupant_spectrum;
    use uam_comfort::analyses::response::{RotorResponse, select_occupants};
    use uam_comfort::model::operation::Harmonic;
    let op = spec.operation_or_default();
    let response = RotorResponse::new(sys, &op, &select_occupants(spec, None).unwrap()).unwrap();
    let one_p: Vec<_> = op
        .lines_of(&op.rotor_states(0))
        .into_iter()
        .filter(|l| l.harmonic == Harmonic::OneP)
        .collect();
    let t = response.transfer(grid).unwrap();
    let o = occupant_spectrum(&response, &t, &one_p, 0, op.analysis.contact).unwrap();
    let mut c: Vec<Vec<f64>> = o.seat_accel_m_s2.to_vec();
    c.extend(o.floor_accel_m_s2.iter().cloned());
    c.push(o.a_v_m_s2);
    c
}

/// The spectra's grid (`spectrum_grid`) stays within `analysis.points` and samples every curve's
/// peak near its top: the largest value of the seat and floor curves and of a_v(f) on the
/// app's preview (100 points) and full (400) grids against the same curves on a 20 000-point
/// log grid. Bounds: the single-modal-term bound of the density that fits (module docs of
/// `adaptive_grid`) does not hold for a sum of modes whose peak sits between two poles, so the
/// stated figures are the measured ones with a margin of 1.5x: 100 points 9.29e-3 (bound
/// 1.4e-2; no cluster fits, the narrowest peaks get their damped frequency), 400 points
/// 1.58e-3 (bound 2.5e-3). The log grid of the same size, which the app drew before, misses
/// by 1.97e-2 and 2.94e-2 (asserted: at least 1.5x the adaptive shortfall).
#[test]
fn spectra_grid_keeps_the_budget_and_samples_the_peaks() {
    use uam_comfort::analyses::report::spectrum_grid;
    use uam_comfort::analyses::response::{RotorResponse, select_occupants};
    use uam_comfort::dynamics::frf::log_grid;
    let (mut spec, sys, _) = load("paper-uam.json");
    let peak = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    let shortfall = |dense: &[Vec<f64>], c: &[Vec<f64>]| {
        dense
            .iter()
            .zip(c)
            .map(|(d, a)| 1.0 - peak(a) / peak(d))
            .fold(0.0, f64::max)
    };
    let dense = curves_on(&spec, &sys, &log_grid(0.5, 80.0, 20_000).unwrap());
    let mut op = spec.operation_or_default();
    for (points, bound) in [(100, 1.4e-2), (400, 2.5e-3)] {
        op.analysis.points = points;
        spec.operation = Some(op.clone());
        let response =
            RotorResponse::new(&sys, &op, &select_occupants(&spec, None).unwrap()).unwrap();
        let grid = spectrum_grid(&op, &response).unwrap();
        assert!(grid.len() <= points, "{} > {points}", grid.len());
        let adaptive = shortfall(&dense, &curves_on(&spec, &sys, &grid));
        let log = shortfall(
            &dense,
            &curves_on(&spec, &sys, &log_grid(0.5, 80.0, points).unwrap()),
        );
        eprintln!(
            "{points} points ({} used): peak shortfall {adaptive:.3e}, log grid {log:.3e}",
            grid.len()
        );
        assert!(adaptive <= bound, "{points}: {adaptive:e} > {bound:e}");
        assert!(
            log >= 1.5 * adaptive,
            "{points}: log grid {log:e}, adaptive {adaptive:e}"
        );
    }
}
