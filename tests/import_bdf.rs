//! Bulk-data reader against decks written by pyNastran 1.4.1 (`tests/fixtures/bdf/gen.py`): GRID
//! in large field and free field, CORD2R and a CORD2C defined in it; positions against
//! pyNastran's own `GRID.get_position()`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use uam_comfort::import::nastran::bdf::read_bulk_str;

const LARGE: &str = include_str!("fixtures/bdf/grids_large.bdf");
const FREE: &str = include_str!("fixtures/bdf/grids_free.bdf");
const BASIC: &str = include_str!("fixtures/bdf/grids_basic.csv");

fn oracle() -> Vec<(u64, [f64; 3])> {
    BASIC
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (
                f[0].parse().unwrap(),
                [
                    f[1].parse().unwrap(),
                    f[2].parse().unwrap(),
                    f[3].parse().unwrap(),
                ],
            )
        })
        .collect()
}

/// Each grid's basic position equals pyNastran's to 1e-12 of max(1, |x|): both evaluate the same
/// decimal fields in double precision (large field keeps 16 columns, `1.234567890123`).
#[test]
fn large_and_free_field_positions_equal_pynastrans() {
    for (name, text) in [("grids_large.bdf", LARGE), ("grids_free.bdf", FREE)] {
        let b = read_bulk_str(name, text).unwrap();
        assert_eq!(b.grids.len(), 6, "{name}");
        assert_eq!(b.coords.len(), 2, "{name}");
        for (id, want) in oracle() {
            let got = b.basic_position(id).unwrap();
            for k in 0..3 {
                let tol = 1e-12 * want[k].abs().max(1.0);
                assert!(
                    (got[k] - want[k]).abs() <= tol,
                    "{name} grid {id}: {got:?} vs {want:?}"
                );
            }
        }
    }
}

/// Grid 5 has CD = 1 (CORD2R 1, z along (0, 0.6, 0.8), xz plane through basic x): its
/// displacement axes in basic are e1 = (1, 0, 0), e2 = e3 × e1 = (0, 0.8, −0.6), e3.
#[test]
fn displacement_system_of_a_grid() {
    let b = read_bulk_str("grids_large.bdf", LARGE).unwrap();
    let r = b.basic_from_displacement(5).unwrap();
    let want = [[1.0, 0.0, 0.0], [0.0, 0.8, 0.6], [0.0, -0.6, 0.8]];
    for i in 0..3 {
        for j in 0..3 {
            assert!((r[i][j] - want[i][j]).abs() < 1e-15, "{r:?}");
        }
    }
    assert_eq!(
        b.basic_from_displacement(1).unwrap(),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    );
}

/// Small field with a `+` continuation and an implicit-exponent real (MSC QRG "Format of Bulk
/// Data Entries"), a blank-field continuation, and a deck with executive and case control:
/// everything before CEND is not bulk data.
#[test]
fn small_field_continuations_and_a_full_deck() {
    let deck = "\
ID X,Y
SOL 3
CEND
TITLE = GRID 99 IS NOT A CARD HERE
BEGIN BULK
$ comment
CORD2R  7               1.0     0.0     0.0     1.0     0.0     1.0     +C1
+C1     2.0     0.0     0.0
CORD2C  8       7       0.0     0.0     0.0     0.0     0.0     1.0
        1.0     0.0     0.0
GRID    1       7       1.5-1   2.      3.
GRID    2       8       2.0     90.0    0.5
ENDDATA
GRID    3               9.0     9.0     9.0
";
    let b = read_bulk_str("deck.dat", deck).unwrap();
    assert_eq!(b.grids.len(), 2);
    assert_eq!(b.basic_position(1).unwrap(), [1.15, 2.0, 3.0]);
    let p = b.basic_position(2).unwrap();
    // r = 2 at 90° in system 8 (= system 7 axes at its origin): local y = 2 → basic (1, 2, 0.5)
    for (g, w) in p.iter().zip([1.0, 2.0, 0.5]) {
        assert!((g - w).abs() < 1e-14, "{p:?}");
    }
}
