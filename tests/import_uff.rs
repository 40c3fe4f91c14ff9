//! Universal-file import against files written by pyuff 2.5.8 (`tests/fixtures/uff/gen.py`):
//! datasets 164, 2411, 15, 55 (the NASTRAN-95 stick airframe's modes, 6 significant digits) and
//! 58 (a time record and an FRF).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::import::component::{
    MassSource, NodeRequest, Request, from_uff, rigid_mass_of_uff, weight_generator_properties,
};
use uam_comfort::import::nastran::f06::read_f06_str;
use uam_comfort::import::nastran::pch::read_pch_str;
use uam_comfort::import::rigid::properties_difference;
use uam_comfort::import::uff::{accel_record, frequency_functions, read_uff_str};
use uam_comfort::iso2631::rating::{RatingOptions, rate_record};
use uam_comfort::iso2631::signal_csv::{CsvOptions, read_accel_csv_str};
use uam_comfort::model::ComponentSpec;

const STICK_UNV: &str = include_str!("fixtures/uff/stick.unv");
const NODES15: &str = include_str!("fixtures/uff/nodes15.unv");
const REC58: &str = include_str!("fixtures/uff/record58.unv");
const RIG_FRF: &str = include_str!("fixtures/uff/seat_rig_frf.unv");
const STICK_F06: &str = include_str!("fixtures/nastran/stick.f06");
const STICK_PCH: &str = include_str!("fixtures/nastran/stick.pch");

/// pyuff writes `%13.5E` (6 significant digits): a value agrees with its source to 5e-6 of
/// itself, so 1e-5 relative (of the largest value of the mode for shapes).
const SIX_DIGITS: f64 = 1e-5;

/// 164, 2411 and 55 as pyuff wrote them: SI units, ten nodes, fourteen modes whose frequency
/// and shape are the NASTRAN-95 punch file's to six digits.
#[test]
fn datasets_164_2411_55_read_to_six_digits() {
    let u = read_uff_str("stick.unv", STICK_UNV).unwrap();
    let units = u.units.as_ref().unwrap();
    assert_eq!((units.code, units.factors), (1, [1.0, 1.0, 1.0]));
    assert_eq!(u.nodes.len(), 10);
    assert_eq!(u.nodes[&5].position, [8.0, 0.0, 0.3]);
    assert_eq!(u.modes.len(), 14);
    let p = read_pch_str("stick.pch", STICK_PCH).unwrap();
    for (m, pm) in u.modes.iter().zip(&p.modes) {
        assert_eq!(m.mode, pm.mode);
        let f = pm.eigenvalue.abs().sqrt() / (2.0 * std::f64::consts::PI);
        assert!((m.freq_hz - f).abs() <= SIX_DIGITS * f, "mode {}", m.mode);
        assert_eq!(m.modal_mass, 1.0);
        assert_eq!(m.values_per_node, 6);
        let scale = pm
            .grids
            .values()
            .flat_map(|(v, _)| v.iter())
            .fold(0.0f64, |a, x| a.max(x.abs()));
        for (g, (v, _)) in &pm.grids {
            for (a, b) in m.shape[g].0.iter().zip(v) {
                assert!(
                    (a - b).abs() <= SIX_DIGITS * scale,
                    "mode {} grid {g}",
                    m.mode
                );
            }
        }
    }
    assert_eq!(u.modes[6].damping_viscous, 0.02);
    let n15 = read_uff_str("nodes15.unv", NODES15).unwrap();
    assert_eq!(n15.nodes.len(), 10);
    for (id, n) in &n15.nodes {
        assert_eq!(n.position, u.nodes[id].position);
    }
}

/// The rigid-body mass `(Q Qᵀ)⁻¹` of the six mass-normalised rigid-body modes (six digits)
/// against NASTRAN's own grid-point weight generator: an independent computation of the same
/// mass properties. Measured agreement 1.75e-6, asserted 1e-5 (6-digit shapes).
#[test]
fn rigid_mass_from_rigid_modes_equals_the_weight_generator() {
    let u = read_uff_str("stick.unv", STICK_UNV).unwrap();
    let (props, residual) = rigid_mass_of_uff(&u).unwrap().unwrap();
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let wg = weight_generator_properties("stick.f06", f.weight.as_ref().unwrap(), [0.0; 3], 1.0)
        .unwrap();
    let d = properties_difference(&wg, &props);
    eprintln!(
        "(Q Qᵀ)⁻¹ vs weight generator: {d:.2e} (fit residual {residual:.1e}); m = {} vs {}",
        props.mass_kg, wg.mass_kg
    );
    assert!(d < 1e-5, "{d:e}");
    assert!(residual < 1e-5);
}

/// `import uff`: the six rigid-body modes become the rigid-body description, the eight elastic
/// ones keep frequency, modal mass, damping (0.02) and their shapes at the named nodes.
#[test]
fn uff_imports_as_a_free_free_modal_component() {
    let u = read_uff_str("stick.unv", STICK_UNV).unwrap();
    let req = Request {
        name: "gvt".into(),
        nodes: vec![
            NodeRequest {
                name: "nose".into(),
                id: 1,
            },
            NodeRequest {
                name: "tip".into(),
                id: 12,
            },
        ],
        mass: None,
    };
    let imp = from_uff(&u, &req).unwrap();
    assert!(matches!(imp.mass_source, MassSource::RigidModes(_)));
    let ComponentSpec::Modal(m) = &imp.entry.model else {
        panic!()
    };
    assert!(m.free);
    assert!((m.mass_kg - 1061.50206).abs() < 1e-4 * 1061.5);
    assert_eq!(m.modes.len(), 8);
    assert_eq!(m.modes[0].freq_hz, u.modes[6].freq_hz);
    assert_eq!(m.modes[0].damping_ratio, 0.02);
    assert_eq!(m.modes[7].shape["tip"], u.modes[13].shape[&12].0);
    assert_eq!(m.nodes[1].position_m, [4.0, 4.0, 1.0]);
}

/// Dataset 58: the time record (E20.12, double precision) equals the sine pyuff was given to
/// 1e-11; the FRF is complex with 64 points; the record is rated exactly like the same samples
/// in a CSV (same ISO 2631-1 path, 1e-12).
#[test]
fn dataset_58_time_record_rates_like_a_csv() {
    let u = read_uff_str("record58.unv", REC58).unwrap();
    assert_eq!(u.functions.len(), 2);
    let t = &u.functions[0];
    assert_eq!((t.func_type, t.response, t.ordinate_spec), (1, (3, 3), 12));
    assert_eq!(t.y.len(), 1024);
    for (i, y) in t.y.iter().enumerate() {
        let want = (2.0 * std::f64::consts::PI * 4.0 * i as f64 / 256.0).sin();
        assert!((y - want).abs() < 1e-11, "{i}");
    }
    let frf = &u.functions[1];
    assert!(frf.is_complex());
    assert_eq!(frf.y.len(), 128);
    assert_eq!((frf.y[10], frf.y[11]), (1.0, 0.5));
    let rec = accel_record(&u).unwrap();
    assert_eq!(rec.sample_rate_hz, 256.0);
    let mut csv = String::from("t,az\n");
    for (i, y) in t.y.iter().enumerate() {
        csv += &format!("{:.17e},{:.17e}\n", i as f64 / 256.0, y);
    }
    let from_csv = read_accel_csv_str(&csv, &CsvOptions::default()).unwrap();
    let opts = RatingOptions::default();
    let a = rate_record(&rec, &opts).unwrap();
    let b = rate_record(&from_csv, &opts).unwrap();
    assert_eq!(a.axes.len(), 1);
    assert!(a.a_v_m_s2 > 0.0);
    assert!(
        (a.a_v_m_s2 - b.a_v_m_s2).abs() <= 1e-12 * b.a_v_m_s2,
        "{} vs {}",
        a.a_v_m_s2,
        b.a_v_m_s2
    );
}

/// pyuff's two seat-rig transmissibilities (`fixtures/uff/gen.py`: an FRF of acceleration over
/// acceleration, function type 4, and a type 5 transmissibility, both complex double) read as
/// frequency functions: types, nodes, directions, specific data types, the 0–20 Hz grid, and
/// the values against the ones numpy solved for the script: |T(0)| = 1 exactly (the whole rig
/// moves with the floor) and T_pad(2 Hz) = 1.741150083117379 − 1.9968422813055262i, printed by
/// the script's `rig_transmissibility(2.0, 1)`, to 1e-11 (the file's 12 digits).
#[test]
fn dataset_58_transmissibilities_read_as_frequency_functions() {
    let u = read_uff_str("seat_rig_frf.unv", RIG_FRF).unwrap();
    let f = frequency_functions(&u).unwrap();
    assert_eq!(f.len(), 2);
    let (pad, seat) = (&f[0], &f[1]);
    assert_eq!((pad.function_type, seat.function_type), (4, 5));
    assert_eq!((pad.kind(), seat.kind()), ("FRF", "transmissibility"));
    assert_eq!((pad.response, pad.reference), ((2, 3), (1, 3)));
    assert_eq!((seat.response, seat.reference), ((3, 3), (1, 3)));
    assert_eq!((pad.numerator_spec, pad.denominator_spec), (12, 12));
    assert_eq!((pad.line, seat.line), (3, 218));
    assert_eq!(pad.frequencies_hz.len(), 401);
    assert_eq!(seat.frequencies_hz.len(), 39);
    assert!((pad.frequencies_hz[400] - 20.0).abs() < 1e-12);
    assert!((seat.frequencies_hz[0] - 0.5).abs() < 1e-12);
    assert_eq!(pad.values[0], num_complex::Complex64::new(1.0, 0.0));
    let want = num_complex::Complex64::new(1.741150083117379, -1.9968422813055262);
    assert!((pad.frequencies_hz[40] - 2.0).abs() < 1e-12);
    assert!(
        (pad.values[40] - want).norm() < 1e-11 * want.norm(),
        "{}",
        pad.values[40]
    );
}

/// A time record is not a frequency function, and a real (magnitude-only) FRF is refused with
/// the record and line: its phase is part of the response.
#[test]
fn a_real_frf_is_refused_with_its_line() {
    let u = read_uff_str("record58.unv", REC58).unwrap();
    assert_eq!(frequency_functions(&u).unwrap().len(), 1);
    let mut real = u.clone();
    real.functions[1].ordinate_type = 4;
    let e = frequency_functions(&real).unwrap_err().to_string();
    assert!(
        e.contains("record58.unv")
            && e.contains("record 7 (ordinate data type)")
            && e.contains("must be complex"),
        "{e}"
    );
}
