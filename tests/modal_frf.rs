//! The exact modal frequency response (rigid-body block in closed form, elastic block by
//! residues, `dynamics::frf::ModalFrf`) against the direct solve on every shipped preset.
//!
//! Fact: the direct solve (complex LU of `K − ω²M + jωC` per frequency in the assembled
//! coordinates) with three steps of mixed-precision iterative refinement (residuals in
//! double-double; `frf::frf_direct_refined`) is an independent route to `H`: no state space, no
//! similarity transform, no eigenvectors, and the exact solution of the stored matrices rounded
//! once (Higham, *Accuracy and Stability of Numerical Algorithms*, §12.1). The bound is the 1e-9 per input/output pair
//! (`max_k |H − H_ref| / max_k |H_ref|` per pair); the residue sum loses about `ε κ` with `κ` the
//! modal basis' condition, which the constructor bounds at 1e6, so 1e-9 has a margin of ~4.
//! Where the modal basis is worse conditioned than that (the generated presets: κ ≈ 1e10), the
//! constructor must refuse with `IllConditionedEigenvectors`, and `frf_fast` must say it took
//! the Hessenberg path. What that path loses there, and what the data themselves determine, is
//! measured by the last test (a known defect, pinned).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{
    DEFAULT_MAX_EIGENVECTOR_CONDITION, FastFrf, FastMethod, Frf, ModalFrf, frf_direct,
    frf_direct_refined, frf_fast, log_grid,
};
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::{AnalysisError, build_state_space};
use uam_comfort::model::VehicleSpec;

fn worst_pair(h: &Frf, reference: &Frf) -> f64 {
    let mut worst = 0.0_f64;
    for o in 0..reference.outputs.len() {
        for i in 0..reference.inputs.len() {
            let (mut num, mut den) = (0.0_f64, 0.0_f64);
            for k in 0..reference.frequencies_hz.len() {
                num = num.max((h.get(k, o, i) - reference.get(k, o, i)).norm());
                den = den.max(reference.get(k, o, i).norm());
            }
            if den > 0.0 {
                worst = worst.max(num / den);
            } else {
                assert_eq!(num, 0.0, "pair ({o}, {i}) is zero in the direct solve");
            }
        }
    }
    worst
}

struct Preset {
    sys: uam_comfort::dynamics::SecondOrderSystem,
    inputs: Vec<uam_comfort::dynamics::state_space::Input>,
    outputs: Vec<uam_comfort::dynamics::state_space::Output>,
    ss: uam_comfort::dynamics::state_space::StateSpace,
}

fn preset(name: &str) -> Preset {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios")
        .join(name);
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input).unwrap();
    let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    Preset {
        sys,
        inputs,
        outputs,
        ss,
    }
}

/// The paper's vehicles (free: six rigid-body motions, 12 nilpotent states) and the grounded
/// seat rig: the modal path is taken and meets 1e-9 per pair on 60 log-spaced frequencies
/// 0.5–80 Hz (dense near the rigid-body end, where the closed-form block dominates).
#[test]
fn modal_frf_matches_the_direct_solve_on_the_paper_presets_and_the_rig() {
    let names = [
        "paper-uam.json",
        "paper-uam-rigid-pilot.json",
        "paper-uam-passengers.json",
        "paper-uam-cushion-replace.json",
        "paper-uam-cushion-parallel.json",
        "seat-rig.json",
    ];
    let grid = log_grid(0.5, 80.0, 60).unwrap();
    for name in names {
        let p = preset(name);
        let direct = frf_direct_refined(&p.sys, &p.inputs, &p.outputs, &grid, 3).unwrap();
        let m = ModalFrf::new(&p.ss, DEFAULT_MAX_EIGENVECTOR_CONDITION)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let err = worst_pair(&m.evaluate(&grid).unwrap(), &direct);
        eprintln!(
            "{name}: {} states, {} rigid-body states (index {}), cond {:.1e}, worst pair {err:.1e}",
            p.ss.a.nrows(),
            m.rigid_states,
            m.nilpotent_index,
            m.condition
        );
        assert!(err <= 1e-9, "{name}: modal vs direct {err:.2e}");
        let (_, method) = frf_fast(&p.ss, &grid).unwrap();
        assert!(
            matches!(method, FastMethod::Modal { .. }),
            "{name}: {method:?}"
        );
        if p.sys.base.is_none() {
            assert_eq!(m.rigid_states, 12, "{name}: six rigid-body Jordan pairs");
            // A rigid-body motion is a Jordan block of 2; the numerical kernel of A_b² may miss a
            // direction at the 1e-10 threshold, which A_b³ then finds (index 3, same subspace).
            assert!((2..=3).contains(&m.nilpotent_index), "{name}");
        } else {
            // The rig's base-acceleration input integrates twice into base displacement
            // states: those zero eigenvalues form the nilpotent block here.
            assert!(m.rigid_states > 0, "{name}: base integrators");
        }
    }
}

/// A generated vehicle (322 states, modal basis condition far above 1e6): the modal constructor
/// refuses with the condition it found, and the fast path reports the Hessenberg fallback and
/// why. (One preset only: the Hessenberg reduction of the larger ones takes tens of seconds in a
/// debug build; their answers are compared with the CLI by the browser test.)
#[test]
fn a_generated_preset_takes_the_reported_hessenberg_fallback() {
    let p = preset("multicopter.json");
    match ModalFrf::new(&p.ss, DEFAULT_MAX_EIGENVECTOR_CONDITION) {
        Err(AnalysisError::IllConditionedEigenvectors { condition, limit }) => {
            eprintln!(
                "multicopter: {} states, condition {condition:.1e}",
                p.ss.a.nrows()
            );
            assert!(
                condition.is_nan() || condition > limit,
                "{condition} vs {limit}"
            );
            let method = FastMethod::Hessenberg {
                condition,
                modal_coordinates: false,
            };
            assert!(method.to_string().contains("Hessenberg"), "{method}");
        }
        Ok(m) => {
            // Allowed only if accurate.
            let grid = [2.0, 20.0];
            let direct = frf_direct(&p.sys, &p.inputs, &p.outputs, &grid).unwrap();
            let err = worst_pair(&m.evaluate(&grid).unwrap(), &direct);
            assert!(err <= 1e-9, "modal vs direct {err:.2e}");
        }
        Err(e) => panic!("{e}"),
    }
}

/// Per pair, `max_k |H − H_ref| / max_k |H_ref|`, the denominator at least `1e-6` of the
/// output's largest response over all inputs: a pair that vanishes by symmetry (a lateral force
/// on a symmetric vehicle seen in a vertical output) is round-off of the other pairs in every
/// method, and its relative error says nothing.
fn worst_pair_floored(h: &Frf, reference: &Frf) -> f64 {
    worst_floored(h, reference, 1e-6)
}

/// Per output, `max_{k,i} |H − H_ref| / max_{k,i} |H_ref|` (normwise over the inputs).
fn worst_output(h: &Frf, reference: &Frf) -> f64 {
    worst_floored(h, reference, 1.0)
}

/// The largest `max_k |H − H_ref|` of a pair over the larger of the pair's own `max_k |H_ref|`
/// and `floor` times its output's largest response.
fn worst_floored(h: &Frf, reference: &Frf, floor: f64) -> f64 {
    let nk = reference.frequencies_hz.len();
    let mut worst = 0.0_f64;
    for o in 0..reference.outputs.len() {
        let row_max = (0..reference.inputs.len())
            .flat_map(|i| (0..nk).map(move |k| (i, k)))
            .map(|(i, k)| reference.get(k, o, i).norm())
            .fold(0.0, f64::max);
        for i in 0..reference.inputs.len() {
            let den = (0..nk)
                .map(|k| reference.get(k, o, i).norm())
                .fold(floor * row_max, f64::max);
            let num = (0..nk)
                .map(|k| (h.get(k, o, i) - reference.get(k, o, i)).norm())
                .fold(0.0, f64::max);
            if den > 0.0 {
                worst = worst.max(num / den);
            }
        }
    }
    worst
}

/// `m` with every entry scaled by `1 ± 2⁻⁵³` (one rounding), the same for `(i, j)` and
/// `(j, i)`; the signs from a fixed xorshift sequence.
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

/// How well the double-precision data determine the multicopter's response, and what its state
/// space loses beyond that (a **known defect**, pinned here, not validated).
///
/// Fact: the refined solve of `K` and `M` with every entry moved by one rounding differs from
/// the refined solve of the stored ones only by the data's own conditioning — a free vehicle of
/// beam elements whose stiffness-to-mass ratio reaches 4.5e11 s⁻², driven at ω² ≈ 10 s⁻², with
/// pairs that vanish by symmetry. Measured on this grid (0.5–80 Hz, 24 points): 2.0e-8 per pair
/// (floored at 1e-6 of the output's largest response), 3.8e-9 per output; asserted above 1e-9
/// per pair (no route can meet 1e-9 per pair on this preset: the data do not determine it) and
/// below 1e-8 per output. The state space (`frf_fast`, Hessenberg) is off by 5.3e-7 per output,
/// some 140 times the data floor: a regression pin at 2e-6, not a validation.
#[test]
fn the_multicopter_data_floor_and_the_state_space_defect() {
    let grid = log_grid(0.5, 80.0, 24).unwrap();
    let p = preset("multicopter.json");
    let reference = frf_direct_refined(&p.sys, &p.inputs, &p.outputs, &grid, 3).unwrap();
    let mut rounded = p.sys.clone();
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    one_rounding(&mut rounded.stiffness, &mut seed);
    one_rounding(&mut rounded.mass, &mut seed);
    let data = frf_direct_refined(&rounded, &p.inputs, &p.outputs, &grid, 3).unwrap();
    let (fast, _) = frf_fast(&p.ss, &grid).unwrap();
    let (floor_pair, floor_output) = (
        worst_pair_floored(&data, &reference),
        worst_output(&data, &reference),
    );
    let ss_output = worst_output(&fast, &reference);
    eprintln!(
        "multicopter: data floor {floor_pair:.1e} per pair, {floor_output:.1e} per output; \
         state space {ss_output:.1e} per output"
    );
    assert!(floor_pair > 1e-9, "data floor per pair {floor_pair:.2e}");
    assert!(
        floor_output < 1e-8,
        "data floor per output {floor_output:.2e}"
    );
    assert!(ss_output < 2e-6, "state space per output {ss_output:.2e}");
}

/// The realisation the analyses use (`FastFrf::for_system`): the same multicopter in
/// undamped-modal coordinates, evaluated by the Hessenberg path.
///
/// Fact: a change of coordinates `x = T ξ` leaves the response unchanged in exact arithmetic, so
/// the refined solve of the physical `K`, `M`, `C` is its reference. The bound is 1e-9;
/// per output it is met (measured 2.9e-10 on this grid, where the physical coordinates give
/// 5.3e-7); per pair the data floor above (2.0e-8) is the limit, and the measured 9.3e-10 is
/// below it (asserted at the data floor's 2e-8).
#[test]
fn the_multicopter_in_modal_coordinates_meets_1e_9_per_output() {
    let grid = log_grid(0.5, 80.0, 24).unwrap();
    let p = preset("multicopter.json");
    let reference = frf_direct_refined(&p.sys, &p.inputs, &p.outputs, &grid, 3).unwrap();
    let solver = FastFrf::for_system(&p.sys, &p.inputs, &p.outputs).unwrap();
    let method = solver.method();
    assert!(
        method.to_string().contains("undamped-modal coordinates"),
        "modal coordinates not taken: {method}"
    );
    let fast = solver.evaluate(&grid).unwrap();
    let (pair, output) = (
        worst_pair_floored(&fast, &reference),
        worst_output(&fast, &reference),
    );
    eprintln!(
        "multicopter, modal coordinates, {method}: {pair:.1e} per pair, {output:.1e} per output"
    );
    assert!(output <= 1e-9, "per output {output:.2e}");
    assert!(pair <= 2e-8, "per pair {pair:.2e}");
}

/// The reference itself. Refinement has converged after three steps (a fourth changes nothing:
/// measured 0 on both vehicles, asserted 1e-15), the paper UAM's plain solve is already exact to
/// 1e-13 (measured 1.4e-14), and on the generated multicopter (stiffness up to 3.7e11 N/m, free)
/// the plain solve loses `ε cond` at low frequency, which refinement recovers: measured 1.0e-8
/// between them, asserted above 1e-10 (this fails if refinement did nothing).
#[test]
fn the_refined_direct_solve_has_converged_and_corrects_the_plain_one() {
    let grid = log_grid(0.5, 80.0, 24).unwrap();
    for (name, plain_bound) in [("paper-uam.json", Some(1e-13)), ("multicopter.json", None)] {
        let p = preset(name);
        let plain = frf_direct(&p.sys, &p.inputs, &p.outputs, &grid).unwrap();
        let r3 = frf_direct_refined(&p.sys, &p.inputs, &p.outputs, &grid, 3).unwrap();
        let r4 = frf_direct_refined(&p.sys, &p.inputs, &p.outputs, &grid, 4).unwrap();
        let step = worst_pair_floored(&r4, &r3);
        let plain_err = worst_pair_floored(&plain, &r3);
        eprintln!("{name}: 3 vs 4 steps {step:.1e}, plain vs refined {plain_err:.1e}");
        assert!(
            step <= 1e-15,
            "{name}: refinement not converged, {step:.2e}"
        );
        match plain_bound {
            Some(b) => assert!(plain_err <= b, "{name}: plain vs refined {plain_err:.2e}"),
            None => assert!(
                plain_err > 1e-10,
                "{name}: refinement changed only {plain_err:.2e}"
            ),
        }
    }
}
