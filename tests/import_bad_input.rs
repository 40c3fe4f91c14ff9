//! Bad import input: each a typed error naming the file, the line and the field (issue list:
//! truncated punch, punch modes not in the print file, a named grid not in the file, a NaN or
//! non-normalised shape, a universal-file record of the wrong length).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::import::{CANT_PCH, REC58, STICK_F06, STICK_PCH, STICK_UNV, request};
use uam_comfort::import::component::{from_nastran, from_uff};
use uam_comfort::import::nastran::bdf::read_bulk_str;
use uam_comfort::import::nastran::f06::read_f06_str;
use uam_comfort::import::nastran::pch::read_pch_str;
use uam_comfort::import::uff::read_uff_str;

fn lines_without(text: &str, drop: impl Fn(usize) -> bool) -> String {
    text.lines()
        .enumerate()
        .filter(|(i, _)| !drop(i + 1))
        .map(|(_, l)| format!("{l}\n"))
        .collect()
}

/// The punch cut after a grid card (its `-CONT-` card lost) and cut in the middle of a mode.
#[test]
fn truncated_punch() {
    let cut = lines_without(STICK_PCH, |n| n >= 379);
    let e = read_pch_str("stick.pch", &cut).unwrap_err().to_string();
    assert_eq!(
        e,
        "stick.pch:378: mode 14 grid 22 R1 R2 R3: truncated: the file ends before this grid's -CONT- card"
    );
    let cut = lines_without(STICK_PCH, |n| n >= 364);
    let e = read_pch_str("stick.pch", &cut).unwrap_err().to_string();
    assert!(e.starts_with("stick.pch:359: $EIGENVALUE MODE = 14: truncated or inconsistent: 2 grids punched, mode 1 has 10"), "{e}");
}

/// A punch file of another run (the cantilever's) against the stick's print file, and a mode
/// number the print file has no vector for.
#[test]
fn punch_modes_not_in_the_print_file() {
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let renumbered = STICK_PCH.replace("MODE =    14", "MODE =    15");
    let p = read_pch_str("stick.pch", &renumbered).unwrap();
    let e = from_nastran(&f, Some(&p), None, &request(&[("a", 1)]))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("stick.pch:359: $EIGENVALUE MODE = 15: mode 15 is in the punch file but not among the print file's modes with vectors (14 modes, 1 to 14)"), "{e}");
    let other = read_pch_str("cantilever.pch", CANT_PCH).unwrap();
    let e = from_nastran(&f, Some(&other), None, &request(&[("a", 1)]))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("cantilever.pch:8: $EIGENVALUE MODE = 1: λ = 2.003164e3 here, -2.874635e-6 in the print file"), "{e}");
}

/// A node named at a grid the files do not have.
#[test]
fn named_grid_not_in_the_file() {
    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let p = read_pch_str("stick.pch", STICK_PCH).unwrap();
    let e = from_nastran(&f, Some(&p), None, &request(&[("hub", 999)]))
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "stick.pch: --node hub=999: grid 999 is not in the mode shapes (10 grids, 1 to 22)"
    );
    let u = read_uff_str("stick.unv", STICK_UNV).unwrap();
    let e = from_uff(&u, &request(&[("hub", 7)]))
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "stick.unv: --node hub=7: node 7 is not in the mode shapes (10 grids, 1 to 22)"
    );
    let b = read_bulk_str("x.bdf", "GRID,1,,0.,0.,0.\n").unwrap();
    assert_eq!(
        b.basic_position(2).unwrap_err().to_string(),
        "x.bdf: GRID 2: no such grid in the bulk data (1 grids)"
    );
}

/// NaN in a punch value, in a printed vector and in a bulk data field; rigid-body modes that are
/// not mass-normalised (scaled by 1.1: `(Q Qᵀ)⁻¹` gives the mass / 1.21); a universal-file mode
/// without modal mass.
#[test]
fn nan_and_non_normalised_shapes() {
    let bad = STICK_PCH.replacen("1.272472E-02", "         NaN", 1);
    let e = read_pch_str("stick.pch", &bad).unwrap_err().to_string();
    assert_eq!(
        e,
        "stick.pch:9: mode 1 grid 1 T2: 'NaN' is not a finite number"
    );
    let bad = STICK_F06.replacen("1.272472E-02", "         NaN", 1);
    let e = read_f06_str("stick.f06", &bad).unwrap_err().to_string();
    assert!(
        e.starts_with("stick.f06:")
            && e.contains(": EIGENVECTOR 1 grid 1 T2: 'NaN' is not a finite number"),
        "{e}"
    );
    let e = read_bulk_str("x.bdf", "GRID    1               0.0     nan     0.0\n")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "x.bdf:1: GRID 1 field 5 (X2): 'nan' is not a finite real number"
    );

    let f = read_f06_str("stick.f06", STICK_F06).unwrap();
    let mut p = read_pch_str("stick.pch", STICK_PCH).unwrap();
    for m in p.modes.iter_mut().take(6) {
        for (u, _) in m.grids.values_mut() {
            u.iter_mut().for_each(|x| *x *= 1.1);
        }
    }
    // the print file's vectors would disagree with the scaled ones first: compare with the
    // weight generator alone
    let mut f_no_vectors = f.clone();
    f_no_vectors.vectors.clear();
    let e = from_nastran(&f_no_vectors, Some(&p), None, &request(&[("a", 1)]))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("stick.f06: rigid-body modes: their mass properties (Q Qᵀ)⁻¹ (m = 8.7727"),
        "{e}"
    );
    assert!(e.contains("the shapes are not mass-normalised"), "{e}");
    let e = from_nastran(&f, Some(&p), None, &request(&[("a", 1)]))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("stick.pch:9: mode 1 grid 1 T1: -8.49923")
            && e.contains("here, -7.726579e-3 in the print file"),
        "{e}"
    );

    let no_mass = STICK_UNV.replacen(
        "  1.85203e+00  1.00000e+00",
        "  1.85203e+00  0.00000e+00",
        1,
    );
    let u = read_uff_str("stick.unv", &no_mass).unwrap();
    let e = from_uff(&u, &request(&[("a", 1)])).unwrap_err().to_string();
    assert!(
        e.starts_with("stick.unv:")
            && e.contains("mode 7 generalized mass: 0: the shape's scaling is unknown"),
        "{e}"
    );
}

/// A dataset 55 value record one value short, a dataset 2411 coordinate record short, a dataset
/// 58 with a data line removed (fewer values than record 7 declares), a dataset not closed.
#[test]
fn uff_records_of_the_wrong_length() {
    let bad = STICK_UNV.replacen(
        " -7.72658e-03  1.27247e-02 -4.70015e-03  7.63916e-03  1.51292e-03  3.44022e-03",
        " -7.72658e-03  1.27247e-02 -4.70015e-03  7.63916e-03  1.51292e-03",
        1,
    );
    let e = read_uff_str("stick.unv", &bad).unwrap_err().to_string();
    assert_eq!(
        e,
        "stick.unv:41: dataset 55 mode 1 node 1 record 10: expected 6 values, got 5"
    );
    let bad = STICK_UNV.replacen(
        "   8.0000000000000000e+00   0.0000000000000000e+00   2.9999999999999999e-01",
        "   8.0000000000000000e+00   0.0000000000000000e+00",
        1,
    );
    let e = read_uff_str("stick.unv", &bad).unwrap_err().to_string();
    assert!(
        e.ends_with("dataset 2411 node 5 record 2: expected 3 finite coordinates"),
        "{e}"
    );
    let bad = lines_without(REC58, |n| n == 100);
    let e = read_uff_str("record58.unv", &bad).unwrap_err().to_string();
    assert_eq!(
        e,
        "record58.unv:269: dataset 58 record 12 (data): record 7 says 1024 points (1024 values), the data has 1020 values"
    );
    let bad = lines_without(REC58, |n| n >= 300);
    let e = read_uff_str("record58.unv", &bad).unwrap_err().to_string();
    assert_eq!(
        e,
        "record58.unv:272: dataset 58: truncated: the file ends before the dataset's closing -1"
    );
}
