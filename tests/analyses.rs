//! The paper's Results-section analyses on the real presets, each checked against an independent
//! fact (linearity, the weighting definition, the spectral-line algebra).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use num_complex::Complex64;
use uam_comfort::analyses::desync::{desync, desync_lines};
use uam_comfort::analyses::engine_frf;
use uam_comfort::analyses::flight::{FlightCondition, engine_nodes};
use uam_comfort::analyses::seat_response::{
    coupled_modes, cruise_vs_transition, seat_comfort_factors, seat_response,
};
use uam_comfort::analyses::seat_vs_floor::seat_vs_floor;
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{frf_fast, linear_grid};
use uam_comfort::dynamics::state_space::{Input, NodeRef, build_state_space};
use uam_comfort::iso2631::evaluation::{vector_sum, weighted_rms};
use uam_comfort::model::VehicleSpec;

fn load(name: &str) -> (SecondOrderSystem, Vec<NodeRef>) {
    let path = format!("{}/assets/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let engines = engine_nodes(&spec);
    (assemble(&spec).unwrap().system, engines)
}

fn close(a: Complex64, b: Complex64, rel: f64, scale: f64) -> bool {
    (a - b).norm() <= rel * scale
}

#[test]
fn paper_scenario_has_four_engines() {
    // The paper's vehicle has four wing-mounted engines (two per wing).
    let (_, engines) = load("paper-uam.json");
    assert_eq!(engines.len(), 4);
}

#[test]
fn all_engines_response_is_the_sum_of_single_engine_responses() {
    // Linearity: the in-phase sum input gives the sum of the single-engine responses; 1e-9
    // relative to the largest response leaves room for the round-off of the modal solve.
    let (sys, engines) = load("paper-uam.json");
    let freqs = linear_grid(1.0, 40.0, 60).unwrap();
    let frf = engine_frf(&sys, &engines, &FlightCondition::cruise(), &freqs).unwrap();
    for o in 0..4 {
        let scale = (0..freqs.len())
            .map(|k| frf.all[k][o].norm())
            .fold(0.0, f64::max);
        for k in 0..freqs.len() {
            let sum: Complex64 = frf.per_engine.iter().map(|h| h[k][o]).sum();
            assert!(close(frf.all[k][o], sum, 1e-9, scale), "o={o} k={k}");
        }
    }
}

#[test]
fn weighted_response_is_weighting_magnitude_times_unweighted() {
    // Definition of the weighted spectrum: |W(f)| |A(f)| per axis (Wd, Wd, Wk); 1e-12 relative is
    // round-off of one product.
    let (sys, engines) = load("paper-uam.json");
    let freqs = linear_grid(0.5, 80.0, 80).unwrap();
    let r = seat_response(&sys, &engines, &FlightCondition::cruise(), &freqs).unwrap();
    let factors = seat_comfort_factors().unwrap();
    for i in 0..3 {
        for (k, &f) in freqs.iter().enumerate() {
            let expected = factors.weighting[i].magnitude(f) * r.accel_m_s2[i][k];
            assert!((r.weighted_m_s2[i][k] - expected).abs() <= 1e-12 * expected.max(1e-300));
        }
    }
    // a_v of one line is the RSS of the weighted peaks over √2 (Eq. 6, k = 1).
    for k in 0..freqs.len() {
        let rss = (0..3)
            .map(|i| r.weighted_m_s2[i][k].powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((r.a_v_m_s2[k] - rss / 2f64.sqrt()).abs() <= 1e-12 * rss);
    }
}

#[test]
fn transition_input_is_the_cos_sin_combination_of_fx_and_fz() {
    // Rotating the thrust: F(α) = cos α · fx + sin α · fz, so by linearity the response is the same
    // combination of the single-force responses; 1e-9 relative for the modal solve round-off.
    let (sys, engines) = load("paper-uam.json");
    let freqs = linear_grid(2.0, 30.0, 40).unwrap();
    let flight = FlightCondition::transition();
    let frf = engine_frf(&sys, &engines, &flight, &freqs).unwrap();
    let e = &engines[0];
    let unit = |v: [f64; 6], name: &str| Input::combination(name, "N", vec![(e.clone(), v)]);
    let inputs = [
        unit([1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "fx"),
        unit([0.0, 0.0, 1.0, 0.0, 0.0, 0.0], "fz"),
    ];
    let outputs = uam_comfort::analyses::response_outputs(&sys).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let (xz, _) = frf_fast(&ss, &freqs).unwrap();
    let a = 45f64.to_radians();
    for o in 0..4 {
        let scale = (0..freqs.len())
            .map(|k| frf.per_engine[0][k][o].norm())
            .fold(0.0, f64::max);
        for k in 0..freqs.len() {
            let expected = xz.get(k, o, 0) * a.cos() + xz.get(k, o, 1) * a.sin();
            assert!(close(frf.per_engine[0][k][o], expected, 1e-9, scale));
        }
    }
}

#[test]
fn desync_long_term_value_is_the_rss_of_the_two_parts_not_the_coherent_sum() {
    // Lines at distinct frequencies add in mean square (RSS); at δ → 0 the detuned case still
    // differs from the coherent synchronised sum by the cross term 2 Re(S_w D_w*) / 2.
    // 1e-9: the δ = 1e-7 frequency shift changes the FRF by ~1e-7 relative at most, squared terms
    // are compared relative to the synchronised mean square.
    let (sys, engines) = load("paper-uam.json");
    let flight = FlightCondition::cruise();
    let f0 = 10.0;
    let factors = seat_comfort_factors().unwrap();
    let study = desync(&sys, &engines, &flight, f0, 0.02).unwrap();
    assert_eq!(study.cases.len(), 8);
    for e in 0..engines.len() {
        let [s, d] = desync_lines(&sys, &engines, &flight, e, f0, f0 * (1.0 + 1e-7)).unwrap();
        let a_v = vector_sum(&weighted_rms(&[s, d], &factors).unwrap(), &factors.k);
        let a_s = vector_sum(&weighted_rms(&[s], &factors).unwrap(), &factors.k);
        let a_d = vector_sum(&weighted_rms(&[d], &factors).unwrap(), &factors.k);
        // RSS of the parts (equality of the long-term a_w with RSS).
        assert!((a_v * a_v - (a_s * a_s + a_d * a_d)).abs() <= 1e-12 * a_v * a_v);
        // Coherent sum: S + D at (almost) the same frequency.
        let mut coherent = s;
        for i in 0..3 {
            coherent.amplitude[i] += d.amplitude[i];
        }
        let a_c = vector_sum(&weighted_rms(&[coherent], &factors).unwrap(), &factors.k);
        assert!(
            (a_c - study.synchronised_a_v_m_s2).abs() <= 1e-6 * a_c,
            "coherent vs sync"
        );
        // Cross term: a_c² − a_v² = Σ_i |W_i|² Re(S_i D_i*) (k = 1, RMS = peak/√2).
        let cross: f64 = (0..3)
            .map(|i| {
                let w = factors.weighting[i].magnitude(f0);
                w * w * (s.amplitude[i] * d.amplitude[i].conj()).re
            })
            .sum();
        assert!((a_c * a_c - a_v * a_v - cross).abs() <= 1e-6 * a_c * a_c);
        // In phase (cross ≥ 0) the RSS never exceeds the coherent sum.
        if cross >= 0.0 {
            assert!(a_v <= a_c * (1.0 + 1e-12));
        }
    }
}

#[test]
fn beating_mtvv_lies_between_the_long_term_value_and_the_coherent_peak() {
    // Two beating lines: the 1 s running RMS peaks between the RSS a_w and (|S_w|+|D_w|)/√2 (per
    // axis, so also for the vector magnitude); 2 % slack for the 1 s window's carrier ripple.
    let (sys, engines) = load("paper-uam.json");
    let study = desync(&sys, &engines, &FlightCondition::cruise(), 10.0, 0.05).unwrap();
    let factors = seat_comfort_factors().unwrap();
    for (n, c) in study.cases.iter().enumerate() {
        assert!(c.mtvv_m_s2 >= 0.98 * c.a_v_m_s2, "{c:?}");
        let [s, d] = desync_lines(
            &sys,
            &engines,
            &FlightCondition::cruise(),
            n / 2,
            10.0,
            c.detuned_hz,
        )
        .unwrap();
        let peak: f64 = (0..3)
            .map(|i| {
                let sw = factors.weighting[i].magnitude(s.freq_hz) * s.amplitude[i].norm();
                let dw = factors.weighting[i].magnitude(d.freq_hz) * d.amplitude[i].norm();
                (sw + dw).powi(2) / 2.0
            })
            .sum::<f64>()
            .sqrt();
        assert!(c.mtvv_m_s2 <= 1.02 * peak, "{c:?} peak {peak}");
    }
}

#[test]
fn seat_value_is_the_ratio_of_the_weighted_z_responses() {
    // ISO 10326-1: SEAT = a_w(seat)/a_w(floor); for one line the weighting cancels, so it equals
    // the ratio of the unweighted amplitudes at that frequency (1e-12: round-off).
    let (sys, engines) = load("paper-uam.json");
    let r = seat_vs_floor(&sys, &engines, &FlightCondition::cruise(), &[10.0], 10.0).unwrap();
    let ratio = r.seat_accel_z_m_s2[0] / r.floor_accel_z_m_s2[0];
    assert!((r.seat_value - ratio).abs() <= 1e-12 * ratio);
    assert!(r.seat_value.is_finite() && r.seat_value > 0.0);
}

#[test]
fn rigid_pilot_has_no_pilot_modes() {
    // A rigid pilot mass has no body resonances: no mode labelled pilot (pelvis)/(viscera); the
    // biodynamic model has them (paper Fig. 8: peaks that purely come from the body).
    let (rigid, _) = load("paper-uam-rigid-pilot.json");
    let body = |l: &str| l.contains("pilot (pelvis)") || l.contains("pilot (viscera)");
    assert!(
        !coupled_modes(&rigid)
            .unwrap()
            .iter()
            .any(|m| body(&m.label))
    );
    let (elastic, _) = load("paper-uam.json");
    assert!(
        coupled_modes(&elastic)
            .unwrap()
            .iter()
            .any(|m| body(&m.label))
    );
}

#[test]
fn cruise_and_transition_share_the_structure() {
    // Fig. 10 compares two excitations of one structure: the thrust direction changes the load,
    // not the modes, so both runs share grid and coupled modes exactly.
    let (sys, engines) = load("paper-uam.json");
    let freqs = linear_grid(1.0, 20.0, 20).unwrap();
    let [cruise, transition] = cruise_vs_transition(&sys, &engines, &freqs).unwrap();
    assert_eq!(cruise.flight.incidence_deg, 10.0);
    assert_eq!(transition.flight.incidence_deg, 45.0);
    assert_eq!(cruise.modes, transition.modes);
    assert_eq!(cruise.frequencies_hz, transition.frequencies_hz);
}
