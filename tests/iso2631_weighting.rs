//! Every ISO 2631-1 weighting against the printed tables, evaluated at the nominal one-third-octave
//! band frequencies (the tables are the filters at the nominal, not the exact 10^(n/10), band
//! centres).
//!
//! Source of the table values (independent of this code): ISO 2631-1:1997 Tables 3 (Wk, Wd, Wf) and
//! 4 (Wc, We, Wj), factors × 1000, as transcribed in a public Python `ISO2631Analyzer` class ("Exact
//! frequency weightings from ISO 2631-1 Tables 3 and 4"; stored code-search file id 25104960787;
//! repository not named by the index). Wk and Wd from 0.5 to 80 Hz and Wc from 0.5 to 80 Hz agree
//! digit for digit with two further independent transcriptions (a C# comfort calculator, file id
//! 42047033972, and a Python `overall_aw_value`, file id 18026302511), and the Wk/Wd spot values with
//! the spot values ISO 2631-1:1997 Annex A's filters give at the nominal band frequencies.
//!
//! Tolerance: the printed rounding. Factors ≥ 100 are printed as integers (±0.5), factors below 100
//! to three significant digits (±0.5 in the third digit), the smallest Wf factors (< 1) to two
//! significant digits (±0.5 in the second). Documented exceptions, each asserted on its own (see
//! `docs/iso2631.md`): Wd 10 Hz (printed 212, filter 202: a misprint in the standard), Wj 4 Hz (this
//! transcription shows 528, the filter 628: a dropped digit), Wk 1.25 Hz (484 printed, filter 484.55)
//! and Wk 16 Hz (768 printed, filter 768.70), where all three transcriptions agree on the printed
//! value, so the table itself is rounded down there.

use uam_comfort::iso2631::Weighting;

/// Printed rounding of a factor × 1000 as it appears in the table.
fn printed_half_unit(factor_x1000: f64) -> f64 {
    if factor_x1000 >= 100.0 {
        0.5
    } else if factor_x1000 >= 1.0 {
        0.5 * 10f64.powi(factor_x1000.log10().floor() as i32 - 2)
    } else {
        // Two significant digits for the Wf tail (0.64, 0.25, 0.097).
        0.5 * 10f64.powi(factor_x1000.log10().floor() as i32 - 1)
    }
}

/// (frequency Hz, factor × 1000) at the nominal band frequencies, ISO 2631-1 Table 3.
const WK: [(f64, f64); 30] = [
    (0.1, 31.2),
    (0.125, 48.6),
    (0.16, 79.0),
    (0.2, 121.0),
    (0.25, 182.0),
    (0.315, 263.0),
    (0.4, 352.0),
    (0.5, 418.0),
    (0.63, 459.0),
    (0.8, 477.0),
    (1.0, 482.0),
    (1.25, 484.0), // exception: filter 484.55
    (1.6, 494.0),
    (2.0, 531.0),
    (2.5, 631.0),
    (3.15, 804.0),
    (4.0, 967.0),
    (5.0, 1039.0),
    (6.3, 1054.0),
    (8.0, 1036.0),
    (10.0, 988.0),
    (12.5, 902.0),
    (16.0, 768.0), // exception: filter 768.70
    (20.0, 636.0),
    (25.0, 513.0),
    (31.5, 405.0),
    (40.0, 314.0),
    (50.0, 246.0),
    (63.0, 186.0),
    (80.0, 132.0),
];

/// ISO 2631-1 Table 3, Wd. 10 Hz is printed 212 (misprint); the filter gives 202.
const WD: [(f64, f64); 30] = [
    (0.1, 62.4),
    (0.125, 97.3),
    (0.16, 158.0),
    (0.2, 243.0),
    (0.25, 365.0),
    (0.315, 530.0),
    (0.4, 713.0),
    (0.5, 853.0),
    (0.63, 944.0),
    (0.8, 992.0),
    (1.0, 1011.0),
    (1.25, 1008.0),
    (1.6, 968.0),
    (2.0, 890.0),
    (2.5, 776.0),
    (3.15, 642.0),
    (4.0, 512.0),
    (5.0, 409.0),
    (6.3, 323.0),
    (8.0, 253.0),
    (10.0, 212.0), // misprint, see wd_10_hz_follows_the_filter
    (12.5, 161.0),
    (16.0, 125.0),
    (20.0, 100.0),
    (25.0, 80.0),
    (31.5, 63.2),
    (40.0, 49.4),
    (50.0, 38.8),
    (63.0, 29.5),
    (80.0, 21.1),
];

/// ISO 2631-1 Table 3, Wf (motion sickness), 0.02 to 4 Hz.
const WF: [(f64, f64); 24] = [
    (0.02, 24.2),
    (0.025, 37.7),
    (0.0315, 59.7),
    (0.04, 97.1),
    (0.05, 157.0),
    (0.063, 267.0),
    (0.08, 461.0),
    (0.1, 695.0),
    (0.125, 895.0),
    (0.16, 1006.0),
    (0.2, 992.0),
    (0.25, 854.0),
    (0.315, 619.0),
    (0.4, 384.0),
    (0.5, 224.0),
    (0.63, 116.0),
    (0.8, 53.0),
    (1.0, 23.5),
    (1.25, 9.98),
    (1.6, 3.77),
    (2.0, 1.55),
    (2.5, 0.64),
    (3.15, 0.25),
    (4.0, 0.097),
];

/// ISO 2631-1 Table 4, Wc.
const WC: [(f64, f64); 30] = [
    (0.1, 62.4),
    (0.125, 97.2),
    (0.16, 158.0),
    (0.2, 243.0),
    (0.25, 364.0),
    (0.315, 527.0),
    (0.4, 708.0),
    (0.5, 843.0),
    (0.63, 929.0),
    (0.8, 972.0),
    (1.0, 991.0),
    (1.25, 1000.0),
    (1.6, 1007.0),
    (2.0, 1012.0),
    (2.5, 1017.0),
    (3.15, 1022.0),
    (4.0, 1024.0),
    (5.0, 1013.0),
    (6.3, 974.0),
    (8.0, 891.0),
    (10.0, 776.0),
    (12.5, 647.0),
    (16.0, 512.0),
    (20.0, 409.0),
    (25.0, 325.0),
    (31.5, 256.0),
    (40.0, 199.0),
    (50.0, 156.0),
    (63.0, 118.0),
    (80.0, 84.4),
];

/// ISO 2631-1 Table 4, We (rotations).
const WE: [(f64, f64); 30] = [
    (0.1, 62.5),
    (0.125, 97.5),
    (0.16, 159.0),
    (0.2, 245.0),
    (0.25, 368.0),
    (0.315, 536.0),
    (0.4, 723.0),
    (0.5, 862.0),
    (0.63, 939.0),
    (0.8, 941.0),
    (1.0, 880.0),
    (1.25, 772.0),
    (1.6, 632.0),
    (2.0, 512.0),
    (2.5, 409.0),
    (3.15, 323.0),
    (4.0, 253.0),
    (5.0, 202.0),
    (6.3, 160.0),
    (8.0, 125.0),
    (10.0, 100.0),
    (12.5, 80.1),
    (16.0, 62.5),
    (20.0, 50.0),
    (25.0, 39.9),
    (31.5, 31.6),
    (40.0, 24.7),
    (50.0, 19.4),
    (63.0, 14.8),
    (80.0, 10.5),
];

/// ISO 2631-1 Table 4, Wj (head, recumbent). 4 Hz shows 528 in the transcription; the filter 628.
const WJ: [(f64, f64); 30] = [
    (0.1, 31.0),
    (0.125, 48.3),
    (0.16, 78.5),
    (0.2, 120.0),
    (0.25, 181.0),
    (0.315, 262.0),
    (0.4, 351.0),
    (0.5, 417.0),
    (0.63, 458.0),
    (0.8, 478.0),
    (1.0, 484.0),
    (1.25, 485.0),
    (1.6, 483.0),
    (2.0, 482.0),
    (2.5, 489.0),
    (3.15, 524.0),
    (4.0, 528.0), // transcription error, see wj_4_hz_follows_the_filter
    (5.0, 793.0),
    (6.3, 946.0),
    (8.0, 1017.0),
    (10.0, 1030.0),
    (12.5, 1026.0),
    (16.0, 1018.0),
    (20.0, 1012.0),
    (25.0, 1007.0),
    (31.5, 1001.0),
    (40.0, 991.0),
    (50.0, 972.0),
    (63.0, 931.0),
    (80.0, 843.0),
];

/// (weighting, frequency Hz) pairs that are documented exceptions and checked by their own tests.
const EXCEPTIONS: [(Weighting, f64); 4] = [
    (Weighting::Wd, 10.0),
    (Weighting::Wj, 4.0),
    (Weighting::Wk, 1.25),
    (Weighting::Wk, 16.0),
];

fn check_table(w: Weighting, table: &[(f64, f64)]) {
    let mut failures = Vec::new();
    for &(freq_hz, printed) in table {
        if EXCEPTIONS.contains(&(w, freq_hz)) {
            continue;
        }
        let got = 1000.0 * w.magnitude(freq_hz);
        let tol = printed_half_unit(printed) * (1.0 + 1e-9);
        if (got - printed).abs() > tol {
            failures.push(format!(
                "{w} at {freq_hz} Hz: filter {got:.4} vs printed {printed} (±{tol:.4})"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// Each test: the analog filter equals ISO 2631-1 Table 3/4 to the printed rounding at every band.
#[test]
fn wk_matches_table_3() {
    check_table(Weighting::Wk, &WK);
}

#[test]
fn wd_matches_table_3() {
    check_table(Weighting::Wd, &WD);
}

#[test]
fn wf_matches_table_3() {
    check_table(Weighting::Wf, &WF);
}

#[test]
fn wc_matches_table_4() {
    check_table(Weighting::Wc, &WC);
}

#[test]
fn we_matches_table_4() {
    check_table(Weighting::We, &WE);
}

#[test]
fn wj_matches_table_4() {
    check_table(Weighting::Wj, &WJ);
}

/// Known misprint: ISO 2631-1 Table 3 prints Wd(10 Hz) = 212; its neighbours (253 at 8 Hz, 161 at
/// 12.5 Hz) and the filter give 202 (to ±0.5, the printed rounding).
#[test]
fn wd_10_hz_follows_the_filter_not_the_misprint() {
    let got = 1000.0 * Weighting::Wd.magnitude(10.0);
    assert!((got - 202.0).abs() <= 0.5, "Wd(10 Hz) × 1000 = {got}");
}

/// The transcription's Wj(4 Hz) = 528 breaks the monotone rise 524 → 793 between its neighbours;
/// the filter gives 628 (±0.5): a dropped digit in the transcription.
#[test]
fn wj_4_hz_follows_the_filter() {
    let got = 1000.0 * Weighting::Wj.magnitude(4.0);
    assert!((got - 628.0).abs() <= 0.5, "Wj(4 Hz) × 1000 = {got}");
}

/// Wk at 1.25 and 16 Hz: three independent transcriptions print 484 and 768; the filter gives 484.55
/// and 768.70, so the printed table is off by up to 0.70 of its last digit there (we allow ±1.0 at
/// these two entries only, and say so in docs/iso2631.md).
#[test]
fn wk_1_25_and_16_hz_within_one_printed_unit() {
    for (freq_hz, printed) in [(1.25, 484.0), (16.0, 768.0)] {
        let got = 1000.0 * Weighting::Wk.magnitude(freq_hz);
        assert!(
            (got - printed).abs() <= 1.0,
            "Wk({freq_hz} Hz) × 1000 = {got}"
        );
        // And not silently within the ordinary rounding: the exception is real.
        assert!((got - printed).abs() > 0.5);
    }
}

/// ISO 8041 values at the reference frequency 15.915 Hz (ω = 100 rad/s), to the 4 printed digits
/// (Wb 0.8126, Wc 0.5145, Wd 0.1261, We 0.06287, Wj 1.019; ISO 8041:2005 Table of weighting
/// factors at the reference frequency, as reproduced by ZETLAB). Tolerance ±0.5 in the 4th significant digit.
#[test]
fn iso_8041_reference_values_at_15_915_hz() {
    let f_ref_hz = 100.0 / (2.0 * std::f64::consts::PI);
    let cases = [
        (Weighting::Wb, 0.8126, 0.00005),
        (Weighting::Wc, 0.5145, 0.00005),
        (Weighting::Wd, 0.1261, 0.00005),
        (Weighting::We, 0.06287, 0.000005),
        (Weighting::Wj, 1.019, 0.0005),
    ];
    for (w, printed, tol) in cases {
        for freq_hz in [15.915, f_ref_hz] {
            let got = w.magnitude(freq_hz);
            assert!(
                (got - printed).abs() <= tol,
                "{w} at {freq_hz} Hz: {got} vs {printed}"
            );
        }
    }
}

/// Wm (ISO 2631-2:2003): ISO 8041 defines f1 = 10^-0.1 Hz and f3 = f4 = 1/(0.028·2π) Hz, Q4 = 0.5;
/// the parameters are stored rounded to 4 significant digits (±0.5 in the 4th). No printed Wm
/// table was found, so the Wm response itself is checked only through these parameters.
#[test]
fn wm_parameters_follow_iso_8041_definitions() {
    let p = Weighting::Wm.params();
    assert!((p.f1_hz - 10f64.powf(-0.1)).abs() < 0.00005);
    let f34 = 1.0 / (0.028 * 2.0 * std::f64::consts::PI);
    assert!((p.f3_hz.unwrap_or(f64::NAN) - f34).abs() < 0.0005);
    assert!((p.f4_hz.unwrap_or(f64::NAN) - f34).abs() < 0.0005);
    assert_eq!(p.q4, 0.5);
}

/// The band-limiting part alone is the product of two 2nd-order Butterworth filters: −3 dB at each
/// corner when the corners are far apart (|H| = 1/√2 × the other factor, ≈ 1), unity mid-band.
#[test]
fn band_limiting_is_butterworth_at_corners() {
    let w = Weighting::Wk;
    let mid = w.band_limiting(6.3).norm();
    assert!((mid - 1.0).abs() < 1e-3, "mid-band {mid}");
    let at_f1 = w.band_limiting(0.4).norm();
    let at_f2 = w.band_limiting(100.0).norm();
    assert!(
        (at_f1 - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-4,
        "{at_f1}"
    );
    assert!(
        (at_f2 - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-4,
        "{at_f2}"
    );
}
