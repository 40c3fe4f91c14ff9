//! Imported FE matrices (tests/fixtures/matrices, written by pyNastran 1.4.1 and scipy from a
//! numpy beam model; see gen.py there): the readers agree with each other and with our own beam
//! element, the sparse solvers with scipy, and a component built from them assembles into a
//! scenario with the coupled modes of the dense Craig-Bampton path.

#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use uam_comfort::dynamics::beam::build_beam;
use uam_comfort::dynamics::craig_bampton::{ModeSelection, craig_bampton};
use uam_comfort::dynamics::lanczos::{LanczosOptions, lowest_modes};
use uam_comfort::dynamics::linalg::sym_generalized_eig;
use uam_comfort::dynamics::sparse::SparseMatrix;
use uam_comfort::import::matrix_component::{MatrixComponentRequest, matrix_component};
use uam_comfort::import::matrix_files::{
    GridDof, read_dof_map, read_grid_positions, read_matrix_market, read_op4,
};
use uam_comfort::model::components::{
    BeamSpec, DofSet, LumpedNodeSpec, LumpedSpec, ModalNodeSpec, SeatSpec, SectionSpec,
    StationSpec, SuperelementSpec,
};
use uam_comfort::model::{ComponentEntry, ComponentSpec, ConnectionSpec, VehicleSpec};

const DIR: &str = "tests/fixtures/matrices";

fn text(name: &str) -> String {
    std::fs::read_to_string(format!("{DIR}/{name}")).unwrap()
}

fn op4(name: &str) -> SparseMatrix {
    let mut m = read_op4(name, &text(name)).unwrap();
    assert_eq!(m.len(), 1);
    m.remove(0).matrix
}

fn max_rel_diff(a: &SparseMatrix, b: &SparseMatrix) -> f64 {
    let (da, db) = (a.to_dense(), b.to_dense());
    let scale = b.max_abs();
    let mut worst = 0.0f64;
    for i in 0..da.nrows() {
        for j in 0..da.ncols() {
            worst = worst.max((da[(i, j)] - db[(i, j)]).abs() / scale);
        }
    }
    worst
}

#[test]
fn op4_dense_op4_sparse_and_matrix_market_hold_the_same_matrices() {
    // Three files of the same K written by two programs (pyNastran OP4 dense and sparse
    // columns, scipy mmwrite symmetric): all 17 significant digits, so equal to 1e-15.
    let kd = op4("beam_k_dense.op4");
    let ks = op4("beam_k_sparse.op4");
    let km = read_matrix_market("beam_k.mtx", &text("beam_k.mtx")).unwrap();
    assert!(km.declared_symmetric);
    assert_eq!((kd.nrows(), kd.ncols()), (66, 66));
    assert!(max_rel_diff(&kd, &km.matrix) < 1e-15);
    assert!(max_rel_diff(&ks, &km.matrix) < 1e-15);
    let ms = op4("beam_m_sparse.op4");
    let mm = read_matrix_market("beam_m.mtx", &text("beam_m.mtx")).unwrap();
    assert!(max_rel_diff(&ms, &mm.matrix) < 1e-15);
    let dofs = read_dof_map("beam_dofs.csv", &text("beam_dofs.csv")).unwrap();
    assert_eq!(dofs.len(), 66);
    assert_eq!(
        dofs[65],
        GridDof {
            grid: 111,
            component: 6
        }
    );
}

fn section() -> SectionSpec {
    SectionSpec {
        ea_n: 2.0e8,
        ei_flap_n_m2: 1.0e5,
        ei_chord_n_m2: 3.0e5,
        gj_n_m2: 8.0e4,
        mass_per_length_kg_m: 10.0,
        polar_inertia_per_length_kg_m: 0.2,
    }
}

#[test]
fn imported_matrices_equal_our_beam_element() {
    // Independent implementations of one model: gen.py's numpy Przemieniecki element
    // (transformed by its own rotation matrix) vs dynamics::beam. 1e-12 of the largest entry:
    // both are exact formulas evaluated in double precision.
    let k = op4("beam_k_sparse.op4");
    let m = op4("beam_m_sparse.op4");
    let spec = BeamSpec {
        stations: vec![
            StationSpec {
                name: "root".into(),
                position_m: [0.0; 3],
            },
            StationSpec {
                name: "tip".into(),
                position_m: [0.0, 2.0, 0.0],
            },
        ],
        sections: vec![section()],
        elements_per_segment: 10,
        flap_direction: [0.0, 0.0, 1.0],
        point_masses: vec![],
        clamps: vec![],
        damping: Default::default(),
        reduction: Default::default(),
    };
    let fe = build_beam(&spec).unwrap();
    // grid index from the node's position along y (0.2 m apart)
    let mut row = vec![usize::MAX; 66];
    for node in &fe.nodes {
        let g = (node.position_m[1] / 0.2).round() as usize;
        for c in 0..6 {
            row[6 * g + c] = node.dofs[c].unwrap();
        }
    }
    for (ours, theirs, what) in [(&fe.stiffness, &k, "K"), (&fe.mass, &m, "M")] {
        let t = theirs.to_dense();
        let scale = theirs.max_abs();
        for i in 0..66 {
            for j in 0..66 {
                let d = (ours[(row[i], row[j])] - t[(i, j)]).abs() / scale;
                assert!(
                    d < 1e-12,
                    "{what}[{i},{j}]: {} vs {}",
                    ours[(row[i], row[j])],
                    t[(i, j)]
                );
            }
        }
    }
}

#[test]
fn lanczos_on_the_imported_free_free_beam_matches_scipy() {
    // scipy.linalg.eigh (dense LAPACK) on the same K, M: the elastic eigenvalues 7..20 to 1e-10
    // (relative; the rigid ones are round-off, |λ| < 1e-5 there). The shift makes K − σM
    // positive definite for the free-free beam.
    let k = op4("beam_k_sparse.op4");
    let m = op4("beam_m_sparse.op4");
    let reference: Vec<f64> = text("beam_free_free_lambda.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.trim().parse().unwrap())
        .collect();
    let opts = LanczosOptions {
        n_modes: Some(20),
        shift: -1.0e3,
        ..Default::default()
    };
    let r = lowest_modes(&k, &m, &opts).unwrap();
    for i in 0..6 {
        assert!(r.values[i].abs() < 1e-5, "rigid λ{i} = {}", r.values[i]);
    }
    for i in 6..20 {
        let e = (r.values[i] - reference[i]) / reference[i];
        assert!(
            e.abs() < 1e-10,
            "λ{i}: {} vs scipy {}",
            r.values[i],
            reference[i]
        );
    }
}

fn imported_beam(modes: usize) -> uam_comfort::import::matrix_component::MatrixComponent {
    let k = op4("beam_k_sparse.op4");
    let m = read_matrix_market("beam_m.mtx", &text("beam_m.mtx"))
        .unwrap()
        .matrix;
    let dofs = read_dof_map("beam_dofs.csv", &text("beam_dofs.csv")).unwrap();
    let pos = read_grid_positions("beam_grids.csv", &text("beam_grids.csv")).unwrap();
    let boundary = vec![("root".to_string(), 101u64), ("tip".to_string(), 111u64)];
    matrix_component(&MatrixComponentRequest {
        name: "beam",
        stiffness: &k,
        mass: &m,
        dofs: &dofs,
        boundary: &boundary,
        positions_m: &pos,
        modes,
    })
    .unwrap()
}

#[test]
fn imported_component_keeps_the_mass_properties() {
    // Fact: a consistent mass matrix carries the beam's mass m' L = 20 kg at its mid-point, and
    // the constraint modes of a boundary that restrains rigid motion reproduce it exactly
    // (round-off, 1e-12).
    let c = imported_beam(8);
    assert!(c.free);
    let ComponentSpec::Superelement(se) = &c.entry.model else {
        panic!("expected a superelement component")
    };
    let (mass_kg, cg_m, inertia_kg_m2) = c.mass_properties;
    assert!((mass_kg - 20.0).abs() < 1e-12 * 20.0, "mass {mass_kg}");
    assert!((cg_m[1] - 1.0).abs() < 1e-12 && cg_m[0].abs() < 1e-12);
    // roll inertia about the CG (axis x): m L²/12 = 6.667 kg m² plus nothing else (ρJ is about y)
    assert!((inertia_kg_m2[0][0] - 20.0 * 4.0 / 12.0).abs() < 1e-9);
    assert!((inertia_kg_m2[1][1] - 0.2 * 2.0).abs() < 1e-9);
    // 12 boundary DOFs + 8 fixed-interface modes, the nodes at their grids
    assert_eq!(se.stiffness.len(), 20);
    assert_eq!(se.nodes[1].position_m, [0.0, 2.0, 0.0]);
}

/// The 5 kg mass (0.1 kg m² rotary inertia) on a diagonal 6-DOF spring from the beam's tip.
const MASS_KG: f64 = 5.0;
const MASS_INERTIA: f64 = 0.1;
const SPRING: [f64; 6] = [1.0e5, 1.0e5, 1.0e5, 1.0e3, 1.0e3, 1.0e3];

/// A scenario of `beam` (a component entry with node `tip`) and the mass on its spring.
fn beam_with_mass(beam: &ComponentEntry) -> VehicleSpec {
    let i = MASS_INERTIA;
    let lumped = LumpedSpec {
        nodes: vec![LumpedNodeSpec {
            name: "m".into(),
            position_m: [0.0, 2.0, 0.0],
            dofs: DofSet::All,
            mass_kg: MASS_KG,
            inertia_kg_m2: [[i, 0.0, 0.0], [0.0, i, 0.0], [0.0, 0.0, i]],
            carrier: None,
            part: None,
        }],
        elements: vec![],
    };
    VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![
            beam.clone(),
            ComponentEntry {
                name: "mass".into(),
                model: ComponentSpec::Lumped(lumped),
            },
        ],
        connections: vec![ConnectionSpec::Spring {
            a: "beam/tip".into(),
            b: "mass/m".into(),
            stiffness: SPRING,
            damping: [0.0; 6],
        }],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    }
}

/// Undamped eigenvalues of the scenario through the validator and the assembler.
fn scenario_eigenvalues(spec: &VehicleSpec) -> Vec<f64> {
    let json = serde_json::to_string(spec).unwrap();
    let (_, asm, _) = uam_comfort::dynamics::diagnostics::load_and_assemble(&json).unwrap();
    let sys = &asm.system;
    sym_generalized_eig(sys.stiffness.as_ref(), sys.mass.as_ref())
        .unwrap()
        .0
}

/// Eigenvalues of `(k, m)` with the mass on its spring coupled by hand to the six coordinates
/// from `tip` (the tip grid's T1..R3; the spring is along the vehicle axes, the mass at the
/// tip, so no rigid offset enters).
fn hand_coupled(k: &faer::Mat<f64>, m: &faer::Mat<f64>, tip: usize) -> Vec<f64> {
    let nr = m.nrows();
    let n = nr + 6;
    let mut kk = faer::Mat::<f64>::zeros(n, n);
    let mut mm = faer::Mat::<f64>::zeros(n, n);
    for i in 0..nr {
        for j in 0..nr {
            kk[(i, j)] = k[(i, j)];
            mm[(i, j)] = m[(i, j)];
        }
    }
    for a in 0..6 {
        let (t, q) = (tip + a, nr + a);
        kk[(t, t)] += SPRING[a];
        kk[(q, q)] += SPRING[a];
        kk[(t, q)] -= SPRING[a];
        kk[(q, t)] -= SPRING[a];
        mm[(q, q)] += if a < 3 { MASS_KG } else { MASS_INERTIA };
    }
    sym_generalized_eig(kk.as_ref(), mm.as_ref()).unwrap().0
}

/// Largest relative difference of two ascending spectra, entry by entry; zero eigenvalues
/// (rigid-body, |λ| below 1e-6 of the largest) relative to the largest.
fn spectra_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let reference = if y.abs() < 1e-6 * scale {
                scale
            } else {
                y.abs()
            };
            (x - y).abs() / reference
        })
        .fold(0.0, f64::max)
}

#[test]
fn imported_component_in_a_scenario_gives_the_dense_coupled_modes() {
    // Second method: the dense Craig-Bampton of the same matrices (the beam clamped at grid
    // 101, i.e. K and M with its rows removed, as after NASTRAN SPCs) with the same boundary
    // (grid 111) and 8 modes, coupled by hand to the mass on its spring; the scenario path
    // (sparse reduction → superelement → validation → assembly) must give the same
    // frequencies to 1e-8 (one reduced model both ways; the dense and Lanczos fixed-interface
    // modes agree to ~1e-12).
    let free: Vec<usize> = (6..66).collect();
    let k = op4("beam_k_sparse.op4").submatrix(&free, &free);
    let m = op4("beam_m_sparse.op4").submatrix(&free, &free);
    let dofs = read_dof_map("beam_dofs.csv", &text("beam_dofs.csv")).unwrap()[6..].to_vec();
    let pos = read_grid_positions("beam_grids.csv", &text("beam_grids.csv")).unwrap();
    let boundary = vec![("tip".to_string(), 111u64)];
    let c = matrix_component(&MatrixComponentRequest {
        name: "beam",
        stiffness: &k,
        mass: &m,
        dofs: &dofs,
        boundary: &boundary,
        positions_m: &pos,
        modes: 8,
    })
    .unwrap();
    assert!(!c.free);
    let ls = scenario_eigenvalues(&beam_with_mass(&c.entry));
    let (kd, md) = (k.to_dense(), m.to_dense());
    let bd: Vec<usize> = (54..60).collect();
    let sel = ModeSelection {
        max_modes: Some(8),
        cutoff_hz: None,
    };
    let r = craig_bampton("beam", md.as_ref(), kd.as_ref(), &bd, &sel).unwrap();
    let ld = hand_coupled(&r.stiffness, &r.mass, 0);
    let e = spectra_difference(&ls, &ld);
    assert!(e < 1e-8, "constrained: {e:.1e}\n{ls:?}\n{ld:?}");
}

#[test]
fn free_free_component_in_a_scenario_gives_the_dense_coupled_modes() {
    // The free-free beam (boundary grids 101 and 111, 8 fixed-interface modes), whose
    // fixed-interface modes with net momentum move the boundary only rigidly: as a
    // superelement it validates and assembles exactly. Second method: the dense
    // Craig-Bampton of the same matrices coupled by hand, every coupled eigenvalue to 1e-8
    // (the six rigid-body ones relative to the largest). Third, the unreduced model: the
    // full 66-DOF matrices with the mass coupled by hand (a dense solve); with 30 of the 54
    // fixed-interface modes the lowest six elastic coupled modes agree to the Craig-Bampton
    // truncation error (measured 1.1e-6 worst, asserted 3e-6), and every reduced eigenvalue
    // lies above its unreduced one (Rayleigh-Ritz: a reduction only stiffens).
    let c = imported_beam(8);
    assert!(c.free);
    let ls = scenario_eigenvalues(&beam_with_mass(&c.entry));
    let k = op4("beam_k_sparse.op4").to_dense();
    let m = op4("beam_m_sparse.op4").to_dense();
    let mut bd: Vec<usize> = (0..6).collect();
    bd.extend(60..66);
    let sel = ModeSelection {
        max_modes: Some(8),
        cutoff_hz: None,
    };
    let r = craig_bampton("beam", m.as_ref(), k.as_ref(), &bd, &sel).unwrap();
    let ld = hand_coupled(&r.stiffness, &r.mass, 6);
    let e = spectra_difference(&ls, &ld);
    assert!(e < 1e-8, "free-free, dense CB: {e:.1e}\n{ls:?}\n{ld:?}");
    // against the unreduced model
    let full = hand_coupled(&k, &m, 60);
    let c30 = imported_beam(30);
    let l30 = scenario_eigenvalues(&beam_with_mass(&c30.entry));
    let mut worst = 0.0f64;
    for i in 6..12 {
        let d = (l30[i] - full[i]) / full[i];
        assert!(
            d > -1e-9,
            "mode {i}: reduced {} below unreduced {}",
            l30[i],
            full[i]
        );
        worst = worst.max(d);
    }
    assert!(worst < 3e-6, "30 modes vs unreduced: {worst:.1e}");
    eprintln!("free-free, 30 modes vs the unreduced model, modes 7-12: {worst:.2e}");
}

/// The beam as a superelement of its full matrices: every grid a node, no generalized
/// coordinates (the unreduced model, assembled directly).
fn unreduced_beam() -> ComponentEntry {
    let k = op4("beam_k_sparse.op4").to_dense();
    let m = op4("beam_m_sparse.op4").to_dense();
    let pos = read_grid_positions("beam_grids.csv", &text("beam_grids.csv")).unwrap();
    let rows = |a: &faer::Mat<f64>| -> Vec<Vec<f64>> {
        (0..66)
            .map(|i| (0..66).map(|j| a[(i, j)]).collect())
            .collect()
    };
    let nodes = pos
        .iter()
        .map(|(g, p)| ModalNodeSpec {
            name: if *g == 111 {
                "tip".into()
            } else {
                format!("g{g}")
            },
            position_m: *p,
        })
        .collect();
    ComponentEntry {
        name: "beam".into(),
        model: ComponentSpec::Superelement(SuperelementSpec {
            nodes,
            stiffness: rows(&k),
            mass: rows(&m),
            damping: Default::default(),
        }),
    }
}

#[test]
fn free_free_component_with_a_seat_gives_the_unreduced_coupled_modes() {
    // The paper's seat with its Wan-Schimmels occupant rigidly on the tip of the free-free
    // beam: the imported superelement (2 boundary grids, 30 fixed-interface modes) against
    // the unreduced beam assembled directly (its full 66 × 66 matrices, every grid a node).
    // Craig-Bampton is a Rayleigh-Ritz reduction of the coupled model: the seat modes and the
    // lowest beam modes agree to the truncation error (measured 4.8e-7 for the lowest 6
    // elastic eigenvalues, asserted 1e-6) and never fall below the unreduced ones.
    let scenario = |beam: &ComponentEntry| VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![
            beam.clone(),
            ComponentEntry {
                name: "seat".into(),
                model: ComponentSpec::Seat(SeatSpec::paper_default([0.0, 2.0, 0.0])),
            },
        ],
        connections: vec![ConnectionSpec::Rigid {
            master: "beam/tip".into(),
            slave: "seat/floor".into(),
        }],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    };
    // the seat's massless nodes are condensed exactly: frequencies, squared for eigenvalues
    let eig = |spec: &VehicleSpec| -> Vec<f64> {
        let json = serde_json::to_string(spec).unwrap();
        let (_, asm, _) = uam_comfort::dynamics::diagnostics::load_and_assemble(&json).unwrap();
        let sys = &asm.system;
        uam_comfort::dynamics::linalg::undamped_frequencies_hz(
            sys.stiffness.as_ref(),
            sys.mass.as_ref(),
        )
        .unwrap()
        .iter()
        .map(|f| f * f)
        .collect()
    };
    let reduced = eig(&scenario(&imported_beam(30).entry));
    let full = eig(&scenario(&unreduced_beam()));
    let mut worst = 0.0f64;
    for i in 6..12 {
        let d = (reduced[i] - full[i]) / full[i];
        assert!(
            d > -1e-9,
            "mode {i}: reduced {} below unreduced {}",
            reduced[i],
            full[i]
        );
        worst = worst.max(d);
    }
    eprintln!("seat on the free-free beam, 30 modes vs unreduced, elastic 1-6: {worst:.2e}");
    assert!(worst < 1e-6, "{worst:.1e}");
}

/// The user's path: `import matrices … --json` (scipy MatrixMarket files of the free-free
/// beam), the entry pasted into the paper scenario as its airframe (the boundary grids named
/// as the paper's attachment nodes), then `uam-comfort report` on it.
#[test]
fn import_matrices_entry_goes_into_the_paper_scenario_and_reports() {
    let f = |n: &str| format!("{}/{DIR}/{n}", env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
        .args([
            "import",
            "matrices",
            "--k",
            &f("beam_k.mtx"),
            "--m",
            &f("beam_m.mtx"),
        ])
        .args([
            "--dofs",
            &f("beam_dofs.csv"),
            "--grids",
            &f("beam_grids.csv"),
        ])
        .args([
            "--boundary",
            "wing_attach_left=101",
            "--boundary",
            "wing_attach_right=111",
        ])
        .args([
            "--boundary",
            "pilot_floor=106",
            "--modes",
            "12",
            "--name",
            "airframe",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let entry: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(entry["kind"], "superelement");
    let paper = std::fs::read_to_string(format!(
        "{}/assets/scenarios/paper-uam.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let mut scenario: serde_json::Value = serde_json::from_str(&paper).unwrap();
    let comps = scenario["components"].as_array_mut().unwrap();
    *comps.iter_mut().find(|c| c["name"] == "airframe").unwrap() = entry;
    let dir = std::env::temp_dir().join(format!("uam-import-matrices-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("paper-with-matrices.json");
    std::fs::write(&path, serde_json::to_string(&scenario).unwrap()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
        .args(["report", path.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        r["conditions"].as_array().is_some_and(|c| !c.is_empty()),
        "{r}"
    );
}
