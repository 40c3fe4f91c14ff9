//! Analysis-side benchmarks on a synthetic 60-DOF, non-proportionally damped chain with 10
//! massless damped nodes (110 states): state-space build, modes, and the FRF of 1 input × 8
//! acceleration outputs at 2048 frequencies by the direct solve and by the Hessenberg method.
//! Run: `cargo bench --no-default-features --bench dynamics`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use uam_comfort::dynamics::assembly::reduce_beam;
use uam_comfort::dynamics::frf::{
    DEFAULT_MAX_EIGENVECTOR_CONDITION, HessenbergFrf, ModalFrf, frf_direct, linear_grid,
};
use uam_comfort::dynamics::modes::{ModeOptions, modal_analysis, undamped_modes};
use uam_comfort::dynamics::state_space::{Axis, Input, Output, build_state_space};
use uam_comfort::dynamics::synthetic::benchmark_chain;
use uam_comfort::model::components::{
    BeamSpec, DampingSpec, PointMassSpec, ReductionSpec, StationSpec,
};

/// The XV-15-like half-wing of the assembly tests with 200 elements (1,206 DOF), a 6-DOF root
/// boundary and 12 fixed-interface modes: the "200-element beam reduced" figure.
fn beam_200_elements() -> BeamSpec {
    let station = |name: &str, y: f64| StationSpec {
        name: name.into(),
        position_m: [-2.8, y, 1.6],
    };
    BeamSpec {
        stations: vec![station("root", 1.0), station("tip", 6.3)],
        sections: vec![uam_comfort::presets::xv15_test_section()],
        elements_per_segment: 200,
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
            modes: Some(12),
            cutoff_hz: None,
        },
    }
}

fn setup() -> (
    uam_comfort::dynamics::SecondOrderSystem,
    Vec<Input>,
    Vec<Output>,
    Vec<f64>,
) {
    let sys = benchmark_chain(60);
    let inputs = vec![Input::nodal("chain", "n0", Axis::Z)];
    let outputs = [3, 10, 16, 24, 31, 38, 46, 58]
        .iter()
        .map(|i| Output::acceleration("chain", &format!("n{i}"), Axis::Z))
        .collect();
    let grid = linear_grid(0.1, 80.0, 2048).unwrap();
    (sys, inputs, outputs, grid)
}

fn bench_beam_reduction(c: &mut Criterion) {
    let spec = beam_200_elements();
    let mut group = c.benchmark_group("beam");
    group.sample_size(10);
    group.bench_function("cb_reduction_200_elements_12_modes", |b| {
        b.iter(|| reduce_beam("wing", black_box(&spec)).unwrap())
    });
    group.finish();
}

fn bench(c: &mut Criterion) {
    let (sys, inputs, outputs, grid) = setup();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    assert_eq!(ss.a.nrows(), 110);
    let opts = ModeOptions::default();
    c.bench_function("state_space_build_60dof", |b| {
        b.iter(|| build_state_space(black_box(&sys), &inputs, &outputs).unwrap())
    });
    c.bench_function("undamped_modes_60dof", |b| {
        b.iter(|| undamped_modes(black_box(&sys), &opts).unwrap())
    });
    c.bench_function("modal_analysis_60dof_with_poles", |b| {
        b.iter(|| modal_analysis(black_box(&sys), &opts).unwrap())
    });
    c.bench_function("frf_hessenberg_factor_60dof", |b| {
        b.iter(|| HessenbergFrf::new(black_box(&ss)).unwrap())
    });
    let hf = HessenbergFrf::new(&ss).unwrap();
    c.bench_function("frf_hessenberg_eval_2048f_8out_1in", |b| {
        b.iter(|| hf.evaluate(black_box(&grid)).unwrap())
    });
    c.bench_function("edit_cycle_ss_modes_frf_hessenberg", |b| {
        b.iter(|| {
            let ss = build_state_space(black_box(&sys), &inputs, &outputs).unwrap();
            let m = undamped_modes(&sys, &opts).unwrap();
            let h = HessenbergFrf::new(&ss).unwrap().evaluate(&grid).unwrap();
            (m, h)
        })
    });
    c.bench_function("frf_modal_factor_60dof", |b| {
        b.iter(|| ModalFrf::new(black_box(&ss), DEFAULT_MAX_EIGENVECTOR_CONDITION).unwrap())
    });
    let mf = ModalFrf::new(&ss, DEFAULT_MAX_EIGENVECTOR_CONDITION).unwrap();
    c.bench_function("frf_modal_eval_2048f_8out_1in", |b| {
        b.iter(|| mf.evaluate(black_box(&grid)).unwrap())
    });
    c.bench_function("edit_cycle_ss_modes_frf_modal", |b| {
        b.iter(|| {
            let ss = build_state_space(black_box(&sys), &inputs, &outputs).unwrap();
            let m = undamped_modes(&sys, &opts).unwrap();
            let h = ModalFrf::new(&ss, DEFAULT_MAX_EIGENVECTOR_CONDITION)
                .unwrap()
                .evaluate(&grid)
                .unwrap();
            (m, h)
        })
    });
    c.bench_function("frf_direct_2048f_8out_1in", |b| {
        b.iter(|| frf_direct(black_box(&sys), &inputs, &outputs, &grid).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench, bench_beam_reduction
}
criterion_main!(benches);
