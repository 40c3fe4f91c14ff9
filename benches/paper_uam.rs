//! The paper's vehicle (`assets/scenarios/paper-uam.json`: modal BO105-like airframe, two
//! Craig-Bampton XV-15 wings with four engines, Wan-Schimmels pilot on a seat and series cushion):
//! assembly with reduction, modes, the rotor response (the factorised state space from the hub
//! loads the operation uses to the pilot's seat pad and floor, x, y, z) at 2048 frequencies, the
//! desync study (each rotor detuned by ±2 %), and the two interactive cycles:
//!
//! - `edit_seat_stiffness_default_view`: the seat stiffness changes, the warm [`Assembler`] re-does
//!   only the seat component, then everything a result view shows is recomputed: the coupled modes
//!   and the cruise seat response at 2048 frequencies ([`seat_response`]: the rotor response
//!   factorised and evaluated at every frequency, ISO weighting, `a_v` per frequency);
//! - `full_rebuild_default_view`: the same with a fresh assembler (both wing reductions included).
//!
//! The group `large_uam` times the generated large benchmark vehicle
//! ([`uam_comfort::presets::benchmark`]).
//!
//! Run: `cargo bench --no-default-features --bench paper_uam` (docs/performance.md).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use uam_comfort::analyses::Study;
use uam_comfort::analyses::desync::desync;
use uam_comfort::analyses::report::evaluate_with;
use uam_comfort::analyses::response::{RotorResponse, select_occupants};
use uam_comfort::analyses::seat_response::{
    CoupledMode, coupled_modes, elastic_modes, seat_response,
};
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::assembly::{Assembler, assemble};
use uam_comfort::dynamics::diagnostics::check_assembly_modal;
use uam_comfort::dynamics::frf::linear_grid;
use uam_comfort::dynamics::modes::{ModeOptions, modal_analysis};
use uam_comfort::model::{ComponentSpec, VehicleSpec};

fn paper_uam() -> VehicleSpec {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/paper-uam.json"
    );
    uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The default view: the cruise seat response of every occupant on `grid`.
fn default_view(spec: &VehicleSpec, sys: &SecondOrderSystem, modes: &[CoupledMode], grid: &[f64]) {
    let study = Study::new(spec, sys, None).unwrap();
    black_box(seat_response(&study, 0, grid, modes).unwrap());
}

/// The seat stiffness of the pilot's seat, N/m (mutable).
fn seat_stiffness(spec: &mut VehicleSpec) -> &mut f64 {
    let entry = spec
        .components
        .iter_mut()
        .find(|c| c.name == "pilot")
        .unwrap();
    match &mut entry.model {
        ComponentSpec::Seat(s) => &mut s.seat_stiffness_n_m,
        _ => panic!("pilot is not a seat"),
    }
}

/// The app's recompute after an edit (`app::session::Session::compute` without the scenario
/// validation): changed components re-assembled, checks and coupled modes from one undamped
/// eigensolution, the response model factorised, the report and the spectra of every flight
/// condition on the 400-point view grid.
fn app_recompute(assembler: &mut Assembler, edited: &VehicleSpec) {
    let a = assembler.assemble(black_box(edited)).unwrap();
    let (_, modal) = check_assembly_modal(edited, &a).unwrap();
    let modes = elastic_modes(&modal);
    let op = edited.operation_or_default();
    let seats = select_occupants(edited, None).unwrap();
    let response = RotorResponse::new(&a.system, &op, &seats).unwrap();
    black_box(evaluate_with(edited, &response, &modes, &op, true).unwrap());
}

/// `edit_seat_stiffness_app_recompute`: the pilot's seat stiffness toggled by 10 % on a warm
/// [`Assembler`], then [`app_recompute`].
fn bench_seat_edit_app_recompute(group: &mut BenchmarkGroup<'_, WallTime>, spec: &VehicleSpec) {
    let mut assembler = Assembler::default();
    assembler.assemble(spec).unwrap();
    let mut edited = spec.clone();
    let k0 = *seat_stiffness(&mut edited);
    let mut flip = false;
    group.bench_function("edit_seat_stiffness_app_recompute", |b| {
        b.iter(|| {
            flip = !flip;
            *seat_stiffness(&mut edited) = if flip { 1.1 * k0 } else { k0 };
            app_recompute(&mut assembler, &edited);
        })
    });
}

fn bench(c: &mut Criterion) {
    let spec = paper_uam();
    assert_eq!(spec.operation_or_default().rotors.len(), 4);
    let sys = assemble(&spec).unwrap().system;
    let modes = coupled_modes(&sys).unwrap();
    let grid = linear_grid(0.5, 80.0, 2048).unwrap();
    let mut group = c.benchmark_group("paper_uam");
    group.bench_function("assemble_fresh_with_reductions", |b| {
        b.iter(|| assemble(black_box(&spec)).unwrap())
    });
    let opts = ModeOptions::default();
    group.bench_function("modal_analysis", |b| {
        b.iter(|| modal_analysis(black_box(&sys), &opts).unwrap())
    });
    group.bench_function("assemble_reduce_modes", |b| {
        b.iter(|| {
            let a = assemble(black_box(&spec)).unwrap();
            coupled_modes(&a.system).unwrap()
        })
    });
    group.bench_function("rotor_response_2048f_8in_6out", |b| {
        b.iter(|| {
            let study = Study::new(&spec, black_box(&sys), None).unwrap();
            study.response.transfer(&grid).unwrap()
        })
    });
    group.bench_function("desync_4_rotors_delta_2pct", |b| {
        b.iter(|| {
            let study = Study::new(&spec, black_box(&sys), None).unwrap();
            desync(&study, 0, 0.02).unwrap()
        })
    });
    group.bench_function("seat_response_cruise_2048f", |b| {
        b.iter(|| default_view(&spec, black_box(&sys), &modes, &grid))
    });

    // Edit cycle: alternate between two seat stiffnesses so every iteration is a cache miss for
    // the seat and a hit for the airframe and both wings.
    let mut assembler = Assembler::default();
    assembler.assemble(&spec).unwrap();
    let mut edited = spec.clone();
    let k0 = *seat_stiffness(&mut edited);
    let mut flip = false;
    group.bench_function("edit_seat_stiffness_default_view", |b| {
        b.iter(|| {
            flip = !flip;
            *seat_stiffness(&mut edited) = if flip { 1.1 * k0 } else { k0 };
            let before = assembler.reductions_computed;
            let a = assembler.assemble(black_box(&edited)).unwrap();
            assert_eq!(assembler.reductions_computed, before + 1, "only the seat");
            let modes = coupled_modes(&a.system).unwrap();
            default_view(&edited, &a.system, &modes, &grid)
        })
    });
    // The app's recompute after a seat edit ([`app_recompute`]: the seat re-assembled).
    bench_seat_edit_app_recompute(&mut group, &spec);
    let mut flip = false;
    // A rotor-speed edit: the structure, modes and the factorised response are reused
    // (`RotorResponse::reuse_or_new`); only the report and spectra are evaluated.
    let op0 = spec.operation_or_default();
    let seats = select_occupants(&spec, None).unwrap();
    let mut response = Some(RotorResponse::new(&sys, &op0, &seats).unwrap());
    let mut op = op0.clone();
    group.bench_function("edit_rotor_speed_app_recompute", |b| {
        b.iter(|| {
            flip = !flip;
            op.rotors[0].speed_hz = op0.rotors[0].speed_hz * if flip { 1.02 } else { 1.0 };
            let r = response
                .take()
                .unwrap()
                .reuse_or_new(&sys, &op, &seats)
                .unwrap();
            black_box(evaluate_with(&spec, &r, &modes, &op, true).unwrap());
            response = Some(r);
        })
    });
    group.bench_function("full_rebuild_default_view", |b| {
        b.iter(|| {
            let a = Assembler::default().assemble(black_box(&spec)).unwrap();
            let modes = coupled_modes(&a.system).unwrap();
            default_view(&spec, &a.system, &modes, &grid)
        })
    });
    group.finish();
}

/// The large benchmark vehicle (`presets::benchmark`: four occupants, 200 airframe modes, 30
/// modes per wing; 576 states): the modal analysis, and the app's recompute after a seat edit
/// (as `edit_seat_stiffness_app_recompute` above). Budget (issue "live at any size"): an edit of
/// one seat < 30 ms native.
fn bench_large(c: &mut Criterion) {
    let spec = uam_comfort::presets::benchmark::large_vehicle().unwrap();
    let sys = assemble(&spec).unwrap().system;
    let mut group = c.benchmark_group("large_uam");
    group.sample_size(10);
    group.bench_function("modal_analysis", |b| {
        b.iter(|| modal_analysis(black_box(&sys), &ModeOptions::default()).unwrap())
    });
    bench_seat_edit_app_recompute(&mut group, &spec);
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = bench, bench_large
}
criterion_main!(benches);
