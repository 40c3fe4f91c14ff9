//! The paper's vehicle presets (`uam_comfort::presets`): the BO105-like stick airframe against its
//! mass targets, the exported modal component against the stick model, the wing against
//! closed-form cantilever results, the assembled vehicle (six rigid modes, total mass) and the
//! committed JSON files against the generator. `--nocapture` prints the coupled modes.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use std::f64::consts::PI;

use uam_comfort::dynamics::assembly::{assemble, rigid_body_coordinates, zero_frequency_modes};
use uam_comfort::dynamics::beam::build_beam;
use uam_comfort::dynamics::fe::mass_properties;
use uam_comfort::dynamics::linalg::undamped_frequencies_hz;
use uam_comfort::dynamics::modal::build_modal;
use uam_comfort::model::VehicleSpec;
use uam_comfort::model::components::{ReductionSpec, Vec3};
use uam_comfort::presets::{self, PaperOptions, Side, bo105};

#[test]
fn stick_model_has_the_target_mass_cg_and_inertia() {
    // Fact: the public/unverified BO105 figures (2200 kg; Ixx 1433, Iyy 4973, Izz 4099, Ixz 660
    // kg m², Padfield, Helicopter Flight Dynamics, 2nd ed., BO105 data) and the assumed CG, recomputed from the FE model's rigid-body modes
    // (an independent route from the generator's bookkeeping). The construction is exact, so
    // round-off: 1e-9 relative (m), 1e-9 m (CG), 1e-9 × Iyy (inertia).
    let af = bo105::airframe(bo105::DEFAULT_FIRST_BENDING_HZ).unwrap();
    let fe = build_beam(&af.stick.beam).unwrap();
    let (m, cg, i) = bo105::beam_mass_properties(&fe);
    eprintln!("stick model: mass {m} kg, cg {cg:?} m, inertia {i:?} kg m²");
    assert!((m - bo105::MASS_KG).abs() < 1e-9 * bo105::MASS_KG);
    for a in 0..3 {
        assert!((cg[a] - bo105::CG_M[a]).abs() < 1e-9, "cg[{a}]");
        for b in 0..3 {
            assert!(
                (i[a][b] - bo105::INERTIA_KG_M2[a][b]).abs() < 1e-9 * 4973.0,
                "I[{a}][{b}] = {}",
                i[a][b]
            );
        }
    }
    // tuning: first vertical bending exactly where asked (one global stiffness scale); the four
    // exported modes are vertical, lateral, torsion, second vertical
    let f = &af.stick.freqs_hz;
    assert!(f[..6].iter().all(|&x| x < 1e-3), "{:?}", &f[..7]);
    assert!((f[6] - bo105::DEFAULT_FIRST_BENDING_HZ).abs() < 1e-9);
    use bo105::ModeKind::*;
    assert_eq!(af.stick.kinds, vec![Vertical, Lateral, Torsion, Vertical]);
}

#[test]
fn exported_modal_component_reproduces_the_stick_model() {
    // Facts: (a) the modal component's elastic frequencies are the stick model's free-free ones
    // (exact transfer, 1e-9 relative); (b) its rigid-body mass matrix is the stick model's
    // Φ_rᵀ M Φ_r about the CG (1e-9 of its largest entry); (c) with unit-max shapes the modal mass
    // is positive and the largest exported translation is 1.
    let af = bo105::airframe(bo105::DEFAULT_FIRST_BENDING_HZ).unwrap();
    let rc = build_modal(&af.modal).unwrap();
    let f = undamped_frequencies_hz(rc.stiffness.as_ref(), rc.mass.as_ref()).unwrap();
    assert_eq!(f.len(), 6 + bo105::N_ELASTIC);
    for k in 0..bo105::N_ELASTIC {
        let want = af.stick.freqs_hz[6 + k];
        assert!(
            (f[6 + k] - want).abs() < 1e-9 * want,
            "mode {k}: {} vs {want}",
            f[6 + k]
        );
    }
    let fe = build_beam(&af.stick.beam).unwrap();
    let r = bo105::beam_rigid_mass(&fe, bo105::CG_M);
    let scale = r.norm_max();
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (rc.mass[(i, j)] - r[(i, j)]).abs() < 1e-9 * scale,
                "R[{i}][{j}]"
            );
        }
    }
    for m in &af.modal.modes {
        assert!(m.modal_mass_kg > 0.0 && (m.damping_ratio - 0.02).abs() < 1e-15);
        let max = m
            .shape
            .values()
            .flat_map(|v| v[..3].iter().copied())
            .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
        assert!((max - 1.0).abs() < 1e-12, "{max}");
    }
}

/// Closed-form first clamped-beam root λ with tip mass ratio μ and tip rotary ratio j
/// (the Euler-Bernoulli boundary conditions EI w'' = ω² J w', EI w''' = −ω² M w at the tip; e.g.
/// Rao, Vibration of Continuous Systems, ch. 11), by bisection below the bare-beam root.
fn cantilever_tip_lambda(mu: f64, j: f64) -> f64 {
    let g = |l: f64| {
        let (s, c, sh, ch) = (l.sin(), l.cos(), l.sinh(), l.cosh());
        1.0 + c * ch - mu * l * (s * ch - c * sh) - j * l.powi(3) * (s * ch + c * sh)
            + mu * j * l.powi(4) * (1.0 - c * ch)
    };
    let (mut a, mut b) = (0.1, 1.87510407);
    assert!(g(a) * g(b) <= 0.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if g(a) * g(m) <= 0.0 { b = m } else { a = m }
    }
    0.5 * (a + b)
}

#[test]
fn wing_fixed_interface_flap_mode_is_bounded_by_cantilever_results() {
    // Facts: the fixed-interface (root clamped) modes of the wing are those of a cantilever.
    // (a) without the mid-span engine the first flap frequency equals the closed-form tip-mass
    //     cantilever (μ = 100/575, j = J_x/(m′L³), J_x = 4.5 kg m² the flap-rotation inertia of the
    //     engine): 1e-4 relative (10 Hermite elements: discretisation error ~1e-6);
    // (b) with both engines it lies below (a) (added mass lowers it) and above the Dunkerley-type
    //     trace bound 1/ω₁² ≤ Σ 1/ωₙ² = [m′L⁴/12 + M_t L³/3 + J_t L + M_m a³/3 + J_m a]/EI (exact
    //     flexibility × mass trace of the flap problem; a = L/2).
    let clamp = |mut s: uam_comfort::model::components::BeamSpec| {
        s.clamps = vec!["root".into()];
        s.reduction = ReductionSpec::None;
        s
    };
    let (l, ei) = (presets::WING_HALF_SPAN_M, presets::WING_EI_FLAP_N_M2);
    let mp = presets::WING_MASS_KG / l;
    let (mt, jt) = (presets::ENGINE_MASS_KG, presets::ENGINE_INERTIA_KG_M2[0][0]);
    let mut tip_only = clamp(presets::wing(Side::Left));
    tip_only.point_masses.retain(|p| p.node == "engine_outer");
    let fe = build_beam(&tip_only).unwrap();
    let f_tip = undamped_frequencies_hz(fe.stiffness.as_ref(), fe.mass.as_ref()).unwrap()[0];
    let lam = cantilever_tip_lambda(mt / (mp * l), jt / (mp * l.powi(3)));
    let f_closed = lam * lam * (ei / (mp * l.powi(4))).sqrt() / (2.0 * PI);
    let fe2 = build_beam(&clamp(presets::wing(Side::Left))).unwrap();
    let f_both = undamped_frequencies_hz(fe2.stiffness.as_ref(), fe2.mass.as_ref()).unwrap();
    let a = 0.5 * l;
    let trace =
        (mp * l.powi(4) / 12.0 + mt * l.powi(3) / 3.0 + jt * l + mt * a.powi(3) / 3.0 + jt * a)
            / ei;
    let f_lower = 1.0 / (trace.sqrt() * 2.0 * PI);
    eprintln!(
        "wing flap: tip engine only FE {f_tip:.5} Hz vs closed form {f_closed:.5} Hz; both engines \
         {:.5} Hz, trace bound {f_lower:.5} Hz; first six fixed-interface {:.3?} Hz",
        f_both[0],
        &f_both[..6]
    );
    assert!((f_tip - f_closed).abs() < 1e-4 * f_closed);
    assert!(f_both[0] < f_tip && f_both[0] > f_lower);
    // the reduction keeps six fixed-interface modes per wing
    let spec = presets::paper_vehicle("t", PaperOptions::default()).unwrap();
    let asm = assemble(&spec).unwrap();
    for (name, rep) in &asm.reports {
        assert_eq!(rep.kept_modes, 6, "{name}");
        let hk = rep.highest_kept_hz.unwrap();
        assert!(
            (hk - f_both[5]).abs() < 1e-6 * hk,
            "{name}: {hk} vs {}",
            f_both[5]
        );
    }
}

#[test]
fn paper_vehicle_is_free_with_six_rigid_modes_and_the_sum_of_its_masses() {
    // Facts: (a) a free vehicle without mechanism has exactly six zero-frequency modes (< 1e-3 Hz;
    // the next is the seat mode near 2 Hz); (b) its total mass is airframe + 2 × (575 + 2 × 100)
    // + seat 13.5 + occupant 60.67 kg (exact bookkeeping: 1e-10 relative).
    let spec = presets::paper_vehicle("t", PaperOptions::default()).unwrap();
    let a = assemble(&spec).unwrap();
    let s = &a.system;
    assert_eq!(zero_frequency_modes(s, 1e-3).unwrap(), 6);
    let modes = presets::coupled_modes(s).unwrap();
    assert!(modes[6].freq_hz > 1.0);
    let p: Vec3 = bo105::CG_M;
    let phi = rigid_body_coordinates(s, p).unwrap();
    let rm = phi.transpose() * &s.mass * &phi;
    let (m, cg, _) = mass_properties(&rm, p);
    let want = bo105::MASS_KG + 2.0 * (575.0 + 2.0 * 100.0) + 13.5 + 60.67;
    eprintln!("paper vehicle: mass {m:.6} kg (expected {want}), cg {cg:.4?} m");
    assert!((m - want).abs() < 1e-10 * want);
    eprintln!("coupled undamped modes (Hz) and kinetic-energy shares:");
    for (k, md) in modes.iter().enumerate().skip(6).take(15) {
        let parts: Vec<String> = md
            .shares
            .iter()
            .filter(|(_, x)| *x > 0.03)
            .map(|(n, x)| format!("{n} {:.0}%", 100.0 * x))
            .collect();
        eprintln!("{:3} {:8.3}  {}", k + 1, md.freq_hz, parts.join(", "));
        let sum: f64 = md.shares.iter().map(|x| x.1).sum();
        assert!((sum - 1.0).abs() < 1e-9, "shares sum to {sum}");
    }
}

#[test]
fn committed_presets_equal_the_generator_and_assemble() {
    // Facts: the files in assets/scenarios/ are what `generate_presets` writes now (same structure
    // and strings; numbers to 1e-9 relative, since eigenvector digits may differ in the last
    // places between builds and CPUs), so they can be rebuilt; each parses and assembles into a
    // free vehicle.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios");
    for (file, spec) in presets::paper_presets().unwrap() {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let committed: serde_json::Value = serde_json::from_str(&text).unwrap();
        let generated: serde_json::Value =
            serde_json::from_str(&presets::to_json(&spec).unwrap()).unwrap();
        if let Err(at) = json_close(&committed, &generated, "") {
            panic!(
                "{file} differs from the generator at {at}: run `cargo run --example \
                 generate_presets --no-default-features -- assets/scenarios/`"
            );
        }
        let parsed: VehicleSpec = serde_json::from_str(&text).unwrap();
        let a = assemble(&parsed).unwrap();
        assert_eq!(zero_frequency_modes(&a.system, 1e-3).unwrap(), 6, "{file}");
        // Every declared input and output resolves with the same resolver the CLI uses (node
        // exists, DOF valid, not moving with a base).
        use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
        if let Err(e) = resolve_all(&a.system, "inputs", &parsed.inputs, resolve_input) {
            panic!("{file}: {e}");
        }
        if let Err(e) = resolve_all(&a.system, "outputs", &parsed.outputs, resolve_output) {
            panic!("{file}: {e}");
        }
    }
}

/// Structural equality of two JSON values with numbers compared to 1e-9 relative (1e-12 absolute
/// near zero); `Err(path)` names the first difference.
fn json_close(a: &serde_json::Value, b: &serde_json::Value, path: &str) -> Result<(), String> {
    use serde_json::Value;
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            if (x - y).abs() <= 1e-9 * x.abs().max(y.abs()) + 1e-12 {
                Ok(())
            } else {
                Err(format!("{path}: {x} vs {y}"))
            }
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .try_for_each(|(i, (p, q))| json_close(p, q, &format!("{path}[{i}]"))),
        (Value::Object(x), Value::Object(y)) if x.len() == y.len() => {
            x.iter().try_for_each(|(k, p)| match y.get(k) {
                Some(q) => json_close(p, q, &format!("{path}.{k}")),
                None => Err(format!("{path}.{k}: missing")),
            })
        }
        _ if a == b => Ok(()),
        _ => Err(format!("{path}: {a} vs {b}")),
    }
}

#[test]
fn paper_uam_state_space_frf_matches_the_direct_solve_per_pair() {
    // Fact: the direct solve (complex LU of K − ω²M + jωC per frequency in the assembled
    // coordinates, no similarity transform) is an independent route to H. Both fast paths
    // (Hessenberg, and `frf_fast`'s choice) must agree with it for every input/output pair of
    // the committed paper UAM to 1e-10 of that pair's peak, 0.5–80 Hz (the project asks for 1e-9
    // against python-control; round-off is about 1e-12. Without balancing A, whose 2-norm is
    // 2.8e5 from the mix of position, velocity and massless states, the Hessenberg path was
    // 1.4e-9 off at the lowest frequencies).
    use uam_comfort::dynamics::frf::{HessenbergFrf, frf_direct, frf_fast, linear_grid};
    use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
    use uam_comfort::dynamics::state_space::build_state_space;
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper-uam.json");
    let spec: VehicleSpec = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let sys = assemble(&spec).unwrap().system;
    let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input).unwrap();
    let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let grid = linear_grid(0.5, 80.0, 400).unwrap();
    let direct = frf_direct(&sys, &inputs, &outputs, &grid).unwrap();
    let hess = HessenbergFrf::new(&ss).unwrap().evaluate(&grid).unwrap();
    let (fast, _) = frf_fast(&ss, &grid).unwrap();
    for (name, h) in [("hessenberg", &hess), ("frf_fast", &fast)] {
        let mut worst = 0.0_f64;
        for o in 0..outputs.len() {
            for i in 0..inputs.len() {
                let (mut num, mut den) = (0.0_f64, 0.0_f64);
                for k in 0..grid.len() {
                    num = num.max((h.get(k, o, i) - direct.get(k, o, i)).norm());
                    den = den.max(direct.get(k, o, i).norm());
                }
                worst = worst.max(num / den);
            }
        }
        eprintln!("{name} vs direct, worst pair: {worst:.2e}");
        assert!(worst < 1e-10, "{name}: {worst:.2e}");
    }
}
