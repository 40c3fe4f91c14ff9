//! Interleaved A/B timing of the edit cycle's pieces on the paper's UAM, robust to a shared
//! machine: every case is run in turn, round after round, and both the wall time and this
//! process' CPU time (`/proc/self/stat` utime + stime, 10 ms ticks, so per call it is the mean
//! over a round of `calls` calls) are recorded; medians over the rounds are printed as JSON.
//!
//! ```text
//! cargo run --profile bench --no-default-features --example edit_timing -- [rounds] [calls]
//! ```
//!
//! Cases (docs/performance.md, "Live editing"):
//! - `frf_hessenberg_2048f` / `frf_modal_2048f`: the rotor-response state space of the paper's
//!   UAM (every loaded hub input × six outputs per occupant), factorised and evaluated at 2048
//!   frequencies by the balanced Hessenberg path (the reference, used for free vehicles before)
//!   and by the exact modal path (rigid-body block in closed form);
//! - `checks_then_modes` / `checks_with_modes`: `check_assembly` followed by `modal_analysis`
//!   (two undamped eigensolutions, as the app did) against `check_assembly_modal` (one);
//! - `edit_seat_app_recompute`: a seat-stiffness edit to everything the app shows (assembly of
//!   the seat, checks and modes, response factorised, report and spectra of both flight
//!   conditions on the 400-point grid);
//! - `edit_rotor_speed_app_recompute`: a rotor-speed edit (structure and factorisation reused).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;
use std::time::Instant;

use uam_comfort::analyses::report::evaluate_with;
use uam_comfort::analyses::response::{RotorResponse, select_occupants};
use uam_comfort::analyses::seat_response::elastic_modes;
use uam_comfort::dynamics::assembly::Assembler;
use uam_comfort::dynamics::diagnostics::{check_assembly, check_assembly_modal};
use uam_comfort::dynamics::frf::{HessenbergFrf, ModalFrf, linear_grid};
use uam_comfort::dynamics::modes::{ModeOptions, modal_analysis};
use uam_comfort::dynamics::state_space::{Axis, Input, Output, build_state_space};
use uam_comfort::model::{ComponentSpec, VehicleSpec};

fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(0.0);
    // Fields 14 and 15 of stat (utime, stime) are 11 and 12 after the ')'.
    (ticks(11) + ticks(12)) / 100.0
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn seat_stiffness(spec: &mut VehicleSpec) -> &mut f64 {
    match &mut spec
        .components
        .iter_mut()
        .find(|c| c.name == "pilot")
        .unwrap()
        .model
    {
        ComponentSpec::Seat(s) => &mut s.seat_stiffness_n_m,
        _ => panic!("pilot is not a seat"),
    }
}

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let rounds = args.first().copied().unwrap_or(7);
    let calls = args.get(1).copied().unwrap_or(20);
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/paper-uam.json"
    );
    let spec =
        uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path).unwrap())
            .unwrap();
    let mut assembler = Assembler::default();
    let asm = assembler.assemble(&spec).unwrap();
    let sys = asm.system.clone();
    let op = spec.operation_or_default();
    let seats = select_occupants(&spec, None).unwrap();
    // The rotor-response state space: every hub, all six load components, six outputs per seat.
    let mut inputs = Vec::new();
    for r in &op.rotors {
        let (c, n) = r.node.split_once('/').unwrap();
        for a in [Axis::X, Axis::Y, Axis::Z, Axis::Rx, Axis::Ry, Axis::Rz] {
            inputs.push(Input::nodal(c, n, a));
        }
    }
    let mut outputs = Vec::new();
    for s in &seats {
        for node in ["seat_pad", "floor"] {
            for a in [Axis::X, Axis::Y, Axis::Z] {
                outputs.push(Output::acceleration(s, node, a));
            }
        }
    }
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let grid = linear_grid(0.5, 80.0, 2048).unwrap();
    let mut edited = spec.clone();
    let k0 = *seat_stiffness(&mut edited);
    let mut flip = false;
    let modes0 = elastic_modes(&check_assembly_modal(&spec, &asm).unwrap().1);
    let mut response = Some(RotorResponse::new(&sys, &op, &seats).unwrap());
    let mut op_edit = op.clone();
    type Case<'a> = (&'static str, Box<dyn FnMut() + 'a>);
    let mut cases: Vec<Case> = vec![
        (
            "frf_hessenberg_2048f",
            Box::new(|| {
                black_box(HessenbergFrf::new(&ss).unwrap().evaluate(&grid).unwrap());
            }),
        ),
        (
            "frf_modal_2048f",
            Box::new(|| {
                black_box(ModalFrf::new(&ss, 1e6).unwrap().evaluate(&grid).unwrap());
            }),
        ),
        (
            "checks_then_modes",
            Box::new(|| {
                black_box(check_assembly(&spec, &asm).unwrap());
                let o = ModeOptions {
                    expected_rigid_body_modes: None,
                    ..ModeOptions::default()
                };
                black_box(modal_analysis(&asm.system, &o).unwrap());
            }),
        ),
        (
            "checks_with_modes",
            Box::new(|| {
                black_box(check_assembly_modal(&spec, &asm).unwrap());
            }),
        ),
        (
            "edit_seat_app_recompute",
            Box::new(|| {
                flip = !flip;
                *seat_stiffness(&mut edited) = if flip { 1.1 * k0 } else { k0 };
                let a = assembler.assemble(&edited).unwrap();
                let (_, modal) = check_assembly_modal(&edited, &a).unwrap();
                let modes = elastic_modes(&modal);
                let op = edited.operation_or_default();
                let r = RotorResponse::new(&a.system, &op, &seats).unwrap();
                black_box(evaluate_with(&edited, &r, &modes, &op, true).unwrap());
            }),
        ),
        (
            "edit_rotor_speed_app_recompute",
            Box::new(|| {
                op_edit.rotors[0].speed_hz *= 1.0001;
                let r = response
                    .take()
                    .unwrap()
                    .reuse_or_new(&sys, &op_edit, &seats)
                    .unwrap();
                black_box(evaluate_with(&spec, &r, &modes0, &op_edit, true).unwrap());
                response = Some(r);
            }),
        ),
    ];
    let mut wall: Vec<Vec<f64>> = vec![Vec::new(); cases.len()];
    let mut cpu: Vec<Vec<f64>> = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (i, (_, f)) in cases.iter_mut().enumerate() {
            f();
            let (t0, c0) = (Instant::now(), cpu_s());
            for _ in 0..calls {
                f();
            }
            wall[i].push(t0.elapsed().as_secs_f64() / calls as f64 * 1e3);
            cpu[i].push((cpu_s() - c0) / calls as f64 * 1e3);
        }
    }
    for (i, (name, _)) in cases.iter().enumerate() {
        let min = wall[i].iter().copied().fold(f64::INFINITY, f64::min);
        println!(
            "{{\"case\": \"{name}\", \"wall_ms_median\": {:.3}, \"wall_ms_min\": {min:.3}, \"cpu_ms_median\": {:.3}, \"rounds\": {rounds}, \"calls\": {calls}}}",
            median(&mut wall[i]),
            median(&mut cpu[i])
        );
    }
}
