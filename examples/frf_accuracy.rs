//! How accurate each route to the frequency response is on every shipped preset (and the large
//! benchmark vehicle), against the direct solve with mixed-precision iterative refinement
//! (`frf_direct_refined`, three steps: the exact solution of the stored `K`, `M`, `C`).
//!
//! ```text
//! cargo run --profile bench --no-default-features --example frf_accuracy -- [--large]
//! ```
//!
//! Per preset and band (below 2 Hz, 2–20 Hz, 20–80 Hz; 60 log-spaced frequencies 0.5–80 Hz) the
//! largest error per pair, `max_k |H − H_ref| / max_k |H_ref|` with the denominator at least 1e-6
//! of the output's largest response (a pair that vanishes by symmetry is round-off in every
//! method), and per output (the denominator the output's largest response over all inputs).
//! Rows: the fast path on the physical-coordinate state space (`frf_fast`: modal residues or
//! Hessenberg); where that is Hessenberg, what the analyses use instead (`FastFrf::for_system`:
//! Hessenberg on the state space in undamped-modal coordinates); the
//! Hessenberg path where the fast path is modal, a dense LU of `jωI − A` on the same state
//! space, the same LU with every entry of `A` moved by one rounding (how sensitive the state
//! space's own coordinates are), the plain direct solve, and the
//! refined solve of the stored `K` and `M` with every entry moved by one rounding (a relative
//! ±2⁻⁵³, symmetric, fixed pseudo-random signs): how well the double-precision data determine
//! the response at all, the floor no route can beat.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use faer::Mat;
use faer::linalg::solvers::Solve;
use num_complex::Complex64;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{
    FastFrf, Frf, frf_direct, frf_direct_refined, frf_fast, frf_state_space, log_grid,
};
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::{StateSpace, build_state_space};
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

fn banded(h: &Frf, r: &Frf, floor: f64) -> [f64; 3] {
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
                .fold(floor * row_max, f64::max);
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

fn row(name: &str, what: &str, h: &Frf, r: &Frf) {
    let (p, o) = (banded(h, r, 1e-6), banded(h, r, 1.0));
    println!(
        "| {name} | {what} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
        p[0], p[1], p[2], o[0], o[1], o[2]
    );
}

/// `m` with every entry scaled by `1 ± 2⁻⁵³`, the same for `(i, j)` and `(j, i)` (a symmetric
/// rounding of the stored data); the signs come from a fixed xorshift sequence.
fn one_rounding(m: &mut faer::Mat<f64>, seed: &mut u64) {
    let n = m.nrows();
    for i in 0..n {
        for j in i..n {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            let s = if *seed & 1 == 0 { 1.0 } else { -1.0 };
            let v = m[(i, j)] * (1.0 + s * f64::EPSILON / 2.0);
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
    }
}

/// `m` with every entry scaled by `1 ± 2⁻⁵³` independently (`A` is not symmetric).
fn one_rounding_entries(m: &mut faer::Mat<f64>, seed: &mut u64) {
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            let s = if *seed & 1 == 0 { 1.0 } else { -1.0 };
            m[(i, j)] *= 1.0 + s * f64::EPSILON / 2.0;
        }
    }
}

/// `C (jωI − A)⁻¹ B + D` by a dense complex LU with partial pivoting per frequency: no
/// balancing, no Hessenberg reduction (a second evaluation of the same state space).
fn state_space_lu(ss: &StateSpace, grid: &[f64], like: &Frf) -> Frf {
    let (n, nu, ny) = (ss.a.nrows(), ss.b.ncols(), ss.c.nrows());
    let zero = Complex64::new(0.0, 0.0);
    let b = Mat::<Complex64>::from_fn(n, nu, |i, j| Complex64::new(ss.b[(i, j)], 0.0));
    let mut out = like.clone();
    for (kf, &f) in grid.iter().enumerate() {
        let s = Complex64::new(0.0, std::f64::consts::TAU * f);
        let z =
            Mat::<Complex64>::from_fn(n, n, |i, j| (if i == j { s } else { zero }) - ss.a[(i, j)]);
        let x = z.partial_piv_lu().solve(&b);
        for o in 0..ny {
            for k in 0..nu {
                let y: Complex64 = (0..n).map(|i| x[(i, k)] * ss.c[(o, i)]).sum();
                out.values[(kf * ny + o) * nu + k] = y + ss.d[(o, k)];
            }
        }
    }
    out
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
    println!(
        "| preset | route | per pair < 2 Hz | 2–20 Hz | 20–80 Hz | per output < 2 Hz | 2–20 Hz | 20–80 Hz |"
    );
    println!("|---|---|---|---|---|---|---|---|");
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
        row(name, label, &fast, &reference);
        let solver = FastFrf::for_system(&sys, &inputs, &outputs).unwrap();
        if solver
            .method()
            .to_string()
            .contains("undamped-modal coordinates")
        {
            let in_modes = solver.evaluate(&grid).unwrap();
            row(
                name,
                "FastFrf::for_system (modal coordinates, Hessenberg)",
                &in_modes,
                &reference,
            );
        }
        if !label.contains("Hessenberg") {
            let hessenberg = frf_state_space(&ss, &grid).unwrap();
            row(name, "state space, Hessenberg", &hessenberg, &reference);
        }
        let lu = state_space_lu(&ss, &grid, &reference);
        row(name, "state space, LU of jωI − A", &lu, &reference);
        let mut rounded_a = ss.clone();
        let mut seed = 0x2545_F491_4F6C_DD1D_u64;
        one_rounding_entries(&mut rounded_a.a, &mut seed);
        let lu_rounded = state_space_lu(&rounded_a, &grid, &reference);
        row(name, "A one rounding off, LU", &lu_rounded, &reference);
        let plain = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
        row(name, "plain direct solve", &plain, &reference);
        let mut rounded = sys.clone();
        let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
        one_rounding(&mut rounded.stiffness, &mut seed);
        one_rounding(&mut rounded.mass, &mut seed);
        let data = frf_direct_refined(&rounded, &inputs, &outputs, &grid, 3).unwrap();
        row(name, "K, M one rounding off (refined)", &data, &reference);
    }
}
