//! NASTRAN normal-modes results and bulk data: the print file ([`f06`]), the punch file
//! ([`pch`]) and the bulk data ([`bdf`]), for MSC/NX Nastran and NASTRAN-95 output.

pub mod bdf;
pub mod f06;
pub mod pch;

/// A 6-vector at a grid: `[T1, T2, T3, R1, R2, R3]` in the grid's displacement system.
pub type GridVector = [f64; 6];
