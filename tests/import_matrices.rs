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
    BeamSpec, DofSet, LumpedNodeSpec, LumpedSpec, SectionSpec, StationSpec,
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
    let ComponentSpec::Modal(ms) = &c.entry.model else {
        panic!("expected a modal component")
    };
    assert!(
        (ms.mass_kg - 20.0).abs() < 1e-12 * 20.0,
        "mass {}",
        ms.mass_kg
    );
    assert!((ms.cg_m[1] - 1.0).abs() < 1e-12 && ms.cg_m[0].abs() < 1e-12);
    // roll inertia about the CG (axis x): m L²/12 = 6.667 kg m² plus nothing else (ρJ is about y)
    assert!((ms.inertia_kg_m2[0][0] - 20.0 * 4.0 / 12.0).abs() < 1e-9);
    assert!((ms.inertia_kg_m2[1][1] - 0.2 * 2.0).abs() < 1e-9);
    // 12 boundary DOFs + 8 modes − 6 rigid = 14 elastic modes, less those that do not move
    // the boundary
    assert_eq!(ms.modes.len() + c.decoupled_modes, 14);
}

#[test]
fn imported_component_in_a_scenario_gives_the_dense_coupled_modes() {
    // Second method: the dense Craig-Bampton of the same matrices (the beam clamped at grid
    // 101, i.e. K and M with its rows removed, as after NASTRAN SPCs) with the same boundary
    // (grid 111) and 8 modes, coupled by hand to a 5 kg mass on a 6-DOF spring at the tip; the
    // scenario path (sparse reduction → modal component → assembly) must give the same
    // frequencies to 1e-8 (both are exact changes of coordinates of one reduced model; the
    // dense and Lanczos fixed-interface modes agree to ~1e-12).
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
    let (mass_kg, inertia, ks) = (5.0, 0.1, [1.0e5, 1.0e5, 1.0e5, 1.0e3, 1.0e3, 1.0e3]);
    let lumped = LumpedSpec {
        nodes: vec![LumpedNodeSpec {
            name: "m".into(),
            position_m: [0.0, 2.0, 0.0],
            dofs: DofSet::All,
            mass_kg,
            inertia_kg_m2: [
                [inertia, 0.0, 0.0],
                [0.0, inertia, 0.0],
                [0.0, 0.0, inertia],
            ],
            carrier: None,
            part: None,
        }],
        elements: vec![],
    };
    let spec = VehicleSpec {
        version: uam_comfort::model::SCENARIO_VERSION,
        title: String::new(),
        components: vec![
            c.entry.clone(),
            ComponentEntry {
                name: "mass".into(),
                model: ComponentSpec::Lumped(lumped),
            },
        ],
        connections: vec![ConnectionSpec::Spring {
            a: "beam/tip".into(),
            b: "mass/m".into(),
            stiffness: ks,
            damping: [0.0; 6],
        }],
        bases: vec![],
        inputs: vec![],
        outputs: vec![],
        operation: None,
        migrated_from: None,
    };
    let json = serde_json::to_string(&spec).unwrap();
    let (_, asm, _) = uam_comfort::dynamics::diagnostics::load_and_assemble(&json).unwrap();
    let sys = &asm.system;
    let (ls, _) = sym_generalized_eig(sys.stiffness.as_ref(), sys.mass.as_ref()).unwrap();
    // dense path
    let (kd, md) = (k.to_dense(), m.to_dense());
    let bd: Vec<usize> = (54..60).collect();
    let sel = ModeSelection {
        max_modes: Some(8),
        cutoff_hz: None,
    };
    let r = craig_bampton("beam", md.as_ref(), kd.as_ref(), &bd, &sel).unwrap();
    let nr = r.mass.nrows();
    let n = nr + 6;
    let mut kk = faer::Mat::<f64>::zeros(n, n);
    let mut mm = faer::Mat::<f64>::zeros(n, n);
    for i in 0..nr {
        for j in 0..nr {
            kk[(i, j)] = r.stiffness[(i, j)];
            mm[(i, j)] = r.mass[(i, j)];
        }
    }
    for a in 0..6 {
        let (t, q) = (a, nr + a); // tip DOF a in x_b, the mass's DOF a
        kk[(t, t)] += ks[a];
        kk[(q, q)] += ks[a];
        kk[(t, q)] -= ks[a];
        kk[(q, t)] -= ks[a];
        mm[(q, q)] += if a < 3 { mass_kg } else { inertia };
    }
    let (ld, _) = sym_generalized_eig(kk.as_ref(), mm.as_ref()).unwrap();
    // modes that do not move the boundary are left out of the component (decoupled; also
    // eigenvalues of the dense model): every scenario eigenvalue is a dense one
    assert_eq!(ls.len() + c.decoupled_modes, ld.len());
    for (i, l) in ls.iter().enumerate() {
        let e = ld
            .iter()
            .map(|d| ((l - d) / d).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            e < 1e-8,
            "coupled mode {i}: {l} not among the dense ones ({e:.1e})"
        );
    }
}
