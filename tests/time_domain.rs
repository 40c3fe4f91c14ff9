//! Time-domain solver (`dynamics::time_response`) against independent references: scipy's
//! `lsim` and `solve_ivp` (tests/fixtures/time/gen.py), the frequency response with the exact
//! effect of the first-order hold, superposition, and the schedule's loads against the
//! frequency-domain load lines.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use faer::Mat;
use num_complex::Complex64;
use std::f64::consts::PI;
use uam_comfort::analyses::schedule::{LoadHistory, ScheduleSpec, parse_schedule};
use uam_comfort::analyses::transient::ScheduleInputs;
use uam_comfort::dynamics::diagnostics::load_and_assemble;
use uam_comfort::dynamics::frf::frf_fast;
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::{
    Partition, Signal, StateLayout, StateSpace, build_state_space,
};
use uam_comfort::dynamics::time_response::{discretise_foh, simulate};

fn scenario_ss(name: &str) -> (StateSpace, uam_comfort::dynamics::SecondOrderSystem) {
    let text = std::fs::read_to_string(format!("assets/scenarios/{name}.json")).unwrap();
    let (spec, asm, _) = load_and_assemble(&text).unwrap();
    let sys = asm.system;
    let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input).unwrap();
    let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output).unwrap();
    (build_state_space(&sys, &inputs, &outputs).unwrap(), sys)
}

/// Runs `ss` at `fs` over `n` samples with input `u(t)` (one function per input).
fn run(ss: &StateSpace, fs: f64, n: usize, u: &dyn Fn(f64, &mut [f64])) -> Vec<Vec<f64>> {
    let d = discretise_foh(ss, fs).unwrap();
    let mut out = Vec::with_capacity(n);
    simulate(&d, 0.0, n, u, |_, _, y| out.push(y.to_vec())).unwrap();
    out
}

fn read_csv(path: &str) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// The seat rig (base acceleration in, absolute accelerations out) driven by a 0.5 → 20 Hz
/// chirp at 200 Hz equals scipy.signal.lsim with linear input interpolation (the same
/// first-order hold, an independent implementation) at every stored sample to 1e-9 of the
/// output's peak (rounding and scipy's own, unbalanced, expm; measured 2.4e-11).
#[test]
fn seat_rig_chirp_matches_scipy_lsim() {
    let (ss, _) = scenario_ss("seat-rig");
    let reference = read_csv("tests/fixtures/time/lsim-chirp.csv");
    let (fs, dur, f0, f1) = (200.0, 10.0, 0.5, 20.0);
    let chirp = |t: f64| (2.0 * PI * (f0 * t + (f1 - f0) * t * t / (2.0 * dur))).sin();
    let y = run(&ss, fs, 2001, &|t, u| u[0] = chirp(t));
    let mut worst = 0.0_f64;
    for o in 0..ss.outputs.len() {
        let peak = reference.iter().map(|r| r[2 + o].abs()).fold(0.0, f64::max);
        for row in &reference {
            let k = (row[0] * fs).round() as usize;
            assert!((chirp(row[0]) - row[1]).abs() < 1e-12);
            let err = (y[k][o] - row[2 + o]).abs();
            worst = worst.max(err / peak);
            assert!(
                err <= 1e-9 * peak,
                "{} at {} s: {err:e}",
                ss.outputs[o].name,
                row[0]
            );
        }
    }
    eprintln!("lsim: worst error {worst:.2e} of the peak");
}

/// The samples of the steady response to a sampled sine `sin(2π f t_k)` under first-order hold
/// are `Im(G e^{i2πf t_k})` with the image sum `G = Σ_m H(f + m fs) sinc²((f + m fs)/fs)`
/// (the hold's triangle kernel has the transform `Δt sinc²(νΔt)`; the images `f + m fs` alias
/// back onto `f` at the samples). The seat rig's 60 s sine response, projected on the last 10 s
/// (40 whole periods), equals G from the FRF to 1e-6 relative (the image sum is truncated at
/// |m| ≤ 400 with the exact tail of the D term, Σ sinc² = 1; truncation < 1e-8). Fails for a
/// zero-order hold or a half-sample delay (errors of order πf/fs = 6e-2).
#[test]
fn steady_sine_equals_frf_with_the_hold_factor() {
    let (ss, _) = scenario_ss("seat-rig");
    let (fs, f) = (200.0_f64, 4.0_f64);
    let n = (60.0 * fs) as usize + 1;
    let y = run(&ss, fs, n, &|t, u| u[0] = (2.0 * PI * f * t).sin());
    let window = (10.0 * fs) as usize;
    let project = |o: usize, end: usize| -> Complex64 {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, yk) in y.iter().enumerate().take(end).skip(end - window) {
            let t = k as f64 / fs;
            re += yk[o] * (2.0 * PI * f * t).sin();
            im += yk[o] * (2.0 * PI * f * t).cos();
        }
        Complex64::new(re, im) * (2.0 / window as f64)
    };
    let m_max = 400i32;
    let nus: Vec<f64> = (-m_max..=m_max).map(|m| f + f64::from(m) * fs).collect();
    let mut grid: Vec<f64> = nus.iter().map(|v| v.abs()).collect();
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let (h, _) = frf_fast(&ss, &grid).unwrap();
    for o in 0..ss.outputs.len() {
        let d = ss.d[(o, 0)];
        let mut g = Complex64::new(d, 0.0);
        for &nu in &nus {
            let k = grid.partition_point(|x| *x < nu.abs());
            let hv = h.get(k, o, 0);
            let hv = if nu < 0.0 { hv.conj() } else { hv };
            let x = PI * nu / fs;
            g += (hv - d) * (x.sin() / x).powi(2);
        }
        let sim = project(o, n - 1);
        let earlier = project(o, n - 1 - window);
        assert!(
            (sim - earlier).norm() < 1e-9 * g.norm(),
            "transient not decayed"
        );
        let err = (sim - g).norm() / g.norm();
        eprintln!("steady sine {}: {err:.2e} relative", ss.outputs[o].name);
        assert!(err < 1e-6, "{}: {sim} vs {g}: {err:e}", ss.outputs[o].name);
        // And G differs from H(f) by the hold's low-pass, ≈ (π f/fs)²/3 = 1.3e-3 here.
        let k = grid.partition_point(|x| *x < f);
        let h_f = h.get(k, o, 0);
        assert!((g - h_f).norm() / h_f.norm() > 1e-4);
    }
}

/// Superposition on the paper's UAM (55 states, free vehicle with rigid-body Jordan blocks):
/// y(u₁ + 2u₂) = y(u₁) + 2y(u₂) to 1e-9 of each output's peak (the map is linear; rounding
/// only, raised above ε by the rigid-body displacement states, which drift under the net impulse
/// and are large next to the small head acceleration: measured 1e-11).
#[test]
fn superposition_holds_on_the_paper_uam() {
    let (ss, _) = scenario_ss("paper-uam");
    let fs = 500.0;
    let n = 1000;
    let u1 = |t: f64| (2.0 * PI * (2.0 * t + 5.0 * t * t)).sin() * 100.0;
    let u2 = |t: f64| {
        if (0.3..0.8).contains(&t) {
            50.0 * (1.0 - (2.0 * PI * (t - 0.3) / 0.5).cos())
        } else {
            0.0
        }
    };
    let y1 = run(&ss, fs, n, &|t, u| u[0] = u1(t));
    let y2 = run(&ss, fs, n, &|t, u| u[3] = u2(t));
    let y12 = run(&ss, fs, n, &|t, u| {
        u[0] = u1(t);
        u[3] = 2.0 * u2(t);
    });
    for o in 0..ss.outputs.len() {
        let peak = y12.iter().map(|r| r[o].abs()).fold(0.0, f64::max);
        assert!(peak > 0.0);
        for (k, ((a, b), c)) in y12.iter().zip(&y1).zip(&y2).enumerate() {
            let err = (a[o] - b[o] - 2.0 * c[o]).abs();
            assert!(err <= 1e-9 * peak, "{} at {k}: {err:e}", ss.outputs[o].name);
        }
    }
}

fn sdof(m: f64, fn_hz: f64, zeta: f64) -> StateSpace {
    let wn = 2.0 * PI * fn_hz;
    let (k, c) = (m * wn * wn, 2.0 * zeta * m * wn);
    let sig = |n: &str| Signal {
        name: n.into(),
        unit: String::new(),
    };
    StateSpace {
        a: Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-k / m, -c / m]][i][j]),
        b: Mat::from_fn(2, 1, |i, _| [0.0, 1.0 / m][i]),
        c: Mat::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 0.0 }),
        d: Mat::zeros(2, 1),
        inputs: vec![sig("f")],
        outputs: vec![sig("x"), sig("v")],
        states: vec!["x".into(), "v".into()],
        layout: StateLayout {
            n_massive: 1,
            n_damped_massless: 0,
            n_base: 0,
        },
        partition: Partition {
            massive: vec![0],
            damped_massless: vec![],
            static_massless: vec![],
        },
    }
}

/// Passage through resonance (Lewis 1932; Markert & Seidler 2001): an SDOF (5 Hz, ζ = 0.02)
/// under a unit force swept linearly from 2 Hz at 0.5 and 4 Hz/s. Against scipy solve_ivp of the
/// continuous ODE with the analytic force (DOP853, rtol 1e-11): the history to 1e-4 of its peak
/// (first-order hold error ≈ (π f/fs)²/3 ≈ 5e-5 at 8 Hz, fs = 2 kHz), the peak to 2e-4 and its
/// time to 2 samples. The physics the reference shows: the peak falls below the steady
/// resonant 1/(2ζk) and comes after the instant of resonance, more so for the faster sweep.
#[test]
fn sweep_through_resonance_matches_solve_ivp() {
    let (fn_hz, zeta, f0, fs) = (5.0, 0.02, 2.0, 2000.0);
    let ss = sdof(1.0, fn_hz, zeta);
    let history = read_csv("tests/fixtures/time/sweep-sdof.csv");
    let peaks = read_csv("tests/fixtures/time/sweep-peaks.csv");
    let k_stiff = (2.0 * PI * fn_hz).powi(2);
    let steady_peak = 1.0 / (2.0 * zeta * k_stiff);
    let mut ratios = Vec::new();
    for p in &peaks {
        let (r, t_peak, x_peak) = (p[0], p[1], p[2]);
        let n = ((8.0 - f0) / r * fs).round() as usize + 1;
        let y = run(&ss, fs, n, &|t, u| {
            u[0] = (2.0 * PI * (f0 * t + 0.5 * r * t * t)).cos();
        });
        let mut worst = 0.0_f64;
        for row in history.iter().filter(|row| row[0] == r) {
            let k = (row[1] * fs).round() as usize;
            let err = (y[k][0] - row[2]).abs();
            worst = worst.max(err / x_peak);
            assert!(err <= 1e-4 * x_peak, "rate {r}, t {}: {err:e}", row[1]);
        }
        eprintln!("sweep {r} Hz/s: history error {worst:.2e} of the peak");
        let (k_max, y_max) = y
            .iter()
            .enumerate()
            .map(|(k, v)| (k, v[0].abs()))
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        assert!(
            (y_max - x_peak).abs() <= 2e-4 * x_peak,
            "rate {r}: {y_max} vs {x_peak}"
        );
        assert!((k_max as f64 / fs - t_peak).abs() <= 2.0 / fs, "rate {r}");
        let t_res = (fn_hz - f0) / r;
        ratios.push((y_max / steady_peak, k_max as f64 / fs - t_res));
    }
    // Slower sweep: higher peak, shorter lag (and both below the steady resonance).
    assert!(ratios[0].0 < 1.0 && ratios[1].0 < ratios[0].0);
    assert!(ratios[0].1 > 0.0 && ratios[1].1 > 0.0);
}

/// Fresnel integrals `(C(x), S(x)) = ∫₀ˣ (cos, sin)(π t²/2) dt`: the power series for
/// |x| ≤ 1.5, else the continued fraction of the complementary error function by the modified
/// Lentz method (Press et al., *Numerical Recipes*, 3rd ed., 2007, §6.8.1, `frenel`).
fn fresnel(x: f64) -> (f64, f64) {
    let ax = x.abs();
    let (c, s) = if ax <= 1.5 {
        // t_k = (π/2)^k x^(2k+1) / k!; C takes the even k, S the odd, each / (2k + 1).
        let (mut c, mut s, mut t) = (0.0, 0.0, ax);
        for k in 0..60_usize {
            let term = t / (2 * k + 1) as f64;
            let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
            if k % 2 == 0 {
                c += sign * term;
            } else {
                s += sign * term;
            }
            t *= 0.5 * PI * ax * ax / (k + 1) as f64;
            if term < 1e-18 {
                break;
            }
        }
        (c, s)
    } else {
        let pix2 = PI * ax * ax;
        let one = Complex64::new(1.0, 0.0);
        let mut b = Complex64::new(1.0, -pix2);
        let mut cc = Complex64::new(1e300, 0.0);
        let mut d = one / b;
        let mut h = d;
        let mut n = -1.0;
        for _ in 2..200 {
            n += 2.0;
            let a = -n * (n + 1.0);
            b += 4.0;
            d = one / (a * d + b);
            cc = b + a / cc;
            let del = cc * d;
            h *= del;
            if (del.re - 1.0).abs() + del.im.abs() < 1e-16 {
                break;
            }
        }
        h *= Complex64::new(ax, -ax);
        let cs = Complex64::new(0.5, 0.5)
            * (one - Complex64::new((0.5 * pix2).cos(), (0.5 * pix2).sin()) * h);
        (cs.re, cs.im)
    };
    if x < 0.0 { (-c, -s) } else { (c, s) }
}

/// `F(u) = C(u) + i S(u)`.
fn fresnel_c(u: f64) -> Complex64 {
    let (c, s) = fresnel(u);
    Complex64::new(c, s)
}

/// The undamped SDOF `m ẍ + k x = cos φ(t)`, `φ = 2π(f₀t + r t²/2)`, from rest, in closed form.
/// With `w = ẋ + iω x` (ω = 2πf_n): `ẇ = iωw + f/m`, so `w(t) = e^{iωt}/m ∫₀ᵗ e^{−iωτ} cos φ dτ`,
/// and each half of `cos φ = (e^{iφ} + e^{−iφ})/2` has a quadratic phase: completing the square,
/// `∫₀ᵗ e^{i(πrτ² + Bτ)} dτ = e^{−iπr b²} (F(√(2r)(t + b)) − F(√(2r) b)) / √(2r)` with
/// `b = B/(2πr)`. The resonant half (`B = 2πf₀ − ω`, `b = −t_res`, `t_res = (f_n − f₀)/r`) and
/// the non-resonant half (the conjugate of `B = 2πf₀ + ω`). Returns `w(t)`.
fn undamped_sweep_w(m: f64, fn_hz: f64, f0: f64, r: f64, t: f64) -> Complex64 {
    let w_n = 2.0 * PI * fn_hz;
    let q = (2.0 * r).sqrt();
    let quad = |big_b: f64| {
        let b = big_b / (2.0 * PI * r);
        Complex64::from_polar(1.0, -PI * r * b * b) * (fresnel_c(q * (t + b)) - fresnel_c(q * b))
            / q
    };
    let resonant = quad(2.0 * PI * f0 - w_n);
    let non_resonant = quad(2.0 * PI * f0 + w_n).conj();
    Complex64::from_polar(1.0, w_n * t) * 0.5 * (resonant + non_resonant) / m
}

/// Passage through resonance of an undamped SDOF under a linear sweep (Lewis, "Vibration during
/// acceleration through a critical speed", Trans. ASME 54, 1932: the undamped response in
/// Fresnel integrals). f_n = 20 Hz, m = 1 kg, unit force from f₀ = 5 Hz at r = 0.5 and 2 Hz/s,
/// 4 kHz.
///
/// 1. The simulated `x` and `ẋ` against the closed form ([`undamped_sweep_w`]) at every 10th
///    sample, to 2e-4 of the peak: the first-order hold's sinc² gain 1 − (πf/fs)²/3 is off by
///    9e-5 at 21 Hz, the error scipy's `lsim` of the same hold also shows against this closed
///    form (8.4e-5). The Fresnel integrals against scipy.special.fresnel to 1e-13.
/// 2. The asymptotic laws (sweep from far below): the envelope
///    `2m|w|√(2r) → |F(u) + (1 + i)/2|`, `u = √(2r)(t − t_res)`, whose maximum is
///    A* = 1.655562 at u* = 1.217198 (the Cornu-spiral maximum; 1.1707 × the amplitude long after
///    the passage, √2). So the peak amplitude is `A*/(2mω√(2r))` ∝ r^(−1/2) and it comes
///    `u*/√(2r)` after the instant of resonance (lag in frequency `u*√(r/2)` ∝ r^(1/2)). The
///    simulated envelope's peak must match within the neglected terms' bound
///    `δ = 1/(π|u₀|)` (start at u₀ instead of −∞: the Fresnel tail) `+ 2√(2r)/B`
///    (non-resonant half, first-derivative test with |phase′| ≥ B = 2π(f₀ + f_n)), and its time
///    within `√(4δ/κ)/√(2r) + 1/fs` (κ = 3.2199 = −G″(u*), curvature at the maximum).
#[test]
fn undamped_sweep_matches_the_fresnel_closed_form_and_its_asymptotic_laws() {
    for (x, c, s) in [
        (0.5, 0.4923442258714464, 0.06473243285999929),
        (1.2, 0.7154377229230735, 0.6234009185462498),
        (1.5, 0.4452611760398216, 0.697504960082093),
        (2.0, 0.4882534060753407, 0.3434156783636982),
        (11.3, 0.4867570702041185, 0.4751385106891873),
        (30.0, 0.4999962473706099, 0.4893896744421938),
        (-3.0, -0.6057207892976857, -0.496312998967375),
    ] {
        let (fc, fs_) = fresnel(x);
        assert!(
            (fc - c).abs() < 1e-13 && (fs_ - s).abs() < 1e-13,
            "{x}: {fc} {fs_}"
        );
    }
    let (m, fn_hz, f0, fs) = (1.0, 20.0, 5.0, 4000.0);
    let w_n = 2.0 * PI * fn_hz;
    let (a_star, u_star, kappa) = (1.655562091679506, 1.21719825115448, 3.219914264995794);
    let ss = sdof(m, fn_hz, 0.0);
    let mut laws = Vec::new();
    for r in [0.5, 2.0] {
        let t_res = (fn_hz - f0) / r;
        let q = (2.0 * r).sqrt();
        let dur = t_res + 3.0 / q;
        let n = (dur * fs) as usize + 1;
        let y = run(&ss, fs, n, &|t, u| {
            u[0] = (2.0 * PI * (f0 * t + 0.5 * r * t * t)).cos();
        });
        let peak = y.iter().map(|v| v[0].abs()).fold(0.0, f64::max);
        let mut worst = 0.0_f64;
        for (k, v) in y.iter().enumerate().step_by(10) {
            let w = undamped_sweep_w(m, fn_hz, f0, r, k as f64 / fs);
            let ex = (v[0] - w.im / w_n).abs().max((v[1] - w.re).abs() / w_n);
            worst = worst.max(ex / peak);
        }
        eprintln!("undamped sweep {r} Hz/s: closed-form error {worst:.2e} of the peak");
        assert!(worst < 2e-4, "rate {r}: {worst:e}");
        // The envelope in the Fresnel variable: G(u) = 2 m |w| √(2r).
        let (k_max, g_max) = y
            .iter()
            .enumerate()
            .map(|(k, v)| (k, 2.0 * m * Complex64::new(v[1], w_n * v[0]).norm() * q))
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        let u0 = -q * t_res;
        let delta = 1.0 / (PI * u0.abs()) + 2.0 * q / (2.0 * PI * (f0 + fn_hz));
        let lag_s = k_max as f64 / fs - t_res;
        let lag_tol = (4.0 * delta / kappa).sqrt() / q + 1.0 / fs;
        eprintln!(
            "rate {r}: envelope peak {g_max:.5} (A* {a_star:.5}, bound {delta:.4}), lag {lag_s:.4} s \
             (u*/√(2r) = {:.4} s, bound {lag_tol:.4}), peak x {peak:.4e} vs A*/(2mω√(2r)) = {:.4e}",
            u_star / q,
            a_star / (2.0 * m * w_n * q)
        );
        assert!(
            (g_max - a_star).abs() <= delta,
            "rate {r}: {g_max} vs {a_star}"
        );
        assert!(
            (lag_s - u_star / q).abs() <= lag_tol,
            "rate {r}: lag {lag_s}"
        );
        laws.push((g_max / (2.0 * m * w_n * q), lag_s));
    }
    // Four times the rate: half the peak amplitude and half the lag in time (the r^(−1/2) laws),
    // within the bounds above.
    let amp_ratio = laws[1].0 / laws[0].0;
    let lag_ratio = laws[1].1 / laws[0].1;
    eprintln!("x4 rate: amplitude x{amp_ratio:.4}, lag x{lag_ratio:.4} (asymptotic 0.5, 0.5)");
    assert!((amp_ratio - 0.5).abs() < 0.05, "{amp_ratio}");
    assert!((lag_ratio - 0.5).abs() < 0.15, "{lag_ratio}");
}

/// At constant speed a schedule's hub loads are the frequency-domain load lines of the same
/// flight condition (`OperationSpec::lines`): `Σ_lines Re(L̂ e^{i2πft})` per hub and component,
/// to 1e-12 of the amplitude, for every flight of the paper's UAM.
#[test]
fn constant_speed_schedule_gives_the_report_lines() {
    let text = std::fs::read_to_string("assets/scenarios/paper-uam.json").unwrap();
    let (spec, asm, _) = load_and_assemble(&text).unwrap();
    let op = spec.operation_or_default();
    for (fi, flight) in op.flights.iter().enumerate() {
        let schedule = ScheduleSpec {
            flight: Some(flight.name.clone()),
            duration_s: Some(1.0),
            ..Default::default()
        };
        let history = LoadHistory::new(&op, &schedule).unwrap();
        let inputs = ScheduleInputs::new(&asm.system, &history).unwrap();
        let lines = op.lines(fi);
        let amp: f64 = lines
            .iter()
            .flat_map(|l| l.load.iter().map(|c| c.norm()))
            .sum();
        for t in [0.0, 0.0123, 0.37, 0.99] {
            let mut u = vec![0.0; inputs.inputs.len()];
            inputs.sample(&history, t, &mut u);
            let mut expected = vec![0.0; u.len()];
            for l in &lines {
                let node = &op.rotors[l.rotor].node;
                for (d, c) in l.load.iter().enumerate() {
                    let name = format!("{node}/{}", ["fx", "fy", "fz", "mx", "my", "mz"][d]);
                    if let Some(col) = inputs.inputs.iter().position(|i| i.signal.name == name) {
                        expected[col] +=
                            (c * Complex64::from_polar(1.0, 2.0 * PI * l.freq_hz * t)).re;
                    } else {
                        assert_eq!(c.norm(), 0.0);
                    }
                }
            }
            for (a, b) in u.iter().zip(&expected) {
                assert!(
                    (a - b).abs() <= 1e-12 * amp,
                    "{} t {t}: {a} vs {b}",
                    flight.name
                );
            }
        }
    }
    assert!(parse_schedule(r#"{"flight": "cruise"}"#).is_ok());
}

/// Gaussian samples from a seeded SplitMix64 and Box–Muller (deterministic).
fn gaussian(seed: u64, n: usize) -> Vec<f64> {
    let mut s = seed;
    let mut uniform = move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (u1, u2) = (uniform(), uniform());
            (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
        })
        .collect()
}

/// Random excitation: the response PSD `Σ|H|²S` and its (Wk-weighted) r.m.s. against a 300 s
/// time simulation of the seat rig driven by white Gaussian base-acceleration samples (σ = 1
/// m/s², fs = 200 Hz). Under the first-order hold those samples are a process with the one-sided
/// PSD `S(f) = 2σ²Δt sinc⁴(fΔt)` (the triangle kernel's transform squared), which is the load
/// PSD given to `response_psd` (0.05-200 Hz, 0.05 Hz steps, half-power bandwidths ≥ 0.5 Hz).
/// Statistical agreement: the mean-square estimate over T has relative standard deviation
/// `ε = √(∫S_o² df / T) / ∫S_o df` (Bendat & Piersol, *Random Data*, §8.2.2); asserted within 4ε
/// (ε ≈ 3.5 % here) for the unweighted and the Wk-weighted seat-pad acceleration (the latter
/// through the rating's digital filter, whose bilinear warping at 200 Hz is below 1 %).
#[test]
fn random_load_psd_matches_time_simulation() {
    use uam_comfort::analyses::load_csv::LoadRecord;
    use uam_comfort::analyses::random_response::{response_psd, weighted_rms};
    use uam_comfort::iso2631::Weighting;
    use uam_comfort::iso2631::rating::{Method, axis_metrics};
    let (ss, _) = scenario_ss("seat-rig");
    let o = ss
        .outputs
        .iter()
        .position(|s| s.name == "pilot/seat_pad/az")
        .unwrap();
    let fs = 200.0_f64;
    let dt = 1.0 / fs;
    let freq: Vec<f64> = (1..=4000).map(|k| 0.05 * k as f64).collect();
    let s_in: Vec<f64> = freq
        .iter()
        .map(|f| {
            let x = PI * f * dt;
            2.0 * dt * (x.sin() / x).powi(4)
        })
        .collect();
    let loads = LoadRecord {
        t_s: freq.clone(),
        columns: vec![(0, s_in)],
    };
    let r = response_psd(&ss, &loads).unwrap();
    let skip = (5.0 * fs) as usize;
    let n = (300.0 * fs) as usize + skip;
    let noise = gaussian(17, n);
    let y = run(&ss, fs, n, &|t, u| {
        u[0] = noise[((t * fs).round() as usize).min(n - 1)]
    });
    let z: Vec<f64> = y[skip..].iter().map(|v| v[o]).collect();
    let t_len = z.len() as f64 / fs;
    let eps_of = |g: &[f64]| {
        let int = |h: &dyn Fn(f64) -> f64| {
            freq.windows(2)
                .zip(g.windows(2))
                .map(|(f, g)| 0.5 * (h(g[0]) + h(g[1])) * (f[1] - f[0]))
                .sum::<f64>()
        };
        (int(&|v| v * v) / t_len).sqrt() / int(&|v| v)
    };
    // Unweighted mean square.
    let ms_theory = weighted_rms(&freq, &r.psd[o], None).powi(2);
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let ms_sim = z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / z.len() as f64;
    let eps = eps_of(&r.psd[o]);
    assert!(eps < 0.05, "ε {eps}");
    let rel = (ms_sim / ms_theory - 1.0).abs();
    assert!(
        rel < 4.0 * eps,
        "mean square {ms_sim} vs {ms_theory}: {rel} > 4 × {eps}"
    );
    // Wk-weighted r.m.s. (a_w of ISO 2631-1 on z).
    let wk: Vec<f64> = freq
        .iter()
        .zip(&r.psd[o])
        .map(|(f, s)| Weighting::Wk.magnitude(*f).powi(2) * s)
        .collect();
    let aw_theory = weighted_rms(&freq, &r.psd[o], Some(Weighting::Wk));
    let aw_sim = axis_metrics(&z, fs, Weighting::Wk, Method::DigitalFilter)
        .unwrap()
        .a_w;
    let eps_w = eps_of(&wk);
    let rel_w = (aw_sim.powi(2) / aw_theory.powi(2) - 1.0).abs();
    eprintln!(
        "mean square {ms_sim:.5e} vs {ms_theory:.5e} (ε {eps:.3}); a_w {aw_sim:.5e} vs {aw_theory:.5e} (ε {eps_w:.3})"
    );
    assert!(
        rel_w < 4.0 * eps_w + 0.02,
        "a_w {aw_sim} vs {aw_theory}: {rel_w}, ε {eps_w}"
    );
}

/// The app's "lift rotors stop over 10 s" event on the lift+cruise preset is the documented
/// asset schedule `assets/schedules/lift-cruise-transition.json` (the same load history: every
/// track, line and amplitude law), so the tab and `uam-comfort simulate --schedule` run the
/// same event.
#[test]
fn the_tabs_lift_rotor_stop_is_the_asset_schedule() {
    use uam_comfort::analyses::transient::PresetEvent;
    let text = std::fs::read_to_string("assets/scenarios/lift-cruise.json").unwrap();
    let (spec, _, _) = load_and_assemble(&text).unwrap();
    let op = spec.operation_or_default();
    let asset = parse_schedule(
        &std::fs::read_to_string("assets/schedules/lift-cruise-transition.json").unwrap(),
    )
    .unwrap();
    let event = PresetEvent::LiftRotorsStop.schedule(&op);
    assert_eq!(
        LoadHistory::new(&op, &event).unwrap(),
        LoadHistory::new(&op, &asset).unwrap()
    );
}

/// The replay's nodal motion (`dynamics::node_motion`) of a free two-mass oscillator under a
/// step force on mass 1, against the closed form: the centre of mass moves by `F t²/(2M)` and
/// the relative coordinate `r = x₁ − x₂` by `F/(m₁ω²)(1 − cos ωt)`, `ω² = k M/(m₁m₂)`; about the
/// mean axes mass 1 moves by `m₂ r/M` and mass 2 by `−m₁ r/M`. The first-order hold is exact for
/// a constant input, so only the matrix exponential's round-off remains: 1e-9 of the largest
/// value.
#[test]
fn replay_of_a_free_two_mass_oscillator_matches_the_closed_form() {
    use uam_comfort::dynamics::node_motion::{MotionRecorder, NodeMotionMap};
    use uam_comfort::dynamics::state_space::{Axis, Input, Output, state_model};
    use uam_comfort::dynamics::synthetic::{ChainSpec, Support, chain};
    let (m1, m2, k, f) = (2.0, 3.0, 1000.0, 10.0);
    let sys = chain(&ChainSpec {
        masses_kg: vec![m1, m2],
        springs_n_m: vec![k],
        dampers_n_s_m: vec![0.0],
        extra_dampers: vec![],
        support: Support::Free,
        parts: vec![],
    });
    let inputs = vec![Input::nodal("chain", "n0", Axis::Z)];
    let outputs = vec![Output::acceleration("chain", "n1", Axis::Z)];
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let (fs, n) = (1000.0, 2001);
    let d = discretise_foh(&ss, fs).unwrap();
    let model = state_model(&sys, &inputs).unwrap();
    // The rigid-body mode, not normalised: the split must not depend on its scale.
    let map = NodeMotionMap::new(&sys, &model, &[vec![1.0, 1.0]]).unwrap();
    let mut rec = MotionRecorder::new(map, (fs, 0.0, n), 50.0);
    assert_eq!(rec.stride(), 20);
    let mut sim = uam_comfort::dynamics::time_response::Simulator::new(&d);
    let mut y = [0.0];
    for k_sample in 0..n {
        sim.push(&[f], &mut y).unwrap();
        rec.sample(k_sample, sim.state(), &[f]);
    }
    let replay = rec.finish();
    assert_eq!(replay.frames.len(), 101);
    let (mt, w) = (m1 + m2, (k * (m1 + m2) / (m1 * m2)).sqrt());
    let mut worst = [0.0_f64; 2];
    for (i, frame) in replay.frames.iter().enumerate() {
        let t = replay.time_s(i);
        let r = f / (m1 * w * w) * (1.0 - (w * t).cos());
        let cm = f * t * t / (2.0 * mt);
        let elastic = [m2 * r / mt, -m1 * r / mt];
        let whole = replay.displacements(i, true);
        for j in 0..2 {
            worst[0] = worst[0].max((frame.elastic[j][2] - elastic[j]).abs());
            worst[1] = worst[1].max((whole[j][2] - (cm + elastic[j])).abs());
        }
        assert!((frame.rigid[0] - cm).abs() <= 1e-9 * f * 4.0 / (2.0 * mt));
    }
    let r_max = 2.0 * f / (m1 * w * w);
    eprintln!(
        "elastic error {:.2e} of {r_max:.3e} m; whole {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] <= 1e-9 * r_max, "elastic {worst:?}");
    assert!(worst[1] <= 1e-9 * (f * 4.0 / (2.0 * mt)), "whole {worst:?}");
}

/// The mean-axes split on the paper's vehicle, against its own modal analysis: a state that is
/// one rigid-body mode splits into `η = e_r` and no deformation; a state that is one elastic mode
/// has `η = 0` and the mode's nodal shape as its deformation (the modes are M-orthogonal, which
/// is what the split relies on). 1e-9 of the shape's largest entry.
#[test]
fn mean_axes_split_of_the_paper_vehicle_separates_its_modes() {
    use uam_comfort::dynamics::modes::{ModeKind, ModeOptions, modal_analysis};
    use uam_comfort::dynamics::node_motion::NodeMotionMap;
    use uam_comfort::dynamics::state_space::state_model;
    let (_, sys) = scenario_ss("paper-uam");
    let modal = modal_analysis(&sys, &ModeOptions::default()).unwrap();
    let rigid: Vec<Vec<f64>> = modal
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::RigidBody)
        .map(|m| m.shape.clone())
        .collect();
    assert_eq!(rigid.len(), 6);
    let model = state_model(&sys, &[]).unwrap();
    let map = NodeMotionMap::new(&sys, &model, &rigid).unwrap();
    let part = &model.partition;
    let state_of = |shape: &[f64]| {
        let mut z = vec![0.0; model.layout.n_states()];
        for (i, &c) in part.massive.iter().enumerate() {
            z[i] = shape[c];
        }
        let o = 2 * part.massive.len();
        for (i, &c) in part.damped_massless.iter().enumerate() {
            z[o + i] = shape[c];
        }
        z
    };
    let mut rigid_index = 0;
    for m in modal.modes.iter().take(16) {
        let frame = map.frame(&state_of(&m.shape), &[]);
        let scale = m
            .node_shapes
            .iter()
            .flat_map(|d| d.iter().map(|v| v.abs()))
            .fold(0.0, f64::max);
        if m.kind == ModeKind::RigidBody {
            for (r, eta) in frame.rigid.iter().enumerate() {
                let want = if r == rigid_index { 1.0 } else { 0.0 };
                assert!((eta - want).abs() < 1e-9, "mode {}: η{r} = {eta}", m.index);
            }
            let e = frame
                .elastic
                .iter()
                .flatten()
                .fold(0.0_f64, |a, v| a.max(v.abs()));
            assert!(e < 1e-9 * scale, "mode {}: deformation {e:e}", m.index);
            rigid_index += 1;
        } else {
            let eta = frame.rigid.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            assert!(
                eta < 1e-9,
                "mode {} ({} Hz): η {eta:e}",
                m.index,
                m.frequency_hz
            );
            for (got, want) in frame.elastic.iter().zip(&m.node_shapes) {
                for (g, w) in got.iter().zip(want) {
                    assert!((g - w).abs() < 1e-9 * scale, "mode {}: {g} vs {w}", m.index);
                }
            }
        }
    }
}

/// A transient run records the motion it simulates: on the seat rig, a constant floor
/// acceleration `a₀` moves the floor node (which moves with the shaker) by exactly `a₀ t²/2`
/// (first-order hold exact for a constant), frame by frame at the stated interval; 1e-9 relative.
#[test]
fn seat_rig_replay_moves_the_floor_with_the_shaker() {
    use uam_comfort::analyses::transient::{SeatTransientJob, load_record_inputs};
    let text = std::fs::read_to_string("assets/scenarios/seat-rig.json").unwrap();
    let (spec, asm, _) = load_and_assemble(&text).unwrap();
    let sys = asm.system;
    let a0 = 0.5;
    let mut csv = String::from("t,shaker/uz\n");
    for k in 0..=1000 {
        csv.push_str(&format!("{},{a0}\n", k as f64 / 1000.0));
    }
    let rec = load_record_inputs(&spec, &sys, &csv).unwrap();
    let mut job = SeatTransientJob::record(&spec, &sys, rec).unwrap();
    job.record_motion(&sys, &[], 25.0).unwrap();
    while job.advance(300).unwrap() {}
    let run = job.finish();
    let replay = run.motion.expect("motion recorded");
    assert_eq!(replay.frames.len(), 26);
    assert!((replay.frame_dt_s - 0.04).abs() < 1e-12);
    let floor = sys
        .nodes
        .iter()
        .position(|n| n.component == "pilot" && n.node == "floor")
        .unwrap();
    for (i, frame) in replay.frames.iter().enumerate() {
        let t = replay.time_s(i);
        let want = 0.5 * a0 * t * t;
        let got = frame.elastic[floor][2];
        assert!(
            (got - want).abs() <= 1e-9 * 0.5 * a0,
            "t {t}: {got} vs {want}"
        );
    }
}
