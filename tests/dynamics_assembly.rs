//! Assembly tests: seat/cushion topologies, massless nodes, free-vehicle rigid-body modes and mass
//! properties, memoisation, scenario files.
#![allow(clippy::unwrap_used)]

use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use uam_comfort::dynamics::assembly::{
    Assembler, AssemblyError, assemble, rigid_body_coordinates, zero_frequency_modes,
};
use uam_comfort::dynamics::beam::build_beam;
use uam_comfort::dynamics::fe::{mass_properties, rigid_transform};
use uam_comfort::dynamics::linalg::{sym_generalized_eig, undamped_frequencies_hz};
use uam_comfort::model::components::*;
use uam_comfort::model::{BaseSpec, ComponentEntry, ComponentSpec, ConnectionSpec, VehicleSpec};

fn seat_rig(topology: CushionTopology, occupant: OccupantSpec) -> VehicleSpec {
    let mut seat = SeatSpec::paper_default([0.0, 0.0, 0.0]);
    seat.cushion_topology = topology;
    seat.occupant = occupant;
    VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![ComponentEntry {
            name: "pilot".into(),
            model: ComponentSpec::Seat(seat),
        }],
        connections: vec![ConnectionSpec::Base {
            base: "shaker".into(),
            node: "pilot/floor".into(),
        }],
        bases: vec![BaseSpec {
            name: "shaker".into(),
            position_m: [0.0; 3],
        }],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    }
}

fn freqs(spec: &VehicleSpec) -> Vec<f64> {
    let a = assemble(spec).unwrap();
    undamped_frequencies_hz(a.system.stiffness.as_ref(), a.system.mass.as_ref()).unwrap()
}

/// Independent hand-built 5-DOF matrices (seat, pelvis, viscera, chest, head) of the paper's seat
/// (13.5 kg on 22 600 N/m) with the Wan & Schimmels occupant (the paper's Table 3) on a rigid
/// floor; contact stiffness per topology (series: kc k1/(kc + k1), the massless pad condensed by
/// hand). Returns the diagonal mass (kg) and the stiffness (N/m).
fn hand_ws_matrices(contact: f64) -> ([f64; 5], Mat<f64>) {
    let m = [13.5, 36.0, 5.5, 15.0, 4.17];
    let mut k = Mat::<f64>::zeros(5, 5);
    let mut spring = |a: Option<usize>, b: usize, s: f64| {
        k[(b, b)] += s;
        if let Some(a) = a {
            k[(a, a)] += s;
            k[(a, b)] -= s;
            k[(b, a)] -= s;
        }
    };
    spring(None, 0, 22_600.0);
    spring(Some(0), 1, contact);
    spring(Some(1), 2, 20_000.0);
    spring(Some(2), 3, 10_000.0);
    spring(Some(3), 4, 134_400.0);
    spring(Some(1), 3, 192_000.0);
    (m, k)
}

/// Undamped frequencies (Hz) of [`hand_ws_matrices`] by the library's symmetric eigensolver.
fn hand_ws(contact: f64) -> Vec<f64> {
    let (m, k) = hand_ws_matrices(contact);
    let mm = Mat::from_fn(5, 5, |i, j| if i == j { m[i] } else { 0.0 });
    let (l, _) = sym_generalized_eig(k.as_ref(), mm.as_ref()).unwrap();
    l.iter()
        .map(|x| x.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

/// Number of eigenvalues of (K, M) below λ: the negative pivots of K − λM in Gaussian elimination
/// without pivoting (Sylvester's law of inertia; the Sturm-count bisection of Wilkinson, The
/// Algebraic Eigenvalue Problem, §5.37). No eigensolver involved.
fn eigenvalues_below(m: &[f64; 5], k: &Mat<f64>, lambda: f64) -> usize {
    let mut a = Mat::from_fn(5, 5, |i, j| {
        k[(i, j)] - if i == j { lambda * m[i] } else { 0.0 }
    });
    let mut negative = 0;
    for p in 0..5 {
        let pivot = a[(p, p)];
        if pivot < 0.0 {
            negative += 1;
        }
        for i in p + 1..5 {
            let f = a[(i, p)] / pivot;
            for j in p..5 {
                a[(i, j)] -= f * a[(p, j)];
            }
        }
    }
    negative
}

/// Lowest undamped frequency (Hz) of [`hand_ws_matrices`] by Sturm-count bisection on λ = ω²,
/// to 1e-12 relative.
fn hand_ws_lowest_hz_by_bisection(contact: f64) -> f64 {
    let (m, k) = hand_ws_matrices(contact);
    let (mut lo, mut hi) = (0.0_f64, (2.0 * std::f64::consts::PI * 100.0_f64).powi(2));
    assert_eq!(
        eigenvalues_below(&m, &k, hi).min(1),
        1,
        "no root below 100 Hz"
    );
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if eigenvalues_below(&m, &k, mid) == 0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi)).sqrt() / (2.0 * std::f64::consts::PI)
}

/// The three cushion topologies: (topology, undamped lowest ("seat") mode in Hz to 0.001 Hz, contact
/// stiffness of the hand model). The cushion (37 700 N/m) is in series with the occupant's k1
/// (49 341.6 N/m, the paper's Table 3) through a massless pad, replaces k1, or acts in parallel.
/// The figures 2.075 / 2.312 / 2.542 Hz are the hand model's, found by the Sturm-count bisection
/// above; the assembled model must reproduce them.
fn topologies() -> [(CushionTopology, f64, f64); 3] {
    let (kc, k1) = (37_700.0, 49_341.6);
    [
        (CushionTopology::Series, 2.075, kc * k1 / (kc + k1)),
        (CushionTopology::Replace, 2.312, kc),
        (CushionTopology::Parallel, 2.542, kc + k1),
    ]
}

#[test]
fn cushion_topologies_match_independent_hand_built_matrices() {
    // Fact: independent hand-built 5-DOF matrices per topology (round-off, 1e-9 relative); the
    // massless pad of the series reading adds no mode.
    for (top, _, contact) in topologies() {
        let f = freqs(&seat_rig(top, OccupantSpec::WanSchimmels));
        let h = hand_ws(contact);
        eprintln!("{top:?}: assembled {:.4?} Hz, hand {:.4?} Hz", &f[..5], &h);
        assert_eq!(f.len(), 5, "massless pad must add no mode");
        for i in 0..5 {
            assert!((f[i] - h[i]).abs() < 1e-9 * h[i], "{top:?} mode {i}");
        }
    }
}

#[test]
fn cushion_topologies_give_the_seat_modes_of_a_hand_bisected_characteristic_equation() {
    // Fact: the lowest root of det(K − ω²M) = 0 of the hand-built matrices, found by Sturm-count
    // bisection (no eigensolver), is 2.075 / 2.312 / 2.542 Hz (series / replace / parallel) to
    // the printed 0.001 Hz (±0.0005 Hz); the assembled model's lowest mode equals the bisected
    // root to 1e-9 relative (eigensolver round-off against a 1e-12 bisection).
    for (top, expected_hz, contact) in topologies() {
        let root = hand_ws_lowest_hz_by_bisection(contact);
        assert!(
            (root - expected_hz).abs() <= 5e-4,
            "{top:?}: bisected root {root} Hz vs {expected_hz}"
        );
        let f = freqs(&seat_rig(top, OccupantSpec::WanSchimmels));
        assert!(
            (f[0] - root).abs() <= 1e-9 * root,
            "{top:?}: assembled {} Hz vs bisected {root}",
            f[0]
        );
    }
}

#[test]
fn rigid_occupant_matches_the_two_dof_characteristic_polynomial() {
    // Fact: seat m_s on k_s, body m_b on k_c: m_s m_b λ² − (m_s k_c + m_b (k_s + k_c)) λ + k_s k_c = 0.
    let (ms, mb, ks, kc) = (13.5, 75.0, 22_600.0, 37_700.0);
    let f = freqs(&seat_rig(
        CushionTopology::Series,
        OccupantSpec::Rigid { mass_kg: mb },
    ));
    let (a, b, c) = (ms * mb, -(ms * kc + mb * (ks + kc)), ks * kc);
    let disc = (b * b - 4.0 * a * c).sqrt();
    let l = [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)];
    assert_eq!(f.len(), 2);
    for i in 0..2 {
        let e = l[i].sqrt() / (2.0 * std::f64::consts::PI);
        // closed-form roots vs eigensolver: round-off, 1e-10
        assert!((f[i] - e).abs() < 1e-10 * e, "{i}: {} vs {e}", f[i]);
    }
}

#[test]
fn occupant_mass_is_conserved_and_parts_sum_to_the_mass_matrix() {
    // Fact: Wan-Schimmels total 60.67 kg (36 + 5.5 + 15 + 4.17, the paper's Table 3); parts sum to M exactly (1e-12).
    let a = assemble(&seat_rig(
        CushionTopology::Series,
        OccupantSpec::WanSchimmels,
    ))
    .unwrap();
    let s = &a.system;
    let n = s.mass.nrows();
    let ones = Mat::<f64>::from_fn(n, 1, |_, _| 1.0);
    let mut body = 0.0;
    let mut sum = Mat::<f64>::zeros(n, n);
    for (name, m) in &s.mass_by_part {
        let m = &m.dense(n);
        sum += m;
        if ["pilot/pelvis", "pilot/viscera", "pilot/chest", "pilot/head"].contains(&name.as_str()) {
            body += (ones.transpose() * m * &ones)[(0, 0)];
        }
    }
    assert!((body - 60.67).abs() < 1e-12 * 60.67, "{body}");
    assert!((&sum - &s.mass).norm_max() < 1e-12);
    // the base couples the floor spring and the rigidly carried x/y masses
    let base = s.base.as_ref().unwrap();
    assert_eq!(base.names[2], "shaker/uz");
    let seat = s
        .coords
        .iter()
        .position(|c| c.description == "seat/uz")
        .unwrap();
    assert!((base.stiffness_coupling[(seat, 2)] + 22_600.0).abs() < 1e-9);
    // the floor node moves with the base
    let k = s.nodes.iter().position(|nd| nd.node == "floor").unwrap();
    assert_eq!(base.node_from_base[k][(2, 2)], 1.0);
}

#[test]
fn massless_node_in_a_chain_gives_no_spurious_mode() {
    // Fact: ground –k1– massless node –k2– m is one DOF with k = k1 k2/(k1 + k2).
    let (k1, k2, m) = (3.0e4, 5.0e4, 12.0);
    let node = |name: &str, mass_kg: f64| LumpedNodeSpec {
        name: name.into(),
        position_m: [0.0; 3],
        dofs: DofSet::Z,
        mass_kg,
        inertia_kg_m2: [[0.0; 3]; 3],
        carrier: None,
        part: None,
    };
    let spring = |a: &str, b: Option<&str>, k: f64| ElementSpec::Translational {
        a: a.into(),
        b: b.map(Into::into),
        axis: Some([0.0, 0.0, 1.0]),
        stiffness_n_m: k,
        damping_n_s_m: 0.0,
    };
    let lumped = LumpedSpec {
        nodes: vec![node("mid", 0.0), node("mass", m)],
        elements: vec![spring("mid", None, k1), spring("mid", Some("mass"), k2)],
    };
    let spec = VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![ComponentEntry {
            name: "chain".into(),
            model: ComponentSpec::Lumped(lumped),
        }],
        connections: vec![],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    };
    let a = assemble(&spec).unwrap();
    assert_eq!(
        a.system.mass[(0, 0)],
        0.0,
        "massless node keeps an exact zero mass row"
    );
    let f = undamped_frequencies_hz(a.system.stiffness.as_ref(), a.system.mass.as_ref()).unwrap();
    let e = (k1 * k2 / (k1 + k2) / m).sqrt() / (2.0 * std::f64::consts::PI);
    assert_eq!(f.len(), 1);
    assert!((f[0] - e).abs() < 1e-12 * e);
}

fn wing_spec(root_y: f64, modes: usize) -> BeamSpec {
    let sec = uam_comfort::presets::xv15_test_section();
    BeamSpec {
        stations: vec![
            StationSpec {
                name: "root".into(),
                position_m: [-2.8, root_y, 1.6],
            },
            StationSpec {
                name: "tip".into(),
                position_m: [-2.8, root_y + 5.3, 1.6],
            },
        ],
        sections: vec![sec],
        elements_per_segment: 10,
        flap_direction: [0.0, 0.0, 1.0],
        point_masses: vec![PointMassSpec {
            label: "engine".into(),
            node: "tip".into(),
            mass_kg: 100.0,
            inertia_kg_m2: [[4.0, 0.0, 0.0], [0.0, 6.0, 0.0], [0.0, 0.0, 5.0]],
            offset_m: [0.4, 0.0, 0.3],
        }],
        clamps: vec![],
        damping: DampingSpec::Rayleigh {
            alpha_per_s: 0.1,
            beta_s: 1e-4,
        },
        reduction: ReductionSpec::CraigBampton {
            boundary: vec!["root".into()],
            modes: Some(modes),
            cutoff_hz: None,
        },
    }
}

fn airframe() -> ModalSpec {
    let mut shape1 = std::collections::BTreeMap::new();
    shape1.insert("wing_root".into(), [0.0, 0.0, 0.02, 0.01, 0.0, 0.0]);
    shape1.insert("floor_pilot".into(), [0.0, 0.0, -0.03, 0.0, 0.02, 0.0]);
    let mut shape2 = std::collections::BTreeMap::new();
    shape2.insert("wing_root".into(), [0.0, 0.01, 0.0, 0.0, 0.0, 0.015]);
    shape2.insert("floor_pilot".into(), [0.0, -0.02, 0.0, 0.01, 0.0, 0.0]);
    ModalSpec {
        free: true,
        mass_kg: 2200.0,
        cg_m: [-2.7, 0.0, 0.9],
        inertia_kg_m2: [
            [1433.0, 0.0, -660.0],
            [0.0, 4973.0, 0.0],
            [-660.0, 0.0, 4099.0],
        ],
        reference_point_m: Some([-2.75, 0.0, 1.55]),
        nodes: vec![
            ModalNodeSpec {
                name: "wing_root".into(),
                position_m: [-2.8, 0.8, 1.5],
            },
            ModalNodeSpec {
                name: "floor_pilot".into(),
                position_m: [-1.0, 0.33, 0.4],
            },
        ],
        modes: vec![
            ElasticModeSpec {
                freq_hz: 8.0,
                modal_mass_kg: 1.0,
                damping_ratio: 0.02,
                shape: shape1,
            },
            ElasticModeSpec {
                freq_hz: 14.0,
                modal_mass_kg: 1.0,
                damping_ratio: 0.02,
                shape: shape2,
            },
        ],
    }
}

fn vehicle(seat: SeatSpec) -> VehicleSpec {
    VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: "free vehicle".into(),
        components: vec![
            ComponentEntry {
                name: "airframe".into(),
                model: ComponentSpec::Modal(airframe()),
            },
            ComponentEntry {
                name: "wing_left".into(),
                model: ComponentSpec::Beam(wing_spec(1.0, 6)),
            },
            ComponentEntry {
                name: "pilot".into(),
                model: ComponentSpec::Seat(seat),
            },
        ],
        connections: vec![
            // wing root 0.2 m outboard and 0.1 m above the airframe node: a rigid offset
            ConnectionSpec::Rigid {
                master: "airframe/wing_root".into(),
                slave: "wing_left/root".into(),
            },
            ConnectionSpec::Rigid {
                master: "airframe/floor_pilot".into(),
                slave: "pilot/floor".into(),
            },
        ],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    }
}

/// 6 × 6 rigid-body mass matrix about `p` of a point mass at `x`.
fn point_rigid_mass(m: f64, x: [f64; 3], p: [f64; 3]) -> Mat<f64> {
    let g = rigid_transform(x, p);
    Mat::from_fn(6, 6, |i, j| (0..3).map(|k| m * g[k][i] * g[k][j]).sum())
}

#[test]
fn free_vehicle_has_six_rigid_modes_and_the_mass_properties_of_its_parts() {
    // Facts: rigid motion strains no element (six zero modes; ‖K Φ_r‖ at round-off), and the
    // assembled rigid-body mass matrix equals the sum of the parts' (exact algebra: 1e-10 relative).
    let seat = SeatSpec::paper_default([-1.0, 0.33, 0.4]);
    let spec = vehicle(seat.clone());
    let a = assemble(&spec).unwrap();
    let s = &a.system;
    let f = undamped_frequencies_hz(s.stiffness.as_ref(), s.mass.as_ref()).unwrap();
    eprintln!("free vehicle: first 10 frequencies {:.4?} Hz", &f[..10]);
    assert_eq!(zero_frequency_modes(s, 1e-3).unwrap(), 6, "{:?}", &f[..8]);
    assert!(f[6] > 1.0);
    let p = [-2.75, 0.0, 1.55];
    let phi = rigid_body_coordinates(s, p).unwrap();
    let kphi = &s.stiffness * &phi;
    assert!(
        kphi.norm_max() < 1e-9 * s.stiffness.norm_max(),
        "{}",
        kphi.norm_max()
    );
    let rm = phi.transpose() * &s.mass * &phi;
    // expected: airframe + wing FE (unreduced, from its own rigid modes) + seat and occupant masses
    let af = airframe();
    let mut expected = Mat::<f64>::zeros(6, 6);
    {
        expected += &point_rigid_mass(af.mass_kg, af.cg_m, p);
        for i in 0..3 {
            for j in 0..3 {
                expected[(3 + i, 3 + j)] += af.inertia_kg_m2[i][j];
            }
        }
    }
    let wing = build_beam(&wing_spec(1.0, 6)).unwrap();
    let rw = wing.rigid_body_modes(p);
    expected += rw.transpose() * &wing.mass * &rw;
    let f0 = seat.floor_position_m;
    for (m, h) in [
        (13.5, 0.40),
        (36.0, 0.55),
        (5.5, 0.70),
        (15.0, 0.85),
        (4.17, 1.15),
    ] {
        expected += point_rigid_mass(m, [f0[0], f0[1], f0[2] + h], p);
    }
    let (m1, c1, i1) = mass_properties(&expected, p);
    let (m2, c2, i2) = mass_properties(&rm, p);
    eprintln!("mass {m2:.6} kg (expected {m1:.6}), cg {c2:.6?} (expected {c1:.6?})");
    assert!((m1 - m2).abs() < 1e-10 * m1);
    for i in 0..3 {
        assert!((c1[i] - c2[i]).abs() < 1e-10 * 10.0);
        for j in 0..3 {
            assert!(
                (i1[i][j] - i2[i][j]).abs() < 1e-10 * i1[1][1],
                "I[{i}][{j}] {} vs {}",
                i2[i][j],
                i1[i][j]
            );
        }
    }
    // parts sum to the mass matrix; damping is full (non-proportional) and symmetric
    let n = s.mass.nrows();
    let mut sum = Mat::<f64>::zeros(n, n);
    for (_, m) in &s.mass_by_part {
        sum += m.dense(n);
    }
    assert!((&sum - &s.mass).norm_max() < 1e-12 * s.mass.norm_max());
    assert!((&s.damping - s.damping.transpose()).norm_max() < 1e-12 * s.damping.norm_max());
    let names: Vec<&str> = s.mass_by_part.iter().map(|(n, _)| n.as_str()).collect();
    for want in [
        "airframe",
        "wing_left",
        "wing_left/engine",
        "pilot/seat",
        "pilot/head",
    ] {
        assert!(names.contains(&want), "{names:?}");
    }
    assert_eq!(a.reports.len(), 1);
    assert_eq!(a.reports[0].1.kept_modes, 6);
}

#[test]
fn an_edit_of_the_seat_re_reduces_only_the_seat() {
    // Fact: memoisation by spec hash: the wing reduction is reused after a seat edit.
    let mut asm = Assembler::default();
    let mut seat = SeatSpec::paper_default([-1.0, 0.33, 0.4]);
    asm.assemble(&vehicle(seat.clone())).unwrap();
    assert_eq!(asm.reductions_computed, 3);
    seat.cushion_stiffness_n_m = 40_000.0;
    let a = asm.assemble(&vehicle(seat.clone())).unwrap();
    assert_eq!(asm.reductions_computed, 4);
    // same result as a fresh assembly
    let b = assemble(&vehicle(seat)).unwrap();
    assert!((&a.system.stiffness - &b.system.stiffness).norm_max() == 0.0);
}

#[test]
fn errors_name_what_is_wrong() {
    let mut spec = vehicle(SeatSpec::paper_default([-1.0, 0.33, 0.4]));
    spec.connections[1] = ConnectionSpec::Rigid {
        master: "airframe/floor_copilot".into(),
        slave: "pilot/floor".into(),
    };
    assert!(
        matches!(assemble(&spec), Err(AssemblyError::DanglingNode { reference, .. }) if reference == "airframe/floor_copilot")
    );
    let mut spec = vehicle(SeatSpec::paper_default([-1.0, 0.33, 0.4]));
    spec.connections.pop();
    assert_eq!(
        assemble(&spec).unwrap_err(),
        AssemblyError::NotConnected("pilot".into())
    );
    let mut seat = SeatSpec::paper_default([-1.0, 0.33, 0.4]);
    seat.seat_stiffness_n_m = f64::NAN;
    let e = assemble(&vehicle(seat)).unwrap_err().to_string();
    assert!(
        e.contains("pilot") && e.contains("seat_stiffness_n_m"),
        "{e}"
    );
    let mut spec = vehicle(SeatSpec::paper_default([-1.0, 0.33, 0.4]));
    if let ComponentSpec::Beam(b) = &mut spec.components[1].model {
        b.sections[0].ei_flap_n_m2 = -1.0;
    }
    let e = assemble(&spec).unwrap_err().to_string();
    assert!(
        e.contains("wing_left") && e.contains("sections[0].ei_flap_n_m2"),
        "{e}"
    );
}

#[test]
fn seat_rig_scenario_parses_and_assembles() {
    // Fact: the shipped scenario is the series topology: same modes as the hand-built series model.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/seat-rig.json"
    ))
    .unwrap();
    let spec: VehicleSpec = serde_json::from_str(&text).unwrap();
    let f = freqs(&spec);
    let h = hand_ws(topologies()[0].2);
    assert!((f[0] - h[0]).abs() < 1e-9 * h[0], "{} vs {}", f[0], h[0]);
    assert_eq!(spec.outputs.len(), 3);
    // round trip
    let again: VehicleSpec = serde_json::from_str(&serde_json::to_string(&spec).unwrap()).unwrap();
    assert_eq!(again, spec);
    // unknown fields are rejected, naming the field
    let bad = text.replace("\"seat_mass_kg\"", "\"seat_mass\"");
    let e = serde_json::from_str::<VehicleSpec>(&bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("seat_mass"), "{e}");
}

/// Damped poles of the assembled seat rig (test-only first-order form: masses keep x, v; each
/// massless coordinate is a first-order state through its dampers).
fn damped_poles(spec: &VehicleSpec) -> Vec<(f64, f64)> {
    let a = assemble(spec).unwrap();
    let s = &a.system;
    let n = s.mass.nrows();
    let zero: Vec<usize> = (0..n).filter(|&i| s.mass[(i, i)] == 0.0).collect();
    let mass: Vec<usize> = (0..n).filter(|&i| s.mass[(i, i)] != 0.0).collect();
    let (nm, n0) = (mass.len(), zero.len());
    let sub = |a: &Mat<f64>, r: &[usize], c: &[usize]| {
        Mat::from_fn(r.len(), c.len(), |i, j| a[(r[i], c[j])])
    };
    let (m, c, k) = (&s.mass, &s.damping, &s.stiffness);
    let mmi = sub(m, &mass, &mass).partial_piv_lu().inverse();
    let c00i = sub(c, &zero, &zero).partial_piv_lu().inverse();
    // ẋ0 = −C00⁻¹ (C0m v + K0m x + K00 x0)
    let x0_v = -(&c00i * sub(c, &zero, &mass));
    let x0_x = -(&c00i * sub(k, &zero, &mass));
    let x0_0 = -(&c00i * sub(k, &zero, &zero));
    let cm0 = sub(c, &mass, &zero);
    let v_x = -(&mmi * (sub(k, &mass, &mass) + &cm0 * &x0_x));
    let v_v = -(&mmi * (sub(c, &mass, &mass) + &cm0 * &x0_v));
    let v_0 = -(&mmi * (sub(k, &mass, &zero) + &cm0 * &x0_0));
    let ns = 2 * nm + n0;
    let mut a_ss = Mat::<f64>::zeros(ns, ns);
    for i in 0..nm {
        a_ss[(i, nm + i)] = 1.0;
        for j in 0..nm {
            a_ss[(nm + i, j)] = v_x[(i, j)];
            a_ss[(nm + i, nm + j)] = v_v[(i, j)];
        }
        for j in 0..n0 {
            a_ss[(nm + i, 2 * nm + j)] = v_0[(i, j)];
        }
    }
    for i in 0..n0 {
        for j in 0..nm {
            a_ss[(2 * nm + i, j)] = x0_x[(i, j)];
            a_ss[(2 * nm + i, nm + j)] = x0_v[(i, j)];
        }
        for j in 0..n0 {
            a_ss[(2 * nm + i, 2 * nm + j)] = x0_0[(i, j)];
        }
    }
    let ev = a_ss.eigenvalues().unwrap();
    let mut out: Vec<(f64, f64)> = ev
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| {
            (
                l.im / (2.0 * std::f64::consts::PI),
                (l.re * l.re + l.im * l.im).sqrt() / (2.0 * std::f64::consts::PI),
            )
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Hand-assembled M, C, K of the paper's seat (13.5 kg; 22 600 N/m, 750 N s/m to the floor) with
/// the cushion (37 700 N/m, 159 N s/m) replacing the contact link, under the Wan & Schimmels
/// occupant with the numbers of the paper's Table 3 typed here: DOFs seat, pelvis, viscera,
/// chest, head; a rigid floor.
fn hand_ws_replace_system() -> uam_comfort::dynamics::SecondOrderSystem {
    let m = [13.5, 36.0, 5.5, 15.0, 4.17];
    let mut k = Mat::<f64>::zeros(5, 5);
    let mut c = Mat::<f64>::zeros(5, 5);
    let mut link = |a: Option<usize>, b: usize, kk: f64, cc: f64| {
        for (mat, v) in [(&mut k, kk), (&mut c, cc)] {
            mat[(b, b)] += v;
            if let Some(a) = a {
                mat[(a, a)] += v;
                mat[(a, b)] -= v;
                mat[(b, a)] -= v;
            }
        }
    };
    link(None, 0, 22_600.0, 750.0);
    link(Some(0), 1, 37_700.0, 159.0);
    link(Some(1), 2, 20_000.0, 330.0);
    link(Some(2), 3, 10_000.0, 200.0);
    link(Some(3), 4, 134_400.0, 250.0);
    link(Some(1), 3, 192_000.0, 909.09);
    let mass = Mat::from_fn(5, 5, |i, j| if i == j { m[i] } else { 0.0 });
    uam_comfort::dynamics::SecondOrderSystem {
        mass: mass.clone(),
        damping: c,
        stiffness: k,
        coords: vec![],
        mass_by_part: vec![("all".into(), uam_comfort::dynamics::PartMass::full(mass))],
        nodes: vec![],
        base: None,
    }
}

#[test]
fn built_in_and_table3_occupants_equal_the_hand_assembled_wan_schimmels_model() {
    // Fact: the built-in Wan-Schimmels occupant and the editable four-mass occupant with
    // `FourMassSpec::table3()` both have the undamped frequencies and the damped poles of the
    // hand-assembled M, C, K above (an independent formulation of Table 3), to 1e-9 relative
    // (eigensolver round-off on 5-10 states). Replace topology: no massless node, so the hand
    // model is exact with damping too.
    use uam_comfort::dynamics::modes::damped_poles;
    let hand = hand_ws_replace_system();
    let want_f = undamped_frequencies_hz(hand.stiffness.as_ref(), hand.mass.as_ref()).unwrap();
    let want_p = damped_poles(&hand).unwrap();
    for occ in [
        OccupantSpec::WanSchimmels,
        OccupantSpec::FourMass(FourMassSpec::table3()),
    ] {
        let spec = seat_rig(CushionTopology::Replace, occ.clone());
        let f = freqs(&spec);
        assert_eq!(f.len(), 5, "{occ:?}");
        for i in 0..5 {
            assert!(
                (f[i] - want_f[i]).abs() < 1e-9 * want_f[i],
                "{occ:?} mode {i}"
            );
        }
        let sys = assemble(&spec).unwrap().system;
        let p = damped_poles(&sys).unwrap();
        assert_eq!(p.len(), want_p.len(), "{occ:?}");
        for (a, b) in p.iter().zip(&want_p) {
            let (a, b) = (a.eigenvalue, b.eigenvalue);
            assert!((a - b).norm() < 1e-9 * b.norm(), "{occ:?}: pole {a} vs {b}");
        }
    }
}

#[test]
fn damped_seat_modes_per_topology() {
    // Facts: (a) the lowest pole of the test-only first-order form above (its own elimination of
    // the massless pad) equals the pole the modal analysis pairs with the lowest mode (library
    // state space, eigenvector pairing): Im λ/2π and |λ|/2π to 1e-9 relative (two eigensolves
    // of ~20 states); (b) regression pin: the figures `src/dynamics/occupant.rs` quotes as
    // measured (|λ|/2π 2.12 / 2.36 / 2.54 Hz, Im λ/2π 2.085 / 2.326 / 2.458 Hz), to their
    // printed rounding.
    use uam_comfort::dynamics::modes::{ModeOptions, modal_analysis};
    let quoted = [(2.085, 2.12), (2.326, 2.36), (2.458, 2.54)];
    for (top, (im_q, abs_q)) in [
        CushionTopology::Series,
        CushionTopology::Replace,
        CushionTopology::Parallel,
    ]
    .into_iter()
    .zip(quoted)
    {
        let spec = seat_rig(top, OccupantSpec::WanSchimmels);
        let p = damped_poles(&spec);
        eprintln!(
            "{top:?}: damped (f_d, |λ|/2π) Hz {:.4?}",
            &p[..p.len().min(3)]
        );
        let sys = assemble(&spec).unwrap().system;
        let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
        let first = ma.modes.iter().find(|m| !m.rigid_body).unwrap();
        let (f_d, f_abs) = (
            first.damped_frequency_hz.unwrap(),
            first.pole_natural_frequency_hz.unwrap(),
        );
        assert!(
            (f_d - p[0].0).abs() < 1e-9 * f_d,
            "{top:?}: {f_d} vs {}",
            p[0].0
        );
        assert!(
            (f_abs - p[0].1).abs() < 1e-9 * f_abs,
            "{top:?}: {f_abs} vs {}",
            p[0].1
        );
        assert!(
            (f_d - im_q).abs() <= 5e-4,
            "{top:?}: Im λ/2π {f_d} vs quoted {im_q}"
        );
        assert!(
            (f_abs - abs_q).abs() <= 5e-3,
            "{top:?}: |λ|/2π {f_abs} vs quoted {abs_q}"
        );
    }
}

fn modal_alone(free: bool) -> ModalSpec {
    let mut m = airframe();
    m.free = free;
    m
}

fn single(name: &str, model: ComponentSpec) -> ComponentEntry {
    ComponentEntry {
        name: name.into(),
        model,
    }
}

#[test]
fn modal_component_has_six_rigid_modes_and_its_elastic_frequencies_exactly() {
    // Fact: the modal coordinates are uncoupled from the rigid ones by construction: 0 ×6, 8, 14 Hz
    // (eigensolver round-off, 1e-9 relative).
    let spec = VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![single("airframe", ComponentSpec::Modal(modal_alone(true)))],
        connections: vec![],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    };
    let f = freqs(&spec);
    assert_eq!(f.len(), 8);
    assert!(f[..6].iter().all(|&x| x < 1e-6), "{f:?}");
    assert!(
        (f[6] - 8.0).abs() < 1e-9 * 8.0 && (f[7] - 14.0).abs() < 1e-9 * 14.0,
        "{f:?}"
    );
}

#[test]
fn point_mass_on_a_modal_node_shifts_the_frequency_as_rayleigh_says() {
    // Fact: one mass-normalised mode with translation φ_t at the node, point mass m rigidly there:
    // ω'² = ω² / (1 + m |φ_t|²) exactly (constrained model, single mode); 1e-10 relative.
    let mut af = modal_alone(false);
    af.modes.truncate(1);
    let phi_t = [0.0f64, 0.0, 0.02];
    let m = 40.0;
    let lumped = LumpedSpec {
        nodes: vec![LumpedNodeSpec {
            name: "ballast".into(),
            position_m: [-2.8, 0.8, 1.5],
            dofs: DofSet::Translations,
            mass_kg: m,
            inertia_kg_m2: [[0.0; 3]; 3],
            carrier: None,
            part: None,
        }],
        elements: vec![],
    };
    let spec = VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![
            single("airframe", ComponentSpec::Modal(af)),
            single("ballast", ComponentSpec::Lumped(lumped)),
        ],
        connections: vec![ConnectionSpec::Rigid {
            master: "airframe/wing_root".into(),
            slave: "ballast/ballast".into(),
        }],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    };
    let f = freqs(&spec);
    let phi2: f64 = phi_t.iter().map(|x| x * x).sum();
    let expected = 8.0 / (1.0 + m * phi2).sqrt();
    assert_eq!(f.len(), 1);
    assert!(
        (f[0] - expected).abs() < 1e-10 * expected,
        "{} vs {expected}",
        f[0]
    );
}

#[test]
fn mode_shapes_read_from_csv() {
    // Fact: the CSV rows land in the named node and mode (text → numbers, exact).
    let mut af = modal_alone(true);
    let csv = "node,mode,ux,uy,uz,rx,ry,rz\nwing_root,2,0.1,0.2,0.3,0.4,0.5,0.6\n# comment\n";
    uam_comfort::dynamics::modal::read_mode_shapes_csv(&mut af, csv).unwrap();
    assert_eq!(
        af.modes[1].shape["wing_root"],
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    );
    assert!(
        uam_comfort::dynamics::modal::read_mode_shapes_csv(&mut af, "wing_root,3,0,0,0,0,0,0")
            .is_err()
    );
}

#[test]
fn spring_connection_keeps_six_rigid_modes_and_its_stiffness() {
    // Fact: a 6-DOF spring on b relative to a's rigid extension (here with a 0.2 m / 0.1 m offset)
    // strains nothing in rigid motion: still exactly six zero modes.
    let mut spec = vehicle(SeatSpec::paper_default([-1.0, 0.33, 0.4]));
    spec.connections[0] = ConnectionSpec::Spring {
        a: "airframe/wing_root".into(),
        b: "wing_left/root".into(),
        stiffness: [1e8, 1e8, 1e8, 1e8, 1e8, 1e8],
        damping: [1e3; 6],
    };
    let a = assemble(&spec).unwrap();
    assert_eq!(zero_frequency_modes(&a.system, 1e-3).unwrap(), 6);
}

#[test]
fn damping_is_assembled_full_and_non_proportional() {
    // Fact: discrete seat dampers + Rayleigh wing + modal airframe are not proportional: the
    // undamped modes do not diagonalise C, and the assembly keeps those off-diagonal terms.
    let mut seat = SeatSpec::paper_default([-1.0, 0.33, 0.4]);
    seat.cushion_topology = CushionTopology::Replace; // no massless coordinate: M is SPD
    let a = assemble(&vehicle(seat)).unwrap();
    let s = &a.system;
    let (_, phi) = sym_generalized_eig(s.stiffness.as_ref(), s.mass.as_ref()).unwrap();
    let cm = phi.transpose() * &s.damping * &phi;
    let n = cm.nrows();
    let mut off = 0.0f64;
    let mut diag = 0.0f64;
    for i in 6..n {
        diag = diag.max(cm[(i, i)].abs());
        for j in 6..n {
            if i != j {
                off = off.max(cm[(i, j)].abs());
            }
        }
    }
    eprintln!(
        "modal damping matrix: max |off-diagonal| / max |diagonal| = {:.3e}",
        off / diag
    );
    assert!(off > 1e-3 * diag);
}

/// Elastic modes of the free paper vehicle are mass-orthogonal to its six rigid-body motions
/// (`Φ_rᵀ K = 0` ⇒ `Φ_rᵀ M φ_k = 0`, Géradin & Rixen §2.6): the full check in the assembled mass
/// metric finds all six motions representable and the largest coupling below 1e-9 (round-off of
/// a ~100-DOF eigensolve); an elastic mode contaminated with 1e-2 of a rigid heave is refused
/// naming the mode (the check can fail).
#[test]
fn elastic_modes_are_mass_orthogonal_to_the_rigid_body_motions() {
    use uam_comfort::dynamics::diagnostics::{exact_rigid_basis, rigid_orthogonality};
    use uam_comfort::dynamics::modes::{ModeOptions, undamped_modes};
    let path = format!(
        "{}/assets/scenarios/paper-uam.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let spec =
        uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path).unwrap())
            .unwrap();
    let sys = assemble(&spec).unwrap().system;
    let opts = ModeOptions {
        expected_rigid_body_modes: Some(6),
        ..ModeOptions::default()
    };
    let (mut modes, zero, _) = undamped_modes(&sys, &opts).unwrap();
    assert_eq!(zero, 6);
    let basis = exact_rigid_basis(&sys);
    assert_eq!(basis.len(), 6, "all six rigid motions representable");
    let lam_max = modes
        .iter()
        .map(|m| m.eigenvalue_rad2_s2)
        .fold(0.0, f64::max);
    let (worst_mode, worst) = rigid_orthogonality(&sys, &modes, lam_max, f64::INFINITY)
        .unwrap()
        .unwrap();
    eprintln!("largest |Φ_rᵀ M φ| {worst:.2e} (mode {})", worst_mode + 1);
    assert!(worst < 1e-9, "{worst}");
    let k = modes.iter().position(|m| !m.rigid_body).unwrap();
    for (x, b) in modes[k].shape.iter_mut().zip(&basis[2]) {
        *x += 1e-2 * b;
    }
    let e = rigid_orthogonality(&sys, &modes, lam_max, 45.0).unwrap_err();
    assert!(e.reason.contains(&format!("mode {}", k + 1)), "{e}");
    assert!(e.reason.contains("not mass-orthogonal"), "{e}");
}

/// A free modal component seen at one node (6 rows) with 12 elastic modes (18 coordinates): the
/// node recovery cannot determine the coordinates, so a rigid-body fit must pick the one
/// strain-free solution, the six rigid coordinates with every modal amplitude 0 (the
/// component's rigid motion, exactly). The minimum-norm fit this replaces moved the unit
/// translations into the modal coordinates wherever the shapes at the node allowed it.
#[test]
fn rigid_body_coordinates_of_an_underdetermined_modal_component_are_strain_free() {
    let modes: Vec<String> = (0..12)
        .map(|k| {
            let shape: Vec<String> = (0..6)
                .map(|d| format!("{}", 0.3 * (((k * 7 + d * 3) % 11) as f64 - 5.0) / 5.0))
                .collect();
            format!(
                r#"{{"freq_hz": {}, "modal_mass_kg": 1.0, "damping_ratio": 0.02, "shape": {{"a": [{}]}}}}"#,
                5.0 * (k + 1) as f64,
                shape.join(", ")
            )
        })
        .collect();
    let json = format!(
        r#"{{"version": 2, "title": "modal", "components": [{{"name": "af", "kind": "modal",
        "free": true, "mass_kg": 1000.0, "cg_m": [0.5, 0.0, 0.2],
        "inertia_kg_m2": [[100.0, 0.0, 0.0], [0.0, 200.0, 0.0], [0.0, 0.0, 300.0]],
        "nodes": [{{"name": "a", "position_m": [1.0, 0.5, 0.3]}}], "modes": [{}]}}],
        "connections": []}}"#,
        modes.join(", ")
    );
    let spec = uam_comfort::model::validate::parse_scenario(&json).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let n = sys.mass.nrows();
    assert_eq!(n, 18);
    let r = rigid_body_coordinates(&sys, [0.0; 3]).unwrap();
    let k_max = (0..n).map(|i| sys.stiffness[(i, i)]).fold(0.0f64, f64::max);
    for c in 0..6 {
        let col: Vec<f64> = (0..n).map(|i| r[(i, c)]).collect();
        let strain: f64 = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| col[i] * sys.stiffness[(i, j)] * col[j])
                    .sum::<f64>()
            })
            .sum();
        assert!(
            strain.abs() <= 1e-12 * k_max,
            "motion {c}: strain energy {strain:e}"
        );
        // the node moves by the rigid field
        let nd = &sys.nodes[0];
        let g = rigid_transform(nd.position_m, [0.0; 3]);
        for (k, gk) in g.iter().enumerate() {
            let got: f64 = (0..n).map(|j| nd.from_coords[(k, j)] * col[j]).sum();
            assert!(
                (got - gk[c]).abs() < 1e-12,
                "motion {c}, dof {k}: {got} vs {}",
                gk[c]
            );
        }
    }
}
