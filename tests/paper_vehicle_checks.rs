//! The assembled paper vehicle against its parts: full rigid-body mass properties (mass, CG,
//! inertia) equal the sum of the parts', and the seat mode (frequency and label) is stable under
//! the wings' Craig-Bampton settings.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use faer::Mat;
use uam_comfort::analyses::seat_response::coupled_modes;
use uam_comfort::dynamics::assembly::{assemble, rigid_body_coordinates};
use uam_comfort::model::components::{ModalNodeSpec, ModalSpec, ReductionSpec};
use uam_comfort::model::{
    ComponentEntry, ComponentSpec, ConnectionSpec, SCENARIO_VERSION, VehicleSpec,
};
use uam_comfort::presets::{self, PaperOptions, bo105};

/// 6 × 6 rigid-body mass matrix about `p` of a body of mass m, CG c, inertia about the CG I:
/// `[m 1, −m[d]×; m[d]×, I − m[d]×²]`, d = c − p (the parallel-axis theorem in matrix form).
fn rigid_mass(m: f64, c: [f64; 3], i_cg: [[f64; 3]; 3], p: [f64; 3]) -> Mat<f64> {
    let d = nalgebra::Vector3::new(c[0] - p[0], c[1] - p[1], c[2] - p[2]);
    // [d]×, the cross-product matrix: [d]× v = d × v.
    let s = d.cross_matrix();
    Mat::from_fn(6, 6, |r, k| match (r < 3, k < 3) {
        (true, true) => {
            if r == k {
                m
            } else {
                0.0
            }
        }
        (true, false) => -m * s[(r, k - 3)],
        (false, true) => m * s[(r - 3, k)],
        (false, false) => {
            let s2: f64 = (0..3).map(|j| s[(r - 3, j)] * s[(j, k - 3)]).sum();
            i_cg[r - 3][k - 3] - m * s2
        }
    })
}

#[test]
fn vehicle_rigid_mass_matrix_is_the_sum_of_its_parts() {
    // Fact: rigid-body mass properties are additive about a common point. The vehicle's
    // Φ_rᵀ M Φ_r (assembled: Craig-Bampton wings, rigid offset connections) equals the airframe's
    // *declared* mass, CG and inertia (parallel-axis theorem) plus each other part assembled alone
    // and unreduced. Tolerance 1e-9 of the largest entry: both sides are exact bookkeeping, the
    // least-squares rigid coordinates add round-off ~1e-12.
    let spec = presets::paper_vehicle("t", PaperOptions::default()).unwrap();
    let p = bo105::CG_M;
    let sys = assemble(&spec).unwrap().system;
    let phi = rigid_body_coordinates(&sys, p).unwrap();
    let vehicle = phi.transpose() * &sys.mass * &phi;
    let mut sum = Mat::<f64>::zeros(6, 6);
    for c in &spec.components {
        let part = match &c.model {
            ComponentSpec::Modal(m) => rigid_mass(m.mass_kg, m.cg_m, m.inertia_kg_m2, p),
            other => {
                let mut model = other.clone();
                if let ComponentSpec::Beam(b) = &mut model {
                    b.reduction = ReductionSpec::None;
                }
                let mut components = vec![ComponentEntry {
                    name: c.name.clone(),
                    model: model.clone(),
                }];
                let mut connections = vec![];
                // A seat's floor node is massless: alone it would be a mechanism, so it rides
                // on a known 1 kg carrier body whose rigid mass is subtracted again.
                let mut carrier = None;
                if let ComponentSpec::Seat(seat) = &model {
                    let f = seat.floor_position_m;
                    let i1 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
                    components.push(ComponentEntry {
                        name: "carrier".into(),
                        model: ComponentSpec::Modal(ModalSpec {
                            free: true,
                            mass_kg: 1.0,
                            cg_m: f,
                            inertia_kg_m2: i1,
                            reference_point_m: None,
                            nodes: vec![ModalNodeSpec {
                                name: "floor".into(),
                                position_m: f,
                            }],
                            modes: vec![],
                        }),
                    });
                    connections.push(ConnectionSpec::Rigid {
                        master: "carrier/floor".into(),
                        slave: format!("{}/floor", c.name),
                    });
                    carrier = Some(rigid_mass(1.0, f, i1, p));
                }
                let alone = VehicleSpec {
                    version: SCENARIO_VERSION,
                    title: String::new(),
                    components,
                    connections,
                    bases: vec![],
                    inputs: vec![],
                    outputs: vec![],
                    operation: None,
                    migrated_from: None,
                };
                let s = assemble(&alone).unwrap().system;
                let ph = rigid_body_coordinates(&s, p).unwrap();
                let r = ph.transpose() * &s.mass * &ph;
                match carrier {
                    Some(c) => r - c,
                    None => r,
                }
            }
        };
        sum += part;
    }
    let scale = (0..6)
        .flat_map(|i| (0..6).map(move |j| (i, j)))
        .map(|(i, j)| vehicle[(i, j)].abs())
        .fold(0.0, f64::max);
    for i in 0..6 {
        for j in 0..6 {
            let d = (vehicle[(i, j)] - sum[(i, j)]).abs();
            assert!(
                d <= 1e-9 * scale,
                "R[{i},{j}]: vehicle {} vs parts {}",
                vehicle[(i, j)],
                sum[(i, j)]
            );
        }
    }
    eprintln!(
        "mass {:.4} kg, Ixx {:.1}, Iyy {:.1}, Izz {:.1} kg m² about the airframe CG",
        vehicle[(0, 0)],
        vehicle[(3, 3)],
        vehicle[(4, 4)],
        vehicle[(5, 5)]
    );
}

#[test]
fn seat_mode_frequency_and_label_are_stable_across_wing_reductions() {
    // Facts: Craig-Bampton is a Rayleigh-Ritz reduction with nested subspaces, so each coupled
    // frequency decreases monotonically with more fixed-interface modes towards the unreduced
    // value (1e-9 slack for round-off). The seat mode (lowest elastic, label "pilot (pelvis)")
    // has a small wing energy share, so 6 → 12 → 20 modes and the unreduced wings move it by less
    // than 0.1 % and keep its label.
    let base = presets::paper_vehicle("t", PaperOptions::default()).unwrap();
    let mut freqs = Vec::new();
    for modes in [Some(6), Some(12), Some(20), None] {
        let mut spec = base.clone();
        for c in &mut spec.components {
            if let ComponentSpec::Beam(b) = &mut c.model {
                b.reduction = match modes {
                    Some(n) => ReductionSpec::CraigBampton {
                        boundary: vec!["root".into()],
                        modes: Some(n),
                        cutoff_hz: None,
                    },
                    None => ReductionSpec::None,
                };
            }
        }
        let sys = assemble(&spec).unwrap().system;
        let m = coupled_modes(&sys).unwrap();
        eprintln!(
            "wing modes {modes:?}: seat mode {:.6} Hz '{}'; next {:.4} Hz '{}'",
            m[0].frequency_hz, m[0].label, m[1].frequency_hz, m[1].label
        );
        assert_eq!(m[0].label, "pilot (pelvis), symmetric", "{modes:?}");
        freqs.push(m[0].frequency_hz);
    }
    for w in freqs.windows(2) {
        assert!(w[1] <= w[0] * (1.0 + 1e-9), "{freqs:?} not monotone");
    }
    let full = freqs[3];
    for f in &freqs {
        assert!((f / full - 1.0).abs() < 1e-3, "{freqs:?}");
    }
}

/// The paper vehicle is symmetric about y = 0 but for the pilot's seat (y = 0.33 m). Its coupled
/// mode near 13.1 Hz (airframe + wings) is antisymmetric: wing bending with airframe roll. The
/// independent check is physical: equal in-phase engine thrusts (the paper's loading) do no work
/// on it. Its generalised force `Σ_engines φ_uzᵀ F` is below 1 % of that on the symmetric wing mode
/// near 9.8 Hz (measured 1.7e-3; the pilot's offset seat breaks the symmetry slightly).
#[test]
fn the_13_1_hz_airframe_and_wing_mode_is_antisymmetric() {
    use uam_comfort::dynamics::modes::{ModeOptions, modal_analysis};
    let spec = presets::paper_vehicle("t", PaperOptions::default()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let modes = modal_analysis(&sys, &ModeOptions::default()).unwrap().modes;
    let engines: Vec<usize> = sys
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, n)| n.node == "engine_inner" || n.node == "engine_outer")
        .map(|(k, _)| k)
        .collect();
    assert_eq!(engines.len(), 4);
    let force = |f_hz: f64| {
        let m = modes
            .iter()
            .find(|m| (m.frequency_hz - f_hz).abs() < 0.05)
            .unwrap();
        let g: f64 = engines.iter().map(|&k| m.node_shapes[k][2]).sum();
        (m, g.abs())
    };
    let (anti, g_anti) = force(13.10);
    let (sym, g_sym) = force(9.76);
    eprintln!(
        "{:.3} Hz '{}' share {:?}, force {g_anti:.3e}; {:.3} Hz '{}' force {g_sym:.3e}",
        anti.frequency_hz, anti.label, anti.symmetric_share, sym.frequency_hz, sym.label
    );
    assert!(anti.label.ends_with(", antisymmetric"), "{}", anti.label);
    assert!(sym.label.ends_with(", symmetric"), "{}", sym.label);
    assert!(g_anti < 1e-2 * g_sym, "{g_anti} vs {g_sym}");
}
