//! Analysis half of the dynamics core (state space, modes, FRF) on hand-built systems, each
//! checked against something independent of the code under test.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use faer::Mat;
use num_complex::Complex64;
use uam_comfort::dynamics::frf::{
    HessenbergFrf, frf_direct, frf_state_space, linear_grid, log_grid,
};
use uam_comfort::dynamics::modes::{
    ModeKind, ModeOptions, ModeWarning, damped_poles, frequency_convergence,
    max_relative_frequency_error, modal_analysis, undamped_modes,
};
use uam_comfort::dynamics::state_space::{
    AnalysisError, Axis, Input, NodeRef, Output, Quantity, build_state_space, partition,
};
use uam_comfort::dynamics::synthetic::{ChainSpec, Support, chain};
use uam_comfort::dynamics::{PartMass, SecondOrderSystem};

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

fn c(re: f64, im: f64) -> Complex64 {
    Complex64::new(re, im)
}

fn spec(masses: &[f64], k: &[f64], cdamp: &[f64], support: Support) -> ChainSpec {
    ChainSpec {
        masses_kg: masses.to_vec(),
        springs_n_m: k.to_vec(),
        dampers_n_s_m: cdamp.to_vec(),
        extra_dampers: Vec::new(),
        support,
        parts: Vec::new(),
    }
}

fn force(node: usize) -> Input {
    Input::nodal("chain", &format!("n{node}"), Axis::Z)
}

fn out(node: usize, q: Quantity) -> Output {
    Output::new("chain", &format!("n{node}"), Axis::Z, q)
}

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

/// Seat on a floor, cushion in series with the body through a massless contact node:
/// floor –(k1,c1)– seat n0 –(k2,c2)– contact n1 (massless) –(k3,c3)– pelvis n2.
fn seat_series() -> (SecondOrderSystem, [f64; 8]) {
    let p = [12.0, 55.0, 9.0e4, 400.0, 3.0e4, 900.0, 6.0e4, 1500.0];
    let [ms, mp, k1, c1, k2, c2, k3, c3] = p;
    let mut s = spec(
        &[ms, 0.0, mp],
        &[k2, k3],
        &[c2, c3],
        Support::Base {
            k_n_m: k1,
            c_n_s_m: c1,
        },
    );
    s.parts = vec!["seat".into(), "seat".into(), "pilot".into()];
    (chain(&s), p)
}

#[test]
fn sdof_force_frf_matches_closed_form() {
    // H = 1/(k − ω²m + jωc), acceleration −ω² H; 1e-12 relative (a 1×1 / 2×2 solve, rounding only).
    let (m, k, cd) = (2.0, 800.0, 4.0);
    let sys = chain(&spec(
        &[m],
        &[],
        &[],
        Support::Ground {
            k_n_m: k,
            c_n_s_m: cd,
        },
    ));
    let inputs = [force(0)];
    let outputs = [
        out(0, Quantity::Displacement),
        out(0, Quantity::Velocity),
        out(0, Quantity::Acceleration),
    ];
    let grid = linear_grid(0.0, 10.0, 101).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let mut worst = 0.0_f64;
    for (kf, &f) in grid.iter().enumerate() {
        let w = TWO_PI * f;
        let h = c(1.0, 0.0) / c(k - w * w * m, w * cd);
        let exact = [h, c(0.0, w) * h, -w * w * h];
        for (o, e) in exact.iter().enumerate() {
            if e.norm() == 0.0 {
                assert!(fast.get(kf, o, 0).norm() < 1e-15 && direct.get(kf, o, 0).norm() < 1e-15);
                continue;
            }
            worst = worst
                .max(rel(fast.get(kf, o, 0), *e))
                .max(rel(direct.get(kf, o, 0), *e));
        }
    }
    eprintln!("sdof force: worst relative error {worst:e}");
    assert!(worst < 1e-12, "worst {worst:e}");
    assert_eq!(ss.outputs[2].name, "chain/n0/az");
    assert_eq!(ss.outputs[2].unit, "m/s²");
    assert_eq!(ss.inputs[0].name, "chain/n0/fz");
    assert_eq!(ss.inputs[0].unit, "N");
}

#[test]
fn base_excited_sdof_transmissibility() {
    // T = (k + jωc)/(k − ω²m + jωc) from base to absolute acceleration; 1e-12 relative (rounding).
    let (m, k, cd) = (80.0, 5.0e4, 600.0);
    let sys = chain(&spec(
        &[m],
        &[],
        &[],
        Support::Base {
            k_n_m: k,
            c_n_s_m: cd,
        },
    ));
    let inputs = [Input::base_acceleration(&sys, 0).unwrap()];
    let outputs = [out(0, Quantity::Acceleration)];
    let grid = log_grid(0.1, 100.0, 200).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    assert_eq!(ss.inputs[0].name, "floor/uz/accel");
    assert_eq!(ss.inputs[0].unit, "m/s²");
    assert_eq!(ss.a.nrows(), 4, "x_m, v_m, x_b, v_b");
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let mut worst = 0.0_f64;
    for (kf, &f) in grid.iter().enumerate() {
        let w = TWO_PI * f;
        let t = c(k, w * cd) / c(k - w * w * m, w * cd);
        worst = worst
            .max(rel(fast.get(kf, 0, 0), t))
            .max(rel(direct.get(kf, 0, 0), t));
    }
    eprintln!("base transmissibility: worst relative error {worst:e}");
    assert!(worst < 1e-12, "worst {worst:e}");
    // 0 Hz with a base input: the base displacement ∫∫a is unbounded → typed error, no panic.
    assert!(matches!(
        frf_state_space(&ss, &[0.0]),
        Err(AnalysisError::SingularAtFrequency { .. })
    ));
    assert!(matches!(
        frf_direct(&sys, &inputs, &outputs, &[0.0]),
        Err(AnalysisError::SingularAtFrequency { .. })
    ));
}

#[test]
fn massless_series_contact_node_is_exact() {
    // Independent reference: the two spring-dampers in series through the massless node are one
    // element of impedance z2 z3/(z2 + z3); the 2-DOF closed form vs both methods, 1e-10 relative
    // (2×2 complex solves, rounding amplified by cond ≲ 1e3 near resonance).
    let (sys, [ms, mp, k1, c1, k2, c2, k3, c3]) = seat_series();
    let p = partition(&sys).unwrap();
    assert_eq!(p.massive, vec![0, 2]);
    assert_eq!(p.damped_massless, vec![1]);
    assert!(p.static_massless.is_empty());
    let inputs = [Input::base_acceleration(&sys, 0).unwrap()];
    let outputs = [
        out(0, Quantity::Acceleration),
        out(1, Quantity::Acceleration),
        out(2, Quantity::Acceleration),
    ];
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    assert_eq!(
        ss.a.nrows(),
        2 * 2 + 1 + 2,
        "no fake mass: contact node is one first-order state"
    );
    assert_eq!(
        ss.states,
        vec![
            "x:chain/n0/uz",
            "x:chain/n2/uz",
            "v:chain/n0/uz",
            "v:chain/n2/uz",
            "x:chain/n1/uz",
            "xb:floor/uz",
            "vb:floor/uz"
        ]
    );
    let grid = linear_grid(0.25, 40.0, 160).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let mut worst = 0.0_f64;
    for (kf, &f) in grid.iter().enumerate() {
        let w = TWO_PI * f;
        let (z1, z2, z3) = (c(k1, w * c1), c(k2, w * c2), c(k3, w * c3));
        let zeq = z2 * z3 / (z2 + z3);
        let a11 = z1 + zeq - w * w * ms;
        let a12 = -zeq;
        let a22 = zeq - w * w * mp;
        let det = a11 * a22 - a12 * a12;
        let t0 = a22 * z1 / det;
        let t2 = -a12 * z1 / det;
        let t1 = (z2 * t0 + z3 * t2) / (z2 + z3);
        for (o, t) in [t0, t1, t2].iter().enumerate() {
            worst = worst
                .max(rel(fast.get(kf, o, 0), *t))
                .max(rel(direct.get(kf, o, 0), *t));
        }
    }
    eprintln!("series massless contact: worst relative error {worst:e}");
    assert!(worst < 1e-10, "worst {worst:e}");
}

#[test]
fn massless_static_node_condensed_no_spurious_mode() {
    // m –k– (massless, undamped) –k– m, free-free: equivalent spring k/2, so the modes are 0 and
    // ω² = (k/2)(1/m1 + 1/m2); exactly two modes. 1e-12 relative (2×2 eigenproblem).
    let (m1, m2, k) = (3.0, 5.0, 2.0e3);
    let sys = chain(&spec(&[m1, 0.0, m2], &[k, k], &[], Support::Free));
    let p = partition(&sys).unwrap();
    assert_eq!(p.static_massless, vec![1]);
    let (modes, rigid, _) = undamped_modes(&sys, &ModeOptions::default()).unwrap();
    assert_eq!(modes.len(), 2);
    assert_eq!(rigid, 1);
    assert_eq!(modes[0].frequency_hz, 0.0);
    assert_eq!(modes[0].label, "rigid body");
    let f = ((k / 2.0) * (1.0 / m1 + 1.0 / m2)).sqrt() / TWO_PI;
    assert!((modes[1].frequency_hz - f).abs() < 1e-12 * f);
    // The massless node sits at the statics of its two springs: midpoint of its neighbours.
    let s = &modes[1].shape;
    assert!((s[1] - 0.5 * (s[0] + s[2])).abs() < 1e-12 * s[0].abs());
    // Node shapes expanded to every node (uz row).
    assert_eq!(modes[1].node_shapes.len(), 3);
    assert!((modes[1].node_shapes[1][2] - s[1]).abs() < 1e-15);
}

#[test]
fn static_node_with_load_gives_d_term_and_improper_velocity() {
    // Force on a massless, undamped node: its displacement has a feed-through D = 1/(k_a + k_b)
    // at the instant (statics), velocity needs ḟ → typed ImproperOutput.
    let (k_a, k_b) = (1.0e3, 3.0e3);
    // ground –5e3– n0 (2 kg) –k_a– n1 (massless) –k_b– n2 (1 kg); dampers only at n0 and n2.
    let mut sys2 = chain(&spec(
        &[2.0, 0.0, 1.0],
        &[k_a, k_b],
        &[],
        Support::Ground {
            k_n_m: 5e3,
            c_n_s_m: 0.0,
        },
    ));
    sys2.damping = Mat::from_fn(3, 3, |i, j| {
        if i == 0 && j == 0 {
            4.0
        } else if i == 2 && j == 2 {
            1.0
        } else {
            0.0
        }
    });
    let p = partition(&sys2).unwrap();
    assert_eq!(p.static_massless, vec![1]);
    let ss = build_state_space(&sys2, &[force(1)], &[out(1, Quantity::Displacement)]).unwrap();
    // Displacement of the loaded massless node = (f + k_a x0 + k_b x2)/(k_a + k_b): D = 1/(k_a+k_b).
    assert!((ss.d[(0, 0)] - 1.0 / (k_a + k_b)).abs() < 1e-15);
    let err = build_state_space(&sys2, &[force(1)], &[out(1, Quantity::Velocity)]).unwrap_err();
    assert!(
        matches!(err, AnalysisError::ImproperOutput { .. }),
        "{err:?}"
    );
    // Direct solve has no properness restriction and agrees with SS on the displacement.
    let grid = linear_grid(0.5, 30.0, 60).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&sys2, &[force(1)], &[out(1, Quantity::Displacement)], &grid).unwrap();
    assert!(fast.max_relative_difference(&direct) < 1e-9);
}

#[test]
fn damped_massless_node_with_load() {
    // Force at the damped massless contact node: velocity is proper (D = 1/(c2 + c3)), acceleration
    // improper; SS vs direct 1e-9 on velocity (max |ΔH| / max |H|).
    let (sys, [_, _, _, _, _, c2, _, c3]) = seat_series();
    let ss = build_state_space(
        &sys,
        &[force(1)],
        &[out(1, Quantity::Velocity), out(2, Quantity::Acceleration)],
    )
    .unwrap();
    assert!((ss.d[(0, 0)] - 1.0 / (c2 + c3)).abs() < 1e-15);
    let e = build_state_space(&sys, &[force(1)], &[out(1, Quantity::Acceleration)]).unwrap_err();
    assert_eq!(
        e,
        AnalysisError::ImproperOutput {
            output: "chain/n1/az".into(),
            input: "chain/n1/fz".into()
        }
    );
    let grid = linear_grid(0.5, 50.0, 100).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(
        &sys,
        &[force(1)],
        &[out(1, Quantity::Velocity), out(2, Quantity::Acceleration)],
        &grid,
    )
    .unwrap();
    let d = fast.max_relative_difference(&direct);
    assert!(d < 1e-9, "{d:e}");
}

/// 3 masses + a massless damped node, non-proportional damping (an extra damper n0–n3), grounded.
fn nonprop() -> SecondOrderSystem {
    let mut s = spec(
        &[1.5, 2.0, 0.0, 0.8],
        &[4.0e3, 2.5e3, 6.0e3],
        &[2.0, 0.0, 30.0],
        Support::Ground {
            k_n_m: 8.0e3,
            c_n_s_m: 1.0,
        },
    );
    s.extra_dampers = vec![(0, 3, 12.0)];
    chain(&s)
}

#[test]
fn fast_vs_direct_nonproportional_massless_and_free_free() {
    // Verification measure of the issue: max |ΔH| / max |H| over grid and pairs < 1e-9.
    let sys = nonprop();
    let inputs = [
        force(0),
        force(3),
        Input::combination(
            "thrust",
            "N",
            vec![
                (NodeRef::new("chain", "n1"), [0.0, 0.0, 0.7, 0.0, 0.0, 0.0]),
                (NodeRef::new("chain", "n3"), [0.0, 0.0, 0.3, 0.0, 0.0, 0.0]),
            ],
        ),
    ];
    let outputs = [
        out(0, Quantity::Acceleration),
        out(1, Quantity::Displacement),
        out(2, Quantity::Velocity),
        out(3, Quantity::Acceleration),
    ];
    let grid = linear_grid(0.0, 60.0, 400).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let d = fast.max_relative_difference(&direct);
    eprintln!("fast vs direct, non-proportional + massless: {d:e}");
    assert!(d < 1e-9, "non-proportional + massless: {d:e}");

    // Free-free chain (rigid-body mode: A defective, Jordan block at 0), ω > 0.
    let mut s = spec(
        &[1.0, 2.0, 0.5, 1.2],
        &[1.0e3, 3.0e3, 2.0e3],
        &[0.5, 2.0, 1.0],
        Support::Free,
    );
    s.extra_dampers = vec![(0, 2, 4.0)];
    let free = chain(&s);
    let inputs = [force(0), force(3)];
    let outputs = [
        out(0, Quantity::Acceleration),
        out(3, Quantity::Acceleration),
        out(1, Quantity::Velocity),
    ];
    let grid = log_grid(0.05, 50.0, 300).unwrap();
    let ss = build_state_space(&free, &inputs, &outputs).unwrap();
    let fast = frf_state_space(&ss, &grid).unwrap();
    let direct = frf_direct(&free, &inputs, &outputs, &grid).unwrap();
    let d = fast.max_relative_difference(&direct);
    eprintln!("fast vs direct, free-free: {d:e}");
    assert!(d < 1e-9, "free-free: {d:e}");
    // Free body at 0 Hz: rigid-body displacement unbounded → typed error from both.
    assert!(matches!(
        frf_state_space(&ss, &[0.0]),
        Err(AnalysisError::SingularAtFrequency { .. })
    ));
    assert!(matches!(
        frf_direct(&free, &inputs, &outputs, &[0.0]),
        Err(AnalysisError::SingularAtFrequency { .. })
    ));
}

#[test]
fn combination_input_is_the_weighted_sum() {
    // Linearity: H(0.7 f1 + 0.3 f3) = 0.7 H(f1) + 0.3 H(f3); 1e-13 relative (one extra rounding).
    let sys = nonprop();
    let comb = Input::combination(
        "thrust",
        "N",
        vec![
            (NodeRef::new("chain", "n1"), [0.0, 0.0, 0.7, 0.0, 0.0, 0.0]),
            (NodeRef::new("chain", "n3"), [0.0, 0.0, 0.3, 0.0, 0.0, 0.0]),
        ],
    );
    let grid = linear_grid(1.0, 40.0, 50).unwrap();
    let outputs = [out(0, Quantity::Acceleration)];
    let ss = build_state_space(&sys, &[comb, force(1), force(3)], &outputs).unwrap();
    let h = frf_state_space(&ss, &grid).unwrap();
    for k in 0..grid.len() {
        let sum = h.get(k, 0, 1) * 0.7 + h.get(k, 0, 2) * 0.3;
        assert!(rel(h.get(k, 0, 0), sum) < 1e-13);
    }
}

#[test]
fn reciprocity_force_displacement_and_acceleration() {
    // Maxwell-Betti: symmetric M, C, K ⇒ H_ij = H_ji for collocated-type force/displacement and
    // force/acceleration pairs; 1e-10 relative (two independent solves, rounding × cond).
    let sys = nonprop();
    let grid = linear_grid(0.5, 50.0, 120).unwrap();
    for q in [Quantity::Displacement, Quantity::Acceleration] {
        let ss = build_state_space(&sys, &[force(0), force(3)], &[out(0, q), out(3, q)]).unwrap();
        let h = frf_state_space(&ss, &grid).unwrap();
        let hd = frf_direct(&sys, &[force(0), force(3)], &[out(0, q), out(3, q)], &grid).unwrap();
        for k in 0..grid.len() {
            assert!(rel(h.get(k, 0, 1), h.get(k, 1, 0)) < 1e-10);
            assert!(rel(hd.get(k, 0, 1), hd.get(k, 1, 0)) < 1e-10);
        }
    }
}

#[test]
fn exactly_on_undamped_pole_is_a_typed_error() {
    // k = (2π)², m = 1: the pole is at exactly 1 Hz; both methods report SingularAtFrequency.
    let k = TWO_PI * TWO_PI;
    let sys = chain(&spec(
        &[1.0],
        &[],
        &[],
        Support::Ground {
            k_n_m: k,
            c_n_s_m: 0.0,
        },
    ));
    let inputs = [force(0)];
    let outputs = [out(0, Quantity::Acceleration)];
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    assert_eq!(
        frf_state_space(&ss, &[0.5, 1.0]).unwrap_err(),
        AnalysisError::SingularAtFrequency { freq_hz: 1.0 }
    );
    assert_eq!(
        frf_direct(&sys, &inputs, &outputs, &[0.5, 1.0]).unwrap_err(),
        AnalysisError::SingularAtFrequency { freq_hz: 1.0 }
    );
    let modal = uam_comfort::dynamics::frf::ModalFrf::new(&ss, 1e6).unwrap();
    assert_eq!(
        modal.evaluate(&[0.5, 1.0]).unwrap_err(),
        AnalysisError::SingularAtFrequency { freq_hz: 1.0 }
    );
    // Off the pole it is finite.
    assert!(HessenbergFrf::new(&ss).unwrap().evaluate(&[0.999]).is_ok());
}

#[test]
fn free_free_chain_modes_closed_form() {
    // Three equal masses, equal springs, free-free: ω² = 0, k/m, 3k/m; 1e-12 relative.
    let (m, k) = (2.0, 5.0e3);
    let sys = chain(&spec(&[m, m, m], &[k, k], &[1.0, 1.0], Support::Free));
    let opts = ModeOptions {
        expected_rigid_body_modes: Some(1),
        ..Default::default()
    };
    let ma = modal_analysis(&sys, &opts).unwrap();
    assert_eq!(ma.rigid_body_count, 1);
    assert!(ma.warnings.is_empty());
    let f = [0.0, (k / m).sqrt() / TWO_PI, (3.0 * k / m).sqrt() / TWO_PI];
    for (mode, fe) in ma.modes.iter().zip(f) {
        assert!(
            (mode.frequency_hz - fe).abs() <= 1e-12 * fe,
            "{} vs {fe}",
            mode.frequency_hz
        );
    }
    // Mass-normalised, K-orthogonal: φᵀMφ = 1, φᵀKφ = ω² (1e-12 relative: rounding).
    for mode in &ma.modes {
        let phi = &mode.shape;
        let mm: f64 = (0..3).map(|i| m * phi[i] * phi[i]).sum();
        assert!((mm - 1.0).abs() < 1e-12);
        let kk: f64 = (0..3)
            .map(|i| {
                (0..3)
                    .map(|j| phi[i] * sys.stiffness[(i, j)] * phi[j])
                    .sum::<f64>()
            })
            .sum();
        let w2 = (TWO_PI * mode.frequency_hz).powi(2);
        assert!((kk - w2).abs() < 1e-9 * (k / m), "{kk} {w2}");
    }
    // Mechanism detection: expecting 0 rigid-body modes (grounded) → warning naming the part.
    let opts0 = ModeOptions {
        expected_rigid_body_modes: Some(0),
        ..Default::default()
    };
    let ma0 = modal_analysis(&sys, &opts0).unwrap();
    match &ma0.warnings[..] {
        [
            ModeWarning::Mechanism {
                zero_modes: 1,
                expected: 0,
                parts,
                ..
            },
        ] => {
            assert_eq!(parts[0].0, "chain");
            assert!(
                (parts[0].1 - 1.0).abs() < 1e-12,
                "shares of one zero mode sum to 1"
            );
        }
        w => panic!("{w:?}"),
    }
}

#[test]
fn damped_poles_are_roots_of_the_quadratic_problem() {
    // Independent: det(λ²M + λC + K) = 0 at each pole (non-proportional, massless damped node);
    // the determinant is evaluated in the original coordinates (4×4 complex LU), relative to the
    // product of the diagonal magnitudes, < 1e-9 (eigenvalue rounding × condition).
    let sys = nonprop();
    let poles = damped_poles(&sys).unwrap();
    // 3 masses → 3 oscillatory pairs; the massless damped node → one real pole. 7 states.
    assert_eq!(poles.iter().filter(|p| p.oscillatory).count(), 3);
    assert_eq!(poles.iter().filter(|p| !p.oscillatory).count(), 1);
    for p in &poles {
        let l = p.eigenvalue;
        let n = 4;
        let q = Mat::<Complex64>::from_fn(n, n, |i, j| {
            l * l * sys.mass[(i, j)] + l * sys.damping[(i, j)] + sys.stiffness[(i, j)]
        });
        let lu = q.partial_piv_lu();
        let u = lu.U();
        let det: f64 = (0..n).map(|i| u[(i, i)].norm()).product();
        let scale: f64 = (0..n)
            .map(|i| (0..n).map(|j| q[(i, j)].norm()).fold(0.0, f64::max))
            .product();
        assert!(det / scale < 1e-9, "pole {l}: {:e}", det / scale);
        assert!((p.frequency_hz - l.norm() / TWO_PI).abs() < 1e-12 * p.frequency_hz);
        assert!((p.damping_ratio + l.re / l.norm()).abs() < 1e-14);
    }
    // Matching: each elastic mode got a damping ratio in (0, 1).
    let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    assert_eq!(ma.modes.len(), 3);
    for m in &ma.modes {
        let z = m.damping_ratio.unwrap();
        assert!(z > 0.0 && z < 1.0);
    }
}

#[test]
fn sdof_damped_pole_closed_form() {
    // λ = −ζω ± jω√(1−ζ²): frequency |λ|/2π = ω/2π, ratio ζ = c/(2√(km)); 1e-12 relative.
    let (m, k, cd) = (3.0, 1.2e4, 24.0);
    let sys = chain(&spec(
        &[m],
        &[],
        &[],
        Support::Ground {
            k_n_m: k,
            c_n_s_m: cd,
        },
    ));
    let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    let w = (k / m).sqrt();
    let zeta = cd / (2.0 * (k * m).sqrt());
    let mode = &ma.modes[0];
    assert!((mode.frequency_hz - w / TWO_PI).abs() < 1e-12 * w);
    assert!((mode.damping_ratio.unwrap() - zeta).abs() < 1e-12);
    assert!((mode.pole_natural_frequency_hz.unwrap() - w / TWO_PI).abs() < 1e-12 * w);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    assert!((mode.damped_frequency_hz.unwrap() - wd / TWO_PI).abs() < 1e-12 * w);
    assert!(!mode.overdamped() && (mode.pole_share.unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn overdamped_sdof_has_two_real_poles_and_no_damped_frequency() {
    // ζ = 1.5: λ = −ω(ζ ∓ √(ζ²−1)) (closed form), ζ and ω_n recovered from the two real poles,
    // no damped frequency; 1e-10 relative (eigenvalue rounding).
    let (m, k) = (3.0_f64, 1.2e4_f64);
    let w = (k / m).sqrt();
    let zeta = 1.5_f64;
    let sys = chain(&spec(
        &[m],
        &[],
        &[],
        Support::Ground {
            k_n_m: k,
            c_n_s_m: 2.0 * zeta * w * m,
        },
    ));
    let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    let mode = &ma.modes[0];
    assert!(mode.overdamped() && mode.damped_frequency_hz.is_none() && mode.pole.is_none());
    let [a, b] = mode.overdamped_poles.unwrap();
    let root = (zeta * zeta - 1.0).sqrt();
    assert!((a + w * (zeta + root)).abs() < 1e-10 * w, "{a}");
    assert!((b + w * (zeta - root)).abs() < 1e-10 * w, "{b}");
    assert!((mode.damping_ratio.unwrap() - zeta).abs() < 1e-10);
    assert!((mode.pole_natural_frequency_hz.unwrap() - w / TWO_PI).abs() < 1e-10 * w);
}

/// The Wan & Schimmels (1995) 4-DOF seated occupant (masses, springs, dampers of its Table 3) on
/// a rigid floor, hand-assembled here, with its damping scaled by `c_scale`.
fn wan_schimmels_on_the_floor(c_scale: f64) -> SecondOrderSystem {
    // 0 pelvis, 1 viscera, 2 chest, 3 head
    let masses = [36.0, 5.5, 15.0, 4.17];
    let links = [
        (0, 1, 20_000.0, 330.0),
        (1, 2, 10_000.0, 200.0),
        (2, 3, 134_400.0, 250.0),
        (0, 2, 192_000.0, 909.09),
    ];
    let (k1, c1) = (49_341.6, 2475.0);
    let n = 4;
    let mass = Mat::from_fn(n, n, |i, j| if i == j { masses[i] } else { 0.0 });
    let mut k = Mat::<f64>::zeros(n, n);
    let mut c = Mat::<f64>::zeros(n, n);
    k[(0, 0)] += k1;
    c[(0, 0)] += c_scale * c1;
    for (a, b, kk, cc) in links {
        for (i, j, sgn) in [(a, a, 1.0), (b, b, 1.0), (a, b, -1.0), (b, a, -1.0)] {
            k[(i, j)] += sgn * kk;
            c[(i, j)] += sgn * c_scale * cc;
        }
    }
    let names = ["pelvis", "viscera", "chest", "head"];
    let parts = (0..n)
        .map(|p| {
            let mp = Mat::from_fn(n, n, |i, j| if i == p && j == p { masses[p] } else { 0.0 });
            (
                format!("pilot/{}", names[p]),
                uam_comfort::dynamics::PartMass::full(mp),
            )
        })
        .collect();
    SecondOrderSystem {
        mass,
        damping: c,
        stiffness: k,
        coords: Vec::new(),
        mass_by_part: parts,
        nodes: Vec::new(),
        base: None,
    }
}

#[test]
fn poles_pair_with_modes_as_the_damping_continuation_says() {
    // Independent check of the pairing: grow the damping from 0 (where mode k's pole is jω_k,
    // closed form) to its value in 4000 steps, following every pole to its nearest successor;
    // the pole reached from jω_k is mode k's. The paired pole (or, once a pair has met on the
    // real axis, one of the mode's two real poles) must be that pole, to 1e-6 relative (the step
    // size bounds the tracking error far below the pole spacing). Heavily damped occupants:
    // Table 3 damping ×1 (ζ up to 0.72) and ×1.3 (ζ up to 0.97). Beyond about ×1.5 the real
    // poles of two different modes meet again and leave the axis as a new pair, so a
    // continuation no longer says whose pole is whose (the eigenvector share still does).
    for c_scale in [1.0, 1.3] {
        let sys = wan_schimmels_on_the_floor(c_scale);
        let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
        let mut tracked: Vec<Complex64> = ma
            .modes
            .iter()
            .map(|m| Complex64::new(0.0, TWO_PI * m.frequency_hz))
            .collect();
        let steps = 4000;
        for s in 1..=steps {
            let t = s as f64 / steps as f64;
            let mut st = sys.clone();
            st.damping = Mat::from_fn(4, 4, |i, j| t * sys.damping[(i, j)]);
            let poles: Vec<Complex64> = damped_poles(&st)
                .unwrap()
                .iter()
                .map(|p| p.eigenvalue)
                .collect();
            let mut used = vec![false; poles.len()];
            for p in tracked.iter_mut() {
                let j = (0..poles.len())
                    .filter(|&j| !used[j])
                    .min_by(|&a, &b| (poles[a] - *p).norm().total_cmp(&(poles[b] - *p).norm()))
                    .unwrap();
                used[j] = true;
                *p = poles[j];
            }
        }
        let mut overdamped = 0;
        for (m, p) in ma.modes.iter().zip(&tracked) {
            eprintln!(
                "c×{c_scale} {} {:.3} Hz: pole {:?}, real poles {:?}, share {:?}; continuation {p}",
                m.label, m.frequency_hz, m.pole, m.overdamped_poles, m.pole_share
            );
        }
        for (m, p) in ma.modes.iter().zip(&tracked) {
            let scale = p.norm();
            match (m.pole, m.overdamped_poles) {
                (Some(q), None) => assert!(
                    (q - p).norm() < 1e-6 * scale,
                    "c×{c_scale}, {} ({:.3} Hz): paired {q}, continuation {p}",
                    m.label,
                    m.frequency_hz
                ),
                (None, Some([a, b])) => {
                    overdamped += 1;
                    assert!(
                        p.im.abs() < 1e-6 * scale
                            && ((p.re - a).abs() < 1e-6 * scale || (p.re - b).abs() < 1e-6 * scale),
                        "c×{c_scale}, {}: overdamped {a}, {b}; continuation {p}",
                        m.label
                    );
                }
                other => panic!("c×{c_scale}, {}: {other:?}", m.label),
            }
        }
        eprintln!("c×{c_scale}: {overdamped} overdamped modes");
    }
}

#[test]
fn labels_from_kinetic_energy() {
    // Seat (stiff, light) under a pilot (soft, heavy): the low mode is the pilot bouncing on the
    // cushion, the high one the seat; shares checked against the closed-form 2-DOF shape.
    let (ms, mp, ks, kp) = (10.0, 70.0, 4.0e5, 4.0e4);
    let mut s = spec(
        &[ms, mp],
        &[kp],
        &[],
        Support::Ground {
            k_n_m: ks,
            c_n_s_m: 0.0,
        },
    );
    s.parts = vec!["seat".into(), "pilot".into()];
    let sys = chain(&s);
    let ma = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    // Closed form: det([ks+kp − λms, −kp; −kp, kp − λmp]) = 0; shape x1/x0 = (ks + kp − λ ms)/kp.
    let a = ms * mp;
    let b = -((ks + kp) * mp + kp * ms);
    let cc = ks * kp;
    let disc = (b * b - 4.0 * a * cc).sqrt();
    for (mode, lam) in ma
        .modes
        .iter()
        .zip([(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)])
    {
        let r = (ks + kp - lam * ms) / kp;
        let e_seat = ms / (ms + mp * r * r);
        let got = mode
            .energy_fraction
            .iter()
            .find(|(p, _)| p == "seat")
            .unwrap()
            .1;
        // 1e-10 absolute: the symmetric eigensolver's vectors vs the closed form.
        assert!((got - e_seat).abs() < 1e-10, "{got} {e_seat}");
        let total: f64 = mode.energy_fraction.iter().map(|(_, e)| e).sum();
        assert!((total - 1.0).abs() < 1e-12);
    }
    assert_eq!(ma.modes[0].label, "pilot");
    assert_eq!(ma.modes[1].label, "seat");
}

#[test]
fn mode_count_quality_figure() {
    // Guyan reduction (a Rayleigh-Ritz projection) of a 6-mass chain onto 3 masters: reduced
    // frequencies are upper bounds, so every relative error is ≥ 0, and they vanish when nothing
    // is dropped. The reduction is done here by hand, independent of the code under test.
    let n = 6;
    let full = chain(&spec(
        &[1.0, 1.3, 0.7, 1.1, 0.9, 1.2],
        &[2e3, 3e3, 2.5e3, 1.8e3, 2.2e3],
        &[],
        Support::Ground {
            k_n_m: 4e3,
            c_n_s_m: 0.0,
        },
    ));
    let masters = [0usize, 2, 4];
    let slaves = [1usize, 3, 5];
    let kss = Mat::from_fn(3, 3, |i, j| full.stiffness[(slaves[i], slaves[j])]);
    let ksm = Mat::from_fn(3, 3, |i, j| full.stiffness[(slaves[i], masters[j])]);
    let g = kss.partial_piv_lu().solve(&ksm);
    use faer::linalg::solvers::Solve;
    let t = Mat::from_fn(n, 3, |i, j| {
        if let Some(p) = masters.iter().position(|&m| m == i) {
            if p == j { 1.0 } else { 0.0 }
        } else {
            let s = slaves.iter().position(|&s| s == i).unwrap();
            -g[(s, j)]
        }
    });
    let mut red = chain(&spec(&[1.0, 1.0, 1.0], &[1.0, 1.0], &[], Support::Free));
    red.mass = t.transpose() * &full.mass * &t;
    red.stiffness = t.transpose() * &full.stiffness * &t;
    red.mass_by_part = vec![("chain".into(), PartMass::full(red.mass.clone()))];
    let opts = ModeOptions::default();
    let (mf, _, _) = undamped_modes(&full, &opts).unwrap();
    let (mr, _, _) = undamped_modes(&red, &opts).unwrap();
    let errs = frequency_convergence(&mr, &mf, 3);
    assert_eq!(errs.len(), 3);
    for e in &errs {
        assert!(
            e.relative_error >= -1e-12,
            "Rayleigh-Ritz upper bound: {e:?}"
        );
        assert!(
            (e.relative_error - (e.reduced_hz - e.reference_hz) / e.reference_hz).abs() < 1e-15
        );
    }
    assert!(
        max_relative_frequency_error(&errs) > 1e-4,
        "3 of 6 DOFs dropped: visible error"
    );
    let same = frequency_convergence(&mf, &mf, 6);
    assert_eq!(max_relative_frequency_error(&same), 0.0);
}

#[test]
fn typed_errors_for_bad_models() {
    // Massless, undamped node with no stiffness (a dangling node): mechanism named.
    let mut sys = chain(&spec(
        &[1.0, 0.0],
        &[0.0],
        &[],
        Support::Ground {
            k_n_m: 1e3,
            c_n_s_m: 1.0,
        },
    ));
    let e = build_state_space(&sys, &[force(0)], &[out(0, Quantity::Acceleration)]).unwrap_err();
    assert_eq!(
        e,
        AnalysisError::MasslessMechanism {
            coords: vec!["chain/n1/uz".into()]
        }
    );
    // Unknown node.
    sys.stiffness[(1, 1)] = 1.0;
    let e = build_state_space(&sys, &[Input::nodal("chain", "nope", Axis::Z)], &[]).unwrap_err();
    assert!(matches!(e, AnalysisError::UnknownNode { .. }));
    // Base input without a base.
    assert!(Input::base_acceleration(&sys, 0).is_err());
    // Log grid needs f_min > 0.
    assert!(log_grid(0.0, 10.0, 5).is_err());
}

#[test]
fn modal_fast_path_and_fallback() {
    // Non-defective A (grounded, non-proportional, massless node): modal diagonalisation agrees
    // with the direct solve to 1e-9 (max |ΔH| / max |H|); a free-free chain (Jordan block at 0)
    // has a defective A, whose rigid-body block the modal path splits off and solves in closed
    // form, to the same bound.
    use uam_comfort::dynamics::frf::{FastMethod, ModalFrf, frf_fast};
    let sys = nonprop();
    let inputs = [force(0), force(3)];
    let outputs = [
        out(0, Quantity::Acceleration),
        out(2, Quantity::Velocity),
        out(3, Quantity::Displacement),
    ];
    let grid = linear_grid(0.0, 60.0, 400).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let modal = ModalFrf::new(&ss, 1e6).unwrap();
    let h = modal.evaluate(&grid).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let d = h.max_relative_difference(&direct);
    eprintln!("modal vs direct: {d:e} (cond V = {:e})", modal.condition);
    assert!(d < 1e-9, "{d:e}");
    let (_, method) = frf_fast(&ss, &grid).unwrap();
    assert!(matches!(
        method,
        FastMethod::Modal {
            rigid_states: 0,
            ..
        }
    ));

    let free = chain(&spec(
        &[1.0, 2.0, 0.5],
        &[1.0e3, 3.0e3],
        &[0.5, 2.0],
        Support::Free,
    ));
    let ss = build_state_space(&free, &[force(0)], &[out(2, Quantity::Acceleration)]).unwrap();
    let grid = log_grid(0.1, 30.0, 50).unwrap();
    let (h, method) = frf_fast(&ss, &grid).unwrap();
    // The free chain's Jordan block at 0 is split off in closed form (one rigid-body motion:
    // a block of 2), so the modal path applies.
    assert!(
        matches!(
            method,
            FastMethod::Modal {
                rigid_states: 2,
                ..
            }
        ),
        "{method:?}"
    );
    let direct = frf_direct(&free, &[force(0)], &[out(2, Quantity::Acceleration)], &grid).unwrap();
    assert!(h.max_relative_difference(&direct) < 1e-9);
}

#[test]
fn mechanism_names_the_unconnected_part_and_labels_order() {
    // A grounded "airframe" mass plus an unconnected "seat" mass: one zero mode, all of its
    // kinetic energy in "seat" (share 1 to rounding, 1e-12).
    use uam_comfort::dynamics::modes::label_from_shares;
    let mut s = spec(
        &[10.0, 2.0],
        &[0.0],
        &[],
        Support::Ground {
            k_n_m: 1e4,
            c_n_s_m: 0.0,
        },
    );
    s.parts = vec!["airframe".into(), "seat".into()];
    let sys = chain(&s);
    let opts = ModeOptions {
        expected_rigid_body_modes: Some(0),
        ..Default::default()
    };
    let ma = modal_analysis(&sys, &opts).unwrap();
    // the free seat is no rigid-body motion of the model (the airframe is grounded): a mechanism
    assert_eq!((ma.rigid_body_count, ma.zero_mode_count), (0, 1));
    assert_eq!(ma.modes[0].kind, ModeKind::Mechanism);
    assert_eq!(ma.modes[0].label, "mechanism: seat");
    match &ma.warnings[..] {
        [ModeWarning::Mechanism { parts, .. }] => {
            assert_eq!(parts[0].0, "seat");
            assert!((parts[0].1 - 1.0).abs() < 1e-12);
            assert!(parts[1].1.abs() < 1e-12);
        }
        w => panic!("{w:?}"),
    }
    assert_eq!(ma.modes[1].label, "airframe");
    // Label rule: shares ≥ 25 % in descending order; else the largest.
    let shares = vec![
        ("wing_left".to_string(), 0.3),
        ("airframe".to_string(), 0.6),
        ("pilot".to_string(), 0.1),
    ];
    assert_eq!(label_from_shares(&shares, 0.25), "airframe + wing_left");
    let flat = vec![("a".to_string(), 0.2), ("b".to_string(), 0.24)];
    assert_eq!(label_from_shares(&flat, 0.25), "b");
    // Sub-parts count toward their component: the wing's 0.4 outweighs the airframe's 0.3, no
    // wing sub-part holds half of it; the pilot's dominant body part (0.2 of 0.25) is named.
    let parts = vec![
        ("airframe".to_string(), 0.3),
        ("wing_left".to_string(), 0.05),
        ("wing_left/engine_outer".to_string(), 0.17),
        ("wing_left/engine_inner".to_string(), 0.18),
        ("pilot/pelvis".to_string(), 0.2),
        ("pilot/chest".to_string(), 0.05),
    ];
    assert_eq!(
        label_from_shares(&parts, 0.25),
        "wing_left + airframe + pilot (pelvis)"
    );
    // A symmetric pair differing by round-off only is named in alphabetical order, whichever side
    // the last bits favour (the browser and the CLI must agree).
    for eps in [1e-12, -1e-12] {
        let pair = vec![
            ("wing_right".to_string(), 0.5 + eps),
            ("wing_left".to_string(), 0.5 - eps),
        ];
        assert_eq!(label_from_shares(&pair, 0.25), "wing_left + wing_right");
    }
}

/// Two 6-DOF bodies at the same point joined by translational and rotational spring-dampers
/// (different per axis: non-proportional), free in space: six rigid-body modes.
fn free_two_body() -> SecondOrderSystem {
    use uam_comfort::dynamics::{CoordLabel, NodeRecovery};
    let n = 12;
    let m_a = [50.0, 50.0, 50.0, 4.0, 6.0, 8.0];
    let m_b = [10.0, 10.0, 10.0, 0.5, 0.7, 0.9];
    let k = [1e5, 2e5, 3e5, 1e4, 2e4, 3e4];
    let cd = [50.0, 10.0, 80.0, 2.0, 5.0, 1.0];
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut stiffness = Mat::<f64>::zeros(n, n);
    let mut damping = Mat::<f64>::zeros(n, n);
    let (mut ma, mut mb) = (Mat::<f64>::zeros(n, n), Mat::<f64>::zeros(n, n));
    for a in 0..6 {
        mass[(a, a)] = m_a[a];
        mass[(6 + a, 6 + a)] = m_b[a];
        ma[(a, a)] = m_a[a];
        mb[(6 + a, 6 + a)] = m_b[a];
        for (i, j, s) in [
            (a, a, 1.0),
            (6 + a, 6 + a, 1.0),
            (a, 6 + a, -1.0),
            (6 + a, a, -1.0),
        ] {
            stiffness[(i, j)] += s * k[a];
            damping[(i, j)] += s * cd[a];
        }
    }
    let node = |name: &str, off: usize| NodeRecovery {
        component: "vehicle".into(),
        node: name.into(),
        position_m: [0.0; 3],
        from_coords: Mat::from_fn(6, n, |r, c| if c == off + r { 1.0 } else { 0.0 }),
        active: [true; 6],
    };
    SecondOrderSystem {
        mass,
        damping,
        stiffness,
        coords: (0..n)
            .map(|i| CoordLabel {
                component: "vehicle".into(),
                description: format!("dof{i}"),
            })
            .collect(),
        mass_by_part: vec![
            ("airframe".into(), PartMass::full(ma)),
            ("seat".into(), PartMass::full(mb)),
        ],
        nodes: vec![node("cg", 0), node("seat", 6)],
        base: None,
    }
}

#[test]
fn free_vehicle_six_rigid_body_modes_and_defective_frf() {
    // Six zero modes (counted, 0 Hz, "rigid body"), no warning when 6 are expected; elastic
    // ω² = k (1/m_a + 1/m_b) per axis (1e-10 relative); Hessenberg vs direct on the defective A
    // (six Jordan blocks at 0) below 1e-9 (max |ΔH| / max |H|).
    let sys = free_two_body();
    let opts = ModeOptions {
        expected_rigid_body_modes: Some(6),
        ..Default::default()
    };
    let ma = modal_analysis(&sys, &opts).unwrap();
    assert_eq!(ma.rigid_body_count, 6);
    assert!(ma.warnings.is_empty());
    assert!(
        ma.modes[..6]
            .iter()
            .all(|m| m.frequency_hz == 0.0 && m.label == "rigid body")
    );
    let m_a: [f64; 6] = [50.0, 50.0, 50.0, 4.0, 6.0, 8.0];
    let m_b: [f64; 6] = [10.0, 10.0, 10.0, 0.5, 0.7, 0.9];
    let k: [f64; 6] = [1e5, 2e5, 3e5, 1e4, 2e4, 3e4];
    let mut expected: Vec<f64> = (0..6)
        .map(|a| (k[a] * (1.0 / m_a[a] + 1.0 / m_b[a])).sqrt() / TWO_PI)
        .collect();
    expected.sort_by(f64::total_cmp);
    for (m, f) in ma.modes[6..].iter().zip(expected) {
        assert!(
            (m.frequency_hz - f).abs() < 1e-10 * f,
            "{} vs {f}",
            m.frequency_hz
        );
        assert_eq!(
            m.label, "seat",
            "the light body carries most of the elastic kinetic energy"
        );
    }
    let inputs = [
        Input::nodal("vehicle", "cg", Axis::Z),
        Input::nodal("vehicle", "seat", Axis::Ry),
    ];
    let outputs = [
        Output::acceleration("vehicle", "seat", Axis::Z),
        Output::acceleration("vehicle", "cg", Axis::Z),
        Output::new("vehicle", "seat", Axis::Ry, Quantity::Acceleration),
    ];
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    assert_eq!(ss.outputs[2].name, "vehicle/seat/ary");
    assert_eq!(ss.inputs[1].name, "vehicle/seat/my");
    assert_eq!(ss.inputs[1].unit, "N m");
    let grid = log_grid(0.1, 200.0, 300).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let (fast, method) = uam_comfort::dynamics::frf::frf_fast(&ss, &grid).unwrap();
    assert!(
        matches!(
            method,
            uam_comfort::dynamics::frf::FastMethod::Modal {
                rigid_states: 12,
                ..
            }
        ),
        "{method:?}"
    );
    let d = fast.max_relative_difference(&direct);
    eprintln!("free vehicle, modal (rigid block closed form) vs direct: {d:e}");
    assert!(d < 1e-9, "{d:e}");
}

#[test]
fn a_free_system_without_nodes_takes_the_expected_rigid_count() {
    // Two free masses joined by a spring, no node geometry: the model cannot say which zero mode
    // is a rigid motion, so the caller's count (1) is taken; without it the zero mode is reported
    // as unexplained (mechanism), never silently as rigid. Elastic ω² = k (1/m₁ + 1/m₂), 1e-12.
    let (m1, m2, k) = (2.0_f64, 3.0_f64, 600.0_f64);
    let mass = Mat::from_fn(2, 2, |i, j| if i == j { [m1, m2][i] } else { 0.0 });
    let stiffness = Mat::from_fn(2, 2, |i, j| if i == j { k } else { -k });
    let sys = SecondOrderSystem {
        mass: mass.clone(),
        damping: Mat::zeros(2, 2),
        stiffness,
        coords: Vec::new(),
        mass_by_part: vec![("all".into(), uam_comfort::dynamics::PartMass::full(mass))],
        nodes: Vec::new(),
        base: None,
    };
    let given = ModeOptions {
        expected_rigid_body_modes: Some(1),
        ..Default::default()
    };
    let ma = modal_analysis(&sys, &given).unwrap();
    assert_eq!((ma.rigid_body_count, ma.zero_mode_count), (1, 1));
    assert!(ma.warnings.is_empty() && ma.modes[0].label == "rigid body");
    let w = (k * (1.0 / m1 + 1.0 / m2)).sqrt() / TWO_PI;
    assert!((ma.modes[1].frequency_hz - w).abs() < 1e-12 * w);
    let unknown = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    assert_eq!(unknown.modes[0].kind, ModeKind::Mechanism);
    assert_eq!(unknown.warnings.len(), 1);
}
