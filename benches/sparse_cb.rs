//! Sparse Craig-Bampton reduction of a generated 20 100-DOF component: a 5 × 5 × 134 frame
//! lattice (3 350 grids, 0.1 m spacing, 13.3 m long, free-free), two boundary grids (the end
//! centres, 6 DOFs each) and 25 fixed-interface modes by block shift-invert Lanczos.
//! Budget: 10 s on one core of the 2-core reference machine (docs/import-matrices.md).
//! Run: `cargo bench --no-default-features --bench sparse_cb`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use uam_comfort::dynamics::craig_bampton::ModeSelection;
use uam_comfort::dynamics::lattice::LatticeSpec;
use uam_comfort::dynamics::sparse_cb::sparse_craig_bampton;

fn bench_sparse_cb(c: &mut Criterion) {
    let spec = LatticeSpec::tube_frame([5, 5, 134]);
    let l = spec.build().unwrap();
    assert_eq!(l.stiffness.nrows(), 20_100);
    let boundary: Vec<usize> = [spec.node(2, 2, 0), spec.node(2, 2, 133)]
        .iter()
        .flat_map(|&n| (0..6).map(move |c| 6 * n + c))
        .collect();
    let sel = ModeSelection {
        max_modes: Some(25),
        cutoff_hz: None,
    };
    let r = sparse_craig_bampton("lattice", &l.mass, &l.stiffness, &boundary, &sel).unwrap();
    let worst = r.mode_residuals.iter().fold(0.0f64, |a, &b| a.max(b));
    eprintln!(
        "20 100-DOF lattice: {} modes, {:.3}..{:.3} Hz, Lanczos basis {}, worst residual {worst:.1e}",
        r.reduction.report.kept_modes,
        r.reduction.fixed_interface_hz[0],
        r.reduction.fixed_interface_hz[24],
        r.lanczos_subspace
    );
    let mut g = c.benchmark_group("sparse_cb");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    g.bench_function("lattice_20100_dof_12_boundary_25_modes", |b| {
        b.iter(|| {
            black_box(
                sparse_craig_bampton("lattice", &l.mass, &l.stiffness, &boundary, &sel).unwrap(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench_sparse_cb);
criterion_main!(benches);
