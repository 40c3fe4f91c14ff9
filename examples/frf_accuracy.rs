//! How accurate each route to the frequency response is on every shipped preset (and the large
//! benchmark vehicle), against the direct solve with mixed-precision iterative refinement
//! (`frf_direct_refined`, three steps: the exact solution of the stored `K`, `M`, `C`).
//!
//! ```text
//! cargo run --profile bench --no-default-features --example frf_accuracy -- [--large]
//! ```
//!
//! Per preset and band (below 2 Hz, 2–20 Hz, 20–80 Hz; 60 log-spaced frequencies 0.5–80 Hz) the
//! largest per-pair error, `max_k |H − H_ref| / max_k |H_ref|`, the denominator at least 1e-6 of
//! the output's largest response (a pair that vanishes by symmetry is round-off in every
//! method). Rows: the fast path the analyses use (`frf_fast`: modal residues or Hessenberg), a
//! direct solve of `(jωI − A) X = B` on the same state space, and the plain direct solve.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{
    Frf, frf_direct, frf_direct_refined, frf_fast, frf_state_space, log_grid,
};
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::build_state_space;
use uam_comfort::model::VehicleSpec;

const PRESETS: [&str; 9] = [
    "paper-uam.json",
    "paper-uam-rigid-pilot.json",
    "paper-uam-passengers.json",
    "paper-uam-cushion-replace.json",
    "paper-uam-cushion-parallel.json",
    "seat-rig.json",
    "multicopter.json",
    "lift-cruise.json",
    "tiltrotor.json",
];

fn banded(h: &Frf, r: &Frf) -> [f64; 3] {
    let grid = &r.frequencies_hz;
    let mut out = [0.0_f64; 3];
    for o in 0..r.outputs.len() {
        let row_max = (0..r.inputs.len())
            .flat_map(|i| (0..grid.len()).map(move |k| (i, k)))
            .map(|(i, k)| r.get(k, o, i).norm())
            .fold(0.0, f64::max);
        for i in 0..r.inputs.len() {
            let den = (0..grid.len())
                .map(|k| r.get(k, o, i).norm())
                .fold(1e-6 * row_max, f64::max);
            if den == 0.0 {
                continue;
            }
            for (k, &f) in grid.iter().enumerate() {
                let b = usize::from(f >= 2.0) + usize::from(f >= 20.0);
                out[b] = out[b].max((h.get(k, o, i) - r.get(k, o, i)).norm() / den);
            }
        }
    }
    out
}

fn row(name: &str, what: &str, e: [f64; 3]) {
    println!(
        "| {name} | {what} | {:.1e} | {:.1e} | {:.1e} |",
        e[0], e[1], e[2]
    );
}

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios");
    let mut specs: Vec<(String, VehicleSpec)> = PRESETS
        .iter()
        .map(|n| {
            let text = std::fs::read_to_string(dir.join(n)).unwrap();
            (n.to_string(), serde_json::from_str(&text).unwrap())
        })
        .collect();
    if std::env::args().any(|a| a == "--large") {
        let spec = uam_comfort::presets::benchmark::large_vehicle().unwrap();
        specs.push(("benchmark (576 states)".into(), spec));
    }
    let grid = log_grid(0.5, 80.0, 60).unwrap();
    println!("| preset | route | < 2 Hz | 2–20 Hz | 20–80 Hz |");
    println!("|---|---|---|---|---|");
    for (name, spec) in &specs {
        let sys = assemble(spec).unwrap().system;
        let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input).unwrap();
        let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output).unwrap();
        let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
        let reference = frf_direct_refined(&sys, &inputs, &outputs, &grid, 3).unwrap();
        let (fast, method) = frf_fast(&ss, &grid).unwrap();
        let label = if method.to_string().starts_with("modal") {
            "fast path (modal)"
        } else {
            "fast path (Hessenberg)"
        };
        row(name, label, banded(&fast, &reference));
        row(
            name,
            "state space, direct",
            banded(&frf_state_space(&ss, &grid).unwrap(), &reference),
        );
        row(
            name,
            "plain direct solve",
            banded(
                &frf_direct(&sys, &inputs, &outputs, &grid).unwrap(),
                &reference,
            ),
        );
    }
}
