//! NASTRAN import against real NASTRAN-95 runs (`tests/fixtures/nastran/run.py`): the print and
//! punch files of a cantilever and of a free-free stick airframe, read to their printed digits,
//! checked against the decks' analytic content (point-mass sums, Euler-Bernoulli roots) and
//! against this crate's own beam element.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use std::collections::BTreeMap;

use common::import::{CANT_F06, CANT_PCH, STICK_DAT, STICK_F06, STICK_PCH, stick_request};

use uam_comfort::dynamics::beam::build_beam;
use uam_comfort::dynamics::linalg::undamped_frequencies_hz;
use uam_comfort::import::MassProperties;
use uam_comfort::import::component::{MassSource, from_nastran, weight_generator_properties};
use uam_comfort::import::nastran::bdf::read_bulk_str;
use uam_comfort::import::nastran::f06::read_f06_str;
use uam_comfort::import::nastran::pch::read_pch_str;
use uam_comfort::import::rigid::{
    fit_rigid_modes, properties_difference, properties_of_rigid_mass,
};
use uam_comfort::model::ComponentSpec;
use uam_comfort::model::components::*;

/// The stick deck's mass by hand: CONM2 masses and inertias (grid 10's with a 0.2 m z offset)
/// plus each CBAR's ρAL lumped half at each end (NASTRAN-95 lumped bar mass), summed about the
/// CG with the tensor convention `I = Σ m (|d|² 1 − d dᵀ) + Σ I_conm2`.
fn stick_by_hand() -> MassProperties {
    let g: BTreeMap<u64, [f64; 3]> = [
        (1, [0.0, 0.0, 0.0]),
        (2, [2.0, 0.0, 0.0]),
        (3, [4.0, 0.0, 0.0]),
        (4, [6.0, 0.0, 0.0]),
        (5, [8.0, 0.0, 0.3]),
        (10, [4.0, 0.0, 1.0]),
        (11, [4.0, 2.0, 1.0]),
        (12, [4.0, 4.0, 1.0]),
        (21, [4.0, -2.0, 1.0]),
        (22, [4.0, -4.0, 1.0]),
    ]
    .into_iter()
    .collect();
    let conm2: [(u64, f64, [f64; 3]); 10] = [
        (1, 120.0, [20.0, 30.0, 30.0]),
        (2, 150.0, [25.0, 40.0, 40.0]),
        (3, 200.0, [30.0, 50.0, 50.0]),
        (4, 150.0, [25.0, 40.0, 40.0]),
        (5, 80.0, [10.0, 15.0, 15.0]),
        (10, 60.0, [5.0, 5.0, 5.0]),
        (11, 30.0, [2.0, 2.0, 2.0]),
        (12, 45.0, [3.0, 3.0, 3.0]),
        (21, 30.0, [2.0, 2.0, 2.0]),
        (22, 45.0, [3.0, 3.0, 3.0]),
    ];
    let mut points: Vec<(f64, [f64; 3])> = Vec::new();
    let mut own = [[0.0; 3]; 3];
    for (grid, m, i) in conm2 {
        let mut x = g[&grid];
        if grid == 10 {
            x[2] += 0.2;
        }
        points.push((m, x));
        for k in 0..3 {
            own[k][k] += i[k];
        }
    }
    // (a, b, ρA kg/m): PBAR 1 A = 5e-3, PBAR 2 A = 2e-3, ρ = 2700.
    let bars = [
        (1, 2, 13.5),
        (2, 3, 13.5),
        (3, 4, 13.5),
        (4, 5, 13.5),
        (10, 11, 5.4),
        (11, 12, 5.4),
        (10, 21, 5.4),
        (21, 22, 5.4),
    ];
    for (a, b, mu) in bars {
        let (xa, xb) = (g[&a], g[&b]);
        let l =
            ((xb[0] - xa[0]).powi(2) + (xb[1] - xa[1]).powi(2) + (xb[2] - xa[2]).powi(2)).sqrt();
        points.push((mu * l / 2.0, xa));
        points.push((mu * l / 2.0, xb));
    }
    let m: f64 = points.iter().map(|p| p.0).sum();
    let mut cg = [0.0; 3];
    for (mi, x) in &points {
        for k in 0..3 {
            cg[k] += mi * x[k] / m;
        }
    }
    let mut inertia = own;
    for (mi, x) in &points {
        let d = [x[0] - cg[0], x[1] - cg[1], x[2] - cg[2]];
        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        for i in 0..3 {
            for j in 0..3 {
                inertia[i][j] += mi * (if i == j { d2 } else { 0.0 } - d[i] * d[j]);
            }
        }
    }
    MassProperties {
        mass_kg: m,
        cg_m: cg,
        inertia_kg_m2: inertia,
    }
}

/// The REAL EIGENVALUES table of a Givens run prints all 54 roots but vectors only for 14
/// (generalised mass 0.0 on the others), negative rigid-body λ with a positive cyclic frequency;
/// values as printed (E13.6).
#[test]
fn f06_eigenvalue_table_as_printed() {
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    assert_eq!(f.eigenvalues.len(), 54);
    let with_vectors: Vec<_> = f
        .eigenvalues
        .iter()
        .filter(|r| r.generalized_mass != 0.0)
        .collect();
    assert_eq!(with_vectors.len(), 14);
    let r1 = &f.eigenvalues[0];
    assert_eq!(
        (r1.mode, r1.eigenvalue, r1.freq_hz),
        (1, -2.874635e-6, 2.698432e-4)
    );
    let r7 = &f.eigenvalues[6];
    assert_eq!(
        (
            r7.mode,
            r7.eigenvalue,
            r7.freq_hz,
            r7.generalized_mass,
            r7.generalized_stiffness
        ),
        (7, 1.354113e2, 1.852028, 1.0, 1.354113e2)
    );
    // the table continues over the page break (row 48 on the next page)
    assert_eq!(f.eigenvalues[47].mode, 48);
    assert_eq!(f.eigenvalues[53].freq_hz, 3.450701e2);
    assert_eq!(f.vectors.len(), 14);
    let v14 = &f.vectors[&14];
    assert_eq!(v14.eigenvalue, Some(0.628345e4));
    assert_eq!(
        v14.grids[&12].0,
        [
            7.879096e-4,
            3.261049e-14,
            2.280584e-2,
            1.094084e-1,
            -8.647466e-3,
            -1.847227e-3
        ]
    );
    // the sorted bulk data echo gives the grids
    let echo = f.echo.as_ref().unwrap();
    assert_eq!(echo.grids.len(), 10);
    assert_eq!(echo.basic_position(5).unwrap(), [8.0, 0.0, 0.3]);
}

/// The weight generator (D exponents) against the deck's masses summed by hand: mass, CG and
/// the inertia tensor about the CG, whose products are the negative of I(S)'s printed
/// off-diagonals. Tolerance 1e-7 of the mass / radius of gyration / trace: the generator works
/// in single precision (FORMATS: `1.24999997D+02` for 125).
#[test]
fn weight_generator_against_the_hand_sum() {
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let w = f.weight.as_ref().unwrap();
    assert_eq!(w.reference_grid, 0);
    assert_eq!(w.mo[0][0], 1.06150206e3);
    assert_eq!(w.mo[3][5], -1.28556249e3);
    assert_eq!(w.inertia_printed[0][2], 1.563392062e2);
    let got = weight_generator_properties("stick.f06", w, [0.0; 3], 1.0).unwrap();
    let want = stick_by_hand();
    let d = properties_difference(&want, &got);
    assert!(d < 1e-7, "{d:e}: {got:?} vs {want:?}");
    assert!(
        got.inertia_kg_m2[0][2] < 0.0,
        "positive-products tensor: I_xz = −Σ m Δx Δz"
    );
}

/// The punch file: NASTRAN-95 banner, E15.7 eigenvalues (negative for rigid-body modes),
/// `-CONT-` cards; every value equals the print file's vector at every grid (both 7 digits).
#[test]
fn punch_matches_the_print_file() {
    let p = read_pch_str("stick.pch", STICK_PCH).unwrap();
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    assert_eq!(p.modes.len(), 14);
    assert_eq!(p.grids.len(), 10);
    assert_eq!(p.modes[0].eigenvalue, -0.2874635e-5);
    assert_eq!(
        p.modes[0].grids[&1].0,
        [
            -7.726579e-3,
            1.272472e-2,
            -4.700148e-3,
            7.639158e-3,
            1.512918e-3,
            3.440219e-3
        ]
    );
    for m in &p.modes {
        let row = f.eigenvalues.iter().find(|r| r.mode == m.mode).unwrap();
        assert!((m.eigenvalue - row.eigenvalue).abs() <= 1e-6 * row.eigenvalue.abs() + 1e-12);
        for (g, (u, _)) in &m.grids {
            assert_eq!(
                *u, f.vectors[&m.mode].grids[g].0,
                "mode {} grid {g}",
                m.mode
            );
        }
    }
}

/// The import: rigid-body modes 1–6 replaced by the weight generator's mass properties; the
/// rigid-body modes' own `(Q Qᵀ)⁻¹` agrees with them (measured, printed in the note); the 8
/// elastic modes keep the table's frequency and generalised mass and the punch's shapes at the
/// named grids.
#[test]
fn stick_imports_as_a_free_free_modal_component() {
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let p = read_pch_str("stick.pch", STICK_PCH).unwrap();
    let b = read_bulk_str("stick.dat", STICK_DAT).unwrap();
    let imp = from_nastran(&f, Some(&p), Some(&b), &stick_request()).unwrap();
    let mut rigid = imp.rigid_modes.clone();
    rigid.sort_unstable();
    assert_eq!(rigid, vec![1, 2, 3, 4, 5, 6]);
    assert_eq!(imp.mass_source, MassSource::WeightGenerator);
    let ComponentSpec::Modal(m) = &imp.entry.model else {
        panic!()
    };
    assert!(m.free);
    let want = stick_by_hand();
    assert!((m.mass_kg - want.mass_kg).abs() < 1e-6 * want.mass_kg);
    assert_eq!(m.modes.len(), 8);
    assert_eq!(m.modes[0].freq_hz, 1.852028);
    assert_eq!(m.modes[7].freq_hz, 1.261592e1);
    assert!(m.modes.iter().all(|x| x.modal_mass_kg == 1.0));
    let tip = m.nodes.iter().find(|n| n.name == "tip_left").unwrap();
    assert_eq!(tip.position_m, [4.0, 4.0, 1.0]);
    assert_eq!(m.modes[7].shape["tip_left"], p.modes[13].grids[&12].0);
    // the punch's six rigid-body modes by themselves: (Q Qᵀ)⁻¹ over the ten grids equals the
    // weight generator to 3.8e-8 (measured; 7-digit shapes), asserted 1e-6
    let rigid: Vec<_> = p.modes.iter().filter(|m| m.mode <= 6).collect();
    let grids: Vec<u64> = rigid[0].grids.keys().copied().collect();
    let xs: Vec<[f64; 3]> = grids
        .iter()
        .map(|g| b.basic_position(*g).unwrap())
        .collect();
    let shapes: Vec<Vec<[f64; 6]>> = rigid
        .iter()
        .map(|m| grids.iter().map(|g| m.grids[g].0).collect())
        .collect();
    let fit = fit_rigid_modes(&xs, &shapes, false).unwrap();
    let from_modes = properties_of_rigid_mass(&fit.rigid_mass, fit.reference_m, 1e-6).unwrap();
    let wg = weight_generator_properties("stick.f06", f.weight.as_ref().unwrap(), [0.0; 3], 1.0)
        .unwrap();
    let d = properties_difference(&wg, &from_modes);
    assert!(d < 1e-6 && fit.residual < 1e-6, "{d:e} {}", fit.residual);
    // without the bulk data: the print file's echo gives the same component
    let echo_only = from_nastran(&f, Some(&p), None, &stick_request()).unwrap();
    assert_eq!(echo_only.entry, imp.entry);
    // without the punch: the printed vectors give the same shapes
    let f06_only = from_nastran(&f, None, None, &stick_request()).unwrap();
    assert_eq!(f06_only.entry, imp.entry);
}

/// Euler-Bernoulli cantilever `f_n = (β_n L)² / (2π L²) √(EI/ρA)`, β_n L = 1.875104, 4.694091,
/// 7.854757, 10.995541, 14.137168 (Blevins, *Formulas for Natural Frequency and Mode Shape*,
/// Table 8-1). NASTRAN-95 (10 CBAR, coupled mass) and this crate's beam (10 Hermite elements,
/// consistent mass) use the same element, so they agree to the printed digits (measured 1.6e-7,
/// asserted 5e-7); both differ from the continuum by the discretisation error (measured 7.8e-7
/// for the first root to 2.5e-3 for the fifth, asserted 3e-3), and 4 elements of ours differ
/// from it more (3.3e-5 to 6.3e-2).
#[test]
fn cantilever_nastran_vs_our_beam_vs_euler_bernoulli() {
    let f = read_f06_str("cantilever.f06", CANT_F06).unwrap();
    let p = read_pch_str("cantilever.pch", CANT_PCH).unwrap();
    assert_eq!(p.modes.len(), 6);
    let nastran: Vec<f64> = f
        .eigenvalues
        .iter()
        .filter(|r| r.generalized_mass != 0.0)
        .map(|r| r.freq_hz)
        .collect();
    let (ei, rho_a, l): (f64, f64, f64) = (7.0e10 * 1.0e-7, 2700.0 * 1.0e-3, 2.0);
    let roots = [
        1.875104069,
        4.694091133,
        7.854757438,
        10.99554073,
        14.13716839,
    ];
    let analytic: Vec<f64> = roots
        .iter()
        .map(|b: &f64| b * b / (2.0 * std::f64::consts::PI * l * l) * (ei / rho_a).sqrt())
        .collect();
    let ours = |elements: usize| -> Vec<f64> {
        let spec = BeamSpec {
            stations: vec![
                StationSpec {
                    name: "root".into(),
                    position_m: [0.0; 3],
                },
                StationSpec {
                    name: "tip".into(),
                    position_m: [l, 0.0, 0.0],
                },
            ],
            sections: vec![SectionSpec {
                ea_n: 7.0e10 * 1.0e-3,
                ei_flap_n_m2: ei,
                ei_chord_n_m2: 3.0 * ei, // the chordwise family moved away from the flap one
                gj_n_m2: 1.0e4,
                mass_per_length_kg_m: rho_a,
                polar_inertia_per_length_kg_m: 1e-4,
            }],
            elements_per_segment: elements,
            flap_direction: [0.0, 1.0, 0.0],
            point_masses: vec![],
            clamps: vec!["root".into()],
            damping: DampingSpec::None,
            reduction: ReductionSpec::None,
        };
        let fe = build_beam(&spec).unwrap();
        let all = undamped_frequencies_hz(fe.stiffness.as_ref(), fe.mass.as_ref()).unwrap();
        // the flap family: within 5 % of an analytic root
        analytic
            .iter()
            .map(|a| {
                *all.iter()
                    .min_by(|x, y| ((*x - a).abs()).total_cmp(&(*y - a).abs()))
                    .unwrap()
            })
            .collect()
    };
    let ours10 = ours(10);
    let ours4 = ours(4);
    for k in 0..5 {
        let same_element = (nastran[k] - ours10[k]).abs() / nastran[k];
        let discretisation = (nastran[k] - analytic[k]).abs() / analytic[k];
        let coarse = (ours4[k] - analytic[k]).abs() / analytic[k];
        eprintln!(
            "mode {}: NASTRAN {:.6} Hz, ours(10) {:.6}, ours(4) {:.6}, EB {:.6}; |N-ours10| {same_element:.1e}, |N-EB| {discretisation:.1e}, |ours4-EB| {coarse:.1e}",
            k + 1,
            nastran[k],
            ours10[k],
            ours4[k],
            analytic[k]
        );
        assert!(same_element < 5e-7, "mode {}: {same_element:e}", k + 1);
        assert!(discretisation < 3e-3, "mode {}: {discretisation:e}", k + 1);
        assert!(coarse >= discretisation, "4 elements are coarser than 10");
    }
}

/// MSC/NX layout (MSC Nastran Reference Manual output descriptions; written here by hand, there is
/// no MSC run on this machine): λ `1.1671004E+04` in the punch, the eigenvector header split over
/// `EIGENVALUE =` and `CYCLES =` lines, `RADIANS`/`CYCLES` table columns.
#[test]
fn msc_style_print_and_punch() {
    let f06 = "\
1    MSC STYLE                                                     JANUARY   1, 2026  MSC Nastran  1/ 1/26   PAGE     3
0                                                                                                            SUBCASE 1
                                              R E A L   E I G E N V A L U E S
   MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            GENERALIZED         GENERALIZED
    NO.       ORDER                                                                       MASS              STIFFNESS
        1         1        1.167100E+04        1.080324E+02        1.719389E+01        2.000000E+00        2.334200E+04
1    MSC STYLE                                                     JANUARY   1, 2026  MSC Nastran  1/ 1/26   PAGE     4
0                                                                                                            SUBCASE 1
      EIGENVALUE =  1.167100E+04
          CYCLES =  1.719389E+01         R E A L   E I G E N V E C T O R   N O .          1
 
      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3
0            1      G      1.000000E+00   0.0            0.0            0.0            0.0            2.500000E-01
             2      S      3.000000E+00
";
    let pch = "\
$TITLE   = MSC STYLE                                                           1
$SUBTITLE=                                                                     2
$LABEL   =                                                                     3
$EIGENVECTOR                                                                   4
$REAL OUTPUT                                                                   5
$SUBCASE ID =           1                                                      6
$EIGENVALUE =  1.1671004E+04  MODE =     1                                     7
         1       G      1.000000E+00      0.000000E+00      0.000000E+00       8
-CONT-                  0.000000E+00      0.000000E+00      2.500000E-01       9
         2       S      3.000000E+00                                          10
";
    let f = read_f06_str("msc.f06", f06).unwrap();
    assert_eq!(f.eigenvalues.len(), 1);
    assert_eq!(
        (f.eigenvalues[0].freq_hz, f.eigenvalues[0].generalized_mass),
        (1.719389e1, 2.0)
    );
    assert_eq!(f.vectors[&1].eigenvalue, Some(1.1671e4));
    assert_eq!(f.vectors[&1].grids[&1].0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.25]);
    assert_eq!(f.vectors[&1].rows, 1, "the scalar point is skipped");
    let p = read_pch_str("msc.pch", pch).unwrap();
    assert_eq!((p.modes[0].mode, p.modes[0].eigenvalue), (1, 1.1671004e4));
    assert_eq!(p.modes[0].grids[&1].0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.25]);
}

/// The streaming driver (`BufRead`, one line at a time) gives what the `&str` driver gives.
#[test]
fn streaming_reader_equals_the_string_reader() {
    use uam_comfort::import::lines::feed_reader;
    use uam_comfort::import::nastran::f06::F06Reader;
    let mut r = F06Reader::new("stick.f06");
    feed_reader(
        &mut r,
        "stick.f06",
        std::io::BufReader::new(STICK_F06.as_bytes()),
    )
    .unwrap();
    assert_eq!(
        r.finish().unwrap(),
        read_f06_str("stick.f06", STICK_F06).unwrap()
    );
}

/// `PARAM,WTMASS`: NASTRAN-95 ran the stick deck with every mass input divided by 0.00259 and
/// `PARAM,WTMASS,0.00259` (`fixtures/nastran/gen_wtmass.py`). Independent facts from that run:
/// its eigenvalues equal the unscaled deck's (NASTRAN multiplies the mass matrix by WTMASS)
/// and its weight generator prints the unscaled input mass (4.098e5). The import must apply
/// WTMASS to the weight generator only, so both runs give one component: mass, CG and inertia
/// to 2e-6 (the 7-digit inputs round by up to 5e-7, the printed digits by 5e-7 more), elastic
/// frequencies to 2e-6, shapes to 1e-5 of their largest value up to sign (each run's
/// eigensolver picks its own sign); with the bulk data echo alone (no .dat) the same.
#[test]
fn wtmass_is_applied_to_the_weight_generator_only() {
    let run = |f06: &str, pch: &str, dat: &str, bulk: bool| {
        let f = read_f06_str("x.f06", f06).unwrap();
        let p = read_pch_str("x.pch", pch).unwrap();
        let b = read_bulk_str("x.dat", dat).unwrap();
        from_nastran(&f, Some(&p), bulk.then_some(&b), &stick_request()).unwrap()
    };
    let si = run(STICK_F06, STICK_PCH, STICK_DAT, true);
    let wt_f06 = include_str!("fixtures/nastran/stick_wtmass.f06");
    let wt_pch = include_str!("fixtures/nastran/stick_wtmass.pch");
    let wt_dat = include_str!("fixtures/nastran/stick_wtmass.dat");
    // what NASTRAN printed: the weight generator unscaled
    let printed = read_f06_str("x.f06", wt_f06).unwrap();
    let w = printed.weight.as_ref().unwrap();
    assert!(
        (w.mass[0] * 0.00259 - 1061.50206).abs() < 2e-6 * 1061.5,
        "{}",
        w.mass[0]
    );
    for (label, imp) in [
        ("with the .dat", run(wt_f06, wt_pch, wt_dat, true)),
        ("echo only", run(wt_f06, wt_pch, wt_dat, false)),
    ] {
        assert!(
            imp.notes
                .iter()
                .any(|n| n.contains("WTMASS = 0.00259 applied")),
            "{label}: {:?}",
            imp.notes
        );
        let (ComponentSpec::Modal(a), ComponentSpec::Modal(b)) =
            (&si.entry.model, &imp.entry.model)
        else {
            panic!()
        };
        let scale = a.inertia_kg_m2[2][2];
        assert!(
            (a.mass_kg - b.mass_kg).abs() < 2e-6 * a.mass_kg,
            "{label}: {} vs {}",
            a.mass_kg,
            b.mass_kg
        );
        for i in 0..3 {
            assert!(
                (a.cg_m[i] - b.cg_m[i]).abs() < 2e-6 * 4.0,
                "{label}: cg {:?} vs {:?}",
                a.cg_m,
                b.cg_m
            );
            for j in 0..3 {
                let d = (a.inertia_kg_m2[i][j] - b.inertia_kg_m2[i][j]).abs();
                assert!(
                    d < 2e-6 * scale,
                    "{label}: I[{i}][{j}] {} vs {}",
                    a.inertia_kg_m2[i][j],
                    b.inertia_kg_m2[i][j]
                );
            }
        }
        assert_eq!(a.modes.len(), b.modes.len());
        for (ma, mb) in a.modes.iter().zip(&b.modes) {
            assert!(
                (ma.freq_hz - mb.freq_hz).abs() < 2e-6 * ma.freq_hz,
                "{label}: {} vs {} Hz",
                ma.freq_hz,
                mb.freq_hz
            );
            assert_eq!(mb.modal_mass_kg, 1.0);
            let big = ma
                .shape
                .values()
                .flatten()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            let dot: f64 = ma
                .shape
                .iter()
                .map(|(n, u)| u.iter().zip(&mb.shape[n]).map(|(x, y)| x * y).sum::<f64>())
                .sum();
            let sign = dot.signum();
            for (n, u) in &ma.shape {
                for (k, (&a, &b)) in u.iter().zip(&mb.shape[n]).enumerate() {
                    let d = (a - sign * b).abs();
                    assert!(
                        d < 1e-5 * big,
                        "{label}: {} Hz mode at {n}[{k}]: {a} vs {b}",
                        ma.freq_hz
                    );
                }
            }
        }
    }
}

/// `inspect` of the WTMASS run (its print file alone, and with its bulk data): the mass is the
/// weight generator's times WTMASS, the unscaled deck's 1061.50206 kg to 2e-6.
#[test]
fn inspect_applies_wtmass() {
    use uam_comfort::import::inspect::{FileContent, inventory};
    let f06 = read_f06_str("x.f06", include_str!("fixtures/nastran/stick_wtmass.f06")).unwrap();
    let dat = read_bulk_str("x.dat", include_str!("fixtures/nastran/stick_wtmass.dat")).unwrap();
    for files in [
        vec![FileContent::F06(Box::new(f06.clone()))],
        vec![
            FileContent::F06(Box::new(f06.clone())),
            FileContent::Bulk(Box::new(dat)),
        ],
    ] {
        let inv = inventory(&files).unwrap();
        let (m, _) = inv.mass.unwrap();
        assert!(
            (m.mass_kg - 1061.50206).abs() < 2e-6 * 1061.5,
            "{}",
            m.mass_kg
        );
    }
}
